"""The worst-step bench of the real-time setting (`./run bench`; docs/real-time.md).

Over the paper's three cases (the valve alone) and the shipped coupled system
(systems/pressure-limiting: compressor, valve, circuit, limiter, the project's Jacobi master),
each at a 1 ms and a 0.5 ms communication step, with `realTime` off and on (in the valve and
the circuit, the FMUs with an internal solver): every `fmi2DoStep` of every FMU is timed (the
thread's CPU time) and, for the valve, its solver attempts counted (`solverSteps +
solverRejected` around the call). The most expensive call of each FMU (the valve's by attempts,
then CPU time; the others' by CPU time) is taken again from the FMU state saved just before it:
five times in this process for the median CPU time, and once in a fresh process under
valgrind's callgrind, which counts that one call's instructions (python/replay_step.py). The
shipped binaries are linked by zig, whose libraries callgrind reads no symbols of: the replay
loads the cargo build of the same crate for the same target (`target/release/lib<crate>.so`)
and counts inside the shell's `do_step_checked`, which `fmi2DoStep` is (the linker folds the
export into it). Printed: the instructions and CPU time of that call, and the attempts per
call (largest, 99.9th percentile, median)."""

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))

from pvfmu import system  # noqa: E402
from pvfmu.runner import Fmu, Log  # noqa: E402
from pvfmu.scenario import Scenario  # noqa: E402

FMU_DIR = ROOT / "target" / "fmu"
CASES = ["fill-up", "pressure-limiting", "circuit-defect"]
STEPS = [1e-3, 5e-4]
WITH_SOLVER = {"ProtectionValve", "BrakeCircuit"}
# each FMU's crate: its cargo build, with symbols
LIBRARY = {"ProtectionValve": "protection_valve", "BrakeCircuit": "brake_circuit",
           "Compressor": "air_compressor", "PressureLimiter": "pressure_limiter"}
# the bound the issue sets for one call with the setting on
BOUND = 250_000


class Watched:
    """An FMU of a run, each doStep timed, its solver attempts counted where it reports them,
    and the FMU state before the most expensive call kept (the interface of the master's
    components, pvfmu.system.FmuComponent)."""

    def __init__(self, name, path, real_time):
        self.component = system.FmuComponent(name, path)
        self.fmu, self.slave = self.component.fmu, self.component.slave
        self.name, self.path, self.real_time = name, Path(path), real_time
        self.model = self.fmu.md.modelName
        vr = self.fmu.vr
        self.counters = [vr["solverSteps"], vr["solverRejected"]] if "solverSteps" in vr else None
        self.cpu, self.attempts = [], []
        self.worst, self.worst_key = None, None  # (state, t, h), (attempts, cpu)

    def setup(self, starts):
        if self.model in WITH_SOLVER:
            starts = {**starts, "realTime": 1.0 if self.real_time else 0.0}
        self.component.setup(starts)

    def get(self, var):
        return self.component.get(var)

    def set(self, var, value):
        self.component.set(var, value)

    def rate(self, var):
        return self.component.rate(var)

    def do_step(self, t, h):
        s = self.slave
        state = s.getFMUstate()
        before = sum(s.getInteger(self.counters)) if self.counters else 0
        c0 = time.thread_time_ns()
        s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        cpu = time.thread_time_ns() - c0
        attempts = sum(s.getInteger(self.counters)) - before if self.counters else 0
        self.cpu.append(cpu)
        self.attempts.append(attempts)
        key = (attempts, cpu)
        if self.worst_key is None or key > self.worst_key:
            if self.worst is not None:
                s.freeFMUstate(self.worst[0])
            self.worst, self.worst_key = (state, t, h), key
        else:
            s.freeFMUstate(state)

    def final(self):
        return self.component.final()

    def measure(self, workdir):
        """The worst call again: its median CPU time over 5 repetitions here, and its
        instructions under callgrind in a fresh process."""
        s = self.slave
        state, t, h = self.worst
        times = []
        for _ in range(5):
            s.setFMUstate(state)
            c0 = time.thread_time_ns()
            s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            times.append(time.thread_time_ns() - c0)
        blob = workdir / f"{self.name}-{len(list(workdir.iterdir()))}.state"
        blob.write_bytes(bytes(s.serializeFMUstate(state)))
        s.freeFMUstate(state)
        self.worst = None
        library = ROOT / "target" / "release" / f"lib{LIBRARY[self.model]}.so"
        # the build's FMU of the same model: an SSP's extraction is gone after its run
        fmu = FMU_DIR / f"{self.model}.fmu"
        return count_instructions(fmu, blob, t, h, library), float(np.median(times))

    def close(self):
        """The master's close at the end of its run: the instance stays, for `measure`."""

    def dispose(self):
        if self.worst is not None:
            self.slave.freeFMUstate(self.worst[0])
            self.worst = None
        self.component.close()


