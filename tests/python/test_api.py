"""The valve FMU through fmpy's FMU2Slave: its own bad values, parameter rules, FMU states of
its scenarios across instances and processes, threads, Discard, logging and hybrid states. The
shell's behaviour common to every FMU is in test_shell.py."""

import math
import os
import subprocess
import sys
import threading
from pathlib import Path

import numpy as np
import pytest

from pvfmu.runner import Log, run, start_slave

from calls import DISCARD, ERROR, WARNING, status_of  # noqa: F401


def fresh(fmu, log=None, name="api"):
    s = fmu.slave(name, log)
    s.setupExperiment(startTime=0.0)
    return s


def steps(s, fmu, n, h=1e-3, t0=0.0, names=("p1", "p2", "xPV", "xMV", "T2")):
    vrs = [fmu.vr[k] for k in names]
    out = []
    t = t0
    for _ in range(n):
        s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        out.append(s.getReal(vrs))
    return np.array(out), t


def to_phase(s, phase):
    """From a fresh or reset instance to one of the standard's states."""
    if phase == "instantiated":
        return
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    if phase == "initializationMode":
        return
    s.exitInitializationMode()
    if phase == "stepComplete":
        return
    s.doStep(0.0, 1e-3)
    s.terminate()  # "terminated"


BAD_VALUES = [
    ("unknown Real value reference 99999", lambda s, f: s.getReal([99999])),
    ("unknown Integer value reference", lambda s, f: s.getInteger([f.vr["p1"]])),
    ("fmi2GetBoolean", lambda s, f: s.getBoolean([1])),
    ("fmi2GetString", lambda s, f: s.getString([1])),
    ("is not finite", lambda s, f: s.setReal([f.vr["sigmaC"], f.vr["TC"]], [0.02, math.nan])),
    ("T2 is calculated by the FMU and cannot be set", lambda s, f: s.setReal([f.vr["T2"]], [300.0])),
    ("U = inf is not finite", lambda s, f: s.setReal([f.vr["U"]], [math.inf])),
]


@pytest.mark.parametrize("needle,call", BAD_VALUES, ids=[n for n, _ in BAD_VALUES])
def test_bad_references_and_values_give_error_and_write_nothing(fmu, needle, call):
    log = Log()
    s = fmu.slave("values", log)
    to_phase(s, "stepComplete")
    inputs = [fmu.vr[k] for k in ("sigmaC", "TC", "penv", "U")]
    before = s.getReal(inputs)
    assert status_of(call, s, fmu) == ERROR
    assert any(needle in m for *_, m in log.messages), log.text()
    assert s.getReal(inputs) == before  # nothing of the failed call was written
    s.freeInstance()


def test_parameter_violations_are_all_reported_at_exit_initialization(fmu):
    log = Log()
    s = fresh(fmu, log)
    s.setReal([fmu.vr["V2"], fmu.vr["alphaPV"], fmu.vr["xMVmax"]], [0.0, 2.0, 1e-4])
    s.enterInitializationMode()
    assert status_of(s.exitInitializationMode) == ERROR
    text = log.text()
    for name in ["V2", "alphaPV", "xMVmax"]:
        assert f"parameter {name}" in text, text
    assert "3 parameter violation(s)" in text
    s.reset()  # the standard's way out of Error
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    s.freeInstance()


def _limiting(fmu, scenarios):
    return start_slave(fmu, scenarios["pressure-limiting"])


def _limiting_steps(s, fmu, scn, t0, n, h=1e-3):
    vrs = [fmu.vr[k] for k in ("p1", "p2", "p3", "xPV", "xMV", "I")]
    out, t = [], t0
    for _ in range(n):
        u = scn.inputs_at(t)
        s.setReal([fmu.vr["U"]], [u["U"]])
        s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        out.append(s.getReal(vrs))
    return np.array(out), t


def test_get_and_set_state_replays_bit_for_bit(fmu, scenarios):
    scn = scenarios["pressure-limiting"]
    s = _limiting(fmu, scenarios)
    _, t = _limiting_steps(s, fmu, scn, 0.0, 100)
    state = s.getFMUstate()
    a, _ = _limiting_steps(s, fmu, scn, t, 150)
    s.setFMUstate(state)
    b, _ = _limiting_steps(s, fmu, scn, t, 150)
    s.freeFMUstate(state)
    assert np.array_equal(a, b)
    # A serialised state round-trips inside the process too.
    blob = s.serializeFMUstate(s.getFMUstate())
    st2 = s.deSerializeFMUstate(blob)
    assert s.serializeFMUstate(st2) == blob
    s.freeInstance()


