"""The thrust check's false-alarm rate (RendezvousGuidance monitor check 7) against its budget: with the defaults
the FMUs ship (`monitor.thrust_tol`, `monitor.thrust_count`, `monitor.thrust_base` of RendezvousGuidance,
`accel.vrw` of AttitudeSensors), accelerometer noise alone trips the check in at most 1 mission in 1,000, and a
thruster stuck at 1e-3 m/s^2 trips it before the chaser breaks the FAS speed limit (docs/mission.md §Thruster FDIR
false alarms).

Reference: `fdir_false_alarm.py`, a numpy model of the check on white accelerometer noise, written from the
readme's definition of the check; the FMUs are read only for their parameter defaults.

Kind: independent (numpy, and the .fmu's modelDescription through fmpy).
"""
from __future__ import annotations

import numpy as np
import pytest
from fmpy import read_model_description

from conftest import FMU_DIR, MISSING
from fdir_false_alarm import Check, detection_delays, worst_offsets

BUDGET = 1e-3  # false alarms per mission
RUNS = 50_000
FAS_MARGIN_MPS = 0.1 - 0.0837


def defaults(name: str) -> dict[str, str]:
    path = FMU_DIR / f"{name}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} not found: {MISSING}", pytrace=False)
    return {v.name: v.start for v in read_model_description(str(path)).modelVariables}


def test_the_shipped_thrust_check_meets_its_false_alarm_budget():
    guidance, sensors = defaults("RendezvousGuidance"), defaults("AttitudeSensors")
    tol = float(guidance["monitor.thrust_tol"])
    check = Check(
        sigma=float(sensors["accel.vrw"]),  # m/s^2 on a 1 s sample (the monitor's step)
        window=int(guidance["monitor.thrust_count"]),
        base=int(float(guidance["monitor.thrust_base"])),
    )
    worst = worst_offsets(RUNS, check)
    alarms = int((worst > tol).sum())
    assert alarms <= BUDGET * RUNS, (
        f"monitor.thrust_tol = {tol} m/s^2: {alarms} false alarms in {RUNS} missions, budget {BUDGET:g} per mission; "
        f"the budget calls for {np.quantile(worst, 1 - BUDGET):.3e} m/s^2"
    )
    # Nor is it slower than the FAS allows: a thruster stuck at 1e-3 m/s^2 (the campaign's smaller stuck-on
    # case) must trip it, in the median, before it adds the 1.6 cm/s between the fastest nominal FAS speed
    # (0.0837 m/s, docs/mission.md) and the 10 cm/s limit of paper §5.1.3.
    delay = float(np.median(detection_delays(1e-3, tol, 2000, check)))
    assert delay <= FAS_MARGIN_MPS / 1e-3, f"monitor.thrust_tol = {tol} m/s^2: a 1e-3 m/s^2 stuck thruster trips it after {delay} s"
