"""The native closed loop against a pinned baseline commit, in the same run:
10^6 communication steps of paper case 1 (h = 0.01) through tora-cosim and the two FMUs,
each side built from its own tree the same way (cargo build --release: the runner and the
FMU cdylibs, packaged with that tree's committed modelDescription.xml), run alternately on
one core; the best of each side's runs, and the instructions per step under callgrind
(deterministic where the clock of a shared machine is not).

    python -m tora.tools.loop_vs_baseline [--base 941af5b] [--runs 10] [--stop 10000] [--calls 2]

Then the per-call paths (fmi2SetReal + fmi2GetReal per step, fmi2GetDirectionalDerivative,
the FMU state) by one harness, crates/tools/tora-cosim/benches/loop.rs, on each side's FMUs.

The baseline tree comes from `git archive` (the repository is not touched) and is built
once into target/baseline-<commit>/.
"""

import argparse
import re
import shutil
import statistics
import subprocess
import sys
import tarfile
import tempfile
import zipfile
from pathlib import Path

from tora.paths import ROOT  # noqa: E402
MODELS = ("tora_plant", "tora_ctrl")


def build(tree: Path, target: Path, out: Path) -> Path:
    """Build tree's runner and FMUs into `target`; the FMUs packaged into `out`. The runner."""
    env = {**_env(), "CARGO_TARGET_DIR": str(target)}
    for what in (["-p", "tora-cosim", "--bin", "tora-cosim"], ["-p", "tora-plant-fmu", "-p", "tora-ctrl-fmu", "--lib"]):
        subprocess.run(["cargo", "build", "--release", "--quiet", *what], cwd=tree, check=True, env=env)
    out.mkdir(parents=True, exist_ok=True)
    for m in MODELS:
        with zipfile.ZipFile(out / f"{m}.fmu", "w", zipfile.ZIP_DEFLATED) as z:
            z.write(tree / "modelDescription" / f"{m}.xml", "modelDescription.xml")
            z.write(target / "release" / f"lib{m}.so", f"binaries/linux64/{m}.so")
    return target / "release" / "tora-cosim"


def _env():
    import os

    return dict(os.environ)


def baseline(commit: str) -> tuple[Path, Path]:
    base = ROOT / "target" / f"baseline-{commit}"
    tree = base / "src"
    if not (tree / "Cargo.toml").exists():
        shutil.rmtree(tree, ignore_errors=True)
        tree.mkdir(parents=True)
        with tempfile.TemporaryFile() as f:
            subprocess.run(["git", "archive", commit], cwd=ROOT, stdout=f, check=True)
            f.seek(0)
            with tarfile.open(fileobj=f) as t:
                t.extractall(tree, filter="data")
    runner = build(tree, base / "target", base / "fmus")
    return runner, base / "fmus"


def run(runner: Path, fmus: Path, stop: float) -> float:
    cmd = [str(runner), "--plant", str(fmus / "tora_plant.fmu"), "--ctrl", str(fmus / "tora_ctrl.fmu"),
           "--stop", str(stop), "--step", "0.01"]
    if shutil.which("taskset"):
        cmd = ["taskset", "-c", "0", *cmd]
    p = subprocess.run(cmd, capture_output=True, text=True, check=True)
    m = re.search(r"in ([0-9.]+) s", p.stdout + p.stderr)
    if not m:
        raise RuntimeError(f"no time in the output of {runner}: {p.stdout}{p.stderr}")
    return float(m.group(1))


def valgrind_per_step(runner: Path, fmus: Path, tool: list, pattern: str) -> float | None:
    """A valgrind count (the first group of `pattern` in its report) per communication
    step: the difference of a 200- and a 100-time-unit run over 10^4 steps, so that
    unpacking and loading the FMUs cancel. None without valgrind."""
    if not shutil.which("valgrind"):
        return None
    counts = []
    for stop in (100.0, 200.0):
        cmd = ["valgrind", *tool, str(runner), "--plant", str(fmus / "tora_plant.fmu"),
               "--ctrl", str(fmus / "tora_ctrl.fmu"), "--stop", str(stop), "--step", "0.01"]
        p = subprocess.run(cmd, capture_output=True, text=True, check=True)
        m = re.search(pattern, p.stderr)
        if not m:
            raise RuntimeError(f"no {pattern!r} in valgrind's report: {p.stderr[-500:]}")
        counts.append(int(m.group(1).replace(",", "")))
    return (counts[1] - counts[0]) / 10000


