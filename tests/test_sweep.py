"""Robustness maps: python -m tora.sweep on small grids, against the monolithic
Rust loop; an existing scheduler gives the LocalCluster table; a rerun computes only what
is missing; bad grids are refused before any work."""

import csv
import io
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
VENV_BIN = Path(sys.executable).parent
MONO = ROOT / "target" / "release" / "tora-closed-loop"

GRID = """
step = 0.01
settle_tol = 0.05
[[cases]]
case = 1
horizon = 20
r = [-0.5, 0.3]
eps = [0.2, 0.5]
omega = [2.0, 1.0]
[[cases]]
case = 2
horizon = 20
r = [0.4]
eps = [0.3]
[[cases]]
case = 1
horizon = 20
r = [1.56]
eps = [0.98]
"""


def sweep(grid_text, out, *extra):
    g = out.parent / f"{out.name}.toml"
    g.write_text(grid_text)
    return subprocess.run([sys.executable, "-m", "tora.sweep", "--grid", str(g), "--out", str(out), "--quiet", *extra],
                          capture_output=True, text=True, timeout=600, cwd=ROOT)


def rows(out):
    with open(out / "sweep.csv", newline="") as f:
        return list(csv.DictReader(f))


@pytest.fixture(scope="module")
def local(tmp_path_factory):
    out = tmp_path_factory.mktemp("sweep") / "local"
    r = sweep(GRID, out, "--workers", "2")
    assert r.returncode == 0, r.stdout + r.stderr
    return out


