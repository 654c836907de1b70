"""Mission-design references (issue 3), written from the paper §2.3-2.4 and docs/constants.md §CR3BP, §NRHO.

Nothing here imports or calls the Rust code.

* ``correct_symmetric``: symmetric xz-plane single shooting in the CR3BP (docs/constants.md §NRHO):
  z0 fixed, (x0, vy0) varied so that the next y = 0 crossing (t = T/2) has vx = vz = 0,
  with the crossing-time variation included:
      d(vx, vz) = [Phi_{(3,5),(0,4)} - (ax, az)^T Phi_{1,(0,4)} / vy] d(x0, vy0).
  STM from the variational equations (analytic CR3BP Jacobian), scipy DOP853, the
  crossing located by solve_ivp's event finder on the dense output.
* ``fer4bp_rhs`` / ``propagate_fer4bp``: Moon-centred J2000 point-mass model (Moon +
  Earth + Sun with indirect terms), GMs recomputed from the de421 header constants,
  Earth and Sun positions from the de421 package's legacy arrays (reference.ephem).
"""
from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from . import cr3bp
from .ephem import de421_gms_m3s2, legacy

MU = cr3bp.MU


# --------------------------------------------------------------------------------------
# CR3BP
# --------------------------------------------------------------------------------------
def _cr3bp_jacobian(s, mu=MU):
    x, y, z = s[:3]
    r1v = np.array([x + mu, y, z])
    r2v = np.array([x - 1 + mu, y, z])
    r1 = np.linalg.norm(r1v)
    r2 = np.linalg.norm(r2v)
    # Hessian of the effective potential U = (x^2+y^2)/2 + (1-mu)/r1 + mu/r2
    U = np.diag([1.0, 1.0, 0.0])
    for m, rv, r in ((1 - mu, r1v, r1), (mu, r2v, r2)):
        U += m * (3.0 * np.outer(rv, rv) / r ** 5 - np.eye(3) / r ** 3)
    A = np.zeros((6, 6))
    A[:3, 3:] = np.eye(3)
    A[3:, :3] = U
    A[3, 4] = 2.0
    A[4, 3] = -2.0
    return A


def _stm_rhs(t, y):
    s = y[:6]
    phi = y[6:].reshape(6, 6)
    return np.concatenate((cr3bp.cr3bp_rhs(t, s), (_cr3bp_jacobian(s) @ phi).ravel()))


def jacobi(s, mu=MU):
    x, y, z, vx, vy, vz = s
    r1 = np.sqrt((x + mu) ** 2 + y ** 2 + z ** 2)
    r2 = np.sqrt((x - 1 + mu) ** 2 + y ** 2 + z ** 2)
    return x ** 2 + y ** 2 + 2 * (1 - mu) / r1 + 2 * mu / r2 - (vx ** 2 + vy ** 2 + vz ** 2)


def half_period_crossing(state0, rtol=1e-13, with_stm=True, t_min=0.1, t_max=5.0):
    """First y = 0 crossing after t_min: (t, state, STM or None)."""
    def ev(t, y):
        return y[1]
    ev.terminal = True

    y0 = np.asarray(state0, float)
    fun = cr3bp.cr3bp_rhs
    if with_stm:
        y0 = np.concatenate((y0, np.eye(6).ravel()))
        fun = _stm_rhs
    # integrate to t_min first so that the start (y = 0) is not taken as the crossing
    a = solve_ivp(fun, (0.0, t_min), y0, method="DOP853", rtol=rtol, atol=1e-14)
    assert a.success, a.message
    b = solve_ivp(fun, (t_min, t_max), a.y[:, -1], method="DOP853", rtol=rtol, atol=1e-14,
                  events=ev)
    assert b.success and len(b.t_events[0]) == 1, "no xz-plane crossing"
    t = float(b.t_events[0][0])
    y = b.y_events[0][0]
    return t, y[:6], (y[6:].reshape(6, 6) if with_stm else None)


def correct_symmetric(x0, z0, vy0, tol=1e-12, max_iter=30):
    """Returns dict(x0, z0, vy0, period, iterations, residual, half_state)."""
    for it in range(max_iter + 1):
        t, s, phi = half_period_crossing([x0, 0.0, z0, 0.0, vy0, 0.0])
        res = np.array([s[3], s[5]])
        if np.linalg.norm(res) < tol:
            return {"x0": x0, "z0": z0, "vy0": vy0, "period": 2.0 * t, "iterations": it,
                    "residual": float(np.linalg.norm(res)), "half_state": s}
        f = cr3bp.cr3bp_rhs(t, s)
        cols = [0, 4]
        J = phi[np.ix_([3, 5], cols)] - np.outer([f[3], f[5]], phi[1, cols]) / s[4]
        dx = np.linalg.solve(J, -res)
        x0 += dx[0]
        vy0 += dx[1]
    raise RuntimeError(f"symmetric corrector did not converge (last residual {np.linalg.norm(res):e})")


# --------------------------------------------------------------------------------------
# FER4BP (Moon-centred J2000, point masses, indirect terms), SI units
# --------------------------------------------------------------------------------------
_GM = None


def gms():
    global _GM
    if _GM is None:
        _GM = de421_gms_m3s2()
    return _GM


def fer4bp_rhs(t, y, et0, sun=True):
    g = gms()
    r_e, r_s = legacy().earth_sun_rel_moon(et0, t)
    r = y[:3]
    a = -g["M"] * r / (r @ r) ** 1.5
    bodies = [(g["E"], r_e)] + ([(g["S"], r_s)] if sun else [])
    for mu, rb in bodies:
        d = r - rb
        a = a - mu * (d / (d @ d) ** 1.5 + rb / (rb @ rb) ** 1.5)
    return np.concatenate((y[3:], a))


def propagate_fer4bp(state0, et0, et1, sun=True, rtol=1e-13):
    """State (m, m/s) at et1 from state0 at et0 (TDB seconds past J2000)."""
    sol = solve_ivp(fer4bp_rhs, (0.0, et1 - et0), np.asarray(state0, float), method="DOP853",
                    rtol=rtol, atol=1e-9, args=(et0, sun))
    assert sol.success, sol.message
    return sol.y[:, -1]
