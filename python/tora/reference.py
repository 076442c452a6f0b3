"""An independent reference solution of the paper's case 1, written from the paper's
equations (Quan & Cai, Sections 2-4, with the readings of shared/paper/NOTES.md) in numpy
and integrated by scipy's DOP853 at a tight tolerance: the monolithic closed loop of the
plant (RTACmodel1-4 with the exosystem) and the controller of Theorem 5. It shares no
code with the Rust models or the FMUs.

    python -m tora.reference [out.csv]   (default docs/reference/case1_ref.csv)

The committed CSV is what tests compare the FMUs and the Rust math with
(tests/test_reference.py; crates' tests read it too).
"""

import csv
import math
import sys
from pathlib import Path

import numpy as np
from tora import paths

paths.complete_venv("scipy")  # the demo's venv has no scipy
from scipy.integrate import solve_ivp  # noqa: E402

from tora.paths import ROOT
# Section 4, case 1.
EPS, R, A_FILT, L1_GAIN, L2_GAIN = 0.2, 0.5, 1.0, 10.0, 10.0
K = np.array([0.0, -EPS, -1.0, -2.0])
OMEGA, AMP = 2.0, 0.02
S = np.array([[0.0, OMEGA], [-OMEGA, 0.0]])
C_D = np.array([1.0, 0.0])
# NOTES.md item 10: b = 0.75 of the bound 2(1 - 2|r|/pi).
B_GAIN = 0.75 * 2.0 * (1.0 - 2.0 * abs(R) / math.pi)
# Vectors of Section 3.
B = np.array([0.0, 0.0, 0.0, 1.0])
C = np.array([0.0, 0.0, 1.0, 0.0])
D = np.array([0.0, 1.0, 0.0, 0.0])
H = np.array([0.0, EPS, 0.0, 1.0])
A0 = np.array([[0.0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1], [0, 0, 0, 0]])
A = A0 + np.outer(B, K) + EPS * np.outer(D, C + A_FILT * B)
# Proposition 1 with NOTES.md items 1 and 2.
S_A = np.zeros((3, 3))
S_A[1:, 1:] = S
L1 = np.concatenate(([1.0], C_D))
L2 = -(1 / A_FILT) * C - B - (1 / A_FILT) * H - K
L3 = -(1 / A_FILT) * L1
STOP, EVERY = 300.0, 2.0
# State: plant x (4), exosystem w (2), w hat (2), x4 hat, xi (3), x_s hat (4).
N = 16


def gamma(x3):
    c = math.cos(x3)
    return EPS * c / (1.0 - EPS * EPS * c * c)


def phi2(y, ydot):
    """Row 2 of phi(y, ydot) (the other rows are 0)."""
    return EPS * math.sin(y) - EPS * (y + A_FILT * ydot)


def law(x, z):
    """u of eq. (RTACmodelcontroller) and its v_s at the measurement x and the controller
    state z = [w hat (2), x4 hat, xi (3), x_s hat (4)]."""
    w_hat, xi, xs = z[0:2], z[3:6], z[6:10]
    g = gamma(x[2])
    f_d_hat = L1_GAIN * C_D @ w_hat
    x_p = x - xs  # Theorem 4
    v_p = L2 @ x_p + L3 @ xi  # eq. (controllerforpri)
    # Theorem 3, eq. (RTAC_controlforsecon), with psi dot per NOTES.md item 3.
    s1, s2, s3, s4 = xs
    y, ydot = x[2], x[3]
    f = -s1 + EPS * math.sin(s3 + R) - EPS * math.sin(R)
    psi = B_GAIN * f / (1 + s2 * s2)
    s2dot = -s1 + EPS * (s3 + A_FILT * s4) + phi2(y, ydot) - phi2(R, 0.0)
    psi_dot = (-2 * B_GAIN * s2 * f * s2dot / (1 + s2 * s2) ** 2
               + B_GAIN * (-s2 + EPS * math.cos(s3 + R) * s4) / (1 + s2 * s2))
    x3p = s3 + B_GAIN * math.atan(s2)
    x4p = x3p + s4 + psi
    v_s = x3p - 2 * x4p - K @ xs - psi_dot
    u = K @ x + v_p + v_s + g * f_d_hat
    return u, v_s


def dynamics(x, z, u, v_s):
    """The controller's state derivatives at the measurement x, fed the control u and v_s
    (those of law(x, z) in the continuous loop; the held ones between samples)."""
    w_hat, x4_hat, xi, xs = z[0:2], z[2], z[3:6], z[6:10]
    g = gamma(x[2])
    y, ydot = x[2], x[3]
    e_p = (C + A_FILT * B) @ (x - xs) - R
    # Theorem 1 (the observer sees the applied u, NOTES.md item 7).
    dw_hat = S @ w_hat + L1_GAIN * g * C_D * (x4_hat - x[3])
    dx4_hat = -L2_GAIN * (x4_hat - x[3]) - L1_GAIN * g * (C_D @ w_hat) + u
    dxi = S_A @ xi + L1 * e_p
    dxs = A @ xs + B * v_s
    dxs[1] += phi2(y, ydot) - phi2(R, 0.0)
    return dw_hat, dx4_hat, dxi, dxs


def control(s):
    """u of eq. (RTACmodelcontroller) and the controller's state derivatives."""
    x, z = s[0:4], s[6:16]
    u, v_s = law(x, z)
    return (u, *dynamics(x, z, u, v_s))


def plant(x, w, u):
    """The paper's plant (RTACmodel1-4) and the exosystem: dx/dt, dw/dt."""
    f_d = C_D @ w
    dx = [x[1], -x[0] + EPS * math.sin(x[2]) + f_d, x[3], u - gamma(x[2]) * f_d]
    return dx, S @ w


def rhs(_t, s):
    x, w = s[0:4], s[4:6]
    u, dw_hat, dx4_hat, dxi, dxs = control(s)
    dx, dw = plant(x, w, u)
    return np.concatenate((dx, dw, dw_hat, [dx4_hat], dxi, dxs))


def solve():
    s0 = np.zeros(N)
    s0[5] = AMP  # w(0) = [0, 0.02]
    ts = np.arange(0.0, STOP + EVERY / 2, EVERY)
    sol = solve_ivp(rhs, (0.0, STOP), s0, method="DOP853", rtol=1e-12, atol=1e-13, t_eval=ts)
    if not sol.success:
        raise RuntimeError(sol.message)
    rows = []
    for k, t in enumerate(sol.t):
        s = sol.y[:, k]
        rows.append([t, *s[0:4], control(s)[0]])
    return rows


def main(argv):
    out = Path(argv[1]) if len(argv) > 1 else ROOT / "docs" / "reference" / "case1_ref.csv"
    rows = solve()
    with open(out, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["time", "x1", "x2", "x3", "x4", "u"])
        for r in rows:
            w.writerow([f"{r[0]:g}"] + [f"{v:.12e}" for v in r[1:]])
    print(f"wrote {out}: {len(rows)} rows, |y - r| at t = {rows[-1][0]:g}: {abs(rows[-1][3] - R):.3e}")


if __name__ == "__main__":
    main(sys.argv)
