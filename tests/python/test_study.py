"""Parameter studies on Dask: a 20-sample study on a local cluster with two workers, one
sample deliberately bad, and a re-run that skips what is done."""

import math

import numpy as np
import pytest

from pvfmu.study import Study, run_sample, run_study, static_opening_pressure

D2 = [0.0118 + 0.00002 * k for k in range(19)] + [0.03]  # the last is wider than the piston


def study(samples=None):
    return Study({
        "name": "test-sweep",
        "scenario": "fill-up",
        "start": {"p1": 6.9e5},
        "stop_time": 4.0,
        "step": 0.01,
        "parameters": {"d2": {"grid": D2}},
        "figures": ["opening_pressure", "time_to_open", "p2_end"],
    })


def test_a_study_on_two_workers_records_every_sample_and_skips_finished_ones(fmu_path, fmu, tmp_path):
    s = study()
    table, stats = run_study(s, fmu_path, tmp_path, workers=2, progress=False)
    assert stats["run"] == 20 and stats["skipped"] == 0 and stats["cores"] == 2
    assert len(table) == 20 and list(table["id"]) == list(range(20))
    assert table["worker"].nunique() == 2  # both workers took samples
    bad = table[table["status"] != "ok"]
    assert list(bad["id"]) == [19], table[["id", "status", "error"]]
    assert bad["status"].iloc[0] == "error"
    assert "d2" in bad["error"].iloc[0] and "smaller than the piston diameter" in bad["error"].iloc[0]
    assert math.isnan(bad["opening_pressure"].iloc[0])
    defaults = {v.name: float(v.start) for v in fmu.md.modelVariables
                if v.causality == "parameter" and v.type != "Boolean"}
    ok = table[table["status"] == "ok"]
    for _, r in ok.iterrows():
        expected = static_opening_pressure({**defaults, "d2": r["d2"]})
        assert abs(r["opening_pressure"] / expected - 1) < 1e-3, (r["d2"], r["opening_pressure"], expected)
    # A wider seat (larger d2) leaves less area to open against the spring: a higher pressure.
    assert np.all(np.diff(ok["opening_pressure"].to_numpy()) > 0)
    assert (tmp_path / "table.parquet").exists()
    again, stats2 = run_study(s, fmu_path, tmp_path, workers=2, progress=False)
    assert stats2["run"] == 0 and stats2["skipped"] == 20
    assert again.equals(table)


def test_a_reused_instance_gives_a_fresh_instances_results(fmu_path):
    s = study()
    blob = fmu_path.read_bytes()
    exp = s.experiment()
    draws = s.draws()
    first = [run_sample(blob, "reuse-test", exp, d) for d in draws[:3]]
    fresh = [run_sample(blob, "reuse-test", exp, d, fresh=True) for d in draws[:3]]
    for a, b in zip(first, fresh):
        for k in ["opening_pressure", "time_to_open", "p2_end"]:
            assert a[k] == b[k], k
    # After a refused sample the instance is reset and goes on.
    bad = run_sample(blob, "reuse-test", exp, draws[-1])
    assert bad["status"] == "error"
    again = run_sample(blob, "reuse-test", exp, draws[0])
    assert again["status"] == "ok" and again["opening_pressure"] == first[0]["opening_pressure"]


def test_study_files_are_checked():
    from pvfmu.study import StudyError

    with pytest.raises(StudyError, match="exactly one"):
        Study({"name": "x", "scenario": "fill-up", "samples": 3,
               "parameters": {"d2": {"normal": [1, 2], "uniform": [1, 2]}}})
    with pytest.raises(StudyError, match="unknown figure"):
        Study({"name": "x", "scenario": "fill-up", "samples": 3, "figures": ["nope"],
               "parameters": {"d2": {"normal": [1, 2]}}})
    s = Study.load("opening-pressure")
    assert len(s.draws()) == 1000 and s.design == "monte-carlo"
