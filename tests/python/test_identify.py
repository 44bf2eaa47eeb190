"""`./run identify`: the valve's parameters fitted to measurements made by the FMU itself
(identification/cases.json: four parameters of each of the paper's fill-up and pressure
limiting moved 10-20 % from Table 1, white noise of 5 mbar on p1 and p2 at 1 kHz, fitted from
a start 20 % off), a set the data cannot determine refused with its reason, and bad input
refused with an error that names the problem, writing nothing."""

import json
import math
import sys

import numpy as np
import pytest

from conftest import ROOT

sys.path.insert(0, str(ROOT / "python"))
import identify as cli  # noqa: E402
from pvfmu import identify as ident  # noqa: E402
from pvfmu import identify_cases  # noqa: E402


# The standard deviation of each estimate over 20 noise seeds (python/identify_bench.py,
# 2026-12-17; the table of docs/studies.md): the truth a reported standard error is held to.
SPREAD_OVER_20_SEEDS = {
    "fill-up": {"V1": 4.34e-06, "V2": 7.7e-07, "kPV": 0.305, "alphaPV": 0.000928},
    "pressure-limiting": {"x0PV": 2.44e-05, "kPV": 1.5, "RMC1": 1.53e05, "kMV": 0.716},
}


@pytest.fixture(scope="module")
def variables(fmu):
    return ident.Variables(fmu.md)


@pytest.mark.parametrize("case", ["fill-up", "pressure-limiting"])
@pytest.mark.parametrize("seed", [1, 2])
def test_every_estimate_lies_within_three_standard_errors_of_the_truth(fmu_path, variables, tmp_path, case, seed):
    truth = identify_cases.cases()[case]["truth"]
    spec = ident.Spec.load(identify_cases.prepare(fmu_path, case, seed, tmp_path), variables)
    rep = ident.identify(spec, fmu_path, tmp_path / "out")
    p = rep["parameters"]
    for k, v in truth.items():
        z = (p[k]["estimate"] - v) / p[k]["stderr"]
        print(f"{case}, seed {seed}: {k} = {p[k]['estimate']:.6g} +- {p[k]['stderr']:.3g} "
              f"(truth {v:.6g}, {z:+.2f} standard errors)")
        assert abs(z) <= 3.0, f"{k}: {z:+.2f} standard errors from the truth"
        # the start was 20 % off (3.9 standard errors for kMV, the least determined): the fit
        # left it, and ended nearer the truth than the start
        start = identify_cases.cases()[case]["start"][k]
        assert abs(p[k]["estimate"] - v) < abs(p[k]["estimate"] - start), (k, p[k], start)
        # the standard error is the spread of the estimates over 20 noise seeds (the bench's
        # figure, docs/studies.md) within the bench's own ratios (0.72-1.20) and some room:
        # one inflated twofold fails
        ratio = p[k]["stderr"] / SPREAD_OVER_20_SEEDS[case][k]
        assert 0.6 <= ratio <= 1.6, f"{k}: stderr {p[k]['stderr']:.3g} is {ratio:.2f} times the spread"
    # the noise as stated: the residuals' standard deviation matches it
    assert 0.95 < rep["residual_sd_over_noise"] < 1.05
    # the model's numerical error is far below the noise
    assert max(rep["numerical_error_over_noise"].values()) < 1e-2
    out = json.loads((tmp_path / "out" / "result.json").read_text())
    assert out["status"] == "determined" and set(out["parameters"]) == set(truth)
    corr = np.array(out["correlation"]["matrix"])
    assert np.allclose(np.diag(corr), 1.0) and np.all(np.abs(corr) <= 1.0 + 1e-12)
    assert (tmp_path / "out" / "fit.png").stat().st_size > 10_000
    assert "| `" in (tmp_path / "out" / "report.md").read_text()


def test_a_parameter_the_case_never_excites_is_refused_with_the_reason(fmu_path, variables, tmp_path):
    """The fill-up holds U at 0: the magnet valve's reluctance RMC1 acts on nothing measured."""
    spec_path = identify_cases.prepare(fmu_path, "fill-up", 1, tmp_path)
    data = json.loads(spec_path.read_text())
    data["parameters"]["RMC1"] = [1e7, 4e7]
    spec_path.write_text(json.dumps(data))
    out = tmp_path / "out"
    assert cli.main([str(spec_path), "--out", str(out)]) == 3
    rep = json.loads((out / "result.json").read_text())
    assert rep["status"] == "undetermined"
    assert "RMC1" in rep["reason"] and "cannot determine" in rep["reason"]
    assert rep["parameters"]["RMC1"]["estimate"] is None
    (combo,) = rep["undetermined"]
    assert list(combo["combination"]) == ["RMC1"]
    assert "Refused" in (out / "report.md").read_text()
    # the same four without RMC1 are determined (the first test): the refusal is RMC1's


