"""The FMI shell's behaviour, the same for every FMU built from it (the valve and the shell's
small test FMU): the state machine, bad arguments, FMU states, reset, instantiation, random
call sequences and fmpy's validation. Parametrised over the FMUs, through fmpy."""

import ctypes
import math
import random

import numpy as np
import pytest
from fmpy.validation import validate_fmu

from conftest import FMU_DIR
from pvfmu.runner import Fmu, Log

from calls import DISCARD, ERROR, WARNING, status_of  # noqa: F401

# What each FMU offers the generic tests: an input with a value that moves it, an output, a
# parameter with another legal value, an output whose start value is settable, the outputs
# compared between runs. Every FMU of the workspace is here.
FMUS = {
    "ProtectionValve": dict(input="U", drive={}, output="p1", param="kappa", param_value=1.3,
                            start="p1", start_value=8e5, readings=("p1", "p2", "xPV", "xMV", "T2")),
    "FirstOrderLag": dict(input="u", drive={"u": 1.0}, output="y", param="K", param_value=2.0,
                          start="y", start_value=0.5, readings=("y",)),
    # no output whose start is set: a second parameter stands in for it
    "PressureLimiter": dict(input="pMeasured", drive={"pMeasured": 9e5}, output="U", param="target",
                            param_value=8e5, start="band", start_value=0.2e5, readings=("U",)),
    "Compressor": dict(input="pDelivery", drive={}, output="mDelivered", param="fillFactor",
                       param_value=0.8, start="pCutIn", start_value=10e5, readings=("mDelivered",)),
    "BrakeCircuit": dict(input="p2", drive={"p2": 9e5}, output="pReservoir", param="VBrake",
                         param_value=0.002, start="pReservoirStart", start_value=7e5,
                         readings=("pReservoir", "pBrake", "mTaken")),
    "MultiCircuitValve": dict(input="sigmaC", drive={"sigmaC": 0.02}, output="gallery.p1",
                              param="gallery.V1", param_value=3e-3, start="gallery.p1",
                              start_value=6e5,
                              readings=("gallery.p1", "element[1].p2", "element[2].xPV", "mSupply")),
    "MultiCircuitValve5": dict(input="sigmaC", drive={"sigmaC": 0.02}, output="gallery.p1",
                               param="gallery.V1", param_value=3e-3, start="gallery.p1",
                               start_value=6e5,
                               readings=("gallery.p1", "element[1].p2", "element[5].xPV", "mSupply")),
    # no output whose start is set: a parameter stands in for it
    "PressureController": dict(input="pMeasured", drive={"pMeasured": 8.0e5, "pSupply": 11.5e5}, output="U",
                               param="target", param_value=8e5, start="ceiling", start_value=0.2e5,
                               readings=("U", "deadTimeShift")),
}


@pytest.fixture(scope="module", params=list(FMUS))
def any_fmu(request):
    path = FMU_DIR / f"{request.param}.fmu"
    if not path.exists():
        pytest.fail(f"{path} does not exist: build it with ./run build")
    f = Fmu(path)
    f.d = FMUS[request.param]
    yield f
    f.close()


def to_phase(s, f, phase):
    """From a fresh or reset instance to one of the standard's states."""
    if phase == "instantiated":
        return
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    if phase == "initializationMode":
        return
    for k, v in f.d["drive"].items():
        s.setReal([f.vr[k]], [v])
    s.exitInitializationMode()
    if phase == "stepComplete":
        return
    s.doStep(0.0, 1e-3)
    s.terminate()  # "terminated"


def steps(s, f, n, h=1e-3, t0=0.0):
    vrs = [f.vr[k] for k in f.d["readings"]]
    out, t = [], t0
    for _ in range(n):
        s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        out.append(s.getReal(vrs))
    return np.array(out), t


def assert_in_error_state(s, f):
    """After fmi2Error only reading, fmi2SetFMUstate, fmi2Reset and fmi2FreeInstance remain."""
    assert status_of(s.doStep, 0.0, 1e-3) == ERROR
    assert status_of(s.setReal, [f.vr[f.d["input"]]], [1.0]) == ERROR
    assert status_of(s.exitInitializationMode) == ERROR
    s.getReal([f.vr[f.d["output"]]])  # values stay readable for debugging


