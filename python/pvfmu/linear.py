"""The linearised valve at an operating point, through fmpy and the FMU's directional
derivatives only (no finite differences): dx/dt = A dx + B dU + Bd dd, y = C dx + D dU + Dd dd,
for the states q of (37), the input U, the disturbances d of (38) and the outputs
y = [p1, p2, p3, I]. Written as CSV and .npz with a report: eigenvalues, stiffness ratio,
damping of each mode, and B against the paper's input-affine (43), B(q) = R_sum(xMV)/N^2 in
the current row.

The operating point is a scenario and a time (the FMU is run there in co-simulation), or
states, inputs and parameters (set as start values). `equilibrium` finds the magnet valve's
two rest points (released, energised) with the valve shut and no flows, by Newton's method on
the FMU's own `der(...)` and directional derivatives.
"""

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .runner import Fmu, Log
from .scenario import INPUTS, Scenario

STATES = ["m1", "p1", "m2", "p2", "m3", "p3", "xPV", "vPV", "xMV", "vMV", "I"]
DISTURBANCES = [k for k in INPUTS if k != "U"]
OUTPUTS = ["p1", "p2", "p3", "I"]
MU0 = 4e-7 * math.pi


@dataclass
class Linearisation:
    """(A, B, Bd, C, D, Dd) at a point, with the point and what the report needs."""
    A: np.ndarray
    B: np.ndarray
    Bd: np.ndarray
    C: np.ndarray
    D: np.ndarray
    Dd: np.ndarray
    x: np.ndarray
    u: dict
    derivative: np.ndarray
    b_formula: float
    r_sum: float
    label: str = ""
    mode: dict = field(default_factory=dict)

    @property
    def eigenvalues(self):
        return np.linalg.eigvals(self.A)

    def stiffness_ratio(self):
        """Largest over smallest decay rate among the modes that decay."""
        re = -self.eigenvalues.real
        decaying = re[re > 1e-9 * max(re.max(), 1.0)]
        return decaying.max() / decaying.min() if len(decaying) else float("nan")

    def report(self):
        lines = [f"# Linearisation: {self.label}", ""]
        lines.append("operating point: " + ", ".join(f"{k} = {v:.6g}" for k, v in zip(STATES, self.x)))
        lines.append("inputs: " + ", ".join(f"{k} = {v:.6g}" for k, v in self.u.items()))
        lines.append("hybrid mode: " + ", ".join(f"{k} = {v}" for k, v in self.mode.items()))
        lines.append("dx/dt at the point: " + ", ".join(f"{k} {v:.3g}" for k, v in zip(STATES, self.derivative)))
        lines.append("")
        lines.append("eigenvalue | real part (1/s) | imaginary (rad/s) | damping ratio | time constant (s)")
        lines.append("---|---|---|---|---")
        for k, lam in enumerate(sorted(self.eigenvalues, key=lambda z: (z.real, z.imag))):
            mag = abs(lam)
            zeta = f"{-lam.real / mag:.4f}" if mag > 0 else "-"
            tau = f"{-1.0 / lam.real:.3e}" if lam.real < 0 else "-"
            lines.append(f"{k + 1} | {lam.real:.6g} | {lam.imag:.6g} | {zeta} | {tau}")
        lines.append("")
        lines.append(f"stiffness ratio (fastest over slowest decay): {self.stiffness_ratio():.3e}")
        rest = np.delete(self.B, STATES.index("I"))
        rel = abs(self.B[STATES.index("I")] - self.b_formula) / abs(self.b_formula)
        lines.append(f"B: current row {self.B[STATES.index('I')]:.12g} 1/H against (43) "
                     f"R_sum(xMV)/N^2 = {self.b_formula:.12g} (relative difference {rel:.1e}); "
                     f"largest other row {np.abs(rest).max():.1e}")
        return "\n".join(lines) + "\n"

    def write(self, out):
        """`out`.npz, `out`_{A,B,C,D}.csv and `out`.md."""
        out = Path(out)
        out.parent.mkdir(parents=True, exist_ok=True)
        np.savez(out.with_suffix(".npz"), A=self.A, B=self.B, Bd=self.Bd, C=self.C, D=self.D,
                 Dd=self.Dd, x=self.x, states=STATES, inputs=["U"] + DISTURBANCES, outputs=OUTPUTS,
                 eigenvalues=self.eigenvalues)
        inputs = ["U"] + DISTURBANCES
        blocks = {"A": (self.A, STATES, STATES),
                  "B": (np.column_stack([self.B, self.Bd]), STATES, inputs),
                  "C": (self.C, OUTPUTS, STATES),
                  "D": (np.column_stack([self.D, self.Dd]), OUTPUTS, inputs)}
        for name, (m, rows, cols) in blocks.items():
            with open(f"{out}_{name}.csv", "w") as f:
                f.write(",".join([name] + cols) + "\n")
                for r, row in zip(rows, np.atleast_2d(m)):
                    f.write(",".join([r] + [f"{v:.12g}" for v in row]) + "\n")
        Path(f"{out}.md").write_text(self.report())
        return out


