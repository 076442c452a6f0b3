"""The closed loop through FMI 2.0 Model Exchange: both FMUs' states as one ODE, which
the importer integrates itself (scipy's DOP853). In Continuous-Time Mode the standard lets
the importer set the controller's inputs and read u at once (FMI 2.0 section 3.2.3), so the
feedthrough is used legally and the communication step h is only the output grid: the
error is the integrator's, not the coupling's.
"""

from __future__ import annotations

import shutil
import tempfile

import numpy as np
from ctypes import c_double
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Model
from tora import paths

paths.complete_venv("scipy")  # the demo's venv has no scipy
from scipy.integrate import solve_ivp  # noqa: E402

from tora.loop import C2P, P2C, SETTERS, CosimError, paper_case  # noqa: E402


class _Me:
    def __init__(self, path: str, label: str, params: dict):
        self.md = read_model_description(path)
        self.tmp = tempfile.mkdtemp(prefix=f"tora-me-{label}-")
        self.fmu = FMU2Model(guid=self.md.guid, unzipDirectory=extract(path, self.tmp),
                             modelIdentifier=self.md.modelExchange.modelIdentifier, instanceName=label)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        types = {v.name: v.type for v in self.md.modelVariables}
        for k, v in params.items():
            if k not in types or types[k] not in SETTERS["2.0"]:
                raise CosimError(f"{label}: no variable named {k!r} of a type this loop sets")
            _, method, conv = SETTERS["2.0"][types[k]]
            getattr(self.fmu, method)([self.vr[k]], [conv(v)])
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.fmu.newDiscreteStates()
        self.fmu.enterContinuousTimeMode()
        self.nx = self.md.numberOfContinuousStates
        self.buf = (c_double * self.nx)()
        self.fmu.getContinuousStates(self.buf, self.nx)

    def x(self):
        return np.array(self.buf[:])

    def set_x(self, x):
        self.buf[:] = list(x)
        self.fmu.setContinuousStates(self.buf, self.nx)

    def dx(self):
        d = (c_double * self.nx)()
        self.fmu.getDerivatives(d, self.nx)
        return np.array(d[:])

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.tmp, ignore_errors=True)


def run_loop(plant_fmu, ctrl_fmu, stop: float, step: float, case: int = 1, rtol: float = 1e-11):
    """{time, y, u}: the loop on the grid k * step, integrated as one ODE."""
    pp, cp = paper_case(case)
    p, c = _Me(str(plant_fmu), "plant", pp), _Me(str(ctrl_fmu), "ctrl", cp)
    try:
        p_y, c_x = p.fmu and [p.vr[o] for o, _ in P2C], [c.vr[i] for _, i in P2C]
        c_u, p_u = [c.vr[o] for o, _ in C2P], [p.vr[i] for _, i in C2P]
        y_vr = p.vr["y"]

        def couple(t, z):
            p.fmu.setTime(t)
            c.fmu.setTime(t)
            p.set_x(z[: p.nx])
            c.set_x(z[p.nx:])
            c.fmu.setReal(c_x, p.fmu.getReal(p_y))
            u = c.fmu.getReal(c_u)  # legal in Continuous-Time Mode
            p.fmu.setReal(p_u, u)
            return u

        def rhs(t, z):
            couple(t, z)
            return np.concatenate([p.dx(), c.dx()])

        n = int(round(stop / step))
        grid = np.arange(n + 1) * step
        z0 = np.concatenate([p.x(), c.x()])
        sol = solve_ivp(rhs, (0.0, stop), z0, method="DOP853", t_eval=grid, rtol=rtol, atol=rtol * 1e-2)
        ys, us = [], []
        for k, t in enumerate(sol.t):
            us.append(couple(t, sol.y[:, k])[0])
            ys.append(p.fmu.getReal([y_vr])[0])
        return {"time": sol.t, "y": np.array(ys), "u": np.array(us), "nfev": sol.nfev}
    finally:
        p.close()
        c.close()


def main():
    """Case 1 to t = 30 in Model Exchange: the tracking error and the evaluations it took."""
    r = run_loop(paths.PLANT, paths.CTRL, 30.0, 0.01)
    print(f"|y - r| at 30: {abs(r['y'][-1] - 0.5):.3e}, {r['nfev']} evaluations")


if __name__ == "__main__":
    main()
