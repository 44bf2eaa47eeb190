"""Parameter studies of the FMU on Dask: sweeps and Monte Carlo.

A study file (JSON, `studies/*.json`) names a scenario (with optional `stop_time`, `step`,
`tolerance` and `start` overrides), the variables to vary (parameters, start values or inputs
held constant) with a distribution or a grid, the sample count, and the
figures of merit. Each sample runs through fmpy in a Dask worker; every worker loads the FMU
once and reuses one instance with `fmi2Reset` between samples. Results go to a Parquet table
with one row per sample (failed samples with their status and error, never dropped); a re-run
skips the samples already in the table.

Figures of merit (all in SI units):
  opening_pressure  p1 at the first upward crossing of xPV through 0 (the valve opens)
  time_to_open      the time of that crossing
  closing_pressure  p1 at the last downward crossing of xPV through 0 (the valve shuts)
  time_to_close     the time of that crossing
  fill_time         the first time p2 reaches the study's `fill_level` (default 9 bar)
  limiting_error    p2 at the stop time minus the study's `target` (default 12.6 bar)
  p1_end, p2_end    the pressures at the stop time
Crossings are interpolated linearly between communication points.

A study of a coupled system (`"system": an SSP package, e.g. target/ssp/PressureLimiting.ssp)
varies start values of its components, named `component.variable` (or one value set into
several, `"set": ["compressor.TSuction", "valve.Tenv"]`), runs each sample with the project's
Jacobi master (python/pvfmu/system.py) at the study's `step` until its `stop_time`, and has
the figures of merit of the control aim C1 on the circuit pressure (`"measured"`, by default
`circuit.pReservoir`; the valve's voltage `"voltage"`, by default `limiter.U`; the target
the study's `target`, or the sampled value of the parameter named `"target_parameter"`; the
values at the end of each run of the outputs listed in `"final"` go into the table too):
  time_to_target         the first time it reaches the study's `target`
  max_deviation          its largest distance from the target from then on
  switchings_per_minute  the limiter's changes of U from then on, per minute
  c1_held                1 if the target was reached and max_deviation <= `c1_tolerance`
                         (default 500 mbar), else 0
"""

import hashlib
import io
import json
import math
import os
import sys
import tempfile
import time
import zipfile
from pathlib import Path

import numpy as np

from .scenario import INPUTS, Scenario

ROOT = Path(__file__).resolve().parents[2]
STUDY_DIR = ROOT / "studies"
FIGURES = ["opening_pressure", "time_to_open", "closing_pressure", "time_to_close",
           "fill_time", "limiting_error", "p1_end", "p2_end"]
SYSTEM_FIGURES = ["time_to_target", "max_deviation", "switchings_per_minute", "c1_held"]
UNITS = {"time_to_target": "s", "max_deviation": "Pa", "switchings_per_minute": "1/min", "c1_held": "",
         "opening_pressure": "Pa", "closing_pressure": "Pa", "time_to_open": "s",
         "time_to_close": "s", "fill_time": "s", "limiting_error": "Pa", "p1_end": "Pa",
         "p2_end": "Pa"}


class StudyError(Exception):
    pass