def _derivative_refs(fmu):
    return [fmu.vr[f"der({k})"] for k in STATES]


def matrices(fmu, s):
    """(A, B, Bd, C, D, Dd) of the instance `s` at its current point, column by column: one
    directional derivative per known (unit seed)."""
    unknowns = _derivative_refs(fmu) + [fmu.vr[k] for k in OUTPUTS]
    knowns = [fmu.vr[k] for k in STATES] + [fmu.vr["U"]] + [fmu.vr[k] for k in DISTURBANCES]
    cols = [np.array(s.getDirectionalDerivative(unknowns, [k], [1.0])) for k in knowns]
    J = np.column_stack(cols)
    n = len(STATES)
    A, B, Bd = J[:n, :n], J[:n, n], J[:n, n + 1:]
    C, D, Dd = J[n:, :n], J[n:, n], J[n:, n + 1:]
    return A, B, Bd, C, D, Dd


def _formula(fmu, s, x_mv):
    """The paper's (43): R_sum(xMV)/N^2, from the FMU's parameters."""
    par = dict(zip(["dMB", "RMF", "RMP", "RMC1", "RMB", "N"],
                   s.getReal([fmu.vr[k] for k in ["dMB", "RMF", "RMP", "RMC1", "RMB", "N"]])))
    mu_a = MU0 * math.pi * par["dMB"] ** 2 / 4.0
    r_sum = x_mv / mu_a + par["RMF"] + par["RMP"] + par["RMC1"] + par["RMB"]
    return r_sum / par["N"] ** 2


def _linearise_instance(fmu, s, label):
    A, B, Bd, C, D, Dd = matrices(fmu, s)
    x = np.array(s.getReal([fmu.vr[k] for k in STATES]))
    u = dict(zip(INPUTS, s.getReal([fmu.vr[k] for k in INPUTS])))
    der = np.array(s.getReal(_derivative_refs(fmu)))
    hybrid = [v.name for v in fmu.md.modelVariables if v.name.startswith("hybrid.")]
    mode = dict(zip([h[7:] for h in hybrid], s.getInteger([fmu.vr[h] for h in hybrid])))
    r_sum = s.getReal([fmu.vr["R_sum"]])[0]
    return Linearisation(A, B, Bd, C, D, Dd, x, u, der,
                         _formula(fmu, s, x[STATES.index("xMV")]), r_sum, label, mode)


def at_time(fmu_path, scenario, time, step=1e-3):
    """Run `scenario` (a name or a Scenario) in co-simulation to `time`, and linearise there."""
    scn = scenario if isinstance(scenario, Scenario) else Scenario.load(scenario)
    fmu = Fmu(fmu_path)
    try:
        from .runner import start_slave
        s = start_slave(fmu, scn)
        t, n = 0.0, int(round(time / step))
        for k in range(n):
            u = scn.inputs_at(t)
            s.setReal([fmu.vr[v] for v in u], list(u.values()))
            s.doStep(currentCommunicationPoint=t, communicationStepSize=step)
            t = (k + 1) * step
        u = scn.inputs_at(t)
        s.setReal([fmu.vr[v] for v in u], list(u.values()))
        lin = _linearise_instance(fmu, s, f"{scn.name} at {time} s")
        s.terminate()
        s.freeInstance()
        return lin
    finally:
        fmu.close()


def _instance_at(fmu, values):
    """An initialised instance whose start point is `values` (start values, parameters,
    inputs; masses from the start temperatures `T1_0`..`T3_0`)."""
    s = fmu.slave("linear", Log())
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    for k, v in values.items():
        fmu.set(s, k, v)
    s.exitInitializationMode()
    return s


def at_point(fmu_path, values, label="a given point"):
    """Linearise at the point `values` (names of start values, parameters, inputs)."""
    fmu = Fmu(fmu_path)
    try:
        s = _instance_at(fmu, values)
        lin = _linearise_instance(fmu, s, label)
        s.terminate()
        s.freeInstance()
        return lin
    finally:
        fmu.close()


