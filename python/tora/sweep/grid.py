"""GRID.toml: what to sweep, checked whole before any work starts."""

import itertools
import math
import tomllib
from dataclasses import dataclass, fields

from fmpy import read_model_description

from tora import paths

TOP_KEYS = {"step", "settle_tol", "coupling", "tolerance", "cases"}
# How the two FMUs are coupled (tora-batch): the conformant sequential scheme, or that
# scheme with the first-order input derivatives passed both ways (FMI 2.0
# canInterpolateInputs / fmi2GetRealOutputDerivatives), an order more accurate per step.
COUPLINGS = {"sequential": 0, "derivatives": 1}
# The work a grid may ask for: communication steps per point (tora-batch refuses more, so
# no point runs without bound) and in all (about 10^10 steps: hours on a few cores).
MAX_STEPS_PER_POINT = 10**8
MAX_STEPS = 10**10
CASE_KEYS = {"case", "horizon", "r", "eps", "omega", "sample_period", "u_max", "anti_windup", "noise_sigma"}


def _range(xml: str, name: str) -> tuple[float, float]:
    """(min, max) of a variable in a committed modelDescription.xml (written from the
    FMU's variable table, drift-tested): the one source of the range. The XML declares
    the accepted values themselves: for the open ranges of eps and r, the doubles next to
    the bounds (0 < eps < 1 is min 5e-324, max 0.9999999999999999)."""
    md = read_model_description(str(paths.MODEL_DESCRIPTIONS / xml), validate=False)
    v = next(v for v in md.modelVariables if v.name == name)
    return float(v.min), float(v.max)


EPS = _range("tora_plant.xml", "eps")
R = _range("tora_ctrl.xml", "r")


class GridError(ValueError):
    """A bad grid: the message names the key and the rule."""


@dataclass(frozen=True)
class Point:
    case: int
    r: float
    eps: float
    omega: float
    horizon: float
    step: float
    settle_tol: float
    # The rig (the controller's parameters of the same names; the defaults are the
    # paper's controller): sample period, limit on the torque v, anti-windup (1) or plain
    # clipping (0), noise on each sensor.
    sample_period: float = 0.0
    u_max: float = 0.0
    anti_windup: int = 1
    noise_sigma: float = 0.0
    # 1: the coupling passes input derivatives (grid key coupling = "derivatives").
    derivatives: int = 0
    # The FMUs' integration tolerance (grid key tolerance; 0: their default, 1e-8).
    tolerance: float = 0.0

    def key(self):
        return tuple(getattr(self, f) for f in POINT_FIELDS)


# The one definition of a point's fields on this side: the line protocol of tora-batch
# (checked against `tora-batch --fields` before a sweep runs) and the table's key columns.
POINT_FIELDS = [f.name for f in fields(Point)]
POINT_TYPES = {f.name: f.type for f in fields(Point)}


def _number(where, v, rule, ok):
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or not ok(v):
        raise GridError(f"{where} = {v!r}: {rule}")
    return float(v)


def _axis(where, v, rule, ok):
    if not isinstance(v, list):
        v = [v]
    if not v:
        raise GridError(f"{where} is empty: give at least one value")
    return [_number(f"{where}[{i}]", x, rule, ok) for i, x in enumerate(v)]


