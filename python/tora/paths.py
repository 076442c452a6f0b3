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
    subprocess.run(args, cwd=ROOT, check=True)
    return path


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
                       cwd=ROOT, check=True)
    return exe