class Study:
    """A study file, checked."""

    def __init__(self, data, path=None):
        self.data = data
        self.path = path
        self.system = data.get("system")
        try:
            self.name = data["name"]
            self.scenario = None if self.system else Scenario.load(data["scenario"])
            self.parameters = dict(data["parameters"])
            if self.system:
                self.stop_time = float(data["stop_time"])
        except KeyError as e:
            raise StudyError(f"study file lacks {e}") from None
        self.title = data.get("title", self.name)
        if not self.system:
            self.stop_time = float(data.get("stop_time", self.scenario.stop_time))
        self.step = float(data.get("step", 1e-3))
        self.tolerance = data.get("tolerance")
        self.seed = int(data.get("seed", 1))
        self.fill_level = float(data.get("fill_level", 9e5))
        self.target = float(data.get("target", 12.6e5))
        known = SYSTEM_FIGURES if self.system else FIGURES
        self.figures = list(data.get("figures", known))
        self.start = {**self.scenario.start, **data.get("start", {})} if self.scenario else {}
        for f in self.figures:
            if f not in known:
                raise StudyError(f"unknown figure of merit {f!r}; one of {known}")
        if self.system:
            self.c1_tolerance = float(data.get("c1_tolerance", 5e4))
            # where C1 is read and what switches the valve (the shipped system's by default),
            # and a varied parameter that is the target itself, if one is
            self.measured = data.get("measured", "circuit.pReservoir")
            self.voltage = data.get("voltage", "limiter.U")
            self.target_parameter = data.get("target_parameter")
            # outputs whose value at the end of each run goes into the table too
            self.final = list(data.get("final", []))
            self.targets = {}
            for k, spec in self.parameters.items():
                keys = spec.get("set", [k])
                if not keys or not all(isinstance(x, str) and "." in x for x in keys):
                    raise StudyError(f"{k}: a system study varies component.variable "
                                     f"(or gives \"set\": [component.variable, ...])")
                self.targets[k] = list(keys)
        grids = {k: v for k, v in self.parameters.items() if "grid" in v}
        if grids and len(grids) != len(self.parameters):
            raise StudyError("either every parameter has a grid (a full factorial) or none")
        self.design = "grid" if grids else "monte-carlo"
        if self.design == "monte-carlo":
            try:
                self.samples = int(data["samples"])
            except KeyError:
                raise StudyError("a Monte Carlo study needs 'samples'") from None
        for k, spec in self.parameters.items():
            kinds = [x for x in ("normal", "uniform", "grid") if x in spec]
            if len(kinds) != 1:
                raise StudyError(f"{k}: give exactly one of normal: [mean, sd], uniform: [lo, hi], grid: [...]")

    @classmethod
    def load(cls, name_or_path):
        p = Path(name_or_path)
        if not p.suffix:
            p = STUDY_DIR / f"{name_or_path}.json"
        return cls(json.loads(p.read_text()), p)

    def draws(self):
        """Every sample: a dict of `id` and the varied values."""
        names = list(self.parameters)
        if self.design == "grid":
            axes = [self.parameters[k]["grid"] for k in names]
            mesh = np.meshgrid(*axes, indexing="ij")
            cols = [m.ravel() for m in mesh]
            n = len(cols[0]) if cols else 0
        else:
            rng = np.random.default_rng(self.seed)
            n = self.samples
            cols = []
            for k in names:
                spec = self.parameters[k]
                if "normal" in spec:
                    mean, sd = spec["normal"]
                    cols.append(rng.normal(mean, sd, n))
                else:
                    lo, hi = spec["uniform"]
                    cols.append(rng.uniform(lo, hi, n))
        return [{"id": i, **{k: float(c[i]) for k, c in zip(names, cols)}} for i in range(n)]

    def experiment(self):
        """What a worker needs to run a sample: plain data, sent with each task."""
        if self.system:
            return {"targets": self.targets, "stop_time": self.stop_time, "step": self.step,
                    "target": self.target, "c1_tolerance": self.c1_tolerance,
                    "measured": self.measured, "voltage": self.voltage,
                    "target_parameter": self.target_parameter, "final": self.final}
        scn = self.scenario
        return {
            "parameters": dict(scn.parameters),
            "start": dict(self.start),
            "inputs": dict(scn.data["inputs"]),
            "stop_time": self.stop_time,
            "step": self.step,
            "tolerance": self.tolerance,
            "fill_level": self.fill_level,
            "target": self.target,
        }


def static_opening_pressure(params, penv=1e5):
    """MODEL.md's static opening condition (p2 = p3 = penv):
    (p1 - penv)*pi/4*(d1^2 - d2^2) = cPV*x0PV."""
    return penv + params["cPV"] * params["x0PV"] / (math.pi / 4 * (params["d1"] ** 2 - params["d2"] ** 2))


