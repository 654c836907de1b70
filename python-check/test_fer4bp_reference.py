"""4. FER4BP translational motion of the FMU vs an independent scipy propagation.

Reference: reference.dynamics (Moon-centred J2000; Moon + Earth + Sun point masses with
indirect terms; cannonball SRP with the conical Earth/Moon shadow of Montenbruck & Gill
§3.4.2; DE421 GMs; de421 legacy-array ephemeris), solve_ivp DOP853 rtol 1e-13.
The initial MCI states are read from the FMU at t = 0 (target.orbit = 1, chaser
-1000 m V-bar), then both are propagated independently of the FMU.

Kind: independent (only the .fmu through fmpy; references written here).
"""
from __future__ import annotations

import numpy as np
import pytest

from fmucheck import simulate, vec
from reference import cr3bp
from reference import dynamics as D
from reference.scenarios import llo_start_values

TOL_POS_M = 0.1
OUT = []
for _p in ("target", "chaser"):
    OUT += [f"{_p}.r[{i}]" for i in (1, 2, 3)] + [f"{_p}.v[{i}]" for i in (1, 2, 3)]
    OUT += [f"{_p}.shadow"]


def compare_translation(res, sv, prefixes=("target", "chaser"), cfg_kw=None):
    """Propagate each spacecraft's t = 0 state with the reference; return stats."""
    cfg = D.config_from_params(sv, **(cfg_kw or {}))
    t = np.asarray(res["time"], dtype=float)
    out = {}
    for p in prefixes:
        sc = D.spacecraft_from_params(p, sv)
        r = vec(res, f"{p}.r", 3)
        v = vec(res, f"{p}.v", 3)
        _, r_ref, v_ref = D.propagate_translation(r[0], v[0], t, sc, cfg)
        dr = np.linalg.norm(r - r_ref, axis=1)
        dv = np.linalg.norm(v - v_ref, axis=1)
        out[p] = {"dr": dr.max(), "t_dr": t[dr.argmax()], "dv": dv.max(),
                  "r_ref": r_ref, "v_ref": v_ref, "r": r, "v": v}
    return t, out


def _msg(case, stats):
    return "; ".join(
        f"{case} {p}: max|dr| = {s['dr']:.4e} m (t = {s['t_dr']:.0f} s), max|dv| = {s['dv']:.4e} m/s"
        for p, s in stats.items())


CASES = {
    "full-default": {},
    "srp-off": {"enable.srp": False},
}


@pytest.mark.parametrize("case", list(CASES))
def test_two_days_vs_reference(dynamics_dir, case):
    sv = CASES[case]
    res = simulate(dynamics_dir, 2 * 86400.0, 3600.0, start_values=sv, output=OUT)
    t = res["time"]
    assert len(t) == 49 and np.isclose(t[-1], 172800.0)
    _, stats = compare_translation(res, sv)
    msg = _msg(case, stats)
    print(msg)
    for p, s in stats.items():
        assert s["dr"] < TOL_POS_M, msg
    if case == "full-default":
        # the default NRHO arc is sunlit; the FMU must say so
        assert np.allclose(res["target.shadow"], 1.0) and np.allclose(res["chaser.shadow"], 1.0)


def test_srp_flag_is_effective(dynamics_dir):
    """Discrimination: with SRP on vs off the reference differs by >> the tolerance,
    and the FMU's srp-off run agrees with the srp-off reference (not the srp-on)."""
    sv = {"enable.srp": False}
    res = simulate(dynamics_dir, 2 * 86400.0, 3600.0, start_values=sv, output=OUT)
    t, stats_on = compare_translation(res, {})  # reference WITH srp, FMU without
    assert stats_on["target"]["dr"] > 100 * TOL_POS_M, _msg("srp-off FMU vs srp-on ref", stats_on)


def test_default_target_is_9_2_nrho_apolune(dynamics_dir):
    """Sanity of the default initial target state (target.orbit = 1, 9:2 NRHO apolune):
    equals the CR3BP 9:2 apolune mapped with the readme's synodic map (|dr| < 1 mm,
    |dv| < 1 um/s; prints both), and is plausible: |r| ~ 71 222 km, r.v ~ 0."""
    res = simulate(dynamics_dir, 60.0, 60.0, output=OUT)
    r0 = vec(res, "target.r", 3)[0]
    v0 = vec(res, "target.v", 3)[0]
    rm, vm = cr3bp.synodic_to_mci(cr3bp.NRHO_9_2, 0.0, D.DEFAULT_EPOCH)
    print(f"target r0 = {r0}, v0 = {v0}; |r0| = {np.linalg.norm(r0):.1f} m; "
          f"vs CR3BP-mapped apolune: |dr| = {np.linalg.norm(r0 - rm):.3e} m, "
          f"|dv| = {np.linalg.norm(v0 - vm):.3e} m/s")
    # The claim: the default state IS the mapped 9:2 apolune (measured |dr| = 0.000 m). 1e-3 m is the
    # stated bound (round-off of the synodic map at 7e7 m is ~1e-8 m); the range check is plausibility only.
    assert np.linalg.norm(r0 - rm) < 1e-3, np.linalg.norm(r0 - rm)
    assert np.linalg.norm(v0 - vm) < 1e-6, np.linalg.norm(v0 - vm)
    assert 6.6e7 < np.linalg.norm(r0) < 7.6e7
    assert abs(r0 @ v0) / (np.linalg.norm(r0) * np.linalg.norm(v0)) < 0.05