CHILD = r"""
import sys
sys.path.insert(0, {python!r})
import numpy as np
from pvfmu.runner import Fmu
from pvfmu.scenario import Scenario
fmu = Fmu({fmu!r})
scn = Scenario.load("pressure-limiting")
s = fmu.slave("child")
s.setupExperiment(startTime=0.0, stopTime=scn.stop_time)
s.enterInitializationMode(); s.exitInitializationMode()
blob = open({blob!r}, "rb").read()
s.setFMUstate(s.deSerializeFMUstate(blob))
vrs = [fmu.vr[k] for k in ("p1", "p2", "p3", "xPV", "xMV", "I")]
t = {t!r}
rows = []
for _ in range(150):
    s.setReal([fmu.vr["U"]], [scn.inputs_at(t)["U"]])
    s.doStep(currentCommunicationPoint=t, communicationStepSize=1e-3)
    t += 1e-3
    rows.append(s.getReal(vrs))
np.save({out!r}, np.array(rows))
s.freeInstance()
"""


def test_serialised_state_continues_identically_in_another_process(fmu, scenarios, tmp_path):
    scn = scenarios["pressure-limiting"]
    s = _limiting(fmu, scenarios)
    _, t = _limiting_steps(s, fmu, scn, 0.0, 100)
    blob = bytes(s.serializeFMUstate(s.getFMUstate()))
    here, _ = _limiting_steps(s, fmu, scn, t, 150)
    s.freeInstance()
    (tmp_path / "state.bin").write_bytes(blob)
    code = CHILD.format(python=str(Path(__file__).resolve().parents[2] / "python"), fmu=fmu.path,
                        blob=str(tmp_path / "state.bin"), t=t, out=str(tmp_path / "rows.npy"))
    subprocess.run([sys.executable, "-c", code], check=True)
    there = np.load(tmp_path / "rows.npy")
    assert np.array_equal(here, there)


def test_two_instances_stepped_alternately_equal_separate_runs(fmu, scenarios):
    scn = scenarios["pressure-limiting"]
    a = _limiting(fmu, scenarios)
    ref_a, _ = _limiting_steps(a, fmu, scn, 0.0, 200)
    a.freeInstance()
    b = fmu.slave("b")
    b.setupExperiment(startTime=0.0)
    b.enterInitializationMode()
    b.exitInitializationMode()
    ref_b, _ = steps(b, fmu, 200)
    b.freeInstance()

    a = _limiting(fmu, scenarios)
    b = fmu.slave("b2")
    b.setupExperiment(startTime=0.0)
    b.enterInitializationMode()
    b.exitInitializationMode()
    ra, rb = [], []
    ta = tb = 0.0
    for _ in range(200):
        x, ta = _limiting_steps(a, fmu, scn, ta, 1)
        y, tb = steps(b, fmu, 1, t0=tb)
        ra.append(x[0])
        rb.append(y[0])
    a.freeInstance()
    b.freeInstance()
    assert np.array_equal(np.array(ra), ref_a)
    assert np.array_equal(np.array(rb), ref_b)


def test_four_instances_in_four_threads_equal_serial_runs(fmu, scenarios):
    names = ["fill-up", "circuit-defect", "pressure-limiting", "fill-up"]
    serial = [run(fmu, scenarios[n], step=1e-3, outputs=["p1", "p2", "xPV"], name=f"s{i}") for i, n in enumerate(names)]
    results = [None] * 4

    def work(i):
        scn = scenarios[names[i]]
        results[i] = run(fmu, scn, step=1e-3, outputs=["p1", "p2", "xPV"], name=f"t{i}")

    cwd = os.getcwd()
    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    # fmpy loads a library with the working directory changed: pvfmu.runner loads one at a
    # time, or threads loading at once could leave the process in a library's folder
    assert os.getcwd() == cwd
    for a, b in zip(serial, results):
        for k in ("p1", "p2", "xPV"):
            assert np.array_equal(a[k], b[k])


