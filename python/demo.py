"""The main job: the paper's three experiments (section 4) through the FMU with fmpy
(co-simulation, 1 ms communication step, default tolerance), with a CSV and a figure each and a
summary table; then the coupled air-brake supply (`coupled`: the SSP system of
systems/pressure-limiting run by the project's master at 10 ms), with its CSV and figure;
then the four circuits on the multi-circuit valve (`four-circuits`: systems/four-circuits
at 10 ms), with its CSV and figure; then a circuit without a reservoir under the controller
designed from the model and under the on/off limiter (`reservoir-less`: systems/reservoir-less
and reservoir-less-limiter at 10 ms), with its CSV and figure; then the broken trailer line
under controllers that isolate it beside the on/off limiters (`isolation`:
systems/four-circuits-isolating and four-circuits at 10 ms), with its CSV and figure.
`--write-reference` also rewrites the reference results under extra/."""

import argparse
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))

from pvfmu.experiment import COUNTERS, crossings, simulate  # noqa: E402
from pvfmu.reference import write_reference  # noqa: E402
from pvfmu.scenario import NAMES, Scenario  # noqa: E402
from pvfmu import system  # noqa: E402

FMU = ROOT / "target" / "fmu" / "ProtectionValve.fmu"
SSP = ROOT / "target" / "ssp" / "PressureLimiting.ssp"
COUPLED = "coupled"
FOUR = "four-circuits"
FOUR_SSP = ROOT / "target" / "ssp" / "FourCircuits.ssp"
# The four-circuit run's columns: (CSV name, component.variable).
FOUR_COLUMNS = ([("pGallery", "valve.gallery.p1")]
                + [(f"pReservoir{i}", f"circuit{i}.pReservoir") for i in (1, 2, 3)]
                + [("p4", "valve.element[4].p2")]
                + [(f"xPV{i}", f"valve.element[{i}].xPV") for i in range(1, 5)]
                + [(f"U{i}", f"limiter{i}.U") for i in range(1, 5)]
                + [("sigmaC", "compressor.sigmaC"), ("mDelivered", "compressor.mDelivered")])
LEAK_AT = 100.0
ISOLATION = "isolation"
ISOLATION_SSP = {"controller": ROOT / "target" / "ssp" / "FourCircuitsIsolating.ssp",
                 "limiter": FOUR_SSP}
# what the isolation figure shows of each run: (CSV name, component.variable); "ctl" is the
# run's controller or limiter
ISOLATION_COLUMNS = ([("pGallery", "valve.gallery.p1")]
                     + [(f"pReservoir{i}", f"circuit{i}.pReservoir") for i in (1, 2, 3)]
                     + [("p4", "consumers4.pReservoir"), ("U3", "ctl3.U")])
RESERVOIR_LESS = "reservoir-less"
RESERVOIR_LESS_SSP = {"controller": ROOT / "target" / "ssp" / "ReservoirLess.ssp",
                      "limiter": ROOT / "target" / "ssp" / "ReservoirLessLimiter.ssp"}
# The coupled run's columns: (CSV name, component.variable).
COUPLED_COLUMNS = [("p1", "valve.p1"), ("p2", "valve.p2"), ("pReservoir", "circuit.pReservoir"),
                   ("pBrake", "circuit.pBrake"), ("xPV", "valve.xPV"), ("xMV", "valve.xMV"),
                   ("U", "limiter.U"), ("unloaded", "compressor.unloaded"),
                   ("sigmaC", "compressor.sigmaC"), ("mDelivered", "compressor.mDelivered"),
                   ("sigmaS", "valve.sigmaS")]
RESULTS = ROOT / "results"
CSV_COLUMNS = ["time", "p1", "p2", "p3", "xPV", "xMV", "I", "U", "T1", "T2", "T3", "sigmaPV"]


def write_csv(path, res):
    cols = [res[c] for c in CSV_COLUMNS]
    with open(path, "w") as f:
        f.write(",".join(CSV_COLUMNS) + "\n")
        for row in zip(*cols):
            f.write(",".join(f"{v:.9g}" for v in row) + "\n")


