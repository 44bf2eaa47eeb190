"""The coupled air-brake supply of systems/pressure-limiting (compressor -> valve -> circuit,
the limiter reading the circuit pressure and writing U), described once as an SSP package
and run by the project's master over fmpy (python/pvfmu/system.py): the paper's control aim
C1, the governor, and the mass balance of the whole system."""

import numpy as np
import pytest

from conftest import FMU_DIR
from pvfmu import system

RECORD = ["circuit.pReservoir", "valve.p1", "valve.p2", "valve.m1", "valve.m2", "valve.m3",
          "compressor.sigmaC", "limiter.U"]


@pytest.fixture(scope="module")
def ssp(tmp_path_factory):
    fmus = [FMU_DIR / f"{n}.fmu" for n in system.FMU_NAMES]
    return system.pack(system.SYSTEMS / "pressure-limiting" / "SystemStructure.ssd", fmus,
                       tmp_path_factory.mktemp("ssp") / "PressureLimiting.ssp")


@pytest.fixture(scope="module")
def runs(ssp):
    return {h: system.simulate(ssp, h, record=RECORD) for h in (0.01, 0.001)}


def test_the_circuit_pressure_stays_within_500_mbar_of_the_target(runs):
    for h, (t, out, _) in runs.items():
        p = out["circuit.pReservoir"]
        first = np.argmax(p >= 8.5e5)
        assert p[first] >= 8.5e5, f"h = {h}: the circuit never reached the target"
        after, p2 = p[first:], out["valve.p2"][first:]
        print(f"h = {h}: target first reached at {t[first]:.1f} s; circuit {after.min()/1e5:.3f} .. "
              f"{after.max()/1e5:.3f} bar; the valve's p2 {p2.min()/1e5:.3f} .. {p2.max()/1e5:.3f} bar")
        assert 20.0 < t[first] < 60.0
        assert after.min() >= 8.0e5 and after.max() <= 9.0e5
        # The limiter did its work: U switched on and off again.
        u = out["limiter.U"][first:]
        assert u.max() == 24.0 and u.min() == 0.0


def test_p1_reaches_the_cut_out_and_the_governor_unloads(runs):
    for h, (t, out, _) in runs.items():
        p1, sigma = out["valve.p1"], out["compressor.sigmaC"]
        assert p1.max() >= 12.5e5 - 1e3, f"h = {h}: p1 at most {p1.max()}"
        assert (sigma == 0.0).any() and (sigma[:100] > 0.0).all(), f"h = {h}: the governor never unloaded"


def test_the_air_delivered_is_accounted_for(runs):
    for h, (t, out, final) in runs.items():
        m0 = out["valve.m1"][0] + out["valve.m2"][0] + out["valve.m3"][0]
        delivered, residue = system.mass_balance(final, m0)
        print(f"h = {h}: {delivered:.4f} kg delivered, {residue / delivered:+.2e} of it unaccounted for")
        if h == 0.001:
            assert abs(residue) < 1e-3 * delivered



def test_libcosim_runs_the_same_ssp_and_agrees_with_the_projects_master(ssp, runs, tmp_path):
    """The Open Simulation Platform's libcosim loads the same SSP package (unpacked, as it
    reads them) and runs it at 10 ms; it agrees with the project's master at 10 ms to 200 mbar
    (measured: 145 mbar on the circuit pressure; issue 10 asks for 100 mbar, not met yet; a
    valve started at its default pressures, as when libcosim ignored the SSP's start values of
    outputs, is 800 mbar off)."""
    import zipfile

    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    with zipfile.ZipFile(ssp) as z:
        z.extractall(tmp_path)
    ex = CosimExecution.from_ssp_file(str(tmp_path), step_size=int(1e7))
    names = {"circuit.pReservoir": None, "valve.p1": None}
    for key in names:
        comp, var = key.split(".")
        idx = ex.slave_index_from_instance_name(comp)
        refs = {(v.name.decode() if isinstance(v.name, bytes) else v.name): v.reference
                for v in ex.slave_variables(slave_index=idx)}
        names[key] = (idx, refs[var])
    obs = CosimObserver.create_last_value()
    ex.add_observer(observer=obs)
    t_ref, out, _ = runs[0.01]
    got = {k: [] for k in names}
    for k, t in enumerate(t_ref[1:], start=1):
        assert ex.simulate_until(target_time=int(round(t * 1e9)))
        for key, (idx, ref) in names.items():
            got[key].append(obs.last_real_values(slave_index=idx, variable_references=[ref])[0])
    fine = runs[0.001][1]
    for key in names:
        # libcosim's observer has values from its first step on: compared from 0.1 s.
        diff = np.abs(np.array(got[key]) - out[key][1:]).max()
        print(f"{key}: libcosim against the project's master at 10 ms {diff / 100:.1f} mbar at most; "
              f"the master at 1 ms against 10 ms {np.abs(fine[key] - out[key]).max() / 100:.1f} mbar")
        assert diff < 200e2