def crossings(t, x, upward):
    """Times and interpolation weights of the crossings of x through 0 in one direction."""
    out = []
    for i in range(1, len(t)):
        a, b = x[i - 1], x[i]
        if (a <= 0 < b) if upward else (a > 0 >= b):
            w = a / (a - b) if a != b else 1.0
            out.append((i, w))
    return out


def figures_of_merit(t, p1, p2, xpv, fill_level, target):
    def at(col, i, w):
        return col[i - 1] + w * (col[i] - col[i - 1])

    f = {k: math.nan for k in FIGURES}
    up = crossings(t, xpv, True)
    down = crossings(t, xpv, False)
    if up:
        i, w = up[0]
        f["opening_pressure"], f["time_to_open"] = at(p1, i, w), at(t, i, w)
    if down:
        i, w = down[-1]
        f["closing_pressure"], f["time_to_close"] = at(p1, i, w), at(t, i, w)
    above = np.nonzero(p2 >= fill_level)[0]
    if len(above):
        i = int(above[0])
        if i == 0:
            f["fill_time"] = t[0]
        else:
            w = (fill_level - p2[i - 1]) / (p2[i] - p2[i - 1])
            f["fill_time"] = at(t, i, w)
    f["limiting_error"] = p2[-1] - target
    f["p1_end"], f["p2_end"] = p1[-1], p2[-1]
    return f


# --- in the worker -------------------------------------------------------------------------

_WORKER = {}


def _worker_instance(fmu_bytes, digest):
    """The worker's FMU and its one instance, loaded at the first sample."""
    entry = _WORKER.get(digest)
    if entry is None:
        from .runner import Fmu, Log

        d = Path(tempfile.mkdtemp(prefix="pvfmu-study-"))
        path = d / "ProtectionValve.fmu"
        path.write_bytes(fmu_bytes)
        fmu = Fmu(path)
        log = Log()
        name = f"study-{os.getpid()}"
        slave = fmu.slave(name, log)
        entry = {"fmu": fmu, "slave": slave, "log": log, "name": name, "used": False,
                 "instances": 1}
        _WORKER[digest] = entry
    return entry


def _simulate(entry, experiment, values):
    """One run on the worker's instance; returns (figures, seconds inside fmi2DoStep)."""
    from .scenario import Signal

    fmu, s = entry["fmu"], entry["slave"]
    vr = fmu.vr
    if entry["used"]:
        s.reset()
    entry["used"] = True
    s.setupExperiment(tolerance=experiment["tolerance"], startTime=0.0,
                      stopTime=experiment["stop_time"])
    fixed = {**experiment["parameters"], **experiment["start"]}
    inputs = {k: Signal(spec) for k, spec in experiment["inputs"].items()}
    for k, v in values.items():
        if k in INPUTS:
            inputs[k] = Signal(v)
        else:
            fixed[k] = v
    for k, v in fixed.items():
        fmu.set(s, k, v)
    s.enterInitializationMode()
    s.setReal([vr[k] for k in inputs], [sig.at(0.0) for sig in inputs.values()])
    s.exitInitializationMode()
    out = [vr["p1"], vr["p2"], vr["xPV"]]
    n = int(round(experiment["stop_time"] / experiment["step"]))
    h = experiment["step"]
    rows = np.empty((n + 1, 4))
    rows[0] = [0.0, *s.getReal(out)]
    in_vrs = [vr[k] for k in inputs]
    in_sigs = list(inputs.values())
    last = None
    fmu_time = 0.0
    for k in range(n):
        t = k * h
        u = [sig.at(t) for sig in in_sigs]
        if u != last:
            s.setReal(in_vrs, u)
            last = u
        t0 = time.perf_counter()
        s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        fmu_time += time.perf_counter() - t0
        rows[k + 1] = [(k + 1) * h, *s.getReal(out)]
    s.terminate()
    f = figures_of_merit(rows[:, 0], rows[:, 1], rows[:, 2], rows[:, 3],
                         experiment["fill_level"], experiment["target"])
    return f, fmu_time


