"""The PressureController against the valve's tolerances, one parameter at a time: the
reservoir-less circuit (target/ssp/ReservoirLess.ssp) at 10 ms under the project's Jacobi
master with each of eight valve parameters at -10 % and +10 % of its nominal value, the
controller designed at nominal values. Prints, per run, the circuit's band once the target
was first reached and the dead-time shift the controller learnt by the end. Measured, not
asserted (docs/control.md's table of the tolerances; the C2 study asserts what it finds).

    .venv/bin/python python/control_tolerances.py"""

import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))

from pvfmu import system  # noqa: E402
from pvfmu.runner import Fmu  # noqa: E402

PARAMETERS = ["kMV", "kPV", "cMV", "x0MV", "RMC1", "cPV", "x0PV", "alphaPV"]
TARGET = 8.5e5


def band(ssp, starts):
    t, rec, _ = system.simulate(ssp, 0.01, record=["valve.p2", "control.deadTimeShift"], every=0.01,
                                starts=starts)
    t, p = np.asarray(t), np.asarray(rec["valve.p2"])
    k = np.nonzero(p >= TARGET)[0]
    if not len(k):
        return None
    return p[k[0]:].min(), p[k[0]:].max(), float(np.asarray(rec["control.deadTimeShift"])[-1])


def main():
    ssp = ROOT / "target" / "ssp" / "ReservoirLess.ssp"
    valve = Fmu(ROOT / "target" / "fmu" / "ProtectionValve.fmu")
    try:
        nominal = {name: float(valve.vars[name].start) for name in PARAMETERS}
    finally:
        valve.close()
    print("| parameter | -10 % | +10 % |")
    print("|---|---|---|")
    for name in PARAMETERS:
        cells = []
        for factor in (0.9, 1.1):
            got = band(ssp, {f"valve.{name}": factor * nominal[name]})
            cells.append("never reaches the target" if got is None else
                         f"{got[0] / 1e5:.2f}-{got[1] / 1e5:.2f} bar ({got[2] * 1e3:+.1f} ms)")
        print(f"| `{name}` | {cells[0]} | {cells[1]} |", flush=True)


if __name__ == "__main__":
    main()
