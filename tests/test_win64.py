"""The win64 DLLs for real, under wine: a C importer built with MinGW against
the standard's headers runs the paper's case 1 closed loop on the two DLLs and must get
the linux64 result; a C conformance check of the layer (states, illegal calls, a panic)
runs on the test model's DLL. The wine prefix is the test's own: it gets a ProcessPrng
shim (tests/c/wine/), which wine 8.0 lacks and real Windows has; no FMU ever ships it."""

import math
import os
import shutil
import subprocess
import zipfile
from pathlib import Path

import pytest
from fmpy import read_model_description

ROOT = Path(__file__).resolve().parent.parent
C = ROOT / "tests" / "c"
MINGW = "x86_64-w64-mingw32-gcc"


def _need(tool):
    path = shutil.which(tool)
    if not path:
        pytest.fail(f"{tool} is missing: scripts/test.sh installs it (Debian: wine64, gcc-mingw-w64-x86-64-win32)")
    return path


@pytest.fixture(scope="module")
def wine(tmp_path_factory):
    """run(args) -> CompletedProcess under wine, in a fresh prefix with the test shim."""
    wine = _need("wine")
    _need(MINGW)
    prefix = tmp_path_factory.mktemp("wineprefix")
    env = dict(os.environ, WINEPREFIX=str(prefix), WINEDEBUG="-all", WINEDLLOVERRIDES="mscoree,mshtml=")
    subprocess.run(["wineboot", "-i"], env=env, check=True, capture_output=True)
    subprocess.run(["wineserver", "-w"], env=env, check=True, capture_output=True)
    shim = prefix / "drive_c" / "windows" / "system32" / "bcryptprimitives.dll"
    subprocess.run([MINGW, "-shared", "-O2", "-o", str(shim), str(C / "wine" / "bcryptprimitives.c"),
                    str(C / "wine" / "bcryptprimitives.def"), "-ladvapi32"], check=True)

    def run(args, cwd):
        return subprocess.run([wine, *map(str, args)], env=env, cwd=cwd, capture_output=True, text=True,
                              timeout=300)

    yield run
    subprocess.run(["wineserver", "-k"], env=env, capture_output=True)


def _build(fmi_headers, src, out, windows):
    cc = MINGW if windows else (shutil.which("cc") or shutil.which("gcc"))
    libs = [] if windows else ["-ldl", "-lm"]
    subprocess.run([cc, "-std=c99", "-O2", "-Wall", "-Werror", "-I", str(fmi_headers), str(src), *libs,
                    "-o", str(out)], check=True)
    return out


def _unpack(fmu, d):
    with zipfile.ZipFile(fmu) as z:
        z.extractall(d)
    return d


def _fields(out):
    return dict(kv.split("=") for kv in out.split())


def test_paper_case_1_under_wine_matches_linux64(fmus, wine, fmi_headers, tmp_path):
    lin = _build(fmi_headers, C / "loop.c", tmp_path / "loop", windows=False)
    win = _build(fmi_headers, C / "loop.c", tmp_path / "loop.exe", windows=True)
    plant, ctrl = _unpack(fmus["plant"], tmp_path / "plant"), _unpack(fmus["ctrl"], tmp_path / "ctrl")
    mp, mc = read_model_description(str(plant)), read_model_description(str(ctrl))
    vp = {v.name: v.valueReference for v in mp.modelVariables}
    vc = {v.name: v.valueReference for v in mc.modelVariables}
    vrs = [vp[n] for n in ("x1", "x2", "x3", "x4", "u")] + [vc[n] for n in ("x1", "x2", "x3", "x4", "u", "r")]
    loop = ["300", "0.01", *map(str, vrs)]
    r_lin = subprocess.run([str(lin), plant / "binaries/linux64/tora_plant.so", mp.guid,
                            ctrl / "binaries/linux64/tora_ctrl.so", mc.guid, (plant / "resources").as_uri(), *loop],
                           capture_output=True, text=True, timeout=300)
    assert r_lin.returncode == 0, r_lin.stderr
    # Under wine the Linux file system is drive Z:.
    r_win = wine([win, r"plant\binaries\win64\tora_plant.dll", mp.guid, r"ctrl\binaries\win64\tora_ctrl.dll",
                  mc.guid, "file:///Z:" + str(plant / "resources"), *loop], cwd=tmp_path)
    assert r_win.returncode == 0, r_win.stdout + r_win.stderr
    a, b = _fields(r_lin.stdout), _fields(r_win.stdout)
    print(f"case 1, h = 0.01, t = 300: |y - r| linux64 {a['err']}, win64 under wine {b['err']}")
    assert float(a["t"]) == float(b["t"]) == pytest.approx(300.0)
    assert float(a["err"]) < 1e-4
    # Not bitwise across the two C runtimes' libm (msvcrt's sin and glibc's differ in the last
    # bit: measured one ulp of y apart): that much room, no more.
    assert abs(float(a["err"]) - float(b["err"])) <= 2 * math.ulp(0.5), (a, b)
    assert a["messages"] == b["messages"] == "0"


