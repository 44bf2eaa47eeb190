"""The PressureController (fmus/controller, designed from the model; docs/control.md) against
the on/off PressureLimiter, in the systems where the difference shows: a circuit without a
reservoir (systems/reservoir-less: the valve's 1.5 L output chamber and line, a consumer
drawing about 1 g/s for 0.5 s every 5 s), at 10 ms and at 1 ms coupling, and the shipped
single-circuit system with its 20 L reservoir, the controller in the limiter's place."""

import math
import re

import numpy as np
import pytest

from conftest import FMU_DIR
from pvfmu import system, variants

TARGET, C1_BAND = 8.5e5, 0.5e5
RECORD = ["valve.p2", "valve.p1", "control.U"]


def ssp_of(name, tmp_path_factory, ssd_text=None):
    fmus = [FMU_DIR / f"{n}.fmu" for n in system.SYSTEM_FMUS[name]]
    ssd = system.SYSTEMS / name / "SystemStructure.ssd"
    out = tmp_path_factory.mktemp(name)
    if ssd_text is not None:
        ssd = out / "SystemStructure.ssd"
        ssd.write_text(ssd_text)
    return system.pack(ssd, fmus, out / f"{name}.ssp")


def band_once_reached(t, p, target=TARGET):
    """(first time at the target, lowest, highest) from then on."""
    k = np.nonzero(p >= target)[0]
    assert len(k), "the target is never reached"
    after = p[k[0]:]
    return t[k[0]], after.min(), after.max()


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    out = {}
    for name in ("reservoir-less", "reservoir-less-limiter"):
        ssp = ssp_of(name, tmp_path_factory)
        for h in (0.01, 0.001):
            t, rec, _ = system.simulate(ssp, h, record=RECORD, every=0.01)
            out[(name, h)] = (np.asarray(t), {k: np.asarray(v) for k, v in rec.items()})
    return out


@pytest.mark.parametrize("h", [0.01, 0.001])
def test_the_controller_holds_c1_on_a_circuit_without_a_reservoir(runs, h):
    t, rec = runs[("reservoir-less", h)]
    first, lo, hi = band_once_reached(t, rec["valve.p2"])
    lt, lrec = runs[("reservoir-less-limiter", h)]
    lfirst, llo, lhi = band_once_reached(lt, lrec["valve.p2"])
    print(f"h = {h * 1e3:.0f} ms: the controller {lo / 1e5:.2f}-{hi / 1e5:.2f} bar from {first:.2f} s; "
          f"the on/off limiter {llo / 1e5:.2f}-{lhi / 1e5:.2f} bar from {lfirst:.2f} s; "
          f"supply {rec['valve.p1'].min() / 1e5:.2f}-{rec['valve.p1'].max() / 1e5:.2f} bar")
    assert TARGET - C1_BAND <= lo and hi <= TARGET + C1_BAND, (lo, hi)
    # the on/off limiter on the same circuit does not hold it: each release admits bars
    assert lhi > TARGET + C1_BAND + 0.5e5, lhi
    # the controller pulses (U switches) and does not hold the valve open once there
    u = rec["control.U"][t >= first]
    assert 0.0 < (u == 0.0).mean() < 0.2


def test_the_controller_reaches_the_same_band_at_10_ms_and_1_ms(runs):
    """Its decisions are applied one period after the sample that made them, as the
    limiter's are, so the two couplings hold the same band (a pulse may fall a sample apart:
    pointwise the two runs part by a pulse's rise where it does)."""
    bands = {}
    for h in (0.01, 0.001):
        t, rec = runs[("reservoir-less", h)]
        bands[h] = band_once_reached(t, rec["valve.p2"])
    (f10, lo10, hi10), (f1, lo1, hi1) = bands[0.01], bands[0.001]
    print(f"10 ms: {lo10 / 1e5:.3f}-{hi10 / 1e5:.3f} bar from {f10:.2f} s; 1 ms: {lo1 / 1e5:.3f}-{hi1 / 1e5:.3f} bar from {f1:.2f} s")
    assert abs(f10 - f1) < 0.05
    assert abs(lo10 - lo1) < 100e2 and abs(hi10 - hi1) < 100e2


def controller_in(ssd_text, volume):
    """The single-circuit system's .ssd with the controller in the limiter's place."""
    limiter = re.search(r'      <ssd:Component name="limiter".*?</ssd:Component>\n', ssd_text, re.S).group(0)
    controller = variants.controller("limiter", {"pMeasured": "600000", "pSupply": "600000",
                                                  "target": "850000", "circuitVolume": volume})
    text = ssd_text.replace(limiter, controller)
    supply = '      <ssd:Connection startElement="valve" startConnector="p1" endElement="limiter" endConnector="pSupply"/>\n'
    return text.replace("    </ssd:Connections>", supply + "    </ssd:Connections>")


