# Toolchains and builds for every platform the FMU ships for; sourced by ./run.
#   linux64        x86_64-unknown-linux-gnu, linked by zig (cargo-zigbuild) against glibc 2.17
#   win64          x86_64-pc-windows-gnu, linked by MinGW-w64
#   aarch64-linux  aarch64-unknown-linux-gnu, linked by zig against glibc 2.17
#   darwin64       x86_64-apple-darwin (macOS 10.12) and aarch64-apple-darwin (11.0), linked by
#                  rustc's rust-lld as ld64 against the libSystem.tbd that zig ships, merged
#                  into one universal binary by llvm-lipo (FMI 3.0: x86_64-darwin and
#                  aarch64-darwin, one each)
# The tools come from the package registries: rustup targets, Debian packages, and zig and
# cargo-zigbuild from PyPI (requirements.txt, in .venv). A missing tool that cannot be
# installed stops the build with its name; the FMU is never packed with fewer platforms.

CROSS_TARGETS="x86_64-pc-windows-gnu aarch64-unknown-linux-gnu x86_64-apple-darwin aarch64-apple-darwin"

# apt_need PROBE PACKAGE [PROBE PACKAGE ...]: install each PACKAGE whose PROBE (a command, or
# an absolute path) is missing.
apt_need() {
  local missing=()
  while [ $# -gt 0 ]; do
    local probe="$1" pkg="$2"
    shift 2
    if [[ "$probe" == /* ]]; then
      [ -e "$probe" ] || missing+=("$pkg")
    else
      command -v "$probe" >/dev/null 2>&1 || missing+=("$pkg")
    fi
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  if [ "$(id -u)" -ne 0 ]; then
    echo "missing: ${missing[*]}; install them with: sudo apt-get install ${missing[*]}" >&2
    exit 1
  fi
  echo "== installing ${missing[*]}"
  apt-get update -q >/dev/null
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q "${missing[@]}" >/dev/null
}

build_tools() {
  apt_need readelf binutils x86_64-w64-mingw32-gcc gcc-mingw-w64-x86-64 \
    x86_64-w64-mingw32-objdump binutils-mingw-w64-x86-64 llvm-lipo-14 llvm-14
  local installed
  installed="$(rustup target list --installed)"
  for t in $CROSS_TARGETS; do
    if ! grep -qx "$t" <<<"$installed"; then
      echo "== adding the Rust target $t"
      rustup target add "$t"
    fi
  done
  if [ ! -x .venv/bin/cargo-zigbuild ]; then
    echo "cargo-zigbuild is missing from .venv (requirements.txt)" >&2
    exit 1
  fi
}

test_tools() {
  apt_need valgrind valgrind nm binutils wine wine64 qemu-aarch64 qemu-user \
    /usr/aarch64-linux-gnu/lib/ld-linux-aarch64.so.1 libc6-arm64-cross \
    /usr/lib/x86_64-linux-gnu/libtbb.so.12 libtbb12 \
    /usr/bin/chromium chromium /usr/bin/chromedriver chromium-driver
}

# The release library of every platform, where package-fmu looks for it.
build_platforms() {
  echo "== building linux64 (glibc 2.17; with the test FMU), aarch64-linux (glibc 2.17) and win64 binaries of every FMU"
  # The native target's flags go here, not in .cargo/config.toml, where they would also
  # apply to the native build.
  CARGO_TARGET_X86_64_UNKNOWN_LINUX_GNU_RUSTFLAGS='-C strip=symbols -C link-arg=-Wl,-rpath,$ORIGIN' \
    cargo zigbuild --release --lib -p protection_valve -p first_order_lag -p pressure_limiter -p air_compressor -p brake_circuit \
      -p multi_circuit_valve -p multi_circuit_valve5 -p pressure_controller --target x86_64-unknown-linux-gnu.2.17
  cargo zigbuild --release --lib -p protection_valve -p pressure_limiter -p air_compressor -p brake_circuit \
    -p multi_circuit_valve -p multi_circuit_valve5 -p pressure_controller --target aarch64-unknown-linux-gnu.2.17
  cargo build --release --lib -p protection_valve -p pressure_limiter -p air_compressor -p brake_circuit \
    -p multi_circuit_valve -p multi_circuit_valve5 -p pressure_controller --target x86_64-pc-windows-gnu
  # The FMI 3.0 binaries: crates of their own over the models built without their FMI 2.0
  # functions, in builds of their own (one build would unify the features and put both
  # standards' functions into every binary).
  echo "== building the FMI 3.0 binaries of every FMU, for the same platforms"
  local fmi3=(-p protection_valve_fmi3 -p pressure_limiter_fmi3 -p air_compressor_fmi3 -p brake_circuit_fmi3
    -p multi_circuit_valve_fmi3 -p multi_circuit_valve5_fmi3 -p pressure_controller_fmi3)
  CARGO_TARGET_X86_64_UNKNOWN_LINUX_GNU_RUSTFLAGS='-C strip=symbols -C link-arg=-Wl,-rpath,$ORIGIN' \
    cargo zigbuild --release --lib "${fmi3[@]}" -p first_order_lag_fmi3 --target x86_64-unknown-linux-gnu.2.17
  cargo zigbuild --release --lib "${fmi3[@]}" --target aarch64-unknown-linux-gnu.2.17
  cargo build --release --lib "${fmi3[@]}" --target x86_64-pc-windows-gnu
  build_darwin
}

# The macOS SDK stand-in the darwin links need: zig's libSystem.tbd (the text stub of
# /usr/lib/libSystem.B.dylib) without its arm64e.x1 targets, which rust-lld does not know, and
# libc, libm and libiconv as the same stub (the libc crate links them by name).
DARWIN_SDK=target/darwin-sdk
darwin_sdk() {
  local zig_tbd
  zig_tbd="$("$PY" -c 'import ziglang, pathlib; print(pathlib.Path(ziglang.__file__).parent / "lib/libc/darwin/libSystem.tbd")')"
  [ -f "$zig_tbd" ] || { echo "no libSystem.tbd in the ziglang package ($zig_tbd)" >&2; exit 1; }
  mkdir -p "$DARWIN_SDK/usr/lib"
  "$PY" - "$zig_tbd" "$DARWIN_SDK/usr/lib/libSystem.tbd" <<'PYEOF'
import re, sys
text = open(sys.argv[1]).read()
text = re.sub(r",\s*arm64e\.x1-[a-z]+", "", text)
text = re.sub(r"arm64e\.x1-[a-z]+,\s*", "", text)
open(sys.argv[2], "w").write(text)
PYEOF
  for lib in libc libm libiconv; do ln -sf libSystem.tbd "$DARWIN_SDK/usr/lib/$lib.tbd"; done
}

# The darwin binaries of every FMU that ships Windows ones, both standards: each crate linked
# with its own install name (cargo rustc passes it to that crate's link alone, so that the
# dependencies stay built once), then the FMI 2.0 pair merged into target/darwin64/release.
DARWIN_CRATES="protection_valve:ProtectionValve pressure_limiter:PressureLimiter air_compressor:Compressor brake_circuit:BrakeCircuit multi_circuit_valve:MultiCircuitValve multi_circuit_valve5:MultiCircuitValve5 pressure_controller:PressureController"
build_darwin() {
  echo "== building x86_64-apple-darwin (macOS 10.12) and aarch64-apple-darwin (11.0) binaries of every FMU"
  darwin_sdk
  local lld sdk
  lld="$(rustc --print sysroot)/lib/rustlib/$(rustc -vV | sed -n 's/^host: //p')/bin/rust-lld"
  sdk="$PWD/$DARWIN_SDK"
  local entry crate id suffix
  for entry in $DARWIN_CRATES; do
    crate="${entry%%:*}" id="${entry#*:}"
    for suffix in "" _fmi3; do
      for target in x86_64-apple-darwin aarch64-apple-darwin; do
        local floor=10.12
        [ "$target" = aarch64-apple-darwin ] && floor=11.0
        SDKROOT="$sdk" MACOSX_DEPLOYMENT_TARGET=$floor \
          cargo rustc --quiet --release --lib -p "$crate$suffix" --target $target \
            --config "target.$target.linker='$lld'" -- -C linker-flavor=ld64.lld -C strip=symbols \
            -C link-arg=-install_name -C "link-arg=@rpath/$id.dylib"
      done
    done
    mkdir -p target/darwin64/release
    llvm-lipo-14 -create "target/x86_64-apple-darwin/release/lib$crate.dylib" \
      "target/aarch64-apple-darwin/release/lib$crate.dylib" -output "target/darwin64/release/lib$crate.dylib"
  done
}

# The Rust C-boundary tests on the other platforms: under Wine and under qemu-aarch64.
test_platforms() {
  echo "== the C-boundary tests under Wine (win64)"
  # one Wine server for all the programs (tests/platform/wine-runner says why), stopped after them
  export WINESERVER_PERSIST=60
  cargo test --release --target x86_64-pc-windows-gnu --test fmi_api --test coupling
  cargo test --release --target x86_64-pc-windows-gnu -p pressure_limiter -p air_compressor -p brake_circuit -p pressure_controller \
    --test fmi_api --test behaviour
  unset WINESERVER_PERSIST
  WINEPREFIX="${WINEPREFIX:-$PWD/target/wine}" wineserver -k 2>/dev/null || true
  echo "== the C-boundary tests under qemu-aarch64 (aarch64-linux)"
  cargo-zigbuild test --release --target aarch64-unknown-linux-gnu.2.17 --test fmi_api --test coupling
  cargo-zigbuild test --release --target aarch64-unknown-linux-gnu.2.17 -p pressure_limiter -p air_compressor \
    -p brake_circuit -p pressure_controller --test fmi_api --test behaviour
}
