"""The FMI 3.0 co-simulation master of the TORA plant and controller, on fmpy's FMU3Slave.

With Event Mode (the default; both FMUs instantiated with eventModeUsed): at every
communication point the master reads the plant's outputs, enters the controller's Event
Mode, sets its inputs, reads u (legal in Event Mode: FMI 3.0 section 4.2, direct
feedthrough), enters Step Mode again, sets the plant's input u and steps both. This is
the Gauss-Seidel loop with the controller's feedthrough used legally, which FMI 2.0
Co-Simulation cannot give.

Without Event Mode (event_mode=False) the master may not read u after setting the
controller's inputs before a step, so it reads every output first (Jacobi: u lags one
step), as a conformant FMI 2.0 Co-Simulation master must.

    python -m tora.cosim --fmi 3 --case 1 --stop 300 --step 0.01
"""

from __future__ import annotations

import time
from ctypes import byref
from dataclasses import dataclass, field

from fmpy.fmi3 import FMU3Slave, fmi3Boolean, fmi3Float64

from tora import paths
from tora.loop import C2P, P2C, CosimError, ReferenceSteps, SlaveBase, communication_points, result, status_name

PLANT = paths.DIST / "fmi3" / "tora_plant.fmu"
CTRL = paths.DIST / "fmi3" / "tora_ctrl.fmu"


@dataclass
class Slave3(SlaveBase):
    """One FMI 3.0 Co-Simulation instance; arrays are set element by element by name."""

    arrays: dict = field(default_factory=dict)
    on_intermediate: object = None

    VERSION = "3.0"

    def open(self, event_mode: bool, intermediate_inputs: list | None = None):
        """intermediate_inputs: the inputs the master sets in Intermediate Update Mode, by
        name (then the FMU calls `self.on_intermediate(t)` at each of its evaluation times)."""
        unzipdir = self._unpack("tora3")
        self.fmu = FMU3Slave(
            guid=self.md.instantiationToken,
            unzipDirectory=unzipdir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=self.label,
        )

        def log(_env, status, category, message):
            self.log.append((status_name(status), category.decode(), message.decode(errors="replace")))

        kw = {}
        if intermediate_inputs:
            def update(_env, t, set_requested, _get_allowed, _finished, _can_return, _early, _early_t):
                if set_requested and self.on_intermediate is not None:
                    self.on_intermediate(t)

            kw = dict(intermediateUpdate=update, requiredIntermediateVariables=self.refs(intermediate_inputs))
        self.call("fmi3InstantiateCoSimulation", self.fmu.instantiate, eventModeUsed=event_mode,
                  loggingOn=True, logMessage=log, **kw)
        return self

    def set(self, name: str, value):
        base, _, index = name.partition("[")
        if index and base in self.vr and name not in self.vr:
            return self._set_element(base, int(index.rstrip("]")), value)
        return super().set(name, value)

    def _set_element(self, base: str, k: int, value):
        """Element k (from 1) of array `base`: FMI 3.0 sets an array whole, so the others
        keep the values this master set before, or their start values."""
        v = next(v for v in self.md.modelVariables if v.name == base)
        if v.type != "Float64":
            raise CosimError(f"{self.label}: {base} is not a Float64 array")
        vals = self.arrays.setdefault(base, [float(x) for x in str(v.start).split()])
        if not 1 <= k <= len(vals):
            raise CosimError(f"{self.label}: {base} has {len(vals)} elements, not {k}")
        vals[k - 1] = float(value)
        self.call(f"fmi3SetFloat64({base}[{k}] = {value})", self.fmu.setFloat64, [self.vr[base]], list(vals))

    def update_discrete_states(self):
        flags = [fmi3Boolean() for _ in range(5)]
        t_next = fmi3Float64()
        self.call("fmi3UpdateDiscreteStates", self.fmu.fmi3UpdateDiscreteStates, self.fmu.component,
                  *[byref(f) for f in flags], byref(t_next))
        if flags[0].value or flags[1].value:
            raise CosimError(f"{self.label}: fmi3UpdateDiscreteStates asks for another iteration or to terminate")


def _element_names(md, name):
    """The names an array output's values have in the recorded rows: x_s[1] .. x_s[n]."""
    v = next(v for v in md.modelVariables if v.name == name)
    n = 1
    for d in v.dimensions or []:
        n *= int(d.start) if d.start is not None else 1
    return [name] if not v.dimensions else [f"{name}[{i + 1}]" for i in range(n)]


