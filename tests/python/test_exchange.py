"""The valve as Model Exchange under fmpy's CVode, against its Co-Simulation: the first 0.1 s
of pressure limiting and the first 0.5 s of the circuit defect agree within a small multiple
of the tolerance, and converge as it is tightened. A general-purpose BDF crawls through the
stroke limiters' ringing (11-19 kHz, damping 0.01-0.035): the runs are kept short, and their
CVode steps and wall times are printed beside co-simulation's."""

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

from pvfmu import exchange
from pvfmu.experiment import simulate

SIGNALS = {"p1": 1e5, "p2": 1e5, "p3": 1e5, "xPV": 2.5e-3, "xMV": 7e-4, "I": 1.0}
RUNS = [("pressure-limiting", 0.1, 1e-6), ("pressure-limiting", 0.1, 1e-8), ("circuit-defect", 0.5, 1e-6)]
# Measured: 330 rtol in the piston stroke, 120 rtol in p2 (pressure limiting at 1e-6).
MULTIPLE = 500


@pytest.fixture(scope="module")
def reference(fmu_path, scenarios):
    """Co-simulation at rtol 1e-9 on the same 0.1 ms grid: the runs' common reference."""
    out = {}
    for name, stop in {(n, s) for n, s, _ in RUNS}:
        res, wall = simulate(fmu_path, scenarios[name], output_interval=1e-4, stop_time=stop,
                             rtol=1e-9, outputs=list(SIGNALS))
        out[name] = res
    return out


def deviations(me, cs):
    """Per signal: the largest difference on the reference's grid, over the larger of the
    signal's range and its nominal size (ME's result repeats the times of its events)."""
    idx = np.searchsorted(me["time"], cs["time"] + 1e-12, side="right") - 1
    assert np.allclose(me["time"][idx], cs["time"], atol=1e-9)
    return {k: np.abs(me[k][idx] - cs[k]).max() / max(np.ptp(cs[k]), nom) for k, nom in SIGNALS.items()}


@pytest.mark.parametrize("name,stop,rtol", RUNS)
def test_model_exchange_agrees_with_co_simulation(fmu_path, scenarios, reference, name, stop, rtol):
    scn = scenarios[name]
    me, wall, stats = exchange.simulate(fmu_path, scn, stop, rtol=rtol, outputs=list(SIGNALS))
    cs, cs_wall = simulate(fmu_path, scn, output_interval=1e-4, stop_time=stop, rtol=rtol,
                           outputs=list(SIGNALS))
    dev = deviations(me, reference[name])
    print(f"{name}, {stop} s, rtol {rtol:g}: Model Exchange (CVode) {stats['NumSteps']} steps, "
          f"{stats['NumRhsEvals']} right-hand sides, {wall:.2f} s; Co-Simulation "
          f"{int(cs['solverSteps'][-1])} steps, {int(cs['solverRhs'][-1])} right-hand sides, "
          f"{cs_wall:.2f} s; deviation from the reference in rtol: "
          + ", ".join(f"{k} {v / rtol:.0f}" for k, v in dev.items()))
    for k, v in dev.items():
        assert v <= MULTIPLE * rtol, f"{k}: {v:.2e} = {v / rtol:.0f} rtol"
    # The importer's solver does the integrating, with every step its own.
    assert stats["NumSteps"] > 1000


def test_both_interfaces_are_declared_and_validate(fmu_path):
    md = read_model_description(str(fmu_path))
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.modelExchange.providesDirectionalDerivative and md.numberOfEventIndicators == 6
    # The paper's eleven states in its order, then the masses through the ports.
    states = [d.variable.derivative.name for d in md.derivatives]
    assert states == ["m1", "p1", "m2", "p2", "m3", "p3", "xPV", "vPV", "xMV", "vMV", "I",
                      "mSupply", "mCircuit", "mExhaust", "mLeak"]
    assert validate_fmu(str(fmu_path)) == []