ILLEGAL = [
    ("instantiated", "fmi2DoStep", lambda s, f: s.doStep(0.0, 1e-3)),
    ("instantiated", "fmi2ExitInitializationMode", lambda s, f: s.exitInitializationMode()),
    ("instantiated", "fmi2GetReal", lambda s, f: s.getReal([f.vr[f.d["output"]]])),
    ("instantiated", "fmi2Terminate", lambda s, f: s.terminate()),
    ("initializationMode", "fmi2SetupExperiment", lambda s, f: s.setupExperiment(startTime=0.0)),
    ("initializationMode", "fmi2DoStep", lambda s, f: s.doStep(0.0, 1e-3)),
    ("stepComplete", "fmi2EnterInitializationMode", lambda s, f: s.enterInitializationMode()),
    ("stepComplete", "fmi2SetReal", lambda s, f: s.setReal([f.vr[f.d["param"]]], [f.d["param_value"]])),
    ("stepComplete", "fmi2SetReal", lambda s, f: s.setReal([f.vr[f.d["start"]]], [f.d["start_value"]])),
    ("terminated", "fmi2DoStep", lambda s, f: s.doStep(1e-3, 1e-3)),
    ("terminated", "fmi2SetReal", lambda s, f: s.setReal([f.vr[f.d["input"]]], [1.0])),
]


@pytest.mark.parametrize("phase,name,call", ILLEGAL, ids=[f"{p}-{n}-{i}" for i, (p, n, _) in enumerate(ILLEGAL)])
def test_illegal_calls_give_error_say_why_and_lead_to_the_error_state(any_fmu, phase, name, call):
    f = any_fmu
    log = Log()
    s = f.slave("seq", log)
    to_phase(s, f, phase)
    assert status_of(call, s, f) == ERROR
    assert any(f"{name}" in m and ("not allowed in state" in m or "cannot be set" in m)
               for *_, m in log.messages), log.text()
    assert all(n == "seq" for n, *_ in log.messages)
    assert_in_error_state(s, f)
    s.reset()
    to_phase(s, f, "stepComplete")
    s.doStep(0.0, 1e-3)
    s.freeInstance()


def test_bad_step_arguments_give_error(any_fmu):
    f = any_fmu
    for t, h in [(0.5, 1e-3), (0.0, -1e-3), (0.0, 0.0), (math.nan, 1e-3), (0.0, math.inf)]:
        s = f.slave("steps")
        to_phase(s, f, "stepComplete")
        assert status_of(s.doStep, t, h) == ERROR, (t, h)
        assert_in_error_state(s, f)
        s.freeInstance()
    # The stop time is a limit.
    s = f.slave("stop")
    s.setupExperiment(startTime=0.0, stopTime=1e-3)
    s.enterInitializationMode()
    s.exitInitializationMode()
    s.doStep(0.0, 1e-3)
    assert status_of(s.doStep, 1e-3, 1e-3) == ERROR
    s.freeInstance()


def test_a_saved_state_leads_out_of_the_error_state(any_fmu):
    f = any_fmu
    s = f.slave("restore")
    to_phase(s, f, "stepComplete")
    s.doStep(0.0, 1e-3)
    saved = s.getFMUstate()
    assert status_of(s.getReal, [99999]) == ERROR
    assert_in_error_state(s, f)
    s.setFMUstate(saved)
    s.doStep(1e-3, 1e-3)
    s.freeFMUstate(saved)
    s.freeInstance()


GENERIC_BAD_VALUES = [
    ("unknown Real value reference 99999", lambda s, f: s.getReal([99999])),
    ("unknown Integer value reference", lambda s, f: s.getInteger([f.vr[f.d["output"]]])),
    ("fmi2GetBoolean", lambda s, f: s.getBoolean([1])),
    ("fmi2GetString", lambda s, f: s.getString([1])),
    ("is not finite", lambda s, f: s.setReal([f.vr[f.d["input"]]], [math.nan])),
    ("= inf is not finite", lambda s, f: s.setReal([f.vr[f.d["input"]]], [math.inf])),
]


@pytest.mark.parametrize("needle,call", GENERIC_BAD_VALUES, ids=[n for n, _ in GENERIC_BAD_VALUES])
def test_bad_references_and_values_give_error_and_write_nothing(any_fmu, needle, call):
    f = any_fmu
    log = Log()
    s = f.slave("values", log)
    to_phase(s, f, "stepComplete")
    before = s.getReal([f.vr[f.d["input"]]])
    assert status_of(call, s, f) == ERROR
    assert any(needle in m for *_, m in log.messages), log.text()
    assert s.getReal([f.vr[f.d["input"]]]) == before
    s.freeInstance()


def test_zero_length_calls_are_fine(any_fmu):
    f = any_fmu
    s = f.slave("zero")
    to_phase(s, f, "stepComplete")
    assert s.getReal([]) == []
    s.setReal([], [])
    s.setInteger([], [])
    s.setBoolean([], [])
    s.setString([], [])
    assert s.getInteger([]) == []
    s.doStep(0.0, 1e-3)
    s.freeInstance()


