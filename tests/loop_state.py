"""The paper's closed loop on fmpy's FMU2Slave, stepped by hand, for the FMU-state tests
(tests/test_fmu_state.py). Run as a script it is the second process of the two-process
restore: fresh instances with default parameters, deserialized states, the rest of the run.

usage: python tests/loop_state.py <plant.fmu> <ctrl.fmu> <plant blob> <ctrl blob> <t1> <steps> <h> <out.npy>
"""

import sys
from pathlib import Path

import numpy as np

from tora.cosim import C2P, P2C, Slave


def open_loop(plant_fmu, ctrl_fmu, plant_sets=None, init=True):
    p, c = Slave("plant", plant_fmu).open(), Slave("ctrl", ctrl_fmu).open()
    for name, value in (plant_sets or {}).items():
        p.set(name, value)
    if init:
        for s in (p, c):
            s.fmu.setupExperiment(startTime=0.0)
            s.fmu.enterInitializationMode()
            s.fmu.exitInitializationMode()
    return p, c


def steps(p, c, t0, n, h):
    """n sequential Gauss-Seidel steps from t0 (per FMU: set inputs, step, get outputs; the
    calling sequence FMI 2.0 allows); y and u after each, as float64 (compared bitwise)."""
    px, cx = p.refs([o for o, _ in P2C]), c.refs([i for _, i in P2C])
    pu, cu, py = p.refs([i for _, i in C2P]), c.refs([o for o, _ in C2P]), p.refs(["y"])
    out = np.empty((n, 2))
    u = c.fmu.getReal(cu)
    for k in range(n):
        t = t0 + k * h
        p.fmu.setReal(pu, u)
        p.fmu.doStep(t, h)
        c.fmu.setReal(cx, p.fmu.getReal(px))
        c.fmu.doStep(t, h)
        u = c.fmu.getReal(cu)
        out[k] = (p.fmu.getReal(py)[0], u[0])
    return out


if __name__ == "__main__":
    plant_fmu, ctrl_fmu, pblob, cblob, t1, n, h, out = sys.argv[1:]
    p, c = open_loop(plant_fmu, ctrl_fmu, init=False)
    for s, blob in ((p, pblob), (c, cblob)):
        state = s.fmu.deSerializeFMUstate(Path(blob).read_bytes())
        s.fmu.setFMUstate(state)
        s.fmu.freeFMUstate(state)
    np.save(out, steps(p, c, float(t1), int(n), float(h)))
    print(f"bias={p.fmu.getReal(p.refs(['bias']))[0]!r}")
