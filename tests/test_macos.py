"""The macOS binaries, checked for their structure only: nothing here runs Mach-O code (no
Mac in CI; README, Platforms, says so). Every FMI 3.0 .fmu has binaries/x86_64-darwin and
binaries/aarch64-darwin, every FMI 2.0 .fmu one universal binaries/darwin64 file of both
slices (FMI 2.0 names one macOS folder; importers on Apple silicon load from it). Each slice:
its architecture, only its FMI version's functions exported, libSystem its only dependency,
the install name @rpath/<id>.dylib, the minimum macOS (10.13 Intel, 11.0 Apple silicon),
and on Apple silicon a code signature (the system loads only signed arm64 code)."""

import os
import re
import shutil
import subprocess
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
EXPORTS = {"fmi2": 44, "fmi3": 75}
MIN_OS = {"x86_64": (10, 13), "arm64": (11, 0)}


def _tool(*names):
    for n in names:
        p = shutil.which(n)
        if p:
            return p
    pytest.fail(f"{names[0]} is missing: scripts/bootstrap.sh installs it (Debian: llvm)")


def _run(*args):
    return subprocess.run([*map(str, args)], capture_output=True, text=True, check=True).stdout


def _slice_facts(lib, arch):
    objdump = _tool("llvm-objdump", "llvm-objdump-14")
    heads = _run(objdump, "--macho", f"--arch={arch}", "--private-headers", lib)
    used = _run(objdump, "--macho", f"--arch={arch}", "--dylibs-used", lib).splitlines()[1:]
    names = [u.strip().split(" (")[0] for u in used]
    syms = _run(_tool("llvm-nm", "llvm-nm-14"), "-gU", f"--arch={arch}", lib)
    exported = sorted({ln.split()[2].lstrip("_") for ln in syms.splitlines() if len(ln.split()) == 3})
    if arch == "x86_64":
        m = re.search(r"cmd LC_VERSION_MIN_MACOSX\s+cmdsize \d+\s+version (\d+)\.(\d+)", heads)
    else:
        m = re.search(r"cmd LC_BUILD_VERSION\s+cmdsize \d+\s+platform macos\s+sdk \S+\s+minos (\d+)\.(\d+)", heads)
    assert m, f"{lib} ({arch}): no minimum macOS found"
    return {"install": names[0] if names else "", "deps": names[1:], "exports": exported,
            "min_os": (int(m.group(1)), int(m.group(2))), "signed": "LC_CODE_SIGNATURE" in heads}


def _check(lib, arch, version, ident):
    f = _slice_facts(lib, arch)
    assert f["install"] == f"@rpath/{ident}.dylib", (lib, arch, f["install"])
    assert f["deps"] == ["/usr/lib/libSystem.B.dylib"], (lib, arch, f["deps"])
    assert len(f["exports"]) == EXPORTS[version] and all(e.startswith(version) for e in f["exports"]), \
        (lib, arch, [e for e in f["exports"] if not e.startswith(version)][:5], len(f["exports"]))
    assert f["min_os"] == MIN_OS[arch], (lib, arch, f["min_os"])
    if arch == "arm64":
        assert f["signed"], f"{lib}: the arm64 slice carries no code signature"
    return f


def test_every_fmu_has_macos_binaries_of_both_architectures(all_fmus, tmp_path):
    lipo = _tool("llvm-lipo", "llvm-lipo-14")
    for ident, fmu in all_fmus.items():
        d2 = tmp_path / "2" / ident
        with zipfile.ZipFile(fmu) as z:
            z.extractall(d2)
        universal = d2 / "binaries" / "darwin64" / f"{ident}.dylib"
        archs = set(_run(lipo, "-archs", universal).split())
        assert archs == {"x86_64", "arm64"}, (universal, archs)
        for arch in archs:
            _check(universal, arch, "fmi2", ident)
        fmu3 = ROOT / "dist" / "fmi3" / Path(fmu).relative_to(ROOT / "dist")
        d3 = tmp_path / "3" / ident
        with zipfile.ZipFile(fmu3) as z:
            z.extractall(d3)
        for folder, arch in (("x86_64-darwin", "x86_64"), ("aarch64-darwin", "arm64")):
            lib = d3 / "binaries" / folder / f"{ident}.dylib"
            assert set(_run(lipo, "-archs", lib).split()) == {arch}, lib
            _check(lib, arch, "fmi3", ident)
            size = lib.stat().st_size
            assert size < 2 * 1024 * 1024, (lib, size)
            data = lib.read_bytes()
            for path in (str(ROOT), os.environ.get("CARGO_HOME", str(Path.home() / ".cargo"))):
                assert path.encode() not in data, f"{lib} contains the build path {path}"
            print(f"{ident} {folder}: {size / 1e6:.2f} MB")
        doc = (d2 / "documentation" / "index.html").read_text()
        assert "binaries/darwin64" in doc and "Apple silicon" in doc, ident
