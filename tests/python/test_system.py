"""The coupled air-brake supply of systems/pressure-limiting (compressor -> valve -> circuit,
the limiter reading the circuit pressure and writing U; the valve connects the circuit by
pressure), described once as an SSP package and run by the project's master over fmpy
(python/pvfmu/system.py) as Jacobi at 10 ms and at 1 ms and as Gauss-Seidel at 10 ms in the
`.ssd`'s order and the reverse one, and by the Open Simulation Platform's libcosim at 10 ms;
and the same with a plain circuit written here, that knows nothing of the valve. The paper's
control aim C1, the governor, the mass balance of the whole system, and the agreement of the
runs, compared at every 10 ms point of the 150 s."""

import math

import numpy as np
import pytest

from conftest import FMU_DIR
from pvfmu import system
from pvfmu.libcosim import run as libcosim_run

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


ORDER = ["compressor", "valve", "circuit", "limiter"]  # the .ssd's element order
# (label, step, master, order): the runs of each system; "J1" is the reference of the others.
RUNS = [("J10", 0.01, "jacobi", None), ("J1", 0.001, "jacobi", None),
        ("GS10", 0.01, "gauss-seidel", ORDER), ("GS10-reverse", 0.01, "gauss-seidel", ORDER[::-1])]


@pytest.fixture(scope="module")
def runs(ssp):
    """label -> (time, {component.variable: values}, final values), and h -> the Jacobi run."""
    out = {label: system.simulate(ssp, h, record=RECORD, every=0.01, master=m, order=o)
           for label, h, m, o in RUNS}
    # the Jacobi run at 10 ms on libcosim's clock (whole nanoseconds)
    out["J10ns"] = system.simulate(ssp, 0.01, record=RECORD, every=0.01, clock="nanoseconds")
    out[0.01], out[0.001] = out["J10"], out["J1"]
    return out


class PlainCircuit:
    """A brake circuit as a user would write one, knowing nothing of the valve: a 20 L
    reservoir at a constant 293 K fed by the flow it is handed (the valve's flow for the step,
    `sigmaValve`), and a 1 L brake chamber filled from it through a 5 mm orifice for 1 s every
    10 s from 5 s on, vented through the same orifice between applications. Integrated by
    Heun's method at 0.5 ms, whatever the communication step. The interface of the master's
    components (FmuComponent)."""

    R, T, V, VB, AREA, ALPHA, PENV, DPLAM = 287.0, 293.0, 0.02, 0.001, math.pi / 4 * 0.005**2, 0.8, 1e5, 1e4

    def setup(self, starts):
        p0 = starts.get("pReservoirStart", 6e5)
        self.m = [p0 * self.V / (self.R * self.T), self.PENV * self.VB / (self.R * self.T)]
        self.air_start = sum(self.m)
        self.sigma, self.taken, self.vented = 0.0, 0.0, 0.0

    def _flow(self, pa, pb):
        """Air from a to b through the orifice: compressible, choked, a linear blend near dp = 0."""
        k = 1.4
        rc = (2 / (k + 1)) ** (k / (k - 1))
        pu, pd, sign = (pa, pb, 1.0) if pa >= pb else (pb, pa, -1.0)
        rho = pu / (self.R * self.T)

        def nozzle(pd):
            r = max(pd / pu, rc)
            psi = math.sqrt(2 * k / (k - 1) * (r ** (2 / k) - r ** ((k + 1) / k)))
            return self.ALPHA * self.AREA * math.sqrt(pu * rho) * psi

        dp = pu - pd
        if dp >= self.DPLAM:
            return sign * nozzle(pd)
        z = dp / self.DPLAM
        return sign * nozzle(pu - self.DPLAM) * (5 * z - z**3) / 4

    def _rates(self, t, m):
        pr, pb = (mi * self.R * self.T / v for mi, v in zip(m, (self.V, self.VB)))
        on = t >= 5.0 - 1e-9 and (t - 5.0 + 1e-9) % 10.0 < 1.0
        apply = self._flow(pr, pb) if on else 0.0
        vent = 0.0 if on else self._flow(pb, self.PENV)
        return [self.sigma - apply, apply - vent], vent

    def do_step(self, t, h):
        n = max(1, int(round(h / 5e-4)))
        dt = h / n
        for i in range(n):
            ts = t + i * dt
            f0, v0 = self._rates(ts, self.m)
            m1 = [a + dt * b for a, b in zip(self.m, f0)]
            f1, v1 = self._rates(ts + dt, m1)
            self.m = [a + dt / 2 * (b + c) for a, b, c in zip(self.m, f0, f1)]
            self.vented += dt / 2 * (v0 + v1)
        self.taken += self.sigma * h

    def set(self, var, value):
        assert var == "sigmaValve", var
        self.sigma = value

    def get(self, var):
        return {"pReservoir": self.m[0] * self.R * self.T / self.V,
                "pBrake": self.m[1] * self.R * self.T / self.VB,
                "TS": self.T, "mTaken": self.taken}[var]

    def final(self):
        return {"air": sum(self.m), "airStart": self.air_start, "mVented": self.vented}

    def close(self):
        pass


