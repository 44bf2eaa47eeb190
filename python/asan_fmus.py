"""AddressSanitizer runs of the fmpy tests (./run asan).

python/asan_fmus.py build OUT_DIR NAME=SO [NAME=SO ...]
    the FMUs of target/fmu with their linux64 binary replaced by an AddressSanitizer build
    (NAME: the FMU's model identifier; fmi3/NAME: its FMI 3.0 FMU, whose binary is
    x86_64-linux's)
python/asan_fmus.py check LOG
    fail on a sanitizer error, or on a leak report whose allocation passed through an FMU's
    binary (the Python interpreter's own leftovers at exit are not the FMUs')
"""

import re
import sys
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FMU_BINARY = re.compile(r"binaries/(?:linux64|x86_64-linux)/(\w+)\.so")


def build(out, pairs):
    out.mkdir(parents=True, exist_ok=True)
    for arg in pairs:
        name, so = arg.split("=", 1)
        src = ROOT / "target" / "fmu" / f"{name}.fmu"
        folder, _, identifier = name.rpartition("/")
        platform = "x86_64-linux" if folder == "fmi3" else "linux64"
        member = f"binaries/{platform}/{identifier}.so"
        (out / folder).mkdir(parents=True, exist_ok=True)
        with zipfile.ZipFile(src) as zin, zipfile.ZipFile(out / f"{name}.fmu", "w", zipfile.ZIP_DEFLATED) as zout:
            for item in zin.infolist():
                data = Path(so).read_bytes() if item.filename == member else zin.read(item)
                zout.writestr(item, data)
        print(f"{out / (name + '.fmu')}: {member} from {so}")


def check(log_path):
    log = Path(log_path).read_text(errors="replace")
    errors = log.count("ERROR: AddressSanitizer")
    reports = [b.split("\n\n")[0] for b in re.split(r"\n(?=(?:Direct|Indirect) leak)", log)
               if b.startswith(("Direct leak", "Indirect leak"))]
    ours = [r for r in reports if FMU_BINARY.search(r)]
    print(f"{log_path}: {errors} sanitizer errors; {len(reports)} leak reports at exit, "
          f"{len(ours)} with an allocation through an FMU")
    for r in ours[:5]:
        print(r)
    if errors or ours:
        sys.exit(1)


def main():
    if len(sys.argv) >= 3 and sys.argv[1] == "build":
        build(Path(sys.argv[2]), sys.argv[3:])
    elif len(sys.argv) == 3 and sys.argv[1] == "check":
        check(sys.argv[2])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
