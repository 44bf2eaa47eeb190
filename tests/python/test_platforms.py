"""Every platform's binary inside the FMU, run the way an importer on that platform calls it:
a small C master (tests/platform/driver.c) compiled for each target and run natively, under
Wine (win64) and under qemu-aarch64 (aarch64-linux) on the paper's three cases, compared with
the native x86-64 build (target/release). The Linux binaries give the same bits; the Windows
DLL stays within the bound the user guide states (msvcrt's pow differs from glibc's in the last
bit, and the adaptive solver carries that on). The FMI 3.0 binaries, driven by the same master
compiled with -DFMI3, give on each platform the bits of that platform's FMI 2.0 binary."""

import os
import shutil
import struct
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

from pvfmu.scenario import Scenario

ROOT = Path(__file__).resolve().parents[2]
DRIVER = ROOT / "tests" / "platform" / "driver.c"
WINE_RUNNER = ROOT / "tests" / "platform" / "wine-runner"
NAMES = ["fill-up", "circuit-defect", "pressure-limiting"]
RECORDED = ["p1", "p2", "p3", "xPV", "xMV", "T2"]
COUNTERS = ["solverSteps", "solverRejected", "solverEvents"]
# The stated bound for win64 against Linux at the default tolerance: pressures within 5e-6 of
# their range (at least 1 kPa). Measured: 1.2e-6 at most, the size of the solver's own error
# at rtol 1e-6 (the user guide), since a different last bit of pow moves the adaptive steps.
WIN64_BOUND = 5e-6


def compile_driver(out, compiler, fmi3=False):
    flags = ["-DFMI3"] if fmi3 else []
    subprocess.run([*compiler, *flags, "-O2", "-std=c99", "-o", str(out), str(DRIVER)],
                   check=True, capture_output=True, text=True)
    return out


ZIG_AARCH64 = [sys.executable, "-m", "ziglang", "cc", "-target", "aarch64-linux-gnu.2.17"]


@pytest.fixture(scope="session")
def work(tmp_path_factory, fmu, fmu_path):
    """Drivers for each platform, the binaries from the FMU, and one experiment file per case."""
    d = tmp_path_factory.mktemp("platforms")
    with zipfile.ZipFile(fmu_path) as z:
        for name in z.namelist():
            if name.startswith("binaries/"):
                z.extract(name, d)
    drivers = {
        "native": compile_driver(d / "driver", ["gcc", "-Wall"]),
        "win64": compile_driver(d / "driver.exe", ["x86_64-w64-mingw32-gcc"]),
        "aarch64-linux": compile_driver(d / "driver-aarch64", ZIG_AARCH64),
    }
    shutil.copy(d / "binaries" / "win64" / "ProtectionValve.dll", d / "ProtectionValve.dll")
    for name in NAMES:
        scn = Scenario.load(name)
        lines = [f"guid {fmu.md.guid}", "tolerance 1e-6", f"stop {scn.stop_time!r}", "step 0.001"]
        for k, v in {**scn.parameters, **scn.start, **scn.inputs_at(0.0)}.items():
            lines.append(f"set {fmu.vr[k]} {v!r}")
        for t in scn.switch_times():
            for k, v in scn.inputs_at(t).items():
                lines.append(f"at {t!r} {fmu.vr[k]} {v!r}")
        lines += [f"out {fmu.vr[k]}" for k in RECORDED]
        lines += [f"count {fmu.vr[k]}" for k in COUNTERS]
        (d / f"{name}.txt").write_text("\n".join(lines) + "\n")
    return d, drivers


def parse(text):
    rows, counters = [], None
    for line in text.splitlines():
        if line.startswith("counters"):
            counters = [int(x) for x in line.split()[1:]]
        elif line.strip():
            rows.append([struct.unpack(">d", bytes.fromhex(h))[0] for h in line.split()])
    return np.array(rows), counters, text


_RUNS = {}


def run(work, platform, library, name, drivers=None):
    """The driver's output for one case (each run once per session: the FMI 3.0 tests compare
    with the FMI 2.0 runs of the tests above)."""
    key = (platform, str(library), name, drivers is None)
    if key not in _RUNS:
        _RUNS[key] = _run(work, platform, library, name, drivers)
    return _RUNS[key]


def _run(work, platform, library, name, drivers=None):
    d, own = work
    exe = (drivers or own)[platform]
    if platform == "win64":
        cmd = [str(WINE_RUNNER), exe.name, library, f"{name}.txt"]
    elif platform == "aarch64-linux":
        cmd = ["qemu-aarch64", "-L", "/usr/aarch64-linux-gnu", str(exe), str(library), f"{name}.txt"]
    else:
        cmd = [str(exe), str(library), f"{name}.txt"]
    env = {**os.environ, "WINEPREFIX": str(ROOT / "target" / "wine")}
    p = subprocess.run(cmd, cwd=d, capture_output=True, text=True, env=env, timeout=600)
    assert p.returncode == 0, f"{platform} {name}: exit {p.returncode}\n{p.stderr[-2000:]}"
    return parse(p.stdout)


