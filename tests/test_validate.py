"""Every FMU the packager produces passes fmpy's validator, and the packages are sound."""

import zipfile
from pathlib import Path

import pytest
from fmpy.validation import validate_fmu


def test_fmpy_validate_reports_no_problems(all_fmus, any_fmu):
    problems = validate_fmu(any_fmu)
    assert problems == [], problems


def test_zip_is_deterministic_and_clean(all_fmus, any_fmu):
    with zipfile.ZipFile(any_fmu) as z:
        names = z.namelist()
        assert names == sorted(names)
        assert "modelDescription.xml" in names and "documentation/index.html" in names
        assert any(n.startswith("binaries/linux64/") and n.endswith(".so") for n in names)
        for i in z.infolist():
            assert i.date_time == (1980, 1, 1, 0, 0, 0), i
            assert not i.filename.startswith(("/", ".")) and "\\" not in i.filename
            assert (i.external_attr >> 16) & 0o170000 != 0o120000, f"symlink {i.filename}"


@pytest.mark.parametrize("version", ["", "fmi3"])
def test_ssp_connects_the_fmus_by_name(fmus, version):
    """dist/tora_loop.ssp (FMI 2.0 FMUs) and dist/fmi3/tora_loop.ssp (FMI 3.0 FMUs)."""
    import xml.etree.ElementTree as ET

    ssp = Path(fmus["plant"]).parent / version / "tora_loop.ssp"
    with zipfile.ZipFile(ssp) as z:
        assert sorted(z.namelist()) == ["SystemStructure.ssd", "resources/tora_ctrl.fmu", "resources/tora_plant.fmu"]
        ssd = ET.fromstring(z.read("SystemStructure.ssd"))
    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription"}
    conns = {(c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector"))
             for c in ssd.iterfind(".//ssd:Connection", ns)}
    want = {("plant", x, "ctrl", x) for x in ("x1", "x2", "x3", "x4")} | {("ctrl", "u", "plant", "u")}
    assert conns == want
    comps = {c.get("name"): c for c in ssd.iterfind(".//ssd:Component", ns)}
    assert set(comps) == {"plant", "ctrl"}
    plant_conn = {c.get("name"): c.get("kind") for c in comps["plant"].iterfind(".//ssd:Connector", ns)}
    assert plant_conn["u"] == "input" and plant_conn["x3"] == "output"


def test_ssp_loads_in_fmpy_and_the_closed_loop_runs_from_it(fmus):
    """An SSP-capable master (fmpy's) loads the closed loop from dist/tora_loop.ssp alone."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import read_ssd

    ssp = fmus["plant"].replace("tora_plant.fmu", "tora_loop.ssp")
    ssd = read_ssd(ssp)  # validates against the SSP 1.0 schema
    assert [e.name for e in ssd.system.elements] == ["plant", "ctrl"]
    res = simulate_ssp(ssp, stop_time=300.0, step_size=0.01)
    y = res["plant.x3"] if "plant.x3" in res.dtype.names else res["x3"]
    assert abs(y[-1] - 0.5) < 1e-3, y[-1]


def test_the_physical_loop_ssp_runs_in_fmpy_and_tracks(fmus):
    """dist/rtac_loop.ssp: the physical pair connected by its SI names (q..theta_dot, N);
    fmpy's SSP master runs it and the rotor angle reaches r = 0.5 rad."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import read_ssd

    ssp = fmus["plant"].replace("tora_plant.fmu", "rtac_loop.ssp")
    ssd = read_ssd(ssp)
    conns = {(c.startElement, c.startConnector, c.endElement, c.endConnector) for c in ssd.system.connections}
    want = {("plant", x, "ctrl", x) for x in ("q", "q_dot", "theta", "theta_dot")} | {("ctrl", "N", "plant", "N")}
    assert conns == want
    wn = 11.3085
    res = simulate_ssp(ssp, stop_time=300.0 / wn, step_size=0.01 / wn)
    theta = res["plant.theta"] if "plant.theta" in res.dtype.names else res["theta"]
    assert abs(theta[-1] - 0.5) < 1e-3, theta[-1]


def test_packaging_is_deterministic(all_fmus):
    """Packaging again gives byte-identical FMUs (sorted entries, fixed timestamps)."""
    import hashlib
    import subprocess
    from pathlib import Path

    root = Path(__file__).resolve().parent.parent
    digest = lambda p: hashlib.sha256(Path(p).read_bytes()).hexdigest()  # noqa: E731
    before = {n: digest(p) for n, p in all_fmus.items()}
    subprocess.run(["cargo", "xtask", "dist"], cwd=root, check=True, capture_output=True)
    after = {n: digest(p) for n, p in all_fmus.items()}
    assert before == after


def test_the_binary_exports_only_fmi2_functions(all_fmus, any_fmu, tmp_path):
    """Only fmi2* symbols leave the .so (no clashes between FMUs in one process)."""
    import shutil
    import subprocess

    assert shutil.which("nm"), "nm (binutils) is needed"
    with zipfile.ZipFile(any_fmu) as z:
        so = next(n for n in z.namelist() if n.endswith(".so"))
        z.extract(so, tmp_path)
    out = subprocess.run(["nm", "-D", "--defined-only", str(tmp_path / so)], capture_output=True, text=True, check=True)
    symbols = [line.split()[-1] for line in out.stdout.splitlines() if line.strip()]
    assert len(symbols) == 44 and all(s.startswith("fmi2") for s in symbols), symbols
    # The FMI 3.0 build of the same crate: the 75 fmi3* functions and nothing else.
    dist = Path(__file__).resolve().parent.parent / "dist"
    fmu3 = dist / "fmi3" / Path(any_fmu).relative_to(dist)
    with zipfile.ZipFile(fmu3) as z:
        so = next(n for n in z.namelist() if n.endswith(".so"))
        z.extract(so, tmp_path / "fmi3")
    out = subprocess.run(["nm", "-D", "--defined-only", str(tmp_path / "fmi3" / so)], capture_output=True, text=True,
                         check=True)
    symbols = [line.split()[-1] for line in out.stdout.splitlines() if line.strip()]
    assert len(symbols) == 75 and all(s.startswith("fmi3") for s in symbols), symbols
