"""tora-linearize (README, "Linearisation"): its output for case 2 checked with numpy,
independently of the tool's own linear algebra: the CSVs equal the JSON; the closed loop
rebuilt here from the plant's and the controller's A, B, C, D (u fed back, y = x3) equals the
tool's loop; its eigenvalues (numpy) are the ones listed, the slowest at README's
-0.008376 (the design's max Re eig(A_a) of case 2); the steady-state gain r -> y is 1; and
--help prints the usage and exits 0."""

import json
import subprocess
from pathlib import Path

import numpy as np
import pytest

from tora import paths

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def lin(tmp_path_factory):
    out = tmp_path_factory.mktemp("lin") / "lin"
    tool = paths.tool("tora-linearize")
    r = subprocess.run([str(tool), "--case", "2", "--out", str(out)], capture_output=True, text=True,
                       timeout=600, cwd=ROOT)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "slowest closed-loop mode: max Re = -0.008376" in r.stdout, r.stdout
    return out, json.loads(Path(f"{out}.json").read_text())


def test_the_csvs_are_the_json_and_the_shapes_agree(lin):
    out, d = lin
    assert d["case"] == 2 and d["r"] == 0.5
    for part in ("plant", "ctrl", "loop"):
        p = d[part]
        n, m, q = len(p["states"]), len(p["inputs"]), len(p["outputs"])
        for name, shape in (("A", (n, n)), ("B", (n, m)), ("C", (q, n)), ("D", (q, m))):
            j = np.array(p[name], dtype=float).reshape(shape)
            c = np.loadtxt(f"{out}_{part}_{name}.csv", delimiter=",", ndmin=2).reshape(shape)
            assert np.array_equal(j, c), (part, name)


def test_the_loop_is_the_feedback_of_the_two_and_its_modes_are_listed(lin):
    _, d = lin
    P, K, L = d["plant"], d["ctrl"], d["loop"]
    Ap, Bp, Cp = np.array(P["A"]), np.array(P["B"]), np.array(P["C"])
    Ac, Bc, Cc, Dc = np.array(K["A"]), np.array(K["B"]), np.array(K["C"]), np.array(K["D"])
    # The loop keeps the plant's x1..x4 (the exosystem is off) and the controller's active
    # states; pick them by name.
    ps = [P["states"].index(s.removeprefix("plant.")) for s in L["states"] if s.startswith("plant.")]
    cs = [K["states"].index(s.removeprefix("ctrl.")) for s in L["states"] if s.startswith("ctrl.")]
    assert len(ps) + len(cs) == len(L["states"]) and ps == [0, 1, 2, 3]
    iu, yx = P["inputs"].index("u"), [P["outputs"].index(f"x{k}") for k in range(1, 5)]
    ku, kx, kr = K["outputs"].index("u"), [K["inputs"].index(f"x{k}") for k in range(1, 5)], K["inputs"].index("r")
    Ap, Bu, Cx = Ap[np.ix_(ps, ps)], Bp[ps, iu][:, None], Cp[np.ix_(yx, ps)]
    Ac, Bx, Br = Ac[np.ix_(cs, cs)], Bc[np.ix_(cs, kx)], Bc[cs, kr][:, None]
    Cu, Dux, Dur = Cc[ku, cs][None, :], Dc[ku, kx][None, :], Dc[ku, kr]
    # u = Cu xc + Dux (Cx xp) + Dur r; the plant's x outputs have no feedthrough from u.
    assert np.all(np.array(P["D"])[np.ix_(yx, [iu])] == 0)
    A_cl = np.block([[Ap + Bu @ Dux @ Cx, Bu @ Cu], [Bx @ Cx, Ac]])
    B_cl = np.vstack([Bu * Dur, Br])
    assert np.allclose(A_cl, np.array(L["A"]), rtol=1e-12, atol=1e-12)
    assert np.allclose(B_cl, np.array(L["B"]), rtol=1e-12, atol=1e-12)
    ev = np.linalg.eigvals(A_cl)
    listed = np.array([complex(re, im) for re, im in L["eigenvalues"]])
    # -1 is a triple eigenvalue (a defective cluster: rounding splits it by ~eps^(1/3) =
    # 1e-5 in either computation); count it, and match every other mode to 1e-8.
    near = lambda v: np.abs(v + 1.0) < 1e-3
    assert near(ev).sum() == near(listed).sum() == 3
    key = lambda z: (round(z.real, 6), round(z.imag, 6))
    assert np.allclose(sorted(ev[~near(ev)], key=key), sorted(listed[~near(listed)], key=key), atol=1e-8)
    assert abs(ev.real.max() - (-0.008376)) < 5e-7, ev.real.max()
    # Integral action: the steady-state gain from r to y (= x3) is 1.
    C_y, D_y = np.array(L["C"]), np.array(L["D"])
    gain = (D_y - C_y @ np.linalg.solve(A_cl, B_cl)).item()
    assert abs(gain - 1.0) < 1e-9, gain


def test_help_prints_the_usage():
    r = subprocess.run([str(paths.tool("tora-linearize")), "--help"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and "usage" in (r.stdout + r.stderr).lower(), r.stdout + r.stderr