def plot(path, scn, res):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    matplotlib.rcParams["svg.hashsalt"] = "pv"
    t = res["time"]
    fig, ax = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
    a = ax[0, 0]
    for k, lab in [("p1", "p1 input chamber"), ("p2", "p2 output chamber"), ("p3", "p3 control chamber")]:
        a.plot(t, res[k] / 1e5, label=lab)
    a.set_ylabel("pressure [bar]")
    a.legend(loc="best", fontsize=8)
    a = ax[0, 1]
    a.plot(t, res["xPV"] * 1e3, label="xPV piston stroke")
    a.plot(t, res["xMV"] * 1e3, label="xMV magnet valve air gap")
    a.set_ylabel("stroke [mm]")
    a.legend(loc="best", fontsize=8)
    a = ax[1, 0]
    a.plot(t, res["I"], color="C3", label="I solenoid current")
    a.set_ylabel("current [A]")
    a.set_xlabel("time [s]")
    b = a.twinx()
    b.plot(t, res["U"], color="C7", lw=0.8, ls="--", label="U voltage")
    b.set_ylabel("voltage [V]")
    lines = a.get_lines() + b.get_lines()
    a.legend(lines, [ln.get_label() for ln in lines], loc="best", fontsize=8)
    a = ax[1, 1]
    for k in ["T1", "T2", "T3"]:
        a.plot(t, res[k], label=k)
    a.set_ylabel("temperature [K]")
    a.set_xlabel("time [s]")
    a.legend(loc="best", fontsize=8)
    for a in ax.flat:
        a.grid(True, alpha=0.3)
    fig.suptitle(f"{scn.title}: FMU via fmpy, 1 ms communication step, rtol 1e-6")
    fig.tight_layout()
    fig.savefig(path, dpi=90, metadata={"Software": None})
    plt.close(fig)


def write_columns(path, t, cols):
    """A system run's CSV: time, then each named column."""
    with open(path, "w") as f:
        f.write(",".join(["time"] + list(cols)) + "\n")
        for i, ti in enumerate(t):
            f.write(",".join([f"{ti:.9g}"] + [f"{c[i]:.9g}" for c in cols.values()]) + "\n")


def coupled(out, step=0.01):
    """The coupled system at communication step `step`: CSV, figure and a line of figures."""
    import time

    t0 = time.perf_counter()
    t, res, _ = system.simulate(SSP, step, record=[v for _, v in COUPLED_COLUMNS], every=step)
    wall = time.perf_counter() - t0
    cols = {name: res[v] for name, v in COUPLED_COLUMNS}
    write_columns(out / f"{COUPLED}.csv", t, cols)
    plot_coupled(out / f"{COUPLED}.png", t, cols, step)
    p = cols["pReservoir"]
    first = int(np.argmax(p >= 8.5e5))
    loads = t[1:][np.diff(cols["unloaded"]) != 0]
    return {
        "target first reached": f"{t[first]:.2f} s",
        "circuit after that": f"{p[first:].min() / 1e5:.3f} .. {p[first:].max() / 1e5:.3f} bar",
        "the valve's p2 after that": f"{cols['p2'][first:].min() / 1e5:.3f} .. {cols['p2'][first:].max() / 1e5:.3f} bar",
        "p1 at most": f"{cols['p1'].max() / 1e5:.3f} bar",
        "governor unloads / loads at": ", ".join(f"{x:.2f}" for x in loads) + " s",
        "delivered": f"{cols['mDelivered'][-1]:.4f} kg",
        "wall": f"{wall:.2f} s for {len(t) - 1} points",
    }


