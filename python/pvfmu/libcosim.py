"""An SSP package run by the Open Simulation Platform's libcosim (libcosimpy), a co-simulation
engine nobody here wrote: its fixed-step algorithm, Jacobi-type, counting time in whole
nanoseconds."""

import tempfile
import time
import zipfile

import numpy as np


def run(ssp, record, stop, step=0.01):
    """libcosim's run of `ssp` (unpacked, as it reads packages) at `step` until `stop`: the
    wall time of the run and each of `record` ("component.variable") at every point from the
    first step on (with nothing to record, one call to the stop time)."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    step_ns = int(round(step * 1e9))
    n = int(round(stop / step))
    with tempfile.TemporaryDirectory(prefix="ssp-unpacked") as root:
        with zipfile.ZipFile(ssp) as z:
            z.extractall(root)
        ex = CosimExecution.from_ssp_file(root, step_size=step_ns)
        where = {}
        for key in record:
            comp, var = key.split(".", 1)
            idx = ex.slave_index_from_instance_name(comp)
            refs = {(v.name.decode() if isinstance(v.name, bytes) else v.name): v.reference
                    for v in ex.slave_variables(slave_index=idx)}
            where[key] = (idx, refs[var])
        obs = CosimObserver.create_last_value()
        ex.add_observer(observer=obs)
        got = {k: [] for k in record}
        t0 = time.perf_counter()
        if not record:
            assert ex.simulate_until(target_time=n * step_ns)
        for k in range(1, n + 1) if record else ():
            assert ex.simulate_until(target_time=k * step_ns)
            for key, (idx, ref) in where.items():
                got[key].append(obs.last_real_values(slave_index=idx, variable_references=[ref])[0])
        wall = time.perf_counter() - t0
    return wall, {k: np.array(v) for k, v in got.items()}
