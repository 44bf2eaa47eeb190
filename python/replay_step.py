"""One fmi2DoStep from a serialised FMU state, for python/worst_step.py to count under
callgrind: instantiate the FMU, initialise it at the default experiment, restore the state,
take the step from `t` over `h`. Usage: replay_step.py FMU STATE T H [LIBRARY]: with LIBRARY,
that build of the FMU's binary (the cargo build's, whose symbols callgrind reads) in place of
the one inside the FMU."""

import shutil
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from pvfmu.runner import Fmu, Log  # noqa: E402


def main():
    fmu_path, blob, t, h = sys.argv[1], Path(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
    fmu = Fmu(fmu_path)
    if len(sys.argv) > 5:
        shutil.copyfile(sys.argv[5], Path(fmu.dir) / "binaries" / "linux64" /
                        f"{fmu.md.coSimulation.modelIdentifier}.so")
    s = fmu.slave("replay", Log())
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    state = s.deSerializeFMUstate(blob.read_bytes())
    s.setFMUstate(state)
    s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
    s.freeFMUstate(state)
    s.terminate()
    s.freeInstance()
    fmu.close()


if __name__ == "__main__":
    main()
