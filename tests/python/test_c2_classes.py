"""The failure classes of the PressureController's C2 study (python/c2_classes.py,
pvfmu.failures; docs/control.md): every failing sample of the committed table has one class,
its run reproduced the table's figures, and a sample of each class, run again here, classes
the same on the same figures."""

import csv

import pytest

from conftest import FMU_DIR, ROOT
from pvfmu import failures
from pvfmu.runner import Fmu
from pvfmu.study import Study

import c2_classes

SSP = ROOT / "target" / "ssp" / "ReservoirLess.ssp"
# the classes' counts that docs/control.md states, of the committed classes.csv
STATED = {"finest-step": 190, "sizing": 22, "dead-time": 55, "outdrawn": 0, "no-supply": 0}


@pytest.fixture(scope="module")
def classes():
    with open(c2_classes.FOLDER / "classes.csv") as f:
        return list(csv.DictReader(f))


def test_every_failing_sample_has_one_class(classes):
    failing = c2_classes.failing()
    assert sorted(int(c["id"]) for c in classes) == sorted(int(i) for i in failing["id"])
    assert {c["class"] for c in classes} <= set(failures.CLASSES)
    assert all(c["reproduced"] == "True" for c in classes)
    counts = {k: sum(c["class"] == k for c in classes) for k in failures.CLASSES}
    total = len(failing)
    print(f"{total} failing samples: " + ", ".join(f"{k} {n}" for k, n in counts.items()))
    assert sum(counts.values()) == total
    assert counts == STATED, counts


def test_a_sample_of_each_class_classes_again_the_same(classes):
    if not SSP.exists():
        pytest.fail(f"{SSP} does not exist: build it with ./run build")
    study = Study.load(c2_classes.STUDY)
    table = c2_classes.failing().set_index("id", drop=False)
    fmu = Fmu(FMU_DIR / "ProtectionValve.fmu")
    try:
        for k in failures.CLASSES:
            mine = [c for c in classes if c["class"] == k]
            if not mine:
                continue
            c = mine[0]
            again = failures.classify(table.loc[int(c["id"])], study, SSP, fmu)
            print(f"sample {c['id']}: {again['class']} at {again['t']:.2f} s, "
                  f"{again['p'] / 1e5:.3f} bar against the target {again['target'] / 1e5:.3f} bar")
            assert again["class"] == k and again["reproduced"]
            assert again["t"] == pytest.approx(float(c["t"]))
            if k in ("finest-step", "sizing"):
                assert again["room"] == pytest.approx(float(c["room"]))
                assert again["brought"] == pytest.approx(float(c["brought"]))
    finally:
        fmu.close()
