"""The main job: the experiments through simulate_fmu, the shipped reference results, the
demo's files and the command-line entry."""

import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy.util import validate_result

from pvfmu.experiment import simulate
from pvfmu.reference import REF_OUTPUTS, REFERENCE_DIR, read_csv, read_options
from pvfmu.runner import assert_bands, outcome

ROOT = Path(__file__).resolve().parents[2]
NAMES = ["fill-up", "circuit-defect", "pressure-limiting"]


@pytest.mark.parametrize("name", NAMES)
def test_simulate_fmu_runs_show_the_check_points(fmu_path, scenarios, name):
    """The demo's own path (simulate_fmu, 1 ms, default tolerance, inputs as a table)."""
    scn = scenarios[name]
    res, _ = simulate(fmu_path, scn)
    assert_bands(scn, {k: res[k] for k in res.dtype.names})


# How far a fresh run may stray from the shipped reference results, relative to each signal's
# range. The reference is this FMU's own output at the default tolerance, and on this platform
# a rebuild reproduces it to the last bit (the Linux binaries give the same bits, asserted in
# test_platforms.py). 1e-6 is below the solver's own error at the default tolerance (p2 within
# 1.2e-6 to 4.7e-6 of a tight run): any change of the model or of the solver's steps shows, and
# then the reference must be regenerated (./run demo --write-reference) and its diff reviewed.
REFERENCE_BOUND = 1e-6


def reference_failures(res, ref, bound=REFERENCE_BOUND):
    """What keeps a fresh run `res` (on the reference's time stamps) from reproducing the
    reference `ref`: fmpy's cross-check rule (validate_result) and each signal within `bound`
    of its range; a signal constant to round-off must stay constant to that round-off."""
    failures = []
    # The FMI cross-check rule (fmpy's validate_result): no sample outside the band. Its band
    # has zero width for a signal constant to round-off (p3 and T3 of the fill-up), where it
    # flags a sample of an identical copy; constants are judged by the check below.
    varying = [k for k in REF_OUTPUTS if np.ptp(ref[k]) > 1e-9 * np.abs(ref[k]).max()]
    outside = validate_result(res[["time"] + varying], ref[["time"] + varying])
    if outside:
        failures.append(f"validate_result: {outside} samples outside the band")
    for k in REF_OUTPUTS:
        diff = np.abs(res[k] - ref[k]).max()
        if k in varying:
            dev = diff / (ref[k].max() - ref[k].min())
            if not dev <= bound:
                failures.append(f"{k} deviates by {dev:.2e} of its range")
        elif not diff <= 1e-9 * np.abs(ref[k]).max():
            failures.append(f"constant {k} moves by {diff:.2e}")
    return failures


@pytest.mark.parametrize("name", NAMES)
def test_fresh_run_reproduces_the_shipped_reference(fmu_path, scenarios, name):
    d = REFERENCE_DIR / name
    ref = read_csv(d / "ProtectionValve_ref.csv")
    opts = read_options(d / "ProtectionValve_ref.opt")
    assert len(ref) <= 1000
    scn = scenarios[name]
    res, _ = simulate(fmu_path, scn, output_interval=opts["StepSize"], rtol=opts["RelTol"],
                      outputs=REF_OUTPUTS, stop_time=opts["StopTime"])
    # The fresh run on the reference's time stamps (the reference is the 1 ms run resampled).
    idx = np.searchsorted(res["time"], ref["time"] - 1e-9)
    assert np.allclose(res["time"][idx], ref["time"], atol=1e-9)
    fresh = res[idx]
    assert reference_failures(fresh, ref) == []
    for k in REF_OUTPUTS:
        dev = np.abs(fresh[k] - ref[k]).max() / max(np.ptp(ref[k]), 1e-300)
        print(f"{name}: {k} within {dev:.1e} of its range")
    # The check fails at a drift a model change would cause: p2 moved by 1e-4 of its range.
    perturbed = ref.copy()
    perturbed["p2"] = ref["p2"] + 1e-4 * np.ptp(ref["p2"])
    assert any(f.startswith("p2 deviates") for f in reference_failures(fresh, perturbed))
    # The reference itself shows MODEL.md's check points where its samples fall on them.
    on_grid = [c for c in scn.checks if c["kind"] == "value"
               and np.min(np.abs(ref["time"] - c["time"])) < 1e-9]
    for c in on_grid:
        label, exp, got, digit, _ = outcome(c, {k: ref[k] for k in ref.dtype.names})
        assert abs(got - exp) <= max(1e-3 * abs(exp), digit), f"{name}: {label} = {got}, expected {exp}"


