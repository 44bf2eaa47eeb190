"""Run the FMU as a co-simulation master would, with fmpy's FMU2Slave, or its FMU3Slave for
an FMI 3.0 FMU (behind the same calls, so that one runner drives both standards)."""

import ctypes
import shutil
import tempfile
import threading

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.logging import addLoggerProxy

from .scenario import INPUTS, START, printed

_libc = ctypes.CDLL(None)
_libc.calloc.restype = ctypes.c_void_p
_libc.calloc.argtypes = [ctypes.c_size_t, ctypes.c_size_t]
_libc.free.argtypes = [ctypes.c_void_p]


class _Router:
    """fmpy's native logger proxy keeps ONE process-wide target (a static in its logging
    library): every proxied callback struct ends up calling the last Python logger registered.
    So register one logger, once, for the life of the process, and route messages to the
    collector of the instance that sent them."""

    def __init__(self):
        self.targets = {}
        self.callbacks = fmi2CallbackFunctions()
        self._logger = fmi2CallbackLoggerTYPE(self._log)
        self._alloc = fmi2CallbackAllocateMemoryTYPE(lambda n, s: _libc.calloc(n, s))
        self._free = fmi2CallbackFreeMemoryTYPE(lambda p: _libc.free(p))
        self.callbacks.logger = self._logger
        self.callbacks.allocateMemory = self._alloc
        self.callbacks.freeMemory = self._free
        addLoggerProxy(ctypes.byref(self.callbacks))

    def _log(self, env, name, status, category, message):
        n = name.decode() if name else ""
        entry = (n, int(status), category.decode() if category else "", message.decode())
        target = self.targets.get(n)
        if target is not None:
            target.messages.append(entry)
        else:
            print(f"[{entry[1]}] {entry[2]}: {entry[3]}")


_ROUTER = None


def _router():
    global _ROUTER
    if _ROUTER is None:
        _ROUTER = _Router()
    return _ROUTER


class Log:
    """Collects the log messages of the instance it is attached to (by instance name)."""

    def __init__(self):
        self.messages = []
        self.callbacks = _router().callbacks

    def attach(self, name):
        _router().targets[name] = self

    def text(self):
        return "\n".join(f"[{s}] {c}: {m}" for _, s, c, m in self.messages)


# Every fmi2Warning returned to an instance made by Fmu.slave: (instance name, function).
# fmpy raises on Discard and worse and lets a Warning pass without a trace, so the tests read
# this list (tests/python/conftest.py fails a test that got one it did not declare).
WARNINGS = []

# fmpy loads an FMU's library with the working directory changed to the library's folder and
# changed back after: the process's one working directory, so two threads loading at once can
# leave it in a library's folder (where every relative path then fails, and which is deleted
# with the FMU's extraction). Loads go one at a time.
LOAD_LOCK = threading.Lock()


class FMU2RecordingSlave(FMU2Slave):
    """fmpy's FMU2Slave, recording the fmi2Warning statuses it otherwise hides (the name must
    start with FMU2: fmpy picks the function prefix by the class name)."""

    def _call(self, fname, *args):
        res = super()._call(fname, *args)
        if res == 1 and self._functions[fname].restype == ctypes.c_int:
            WARNINGS.append((self.instanceName, fname))
        return res


