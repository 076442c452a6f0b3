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