def test_reference_results_travel_in_the_fmu(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        names = set(z.namelist())
        for n in NAMES:
            for f in ["ProtectionValve_ref.csv", "ProtectionValve_in.csv", "ProtectionValve_ref.opt"]:
                member = f"extra/io.github.protectionvalve.reference/{n}/{f}"
                assert member in names
                # the files the test above holds the FMU to, not an older copy
                assert z.read(member) == (REFERENCE_DIR / n / f).read_bytes(), member


def test_demo_writes_csv_and_png_reproducibly(fmu_path, tmp_path):
    cmd = [sys.executable, str(ROOT / "python" / "demo.py"), "pressure-limiting", "--results", str(tmp_path)]
    run = subprocess.run(cmd, capture_output=True, text=True, check=True)
    out = run.stdout
    assert "Summary" in out and "pressure-limiting" in out and "steps" in out
    # fmpy is handed every input of the FMU: it warns of none missing, nor of anything else
    assert "Warning" not in out + run.stderr, out + run.stderr
    csv = (tmp_path / "pressure-limiting.csv").read_bytes()
    png = (tmp_path / "pressure-limiting.png").read_bytes()
    assert png.startswith(b"\x89PNG") and len(png) > 10_000
    header = csv.splitlines()[0].decode()
    assert header.startswith("time,p1,p2,p3,xPV,xMV,I,U,T1,T2,T3")
    subprocess.run(cmd, capture_output=True, text=True, check=True)
    assert (tmp_path / "pressure-limiting.csv").read_bytes() == csv
    assert (tmp_path / "pressure-limiting.png").read_bytes() == png


def _sim(*args):
    return subprocess.run([sys.executable, str(ROOT / "python" / "simulate.py"), *args],
                          capture_output=True, text=True)


def test_command_line_rejects_unknown_names_and_bad_values():
    r = _sim("--set", "noSuchThing=1")
    assert r.returncode != 0 and "noSuchThing" in r.stderr
    r = _sim("--set", "dS=eight")
    assert r.returncode != 0 and "eight" in r.stderr and "dS" in r.stderr
    r = _sim("--vars", "p1,bogus")
    assert r.returncode != 0 and "bogus" in r.stderr
    r = _sim("--set", "m1=1")
    assert r.returncode != 0 and "m1" in r.stderr


def test_command_line_run_with_overrides_and_input_csv(tmp_path):
    inp = tmp_path / "in.csv"
    inp.write_text("time,sigmaC,U\n0,0.02,0\n0.05,0.02,0\n0.05,0.0,24\n0.1,0.0,24\n")
    out = tmp_path / "out.csv"
    r = _sim("--stop", "0.1", "--set", "dS=0.002", "--set", "p1=9e5", "--input", str(inp),
             "--output", str(out), "--vars", "p1,I")
    assert r.returncode == 0, r.stderr
    a = np.genfromtxt(out, delimiter=",", names=True)
    assert a["p1"][0] == 9e5 and len(a) == 101
    assert a["I"][40] == 0.0 and a["I"][-1] > 0.1  # the voltage step at 50 ms drives the coil


def test_demo_runs_the_coupled_system_reproducibly(tmp_path):
    cmd = [sys.executable, str(ROOT / "python" / "demo.py"), "coupled", "--results", str(tmp_path)]
    run = subprocess.run(cmd, capture_output=True, text=True, check=True)
    out = run.stdout
    assert "governor unloads / loads at" in out and "target first reached" in out
    assert "Warning" not in out + run.stderr, out + run.stderr
    csv, png = (tmp_path / "coupled.csv").read_bytes(), (tmp_path / "coupled.png").read_bytes()
    assert png.startswith(b"\x89PNG") and len(png) > 10_000
    rows = csv.splitlines()
    assert rows[0].decode().startswith("time,p1,p2,pReservoir,pBrake,xPV,xMV,U,unloaded")
    assert len(rows) == 15_002  # every 10 ms point of the 150 s, and the header
    subprocess.run(cmd, capture_output=True, text=True, check=True)
    assert (tmp_path / "coupled.csv").read_bytes() == csv
    assert (tmp_path / "coupled.png").read_bytes() == png
