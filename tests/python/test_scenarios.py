"""The paper's three scenarios through the FMU show MODEL.md's check points."""

import numpy as np
import pytest

from pvfmu.runner import assert_bands, outcome, refine_window, run

NAMES = ["fill-up", "circuit-defect", "pressure-limiting"]


@pytest.mark.parametrize("name", NAMES)
def test_check_points_at_default_tolerance(fmu, scenarios, name):
    """Bands as in the Rust solver tests: pressures within 0.1 %, event times within 1 ms."""
    scn = scenarios[name]
    assert_bands(scn, run(fmu, scn, rtol=None, step=1e-3, refine=refine_window(scn)))


@pytest.mark.parametrize("name", NAMES)
def test_check_points_at_tight_tolerance_to_the_last_digit(fmu, scenarios, name):
    scn = scenarios[name]
    res = run(fmu, scn, rtol=1e-10, step=1e-3, refine=refine_window(scn))
    for c in scn.checks:
        label, exp, got, digit, _ = outcome(c, res)
        assert abs(got - exp) <= digit, f"{name}: {label} = {got}, MODEL.md prints {exp} (+- {digit})"


def test_default_experiment_with_simulate_fmu_is_the_fill_up(fmu_path, scenarios):
    """simulate_fmu with nothing set runs the paper's fill-up (Fig. 6)."""
    from fmpy import simulate_fmu

    r = simulate_fmu(str(fmu_path), output_interval=1e-3, output=["p1", "p2"])
    assert len(r) == 20001
    i = int(np.argmin(np.abs(r["time"] - 10.0)))
    assert abs(r["p1"][i] - 8.16565e5) < 1e-3 * 8.16565e5
    assert abs(r["p2"][i] - 8.16560e5) < 1e-3 * 8.16560e5


def test_switched_input_through_simulate_fmu(fmu_path, scenarios):
    """fmpy with the U schedule as duplicated time stamps (held, not interpolated)."""
    from fmpy import simulate_fmu

    scn = scenarios["pressure-limiting"]
    ts = scn.switch_times()
    rows = [(0.0, 0.0)]
    for t in ts:
        rows.append((t, scn.inputs["U"].at(t - 1e-9)))
        rows.append((t, scn.inputs["U"].at(t)))
    rows.append((scn.stop_time, scn.inputs["U"].at(scn.stop_time)))
    u = np.array(rows, dtype=[("time", np.float64), ("U", np.float64)])
    start = dict(scn.start)
    r = simulate_fmu(str(fmu_path), stop_time=scn.stop_time, output_interval=1e-3, input=u,
                     start_values={**start, "sigmaC": 0.0}, output=["p2", "U"])
    i = int(np.argmin(np.abs(r["time"] - 0.5)))
    assert abs(r["p2"][i] - 12.93317e5) < 1e-3 * 12.93317e5
