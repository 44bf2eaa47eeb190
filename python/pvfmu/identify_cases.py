"""The synthetic identification cases of identification/cases.json: their measurements
(made by the FMU with the true parameters and seeded noise) and their specifications."""

import json
from pathlib import Path

from . import identify as ident

CASES_FILE = Path(__file__).resolve().parents[2] / "identification" / "cases.json"


def cases():
    return json.loads(CASES_FILE.read_text())["cases"]


def prepare(fmu_path, name, seed, folder, **spec_extra):
    """Write `folder`/NAME-seedSEED.csv and its specification; return the specification's path."""
    case = cases()[name]
    folder = Path(folder)
    csv_path = folder / f"{name}-seed{seed}.csv"
    ident.synthesize(fmu_path, case["scenario"], case["truth"], case["noise"], seed, csv_path,
                     rate=case["rate"])
    spec = {"name": f"{name}-seed{seed}", "measurements": csv_path.name, "scenario": case["scenario"],
            "parameters": case["bounds"], "start": case["start"], "noise": case["noise"], **spec_extra}
    path = folder / f"{name}-seed{seed}.json"
    path.write_text(json.dumps(spec, indent=2) + "\n")
    return path
