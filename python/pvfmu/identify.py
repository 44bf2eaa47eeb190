"""System identification: parameters (and start values) of the valve fitted to measured time
series by weighted least squares over runs of the FMU.

A specification (JSON) names
  measurements  a CSV file (relative to the specification): a `time` column, any of the
                valve's inputs by their FMU names as they were applied, and the measured
                outputs by their FMU names;
  scenario      a scenario (scenarios/*.json or a path): start values, parameters and the
                inputs the file does not give;
  parameters    the parameters or start values to fit, each with its bounds [lo, hi];
  noise         each measured output's noise standard deviation, in its unit;
and optionally `start` (the first guess of each fitted value; by default the scenario's or
the FMU's value), `tolerance` and `final_tolerance` (the FMU's relative tolerance in the
search and in the final estimates, default 1e-6 and 1e-8), `fixed` (further
parameters), `max_relative_stderr` (default 0.1, below), `starts`, `batches`, `spread`,
`hop`, `seed` and `max_evaluations` (the search, below), and `name` (the result folder's, by default
the file's stem).

The FMU is stepped from one measurement time to the next; an input measured at a time is
held until the next (the way a bench logs what it applied), an input not measured is the
scenario's. The residual of an output at a time is (model - measured) / noise. Each fit is
scipy's trust-region reflective least squares within the bounds, in variables scaled by its
start. Sensitivities are forward differences, each at a relative step of 1e-4 of the value
(of the bounds' width for a value of 0), the runs of one Jacobian in parallel on Dask, each
worker holding one FMU instance (`fmi2Reset` between runs). Forward rather than central:
half the runs, and the step's truncation error (relative 1e-4) is far below the standard
errors it feeds. At rtol 1e-6 a pressure of the paper's cases carries at most 1.4 Pa of
numerical error (3e-3 of a 5 mbar noise), smooth in the parameters: a step of 1e-4 moves it
by tens of Pa for anything the data can see. Every result reports the numerical error at its
optimum against a run at a hundredth of the tolerance.

The search: a hybrid model's least squares has local optima near the truth (the pressure
limiting's steps move with the spring and the magnet). So a batch of `starts` (default 4)
fits begins from the first guess and from points drawn within +-`spread` (default 20 %) of
it; after every ROUND evaluations the worse half is dropped, until as many fits are left
as there are workers, which run to convergence. A batch's best is accepted when its
chi-square is what the stated noise gives (at most dof + 2 sqrt(2 dof)); otherwise another
batch runs, up to `batches` (default 3), from `starts` points within +-`hop` (default 5 %)
of the best so far, and the best of all is taken. Near, not anew: a local optimum of the
pressure limiting lies a few per cent from the true one, behind a jump of the chi-square
(an event that appears or vanishes) that a local fit does not cross, and a start drawn
within 5 % lands beyond it far more often than one within 20 % of the first guess. From the
best, at most 15 evaluations at `final_tolerance` polish it, and the estimates and
standard errors are taken there.

At the optimum, the standard errors are those of the linearised model: the covariance
s^2 (J^T J)^-1, with J the Jacobian of the residuals and s^2 the residual variance
(sum of squares over the number of residuals less the number of parameters). The scaled
sensitivity matrix is J with each column multiplied by its parameter's value: its singular
values say how well the data fix relative changes of the parameters. A combination (a right
singular vector) whose relative standard error s / singular value exceeds
`max_relative_stderr` is one the data cannot determine: the set is refused with that
combination, at the first guess (with s = 1, the stated noise) before fitting and at the
optimum, instead of numbers.
"""

import csv
import json
import math
import re
import time
from pathlib import Path

import numpy as np
from fmpy.fmi2 import fmi2Real, fmi2ValueReference

from .scenario import INPUTS, START, Scenario

ROOT = Path(__file__).resolve().parents[2]
RESULTS = ROOT / "results" / "identify"
REL_STEP = 1e-4
DEFAULT_TOLERANCE = 1e-6
DEFAULT_FINAL_TOLERANCE = 1e-8
POLISH = 15
DEFAULT_MAX_REL_STDERR = 0.1
DEFAULT_STARTS = 4
ROUND = 10
DEFAULT_HOP = 0.05


class IdentifyError(Exception):
    """A specification, a measurement file or a run that cannot be used; says why."""


class Undetermined(Exception):
    """The data cannot determine the fitted set; carries the report."""

    def __init__(self, message, report):
        super().__init__(message)
        self.report = report


# --- the FMU's variables -------------------------------------------------------------------

