import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python"))

from pvfmu.runner import WARNINGS, Fmu  # noqa: E402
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


def pytest_configure(config):
    config.addinivalue_line(
        "markers", "warnings_expected: the test makes the FMU answer fmi2Warning on purpose "
        "and checks the warnings itself (fixture fmi_warnings)")


def unexpected_warnings(warnings, expected):
    """The AssertionError for warnings a test did not declare, or None."""
    if warnings and not expected:
        return AssertionError(f"the FMU answered fmi2Warning, which the test did not expect: {warnings}")
    return None


@pytest.fixture(autouse=True)
def fmi_warnings(request):
    """Every fmi2Warning the FMU returns to an instance made by pvfmu.runner.Fmu.slave during
    the test; a test that gets one without the warnings_expected marker fails."""
    WARNINGS.clear()
    yield WARNINGS
    error = unexpected_warnings(list(WARNINGS), request.node.get_closest_marker("warnings_expected"))
    WARNINGS.clear()
    if error is not None:
        raise error