@pytest.fixture(scope="module")
def plain_runs(ssp):
    """The system with PlainCircuit in place of the BrakeCircuit FMU."""
    return {label: system.simulate(ssp, h, record=RECORD, every=0.01, master=m, order=o,
                                   components={"circuit": PlainCircuit()})
            for label, h, m, o in RUNS}


@pytest.fixture(scope="module")
def libcosim(ssp, runs):
    """libcosim's run of the same package at 10 ms: the compared variables at every point from
    the first step on."""
    t = runs["J10"][0]
    return libcosim_run(ssp, COMPARED, t[-1], 0.01)[1]


def every_run(runs, plain_runs):
    for label, _, _, _ in RUNS:
        yield f"{label}, BrakeCircuit", runs[label]
        yield f"{label}, plain circuit", plain_runs[label]


def test_the_circuit_pressure_stays_within_500_mbar_of_the_target(runs, plain_runs):
    for h, (t, out, _) in every_run(runs, plain_runs):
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


def test_p1_reaches_the_cut_out_and_the_unloader_cycles(runs, plain_runs):
    for h, (t, out, _) in every_run(runs, plain_runs):
        p1, unloaded = out["valve.p1"], out["compressor.unloaded"]
        assert p1.max() >= 12.5e5 - 1e3, f"h = {h}: p1 at most {p1.max()}"
        changes = t[1:][np.diff(unloaded) != 0]
        print(f"h = {h}: p1 at most {p1.max()/1e5:.3f} bar; the governor unloads and loads at "
              f"{', '.join(f'{x:.2f}' for x in changes)} s")
        # Loaded at the start; unloaded at the cut-out, loaded again at the cut-in.
        assert unloaded[0] == 0 and len(changes) >= 2, f"h = {h}: the unloader did not cycle"


def test_the_air_delivered_is_accounted_for(runs, plain_runs):
    for h, (t, out, final) in every_run(runs, plain_runs):
        m0 = out["valve.m1"][0] + out["valve.m2"][0] + out["valve.m3"][0]
        delivered, residue = system.mass_balance(final, m0)
        # The air in transit at the end: delivered by the compressor over the last step and
        # not yet given to the valve, and taken by the circuit and not yet given by the valve.
        transit = (out["compressor.mDelivered"][-1] - out["valve.mSupply"][-1]) - \
            (out["circuit.mTaken"][-1] - out["valve.mCircuit"][-1])
        print(f"h = {h}: {delivered:.4f} kg delivered, {residue / delivered:+.2e} of it unaccounted "
              f"for; {transit / delivered:+.2e} in transit between the FMUs at the end")
        # What is in transit is at most a step's air: within 1e-4 of the delivered at 10 ms.
        assert abs(residue) < 1e-4 * delivered
        # The residue is the air in transit, nothing else.
        assert abs(residue - transit) < 1e-6 * delivered


# Gauss-Seidel steps the limiter after the circuit (or the valve after the limiter), so that
# it reads the reservoir's pressure, or the valve its voltage, a step later than a Jacobi
# master hands them: a 10 ms shift of the 100 Hz on/off loop, which moves its switchings by a
# sample (30 mbar of a 3 bar/s refill) and, through the next brake application, by up to
# four. What such runs are held to: the same cycles as the reference (C1, the governor, the
# mass balance, above) within 300 mbar at every point. A coupling that lost or lagged air
# (a forecast handed twice: 574 mbar) fails it.
GAUSS_SEIDEL_BOUND = 300e2


