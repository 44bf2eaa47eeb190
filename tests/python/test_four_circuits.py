"""Four circuits on the multi-circuit protection valve (systems/four-circuits): the compressor
feeds the valve's gallery, elements 1 to 3 feed brake circuits with 20 L reservoirs by
pressure, element 4 feeds auxiliary consumers without a reservoir by flow, one limiter per
circuit. Run by the project's Jacobi master at 10 ms over fmpy: the fill-up sequence, the
paper's control aim C1 before the defect, the independence of the intact circuits when the
trailer line breaks at 100 s, and the air accounted for."""

import math

import numpy as np
import pytest

from conftest import FMU_DIR
from pvfmu import system
from pvfmu.libcosim import run as libcosim_run

ELEMENTS = 4
ELEMENT_VARS = ("xPV", "p2", "p3", "mCircuit", "mExhaust", "mLeak", "m2", "m3")
CIRCUITS = ("circuit1", "circuit2", "circuit3")
RECORD = (["valve.gallery.p1", "valve.gallery.m1", "valve.mSupply", "compressor.mDelivered"]
          + [f"valve.element[{i}].{v}" for i in range(1, ELEMENTS + 1) for v in ELEMENT_VARS]
          + [f"{c}.{v}" for c in (*CIRCUITS, "consumers4") for v in ("pReservoir", "pBrake", "mTaken", "mVented")]
          + [f"limiter{i}.U" for i in range(1, ELEMENTS + 1)])
LEAK_AT = 100.0
TARGET, C1_BAND = 8.5e5, 0.5e5
# the brake applications of circuits 1 and 2 (1 s every 10 s from 62 s and 64 s), and the
# time after each in which the circuits sharing the gallery refill
BRAKES = [62.0 + 10 * k for k in range(4)] + [64.0 + 10 * k for k in range(4)]
REFILL = 3.0


@pytest.fixture(scope="module")
def ssp(tmp_path_factory):
    fmus = [FMU_DIR / f"{n}.fmu" for n in system.SYSTEM_FMUS["four-circuits"]]
    return system.pack(system.SYSTEMS / "four-circuits" / "SystemStructure.ssd", fmus,
                       tmp_path_factory.mktemp("ssp") / "FourCircuits.ssp")


@pytest.fixture(scope="module")
def run(ssp):
    return system.simulate(ssp, 0.01, record=RECORD, every=0.01)


@pytest.fixture(scope="module")
def starts(ssp):
    s = system.load(ssp)
    try:
        return s.starts
    finally:
        s.close()


def seated_balance(p, p2, p3):
    """MODEL.md: the gallery pressure at which a seated piston lifts, from
    (p1 - p3)*pi/4*d1^2 + (p2 - p1)*pi/4*d2^2 = cPV*x0PV."""
    a1, a2 = math.pi / 4 * p["d1"] ** 2, math.pi / 4 * p["d2"] ** 2
    return (p["cPV"] * p["x0PV"] + p3 * a1 - p2 * a2) / (a1 - a2)


def element_params(final, i):
    return {k: final["valve"][f"element[{i}].{k}"] for k in ("d1", "d2", "cPV", "x0PV")}


def lifts_at_balance(t, out, final, elements):
    """Each element's lift instant (xPV past 1e-5 m), asserted within 1 % of its seated
    balance at that instant."""
    lifts = []
    for i in range(1, elements + 1):
        x = out[f"valve.element[{i}].xPV"]
        k = int(np.argmax(x > 1e-5))
        assert x[k] > 1e-5, f"element {i} never lifts"
        p1 = out["valve.gallery.p1"][k]
        balance = seated_balance(element_params(final, i), out[f"valve.element[{i}].p2"][k],
                                 out[f"valve.element[{i}].p3"][k])
        print(f"element {i}: lifts at {t[k]:.2f} s with the gallery at {p1 / 1e5:.4f} bar; "
              f"its seated balance then {balance / 1e5:.4f} bar ({(p1 - balance) / balance:+.2%})")
        assert abs(p1 - balance) <= 0.01 * balance
        lifts.append(t[k])
    return lifts


def in_the_order_of_their_presets(lifts, final):
    """The lift instants in the order of the elements' presets: equal presets within 10 ms
    of each other, a higher preset later."""
    presets = [final["valve"][f"element[{i}].x0PV"] for i in range(1, len(lifts) + 1)]
    for a in range(len(lifts)):
        for b in range(len(lifts)):
            if presets[a] == presets[b]:
                assert abs(lifts[a] - lifts[b]) <= 0.01, (a + 1, b + 1)
            elif presets[a] < presets[b]:
                assert lifts[a] < lifts[b], (a + 1, b + 1)


def test_the_elements_lift_at_their_balance_in_the_order_of_their_presets(run):
    t, out, final = run
    in_the_order_of_their_presets(lifts_at_balance(t, out, final, ELEMENTS), final)


