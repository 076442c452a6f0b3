"""A small co-simulation master for the TORA plant and controller FMUs, on fmpy's FMU2Slave.

Every order it offers by default is one FMI 2.0 allows (section 4.2.4: no fmi2GetXXX after
fmi2SetXXX without an fmi2DoStep in between, in slaveInitialized):

- "sequential" (the default, Gauss-Seidel as the standard allows it): per FMU set its
  inputs, step, read its outputs, the plant first, then the controller with the plant's new
  outputs; the controller's u read after its step is consistent with them. The first u is
  computed in Initialization Mode, where reading after setting is allowed.
- "jacobi": every output read first, then every input set, then both step (u lags a step).
- "feedthrough": read the plant's outputs, set the controller's inputs and read u at once,
  then step both. It uses the controller's direct feedthrough, which FMI 2.0 Co-Simulation
  forbids (the FMUs tolerate it); what FMI 2.0 Model Exchange (python -m tora.me_loop) and
  FMI 3.0 Event Mode (--fmi 3) give legally. Kept as a named option for comparison.

Used by scripts/demo.sh and the pytest suite; also a command-line tool:

    python -m tora.cosim --case 1 --stop 300 --step 0.01 --out results/case1.csv
"""

from __future__ import annotations

import argparse
import csv
import sys
import time
from ctypes import byref
from dataclasses import dataclass

import numpy as np

from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE

from tora import paths

# What both masters share lives in tora.loop; these names are kept importable from here.
from tora.loop import (  # noqa: F401
    C2P, P2C, SYSTEM, CosimError, ReferenceSteps, SlaveBase, as_bool, communication_points, paper_case, result,
    status_name,
)

_LOGS: dict[str, list] = {}
_CB = None


def _log(_env, name, status, category, message):
    entry = (status_name(status), category.decode(), message.decode(errors="replace"))
    _LOGS.setdefault(name.decode(errors="replace"), []).append(entry)


def _callbacks():
    global _CB
    if _CB is None:
        cb = fmi2CallbackFunctions()
        cb.logger = fmi2CallbackLoggerTYPE(_log)
        try:
            from fmpy.logging import addLoggerProxy  # formats the printf-style message in C

            addLoggerProxy(byref(cb))
        except Exception:  # pragma: no cover - fmpy without its logging library
            pass
        _CB = cb
    return _CB


@dataclass
class Slave(SlaveBase):
    """One FMI 2.0 Co-Simulation instance."""

    VERSION = "2.0"

    def open(self, logging_on: bool = False):
        unzipdir = self._unpack("tora")
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=unzipdir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=self.label,
        )

        # fmpy's printf proxy keeps one logger per process, so all instances share one
        # callback that files messages by instance name.
        _LOGS[self.label] = self.log
        self.call("fmi2Instantiate", self.fmu.instantiate, callbacks=_callbacks(), loggingOn=logging_on)
        return self


