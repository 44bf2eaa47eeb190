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
from pvfmu.runner import Fmu, Log, run, start_slave

FMUS = ["ProtectionValve", "FirstOrderLag", "PressureLimiter", "Compressor", "BrakeCircuit",
        "MultiCircuitValve", "MultiCircuitValve5", "PressureController"]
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


def test_event_mode_of_a_companion_and_scheduled_execution_are_refused_at_instantiation(valve3):
    said = []

    def message(env, status, category, text):
        said.append(text.decode())

    limiter = Fmu(path3("PressureLimiter"))
    for f, kwargs in [(limiter, {"eventModeUsed": True}),
                      (valve3, {"requiredIntermediateVariables": [valve3.vr["p1"]]})]:
        s = FMU3Slave(guid=f.md.guid, unzipDirectory=f.dir,
                      modelIdentifier=f.md.coSimulation.modelIdentifier, instanceName="refused")
        with pytest.raises(Exception, match="Failed to instantiate"):
            s.instantiate(logMessage=message, **kwargs)
    limiter.close()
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


@pytest.mark.parametrize("master", ["jacobi", "gauss-seidel"])
def test_the_coupled_system_of_the_fmi3_fmus_gives_the_fmi2_results_bit_for_bit(tmp_path, master):
    """The pressure-limiting system (compressor, valve, circuit, limiter) packed of the FMI 3.0
    FMUs, by the project's Jacobi and Gauss-Seidel (the .ssd's order) masters at 10 ms with the
    output derivatives extrapolating, over the .ssd's 150 s."""
    from pvfmu import system

    ssd = system.SYSTEMS / "pressure-limiting" / "SystemStructure.ssd"
    record = ["valve.p1", "valve.p2", "circuit.pReservoir", "limiter.U", "compressor.sigmaC"]
    runs = []
    for folder in (FMU_DIR, FMU_DIR / "fmi3"):
        ssp = system.pack(ssd, [folder / f"{n}.fmu" for n in system.FMU_NAMES],
                          tmp_path / folder.name / "PressureLimiting.ssp")
        runs.append(system.simulate(ssp, 0.01, record=record, every=0.01, extrapolate=True,
                                    master=master))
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
          "BrakeCircuit": {"p2": 9e5}, "MultiCircuitValve": {"sigmaC": 0.02},
          "MultiCircuitValve5": {"sigmaC": 0.02},
          "PressureController": {"pMeasured": 8e5, "pSupply": 11.5e5}}


def ecos_run(path, inputs, steps, h, outputs):
    """Ecos (ecospy, the Ecos platform's co-simulation engine: an FMI 3.0 importer nobody here
    wrote) runs the FMU alone for `steps` steps of `h`, the inputs set before initialisation."""
    from ecospy import EcosSimulation, EcosSimulationStructure

    with EcosSimulationStructure() as structure:
        structure.add_model("m", str(path))
        structure.add_parameter_set("inputs", {f"m::{k}": v for k, v in inputs.items()})
        with EcosSimulation(structure=structure, step_size=h) as sim:
            sim.init(parameter_set="inputs")
            values = []
            for _ in range(steps):
                sim.step(1)
                values.append({k: sim.get_real(f"m::{k}") for k in outputs})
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
    mine = []
    for _ in range(1000):
        s.doStep(t, 1e-3)
        t += 1e-3
        mine.append(dict(zip(outputs, s.getReal([f.vr[k] for k in outputs]))))
    s.freeInstance()
    f.close()
    assert len(ecos) == len(mine) == 1000
    differ = [i for i, (a, b) in enumerate(zip(mine, ecos)) if a != b]
    assert differ == [], f"{len(differ)} points differ, the first at step {differ[:1]}"
    assert any(abs(v) > 0 for v in ecos[-1].values())
    assert ecos[0] != ecos[-1]  # the outputs move over the run
    if name == "ProtectionValve":
        r = simulate_fmu(str(p), stop_time=1.0, output_interval=1e-3, start_values=inputs,
                         output=["p1", "p2"])
        assert len(r) == 1001
        for k in ["p1", "p2"]:
            at_points = np.array([e[k] for e in ecos])
            assert at_points == pytest.approx(r[k][1:], rel=1e-6), k
        assert ecos[-1]["p2"] > 3e5


