"""Independent numpy reference of the VisionNavigation EKF (Colagrossi et al. 2021 §4).

Written from the paper and from fmus/navigation/readme.md, fmus/camera/readme.md and docs/conventions.md.
No project code is imported or called; every formula below is implemented here. The Rust source
(fmus/navigation/src/ekf.rs, lib.rs) was read only to learn the modelling *choices* listed under "choices",
so that this filter can be compared with the FMU to round-off.

Paper equations implemented
---------------------------
- State (eq. 25) v = [x, xdot, dq, dw_C]; x = r_C - r_T (MCI), dq = q_T^-1 (x) q_C, dw_C = w_C - R_TC w_T
  (eqs. 7, 11).
- Translational prediction: eq. (13) without perturbations plus the known control (eq. 15),
  xddot = Xi(t) x + a_C, Xi from eq. (14) with mu_E, mu_M of the dynamics readme.
- Rotational prediction: the relative attitude dynamics with the chaser's known commanded angular acceleration
  alpha_C (u.alpha, chaser axes; the plant adds it to w_C') and no other torque. Implemented here from first
  principles (eq. 3 for each body, eq. 11 and R_TC' = R_TC [w_T x] - [w_C x] R_TC):
  dw' = I_C^-1(-w_C x I_C w_C) + alpha_C + w_C x (R_TC w_T) - R_TC I_T^-1(-w_T x I_T w_T),
  with w_C = dw + R_TC w_T.
  `eq12_as_printed` is eq. (12) term by term; the test checks both forms agree (the printed form is what the
  readme names; the first-principles form is the one propagated here).
  Kinematics dq' = 1/2 dq (x) (dw, 0) (eq. 4 for the relative quaternion).
- Measurement: pinhole stereo eqs. (26)-(30) in pixels, u = c_u + f_px x/z, v = c_v + f_px y/z,
  u_R = c_u + f_px (x + b)/z, with the feature vector rho_C = R_TC P_i - ^C A^I x (camera readme: the paper's
  printed "+" sign is a typo for x = r_C - r_T) and rho_K = R(q_mount)^T (rho_C - r_mount).
- P0 from eq. (33) read as variances (values are FMU parameters).

Choices taken from the readme (and confirmed in ekf.rs/lib.rs)
-------------------------------------------------------------
- Multiplicative attitude error: 12-state error e = [dx, dxdot, theta, d(dw)], true dq = dq_hat (x) exp(theta/2),
  theta in chaser axes; after the update dq_hat <- dq_hat (x) exp(theta/2) (exp = rotation by |theta| about
  theta/|theta|), theta reset to 0; var theta_i = 4 var q_i at t = 0.
- Onboard inputs (chaser.q, chaser.w, target.r, earth.r, u.a, u.alpha) are the values set before the doStep (under the
  Gauss-Seidel master: the truth at t + h) and are held over the filter step; w_C is the gyro value, and
  w_T = R_TC^T (w_C - dw).
- Translation propagated exactly: Phi = expm(A dt), forced response of the held a_C = the upper-right block of
  expm([[A, B], [0, 0]] dt) (Van Loan), B = [0; I]. (The FMU sums 5 terms of the series; the difference is
  (|Xi| dt^2)^6 ~ 1e-66.)
- Rotation: one classical RK4 step on (dq, dw, Phi_rot) per filter step with Phi_rot' = F Phi_rot, F evaluated at
  each RK4 stage; stage quaternions are not normalised (rates use their raw components, matrices use the
  normalised quaternion); the quaternion is normalised after the step. The continuous error-state Jacobian is
  theta' = -[dw x] theta + d(dw) (standard MEKF kinematics) and, for the dw rows, the derivative of the
  first-principles dw' above by complex-step differentiation (step 1e-30: exact to round-off) - no hand-derived
  Jacobian is shared with the FMU.
- Process noise per axis psd * [[dt^3/3, dt^2/2], [dt^2/2, dt]] on (x, xdot) with Q.acc and on (theta, dw) with
  Q.alpha, added after Phi P Phi^T; P symmetrised.
- Measurement Jacobian H (4 x 12 per marker, non-zero only in the x and theta columns) by complex-step
  differentiation of the pixel function; R = sigma_pix^2 I.
- Per-marker gate: marker used if flagged valid, all four pixels finite, predicted z_K > 0 and
  nu^T (H_i P H_i^T + R_i)^-1 nu <= gate.chi2, evaluated with the predicted P (not sequentially).
  Invalid -> `invalid`, behind the camera or gated -> `gated`.
- The accepted markers are processed in ONE batch. Here: the covariance (gain) form, K = P H^T S^-1 with
  S = H P H^T + R (4m x 4m), Joseph update P+ = (I - KH) P (I - KH)^T + K R K^T, nis = nu^T S^-1 nu
  (the FMU uses the information form; the two are algebraically equal). No update if nothing is accepted or
  the result is not finite.
- Timing (readme §Timing): filter instants t_k = k/rate, predict to each instant in (t, t + h], update at the
  last one if meas.t is new and within half a period of it; no update at t = 0.
"""
from __future__ import annotations