def test_a_combination_the_data_cannot_separate_is_named(fmu_path, variables, tmp_path):
    """The fill-up sees the spring's preload cPV*x0PV through the opening pressure, and their
    ratio less well: not to a required 1 %."""
    spec_path = identify_cases.prepare(fmu_path, "fill-up", 1, tmp_path)
    data = json.loads(spec_path.read_text())
    data["parameters"] = {"cPV": [10000.0, 20000.0], "x0PV": [0.01, 0.015]}
    data["start"] = {}
    data["max_relative_stderr"] = 0.01
    spec_path.write_text(json.dumps(data))
    out = tmp_path / "out"
    assert cli.main([str(spec_path), "--out", str(out)]) == 3
    rep = json.loads((out / "result.json").read_text())
    (combo,) = rep["undetermined"]
    c = combo["combination"]
    assert set(c) == {"cPV", "x0PV"} and c["cPV"] * c["x0PV"] < 0, c  # the ratio, not the product
    assert combo["relative_stderr"] > 0.01


def bad(tmp_path, fmu_path, edit_spec=None, edit_rows=None):
    """A copy of the pressure-limiting case with the specification or the CSV edited; the
    command's status and error text, and whether it wrote anything."""
    spec_path = identify_cases.prepare(fmu_path, "pressure-limiting", 1, tmp_path)
    data = json.loads(spec_path.read_text())
    if edit_spec:
        edit_spec(data)
    spec_path.write_text(json.dumps(data))
    if edit_rows:
        csv_path = tmp_path / data["measurements"]
        lines = csv_path.read_text().splitlines()
        csv_path.write_text("\n".join(edit_rows(lines)) + "\n")
    out = tmp_path / "out"
    return out, spec_path


CASES = {
    "a column that names no FMU variable": (None, lambda ls: [ls[0].replace("p2", "pTwo")] + ls[1:], "'pTwo'"),
    "a non-increasing time": (None, lambda ls: ls[:5] + [ls[4]] + ls[6:], "does not increase"),
    "a NaN value": (None, lambda ls: ls[:9] + [ls[9].rsplit(",", 1)[0] + ",nan"] + ls[10:], "not finite"),
    "a bound outside the parameter's range": (lambda d: d["parameters"].update(kPV=[-5.0, 100.0]), None, "'kPV'"),
    "a bound that breaks the FMU's rules": (lambda d: d["parameters"].update(d2=[0.01, 0.03]), None, "'d2'"),
    "an unknown parameter": (lambda d: d["parameters"].update(springRate=[1.0, 2.0]), None, "'springRate'"),
    "noise of an output not measured": (lambda d: d["noise"].update(p3=500.0), None, "'p3'"),
    "a start outside the bounds": (lambda d: d["start"].update(kMV=30.0), None, "kMV"),
}


@pytest.mark.parametrize("what", list(CASES))
def test_bad_input_is_refused_naming_the_problem_and_writes_nothing(fmu_path, tmp_path, capsys, what):
    edit_spec, edit_rows, named = CASES[what]
    out, spec_path = bad(tmp_path, fmu_path, edit_spec, edit_rows)
    assert cli.main([str(spec_path), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    print(err)
    assert err.startswith("identify: ") and named in err, err
    assert not out.exists()


def test_the_standard_errors_come_from_the_jacobian_and_the_residual_variance():
    """analyse() on a linear model with known answers: y = a*t + b with unit noise."""
    class S:
        names = ["a", "b"]
        bounds = [(0.0, 10.0), (0.0, 10.0)]
        max_rel_stderr = 0.1
    rng = np.random.default_rng(3)
    t = np.linspace(0, 1, 400)
    jac = np.column_stack([t, np.ones_like(t)])
    r = rng.normal(size=t.size)
    out = ident.analyse(S, np.array([2.0, 3.0]), r, jac)
    s2 = r @ r / (t.size - 2)
    cov = s2 * np.linalg.inv(jac.T @ jac)
    assert np.allclose(out["stderr"], np.sqrt(np.diag(cov)), rtol=1e-12)
    assert math.isclose(out["correlation"][0][1], cov[0, 1] / math.sqrt(cov[0, 0] * cov[1, 1]), rel_tol=1e-12)
    # a column of zeros: undetermined, named
    out = ident.analyse(S, np.array([2.0, 3.0]), r, np.column_stack([t, 0 * t]))
    assert [list(c["combination"]) for c in out["undetermined"]] == [["b"]] and "stderr" not in out


def test_cli_usage_errors_are_clear(tmp_path, capsys):
    assert cli.main([str(tmp_path / "missing.json")]) == 2
    assert "missing.json" in capsys.readouterr().err
