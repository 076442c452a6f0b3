"""README's claims about the FMUs' interfaces, read from the packaged FMUs as an importer
reads them: capability flags of both interfaces, the controller's direct feedthrough in
ModelStructure, the plant's state vector, and documentation/index.html's variable list."""

import re
import zipfile
from pathlib import Path
from html import unescape

import pytest
from fmpy import read_model_description

ROOT = Path(__file__).resolve().parent.parent

# README: FMU state and exact derivatives in both FMUs and both interfaces, input
# derivatives and output derivatives of order 1, any positive communication step.
MODELS = ("tora_plant", "tora_ctrl", "rtac_plant", "rtac_ctrl")


@pytest.mark.parametrize("model", MODELS)
def test_every_capability_readme_names_is_declared_in_both_interfaces(all_fmus, model):
    md = read_model_description(all_fmus[model])
    for kind in (md.modelExchange, md.coSimulation):
        assert kind is not None, f"{model}: both interfaces"
        assert kind.modelIdentifier == model
        assert kind.canGetAndSetFMUstate and kind.canSerializeFMUstate, model
        assert kind.providesDirectionalDerivative, model
        assert kind.canNotUseMemoryManagementFunctions, model
    cs = md.coSimulation
    assert cs.canHandleVariableCommunicationStepSize and cs.canInterpolateInputs, model
    assert cs.maxOutputDerivativeOrder == 1, model
    assert not cs.canBeInstantiatedOnlyOncePerProcess, model


def test_the_controller_output_u_feeds_through_from_x1_to_x4_and_r(all_fmus):
    md = read_model_description(all_fmus["tora_ctrl"])
    by_name = {v.name: v for v in md.modelVariables}
    u = next(o for o in md.outputs if o.variable.name == "u")
    deps = {d.name for d in u.dependencies}
    assert {"x1", "x2", "x3", "x4", "r"} <= deps, sorted(deps)
    assert all(by_name[n].causality == "input" for n in ("x1", "x2", "x3", "x4", "r"))


def test_the_plant_states_are_x1_to_x4_and_the_17_exosystem_states(all_fmus):
    md = read_model_description(all_fmus["tora_plant"])
    states = [d.variable.derivative.name for d in md.derivatives]
    assert states == ["x1", "x2", "x3", "x4"] + [f"w[{i}]" for i in range(1, 18)], states
    assert md.numberOfContinuousStates == 21


@pytest.mark.parametrize("model", MODELS)
def test_the_documentation_lists_every_variable_with_its_value_reference_and_unit(all_fmus, model):
    md = read_model_description(all_fmus[model])
    with zipfile.ZipFile(all_fmus[model]) as z:
        html = z.read("documentation/index.html").decode()
    rows = {}
    for row in re.findall(r"<tr>(.*?)</tr>", html, flags=re.S):
        cells = [unescape(re.sub(r"<[^>]+>", "", c)).strip() for c in re.findall(r"<td[^>]*>(.*?)</td>", row, flags=re.S)]
        if cells:
            rows[cells[0]] = cells
    assert len(rows) == len(md.modelVariables), f"{model}: {len(rows)} rows for {len(md.modelVariables)} variables"
    for v in md.modelVariables:
        cells = rows.get(v.name)
        assert cells, f"{model}: {v.name} is not documented"
        # name, vr, type, causality, variability, start, range, unit, description
        assert cells[1] == str(v.valueReference), f"{model}: {v.name}: {cells}"
        assert cells[7] == (v.unit or ""), f"{model}: {v.name} [{v.unit}]: {cells}"


def test_the_demo_pins_are_the_full_pins():
    """python/requirements-demo.txt (the demo's venv) pins a subset of requirements.txt,
    each at the same version, so the demo and the tests run the same packages."""
    def pins(name):
        lines = (ROOT / "python" / name).read_text().splitlines()
        return {ln.split("==")[0].lower(): ln.split("==")[1] for ln in lines if ln and not ln.startswith("#")}
    full, demo = pins("requirements.txt"), pins("requirements-demo.txt")
    assert demo and all(full.get(k) == v for k, v in demo.items()), {k: (v, full.get(k)) for k, v in demo.items()}


def test_the_coupling_table_row_for_h_0_05_is_what_the_loops_measure(fmus):
    """README's coupling table (python -m tora.coupling), its h = 0.05 row: each of the six
    couplings measured again (case 1, t = 0..30, max |y - y_monolithic|) to the table's
    three digits; the orders it states hold (sequential beats Event Mode; Intermediate
    Update is the derivatives loop; ME is the most accurate)."""
    from tora import coupling

    text = (ROOT / "README.md").read_text()
    table = text[text.index("**Which coupling, how accurate**"):]
    row = next(line for line in table.splitlines() if line.startswith("| 0.05 | "))
    claimed = [float(c) for c in row.strip("| ").split(" | ")[1:]]
    got = coupling.errors(0.05)
    measured = [got[k] for k, _ in coupling.WAYS]
    print("h = 0.05 measured:", " ".join(f"{v:.2e}" for v in measured))
    assert len(claimed) == len(measured) == 6
    for (k, _), c, m in zip(coupling.WAYS, claimed, measured):
        assert abs(m - c) <= 0.006 * c, (k, c, m)
    seq, der, jac, ev, iu, me = measured
    assert seq < ev < jac and abs(iu - der) < 0.01 * der and me < der


def test_the_work_precision_comparison_holds(tmp_path):
    """README's work-precision claim (python -m tora.tools.work_precision): at every accuracy
    the plant FMU's DOPRI5 reaches, scipy's RK45 needs at least as many right-hand-side
    evaluations for the same accuracy. The error of both is measured against the Rust tool's
    RK4 reference, itself checked here against scipy's DOP853 on the equations written in
    Python (tora.tools.work_precision.rhs)."""
    import math

    import numpy as np
    from scipy.integrate import solve_ivp

    from tora.tools import work_precision as wp

    rows, xref = wp.measure(tmp_path, methods=("RK45",))
    # The reference: the same held-input problem, integrated here to 1e-13.
    s, tight = [0.0, 0.0, 0.0, 0.0, 0.0, wp.AMP], []
    for k in range(wp.N):
        u = 0.1 * math.sin(0.7 * k * wp.H)
        r = solve_ivp(wp.rhs, (k * wp.H, (k + 1) * wp.H), s, method="DOP853", rtol=1e-13, atol=1e-15, args=(u,))
        s = list(r.y[:, -1])
        tight.append(s[:4])
    d_ref = float(np.max(np.abs(xref - np.array(tight))))
    fmu = [(float(r[1]), float(r[2]), int(r[3])) for r in rows if r[0].startswith("tora")]
    rk45 = [(float(r[1]), float(r[2]), int(r[3])) for r in rows if r[0] == "scipy RK45"]
    print(f"|RK4 reference - DOP853| {d_ref:.2e}\nFMU (tol, error, evals): {fmu}\nRK45: {rk45}")
    assert d_ref < 5e-12  # measured 6.9e-13
    # The errors measured are those of the tolerances: far above the reference's own.
    assert len(fmu) == 8 and all(e > 100 * d_ref for _, e, _ in fmu)
    assert fmu[-1][1] < 1e-6 < fmu[0][1]
    assert wp.costlier_than_rk45(rows) == []
