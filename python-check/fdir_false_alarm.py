"""False-alarm rate of RendezvousGuidance's thrust check (monitor check 7; fmus/guidance/readme.md §Safety monitor)
on accelerometer noise alone: an independent model of the check in numpy, not the Rust code.

The residual of each 1 s step is white, the accelerometer's velocity random walk over the step (AttitudeSensors
`accel.vrw` = 5e-4 m/s/sqrt(s): 5e-4 m/s^2 per axis for a 1 s sample; its constant bias is in the baseline and
cancels); the check compares the mean of the last `monitor.thrust_count` = 15 samples with the baseline, the mean
of every earlier sample, once the baseline covers `monitor.thrust_base` = 300 s, and trips when the 3-axis norm of
the difference exceeds `monitor.thrust_tol`. The mission's monitor is armed for about 7500 steps per run: the
closing (3600 s from HP2, just outside the 1 km KOS at its start), the HP3 hold (about 290 s) and the final
translation (3600 s), in run 0 of seed 1. `test_fdir_false_alarm.py` holds the shipped defaults to the
false-alarm and detection budgets of docs/mission.md §Thruster FDIR false alarms.

    python fdir_false_alarm.py [runs]

prints, per tolerance, the fraction of runs with a false alarm, and the tolerance each budget calls for.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Check:
    """The thrust check's settings and the accelerometer noise it sees."""

    sigma: float = 5e-4  # m/s^2 per axis on a 1 s sample: accel.vrw / sqrt(1 s)
    window: int = 15  # monitor.thrust_count
    base: int = 300  # monitor.thrust_base, in 1 s steps
    steps: int = 7500  # armed 1 s steps per mission


def offsets(residuals: np.ndarray, end: np.ndarray, window: int) -> np.ndarray:
    """The check's statistic |window mean - baseline|, m/s^2, of each run (axis 0) of 1 s `residuals` (runs, steps,
    3) at each window end in `end` (exclusive: the window is samples [end - window, end), the baseline every
    sample before it)."""
    c0 = np.concatenate([np.zeros((residuals.shape[0], 1, 3)), np.cumsum(residuals, axis=1)], axis=1)
    start = end - window
    d = (c0[:, end] - c0[:, start]) / window - c0[:, start] / start[None, :, None]
    return np.linalg.norm(d, axis=2)


def worst_offsets(runs: int, check: Check = Check(), seed: int = 1, batch: int = 64) -> np.ndarray:
    """The largest |window mean - baseline| of each of `runs` missions, m/s^2: a run has a false alarm at a
    tolerance below it. Runs are drawn `batch` at a time from one seeded generator, in the order one run at a time
    would draw them, so the result does not depend on `batch`."""
    rng = np.random.default_rng(seed)
    end = np.arange(check.window, check.steps + 1)
    end = end[end - check.window >= check.base]  # once the baseline covers `base`
    out = np.empty(runs)
    for r0 in range(0, runs, batch):
        n = min(batch, runs - r0)
        noise = rng.standard_normal((n, check.steps, 3)) * check.sigma
        out[r0 : r0 + n] = offsets(noise, end, check.window).max(axis=1)
    return out


def detection_delays(magnitude: float, tol: float, runs: int, check: Check = Check(), seed: int = 2) -> np.ndarray:
    """Seconds of a thruster stuck on at `magnitude` m/s^2 (from step `check.base` + 100, along x) before the
    check trips at `tol`: the fault's samples in the window when its mean first passes the tolerance (inf if
    not within 4 windows)."""
    rng = np.random.default_rng(seed)
    fault = check.base + 100
    steps = fault + 4 * check.window
    r = rng.standard_normal((runs, steps, 3)) * check.sigma
    r[:, fault:, 0] += magnitude
    over = offsets(r, np.arange(fault + 1, steps + 1), check.window) > tol
    return np.where(over.any(axis=1), over.argmax(axis=1) + 1.0, np.inf)


if __name__ == "__main__":
    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 20_000
    worst = worst_offsets(runs)
    for tol in (7e-4, 7.5e-4, 8e-4, 8.5e-4):
        print(f"monitor.thrust_tol = {tol:.2e} m/s^2: false alarm in {(worst > tol).mean() * 100:.3f} % of {runs} runs")
    for budget in (1e-2, 1e-3, 1e-4):
        print(f"a false-alarm budget of {budget:.0e} per mission calls for a tolerance of {np.quantile(worst, 1 - budget):.3e} m/s^2")
    for tol in (7e-4, 8e-4):
        for mag in (1e-3, 2e-3):
            d = detection_delays(mag, tol, 2000)
            print(f"stuck at {mag:.0e} m/s^2, tolerance {tol:.0e}: tripped after {np.median(d):.0f} s (median), {np.quantile(d, 0.99):.0f} s (99 %)")
