"""Extra: `model` = 1 (CR3BP) and 2 (ER3BP) against the readme's definitions.

References: reference.cr3bp -- the non-dimensional synodic CR3BP (mu = 0.012150585609624)
propagated with DOP853 rtol 1e-13 and mapped with the readme's synodic -> MCI map
(LU = 384 400 km, TU = 375 190.2620 s, C0 from the de421 ephemeris at the epoch); the
Earth's circle / Kepler ellipse (e = 0.0549, perigee at t = 0) about the Moon.

Kind: independent (only the .fmu through fmpy; references written here).
"""
from __future__ import annotations

import numpy as np
import pytest

from fmucheck import simulate, vec
from reference import cr3bp
from reference import dynamics as D

T_92 = 1.511199419270581 * cr3bp.TU  # 9:2 NRHO period, s

OUT = [f"earth.r[{i}]" for i in (1, 2, 3)] + [f"target.r[{i}]" for i in (1, 2, 3)] \
    + [f"target.v[{i}]" for i in (1, 2, 3)]


@pytest.mark.parametrize("model,e", [(1, 0.0), (2, 0.0549)])
def test_earth_motion_in_restricted_models(dynamics_dir, model, e):
    res = simulate(dynamics_dir, 7 * 86400.0, 6 * 3600.0, start_values={"model": model}, output=OUT)
    t = np.asarray(res["time"], float)
    r_e = vec(res, "earth.r", 3)
    ref = np.array([cr3bp.earth_rel_moon_model(tk, D.DEFAULT_EPOCH, e) for tk in t])
    err = np.linalg.norm(r_e - ref, axis=1)
    msg = (f"model {model}: max |earth.r - ref| = {err.max():.3e} m at t = {t[err.argmax()]:.0f} s; "
           f"|earth.r(0)| = {np.linalg.norm(r_e[0]):.1f} m (ref {np.linalg.norm(ref[0]):.1f})")
    print(msg)
    assert err.max() < 1e-3, msg


def test_cr3bp_nrho_maps_exactly(dynamics_dir):
    """model = 1, target.orbit = 1: the FMU's target is the 9:2 NRHO mapped with the
    readme's synodic map, and follows the synodic CR3BP solution over one period."""
    res = simulate(dynamics_dir, T_92, 3600.0, start_values={"model": 1}, output=OUT)
    t = np.asarray(res["time"], float)
    r = vec(res, "target.r", 3)
    v = vec(res, "target.v", 3)
    syn = cr3bp.propagate_synodic(cr3bp.NRHO_9_2, t)
    ref = [cr3bp.synodic_to_mci(s, tk, D.DEFAULT_EPOCH) for s, tk in zip(syn, t)]
    r_ref = np.array([a for a, _ in ref])
    v_ref = np.array([b for _, b in ref])
    dr = np.linalg.norm(r - r_ref, axis=1)
    dv = np.linalg.norm(v - v_ref, axis=1)
    msg = (f"CR3BP NRHO: |dr(0)| = {dr[0]:.3e} m, |dv(0)| = {dv[0]:.3e} m/s, "
           f"max |dr| = {dr.max():.3e} m (t = {t[dr.argmax()]:.0f} s), max |dv| = {dv.max():.3e} m/s")
    print(msg)
    assert dr[0] < 1e-4 and dv[0] < 1e-9, msg
    assert dr.max() < 0.1, msg