def run_loop(
    plant_fmu: str,
    ctrl_fmu: str,
    stop: float,
    step: float,
    plant_params: dict | None = None,
    ctrl_params: dict | None = None,
    r_steps: list[tuple[float, float]] | None = None,
    order: str = "sequential",
    tolerance: float | None = None,
    out_csv: str | None = None,
    progress: bool = False,
    record_every: int = 1,
    derivatives: bool = False,
) -> dict:
    """Co-simulate plant and controller; returns {name: numpy array} of every signal.

    r_steps: [(t, r), ...] reference changes applied at the first communication point >= t.
    order: "sequential" (default), "jacobi" or "feedthrough" (see the module's doc).
    derivatives: pass first-order derivatives both ways (fmi2GetRealOutputDerivatives ->
    fmi2SetRealInputDerivatives), so that each FMU interpolates its inputs linearly over a
    step instead of holding them (sequential or feedthrough). In the sequential order the
    controller steps over [t_k, t_k+1] after the plant, so its inputs get the line through
    the plant's new outputs x_k+1 with their slope: x_k+1 - h x'_k+1 set at t_k.
    The result has "calls": {label: [FMI calls in order]}.
    """
    if order == "gauss-seidel":
        raise ValueError("order 'gauss-seidel' is now 'feedthrough' (it reads u right after setting the "
                         "controller's inputs, which FMI 2.0 Co-Simulation forbids); the conformant Gauss-Seidel "
                         "is 'sequential', the default")
    if order not in ("sequential", "jacobi", "feedthrough"):
        raise ValueError(f"order must be 'sequential', 'jacobi' or 'feedthrough', not {order!r}")
    if derivatives and order == "jacobi":
        raise ValueError("derivatives are passed in the sequential and feedthrough orders only")
    plant = Slave("plant", plant_fmu).open()
    ctrl = Slave("ctrl", ctrl_fmu).open()
    try:
        for s, params in ((plant, plant_params or {}), (ctrl, ctrl_params or {})):
            s.call("fmi2SetupExperiment", s.fmu.setupExperiment, tolerance=tolerance, startTime=0.0, stopTime=stop)
            for k, v in params.items():
                s.set(k, v)
            s.call("fmi2EnterInitializationMode", s.fmu.enterInitializationMode)
        # Initial exchange, so that the controller's design sees the first reference.
        refs = ReferenceSteps(r_steps)
        if (r0 := refs.initial()) is not None:
            ctrl.set("r", r0)
        p_names, c_names = plant.outputs, ctrl.outputs
        p_out, c_out = plant.refs(p_names), ctrl.refs(c_names)
        # The connections by name (modelDescription/tora_loop.json), as positions in the
        # recorded outputs, so that no extra fmi2GetReal is needed per step.
        p_x, c_in = plant.refs([o for o, _ in P2C]), ctrl.refs([i for _, i in P2C])
        c_u, p_u = ctrl.refs([o for o, _ in C2P]), plant.refs([i for _, i in C2P])
        at_p = [p_names.index(o) for o, _ in P2C]
        at_c = [c_names.index(o) for o, _ in C2P]
        at_y = p_names.index("y")
        c_r, ones_x, ones_u = ctrl.refs(["r"]), [1] * len(p_x), [1] * len(c_u)
        sequential = order == "sequential"
        if sequential:
            # u at t = 0 from the initial outputs: in Initialization Mode reading after
            # setting is allowed.
            y = plant.call("fmi2GetReal", plant.fmu.getReal, p_out)
            ctrl.call("fmi2SetReal", ctrl.fmu.setReal, c_in, [y[i] for i in at_p])
            c = ctrl.call("fmi2GetReal", ctrl.fmu.getReal, c_out)
            plant.call("fmi2SetReal", plant.fmu.setReal, p_u, [c[i] for i in at_c])
        for s in (plant, ctrl):
            s.call("fmi2ExitInitializationMode", s.fmu.exitInitializationMode)
        if sequential and derivatives:
            du = ctrl.call("fmi2GetRealOutputDerivatives", ctrl.fmu.getRealOutputDerivatives, c_u, ones_u)
        n = communication_points(stop, step)
        rows = []
        r = ctrl.call("fmi2GetReal", ctrl.fmu.getReal, c_r)[0]
        t0 = time.time()
        last_report = t0
        for k in range(n + 1):
            t = k * step

            def reference_changes():
                nonlocal r
                for r in refs.due(t):
                    ctrl.call(f"fmi2SetReal(r = {r})", ctrl.fmu.setReal, c_r, [r])

            if order != "jacobi":
                reference_changes()
            if order == "feedthrough":
                y = plant.call("fmi2GetReal", plant.fmu.getReal, p_out)
                ctrl.call("fmi2SetReal", ctrl.fmu.setReal, c_in, [y[i] for i in at_p])
                if derivatives:
                    dx = plant.call("fmi2GetRealOutputDerivatives", plant.fmu.getRealOutputDerivatives, p_x, ones_x)
                    ctrl.call("fmi2SetRealInputDerivatives", ctrl.fmu.setRealInputDerivatives, c_in, ones_x, dx)
                c = ctrl.call("fmi2GetReal", ctrl.fmu.getReal, c_out)
            elif order == "jacobi":
                y = plant.call("fmi2GetReal", plant.fmu.getReal, p_out)
                c = ctrl.call("fmi2GetReal", ctrl.fmu.getReal, c_out)
                # A new reference, like every input, after the outputs are read.
                reference_changes()
                ctrl.call("fmi2SetReal", ctrl.fmu.setReal, c_in, [y[i] for i in at_p])
            # (sequential: y and c were read after the last steps, or in Initialization Mode.)
            if not sequential or k > 0:
                plant.call("fmi2SetReal", plant.fmu.setReal, p_u, [c[i] for i in at_c])
            if derivatives and not sequential:
                du = ctrl.call("fmi2GetRealOutputDerivatives", ctrl.fmu.getRealOutputDerivatives, c_u, ones_u)
            if derivatives:
                plant.call("fmi2SetRealInputDerivatives", plant.fmu.setRealInputDerivatives, p_u, ones_u, du)
            if k % record_every == 0:
                rows.append([t, r, *y, *c])
            if k == n:
                break
            plant.call(f"fmi2DoStep(t = {t})", plant.fmu.doStep, t, step)
            if sequential:
                y = plant.call("fmi2GetReal", plant.fmu.getReal, p_out)
                x = [y[i] for i in at_p]
                if derivatives:
                    dx = plant.call("fmi2GetRealOutputDerivatives", plant.fmu.getRealOutputDerivatives, p_x, ones_x)
                    x = [xi - step * si for xi, si in zip(x, dx)]
                ctrl.call("fmi2SetReal", ctrl.fmu.setReal, c_in, x)
                if derivatives:
                    ctrl.call("fmi2SetRealInputDerivatives", ctrl.fmu.setRealInputDerivatives, c_in, ones_x, dx)
            ctrl.call(f"fmi2DoStep(t = {t})", ctrl.fmu.doStep, t, step)
            if sequential:
                c = ctrl.call("fmi2GetReal", ctrl.fmu.getReal, c_out)
                if derivatives:
                    du = ctrl.call("fmi2GetRealOutputDerivatives", ctrl.fmu.getRealOutputDerivatives, c_u, ones_u)
            if progress and time.time() - last_report > 2.0:
                last_report = time.time()
                print(f"  t = {t:8.2f} / {stop} ({100 * k / n:5.1f} %), |y - r| = {abs(y[at_y] - r):.2e}", file=sys.stderr)
        names = ["time", "r", *p_names, *c_names]
        if out_csv:
            with open(out_csv, "w", newline="") as f:
                w = csv.writer(f)
                w.writerow(names)
                w.writerows(np.array(rows).tolist())
        return result(names, rows, t0, (plant, ctrl))
    finally:
        plant.close()
        ctrl.close()


