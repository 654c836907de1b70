"""5. Coupled attitude of the FMU vs an independent scipy 6-DOF propagation (1 h).

Reference: reference.attitude / reference.dynamics.propagate_6dof -- Euler equations
with the full inertia tensor, q_dot = 1/2 q ⊗ (w, 0) (scalar-last Hamilton q_IB),
gravity-gradient torques 3 mu/|rho|^5 (rho_B × J rho_B) from Earth, Moon and Sun,
SRP torque r_cp × F_SRP,B; translational state propagated alongside (FER4BP).
Initial states are read from the FMU at t = 0.

Kind: independent (only the .fmu through fmpy; references written here).
"""
from __future__ import annotations

import numpy as np
import pytest

from fmucheck import simulate, vec
from reference import attitude as A
from reference import dynamics as D
from reference.scenarios import llo_start_values

TOL_ANGLE = 1e-8  # rad, brief
TOL_W = 1e-10  # rad/s (our choice, consistent with the angle bound)
TOL_H = 1e-10  # relative, torque-free angular momentum


def _q(v):
    v = np.asarray(v, float)
    return v / np.linalg.norm(v)


TARGET_Q0 = _q([0.1, -0.3, 0.2, 0.9])
CHASER_Q0 = _q([-0.2, 0.4, 0.1, 0.85])

ASYM = {
    # asymmetric tensors with products of inertia (physical: triangle inequality holds)
    "target.inertia.xx": 1.3e6, "target.inertia.yy": 1.5e6, "target.inertia.zz": 3.0e5,
    "target.inertia.xy": 3.0e4, "target.inertia.xz": -2.0e4, "target.inertia.yz": 1.5e4,
    "chaser.inertia.xx": 3.0e4, "chaser.inertia.yy": 4.5e4, "chaser.inertia.zz": 2.0e4,
    "chaser.inertia.xy": -1.5e3, "chaser.inertia.xz": 8.0e2, "chaser.inertia.yz": 1.1e3,
    "chaser.att_init": 1,
}
for _i in range(4):
    ASYM[f"target.q0[{_i + 1}]"] = float(TARGET_Q0[_i])
    ASYM[f"chaser.q0[{_i + 1}]"] = float(CHASER_Q0[_i])


def _rates(prefix, w):
    return {f"{prefix}.w0[{i + 1}]": float(w[i]) for i in range(3)}


FAST = {**_rates("target", [0.01, -0.02, 0.015]), **_rates("chaser", [-0.012, 0.008, 0.02])}
SLOW = {**_rates("target", [1e-4, -5e-5, 2e-4]), **_rates("chaser", [-2e-4, 1e-4, 5e-5])}

CASES = {
    # (a) torque-free
    "torque-free": {**ASYM, **FAST, "enable.gravity_gradient": False, "enable.srp_torque": False},
    # (b) gravity gradient on (NRHO near apolune), no SRP torque
    "gravity-gradient-nrho": {**ASYM, **SLOW, "enable.gravity_gradient": True,
                              "enable.srp_torque": False},
    # (b') gravity gradient in a 100 km low lunar orbit (strong torque, eclipse)
    "gravity-gradient-llo": {**ASYM, **SLOW, **llo_start_values(area=400.0),
                             "enable.gravity_gradient": True, "enable.srp_torque": False},
    # (c) all torques: gravity gradient + SRP torque (default flags)
    "gg+srp-torque-nrho": {**ASYM, **SLOW},
}

# a variant of the reference that must be far from the FMU (test discrimination)
SENSITIVITY = {
    "gravity-gradient-nrho": {"gravity_gradient": False},
    "gravity-gradient-llo": {"gravity_gradient": False},
    "gg+srp-torque-nrho": {"srp_torque": False},
}

OUT = []
for _p in ("target", "chaser"):
    for _n, _k in (("r", 3), ("v", 3), ("q", 4), ("w", 3)):
        OUT += [f"{_p}.{_n}[{i}]" for i in range(1, _k + 1)]


_REF_CACHE: dict = {}


def _reference(res, sv, p, t, **cfg_over):
    key = (id(res), tuple(sorted(sv.items())), p, tuple(sorted(cfg_over.items())))
    if key not in _REF_CACHE:
        _REF_CACHE[key] = (res, _reference_uncached(res, sv, p, t, **cfg_over))
    return _REF_CACHE[key][1]


