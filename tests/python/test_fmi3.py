"""The FMI 3.0 FMUs (target/fmu/fmi3/): the same shell's other face over the same models.
fmpy validates each and runs it in co-simulation; the paper's three cases give the FMI 2.0
results bit for bit; the calls FMI 3.0 has of its own (its instantiation, `time`, adjoint
derivatives, FMU states) work through fmpy's FMU3Slave, and what the FMUs do not offer is
refused with the reason in the log."""

import ctypes
from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi3 import FMU3Slave, fmi3LogMessageCallback
from fmpy.validation import validate_fmu

from conftest import FMU_DIR
from pvfmu.runner import Fmu, Log, run

FMUS = ["ProtectionValve", "FirstOrderLag", "PressureLimiter", "Compressor", "BrakeCircuit"]
TIME_VR = 1_000_000_000


def path3(name):
    p = FMU_DIR / "fmi3" / f"{name}.fmu"
    if not p.exists():
        pytest.fail(f"{p} does not exist: build it with ./run build")
    return p


@pytest.fixture(scope="module")
def valve3():
    f = Fmu(path3("ProtectionValve"))
    yield f
    f.close()


@pytest.mark.parametrize("name", FMUS)
def test_fmpy_validates_the_fmi3_fmu_and_runs_it_as_the_fmi2_one(name):
    p = path3(name)
    assert validate_fmu(str(p)) == []
    r3 = simulate_fmu(str(p))
    r2 = simulate_fmu(str(FMU_DIR / f"{name}.fmu"))
    assert r3.dtype.names == r2.dtype.names
    assert len(r3) == len(r2) > 10
    for k in r3.dtype.names:
        assert np.array_equal(r3[k], r2[k]), k


@pytest.mark.parametrize("case", ["fill-up", "pressure-limiting", "circuit-defect"])
def test_the_paper_cases_in_fmi3_give_the_fmi2_results_bit_for_bit(fmu, valve3, scenarios, case):
    a = run(fmu, scenarios[case])
    b = run(valve3, scenarios[case], name="pv3")
    for k in a:
        if k != "counters":
            assert np.array_equal(a[k], b[k]), k
    assert a["counters"] == b["counters"]
    assert a["counters"]["solverEvents"] > 10


def started(f, name="pv3", log=None, stop=1.0):
    s = f.slave(name, log or Log())
    s.setupExperiment(startTime=0.0, stopTime=stop)
    s.enterInitializationMode()
    s.exitInitializationMode()
    return s


def test_time_is_the_independent_variable_and_reads_the_fmu_clock(valve3):
    md = valve3.md
    independent = [v for v in md.modelVariables if v.causality == "independent"]
    assert [(v.name, v.valueReference, v.unit) for v in independent] == [("time", TIME_VR, "s")]
    s = started(valve3)
    for k in range(5):
        s.doStep(k * 1e-3, 1e-3)
    assert s.getReal([TIME_VR, valve3.vr["p1"]])[0] == pytest.approx(5e-3, abs=1e-15)
    s.terminate()
    s.freeInstance()


def test_adjoint_derivatives_are_the_transpose_of_the_directional_ones(valve3):
    s = started(valve3)
    for k in range(3):
        s.doStep(k * 1e-3, 1e-3)
    vr = valve3.vr
    unknowns = [vr["der(p1)"], vr["der(p3)"], vr["der(I)"]]
    knowns = [vr["sigmaC"], vr["U"], vr["p1"]]
    jac = np.column_stack([s.getDirectionalDerivative(unknowns, knowns, list(e)) for e in np.eye(3)])
    assert np.count_nonzero(jac) >= 3
    seed = [1.0, -2.0, 0.5]
    adj = s.getAdjointDerivative(unknowns, knowns, seed)
    assert np.allclose(adj, jac.T @ np.array(seed), rtol=1e-12, atol=0.0)
    s.terminate()
    s.freeInstance()


def test_fmu_states_of_fmi3_replay_bit_for_bit(valve3):
    s = started(valve3)
    p2 = valve3.vr["p2"]
    for k in range(10):
        s.doStep(k * 1e-3, 1e-3)
    state = s.getFMUState()
    blob = s.serializeFMUState(state)
    after = []
    for k in range(10, 20):
        s.doStep(k * 1e-3, 1e-3)
        after.append(s.getReal([p2])[0])
    s.setFMUState(s.deserializeFMUState(blob))
    again = []
    for k in range(10, 20):
        s.doStep(k * 1e-3, 1e-3)
        again.append(s.getReal([p2])[0])
    assert after == again
    s.freeFMUState(state)
    s.terminate()
    s.freeInstance()