def test_emptied_chamber_is_a_discard_with_status(fmu):
    log = Log()
    s = fmu.slave("empty", log)
    s.setupExperiment(startTime=0.0)
    s.setReal([fmu.vr["sigmaS"], fmu.vr["sigmaC"]], [0.05, 0.0])  # 50 g/s out of 1.2 g of air
    s.enterInitializationMode()
    s.exitInitializationMode()
    t, status = 0.0, 0
    for _ in range(1000):
        status = status_of(s.doStep, t, 1e-3)
        if status:
            break
        t += 1e-3
    assert status == DISCARD
    assert s.getBooleanStatus(3)  # fmi2Terminated: a smaller step cannot help
    assert s.getRealStatus(2) == pytest.approx(t)  # fmi2LastSuccessfulTime
    assert any(c == "logStatusDiscard" and "mass m2" in m for _, st, c, m in log.messages), log.text()
    assert s.getReal([fmu.vr["p2"]])[0] > 0.0  # the state at the last successful time
    s.terminate()
    assert status_of(s.doStep, t, 1e-3) == ERROR  # no step after termination
    s.freeInstance()


@pytest.mark.warnings_expected
def test_logging_categories_and_events(fmu, scenarios):
    log = Log()
    s = fmu.slave("logged", log, logging_on=True)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    t = 0.0
    for _ in range(1000):
        s.doStep(t, 1e-3)
        t += 1e-3
    cats = {c for _, _, c, _ in log.messages}
    assert {"logEvents", "logSolver"} <= cats
    assert any("xPV = 0" in m and "crossed upwards" in m for *_, m in log.messages)
    n = len(log.messages)
    s.setDebugLogging(False, [])
    s.doStep(t, 1e-3)
    assert len(log.messages) == n
    s.setDebugLogging(True, ["logSolver"])
    s.doStep(t + 1e-3, 1e-3)
    assert log.messages[-1][2] == "logSolver"
    # An unknown category is ignored with a Warning, and the instance goes on.
    assert status_of(s.setDebugLogging, True, ["noSuchCategory"]) == WARNING
    assert any("unknown log categories ['noSuchCategory'] ignored".replace("'", '"') in m
               for *_, m in log.messages), log.text()
    s.doStep(t + 2e-3, 1e-3)
    s.freeInstance()


HYBRID_READS = ["p1", "p2", "p3", "xPV", "xMV", "sigmaPV", "sigmaMVin", "sigmaS", "penv"]


def hybrid_states_by_model_md(v, par):
    """The active state of each of the ten hybrid items, classified from the FMU's real
    outputs by MODEL.md's rules (its tables of items and orifice regimes), in the order and
    codes of the hybrid.* variables' descriptions."""
    kappa, dp_lam = par["kappa"], par["dpLam"]
    rc = (2.0 / (kappa + 1.0)) ** (kappa / (kappa - 1.0))

    def choked(pa, pb):
        pu, pd = max(pa, pb), min(pa, pb)
        # inside the laminar blend the regime is that of pd = pu - dpLam
        return (pd if pu - pd >= dp_lam else pu - dp_lam) <= rc * pu

    pv_back, in_back = int(v["sigmaPV"] < 0), int(v["sigmaMVin"] < 0)
    xpv, xmv = v["xPV"], v["xMV"]
    mv_section = (0 if xmv <= 0 else 1 if xmv < par["dMVexh"] / 4
                  else 2 if xmv <= par["xMVmax"] - par["dMVin"] / 4 else 3 if xmv < par["xMVmax"] else 4)

    def limiter(x, xmax):
        return 0 if x < 0 else 1 if x <= xmax else 2

    def flow4(pa, pb):
        return 2 * int(pa - pb < 0) + int(choked(pa, pb))

    return {
        "hybrid.energy1": 2 * pv_back + in_back,
        "hybrid.energy2": 2 * pv_back + int(v["sigmaS"] < 0),
        "hybrid.energy3": in_back,
        "hybrid.pvSection": int(xpv > 0),
        "hybrid.mvSection": mv_section,
        "hybrid.pvLimiter": limiter(xpv, par["xPVmax"]),
        "hybrid.mvLimiter": limiter(xmv, par["xMVmax"]),
        "hybrid.pvFlow": 0 if xpv <= 0 else 1 + flow4(v["p1"], v["p2"]),
        "hybrid.mvInletFlow": flow4(v["p1"], v["p3"]),
        "hybrid.mvExhaustFlow": int(choked(v["p3"], v["penv"])),
    }


