"""The coupled air-brake supply of systems/pressure-limiting (compressor -> valve -> circuit,
the limiter reading the circuit pressure and writing U), described once as an SSP package
and run three ways: by the project's master over fmpy (python/pvfmu/system.py) at 10 ms and
at 1 ms, and by the Open Simulation Platform's libcosim at 10 ms. The paper's control aim
C1, the governor, the mass balance of the whole system, and the agreement of the three runs,
compared at every 10 ms point of the 150 s."""

import zipfile

import numpy as np
import pytest

from conftest import FMU_DIR
from pvfmu import system

RECORD = ["circuit.pReservoir", "circuit.pBrake", "valve.p1", "valve.p2", "valve.m1", "valve.m2",
          "valve.m3", "compressor.sigmaC", "compressor.unloaded", "limiter.U", "circuit.mTaken",
          "valve.mCircuit", "compressor.mDelivered", "valve.mSupply"]
COMPARED = ["circuit.pReservoir", "valve.p1"]
STEPS = (0.01, 0.001)


@pytest.fixture(scope="module")
def ssp(tmp_path_factory):
    fmus = [FMU_DIR / f"{n}.fmu" for n in system.FMU_NAMES]
    return system.pack(system.SYSTEMS / "pressure-limiting" / "SystemStructure.ssd", fmus,
                       tmp_path_factory.mktemp("ssp") / "PressureLimiting.ssp")


@pytest.fixture(scope="module")
def runs(ssp):
    return {h: system.simulate(ssp, h, record=RECORD, every=0.01) for h in STEPS}


@pytest.fixture(scope="module")
def libcosim(ssp, runs, tmp_path_factory):
    """libcosim's run of the same package (unpacked, as it reads them) at 10 ms: the compared
    variables at every point from the first step on."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    root = tmp_path_factory.mktemp("ssp-unpacked")
    with zipfile.ZipFile(ssp) as z:
        z.extractall(root)
    ex = CosimExecution.from_ssp_file(str(root), step_size=int(1e7))
    where = {}
    for key in COMPARED:
        comp, var = key.split(".")
        idx = ex.slave_index_from_instance_name(comp)
        refs = {(v.name.decode() if isinstance(v.name, bytes) else v.name): v.reference
                for v in ex.slave_variables(slave_index=idx)}
        where[key] = (idx, refs[var])
    obs = CosimObserver.create_last_value()
    ex.add_observer(observer=obs)
    t = runs[0.01][0]
    got = {k: [] for k in COMPARED}
    for k in range(1, len(t)):
        assert ex.simulate_until(target_time=k * 10_000_000)
        for key, (idx, ref) in where.items():
            got[key].append(obs.last_real_values(slave_index=idx, variable_references=[ref])[0])
    return {k: np.array(v) for k, v in got.items()}


def test_the_circuit_pressure_stays_within_500_mbar_of_the_target(runs):
    for h, (t, out, _) in runs.items():
        p = out["circuit.pReservoir"]
        first = np.argmax(p >= 8.5e5)
        assert p[first] >= 8.5e5, f"h = {h}: the circuit never reached the target"
        after, p2 = p[first:], out["valve.p2"][first:]
        print(f"h = {h}: target first reached at {t[first]:.2f} s; circuit {after.min()/1e5:.3f} .. "
              f"{after.max()/1e5:.3f} bar; the valve's p2 {p2.min()/1e5:.3f} .. {p2.max()/1e5:.3f} bar")
        assert 20.0 < t[first] < 60.0
        assert after.min() >= 8.0e5 and after.max() <= 9.0e5
        # Through the brake applications: every one of them drew the circuit down and the
        # limiter let air through again (U switched on and off again).
        u = out["limiter.U"][first:]
        assert u.max() == 24.0 and u.min() == 0.0
        assert out["circuit.pBrake"].max() > 8.0e5


def test_p1_reaches_the_cut_out_and_the_unloader_cycles(runs):
    for h, (t, out, _) in runs.items():
        p1, unloaded = out["valve.p1"], out["compressor.unloaded"]
        assert p1.max() >= 12.5e5 - 1e3, f"h = {h}: p1 at most {p1.max()}"
        changes = t[1:][np.diff(unloaded) != 0]
        print(f"h = {h}: p1 at most {p1.max()/1e5:.3f} bar; the governor unloads and loads at "
              f"{', '.join(f'{x:.2f}' for x in changes)} s")
        # Loaded at the start; unloaded at the cut-out, loaded again at the cut-in.
        assert unloaded[0] == 0 and len(changes) >= 2, f"h = {h}: the unloader did not cycle"


def test_the_air_delivered_is_accounted_for(runs):
    for h, (t, out, final) in runs.items():
        m0 = out["valve.m1"][0] + out["valve.m2"][0] + out["valve.m3"][0]
        delivered, residue = system.mass_balance(final, m0)
        # The air in transit at the end: delivered by the compressor over the last step and
        # not yet given to the valve, and taken by the circuit and not yet given by the valve.
        transit = (out["compressor.mDelivered"][-1] - out["valve.mSupply"][-1]) - \
            (out["circuit.mTaken"][-1] - out["valve.mCircuit"][-1])
        print(f"h = {h}: {delivered:.4f} kg delivered, {residue / delivered:+.2e} of it unaccounted "
              f"for; {transit / delivered:+.2e} in transit between the FMUs at the end")
        if h == 0.001:
            assert abs(residue) < 1e-3 * delivered
        # The residue is the air in transit, nothing else.
        assert abs(residue - transit) < 1e-6 * delivered


def test_the_three_runs_agree_within_100_mbar(runs, libcosim):
    """The master at 10 ms and at 1 ms, and libcosim at 10 ms, on the circuit pressure and
    on p1 at every 10 ms point of the run (libcosim's observer from its first step on)."""
    coarse, fine = runs[0.01][1], runs[0.001][1]
    for key in COMPARED:
        pairs = {
            "the master at 1 ms against 10 ms": np.abs(fine[key] - coarse[key]),
            "libcosim against the master at 10 ms": np.abs(libcosim[key] - coarse[key][1:]),
            "libcosim against the master at 1 ms": np.abs(libcosim[key] - fine[key][1:]),
        }
        for what, diff in pairs.items():
            print(f"{key}: {what}: {diff.max() / 100:.1f} mbar at most, median {np.median(diff) / 100:.1f}")
            assert diff.max() < 100e2, f"{key}: {what}: {diff.max() / 100:.1f} mbar"
        # libcosim's fixed-step algorithm is Jacobi-type too: the same numbers to round-off.
        same = pairs["libcosim against the master at 10 ms"].max()
        print(f"{key}: libcosim against the master at 10 ms: {same:.1e} Pa at most")
        assert same < 1.0


def test_fmpy_ssp_cannot_run_the_system_and_why(ssp):
    """fmpy's own SSP simulation (`fmpy.ssp.simulation.simulate_ssp`, fmpy 0.3) sets every
    connector to 0.0 before the first step and applies none of the `.ssd`'s parameter
    bindings (only a parameter set passed in). So the valve is handed a compressor air
    temperature of 0 K, which it rightly refuses (fmi2Discard: below its minimum of 1 K). When
    this test fails, fmpy has changed: run the system through it and compare."""
    from fmpy.fmi1 import FMICallException
    from fmpy.ssp.simulation import simulate_ssp

    with pytest.raises(FMICallException, match="fmi2SetReal failed with status 2"):
        simulate_ssp(str(ssp), stop_time=0.1, step_size=0.01)