def test_what_the_fmu_does_not_offer_is_refused_with_the_reason(valve3):
    log = Log()
    s = started(valve3, log=log)
    dll, c = s.dll, s.component
    # a type the FMU has no variables of, a clock, a configuration mode
    values = (ctypes.c_float * 1)()
    vrs = (ctypes.c_uint32 * 1)(valve3.vr["p1"])
    assert dll.fmi3GetFloat32(c, vrs, 1, values, 1) == 3
    assert dll.fmi3EnterConfigurationMode(c) == 3
    # a wrong number of values for scalar variables
    doubles = (ctypes.c_double * 2)()
    assert dll.fmi3GetFloat64(c, vrs, 1, doubles, 2) == 3
    text = "\n".join(m for _, _, _, m in log.messages)
    assert "fmi3GetFloat32: unknown value reference" in text
    assert "fmi3EnterConfigurationMode: not supported: the FMU has no structural parameters" in text
    assert "fmi3GetFloat64: nValues = 2, expected 1" in text
    # after an Error only reading, Reset and FreeInstance lead on; the state names FMI 3.0's
    flags = [ctypes.c_bool() for _ in range(3)]
    last = ctypes.c_double()
    assert dll.fmi3DoStep(c, ctypes.c_double(0.0), ctypes.c_double(1e-3), ctypes.c_bool(True),
                          *[ctypes.byref(f) for f in flags], ctypes.byref(last)) == 3
    assert "fmi3DoStep: not allowed in state error" in log.messages[-1][3]
    s.reset()
    s.freeInstance()


def test_event_mode_and_scheduled_execution_are_refused_at_instantiation(valve3):
    said = []

    def message(env, status, category, text):
        said.append(text.decode())

    for kwargs in [{"eventModeUsed": True}, {"requiredIntermediateVariables": [valve3.vr["p1"]]}]:
        s = FMU3Slave(guid=valve3.md.guid, unzipDirectory=valve3.dir,
                      modelIdentifier="ProtectionValve", instanceName="refused")
        with pytest.raises(Exception, match="Failed to instantiate"):
            s.instantiate(logMessage=message, **kwargs)
    assert "hasEventMode=\"false\"" in said[0]
    assert "no intermediate update" in said[1]
    callback = fmi3LogMessageCallback(message)
    # a handle of its own: fmpy's declares no scheduled execution
    dll = ctypes.CDLL(str(Path(valve3.dir) / "binaries" / "x86_64-linux" / "ProtectionValve.so"))
    dll.fmi3InstantiateScheduledExecution.restype = ctypes.c_void_p
    inst = dll.fmi3InstantiateScheduledExecution(b"se", valve3.md.guid.encode(), b"", False, False,
                                                 None, callback, None, None, None)
    assert inst is None
    assert "no <ScheduledExecution>" in said[-1]


def test_a_wrong_instantiation_token_gives_no_instance_and_says_why(valve3):
    said = []
    s = FMU3Slave(guid="{not-this-one}", unzipDirectory=valve3.dir,
                  modelIdentifier="ProtectionValve", instanceName="token")
    with pytest.raises(Exception, match="Failed to instantiate"):
        s.instantiate(logMessage=lambda env, st, cat, text: said.append(text.decode()))
    assert said == [f'fmi3InstantiateCoSimulation: instantiationToken = "{{not-this-one}}", '
                    f'expected "{valve3.md.guid}"']


def test_the_coupled_system_of_the_fmi3_fmus_gives_the_fmi2_results_bit_for_bit(tmp_path):
    """The pressure-limiting system (compressor, valve, circuit, limiter) packed of the FMI 3.0
    FMUs, by the project's Jacobi master at 10 ms with the output derivatives extrapolating,
    over the .ssd's 150 s."""
    from pvfmu import system

    ssd = system.SYSTEMS / "pressure-limiting" / "SystemStructure.ssd"
    record = ["valve.p1", "valve.p2", "circuit.pReservoir", "limiter.U", "compressor.sigmaC"]
    runs = []
    for folder in (FMU_DIR, FMU_DIR / "fmi3"):
        ssp = system.pack(ssd, [folder / f"{n}.fmu" for n in system.FMU_NAMES],
                          tmp_path / folder.name / "PressureLimiting.ssp")
        runs.append(system.simulate(ssp, 0.01, record=record, every=0.01, extrapolate=True))
    (t2, out2, final2), (t3, out3, final3) = runs
    assert np.array_equal(t2, t3) and t2[-1] == pytest.approx(150.0)
    for k in record:
        assert np.array_equal(np.asarray(out2[k]), np.asarray(out3[k])), k
    # every variable of the FMI 2.0 FMUs at the end; FMI 3.0 has the event indicators beside
    for name, values in final2.items():
        assert {k: final3[name][k] for k in values} == values, name
    assert set(final3["valve"]) - set(final2["valve"]) == {f"eventIndicator{k}" for k in range(1, 7)}
    # the limiter switched the magnet valve: the run exercised the coupling
    assert np.ptp(np.asarray(out3["limiter.U"])) > 0


