"""A coupled system of FMUs described once as an SSP package (`SystemStructure.ssd` and the
FMUs in `resources/`), run by a small co-simulation master over fmpy.

The master is Jacobi-type: at each communication point it reads every connected output,
then sets every connected input, then steps every FMU from t to t + h (in the order of the
`.ssd`'s elements; the order does not matter, since all inputs are set before any step).
Parameter bindings of the `.ssd` are start values, set in initialisation mode. Times are
k * h, never sums of steps, so that sample instants land on communication points exactly.
"""

import shutil
import tempfile
import xml.etree.ElementTree as ET
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .runner import Fmu, Log

NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
}


@dataclass
class System:
    """The parsed `.ssd`: components (name -> FMU path), start values, connections."""
    root: Path
    components: dict
    starts: dict
    connections: list
    stop_time: float
    name: str = ""
    tmp: object = field(default=None, repr=False)

    def close(self):
        if self.tmp is not None:
            self.tmp.cleanup()


def pack(ssd, fmus, out):
    """Write the SSP package `out`: `ssd` as SystemStructure.ssd and `fmus` in resources/."""
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
        z.write(ssd, "SystemStructure.ssd")
        for f in fmus:
            z.write(f, f"resources/{Path(f).name}")
    return out


def load(ssp):
    """Read an SSP package (a .ssp zip or a folder holding SystemStructure.ssd)."""
    ssp = Path(ssp)
    tmp = None
    if ssp.is_file():
        tmp = tempfile.TemporaryDirectory(prefix="ssp")
        with zipfile.ZipFile(ssp) as z:
            z.extractall(tmp.name)
        root = Path(tmp.name)
    else:
        root = ssp
    doc = ET.parse(root / "SystemStructure.ssd").getroot()
    system = doc.find("ssd:System", NS)
    components, starts = {}, {}
    for c in system.find("ssd:Elements", NS).findall("ssd:Component", NS):
        name = c.get("name")
        components[name] = root / c.get("source")
        starts[name] = {p.get("name"): float(p.find("ssv:Real", NS).get("value"))
                        for p in c.iter(f"{{{NS['ssv']}}}Parameter")}
    connections = [(c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector"))
                   for c in system.find("ssd:Connections", NS).findall("ssd:Connection", NS)]
    exp = doc.find("ssd:DefaultExperiment", NS)
    stop = float(exp.get("stopTime")) if exp is not None else 10.0
    return System(root, components, starts, connections, stop, doc.get("name", ""), tmp)


def simulate(ssp, step, stop=None, record=(), every=0.1):
    """Run the system with communication step `step` until `stop` (the DefaultExperiment's
    by default). Returns (time, {"component.variable": array}) sampled every `every` seconds,
    and the final values of every recorded variable's FMU as `final[component][variable]`."""
    sys_ = load(ssp)
    stop = sys_.stop_time if stop is None else stop
    fmus, slaves = {}, {}
    try:
        for name, path in sys_.components.items():
            fmus[name] = Fmu(path)
            s = fmus[name].slave(name, Log())
            s.setupExperiment(startTime=0.0)
            s.enterInitializationMode()
            for var, value in sys_.starts[name].items():
                s.setReal([fmus[name].vr[var]], [value])
            slaves[name] = s
        for s in slaves.values():
            s.exitInitializationMode()
        links = [(slaves[a], fmus[a].vr[av], slaves[b], fmus[b].vr[bv]) for a, av, b, bv in sys_.connections]
        rec = [_recorder(k, fmus, slaves) for k in record]
        n = int(round(stop / step))
        keep = max(1, int(round(every / step)))
        times, rows = [], []
        t = 0.0
        for k in range(n + 1):
            if k % keep == 0:
                times.append(t)
                rows.append([get() for _, get in rec])
            if k == n:
                break
            values = [(b, bvr, a.getReal([avr])[0]) for a, avr, b, bvr in links]
            for b, bvr, v in values:
                b.setReal([bvr], [v])
            for s in slaves.values():
                s.doStep(currentCommunicationPoint=t, communicationStepSize=step)
            t = (k + 1) * step
        data = np.array(rows)
        out = {key: data[:, i] for i, (key, _) in enumerate(rec)}
        final = {name: {v.name: s.getReal([v.valueReference])[0]
                        for v in fmus[name].md.modelVariables if v.type == "Real"}
                 for name, s in slaves.items()}
        return np.array(times), out, final
    finally:
        for s in slaves.values():
            try:
                s.terminate()
            except Exception:
                pass  # an instance that failed to initialise: freed all the same
            s.freeInstance()
        for f in fmus.values():
            f.close()
        sys_.close()


def _recorder(key, fmus, slaves):
    """`(key, read)` for "component.variable": read() gives its value as a float."""
    comp, var = key.split(".", 1)
    v, s = fmus[comp].vars[var], slaves[comp]
    if v.type == "Real":
        return key, lambda: s.getReal([v.valueReference])[0]
    if v.type == "Boolean":
        return key, lambda: float(s.getBoolean([v.valueReference])[0])
    return key, lambda: float(s.getInteger([v.valueReference])[0])


R_AIR = 287.0


def mass_balance(final, valve_start):
    """Air delivered by the compressor against the change of the air in the valve and the
    circuit plus all vented and leaked: (delivered, what is unaccounted for), from the FMUs'
    final values and the valve's chamber masses at the start (`valve_start`, kg)."""
    v, c = final["valve"], final["circuit"]
    delivered = final["compressor"]["mDelivered"]
    valve_now = v["m1"] + v["m2"] + v["m3"]
    circuit_air = lambda pr, pb: (pr * c["VReservoir"] + pb * c["VBrake"]) / (R_AIR * c["TCircuit"])
    circuit_now = circuit_air(c["pReservoir"], c["pBrake"])
    circuit_start = circuit_air(c["pReservoirStart"], c["pBrakeStart"])
    out = v["mExhaust"] + v["mLeak"] + c["mVented"]
    residue = delivered - (valve_now - valve_start) - (circuit_now - circuit_start) - out
    return delivered, residue


SYSTEMS = Path(__file__).resolve().parents[2] / "systems"
FMU_NAMES = ["Compressor", "ProtectionValve", "BrakeCircuit", "PressureLimiter"]


def main():
    """`python -m pvfmu.system pack FMU_DIR OUT`: the pressure-limiting system as an SSP package."""
    import sys
    if len(sys.argv) != 4 or sys.argv[1] != "pack":
        sys.exit(main.__doc__)
    fmu_dir = Path(sys.argv[2])
    out = pack(SYSTEMS / "pressure-limiting" / "SystemStructure.ssd",
               [fmu_dir / f"{n}.fmu" for n in FMU_NAMES], sys.argv[3])
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
