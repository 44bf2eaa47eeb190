"""The macOS binaries: every FMU that ships Windows binaries ships darwin ones (FMI 2.0: one
universal `binaries/darwin64`; FMI 3.0: `x86_64-darwin` and `aarch64-darwin`), and each
passes the Mach-O checks `package-*` makes before it packs (`packaging/src/macho.rs`, run here
through `check-binary` on the files inside the FMUs): the standard's functions and nothing
else exported, stripped, only libSystem loaded and only its symbols needed, the minimum
macOS, the install name, the arm64 signature's page hashes. Nothing here can load a Mach-O
binary: these are declared and checked, not run. The checks are shown to fail on a binary
with one exported symbol too many and on one linked against a library beside libSystem."""

import os
import subprocess
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
CHECK = ROOT / "target" / "release" / "check-binary"
SDK = ROOT / "target" / "darwin-sdk"
FMUS = ["ProtectionValve", "PressureLimiter", "Compressor", "BrakeCircuit", "MultiCircuitValve",
        "MultiCircuitValve5", "PressureController"]
FOLDERS = {"fmi2": ["darwin64"], "fmi3": ["x86_64-darwin", "aarch64-darwin"]}


def fmu_path(name, standard):
    return ROOT / "target" / "fmu" / ("fmi3" if standard == "fmi3" else "") / f"{name}.fmu"


def check(platform, path, identifier, standard):
    r = subprocess.run([str(CHECK), platform, str(path), identifier, standard], capture_output=True,
                       text=True)
    assert r.returncode in (0, 1), r.stderr
    return [line for line in r.stdout.splitlines() if line.strip()]


@pytest.fixture(scope="module", autouse=True)
def built():
    if not CHECK.is_file() or not fmu_path("ProtectionValve", "fmi2").is_file():
        pytest.fail("build first: ./run build")


@pytest.mark.parametrize("standard", ["fmi2", "fmi3"])
@pytest.mark.parametrize("name", FMUS)
def test_every_fmu_with_windows_binaries_carries_darwin_ones_that_pass_the_checks(name, standard, tmp_path):
    with zipfile.ZipFile(fmu_path(name, standard)) as z:
        names = z.namelist()
        win = "win64" if standard == "fmi2" else "x86_64-windows"
        assert f"binaries/{win}/{name}.dll" in names
        for folder in FOLDERS[standard]:
            member = f"binaries/{folder}/{name}.dylib"
            assert member in names, f"{name} ({standard}) has no {member}"
            z.extract(member, tmp_path)
            assert check(folder, tmp_path / member, name, standard) == [], member


def test_the_test_fmu_ships_no_darwin_binary():
    """FirstOrderLag ships linux64 alone, as before."""
    with zipfile.ZipFile(fmu_path("FirstOrderLag", "fmi2")) as z:
        assert [n for n in z.namelist() if n.startswith("binaries/")] == [
            "binaries/linux64/FirstOrderLag.so"]


def _exports(name="ProtectionValve"):
    """The FMI 2.0 functions, from the shipped linux64 binary's dynamic symbols."""
    with zipfile.ZipFile(fmu_path(name, "fmi2")) as z:
        so = z.read(f"binaries/linux64/{name}.so")
    tmp = ROOT / "target" / "darwin-check" / "valve.so"
    tmp.parent.mkdir(parents=True, exist_ok=True)
    tmp.write_bytes(so)
    out = subprocess.run(["nm", "-D", "--defined-only", str(tmp)], capture_output=True, text=True,
                         check=True).stdout
    names = sorted(line.split()[-1] for line in out.splitlines() if " T " in line)
    assert len(names) == 44 and all(n.startswith("fmi2") for n in names)
    return names


