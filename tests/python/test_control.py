"""The PressureController (fmus/controller, designed from the model; docs/control.md) against
the on/off PressureLimiter, in the systems where the difference shows: a circuit without a
reservoir (systems/reservoir-less: the valve's 1.5 L output chamber and line, a consumer
drawing about 1 g/s for 0.5 s every 5 s), at 10 ms and at 1 ms coupling, and the shipped
single-circuit system with its 20 L reservoir, the controller in the limiter's place."""

import re

import numpy as np
import pytest

from conftest import FMU_DIR
from pvfmu import system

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
    controller = f'''      <ssd:Component name="limiter" source="resources/PressureController.fmu" type="application/x-fmu-sharedlibrary">
        <ssd:Connectors>
          <ssd:Connector name="pMeasured" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="pSupply" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="U" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding>
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="limiter">
                <ssv:Parameters>
                  <ssv:Parameter name="pMeasured"><ssv:Real value="600000"/></ssv:Parameter>
                  <ssv:Parameter name="pSupply"><ssv:Real value="600000"/></ssv:Parameter>
                  <ssv:Parameter name="target"><ssv:Real value="850000"/></ssv:Parameter>
                  <ssv:Parameter name="circuitVolume"><ssv:Real value="{volume}"/></ssv:Parameter>
                </ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
        </ssd:ParameterBindings>
      </ssd:Component>
'''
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
