"""ModelStructure's InitialUnknowns declare their dependencies (FMI 2.0 section 2.2.8): an
importer that builds the initialization problem from them (OMSimulator) finds no algebraic
loop where the equations have none. Checked against the FMUs' own exact derivatives in
Initialization Mode: no input a declaration leaves out moves the unknown."""

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

MODELS = ("tora_plant", "tora_ctrl", "rtac_plant", "rtac_ctrl")


@pytest.mark.parametrize("model", MODELS)
def test_every_initial_unknown_declares_its_dependencies_and_no_undeclared_input_moves_it(all_fmus, model,
                                                                                          tmp_path):
    md = read_model_description(all_fmus[model])
    mvs = md.modelVariables
    inputs = [v for v in mvs if v.causality == "input" and v.type == "Real"]
    unknowns = md.initialUnknowns
    assert unknowns and all(u.dependencies is not None for u in unknowns), model
    f = FMU2Slave(guid=md.guid, unzipDirectory=extract(all_fmus[model], str(tmp_path / model)),
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="s")
    f.instantiate()
    f.setupExperiment(startTime=0.0)
    # Away from zero, where a dependency could vanish by accident: states and inputs moved.
    rng = np.random.default_rng(7)
    for v in inputs:
        f.setReal([v.valueReference], [float(rng.uniform(0.1, 0.3))])
    f.enterInitializationMode()
    real = [u for u in unknowns if u.variable.type == "Real"]
    checked = 0
    for u in real:
        declared = {d.valueReference for d in u.dependencies if d.type == "Real"}
        for x in inputs:
            d = f.getDirectionalDerivative([u.variable.valueReference], [x.valueReference], [1.0])[0]
            if x.valueReference not in declared:
                assert d == 0.0, (model, u.variable.name, x.name, d)
            checked += 1
    print(f"{model}: {len(real)} initial unknowns x {len(inputs)} inputs checked")
    assert checked == len(real) * len(inputs)
    f.freeInstance()


def test_the_loop_has_no_algebraic_loop_at_initialization(all_fmus):
    """The plant's initial x1..x4 depend on no input (its u), the controller's initial u
    on its inputs x1..x4 and r: connected, x -> u -> (not x), no loop."""
    p = read_model_description(all_fmus["tora_plant"])
    c = read_model_description(all_fmus["tora_ctrl"])
    for u in p.initialUnknowns:
        if u.variable.name in ("x1", "x2", "x3", "x4"):
            assert not any(d.causality == "input" for d in u.dependencies), u.variable.name
    cu = next(u for u in c.initialUnknowns if u.variable.name == "u")
    assert sorted(d.name for d in cu.dependencies if d.causality == "input") == ["r", "x1", "x2", "x3", "x4"]


@pytest.mark.parametrize("model", ["tora_plant", "rtac_plant"])
@pytest.mark.parametrize("config", range(3))
def test_no_parameter_left_out_of_a_declaration_moves_the_unknown(all_fmus, model, config, tmp_path):
    """Away from the defaults (random inputs, every frequency slot in use with its own
    amplitude and phase, each Real parameter moved by 1e-3 relative in turn, each Integer by
    one): an initial unknown whose declaration leaves a parameter out is bitwise unmoved
    by it. The plants declare exactly (crates/models/tora-plant-fmu/tests/initial_dependencies.rs
    checks against the equations); the controllers, whose parameters gate each other,
    declare them all."""
    md = read_model_description(all_fmus[model])
    mvs = md.modelVariables
    rng = np.random.default_rng(100 + config)
    f = FMU2Slave(guid=md.guid, unzipDirectory=extract(all_fmus[model], str(tmp_path / model)),
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="s")
    f.instantiate()
    f.setupExperiment(startTime=0.0)
    by_name = {v.name: v for v in mvs}
    for v in mvs:
        if v.causality == "input" and v.type == "Real":
            f.setReal([v.valueReference], [float(rng.uniform(0.05, 0.3))])
    if "n_freq" in by_name:
        f.setInteger([by_name["n_freq"].valueReference], [int(rng.integers(2, 9))])
        for i in range(1, 9):
            f.setReal([by_name[f"amp[{i}]"].valueReference], [float(rng.uniform(0.01, 0.1))])
            f.setReal([by_name[f"phase[{i}]"].valueReference], [float(rng.uniform(-1, 1))])
    f.enterInitializationMode()
    real = [u for u in md.initialUnknowns if u.variable.type == "Real"]
    vrs = [u.variable.valueReference for u in real]
    base = np.array(f.getReal(vrs))
    params = [v for v in mvs if v.causality == "parameter" and v.initial in (None, "exact")
              and v.type in ("Real", "Integer")]
    moved = 0
    for p in params:
        if p.type == "Real":
            (s,) = f.getReal([p.valueReference])
            f.setReal([p.valueReference], [s + (1e-3 * abs(s) if s != 0 else 1e-3)])
            y = np.array(f.getReal(vrs))
            f.setReal([p.valueReference], [s])
        else:
            (s,) = f.getInteger([p.valueReference])
            top = p.max if p.max is not None else s + 1
            f.setInteger([p.valueReference], [s + 1 if s + 1 <= int(top) else s - 1])
            y = np.array(f.getReal(vrs))
            f.setInteger([p.valueReference], [s])
        for u, a, b in zip(real, y, base):
            if p not in u.dependencies:
                assert a.tobytes() == b.tobytes(), (model, u.variable.name, p.name, a, b)
            moved += a != b
    assert np.array_equal(np.array(f.getReal(vrs)), base)
    print(f"{model} config {config}: {len(params)} parameters x {len(real)} unknowns, {moved} moved")
    assert moved > 0
    f.freeInstance()


@pytest.mark.parametrize("model", ["tora_ctrl", "rtac_ctrl"])
def test_a_controller_declares_every_parameter(all_fmus, model):
    """A controller's initial output moves with a gain or an input only once some switch
    is on (a limit, noise, quantization): its probe does not settle in a few points, and
    the FMU declares every exact parameter rather than guess."""
    md = read_model_description(all_fmus[model])
    params = {v.name for v in md.modelVariables if v.causality == "parameter" and v.initial in (None, "exact")}
    for u in md.initialUnknowns:
        assert params <= {d.name for d in u.dependencies}, (model, u.variable.name)