# Every function of fmi3Functions.h with its arguments after the instance, as ctypes types (p:
# a pointer, z: size_t, d: double, b: bool, u: a value reference), for calls made with NULL
# and zero everywhere. The instantiation functions and fmi3GetVersion take no instance.
P, Z, D, B, U = ctypes.c_void_p, ctypes.c_size_t, ctypes.c_double, ctypes.c_bool, ctypes.c_uint32
ARRAY_IO = [P, Z, P, Z]  # valueReferences, nValueReferences, values, nValues
SIGNATURES = {
    "fmi3SetDebugLogging": [B, Z, P], "fmi3FreeInstance": [],
    "fmi3EnterInitializationMode": [B, D, D, B, D], "fmi3ExitInitializationMode": [],
    "fmi3EnterEventMode": [], "fmi3Terminate": [], "fmi3Reset": [],
    **{f"fmi3{io}{t}": ARRAY_IO for io in ("Get", "Set") for t in (
        "Float32", "Float64", "Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64",
        "UInt64", "Boolean", "String")},
    "fmi3GetBinary": [P, Z, P, P, Z], "fmi3SetBinary": [P, Z, P, P, Z],
    "fmi3GetClock": [P, Z, P], "fmi3SetClock": [P, Z, P],
    "fmi3GetNumberOfVariableDependencies": [U, P], "fmi3GetVariableDependencies": [U, P, P, P, P, Z],
    "fmi3GetFMUState": [P], "fmi3SetFMUState": [P], "fmi3FreeFMUState": [P],
    "fmi3SerializedFMUStateSize": [P, P], "fmi3SerializeFMUState": [P, P, Z],
    "fmi3DeserializeFMUState": [P, Z, P],
    "fmi3GetDirectionalDerivative": [P, Z, P, Z, P, Z, P, Z],
    "fmi3GetAdjointDerivative": [P, Z, P, Z, P, Z, P, Z],
    "fmi3EnterConfigurationMode": [], "fmi3ExitConfigurationMode": [],
    "fmi3GetIntervalDecimal": [P, Z, P, P], "fmi3GetIntervalFraction": [P, Z, P, P, P],
    "fmi3GetShiftDecimal": [P, Z, P], "fmi3GetShiftFraction": [P, Z, P, P],
    "fmi3SetIntervalDecimal": [P, Z, P], "fmi3SetIntervalFraction": [P, Z, P, P],
    "fmi3SetShiftDecimal": [P, Z, P], "fmi3SetShiftFraction": [P, Z, P, P],
    "fmi3EvaluateDiscreteStates": [], "fmi3UpdateDiscreteStates": [P, P, P, P, P, P],
    "fmi3EnterContinuousTimeMode": [], "fmi3CompletedIntegratorStep": [B, P, P],
    "fmi3SetTime": [D], "fmi3SetContinuousStates": [P, Z],
    "fmi3GetContinuousStateDerivatives": [P, Z], "fmi3GetEventIndicators": [P, Z],
    "fmi3GetContinuousStates": [P, Z], "fmi3GetNominalsOfContinuousStates": [P, Z],
    "fmi3GetNumberOfEventIndicators": [P], "fmi3GetNumberOfContinuousStates": [P],
    "fmi3EnterStepMode": [], "fmi3GetOutputDerivatives": [P, Z, P, P, Z],
    "fmi3DoStep": [D, D, B, P, P, P, P], "fmi3ActivateModelPartition": [U, D],
}
NOT_ON_AN_INSTANCE = ["fmi3GetVersion", "fmi3InstantiateModelExchange", "fmi3InstantiateCoSimulation",
                      "fmi3InstantiateScheduledExecution"]


def own_handle(name):
    """The FMU's binary under a ctypes handle of its own (fmpy's declares only what it calls)."""
    f = Fmu(path3(name))
    return f, ctypes.CDLL(str(Path(f.dir) / "binaries" / "x86_64-linux" / f"{name}.so"))


@pytest.mark.parametrize("name", FMUS)
def test_every_fmi3_function_refuses_a_null_or_foreign_instance(name):
    """All 75 functions: with NULL for the instance (and NULL or zero for every other argument)
    each answers fmi3Error or does nothing, and so with a pointer that is not an instance of
    the FMU; nothing crashes. The table above covers the binary's exports exactly."""
    import subprocess

    f, dll = own_handle(name)
    binary = Path(f.dir) / "binaries" / "x86_64-linux" / f"{name}.so"
    nm = subprocess.run(["nm", "-D", "--defined-only", str(binary)], capture_output=True, text=True,
                        check=True).stdout
    # (an AddressSanitizer build exports the sanitizer's symbols beside: only fmi3's count)
    exported = sorted(w for w in (line.split()[-1] for line in nm.splitlines() if line.strip())
                      if w.startswith("fmi3"))
    assert sorted([*SIGNATURES, *NOT_ON_AN_INSTANCE]) == exported
    foreign = ctypes.create_string_buffer(256)
    for fn, args in SIGNATURES.items():
        func = getattr(dll, fn)
        func.argtypes = [P, *args]
        func.restype = None if fn == "fmi3FreeInstance" else ctypes.c_int
        for instance in (None, ctypes.addressof(foreign)):
            status = func(instance, *[t() for t in args])
            assert status in (None, 3), f"{fn}: {status}"
    f.close()


