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
from pvfmu.runner import assert_bands

ROOT = Path(__file__).resolve().parents[2]
NAMES = ["fill-up", "circuit-defect", "pressure-limiting"]


@pytest.mark.parametrize("name", NAMES)
def test_simulate_fmu_runs_show_the_check_points(fmu_path, scenarios, name):
    """The demo's own path (simulate_fmu, 1 ms, default tolerance, inputs as a table)."""
    scn = scenarios[name]
    res, _ = simulate(fmu_path, scn)
    assert_bands(scn, {k: res[k] for k in res.dtype.names})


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
    # The FMI cross-check rule (fmpy's validate_result): no sample outside the band. Its band
    # has zero width for a signal constant to round-off (p3 and T3 of the fill-up), where it flags a sample
    # of an identical copy; constants are judged by the tighter check below.
    varying = [k for k in REF_OUTPUTS if np.ptp(ref[k]) > 1e-9 * np.abs(ref[k]).max()]
    assert validate_result(res[idx][["time"] + varying], ref[["time"] + varying]) == 0
    # Tighter: within 0.1 % of each signal's range; a signal constant to round-off (the same
    # 1e-9 of its size as above) must stay constant to that round-off.
    for k in REF_OUTPUTS:
        diff = np.abs(res[k][idx] - ref[k]).max()
        if k in varying:
            dev = diff / (ref[k].max() - ref[k].min())
            assert dev < 1e-3, f"{name}: {k} deviates by {dev:.2e} of its range"
        else:
            assert diff <= 1e-9 * np.abs(ref[k]).max(), f"{name}: constant {k} moves by {diff:.2e}"


def test_reference_results_travel_in_the_fmu(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        names = set(z.namelist())
    for n in NAMES:
        for f in ["ProtectionValve_ref.csv", "ProtectionValve_in.csv", "ProtectionValve_ref.opt"]:
            assert f"extra/io.github.protectionvalve.reference/{n}/{f}" in names


def test_demo_writes_csv_and_png_reproducibly(fmu_path, tmp_path):
    cmd = [sys.executable, str(ROOT / "python" / "demo.py"), "pressure-limiting", "--results", str(tmp_path)]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    assert "Summary" in out and "pressure-limiting" in out and "steps" in out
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
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    assert "governor unloads / loads at" in out and "target first reached" in out
    csv, png = (tmp_path / "coupled.csv").read_bytes(), (tmp_path / "coupled.png").read_bytes()
    assert png.startswith(b"\x89PNG") and len(png) > 10_000
    rows = csv.splitlines()
    assert rows[0].decode().startswith("time,p1,p2,pReservoir,pBrake,xPV,xMV,U,unloaded")
    assert len(rows) == 15_002  # every 10 ms point of the 150 s, and the header
    subprocess.run(cmd, capture_output=True, text=True, check=True)
    assert (tmp_path / "coupled.csv").read_bytes() == csv
    assert (tmp_path / "coupled.png").read_bytes() == png
