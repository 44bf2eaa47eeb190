"""Where the PressureController's C2 study (studies/c2-controller.json; its table in
results/studies/c2-controller/) holds C1 and where it does not: the share of samples holding
it in bands of the supply's lead over the target (at the governor's cut-out and cut-in), of
the consumer's valve and of the target. Printed, measured, not asserted (docs/control.md).

    .venv/bin/python python/c2_breakdown.py [results/studies/c2-controller]"""

import sys
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[1]


def bands(table, values, edges, label, scale=1e5, unit="bar"):
    held = table["c1_held"] == 1.0
    for lo, hi in zip(edges, edges[1:]):
        m = (values >= lo) & (values < hi)
        if m.any():
            print(f"  {label} {lo / scale:g}-{hi / scale:g} {unit}: {m.sum()} samples, C1 held in {held[m].mean():.0%}")


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    folder = Path(argv[0]) if argv else ROOT / "results" / "studies" / "c2-controller"
    t = pd.read_parquet(folder / "table.parquet")
    t = t[t["status"] == "ok"]
    held = t["c1_held"] == 1.0
    print(f"{len(t)} samples ran; C1 held in {held.sum()} ({held.mean():.1%})")
    bands(t, t["compressor.pCutOut"] - t["control.target"], [0, 2e5, 3e5, 4e5, 6e5], "cut-out above the target")
    bands(t, t["compressor.pCutIn"] - t["control.target"], [-2e5, 0, 0.5e5, 1e5, 2e5], "cut-in above the target")
    bands(t, t["consumer.dBrakeValve"], [0.57e-3, 0.75e-3, 0.95e-3, 1.14e-3], "consumer's valve", 1e-3, "mm")
    bands(t, t["control.target"], [7.5e5, 8.0e5, 8.5e5, 9.0e5, 9.51e5], "target")
    shift = t["control.deadTimeShift"].abs()
    bands(t, shift, [0, 1e-3, 2e-3, 4e-3, 0.0121], "|learnt dead-time shift|", 1e-3, "ms")


if __name__ == "__main__":
    main()
