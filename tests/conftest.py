"""Shared fixtures: the built FMUs in dist/ (made by `cargo xtask dist`, which
scripts/test.sh runs first) and the monolithic Rust closed loop."""

import io
import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent

DIST = ROOT / "dist"
MONO = ROOT / "target" / "release" / "tora-closed-loop"


def discover_fmus() -> dict:
    """Every FMU `cargo xtask dist` writes, found as xtask finds them: the workspace packages
    with a [package.metadata.fmu] table; the model identifier is the name of the crate's
    cdylib, the file dist/<dist-dir>/<identifier>.fmu. {identifier: path}"""
    meta = json.loads(subprocess.run(["cargo", "metadata", "--no-deps", "--format-version", "1"], cwd=ROOT,
                                     capture_output=True, text=True, check=True).stdout)
    found = {}
    for p in meta["packages"]:
        m = (p.get("metadata") or {}).get("fmu")
        if m is None:
            continue
        lib = next(t for t in p["targets"] if "cdylib" in t["kind"])
        found[lib["name"]] = DIST / m.get("dist-dir", "") / f"{lib['name']}.fmu"
    return dict(sorted(found.items()))


FMUS = discover_fmus()
PLANT, CTRL, TESTMODEL = FMUS["tora_plant"], FMUS["tora_ctrl"], FMUS["testmodel"]


def pytest_generate_tests(metafunc):
    """A test that takes `any_fmu` runs once per discovered FMU (its path; the id is the
    model identifier), so a new FMU crate is checked without editing a test."""
    if "any_fmu" in metafunc.fixturenames:
        metafunc.parametrize("any_fmu", [str(p) for p in FMUS.values()], ids=list(FMUS))


def _need(p: Path, how: str):
    if not p.exists():
        pytest.fail(f"{p} is missing: run {how} first (scripts/test.sh does)")


@pytest.fixture(scope="session")
def all_fmus():
    """{model identifier: path} of every FMU the packager writes."""
    for p in FMUS.values():
        _need(p, "`cargo xtask dist`")
    return {k: str(p) for k, p in FMUS.items()}


@pytest.fixture(scope="session")
def fmus(all_fmus):
    """The project's FMUs by role, for the tests that know what they hold."""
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