def test_the_controller_keeps_c1_in_the_shipped_system_no_wider_than_the_limiter(tmp_path_factory):
    """The shipped system (a 20 L reservoir behind a line, brake applications) with the
    controller reading the reservoir and the supply: C1 once the target is reached, brake
    applications aside as for the limiter, and a band no wider than the limiter's."""
    shipped = (system.SYSTEMS / "pressure-limiting" / "SystemStructure.ssd").read_text()
    fmus = ["Compressor", "ProtectionValve", "BrakeCircuit", "PressureController"]
    out = tmp_path_factory.mktemp("shipped")
    (out / "SystemStructure.ssd").write_text(controller_in(shipped, 0.021))
    ssp = system.pack(out / "SystemStructure.ssd", [FMU_DIR / f"{n}.fmu" for n in fmus], out / "c.ssp")
    lim = system.pack(system.SYSTEMS / "pressure-limiting" / "SystemStructure.ssd",
                      [FMU_DIR / f"{n}.fmu" for n in system.SYSTEM_FMUS["pressure-limiting"]], out / "l.ssp")
    bands = {}
    for label, package in (("controller", ssp), ("limiter", lim)):
        t, rec, _ = system.simulate(package, 0.01, record=["circuit.pReservoir"], every=0.01)
        t, p = np.asarray(t), np.asarray(rec["circuit.pReservoir"])
        bands[label] = band_once_reached(t, p)
    (cf, clo, chi), (lf, llo, lhi) = bands["controller"], bands["limiter"]
    print(f"shipped system: the controller {clo / 1e5:.2f}-{chi / 1e5:.2f} bar from {cf:.1f} s, "
          f"the limiter {llo / 1e5:.2f}-{lhi / 1e5:.2f} bar from {lf:.1f} s")
    assert TARGET - C1_BAND <= clo and chi <= TARGET + C1_BAND
    assert chi - clo <= lhi - llo + 1e2, (bands,)


class OrificeConsumer:
    """An auxiliary consumer as a user would write one, knowing nothing of the valve or the
    controller: an orifice to the atmosphere, choked, of 0.5 mm2 effective area (about 1 g/s
    at 8.5 bar and 293 K), opened for 0.5 s every 5 s from 1 s on. Over each step it draws the
    flow of the pressure and temperature it was last handed (the valve's `p2`, `T2`); the
    interface of the master's components (pvfmu.system.FmuComponent)."""

    KAPPA, R, AREA, PENV = 1.4, 287.0, 0.5e-6, 1e5

    def setup(self, starts):
        self.p2, self.t2, self.t, self.drawn = starts.get("p2", 6e5), 293.0, 0.0, 0.0

    def _flow(self):
        k = self.KAPPA
        t = self.t
        if not (t >= 1.0 - 1e-9 and (t - 1.0 + 1e-9) % 5.0 < 0.5) or self.p2 <= 2 * self.PENV:
            return 0.0
        choked = (2 / (k + 1)) ** ((k + 1) / (2 * (k - 1)))
        return self.AREA * self.p2 * math.sqrt(k / (self.R * self.t2)) * choked

    def set(self, var, value):
        assert var in ("p2", "T2"), var
        if var == "p2":
            self.p2 = value
        else:
            self.t2 = value

    def get(self, var):
        return {"sigmaSStep": self._flow(), "TS": self.t2}[var]

    def do_step(self, t, h):
        self.t = t
        self.drawn += self._flow() * h
        self.t = t + h

    def final(self):
        return {"drawn": self.drawn}

    def close(self):
        pass


# (label, step, master, a consumer of the test's own): the couplings beyond the shipped
# BrakeCircuit under Jacobi (above); Gauss-Seidel in the .ssd's order (compressor, valve,
# consumer, control: the control reads the valve's p2 of the same point)
COUPLINGS = [("Gauss-Seidel 10 ms, BrakeCircuit", 0.01, "gauss-seidel", False),
             ("Jacobi 10 ms, orifice consumer", 0.01, "jacobi", True),
             ("Jacobi 1 ms, orifice consumer", 0.001, "jacobi", True),
             ("Gauss-Seidel 10 ms, orifice consumer", 0.01, "gauss-seidel", True)]


@pytest.mark.parametrize("label,h,master,orifice", COUPLINGS, ids=[c[0] for c in COUPLINGS])
def test_the_controller_under_gauss_seidel_and_with_a_consumer_of_the_users(
        tmp_path_factory, label, h, master, orifice):
    """Under Gauss-Seidel and with the orifice consumer, at 10 ms and 1 ms, the controller
    holds C1 where the on/off limiter goes more than 1 bar above the target. The orifice's
    draws leave the supply near 10.5 bar when the circuit must be refilled, where only the
    40 ms release admits a fitting rise (a few mbar at the dead time's margin, the release
    table): the run passes only if the controller keeps its learnt dead time where such a
    release still admits air (docs/control.md)."""
    bands = {}
    for name in ("reservoir-less", "reservoir-less-limiter"):
        ssp = ssp_of(name, tmp_path_factory)
        parts = {"consumer": OrificeConsumer()} if orifice else None
        t, rec, final = system.simulate(ssp, h, record=RECORD, every=0.01, master=master, components=parts)
        bands[name] = band_once_reached(np.asarray(t), np.asarray(rec["valve.p2"]))
        if orifice:
            # the consumer drew its air: about 1 g/s for 0.5 s in each of 30 periods
            assert 0.010 < final["consumer"]["drawn"] < 0.020, final["consumer"]
    (first, lo, hi), (lfirst, llo, lhi) = bands["reservoir-less"], bands["reservoir-less-limiter"]
    print(f"{label}: the controller {lo / 1e5:.2f}-{hi / 1e5:.2f} bar from {first:.2f} s; "
          f"the on/off limiter {llo / 1e5:.2f}-{lhi / 1e5:.2f} bar from {lfirst:.2f} s")
    assert lhi > TARGET + 2 * C1_BAND, lhi
    assert TARGET - C1_BAND <= lo and hi <= TARGET + C1_BAND, (label, lo, hi)
