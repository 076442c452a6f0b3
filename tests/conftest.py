"""Shared fixtures: the built FMUs in dist/ (made by `cargo xtask dist`, which
scripts/test.sh runs first) and the monolithic Rust closed loop."""

import io
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "python"))

DIST = ROOT / "dist"
PLANT = DIST / "tora_plant.fmu"
CTRL = DIST / "tora_ctrl.fmu"
TESTMODEL = DIST / "testmodel" / "fmi2_testmodel.fmu"
MONO = ROOT / "target" / "release" / "tora-closed-loop"


def _need(p: Path, how: str):
    if not p.exists():
        pytest.fail(f"{p} is missing: run {how} first (scripts/test.sh does)")


@pytest.fixture(scope="session")
def fmus():
    for p in (PLANT, CTRL, TESTMODEL):
        _need(p, "`cargo xtask dist`")
    return {"plant": str(PLANT), "ctrl": str(CTRL), "testmodel": str(TESTMODEL)}


@pytest.fixture(scope="session")
def mono():
    """mono(case, stop, dt) -> structured array of the monolithic closed loop."""
    _need(MONO, "`cargo build --release --bin tora-closed-loop`")

    def run(case, stop, dt):
        out = subprocess.run(
            [str(MONO), "--case", str(case), "--stop", str(stop), "--dt", str(dt)],
            capture_output=True, text=True, check=True,
        ).stdout
        return np.genfromtxt(io.StringIO(out), delimiter=",", names=True)

    return run


@pytest.fixture(scope="session")
def fmi_headers() -> Path:
    """The FMI 2.0 standard's C headers, as bundled by the fmi-sys crate."""
    meta = json.loads(subprocess.run(["cargo", "metadata", "--format-version", "1"], cwd=ROOT,
                                     capture_output=True, text=True, check=True).stdout)
    pkg = next(p for p in meta["packages"] if p["name"] == "fmi-sys")
    return Path(pkg["manifest_path"]).parent / "fmi-standard2" / "headers"
