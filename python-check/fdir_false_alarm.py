"""False-alarm rate of RendezvousGuidance's thrust check (monitor check 7; fmus/guidance/readme.md §Safety monitor)
on accelerometer noise alone: an independent model of the check in numpy, not the Rust code.

The residual of each 1 s step is white, the accelerometer's velocity random walk over the step (AttitudeSensors
`accel.vrw` = 5e-4 m/s/sqrt(s): 5e-4 m/s^2 per axis for a 1 s sample); the check compares the mean of the last
`monitor.thrust_count` = 15 samples with the baseline, the mean of every earlier sample, once the baseline covers
`monitor.thrust_base` = 300 s, and trips when the 3-axis norm of the difference exceeds `monitor.thrust_tol`. The
mission's monitor is armed for about 6000 steps per run (the closing, the HP3 hold and the final translation).

    python fdir_false_alarm.py [runs]

prints, per tolerance, the fraction of runs with a false alarm (docs/mission.md, seed 1 at 1ca47a0: run 16).
"""

import sys

import numpy as np

SIGMA = 5e-4
WINDOW = 15
BASE = 300
STEPS = 6000


def worst_offsets(runs: int, seed: int = 1) -> np.ndarray:
    """The largest |window mean - baseline| of each run, m/s^2."""
    rng = np.random.default_rng(seed)
    out = np.empty(runs)
    for r in range(runs):
        c = np.cumsum(rng.standard_normal((STEPS, 3)) * SIGMA, axis=0)
        c0 = np.vstack([np.zeros((1, 3)), c])
        end = np.arange(WINDOW, STEPS + 1)  # the window is samples [end - WINDOW, end)
        start = end - WINDOW
        window = (c0[end] - c0[start]) / WINDOW
        ok = start >= BASE
        baseline = c0[start[ok]] / start[ok, None]
        out[r] = np.linalg.norm(window[ok] - baseline, axis=1).max()
    return out


if __name__ == "__main__":
    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 400
    worst = worst_offsets(runs)
    for tol in (7e-4, 7.5e-4, 8e-4):
        print(f"monitor.thrust_tol = {tol:.1e} m/s^2: false alarm in {(worst > tol).mean() * 100:.2f} % of {runs} runs")
