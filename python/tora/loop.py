"""What the FMI 2.0 and FMI 3.0 masters (tora.cosim, tora.cosim3) and the Model Exchange
loop (tora.me_loop) share: the loop's connections and cases, an FMU instance's variables,
setters and call log, the status names, the communication grid, the reference's pending
steps and the result a run returns. Each master adds only its version's calls."""

from __future__ import annotations

import json
import shutil
import tempfile
import time
from dataclasses import dataclass, field

import numpy as np
from fmpy import extract, read_model_description

from tora import paths

# fmi2Status and fmi3Status share their first five values; fmi2Pending exists in FMI 2.0 only.
STATUS = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]


def status_name(status: int) -> str:
    return STATUS[status] if 0 <= status < len(STATUS) else str(status)


# The loop's connections and the paper's cases, as the Rust side declares them
# (tora_cosim::system(); a Rust test keeps this committed copy current).
SYSTEM = json.loads(paths.SYSTEM_JSON.read_text())
# (output, input) pairs: plant outputs to controller inputs, controller outputs to plant inputs.
P2C = [(c["output"], c["input"]) for c in SYSTEM["connections"] if (c["from"], c["to"]) == ("plant", "ctrl")]
C2P = [(c["output"], c["input"]) for c in SYSTEM["connections"] if (c["from"], c["to"]) == ("ctrl", "plant")]


def paper_case(n: int) -> tuple[dict, dict]:
    """Parameters (plant, controller) of the paper's simulation case 1 or 2 (Section 4)."""
    for case in SYSTEM["cases"]:
        if case["name"] == str(n):
            sets: dict[str, dict] = {"plant": {}, "ctrl": {}}
            for s in case["settings"]:
                sets[s["component"]][s["variable"]] = s["value"]
            return sets["plant"], sets["ctrl"]
    raise ValueError(f"the paper has cases {', '.join(c['name'] for c in SYSTEM['cases'])}, not {n}")


class CosimError(RuntimeError):
    """A call returned a status worse than Warning; carries the FMU's log."""


def as_bool(value) -> bool:
    return value in (True, 1, "1", "true")


# Variable type -> (the FMI function's name, fmpy's method, the value's conversion), per version.
SETTERS = {
    "2.0": {
        "Real": ("fmi2SetReal", "setReal", float),
        "Integer": ("fmi2SetInteger", "setInteger", int),
        "Boolean": ("fmi2SetBoolean", "setBoolean", as_bool),
    },
    "3.0": {
        "Float64": ("fmi3SetFloat64", "setFloat64", float),
        "Int32": ("fmi3SetInt32", "setInt32", int),
        "Boolean": ("fmi3SetBoolean", "setBoolean", as_bool),
    },
}


@dataclass
class SlaveBase:
    """One FMU instance of either FMI version: its variables by name, the FMI calls it was
    given and the messages it logged. A version's subclass instantiates it (`open`) and
    names its version (`VERSION`, which picks its setters)."""

    label: str
    path: str
    md: object = None
    fmu: object = None
    vr: dict = field(default_factory=dict)
    types: dict = field(default_factory=dict)
    # The FMU's outputs in the order of its modelDescription.xml (what a run records).
    outputs: list = field(default_factory=list)
    log: list = field(default_factory=list)
    calls: list = field(default_factory=list)
    tmpdir: str = ""

    VERSION = ""

    def _unpack(self, prefix: str) -> str:
        """Read the model description (of FMI `VERSION`, or refused) and extract the FMU;
        returns the unzipped folder."""
        paths.built(self.path)  # this checkout's dist/ FMUs: packaged on first use
        self.md = read_model_description(self.path)
        if self.md.fmiVersion != self.VERSION:
            raise CosimError(f"{self.label}: {self.path} is FMI {self.md.fmiVersion}, not {self.VERSION}")
        self.tmpdir = tempfile.mkdtemp(prefix=f"{prefix}-{self.label}-")
        unzipdir = extract(self.path, self.tmpdir)
        for v in self.md.modelVariables:
            self.vr[v.name] = v.valueReference
            self.types[v.name] = v.type
        self.outputs = [v.name for v in self.md.modelVariables if v.causality == "output"]
        return unzipdir

    def call(self, what, fn, *args, **kw):
        # The FMI call's name, in order, for the call-sequence checks of the tests.
        self.calls.append(what.split("(")[0].split(" ")[0])
        try:
            return fn(*args, **kw)
        except Exception as e:  # fmpy raises on a status worse than Warning
            msgs = "\n  ".join(f"[{s}] {m}" for s, _, m in self.log[-5:]) or "(no message logged)"
            raise CosimError(f"{self.label}: {what} failed: {e}\n  {msgs}") from None

    def set(self, name: str, value):
        if name not in self.vr:
            raise CosimError(f"{self.label}: no variable named {name!r}")
        t = self.types[name]
        setters = SETTERS[self.VERSION]
        if t not in setters:
            raise CosimError(f"{self.label}: {name} has unsupported type {t}")
        fname, method, conv = setters[t]
        self.call(f"{fname}({name} = {value})", getattr(self.fmu, method), [self.vr[name]], [conv(value)])

    def refs(self, names):
        return [self.vr[n] for n in names]

    def close(self):
        if self.fmu is not None:
            for f in (self.fmu.terminate, self.fmu.freeInstance):
                try:
                    f()
                except Exception:
                    pass
        shutil.rmtree(self.tmpdir, ignore_errors=True)


def communication_points(stop: float, step: float) -> int:
    """The number of steps n with n * step = stop (refused when step does not divide stop)."""
    n = int(round(stop / step))
    if abs(n * step - stop) > 1e-9 * max(1.0, stop):
        raise ValueError(f"stop {stop} is not a multiple of step {step}")
    return n


class ReferenceSteps:
    """The reference's changes [(t, r), ...], each applied at the first communication point
    at or after its t (within 1e-12)."""

    def __init__(self, r_steps):
        self.pending = sorted(r_steps or [])

    def initial(self):
        """The value at t = 0, set before initialization ends, or None."""
        return self.pending.pop(0)[1] if self.pending and self.pending[0][0] <= 0.0 else None

    def due(self, t: float) -> list:
        """The values due at t, in order (the last one holds)."""
        out = []
        while self.pending and self.pending[0][0] <= t + 1e-12:
            out.append(self.pending.pop(0)[1])
        return out


def result(names: list, rows: list, t0: float, slaves) -> dict:
    """A run's result: {name: numpy array} of the recorded rows, with "wall_time" since t0,
    "warnings" (every message not logged with OK) and "calls" ({label: [FMI call names]})."""
    data = np.array(rows)
    res = {nm: data[:, i] for i, nm in enumerate(names)}
    res["wall_time"] = time.time() - t0
    res["warnings"] = [m for s in slaves for m in s.log if m[0] != "OK"]
    res["calls"] = {s.label: s.calls for s in slaves}
    return res
