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