def plot_coupled(path, t, c, step):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    matplotlib.rcParams["svg.hashsalt"] = "pv"
    fig, ax = plt.subplots(3, 2, figsize=(12, 10))
    zoom = (t >= 54.9) & (t <= 56.2)
    for a, sel, title in [(ax[0, 0], slice(None), "the whole run"),
                          (ax[0, 1], zoom, "one brake application (55 s)")]:
        for k, lab in [("p1", "p1 valve input chamber"), ("p2", "p2 valve output chamber"),
                       ("pReservoir", "circuit reservoir (sensor)"), ("pBrake", "brake chamber")]:
            a.plot(t[sel], c[k][sel] / 1e5, label=lab, lw=0.9)
        for y in (8.0, 9.0):
            a.axhline(y, color="k", ls=":", lw=0.8)
        a.axhline(8.5, color="k", ls="--", lw=0.8, label="target, +- 500 mbar")
        a.set_ylabel("pressure [bar]")
        a.set_title(title, fontsize=10)
        a.legend(loc="lower right", fontsize=7)
    for a, sel in [(ax[1, 0], slice(None)), (ax[1, 1], zoom)]:
        a.plot(t[sel], c["xPV"][sel] * 1e3, label="xPV piston stroke")
        a.plot(t[sel], c["xMV"][sel] * 1e3, label="xMV magnet valve air gap")
        a.set_ylabel("stroke [mm]")
        b = a.twinx()
        b.plot(t[sel], c["U"][sel], color="C7", lw=0.8, ls="--", label="U limiter output")
        b.set_ylabel("voltage [V]")
        lines = a.get_lines() + b.get_lines()
        a.legend(lines, [ln.get_label() for ln in lines], loc="upper right", fontsize=7)
    a = ax[2, 0]
    a.plot(t, c["sigmaC"] * 1e3, label="sigmaC compressor delivery")
    a.set_ylabel("flow [g/s]")
    a.set_xlabel("time [s]")
    b = a.twinx()
    b.plot(t, c["unloaded"], color="C3", lw=0.9, label="unloaded (governor)")
    b.set_ylabel("governor state")
    lines = a.get_lines() + b.get_lines()
    a.legend(lines, [ln.get_label() for ln in lines], loc="center left", fontsize=7)
    a = ax[2, 1]
    a.plot(t, c["mDelivered"], label="air delivered by the compressor")
    a.set_ylabel("mass [kg]")
    a.set_xlabel("time [s]")
    a.legend(loc="upper left", fontsize=7)
    for a in ax.flat:
        a.grid(True, alpha=0.3)
    fig.suptitle(f"Compressor -> protection valve -> brake circuit, pressure limiter at 100 Hz: "
                 f"SSP system, the project's master, {step * 1e3:g} ms communication step")
    fig.tight_layout()
    fig.savefig(path, dpi=90, metadata={"Software": None})
    plt.close(fig)


def four_circuits(out, step=0.01):
    """The four circuits at communication step `step`: CSV, figure and a line of figures."""
    import time

    t0 = time.perf_counter()
    t, res, _ = system.simulate(FOUR_SSP, step, record=[v for _, v in FOUR_COLUMNS], every=step)
    wall = time.perf_counter() - t0
    cols = {name: res[v] for name, v in FOUR_COLUMNS}
    write_columns(out / f"{FOUR}.csv", t, cols)
    plot_four(out / f"{FOUR}.png", t, cols, step)
    lifts = [t[int(np.argmax(cols[f"xPV{i}"] > 1e-5))] for i in range(1, 5)]
    after = t > LEAK_AT + 10.0
    return {
        "elements lift at": ", ".join(f"{x:.2f}" for x in lifts) + " s",
        "gallery 10 s after the break": f"{cols['pGallery'][after].min() / 1e5:.3f} .. "
                                        f"{cols['pGallery'][after].max() / 1e5:.3f} bar",
        "circuits 1, 2 after the break at least": ", ".join(
            f"{cols[f'pReservoir{i}'][t > LEAK_AT].min() / 1e5:.3f}" for i in (1, 2)) + " bar",
        "delivered": f"{cols['mDelivered'][-1]:.4f} kg",
        "wall": f"{wall:.2f} s for {len(t) - 1} points",
    }


def reservoir_less(out, step=0.01):
    """The circuit without a reservoir under both controllers: CSV, figure and each band."""
    cols, t, figures = {}, None, {}
    for label, ssp in RESERVOIR_LESS_SSP.items():
        t, res, _ = system.simulate(ssp, step, record=["valve.p2", "valve.p1", "control.U"], every=step)
        cols[f"p2_{label}"], cols[f"U_{label}"] = res["valve.p2"], res["control.U"]
        cols[f"p1_{label}"] = res["valve.p1"]
        p = np.asarray(res["valve.p2"])
        k = int(np.argmax(p >= 8.5e5))
        figures[f"{label}: once first at 8.5 bar ({t[k]:.2f} s)"] = (
            f"{p[k:].min() / 1e5:.3f} .. {p[k:].max() / 1e5:.3f} bar")
    write_columns(out / f"{RESERVOIR_LESS}.csv", t, cols)
    plot_reservoir_less(out / f"{RESERVOIR_LESS}.png", t, cols, step)
    return figures


