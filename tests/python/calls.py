"""The status of an fmpy call, for tests that expect a call to fail."""

from fmpy.fmi1 import FMICallException

WARNING, DISCARD, ERROR = 1, 2, 3


def status_of(fn, *args, **kw):
    """0 if `fn` returned fmi2OK, else the status fmpy raised."""
    try:
        fn(*args, **kw)
        return 0
    except FMICallException as e:
        return e.status
