"""Reference results that travel with the FMU (extra/, FMI 2.0.2+): per experiment the FMI
cross-check files ProtectionValve_ref.csv, _in.csv and _ref.opt, at most 1000 rows."""

from pathlib import Path

import numpy as np

from .experiment import input_table, simulate

ROOT = Path(__file__).resolve().parents[2]
REFERENCE_DIR = ROOT / "extra" / "io.github.protectionvalve.reference"
REF_OUTPUTS = ["p1", "p2", "p3", "xPV", "xMV", "I", "T1", "T2", "T3"]
MAX_ROWS = 1000
STEP = 1e-3


def resample(res):
    """Every k-th row of the 1 ms result, so that at most MAX_ROWS remain (the last row kept)."""
    n = len(res)
    k = max(1, -(-(n - 1) // (MAX_ROWS - 1)))
    idx = list(range(0, n, k))
    if idx[-1] != n - 1:
        idx.append(n - 1)
    return res[idx]


def write_csv(path, arr):
    names = arr.dtype.names
    with open(path, "w") as f:
        f.write(",".join(f'"{n}"' for n in names) + "\n")
        for row in arr:
            f.write(",".join(repr(float(v)) for v in row) + "\n")


def read_csv(path):
    return np.genfromtxt(path, delimiter=",", names=True, deletechars="", dtype=np.float64)


def write_reference(fmu_path, scn):
    d = REFERENCE_DIR / scn.name
    d.mkdir(parents=True, exist_ok=True)
    res, _ = simulate(fmu_path, scn, output_interval=STEP, outputs=REF_OUTPUTS)
    ref = resample(res[["time"] + REF_OUTPUTS])
    write_csv(d / "ProtectionValve_ref.csv", ref)
    write_csv(d / "ProtectionValve_in.csv", input_table(scn))
    (d / "ProtectionValve_ref.opt").write_text(
        f"StartTime, 0.0\nStopTime, {scn.stop_time}\nStepSize, {STEP}\nRelTol, 1e-06\n"
    )
    return d


def read_options(path):
    opts = {}
    for line in Path(path).read_text().splitlines():
        if "," in line:
            k, v = line.split(",", 1)
            opts[k.strip()] = float(v)
    return opts



