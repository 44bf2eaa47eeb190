"""A coupled system of FMUs described once as an SSP package (`SystemStructure.ssd` and the
FMUs in `resources/`), run by a small co-simulation master over fmpy.

Two kinds of master (`master=`):
- "jacobi": at each communication point it reads every connected output, then sets every
  connected input, then steps every FMU from t to t + h (the order does not matter, since all
  inputs are set before any step);
- "gauss-seidel": it steps the FMUs one after the other, in the `.ssd`'s element order or in
  `order`, each after taking its inputs as the others' outputs are at that moment (so an FMU
  stepped later sees the outputs its predecessors reached at t + h), as many masters do.
Parameter bindings of the `.ssd` are start values, set in initialisation mode. Times are
k * h, never sums of steps, so that sample instants land on communication points exactly.
A component of the `.ssd` can be replaced by a model written in Python (`components=`), with
the interface of `FmuComponent`: a user's own circuit, coupled as an FMU would be.
With `extrapolate=True` the master uses FMI 2.0's output derivatives where an FMU offers them
(`maxOutputDerivativeOrder` >= 1): it hands the input the output extrapolated to the middle
of the step, `y + dy/dt * h/2`, held over the step as every FMU here holds its inputs.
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
        starts[name] = {p.get("name"): binding_value(p) for p in c.iter(f"{{{NS['ssv']}}}Parameter")}
    connections = [(c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector"))
                   for c in system.find("ssd:Connections", NS).findall("ssd:Connection", NS)]
    exp = doc.find("ssd:DefaultExperiment", NS)
    stop = float(exp.get("stopTime")) if exp is not None else 10.0
    return System(root, components, starts, connections, stop, doc.get("name", ""), tmp)


def binding_value(parameter):
    """The value of an `ssv:Parameter`: a float of `ssv:Real`, an int of `ssv:Integer`, a bool
    of `ssv:Boolean`; any other kind is refused by name."""
    for kind, read in (("Real", float), ("Integer", int), ("Boolean", lambda v: v == "true")):
        e = parameter.find(f"ssv:{kind}", NS)
        if e is not None:
            return read(e.get("value"))
    kinds = [child.tag.split("}")[-1] for child in parameter]
    raise ValueError(f"parameter {parameter.get('name')!r}: ssv:{kinds} is not read here (Real, Integer, Boolean)")


# fmpy's type names of a Real: FMI 2.0's and FMI 3.0's
REAL = ("Real", "Float64")


class FmuComponent:
    """An FMU of the system through fmpy: what the master asks of every component."""

    def __init__(self, name, path):
        self.fmu = Fmu(path)
        self.log = Log()
        self.slave = self.fmu.slave(name, self.log)
        self._started = False
        cs = self.fmu.md.coSimulation
        self.has_rates = cs is not None and (cs.maxOutputDerivativeOrder or 0) >= 1

    def setup(self, starts):
        """Set up, set the start values in initialisation mode, initialise."""
        s = self.slave
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        self._started = True
        for var, value in starts.items():
            if var not in self.fmu.vr:
                raise ValueError(f"{self.slave.instanceName}: no variable {var!r}")
            self.set(var, value)
        s.exitInitializationMode()

    def get(self, var):
        v = self.fmu.vars[var]
        if v.type in REAL:
            return self.slave.getReal([v.valueReference])[0]
        if v.type == "Boolean":
            return float(self.slave.getBoolean([v.valueReference])[0])
        return float(self.slave.getInteger([v.valueReference])[0])

    def set(self, var, value):
        """Set `var` through the function of its type (an Integer's value must be whole)."""
        self.fmu.set(self.slave, var, value)

    def rate(self, var):
        """d var/dt from the FMU's output derivatives, or None where it gives none."""
        v = self.fmu.vars[var]
        if not self.has_rates or v.causality != "output" or v.type not in REAL:
            return None
        return self.slave.getRealOutputDerivatives([v.valueReference], [1])[0]

    def do_step(self, t, h):
        self.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def final(self):
        """Every Real variable's value."""
        return {v.name: self.slave.getReal([v.valueReference])[0]
                for v in self.fmu.md.modelVariables if v.type in REAL and v.causality != "independent"}

    def close(self):
        try:
            if self._started:
                self.slave.terminate()
        except Exception:
            pass  # an instance that failed to initialise: freed all the same
        self.slave.freeInstance()
        self.fmu.close()


MASTERS = ("jacobi", "gauss-seidel")


CLOCKS = ("seconds", "nanoseconds")


def simulate(ssp, step, stop=None, record=(), every=0.1, master="jacobi", order=None, components=None,
             extrapolate=False, starts=None, clock="seconds"):
    """Run the system with communication step `step` until `stop` (the DefaultExperiment's
    by default), by the `master` ("jacobi" or "gauss-seidel"; the latter steps the components
    in `order`, by default the `.ssd`'s element order). `components` maps names of the
    `.ssd` to Python models that replace its FMUs there (the interface of FmuComponent).
    `starts` ({"component.variable": value}) sets start values beyond (or instead of) the
    `.ssd`'s parameter bindings. Returns (time, {"component.variable": array}) sampled every
    `every` seconds, and the final Real values of every component as
    `final[component][variable]`. `clock="nanoseconds"` hands the FMUs the times a master
    counting whole nanoseconds hands them, as libcosim does: `t_k = k*h_ns/1e9` and the step
    `t_(k+1) - t_k`, which differs from `step` in the last bits."""
    if master not in MASTERS:
        raise ValueError(f"master {master!r}: expected one of {MASTERS}")
    if clock not in CLOCKS:
        raise ValueError(f"clock {clock!r}: expected one of {CLOCKS}")
    step_ns = int(round(step * 1e9))

    def at(k):
        """The communication point `k` and the step from it, as the clock counts them."""
        if clock == "seconds":
            return k * step, step
        t_k = k * step_ns / 1e9
        return t_k, (k + 1) * step_ns / 1e9 - t_k
    sys_ = load(ssp)
    stop = sys_.stop_time if stop is None else stop
    names = list(sys_.components)
    order = names if order is None else list(order)
    if sorted(order) != sorted(names):
        raise ValueError(f"order {order}: expected each of {names} once")
    for key, value in (starts or {}).items():
        comp, _, var = key.partition(".")
        if comp not in sys_.starts or not var:
            raise ValueError(f"start {key!r}: expected component.variable, a component of {names}")
        sys_.starts[comp][var] = float(value)
    parts = {}
    try:
        for name, path in sys_.components.items():
            parts[name] = (components or {}).get(name) or FmuComponent(name, path)
        for name in names:
            parts[name].setup(sys_.starts[name])
        links = [(parts[a], av, b, bv) for a, av, b, bv in sys_.connections]
        into = {name: [(a, av, bv) for a, av, b, bv in links if b == name] for name in names}
        rec = [(key, _reader(parts, key)) for key in record]

        def value(a, av):
            """What the master hands on of output `av` of `a`."""
            y = a.get(av)
            rate = getattr(a, "rate", lambda _: None)(av) if extrapolate else None
            return y if rate is None else y + rate * step / 2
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
            t_k, h_k = at(k)
            if master == "jacobi":
                values = [(parts[b], bv, value(a, av)) for a, av, b, bv in links]
                for b, bv, v in values:
                    b.set(bv, v)
                for name in order:
                    parts[name].do_step(t_k, h_k)
            else:
                for name in order:
                    for a, av, bv in into[name]:
                        parts[name].set(bv, value(a, av))
                    parts[name].do_step(t_k, h_k)
            t = (k + 1) * step
        data = np.array(rows)
        out = {key: data[:, i] for i, (key, _) in enumerate(rec)}
        final = {name: part.final() for name, part in parts.items()}
        return np.array(times), out, final
    except Exception as e:
        # fmpy's exception names the call; the FMU's logged error says why
        said = [f"{name}: {m}" for name, part in parts.items() for _, st, _, m in getattr(part, "log", Log()).messages
                if st >= 2]
        if not said:
            raise
        err = RuntimeError(f"{e}; {'; '.join(said[-3:])}")
        err.status = getattr(e, "status", None)
        raise err from e
    finally:
        for part in parts.values():
            part.close()
        sys_.close()


def _reader(parts, key):
    """read() of "component.variable" as a float."""
    comp, var = key.split(".", 1)
    part = parts[comp]
    return lambda: part.get(var)


R_AIR = 287.0


def mass_balance(final, valve_start):
    """Air delivered by the compressor against the change of the air in the valve and the
    circuit plus all vented and leaked: (delivered, what is unaccounted for), from the FMUs'
    final values and the valve's chamber masses at the start (`valve_start`, kg)."""
    v, c = final["valve"], final["circuit"]
    delivered = final["compressor"]["mDelivered"]
    if "air" in c:  # a circuit that reports its own air (a user's model)
        out = v["mExhaust"] + v["mLeak"] + c["mVented"]
        return delivered, delivered - (v["m1"] + v["m2"] + v["m3"] - valve_start) - (c["air"] - c["airStart"]) - out
    valve_now = v["m1"] + v["m2"] + v["m3"]
    circuit_air = lambda pr, pb: (pr * c["VReservoir"] + pb * c["VBrake"]) / (R_AIR * c["TCircuit"])
    circuit_now = circuit_air(c["pReservoir"], c["pBrake"])
    circuit_start = circuit_air(c["pReservoirStart"], c["pBrakeStart"])
    out = v["mExhaust"] + v["mLeak"] + c["mVented"]
    residue = delivered - (valve_now - valve_start) - (circuit_now - circuit_start) - out
    return delivered, residue


SYSTEMS = Path(__file__).resolve().parents[2] / "systems"
# The FMUs each system of systems/ is made of.
SYSTEM_FMUS = {
    "pressure-limiting": ["Compressor", "ProtectionValve", "BrakeCircuit", "PressureLimiter"],
    "four-circuits": ["Compressor", "MultiCircuitValve", "BrakeCircuit", "PressureLimiter"],
    "four-circuits-isolating": ["Compressor", "MultiCircuitValve", "BrakeCircuit", "PressureController"],
    "five-circuits": ["Compressor", "MultiCircuitValve5", "BrakeCircuit", "PressureLimiter"],
    "reservoir-less": ["Compressor", "ProtectionValve", "BrakeCircuit", "PressureController"],
    "reservoir-less-limiter": ["Compressor", "ProtectionValve", "BrakeCircuit", "PressureLimiter"],
}
FMU_NAMES = SYSTEM_FMUS["pressure-limiting"]


def main():
    """`python -m pvfmu.system pack FMU_DIR OUT [SYSTEM]`: a system of systems/ (by default
    pressure-limiting; four-circuits) as an SSP package."""
    import sys
    if len(sys.argv) not in (4, 5) or sys.argv[1] != "pack":
        sys.exit(main.__doc__)
    name = sys.argv[4] if len(sys.argv) == 5 else "pressure-limiting"
    if name not in SYSTEM_FMUS:
        sys.exit(f"system {name!r}: expected one of {sorted(SYSTEM_FMUS)}")
    fmu_dir = Path(sys.argv[2])
    out = pack(SYSTEMS / name / "SystemStructure.ssd",
               [fmu_dir / f"{n}.fmu" for n in SYSTEM_FMUS[name]], sys.argv[3])
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