def _link(tmp_path, source, extra_args=(), sdk=SDK):
    """A small arm64 dylib linked the way ./run build links the FMUs."""
    src = tmp_path / "lib.rs"
    src.write_text(source)
    out = tmp_path / "Test.dylib"
    sysroot = subprocess.run(["rustc", "--print", "sysroot"], capture_output=True, text=True,
                             check=True).stdout.strip()
    host = next(line.split()[1] for line in subprocess.run(["rustc", "-vV"], capture_output=True,
                text=True, check=True).stdout.splitlines() if line.startswith("host:"))
    lld = Path(sysroot) / "lib" / "rustlib" / host / "bin" / "rust-lld"
    env = dict(os.environ, SDKROOT=str(sdk), MACOSX_DEPLOYMENT_TARGET="11.0")
    cmd = ["rustc", "--edition", "2021", "--crate-type", "cdylib", "--target", "aarch64-apple-darwin",
           "-O", "-C", "panic=abort", "-C", "strip=symbols", "-C", f"linker={lld}",
           "-C", "linker-flavor=ld64.lld", "-C", "link-arg=-install_name",
           "-C", "link-arg=@rpath/Test.dylib", *extra_args, "-o", str(out), str(src)]
    r = subprocess.run(cmd, capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    return out


def _functions(names):
    return "".join(f'#[no_mangle]\npub extern "C" fn {n}() -> i32 {{ 0 }}\n' for n in names)


def test_the_checks_pass_a_good_binary_and_fail_on_one_extra_exported_symbol(tmp_path):
    names = _exports()
    (tmp_path / "good").mkdir()
    good = _link(tmp_path / "good", _functions(names))
    assert check("aarch64-darwin", good, "Test", "fmi2") == []
    (tmp_path / "extra").mkdir()
    extra = _link(tmp_path / "extra", _functions(names + ["fmi2Extra"]))
    problems = check("aarch64-darwin", extra, "Test", "fmi2")
    assert len(problems) == 1 and "exports 1 symbols beyond the 44 functions" in problems[0], problems
    assert "_fmi2Extra" in problems[0]


def test_the_checks_fail_on_a_binary_linked_against_a_library_beside_libsystem(tmp_path):
    """libz as a text stub beside libSystem's, and a function that calls into it."""
    sdk = tmp_path / "sdk"
    (sdk / "usr" / "lib").mkdir(parents=True)
    for f in (SDK / "usr" / "lib").iterdir():
        (sdk / "usr" / "lib" / f.name).symlink_to(f.resolve())
    (sdk / "usr" / "lib" / "libz.tbd").write_text(
        "--- !tapi-tbd\ntbd-version: 4\ntargets: [ arm64-macos ]\n"
        "install-name: '/usr/lib/libz.1.dylib'\nexports:\n"
        "  - targets: [ arm64-macos ]\n    symbols: [ _zlibVersion ]\n...\n")
    source = _functions(_exports()[1:]) + (
        '#[link(name = "z")]\nextern "C" { fn zlibVersion() -> *const u8; }\n'
        f'#[no_mangle]\npub extern "C" fn {_exports()[0]}() -> i32 {{ unsafe {{ *zlibVersion() as i32 }} }}\n')
    out = _link(tmp_path, source, sdk=sdk)
    problems = check("aarch64-darwin", out, "Test", "fmi2")
    assert any("loads /usr/lib/libz.1.dylib; only /usr/lib/libSystem.B.dylib is allowed" in p
               for p in problems), problems
    assert any("needs 1 symbols that libSystem does not export" in p and "_zlibVersion" in p
               for p in problems), problems


def test_the_checks_fail_on_a_changed_page_and_a_missing_slice(tmp_path):
    """A byte flipped in the arm64 code breaks its page hash; a thin file is no darwin64."""
    with zipfile.ZipFile(fmu_path("ProtectionValve", "fmi3")) as z:
        arm = z.read("binaries/aarch64-darwin/ProtectionValve.dylib")
        intel = z.read("binaries/x86_64-darwin/ProtectionValve.dylib")
    broken = bytearray(arm)
    broken[0x4000] ^= 1
    (tmp_path / "arm.dylib").write_bytes(bytes(broken))
    problems = check("aarch64-darwin", tmp_path / "arm.dylib", "ProtectionValve", "fmi3")
    assert problems and all("does not match its hash" in p for p in problems), problems
    (tmp_path / "intel.dylib").write_bytes(intel)
    problems = check("darwin64", tmp_path / "intel.dylib", "ProtectionValve", "fmi3")
    assert any("expected [\"x86_64\", \"arm64\"]" in p for p in problems), problems
