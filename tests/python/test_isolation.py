"""Isolation of a broken circuit by the electronic actuation (issue 32): the four-circuit system
with a PressureController in each limiter's place, its leak watch on
(systems/four-circuits-isolating, made from systems/four-circuits by pvfmu.variants), beside the
same system under the on/off limiters. The trailer line (circuit 3) breaks at 100 s; the rule
(fmus/controller/src/pulse.rs, docs/control.md): a fall faster than leakRate (0.2 bar/s) with
the valve shut, no consumption signalled, holds the valve shut for up to leakTest (1 s); a fall
still going on then declares the circuit broken and holds its valve shut to the end. No
consumption is signalled here: the brake applications and circuit 4's draws must pass the
test by themselves. Run under the project's Jacobi master, under Gauss-Seidel in the .ssd's order
(compressor, valve, circuits, controllers: each controller reads its circuit's pressure of the
same point) with the broken circuit replaced by one a user would write (BrokenTrailerLine)."""

import math

import numpy as np
import pytest

from conftest import FMU_DIR
from pvfmu import system, variants

LEAK_AT, LEAK_TEST = 100.0, 1.0
TARGET, C1_BAND = 8.5e5, 0.5e5
PRESSURES = (["valve.gallery.p1"] + [f"circuit{i}.pReservoir" for i in (1, 2, 3)]
             + ["consumers4.pReservoir"])
WATCH = [f"controller{i}.{v}" for i in range(1, 5)
         for v in ("U", "isolated", "leakTests", "longestLeakTest")]
# circuits 1 and 2 brake for 1 s every 10 s from 62 s and 64 s to the end; circuit 4's
# consumers draw every 5 s
BRAKES = {1: np.arange(62.0, 150.0, 10.0), 2: np.arange(64.0, 150.0, 10.0)}


class BrokenTrailerLine:
    """A trailer-supply circuit as a user would write one, knowing nothing of the valve or its
    controller: a 20 L reservoir of air held at 293 K, filled by the flow the valve hands it
    (`sigmaValve`, the element's `sigmaCircuitNext`), its line broken at 100 s: a hole of 8 mm
    to the atmosphere with a discharge coefficient of 0.6, ideal-gas orifice flow (choked below
    the critical ratio), integrated explicitly in 1 ms substeps. Its outputs are the ones the
    valve reads (`pReservoir`, `TS`); the interface of the master's components
    (pvfmu.system.FmuComponent)."""

    KAPPA, R, T, VOLUME, PENV = 1.4, 287.0, 293.0, 0.020, 1e5
    BREAK, AREA = 100.0, 0.6 * math.pi / 4 * 0.008 ** 2
    SUBSTEPS = 10

    def setup(self, starts):
        self.sigma = 0.0
        self.m = starts.get("pReservoirStart", self.PENV) * self.VOLUME / (self.R * self.T)
        self.leaked = self.taken = 0.0

    def pressure(self, m=None):
        return (self.m if m is None else m) * self.R * self.T / self.VOLUME

    def leak(self, p):
        k, ratio = self.KAPPA, self.PENV / p
        if ratio >= 1.0:
            return 0.0
        critical = (2 / (k + 1)) ** (k / (k - 1))
        if ratio <= critical:
            psi = math.sqrt(k * (2 / (k + 1)) ** ((k + 1) / (k - 1)))
        else:
            psi = math.sqrt(2 * k / (k - 1) * (ratio ** (2 / k) - ratio ** ((k + 1) / k)))
        return self.AREA * p * psi / math.sqrt(self.R * self.T)

    def set(self, var, value):
        assert var == "sigmaValve", var
        self.sigma = value

    def get(self, var):
        return {"pReservoir": self.pressure(), "TS": self.T}[var]

    def do_step(self, t, h):
        dt = h / self.SUBSTEPS
        for k in range(self.SUBSTEPS):
            broken = t + k * dt >= self.BREAK - 1e-9
            out = self.leak(self.pressure()) * dt if broken else 0.0
            # the hole cannot take the reservoir below the atmosphere within a substep
            out = min(out, max(self.m + self.sigma * dt - self.PENV * self.VOLUME / (self.R * self.T), 0.0))
            self.m += self.sigma * dt - out
            self.taken += self.sigma * dt
            self.leaked += out

    def final(self):
        return {"taken": self.taken, "leaked": self.leaked, "pReservoir": self.pressure()}

    def close(self):
        pass


# (label, master, the broken circuit of a user's own): Gauss-Seidel in the .ssd's order. The
# other two pairings hold as well (measured: docs/control.md); these two keep the test's time.
COUPLINGS = [("Jacobi, BrakeCircuit", "jacobi", False),
             ("Gauss-Seidel, the user's trailer circuit", "gauss-seidel", True)]


def ssp_of(name, tmp_path_factory):
    fmus = [FMU_DIR / f"{n}.fmu" for n in system.SYSTEM_FMUS[name]]
    return system.pack(system.SYSTEMS / name / "SystemStructure.ssd", fmus,
                       tmp_path_factory.mktemp(name) / f"{name}.ssp")


@pytest.fixture(scope="module")
def limiters(tmp_path_factory):
    """The four-circuit system as shipped, its on/off limiters, for the comparison."""
    t, rec, _ = system.simulate(ssp_of("four-circuits", tmp_path_factory), 0.01, record=PRESSURES,
                                every=0.01)
    return np.asarray(t), {k: np.asarray(v) for k, v in rec.items()}


