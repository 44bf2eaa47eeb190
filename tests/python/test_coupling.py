"""The FMU inside a coupled loop through fmpy: inputs that change at every communication
point (the paper's three cases, 1 ms and 10 ms steps, five kinds of input) complete without
Discard, stay physical and agree with the same run at a ten times smaller tolerance; inputs
outside their declared domain are refused with Discard and the instance goes on."""

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from pvfmu.coupling import DRIVES, couple, deviation
from pvfmu.runner import Log, start_slave

NAMES = ["fill-up", "circuit-defect", "pressure-limiting"]


def assert_physical(res, fmu, label):
    xpv_max = float(fmu.vars["xPVmax"].start)
    xmv_max = float(fmu.vars["xMVmax"].start)
    for k in ["p1", "p2", "p3"]:
        assert np.all((res[k] > 1e4) & (res[k] < 2e6)), f"{label}: {k} leaves 0.1-20 bar"
    for k in ["T1", "T2", "T3"]:
        assert np.all((res[k] > 100) & (res[k] < 600)), f"{label}: {k} leaves 100-600 K"
    for k in ["m1", "m2", "m3"]:
        assert np.all(res[k] > 0), f"{label}: {k} not positive"
    assert np.all((res["xPV"] > -1e-5) & (res["xPV"] < xpv_max + 1e-5)), label
    assert np.all((res["xMV"] > -1e-5) & (res["xMV"] < xmv_max + 1e-5)), label


@pytest.mark.parametrize("drive", DRIVES)
@pytest.mark.parametrize("step", [1e-3, 1e-2])
@pytest.mark.parametrize("name", NAMES)
def test_inputs_changing_at_every_point(fmu, scenarios, name, step, drive):
    scn = scenarios[name]
    label = f"{name}, {drive}, step {step}"
    res = couple(fmu, scn, drive, step=step, rtol=1e-6)
    ref = couple(fmu, scn, drive, step=step, rtol=1e-7)
    assert_physical(res, fmu, label)
    assert_physical(ref, fmu, label)
    for k in ["p1", "p2", "p3"]:
        dev = deviation(res, ref, k)
        assert dev <= 1e-4, f"{label}: {k} differs from the rtol 1e-7 run by {dev:.2e} of its range"


def test_sigma_c_round_off_below_zero_is_taken_as_zero(fmu, scenarios):
    s = start_slave(fmu, scenarios["fill-up"])
    vr = fmu.vr["sigmaC"]
    s.setReal([vr], [-1e-18])
    assert s.getReal([vr]) == [0.0]
    s.doStep(0.0, 1e-3)
    s.terminate()
    s.freeInstance()


def test_sigma_c_below_zero_is_refused_with_discard_and_the_instance_goes_on(fmu, scenarios):
    log = Log()
    s = start_slave(fmu, scenarios["fill-up"], name="domain", log=log)
    vr, u = fmu.vr["sigmaC"], fmu.vr["U"]
    s.setReal([vr], [0.02])
    s.doStep(0.0, 1e-3)
    with pytest.raises(FMICallException) as e:
        s.setReal([vr, u], [-1e-3, 2.0])
    assert e.value.status == 2  # fmi2Discard
    assert "sigmaC = -1e-3 kg/s is below its minimum 0e0 kg/s" in log.text(), log.text()
    assert s.getReal([vr, u]) == [0.02, 2.0]
    p1 = s.getReal([fmu.vr["p1"]])[0]
    s.doStep(1e-3, 1e-3)  # not in the error state: it steps on with the value it kept
    assert s.getReal([fmu.vr["p1"]])[0] > p1
    s.setReal([vr], [0.0])  # and takes the next valid value
    s.doStep(2e-3, 1e-3)
    assert s.getReal([vr]) == [0.0]
    s.terminate()
    s.freeInstance()


def test_input_domains_are_declared(fmu):
    v = fmu.vars
    assert v["sigmaC"].min == "0.0" and v["sigmaC"].max is None
    assert float(v["penv"].min) > 0 and float(v["TC"].min) > 0
    for k in ["sigmaC", "TC", "sigmaS", "TS", "Tenv", "penv", "U"]:
        assert float(v[k].nominal) > 0, k