# The two rest points of the magnet valve with the protection valve shut and nothing flowing:
# chambers 1 and 2 at 7 bar, closed off, everything at the environment's 293 K.
EQUILIBRIA = {
    "released": {"U": 0.0, "p1": 7e5, "p2": 1e5, "p3": 1e5, "xMV": 7e-4, "xPV": -1e-7, "I": 0.0},
    "energised": {"U": 24.0, "p1": 7e5, "p2": 7e5, "p3": 7e5, "xMV": -1e-6, "xPV": -1e-7, "I": 1.0},
}
FREE = ["xPV", "xMV", "I"]


def equilibrium(fmu_path, which, tol=1e-12, iterations=50):
    """The rest point `which` ("released" or "energised"): the bodies at rest and the coil
    current steady (`der(xPV) = der(vPV) = der(xMV) = der(vMV) = der(I) = 0`) with the pressures
    as given, no flows, by Newton's method on the FMU's own derivatives and Jacobian. Returns
    the start values that give it."""
    guess = dict(EQUILIBRIA[which])
    base = {"sigmaC": 0.0, "sigmaS": 0.0, "Tenv": 293.0, "penv": 1e5, "TC": 293.0, "TS": 293.0,
            "vPV": 0.0, "vMV": 0.0, "T1_0": 293.0, "T2_0": 293.0, "T3_0": 293.0}
    rows = ["der(vPV)", "der(vMV)", "der(I)"]
    fmu = Fmu(fmu_path)
    try:
        for _ in range(iterations):
            s = _instance_at(fmu, {**base, **guess})
            r = np.array(s.getReal([fmu.vr[k] for k in rows]))
            J = np.column_stack([s.getDirectionalDerivative([fmu.vr[k] for k in rows], [fmu.vr[f]], [1.0])
                                 for f in FREE])
            s.terminate()
            s.freeInstance()
            dz = np.linalg.solve(J, -r)
            for f, d in zip(FREE, dz):
                guess[f] += d
            scale = np.array([1e-3, 1e-3, 1.0])
            if np.all(np.abs(dz) <= tol * np.maximum(np.abs([guess[f] for f in FREE]), scale)):
                break
        else:
            raise RuntimeError(f"{which}: Newton's method did not converge: residual {r}")
        return {**base, **guess}
    finally:
        fmu.close()


def main(argv=None):
    """`./run linearise`: the operating points of the issue (or one given), written to
    results/linear/ with a report each."""
    import argparse
    import sys

    root = Path(__file__).resolve().parents[2]
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fmu", default=str(root / "target" / "fmu" / "ProtectionValve.fmu"))
    ap.add_argument("--scenario", help="a scenario name: linearise where it is at --time")
    ap.add_argument("--time", type=float, help="the time of the scenario's operating point")
    ap.add_argument("--equilibrium", choices=list(EQUILIBRIA), help="a rest point of the magnet valve")
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                    help="a start value, parameter or input of the operating point (repeatable)")
    ap.add_argument("--out", default=str(root / "results" / "linear"), help="output folder")
    args = ap.parse_args(argv)
    points = []
    if args.scenario:
        if args.time is None:
            sys.exit("--scenario needs --time")
        points.append((f"{args.scenario}-{args.time:g}s", lambda: at_time(args.fmu, args.scenario, args.time)))
    if args.equilibrium:
        points.append((args.equilibrium, lambda: at_point(args.fmu, equilibrium(args.fmu, args.equilibrium),
                                                          f"the {args.equilibrium} magnet valve at rest")))
    if args.set:
        values = {}
        for kv in args.set:
            k, _, v = kv.partition("=")
            try:
                values[k] = float(v)
            except ValueError:
                sys.exit(f"--set {kv}: {v!r} is not a number")
        points.append(("point", lambda: at_point(args.fmu, values)))
    if not points:
        points = [("fill-up-1s", lambda: at_time(args.fmu, "fill-up", 1.0)),
                  ("released", lambda: at_point(args.fmu, equilibrium(args.fmu, "released"),
                                                "the released magnet valve at rest")),
                  ("energised", lambda: at_point(args.fmu, equilibrium(args.fmu, "energised"),
                                                 "the energised magnet valve at rest"))]
    for name, make in points:
        lin = make()
        out = lin.write(Path(args.out) / name)
        print(lin.report())
        print(f"wrote {out}.npz, {out}_A.csv .. {out}_D.csv, {out}.md\n")


if __name__ == "__main__":
    main()
