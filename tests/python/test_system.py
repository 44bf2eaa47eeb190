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

