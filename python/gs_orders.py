"""Print how far the shipped system run by a Gauss-Seidel master at 10 ms is from the Jacobi
run at 1 ms, for each of the 24 orders of its four components (measured, not asserted: the
tests assert the `.ssd`'s order and its reverse). Usage, after `./run build`:
`.venv/bin/python python/gs_orders.py [SSP]`."""

import itertools
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from pvfmu import system  # noqa: E402

COMPARED = ["circuit.pReservoir", "valve.p1"]


def main():
    ssp = sys.argv[1] if len(sys.argv) > 1 else "target/ssp/PressureLimiting.ssp"
    _, ref, _ = system.simulate(ssp, 0.001, record=COMPARED, every=0.01)
    names = list(system.load(ssp).components)
    print("order (Gauss-Seidel, 10 ms) | cyclic order of valve, circuit, limiter | "
          "circuit pressure, largest | median | p1, largest  (mbar, against Jacobi at 1 ms)")
    for order in itertools.permutations(names):
        _, run, _ = system.simulate(ssp, 0.01, record=COMPARED, every=0.01, master="gauss-seidel",
                                    order=order)
        d = {k: np.abs(run[k] - ref[k]) / 100 for k in COMPARED}
        loop = [n for n in order if n in ("valve", "circuit", "limiter")]
        while loop[0] != "valve":
            loop = loop[1:] + loop[:1]
        print(f"{', '.join(order):40s} | {' -> '.join(loop):30s} | {d[COMPARED[0]].max():6.1f} | "
              f"{np.median(d[COMPARED[0]]):5.1f} | {d[COMPARED[1]].max():6.1f}", flush=True)


if __name__ == "__main__":
    main()