def fmi2_cs_violation(calls):
    """The index of the first call FMI 2.0 section 4.2.4 forbids in `calls` (an FMU's call
    names in order): an fmi2Get* after an fmi2Set* without fmi2DoStep in between, once
    initialized; None if there is none."""
    initialized, set_since_step = False, False
    for i, c in enumerate(calls):
        if c == "fmi2ExitInitializationMode":
            initialized, set_since_step = True, False
        elif c == "fmi2DoStep":
            set_since_step = False
        elif initialized and c.startswith("fmi2Set"):
            set_since_step = True
        elif initialized and c.startswith("fmi2Get") and set_since_step:
            return i
    return None


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--plant", default=str(paths.PLANT))
    ap.add_argument("--ctrl", default=str(paths.CTRL))
    ap.add_argument("--case", type=int, default=1, help="paper case 1 or 2")
    ap.add_argument("--stop", type=float, default=300.0)
    ap.add_argument("--step", type=float, default=0.01)
    ap.add_argument("--order", default="sequential", choices=["sequential", "jacobi", "feedthrough"],
                    help="sequential (default) and jacobi are what FMI 2.0 CS allows; feedthrough reads u right "
                         "after setting the controller's inputs (forbidden by FMI 2.0 CS, kept for comparison)")
    ap.add_argument("--tolerance", type=float, default=None)
    ap.add_argument("--r", type=float, default=None, help="reference (default 0.5)")
    ap.add_argument("--out", default=None, help="CSV of every input and output")
    ap.add_argument("--derivatives", action="store_true",
                    help="pass first-order output derivatives to the inputs (inputs interpolated over a step)")
    ap.add_argument("--fmi", type=int, default=2, choices=[2, 3],
                    help="the FMUs' FMI version (3: dist/fmi3/*.fmu, the controller's feedthrough through Event Mode)")
    ap.add_argument("--no-event-mode", action="store_true",
                    help="FMI 3.0 without Event Mode: u is read before the controller's inputs are set (lags a step)")
    a = ap.parse_args(argv)
    pp, cp = paper_case(a.case)
    r_steps = [(0.0, a.r)] if a.r is not None else None
    try:
        if a.fmi == 3:
            from tora import cosim3

            plant = cosim3.PLANT if a.plant == str(paths.PLANT) else a.plant
            ctrl = cosim3.CTRL if a.ctrl == str(paths.CTRL) else a.ctrl
            res = cosim3.run_loop(plant, ctrl, a.stop, a.step, pp, cp, r_steps, not a.no_event_mode, a.tolerance)
        else:
            res = run_loop(a.plant, a.ctrl, a.stop, a.step, pp, cp, r_steps, a.order, a.tolerance, a.out,
                           progress=True, derivatives=a.derivatives)
    except CosimError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    err = abs(res["y"][-1] - res["r"][-1])
    print(f"case {a.case}: |y - r| at t = {a.stop:g} is {err:.3e} ({len(res['time'])} points, {res['wall_time']:.1f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
