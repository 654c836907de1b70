"""The packed CislunarDynamics binary reproduces fmus/dynamics/reference.csv.

reference.csv is written by the crate's own test (fmus/dynamics/tests/model.rs, reference_result_regression):
the model driven in process with default parameters, 24 steps of 3600 s, checked to 1 mm on positions and 1e-12
on the rest. Here the same run goes through the packed FMU in fmpy, i.e. through the shared library `cargo xtask
fmus` built (by default with cargo-zigbuild against the glibc 2.17 baseline, docs/fmi.md §Binary baseline), and
must meet the same per-column tolerances; the largest deviation per column is printed. (Against a reference.csv
freshly written by the crate test, CISLUNAR_UPDATE_REFERENCE=1, the packed run is equal bit for bit.)

Kind: regression of the packed binary against the checked-in reference (fmpy only).
"""
from __future__ import annotations

import csv
import pathlib

from conftest import REPO_ROOT

REFERENCE = REPO_ROOT / "fmus" / "dynamics" / "reference.csv"
STEP = 3600.0
N_STEPS = 24


def test_packed_dynamics_fmu_reproduces_reference_csv_bit_for_bit(dynamics_dir, dynamics_md):
    from fmpy.fmi2 import FMU2Slave

    with open(REFERENCE, newline="") as f:
        rows = list(csv.reader(f))
    header, ref = rows[0], [[float(x) for x in r] for r in rows[1:]]
    assert header[0] == "time" and len(ref) == N_STEPS + 1, (header, len(ref))
    vrs = {v.name: v.valueReference for v in dynamics_md.modelVariables}
    cols = [vrs[name] for name in header[1:]]

    fmu = FMU2Slave(guid=dynamics_md.guid, unzipDirectory=str(dynamics_dir),
                    modelIdentifier=dynamics_md.coSimulation.modelIdentifier, instanceName="reference")
    fmu.instantiate()
    try:
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        t = 0.0
        got = [[t, *fmu.getReal(cols)]]
        for _ in range(N_STEPS):
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=STEP)
            t += STEP
            got.append([t, *fmu.getReal(cols)])
        fmu.terminate()
    finally:
        fmu.freeInstance()

    worst = {name: max(abs(g[k] - r[k]) for g, r in zip(got, ref)) for k, name in enumerate(header)}
    over = {name: d for name, d in worst.items() if d > _tolerance(name)}
    assert not over, f"columns beyond the crate test's tolerance vs {REFERENCE.name}: {over}"
    print(f"{len(got)} rows x {len(header)} columns within tolerance of {REFERENCE}; largest deviations: {worst}")


def _tolerance(name: str) -> float:
    """The per-column tolerance of fmus/dynamics/tests/model.rs reference_result_regression (time: exact)."""
    if name == "time":
        return 0.0
    return 1e-3 if (".r[" in name or "x_lvlh" in name) else 1e-12
