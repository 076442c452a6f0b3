"""An independent reference solution of the paper's closed loop, written from the paper's
equations (Quan & Cai, Sections 2-4, with the readings of shared/paper/NOTES.md) in numpy
and integrated by scipy's DOP853 at a tight tolerance: the monolithic closed loop of the
plant (RTACmodel1-4 with the canonical exosystem, NOTES.md item 11) and the controller of
Theorem 5. It shares no code with the Rust models or the FMUs.

    python -m tora.reference [out.csv]   (default docs/reference/case1_ref.csv)
    python -m tora.reference --case 2 --a 0.5 --eps 0.3 --r -0.4 --stop 60 --every 1 out.csv

The committed CSV (case 1) is what tests compare the FMUs and the Rust math with
(tests/test_reference.py; tests/reference.rs); the other settings are computed by the
tests themselves (away from the paper's defaults: a != 1, two frequencies).
"""

import argparse
import csv
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from tora import paths

paths.complete_venv("scipy")  # the demo's venv has no scipy
from scipy.integrate import solve_ivp  # noqa: E402

from tora.paths import ROOT  # noqa: E402

# Vectors of Section 3.
B = np.array([0.0, 0.0, 0.0, 1.0])
C = np.array([0.0, 0.0, 1.0, 0.0])
D = np.array([0.0, 1.0, 0.0, 0.0])
A0 = np.array([[0.0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1], [0, 0, 0, 0]])


@dataclass
class Loop:
    """One closed loop: the plant's eps, the reference r, the filter a, the gains K, l1, l2,
    and the disturbance sum_i amps[i] sin(omegas[i] t) modelled exactly by the internal
    model. Defaults: Section 4, case 1."""

    eps: float = 0.2
    r: float = 0.5
    a: float = 1.0
    l1_gain: float = 10.0
    l2_gain: float = 10.0
    k: tuple = None
    omegas: tuple = (2.0,)
    amps: tuple = (0.02,)
    # Derived in __post_init__.
    n: int = field(init=False)

    def __post_init__(self):
        eps, a = self.eps, self.a
        self.K = np.array(self.k if self.k is not None else (0.0, -eps, -1.0, -2.0))
        m = len(self.omegas)
        # NOTES.md item 11: S = blockdiag(omega_i [[0, 1], [-1, 0]]), C_d = [1, 0, 1, 0, ...].
        self.S = np.zeros((2 * m, 2 * m))
        for i, w in enumerate(self.omegas):
            self.S[2 * i, 2 * i + 1] = w
            self.S[2 * i + 1, 2 * i] = -w
        self.C_D = np.tile([1.0, 0.0], m)
        self.w0 = np.zeros(2 * m)
        self.w0[1::2] = self.amps
        # NOTES.md item 10: b = 0.75 of the bound 2(1 - 2|r|/pi).
        self.b = 0.75 * 2.0 * (1.0 - 2.0 * abs(self.r) / math.pi)
        self.H = np.array([0.0, eps, 0.0, 1.0])
        self.A = A0 + np.outer(B, self.K) + eps * np.outer(D, C + a * B)
        # Proposition 1 with NOTES.md items 1 and 2.
        self.S_A = np.zeros((2 * m + 1, 2 * m + 1))
        self.S_A[1:, 1:] = self.S
        self.L1 = np.concatenate(([1.0], self.C_D))
        self.L2 = -(1 / a) * C - B - (1 / a) * self.H - self.K
        self.L3 = -(1 / a) * self.L1
        # State: plant x (4), exosystem w (2m), w hat (2m), x4 hat, xi (2m + 1), x_s hat (4).
        self.nw = 2 * m
        self.n = 4 + 2 * m + 2 * m + 1 + 2 * m + 1 + 4

    def gamma(self, x3):
        c = math.cos(x3)
        return self.eps * c / (1.0 - self.eps * self.eps * c * c)

    def phi2(self, y, ydot):
        """Row 2 of phi(y, ydot) (the other rows are 0)."""
        return self.eps * math.sin(y) - self.eps * (y + self.a * ydot)

    def split(self, z):
        """z = [w hat (2m), x4 hat, xi (2m + 1), x_s hat (4)] in its parts."""
        nw = self.nw
        return z[0:nw], z[nw], z[nw + 1:2 * nw + 2], z[2 * nw + 2:2 * nw + 6]

    def law(self, x, z):
        """u of eq. (RTACmodelcontroller) and its v_s at the measurement x and the
        controller state z."""
        eps, a, b, r = self.eps, self.a, self.b, self.r
        w_hat, _, xi, xs = self.split(z)
        g = self.gamma(x[2])
        f_d_hat = self.l1_gain * self.C_D @ w_hat
        x_p = x - xs  # Theorem 4
        v_p = self.L2 @ x_p + self.L3 @ xi  # eq. (controllerforpri)
        # Theorem 3, eq. (RTAC_controlforsecon), with psi dot per NOTES.md item 3.
        s1, s2, s3, s4 = xs
        y, ydot = x[2], x[3]
        f = -s1 + eps * math.sin(s3 + r) - eps * math.sin(r)
        psi = b * f / (1 + s2 * s2)
        s2dot = -s1 + eps * (s3 + a * s4) + self.phi2(y, ydot) - self.phi2(r, 0.0)
        psi_dot = (-2 * b * s2 * f * s2dot / (1 + s2 * s2) ** 2
                   + b * (-s2 + eps * math.cos(s3 + r) * s4) / (1 + s2 * s2))
        x3p = s3 + b * math.atan(s2)
        x4p = x3p + s4 + psi
        v_s = x3p - 2 * x4p - self.K @ xs - psi_dot
        u = self.K @ x + v_p + v_s + g * f_d_hat
        return u, v_s

    def dynamics(self, x, z, u, v_s):
        """The controller's state derivatives at the measurement x, fed the control u and
        v_s (those of law(x, z) in the continuous loop; the held ones between samples)."""
        w_hat, x4_hat, xi, xs = self.split(z)
        g = self.gamma(x[2])
        y, ydot = x[2], x[3]
        e_p = (C + self.a * B) @ (x - xs) - self.r
        # Theorem 1 (the observer sees the applied u, NOTES.md item 7).
        dw_hat = self.S @ w_hat + self.l1_gain * g * self.C_D * (x4_hat - x[3])
        dx4_hat = -self.l2_gain * (x4_hat - x[3]) - self.l1_gain * g * (self.C_D @ w_hat) + u
        dxi = self.S_A @ xi + self.L1 * e_p
        dxs = self.A @ xs + B * v_s
        dxs[1] += self.phi2(y, ydot) - self.phi2(self.r, 0.0)
        return dw_hat, dx4_hat, dxi, dxs

    def plant(self, x, w, u):
        """The paper's plant (RTACmodel1-4) and the exosystem: dx/dt, dw/dt."""
        f_d = self.C_D @ w
        dx = [x[1], -x[0] + self.eps * math.sin(x[2]) + f_d, x[3], u - self.gamma(x[2]) * f_d]
        return dx, self.S @ w

    def control(self, s):
        """u of eq. (RTACmodelcontroller) and the controller's state derivatives."""
        x, z = s[0:4], s[4 + self.nw:]
        u, v_s = self.law(x, z)
        return (u, *self.dynamics(x, z, u, v_s))

    def rhs(self, _t, s):
        x, w = s[0:4], s[4:4 + self.nw]
        u, dw_hat, dx4_hat, dxi, dxs = self.control(s)
        dx, dw = self.plant(x, w, u)
        return np.concatenate((dx, dw, dw_hat, [dx4_hat], dxi, dxs))

    def initial(self):
        """x(0) = 0, w(0) from the amplitudes, the controller's states 0 (NOTES.md item 5)."""
        s0 = np.zeros(self.n)
        s0[4:4 + self.nw] = self.w0
        return s0

    def solve(self, stop, every):
        """Rows [t, x1..x4, u] every `every` time units over [0, stop]."""
        ts = np.arange(0.0, stop + every / 2, every)
        sol = solve_ivp(self.rhs, (0.0, stop), self.initial(), method="DOP853", rtol=1e-12,
                        atol=1e-13, t_eval=ts)
        if not sol.success:
            raise RuntimeError(sol.message)
        return [[t, *sol.y[0:4, k], self.control(sol.y[:, k])[0]] for k, t in enumerate(sol.t)]


