"""Why each failing sample of the PressureController's C2 study leaves C1's band: every sample
of results/studies/c2-controller/table.parquet that failed C1 run again with its own values on
a local Dask cluster, and classed by pvfmu.failures (the classes and their physics are in its
docstring and docs/control.md). Writes results/studies/c2-controller/classes.csv and prints
the count of each class. Measured, not asserted: tests/python/test_c2_classes.py checks that
samples of each class class again the same.

    .venv/bin/python python/c2_classes.py [--workers N] [--limit N]"""

import argparse
import csv
import os
import sys
import time
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))

from pvfmu.failures import CLASSES, classify_many, summary  # noqa: E402
from pvfmu.study import Study  # noqa: E402

STUDY = ROOT / "studies" / "c2-controller.json"
FOLDER = ROOT / "results" / "studies" / "c2-controller"
SSP = ROOT / "target" / "ssp" / "ReservoirLess.ssp"
FMU = ROOT / "target" / "fmu" / "ProtectionValve.fmu"
COLUMNS = ["id", "class", "reproduced", "t", "target", "p", "supply", "lead", "pulse",
           "pulse_supply", "pulse_from", "room", "need", "brought", "scale", "fitting"]


def failing(folder=FOLDER):
    t = pd.read_parquet(folder / "table.parquet")
    return t[(t["status"] == "ok") & (t["c1_held"] == 0.0)]


def run(rows, workers):
    from distributed import Client, LocalCluster

    os.environ["PYTHONPATH"] = os.pathsep.join(
        [str(ROOT / "python"), os.environ.get("PYTHONPATH", "")]).rstrip(os.pathsep)
    study = Study.load(STUDY)
    chunks = [rows[k::workers * 4] for k in range(workers * 4)]
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                      dashboard_address=":0") as cluster, Client(cluster) as client:
        futures = [client.submit(classify_many, c, study, str(SSP), str(FMU), pure=False)
                   for c in chunks if c]
        return sorted((x for f in futures for x in f.result()), key=lambda x: x["id"])


def write(classes, path):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, COLUMNS, extrasaction="ignore")
        w.writeheader()
        for x in classes:
            w.writerow({k: x.get(k, "") for k in COLUMNS})


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--workers", type=int, default=os.cpu_count())
    ap.add_argument("--limit", type=int, help="only the first N failing samples")
    args = ap.parse_args(argv)
    for p in (SSP, FMU):
        if not p.exists():
            sys.exit(f"{p} is missing: run ./run build")
    rows = [r for _, r in failing().iterrows()][:args.limit]
    t0 = time.perf_counter()
    classes = run(rows, args.workers)
    wall = time.perf_counter() - t0
    write(classes, FOLDER / "classes.csv")
    counts = summary(classes)
    total = len(pd.read_parquet(FOLDER / "table.parquet"))
    print(f"{counts['failing']} of {total} samples fail C1 ({counts['failing'] / total:.1%}); "
          f"{sum(not x['reproduced'] for x in classes)} not reproduced; {wall:.0f} s on {args.workers} workers")
    for c in CLASSES:
        print(f"  {c}: {counts[c]} ({counts[c] / total:.1%} of all samples)")
    print(f"wrote {FOLDER / 'classes.csv'}")


if __name__ == "__main__":
    main()