def test_points_agree_with_the_monolithic_loop(local):
    table = rows(local)
    assert [(int(t["case"]), float(t["r"]), float(t["eps"]), float(t["omega"])) for t in table] == [
        (1, r, e, w) for r in (-0.5, 0.3) for e in (0.2, 0.5) for w in (2.0, 1.0)] + [(2, 0.4, 0.3, 2.0),
                                                                                    (1, 1.56, 0.98, 2.0)]
    for t in table:
        if float(t["r"]) == 1.56:
            # Close to |r| = pi/2 with strong coupling the co-simulation at h = 0.01 leaves
            # (the monolithic loop stays bounded there: the coupling's instability, not the
            # design's): a row, not a crash.
            assert t["status"] == "diverged" and "diverged at t =" in t["message"], t
            continue
        if float(t["omega"]) == 1.0:
            # Remark 5: the design is refused, and the row says why.
            assert t["status"] == "design_refused" and "Remark 5" in t["message"], t
            continue
        assert t["status"] == "ok", t
        args = ["--case", t["case"], "--stop", "20", "--dt", "0.01", "--r", t["r"], "--eps", t["eps"], "--omega", t["omega"]]
        m = np.genfromtxt(io.StringIO(subprocess.run([str(MONO), *args], capture_output=True, text=True,
                                                     check=True).stdout), delimiter=",", names=True)
        err = np.abs(m["x3"] - float(t["r"]))
        bad = np.nonzero(err >= 0.05)[0]
        t_mono = m["time"][bad[-1] + 1] if len(bad) else 0.0
        # The co-simulation (inputs held over 0.01) differs from the monolithic loop by O(h).
        assert abs(float(t["t_settle"]) - t_mono) <= 0.05, (t, t_mono)
        assert abs(float(t["final_abs_err"]) - err[-1]) < 2e-3, (t, err[-1])
        # u is held over each step in the co-simulation: its peak differs by O(h) too.
        assert abs(float(t["peak_abs_u"]) - np.max(np.abs(m["u"]))) < 0.05 * np.max(np.abs(m["u"])), t
    assert sorted((local).glob("*.png")), "no maps written"


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_an_existing_scheduler_gives_the_same_table(local, tmp_path):
    port = _free_port()
    addr = f"tcp://127.0.0.1:{port}"
    procs = [subprocess.Popen([str(VENV_BIN / "dask"), "scheduler", "--host", "127.0.0.1", "--port", str(port),
                               "--no-dashboard"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    try:
        procs.append(subprocess.Popen([str(VENV_BIN / "dask"), "worker", addr, "--nworkers", "1", "--nthreads", "1",
                                       "--no-dashboard"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                      cwd=tmp_path))
        from dask.distributed import Client

        deadline = time.time() + 60
        while True:
            try:
                with Client(addr, timeout=5) as c:
                    c.wait_for_workers(1, timeout=60)
                break
            except OSError:
                if time.time() > deadline:
                    raise
                time.sleep(0.5)
        out = tmp_path / "remote"
        r = sweep(GRID, out, "--scheduler", addr)
        assert r.returncode == 0, r.stdout + r.stderr
        assert "on 1 workers" in r.stdout
        assert (out / "sweep.csv").read_text() == (local / "sweep.csv").read_text()
    finally:
        for p in reversed(procs):
            p.terminate()
            p.wait(timeout=30)


def test_a_rerun_computes_only_what_is_missing(local, tmp_path):
    out = tmp_path / "resume"
    out.mkdir()
    lines = (local / "sweep.csv").read_text().splitlines(keepends=True)
    # An interrupted run: two rows missing, the last one torn (cut inside its status).
    torn = lines[-1][: lines[-1].index(",diverged") + 5]
    (out / "sweep.csv").write_text("".join(lines[:3] + lines[5:-1]) + torn)
    r = sweep(GRID, out, "--workers", "1")
    assert r.returncode == 0, r.stdout + r.stderr
    assert "(3 computed" in r.stdout, r.stdout
    assert (out / "sweep.csv").read_text() == (local / "sweep.csv").read_text()
    r = sweep(GRID, out, "--workers", "1")
    assert "(0 computed" in r.stdout, r.stdout


@pytest.mark.parametrize("edit, message", [
    (lambda g: g + "\nworkers = 3\n", "unknown key"),
    (lambda g: g.replace("eps = [0.3]", "eps = []"), "cases[1].eps is empty"),
    (lambda g: g.replace("r = [0.4]", "r = [1.6]"), "|r| < pi/2"),
    (lambda g: g.replace("eps = [0.3]", "eps = [1.0]"), "open interval (0, 1)"),
    (lambda g: g.replace("step = 0.01", "step = 0"), "step = 0"),
    (lambda g: g.replace("horizon = 20\nr = [0.4]", "horizon = 20\nfoo = 1\nr = [0.4]"), "unknown key(s) ['foo']"),
    # Absurd grids are refused with the work they ask for.
    (lambda g: g.replace("horizon = 20\nr = [0.4]", "horizon = 1e11\nr = [0.4]"), "communication steps per point"),
    (lambda g: g.replace("horizon = 20\nr = [0.4]", "horizon = 1e300\nr = [0.4]"), "communication steps per point"),
    (lambda g: g.replace("step = 0.01", "step = 1e-300"), "communication steps per point"),
    (lambda g: g.replace("horizon = 20\nr = [0.4]\neps = [0.3]", "horizon = 1e6\nr = [-0.6, -0.5, -0.4, -0.3, -0.2, -0.1, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6]\n"
                         "eps = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]"), "communication steps in all"),
    # 1.0 == 1 in Python, but the runner reads an integer: refused up front.
    (lambda g: g.replace("case = 2", "case = 2.0"), "cases[1].case = 2.0: the paper's case 1 or 2, an integer"),
    # The rig's axes are checked too.
    (lambda g: g.replace("r = [0.4]", "r = [0.4]\nnoise_sigma = [0.001]"), "noise needs every sample_period > 0"),
    (lambda g: g.replace("r = [0.4]", "r = [0.4]\nsample_period = [-0.1]"), "cases[1].sample_period[0] = -0.1"),
    (lambda g: g.replace("r = [0.4]", "r = [0.4]\nanti_windup = 1"), "cases[1].anti_windup = 1: true, false"),
    # The coupling and the FMUs' tolerance.
    (lambda g: g.replace("step = 0.01", "step = 0.01\ncoupling = \"jacobi\""), "coupling = 'jacobi': one of ['derivatives', 'sequential']"),
    (lambda g: g.replace("step = 0.01", "step = 0.01\ntolerance = 1.5"), "tolerance = 1.5"),
])
def test_bad_grids_are_refused_before_any_work(tmp_path, edit, message):
    out = tmp_path / "bad"
    r = sweep(edit(GRID), out, "--workers", "1")
    assert r.returncode == 2, r.stdout + r.stderr
    assert message in r.stderr, r.stderr
    assert not (out / "sweep.csv").exists()


def test_a_rerun_retries_failed_points(local, tmp_path):
    """A row the runner could not compute (status failed) is computed again."""
    out = tmp_path / "retry"
    out.mkdir()
    lines = (local / "sweep.csv").read_text().splitlines(keepends=True)
    head, first = lines[0], lines[1].split(",")
    status_at = head.strip().split(",").index("status")
    first[status_at] = "failed"
    (out / "sweep.csv").write_text(head + ",".join(first) + "".join(lines[2:]))
    r = sweep(GRID, out, "--workers", "1")
    assert r.returncode == 0, r.stdout + r.stderr
    assert "(1 computed" in r.stdout, r.stdout
    assert (out / "sweep.csv").read_text() == (local / "sweep.csv").read_text()


def test_the_maps_are_drawn_for_any_mix_of_statuses(tmp_path, monkeypatch):
    """Every status, a group with no value at all, and a row whose coordinates
    do not read (a case "1.0" of an older table): maps, not a ValueError. README: the cells
    are marked R (design refused), X (diverged), F (failed) and - (not settled), an ok cell
    is not (the marks drawn are recorded from matplotlib's Axes.text)."""
    import matplotlib.axes
    from tora.sweep.maps import write_maps

    drawn = []
    text = matplotlib.axes.Axes.text

    def record(self, x, y, s, *a, **k):
        drawn.append((self.get_title(), x, y, s))
        return text(self, x, y, s, *a, **k)

    monkeypatch.setattr(matplotlib.axes.Axes, "text", record)
    from tora.sweep.run import COLUMNS

    table = tmp_path / "sweep.csv"
    base = ["case", "r", "eps", "omega", "horizon", "step", "settle_tol", "t_settle", "peak_abs_u",
            "final_abs_err", "status", "message"]
    with open(table, "w", newline="") as f:
        w = csv.DictWriter(f, COLUMNS, restval="")
        w.writeheader()

        def row(*vals):
            w.writerow(dict(zip(base, vals)))

        row("1", "0.1", "0.2", "2.0", "10.0", "0.01", "0.05", "3.5", "0.4", "0.001", "ok", "")
        for k, st in enumerate(["not_settled", "design_refused", "diverged", "failed"]):
            row("1", f"0.{k + 2}", "0.2", "2.0", "10.0", "0.01", "0.05", "", "nan", "nan", st, "why")
        row("2", "0.1", "0.2", "2.0", "10.0", "0.01", "0.05", "", "nan", "nan", "failed", "why")
        row("x", "", "", "", "", "", "", "", "", "", "failed", "why")
    written = write_maps(table, tmp_path)
    assert sorted(p.name for p in written) == ["peak_u_case1_omega2.png", "peak_u_case2_omega2.png",
                                               "settling_case1_omega2.png", "settling_case2_omega2.png"]
    assert all(p.stat().st_size > 0 for p in written)
    # The marks are drawn before the title is set: the first 4 + 4 are case 1's settling and
    # peak maps, at r = 0.2 .. 0.5 (columns 1..4); r = 0.1 (column 0, ok) has none.
    marks = [(x, y, t) for _, x, y, t in drawn]
    assert marks[:4] == [(1, 0, "-"), (2, 0, "R"), (3, 0, "X"), (4, 0, "F")], drawn
    assert marks[4:8] == marks[:4], drawn
    assert all(x != 0 or t == "F" for x, _, t in marks), drawn


def test_the_derivatives_coupling_agrees_with_the_monolithic_loop_more_closely(tmp_path):
    """coupling = "derivatives" passes the FMUs' input derivatives both ways: the settling time
    and the final error of a point agree with the monolithic loop at a step 5 x coarser, closer
    than the sequential coupling at the fine step (an order more accurate per step)."""
    grid = ("step = {step}\nsettle_tol = 0.05\ncoupling = \"{c}\"\n{tol}[[cases]]\ncase = 1\nhorizon = 20\n"
            "r = [0.3]\neps = [0.2]\n")
    args = ["--case", "1", "--stop", "20", "--dt", "0.01", "--r", "0.3", "--eps", "0.2", "--omega", "2.0"]
    m = np.genfromtxt(io.StringIO(subprocess.run([str(MONO), *args], capture_output=True, text=True,
                                                 check=True).stdout), delimiter=",", names=True)
    err = np.abs(m["x3"] - 0.3)
    bad = np.nonzero(err >= 0.05)[0]
    t_mono = m["time"][bad[-1] + 1]
    got = {}
    for name, step, c, tol in [("seq", 0.01, "sequential", ""), ("der", 0.05, "derivatives", ""),
                               ("der_tol", 0.05, "derivatives", "tolerance = 1e-6\n")]:
        out = tmp_path / name
        r = sweep(grid.format(step=step, c=c, tol=tol), out, "--workers", "1")
        assert r.returncode == 0, r.stdout + r.stderr
        [row] = rows(out)
        assert row["status"] == "ok" and row["derivatives"] == str(int(c == "derivatives")), row
        got[name] = (abs(float(row["t_settle"]) - t_mono), abs(float(row["final_abs_err"]) - err[-1]))
    # t_settle is on the point's own grid (0.05): within one coarse step of the monolithic one.
    assert got["der"][0] <= 0.05 and got["der_tol"][0] <= 0.05, got
    assert got["der"][1] < got["seq"][1] and got["der"][1] < 2e-4, got
    assert abs(got["der_tol"][1] - got["der"][1]) < 1e-5, got


@pytest.mark.parametrize("grid", sorted((ROOT / "examples").glob("*.toml")), ids=lambda p: p.name)
def test_the_example_grids_pass_the_check(grid):
    """Every grid README names is valid (the check runs before any work)."""
    from tora.sweep.grid import parse_grid
    points = parse_grid(grid.read_text())
    assert points, grid
    if grid.name == "grid_10k.toml":
        assert len(points) == 10_000
        assert {(p.derivatives, p.tolerance) for p in points} == {(0, 1e-6)}
