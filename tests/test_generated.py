"""The committed copies of the generated modelDescription.xml files (modelDescription/, FMI
3.0 under fmi3/) are what the variable tables generate. `cargo xtask dist` (run by
scripts/test.sh before pytest) rewrites a stale copy, so the check is that git sees no
change there: every model found as the packager finds it, a new one included."""

import subprocess
import zipfile

import pytest
from conftest import DIST, FMUS, ROOT


def _git(*args):
    return subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True)


def test_the_packager_left_the_committed_model_descriptions_as_committed(all_fmus):
    if _git("rev-parse", "--is-inside-work-tree").returncode != 0:
        pytest.skip("not a git checkout: nothing committed to compare with")
    changed = _git("status", "--porcelain", "--untracked-files=all", "--", "modelDescription").stdout
    assert changed == "", (
        "cargo xtask dist rewrote these generated copies (a variable table changed): review "
        f"and commit them\n{changed}")


@pytest.mark.parametrize("version", ["2.0", "3.0"])
def test_each_packaged_description_is_its_committed_copy(all_fmus, version):
    """Byte for byte, the XML inside every FMU of both versions is the committed copy."""
    for ident, fmu in FMUS.items():
        if version == "3.0":
            fmu = DIST / "fmi3" / fmu.relative_to(DIST)
        copy = ROOT / "modelDescription" / ("fmi3" if version == "3.0" else "") / f"{ident}.xml"
        with zipfile.ZipFile(fmu) as z:
            xml = z.read("modelDescription.xml").decode()
        assert f'fmiVersion="{version}"' in xml, (ident, version)
        assert copy.read_text() == xml, f"{copy} differs from the one in {fmu}"