def brake_free(t):
    """The instants of no brake application and no refill after one."""
    free = np.ones_like(t, dtype=bool)
    for b in BRAKES:
        free &= ~((t >= b) & (t < b + 1.0 + REFILL))
    return free


def held_until(t, p, leak_at, circuit):
    """The points from the target's first reaching until the break, and that instant."""
    first = int(np.argmax(p >= TARGET))
    assert p[first] >= TARGET, f"{circuit} never reached the target"
    return (t >= t[first]) & (t < leak_at), t[first]


def test_c1_holds_on_every_circuit_with_a_reservoir_before_the_defect(run):
    t, out, _ = run
    for c in CIRCUITS:
        p = out[f"{c}.pReservoir"]
        held, first = held_until(t, p, LEAK_AT, c)
        quiet = held & brake_free(t)
        print(f"{c}: the target first reached at {first:.2f} s; then {p[held].min() / 1e5:.3f} .. "
              f"{p[held].max() / 1e5:.3f} bar, {p[quiet].min() / 1e5:.3f} .. {p[quiet].max() / 1e5:.3f} "
              f"bar brake applications aside")
        # C1 asks it brake applications aside; it holds through them too
        assert np.all(np.abs(p[held] - TARGET) <= C1_BAND), c
    p4 = out["consumers4.pReservoir"]
    first = int(np.argmax(p4 >= TARGET))
    held = (t >= t[first]) & (t < LEAK_AT)
    print(f"circuit 4 (no reservoir; its on/off limiter): {p4[held].min() / 1e5:.3f} .. "
          f"{p4[held].max() / 1e5:.3f} bar before the defect (meeting C1 there is the control issue's)")


def test_the_intact_circuits_keep_their_air_when_the_trailer_line_breaks(run, starts):
    t, out, final = run
    defective = element_params(final, 3)
    closing = 1e5 + 4 * defective["cPV"] * defective["x0PV"] / (math.pi * defective["d1"] ** 2)
    after = t > LEAK_AT + 0.5
    p3 = out["circuit3.pReservoir"]
    print(f"the trailer line breaks at {LEAK_AT} s: circuit 3 falls to {p3[after].min() / 1e5:.3f} bar")
    assert p3[-1] < 1.5e5
    gallery = out["valve.gallery.p1"][after]
    print(f"element 3's equal-pressure closing pressure {closing / 1e5:.3f} bar; the gallery then "
          f"{gallery.min() / 1e5:.3f} .. {gallery.max() / 1e5:.3f} bar")
    for c, i in (("circuit1", 1), ("circuit2", 2), ("consumers4", 4)):
        p = out[f"{c}.pReservoir"]
        released = after & (out[f"limiter{i}.U"] == 0.0)
        energised = after & (out[f"limiter{i}.U"] > 0.0)
        print(f"{c}: after the break {p[after].min() / 1e5:.3f} .. {p[after].max() / 1e5:.3f} bar; "
              f"{p[released].min() / 1e5 if released.any() else float('nan'):.3f} bar at least while "
              f"its limiter has released its element")
        if released.any():
            assert p[released].min() >= closing - 100e2, c
        # an energised element keeps its circuit's pressure
        if energised.any():
            assert p[energised].min() >= min(p[energised][0], TARGET - C1_BAND) - 100e2, c
    # Once the intact circuits have drawn the gallery down (10 s after the break), the
    # defective element throttles it between its closing pressure and its opening pressure
    # with its circuit empty: an overflow valve on the broken line.
    opening = seated_balance(defective, 1e5, 1e5)
    settled = out["valve.gallery.p1"][t > LEAK_AT + 10.0]
    print(f"the gallery 10 s after the break: {settled.min() / 1e5:.3f} .. {settled.max() / 1e5:.3f} bar, "
          f"element 3 closing at {closing / 1e5:.3f} bar and opening at {opening / 1e5:.3f} bar")
    assert settled.min() >= closing - 100e2 and settled.max() <= opening + 300e2


R_AIR = 287.0


def air_residue(out, final, elements, circuits):
    """The air delivered less what left through the exhausts and leaks and what every volume
    gained, and the delivered."""
    v = final["valve"]
    valve_air = lambda k: out["valve.gallery.m1"][k] + sum(
        out[f"valve.element[{i}].m2"][k] + out[f"valve.element[{i}].m3"][k] for i in range(1, elements + 1))

    def circuit_air(c, k):
        f = final[c]
        return (out[f"{c}.pReservoir"][k] * f["VReservoir"] + out[f"{c}.pBrake"][k] * f["VBrake"]) / (R_AIR * f["TCircuit"])
    gained = valve_air(-1) - valve_air(0) + sum(circuit_air(c, -1) - circuit_air(c, 0) for c in circuits)
    left = sum(v[f"element[{i}].mExhaust"] + v[f"element[{i}].mLeak"] for i in range(1, elements + 1)) + \
        sum(final[c]["mVented"] for c in circuits)
    delivered = out["compressor.mDelivered"][-1]
    residue = delivered - left - gained
    print(f"{delivered:.4f} kg delivered, {left:.4f} kg vented and leaked; {residue / delivered:+.2e} of "
          f"the delivered unaccounted for")
    return residue, delivered


