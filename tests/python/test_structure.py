"""ModelStructure tells the truth: an input changed between steps changes at once exactly the
outputs that declare a dependency on it. (The other knowns of the outputs, the continuous
states, are checked against the model's own derivatives in tests/model.rs.)"""

import pytest

from pvfmu.scenario import Scenario

INPUT_DELTAS = {"sigmaC": 0.005, "TC": 20.0, "sigmaS": 0.002, "TS": 20.0, "Tenv": 20.0, "penv": 0.05e5,
                "pCircuit": 0.05e5, "U": 12.0}
# ModelStructure lists what an output may depend on with either kind of circuit port: the
# dependencies only the other kind has (circuitPort: {input: outputs}).
OTHER_KIND_ONLY = {1: {"pCircuit": {"sigmaCircuit"}, "TS": {"sigmaCircuit"}},
                   2: {"sigmaS": {"sigmaCircuit"}}}
UNUSED = {1: "pCircuit", 2: "sigmaS"}


def declared(fmu):
    """{input name: set of output names that list it in ModelStructure/Outputs}."""
    names = [v.name for v in fmu.md.modelVariables]
    out = {k: set() for k in INPUT_DELTAS}
    for u in fmu.md.outputs:
        for d in u.dependencies:
            if d.causality == "input":
                out[d.name].add(u.variable.name)
    assert set(names[:8]) == set(INPUT_DELTAS)
    return out


@pytest.mark.parametrize("port", [1, 2])
@pytest.mark.parametrize("name", list(INPUT_DELTAS))
def test_direct_feedthrough_matches_the_declaration(fmu, name, port):
    # A state where every declared path is live: leak open, environment above chambers 2 and
    # 3 so that the exhaust and the leak carry back-flow at Tenv, valve seated; by pressure,
    # the circuit's far end above chamber 2, so that the line carries back-flow at TS.
    scn = Scenario({
        "name": "feedthrough", "title": "", "stop_time": 1.0,
        "start": {"p1": 7.1e5, "p2": 1.0e5, "p3": 1.0e5, "xMV": 7e-4},
        "parameters": {"dS": 0.004, "circuitPort": float(port)},
        "inputs": {"sigmaC": 0.01, "TC": 293.0, "sigmaS": 0.0, "TS": 293.0, "Tenv": 293.0, "penv": 1.2e5,
                   "pCircuit": 1.5e5, "U": 0.0},
    })
    from pvfmu.runner import start_slave

    outputs = [u.variable for u in fmu.md.outputs]
    vrs = [v.valueReference for v in outputs]
    s = start_slave(fmu, scn)
    t = 0.0
    for _ in range(10):
        s.doStep(currentCommunicationPoint=t, communicationStepSize=1e-3)
        t += 1e-3
    before = s.getReal(vrs)
    saved = s.getFMUstate()
    base = scn.inputs_at(0.0)[name]
    s.setReal([fmu.vr[name]], [base + INPUT_DELTAS[name]])
    after = s.getReal(vrs)
    changed = {v.name for v, a, b in zip(outputs, before, after) if a != b}
    expected = declared(fmu)[name] - OTHER_KIND_ONLY[port].get(name, set())
    assert changed == expected, f"circuitPort {port}: changing {name} changed {changed}"
    # And each input this kind of port uses reaches the state through the next step (no
    # input is ignored); the other kind's input is.
    s.doStep(currentCommunicationPoint=t, communicationStepSize=1e-3)
    later = s.getReal(vrs)
    s.setFMUstate(saved)
    s.doStep(currentCommunicationPoint=t, communicationStepSize=1e-3)
    unchanged = s.getReal(vrs)
    s.freeFMUstate(saved)
    assert (later != unchanged) == (name != UNUSED[port]), f"circuitPort {port}: {name}"
    s.terminate()
    s.freeInstance()
