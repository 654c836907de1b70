"""Test scenarios built from the reference (no FMU code)."""
from __future__ import annotations

import numpy as np

from . import dynamics as D
from .ephem import legacy


def llo_start_values(epoch=D.DEFAULT_EPOCH, alt=100e3, area=4000.0) -> dict:
    """Target on a circular 100 km low lunar orbit in the plane containing the Sun
    direction, starting on the terminator heading into the night side: it crosses the
    Moon's penumbra/umbra ~370 s and ~3160 s after t = 0 (period ~7070 s)."""
    _, r_s = legacy().earth_sun_rel_moon(epoch)
    s_hat = r_s / np.linalg.norm(r_s)
    e_hat = np.cross(s_hat, [0.0, 0.0, 1.0])
    e_hat /= np.linalg.norm(e_hat)
    R = D.R_MOON + alt
    r0 = R * e_hat
    v0 = np.sqrt(D.MU_M / R) * (-s_hat)
    sv = {"target.orbit": 0, "target.srp.area": area}
    if epoch != D.DEFAULT_EPOCH:
        sv["epoch"] = epoch
    for i in range(3):
        sv[f"target.r0[{i + 1}]"] = float(r0[i])
        sv[f"target.v0[{i + 1}]"] = float(v0[i])
    return sv
