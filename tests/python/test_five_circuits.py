"""Five circuits on the five-element multi-circuit valve (systems/five-circuits, made from
systems/four-circuits by pvfmu.variants): the four-circuit system with a fifth circuit on
element 5 (a 20 L reservoir by pressure, no brake applications, its own limiter), whose
preset lifts it at 7.5 bar. Five circuits fill later, so the trailer line breaks at 150 s.
Run by the project's Jacobi master at 10 ms: the fill-up sequence of five elements, C1 before
the defect, the intact circuits' air after it, and the air accounted for."""

import math

import numpy as np
import pytest

from conftest import FMU_DIR
from pvfmu import system, variants
from test_four_circuits import (C1_BAND, ELEMENT_VARS, TARGET, air_residue, element_params, held_until,
                                in_the_order_of_their_presets, lifts_at_balance)

ELEMENTS = 5
CIRCUITS = ("circuit1", "circuit2", "circuit3", "circuit5")
LEAK_AT = variants.FIVE_LEAK_AT
RECORD = (["valve.gallery.p1", "valve.gallery.m1", "compressor.mDelivered"]
          + [f"valve.element[{i}].{v}" for i in range(1, ELEMENTS + 1) for v in ELEMENT_VARS]
          + [f"{c}.{v}" for c in (*CIRCUITS, "consumers4") for v in ("pReservoir", "pBrake")]
          + [f"limiter{i}.U" for i in range(1, ELEMENTS + 1)])


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    fmus = [FMU_DIR / f"{n}.fmu" for n in system.SYSTEM_FMUS["five-circuits"]]
    ssp = system.pack(system.SYSTEMS / "five-circuits" / "SystemStructure.ssd", fmus,
                      tmp_path_factory.mktemp("ssp") / "FiveCircuits.ssp")
    return system.simulate(ssp, 0.01, record=RECORD, every=0.01)


def test_the_committed_system_is_the_one_made_from_the_four_circuits():
    committed = (system.SYSTEMS / "five-circuits" / "SystemStructure.ssd").read_text()
    assert committed == variants.made("five-circuits"), \
        "systems/five-circuits is stale: run PYTHONPATH=python python -m pvfmu.variants"


def test_five_elements_lift_at_their_balance_in_the_order_of_their_presets(run):
    t, out, final = run
    in_the_order_of_their_presets(lifts_at_balance(t, out, final, ELEMENTS), final)


def test_c1_holds_on_every_circuit_with_a_reservoir_before_the_defect(run):
    """Brake applications included (circuits 1 and 2 brake as in the four-circuit system)."""
    t, out, _ = run
    for c in CIRCUITS:
        p = out[f"{c}.pReservoir"]
        held, first = held_until(t, p, LEAK_AT, c)
        print(f"{c}: the target first reached at {first:.2f} s; then {p[held].min() / 1e5:.3f} .. "
              f"{p[held].max() / 1e5:.3f} bar until the break")
        assert first < LEAK_AT - 10.0
        assert np.all(np.abs(p[held] - TARGET) <= C1_BAND), c


def test_the_intact_circuits_keep_their_air_when_the_trailer_line_breaks(run):
    t, out, final = run
    defective = element_params(final, 3)
    closing = 1e5 + 4 * defective["cPV"] * defective["x0PV"] / (math.pi * defective["d1"] ** 2)
    after = t > LEAK_AT + 0.5
    assert out["circuit3.pReservoir"][-1] < 1.5e5
    for c, i in (("circuit1", 1), ("circuit2", 2), ("consumers4", 4), ("circuit5", 5)):
        p = out[f"{c}.pReservoir"]
        released = after & (out[f"limiter{i}.U"] == 0.0)
        energised = after & (out[f"limiter{i}.U"] > 0.0)
        print(f"{c}: after the break {p[after].min() / 1e5:.3f} .. {p[after].max() / 1e5:.3f} bar")
        if released.any():
            assert p[released].min() >= closing - 100e2, c
        if energised.any():
            assert p[energised].min() >= min(p[energised][0], TARGET - C1_BAND) - 100e2, c


def test_the_air_is_accounted_for(run):
    _, out, final = run
    residue, delivered = air_residue(out, final, ELEMENTS, (*CIRCUITS, "consumers4"))
    assert abs(residue) < 1e-4 * delivered
