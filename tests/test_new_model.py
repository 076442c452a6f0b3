"""A new model touches one crate: in a scratch clone of the repository, `cargo xtask
new-model` scaffolds a model crate, `cargo xtask dist` packages it and every FMU-wide check
picks it up, and git status shows nothing changed outside the new crate but what the tools
write themselves (the Cargo.lock entry, the packager's generated copies of its XML)."""

import os
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
NEW = "scratch-model"
NEW_ID = NEW.replace("-", "_")

# The parametrized FMU-wide checks (tests that take `any_fmu`) and the ones that loop over
# every FMU; each must run on the new FMU.
PER_FMU = ["test_fmpy_validate_reports_no_problems", "test_zip_is_deterministic_and_clean",
           "test_the_binary_exports_only_fmi2_functions", "test_simulate_with_defaults",
           "test_cycles_under_valgrind_leak_nothing"]
LOOPING = ["test_every_fmu_has_both_platforms_and_documents_them",
           "test_linux_binaries_need_glibc_2_17_at_most_and_only_system_libraries",
           "test_windows_dlls_export_only_their_fmi_version_and_import_only_system_dlls",
           "test_binaries_are_lean_with_no_debug_info_or_build_paths"]


def run(cmd, cwd, **kw):
    p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, **kw)
    assert p.returncode == 0, f"{cmd}: {p.stdout[-3000:]}\n{p.stderr[-3000:]}"
    return p.stdout


def test_a_scaffolded_model_crate_is_packaged_and_checked_with_no_other_edit(tmp_path):
    repo = tmp_path / "repo"
    run(["git", "clone", "-q", "--local", str(ROOT), str(repo)], ROOT)
    # The build cache is shared (the scratch crates build at their own paths beside it).
    (repo / "target").symlink_to(ROOT / "target")
    (repo / ".venv").symlink_to(ROOT / ".venv")

    env = dict(os.environ, PATH=f"{ROOT / '.venv' / 'bin'}{os.pathsep}{os.environ['PATH']}")
    run(["cargo", "xtask", "new-model", NEW, "--dist-dir", "scratch"], repo, env=env)
    out = run(["cargo", "xtask", "dist"], repo, env=env)
    fmu = repo / "dist" / "scratch" / f"{NEW_ID}.fmu"
    assert f"wrote {fmu}" in out, out

    status = run(["git", "status", "--porcelain", "--untracked-files=normal"], repo).splitlines()
    assert sorted(status) == sorted([" M Cargo.lock", f"?? crates/models/{NEW}/", f"?? modelDescription/{NEW_ID}.xml",
                                     f"?? modelDescription/fmi3/{NEW_ID}.xml"]), status

    tests = [str(repo / "tests" / t) for t in
             ("test_validate.py", "test_platforms.py", "test_fmpy_simulate.py", "test_memory.py")]
    p = subprocess.run([sys.executable, "-m", "pytest", "-v", "-p", "no:cacheprovider", *tests,
                        "-k", " or ".join(PER_FMU + LOOPING)],
                       cwd=repo, capture_output=True, text=True, env=env)
    assert p.returncode == 0, p.stdout[-5000:]
    for t in PER_FMU:
        assert re.search(rf"::{t}\[{NEW_ID}\] PASSED", p.stdout), (t, p.stdout[-3000:])
    for t in LOOPING:
        assert re.search(rf"::{t} PASSED", p.stdout), (t, p.stdout[-3000:])
    # The looping checks iterate the discovered FMUs: the new one is among them.
    found = run([sys.executable, "-c", "import conftest; print(sorted(conftest.FMUS))"], repo / "tests")
    assert NEW_ID in found, found