import dataclasses
import math

import numpy as np
from scipy.linalg import expm

from .dynamics import MU_E, MU_M

CS_STEP = 1e-30  # complex-step size


# ----------------------------------------------------------------------------- quaternions (scalar last, Hamilton)
def qmul(p, q):
    px, py, pz, pw = p
    qx, qy, qz, qw = q
    return np.array([
        pw * qx + px * qw + py * qz - pz * qy,
        pw * qy - px * qz + py * qw + pz * qx,
        pw * qz + px * qy - py * qx + pz * qw,
        pw * qw - px * qx - py * qy - pz * qz,
    ])


def qnormalise(q):
    # sqrt(q.q) (no abs): analytic, so it passes complex steps through.
    return q / np.sqrt(np.sum(q * q))


def rot(q):
    """Hamilton matrix of q_IB (v_I = R v_B); q is normalised first."""
    x, y, z, w = qnormalise(np.asarray(q))
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def qexp_half(theta):
    """exp(theta/2): rotation by |theta| about theta/|theta|."""
    a = float(np.linalg.norm(theta))
    if a == 0.0:
        return np.array([0.0, 0.0, 0.0, 1.0])
    return np.concatenate([math.sin(a / 2) * np.asarray(theta) / a, [math.cos(a / 2)]])


def cross(a, b):
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def skew(v):
    return np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


# ----------------------------------------------------------------------------- models
def xi(r_t, earth_r):
    """Eq. (14); r_t target relative to the Moon, earth_r Earth relative to the Moon (MCI, m)."""
    out = np.zeros((3, 3))
    for mu, r in ((MU_E, r_t - earth_r), (MU_M, r_t)):
        n = np.linalg.norm(r)
        u = r / n
        out += mu / n**3 * (3 * np.outer(u, u) - np.eye(3))
    return out


def eq12_as_printed(R, dw, w_t, I_c, I_t):
    """Eq. (12) torque-free, printed term by term (R = R_TC, w_t target rate in target axes)."""
    Rw = R @ w_t
    D = R.T @ I_c @ R - I_t
    brace = (-np.cross(dw, I_c @ dw) - np.cross(dw, I_c @ Rw) + I_c @ np.cross(dw, Rw) - np.cross(Rw, I_c @ dw)
             - R @ (D @ np.linalg.solve(I_t, -np.cross(w_t, I_t @ w_t)) + np.cross(w_t, D @ w_t)))
    return np.linalg.solve(I_c, brace)


@dataclasses.dataclass
class Params:
    markers: np.ndarray              # (n, 3) target body axes
    I_c: np.ndarray
    I_t: np.ndarray
    sigma_pix: float = 1.0
    q_acc: float = 7e-14
    q_alpha: float = 3e-17
    gate: float = 18.47
    rate: float = 1.0
    f_px: float = 0.03 / 5.5e-6
    c: tuple = (1024.0, 1024.0)
    baseline: float = 1.0
    mount_q: np.ndarray = dataclasses.field(default_factory=lambda: np.array([0.0, 0, 0, 1]))
    mount_r: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros(3))
    p0: np.ndarray = dataclasses.field(default_factory=lambda: np.array(
        [1.0] * 3 + [0.1] * 3 + [1e-5] * 3 + [0.1 * (math.pi / 180) ** 2] * 3))  # var x, xdot, q, dw
    init_x: np.ndarray = dataclasses.field(default_factory=lambda: np.array([0.0, 0, -200]))
    init_v: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros(3))
    init_dq: np.ndarray = dataclasses.field(default_factory=lambda: np.array([0.0, 0, 0, 1]))
    init_dw: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros(3))


def inertia(d: dict, who: str) -> np.ndarray:
    g = lambda k: float(d[f"{who}.inertia.{k}"])
    return np.array([[g("xx"), g("xy"), g("xz")], [g("xy"), g("yy"), g("yz")], [g("xz"), g("yz"), g("zz")]])