def run_sample(fmu_bytes, digest, experiment, sample, fresh=False):
    """A study task: run one sample and return its table row. Never raises for a sample the
    FMU refuses: the row records the status and the FMU's last error message."""
    t0 = time.perf_counter()
    values = {k: v for k, v in sample.items() if k != "id"}
    row = {"id": sample["id"], **values, "status": "ok", "error": "", "worker": os.getpid()}
    entry = _worker_instance(fmu_bytes, digest)
    if fresh and entry["used"]:
        # Measure what a new instance costs: free it and instantiate again.
        entry["slave"].freeInstance()
        entry["slave"] = entry["fmu"].slave(entry["name"], entry["log"])
        entry["used"] = False
        entry["instances"] += 1
    entry["log"].messages.clear()
    try:
        f, fmu_time = _simulate(entry, experiment, values)
        row.update({k: f[k] for k in FIGURES})
        row["fmu_seconds"] = fmu_time
    except Exception as e:  # the FMU said Error or Discard, or a call failed
        status = getattr(e, "status", None)
        row["status"] = {2: "discard", 3: "error", 4: "fatal"}.get(status, "error")
        errors = [m for _, st, _, m in entry["log"].messages if st >= 2]
        row["error"] = (errors[-1] if errors else str(e))[:2000]
        row.update({k: math.nan for k in FIGURES})
        row["fmu_seconds"] = math.nan
        try:
            entry["slave"].reset()
        except Exception:
            entry["slave"] = entry["fmu"].slave(entry["name"], entry["log"])
            entry["instances"] += 1
        entry["used"] = False
    row["seconds"] = time.perf_counter() - t0
    return row


def c1_figures(t, p, u, target, tolerance):
    """The figures of merit of aim C1 from the circuit pressure `p` and the limiter's `u`."""
    f = {k: math.nan for k in SYSTEM_FIGURES}
    reached = np.nonzero(p >= target)[0]
    if not len(reached):
        f["c1_held"] = 0.0
        return f
    i = int(reached[0])
    f["time_to_target"] = float(t[i])
    f["max_deviation"] = float(np.max(np.abs(p[i:] - target)))
    minutes = (t[-1] - t[i]) / 60.0
    f["switchings_per_minute"] = float(np.count_nonzero(np.diff(u[i:]))) / minutes if minutes > 0 else math.nan
    f["c1_held"] = 1.0 if f["max_deviation"] <= tolerance else 0.0
    return f


_SYSTEMS = {}


def run_system_sample(ssp_bytes, digest, experiment, sample):
    """A system study's task: one run of the coupled system, its table row. Never raises for
    a sample an FMU refuses: the row records the status and the error."""
    from . import system

    t0 = time.perf_counter()
    values = {k: v for k, v in sample.items() if k != "id"}
    row = {"id": sample["id"], **values, "status": "ok", "error": "", "worker": os.getpid()}
    path = _SYSTEMS.get(digest)
    if path is None:
        path = Path(tempfile.mkdtemp(prefix="pvfmu-system-")) / "system.ssp"
        path.write_bytes(ssp_bytes)
        _SYSTEMS[digest] = path
    starts = {key: v for k, v in values.items() for key in experiment["targets"][k]}
    try:
        measured = experiment.get("measured", "circuit.pReservoir")
        voltage = experiment.get("voltage", "limiter.U")
        target = values.get(experiment.get("target_parameter"), experiment["target"])
        final = experiment.get("final", [])
        t, out, _ = system.simulate(path, experiment["step"], stop=experiment["stop_time"],
                                    record=[measured, voltage, *final], every=experiment["step"],
                                    starts=starts)
        row.update(c1_figures(t, out[measured], out[voltage], target, experiment["c1_tolerance"]))
        row.update({k: float(out[k][-1]) for k in final})
    except Exception as e:  # an FMU refused a value or a step: the row says which and why
        row["status"] = {2: "discard", 3: "error", 4: "fatal"}.get(getattr(e, "status", None), "error")
        row["error"] = str(e)[:2000]
        row.update({k: math.nan for k in [*SYSTEM_FIGURES, *experiment.get("final", [])]})
    row["seconds"] = time.perf_counter() - t0
    row["fmu_seconds"] = math.nan
    return row


