"""The identification bench (printed, never asserted): each case of identification/cases.json
fitted over SEEDS noise seeds. Prints, per parameter, the spread of the estimates against
the standard errors the fits report (their ratio should be near 1), how many estimates lie
within 3 standard errors of the truth, and the wall time of each fit on this machine.
Usage, after `./run build`: `.venv/bin/python python/identify_bench.py [SEEDS] [CASE ...]`.
The measurements and results of each seed go to target/identify-bench/."""

import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from pvfmu import identify as ident  # noqa: E402
from pvfmu import identify_cases  # noqa: E402
from pvfmu.runner import Fmu  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
FMU = ROOT / "target" / "fmu" / "ProtectionValve.fmu"


def main():
    arg = sys.argv[1] if len(sys.argv) > 1 else "20"
    seed_list = [int(v) for v in arg.split(",")] if "," in arg else list(range(1, int(arg) + 1))
    seeds = len(seed_list)
    names = sys.argv[2:] or list(identify_cases.cases())
    fmu = Fmu(FMU)
    variables = ident.Variables(fmu.md)
    out = ROOT / "target" / "identify-bench"
    out.mkdir(parents=True, exist_ok=True)
    for name in names:
        case = identify_cases.cases()[name]
        truth = case["truth"]
        est, se, walls, best, refused = [], [], [], [], 0
        for seed in seed_list:
            with tempfile.TemporaryDirectory() as d:
                spec_path = identify_cases.prepare(FMU, name, seed, d)
                spec = ident.Spec.load(spec_path, variables)
                try:
                    rep = ident.identify(spec, FMU, out / f"{name}-seed{seed}")
                except ident.Undetermined as e:
                    print(f"{name} seed {seed}: refused: {e}", flush=True)
                    refused += 1
                    continue
            p = rep["parameters"]
            est.append([p[k]["estimate"] for k in truth])
            se.append([p[k]["stderr"] for k in truth])
            walls.append(rep["wall_seconds"])
            best.append(rep["optimizer"]["best_start"])
            z = [(p[k]["estimate"] - truth[k]) / p[k]["stderr"] for k in truth]
            print(f"{name} seed {seed}: {rep['wall_seconds']:.1f} s, start {best[-1]} best, "
                  f"(estimate - truth)/stderr: {', '.join(f'{k} {v:+.2f}' for k, v in zip(truth, z))}",
                  flush=True)
        est, se = np.array(est), np.array(se)
        print(f"\n{name}: {seeds} seeds, {refused} refused; each fit {min(walls):.1f}-{max(walls):.1f} s (median "
              f"{np.median(walls):.1f}) on 2 Dask workers")
        print("| parameter | truth | mean estimate | spread of the estimates (sd) | mean reported stderr "
              "| spread / stderr | within 3 stderr |")
        print("|---|---|---|---|---|---|---|")
        for j, k in enumerate(truth):
            spread, mean_se = est[:, j].std(ddof=1), se[:, j].mean()
            within = int(np.sum(np.abs(est[:, j] - truth[k]) <= 3 * se[:, j]))
            print(f"| `{k}` | {truth[k]:.6g} | {est[:, j].mean():.6g} | {spread:.3g} | {mean_se:.3g} | "
                  f"{spread / mean_se:.2f} | {within} of {seeds} |")
        print(flush=True)
    fmu.close()


if __name__ == "__main__":
    main()
