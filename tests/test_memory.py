"""Instantiate / initialize / step / free cycles under valgrind: no leak, no invalid access.
The CI-sized run here does 150 cycles per FMU; README shows the 10,000-cycle command."""

import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
CYCLES = ROOT / "target" / "release" / "fmi2-cycles"


def test_cycles_under_valgrind_leak_nothing(all_fmus, any_fmu):
    assert shutil.which("valgrind"), "valgrind is needed (scripts/bootstrap.sh installs it)"
    assert CYCLES.exists(), "build it: cargo build --release -p fmi2-host --bin fmi2-cycles"
    p = subprocess.run(
        ["valgrind", "--leak-check=full", "--errors-for-leak-kinds=definite,indirect", "--error-exitcode=9",
         str(CYCLES), any_fmu, "150", "10"],
        capture_output=True, text=True,
    )
    assert p.returncode == 0, p.stderr[-3000:]
    assert "150 cycles of 10 steps done" in p.stdout
    assert "ERROR SUMMARY: 0 errors" in p.stderr, p.stderr[-3000:]


def test_fmi3_loop_under_valgrind_leaks_nothing(fmus, fmi_headers, tmp_path):
    """The FMI 3.0 FMUs through the C importer (tests/c/loop3.c: instantiate, Event Mode
    round trips, steps, free) under valgrind: no leak, no invalid access."""
    import zipfile

    from fmpy import read_model_description

    assert shutil.which("valgrind"), "valgrind is needed (scripts/bootstrap.sh installs it)"
    cc = shutil.which("cc") or shutil.which("gcc")
    exe = tmp_path / "loop3"
    subprocess.run([cc, "-std=c99", "-O1", "-g", "-I", str(fmi_headers.parent.parent / "fmi-standard3" / "headers"),
                    str(ROOT / "tests" / "c" / "loop3.c"), "-ldl", "-lm", "-o", str(exe)], check=True)
    args, vrs = [], {}
    for role in ("plant", "ctrl"):
        fmu = ROOT / "dist" / "fmi3" / f"tora_{role}.fmu"
        with zipfile.ZipFile(fmu) as z:
            z.extractall(tmp_path / role)
        md = read_model_description(str(fmu))
        vrs[role] = {v.name: v.valueReference for v in md.modelVariables}
        args += [str(tmp_path / role / "binaries" / "x86_64-linux" / f"tora_{role}.so"), md.instantiationToken]
    loop = [str(vrs["plant"][n]) for n in ("x1", "x2", "x3", "x4", "u")] + \
           [str(vrs["ctrl"][n]) for n in ("x1", "x2", "x3", "x4", "u", "r")]
    p = subprocess.run(["valgrind", "--leak-check=full", "--errors-for-leak-kinds=definite,indirect",
                        "--error-exitcode=9", str(exe), *args, "0.5", "0.01", *loop],
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr[-3000:]
    assert "events=50" in p.stdout
    assert "ERROR SUMMARY: 0 errors" in p.stderr, p.stderr[-3000:]
