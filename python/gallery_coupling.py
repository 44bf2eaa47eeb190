"""Print why the four-circuit system's gallery parts from the 1 ms reference at 10 ms, where
its reservoirs do not (measured, not asserted: tests/python/test_four_circuits.py asserts the
reservoirs). Three comparisons against the project's Jacobi master at 1 ms, at every 10 ms
point, each split into the phases before, during and after the all-shut phase:
- a reference at 0.5 ms (is the reference converged?);
- the Jacobi master at 10 ms;
- the same with the limiters replaced by the 1 ms run's own decisions (their `U`, replayed),
  so that only the governor, which judges the gallery at the communication points, decides
  anew, with the governor's switching instants of both runs.
Usage, after `./run build`: `.venv/bin/python python/gallery_coupling.py [SSP]` (about 3 min)."""

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from pvfmu import system  # noqa: E402

LIMITERS = [f"limiter{i}" for i in range(1, 5)]
COMPARED = ["valve.gallery.p1", "circuit1.pReservoir", "circuit2.pReservoir", "circuit3.pReservoir"]
RECORD = COMPARED + ["compressor.unloaded"] + [f"{name}.U" for name in LIMITERS]
PHASES = ((0.0, 85.0), (85.0, 100.5), (100.5, 150.01))
FINE = 0.001


class Replayed:
    """A limiter that hands on the decisions a recorded run made (its `U` at every point of
    the recording's step); the interface of the master's components."""

    def __init__(self, u):
        self.u = u

    def setup(self, starts):
        self.k = 0

    def set(self, var, value):
        pass

    def get(self, var):
        return self.u[self.k]

    def do_step(self, t, h):
        self.k = int(round((t + h) / FINE))

    def final(self):
        return {}

    def close(self):
        pass


def report(label, t, run, ref, every):
    for key in COMPARED:
        d = np.abs(run[key] - ref[key][::every]) / 100
        phases = ", ".join(f"{a:g}-{b:.0f} s {d[(t >= a) & (t < b)].max():.0f}" for a, b in PHASES)
        print(f"{label:<48} {key:<20} {d.max():5.0f} mbar at {t[int(np.argmax(d))]:7.2f} s ({phases})")


def switches(t, unloaded):
    return " ".join(f"{x:.3f}" for x in t[1:][np.diff(unloaded) != 0])


def main():
    ssp = sys.argv[1] if len(sys.argv) > 1 else "target/ssp/FourCircuits.ssp"
    t_fine, ref, _ = system.simulate(ssp, FINE, record=RECORD, every=FINE)
    every = int(round(0.01 / FINE))
    t, half, _ = system.simulate(ssp, FINE / 2, record=COMPARED, every=0.01)
    report("the reference at 0.5 ms", t, half, ref, every)
    t, coarse, _ = system.simulate(ssp, 0.01, record=RECORD, every=0.01)
    report("Jacobi at 10 ms", t, coarse, ref, every)
    replayed = {name: Replayed(ref[f"{name}.U"]) for name in LIMITERS}
    t, fixed, _ = system.simulate(ssp, 0.01, record=RECORD, every=0.01, components=replayed)
    report("Jacobi at 10 ms, the limiters' decisions of 1 ms", t, fixed, ref, every)
    print(f"the governor switches at 1 ms: {switches(t_fine, ref['compressor.unloaded'])} s")
    print(f"at 10 ms, the limiters' decisions of the 1 ms run: {switches(t, fixed['compressor.unloaded'])} s")


if __name__ == "__main__":
    main()