def isolation(out, step=0.01):
    """The broken trailer line with controllers that isolate it, and with the on/off limiters:
    CSV, figure and where the intact circuits stay from the break on."""
    cols, t, figures = {}, None, {}
    for label, ssp in ISOLATION_SSP.items():
        ctl = "controller" if label == "controller" else "limiter"
        record = [v.replace("ctl", ctl) for _, v in ISOLATION_COLUMNS]
        if label == "controller":
            record.append("controller3.isolated")
        t, res, _ = system.simulate(ssp, step, record=record, every=step)
        for name, v in ISOLATION_COLUMNS:
            cols[f"{name}_{label}"] = np.asarray(res[v.replace("ctl", ctl)])
        after = np.asarray(t) >= LEAK_AT
        figures[f"{label}s: circuits 1, 2 from the break on"] = ", ".join(
            f"{cols[f'pReservoir{i}_{label}'][after].min() / 1e5:.3f} .. "
            f"{cols[f'pReservoir{i}_{label}'][after].max() / 1e5:.3f}" for i in (1, 2)) + " bar"
        if label == "controller":
            iso = np.asarray(res["controller3.isolated"])
            cols["isolated3_controller"] = iso
            figures["circuit 3 declared broken at"] = (
                f"{np.asarray(t)[np.argmax(iso > 0.5)]:.2f} s" if iso.any() else "never")
    write_columns(out / f"{ISOLATION}.csv", t, cols)
    plot_isolation(out / f"{ISOLATION}.png", t, cols, step)
    return figures


def plot_isolation(path, t, c, step):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    matplotlib.rcParams["svg.hashsalt"] = "pv"
    fig, ax = plt.subplots(2, 1, figsize=(12, 8), sharex=True, sharey=True)
    titles = {"limiter": "on/off PressureLimiters: element 3 throttles the gallery into the broken line",
              "controller": "PressureControllers with the leak watch: circuit 3 declared broken, its element held shut"}
    for a, label in zip(ax, ("limiter", "controller")):
        a.plot(t, c[f"pGallery_{label}"] / 1e5, label="gallery", lw=1.1, color="k")
        for i, lab in [(1, "circuit 1 (service brakes)"), (2, "circuit 2 (service brakes)"),
                       (3, "circuit 3 (trailer supply, broken at 100 s)")]:
            a.plot(t, c[f"pReservoir{i}_{label}"] / 1e5, label=f"{lab}, reservoir", lw=0.9)
        a.plot(t, c[f"p4_{label}"] / 1e5, label="circuit 4 (no reservoir)", lw=0.5, color="C4")
        for y in (8.0, 9.0):
            a.axhline(y, color="k", ls=":", lw=0.8)
        a.axvline(LEAK_AT, color="C3", ls="-.", lw=0.8)
        a.set_title(titles[label], fontsize=10)
        a.set_ylabel("pressure [bar]")
        a.grid(True, alpha=0.3)
    iso = c["isolated3_controller"]
    if iso.any():
        ax[1].axvline(t[int(np.argmax(iso > 0.5))], color="C2", ls="--", lw=0.8,
                      label="circuit 3 declared broken")
    ax[1].legend(loc="lower left", fontsize=7)
    ax[1].set_xlabel("time [s]")
    ax[1].set_xlim(60.0, t[-1])
    ax[1].set_ylim(0.5, 13.0)
    fig.suptitle("A broken trailer line on the four-circuit valve, with and without isolation "
                 f"(SSP systems, the project's master, {step * 1e3:g} ms communication step)")
    fig.tight_layout()
    fig.savefig(path, dpi=90, metadata={"Software": None})
    plt.close(fig)