def instructions_per_step(runner: Path, fmus: Path) -> float | None:
    """Instructions per communication step under callgrind (deterministic, unlike a clock on
    a shared machine)."""
    return valgrind_per_step(runner, fmus, ["--tool=callgrind", "--callgrind-out-file=/dev/null"],
                             r"refs:\s+([0-9,]+)")


def cache_misses_per_step(runner: Path, fmus: Path) -> float | None:
    """First-level instruction-cache misses per communication step under cachegrind's
    cache model: the loop steps two FMUs, each with its own copy of the layer and the
    integrator, and a hot path that no longer fits the cache costs time that instruction
    counts do not show."""
    return valgrind_per_step(runner, fmus, ["--tool=cachegrind", "--cache-sim=yes", "--cachegrind-out-file=/dev/null"],
                             r"I1\s+misses:\s+([0-9,]+)")


CALLS = "set_get_per_step|directional_derivative|fmu_state"


def calls_ns(fmus: Path) -> dict:
    """The per-call benches of crates/tools/tora-cosim/benches/loop.rs (one harness, this tree's)
    on the FMUs in `fmus`: ns per call by bench name."""
    env = {**_env(), "TORA_DIST": str(fmus)}
    p = subprocess.run(["cargo", "bench", "--quiet", "-p", "tora-cosim", "--bench", "loop", "--",
                        "--warm-up-time", "1", "--measurement-time", "3", CALLS],
                       cwd=ROOT, env=env, capture_output=True, text=True, check=True)
    return {m.group(1): float(m.group(2)) for m in re.finditer(r"^RATIO (.+?) = ([0-9.]+) ns", p.stdout, re.M)}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--base", default="941af5b")
    ap.add_argument("--runs", type=int, default=10)
    ap.add_argument("--stop", type=float, default=10000.0)
    ap.add_argument("--calls", type=int, default=2,
                    help="rounds of the per-call benches (set/get, directional derivative, FMU state) on both sides' FMUs; 0: none")
    a = ap.parse_args(argv)
    print(f"building the baseline {a.base} and this tree (cargo build --release) ...", flush=True)
    base_runner, base_fmus = baseline(a.base)
    here = ROOT / "target" / "baseline-here"
    here_runner = build(ROOT, ROOT / "target", here / "fmus")
    times = {"base": [], "here": []}
    for _ in range(a.runs):
        times["base"].append(run(base_runner, base_fmus, a.stop))
        times["here"].append(run(here_runner, here / "fmus", a.stop))
    b, h = min(times["base"]), min(times["here"])
    mb_, mh_ = statistics.median(times["base"]), statistics.median(times["here"])
    n = int(round(a.stop / 0.01))
    print(f"{n} steps: {a.base} {b:.3f} s (runs {times['base']}), this tree {h:.3f} s (runs {times['here']})")
    print(f"RATIO native loop, this tree / {a.base}: {h / b:.3f} (best runs), {mh_ / mb_:.3f} (medians)")
    ib, ih = instructions_per_step(base_runner, base_fmus), instructions_per_step(here_runner, here / "fmus")
    if ib and ih:
        print(f"instructions per closed-loop step (callgrind): {a.base} {ib:.0f}, this tree {ih:.0f}")
        print(f"RATIO instructions per step, this tree / {a.base}: {ih / ib:.3f}")
    mb, mh = cache_misses_per_step(base_runner, base_fmus), cache_misses_per_step(here_runner, here / "fmus")
    if mb is not None and mh is not None:
        print(f"I1 cache misses per closed-loop step (cachegrind): {a.base} {mb:.0f}, this tree {mh:.0f}")
    # The per-call paths, one harness (this tree's bench) driving each side's FMUs, alternately;
    # the best of the rounds per bench.
    best = {"base": {}, "here": {}}
    for _ in range(a.calls):
        for side, fmus in (("base", base_fmus), ("here", here / "fmus")):
            for k, v in calls_ns(fmus).items():
                best[side][k] = min(v, best[side].get(k, v))
    for k in sorted(best["here"]):
        if k in best["base"]:
            print(f"RATIO {k}, this tree / {a.base}: {best['here'][k] / best['base'][k]:.3f}"
                  f" ({best['here'][k]:.1f} ns vs {best['base'][k]:.1f} ns)")
        else:
            print(f"{k}: this tree {best['here'][k]:.1f} ns ({a.base} has no such bench result)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