# --- on the client -------------------------------------------------------------------------

def _package_zip():
    """The pvfmu package as a zip, for workers that do not have it (a remote scheduler)."""
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as z:
        for p in sorted((ROOT / "python" / "pvfmu").glob("*.py")):
            z.write(p, f"pvfmu/{p.name}")
    path = Path(tempfile.mkdtemp(prefix="pvfmu-pkg-")) / "pvfmu.zip"
    path.write_bytes(buf.getvalue())
    return path


def table_path(out_dir):
    return Path(out_dir) / "table.parquet"


def load_table(out_dir):
    import pandas as pd

    p = table_path(out_dir)
    parts = sorted(Path(out_dir).glob("part-*.parquet"))
    frames = ([pd.read_parquet(p)] if p.exists() else []) + [pd.read_parquet(x) for x in parts]
    if not frames:
        return None
    df = pd.concat(frames, ignore_index=True).drop_duplicates("id", keep="last")
    return df.sort_values("id").reset_index(drop=True)


def _progress(done, total, t0, failed):
    width = 30
    frac = done / total if total else 1.0
    bar = "#" * int(width * frac) + "-" * (width - int(width * frac))
    rate = done / max(time.perf_counter() - t0, 1e-9)
    sys.stderr.write(f"\r[{bar}] {done}/{total} samples, {failed} failed, {rate:.1f}/s ")
    sys.stderr.flush()


def run_study(study, fmu_path, out_dir, scheduler=None, workers=None, progress=True,
              fresh=False):
    """Run every sample of `study` not yet in `out_dir`'s table, on a local Dask cluster
    (`workers` processes, default one per core) or on the scheduler at `scheduler`. Returns
    (table, stats): the whole table and the figures of this run."""
    import pandas as pd
    from distributed import Client, LocalCluster, as_completed

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    draws = study.draws()
    done = load_table(out_dir)
    done_ids = set() if done is None else set(int(i) for i in done["id"])
    todo = [s for s in draws if s["id"] not in done_ids]
    stats = {"samples": len(draws), "skipped": len(draws) - len(todo), "run": 0}
    if todo:
        fmu_bytes = Path(fmu_path).read_bytes()
        digest = hashlib.sha256(fmu_bytes).hexdigest()
        if scheduler:
            client = Client(scheduler)
            cluster = None
            client.upload_file(str(_package_zip()))
        else:
            # Local workers import pvfmu from the project's python/ folder.
            os.environ["PYTHONPATH"] = os.pathsep.join(
                [str(ROOT / "python"), os.environ.get("PYTHONPATH", "")]).rstrip(os.pathsep)
            cluster = LocalCluster(n_workers=workers or os.cpu_count(), threads_per_worker=1,
                                   processes=True, dashboard_address=":0")
            client = Client(cluster)
        try:
            cores = sum(client.nthreads().values())
            stats["cores"] = cores
            blob = client.scatter(fmu_bytes, broadcast=True)
            experiment = study.experiment()
            t0 = time.perf_counter()
            if study.system:
                futures = [client.submit(run_system_sample, blob, digest, experiment, s, pure=False)
                           for s in todo]
            else:
                futures = [client.submit(run_sample, blob, digest, experiment, s, fresh, pure=False)
                           for s in todo]
            rows, part, failed, shown = [], 0, 0, 0.0
            for fut in as_completed(futures):
                row = fut.result()
                rows.append(row)
                failed += row["status"] != "ok"
                now = time.perf_counter()
                if progress and (now - shown > 0.25 or len(rows) == len(todo)):
                    _progress(len(rows), len(todo), t0, failed)
                    shown = now
                if len(rows) % 100 == 0:
                    pd.DataFrame(rows[-100:]).to_parquet(out_dir / f"part-{os.getpid()}-{part:05d}.parquet")
                    part += 1
            rest = len(rows) % 100
            if rest:
                pd.DataFrame(rows[-rest:]).to_parquet(out_dir / f"part-{os.getpid()}-{part:05d}.parquet")
            wall = time.perf_counter() - t0
            if progress:
                sys.stderr.write("\n")
            ok = [r for r in rows if r["status"] == "ok"]
            stats.update({
                "run": len(rows),
                "failed": failed,
                "wall_seconds": wall,
                "runs_per_second_per_core": len(rows) / wall / cores,
                "fmu_seconds_per_run": float(np.mean([r["fmu_seconds"] for r in ok])) if ok and not study.system else math.nan,
                "seconds_per_run": float(np.mean([r["seconds"] for r in ok])) if ok else math.nan,
            })
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    table = load_table(out_dir)
    # Fold the parts into one table.
    table.to_parquet(table_path(out_dir))
    for p in out_dir.glob("part-*.parquet"):
        p.unlink()
    return table, stats


