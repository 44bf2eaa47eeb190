"""What the optional contact damping (`zetaPVlim`, `zetaMVlim`; docs/model.md) does to the
paper's three cases (`./run` does not call this; docs/performance.md, "Contact damping"): co-simulation
steps, wall time and the deviation of p2 from the paper's undamped model, and whether fmpy's
CVode completes the cases as Model Exchange with its default settings.

    .venv/bin/python python/contact_damping.py [--zetas 0.3,1] [--skip-me]
"""

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

import fmpy.sundials as sundials  # noqa: E402
from fmpy import simulate_fmu  # noqa: E402

from pvfmu import exchange  # noqa: E402
from pvfmu.experiment import simulate  # noqa: E402
from pvfmu.scenario import Scenario  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
CASES = ["fill-up", "circuit-defect", "pressure-limiting"]


def damped(zeta):
    return {"zetaPVlim": zeta, "zetaMVlim": zeta}


def co_simulation(fmu, scn, zeta, repeats=3):
    walls = []
    for _ in range(repeats):
        res, wall = simulate(fmu, scn, output_interval=1e-3, outputs=["p2", "xPV"],
                             start_values=damped(zeta))
        walls.append(wall)
    return res, float(np.median(walls))


def plain(fmu, zeta):
    """A newcomer's call: `simulate_fmu(fmu, fmi_type="ModelExchange")`, every setting fmpy's
    or the FMU's default (the defaults are the fill-up), the damping set."""
    original = sundials.CVodeSolver
    sundials.CVodeSolver = exchange._CountingSolver
    try:
        t0 = time.perf_counter()
        simulate_fmu(fmu, fmi_type="ModelExchange", start_values=damped(zeta))
        return time.perf_counter() - t0, dict(exchange._CountingSolver.totals or {})
    finally:
        sundials.CVodeSolver = original


def model_exchange(fmu, scn, zeta, rtol, interval):
    """(completes, CVode steps or the failure, wall s)."""
    t0 = time.perf_counter()
    try:
        if scn is None:
            wall, stats = plain(fmu, zeta)
        else:
            _, wall, stats = exchange.simulate(fmu, scn, scn.stop_time, rtol=rtol,
                                               output_interval=interval, outputs=["p2"],
                                               start_values=damped(zeta))
        return True, f"{stats['NumSteps']} steps", wall
    except Exception as e:  # fmpy raises a plain Exception for CVode's failures
        msg = str(e)
        at = msg[msg.find("At t ="):].split(",")[0] if "At t =" in msg else msg.splitlines()[0]
        return False, at[:80], time.perf_counter() - t0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--zetas", default="0.3,1")
    ap.add_argument("--skip-me", action="store_true")
    ap.add_argument("--fmu", default=str(ROOT / "target/fmu/ProtectionValve.fmu"))
    a = ap.parse_args()
    zetas = [float(z) for z in a.zetas.split(",")]
    print("co-simulation, default tolerance, 1 ms grid (median wall of 3):")
    print(f"{'case':<18} {'zeta':>5} {'steps':>7} {'wall s':>7} {'dev p2':>9}")
    for case in CASES:
        scn = Scenario.load(case)
        ref, wall = co_simulation(a.fmu, scn, 0.0)
        print(f"{case:<18} {0:>5} {int(ref['solverSteps'][-1]):>7} {wall:>7.3f} {'-':>9}", flush=True)
        for z in zetas:
            res, wall = co_simulation(a.fmu, scn, z)
            dev = np.abs(res["p2"] - ref["p2"]).max() / np.ptp(ref["p2"])
            print(f"{case:<18} {z:>5g} {int(res['solverSteps'][-1]):>7} {wall:>7.3f} {dev:>9.1e}",
                  flush=True)
    if a.skip_me:
        return
    print("model exchange, fmpy's CVode:")
    runs = [("circuit-defect", 1e-8), ("pressure-limiting", None), (None, None)]
    for case, rtol in runs:
        scn = Scenario.load(case) if case else None
        for z in [0.0] + zetas:
            ok, what, wall = model_exchange(a.fmu, scn, z, rtol, None)
            if scn is None:
                how = 'simulate_fmu(fmu, fmi_type="ModelExchange") (the fill-up, 20 s)'
            else:
                how = f"{case} ({scn.stop_time:g} s), rtol {rtol or 1e-6:g}, fmpy's output interval"
            print(f"{how}, zeta {z:g}: {'completes' if ok else 'fails'}, {what}, {wall:.1f} s",
                  flush=True)


if __name__ == "__main__":
    main()