def _reference_uncached(res, sv, p, t, **cfg_over):
    cfg = D.config_from_params(sv)
    for k, v in cfg_over.items():
        setattr(cfg, k, v)
    sc = D.spacecraft_from_params(p, sv)
    r, v = vec(res, f"{p}.r", 3), vec(res, f"{p}.v", 3)
    q, w = vec(res, f"{p}.q", 4), vec(res, f"{p}.w", 3)
    return sc, D.propagate_6dof(r[0], v[0], q[0], w[0], t, sc, cfg)


@pytest.fixture(scope="module")
def runs(dynamics_dir):
    cache = {}

    def get(case):
        if case not in cache:
            cache[case] = simulate(dynamics_dir, 3600.0, 60.0, start_values=CASES[case], output=OUT)
        return cache[case]

    return get


@pytest.mark.parametrize("case", list(CASES))
def test_attitude_vs_reference(runs, case):
    sv = CASES[case]
    res = runs(case)
    t = np.asarray(res["time"], float)
    assert len(t) == 61 and np.isclose(t[-1], 3600.0)
    msgs, ok = [], True
    for p in ("target", "chaser"):
        q, w = vec(res, f"{p}.q", 4), vec(res, f"{p}.w", 3)
        # the parameters reached the FMU
        q0_set = np.array([sv[f"{p}.q0[{i}]"] for i in (1, 2, 3, 4)])
        w0_set = np.array([sv[f"{p}.w0[{i}]"] for i in (1, 2, 3)])
        assert A.error_angle(q[0], q0_set) < 1e-14 and np.abs(w[0] - w0_set).max() < 1e-17, \
            (p, q[0], q0_set, w[0], w0_set)
        sc, ref = _reference(res, sv, p, t)
        ang = np.array([A.error_angle(a, b) for a, b in zip(q, ref["q"])])
        dw = np.abs(w - ref["w"]).max(axis=1)
        dr = np.linalg.norm(vec(res, f"{p}.r", 3) - ref["r"], axis=1)
        m = (f"{case} {p}: max angle err = {ang.max():.3e} rad (t = {t[ang.argmax()]:.0f} s), "
             f"max |dw| = {dw.max():.3e} rad/s, max |dr| = {dr.max():.3e} m, "
             f"|q| - 1 (FMU) max = {np.abs(np.linalg.norm(q, axis=1) - 1).max():.1e}")
        if case in SENSITIVITY:
            _, alt = _reference(res, sv, p, t, **SENSITIVITY[case])
            sens = max(A.error_angle(a, b) for a, b in zip(alt["q"], ref["q"]))
            m += f", effect of {SENSITIVITY[case]} on the reference = {sens:.3e} rad"
            assert sens > 100 * TOL_ANGLE, m + " (test would not discriminate)"
        if case == "torque-free":
            for who, qq, ww in (("FMU", q, w), ("ref", ref["q"], ref["w"])):
                H = np.array([A.inertial_angular_momentum(a, b, sc.J) for a, b in zip(qq, ww)])
                rel = np.linalg.norm(H - H[0], axis=1).max() / np.linalg.norm(H[0])
                m += f", {who} |dH|/|H| = {rel:.2e}"
                ok &= rel < TOL_H
        msgs.append(m)
        ok &= ang.max() < TOL_ANGLE and dw.max() < TOL_W and dr.max() < 0.1
    print("\n".join(msgs))
    assert ok, "\n".join(msgs)


def test_inertia_sign_convention_diagnostic(runs):
    """If the torque-free case disagrees, tell whether the FMU treats xy/xz/yz as
    products of inertia (J_ij = -I_ij) instead of tensor elements (our reading)."""
    sv = CASES["torque-free"]
    res = runs("torque-free")
    t = np.asarray(res["time"], float)
    q = vec(res, "target.q", 4)
    flipped = dict(sv)
    for k in ("xy", "xz", "yz"):
        flipped[f"target.inertia.{k}"] = -sv[f"target.inertia.{k}"]
    _, ref = _reference(res, sv, "target", t)
    _, alt = _reference(res, flipped, "target", t)
    e_ref = max(A.error_angle(a, b) for a, b in zip(q, ref["q"]))
    e_alt = max(A.error_angle(a, b) for a, b in zip(q, alt["q"]))
    print(f"tensor-element reading: {e_ref:.3e} rad; product-of-inertia reading: {e_alt:.3e} rad")
    assert e_ref < e_alt, (f"FMU matches the product-of-inertia reading (J_xy = -xy) better: "
                           f"{e_alt:.3e} vs {e_ref:.3e} rad")