def test_the_valve_in_fmi3_model_exchange_gives_the_fmi2_results_bit_for_bit(fmu_path, scenarios):
    """fmpy's CVode over the FMI 3.0 valve in model exchange (its six event indicators are
    variables of the description), against the same over the FMI 2.0 one: the first 0.1 s of
    the pressure limiting, where the magnet valve switches and the piston opens."""
    from pvfmu import exchange

    outputs = ["p1", "p2", "p3", "xPV", "xMV", "I"]
    p3 = path3("ProtectionValve")
    md = Fmu(p3).md
    assert md.modelExchange is not None and md.numberOfEventIndicators == 6
    assert [v.name for v in md.modelVariables if v.name.startswith("eventIndicator")] == [
        f"eventIndicator{k}" for k in range(1, 7)]
    scn = scenarios["pressure-limiting"]
    r2, _, counters2 = exchange.simulate(fmu_path, scn, 0.1, outputs=outputs)
    r3, _, counters3 = exchange.simulate(p3, scn, 0.1, outputs=outputs)
    assert len(r3) == len(r2) > 1000
    for k in ["time", *outputs]:
        assert np.array_equal(r3[k], r2[k]), k
    assert counters3 == counters2 and counters3["NumSteps"] > 100
    assert np.ptp(r3["xPV"]) > 1e-3


def test_the_event_indicators_are_read_as_variables(valve3):
    from fmpy.fmi3 import FMU3Model

    vr = 1_000_000_001
    m = FMU3Model(guid=valve3.md.guid, unzipDirectory=valve3.dir, modelIdentifier="ProtectionValve",
                  instanceName="me")
    m.instantiate()
    m.enterInitializationMode()
    m.exitInitializationMode()
    z = (ctypes.c_double * 6)()
    m.getEventIndicators(z, 6)
    assert m.getNumberOfEventIndicators() == 6
    assert m.getFloat64([vr + k for k in range(6)]) == list(z)
    assert any(v != 0.0 for v in z)
    m.terminate()
    m.freeInstance()
    # in co-simulation: of the state at the communication point, once there is one
    log = Log()
    s = valve3.slave("cs", log)
    s.setupExperiment(startTime=0.0, stopTime=1.0)
    s.enterInitializationMode()
    with pytest.raises(Exception):
        s.getReal([vr])
    assert "eventIndicator1 is a function of the state" in log.messages[-1][3]
    s.reset()
    s.setupExperiment(startTime=0.0, stopTime=1.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    s.doStep(0.0, 1e-3)
    assert s.getReal([vr + 1])[0] != 0.0
    s.freeInstance()


# The inputs that make each FMU move, for the runs of the second importer.
MOVING = {"ProtectionValve": {"sigmaC": 0.01}, "FirstOrderLag": {"u": 1.0},
          "PressureLimiter": {"pMeasured": 9e5}, "Compressor": {"pDelivery": 8e5},
          "BrakeCircuit": {"p2": 9e5}}


def ecos_run(path, inputs, steps, h, outputs):
    """Ecos (ecospy, the Ecos platform's co-simulation engine: an FMI 3.0 importer nobody here
    wrote) runs the FMU alone for `steps` steps of `h`, the inputs set before initialisation."""
    from ecospy import EcosSimulation, EcosSimulationStructure

    with EcosSimulationStructure() as structure:
        structure.add_model("m", str(path))
        structure.add_parameter_set("inputs", {f"m::{k}": v for k, v in inputs.items()})
        with EcosSimulation(structure=structure, step_size=h) as sim:
            sim.init(parameter_set="inputs")
            sim.step(steps)
            values = {k: sim.get_real(f"m::{k}") for k in outputs}
            sim.terminate()
    return values


@pytest.mark.parametrize("name", FMUS)
def test_a_second_fmi3_importer_runs_every_fmu_to_fmpys_results(name):
    """Ecos and fmpy's FMU3Slave, making the same calls (the inputs in initialisation mode, no
    stop time, 1000 steps of 1 ms), give every Float64 output bit for bit; fmpy's simulate_fmu,
    which also passes the stop time (the valve then looks ahead past the last point), agrees on
    the valve's pressures within its tolerance."""
    p = path3(name)
    f = Fmu(p)
    outputs = [v.name for v in f.md.modelVariables if v.causality == "output" and v.type == "Float64"]
    inputs = MOVING[name]
    ecos = ecos_run(p, inputs, 1000, 1e-3, outputs)
    s = f.slave("fmpy", Log())
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.setReal([f.vr[k] for k in inputs], list(inputs.values()))
    s.exitInitializationMode()
    t = 0.0
    for _ in range(1000):
        s.doStep(t, 1e-3)
        t += 1e-3
    mine = dict(zip(outputs, s.getReal([f.vr[k] for k in outputs])))
    s.freeInstance()
    f.close()
    assert mine == ecos
    assert any(abs(v) > 0 for v in ecos.values())
    if name == "ProtectionValve":
        r = simulate_fmu(str(p), stop_time=1.0, output_interval=1e-3, start_values=inputs,
                         output=["p1", "p2"])
        for k in ["p1", "p2"]:
            assert ecos[k] == pytest.approx(r[k][-1], rel=1e-6), k
        assert ecos["p2"] > 3e5
