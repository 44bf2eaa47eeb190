"""Integer, Boolean and Enumeration variables through fmpy, as an importer sets them by name:
the test FMU's Enumeration parameter `initialization` and Boolean input `hold` in both
standards (FMI 3.0 reads and sets an Enumeration as Int64), and the valve's Integer selector
`circuitPort`, refused outside 1..2 with the reason in the log."""

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import FMU_DIR
from pvfmu.runner import Fmu, Log

K, U = 3.0, 2.0


def lag(fmi3):
    p = FMU_DIR / ("fmi3" if fmi3 else "") / "FirstOrderLag.fmu"
    if not p.exists():
        pytest.fail(f"{p} does not exist: build it with ./run build")
    return p


@pytest.mark.parametrize("fmi3", [False, True], ids=["fmi2", "fmi3"])
def test_the_enumeration_sets_where_the_output_starts(fmi3):
    run = {}
    for item in (1, 2):
        r = simulate_fmu(str(lag(fmi3)), stop_time=0.3, output_interval=0.1, output=["y"],
                         start_values={"initialization": item, "K": K, "u": U})
        run[item] = r["y"]
    # steadyState: at rest at K u from the start
    assert np.all(run[2] == K * U), run[2]
    # startValue: from y = 0 towards K u, exactly (T = 0.1 s)
    expected = K * U * (1 - np.exp(-np.arange(4) / 1.0))
    assert np.allclose(run[1], expected, rtol=1e-12, atol=0), (run[1], expected)


@pytest.mark.parametrize("fmi3", [False, True], ids=["fmi2", "fmi3"])
def test_hold_as_a_boolean_input_freezes_the_output(fmi3):
    signals = np.array([(0.0, U, False), (0.5, U, True), (1.0, U, True)],
                       dtype=[("time", float), ("u", float), ("hold", bool)])
    r = simulate_fmu(str(lag(fmi3)), stop_time=1.0, output_interval=0.01, output=["y"],
                     start_values={"K": K}, input=signals)
    t, y = r["time"], r["y"]
    frozen = y[t >= 0.5 + 1e-9]
    before = y[(t > 0.3) & (t < 0.5 - 1e-9)]
    assert np.all(np.diff(before) > 0), before
    # from the point after hold turned true the output no longer moves, and stays short of K u
    assert np.ptp(frozen[1:]) == 0.0 and frozen[-1] < K * U - 0.01, frozen


@pytest.mark.parametrize("fmi3", [False, True], ids=["fmi2", "fmi3"])
def test_values_outside_their_domain_are_refused_alone_and_say_why(fmi3):
    f = Fmu(lag(fmi3))
    log = Log()
    s = f.slave("domain", log)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    init = f.vr["initialization"]
    (set_enum, get_enum) = (s.setInt64, s.getInt64) if fmi3 else (s.setInteger, s.getInteger)
    with pytest.raises(Exception):
        set_enum([init], [7])
    assert list(get_enum([init])) == [1]
    assert "initialization = 7 is no item of LagInitialization" in log.text(), log.text()
    set_enum([init], [2])
    assert list(get_enum([init])) == [2]
    s.freeInstance()
    f.close()


def test_the_valves_circuit_port_is_an_integer_refused_outside_one_and_two():
    f = Fmu(FMU_DIR / "ProtectionValve.fmu")
    assert f.vars["circuitPort"].type == "Integer"
    log = Log()
    s = f.slave("port", log)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    port = f.vr["circuitPort"]
    with pytest.raises(Exception):
        s.setInteger([port], [0])
    assert s.getInteger([port]) == [1]
    assert "circuitPort = 0 must be >= 1" in log.text(), log.text()
    s.setInteger([port], [2])
    s.exitInitializationMode()
    assert s.getInteger([port]) == [2]
    s.terminate()
    s.freeInstance()
    f.close()
