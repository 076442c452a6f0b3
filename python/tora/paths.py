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
    import subprocess
    import sys

    args = ["cargo", "xtask", "dist", "--quick"] + (["--fmi3"] if path.resolve().parent == DIST / "fmi3" else [])
    print(f"packaging {path.name} ({' '.join(args)}) ...", file=sys.stderr, flush=True)
    subprocess.run(args, cwd=ROOT, check=True, env=_build_env())
    return path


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


# The package that builds each release tool the Python side runs.
TOOL_PACKAGE = {"tora-batch": "tora-cosim", "tora-cosim": "tora-cosim", "tora-linearize": "tora-cosim",
                "tora-closed-loop": "tora-fmu"}


def tool(name: str, build: bool = True) -> Path:
    """A release binary of the workspace; built on first use (cargo build --release) when
    missing, so every command works right after ./scripts/demo.sh."""
    exe = RELEASE / name
    if build and not exe.exists() and name in TOOL_PACKAGE:
        import subprocess
        import sys

        print(f"building {name} (cargo build --release -p {TOOL_PACKAGE[name]} --bin {name}) ...", file=sys.stderr,
              flush=True)
        subprocess.run(["cargo", "build", "--release", "--quiet", "-p", TOOL_PACKAGE[name], "--bin", name],
                       cwd=ROOT, check=True, env=_build_env())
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