class Variables:
    """What the specification and the file may name, from the FMU's model description."""

    def __init__(self, md):
        self.by_name = {v.name: v for v in md.modelVariables}
        self.inputs = [v.name for v in md.modelVariables if v.causality == "input"]
        self.outputs = [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
        self.parameters = [v.name for v in md.modelVariables
                           if v.causality == "parameter" and v.type == "Real"]
        # a state's start value is set before initialisation through the output itself
        self.fittable = self.parameters + [s for s in START if s in self.by_name]

    def unit(self, name):
        v = self.by_name[name]
        return v.unit or (v.declaredType.unit if v.declaredType is not None else "") or ""

    def limits(self, name):
        v = self.by_name[name]
        lo = float(v.min) if v.min is not None else -math.inf
        hi = float(v.max) if v.max is not None else math.inf
        return lo, hi

    def default(self, name):
        return float(self.by_name[name].start)


# --- the measurements ----------------------------------------------------------------------

class Measurements:
    """A CSV file of measurements, checked against the FMU's variables."""

    def __init__(self, time, inputs, outputs, path):
        self.time, self.inputs, self.outputs, self.path = time, inputs, outputs, path

    @classmethod
    def read(cls, path, variables):
        path = Path(path)
        if not path.is_file():
            raise IdentifyError(f"measurements {path}: no such file")
        with path.open(newline="") as f:
            rows = list(csv.reader(f))
        if not rows:
            raise IdentifyError(f"measurements {path}: empty file")
        header = [h.strip() for h in rows[0]]
        if "time" not in header:
            raise IdentifyError(f"measurements {path}: no 'time' column (columns: {', '.join(header)})")
        unknown = [h for h in header if h != "time" and h not in variables.inputs and h not in variables.outputs]
        if unknown:
            raise IdentifyError(
                f"measurements {path}: column(s) {', '.join(map(repr, unknown))} name no input or "
                f"output of the FMU (inputs: {', '.join(variables.inputs)}; outputs: {', '.join(variables.outputs)})")
        if len(set(header)) != len(header):
            raise IdentifyError(f"measurements {path}: a column name repeats")
        data = []
        for i, row in enumerate(rows[1:], start=2):
            if not row:
                continue
            if len(row) != len(header):
                raise IdentifyError(f"measurements {path}, line {i}: {len(row)} values, expected {len(header)}")
            try:
                values = [float(x) for x in row]
            except ValueError:
                raise IdentifyError(f"measurements {path}, line {i}: a value is not a number: {row}") from None
            for name, x in zip(header, values):
                if not math.isfinite(x):
                    raise IdentifyError(f"measurements {path}, line {i}: {name} = {x} is not finite")
            data.append(values)
        if len(data) < 2:
            raise IdentifyError(f"measurements {path}: fewer than two rows of values")
        a = np.array(data)
        col = {h: a[:, j] for j, h in enumerate(header)}
        t = col["time"]
        bad = np.nonzero(np.diff(t) <= 0)[0]
        if len(bad):
            i = int(bad[0])
            raise IdentifyError(f"measurements {path}, line {i + 3}: time {t[i + 1]!r} does not increase "
                                f"(after {t[i]!r})")
        if t[0] < 0:
            raise IdentifyError(f"measurements {path}: time starts at {t[0]!r} < 0")
        outputs = {h: col[h] for h in header if h in variables.outputs}
        if not outputs:
            raise IdentifyError(f"measurements {path}: no measured output (one of {', '.join(variables.outputs)})")
        inputs = {h: col[h] for h in header if h in variables.inputs}
        return cls(t, inputs, outputs, path)


# --- the specification ---------------------------------------------------------------------

class Spec:
    """An identification specification, checked against the FMU and its measurements."""

    def __init__(self, data, path, variables):
        self.path = Path(path) if path else None
        base = self.path.parent if self.path else Path.cwd()
        if not isinstance(data, dict):
            raise IdentifyError("specification: expected a JSON object")
        known = {"name", "measurements", "scenario", "parameters", "noise", "start", "tolerance",
                 "fixed", "max_relative_stderr", "description", "starts", "spread", "seed",
                 "max_evaluations", "batches", "final_tolerance", "hop"}
        extra = sorted(set(data) - known)
        if extra:
            raise IdentifyError(f"specification: unknown key(s) {', '.join(extra)}; expected {', '.join(sorted(known))}")
        for key in ("measurements", "scenario", "parameters", "noise"):
            if key not in data:
                raise IdentifyError(f"specification lacks {key!r}")
        self.name = str(data.get("name") or (self.path.stem if self.path else "identify"))
        if not re.fullmatch(r"[A-Za-z0-9_.-]+", self.name) or self.name.startswith("."):
            raise IdentifyError(f"name {self.name!r}: letters, digits, '_', '-' and '.' only")
        try:
            self.scenario = Scenario.load(data["scenario"])
        except (OSError, ValueError, KeyError) as e:
            raise IdentifyError(f"scenario {data['scenario']!r}: {e}") from None
        self.measurements = Measurements.read(base / data["measurements"], variables)
        self.tolerance = float(data.get("tolerance", DEFAULT_TOLERANCE))
        if not 0 < self.tolerance < 1:
            raise IdentifyError(f"tolerance {self.tolerance!r}: expected 0 < tolerance < 1")
        self.n_starts = data.get("starts", DEFAULT_STARTS)
        if not (isinstance(self.n_starts, int) and 1 <= self.n_starts <= 64):
            raise IdentifyError(f"starts {self.n_starts!r}: expected a whole number from 1 to 64")
        self.spread = float(data.get("spread", 0.2))
        if not 0 < self.spread < 1:
            raise IdentifyError(f"spread {self.spread!r}: expected 0 < spread < 1")
        self.hop = float(data.get("hop", DEFAULT_HOP))
        if not 0 < self.hop < 1:
            raise IdentifyError(f"hop {self.hop!r}: expected 0 < hop < 1")
        self.seed = data.get("seed", 1)
        if not isinstance(self.seed, int):
            raise IdentifyError(f"seed {self.seed!r}: expected a whole number")
        self.max_evaluations = data.get("max_evaluations", 60)
        if not (isinstance(self.max_evaluations, int) and self.max_evaluations >= 1):
            raise IdentifyError(f"max_evaluations {self.max_evaluations!r}: expected a whole number >= 1")
        self.max_batches = data.get("batches", 3)
        if not (isinstance(self.max_batches, int) and 1 <= self.max_batches <= 16):
            raise IdentifyError(f"batches {self.max_batches!r}: expected a whole number from 1 to 16")
        self.final_tolerance = float(data.get("final_tolerance", min(self.tolerance, DEFAULT_FINAL_TOLERANCE)))
        if not 0 < self.final_tolerance <= self.tolerance:
            raise IdentifyError(f"final_tolerance {self.final_tolerance!r}: expected 0 < it <= tolerance")
        self.max_rel_stderr = float(data.get("max_relative_stderr", DEFAULT_MAX_REL_STDERR))
        if not self.max_rel_stderr > 0:
            raise IdentifyError(f"max_relative_stderr {self.max_rel_stderr!r}: expected > 0")
        self.fixed = dict(self.scenario.parameters)
        for k, v in dict(data.get("fixed", {})).items():
            if k not in variables.parameters:
                raise IdentifyError(f"fixed {k!r}: not a parameter of the FMU")
            self.fixed[k] = float(v)
        self.starts = dict(self.scenario.start)

        params = data["parameters"]
        if not isinstance(params, dict) or not params:
            raise IdentifyError("parameters: expected an object of name: [lo, hi], at least one")
        self.names, self.bounds = [], []
        for k, b in params.items():
            if k not in variables.fittable:
                raise IdentifyError(f"parameter {k!r}: not a parameter or start value of the FMU "
                                    f"(one of {', '.join(variables.fittable)})")
            if not (isinstance(b, list) and len(b) == 2 and all(isinstance(x, (int, float)) for x in b)):
                raise IdentifyError(f"parameter {k!r}: bounds must be [lo, hi], got {b!r}")
            lo, hi = float(b[0]), float(b[1])
            if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
                raise IdentifyError(f"parameter {k!r}: bounds [{lo}, {hi}] need finite lo < hi")
            vlo, vhi = variables.limits(k)
            if lo < vlo or hi > vhi:
                raise IdentifyError(f"parameter {k!r}: bounds [{lo}, {hi}] leave its range [{vlo}, {vhi}]")
            self.names.append(k)
            self.bounds.append((lo, hi))
        self.units = {k: variables.unit(k) for k in [*self.names, *variables.outputs]}

        guess = dict(data.get("start", {}))
        for k in guess:
            if k not in self.names:
                raise IdentifyError(f"start {k!r}: not one of the fitted parameters {self.names}")
        self.x0 = []
        for k, (lo, hi) in zip(self.names, self.bounds):
            if k in guess:
                x = float(guess[k])
            elif k in self.starts:
                x = float(self.starts[k])
            elif k in self.fixed:
                x = float(self.fixed[k])
            else:
                x = variables.default(k)
            if not lo <= x <= hi:
                raise IdentifyError(f"start {k} = {x!r} is outside its bounds [{lo}, {hi}]")
            self.x0.append(x)

        noise = data["noise"]
        self.outputs = list(self.measurements.outputs)
        for k in noise:
            if k not in self.outputs:
                raise IdentifyError(f"noise {k!r}: not a measured output of {self.measurements.path.name} "
                                    f"(measured: {', '.join(self.outputs)})")
        self.noise = []
        for k in self.outputs:
            if k not in noise:
                raise IdentifyError(f"noise: no standard deviation for the measured output {k!r}")
            sd = float(noise[k])
            if not (math.isfinite(sd) and sd > 0):
                raise IdentifyError(f"noise {k!r} = {noise[k]!r}: expected a positive number")
            self.noise.append(sd)

    @classmethod
    def load(cls, path, variables):
        path = Path(path)
        try:
            data = json.loads(path.read_text())
        except OSError as e:
            raise IdentifyError(f"specification {path}: {e.strerror}") from None
        except json.JSONDecodeError as e:
            raise IdentifyError(f"specification {path}: not JSON ({e})") from None
        return cls(data, path, variables)

    def problem(self):
        """What a worker needs for a run: plain data, scattered once to the workers."""
        m = self.measurements
        t = m.time
        inputs = {}
        for k, sig in self.scenario.inputs.items():
            inputs[k] = np.array([sig.at(x) for x in t])
        for k, col in m.inputs.items():
            inputs[k] = np.asarray(col, float)
        return {"time": np.asarray(t, float), "inputs": inputs, "outputs": list(self.outputs),
                "fixed": {**self.fixed, **self.starts}, "tolerance": self.tolerance}


# --- runs of the FMU (in a Dask worker, or here) ---------------------------------------------

def run_model(fmu_bytes, digest, problem, values, tolerance=None):
    """The FMU's outputs at the measurement times with `values` set (name -> value): an array
    of (times, outputs). Raises IdentifyError with the FMU's message when it refuses."""
    from .study import _worker_instance

    entry = _worker_instance(fmu_bytes, digest)
    fmu, s, log = entry["fmu"], entry["slave"], entry["log"]
    vr = fmu.vr
    log.messages.clear()
    try:
        if entry["used"]:
            s.reset()
        entry["used"] = True
        t = problem["time"]
        s.setupExperiment(tolerance=tolerance or problem["tolerance"], startTime=float(t[0]),
                          stopTime=float(t[-1]))
        for k, v in {**problem["fixed"], **values}.items():
            fmu.set(s, k, v)
        s.enterInitializationMode()
        names = list(problem["inputs"])
        in_vrs = [vr[k] for k in names]
        cols = np.column_stack([problem["inputs"][k] for k in names]) if names else np.zeros((len(t), 0))
        s.setReal(in_vrs, list(cols[0]))
        s.exitInitializationMode()
        out_vrs = [vr[k] for k in problem["outputs"]]
        y = np.empty((len(t), len(out_vrs)))
        y[0] = s.getReal(out_vrs)
        # fmpy's wrappers cost four times the step itself here: the loop calls the FMU's
        # functions directly, checking each status.
        c = s.component
        do_step, get_real, set_real = s.dll.fmi2DoStep, s.dll.fmi2GetReal, s.dll.fmi2SetReal
        out_arr = (fmi2ValueReference * len(out_vrs))(*out_vrs)
        vals = (fmi2Real * len(out_vrs))()
        in_arr = (fmi2ValueReference * len(in_vrs))(*in_vrs)
        in_vals = (fmi2Real * len(in_vrs))()
        changes = np.any(np.diff(cols, axis=0) != 0, axis=1) if len(t) > 1 else np.zeros(0, bool)
        for k in range(len(t) - 1):
            if k and changes[k - 1]:
                in_vals[:] = list(cols[k])
                if set_real(c, in_arr, len(in_vrs), in_vals) > 1:
                    raise RuntimeError(f"fmi2SetReal at t = {t[k]!r} failed")
            if do_step(c, float(t[k]), float(t[k + 1] - t[k]), 1) > 1:
                raise RuntimeError(f"fmi2DoStep at t = {t[k]!r} failed")
            if get_real(c, out_arr, len(out_vrs), vals) > 1:
                raise RuntimeError(f"fmi2GetReal at t = {t[k + 1]!r} failed")
            y[k + 1] = vals
        s.terminate()
        return y
    except Exception as e:
        raise IdentifyError(f"the FMU refused the run with {values}: {_refused(entry, e)}") from None


def _refused(entry, e):
    """After a refused call on the worker's instance: its last logged error (or the call's),
    with the instance reset, or made anew where it cannot be reset."""
    errors = [m for _, st, _, m in entry["log"].messages if st >= 2]
    try:
        entry["slave"].reset()
    except Exception:
        entry["slave"] = entry["fmu"].slave(entry["name"], entry["log"])
    entry["used"] = False
    return errors[-1] if errors else str(e)


def check_bounds(spec, fmu_bytes, digest):
    """Each bound, alone with the other values at their first guess, must be accepted by the
    FMU's own parameter rules (initialisation only, no step)."""
    from .study import _worker_instance

    entry = _worker_instance(fmu_bytes, digest)
    fmu, s, log = entry["fmu"], entry["slave"], entry["log"]
    guess = dict(zip(spec.names, spec.x0))
    fixed = {**spec.fixed, **spec.starts}
    for k, (lo, hi) in zip(spec.names, spec.bounds):
        for bound in (lo, hi):
            log.messages.clear()
            try:
                if entry["used"]:
                    s.reset()
                entry["used"] = True
                s.setupExperiment(tolerance=spec.tolerance, startTime=0.0)
                for name, v in {**fixed, **guess, k: bound}.items():
                    fmu.set(s, name, v)
                s.enterInitializationMode()
                s.exitInitializationMode()
                s.terminate()
            except Exception as e:
                raise IdentifyError(f"parameter {k!r}: the bound {bound!r} breaks the FMU's rules: "
                                    f"{_refused(entry, e)}") from None


# --- the fit -------------------------------------------------------------------------------

def _steps(spec, x):
    return np.array([REL_STEP * (abs(v) if v != 0 else hi - lo) for v, (lo, hi) in zip(x, spec.bounds)])


class Fitter:
    """Residuals and their forward-difference Jacobian, the runs of a Jacobian on Dask."""

    def __init__(self, spec, client, digest, blob, prob):
        """`blob` and `prob`: the FMU's bytes and spec.problem(), scattered to the workers
        once and shared by the fitters of every start."""
        self.spec, self.client, self.digest = spec, client, digest
        self.blob, self.prob = blob, prob
        self.measured = np.column_stack([spec.measurements.outputs[k] for k in spec.outputs])
        self.noise = np.array(spec.noise)
        self.runs = 0
        self._cache = {}

    tolerance = None  # the FMU's tolerance of this fitter's runs, if not the problem's

    def _submit(self, x):
        values = dict(zip(self.spec.names, map(float, x)))
        return self.client.submit(run_model, self.blob, self.digest, self.prob, values, self.tolerance,
                                  pure=False)

    def residuals_of(self, y):
        return ((y - self.measured) / self.noise).ravel(order="F")

    def outputs(self, xs):
        """Model outputs for each parameter vector of `xs`, in parallel."""
        key = [tuple(map(float, x)) for x in xs]
        todo = [k for k in key if k not in self._cache]
        futures = {k: self._submit(np.array(k)) for k in dict.fromkeys(todo)}
        for k, f in futures.items():
            self._cache[k] = f.result()
            self.runs += 1
        out = [self._cache[k] for k in key]
        if len(self._cache) > 64:
            for k in list(self._cache)[:-16]:
                self._cache.pop(k, None)
        return out

    def residuals(self, x):
        return self.residuals_of(self.outputs([x])[0])

    def jacobian(self, x):
        x = np.asarray(x, float)
        h = _steps(self.spec, x)
        his = np.array([hi for _, hi in self.spec.bounds])
        xs = [x]
        signs = []
        for j in range(len(x)):
            sign = -1.0 if x[j] + h[j] > his[j] else 1.0  # step inside the bounds
            xj = x.copy()
            xj[j] += sign * h[j]
            xs.append(xj)
            signs.append(sign)
        ys = self.outputs(xs)
        r0 = self.residuals_of(ys[0])
        cols = [(self.residuals_of(y) - r0) / (s * hj) for y, s, hj in zip(ys[1:], signs, h)]
        return np.column_stack(cols)


def analyse(spec, x, r, jac, stated_noise=False):
    """Standard errors, correlation, the scaled sensitivity matrix's singular values, and the
    combinations the data cannot determine. With `stated_noise` (at a first guess, where the
    residuals are mostly model error) the residual variance is taken as the stated noise's, 1."""
    n_res, n = jac.shape
    dof = max(n_res - n, 1)
    s2 = 1.0 if stated_noise else float(r @ r) / dof
    scale = np.array([abs(v) if v != 0 else hi - lo for v, (lo, hi) in zip(x, spec.bounds)])
    scaled = jac * scale
    _, sv, vt = np.linalg.svd(scaled, full_matrices=False)
    rel_se = np.where(sv > 0, math.sqrt(s2) / np.where(sv > 0, sv, 1.0), math.inf)
    weak = [i for i in range(len(sv)) if not rel_se[i] <= spec.max_rel_stderr]
    combos = []
    for i in weak:
        v = vt[i]
        v = v / v[np.argmax(np.abs(v))]
        parts = [(name, float(c)) for name, c in zip(spec.names, v) if abs(c) >= 0.05]
        combos.append({"relative_stderr": float(rel_se[i]), "singular_value": float(sv[i]),
                       "combination": {k: c for k, c in parts}})
    out = {"residual_variance": s2, "residuals": n_res, "singular_values": sv.tolist(),
           "relative_stderr_of_directions": [float(v) for v in rel_se], "undetermined": combos}
    if not weak:
        cov = s2 * np.linalg.inv(jac.T @ jac)
        se = np.sqrt(np.diag(cov))
        out["stderr"] = se.tolist()
        out["correlation"] = (cov / np.outer(se, se)).tolist()
    return out


def describe(combo):
    """A sentence for a combination the data cannot determine."""
    parts = combo["combination"]
    if len(parts) == 1:
        (k, _), = parts.items()
        what = f"{k} (the measured outputs hardly depend on it)"
    else:
        terms = " ".join(f"{'+' if c >= 0 else '-'} {abs(c):.3g}*d{k}/{k}" for k, c in parts.items())
        what = f"the relative change {terms.lstrip('+ ')}"
    return f"{what}: its relative standard error would be {combo['relative_stderr']:.3g}"


def first_guesses(spec, batch=0, around=None):
    """The starts of a batch of local fits: in the first, the first guess and `starts` - 1
    more drawn within +-`spread` of it; in a later one, `starts` drawn within +-`hop` of
    `around` (the best optimum so far). Drawn as a Latin hypercube seeded by the batch,
    inside the bounds."""
    x0 = np.array(spec.x0 if around is None else around, float)
    out = [x0] if batch == 0 else []
    n = spec.n_starts - len(out)
    if n <= 0:
        return out
    rng = np.random.default_rng([spec.seed, batch])
    frac = spec.spread if batch == 0 else spec.hop
    width = np.array([abs(v) if v != 0 else hi - lo for v, (lo, hi) in zip(x0, spec.bounds)]) * frac
    lo = np.maximum(x0 - width, [b[0] for b in spec.bounds])
    hi = np.minimum(x0 + width, [b[1] for b in spec.bounds])
    cells = np.column_stack([rng.permutation(n) for _ in x0])
    u = (cells + rng.uniform(size=cells.shape)) / n
    return out + [lo + ui * (hi - lo) for ui in u]


def consistent_with_noise(chi2, dof):
    """Whether a chi-square is what the stated noise gives at an optimum: at most two of its
    standard deviations, sqrt(2 dof), above dof. Two, not three: a local optimum of the
    pressure limiting lies 2.6 of them above the true one (chi-square 1115 against 1000 at
    dof 998), and a true optimum refused (one in 40) only costs another batch, since the best
    of all batches is taken."""
    return chi2 <= dof + 2.0 * math.sqrt(2.0 * dof)


def local_fit(fit, x0, max_evaluations):
    """scipy's trust-region reflective least squares from x0, in variables scaled by x0, for
    at most `max_evaluations` residual evaluations."""
    from scipy.optimize import least_squares

    spec = fit.spec
    x0 = np.asarray(x0, float)
    lo = np.array([b[0] for b in spec.bounds])
    hi = np.array([b[1] for b in spec.bounds])
    scale = np.array([abs(v) if v != 0 else h - l for v, (l, h) in zip(x0, spec.bounds)])
    sol = least_squares(lambda z: fit.residuals(z * scale), np.clip(x0 / scale, lo / scale, hi / scale),
                        jac=lambda z: fit.jacobian(z * scale) * scale,
                        bounds=(lo / scale, hi / scale), method="trf", x_scale=1.0,
                        xtol=1e-8, ftol=1e-8, gtol=1e-8, max_nfev=max_evaluations)
    return {"x": (sol.x * scale).tolist(), "chi2": float(2 * sol.cost), "evaluations": int(sol.nfev),
            "jacobians": int(sol.njev or 0), "converged": sol.status > 0, "message": sol.message}


def multistart(spec, fitters, starts, workers):
    """Successive halving over the starts: every start takes ROUND evaluations; the better
    half (by chi-square, converged or not) goes on for another ROUND, and so on until as many
    are left as there are workers (no fewer: a single fit leaves workers idle while it waits
    for one run), which run to convergence or `max_evaluations` in all. A start's later
    rounds go on from where its last stopped. The fits of a round run at once, each in a
    thread of this process sending its runs to the Dask workers."""
    from concurrent.futures import ThreadPoolExecutor

    fits = [{"start": list(map(float, x)), "x": list(map(float, x)), "chi2": math.inf, "evaluations": 0,
             "jacobians": 0, "converged": False, "message": "", "rounds": 0} for x in starts]
    alive = list(range(len(fits)))
    with ThreadPoolExecutor(max_workers=len(fits)) as pool:
        while True:
            last = len(alive) <= max(1, workers)
            todo = [i for i in alive if not fits[i]["converged"]]
            budget = {i: (spec.max_evaluations - fits[i]["evaluations"]) if last
                      else min(ROUND, spec.max_evaluations - fits[i]["evaluations"]) for i in todo}
            todo = [i for i in todo if budget[i] > 0]
            for i, out in zip(todo, pool.map(lambda i: local_fit(fitters[i], fits[i]["x"], budget[i]), todo)):
                f = fits[i]
                f["evaluations"] += out["evaluations"]
                f["jacobians"] += out["jacobians"]
                f["rounds"] += 1
                f.update({k: out[k] for k in ("x", "chi2", "converged", "message")})
            if last:
                return fits, min(alive, key=lambda i: fits[i]["chi2"])
            alive = sorted(alive, key=lambda i: fits[i]["chi2"])[: (len(alive) + 1) // 2]


def identify(spec, fmu_path, out_dir=None, workers=None):
    """Fit `spec` with the FMU at `fmu_path`; write the results folder and return its
    result dictionary. Raises IdentifyError before writing anything for unusable input, and
    Undetermined (after writing the report of why) for a set the data cannot determine.

    The local fits of every start run at once, each in a thread of this process that sends
    its runs to the Dask workers: the runs of a Jacobian, and those of different starts, run
    in parallel. The fit is the start's optimum of least chi-square."""
    import hashlib
    import os
    from distributed import Client, LocalCluster

    fmu_bytes = Path(fmu_path).read_bytes()
    digest = hashlib.sha256(fmu_bytes).hexdigest()
    check_bounds(spec, fmu_bytes, digest)
    out_dir = Path(out_dir) if out_dir else RESULTS / spec.name
    os.environ["PYTHONPATH"] = os.pathsep.join(
        [str(ROOT / "python"), os.environ.get("PYTHONPATH", "")]).rstrip(os.pathsep)
    n_workers = workers or os.cpu_count()
    cluster = LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True,
                           dashboard_address=":0")
    client = Client(cluster)
    t0 = time.perf_counter()
    try:
        blob = client.scatter(fmu_bytes, broadcast=True)
        prob = client.scatter(spec.problem(), broadcast=True)
        fit = Fitter(spec, client, digest, blob, prob)
        x0 = np.array(spec.x0)
        first = analyse(spec, x0, fit.residuals(x0), fit.jacobian(x0), stated_noise=True)
        if first["undetermined"]:
            report = _undetermined(spec, first, "at the first guess")
            _write(out_dir, report, None, spec)
            raise Undetermined(report["reason"], report)
        dof = len(spec.measurements.time) * len(spec.outputs) - len(spec.names)
        # Batches of starts until the best optimum is what the stated noise gives, or
        # `batches` of them: a local optimum of a hybrid model can lie close to the truth.
        fits, best, batches, all_fitters = [], None, 0, []
        while batches < spec.max_batches:
            starts = first_guesses(spec, batches, None if best is None else fits[best]["x"])
            fitters = ([fit] if batches == 0 else []) + [Fitter(spec, client, digest, blob, prob)
                                                         for _ in range(len(starts) - (batches == 0))]
            all_fitters += fitters
            new, i = multistart(spec, fitters, starts, n_workers)
            for f in new:
                f["batch"] = batches
            batches += 1
            if best is None or new[i]["chi2"] < fits[best]["chi2"]:
                best = len(fits) + i
            fits += new
            if consistent_with_noise(fits[best]["chi2"], dof):
                break
        # The polish: from the best, a few evaluations at the final tolerance, where the
        # estimates and standard errors are taken. The search's tolerance is fast and its
        # error far below the noise, but its numerical noise in a forward difference along
        # the weakest direction inflates J^T J there: measured, the pressure limiting's
        # standard errors came out 20-30 % small against the spread over 20 seeds.
        polish = Fitter(spec, client, digest, blob, prob)
        polish.tolerance = spec.final_tolerance
        all_fitters.append(polish)
        out = local_fit(polish, fits[best]["x"], POLISH)
        x = np.array(out["x"])
        r = polish.residuals(x)
        final = analyse(spec, x, r, polish.jacobian(x))
        y = polish.outputs([x])[0]
        numerical = _numerical_error(polish, x)
        runs = sum(f.runs for f in all_fitters)
        wall = time.perf_counter() - t0
    finally:
        client.close()
        cluster.close()
    chi2 = fits[best]["chi2"]
    report = {
        "name": spec.name, "scenario": spec.scenario.name,
        "measurements": str(spec.measurements.path.name), "outputs": spec.outputs,
        "noise": dict(zip(spec.outputs, spec.noise)), "tolerance": spec.tolerance,
        "final_tolerance": spec.final_tolerance,
        "finite_difference": {"scheme": "forward", "relative_step": REL_STEP},
        "optimizer": {"method": "trf", "starts": spec.n_starts, "spread": spec.spread, "hop": spec.hop,
                      "batches": batches, "best_start": best, "message": fits[best]["message"],
                      "chi2": fits[best]["chi2"], "degrees_of_freedom": dof,
                      "consistent_with_noise": consistent_with_noise(fits[best]["chi2"], dof),
                      "evaluations": fits[best]["evaluations"], "jacobians": fits[best]["jacobians"],
                      "fits": fits,
                      "polish": {"tolerance": spec.final_tolerance, "evaluations": out["evaluations"],
                                 "chi2": out["chi2"], "message": out["message"]}},
        "runs": runs, "wall_seconds": wall, "workers": n_workers,
        "residual_sd_over_noise": math.sqrt(final["residual_variance"]),
        "singular_values": final["singular_values"],
        "relative_stderr_of_directions": final["relative_stderr_of_directions"],
        "numerical_error_over_noise": numerical,
    }
    if final["undetermined"]:
        report.update(_undetermined(spec, final, "at the optimum"))
        for k, v in zip(spec.names, x):
            report["parameters"][k]["last"] = float(v)
        _write(out_dir, report, None, spec)
        raise Undetermined(report["reason"], report)
    report["status"] = "determined"
    report["parameters"] = {k: {"estimate": float(v), "stderr": float(se), "start": float(s0),
                                "bounds": list(b), "unit": spec.units.get(k, "")}
                            for k, v, se, s0, b in zip(spec.names, x, final["stderr"], spec.x0, spec.bounds)}
    report["correlation"] = {"names": spec.names, "matrix": final["correlation"]}
    _write(out_dir, report, (spec.measurements.time, fit.measured, y), spec)
    return report


def _numerical_error(fit, x):
    """The largest difference, per output and in noise standard deviations, between the run at
    the search's tolerance and one at a hundredth of the final one, at the optimum: the
    model's numerical error must stay well below the noise."""
    values = dict(zip(fit.spec.names, map(float, x)))
    fine, coarse = (fit.client.submit(run_model, fit.blob, fit.digest, fit.prob, values, tol, pure=False)
                    for tol in (fit.spec.final_tolerance / 100, fit.spec.tolerance))
    fine, coarse = fine.result(), coarse.result()
    fit.runs += 2
    return {k: float(np.max(np.abs(coarse[:, i] - fine[:, i])) / sd)
            for i, (k, sd) in enumerate(zip(fit.spec.outputs, fit.spec.noise))}


def _undetermined(spec, analysis, where):
    reasons = [describe(c) for c in analysis["undetermined"]]
    reason = (f"the data cannot determine {', '.join(spec.names)} {where}: "
              + "; ".join(reasons) + f" (more than max_relative_stderr = {spec.max_rel_stderr:g})")
    return {"name": spec.name, "status": "undetermined", "reason": reason,
            "undetermined": analysis["undetermined"],
            "singular_values": analysis["singular_values"],
            "parameters": {k: {"estimate": None, "stderr": None, "start": float(s0), "bounds": list(b)}
                           for k, s0, b in zip(spec.names, spec.x0, spec.bounds)}}


def _write(out_dir, report, series, spec):
    out_dir.mkdir(parents=True, exist_ok=True)
    (out_dir / "result.json").write_text(json.dumps(report, indent=2) + "\n")
    (out_dir / "report.md").write_text(_report_text(report, spec))
    if series is not None:
        _plot(out_dir / "fit.png", series, spec)


def _report_text(rep, spec):
    lines = [f"# Identification `{rep['name']}`", ""]
    if rep["status"] != "determined":
        lines += ["**Refused:** " + rep["reason"], "",
                  "Scaled sensitivity singular values: " + ", ".join(f"{v:.3g}" for v in rep["singular_values"]), ""]
        return "\n".join(lines)
    lines += [f"Scenario `{rep['scenario']}`, measurements `{rep['measurements']}` "
              f"({', '.join(f'{k} with noise {v:g}' for k, v in rep['noise'].items())}).", "",
              "| parameter | start | estimate | standard error | relative |", "|---|---|---|---|---|"]
    for k, p in rep["parameters"].items():
        lines.append(f"| `{k}` | {p['start']:.6g} | {p['estimate']:.6g} | {p['stderr']:.3g} | "
                     f"{p['stderr'] / abs(p['estimate']) if p['estimate'] else math.inf:.2%} |")
    corr = np.array(rep["correlation"]["matrix"])
    names = rep["correlation"]["names"]
    lines += ["", "Correlation:", "", "| | " + " | ".join(f"`{n}`" for n in names) + " |",
              "|---" * (len(names) + 1) + "|"]
    for n, row in zip(names, corr):
        lines.append(f"| `{n}` | " + " | ".join(f"{v:+.3f}" for v in row) + " |")
    num = ", ".join(f"{k} {v:.2g}" for k, v in rep["numerical_error_over_noise"].items())
    lines += ["",
              f"- residual standard deviation over the stated noise: {rep['residual_sd_over_noise']:.4f}",
              "- scaled sensitivity singular values: " + ", ".join(f"{v:.4g}" for v in rep["singular_values"]),
              f"- the model's numerical error (the search's tolerance {rep['tolerance']:g} against "
              f"{rep['final_tolerance'] / 100:g}; the estimates are taken at {rep['final_tolerance']:g}), "
              f"in noise standard deviations: {num}",
              f"- {len(rep['optimizer']['fits'])} starts in {rep['optimizer']['batches']} batch(es); the best: "
              f"{rep['optimizer']['evaluations']} residual evaluations, {rep['optimizer']['jacobians']} "
              f"Jacobians, and {rep['optimizer']['polish']['evaluations']} to polish it; {rep['runs']} runs of the FMU on {rep['workers']} Dask workers, "
              f"{rep['wall_seconds']:.1f} s; {rep['optimizer']['message']}", ""]
    return "\n".join(lines)


def _plot(path, series, spec):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t, measured, fitted = series
    n = len(spec.outputs)
    fig, axes = plt.subplots(2, n, figsize=(5.5 * n, 5.5), sharex=True, squeeze=False,
                             gridspec_kw={"height_ratios": [3, 1]})
    for i, (k, sd) in enumerate(zip(spec.outputs, spec.noise)):
        scale, unit = (1e5, "bar") if k.startswith("p") else (1.0, "")
        ax, res = axes[0][i], axes[1][i]
        ax.plot(t, measured[:, i] / scale, ".", ms=1.5, color="0.6", label="measured")
        ax.plot(t, fitted[:, i] / scale, "-", lw=1.0, color="tab:blue", label="fitted")
        ax.set_ylabel(f"{k} [{unit}]" if unit else k)
        ax.legend(loc="best", fontsize=8)
        res.plot(t, (measured[:, i] - fitted[:, i]) / sd, ".", ms=1.0, color="tab:red")
        res.set_ylabel("residual / noise")
        res.set_xlabel("time [s]")
    fig.suptitle(f"identification {spec.name}: measured and fitted outputs", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110, metadata={"Software": None})
    plt.close(fig)


# --- synthetic measurements ----------------------------------------------------------------

def synthesize(fmu_path, scenario, values, noise, seed, out, rate=1000.0, stop_time=None,
               tolerance=1e-10):
    """Measurements made by the FMU itself: the scenario with `values` set (name -> value),
    sampled at `rate` Hz, the scenario's inputs as applied and each output of `noise` with
    white Gaussian noise of that standard deviation (seed `seed`). Writes the CSV `out`."""
    import hashlib

    scn = Scenario.load(scenario) if not isinstance(scenario, Scenario) else scenario
    stop = scn.stop_time if stop_time is None else stop_time
    n = int(round(stop * rate))
    t = np.arange(n + 1) / rate
    fmu_bytes = Path(fmu_path).read_bytes()
    digest = hashlib.sha256(fmu_bytes).hexdigest()
    inputs = {k: np.array([sig.at(x) for x in t]) for k, sig in scn.inputs.items()}
    outputs = list(noise)
    problem = {"time": t, "inputs": inputs, "outputs": outputs,
               "fixed": {**scn.parameters, **scn.start}, "tolerance": tolerance}
    y = run_model(fmu_bytes, digest, problem, values)
    rng = np.random.default_rng(seed)
    y = y + rng.normal(size=y.shape) * np.array([noise[k] for k in outputs])
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    names = [k for k in INPUTS if k in inputs]
    with out.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time", *names, *outputs])
        for i in range(len(t)):
            w.writerow([repr(float(t[i])), *(repr(float(inputs[k][i])) for k in names),
                        *(repr(float(v)) for v in y[i])])
    return out
