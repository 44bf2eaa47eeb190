"""Which fmpy call completes each of the paper's cases as Model Exchange (`./run` does not
call this; docs/exchange.md): fmpy's `simulate_fmu` gives its CVode at most 500
internal steps per output interval (`CVodeSetMaxNumSteps`), and the stroke limiters' ringing
needs far more at the default interval of (stop - start)/500. Prints, for each case and
output interval, whether the run completes, CVode's steps and the wall time.

    .venv/bin/python python/me_settings.py [CASE ...] [--rtol R] [--intervals a,b,...]
"""

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from pvfmu import exchange  # noqa: E402
from pvfmu.scenario import Scenario  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
CASES = ["fill-up", "circuit-defect", "pressure-limiting"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("cases", nargs="*", default=CASES)
    ap.add_argument("--rtol", type=float, default=1e-6)
    ap.add_argument("--intervals", default="default,1e-4")
    ap.add_argument("--fmu", default=str(ROOT / "target/fmu/ProtectionValve.fmu"))
    a = ap.parse_args()
    for case in a.cases:
        scn = Scenario.load(case)
        stop = scn.stop_time
        for iv in a.intervals.split(","):
            interval = stop / 500 if iv == "default" else float(iv)
            t0 = time.perf_counter()
            try:
                res, wall, stats = exchange.simulate(a.fmu, scn, stop, rtol=a.rtol,
                                                     output_interval=interval, outputs=["p2"])
                print(f"{case} ({stop} s), rtol {a.rtol:g}, output interval {iv}: completes, "
                      f"{stats['NumSteps']} CVode steps, {wall:.1f} s, p2(end) = {res['p2'][-1]:.1f} Pa",
                      flush=True)
            except Exception as e:  # fmpy raises a plain Exception for CVode's failures
                wall = time.perf_counter() - t0
                msg = str(e).splitlines()[0][:160]
                print(f"{case} ({stop} s), rtol {a.rtol:g}, output interval {iv}: FAILS after "
                      f"{wall:.1f} s: {msg}", flush=True)


if __name__ == "__main__":
    main()
