"""Scenario files (scenarios/*.json), the same format the Rust code reads."""

import json
import math
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SCENARIO_DIR = ROOT / "scenarios"
NAMES = ["fill-up", "circuit-defect", "pressure-limiting"]
INPUTS = ["sigmaC", "TC", "sigmaS", "TS", "Tenv", "penv", "pCircuit", "U"]
START = ["p1", "p2", "p3", "xPV", "vPV", "xMV", "vMV", "I"]
PHASE_EPS = 1e-9


class Signal:
    """A constant, or a periodic piecewise-constant table of [phase start, value] rows."""

    def __init__(self, spec):
        if isinstance(spec, (int, float)):
            self.period, self.steps = None, [(0.0, float(spec))]
        else:
            self.period = float(spec["period"])
            self.steps = [(float(a), float(b)) for a, b in spec["steps"]]

    def at(self, t):
        if self.period is None:
            return self.steps[0][1]
        phase = t - math.floor(t / self.period + PHASE_EPS) * self.period
        value = self.steps[0][1]
        for start, v in self.steps:
            if phase + PHASE_EPS * self.period >= start:
                value = v
        return value

    def switch_times(self, stop):
        out = []
        if self.period is None:
            return out
        k = 0
        while k * self.period <= stop:
            for start, _ in self.steps:
                t = k * self.period + start
                if 0.0 < t <= stop:
                    out.append(t)
            k += 1
        return out


class Scenario:
    def __init__(self, data):
        self.data = data
        self.name = data["name"]
        self.title = data["title"]
        self.stop_time = float(data["stop_time"])
        self.start = dict(data["start"])
        self.parameters = dict(data.get("parameters", {}))
        self.inputs = {k: Signal(v) for k, v in data["inputs"].items()}
        self.checks = data.get("checks", [])
        for k in self.start:
            if k not in START:
                raise ValueError(f"unknown start value {k!r}")
        for k in self.inputs:
            if k not in INPUTS:
                raise ValueError(f"unknown input {k!r}")

    @classmethod
    def load(cls, name_or_path):
        p = Path(name_or_path)
        if not p.suffix:
            p = SCENARIO_DIR / f"{name_or_path}.json"
        return cls(json.loads(p.read_text()))

    def inputs_at(self, t):
        return {k: s.at(t) for k, s in self.inputs.items()}

    def switch_times(self):
        ts = sorted({round(t, 12) for s in self.inputs.values() for t in s.switch_times(self.stop_time)})
        return ts

    def grid(self, step, refine=None):
        """Communication points: n*step, the input switching times, and, if `refine` =
        (t0, t1, h), a finer grid on [t0, t1]."""
        n = int(round(self.stop_time / step))
        pts = [k * step for k in range(n + 1)]
        extra = list(self.switch_times())
        if refine:
            t0, t1, h = refine
            m = int(round((t1 - t0) / h))
            extra += [t0 + k * h for k in range(m + 1)]
        for s in extra:
            pts.append(s)
        pts.sort()
        out = []
        for t in pts:
            if not out or t - out[-1] > 1e-9:
                out.append(t)
            elif abs(t - out[-1]) <= 1e-9 and t in extra:
                out[-1] = t
        if abs(out[-1] - self.stop_time) > 1e-9:
            out.append(self.stop_time)
        return out


def printed(expected, unit):
    """A printed figure in SI units and one unit of its last digit."""
    decimals = len(expected.split(".")[1]) if "." in expected else 0
    factor = {"bar": 1e5, "K": 1.0, "s": 1.0, "": 1.0}[unit]
    return float(expected) * factor, 10.0 ** (-decimals) * factor