def run_loop(
    plant_fmu: str,
    ctrl_fmu: str,
    stop: float,
    step: float,
    plant_params: dict | None = None,
    ctrl_params: dict | None = None,
    r_steps: list[tuple[float, float]] | None = None,
    event_mode: bool = True,
    tolerance: float | None = None,
    record_every: int = 1,
    intermediate: bool = False,
) -> dict:
    """Co-simulate the FMI 3.0 plant and controller; returns {name: numpy array}, with
    "calls": {label: [FMI call names in order]} and "wall_time".

    intermediate: continue each FMU's inputs over a step along their first-order Taylor
    polynomial from the communication point, set from the FMU's intermediateUpdate callback
    at every evaluation time (FMI 3.0 Intermediate Update; the FMI 2.0 input derivatives'
    approximation, evaluated here). The slopes: the plant's fmi3GetOutputDerivatives, and
    for u the controller's output derivative plus its feedthrough du/dx dx/dt (one
    fmi3GetDirectionalDerivative), since FMI 3.0 has no input derivatives to tell it dx/dt.
    """
    if intermediate and not event_mode:
        raise ValueError("intermediate update is used with Event Mode here (u needs the feedthrough)")
    p_inputs = [i for _, i in C2P]
    c_inputs = [i for _, i in P2C]
    plant = Slave3("plant", str(plant_fmu)).open(event_mode, p_inputs if intermediate else None)
    ctrl = Slave3("ctrl", str(ctrl_fmu)).open(event_mode, c_inputs if intermediate else None)
    try:
        for s, params in ((plant, plant_params or {}), (ctrl, ctrl_params or {})):
            for k, v in params.items():
                s.set(k, v)
            s.call("fmi3EnterInitializationMode", s.fmu.enterInitializationMode, tolerance=tolerance,
                   startTime=0.0, stopTime=stop)
        refs = ReferenceSteps(r_steps)
        if (r0 := refs.initial()) is not None:
            ctrl.set("r", r0)
        for s in (plant, ctrl):
            s.call("fmi3ExitInitializationMode", s.fmu.exitInitializationMode)
        # With eventModeUsed both are in Event Mode now: the plant (no feedthrough) goes to
        # Step Mode at once; the controller's first event iteration is the loop's first.
        if event_mode:
            plant.update_discrete_states()
            plant.call("fmi3EnterStepMode", plant.fmu.enterStepMode)
        p_names, c_names = plant.outputs, ctrl.outputs
        p_out, c_out = plant.refs(p_names), ctrl.refs(c_names)
        n_p = sum(len(_element_names(plant.md, n)) for n in p_names)
        n_c = sum(len(_element_names(ctrl.md, n)) for n in c_names)
        p_cols = [e for n in p_names for e in _element_names(plant.md, n)]
        c_cols = [e for n in c_names for e in _element_names(ctrl.md, n)]
        c_in = ctrl.refs([i for _, i in P2C])
        p_u = plant.refs([i for _, i in C2P])
        at_p = [p_cols.index(o) for o, _ in P2C]
        at_c = [c_cols.index(o) for o, _ in C2P]
        c_r = ctrl.refs(["r"])
        n = communication_points(stop, step)
        rows = []
        r = ctrl.call("fmi3GetFloat64(r)", ctrl.fmu.getFloat64, c_r)[0]
        in_event = event_mode  # the controller is in Event Mode after initialization
        p_x = plant.refs([o for o, _ in P2C])
        c_xin, c_uout = ctrl.refs([i for _, i in P2C]), ctrl.refs([o for o, _ in C2P])
        ramp = {"tk": 0.0, "x": None, "dx": None, "u": None, "du": None}
        if intermediate:
            def plant_update(t):
                tk = ramp["tk"]
                plant.fmu.setFloat64(p_u, [u + s * (t - tk) for u, s in zip(ramp["u"], ramp["du"])])

            def ctrl_update(t):
                tk = ramp["tk"]
                ctrl.fmu.setFloat64(c_in, [x + s * (t - tk) for x, s in zip(ramp["x"], ramp["dx"])])

            plant.on_intermediate, ctrl.on_intermediate = plant_update, ctrl_update
        t0 = time.time()
        for k in range(n + 1):
            t = k * step
            y = plant.call("fmi3GetFloat64", plant.fmu.getFloat64, p_out, n_p)
            if event_mode:
                if not in_event:
                    ctrl.call("fmi3EnterEventMode", ctrl.fmu.enterEventMode)
                for r in refs.due(t):
                    ctrl.call("fmi3SetFloat64", ctrl.fmu.setFloat64, c_r, [r])
                ctrl.call("fmi3SetFloat64", ctrl.fmu.setFloat64, c_in, [y[i] for i in at_p])
                ctrl.update_discrete_states()
                c = ctrl.call("fmi3GetFloat64", ctrl.fmu.getFloat64, c_out, n_c)
                ctrl.call("fmi3EnterStepMode", ctrl.fmu.enterStepMode)
                in_event = False
                if intermediate:
                    dx = plant.call("fmi3GetOutputDerivatives", plant.fmu.getOutputDerivatives, p_x, [1] * len(p_x))
                    du = ctrl.call("fmi3GetOutputDerivatives", ctrl.fmu.getOutputDerivatives, c_uout,
                                   [1] * len(c_uout))
                    # The feedthrough's share: du/dx along dx/dt (the seed), exact.
                    fd = ctrl.call("fmi3GetDirectionalDerivative", ctrl.fmu.getDirectionalDerivative, c_uout,
                                   c_xin, dx)
                    ramp.update(tk=t, x=[y[i] for i in at_p], dx=dx, u=[c[i] for i in at_c],
                                du=[a + b for a, b in zip(du, fd)])
            else:
                c = ctrl.call("fmi3GetFloat64", ctrl.fmu.getFloat64, c_out, n_c)
                for r in refs.due(t):
                    ctrl.call("fmi3SetFloat64", ctrl.fmu.setFloat64, c_r, [r])
                ctrl.call("fmi3SetFloat64", ctrl.fmu.setFloat64, c_in, [y[i] for i in at_p])
            plant.call("fmi3SetFloat64", plant.fmu.setFloat64, p_u, [c[i] for i in at_c])
            if k % record_every == 0:
                rows.append([t, r, *y, *c])
            if k == n:
                break
            for s in (plant, ctrl):
                s.call("fmi3DoStep", s.fmu.doStep, t, step)
        return result(["time", "r", *p_cols, *c_cols], rows, t0, (plant, ctrl))
    finally:
        plant.close()
        ctrl.close()