@pytest.fixture(scope="module", params=COUPLINGS, ids=[c[0] for c in COUPLINGS])
def isolating(request, tmp_path_factory):
    label, master, users = request.param
    parts = {"circuit3": BrokenTrailerLine()} if users else None
    t, rec, final = system.simulate(ssp_of("four-circuits-isolating", tmp_path_factory), 0.01,
                                    record=PRESSURES + WATCH, every=0.01, master=master,
                                    components=parts)
    if users:
        # the user's circuit took its air from the valve and lost it through its hole
        c3 = final["circuit3"]
        print(f"{label}: circuit 3 took {c3['taken'] * 1e3:.1f} g and leaked {c3['leaked'] * 1e3:.1f} g")
        assert c3["leaked"] > 0.1 and c3["pReservoir"] < 1.2e5, c3
    return label, np.asarray(t), {k: np.asarray(v) for k, v in rec.items()}


def test_the_committed_system_is_the_one_made_from_the_four_circuits():
    committed = (system.SYSTEMS / "four-circuits-isolating" / "SystemStructure.ssd").read_text()
    assert committed == variants.made("four-circuits-isolating"), \
        "systems/four-circuits-isolating is stale: run PYTHONPATH=python python -m pvfmu.variants"


def test_the_broken_circuit_is_isolated_and_the_others_keep_their_air(isolating, limiters):
    label, t, r = isolating
    lt, lr = limiters
    declared = {i: float(t[np.argmax(r[f"controller{i}.isolated"] > 0.5)]) if r[f"controller{i}.isolated"].any()
                else None for i in range(1, 5)}
    after, lafter = t >= LEAK_AT, lt >= LEAK_AT
    gallery, lgallery = r["valve.gallery.p1"][after], lr["valve.gallery.p1"][lafter]
    print(f"{label}: declared broken: {declared}; from the leak on the gallery "
          f"{gallery.min() / 1e5:.3f}-{gallery.max() / 1e5:.3f} bar isolating, "
          f"{lgallery.min() / 1e5:.3f}-{lgallery.max() / 1e5:.3f} bar under the on/off limiters")
    p4, lp4 = r["consumers4.pReservoir"][after], lr["consumers4.pReservoir"][lafter]
    print(f"circuit 4 (no reservoir) from the leak on: {p4.min() / 1e5:.2f}-{p4.max() / 1e5:.2f} bar "
          f"isolating, {lp4.min() / 1e5:.2f}-{lp4.max() / 1e5:.2f} bar under the on/off limiters")
    for i in (1, 2):
        p, lp = r[f"circuit{i}.pReservoir"][after], lr[f"circuit{i}.pReservoir"][lafter]
        print(f"circuit {i} from the leak on: {p.min() / 1e5:.3f}-{p.max() / 1e5:.3f} bar isolating, "
              f"{lp.min() / 1e5:.3f}-{lp.max() / 1e5:.3f} bar under the on/off limiters")
        # with the isolation the intact circuits never leave C1's band, brake applications
        # included; under the limiters they follow the gallery down to element 3's balance
        assert TARGET - C1_BAND <= p.min() and p.max() <= TARGET + C1_BAND
        assert lp.min() < 6.0e5
    # circuit 3 alone is declared broken, within the test's second of the break (its fall is
    # seen within two samples, 20 ms)
    assert declared[1] is None and declared[2] is None and declared[4] is None
    assert LEAK_AT + LEAK_TEST <= declared[3] <= LEAK_AT + LEAK_TEST + 0.05, declared[3]
    # its valve is held shut from the break on, and the gallery stays in the governor's range,
    # dipping only while it refills the others (under the limiters it throttles near 6 bar,
    # element 3 an overflow valve on the broken line)
    u3 = r["controller3.U"][t >= LEAK_AT + 0.05]
    assert (u3 == 24.0).all()
    assert gallery.min() > TARGET - C1_BAND
    assert lr["valve.gallery.p1"][lt >= LEAK_AT + 10.0].max() < 7.0e5


def test_no_false_alarm_on_the_brake_applications_nor_on_the_consumers(isolating):
    """Every brake application after the target was reached and every draw of circuit 4's
    consumers starts a leak test (their falls are faster than leakRate), and so, while the
    elements stand open on the gallery near the target (about 82 s), does a neighbour's
    application; each ends well inside leakTest: the margin printed is what a longer
    application could add."""
    label, t, r = isolating
    final = {i: (int(r[f"controller{i}.leakTests"][-1]), r[f"controller{i}.longestLeakTest"][-1])
             for i in range(1, 5)}
    reached = {i: t[np.argmax(r[f"circuit{i}.pReservoir"] >= TARGET)] for i in (1, 2)}
    for i in (1, 2):
        applications = int((BRAKES[i] > reached[i]).sum())
        tests, longest = final[i]
        print(f"{label}: circuit {i}: {applications} brake applications after the target, {tests} leak tests, "
              f"the longest {longest:.2f} s of {LEAK_TEST:g} s")
        assert applications <= tests <= applications + 2
        assert 0.1 < longest < 0.5 * LEAK_TEST
    tests4, longest4 = final[4]
    print(f"{label}: circuit 4: {tests4} leak tests on its consumers' draws, the longest {longest4:.2f} s "
          f"of {LEAK_TEST:g} s")
    assert tests4 >= 10 and longest4 < 0.7 * LEAK_TEST
    assert not any(r[f"controller{i}.isolated"].any() for i in (1, 2, 4))
