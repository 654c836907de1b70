"""Self-checks of the references themselves (no FMU needed): each formula against an
independent numerical construction.

Kind: independent (no FMU, no project code: the references against other constructions).
"""
from __future__ import annotations

import math

import numpy as np

from reference import attitude as A
from reference import dynamics as D
from reference import ephem as E


def _disk_fraction_numeric(a, b, c, n=1500):
    """Uncovered fraction of a disk of radius a (centre 0) by a disk of radius b at
    distance c, by midpoint quadrature on a polar grid (flat-sky approximation)."""
    rho = (np.arange(n) + 0.5) / n * a
    phi = (np.arange(n) + 0.5) / n * 2 * np.pi
    R, P = np.meshgrid(rho, phi)
    x, y = R * np.cos(P), R * np.sin(P)
    covered = (x - c) ** 2 + y ** 2 < b * b
    w = R  # polar area element
    return 1.0 - (w * covered).sum() / w.sum()


def test_shadow_area_fraction_vs_quadrature():
    # Place a spacecraft so the Sun/occulter apparent radii and separation take given values
    r_sun = np.array([1.5e11, 0.0, 0.0])
    for b_deg, c_rel in ((0.9, 0.3), (0.9, 0.8), (0.2, 0.5), (0.2, 1.1), (0.27, 0.9), (0.4, 1.0)):
        r_sc = np.zeros(3)
        d_sun = np.linalg.norm(r_sun - r_sc)
        a = math.asin(D.R_SUN / d_sun)
        b = math.radians(b_deg)
        c = (abs(a - b) + c_rel * (a + b - abs(a - b))) if c_rel <= 1 else (a + b) * c_rel
        dist = D.R_MOON / math.sin(b)
        # occulter centre direction at angle c from the Sun direction (seen from r_sc)
        r_body = r_sc + dist * np.array([math.cos(c), math.sin(c), 0.0])
        nu = D.occultation_fraction(r_sc, r_body, r_sun, D.R_MOON)
        # flat-sky quadrature with the same angular radii
        nu_num = _disk_fraction_numeric(a, b, c)
        assert abs(nu - nu_num) < 2e-3, (b_deg, c_rel, nu, nu_num)
    # full, total, annular
    assert D.occultation_fraction(np.zeros(3), np.array([0.0, 1e10, 0.0]), r_sun, D.R_MOON) == 1.0
    assert D.occultation_fraction(np.array([-2e6, 0, 0]), np.zeros(3), r_sun, D.R_MOON) == 0.0
    nu_ann = D.occultation_fraction(np.array([-4e8, 0, 0]), np.zeros(3), r_sun, D.R_MOON)
    a = math.asin(D.R_SUN / 1.504e11)
    b = math.asin(D.R_MOON / 4e8)
    assert b < a and abs(nu_ann - (1 - b * b / (a * a))) < 1e-12


def test_quaternion_conventions():
    rng = np.random.default_rng(1)
    q = A.qnormalize(rng.normal(size=4))
    v = rng.normal(size=3)
    assert np.allclose(A.dcm(q) @ v, A.qrot(q, v), atol=1e-14)
    # 90 deg about z (scalar-last): x_B -> y_I
    qz = np.array([0, 0, math.sin(math.pi / 4), math.cos(math.pi / 4)])
    assert np.allclose(A.qrot(qz, [1, 0, 0]), [0, 1, 0], atol=1e-15)
    # q_dot = 1/2 q ⊗ (w, 0) <=> q(t) = q0 ⊗ exp(w t / 2) for constant body rate
    w = np.array([0.3, -0.2, 0.5])
    nw = np.linalg.norm(w)
    qt = lambda t: A.qmul(q, np.r_[math.sin(nw * t / 2) * w / nw, math.cos(nw * t / 2)])  # noqa: E731
    h = 1e-6
    fd = (qt(1 + h) - qt(1 - h)) / (2 * h)
    qd, _ = A.attitude_rhs(qt(1.0), w, np.eye(3), np.eye(3), np.zeros(3))
    assert np.allclose(fd, qd, atol=1e-9)
    # body rate seen in inertial frame rotates vectors: d/dt (R v_B) = (R w) × (R v_B)
    vb = rng.normal(size=3)
    fd_v = (A.dcm(qt(1 + h)) @ vb - A.dcm(qt(1 - h)) @ vb) / (2 * h)
    assert np.allclose(fd_v, np.cross(A.dcm(qt(1.0)) @ w, A.dcm(qt(1.0)) @ vb), atol=1e-8)


