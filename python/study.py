"""Parameter studies of the ProtectionValve FMU on Dask (see pvfmu/study.py).

    ./run study STUDY.json [--scheduler ADDRESS] [--workers N] [--out DIR] [--samples N]
                           [--fresh-instances] [--compare-reuse N]

Runs on a local Dask cluster (one worker process per core) unless --scheduler gives the
address of a running one (its workers need fmpy and numpy; the FMU and the pvfmu package are
sent to them). Writes DIR/table.parquet (one row per sample: the varied values, the figures
of merit, status and error) and a figure per figure of merit; a re-run skips the samples
already in the table. DIR defaults to results/studies/NAME.
"""

import argparse
import math
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))

from pvfmu.study import Study, StudyError, plot, run_study, static_opening_pressure  # noqa: E402

FMU = ROOT / "target" / "fmu" / "ProtectionValve.fmu"


def compare_reuse(study, n):
    """Samples on one instance reused with fmi2Reset against a new instance per sample."""
    import hashlib

    from pvfmu.study import run_sample

    blob = FMU.read_bytes()
    digest = hashlib.sha256(blob).hexdigest()
    draws = study.draws()[:n]
    exp = study.experiment()
    run_sample(blob, digest, exp, draws[0])  # load the FMU once, as a worker does
    out = {}
    for label, fresh in [("reused with fmi2Reset", False), ("new instance per sample", True)]:
        t0 = time.perf_counter()
        rows = [run_sample(blob, digest, exp, s, fresh) for s in draws]
        out[label] = (time.perf_counter() - t0) / n, rows
    (a, ra), (b, rb) = out.values()
    same = all(x.get(k) == y.get(k) or (math.isnan(x[k]) and math.isnan(y[k]))
               for x, y in zip(ra, rb) for k in study.figures)
    print(f"per sample: {a * 1e3:.2f} ms reused with fmi2Reset, {b * 1e3:.2f} ms with a new "
          f"instance ({(b - a) * 1e3:.2f} ms more); results identical: {same}")


def summarise_c1(table, study):
    """The share of samples that meet C1, and the standardised regression coefficients of the
    figures of merit on the varied values."""
    from pvfmu.study import sensitivities

    ok = table[table["status"] == "ok"]
    held = int((ok["c1_held"] == 1.0).sum())
    target = (f"each sample's {study.target_parameter}" if getattr(study, "target_parameter", None)
              else f"{study.target / 1e5:g} bar")
    print(f"  C1 (the circuit pressure within {study.c1_tolerance / 1e5 * 1e3:.0f} mbar of "
          f"{target} once reached) held in {held} of {len(ok)} samples that ran "
          f"({held / max(len(ok), 1):.1%}); {len(table) - len(ok)} samples failed")
    names = list(study.parameters)
    print("  standardised regression coefficients:")
    print("  | figure | " + " | ".join(names) + " |")
    print("  " + "|---" * (len(names) + 1) + "|")
    for fig in study.figures:
        src = sensitivities(table, study, fig)
        if src:
            print(f"  | {fig} | " + " | ".join(f"{src[k]:+.2f}" for k in names) + " |")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("study")
    ap.add_argument("--scheduler", help="address of a running Dask scheduler (default: a local cluster)")
    ap.add_argument("--workers", type=int, help="local worker processes (default: one per core)")
    ap.add_argument("--out", help="output folder (default results/studies/NAME)")
    ap.add_argument("--samples", type=int, help="override the study's sample count")
    ap.add_argument("--fresh-instances", action="store_true",
                    help="instantiate the FMU anew for every sample instead of fmi2Reset")
    ap.add_argument("--compare-reuse", type=int, metavar="N",
                    help="only measure N samples with a reused against a new instance")
    a = ap.parse_args(argv)
    try:
        study = Study.load(a.study)
    except (StudyError, OSError, ValueError) as e:
        print(f"study: {e}", file=sys.stderr)
        return 2
    if a.samples:
        study.samples = a.samples
    target = ROOT / study.system if study.system else FMU
    if not target.exists():
        print(f"study: {target} is missing; run ./run build", file=sys.stderr)
        return 2
    if a.compare_reuse and study.system:
        print("study: --compare-reuse measures the valve FMU's instances, not a system's", file=sys.stderr)
        return 2
    if a.compare_reuse:
        compare_reuse(study, a.compare_reuse)
        return 0
    out = Path(a.out) if a.out else ROOT / "results" / "studies" / study.name
    table, stats = run_study(study, target, out, scheduler=a.scheduler, workers=a.workers,
                             fresh=a.fresh_instances)
    print(f"{study.name}: {stats['samples']} samples, {stats['skipped']} already done, "
          f"{stats['run']} run now")
    if stats["run"] and study.system:
        print(f"  {stats['wall_seconds']:.1f} s on {stats['cores']} cores: "
              f"{stats['seconds_per_run']:.2f} s per run of the system in a worker")
    elif stats["run"]:
        fmu_ms = stats["fmu_seconds_per_run"] * 1e3
        run_ms = stats["seconds_per_run"] * 1e3
        print(f"  {stats['wall_seconds']:.1f} s on {stats['cores']} cores: "
              f"{stats['runs_per_second_per_core']:.1f} runs per second per core; "
              f"per run {run_ms:.1f} ms in the worker, of which {fmu_ms:.1f} ms inside fmi2DoStep "
              f"(overhead {run_ms - fmu_ms:.1f} ms, {(run_ms - fmu_ms) / fmu_ms:.1f}x the FMU's own time)")
    bad = table[table["status"] != "ok"]
    for _, r in bad.head(5).iterrows():
        print(f"  sample {int(r['id'])}: {r['status']}: {r['error']}")
    if len(bad):
        print(f"  {len(bad)} failed samples are in the table with their error")
    if "opening_pressure" in study.figures and {"cPV", "x0PV", "d1", "d2"} & set(study.parameters):
        from pvfmu.runner import Fmu

        md = Fmu(FMU).md
        defaults = {v.name: float(v.start) for v in md.modelVariables
                    if v.causality == "parameter" and v.type != "Boolean"}
        ok = table[table["status"] == "ok"]
        rel = []
        for _, r in ok.iterrows():
            p = {**defaults, **{k: r[k] for k in study.parameters if k in defaults}}
            rel.append(abs(r["opening_pressure"] / static_opening_pressure(p) - 1))
        if rel:
            print(f"  opening pressure against MODEL.md's static formula: largest difference "
                  f"{max(rel) * 100:.3f} %, mean {sum(rel) / len(rel) * 100:.3f} %")
    if study.system:
        summarise_c1(table, study)
    for p in plot(table, study, out):
        print(f"  wrote {p}")
    print(f"  wrote {out / 'table.parquet'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
