"""A C program built against the standard's headers loads a built FMU with dlopen and
steps it; the FMU is unpacked into a path with spaces and non-ASCII characters."""

import math
import shutil
import subprocess
import zipfile
from pathlib import Path

import pytest
from fmpy import read_model_description

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def importer(tmp_path_factory, fmi_headers):
    cc = shutil.which("cc") or shutil.which("gcc")
    assert cc, "a C compiler is needed"
    exe = tmp_path_factory.mktemp("c") / "importer"
    subprocess.run([cc, "-std=c99", "-Wall", "-Werror", "-I", str(fmi_headers), "-I", str(ROOT / "include"),
                    str(ROOT / "tests" / "c" / "importer.c"), "-ldl", "-o", str(exe)], check=True)
    return exe


def test_c_importer_steps_the_plant(fmus, importer, tmp_path):
    d = tmp_path / "dir with spaces" / "résumé ünïcode"
    with zipfile.ZipFile(fmus["plant"]) as z:
        z.extractall(d)
    (d / "resources").mkdir(exist_ok=True)
    md = read_model_description(fmus["plant"])
    vr = {v.name: v.valueReference for v in md.modelVariables}
    p = subprocess.run([str(importer), str(d), "tora_plant", md.guid, str(vr["x1"]), str(vr["u"]),
                        "1000", "0.01"],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    fields = dict(kv.split("=") for kv in p.stdout.split())
    assert float(fields["t"]) == pytest.approx(10.0, abs=1e-12)
    assert math.isfinite(float(fields["value"])) and abs(float(fields["value"])) > 1e-4
    assert fields["nan_status"] == "2"  # fmi2Discard
    assert int(fields["messages"]) >= 1 and "u = NaN" in p.stderr
