"""What one release of the magnet valve admits into a circuit without a reservoir (1.5 L), for
every release length on the 10 ms grid and supply pressures of 9 to 12.5 bar, and how the
admitted pressure moves with the magnet valve's and the piston spring's parameters (+-10 %):
printed, and written to results/control/ (CSV and figure). A study of the model, measured,
not asserted here (tests/python/test_release.py asserts its shape). `./run bench` runs it.
With `--table` it rewrites instead the table of what one release admits that the
PressureController is built with (fmus/controller/release-table.csv; a test checks it against
the model).

    .venv/bin/python python/release_study.py [--fmu target/fmu/ProtectionValve.fmu] [--table]"""

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))

from pvfmu import release as rl  # noqa: E402
from pvfmu.runner import Fmu  # noqa: E402

SUPPLIES = [9e5 + 0.25e5 * k for k in range(15)]
LENGTHS = [0.01 * k for k in range(1, 9)]
SENSITIVITY = ["cMV", "x0MV", "RMC1", "kMV", "cPV", "x0PV", "kPV"]
NOMINAL_SUPPLY = 11.5e5
TABLE = ROOT / "fmus" / "controller" / "release-table.csv"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", default=str(ROOT / "target" / "fmu" / "ProtectionValve.fmu"))
    ap.add_argument("--out", default=str(ROOT / "results" / "control"))
    ap.add_argument("--table", action="store_true",
                    help=f"rewrite the PressureController's table ({TABLE.relative_to(ROOT)}) instead")
    args = ap.parse_args(argv)
    if args.table:
        rl.write_controller_table(rl.controller_table(args.fmu), TABLE)
        print(f"wrote {TABLE}")
        return
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    runs = rl.table(args.fmu, SUPPLIES, LENGTHS)
    print("pressure admitted by one release into 1.5 L at 8.0 bar, bar (rows: release length)")
    print("  ms | " + " ".join(f"{s / 1e5:6.2f}" for s in SUPPLIES))
    for row in runs:
        print(f"{row[0].length * 1e3:4.0f} | " + " ".join(f"{r.increment / 1e5:6.3f}" for r in row))
    finest = rl.finest_steps(runs)
    print("the finest step a 10 ms grid offers (bar @ ms): "
          + " ".join(f"{a / 1e5:.3f}@{b * 1e3:.0f}" for a, b in finest))
    lines = ["supply_Pa,length_s,increment_Pa,lift_delay_s,open_s"]
    lines += [f"{r.supply:.6g},{r.length:.3f},{r.increment:.6g},{r.lift_delay:.4g},{r.open_time:.4g}"
              for row in runs for r in row]
    (out / "release-increments.csv").write_text("\n".join(lines) + "\n")
    fmu = Fmu(args.fmu)
    sens = ["parameter,change,length_s,increment_Pa,lift_delay_s"]
    try:
        defaults = {k: float(fmu.vars[k].start) for k in SENSITIVITY}
        for length in (0.04, 0.05):
            nominal = rl.release(fmu, NOMINAL_SUPPLY, length)
            print(f"{length * 1e3:.0f} ms at {NOMINAL_SUPPLY / 1e5:.1f} bar: {nominal.increment / 1e5:.3f} bar, "
                  f"the piston lifts {nominal.lift_delay * 1e3:.0f} ms after U drops")
            for k, v in defaults.items():
                row = []
                for change in (-0.1, 0.1):
                    r = rl.release(fmu, NOMINAL_SUPPLY, length, params={k: v * (1 + change)})
                    row.append(f"{change:+.0%}: {r.increment / 1e5:.3f} bar")
                    sens.append(f"{k},{change},{length},{r.increment:.6g},{r.lift_delay:.4g}")
                print(f"   {k:5s} " + ", ".join(row))
    finally:
        fmu.close()
    (out / "release-sensitivity.csv").write_text("\n".join(sens) + "\n")
    plot(runs, out / "release-increments.png")
    print(f"wrote {out}/release-increments.csv, release-sensitivity.csv and release-increments.png")


def plot(runs, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 4.5))
    for row in runs:
        if max(r.increment for r in row) < 1e3:
            continue
        ax.plot([r.supply / 1e5 for r in row], [r.increment / 1e5 for r in row], "o-", ms=3,
                label=f"{row[0].length * 1e3:.0f} ms")
    ax.axhline(1.0, color="k", ls="--", lw=0.8, label="C1's band (1 bar)")
    ax.set_xlabel("supply pressure [bar]")
    ax.set_ylabel("pressure admitted by one release [bar]")
    ax.set_title("One release of the magnet valve into 1.5 L at 8 bar (10-30 ms admit nothing)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110, metadata={"Software": None})
    plt.close(fig)


if __name__ == "__main__":
    main()