# The paper's case 1, for the tests that integrate it piece by piece (tests/test_rig.py).
CASE1 = Loop()
EPS, R, AMP = CASE1.eps, CASE1.r, CASE1.amps[0]
law, dynamics, plant = CASE1.law, CASE1.dynamics, CASE1.plant
STOP, EVERY = 300.0, 2.0

# Section 4: case 2 adds 0.02 sin 1.5t to the disturbance and the internal model.
CASES = {1: {}, 2: {"omegas": (2.0, 1.5), "amps": (0.02, 0.02)}}


def main(argv):
    ap = argparse.ArgumentParser(prog="python -m tora.reference", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out", nargs="?", type=Path,
                    default=ROOT / "docs" / "reference" / "case1_ref.csv")
    ap.add_argument("--case", type=int, choices=(1, 2), default=1)
    ap.add_argument("--a", type=float, default=1.0)
    ap.add_argument("--eps", type=float, default=0.2)
    ap.add_argument("--r", type=float, default=0.5)
    ap.add_argument("--stop", type=float, default=STOP)
    ap.add_argument("--every", type=float, default=EVERY)
    o = ap.parse_args(argv[1:])
    lp = Loop(eps=o.eps, r=o.r, a=o.a, **CASES[o.case])
    rows = lp.solve(o.stop, o.every)
    with open(o.out, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["time", "x1", "x2", "x3", "x4", "u"])
        for r in rows:
            w.writerow([f"{r[0]:g}"] + [f"{v:.12e}" for v in r[1:]])
    print(f"wrote {o.out}: {len(rows)} rows, |y - r| at t = {rows[-1][0]:g}: "
          f"{abs(rows[-1][3] - o.r):.3e}")


def cli():
    """The console script tora-reference."""
    main(sys.argv)


if __name__ == "__main__":
    main(sys.argv)
