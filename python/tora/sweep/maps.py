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


def write_maps(table, out_dir) -> list[Path]:
    with open(table, newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    written = []
    groups = sorted({(int(r["case"]), float(r["omega"])) for r in rows})
    for case, omega in groups:
        sel = [r for r in rows if int(r["case"]) == case and float(r["omega"]) == omega]
        rs = sorted({float(r["r"]) for r in sel})
        es = sorted({float(r["eps"]) for r in sel})
        for quantity, label, fname in (("t_settle", "settling time", "settling"), ("peak_abs_u", "peak |u|", "peak_u")):
            grid = np.full((len(es), len(rs)), np.nan)
            marks = []
            for r in sel:
                i, j = es.index(float(r["eps"])), rs.index(float(r["r"]))
                v = r[quantity]
                if r["status"] == "ok" or (quantity == "peak_abs_u" and r["status"] == "not_settled"):
                    grid[i, j] = float(v) if v not in ("", "nan") else np.nan
                if r["status"] in MARKS:
                    marks.append((j, i, MARKS[r["status"]][0]))
            fig, ax = plt.subplots(figsize=(1.0 + 0.7 * len(rs), 1.2 + 0.5 * len(es)))
            m = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis")
            fig.colorbar(m, ax=ax, label=label)
            for j, i, t in marks:
                ax.text(j, i, t, ha="center", va="center", color="red", fontsize=10, fontweight="bold")
            ax.set_xticks(range(len(rs)), [f"{v:g}" for v in rs], fontsize=7)
            ax.set_yticks(range(len(es)), [f"{v:g}" for v in es], fontsize=7)
            ax.set_xlabel("reference r")
            ax.set_ylabel("coupling eps")
            legend = ", ".join(f"{k}: {v}" for k, v in MARKS.values())
            ax.set_title(f"case {case}, omega = {omega:g}: {label}\n({legend})", fontsize=7)
            fig.tight_layout()
            path = Path(out_dir) / f"{fname}_case{case}_omega{omega:g}.png"
            fig.savefig(path, dpi=100)
            plt.close(fig)
            written.append(path)
    return written
