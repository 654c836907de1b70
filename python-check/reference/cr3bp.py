"""CR3BP constants and the readme's synodic -> Moon-centred J2000 map.

Readme (Models): mu = 0.012150585609624, LU = 384 400 000 m, TU = 375 190.2620 s,
MCI = C0 Rz(n t) (LU (x_syn - (1 - mu)), LU y, LU z), velocities with the
omega = n z_hat transport term (n = 1/TU); C0 columns: x = Earth->Moon,
z = Earth-Moon orbital angular momentum, y = z × x, from the ephemeris at the epoch.
"""
from __future__ import annotations

import numpy as np

from .ephem import legacy

MU = 0.012150585609624
LU = 384400000.0
TU = 375190.2620

# 9:2 and 7.0 d NRHO apolune states (docs/constants.md §NRHO, independent of the Rust code)
NRHO_9_2 = (1.022028212292215, 0.0, -0.182101400516527, 0.0, -0.103270948781423, 0.0)
NRHO_7D = (1.029653939795376, 0.0, -0.186897736270031, 0.0, -0.119293980376272, 0.0)


def c0(epoch: float) -> np.ndarray:
    rE, vE, _, _ = legacy().earth_sun_rel_moon_pv(epoch)
    x = -rE / np.linalg.norm(rE)
    h = np.cross(rE, vE)  # (Moon wrt Earth) × (its velocity) = rE × vE
    z = h / np.linalg.norm(h)
    y = np.cross(z, x)
    return np.column_stack((x, y, z))


def synodic_to_mci(state, t: float, epoch: float):
    x, y, z, vx, vy, vz = state
    n = 1.0 / TU
    rs = LU * np.array([x - (1.0 - MU), y, z])
    vs = (LU / TU) * np.array([vx, vy, vz])
    c, s = np.cos(n * t), np.sin(n * t)
    Rz = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    w = np.array([0.0, 0.0, n])
    C = c0(epoch)
    return C @ (Rz @ rs), C @ (Rz @ (vs + np.cross(w, rs)))


def cr3bp_rhs(t, s, mu=MU):
    x, y, z, vx, vy, vz = s
    r1 = np.sqrt((x + mu) ** 2 + y ** 2 + z ** 2)
    r2 = np.sqrt((x - 1 + mu) ** 2 + y ** 2 + z ** 2)
    ax = 2 * vy + x - (1 - mu) * (x + mu) / r1 ** 3 - mu * (x - 1 + mu) / r2 ** 3
    ay = -2 * vx + y - (1 - mu) * y / r1 ** 3 - mu * y / r2 ** 3
    az = -(1 - mu) * z / r1 ** 3 - mu * z / r2 ** 3
    return np.array([vx, vy, vz, ax, ay, az])


def propagate_synodic(state0, t_eval_s, rtol=1e-13):
    """Non-dimensional CR3BP propagation; t_eval in seconds; returns (n, 6) synodic."""
    from scipy.integrate import solve_ivp

    tau = np.asarray(t_eval_s, float) / TU
    sol = solve_ivp(cr3bp_rhs, (tau[0], tau[-1]), np.asarray(state0, float), method="DOP853",
                    t_eval=tau, rtol=rtol, atol=1e-15)
    assert sol.success, sol.message
    return sol.y.T


def earth_rel_moon_model(t: float, epoch: float, e: float = 0.0) -> np.ndarray:
    """Earth w.r.t. the Moon in CR3BP (e = 0) or ER3BP (e = 0.0549) mode.

    ASSUMPTIONS (readme: "the Earth moving on a circle (CR3BP) or a Kepler ellipse of
    e = 0.0549 (ER3BP) about the Moon ... ER3BP starts at perigee (f0 = 0)"): semi-major
    axis LU, mean motion n = 1/TU, perigee along the ephemeris Earth direction at the
    epoch, motion in the C0 x-y plane in the +z sense (same as the Moon about the Earth).
    """
    n = 1.0 / TU
    M = n * t
    if e == 0.0:
        f, r = M, LU
    else:
        E = M
        for _ in range(50):
            dE = (E - e * np.sin(E) - M) / (1 - e * np.cos(E))
            E -= dE
            if abs(dE) < 1e-16:
                break
        f = 2 * np.arctan2(np.sqrt(1 + e) * np.sin(E / 2), np.sqrt(1 - e) * np.cos(E / 2))
        r = LU * (1 - e * np.cos(E))
    return c0(epoch) @ (-r * np.array([np.cos(f), np.sin(f), 0.0]))