def test_reset_and_rerun_reproduce_bit_for_bit(any_fmu):
    f = any_fmu
    s = f.slave("rerun")
    to_phase(s, f, "stepComplete")
    a, _ = steps(s, f, 300)
    s.reset()
    to_phase(s, f, "stepComplete")
    b, _ = steps(s, f, 300)
    s.freeInstance()
    assert np.array_equal(a, b)
    assert np.ptp(a[:, 0]) > 0  # the run moves: the comparison means something


def test_saved_and_serialised_states_replay_bit_for_bit(any_fmu):
    f = any_fmu
    s = f.slave("replay")
    to_phase(s, f, "stepComplete")
    _, t = steps(s, f, 50)
    saved = s.getFMUstate()
    blob = bytes(s.serializeFMUstate(saved))
    ahead, _ = steps(s, f, 100, t0=t)
    s.setFMUstate(saved)
    again, _ = steps(s, f, 100, t0=t)
    s.setFMUstate(s.deSerializeFMUstate(blob))
    third, _ = steps(s, f, 100, t0=t)
    s.freeFMUstate(saved)
    s.freeInstance()
    assert np.array_equal(ahead, again) and np.array_equal(ahead, third)


def test_corrupted_or_truncated_state_is_refused(any_fmu):
    f = any_fmu
    log = Log()
    s = f.slave("corrupt", log)
    to_phase(s, f, "stepComplete")
    s.doStep(0.0, 1e-3)
    blob = bytearray(s.serializeFMUstate(s.getFMUstate()))
    bad = [bytes(blob[: len(blob) // 2]), bytes(blob[:10]), b"", bytes(blob) + b"x"]
    flipped = bytearray(blob)
    flipped[len(flipped) // 2] ^= 0xFF
    bad.append(bytes(flipped))
    foreign = bytearray(blob)
    foreign[20] ^= 0x01  # inside the GUID
    bad.append(bytes(foreign))
    for b in bad:
        assert status_of(s.deSerializeFMUstate, b) == ERROR
    assert any("refused" in m for *_, m in log.messages), log.text()
    assert status_of(s.doStep, 1e-3, 1e-3) == ERROR
    s.setFMUstate(s.deSerializeFMUstate(bytes(blob)))
    s.doStep(1e-3, 1e-3)
    s.freeInstance()


def test_wrong_guid_and_null_name_give_no_instance(any_fmu):
    f = any_fmu
    lib = ctypes.CDLL(f"{f.dir}/binaries/linux64/{f.md.coSimulation.modelIdentifier}.so")
    lib.fmi2Instantiate.restype = ctypes.c_void_p
    log = Log()
    log.attach("x")
    args = (ctypes.c_int(1), b"{wrong}", b"file:///tmp", ctypes.byref(log.callbacks), 0, 0)
    assert lib.fmi2Instantiate(b"x", *args) is None
    assert any("fmuGUID" in m for *_, m in log.messages)
    good = (ctypes.c_int(1), f.md.guid.encode(), None, ctypes.byref(log.callbacks), 0, 0)
    assert lib.fmi2Instantiate(None, *good) is None
    assert lib.fmi2Instantiate(b"  ", *good) is None
    # fmi2ModelExchange: an instance exactly when the model description offers it.
    me = (ctypes.c_int(0), f.md.guid.encode(), None, ctypes.byref(log.callbacks), 0, 0)
    c = lib.fmi2Instantiate(b"me", *me)
    assert (c is not None) == (f.md.modelExchange is not None)
    lib.fmi2FreeInstance.argtypes = [ctypes.c_void_p]
    if c:
        lib.fmi2FreeInstance(ctypes.c_void_p(c))
    other = (ctypes.c_int(2), f.md.guid.encode(), None, ctypes.byref(log.callbacks), 0, 0)
    assert lib.fmi2Instantiate(b"other", *other) is None
    c = lib.fmi2Instantiate(b"ok", *good)
    assert c
    lib.fmi2FreeInstance.argtypes = [ctypes.c_void_p]
    lib.fmi2FreeInstance(ctypes.c_void_p(c))
    lib.fmi2FreeInstance(None)


@pytest.mark.warnings_expected
def test_log_categories_of_the_model_description_are_taken_and_unknown_ones_warned(any_fmu, fmi_warnings):
    f = any_fmu
    log = Log()
    s = f.slave("cats", log)
    names = [c for c in f.md.logCategories]
    names = [getattr(c, "name", c) for c in names]
    assert names[-5:] == ["logStatusWarning", "logStatusDiscard", "logStatusError",
                          "logStatusFatal", "logAll"]
    s.setDebugLogging(True, names)
    assert not log.messages
    assert status_of(s.setDebugLogging, True, ["noSuchCategory"]) == WARNING
    assert fmi_warnings == [("cats", "fmi2SetDebugLogging")]
    assert any(st == WARNING and "noSuchCategory" in m for _, st, _, m in log.messages), log.text()
    to_phase(s, f, "stepComplete")  # a Warning leaves the instance usable
    s.doStep(0.0, 1e-3)
    s.freeInstance()


def random_call(rng, s, f, vrs, saved):
    """One call of a random kind with random, often wrong, arguments."""
    pick = rng.random
    value = rng.choice([0.0, 1.0, -1.0, 1e300, -1e-300, math.nan, math.inf, 2.5e5, 293.0])
    kind = rng.randrange(12)
    if kind == 0:
        s.setupExperiment(tolerance=rng.choice([None, 1e-6, 1e-300, 0.5]), startTime=rng.choice([0.0, 1.0]))
    elif kind == 1:
        s.enterInitializationMode()
    elif kind == 2:
        s.exitInitializationMode()
    elif kind == 3:
        s.doStep(rng.choice([0.0, 1e-3, s._t]), rng.choice([1e-3, 1e-2, -1.0, 0.0, math.nan]))
    elif kind == 4:
        s.getReal(rng.sample(vrs, k=rng.randint(0, len(vrs))) + ([99999] if pick() < 0.2 else []))
    elif kind == 5:
        vr = rng.choice(vrs)
        s.setReal([vr], [value])
    elif kind == 6:
        saved.append(s.getFMUstate())
    elif kind == 7 and saved:
        s.setFMUstate(rng.choice(saved))
    elif kind == 8 and saved:
        blob = bytearray(s.serializeFMUstate(rng.choice(saved)))
        if pick() < 0.5 and blob:
            blob[rng.randrange(len(blob))] ^= 0xFF
        s.deSerializeFMUstate(bytes(blob))
    elif kind == 9:
        s.reset()
    elif kind == 10:
        s.terminate()
    else:
        s.setDebugLogging(pick() < 0.5, rng.sample([c.name if hasattr(c, "name") else c for c in f.md.logCategories] + ["bogus"], k=2))


@pytest.mark.warnings_expected
def test_random_call_sequences_never_crash_and_every_failure_says_why(any_fmu):
    f = any_fmu
    vrs = [v.valueReference for v in f.md.modelVariables if v.type == "Real"]
    rng = random.Random(20261217)
    for run in range(20):
        log = Log()
        s = f.slave(f"random{run}", log)
        s._t = 0.0
        saved = []
        for _ in range(60):
            before = len(log.messages)
            status = status_of(random_call, rng, s, f, vrs, saved)
            assert status in (0, 1, 2, 3), status
            if status != 0:
                assert len(log.messages) > before, "a non-OK status without a log line"
        for st in saved:
            s.freeFMUstate(st)
        # Whatever happened, fmi2Reset leads back to a run like a fresh one.
        s.reset()
        to_phase(s, f, "stepComplete")
        a, _ = steps(s, f, 20)
        s.freeInstance()
        fresh = f.slave("fresh")
        to_phase(fresh, f, "stepComplete")
        b, _ = steps(fresh, f, 20)
        fresh.freeInstance()
        assert np.array_equal(a, b)


def test_fmpy_validates_the_fmu(any_fmu):
    assert validate_fmu(any_fmu.path) == []


def test_the_fmu_carries_its_own_documentation_page(any_fmu):
    """documentation/index.html: what the model is, the platforms it ships for, and every
    variable with its value reference, unit and description."""
    import html
    import zipfile

    with zipfile.ZipFile(any_fmu.path) as z:
        page = html.unescape(z.read("documentation/index.html").decode())
        binaries = {n.split("/")[1] for n in z.namelist() if n.startswith("binaries/") and n.count("/") == 2}
    assert "What the model is" in page and any_fmu.md.modelName in page
    for platform in binaries:
        assert f"binaries/{platform}" in page
    for v in any_fmu.md.modelVariables:
        assert f"<code>{v.name}</code></td><td>{v.valueReference}</td>" in page, v.name
        assert v.description and v.description in page, v.name
    # The valve and its companions ship for every platform; the shell's test FMU for Linux.
    expected = {"linux64"} if any_fmu.md.modelName == "FirstOrderLag" else {"linux64", "win64", "aarch64-linux", "darwin64"}
    assert binaries == expected