def test_model_exchange_opens_the_valve_when_co_simulation_does_at_a_tight_tolerance(fmu_path, scenarios):
    """The fill-up's opening is ill-conditioned: the piston leaves its seat where the forces on
    it cross slowly. At rtol 1e-6 CVode opens the valve 2 ms early (printed); at 1e-8 it opens
    within 10 us of co-simulation (asserted)."""
    from pvfmu.experiment import crossings

    scn = scenarios["fill-up"]
    cs, _ = simulate(fmu_path, scn, output_interval=1e-4, stop_time=1.2, rtol=1e-9, outputs=["xPV"])
    t_cs = crossings(cs["time"], cs["xPV"], 1e-5)[0][0]
    for rtol in (1e-6, 1e-8):
        me, wall, stats = exchange.simulate(fmu_path, scn, 1.2, rtol=rtol, outputs=["xPV"])
        t_me = crossings(me["time"], me["xPV"], 1e-5)[0][0]
        print(f"fill-up, rtol {rtol:g}: Model Exchange opens at {t_me:.6f} s ({(t_me - t_cs) * 1e6:+.0f} us), "
              f"{stats['NumSteps']} CVode steps, {wall:.1f} s; co-simulation at {t_cs:.6f} s")
    assert abs(t_me - t_cs) < 10e-6


DAMPED = {"zetaPVlim": 0.3, "zetaMVlim": 0.3}


def p2_deviation_at(me, cs, switches=()):
    """The largest difference of p2 at ME's own output points (each time once, not at an
    input switch, where fmpy records the state of either side) from a fine co-simulation
    run, over its range."""
    t = me["time"]
    keep = np.r_[np.diff(t) > 0, True]
    for ts in switches:
        keep &= np.abs(t - ts) > 1e-9
    ref = np.interp(t[keep], cs["time"], cs["p2"])
    return np.abs(me["p2"][keep] - ref).max() / np.ptp(cs["p2"])


def test_the_newcomers_model_exchange_call_needs_the_contact_damping(fmu_path, scenarios):
    """`simulate_fmu(fmu, fmi_type="ModelExchange")` with fmpy's defaults (500 CVode steps
    per output interval) stops at the step limit within 2 ms of the default fill-up on the
    paper's undamped limiters, and completes the 20 s with the contact damping on (docs/model.md),
    close to co-simulation of the same damped model (at 1e-6, 3.8e-3 of the range, measured;
    at 1e-8, 1e-5)."""
    from fmpy import simulate_fmu

    with pytest.raises(Exception, match="mxstep"):
        simulate_fmu(str(fmu_path), fmi_type="ModelExchange")
    cs, _ = simulate(fmu_path, scenarios["fill-up"], output_interval=1e-4, rtol=1e-9,
                     outputs=["p2"], start_values=DAMPED)
    for rtol, bound in ((None, 1e-2), (1e-8, 1e-4)):
        me = simulate_fmu(str(fmu_path), fmi_type="ModelExchange", start_values=DAMPED,
                          relative_tolerance=rtol, output=["p2"])
        dev = p2_deviation_at(me, cs)
        print(f"fill-up, damped contacts, fmpy's defaults, rtol {rtol or 'default'}: "
              f"completes, {len(me)} output points, p2 within {dev:.1e} of its range")
        assert me["time"][-1] == pytest.approx(20.0)
        assert dev < bound


def test_cvode_completes_the_circuit_defect_at_1e_8_with_the_contact_damping(fmu_path, scenarios):
    """At rtol 1e-8 and fmpy's output interval CVode stops at its step limit in the first
    millisecond of the circuit defect on the undamped limiters, and completes the 5 s with the
    contact damping, in a few thousand steps, close to co-simulation of the same model."""
    scn = scenarios["circuit-defect"]
    with pytest.raises(Exception, match="mxstep"):
        exchange.simulate(fmu_path, scn, scn.stop_time, rtol=1e-8, output_interval=None, outputs=["p2"])
    cs, _ = simulate(fmu_path, scn, output_interval=1e-4, rtol=1e-9, outputs=["p2"], start_values=DAMPED)
    # fmpy's output interval (10 ms) lets CVode close the valve late at 0.7 s by a few mbar
    # (5.6e-4 of the range, measured); at 1 ms it is within 3e-7
    for interval, bound in ((None, 1e-3), (1e-3, 1e-5)):
        me, wall, stats = exchange.simulate(fmu_path, scn, scn.stop_time, rtol=1e-8,
                                            output_interval=interval, outputs=["p2"],
                                            start_values=DAMPED)
        dev = p2_deviation_at(me, cs)
        print(f"circuit defect, damped contacts, rtol 1e-8, output interval {interval or 'fmpy'}: "
              f"{stats['NumSteps']} CVode steps, {wall:.2f} s, p2 within {dev:.1e} of its range")
        assert me["time"][-1] == pytest.approx(scn.stop_time)
        assert stats["NumSteps"] < 20_000
        assert dev < bound
