"""Quaternion / rigid-body attitude reference (scalar-last Hamilton, q_IB).

Conventions from fmus/dynamics/readme.md:
  * q = [x, y, z, w], Hamilton product, q_IB maps body -> inertial: v_I = q v_B q*
  * w: body-frame components of the body's angular velocity relative to MCI
  * q_dot = 1/2 q ⊗ (w, 0)
  * w_dot = J^-1 (tau - w × J w) + u_alpha
  * gravity gradient: tau = sum 3 mu / |rho|^5 (rho_B × J rho_B),
    rho_B the body-frame vector from the attracting body to the spacecraft
"""
from __future__ import annotations

import numpy as np


def cross(a, b) -> np.ndarray:
    """3-vector cross product (np.cross is slow for single vectors)."""
    return np.array([a[1] * b[2] - a[2] * b[1],
                     a[2] * b[0] - a[0] * b[2],
                     a[0] * b[1] - a[1] * b[0]])


def qmul(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Hamilton product p ⊗ q, scalar-last."""
    pv, pw = p[:3], p[3]
    qv, qw = q[:3], q[3]
    v = pw * qv + qw * pv + cross(pv, qv)
    w = pw * qw - pv @ qv
    return np.array([v[0], v[1], v[2], w])


def qconj(q: np.ndarray) -> np.ndarray:
    return np.array([-q[0], -q[1], -q[2], q[3]])


def qnormalize(q: np.ndarray) -> np.ndarray:
    return np.asarray(q, dtype=float) / np.linalg.norm(q)


def qrot(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """v_I = q v_B q* (q need not be exactly unit; it is normalised)."""
    q = qnormalize(q)
    vq = np.array([v[0], v[1], v[2], 0.0])
    return qmul(qmul(q, vq), qconj(q))[:3]


def dcm(q: np.ndarray) -> np.ndarray:
    """Rotation matrix R(q) with v_I = R v_B (q normalised first)."""
    x, y, z, w = qnormalize(q)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def error_angle(q_a: np.ndarray, q_b: np.ndarray) -> float:
    """Rotation angle of q_a^-1 ⊗ q_b: 2 atan2(|q_v|, |q_w|) (sign-invariant)."""
    dq = qmul(qconj(qnormalize(q_a)), qnormalize(q_b))
    return 2.0 * np.arctan2(np.linalg.norm(dq[:3]), abs(dq[3]))


def inertia_matrix(xx, yy, zz, xy, xz, yz) -> np.ndarray:
    """Inertia tensor from the readme's six parameters.

    ASSUMPTION (the readme does not say): `xy`, `xz`, `yz` are the off-diagonal
    *tensor elements* J_xy, J_xz, J_yz, i.e. J = [[xx, xy, xz], [xy, yy, yz],
    [xz, yz, zz]], not the products of inertia (which would enter with a minus).
    """
    return np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]], dtype=float)


def gravity_gradient_torque(mu: float, rho_b: np.ndarray, J: np.ndarray) -> np.ndarray:
    r2 = rho_b @ rho_b
    r = np.sqrt(r2)
    return 3.0 * mu / (r2 * r2 * r) * cross(rho_b, J @ rho_b)


def attitude_rhs(q, w, J, Jinv, tau, alpha=None):
    """(q_dot, w_dot)."""
    wq = np.array([w[0], w[1], w[2], 0.0])
    qd = 0.5 * qmul(q, wq)
    wd = Jinv @ (tau - cross(w, J @ w))
    if alpha is not None:
        wd = wd + alpha
    return qd, wd


def inertial_angular_momentum(q, w, J) -> np.ndarray:
    """H_I = R(q) J w."""
    return dcm(q) @ (J @ w)
