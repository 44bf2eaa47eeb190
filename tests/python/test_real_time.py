"""The real-time setting (`realTime`, docs/real-time.md) through fmpy, as a rig's importer
drives the FMU: the paper's three cases at 1 ms and at 0.5 ms with the setting on, against the
same runs with it off (the paper's model at its default settings, the shipped reference
results): `p1` and `p2` within 1 % of each signal's range at every communication point, the
piston's openings and closings from the FMU's own event log (the seat surface `xPV = 0`;
bounces within 1 ms merged into the first) as many as the reference's and each within 0.2 ms of
it, at most 4 solver attempts in any one `fmi2DoStep`, and the FMI 3.0 FMU giving the same bits
as the FMI 2.0 one."""

import re

import numpy as np
import pytest

from conftest import FMU_DIR
from pvfmu.runner import Fmu, Log, start_slave

CASES = ["fill-up", "pressure-limiting", "circuit-defect"]
STEPS = [1e-3, 5e-4]
# ceil(step / 1 ms) fixed steps and 3 spare attempts (hybrid_solver::integrator::real_time_budget)
BUDGET = 4
SEAT = re.compile(r"t = ([-+0-9.e]+) s: xPV = 0 \(valve seat[^)]*\) crossed (upwards|downwards)")


def drive(fmu, scn, step, real_time, name):
    """The case on the grid of `step` with the setting as given: time, p1, p2, the solver
    attempts of each call, and the seat crossings of the event log as (t, upward)."""
    log = Log()
    s = start_slave(fmu, scn, name=name, log=log, logging_on=True, extra={"realTime": real_time})
    s.setDebugLogging(True, ["logEvents"])
    n = int(round(scn.stop_time / step))
    out, counters = [fmu.vr["p1"], fmu.vr["p2"]], [fmu.vr["solverSteps"], fmu.vr["solverRejected"]]
    rows, attempts = [[0.0, *s.getReal(out)]], []
    before = sum(s.getInteger(counters))
    for k in range(n):
        t = k * step
        u = scn.inputs_at(t)
        s.setReal([fmu.vr[v] for v in u], list(u.values()))
        s.doStep(currentCommunicationPoint=t, communicationStepSize=step)
        rows.append([(k + 1) * step, *s.getReal(out)])
        now = sum(s.getInteger(counters))
        attempts.append(now - before)
        before = now
    s.terminate()
    s.freeInstance()
    seat = [(float(m.group(1)), m.group(2) == "upwards")
            for _, _, cat, text in log.messages if cat == "logEvents" for m in [SEAT.search(text)] if m]
    a = np.array(rows)
    return a[:, 0], a[:, 1], a[:, 2], np.array(attempts), seat


def merged(crossings):
    """Bounces within 1 ms of the crossing before merged into the first."""
    out, last = [], -np.inf
    for t, up in crossings:
        if t - last > 1e-3:
            out.append((t, up))
        last = t
    return out


@pytest.fixture(scope="module")
def fmu3():
    f = Fmu(FMU_DIR / "fmi3" / "ProtectionValve.fmu")
    yield f
    f.close()


@pytest.mark.parametrize("step", STEPS)
@pytest.mark.parametrize("name", CASES)
def test_real_time_keeps_the_paper_cases_and_their_openings(fmu, scenarios, name, step):
    scn = scenarios[name]
    t, p1, p2, attempts, seat = drive(fmu, scn, step, True, f"rt-{name}-{step}")
    _, r1, r2, ref_attempts, ref_seat = drive(fmu, scn, step, False, f"ref-{name}-{step}")
    worst = {}
    for var, a, b in [("p1", p1, r1), ("p2", p2, r2)]:
        d = np.abs(a - b) / (b.max() - b.min())
        worst[var] = (d.max(), t[np.argmax(d)])
    ours, theirs = merged(seat), merged(ref_seat)
    print(f"{name}, {step * 1e3:g} ms: p1 within {100 * worst['p1'][0]:.3f} % of its range, p2 within "
          f"{100 * worst['p2'][0]:.3f} %; {len(ours)} seat openings and closings (reference {len(theirs)}): "
          f"{', '.join(f'{x:.4f}' for x, _ in ours)} s; solver attempts per call at most {attempts.max()} "
          f"(off: {ref_attempts.max()}), median {np.median(attempts):g}")
    assert worst["p1"][0] <= 0.01 and worst["p2"][0] <= 0.01, worst
    assert theirs, f"{name}: the reference's piston never left its seat"
    assert [u for _, u in ours] == [u for _, u in theirs], (ours, theirs)
    shifts = [abs(a - b) for (a, _), (b, _) in zip(ours, theirs)]
    assert max(shifts) <= 2e-4, (ours, theirs)
    assert attempts.max() <= BUDGET, attempts.max()
    # the setting is what bounds the work: off, the worst call takes more
    assert ref_attempts.max() > BUDGET


def test_fmi3_gives_the_same_bits_as_fmi2_with_real_time_on(fmu, fmu3, scenarios):
    scn = scenarios["pressure-limiting"]
    two = drive(fmu, scn, 1e-3, True, "rt2")
    three = drive(fmu3, scn, 1e-3, True, "rt3")
    for a, b, what in [(two[1], three[1], "p1"), (two[2], three[2], "p2"), (two[3], three[3], "attempts")]:
        assert a.tobytes() == b.tobytes(), what
    assert two[4] == three[4]
    assert len(two[4]) > 10


def test_real_time_is_a_fixed_boolean_parameter_off_by_default(fmu):
    v = fmu.vars["realTime"]
    assert (v.type, v.causality, v.variability, v.start) == ("Boolean", "parameter", "fixed", "false")
    c = Fmu(FMU_DIR / "BrakeCircuit.fmu")
    try:
        v = c.vars["realTime"]
        assert (v.type, v.causality, v.variability, v.start) == ("Boolean", "parameter", "fixed", "false")
    finally:
        c.close()


def test_the_worst_step_bench_counts_the_worst_call_within_250000_instructions():
    """python/worst_step.py --quick (the pressure-limiting case at 1 ms, the valve's worst
    call with the setting off and on, replayed under callgrind): with it on, the worst call
    within 250 000 instructions and 4 attempts; with it off, far beyond."""
    import subprocess
    import sys

    from conftest import ROOT

    out = subprocess.run([sys.executable, str(ROOT / "python" / "worst_step.py"), "--quick"],
                         capture_output=True, text=True, check=True).stdout
    print(out)
    found = {m.group(1): (int(m.group(2)), int(m.group(3)))
             for m in re.finditer(r"realTime (on|off), valve: worst call +(\d+) instructions.*largest (\d+)", out)}
    assert set(found) == {"on", "off"}, out
    assert found["on"][0] <= 250_000 and found["on"][1] <= BUDGET, found
    assert found["off"][0] > 10 * found["on"][0] and found["off"][1] > 100, found
    assert "within 250000 instructions: yes" in out
