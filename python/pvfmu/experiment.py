"""The paper's experiments through the FMU with fmpy's simulate_fmu, as a user would run them."""

import time

import numpy as np
from fmpy import simulate_fmu

from .scenario import INPUTS

OUTPUTS = ["p1", "p2", "p3", "xPV", "vPV", "xMV", "I", "T1", "T2", "T3",
           "sigmaPV", "sigmaMVin", "sigmaMVexh", "sigmaLeak", "U"]
COUNTERS = ["solverSteps", "solverRejected", "solverEvents", "solverRhs", "solverJacobians"]


def input_table(scn, held=None):
    """All inputs as a structured array; a switched input gets duplicated time stamps (its value
    before and after the switch), so that fmpy holds it instead of interpolating. `held`
    ({name: value}) adds inputs the scenario does not drive, at a constant value, so that
    fmpy has a column for every input of the FMU (it warns of each one missing)."""
    times = [0.0]
    for t in scn.switch_times():
        times += [t, t]
    times.append(scn.stop_time)
    rows = []
    for i, t in enumerate(times):
        # The first of a duplicated pair carries the value before the switch.
        before = i + 1 < len(times) and times[i + 1] == t
        probe = t - 1e-9 if before else t
        rows.append(tuple([t] + [scn.inputs[k].at(probe) if k in scn.inputs else np.nan for k in INPUTS]))
    names = ["time"] + [k for k in INPUTS]
    arr = np.array(rows, dtype=[(n, np.float64) for n in names])
    keep = ["time"] + [k for k in INPUTS if k in scn.inputs]
    arr = arr[keep]
    extra = [k for k in (held or {}) if k not in keep]
    if not extra:
        return arr
    out = np.zeros(len(arr), dtype=arr.dtype.descr + [(k, np.float64) for k in extra])
    for k in keep:
        out[k] = arr[k]
    for k in extra:
        out[k] = held[k]
    return out


def undriven_inputs(fmu_path, scn, values):
    """The FMU's inputs that the scenario does not drive, at the value set for them in
    `values` or their start value."""
    from fmpy import read_model_description

    md = read_model_description(str(fmu_path))
    return {v.name: float(values.get(v.name, v.start)) for v in md.modelVariables
            if v.causality == "input" and v.name not in scn.inputs and v.start is not None}


def simulate(fmu_path, scn, output_interval=1e-3, rtol=None, outputs=None, progress=None,
             start_values=None, stop_time=None):
    """Run a scenario with simulate_fmu; returns (result, wall seconds)."""
    outputs = list(outputs or OUTPUTS) + COUNTERS
    values = dict(scn.parameters)
    values.update(scn.start)
    values.update(start_values or {})
    stop = scn.stop_time if stop_time is None else stop_time
    marks = {"next": 0.0}
    t0 = time.perf_counter()

    def step_finished(t, recorder):
        if progress and t >= marks["next"] - 1e-12:
            progress(t, time.perf_counter() - t0)
            marks["next"] += stop / 4
        return True

    res = simulate_fmu(
        str(fmu_path),
        start_time=0.0,
        stop_time=stop,
        output_interval=output_interval,
        relative_tolerance=rtol,
        start_values=values,
        input=input_table(scn, undriven_inputs(fmu_path, scn, values)),
        output=outputs,
        step_finished=step_finished,
    )
    return res, time.perf_counter() - t0


def crossings(t, x, level):
    out = []
    for i in range(1, len(t)):
        a, b = x[i - 1] - level, x[i] - level
        if a != 0 and b != 0 and (a > 0) != (b > 0):
            out.append((t[i - 1] + (t[i] - t[i - 1]) * a / (a - b), b > 0))
    return out