def parse_grid(text: str) -> list[Point]:
    """The points of a grid, in a deterministic order: cases as written, then r, eps, omega,
    sample_period, u_max, anti_windup, noise_sigma."""
    try:
        g = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise GridError(f"not valid TOML: {e}") from None
    unknown = set(g) - TOP_KEYS
    if unknown:
        raise GridError(f"unknown key(s) {sorted(unknown)}; allowed: {sorted(TOP_KEYS)}")
    for k in ("step", "settle_tol"):
        if k not in g:
            raise GridError(f"{k} is missing")
    step = _number("step", g["step"], "the communication step must be > 0", lambda v: v > 0)
    tol = _number("settle_tol", g["settle_tol"], "the settling band must be > 0", lambda v: v > 0)
    coupling = g.get("coupling", "sequential")
    if not isinstance(coupling, str) or coupling not in COUPLINGS:
        raise GridError(f"coupling = {coupling!r}: one of {sorted(COUPLINGS)}")
    rtol = _number("tolerance", g.get("tolerance", 0.0), "0 (the FMUs' default) or a tolerance in (0, 1)",
                   lambda v: 0 <= v < 1)
    cases = g.get("cases")
    if not isinstance(cases, list) or not cases:
        raise GridError("[[cases]] is missing or empty: give at least one case table")
    points = []
    for n, c in enumerate(cases):
        w = f"cases[{n}]"
        if not isinstance(c, dict):
            raise GridError(f"{w} is not a table")
        unknown = set(c) - CASE_KEYS
        if unknown:
            raise GridError(f"{w}: unknown key(s) {sorted(unknown)}; allowed: {sorted(CASE_KEYS)}")
        for k in ("case", "horizon", "r", "eps"):
            if k not in c:
                raise GridError(f"{w}.{k} is missing")
        case = c["case"]
        # Strictly an integer: 1.0 == 1 in Python, but tora-batch reads an integer.
        if type(case) is not int or case not in (1, 2):
            raise GridError(f"{w}.case = {case!r}: the paper's case 1 or 2, an integer")
        horizon = _number(f"{w}.horizon", c["horizon"], "the horizon must be > 0", lambda v: v > 0)
        if horizon / step > MAX_STEPS_PER_POINT:
            raise GridError(f"{w}.horizon = {horizon:g} over step = {step:g} is {horizon / step:.3g} communication "
                            f"steps per point: more than {MAX_STEPS_PER_POINT:.0e}")
        if abs(round(horizon / step) * step - horizon) > 1e-9 * max(1.0, horizon):
            raise GridError(f"{w}.horizon = {horizon} is not a multiple of step = {step}")
        rs = _axis(f"{w}.r", c["r"], f"|r| < pi/2 (Section 2): r in the open interval ({R[0]:.6g}, {R[1]:.6g})",
                   lambda v: R[0] <= v <= R[1])
        es = _axis(f"{w}.eps", c["eps"], f"eps in the open interval ({EPS[0]:.0f}, {EPS[1]:.0f})",
                   lambda v: EPS[0] <= v <= EPS[1])
        ws = _axis(f"{w}.omega", c.get("omega", [2.0]), "a frequency > 0", lambda v: v > 0)
        periods = _axis(f"{w}.sample_period", c.get("sample_period", [0.0]),
                        "0 (continuous) or a sample period > 0", lambda v: v >= 0)
        limits = _axis(f"{w}.u_max", c.get("u_max", [0.0]), "0 (no limit) or a torque limit > 0", lambda v: v >= 0)
        noises = _axis(f"{w}.noise_sigma", c.get("noise_sigma", [0.0]), "a standard deviation >= 0",
                       lambda v: v >= 0)
        aws = c.get("anti_windup", [True])
        aws = aws if isinstance(aws, list) else [aws]
        if not aws or any(type(a) is not bool for a in aws):
            raise GridError(f"{w}.anti_windup = {c.get('anti_windup')!r}: true, false or a list of them")
        if any(n > 0 for n in noises) and any(p == 0 for p in periods):
            raise GridError(f"{w}: noise_sigma > 0 with sample_period = 0: the sensors are read at the samples, "
                            "so noise needs every sample_period > 0")
        for r, e, om, per, lim, aw, ns in itertools.product(rs, es, ws, periods, limits, aws, noises):
            points.append(Point(case, r, e, om, horizon, step, tol, per, lim, int(aw), ns, COUPLINGS[coupling], rtol))
    work = sum(p.horizon / p.step for p in points)
    if work > MAX_STEPS:
        raise GridError(f"the grid asks for {len(points)} points and {work:.3g} communication steps in all: "
                        f"more than {MAX_STEPS:.0e} (hours of work); split it or coarsen it")
    return points


def load_grid(path) -> list[Point]:
    try:
        with open(path, encoding="utf-8") as f:
            return parse_grid(f.read())
    except OSError as e:
        raise GridError(f"cannot read the grid: {e}") from None