def test_jacobi_and_libcosim_agree_within_100_mbar_and_gauss_seidel_within_its_bound(runs, plain_runs, libcosim):
    """Every run at 10 ms against the master's Jacobi run at 1 ms, on the circuit pressure
    and on p1 at every 10 ms point of the run (libcosim's observer from its first step on)."""
    coarse, fine = runs[0.01][1], runs[0.001][1]
    for circuit, rs in [("BrakeCircuit", runs), ("plain circuit", plain_runs)]:
        for label in ["J10", "GS10", "GS10-reverse"]:
            for key in COMPARED:
                diff = np.abs(rs[label][1][key] - rs["J1"][1][key])
                print(f"{circuit}, {label} against J1: {key} {diff.max() / 100:.1f} mbar at most, "
                      f"median {np.median(diff) / 100:.1f}")
                bound = 100e2 if label == "J10" else GAUSS_SEIDEL_BOUND
                assert diff.max() < bound, f"{circuit}, {label}: {key}: {diff.max() / 100:.1f} mbar"
    for key in COMPARED:
        pairs = {
            "the master at 1 ms against 10 ms": np.abs(fine[key] - coarse[key]),
            "libcosim against the master at 10 ms": np.abs(libcosim[key] - coarse[key][1:]),
            "libcosim against the master at 1 ms": np.abs(libcosim[key] - fine[key][1:]),
        }
        for what, diff in pairs.items():
            print(f"{key}: {what}: {diff.max() / 100:.1f} mbar at most, median {np.median(diff) / 100:.1f}")
            assert diff.max() < 100e2, f"{key}: {what}: {diff.max() / 100:.1f} mbar"
        # libcosim's fixed-step algorithm is Jacobi-type too: the same numbers, to the bit once
        # the master counts time in whole nanoseconds as libcosim does (the step t_(k+1) - t_k
        # then differs from 0.01 s in the last bits, which moves the results by 2.5e-4 Pa).
        same = np.abs(libcosim[key] - runs["J10ns"][1][key][1:]).max()
        print(f"{key}: libcosim against the master at 10 ms on its clock: {same:.1e} Pa; on a "
              f"clock of seconds {pairs['libcosim against the master at 10 ms'].max():.1e} Pa")
        assert same == 0.0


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


def test_the_system_carries_omsimulators_annotation():
    """OMSimulator reads the kind of system from its own vendor annotation and refuses the
    .ssd without it; other tools ignore it. It asks for a fixed-step co-simulation master at
    the system's 10 ms. (OMSimulator itself cannot be installed here: its PyPI package fetches
    its binaries at install time.)"""
    import xml.etree.ElementTree as ET

    oms = "{https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd}"
    root = ET.parse(system.SYSTEMS / "pressure-limiting" / "SystemStructure.ssd").getroot()
    sys_ = root.find("ssd:System", system.NS)
    annotations = sys_.findall("ssd:Annotations/{http://ssp-standard.org/SSP1/SystemStructureCommon}Annotation", system.NS)
    ours = [a for a in annotations if a.get("type") == "org.openmodelica"]
    assert len(ours) == 1
    master = ours[0].find(f"{oms}Annotations/{oms}SimulationInformation/{oms}FixedStepMaster")
    assert master is not None and float(master.get("stepSize")) == 0.01
    # Annotations come last in an ssd:System (SSP 1.0), after the connections.
    assert [c.tag.split("}")[1] for c in sys_][-1] == "Annotations"


def test_output_derivatives_extrapolate_p1_for_the_compressor(ssp, runs):
    """With `extrapolate=True` the master hands the compressor the valve's p1 extrapolated by
    its output derivative to the middle of the step. The valve is the only FMU here that
    gives output derivatives, so only that coupling changes: p1 comes closer to the run at
    1 ms (its median difference from 2.4 to 1.5 mbar), the circuit pressure does not move."""
    t, out, _ = system.simulate(ssp, 0.01, record=RECORD, every=0.01, extrapolate=True)
    ref, held = runs["J1"][1], runs["J10"][1]
    for key in COMPARED:
        diff, before = np.abs(out[key] - ref[key]), np.abs(held[key] - ref[key])
        print(f"extrapolated, {key}: {diff.max() / 100:.1f} mbar at most, median {np.median(diff) / 100:.1f} "
              f"(held: {before.max() / 100:.1f}, median {np.median(before) / 100:.1f})")
        assert diff.max() < 100e2
    p1 = [np.median(np.abs(r["valve.p1"] - ref["valve.p1"])) for r in (out, held)]
    assert p1[0] < 0.8 * p1[1], p1