def test_layer_conformance_and_a_contained_panic_under_wine(fmus, wine, fmi_headers, tmp_path):
    tm = _unpack(fmus["testmodel"], tmp_path / "tm")
    guid = read_model_description(str(tm)).guid
    lin = _build(fmi_headers, C / "conformance.c", tmp_path / "conformance", windows=False)
    win = _build(fmi_headers, C / "conformance.c", tmp_path / "conformance.exe", windows=True)
    r_lin = subprocess.run([str(lin), tm / "binaries/linux64/testmodel.so", guid, (tm / "resources").as_uri()],
                           capture_output=True, text=True, timeout=120)
    r_win = wine([win, r"tm\binaries\win64\testmodel.dll", guid, "file:///Z:" + str(tm / "resources")],
                 cwd=tmp_path)
    for r, where in ((r_lin, "linux64"), (r_win, "win64 under wine")):
        assert r.returncode == 0, f"{where}: {r.stdout}{r.stderr}"
        f = _fields(r.stdout.strip().splitlines()[-1])
        assert f["failures"] == "0" and int(f["checks"]) >= 60, f"{where}: {r.stdout}"


def test_fmi3_event_mode_loop_under_wine_matches_linux_and_the_fmi2_feedthrough_loop(fmus, wine, fmi_headers,
                                                                                   tmp_path):
    """FMI 3.0, case 1 at h = 0.01 with Event Mode: a C importer against the FMI 3.0 headers
    on x86_64-linux and x86_64-windows (wine) gets the same |y - r|, and the FMI 2.0 C loop
    that reads u right after setting the controller's inputs (the feedthrough that FMI 3.0
    Event Mode makes legal) gets it too."""
    h3 = fmi_headers.parent.parent / "fmi-standard3" / "headers"
    lin = _build(h3, C / "loop3.c", tmp_path / "loop3", windows=False)
    win = _build(h3, C / "loop3.c", tmp_path / "loop3.exe", windows=True)
    dist3 = Path(fmus["plant"]).parent / "fmi3"
    plant, ctrl = _unpack(dist3 / "tora_plant.fmu", tmp_path / "plant"), _unpack(dist3 / "tora_ctrl.fmu", tmp_path / "ctrl")
    mp, mc = read_model_description(str(plant)), read_model_description(str(ctrl))
    vp = {v.name: v.valueReference for v in mp.modelVariables}
    vc = {v.name: v.valueReference for v in mc.modelVariables}
    vrs = [vp[n] for n in ("x1", "x2", "x3", "x4", "u")] + [vc[n] for n in ("x1", "x2", "x3", "x4", "u", "r")]
    loop = ["300", "0.01", *map(str, vrs)]
    r_lin = subprocess.run([str(lin), plant / "binaries/x86_64-linux/tora_plant.so", mp.instantiationToken,
                            ctrl / "binaries/x86_64-linux/tora_ctrl.so", mc.instantiationToken, *loop],
                           capture_output=True, text=True, timeout=300)
    assert r_lin.returncode == 0, r_lin.stderr
    r_win = wine([win, r"plant\binaries\x86_64-windows\tora_plant.dll", mp.instantiationToken,
                  r"ctrl\binaries\x86_64-windows\tora_ctrl.dll", mc.instantiationToken, *loop], cwd=tmp_path)
    assert r_win.returncode == 0, r_win.stdout + r_win.stderr
    a, b = _fields(r_lin.stdout), _fields(r_win.stdout)
    # The FMI 2.0 loop with the same feedthrough sequence, on the FMI 2.0 linux64 binaries.
    lin2 = _build(fmi_headers, C / "loop.c", tmp_path / "loop", windows=False)
    p2, c2 = _unpack(fmus["plant"], tmp_path / "plant2"), _unpack(fmus["ctrl"], tmp_path / "ctrl2")
    m2p, m2c = read_model_description(str(p2)), read_model_description(str(c2))
    v2p = {v.name: v.valueReference for v in m2p.modelVariables}
    v2c = {v.name: v.valueReference for v in m2c.modelVariables}
    vrs2 = [v2p[n] for n in ("x1", "x2", "x3", "x4", "u")] + [v2c[n] for n in ("x1", "x2", "x3", "x4", "u", "r")]
    r2 = subprocess.run([str(lin2), p2 / "binaries/linux64/tora_plant.so", m2p.guid,
                         c2 / "binaries/linux64/tora_ctrl.so", m2c.guid, (p2 / "resources").as_uri(), "300", "0.01",
                         *map(str, vrs2)], capture_output=True, text=True, timeout=300)
    assert r2.returncode == 0, r2.stderr
    c = _fields(r2.stdout)
    print(f"FMI 3.0 Event Mode, case 1, h = 0.01, t = 300: |y - r| x86_64-linux {a['err']}, "
          f"x86_64-windows under wine {b['err']}, FMI 2.0 feedthrough loop {c['err']}")
    assert float(a["t"]) == float(b["t"]) == pytest.approx(300.0)
    assert float(a["err"]) < 1e-4
    # Not bitwise across the two C runtimes' libm (1.1e-16 apart when measured): that much
    # room, no more (the error is y - r with |r| = 0.5, so 1.1e-16 is one ulp of y).
    assert abs(float(a["err"]) - float(b["err"])) <= 2 * math.ulp(0.5), (a, b)
    assert a["err"] == c["err"], (a, c)
    assert a["events"] == b["events"] == "30000"
    assert a["messages"] == b["messages"] == "0"