class Fmi3Slave:
    """An FMI 3.0 co-simulation instance (fmpy's FMU3Slave) behind FMU2Slave's calls: the
    experiment set up by `setupExperiment` goes to `fmi3EnterInitializationMode`, Reals are
    Float64s, Integers Int32s. Its log messages go to `log` (FMI 3.0's callback is the
    instance's own, with no process-wide proxy to route through)."""

    def __init__(self, fmu, name, log, logging_on=False):
        from fmpy.fmi3 import FMU3Slave

        self.instanceName = name
        self.log = log
        with LOAD_LOCK:
            self._s = FMU3Slave(guid=fmu.md.guid, unzipDirectory=fmu.dir,
                                modelIdentifier=fmu.md.coSimulation.modelIdentifier,
                                instanceName=name)

        def message(env, status, category, text):
            log.messages.append((name, int(status), category.decode() if category else "",
                                 text.decode() if text else ""))

        self._s.instantiate(loggingOn=logging_on, logMessage=message)
        self.dll, self.component = self._s.dll, self._s.component
        self._experiment = {"tolerance": None, "startTime": 0.0, "stopTime": None}

    def setupExperiment(self, tolerance=None, startTime=0.0, stopTime=None):
        self._experiment = {"tolerance": tolerance, "startTime": startTime, "stopTime": stopTime}

    def enterInitializationMode(self):
        return self._s.enterInitializationMode(**self._experiment)

    def exitInitializationMode(self):
        return self._s.exitInitializationMode()

    def setReal(self, vr, value):
        return self._s.setFloat64(vr, value)

    def getReal(self, vr):
        return self._s.getFloat64(vr)

    def getInteger(self, vr):
        return self._s.getInt32(vr)

    def setInteger(self, vr, value):
        return self._s.setInt32(vr, value)

    def getRealOutputDerivatives(self, vr, order):
        return self._s.getOutputDerivatives(vr, order)

    def doStep(self, currentCommunicationPoint, communicationStepSize, noSetFMUStatePriorToCurrentPoint=True):
        return self._s.doStep(currentCommunicationPoint, communicationStepSize, noSetFMUStatePriorToCurrentPoint)

    def __getattr__(self, name):
        # terminate, reset, freeInstance, the FMU-state and derivative calls: FMU3Slave's own
        return getattr(self._s, name)


class Fmu:
    """An extracted FMU (FMI 2.0 or 3.0) and its variables."""

    def __init__(self, path):
        self.path = str(path)
        self.md = read_model_description(self.path)
        self.dir = extract(self.path)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}

    @property
    def fmi3(self):
        return self.md.fmiVersion.startswith("3")

    def set(self, s, name, value):
        """Set the parameter, start value or input `name` of instance `s` through the function
        of its type: the structural selectors (`circuitPort`, `valvePort`) are Integers, whose
        value must be whole."""
        v = self.vars[name]
        if v.type in ("Integer", "Int32"):
            if value != int(value):
                raise ValueError(f"{name} is an Integer: {value!r} is not a whole number")
            s.setInteger([v.valueReference], [int(value)])
        elif v.type == "Boolean":
            s.setBoolean([v.valueReference], [bool(value)])
        else:
            s.setReal([v.valueReference], [float(value)])

    def slave(self, name="pv", log=None, logging_on=False):
        log = log or Log()
        if self.fmi3:
            return Fmi3Slave(self, name, log, logging_on)
        log.attach(name)
        with LOAD_LOCK:
            s = FMU2RecordingSlave(
                guid=self.md.guid,
                unzipDirectory=self.dir,
                modelIdentifier=self.md.coSimulation.modelIdentifier,
                instanceName=name,
            )
        s.instantiate(callbacks=log.callbacks, loggingOn=logging_on)
        return s

    def close(self):
        shutil.rmtree(self.dir, ignore_errors=True)


def start_slave(fmu, scn, rtol=None, name="pv", log=None, logging_on=False, stop=True, extra=None):
    """Instantiate and initialise an instance for a scenario, with the values of `extra` (a
    dict: a setting such as realTime) set beside its own."""
    s = fmu.slave(name, log, logging_on)
    s.setupExperiment(tolerance=rtol, startTime=0.0, stopTime=scn.stop_time if stop else None)
    for k, v in {**scn.parameters, **scn.start, **(extra or {})}.items():
        fmu.set(s, k, v)
    s.enterInitializationMode()
    u0 = scn.inputs_at(0.0)
    s.setReal([fmu.vr[k] for k in u0], list(u0.values()))
    s.exitInitializationMode()
    return s


