"""PNG maps of a sweep table: settling time and peak |u| over r x eps, per case and omega,
with refused, diverged, failed and unsettled cells marked."""

import csv
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

MARKS = {"design_refused": ("R", "design refused"), "diverged": ("X", "diverged"),
         "not_settled": ("-", "not settled"), "failed": ("F", "failed")}


def _float(v) -> float:
    try:
        return float(v)
    except (TypeError, ValueError):
        return float("nan")


def write_maps(table, out_dir) -> list[Path]:
    """One PNG per (case, omega) and quantity, for any mix of statuses (cells without a
    value stay blank, with their status's mark)."""
    with open(table, newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    # A row whose coordinates do not read as numbers (a table written by hand or by an
    # older version, case "1.0" say) has no cell: it is left out rather than crash the map.
    key = {id(r): tuple(_float(r.get(k)) for k in ("case", "omega", "r", "eps")) for r in rows}
    rows = [r for r in rows if all(np.isfinite(v) for v in key[id(r)])]
    written = []
    groups = sorted({key[id(r)][:2] for r in rows})
    for case, omega in groups:
        sel = [r for r in rows if key[id(r)][:2] == (case, omega)]
        rs = sorted({key[id(r)][2] for r in sel})
        es = sorted({key[id(r)][3] for r in sel})
        for quantity, label, fname in (("t_settle", "settling time", "settling"), ("peak_abs_u", "peak |u|", "peak_u")):
            grid = np.full((len(es), len(rs)), np.nan)
            marks = []
            for r in sel:
                i, j = es.index(key[id(r)][3]), rs.index(key[id(r)][2])
                v = r[quantity]
                if r["status"] == "ok" or (quantity == "peak_abs_u" and r["status"] == "not_settled"):
                    grid[i, j] = _float(v)
                if r["status"] in MARKS:
                    marks.append((j, i, MARKS[r["status"]][0]))
            fig, ax = plt.subplots(figsize=(1.0 + 0.7 * len(rs), 1.2 + 0.5 * len(es)))
            finite = grid[np.isfinite(grid)]
            # With no finite cell (every point refused, say) the colour scale is arbitrary.
            lo, hi = (finite.min(), finite.max()) if finite.size else (0.0, 1.0)
            m = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis", vmin=lo, vmax=hi if hi > lo else lo + 1)
            fig.colorbar(m, ax=ax, label=label if finite.size else f"{label} (no value)")
            for j, i, t in marks:
                ax.text(j, i, t, ha="center", va="center", color="red", fontsize=10, fontweight="bold")
            ax.set_xticks(range(len(rs)), [f"{v:g}" for v in rs], fontsize=7)
            ax.set_yticks(range(len(es)), [f"{v:g}" for v in es], fontsize=7)
            ax.set_xlabel("reference r")
            ax.set_ylabel("coupling eps")
            legend = ", ".join(f"{k}: {v}" for k, v in MARKS.values())
            ax.set_title(f"case {case:g}, omega = {omega:g}: {label}\n({legend})", fontsize=7)
            fig.tight_layout()
            path = Path(out_dir) / f"{fname}_case{case:g}_omega{omega:g}.png"
            fig.savefig(path, dpi=100)
            plt.close(fig)
            written.append(path)
    return written
