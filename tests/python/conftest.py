import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python"))

from pvfmu.runner import Fmu  # noqa: E402
from pvfmu.scenario import Scenario  # noqa: E402

# The FMUs under test: the build's, or another folder of them (PV_FMU_DIR: the
# AddressSanitizer builds of ./run asan).
FMU_DIR = Path(os.environ.get("PV_FMU_DIR", ROOT / "target" / "fmu"))
FMU_PATH = Path(os.environ.get("PV_FMU", FMU_DIR / "ProtectionValve.fmu"))


@pytest.fixture(scope="session")
def fmu_path():
    if not FMU_PATH.exists():
        pytest.fail(f"{FMU_PATH} does not exist: build it with ./run build")
    return FMU_PATH


@pytest.fixture(scope="session")
def fmu(fmu_path):
    f = Fmu(fmu_path)
    yield f
    f.close()


@pytest.fixture(scope="session")
def scenarios():
    return {n: Scenario.load(n) for n in ["fill-up", "circuit-defect", "pressure-limiting"]}