def plot_reservoir_less(path, t, c, step):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    matplotlib.rcParams["svg.hashsalt"] = "pv"
    fig, ax = plt.subplots(2, 1, figsize=(12, 7), sharex=True)
    a = ax[0]
    a.plot(t, c["p2_limiter"] / 1e5, label="the on/off PressureLimiter", lw=0.8, color="C1")
    a.plot(t, c["p2_controller"] / 1e5, label="the PressureController (designed from the model)", lw=1.0, color="C0")
    a.plot(t, c["p1_controller"] / 1e5, label="supply (valve's p1), under the controller", lw=0.8, color="k", ls="--")
    for y in (8.0, 9.0):
        a.axhline(y, color="k", ls=":", lw=0.8)
    a.axhline(8.5, color="k", ls="-.", lw=0.8, label="target, +- 500 mbar")
    a.set_ylabel("pressure [bar]")
    a.set_ylim(5.5, 13.0)
    a.legend(loc="lower right", fontsize=8)
    a = ax[1]
    a.plot(t, c["U_limiter"] + 0.5, label="limiter: U (+0.5 V)", lw=0.6, color="C1")
    a.plot(t, c["U_controller"], label="controller: U", lw=0.6, color="C0")
    a.set_ylabel("voltage [V]")
    a.set_xlabel("time [s]")
    a.legend(loc="center right", fontsize=8)
    for a in ax.flat:
        a.grid(True, alpha=0.3)
    fig.suptitle("A circuit without a reservoir (1.5 L, a consumer of about 1 g/s for 0.5 s every 5 s): "
                 f"the controller against the on/off limiter\n(SSP systems, the project's master, {step * 1e3:g} ms communication step)")
    fig.tight_layout()
    fig.savefig(path, dpi=90, metadata={"Software": None})
    plt.close(fig)


def plot_four(path, t, c, step):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    matplotlib.rcParams["svg.hashsalt"] = "pv"
    fig, ax = plt.subplots(3, 1, figsize=(12, 11), sharex=True)
    a = ax[0]
    a.plot(t, c["pGallery"] / 1e5, label="gallery (input chamber of every element)", lw=1.2, color="k")
    for i, lab in [(1, "circuit 1 (service brakes)"), (2, "circuit 2 (service brakes)"),
                   (3, "circuit 3 (trailer supply; line broken at 100 s)")]:
        a.plot(t, c[f"pReservoir{i}"] / 1e5, label=f"{lab}, reservoir", lw=0.9)
    a.plot(t, c["p4"] / 1e5, label="circuit 4 (auxiliary consumers, no reservoir): element 4's p2", lw=0.6)
    for y in (8.0, 9.0):
        a.axhline(y, color="k", ls=":", lw=0.8)
    a.axhline(8.5, color="k", ls="--", lw=0.8, label="limiters' target, +- 500 mbar")
    a.axvline(LEAK_AT, color="C3", ls="-.", lw=0.8)
    a.set_ylabel("pressure [bar]")
    a.legend(loc="lower right", fontsize=7)
    a = ax[1]
    for i in range(1, 5):
        a.plot(t, c[f"xPV{i}"] * 1e3, label=f"element {i} piston stroke", lw=0.9)
    a.set_ylabel("stroke [mm]")
    a.legend(loc="upper right", fontsize=7)
    a = ax[2]
    for i in range(1, 5):
        a.plot(t, c[f"U{i}"] + 0.6 * (i - 1), label=f"limiter {i}: U (offset {0.6 * (i - 1):.1f} V)", lw=0.7)
    a.set_ylabel("voltage [V]")
    b = a.twinx()
    b.plot(t, c["sigmaC"] * 1e3, color="C7", lw=0.8, ls="--", label="compressor delivery")
    b.set_ylabel("flow [g/s]")
    lines = a.get_lines() + b.get_lines()
    a.legend(lines, [ln.get_label() for ln in lines], loc="center left", fontsize=7)
    a.set_xlabel("time [s]")
    for a in ax.flat:
        a.grid(True, alpha=0.3)
    fig.suptitle("Four circuits on one multi-circuit protection valve: fill-up from 1 bar, brake "
                 f"applications on 1 and 2,\ncircuit 3's line broken at {LEAK_AT:g} s "
                 f"(SSP system, the project's master, {step * 1e3:g} ms communication step)")
    fig.tight_layout()
    fig.savefig(path, dpi=90, metadata={"Software": None})
    plt.close(fig)


