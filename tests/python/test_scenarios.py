"""The paper's three scenarios through the FMU show MODEL.md's check points."""

import numpy as np
import pytest

from pvfmu.runner import assert_bands, band_failures, outcome, refine_window, run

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


def simulate_pressure_limiting(fmu_path, scn, u_of_t):
    """The pressure-limiting case through simulate_fmu with the voltage `u_of_t(t)` given as a
    table whose switches are duplicated time stamps (held, not interpolated)."""
    from fmpy import simulate_fmu

    rows = [(0.0, u_of_t(0.0))]
    for t in scn.switch_times():
        rows.append((t, u_of_t(t - 1e-9)))
        rows.append((t, u_of_t(t)))
    rows.append((scn.stop_time, u_of_t(scn.stop_time)))
    u = np.array(rows, dtype=[("time", np.float64), ("U", np.float64)])
    r = simulate_fmu(str(fmu_path), stop_time=scn.stop_time, output_interval=1e-3, input=u,
                     start_values={**scn.start, "sigmaC": 0.0}, output=["p1", "p2", "U"])
    return {k: np.asarray(r[k], dtype=np.float64) for k in r.dtype.names}


def test_switched_input_through_simulate_fmu(fmu_path, scenarios):
    """fmpy with the U schedule as duplicated time stamps: every MODEL.md check point of the
    case, the steps of p2 at 0.083, 0.166 and 0.249 s among them. The same run with U held at
    0 V (the schedule dropped) reaches the same end pressures but misses the steps, and the
    check sees it."""
    scn = scenarios["pressure-limiting"]
    res = simulate_pressure_limiting(fmu_path, scn, lambda t: scn.inputs["U"].at(t))
    assert set(np.round(res["U"], 9)) == {0.0, 24.0}  # switched, never interpolated between
    assert band_failures(scn, res) == []
    dropped = simulate_pressure_limiting(fmu_path, scn, lambda t: 0.0)
    missed = band_failures(scn, dropped)
    assert any("p2(0.083 s)" in m for m in missed), missed
