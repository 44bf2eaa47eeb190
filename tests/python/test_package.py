"""The .fmu as a file: validation, archive layout, binary symbols and libraries."""

import re
import subprocess
import zipfile
from pathlib import Path

from fmpy import read_model_description
from fmpy.validation import validate_fmu


def test_fmpy_validation_finds_no_problems(fmu_path):
    assert validate_fmu(str(fmu_path)) == []


def test_archive_layout(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        names = z.namelist()
        assert "modelDescription.xml" in names
        for binary in ["linux64/ProtectionValve.so", "win64/ProtectionValve.dll",
                       "aarch64-linux/ProtectionValve.so"]:
            assert f"binaries/{binary}" in names
        assert "documentation/index.html" in names
        for info in z.infolist():
            assert not info.filename.startswith(("/", "./")) and "\\" not in info.filename
            assert info.compress_type in (zipfile.ZIP_STORED, zipfile.ZIP_DEFLATED)
            # no symlinks: the unix mode in the upper 16 bits of external_attr
            assert (info.external_attr >> 16) & 0o170000 != 0o120000, info.filename
        html = z.read("documentation/index.html").decode()
        assert "sigmaC" in html and "Rodas5P" in html


def test_every_variable_has_a_description_and_reals_have_units(fmu_path):
    md = read_model_description(str(fmu_path))
    dimensionless = {"alphaMV", "alphaPV", "alphaS", "alphaLine", "kappa", "N", "zetaPVlim", "zetaMVlim"}
    for v in md.modelVariables:
        assert v.description, v.name
        if v.type == "Real" and v.name not in dimensionless:
            assert v.unit, v.name
    flags = md.coSimulation
    assert flags.canGetAndSetFMUstate and flags.canSerializeFMUstate
    assert flags.canHandleVariableCommunicationStepSize
    assert flags.canNotUseMemoryManagementFunctions
    assert not flags.canInterpolateInputs and flags.providesDirectionalDerivative
    assert flags.maxOutputDerivativeOrder == 1
    assert md.defaultExperiment.stopTime == "20" and md.defaultExperiment.stepSize == "1e-3"
    cats = [c.name for c in md.logCategories]
    assert cats == ["logEvents", "logSolver", "logStatusWarning", "logStatusDiscard",
                    "logStatusError", "logStatusFatal", "logAll"]


def test_only_fmi2_symbols_and_only_system_libraries(fmu, tmp_path):
    so = f"{fmu.dir}/binaries/linux64/ProtectionValve.so"
    syms = subprocess.run(["nm", "-D", "--defined-only", so], capture_output=True, text=True, check=True)
    names = [line.split()[-1] for line in syms.stdout.splitlines() if line.strip()]
    assert len(names) == 44, names
    assert all(n.startswith("fmi2") for n in names), names
    libs = subprocess.run(["ldd", so], capture_output=True, text=True, check=True).stdout
    found = set(re.findall(r"^\s*(\S+)", libs, re.M))
    allowed = {"linux-vdso.so.1", "libc.so.6", "libm.so.6", "libpthread.so.0", "libdl.so.2",
               "ld-linux-x86-64.so.2", "/lib64/ld-linux-x86-64.so.2"}
    assert found <= allowed, found - allowed


def test_linux_binaries_need_no_glibc_newer_than_2_17_as_the_book_states(fmu):
    platforms = (Path(__file__).resolve().parents[2] / "docs" / "platforms.md").read_text()
    for platform in ["linux64", "aarch64-linux"]:
        so = f"{fmu.dir}/binaries/{platform}/ProtectionValve.so"
        out = subprocess.run(["readelf", "--dyn-syms", "-W", so], capture_output=True, text=True,
                             check=True).stdout
        versions = {tuple(int(x) for x in m.split(".")) for m in re.findall(r"@GLIBC_([0-9.]+)", out)}
        assert versions and max(versions) <= (2, 17), (platform, max(versions))
    assert "glibc 2.17 or newer" in platforms


def test_packaging_is_reproducible(tmp_path):
    """The same build packs to the same bytes (fixed order, timestamps and permissions)."""
    root = __import__("pathlib").Path(__file__).resolve().parents[2]
    tool = root / "target" / "release" / "package-fmu"
    outs = []
    for i in range(2):
        out = tmp_path / f"fmu{i}.fmu"
        subprocess.run([str(tool), "--extra", str(root / "extra"), "--out", str(out)],
                       check=True, capture_output=True)
        outs.append(out.read_bytes())
    assert outs[0] == outs[1]
    with zipfile.ZipFile(tmp_path / "fmu0.fmu") as z:
        assert all(i.date_time == (1980, 1, 1, 0, 0, 0) for i in z.infolist())


def _requirements(path, seen=None):
    """The package names a requirements file installs, following its `-r` includes."""
    names = set()
    for line in path.read_text().splitlines():
        line = line.split("#")[0].strip()
        if line.startswith("-r "):
            names |= _requirements(path.parent / line[3:].strip())
        elif line:
            names.add(line.split("==")[0].strip().lower())
    return names


def test_building_and_the_demo_install_only_what_they_need():
    """`./run build` installs requirements/build.txt and `./run demo` requirements/demo.txt:
    neither the test tools nor the engines of the studies and the second importers."""
    root = Path(__file__).resolve().parents[2]
    build = _requirements(root / "requirements" / "build.txt")
    demo = _requirements(root / "requirements" / "demo.txt")
    everything = _requirements(root / "requirements.txt")
    assert build == {"fmpy", "numpy", "ziglang", "cargo-zigbuild"}, build
    assert demo == build | {"matplotlib"}, demo
    assert demo < everything and {"dask", "distributed", "libcosimpy", "ecospy", "pytest"} <= everything
    run = (root / "run").read_text()
    assert 'venv "${VENV_LEVEL:-build}"' in run and "VENV_LEVEL=demo build" in run
