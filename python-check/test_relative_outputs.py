"""Extra: relative-state / LVLH / bookkeeping outputs vs the readme's definitions,
and control inputs (u.a in MCI, u.alpha in body axes) vs the reference.

References: the readme formulas (Frames; Outputs) evaluated with numpy on the FMU's own
absolute outputs; reference.dynamics for the target acceleration in omega_LVLH and
for propagations with constant controls; reference.ephem (second-based evaluation)
for earth.r/sun.r at non-grid times.

Kind: independent (only the .fmu through fmpy; references written here).
"""
from __future__ import annotations

import numpy as np
import pytest

from fmucheck import simulate, vec
from reference import attitude as A
from reference import dynamics as D
from reference import ephem as E

SV = {
    "chaser.x0_lvlh[1]": -1000.0, "chaser.x0_lvlh[2]": 40.0, "chaser.x0_lvlh[3]": -25.0,
    "chaser.v0_lvlh[1]": 0.10, "chaser.v0_lvlh[2]": -0.05, "chaser.v0_lvlh[3]": 0.02,
    "target.w0[1]": 1e-3, "target.w0[2]": -2e-3, "target.w0[3]": 1.5e-3,
    "chaser.att_init": 1,
    "chaser.q0[1]": 0.0, "chaser.q0[2]": float(np.sin(0.2)), "chaser.q0[3]": 0.0,
    "chaser.q0[4]": float(np.cos(0.2)),
    "chaser.w0[1]": -2e-3, "chaser.w0[2]": 1e-3, "chaser.w0[3]": 3e-3,
}


@pytest.fixture(scope="module")
def run(dynamics_dir):
    return simulate(dynamics_dir, 3600.0, 60.0, start_values=SV)


def _lvlh(res, k, cfg, sc_t):
    r_t, v_t = vec(res, "target.r", 3)[k], vec(res, "target.v", 3)[k]
    C = D.lvlh_matrix(r_t, v_t)
    a_t = D.acceleration_at(float(res["time"][k]), r_t, sc_t, cfg)
    return C, D.lvlh_rate(r_t, v_t, a_t)


def test_initial_chaser_from_lvlh(run):
    cfg = D.config_from_params(SV)
    sc_t = D.spacecraft_from_params("target", SV)
    C, w = _lvlh(run, 0, cfg, sc_t)
    x = vec(run, "chaser.r", 3)[0] - vec(run, "target.r", 3)[0]
    xd = vec(run, "chaser.v", 3)[0] - vec(run, "target.v", 3)[0]
    x_l = C @ x
    v_l = C @ xd - np.cross(w, x_l)
    want_x = np.array([SV[f"chaser.x0_lvlh[{i}]"] for i in (1, 2, 3)])
    want_v = np.array([SV[f"chaser.v0_lvlh[{i}]"] for i in (1, 2, 3)])
    msg = f"x_lvlh(0) = {x_l}, want {want_x}; v_lvlh(0) = {v_l}, want {want_v}"
    assert np.abs(x_l - want_x).max() < 1e-6 and np.abs(v_l - want_v).max() < 1e-9, msg


def test_relative_outputs_match_definitions(run):
    cfg = D.config_from_params(SV)
    sc_t = D.spacecraft_from_params("target", SV)
    t = np.asarray(run["time"], float)
    rT, vT, rC, vC = (vec(run, n, 3) for n in ("target.r", "target.v", "chaser.r", "chaser.v"))
    qT, qC = vec(run, "target.q", 4), vec(run, "chaser.q", 4)
    wT, wC = vec(run, "target.w", 3), vec(run, "chaser.w", 3)
    worst = dict.fromkeys(["x", "xdot", "x_lvlh", "v_lvlh", "range", "range_rate", "dq", "dw"], 0.0)
    for k in range(len(t)):
        x, xd = rC[k] - rT[k], vC[k] - vT[k]
        C, w = _lvlh(run, k, cfg, sc_t)
        x_l = C @ x
        v_l = C @ xd - np.cross(w, x_l)
        dq = A.qmul(A.qconj(A.qnormalize(qT[k])), A.qnormalize(qC[k]))
        R = A.dcm(qC[k]).T @ A.dcm(qT[k])
        dw = wC[k] - R @ wT[k]
        rng = np.linalg.norm(x)
        checks = {
            "x": np.abs(vec(run, "rel.x", 3)[k] - x).max(),
            "xdot": np.abs(vec(run, "rel.xdot", 3)[k] - xd).max(),
            "x_lvlh": np.abs(vec(run, "rel.x_lvlh", 3)[k] - x_l).max(),
            "v_lvlh": np.abs(vec(run, "rel.v_lvlh", 3)[k] - v_l).max(),
            "range": abs(run["rel.range"][k] - rng),
            "range_rate": abs(run["rel.range_rate"][k] - x @ xd / rng),
            "dq": np.abs(vec(run, "rel.dq", 4)[k] - dq).max(),
            "dw": np.abs(vec(run, "rel.dw", 3)[k] - dw).max(),
        }
        for n, v in checks.items():
            worst[n] = max(worst[n], float(v))
    tol = {"x": 1e-6, "xdot": 1e-9, "x_lvlh": 1e-6, "v_lvlh": 1e-9, "range": 1e-6,
           "range_rate": 1e-9, "dq": 1e-12, "dw": 1e-15}
    msg = ", ".join(f"{n}: {worst[n]:.2e} (tol {tol[n]:.0e})" for n in worst)
    print(msg)
    assert all(worst[n] < tol[n] for n in worst), msg