def count_instructions(fmu_path, blob, t, h, library):
    """The instructions of one fmi2DoStep from the saved state, in a fresh process under
    callgrind; None without valgrind."""
    cmd = ["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null",
           "--toggle-collect=fmi_shell::fmi2::exports::do_step_checked*", sys.executable,
           str(ROOT / "python" / "replay_step.py"), str(fmu_path), str(blob), repr(t), repr(h), str(library)]
    try:
        out = subprocess.run(cmd, capture_output=True, text=True, check=True)
    except (OSError, subprocess.CalledProcessError) as e:
        print(f"  callgrind failed: {getattr(e, 'stderr', e)}", file=sys.stderr)
        return None
    for line in out.stderr.splitlines():
        if "Collected :" in line:
            return int(line.rsplit(":", 1)[1].strip().replace(",", ""))
    return None


def run_case(name, step, real_time):
    """A paper case with the valve alone: its one Watched FMU."""
    scn = Scenario.load(name)
    w = Watched(f"{name}-{step}-{real_time}", FMU_DIR / "ProtectionValve.fmu", real_time)
    try:
        w.setup({**scn.parameters, **scn.start, **scn.inputs_at(0.0)})
        n = int(round(scn.stop_time / step))
        for k in range(n):
            t = k * step
            for var, value in scn.inputs_at(t).items():
                w.set(var, value)
            w.do_step(t, step)
    except BaseException:
        w.dispose()
        raise
    return {"valve": w}


def run_system(ssp, step, real_time):
    """The coupled system under the project's Jacobi master: a Watched FMU per component."""
    loaded = system.load(ssp)
    parts = {name: Watched(name, path, real_time) for name, path in loaded.components.items()}
    try:
        system.simulate(ssp, step, record=(), every=1.0, components=parts)
    except BaseException:
        for p in parts.values():
            p.dispose()
        raise
    finally:
        loaded.close()
    return parts


def report(label, parts, workdir, rows):
    for comp, w in parts.items():
        a = np.array(w.attempts)
        instructions, cpu = w.measure(workdir)
        attempts = (f"attempts per call: largest {a.max()}, 99.9th percentile {np.percentile(a, 99.9):g}, "
                    f"median {np.median(a):g}") if w.counters else "no solver counters"
        line = (f"{label}, {comp}: worst call {instructions if instructions is not None else '?':>10} "
                f"instructions, {cpu / 1e3:8.1f} us CPU (median of 5); {attempts}")
        print(line, flush=True)
        rows.append((label, comp, instructions, cpu, int(a.max()), w.model))
        w.dispose()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="the pressure-limiting case at 1 ms only")
    args = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        workdir = Path(tmp)
        ssp = system.pack(system.SYSTEMS / "pressure-limiting" / "SystemStructure.ssd",
                          [FMU_DIR / f"{n}.fmu" for n in system.FMU_NAMES], workdir / "PressureLimiting.ssp")
        states = workdir / "states"
        states.mkdir()
        cases = ["pressure-limiting"] if args.quick else CASES
        for step in ([1e-3] if args.quick else STEPS):
            for real_time in (False, True):
                setting = "on" if real_time else "off"
                for name in cases:
                    report(f"{name}, {step * 1e3:g} ms, realTime {setting}", run_case(name, step, real_time),
                           states, rows)
                if not args.quick:
                    report(f"coupled system, {step * 1e3:g} ms, realTime {setting}",
                           run_system(ssp, step, real_time), states, rows)
    over = [r for r in rows if "realTime on" in r[0] and r[5] in WITH_SOLVER and (r[2] is None or r[2] > BOUND)]
    print(f"with realTime on, the worst call of every FMU with a solver within {BOUND} instructions: "
          f"{'yes' if not over else 'no: ' + '; '.join(f'{r[0]} {r[1]}' for r in over)}")


if __name__ == "__main__":
    main()
