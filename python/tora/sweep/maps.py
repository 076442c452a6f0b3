"""PNG maps of a sweep table, with refused, diverged, failed and unsettled cells marked:
settling time and peak |u| over r x eps, per case, omega and rig setting; and, where a
grid varies the rig, settling time over sample period x torque limit, per case, omega, r,
eps, anti-windup and noise."""

import csv
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

MARKS = {"design_refused": ("R", "design refused"), "diverged": ("X", "diverged"),
         "not_settled": ("-", "not settled"), "failed": ("F", "failed")}
# The coordinates of a row, and the rig's values of a table written before the rig existed.
COORDS = ("case", "omega", "r", "eps", "sample_period", "u_max", "anti_windup", "noise_sigma", "derivatives", "tolerance")
RIG_DEFAULTS = {"sample_period": "0.0", "u_max": "0.0", "anti_windup": "1", "noise_sigma": "0.0", "derivatives": "0", "tolerance": "0.0"}
# (x axis, y axis, labels, quantities, whether drawn when each axis has one value: the
# r x eps maps are, for the paper's controller).
MAPS = [
    ("r", "eps", "reference r", "coupling eps",
     (("t_settle", "settling time", "settling"), ("peak_abs_u", "peak |u|", "peak_u")), True),
    ("sample_period", "u_max", "sample period", "limit u_max on |v| (0: none)",
     (("t_settle", "settling time", "settling_rig"),), False),
]


def _float(v) -> float:
    try:
        return float(v)
    except (TypeError, ValueError):
        return float("nan")


def _name(fname, fixed: dict) -> str:
    """settling_case1_omega2.png for the paper's controller; the rig's values appended."""
    parts = [f"case{fixed['case']:g}", f"omega{fixed['omega']:g}"]
    parts += [f"{k}{fixed[k]:g}" for k in ("r", "eps") if k in fixed]
    parts += [f"{k}{fixed[k]:g}" for k in COORDS[4:] if k in fixed and f"{fixed[k]:g}" != f"{_float(RIG_DEFAULTS[k]):g}"]
    return f"{fname}_{'_'.join(parts)}.png"


def _draw(sel, key, xa, ya, xl, yl, quantity, label, title, path):
    xs = sorted({key[id(r)][xa] for r in sel})
    ys = sorted({key[id(r)][ya] for r in sel})
    grid = np.full((len(ys), len(xs)), np.nan)
    marks = []
    for r in sel:
        i, j = ys.index(key[id(r)][ya]), xs.index(key[id(r)][xa])
        if r["status"] == "ok" or (quantity == "peak_abs_u" and r["status"] == "not_settled"):
            grid[i, j] = _float(r[quantity])
        if r["status"] in MARKS:
            marks.append((j, i, MARKS[r["status"]][0]))
    fig, ax = plt.subplots(figsize=(1.0 + 0.7 * len(xs), 1.2 + 0.5 * len(ys)))
    finite = grid[np.isfinite(grid)]
    # With no finite cell (every point refused, say) the colour scale is arbitrary.
    lo, hi = (finite.min(), finite.max()) if finite.size else (0.0, 1.0)
    m = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis", vmin=lo, vmax=hi if hi > lo else lo + 1)
    fig.colorbar(m, ax=ax, label=label if finite.size else f"{label} (no value)")
    for j, i, t in marks:
        ax.text(j, i, t, ha="center", va="center", color="red", fontsize=10, fontweight="bold")
    ax.set_xticks(range(len(xs)), [f"{v:g}" for v in xs], fontsize=7)
    ax.set_yticks(range(len(ys)), [f"{v:g}" for v in ys], fontsize=7)
    ax.set_xlabel(xl)
    ax.set_ylabel(yl)
    legend = ", ".join(f"{k}: {v}" for k, v in MARKS.values())
    ax.set_title(f"{title}: {label}\n({legend})", fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def write_maps(table, out_dir) -> list[Path]:
    """The PNGs of the table, for any mix of statuses (cells without a value stay blank,
    with their status's mark)."""
    with open(table, newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    # A row whose coordinates do not read as numbers (a table written by hand or by an
    # older version, case "1.0" say) has no cell: it is left out rather than crash the map.
    key = {id(r): {k: _float(r.get(k) or RIG_DEFAULTS.get(k)) for k in COORDS} for r in rows}
    rows = [r for r in rows if all(np.isfinite(v) for v in key[id(r)].values())]
    written = []
    for xa, ya, xl, yl, quantities, always in MAPS:
        fixed_keys = [k for k in COORDS if k not in (xa, ya)]
        groups = {}
        for r in rows:
            groups.setdefault(tuple(key[id(r)][k] for k in fixed_keys), []).append(r)
        for g in sorted(groups):
            sel = groups[g]
            fixed = dict(zip(fixed_keys, g))
            paper = all(f"{fixed.get(k, 0.0):g}" == f"{_float(v):g}" for k, v in RIG_DEFAULTS.items() if k in fixed)
            n_x, n_y = len({key[id(r)][xa] for r in sel}), len({key[id(r)][ya] for r in sel})
            if not (always and paper) and (n_x < 2 and n_y < 2 if always else n_x < 2 or n_y < 2):
                continue
            title = ", ".join(f"{k} = {v:g}" for k, v in fixed.items() if k in ("case", "omega", "r", "eps")
                              or f"{v:g}" != f"{_float(RIG_DEFAULTS[k]):g}")
            for quantity, label, fname in quantities:
                path = Path(out_dir) / _name(fname, fixed if not always else
                                             {k: v for k, v in fixed.items() if k not in ("r", "eps")})
                _draw(sel, key, xa, ya, xl, yl, quantity, label, title, path)
                written.append(path)
    return written
