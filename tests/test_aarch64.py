"""The aarch64-linux binaries of the FMI 3.0 FMUs (dist/fmi3/*.fmu, binaries/aarch64-linux)
for real, under qemu-user: a C importer cross-compiled for aarch64 runs the paper's case 1
closed loop (Event Mode, h = 0.01, to t = 300) and must get the x86_64-linux result; and
each binary's structure: AArch64, only the fmi3* functions exported, glibc 2.17 at most,
only glibc's libraries needed. FMI 2.0 has no ARM Linux folder an importer looks in (fmpy
and the FMI Library load binaries/linux64 on any 64-bit Linux), so the FMI 2.0 FMUs carry
none (README, Platforms)."""

import os
import re
import shutil
import struct
import subprocess
import zipfile
from pathlib import Path

import pytest
from fmpy import read_model_description

ROOT = Path(__file__).resolve().parent.parent
C = ROOT / "tests" / "c"
CROSS = "aarch64-linux-gnu-gcc"
SYSROOT = "/usr/aarch64-linux-gnu"
ALLOWED = {"libc.so.6", "libm.so.6", "libpthread.so.0", "libdl.so.2", "librt.so.1", "libgcc_s.so.1",
           "ld-linux-aarch64.so.1"}


def _need(tool):
    path = shutil.which(tool)
    if not path:
        pytest.fail(f"{tool} is missing: scripts/test.sh installs it (Debian: qemu-user, gcc-aarch64-linux-gnu)")
    return path


def _fmi3_headers(fmi_headers):
    return fmi_headers.parent.parent / "fmi-standard3" / "headers"


def _unpack(fmu, d):
    with zipfile.ZipFile(fmu) as z:
        z.extractall(d)
    return d


def _fields(out):
    return dict(kv.split("=") for kv in out.split())


def _ulps(a: float, b: float) -> int:
    ia, ib = (struct.unpack("<q", struct.pack("<d", x))[0] for x in (a, b))
    return abs(ia - ib)


def test_paper_case_1_under_qemu_matches_x86_64_linux(fmus, fmi_headers, tmp_path):
    cross, qemu = _need(CROSS), _need("qemu-aarch64")
    h3 = _fmi3_headers(fmi_headers)
    host = shutil.which("cc") or shutil.which("gcc")
    for cc, out in ((host, tmp_path / "loop3"), (cross, tmp_path / "loop3-aarch64")):
        subprocess.run([cc, "-std=c99", "-O2", "-Wall", "-Werror", "-I", str(h3), str(C / "loop3.c"), "-ldl", "-lm",
                        "-o", str(out)], check=True)
    dist3 = Path(fmus["plant"]).parent / "fmi3"
    plant, ctrl = _unpack(dist3 / "tora_plant.fmu", tmp_path / "plant"), _unpack(dist3 / "tora_ctrl.fmu", tmp_path / "ctrl")
    mp, mc = read_model_description(str(plant)), read_model_description(str(ctrl))
    vp = {v.name: v.valueReference for v in mp.modelVariables}
    vc = {v.name: v.valueReference for v in mc.modelVariables}
    vrs = [vp[n] for n in ("x1", "x2", "x3", "x4", "u")] + [vc[n] for n in ("x1", "x2", "x3", "x4", "u", "r")]
    loop = ["300", "0.01", *map(str, vrs)]

    def run(prefix, exe, folder):
        r = subprocess.run([*prefix, str(exe), plant / f"binaries/{folder}/tora_plant.so", mp.instantiationToken,
                            ctrl / f"binaries/{folder}/tora_ctrl.so", mc.instantiationToken, *loop],
                           capture_output=True, text=True, timeout=600)
        assert r.returncode == 0, r.stdout + r.stderr
        return _fields(r.stdout)

    a = run([], tmp_path / "loop3", "x86_64-linux")
    b = run([qemu, "-L", SYSROOT], tmp_path / "loop3-aarch64", "aarch64-linux")
    ulps = _ulps(float(a["y"]), float(b["y"]))
    print(f"FMI 3.0 Event Mode, case 1, h = 0.01, t = 300: y x86_64-linux {a['y']}, aarch64-linux under qemu "
          f"{b['y']} ({ulps} ulp apart), |y - r| {a['err']}")
    assert float(a["t"]) == float(b["t"]) == pytest.approx(300.0)
    assert float(a["err"]) < 1e-4
    # The same Rust code and the same pure-Rust trigonometry (src/trig.rs) on both: bitwise.
    assert a["y"] == b["y"], (a, b)
    assert a["events"] == b["events"]


def test_every_fmi3_fmu_has_a_lean_aarch64_binary_exporting_only_fmi3(all_fmus, tmp_path):
    readelf = _need("readelf")
    checked = 0
    for name, fmu in all_fmus.items():
        fmu3 = ROOT / "dist" / "fmi3" / Path(fmu).relative_to(ROOT / "dist")
        d = _unpack(fmu3, tmp_path / name)
        files = list((d / "binaries" / "aarch64-linux").glob("*.so"))
        assert [f.name for f in files] == [f"{name}.so"], (fmu3, files)
        so = files[0]
        header = subprocess.run([readelf, "-h", so], capture_output=True, text=True, check=True).stdout
        assert re.search(r"Machine:\s+AArch64", header), header
        dynamic = subprocess.run([readelf, "-d", so], capture_output=True, text=True, check=True).stdout
        needed = set(re.findall(r"Shared library: \[([^\]]+)\]", dynamic))
        assert needed <= ALLOWED, (name, needed - ALLOWED)
        syms = subprocess.run([readelf, "--dyn-syms", "-W", so], capture_output=True, text=True, check=True).stdout
        exported = sorted({m.group(1) for m in re.finditer(r"\s(?:FUNC|OBJECT)\s+GLOBAL\s+DEFAULT\s+\d+\s+(\S+)", syms)})
        assert exported and all(s.startswith("fmi3") for s in exported), (name, [s for s in exported if not s.startswith("fmi3")])
        assert len(exported) == 75, (name, len(exported))
        glibc = [tuple(map(int, v.split("."))) for v in re.findall(r"GLIBC_([0-9.]+)", syms)]
        assert glibc and max(glibc) <= (2, 17), (name, max(glibc))
        sections = subprocess.run([readelf, "-S", "-W", so], capture_output=True, text=True, check=True).stdout
        assert ".debug_info" not in sections, name
        assert so.stat().st_size < 2 * 1024 * 1024, (name, so.stat().st_size)
        data = so.read_bytes()
        for path in (str(ROOT), os.environ.get("CARGO_HOME", str(Path.home() / ".cargo"))):
            assert path.encode() not in data, f"{so} contains the build path {path}"
        doc = (d / "documentation" / "index.html").read_text()
        assert "binaries/aarch64-linux" in doc and "64-bit ARM Linux" in doc, name
        print(f"{name}: aarch64-linux {so.stat().st_size / 1e6:.2f} MB, needs {sorted(needed)}, "
              f"GLIBC_{'.'.join(map(str, max(glibc)))} at most")
        checked += 1
    assert checked == len(all_fmus)
