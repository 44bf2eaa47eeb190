"""Aim C2 as a study of the coupled system (studies/c2-robustness.json): a 10-sample version
on two Dask workers, the figures of merit of C1 checked against their definition, a sample
re-run by hand giving the same row, and a refused value recorded, not dropped."""

import math

import numpy as np
import pytest

from conftest import ROOT
from pvfmu import system
from pvfmu.study import Study, c1_figures, run_study, run_system_sample

SSP = ROOT / "target" / "ssp" / "PressureLimiting.ssp"


@pytest.fixture(scope="module")
def study():
    s = Study.load(ROOT / "studies" / "c2-robustness.json")
    s.samples = 10
    return s


@pytest.fixture(scope="module")
def table(study, tmp_path_factory):
    if not SSP.exists():
        pytest.fail(f"{SSP} does not exist: build it with ./run build")
    table, stats = run_study(study, SSP, tmp_path_factory.mktemp("c2"), workers=2, progress=False)
    assert stats["run"] == 10 and stats["cores"] == 2
    return table


def test_ten_samples_of_the_coupled_system_on_two_workers(study, table):
    assert list(table["id"]) == list(range(10))
    assert table["worker"].nunique() == 2
    assert (table["status"] == "ok").all(), table[["id", "status", "error"]]
    for k in study.parameters:  # every sample carries its drawn values
        lo, hi = study.parameters[k]["uniform"]
        assert table[k].between(lo, hi).all(), k
    print(table[["id", *study.figures]].to_string())
    assert table["time_to_target"].between(10.0, 120.0).all()
    assert (table["max_deviation"] >= 0).all()
    held = table["max_deviation"] <= study.c1_tolerance
    assert (table["c1_held"] == held.astype(float)).all()
    # C1 itself, in every sample (the full study's 500 hold it too: 271-448 mbar at most):
    assert held.all() and (table["c1_held"] == 1.0).all(), table[["id", "max_deviation"]]
    assert table["max_deviation"].max() <= 0.5e5
    assert (table["switchings_per_minute"] > 0).all()  # the limiter works in every sample


def test_a_row_is_the_system_run_with_the_sampled_values(study, table):
    """Sample 3 again by hand: the ambient temperature set into all three components, the
    figures recomputed from the recorded circuit pressure and voltage."""
    row = table.iloc[3]
    starts = {}
    for k, targets in study.targets.items():
        for key in targets:
            starts[key] = row[k]
    assert {"compressor.TSuction", "valve.Tenv", "circuit.TCircuit"} <= set(starts)
    t, out, _ = system.simulate(SSP, study.step, stop=study.stop_time, record=["circuit.pReservoir", "limiter.U"],
                                every=study.step, starts=starts)
    f = c1_figures(t, out["circuit.pReservoir"], out["limiter.U"], study.target, study.c1_tolerance)
    for k in study.figures:
        assert f[k] == row[k], (k, f[k], row[k])


def test_the_figures_of_merit_follow_their_definition():
    t = np.arange(0, 61.0, 1.0)
    p = np.concatenate([np.linspace(6e5, 8.5e5, 11), 8.5e5 + 4e4 * np.sin(np.arange(50))])
    u = np.zeros_like(t)
    u[20:25] = 24.0  # on at 20 s, off at 25 s: two switchings
    f = c1_figures(t, p, u, 8.5e5, 5e4)
    assert f["time_to_target"] == 10.0
    assert math.isclose(f["max_deviation"], np.max(np.abs(p[10:] - 8.5e5)))
    assert f["switchings_per_minute"] == 2 / (50 / 60)
    assert f["c1_held"] == 1.0
    assert c1_figures(t, p, u, 8.5e5, 3e4)["c1_held"] == 0.0
    never = c1_figures(t, np.full_like(t, 7e5), u, 8.5e5, 5e4)
    assert never["c1_held"] == 0.0 and math.isnan(never["time_to_target"])


def test_a_refused_value_is_a_row_with_its_error(study):
    blob = SSP.read_bytes()
    sample = {"id": 0, **{k: (v["uniform"][0] + v["uniform"][1]) / 2 for k, v in study.parameters.items()}}
    sample["circuit.dLeak"] = -1e-3
    row = run_system_sample(blob, "c2-test", study.experiment(), sample)
    assert row["status"] == "error" and "dLeak" in row["error"], row
    assert math.isnan(row["max_deviation"])


def test_a_system_study_reads_c1_where_it_says_against_each_samples_target(tmp_path):
    """studies/c2-controller.json's reading of C1: on `measured` (the valve's p2), the voltage
    `voltage` (the controller's U), each sample's own target (`target_parameter`), and the
    controller's learnt dead-time shift at the end (`final`), 4 samples on two workers."""
    from conftest import ROOT as root
    s = Study.load(root / "studies" / "c2-controller.json")
    s.samples = 4
    ssp = root / "target" / "ssp" / "ReservoirLess.ssp"
    table, stats = run_study(s, ssp, tmp_path, workers=2, progress=False)
    assert stats["run"] == 4 and (table["status"] == "ok").all(), table[["status", "error"]]
    assert s.measured == "valve.p2" and s.voltage == "control.U"
    assert s.target_parameter == "control.target"
    # the deviation is from the sample's target: none is as far off as the targets spread
    assert (table["max_deviation"] < 1.5e5).all(), table["max_deviation"]
    assert table["control.deadTimeShift"].abs().max() <= 0.012
    assert (table["time_to_target"] > 10.0).all()