@pytest.mark.parametrize("name", FMUS)
def test_fmi3_arrays_announced_but_null_are_refused_with_the_reason(name):
    """On a live instance: every array function given NULL for an array of one element answers
    fmi3Error and names the array, and the instance is then in the error state."""
    f, dll = own_handle(name)
    said = []
    callback = fmi3LogMessageCallback(lambda env, st, cat, text: said.append(text.decode()))
    inst_fn = dll.fmi3InstantiateCoSimulation
    inst_fn.restype = P
    inst_fn.argtypes = [ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p, B, B, B, B, P, Z, P,
                        fmi3LogMessageCallback, P]
    for fn in ["fmi3GetFloat64", "fmi3SetFloat64", "fmi3GetInt32", "fmi3GetBoolean", "fmi3SetString"]:
        c = inst_fn(b"nulls", f.md.guid.encode(), b"", False, False, False, False, None, 0, None,
                    callback, None)
        assert c
        func = getattr(dll, fn)
        func.argtypes = [P, *ARRAY_IO]
        vr = (ctypes.c_uint32 * 1)(f.md.modelVariables[0].valueReference)
        assert func(c, vr, 1, None, 1) == 3, fn
        assert said[-1] == f"{fn}: value is NULL but 1 elements were announced", said[-1]
        free = dll.fmi3FreeInstance
        free.argtypes = [P]
        free.restype = None
        free(c)
    f.close()


def event_mode_run(f, scn, stop, early=True, outputs=("p1", "p2", "xPV", "xMV")):
    """The scenario through fmpy's FMU3Slave with Event Mode, on the 1 ms grid: after a step
    that ends early, Event Mode (enter, update, back to Step Mode) and the rest of the step.
    Returns the outputs at the grid points and the times the steps ended early."""
    m = FMU3Slave(guid=f.md.guid, unzipDirectory=f.dir, modelIdentifier="ProtectionValve",
                  instanceName="event-mode")
    m.instantiate(eventModeUsed=True, earlyReturnAllowed=early)
    m.enterInitializationMode(startTime=0.0, stopTime=scn.stop_time)
    for k, v in {**scn.parameters, **scn.start}.items():
        m.setFloat64([f.vr[k]], [v])
    u = scn.inputs_at(0.0)
    m.setFloat64([f.vr[k] for k in u], list(u.values()))
    m.exitInitializationMode()
    m.updateDiscreteStates()
    m.enterStepMode()
    vrs = [f.vr[k] for k in outputs]
    rows, early_at, t = [m.getFloat64(vrs)], [], 0.0
    for k in range(1, int(round(stop / 1e-3)) + 1):
        target = k * 1e-3
        u = scn.inputs_at(t)
        m.setFloat64([f.vr[k] for k in u], list(u.values()))
        while True:
            event, terminate, returned_early, last = m.doStep(t, target - t)
            assert not terminate and event == returned_early
            if not returned_early:
                t = target
                break
            assert t < last < target
            early_at.append(last)
            t = last
            m.enterEventMode()
            m.updateDiscreteStates()
            m.enterStepMode()
        rows.append(m.getFloat64(vrs))
    m.terminate()
    m.freeInstance()
    return np.array(rows), early_at


def test_event_mode_returns_early_at_every_located_event_and_changes_no_result(fmu, valve3, scenarios):
    """The pressure limiting's 0.5 s with Event Mode: fmi3DoStep ends at each event the FMI 2.0
    run locates (its log's times, printed to 1e-9 s), 880 of them, and the outputs at the grid
    points are those of the FMI 2.0 run bit for bit (the solver takes the same steps: the one
    to an event ends on it); without early returns the steps reach their ends, alike."""
    import re

    scn = scenarios["pressure-limiting"]
    outputs = ["p1", "p2", "xPV", "xMV"]
    log = Log()
    s = start_slave(fmu, scn, name="events2", log=log, logging_on=True)
    vrs = [fmu.vr[k] for k in outputs]
    reference, t = [s.getReal(vrs)], 0.0
    for k in range(1, 501):
        u = scn.inputs_at(t)
        s.setReal([fmu.vr[k] for k in u], list(u.values()))
        s.doStep(t, k * 1e-3 - t)
        t = k * 1e-3
        reference.append(s.getReal(vrs))
    s.terminate()
    s.freeInstance()
    located = [float(m.group(1)) for _, _, _, text in log.messages
               for m in [re.match(r"t = ([0-9.]+) s: .* crossed", text)] if m]
    rows, early_at = event_mode_run(valve3, scn, 0.5)
    assert len(early_at) == len(located) == 880
    assert np.max(np.abs(np.array(early_at) - np.array(located))) <= 5e-10
    assert np.array_equal(rows, np.array(reference))
    rows_late, none = event_mode_run(valve3, scn, 0.5, early=False)
    assert none == [] and np.array_equal(rows_late, np.array(reference))


def test_an_event_mode_state_is_refused_by_an_instance_without_event_mode(valve3):
    m = FMU3Slave(guid=valve3.md.guid, unzipDirectory=valve3.dir, modelIdentifier="ProtectionValve",
                  instanceName="with")
    m.instantiate(eventModeUsed=True, earlyReturnAllowed=True)
    m.enterInitializationMode(startTime=0.0)
    m.exitInitializationMode()
    blob = m.serializeFMUState(m.getFMUState())
    log = Log()
    s = valve3.slave("without", log)
    with pytest.raises(Exception):
        s.setFMUState(s.deserializeFMUState(blob))
    assert "in phase eventMode, which a co-simulation instance does not have" in log.messages[-1][3]
    s.freeInstance()
    m.freeInstance()