# ------------------------------------------------------------------------------------
# low lunar orbit through the Moon's shadow: exercises the eclipse model
# ------------------------------------------------------------------------------------
def test_llo_eclipse_vs_reference(dynamics_dir):
    """Custom MCI initial state (target.orbit = 0), 100 km LLO that crosses the Moon's
    umbra and penumbra; target A/m raised to 0.1 m2/kg.  Checks positions (< 0.1 m over
    2 h) and the FMU's `shadow` outputs against the reference shadow function in
    extended precision evaluated at the FMU's own positions (< 5e-9: a double-precision
    evaluation of the M&G formula itself is off by up to 1.2e-9 in this geometry,
    see reference.dynamics.occultation_fraction_ld)."""
    sv = llo_start_values()
    res = simulate(dynamics_dir, 7200.0, 2.0, start_values=sv, output=OUT)
    t = np.asarray(res["time"], float)
    r_t = vec(res, "target.r", 3)
    assert np.allclose(r_t[0], [sv[f"target.r0[{i}]"] for i in (1, 2, 3)], rtol=0, atol=1e-6)
    cfg = D.config_from_params(sv)
    worst = {}
    for p in ("target", "chaser"):
        r = vec(res, f"{p}.r", 3)
        nu_ref = np.array([D.shadow_at(tk, rk, cfg, extended=True) for tk, rk in zip(t, r)])
        nu = np.asarray(res[f"{p}.shadow"], float)
        worst[p] = (np.abs(nu - nu_ref).max(), t[np.abs(nu - nu_ref).argmax()])
        # the case really goes through umbra and penumbra
        assert nu_ref.min() == 0.0 and nu_ref.max() == 1.0
        assert np.count_nonzero((nu_ref > 0) & (nu_ref < 1)) >= 4
    msg_nu = "; ".join(f"{p}: max|shadow - ref| = {w[0]:.3e} at t = {w[1]:.0f} s" for p, w in worst.items())
    _, stats = compare_translation(res, sv)
    cfg_noecl = D.config_from_params({**sv, "enable.eclipse": False})
    sc = D.spacecraft_from_params("target", sv)
    _, r_noecl, _ = D.propagate_translation(r_t[0], vec(res, "target.v", 3)[0], t, sc, cfg_noecl)
    sens = np.linalg.norm(r_noecl - stats["target"]["r_ref"], axis=1).max()
    msg = _msg("llo-eclipse", stats) + f"; {msg_nu}; eclipse effect in reference = {sens:.3f} m"
    print(msg)
    assert sens > 10 * TOL_POS_M, msg  # the position test can see the eclipse
    for p, s in stats.items():
        assert s["dr"] < TOL_POS_M, msg
    for p, w in worst.items():
        assert w[0] < 5e-9, msg


def test_llo_eclipse_inside_communication_steps(dynamics_dir):
    """The same LLO (A/m 0.01) with 60 s communication steps, so that each ~11 s
    penumbra crossing lies inside one step, attitude dynamics with gravity gradient on
    and SRP torque off.  Bound as above (< 0.1 m over 1 h).  The message also gives the
    FMU's own dependence on the communication step (60 s vs 2 s run)."""
    sv = {**llo_start_values(area=400.0), "enable.gravity_gradient": True,
          "enable.srp_torque": False}
    res = simulate(dynamics_dir, 3600.0, 60.0, start_values=sv, output=OUT)
    fine = simulate(dynamics_dir, 3600.0, 2.0, start_values=sv, output=OUT)
    _, stats = compare_translation(res, sv)
    self_diff = np.linalg.norm(vec(res, "target.r", 3) - vec(fine, "target.r", 3)[::30], axis=1).max()
    msg = _msg("llo-60s", stats) + f"; FMU target |r(60 s steps) - r(2 s steps)| = {self_diff:.3e} m"
    print(msg)
    for p, s in stats.items():
        assert s["dr"] < TOL_POS_M, msg