def params_from_fmu_values(v: dict, markers: np.ndarray) -> Params:
    """Params from the FMU's parameter values by name (start values or as set)."""
    vec = lambda name, n: np.array([float(v[f"{name}[{k}]"]) for k in range(1, n + 1)])
    return Params(
        markers=np.asarray(markers, float), I_c=inertia(v, "chaser"), I_t=inertia(v, "target"),
        sigma_pix=float(v["sigma_pix"]), q_acc=float(v["Q.acc"]), q_alpha=float(v["Q.alpha"]),
        gate=float(v["gate.chi2"]), rate=float(v["rate"]),
        f_px=float(v["focal_length"]) / float(v["pixel_pitch"]),
        c=tuple(vec("principal_point", 2)), baseline=float(v["baseline"]),
        mount_q=vec("mount.q", 4), mount_r=vec("mount.r", 3),
        p0=np.concatenate([vec("P0.var_x", 3), vec("P0.var_xdot", 3), vec("P0.var_q", 3), vec("P0.var_w", 3)]),
        init_x=vec("init.x", 3), init_v=vec("init.xdot", 3), init_dq=vec("init.dq", 4), init_dw=vec("init.dw", 3))


class EKF:
    def __init__(self, p: Params):
        self.p = p
        self._a_km = rot(p.mount_q).T   # body -> left camera
        self._I_c_inv = np.linalg.inv(p.I_c)
        self._I_t_inv = np.linalg.inv(p.I_t)
        self.x = p.init_x.astype(float).copy()
        self.v = p.init_v.astype(float).copy()
        self.dq = qnormalise(p.init_dq.astype(float))
        self.dw = p.init_dw.astype(float).copy()
        var = p.p0.astype(float).copy()
        var[6:9] *= 4.0  # theta ~ 2 q_v
        self.P = np.diag(var)
        self.t = 0.0
        self.k = 0
        self.last_tag = None
        self.report = dict(used=0, gated=0, invalid=0, nis=0.0, dof=0)
        self.update_t = -1.0

    # --- rotation
    def dw_rate(self, dq, dw, w_c, alpha_c):
        p = self.p
        R = rot(dq).T                      # R_TC
        w_t = R.T @ (w_c - dw)
        u = R @ w_t                        # = w_C - dw
        wdot_c = self._I_c_inv @ -cross(w_c, p.I_c @ w_c) + alpha_c
        wdot_t = self._I_t_inv @ -cross(w_t, p.I_t @ w_t)
        return wdot_c + cross(w_c, u) - R @ wdot_t

    def rot_jacobian(self, dq, dw, w_c, alpha_c):
        F = np.zeros((6, 6))
        F[0:3, 0:3] = -skew(dw)
        F[0:3, 3:6] = np.eye(3)
        for j in range(3):
            e = np.zeros(3, complex)
            e[j] = 1j * CS_STEP
            dq_p = qmul(dq.astype(complex), np.concatenate([e / 2, [1.0]]))
            F[3:6, j] = self.dw_rate(dq_p, dw.astype(complex), w_c, alpha_c).imag / CS_STEP
            F[3:6, 3 + j] = self.dw_rate(dq.astype(complex), dw + e, w_c, alpha_c).imag / CS_STEP
        return F

    def rot_step(self, dt, w_c, alpha_c):
        def rhs(q, w, phi):
            qdot = 0.5 * qmul(q, np.concatenate([w, [0.0]]))
            return qdot, self.dw_rate(q, w, w_c, alpha_c), self.rot_jacobian(q, w, w_c, alpha_c) @ phi

        q0, w0, p0 = self.dq, self.dw, np.eye(6)
        k1 = rhs(q0, w0, p0)
        k2 = rhs(q0 + k1[0] * dt / 2, w0 + k1[1] * dt / 2, p0 + k1[2] * dt / 2)
        k3 = rhs(q0 + k2[0] * dt / 2, w0 + k2[1] * dt / 2, p0 + k2[2] * dt / 2)
        k4 = rhs(q0 + k3[0] * dt, w0 + k3[1] * dt, p0 + k3[2] * dt)
        comb = [a + 2 * b + 2 * c + d for a, b, c, d in zip(k1, k2, k3, k4)]
        q1 = q0 + comb[0] * dt / 6
        return qnormalise(q1), w0 + comb[1] * dt / 6, p0 + comb[2] * dt / 6

    # --- prediction
    def predict(self, dt, ob):
        M = np.zeros((9, 9))
        M[0:3, 3:6] = np.eye(3)
        M[3:6, 0:3] = xi(ob["target.r"], ob["earth.r"])
        M[3:6, 6:9] = np.eye(3)
        E = expm(M * dt)
        phi_t, gamma = E[0:6, 0:6], E[0:6, 6:9]
        xv = phi_t @ np.concatenate([self.x, self.v]) + gamma @ ob["u.a"]
        self.dq, self.dw, phi_r = self.rot_step(dt, ob["chaser.w"], ob["u.alpha"])
        self.x, self.v = xv[0:3], xv[3:6]
        Phi = np.zeros((12, 12))
        Phi[0:6, 0:6] = phi_t
        Phi[6:12, 6:12] = phi_r
        Q = np.zeros((12, 12))
        for i0, psd in ((0, self.p.q_acc), (6, self.p.q_alpha)):
            for k in range(3):
                a, b = i0 + k, i0 + 3 + k
                Q[a, a] = psd * dt**3 / 3
                Q[a, b] = Q[b, a] = psd * dt**2 / 2
                Q[b, b] = psd * dt
        P = Phi @ self.P @ Phi.T + Q
        self.P = 0.5 * (P + P.T)

    # --- measurement
    def pixels(self, x, theta, a_ci, i):
        """Predicted [uL, vL, uR, vR] of marker i at estimate (x, dq_hat (x) [theta/2, 1]) and the camera-frame
        point; a_ci = R(q_C)^T."""
        p = self.p
        dq = qmul(self.dq.astype(np.result_type(theta, float)), np.concatenate([np.asarray(theta) / 2, [1.0]]))
        rho_c = rot(dq).T @ p.markers[i] - a_ci @ x
        k = self._a_km @ (rho_c - p.mount_r)
        X, Y, Z = k
        f = p.f_px
        return np.array([p.c[0] + f * X / Z, p.c[1] + f * Y / Z, p.c[0] + f * (X + p.baseline) / Z,
                         p.c[1] + f * Y / Z]), k

    def marker_model(self, a_ci, i):
        z0, k = self.pixels(self.x, np.zeros(3), a_ci, i)
        if not k[2] > 0:
            return None
        H = np.zeros((4, 12))
        for j in range(3):
            e = np.zeros(3, complex)
            e[j] = 1j * CS_STEP
            H[:, j] = self.pixels(self.x + e, np.zeros(3, complex), a_ci, i)[0].imag / CS_STEP
            H[:, 6 + j] = self.pixels(self.x.astype(complex), e, a_ci, i)[0].imag / CS_STEP
        return z0, H

    def update(self, q_c, z, valid):
        p = self.p
        s2 = p.sigma_pix**2
        rep = dict(used=0, gated=0, invalid=0, nis=0.0, dof=0)
        Hs, nus = [], []
        a_ci = rot(q_c).T
        for i in range(len(p.markers)):
            zi = np.asarray(z[i], float)
            if not valid[i] or not np.all(np.isfinite(zi)):
                rep["invalid"] += 1
                continue
            m = self.marker_model(a_ci, i)
            if m is None:
                rep["gated"] += 1
                continue
            zp, H = m
            nu = zi - zp
            S = H @ self.P @ H.T + s2 * np.eye(4)
            try:
                d2 = float(nu @ np.linalg.solve(S, nu))
            except np.linalg.LinAlgError:
                d2 = math.inf
            if not d2 <= p.gate:
                rep["gated"] += 1
                continue
            Hs.append(H)
            nus.append(nu)
        if not Hs:
            return rep
        H = np.vstack(Hs)
        nu = np.concatenate(nus)
        S = H @ self.P @ H.T + s2 * np.eye(len(nu))
        K = np.linalg.solve(S, H @ self.P).T        # P H^T S^-1 (S, P symmetric)
        dx = K @ nu
        IKH = np.eye(12) - K @ H
        Pn = IKH @ self.P @ IKH.T + s2 * K @ K.T
        nis = float(nu @ np.linalg.solve(S, nu))
        if not (np.all(np.isfinite(dx)) and np.all(np.isfinite(Pn))):
            rep["gated"] += len(Hs)
            return rep
        self.x = self.x + dx[0:3]
        self.v = self.v + dx[3:6]
        self.dq = qmul(self.dq, qexp_half(dx[6:9]))
        self.dw = self.dw + dx[9:12]
        self.P = 0.5 * (Pn + Pn.T)
        rep.update(used=len(Hs), nis=nis, dof=4 * len(Hs))
        return rep

    # --- FMU timing
    def do_step(self, t, h, inputs: dict):
        """inputs: 'chaser.q', 'chaser.w', 'target.r', 'earth.r', 'u.a', 'u.alpha' (arrays), 'meas.t', 'z' (n, 4), 'valid' (n,)."""
        t1 = t + h
        r = self.p.rate
        k1 = math.floor(t1 * r + 1e-9 * (1 + t1 * r))
        if k1 <= self.k:
            return
        rep = dict(used=0, gated=0, invalid=0, nis=0.0, dof=0)
        for k in range(self.k + 1, k1 + 1):
            tk = k / r
            self.predict(tk - self.t, inputs)
            self.t = tk
        tag = inputs["meas.t"]
        if math.isfinite(tag) and self.last_tag != tag and abs(tag - self.t) <= 0.5 / r:
            rep = self.update(inputs["chaser.q"], inputs["z"], inputs["valid"])
            self.last_tag = tag
            self.update_t = self.t
        self.k = k1
        self.report = rep

    def sigma(self):
        return np.sqrt(np.maximum(np.diag(self.P), 0.0))