@pytest.fixture(scope="session")
def native(work):
    lib = ROOT / "target" / "release" / "libprotection_valve.so"
    return {name: run(work, "native", lib, name) for name in NAMES}


@pytest.mark.parametrize("name", NAMES)
def test_linux64_binary_gives_the_native_builds_bits(work, native, name):
    rows, counters, text = run(work, "native", work[0] / "binaries" / "linux64" / "ProtectionValve.so", name)
    assert text == native[name][2]
    assert len(rows) > 100 and counters[0] > 100


@pytest.mark.parametrize("name", NAMES)
def test_aarch64_linux_binary_under_qemu_gives_the_same_bits(work, native, name):
    _, _, text = run(work, "aarch64-linux", work[0] / "binaries" / "aarch64-linux" / "ProtectionValve.so", name)
    assert text == native[name][2]


@pytest.mark.parametrize("name", NAMES)
def test_win64_binary_under_wine_stays_within_the_stated_bound(work, native, name):
    rows, counters, _ = run(work, "win64", "ProtectionValve.dll", name)
    ref, ref_counters, _ = native[name]
    assert rows.shape == ref.shape
    assert np.array_equal(rows[:, 0], ref[:, 0])
    for j, k in enumerate(RECORDED[:3], start=1):
        span = max(np.ptp(ref[:, j]), 1e3)
        dev = np.max(np.abs(rows[:, j] - ref[:, j])) / span
        print(f"{name}: win64 {k} differs from linux by {dev:.2e} of its range")
        assert dev <= WIN64_BOUND, f"{name}: {k} differs by {dev:.2e} of its range"
    # Located events are the same; step counts may differ by a few.
    assert counters[2] == ref_counters[2]
    assert abs(counters[0] - ref_counters[0]) <= 0.01 * ref_counters[0]


# The companion FMUs' binaries, each driven through a short run that exercises its switching:
# the governor unloading and loading again, scheduled brake applications, the limiter's
# hysteresis. (FMU name, {input or parameter: value} set in initialisation mode,
# [(time, variable, value)] switched later, recorded outputs, stop time.)
COMPANIONS = {
    "Compressor": ({"speed": 157.0796, "pDelivery": 8e5},
                   [(0.5, "pDelivery", 12.6e5), (1.0, "pDelivery", 10.9e5)],
                   ["sigmaC", "TC", "mDelivered"], 1.5),
    "BrakeCircuit": ({"p2": 9e5, "brakePeriod": 1.0, "brakeDuration": 0.3, "brakeFirst": 0.2},
                     [(1.0, "p2", 8.5e5)], ["pReservoir", "pBrake", "sigmaSStep", "mTaken"], 2.0),
    "PressureLimiter": ({"pMeasured": 8e5},
                        [(0.05, "pMeasured", 9e5), (0.2, "pMeasured", 8.5e5), (0.3, "pMeasured", 8.2e5)],
                        ["U"], 0.5),
    # far below the target: held open, then pulses as the pressure nears it
    "PressureController": ({"pMeasured": 7e5, "pSupply": 11.5e5},
                           [(0.1, "pMeasured", 8.2e5), (0.4, "pMeasured", 8.6e5), (0.6, "pMeasured", 8.3e5)],
                           ["U", "deadTimeShift"], 1.0),
    # the supply fills the gallery past the elements' opening pressure; element 1's magnet
    # valve is energised, then released
    "MultiCircuitValve": ({"sigmaC": 0.02},
                          [(0.3, "element[1].U", 24.0), (0.6, "element[1].U", 0.0)],
                          ["gallery.p1", "element[1].p3", "element[2].xPV", "mSupply"], 1.0),
    "MultiCircuitValve5": ({"sigmaC": 0.02},
                           [(0.3, "element[5].U", 24.0), (0.6, "element[5].U", 0.0)],
                           ["gallery.p1", "element[5].p3", "element[2].xPV", "mSupply"], 1.0),
}

# The companions that evaluate the valve's model carry its powf: msvcrt's pow parts their
# win64 results from Linux's in the last bits, as it parts the valve's (WIN64_BOUND).
ROUNDS_ON_WIN64 = {"MultiCircuitValve", "MultiCircuitValve5"}


@pytest.fixture(scope="session")
def companions(work):
    """Each companion FMU's binaries and its experiment file, in a folder of its own."""
    from fmpy import read_model_description

    from conftest import FMU_DIR

    d, _ = work
    out = {}
    for name, (start, switches, recorded, stop) in COMPANIONS.items():
        path = FMU_DIR / f"{name}.fmu"
        md = read_model_description(str(path))
        vr = {v.name: v.valueReference for v in md.modelVariables}
        with zipfile.ZipFile(path) as z:
            for member in z.namelist():
                if member.startswith("binaries/"):
                    z.extract(member, d / name)
        shutil.copy(d / name / "binaries" / "win64" / f"{name}.dll", d / f"{name}.dll")
        lines = [f"guid {md.guid}", "tolerance 1e-6", f"stop {stop!r}", "step 0.01"]
        lines += [f"set {vr[k]} {v!r}" for k, v in start.items()]
        lines += [f"at {t!r} {vr[k]} {v!r}" for t, k, v in switches]
        lines += [f"out {vr[k]}" for k in recorded]
        (d / f"{name}.txt").write_text("\n".join(lines) + "\n")
        out[name] = d / name / "binaries"
    return out


