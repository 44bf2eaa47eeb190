"""Users' own runs of the ProtectionValve FMU.

    ./run sim [--scenario NAME|FILE] [--stop T] [--step H] [--tolerance R]
              [--set NAME=VALUE ...] [--input IN.csv] [--output OUT.csv] [--vars a,b,c]

`--set` overrides parameters and start values (names as in modelDescription.xml); `--input` is a
CSV with a `time` column and input columns (duplicate a time stamp for a step change); the
result CSV has `time` and the chosen variables. Without --scenario the FMU's defaults (the
paper's fill-up) apply.
"""

import argparse
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))

from pvfmu.experiment import input_table  # noqa: E402
from pvfmu.scenario import Scenario  # noqa: E402

FMU = ROOT / "target" / "fmu" / "ProtectionValve.fmu"
DEFAULT_VARS = "p1,p2,p3,xPV,xMV,I,T1,T2,T3"


class UsageError(Exception):
    pass


def parse_sets(items, variables):
    out = {}
    for item in items:
        if "=" not in item:
            raise UsageError(f"--set {item!r}: expected NAME=VALUE")
        name, text = item.split("=", 1)
        name = name.strip()
        v = variables.get(name)
        if v is None:
            raise UsageError(f"--set {item!r}: unknown variable {name!r}")
        if v.causality not in ("parameter", "input") and v.initial != "exact":
            raise UsageError(f"--set {item!r}: {name} is calculated by the FMU and cannot be set")
        try:
            value = float(text)
        except ValueError:
            raise UsageError(f"--set {item!r}: value {text!r} for {name} is not a number") from None
        if not np.isfinite(value):
            raise UsageError(f"--set {item!r}: value for {name} is not finite")
        out[name] = value
    return out


def read_input(path, variables):
    try:
        arr = np.genfromtxt(path, delimiter=",", names=True, deletechars="", dtype=np.float64)
    except OSError as e:
        raise UsageError(f"--input {path}: {e}") from None
    names = arr.dtype.names or ()
    if not names or names[0] != "time":
        raise UsageError(f"--input {path}: the first column must be 'time'")
    for n in names[1:]:
        v = variables.get(n)
        if v is None or v.causality != "input":
            raise UsageError(f"--input {path}: column {n!r} is not an input of the FMU")
    if np.isnan(arr.view((np.float64, len(names)))).any():
        raise UsageError(f"--input {path}: non-numeric or missing values")
    return arr


def main(argv=None):
    ap = argparse.ArgumentParser(prog="./run sim", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scenario", help="scenario name or JSON file to start from")
    ap.add_argument("--stop", type=float, help="stop time [s]")
    ap.add_argument("--step", type=float, default=1e-3, help="communication step [s] (default 1e-3)")
    ap.add_argument("--tolerance", type=float, default=None, help="relative tolerance (default 1e-6)")
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE")
    ap.add_argument("--input", help="input CSV")
    ap.add_argument("--output", default="-", help="result CSV (default: standard output)")
    ap.add_argument("--vars", default=DEFAULT_VARS, help=f"output variables (default {DEFAULT_VARS})")
    args = ap.parse_args(argv)
    try:
        from fmpy import read_model_description, simulate_fmu

        if not FMU.exists():
            raise UsageError(f"{FMU} is missing: run ./run build")
        md = read_model_description(str(FMU))
        variables = {v.name: v for v in md.modelVariables}
        scn = Scenario.load(args.scenario) if args.scenario else None
        values = {}
        if scn:
            values.update(scn.parameters)
            values.update(scn.start)
        values.update(parse_sets(args.set, variables))
        out_vars = [v.strip() for v in args.vars.split(",") if v.strip()]
        for v in out_vars:
            if v not in variables:
                raise UsageError(f"--vars: unknown variable {v!r}")
        for name, x in [("--step", args.step), ("--stop", args.stop), ("--tolerance", args.tolerance)]:
            if x is not None and not (np.isfinite(x) and x > 0):
                raise UsageError(f"{name} must be a positive number, got {x}")
        stop = args.stop or (scn.stop_time if scn else 20.0)
        inp = read_input(args.input, variables) if args.input else (input_table(scn) if scn else None)
        res = simulate_fmu(str(FMU), start_time=0.0, stop_time=stop, output_interval=args.step,
                           relative_tolerance=args.tolerance, start_values=values, input=inp,
                           output=out_vars)
    except UsageError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except Exception as e:  # the FMU or fmpy refused: say what and stop
        print(f"error: simulation failed: {e}", file=sys.stderr)
        return 1
    header = "time," + ",".join(out_vars)
    lines = [header] + [",".join(f"{x:.10g}" for x in row) for row in res.tolist()]
    text = "\n".join(lines) + "\n"
    if args.output == "-":
        sys.stdout.write(text)
    else:
        Path(args.output).write_text(text)
        print(f"wrote {args.output} ({len(res)} rows)", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
