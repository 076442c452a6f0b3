"""Every .fmu carries a linux64 binary for glibc >= 2.17 and a win64 DLL, both lean, both
exporting only the fmi2* functions; every FMI 3.0 .fmu (dist/fmi3/) the same
as x86_64-linux and x86_64-windows, exporting only the 75 fmi3* functions. Read with
objdump, never loaded."""

import os
import re
import shutil
import subprocess
import zipfile
from pathlib import Path

import pytest
from fmpy import supported_platforms

ROOT = Path(__file__).resolve().parent.parent

# glibc's own libraries (and libgcc_s) are on every Linux; nothing else may be needed.
LINUX_ALLOWED = {"libc.so.6", "libm.so.6", "libpthread.so.0", "libdl.so.2", "librt.so.1",
                 "ld-linux-x86-64.so.2", "libgcc_s.so.1"}
# Windows system DLLs only: no libgcc_s, libwinpthread or libstdc++ from MinGW.
WINDOWS_ALLOWED = {"kernel32.dll", "msvcrt.dll", "ntdll.dll", "userenv.dll", "ws2_32.dll", "advapi32.dll",
                   "bcryptprimitives.dll", "api-ms-win-core-synch-l1-2-0.dll"}
# Stripped, without debug info: 0.7-0.9 MB (.so, .dylib), 1.6-2.2 MB (.dll, the FMI 3.0 ones
# the largest: they write their modelDescription.xml through the typed schema at
# instantiation, for the token). Debug info or an unstripped build is several times that;
# the sections are checked separately below.
MAX_BYTES = 5 * 1024 * 1024 // 2


def _tool(name):
    path = shutil.which(name)
    if not path:
        pytest.fail(f"{name} is missing (scripts/bootstrap.sh installs binutils and MinGW)")
    return path


# The platform folders of each FMI version, as (linux, windows), and its export count.
FOLDERS = {"fmi2": ("linux64", "win64", 44), "fmi3": ("x86_64-linux", "x86_64-windows", 75)}
LINUX = {f[0] for f in FOLDERS.values()}
WINDOWS = {f[1]: (v, f[2]) for v, f in FOLDERS.items()}


@pytest.fixture(scope="module")
def binaries(all_fmus, tmp_path_factory):
    """{(fmu name, platform folder): path of the extracted binary}, FMI 2.0 and 3.0"""
    out = {}
    for version in FOLDERS:
        for name, fmu in all_fmus.items():
            if version == "fmi3":
                fmu = str(ROOT / "dist" / "fmi3" / Path(fmu).relative_to(ROOT / "dist"))
            d = tmp_path_factory.mktemp(f"{version}-{name}")
            with zipfile.ZipFile(fmu) as z:
                z.extractall(d)
            lin, win, _ = FOLDERS[version]
            for plat, ext in ((lin, "so"), (win, "dll")):
                files = list((d / "binaries" / plat).glob(f"*.{ext}"))
                assert len(files) == 1, f"{fmu}: binaries/{plat}/*.{ext}: {files}"
                out[(name, plat)] = files[0]
    return out


def test_every_fmu_has_both_platforms_and_documents_them(fmus, all_fmus):
    for name, fmu in all_fmus.items():
        assert {"linux64", "win64"} <= set(supported_platforms(fmu)), name
        with zipfile.ZipFile(fmu) as z:
            doc = z.read("documentation/index.html").decode()
        assert "binaries/linux64" in doc and "glibc 2.17" in doc and "binaries/win64" in doc, name
    info = subprocess.run([str(ROOT / ".venv" / "bin" / "fmpy"), "info", fmus["plant"]],
                          capture_output=True, text=True, check=True).stdout
    assert re.search(r"Platforms\s+.*linux64.*win64|Platforms\s+.*win64.*linux64", info), info


def test_linux_binaries_need_glibc_2_17_at_most_and_only_system_libraries(binaries):
    objdump = _tool("objdump")
    for (name, plat), so in binaries.items():
        if plat not in LINUX:
            continue
        syms = subprocess.run([objdump, "-T", str(so)], capture_output=True, text=True, check=True).stdout
        versions = {tuple(int(p) for p in v.split(".")) for v in re.findall(r"GLIBC_(\d+(?:\.\d+)+)", syms)}
        assert versions, f"{so}: no GLIBC versions found"
        highest = max(versions)
        print(f"{so.name}: highest GLIBC symbol version {'.'.join(map(str, highest))}")
        assert highest <= (2, 17), f"{so.name} needs GLIBC_{'.'.join(map(str, highest))}"
        head = subprocess.run([objdump, "-p", str(so)], capture_output=True, text=True, check=True).stdout
        needed = set(re.findall(r"NEEDED\s+(\S+)", head))
        assert needed <= LINUX_ALLOWED, f"{so.name} needs {needed - LINUX_ALLOWED}"


def _pe(dll):
    text = subprocess.run([_tool("x86_64-w64-mingw32-objdump"), "-p", str(dll)],
                          capture_output=True, text=True, check=True).stdout
    imports = {m.lower() for m in re.findall(r"DLL Name: (\S+)", text)}
    table = text.split("[Ordinal/Name Pointer] Table", 1)[1]
    exports = re.findall(r"^\s*\[\s*\d+\]\s+(\S+)", table.split("\n\n", 1)[0], re.M)
    return imports, exports


def test_windows_dlls_export_only_their_fmi_version_and_import_only_system_dlls(binaries):
    for (name, plat), dll in binaries.items():
        if plat not in WINDOWS:
            continue
        version, n = WINDOWS[plat]
        imports, exports = _pe(dll)
        print(f"{plat}/{dll.name}: imports {sorted(imports)}; {len(exports)} exports")
        assert len(exports) == n and all(e.startswith(version) for e in exports), exports
        assert imports <= WINDOWS_ALLOWED, f"{dll.name} imports {imports - WINDOWS_ALLOWED}"


def test_binaries_are_lean_with_no_debug_info_or_build_paths(binaries):
    cargo_home = os.environ.get("CARGO_HOME", str(Path.home() / ".cargo"))
    for (name, plat), lib in binaries.items():
        size = lib.stat().st_size
        print(f"{lib.name}: {size / 1e6:.2f} MB")
        assert size <= MAX_BYTES, f"{lib.name}: {size} bytes"
        objdump = _tool("x86_64-w64-mingw32-objdump" if plat in WINDOWS else "objdump")
        sections = subprocess.run([objdump, "-h", str(lib)], capture_output=True, text=True, check=True).stdout
        assert ".debug" not in sections, f"{lib.name} has debug sections"
        data = lib.read_bytes()
        for path in (str(ROOT), cargo_home):
            assert path.encode() not in data, f"{lib.name} contains the build path {path}"