def run(fmu, scn, rtol=None, step=1e-3, refine=None, outputs=None, name="pv", accumulate=False):
    """Run a scenario; inputs are sampled and held at each communication point. Returns a dict
    of numpy arrays (time and each output)."""
    outputs = outputs or ["p1", "p2", "p3", "xPV", "xMV", "I", "T1", "T2", "T3", "U"]
    s = start_slave(fmu, scn, rtol, name)
    vrs = [fmu.vr[k] for k in outputs]
    grid = scn.grid(step, refine)
    if accumulate:
        # t += h as a master with a fixed step does; switches still land on their times.
        t, acc = 0.0, [0.0]
        while t + step <= scn.stop_time * (1 + 1e-12):
            t += step
            acc.append(t)
        grid = sorted(set(acc) | set(scn.switch_times()))
    rows = [[0.0] + list(s.getReal(vrs))]
    t = 0.0
    for t_next in grid[1:]:
        u = scn.inputs_at(t)
        s.setReal([fmu.vr[k] for k in u], list(u.values()))
        s.doStep(currentCommunicationPoint=t, communicationStepSize=t_next - t)
        t = t_next
        rows.append([t] + list(s.getReal(vrs)))
    counters = dict(zip(
        ["solverSteps", "solverRejected", "solverEvents", "solverRhs", "solverJacobians"],
        s.getInteger([fmu.vr[k] for k in ["solverSteps", "solverRejected", "solverEvents", "solverRhs", "solverJacobians"]]),
    ))
    s.terminate()
    s.freeInstance()
    a = np.array(rows)
    res = {"time": a[:, 0]}
    for i, k in enumerate(outputs):
        res[k] = a[:, i + 1]
    res["counters"] = counters
    return res


def crossings(res, var, level):
    """Crossing times of `var` through `level`, linearly interpolated between samples."""
    t, x = res["time"], res[var] - level
    out = []
    for i in range(1, len(t)):
        if x[i - 1] != 0 and x[i] != 0 and (x[i - 1] > 0) != (x[i] > 0):
            out.append(t[i - 1] + (t[i] - t[i - 1]) * x[i - 1] / (x[i - 1] - x[i]))
    return out


def outcome(check, res):
    """(label, expected, actual, one unit of the last digit, is_time) for a check point."""
    kind = check["kind"]
    if kind == "value":
        i = int(np.argmin(np.abs(res["time"] - check["time"])))
        exp, unit = printed(check["expected"], check["unit"])
        return f"{check['variable']}({check['time']} s)", exp, res[check["variable"]][i], unit, False
    if kind in ("first_crossing", "last_crossing"):
        cs = crossings(res, check["variable"], check["level"])
        exp, unit = printed(check["expected"], "s")
        actual = (cs[0] if kind == "first_crossing" else cs[-1]) if cs else float("nan")
        return f"{check['variable']} {kind.replace('_', ' ')} {check['level']}", exp, actual, unit, True
    exp, unit = printed(check["expected"], check["unit"])
    col = res[check["variable"]]
    actual = col.max() if kind == "max" else col.min()
    return f"{kind} {check['variable']}", exp, actual, unit, False


def assert_bands(scn, res):
    """MODEL.md's check points at the default tolerance: pressures within 0.1 %, event times
    within 1 ms (the bands the Rust solver tests state)."""
    failures = band_failures(scn, res)
    assert not failures, "; ".join(failures)


def band_failures(scn, res):
    """The check points of `scn` that `res` misses by more than assert_bands allows."""
    failures = []
    for c in scn.checks:
        label, exp, got, digit, is_time = outcome(c, res)
        band = 1e-3 if is_time else 1e-3 * abs(exp)
        if not abs(got - exp) <= max(band, digit):
            failures.append(f"{scn.name}: {label} = {got}, expected {exp}")
    return failures


def refine_window(scn, half_width=5e-3, h=1e-6):
    """A fine grid around a scenario's crossing check, so that its time can be read to 1 us."""
    for c in scn.checks:
        if c["kind"] in ("first_crossing", "last_crossing"):
            t = float(c["expected"])
            return (round(t - half_width, 6), round(t + half_width, 6), h)
    return None
