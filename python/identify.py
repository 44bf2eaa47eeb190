"""`./run identify SPEC.json`: fit parameters of the valve to measurements (see
python/pvfmu/identify.py for the specification and the method).

  ./run identify SPEC.json [--fmu FMU] [--out DIR] [--workers N]
  ./run identify synthesize SCENARIO OUT.csv --set NAME=VALUE ... --noise OUTPUT=SD ...
                 [--seed N] [--rate HZ] [--stop SECONDS]
      measurements made by the FMU itself, with white noise

Exit status: 0 fitted, 2 unusable input (nothing written), 3 a set the data cannot
determine (result.json and report.md say which combination).
"""

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from pvfmu import identify as ident  # noqa: E402
from pvfmu.runner import Fmu  # noqa: E402

FMU = Path(__file__).resolve().parents[1] / "target" / "fmu" / "ProtectionValve.fmu"


def pairs(items, what):
    out = {}
    for item in items or []:
        name, sep, value = item.partition("=")
        if not sep:
            raise ident.IdentifyError(f"{what} {item!r}: expected NAME=VALUE")
        try:
            out[name] = float(value)
        except ValueError:
            raise ident.IdentifyError(f"{what} {item!r}: {value!r} is not a number") from None
    return out


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    try:
        if argv and argv[0] == "synthesize":
            ap = argparse.ArgumentParser(prog="./run identify synthesize")
            ap.add_argument("scenario")
            ap.add_argument("out")
            ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE")
            ap.add_argument("--noise", action="append", default=[], metavar="OUTPUT=SD")
            ap.add_argument("--seed", type=int, default=1)
            ap.add_argument("--rate", type=float, default=1000.0)
            ap.add_argument("--stop", type=float)
            ap.add_argument("--fmu", default=str(FMU))
            a = ap.parse_args(argv[1:])
            noise = pairs(a.noise, "--noise")
            if not noise:
                raise ident.IdentifyError("--noise: give at least one measured output, OUTPUT=SD")
            out = ident.synthesize(a.fmu, a.scenario, pairs(a.set, "--set"), noise, a.seed, a.out,
                                   rate=a.rate, stop_time=a.stop)
            print(f"wrote {out}")
            return 0
        ap = argparse.ArgumentParser(prog="./run identify", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
        ap.add_argument("spec")
        ap.add_argument("--fmu", default=str(FMU))
        ap.add_argument("--out", help="results folder (default results/identify/NAME)")
        ap.add_argument("--workers", type=int)
        a = ap.parse_args(argv)
        fmu = Fmu(a.fmu)
        try:
            spec = ident.Spec.load(a.spec, ident.Variables(fmu.md))
        finally:
            fmu.close()
        rep = ident.identify(spec, a.fmu, a.out, workers=a.workers)
    except ident.IdentifyError as e:
        print(f"identify: {e}", file=sys.stderr)
        return 2
    except ident.Undetermined as e:
        print(f"identify: refused: {e}", file=sys.stderr)
        return 3
    print(Path(a.out or ident.RESULTS / spec.name) / "report.md")
    print(open(Path(a.out or ident.RESULTS / spec.name) / "report.md").read())
    return 0


if __name__ == "__main__":
    sys.exit(main())
