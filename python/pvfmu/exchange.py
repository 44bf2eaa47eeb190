"""The FMU as Model Exchange under fmpy's CVode (BDF, Newton, difference-quotient Jacobian),
with the integrator's own statistics: what an importer's general-purpose solver costs on the
valve, against the FMU's co-simulation with its internal Rosenbrock solver."""

import time
from ctypes import byref, c_long, c_void_p

import fmpy.sundials as sundials
from fmpy import simulate_fmu
from fmpy.sundials import cvode

from .experiment import input_table

_lib = cvode.sundials_cvode
_COUNTERS = {}
for _name in ("CVodeGetNumSteps", "CVodeGetNumRhsEvals", "CVodeGetNumErrTestFails", "CVodeGetNumGEvals"):
    _f = getattr(_lib, _name)
    _f.argtypes = [c_void_p, c_void_p]
    _COUNTERS[_name[8:]] = _f


class _CountingSolver(sundials.CVodeSolver):
    """fmpy's CVode solver, summing CVode's counters over the re-initialisations at events."""

    totals = None

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        _CountingSolver.totals = {k: 0 for k in _COUNTERS}
        self._seen = {k: 0 for k in _COUNTERS}

    def _add(self):
        for k, f in _COUNTERS.items():
            n = c_long(0)
            f(self.cvode_mem, byref(n))
            # CVodeReInit starts the counters again at zero.
            delta = n.value - self._seen[k] if n.value >= self._seen[k] else n.value
            _CountingSolver.totals[k] += delta
            self._seen[k] = n.value

    def step(self, t, tNext):
        try:
            return super().step(t, tNext)
        finally:
            self._add()

    def reset(self, time):
        self._add()
        super().reset(time)
        self._seen = {k: 0 for k in _COUNTERS}


def simulate(fmu_path, scn, stop_time, rtol=1e-6, output_interval=1e-4, outputs=None,
             start_values=None):
    """Run `scn` to `stop_time` as Model Exchange with fmpy's CVode at `rtol` (None: fmpy's
    default) and `output_interval` (None: fmpy's default, a 500th of the run). Returns
    (result, wall seconds, CVode's counters: steps, right-hand sides, error-test failures,
    root-function evaluations)."""
    values = dict(scn.parameters)
    values.update(scn.start)
    values.update(start_values or {})
    original = sundials.CVodeSolver
    sundials.CVodeSolver = _CountingSolver
    try:
        t0 = time.perf_counter()
        res = simulate_fmu(str(fmu_path), fmi_type="ModelExchange", solver="CVode",
                           stop_time=stop_time, relative_tolerance=rtol,
                           output_interval=output_interval, start_values=values,
                           input=input_table(scn), output=outputs)
        wall = time.perf_counter() - t0
    finally:
        sundials.CVodeSolver = original
    return res, wall, dict(_CountingSolver.totals or {})