def test_gravity_gradient_vs_point_masses():
    """3 mu/|rho|^5 (rho × J rho) == sum of point-mass torques of a small rigid body."""
    rng = np.random.default_rng(2)
    pts = rng.normal(size=(12, 3)) * np.array([3.0, 1.0, 0.5])
    m = rng.uniform(1, 5, size=12)
    pts -= (m[:, None] * pts).sum(0) / m.sum()  # CoM at origin
    J = sum(mi * (p @ p * np.eye(3) - np.outer(p, p)) for mi, p in zip(m, pts))
    mu = D.MU_M
    rho = np.array([2.0e6, -1.0e6, 0.7e6])  # attracting body -> spacecraft, body axes
    tau_pm = np.zeros(3)
    for mi, p in zip(m, pts):
        d = rho + p
        tau_pm += np.cross(p, -mu * mi * d / np.linalg.norm(d) ** 3)
    tau = A.gravity_gradient_torque(mu, rho, J)
    assert np.allclose(tau, tau_pm, rtol=1e-5, atol=1e-6 * np.abs(tau).max()), (tau, tau_pm)


def test_ephemeris_velocity_and_frames():
    L = E.legacy()
    et = D.DEFAULT_EPOCH + 12345.0
    re, ve, rs, vs = L.earth_sun_rel_moon_pv(et)
    h = 0.5
    re1, rs1 = L.earth_sun_rel_moon(et + h)
    re0, rs0 = L.earth_sun_rel_moon(et - h)
    assert np.allclose((re1 - re0) / (2 * h), ve, atol=1e-6)
    assert np.allclose((rs1 - rs0) / (2 * h), vs, atol=1e-5)
    # docs/constants.md §Ephemeris (check values): Moon wrt Earth at 2027-01-01
    r0, _ = L.earth_sun_rel_moon(D.DEFAULT_EPOCH)
    assert abs(np.linalg.norm(r0) - 391495397.0) < 5.0


def test_translational_rhs_terms():
    """Indirect terms: a body at the Earth's position relative to the Moon feels the
    Moon-relative acceleration of the Earth, -(mu_E + mu_M) r_E/|r_E|^3 + Sun tidal."""
    L = E.legacy()
    r_e, r_s = L.earth_sun_rel_moon(D.DEFAULT_EPOCH)
    cfg = D.Config(srp=False, sun_gravity=False)
    sc = D.spacecraft_from_params("target")
    # Earth term = direct + indirect: vanishes at the Moon's centre and is the tidal
    # field mu_E/|r_E|^3 (3 (e.r) e - r) close to it
    assert np.abs(D._third_body(D.MU_E, np.zeros(3), r_e)).max() < 1e-20
    r = np.array([6e4, -8e4, 3e4])
    e = r_e / np.linalg.norm(r_e)
    tidal = D.MU_E / np.linalg.norm(r_e) ** 3 * (3 * (e @ r) * e - r)
    a = D.translational_acceleration(r, r_e, r_s, sc, cfg) + D.MU_M * r / np.linalg.norm(r) ** 3
    assert np.linalg.norm(a - tidal) < 1e-3 * np.linalg.norm(tidal), (a, tidal)
    # SRP magnitude at ~1 AU for A/m = 0.01, C_R = 1.3: 5.9e-8 m/s^2, pointing away from the Sun
    cfg = D.Config(eclipse=False)
    a_srp, nu = D.srp_acceleration(np.zeros(3), r_e, r_s, sc, cfg)
    d = np.linalg.norm(r_s)
    assert nu == 1.0
    assert math.isclose(np.linalg.norm(a_srp), 4.54e-6 * (D.AU / d) ** 2 * 1.3 * 0.01, rel_tol=1e-14)
    assert a_srp @ r_s < 0
