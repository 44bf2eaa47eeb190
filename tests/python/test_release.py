"""What one release of the magnet valve admits into a circuit without a reservoir (1.5 L at
8 bar), from the model through the FMU (python/pvfmu/release.py; docs/control.md): the
dead time, the steps a 10 ms grid offers, and how far +-10 % of a parameter moves them. The
ground of the control issue's controller, and of the band an on/off controller can reach."""

import math

import pytest

from pvfmu import release as rl
from pvfmu.runner import Fmu

SUPPLIES = [9e5, 9.5e5, 10e5, 10.5e5, 11e5, 11.5e5, 12e5, 12.5e5]
LENGTHS = [0.01 * k for k in range(1, 8)]


@pytest.fixture(scope="module")
def runs(fmu_path):
    return rl.table(fmu_path, SUPPLIES, LENGTHS)


def test_releases_shorter_than_the_dead_time_admit_nothing_and_longer_ones_more(runs):
    for row in runs[:3]:  # 10, 20 and 30 ms
        assert all(abs(r.increment) < 100.0 for r in row), [r.increment for r in row]
    for j, supply in enumerate(SUPPLIES):
        column = [row[j].increment for row in runs]
        assert all(b >= a - 100.0 for a, b in zip(column, column[1:])), (supply, column)
        # a long release fills the circuit to the supply
        assert column[-1] == pytest.approx(supply - 8.0e5, rel=0.02), supply
    for r in runs[3][2:]:  # 40 ms from 10 bar on: the piston lifts 38-45 ms after U drops
        assert 0.038 <= r.lift_delay <= 0.045, r


def test_the_finest_step_of_the_10_ms_grid_exceeds_the_band_near_10_bar(runs):
    """At 10 bar the 40 ms release admits a few mbar and the 50 ms one more than C1's whole
    band (1 bar): no on/off controller on this grid holds +-500 mbar there; from 11 bar on the
    40 ms release admits 0.08 to 0.43 bar, well inside it."""
    finest = dict(zip(SUPPLIES, rl.finest_steps(runs)))
    step, length = finest[10e5]
    assert length == pytest.approx(0.05) and 1.0e5 < step < 1.15e5, finest[10e5]
    assert runs[3][SUPPLIES.index(10e5)].increment < 1e3
    for supply in (11e5, 11.5e5, 12e5, 12.5e5):
        step, length = finest[supply]
        assert length == pytest.approx(0.04) and 0.05e5 < step < 0.45e5, (supply, finest[supply])


def test_ten_percent_on_the_reluctance_moves_the_40_ms_step_from_nothing_to_half_a_bar(fmu_path):
    """A table of increments made at nominal values cannot serve a real valve: +-10 % of the
    magnet valve's reluctance RMC1 (its stated accuracy) takes the 40 ms release at 11.5 bar
    from 0.16 bar to nothing, or to 0.5 bar."""
    fmu = Fmu(fmu_path)
    try:
        rmc1 = float(fmu.vars["RMC1"].start)
        nominal = rl.release(fmu, 11.5e5, 0.04)
        low = rl.release(fmu, 11.5e5, 0.04, params={"RMC1": 0.9 * rmc1})
        high = rl.release(fmu, 11.5e5, 0.04, params={"RMC1": 1.1 * rmc1})
    finally:
        fmu.close()
    print(f"40 ms at 11.5 bar: {nominal.increment / 1e5:.3f} bar; RMC1 -10 %: {low.increment / 1e5:.3f}, "
          f"+10 %: {high.increment / 1e5:.3f}")
    assert 0.12e5 < nominal.increment < 0.2e5
    assert abs(low.increment) < 100.0 and math.isnan(low.lift_delay)
    assert 0.4e5 < high.increment < 0.65e5


def test_the_controllers_table_is_what_the_model_admits(fmu_path):
    """fmus/controller/release-table.csv (python/release_study.py --table) against the model
    run again at a few of its points: the PressureController is built from the model as it
    is, not from a copy that drifted."""
    rows = [line.split(",") for line in (rl.Path(__file__).resolve().parents[2] / "fmus" / "controller"
                                         / "release-table.csv").read_text().splitlines()
            if not line.startswith("#")]
    header, body = rows[0], rows[1:]
    lengths = [float(h.rstrip("ms")) * 1e-3 for h in header[2:]]
    assert lengths == pytest.approx(rl.TABLE_LENGTHS)
    assert len(body) == len(rl.TABLE_CIRCUIT) * len(rl.TABLE_LEAD)
    fmu = Fmu(fmu_path)
    try:
        for row in (body[5], body[40], body[100], body[-1]):
            p, lead = float(row[0]), float(row[1])
            for k in (10, 15, 20, 30):  # 40, 45, 50 and 60 ms
                fresh = rl.release(fmu, p + lead, lengths[k], p0=p).increment
                assert float(row[2 + k]) == pytest.approx(max(fresh, 0.0), abs=0.1), (p, lead, lengths[k])
    finally:
        fmu.close()