def sensitivities(table, study, figure):
    """Standardised regression coefficients of `figure` on the varied values (ok rows)."""
    names = list(study.parameters)
    ok = table[(table["status"] == "ok") & np.isfinite(table[figure])]
    if len(ok) < len(names) + 2:
        return {}
    x = ok[names].to_numpy(float)
    y = ok[figure].to_numpy(float)
    sx, sy = x.std(axis=0), y.std()
    if sy == 0 or np.any(sx == 0):
        return {}
    xs = (x - x.mean(axis=0)) / sx
    ys = (y - y.mean()) / sy
    coef, *_ = np.linalg.lstsq(np.column_stack([xs, np.ones(len(ys))]), ys, rcond=None)
    return dict(zip(names, coef[:-1]))


def plot(table, study, out_dir, figures=None):
    """Per figure of merit: histogram, scatter against each varied value, sensitivity bars."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written = []
    names = list(study.parameters)
    ok = table[table["status"] == "ok"]
    for fig_name in figures or study.figures:
        col = ok[fig_name].to_numpy(float)
        col = col[np.isfinite(col)]
        if len(col) == 0:
            continue
        scale, unit = (1e5, "bar") if UNITS[fig_name] == "Pa" else (1.0, UNITS[fig_name])
        panels = len(names) + 2
        cols = min(panels, 5)
        rows = -(-panels // cols)
        fig, grid = plt.subplots(rows, cols, figsize=(4 * cols, 3.6 * rows), squeeze=False)
        axes = [ax for row in grid for ax in row]
        for ax in axes[panels:]:
            ax.set_visible(False)
        axes = axes[:panels]
        axes[0].hist(col / scale, bins=40, color="tab:blue")
        axes[0].set_xlabel(f"{fig_name} [{unit}]")
        axes[0].set_ylabel("samples")
        for ax, k in zip(axes[1:], names):
            ax.scatter(ok[k], ok[fig_name] / scale, s=4, alpha=0.5)
            ax.set_xlabel(k)
            ax.set_ylabel(f"{fig_name} [{unit}]")
        sens = sensitivities(table, study, fig_name)
        axes[-1].barh(list(sens), list(sens.values()), color="tab:orange")
        axes[-1].set_xlabel("standardised regression coefficient")
        axes[-1].set_title("sensitivity")
        fig.suptitle(f"{study.title}: {len(col)} of {len(table)} samples", fontsize=10)
        fig.tight_layout()
        path = Path(out_dir) / f"{fig_name}.png"
        fig.savefig(path, dpi=110, metadata={"Software": None})
        plt.close(fig)
        written.append(path)
    return written
