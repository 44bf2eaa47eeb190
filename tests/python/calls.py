"""The status of an fmpy call, for tests that expect a call to fail."""

from fmpy.fmi1 import FMICallException

from pvfmu.runner import WARNINGS

WARNING, DISCARD, ERROR = 1, 2, 3


def status_of(fn, *args, **kw):
    """The status of `fn`'s FMI call: what fmpy raised, 1 if it returned fmi2Warning (which fmpy
    hides; pvfmu.runner.FMU2RecordingSlave records it), else 0."""
    before = len(WARNINGS)
    try:
        fn(*args, **kw)
    except FMICallException as e:
        return e.status
    return WARNING if len(WARNINGS) > before else 0
