"""heyoka peer for the criterion benchmark `cr3bp_nrho_period_rtol1e-12` (BENCHMARKS.md).

Propagates the 9:2 L2 southern NRHO (docs/constants.md §NRHO) over one period in the non-dimensional CR3BP with heyoka's
Taylor integrator at the same tolerance, times it (best of N), and prints the closure error so the two runs can be
compared at like accuracy. Usage: python bench/heyoka_cr3bp.py [tol]   (venv from bench/requirements.txt)
"""
import sys
import time

import heyoka as hy
import numpy as np

MU = 0.012150585609624
X0, Z0, VY0, T = 1.022028212292215, -0.182101400516527, -0.103270948781423, 1.511199419270581


def main(tol: float) -> None:
    x, y, z, vx, vy, vz = hy.make_vars("x", "y", "z", "vx", "vy", "vz")
    r1 = hy.sqrt((x + MU) ** 2 + y**2 + z**2)
    r2 = hy.sqrt((x - 1 + MU) ** 2 + y**2 + z**2)
    k1, k2 = (1 - MU) / r1**3, MU / r2**3
    sys_ = [
        (x, vx), (y, vy), (z, vz),
        (vx, 2 * vy + x - k1 * (x + MU) - k2 * (x - 1 + MU)),
        (vy, -2 * vx + y - k1 * y - k2 * y),
        (vz, -k1 * z - k2 * z),
    ]
    s0 = np.array([X0, 0.0, Z0, 0.0, VY0, 0.0])
    t_jit = time.perf_counter()
    ta = hy.taylor_adaptive(sys_, s0, tol=tol)
    jit = time.perf_counter() - t_jit
    times = []
    for _ in range(500):
        ta.time = 0.0
        ta.state[:] = s0
        t0 = time.perf_counter()
        ta.propagate_until(T)
        times.append(time.perf_counter() - t0)
    closure = np.linalg.norm(ta.state[:3] - s0[:3]) * 384400e3
    print(f"heyoka {hy.__version__} tol {tol:g}: one 9:2 NRHO period median {np.median(times) * 1e6:.1f} us, "
          f"best {min(times) * 1e6:.1f} us (500 runs; JIT {jit:.2f} s), closure {closure:.3e} m")


if __name__ == "__main__":
    main(float(sys.argv[1]) if len(sys.argv) > 1 else 1e-12)
