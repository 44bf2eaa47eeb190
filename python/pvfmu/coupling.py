"""The FMU inside a coupled loop, driven through fmpy: inputs that change at every
communication point, as a compressor FMU, a brake circuit, a controller or a tool's signal
source hands them over."""

import math

import numpy as np

from .runner import start_slave
from .scenario import INPUTS

DRIVES = ["ramp", "sine", "round-off", "noisy-U", "circuit"]
CIRCUIT_K = 1e-8  # kg/s per Pa above 6 bar: 3 g/s at 9 bar
RECORDED = ["p1", "p2", "p3", "T1", "T2", "T3", "m1", "m2", "m3", "xPV", "xMV"]


def nominals(fmu):
    """Each input's nominal magnitude as modelDescription.xml declares it: the scale of its
    round-off."""
    return {k: float(fmu.vars[k].nominal) for k in INPUTS}


def drive_inputs(drive, base, t, stop, p2, rng, nominal):
    """The inputs of communication point `t` for one kind of drive, from the scenario's
    `base` inputs and the FMU's own `p2` at that point."""
    u = dict(base)
    phase = t / stop
    if drive == "ramp":
        u["sigmaC"] += 1e-3 * phase
    elif drive == "sine":
        u["sigmaC"] += 1e-3 * (1.0 + math.sin(20.0 * math.pi * phase))
    elif drive == "round-off":
        for k in INPUTS:
            u[k] += 4.0 * np.finfo(float).eps * nominal[k] * rng.uniform(-1.0, 1.0)
    elif drive == "noisy-U":
        u["U"] += 0.1 * rng.uniform(-1.0, 1.0)
    elif drive == "circuit":
        u["sigmaS"] = max(CIRCUIT_K * (p2 - 6e5), 0.0)
    else:
        raise ValueError(f"unknown drive {drive!r}; one of {DRIVES}")
    return u


def couple(fmu, scn, drive, step=1e-3, rtol=None, seed=1, name=None):
    """Run a scenario with inputs that change at every communication point. Returns a dict of
    numpy arrays (time and RECORDED) and the solver counters; raises fmpy's FMICallException
    on any status but OK."""
    name = name or f"{scn.name}-{drive}-{step}-{rtol}"
    s = start_slave(fmu, scn, rtol, name)
    rng = np.random.default_rng(seed)
    nominal = nominals(fmu)
    in_vrs = [fmu.vr[k] for k in INPUTS]
    out_vrs = [fmu.vr[k] for k in RECORDED]
    grid = scn.grid(step)
    rows = [[0.0] + list(s.getReal(out_vrs))]
    base_all = {k: float(fmu.vars[k].start) for k in INPUTS}
    t = 0.0
    for t_next in grid[1:]:
        base = {**base_all, **scn.inputs_at(t)}
        u = drive_inputs(drive, base, t, scn.stop_time, rows[-1][2], rng, nominal)
        s.setReal(in_vrs, [u[k] for k in INPUTS])
        s.doStep(currentCommunicationPoint=t, communicationStepSize=t_next - t)
        t = t_next
        rows.append([t] + list(s.getReal(out_vrs)))
    names = ["solverSteps", "solverRejected", "solverEvents", "solverRhs", "solverJacobians"]
    counters = dict(zip(names, s.getInteger([fmu.vr[k] for k in names])))
    s.terminate()
    s.freeInstance()
    a = np.array(rows)
    res = {"time": a[:, 0], "counters": counters}
    for i, k in enumerate(RECORDED):
        res[k] = a[:, i + 1]
    return res


def deviation(res, ref, var):
    """Largest pointwise difference of `var` relative to the reference's range (at least
    1 kPa, a fiftieth of the limiter's 500 mbar band, for a pressure that hardly moves)."""
    span = max(float(np.ptp(ref[var])), 1e3)
    return float(np.max(np.abs(res[var] - ref[var]))) / span