def test_earth_sun_off_grid_times(run):
    """earth.r / sun.r at 60 s outputs (Julian dates not exactly representable):
    second-based evaluation of the legacy arrays, < 1 mm."""
    L = E.legacy()
    t = np.asarray(run["time"], float)
    e = vec(run, "earth.r", 3)
    s = vec(run, "sun.r", 3)
    de = ds = 0.0
    for k, tk in enumerate(t):
        re_, rs_ = L.earth_sun_rel_moon(D.DEFAULT_EPOCH, tk)
        de = max(de, np.linalg.norm(e[k] - re_))
        ds = max(ds, np.linalg.norm(s[k] - rs_))
    assert de < 1e-3 and ds < 1e-3, (de, ds)


U_A = np.array([2e-3, -1e-3, 5e-4])  # m/s^2, MCI
U_ALPHA = np.array([1e-5, -2e-5, 5e-6])  # rad/s^2, body


def test_constant_controls_vs_reference(dynamics_dir):
    """Constant chaser.u.a (MCI) and chaser.u.alpha (body) over 1 h: trajectory and
    attitude vs the reference with the same controls; dv_total = |u.a| t;
    h_ctrl = J u.alpha t; h_ctrl_total = |J u.alpha| t."""
    names = [f"chaser.u.a[{i}]" for i in (1, 2, 3)] + [f"chaser.u.alpha[{i}]" for i in (1, 2, 3)]
    zeros = [f"{p}.u.{n}[{i}]" for p in ("chaser", "target") for n in ("a", "alpha", "dv")
             for i in (1, 2, 3)]
    zeros = [n for n in zeros if n not in names]
    counters = ["chaser.u.dv_count", "target.u.dv_count"]
    sig = np.zeros(2, dtype=[("time", np.float64)] + [(n, np.float64) for n in names + zeros]
                   + [(n, np.int32) for n in counters])
    sig["time"] = [0.0, 3600.0]
    for i, n in enumerate(names):
        sig[n] = (list(U_A) + list(U_ALPHA))[i]
    sv = {"chaser.att_init": 1, "chaser.inertia.xy": 1.0e3, "chaser.inertia.yz": -5.0e2}
    res = simulate(dynamics_dir, 3600.0, 60.0, start_values=sv, input=sig)
    t = np.asarray(res["time"], float)
    cfg = D.config_from_params(sv)
    sc = D.spacecraft_from_params("chaser", sv)
    r, v, q, w = (vec(res, f"chaser.{n}", k) for n, k in (("r", 3), ("v", 3), ("q", 4), ("w", 3)))
    ref = D.propagate_6dof(r[0], v[0], q[0], w[0], t, sc, cfg, u_a=U_A, u_alpha=U_ALPHA)
    dr = np.linalg.norm(r - ref["r"], axis=1).max()
    ang = max(A.error_angle(a, b) for a, b in zip(q, ref["q"]))
    dw = np.abs(w - ref["w"]).max()
    dv_tot = np.abs(res["chaser.dv_total"] - np.linalg.norm(U_A) * t).max()
    h = vec(res, "chaser.h_ctrl", 3)
    dh = np.abs(h - np.outer(t, sc.J @ U_ALPHA)).max()
    dht = np.abs(res["chaser.h_ctrl_total"] - np.linalg.norm(sc.J @ U_ALPHA) * t).max()
    msg = (f"max|dr| = {dr:.3e} m, max angle = {ang:.3e} rad, max|dw| = {dw:.3e} rad/s, "
           f"dv_total err = {dv_tot:.3e} m/s, h_ctrl err = {dh:.3e} N m s, "
           f"h_ctrl_total err = {dht:.3e} N m s")
    print(msg)
    assert dr < 0.1 and ang < 1e-8 and dw < 1e-10, msg
    assert dv_tot < 1e-9 * 7.2 and dh < 1e-9 * np.abs(sc.J @ U_ALPHA).max() * 3600 \
        and dht < 1e-9 * np.linalg.norm(sc.J @ U_ALPHA) * 3600, msg