def summarise(scn, res, wall):
    t = res["time"]
    cs = crossings(t, res["xPV"], 1e-5)
    opens = [c for c, up in cs if up]
    shuts = [c for c, up in cs if not up]

    def at(x, tc):
        return np.interp(tc, t, x) / 1e5

    def fmt_event(ts):
        if not ts:
            return "-"
        tc = ts[0] if ts is opens else ts[-1]
        return f"{tc:.4f} s at p1 {at(res['p1'], tc):.3f} bar"

    counters = {k: int(res[k][-1]) for k in COUNTERS}
    return {
        "experiment": scn.name,
        "opens": f"{len(opens)}x, first {fmt_event(opens)}" if opens else "-",
        "shuts": f"{len(shuts)}x, last {fmt_event(shuts)}" if shuts else "-",
        "final": f"p1 {res['p1'][-1] / 1e5:.4f}, p2 {res['p2'][-1] / 1e5:.4f}, p3 {res['p3'][-1] / 1e5:.4f} bar",
        "wall": f"{wall:.2f} s",
        "solver": ", ".join(f"{k[6:].lower()} {v}" for k, v in counters.items()),
    }


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("experiments", nargs="*", default=NAMES + [COUPLED, FOUR, RESERVOIR_LESS, ISOLATION],
                    help=f"scenario names, {COUPLED!r}, {FOUR!r}, {RESERVOIR_LESS!r} and {ISOLATION!r} "
                         "(default: all of them)")
    ap.add_argument("--write-reference", action="store_true", help="rewrite the FMI cross-check files under extra/")
    ap.add_argument("--results", default=str(RESULTS), help="output folder (default results/)")
    args = ap.parse_args(argv)
    if not FMU.exists():
        sys.exit(f"{FMU} is missing: run ./run build")
    out = Path(args.results)
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for name in [n for n in args.experiments if n not in (COUPLED, FOUR, RESERVOIR_LESS, ISOLATION)]:
        scn = Scenario.load(name)
        print(f"== {scn.title}: {scn.stop_time} s")

        def progress(t, wall, name=name):
            print(f"   [{name}] t = {t:7.3f} s   wall {wall:6.2f} s", flush=True)

        res, wall = simulate(FMU, scn, progress=progress)
        print(f"   [{name}] done: {scn.stop_time} s simulated in {wall:.2f} s")
        write_csv(out / f"{name}.csv", res)
        plot(out / f"{name}.png", scn, res)
        print(f"   wrote {out / name}.csv and .png")
        if args.write_reference:
            d = write_reference(FMU, scn)
            print(f"   wrote {d.relative_to(ROOT)}")
        rows.append(summarise(scn, res, wall))
    if rows:
        print("\nSummary (valve open/shut = xPV crossing 10 um, read on the 1 ms grid)")
        keys = ["experiment", "opens", "shuts", "final", "wall", "solver"]
        widths = {k: max(len(k), *(len(r[k]) for r in rows)) for k in keys}
        print("  ".join(k.ljust(widths[k]) for k in keys))
        for r in rows:
            print("  ".join(r[k].ljust(widths[k]) for k in keys))
    if COUPLED in args.experiments:
        if not SSP.exists():
            sys.exit(f"{SSP} is missing: run ./run build")
        print(f"\n== the coupled air-brake supply ({SSP.relative_to(ROOT)}), 150 s at 10 ms")
        figures = coupled(out)
        print(f"   wrote {out / COUPLED}.csv and .png")
        for k, v in figures.items():
            print(f"   {k}: {v}")
    systems = [
        (FOUR, [FOUR_SSP], f"four circuits on the multi-circuit valve ({FOUR_SSP.relative_to(ROOT)})", four_circuits),
        (RESERVOIR_LESS, RESERVOIR_LESS_SSP.values(),
         "a circuit without a reservoir: the controller designed from the model against the on/off limiter",
         reservoir_less),
        (ISOLATION, ISOLATION_SSP.values(),
         "the broken trailer line, isolated by the controllers and not by the on/off limiters", isolation),
    ]
    for name, packages, title, run in systems:
        if name not in args.experiments:
            continue
        missing = [str(p) for p in packages if not p.exists()]
        if missing:
            sys.exit(f"{', '.join(missing)} missing: run ./run build")
        print(f"\n== {title}, 150 s at 10 ms")
        figures = run(out)
        print(f"   wrote {out / name}.csv and .png")
        for k, v in figures.items():
            print(f"   {k}: {v}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