def test_the_air_is_accounted_for(run, starts):
    """What every volume gained is what the compressor delivered less what left through the
    exhausts and leaks, within 1e-4 of the delivered (the air in transit over a step)."""
    _, out, final = run
    residue, delivered = air_residue(out, final, ELEMENTS, (*CIRCUITS, "consumers4"))
    assert abs(residue) < 1e-4 * delivered


LIBCOSIM_STOP = 30.0
COMPARED = ["valve.gallery.p1", "circuit1.pReservoir", "circuit2.pReservoir", "circuit3.pReservoir"]


def test_libcosim_runs_the_package_as_the_project_master_does_on_its_clock(ssp):
    """libcosim (the Open Simulation Platform's engine, whose fixed-step algorithm is
    Jacobi-type) runs the `.ssp` as shipped, names with array subscripts and Integer bindings
    included, and gives the project's master's results to the bit when the master hands the
    FMUs the times libcosim does (whole nanoseconds: the step `t_(k+1) - t_k` differs from
    0.01 s in the last bits). The same run on a clock of seconds is printed beside it: with
    equal presets on elements 1 and 2 it parted by up to 562 mbar (the two throttling together
    split the supply by round-off), with element 2's preset 0.1 bar higher it does not."""
    _, theirs = libcosim_run(ssp, COMPARED, LIBCOSIM_STOP)
    _, ns, _ = system.simulate(ssp, 0.01, stop=LIBCOSIM_STOP, record=COMPARED, every=0.01, clock="nanoseconds")
    _, s, _ = system.simulate(ssp, 0.01, stop=LIBCOSIM_STOP, record=COMPARED, every=0.01)
    for key in COMPARED:
        same = np.abs(theirs[key] - ns[key][1:]).max()
        drift = np.abs(ns[key] - s[key]).max()
        print(f"{key}: libcosim against the master on its clock {same:.1e} Pa; the master's two clocks "
              f"{drift / 100:.1f} mbar apart")
        assert same == 0.0, key


RESERVOIRS = ["circuit1.pReservoir", "circuit2.pReservoir", "circuit3.pReservoir"]
COUPLING_BOUND = 100e2


@pytest.fixture(scope="module")
def reference(ssp):
    """The project's Jacobi master at 1 ms, at every 10 ms point."""
    t, out, _ = system.simulate(ssp, 0.001, record=COMPARED, every=0.01)
    return t, out


def apart(t, ours, ref, key):
    d = np.abs(ours[key] - ref[key])
    return d.max(), t[int(np.argmax(d))]


@pytest.mark.parametrize("master", ["jacobi", "gauss-seidel", "libcosim"])
def test_the_masters_at_10_ms_agree_with_the_1_ms_reference_on_every_reservoir(ssp, run, reference, master):
    """Jacobi (the module's run), Gauss-Seidel in the `.ssd`'s order and libcosim, at 10 ms,
    within 100 mbar of the project's Jacobi master at 1 ms on every reservoir at every 10 ms
    point of the 150 s. The gallery is printed, not asserted: while every limiter holds its
    element shut (86 s to 100 s) element 4's limiter opens its element for a few samples at a
    time onto a line some bars below the gallery, the 2 L gallery drops by about a bar within
    a step, and a sample earlier or later parts the two runs by about a bar there; so does the
    governor, which judges the gallery at the communication points and, with the gallery
    cooling slowly towards its cut-in, loads up to 0.29 s later (python/gallery_coupling.py,
    docs/four-circuits.md)."""
    t_ref, ref = reference
    if master == "libcosim":
        _, theirs = libcosim_run(ssp, COMPARED, 150.0)
        ours = {k: np.concatenate([[ref[k][0]], v]) for k, v in theirs.items()}
    elif master == "jacobi":
        _, out, _ = run
        ours = {k: out[k] for k in COMPARED}
    else:
        _, ours, _ = system.simulate(ssp, 0.01, record=COMPARED, every=0.01, master=master)
    for key in COMPARED:
        worst, at = apart(t_ref, ours, ref, key)
        phases = [(a, b, np.abs(ours[key] - ref[key])[(t_ref >= a) & (t_ref < b)].max())
                  for a, b in ((0.0, 85.0), (85.0, 100.5), (100.5, 150.01))]
        print(f"{master} at 10 ms, {key}: {worst / 100:.0f} mbar at most from the 1 ms reference, at "
              f"{at:.2f} s (" + ", ".join(f"{a:g}-{b:.0f} s {d / 100:.0f}" for a, b, d in phases) + " mbar)")
        if key in RESERVOIRS:
            assert worst <= COUPLING_BOUND, (master, key, at)
