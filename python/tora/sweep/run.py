"""Run the points of a grid on Dask and keep the table on disk as points finish."""

import csv
import io
import math
import os
import subprocess
import sys
import time
from pathlib import Path

from .grid import POINT_FIELDS, POINT_TYPES, Point

from tora import paths
# What tora-batch writes per point (after the id), and the table: the point, then these.
RESULT_FIELDS = ["status", "t_settle", "peak_abs_u", "final_abs_err", "message"]
COLUMNS = [*POINT_FIELDS, "t_settle", "peak_abs_u", "final_abs_err", "status", "message"]
KEY_COLUMNS = POINT_FIELDS


def defaults():
    """The runner and the FMUs of this checkout (what a worker needs at the same paths)."""
    return {
        "runner": str(paths.tool("tora-batch")),
        "plant": str(paths.built(paths.PLANT)),
        "ctrl": str(paths.built(paths.CTRL)),
    }


def _line(i: int, p: Point) -> str:
    return " ".join([str(i), *(repr(getattr(p, f)) for f in POINT_FIELDS)])


def check_protocol(runner: str):
    """The runner's line protocol is this side's: `tora-batch --fields` against the fields."""
    p = subprocess.run([runner, "--fields"], capture_output=True, text=True)
    got = dict(ln.split(" ", 1) for ln in p.stdout.splitlines() if " " in ln)
    want = {"input": " ".join(["id", *POINT_FIELDS]), "output": " ".join(["id", *RESULT_FIELDS])}
    if p.returncode != 0 or got != want:
        raise RuntimeError(f"{runner} speaks another line protocol: {got or p.stderr.strip()}, not {want}")


def run_batch(lines: list[str], runner: str, plant: str, ctrl: str) -> list[list[str]]:
    """Run points with the native runner (one process for the batch); on a Dask worker.

    Returns [id, status, t_settle, peak_abs_u, final_abs_err, message] per point."""
    p = subprocess.run([runner, "--plant", plant, "--ctrl", ctrl], input="\n".join(lines) + "\n",
                       capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"{runner} failed ({p.returncode}): {p.stderr.strip()}")
    out = [ln.split("\t") for ln in p.stdout.splitlines() if ln]
    if len(out) != len(lines):
        raise RuntimeError(f"{runner} returned {len(out)} results for {len(lines)} points: {p.stderr.strip()}")
    return out


def _key_of_row(row: dict) -> tuple:
    return tuple(POINT_TYPES[k](row[k]) for k in KEY_COLUMNS)


def _row(p: Point, res: list[str]) -> list[str]:
    got = dict(zip(["id", *RESULT_FIELDS], res + [""] * (1 + len(RESULT_FIELDS))))
    return [repr(getattr(p, f)) for f in POINT_FIELDS] + [got[c] for c in COLUMNS[len(POINT_FIELDS):]]


def _read_done(path: Path) -> dict:
    done = {}
    if path.exists():
        text = path.read_text(encoding="utf-8")
        # Rows are written whole and flushed; a last line without its line end is torn.
        if text and not text.endswith("\n"):
            text = text[: text.rfind("\n") + 1]
        for row in csv.DictReader(io.StringIO(text, newline="")):
            if any(row.get(c) is None for c in COLUMNS):
                continue  # a short row: not a row of this table
            if row["status"] == "failed":
                continue  # the runner could not run the point: a rerun tries it again
            try:
                done[_key_of_row(row)] = [row[c] for c in COLUMNS]
            except ValueError:
                continue
    return done


class _Progress:
    def __init__(self, total, done, enabled):
        self.total, self.done, self.enabled = total, done, enabled
        self.t0 = self.last = time.time()
        self.start = done

    def add(self, n):
        self.done += n
        now = time.time()
        if self.enabled and (now - self.last > 1.0 or self.done == self.total):
            self.last = now
            rate = (self.done - self.start) / max(now - self.t0, 1e-9)
            eta = (self.total - self.done) / rate if rate > 0 else math.inf
            print(f"\rsweep: {self.done}/{self.total} points ({100 * self.done / self.total:5.1f} %), "
                  f"{rate:.1f} points/s, ETA {eta:.0f} s ", end="", file=sys.stderr, flush=True)


def sweep(points: list[Point], out_dir, workers=None, scheduler=None, runner=None, plant=None, ctrl=None,
          batch_size=None, progress=True) -> dict:
    """Run every point not yet in out_dir/sweep.csv; rewrite the table in grid order."""
    d = defaults()
    runner, plant, ctrl = runner or d["runner"], plant or d["plant"], ctrl or d["ctrl"]
    for what, p in (("the runner", runner), ("the plant FMU", plant), ("the controller FMU", ctrl)):
        if not Path(p).exists():
            raise FileNotFoundError(f"{what} {p} is missing: build it with `cargo build --release -p tora-cosim "
                                    f"--bin tora-batch` and `cargo xtask dist` (scripts/test.sh does)")
    check_protocol(runner)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    table = out / "sweep.csv"
    done = _read_done(table)
    todo = [(i, p) for i, p in enumerate(points) if p.key() not in done]
    t0 = time.time()
    stats = {"points": len(points), "computed": len(todo), "wall_time": 0.0, "workers": 0, "cluster_start": 0.0}
    if todo:
        paths.complete_venv("distributed")  # the demo's venv has no Dask
        from dask.distributed import Client, LocalCluster, as_completed

        cluster = None
        t_start = time.time()
        if scheduler:
            client = Client(scheduler)
        else:
            n = workers or os.cpu_count() or 1
            cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None)
            client = Client(cluster)
        try:
            nw = max(1, len(client.scheduler_info().get("workers", {})) or (workers or 1))
            stats["workers"] = nw
            stats["cluster_start"] = time.time() - t_start
            size = batch_size or max(1, min(64, math.ceil(len(todo) / (4 * nw))))
            batches = [todo[k:k + size] for k in range(0, len(todo), size)]
            futures = {}
            for b in batches:
                f = client.submit(run_batch, [_line(i, p) for i, p in b], runner, plant, ctrl, pure=False)
                futures[f] = b
            fresh = not table.exists() or table.stat().st_size == 0
            bar = _Progress(len(points), len(points) - len(todo), progress)
            with open(table, "a", newline="", encoding="utf-8") as f:
                w = csv.writer(f)
                if fresh:
                    w.writerow(COLUMNS)
                for fut in as_completed(futures):
                    b = futures[fut]
                    try:
                        results = fut.result()
                    except Exception as e:  # the runner could not run: every point a failed row
                        results = [[str(i), "failed", "", "nan", "nan", f"{e}"] for i, _ in b]
                    for (i, p), res in zip(b, results):
                        row = _row(p, res)
                        done[p.key()] = row
                        w.writerow(row)
                    f.flush()
                    bar.add(len(b))
            if progress:
                print(file=sys.stderr)
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    stats["wall_time"] = time.time() - t0
    # The final table: the grid's points in grid order (the same grid gives the same file).
    rows = [done[p.key()] for p in points]
    tmp = table.with_suffix(".part")
    with open(tmp, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        w.writerows(rows)
    os.replace(tmp, table)
    stats["rows"] = rows
    return stats
