"""Why a sample of the PressureController's C2 study (studies/c2-controller.json) leaves C1's
band: each failing sample run again with its own values, its first excursion found, and the
physics at that instant read off the run and, for a pulse, off the model with that sample's
valve (pvfmu.release). One class per sample (docs/control.md):

- `finest-step`: above the band after one pulse, and no release length on the 10 ms grid
  both keeps up with the consumer and fits the room left to the band's top, for this valve at
  the supply and circuit pressure the pulse met (the release model's increments for this
  valve, scaled to what the pulse taken brought in the run). No on/off controller on this
  grid can hold the band there.
- `sizing`: above the band after one pulse, where such a length existed: the controller's
  table (made for the nominal valve) and its learnt dead-time shift chose a longer one.
- `dead-time`: below the band with the piston still shut: the controller waited for the
  rescue level (0.45 bar below the target), or its release had not lifted the piston yet,
  and over that dead time the consumer took the circuit past the band's bottom.
- `outdrawn`: below the band with the piston open on a supply lead of more than 0.3 bar:
  the consumer draws more than the valve delivers at that supply.
- `no-supply`: below the band with the piston open on a lead under 0.3 bar: the supply is
  itself at the circuit's pressure (the governor's cut-in sits under the band's bottom, so
  the unloaded compressor lets it fall there).
"""

import numpy as np

from .release import release
from .study import c1_figures

RECORD = ["valve.p2", "valve.p1", "valve.xPV", "control.U"]
LENGTHS = [0.01 * k for k in range(3, 9)]  # the controller's pulses: 30 to 80 ms
SETTLE = 0.12  # s: the controller's settle time, before its next pulse can start
LIFT = 1e-5  # m: the piston counts as lifted
LEAD = 0.3e5  # Pa: below this supply lead the valve has nothing to push with
FLOOR = 1e3  # Pa: a release that admits less admits nothing (pvfmu.release.finest_steps)
CLASSES = ["finest-step", "sizing", "dead-time", "outdrawn", "no-supply"]


def starts_of(row, study):
    return {key: row[k] for k, targets in study.targets.items() for key in targets}


def valve_params(row):
    return {k.split(".", 1)[1]: float(row[k]) for k in row.index if k.startswith("valve.")}


def classify(row, study, ssp, fmu):
    """The class of one failing sample (a row of the study's table) and the figures it rests
    on. `fmu`: a pvfmu.runner.Fmu of the ProtectionValve for the release runs."""
    from . import system

    t, out, _ = system.simulate(ssp, study.step, stop=study.stop_time, record=RECORD,
                                every=study.step, starts=starts_of(row, study))
    t = np.asarray(t)
    p2, p1, xpv, u = (np.asarray(out[k]) for k in RECORD)
    target = float(row[study.target_parameter]) if study.target_parameter else study.target
    tol = study.c1_tolerance
    f = c1_figures(t, p2, u, target, tol)
    info = {"id": int(row["id"]), "reproduced": f["max_deviation"] == row["max_deviation"]}
    if f["c1_held"] == 1.0:
        return {**info, "class": "held"}
    i = int(np.argmax(p2 >= target))
    e = i + int(np.argmax(np.abs(p2[i:] - target) > tol))
    info.update(t=float(t[e]), target=target, p=float(p2[e]), supply=float(p1[e]))
    if p2[e] < target:
        if xpv[e] <= LIFT:
            return {**info, "class": "dead-time"}
        lead = p1[e] - p2[e]
        info["lead"] = float(lead)
        return {**info, "class": "outdrawn" if lead > LEAD else "no-supply"}
    # above: the pulse that brought it, the last release (U from on to 0) before e
    starts = np.nonzero((u[1:e] == 0.0) & (u[:e - 1] != 0.0))[0] + 1
    if not len(starts):
        return {**info, "class": "unclassified"}
    k0 = int(starts[-1])
    k1 = k0 + int(np.argmax(u[k0:] != 0.0))
    room = target + tol - p2[k0]
    # the consumer's fall over the samples before the pulse: what one cycle must make up
    before = slice(max(k0 - 5, 0), k0 + 1)
    draw = max(-float(np.polyfit(t[before], p2[before], 1)[0]), 0.0) if k0 >= 2 else 0.0
    need = draw * (k1 - k0) * study.step + draw * SETTLE
    params = valve_params(row)
    admitted = {L: release(fmu, float(p1[k0]), L, p0=float(p2[k0]), params=params).increment
                for L in LENGTHS}
    # The release model (a still supply, air at 293 K, no consumer) gives how the increment
    # grows with the length for this valve at this supply; the run gives its scale: what the
    # pulse taken brought (the delivered air is hotter, the supply moves, the consumer draws).
    length = round((k1 - k0) * study.step, 3)
    brought = float(np.max(p2[k0:k1 + 20]) - p2[k0])
    model = admitted.get(min(LENGTHS, key=lambda L: abs(L - length)), 0.0)
    scale = brought / model if model > 0.05 * brought else 1.0
    fits = [L for L, inc in admitted.items() if max(need, FLOOR) < scale * inc <= room]
    info.update(pulse=length, pulse_supply=float(p1[k0]), pulse_from=float(p2[k0]),
                room=float(room), need=float(need), brought=brought, scale=float(scale),
                admitted={f"{L * 1e3:.0f}ms": float(v) for L, v in admitted.items()},
                fitting=[round(L, 3) for L in fits])
    return {**info, "class": "sizing" if fits else "finest-step"}


def classify_many(rows, study, ssp, fmu_path):
    """`classify` over rows, in one process (a Dask task's work)."""
    from .runner import Fmu

    fmu = Fmu(fmu_path)
    try:
        return [classify(r, study, ssp, fmu) for r in rows]
    finally:
        fmu.close()


def summary(classes):
    """{class: count} in CLASSES' order, with the failing total."""
    counts = {c: sum(1 for x in classes if x["class"] == c) for c in CLASSES}
    counts["failing"] = sum(1 for x in classes if x["class"] != "held")
    return counts
