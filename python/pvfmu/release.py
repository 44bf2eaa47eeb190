"""What one release of the magnet valve admits into a circuit without a reservoir, from the
model of record through the FMU: the ground a controller on the 10 ms grid stands on (issue
32; docs/control.md).

The valve sits at rest with its magnet valve energised (the control chamber at the supply
pressure, the piston on its seat), a supply held by a large input chamber, the circuit its
output chamber (`V2`, 1.5 L: a 1 L chamber and a 0.5 L line) at `p0`. `U` drops to 0 for a
release of `length` seconds on the 1 ms grid and is energised again; the increment is the
circuit pressure once everything has settled, less `p0`. The piston lifts only after the
magnet valve has released and the control chamber has exhausted: a release shorter than that
dead time admits nothing."""

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .runner import Fmu

RATED_U = 24.0
REST_CURRENT = 0.8  # A at 24 V: the pressure-limiting case's start
SUPPLY_VOLUME = 1.0  # m3: the supply hardly moves while 1.5 L fill
CIRCUIT_VOLUME = 1.5e-3
STEP = 1e-3
SETTLE = 0.3  # s before and after the release
LIFT = 1e-5  # m: the piston counts as lifted


@dataclass
class Release:
    supply: float
    length: float
    increment: float
    """Pa: the circuit pressure after the release, settled, less before"""
    lift_delay: float
    """s from U = 0 until the piston lifts (nan: it never lifts)"""
    open_time: float
    """s the piston stays lifted"""


def release(fmu, supply, length, p0=8.0e5, params=None, name="release"):
    """One release of `length` s at `supply` Pa into the circuit at `p0` Pa."""
    s = fmu.slave(name)
    s.setupExperiment(startTime=0.0)
    values = {"V1": SUPPLY_VOLUME, "V2": CIRCUIT_VOLUME, **(params or {})}
    values.update({"p1": supply, "p2": p0, "p3": supply, "xPV": 0.0, "vPV": 0.0, "xMV": 0.0,
                   "vMV": 0.0, "I": REST_CURRENT})
    for k, v in values.items():
        fmu.set(s, k, v)
    s.enterInitializationMode()
    inputs = {"sigmaC": 0.0, "TC": 293.0, "sigmaS": 0.0, "TS": 293.0, "Tenv": 293.0, "penv": 1e5,
              "U": RATED_U}
    s.setReal([fmu.vr[k] for k in inputs], list(inputs.values()))
    s.exitInitializationMode()
    vr_u, reads = fmu.vr["U"], [fmu.vr["p2"], fmu.vr["xPV"]]
    n_release = int(round(length / STEP))
    n = int(round(SETTLE / STEP)) * 2 + n_release
    start = int(round(SETTLE / STEP))
    t, p2, xpv = 0.0, [], []
    for k in range(n):
        s.setReal([vr_u], [0.0 if start <= k < start + n_release else RATED_U])
        s.doStep(currentCommunicationPoint=t, communicationStepSize=STEP)
        t += STEP
        a, b = s.getReal(reads)
        p2.append(a)
        xpv.append(b)
    s.terminate()
    s.freeInstance()
    p2, xpv = np.array(p2), np.array(xpv)
    before = p2[start - 1]
    lifted = np.nonzero(xpv > LIFT)[0]
    delay = (lifted[0] + 1 - start) * STEP if len(lifted) else float("nan")
    return Release(supply, length, p2[-1] - before, delay, len(lifted) * STEP)


def table(fmu_path, supplies, lengths, p0=8.0e5, params=None):
    """Increments (Pa) of every release length (rows) at every supply (columns), with the
    lift delays."""
    fmu = Fmu(fmu_path)
    try:
        runs = [[release(fmu, ps, L, p0, params) for ps in supplies] for L in lengths]
    finally:
        fmu.close()
    return runs


def finest_steps(runs, floor=1e3):
    """Per supply, the smallest increment above `floor` Pa that some release length admits,
    and that length: what a controller on this grid can add at the least, once it adds
    anything."""
    out = []
    for j in range(len(runs[0])):
        admitted = [(r[j].increment, r[j].length) for r in runs if r[j].increment > floor]
        out.append(min(admitted) if admitted else (float("nan"), float("nan")))
    return out


# The controller's table (fmus/pulse): the circuit pressures and the supply's lead over them,
# and the release lengths at 1 ms (the controller releases on its 10 ms grid, and shifts the
# lengths by the dead time it learns online).
TABLE_CIRCUIT = [7.0e5 + 0.5e5 * k for k in range(7)]
TABLE_LEAD = [0.25e5 * k for k in range(1, 23)]
TABLE_LENGTHS = [0.001 * k for k in range(30, 81)]


def controller_table(fmu_path, progress=None):
    """{(circuit, lead, length): increment} over the controller's table."""
    fmu = Fmu(fmu_path)
    out = {}
    try:
        for p in TABLE_CIRCUIT:
            for lead in TABLE_LEAD:
                for length in TABLE_LENGTHS:
                    out[(p, lead, length)] = release(fmu, p + lead, length, p0=p).increment
                if progress:
                    progress(p, lead)
    finally:
        fmu.close()
    return out


def write_controller_table(table, path):
    """The table as the controller's build script reads it: a header, then one row per
    circuit pressure and lead, the increments (Pa) of every length."""
    lines = ["# pressure admitted by one release (Pa), from the model of record through the FMU "
             "(python/pvfmu/release.py; python/release_study.py --table rewrites it)",
             "circuit_Pa,lead_Pa," + ",".join(f"{L * 1e3:.0f}ms" for L in TABLE_LENGTHS)]
    for p in TABLE_CIRCUIT:
        for lead in TABLE_LEAD:
            row = [table[(p, lead, L)] for L in TABLE_LENGTHS]
            lines.append(f"{p:.0f},{lead:.0f}," + ",".join(f"{max(v, 0.0):.1f}" for v in row))
    Path(path).write_text("\n".join(lines) + "\n")