@pytest.mark.parametrize("name", list(COMPANIONS))
def test_companion_binaries_agree_on_every_platform(work, companions, name):
    """linux64 natively, aarch64-linux under qemu and win64 under Wine give the same bits (the
    the user guide's claim; msvcrt's pow, which parts the valve's DLL from Linux in the last bit, does
    not reach these runs)."""
    linux, _, text = run(work, "native", companions[name] / "linux64" / f"{name}.so", name)
    assert len(linux) == round(COMPANIONS[name][3] / 0.01) + 1
    recorded = COMPANIONS[name][2]
    # The run switches: every recorded signal moves.
    assert all(np.ptp(linux[:, j]) > 0 for j in range(1, len(recorded) + 1)), linux[[0, -1]]
    _, _, arm = run(work, "aarch64-linux", companions[name] / "aarch64-linux" / f"{name}.so", name)
    assert arm == text
    win, _, win_text = run(work, "win64", f"{name}.dll", name)
    assert win.shape == linux.shape
    for j, k in enumerate(recorded, start=1):
        dev = np.max(np.abs(win[:, j] - linux[:, j])) / np.ptp(linux[:, j])
        print(f"{name}: win64 {k} differs from linux by {dev:.1e} of its range")
        if name in ROUNDS_ON_WIN64:
            assert dev <= WIN64_BOUND, f"{name}: {k} differs by {dev:.2e} of its range"
    if name not in ROUNDS_ON_WIN64:
        assert win_text == text, f"{name}: the win64 binary's results differ from linux64's"


# FMI 3.0: each platform's folder and binary, and the FMI 2.0 binary of the same platform.
FMI3 = {"native": ("x86_64-linux", "linux64"), "aarch64-linux": ("aarch64-linux", "aarch64-linux"),
        "win64": ("x86_64-windows", "win64")}


@pytest.fixture(scope="session")
def work3(work):
    """The master compiled for FMI 3.0 on each platform, and the FMI 3.0 FMUs' binaries in
    fmi3/ (the DLLs keep their names: Windows loads them by path)."""
    from conftest import FMU_DIR

    d, _ = work
    drivers = {
        "native": compile_driver(d / "driver3", ["gcc", "-Wall"], fmi3=True),
        "win64": compile_driver(d / "driver3.exe", ["x86_64-w64-mingw32-gcc"], fmi3=True),
        "aarch64-linux": compile_driver(d / "driver3-aarch64", ZIG_AARCH64, fmi3=True),
    }
    for name in ["ProtectionValve", *COMPANIONS]:
        with zipfile.ZipFile(FMU_DIR / "fmi3" / f"{name}.fmu") as z:
            for member in z.namelist():
                if member.startswith("binaries/"):
                    z.extract(member, d / "fmi3" / name)
    return drivers


def library3(platform, name):
    """The path of FMU `name`'s FMI 3.0 binary for `platform` as the driver is given it
    (relative to the work folder: Wine's paths are not the host's)."""
    ext = "dll" if platform == "win64" else "so"
    return f"fmi3/{name}/binaries/{FMI3[platform][0]}/{name}.{ext}"


@pytest.mark.parametrize("platform", list(FMI3))
def test_fmi3_binaries_give_the_fmi2_binaries_bits_on_every_platform(work, work3, companions, platform):
    """The valve's three cases and each companion's run: the FMI 3.0 binary of each platform
    (natively, under qemu-aarch64, under Wine) gives the bits of the FMI 2.0 binary of the same
    platform."""
    for name in NAMES:
        two = ("ProtectionValve.dll" if platform == "win64"
               else work[0] / "binaries" / FMI3[platform][1] / "ProtectionValve.so")
        _, _, text2 = run(work, platform, two, name)
        rows, counters, text3 = run(work, platform, library3(platform, "ProtectionValve"), name, work3)
        assert len(rows) > 100 and counters[0] > 100
        assert text3 == text2, f"{platform} {name}: FMI 3.0 differs from FMI 2.0"
    for name in COMPANIONS:
        two = f"{name}.dll" if platform == "win64" else companions[name] / FMI3[platform][1] / f"{name}.so"
        _, _, text2 = run(work, platform, two, name)
        _, _, text3 = run(work, platform, library3(platform, name), name, work3)
        assert text3 == text2, f"{platform} {name}: FMI 3.0 differs from FMI 2.0"
