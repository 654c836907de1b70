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

# 9:2 and 7.0 d NRHO apolune states (astro.md §1.4, independent of the Rust code)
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
