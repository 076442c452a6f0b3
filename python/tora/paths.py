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


def tool(name: str) -> Path:
    """A release binary of the workspace (cargo build --release)."""
    return RELEASE / name