def hybrid_run(fmu, scn, name, sigma_s=None, points=500):
    """(FMU's hybrid.* values, MODEL.md's classification) at each 1 ms point of a scenario
    (with an optional prescribed sigmaS(t)), and the log."""
    log = Log()
    s = fmu.slave(name, log, logging_on=True)
    s.setupExperiment(startTime=0.0)
    for k, v in {**scn.parameters, **scn.start}.items():
        s.setReal([fmu.vr[k]], [v])
    s.enterInitializationMode()
    s.exitInitializationMode()
    names = [v.name for v in fmu.md.modelVariables if v.name.startswith("hybrid.")]
    assert len(names) == 10
    pnames = ["kappa", "dpLam", "dMVexh", "dMVin", "xMVmax", "xPVmax"]
    par = dict(zip(pnames, s.getReal([fmu.vr[n] for n in pnames])))
    out = []
    t = 0.0
    for _ in range(points):
        u = scn.inputs_at(t)
        if sigma_s is not None:
            u["sigmaS"] = sigma_s(t)
        s.setReal([fmu.vr[k] for k in u], list(u.values()))
        s.doStep(t, 1e-3)
        t += 1e-3
        got = dict(zip(names, s.getInteger([fmu.vr[n] for n in names])))
        reads = dict(zip(HYBRID_READS, s.getReal([fmu.vr[n] for n in HYBRID_READS])))
        out.append((t, got, hybrid_states_by_model_md(reads, par)))
    s.freeInstance()
    return out, log


def test_hybrid_state_variables_report_the_34_states(fmu, scenarios):
    """The Integer locals hybrid.* name the active state of each of the ten hybrid items, as
    MODEL.md's rules classify the FMU's pressures, strokes and flows at every point; tracked
    changes are logged with their interval. Pressure limiting, and the circuit defect with a
    circuit that takes air and then pushes it back."""
    seen = {}
    runs = [
        ("pressure-limiting", None, 500),
        ("circuit-defect", lambda t: 0.02 if t < 0.3 else -0.02, 600),
    ]
    for case, sigma_s, n in runs:
        rows, log = hybrid_run(fmu, scenarios[case], f"hybrid-{case}", sigma_s, n)
        for t, got, expected in rows:
            assert got == expected, f"{case} at t = {t:.3f} s: the FMU reports {got}, MODEL.md gives {expected}"
            for k, v in got.items():
                seen.setdefault(k, set()).add(v)
        if case == "pressure-limiting":
            assert any(m.startswith("between t = ") and "MV inlet flow" in m for *_, m in log.messages)
    print({k: sorted(v) for k, v in seen.items()})
    assert seen["hybrid.pvSection"] == {0, 1}
    assert {0, 4} <= seen["hybrid.mvSection"]
    assert len(seen["hybrid.mvInletFlow"]) >= 2 and len(seen["hybrid.energy2"]) >= 2


def test_multiplied_and_accumulated_grids_give_the_same_results(fmu, scenarios):
    """A master building its grid as t = n*h passes the same h as one doing t += h; the FMU
    keeps its own clock, so both get bit-identical results, and the drift between the two
    clocks over a long run stays inside the FMU's slack."""
    scn = scenarios["circuit-defect"]
    h = 1e-3
    runs = []
    for multiply in (True, False):
        s = start_slave(fmu, scn, name="grid")
        t, out = 0.0, []
        for n in range(5000):
            tc = n * h if multiply else t
            s.doStep(tc, h)
            t += h
            out.append(s.getReal([fmu.vr["p1"], fmu.vr["p2"]]))
        s.freeInstance()
        runs.append(np.array(out))
    assert np.array_equal(runs[0], runs[1])


@pytest.mark.warnings_expected
def test_an_absurd_tolerance_is_a_warning_that_the_tests_see(fmu, fmi_warnings):
    """fmpy lets fmi2Warning pass without a trace; the tests' slave records it. A tolerance of
    0.5 is clamped to 1e-2 with a Warning and a logged reason; 1e-6 gives none."""
    from conftest import unexpected_warnings

    log = Log()
    s = fmu.slave("tol", log)
    assert status_of(s.setupExperiment, tolerance=0.5, startTime=0.0) == WARNING
    assert fmi_warnings == [("tol", "fmi2SetupExperiment")]
    assert any(st == WARNING and "taken as 1e-2" in m for _, st, _, m in log.messages), log.text()
    s.enterInitializationMode()
    s.exitInitializationMode()
    s.doStep(0.0, 1e-3)  # a Warning leaves the instance usable
    s.freeInstance()
    s = fmu.slave("tol-ok", Log())
    assert status_of(s.setupExperiment, tolerance=1e-6, startTime=0.0) == 0
    s.freeInstance()
    assert fmi_warnings == [("tol", "fmi2SetupExperiment")]
    # The autouse check fails a test that got a Warning it did not declare.
    assert isinstance(unexpected_warnings(list(fmi_warnings), None), AssertionError)
    assert unexpected_warnings([], None) is None
