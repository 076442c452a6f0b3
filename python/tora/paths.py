"""Where this checkout keeps what the Python side uses: one definition of every default path."""

from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
DIST = ROOT / "dist"
RELEASE = ROOT / "target" / "release"
MODEL_DESCRIPTIONS = ROOT / "modelDescription"
# The closed loop's connections and cases, as the Rust side declares them (a Rust test
# keeps the committed copy current).
SYSTEM_JSON = MODEL_DESCRIPTIONS / "tora_loop.json"


def fmu(identifier: str) -> Path:
    """The FMU `cargo xtask dist` writes for a model identifier (the loop's FMUs)."""
    return DIST / f"{identifier}.fmu"


PLANT = fmu("tora_plant")
CTRL = fmu("tora_ctrl")


def built(path) -> Path:
    """`path`, packaged on first use when it is one of this checkout's dist/ FMUs and missing
    (`cargo xtask dist --quick`, with `--fmi3` under dist/fmi3/), so that every command works
    right after ./scripts/demo.sh, which packages only the FMI 2.0 FMUs."""
    path = Path(path)
    if path.exists() or path.suffix != ".fmu" or path.resolve().parent not in (DIST, DIST / "fmi3"):
        return path
    args = ["cargo", "xtask", "dist", "--quick"] + (["--fmi3"] if path.resolve().parent == DIST / "fmi3" else [])
    _cargo(f"packaging {path.name}", args)
    return path


def _cargo(what: str, args: list) -> None:
    """Run a cargo command on first use, saying so on stderr, in the demo's profile."""
    import subprocess
    import sys

    print(f"{what} ({' '.join(args)}) ...", file=sys.stderr, flush=True)
    subprocess.run(args, cwd=ROOT, check=True, env=_build_env())


def _build_env() -> dict:
    """The environment of a build on first use: the demo's profile (scripts/demo-profile.env),
    so that it reuses what ./scripts/demo.sh built instead of building everything again."""
    import os

    env = dict(os.environ)
    for line in (ROOT / "scripts" / "demo-profile.env").read_text().splitlines():
        if line and not line.startswith("#") and "=" in line:
            k, v = line.split("=", 1)
            env.setdefault(k, v)
    return env


# The package (and its flags) that builds each release tool the Python side runs. The root
# package's tool needs no C header: without its default feature "header" (cbindgen).
TOOL_PACKAGE = {"tora-batch": ["-p", "tora-cosim"], "tora-cosim": ["-p", "tora-cosim"],
                "tora-linearize": ["-p", "tora-cosim"], "work-precision": ["-p", "tora-cosim"],
                "tora-closed-loop": ["-p", "tora-fmu", "--no-default-features"]}


def tool(name: str, build: bool = True, fresh: bool = False) -> Path:
    """A release binary of the workspace; built on first use (cargo build --release) when
    missing, so every command works right after ./scripts/demo.sh; with `fresh`, built
    whenever its sources changed (cargo's own check)."""
    exe = RELEASE / name
    if build and (fresh or not exe.exists()) and name in TOOL_PACKAGE:
        _cargo(f"building {name}", ["cargo", "build", "--release", "--quiet", *TOOL_PACKAGE[name], "--bin", name])
    return exe


def complete_venv(module: str) -> None:
    """Make `module` importable: ./scripts/demo.sh installs only its own subset of the pins
    (python/requirements-demo.txt), so a command that needs more (scipy, Dask) completes this
    checkout's venv from python/requirements.txt on first use, as the release tools are
    built on first use. Another interpreter is left alone: the ImportError says what to do."""
    import importlib
    import importlib.util
    import sys

    if importlib.util.find_spec(module) is not None:
        return
    venv = ROOT / ".venv"
    if Path(sys.prefix).resolve() != venv.resolve():
        raise ImportError(f"{module} is missing: pip install -r {ROOT / 'python' / 'requirements.txt'}")
    import shutil
    import subprocess

    req = ROOT / "python" / "requirements.txt"
    print(f"{module} is not in the demo's venv: completing .venv from {req} ...", file=sys.stderr, flush=True)
    subprocess.run([sys.executable, "-m", "pip", "install", "-q", "--disable-pip-version-check", "-r", str(req)],
                   check=True)
    shutil.copyfile(req, venv / ".requirements")
    importlib.invalidate_caches()
