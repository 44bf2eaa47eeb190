"""What the multi-circuit valve costs, measured through the C API (fmpy) side by side in one
run, printed and never asserted:
- the single valve's fill-up (its defaults: the paper's case (58), the input chamber at 7.1
  bar filled at 10 g/s, opening at 7.2 bar, the outlet closed) against the four-element part
  doing the same on a gallery of the single valve's input chamber (every element the single
  valve's defaults), 20 s at 1 ms: the wall time and the solver's steps, and what one element
  costs against the single valve;
- the four-circuit system (systems/four-circuits, 150 s) under the project's Jacobi master
  and under libcosim at 10 ms and at 1 ms, as a mean real-time factor (the whole run's wall
  time), and the valve's worst single fmi2DoStep, the figure a real-time rig must allow for.
Wall times on a shared machine vary by 20-30 % between runs: compare within one run."""

import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))

from pvfmu import system  # noqa: E402
from pvfmu.libcosim import run as libcosim_run  # noqa: E402
from pvfmu.runner import Fmu, Log  # noqa: E402

FMU_DIR = ROOT / "target" / "fmu"


def run(path, starts, stop=20.0, h=1e-3, counter="solverSteps"):
    f = Fmu(path)
    s = f.slave("bench", Log())
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    for k, v in starts.items():
        f.set(s, k, v)
    s.exitInitializationMode()
    n = int(round(stop / h))
    t0 = time.perf_counter()
    for k in range(n):
        s.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
    wall = time.perf_counter() - t0
    steps = s.getInteger([f.vr[counter]])[0]
    s.terminate()
    s.freeInstance()
    f.close()
    return wall, steps


def single_and_multi():
    valve = run(FMU_DIR / "ProtectionValve.fmu", {})
    # the part with the single valve's input chamber as its gallery (V1 = 0.1 m3)
    four = run(FMU_DIR / "MultiCircuitValve.fmu", {"gallery.V1": 0.1})
    print("the paper's 20 s fill-up at 1 ms (20 000 points), through fmpy:")
    print(f"  ProtectionValve                 {valve[0]:7.2f} s wall, {valve[1]:6d} solver steps")
    print(f"  MultiCircuitValve, 4 elements   {four[0]:7.2f} s wall, {four[1]:6d} solver steps")
    print(f"  an element costs {four[0] / 4 / valve[0]:.2f} of the single valve's wall time "
          f"(the four together {four[0] / valve[0]:.2f}), at {four[1] / max(valve[1], 1):.2f} of its steps")


def worst_valve_step(ssp, h, stop):
    """The longest single fmi2DoStep of the multi-circuit valve in the system's run."""
    worst = [0.0]
    plain = system.FmuComponent.do_step

    def timed(self, t, step):
        t0 = time.perf_counter()
        plain(self, t, step)
        if self.slave.instanceName == "valve":
            worst[0] = max(worst[0], time.perf_counter() - t0)
    system.FmuComponent.do_step = timed
    try:
        system.simulate(ssp, h, stop=stop, record=[], every=1.0)
    finally:
        system.FmuComponent.do_step = plain
    return worst[0]


def four_circuits(stop=150.0):
    ssp = ROOT / "target" / "ssp" / "FourCircuits.ssp"
    print(f"the four-circuit system, {stop:g} s:")
    for h in (0.01, 0.001):
        worst = worst_valve_step(ssp, h, stop)
        t0 = time.perf_counter()
        system.simulate(ssp, h, stop=stop, record=[], every=1.0)
        ours = time.perf_counter() - t0
        print(f"  at {h * 1e3:g} ms: the valve's worst fmi2DoStep {worst * 1e3:.2f} ms "
              f"({worst / h:.2f} of the step it advances; what a real-time rig must allow)")
        theirs, _ = libcosim_run(ssp, [], stop, h)
        print(f"  at {h * 1e3:g} ms: the project's master {ours:6.2f} s ({stop / ours:5.1f}x real time on the mean), "
              f"libcosim {theirs:6.2f} s ({stop / theirs:5.1f}x)")


if __name__ == "__main__":
    single_and_multi()
    four_circuits()
