"""The work-precision diagram of `cargo bench --bench precision` (results/work-precision.csv
-> results/work-precision.png): per paper case, the cost of a run through the FMU's C API
against the error of p2 (relative to its range) and of xPV (relative to xPVmax), one point
per rtol from 1e-3 to 1e-9; hollow points lost located events of the tight run."""

import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def main():
    src = ROOT / "results" / "work-precision.csv"
    rows = list(csv.DictReader(src.open()))
    names = list(dict.fromkeys(r["scenario"] for r in rows))
    fig, axes = plt.subplots(2, len(names), figsize=(4.2 * len(names), 7), squeeze=False)
    for j, name in enumerate(names):
        rs = [r for r in rows if r["scenario"] == name]
        for i, (key, label) in enumerate([("dev_p2", "p2 error / range"), ("dev_xpv", "xPV error / xPVmax")]):
            ax = axes[i][j]
            err = [float(r[key]) for r in rs]
            cost = [float(r["rhs"]) for r in rs]
            ax.loglog(err, cost, "-", color="tab:blue", lw=1)
            for r, e, c in zip(rs, err, cost):
                full = r["events"] == r["events_tight"]
                ax.plot(e, c, "o", color="tab:blue", mfc="tab:blue" if full else "white")
                ax.annotate(f"{float(r['rtol']):.0e}", (e, c), textcoords="offset points",
                            xytext=(4, 3), fontsize=7)
            if key == "dev_p2":
                ax.axvline(1e-5, color="0.6", ls=":", lw=1)
            ax.set_xlabel(label)
            ax.set_ylabel("right-hand sides")
            ax.set_title(name, fontsize=10)
            ax.grid(True, which="both", alpha=0.3)
    fig.suptitle("Work against precision through fmi2DoStep (1 ms step); labels: rtol; "
                 "hollow: located events lost", fontsize=10)
    fig.tight_layout()
    out = ROOT / "results" / "work-precision.png"
    fig.savefig(out, dpi=110, metadata={"Software": None})
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