REAL_TIME_RECORD = ["circuit.pReservoir", "valve.p1", "compressor.unloaded", "valve.m1", "valve.m2",
                    "valve.m3", "compressor.mDelivered", "valve.mSupply", "circuit.mTaken", "valve.mCircuit",
                    "circuit.solverSteps", "circuit.solverRejected"]


# the couplings the real-time setting is held to: the Jacobi master with BrakeCircuit,
# Gauss-Seidel in the .ssd's order, and the Jacobi master with the plain circuit written here
REAL_TIME_COUPLINGS = [("Jacobi, BrakeCircuit", "jacobi", None), ("Gauss-Seidel, BrakeCircuit", "gauss-seidel", ORDER),
                       ("Jacobi, plain circuit", "jacobi", None)]


@pytest.fixture(scope="module")
def real_time_runs(ssp):
    """The system as a rig runs it, at 1 ms, with `realTime` off and on in the valve and the
    circuit (the FMUs with an internal solver; the plain circuit has its own fixed steps),
    recorded at every point, under each coupling of REAL_TIME_COUPLINGS."""
    on = {"valve.realTime": 1, "circuit.realTime": 1}
    out = {}
    for label, master, order in REAL_TIME_COUPLINGS:
        plain = "plain" in label
        record = [k for k in REAL_TIME_RECORD if not (plain and "solver" in k)]
        for rt in (False, True):
            parts = {"circuit": PlainCircuit()} if plain else None
            out[(label, rt)] = system.simulate(ssp, 0.001, record=record, every=0.001, master=master, order=order,
                                               components=parts, starts=on if rt else None)
    return out


@pytest.mark.parametrize("label", [c[0] for c in REAL_TIME_COUPLINGS])
def test_real_time_keeps_c1_the_governor_and_the_air(real_time_runs, label):
    """With the setting on: C1 held once the target is first reached, the compressor's load
    and unload instants within 10 ms of the run with it off, the air accounted for within 1e-4
    of the delivered air; under each coupling."""
    (t, off, _), (_, on, final) = real_time_runs[(label, False)], real_time_runs[(label, True)]
    p = on["circuit.pReservoir"]
    first = np.argmax(p >= 8.5e5)
    assert p[first] >= 8.5e5 and 20.0 < t[first] < 60.0
    after = p[first:]
    diff = np.abs(on["circuit.pReservoir"] - off["circuit.pReservoir"])
    changes = [t[1:][np.diff(out["compressor.unloaded"]) != 0] for out in (off, on)]
    m0 = on["valve.m1"][0] + on["valve.m2"][0] + on["valve.m3"][0]
    delivered, residue = system.mass_balance(final, m0)
    print(f"{label}, realTime on at 1 ms: circuit {after.min() / 1e5:.3f} .. {after.max() / 1e5:.3f} bar once the "
          f"target is reached; {diff.max() / 100:.1f} mbar at most from the run with it off; the governor "
          f"switches at {', '.join(f'{x:.3f}' for x in changes[1])} s (off: "
          f"{', '.join(f'{x:.3f}' for x in changes[0])} s); {residue / delivered:+.2e} of the delivered air "
          f"unaccounted for")
    assert after.min() >= 8.0e5 and after.max() <= 9.0e5
    assert len(changes[0]) == len(changes[1]) >= 2
    assert np.abs(changes[0] - changes[1]).max() <= 0.01 + 1e-9
    assert abs(residue) < 1e-4 * delivered
    if "plain" in label:
        return
    # the circuit (by pressure: one integration per step) takes exactly one fixed step per
    # 1 ms call, none rejected; with the setting off, as many as its error control needs
    calls = len(t) - 1
    work = {rt: out["circuit.solverSteps"][-1] + out["circuit.solverRejected"][-1] for rt, out in (("off", off), ("on", on))}
    print(f"the circuit's solver attempts over {calls} calls: {work['on']:.0f} with realTime on, {work['off']:.0f} off")
    assert work["on"] == calls and on["circuit.solverRejected"][-1] == 0
