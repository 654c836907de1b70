"""Energy-optimal 6-DOF guidance NLP (issue 5), written from the paper §3 (eqs. 15-24).

Nothing here imports or calls the Rust code; the problem comes from the JSON that
``harness guidance nlp`` writes (schema in test_guidance_nlp.py).

Model (the plant, eqs. 1-6, 15-16), through reference.dynamics / reference.attitude:
  * target and chaser point masses, FER4BP in Moon-centred J2000 (Moon + Earth + Sun with
    the indirect terms, cannonball SRP, optional conical shadow);
  * the chaser's relative state x = r_C - r_T, xdd = a(r_T + x) - a(r_T) + a_max u_trans
    (integrated as its own state, so the 1e-11 relative error of r_T does not leak in);
  * attitude: q_dot = 1/2 q ⊗ (w, 0), w_dot = J^-1 (tau - w × J w) (+ alpha_max u_rot
    for the chaser), tau = gravity gradient of Moon/Earth/Sun (+ SRP torque).
Earth and Sun positions: jplephem SPK on the problem's .bsp, sampled once on a 30 s grid
and interpolated with a CubicSpline (``SplineEphem``; the error is checked by the test).

Control parametrisation (eqs. 22-23, Legendre variant): s = t/t_f,
  u_trans(s) = sum_l a_l P_l(s), P_l shifted Legendre on [0, 1];
  u_rot,j(s) = alpha_0j/2 + sum_k [alpha_kj cos(k tau_j s) + beta_kj sin(k tau_j s)];
  p = [a_0..a_D (3 each), alpha_0..alpha_K (3 each), beta_1..beta_K (3 each), tau (3), t_f].
Objective F = 1/2 ∫ (|u_trans|^2 + |u_rot|^2) dt: the translational part in closed form
from the Legendre orthogonality (∫_0^1 P_l P_m ds = δ_lm/(2l+1)), the rotational part by
Gauss-Legendre quadrature with enough nodes for the highest frequency 8 max|tau|.

Solver: scipy SLSQP with analytic gradients from the variational (sensitivity)
equations integrated with the state (DOP853), not finite differences. The NLP is block
separable: the translational dynamics, the translational cost and constraints do not
depend on the rotational parameters, and the rotational cost does not depend on a_l;
the attitude constraints depend on a_l only through the gravity-gradient/SRP torque at
r_C, a ~1e-12 relative effect. So it is solved as two SLSQP problems, (1) the 9 a_l with
the x/xdot terminal, the |u_trans| bounds and the speed path constraint, then (2) the
rotational coefficients with the attitude terminal conditions and |u_rot| bounds on the
final r_C(t); both start from zero coefficients (or a seeded random guess), never from
the Rust solution. In (2) the Fourier frequencies tau are held at tau0 = 2 rad by
default: with tau free SLSQP wanders (the basis becomes ill-conditioned), while fixed-tau
solves give the same F_rot to 2e-5 for any tau0 in [0.5, 4.5] (tau0 = 2 pi, a periodic
basis, is 14 % worse). F_rot is ~1e-6 of F in a closing transfer, so this restriction
cannot move the cost comparison; ``free_tau=True`` adds a free-tau SLSQP polish.
The final check propagates the full model once more at tighter tolerance.

Terminal attitude constraint: the NLP states H = 1 - (δq_ε,w)^2 = 0. H has zero gradient
at its solution set, which SLSQP handles poorly; the solver here imposes the equivalent
vector form vec(δq_ε) = 0 (same feasible set for a unit quaternion) and H is reported.
"""
from __future__ import annotations

import dataclasses
import json
import math
import pathlib

import numpy as np
from scipy.integrate import solve_ivp
from scipy.interpolate import CubicSpline
from scipy.optimize import minimize

from . import attitude as att
from . import dynamics as D

J2000_JD = 2451545.0
DAY = 86400.0
REPO = pathlib.Path(__file__).resolve().parents[2]
DEFAULT_BSP = REPO / "cislunar" / "data" / "de421_2026_2036.bsp"

# constraint scales for SLSQP (residual / scale is what the solver sees)
SCALE_X = 100.0       # m
SCALE_V = 0.1         # m/s
SCALE_Q = 0.1         # quaternion vector part (~ half-angle, rad)
SCALE_W = 1e-4        # rad/s


# --------------------------------------------------------------------------------------
# ephemeris: jplephem SPK, CubicSpline on a fine grid
# --------------------------------------------------------------------------------------
def resolve_bsp(path: str | None) -> pathlib.Path:
    for cand in ([pathlib.Path(path), REPO / path] if path else []) + [DEFAULT_BSP]:
        if cand.is_file():
            return cand
    raise FileNotFoundError(f"ephemeris {path!r} not found (nor {DEFAULT_BSP})")


class SplineEphem:
    """Earth and Sun w.r.t. the Moon (m, J2000) at FMU time t = TDB s from ``epoch``.

    Implements ``earth_sun_rel_moon(epoch, t)`` so that reference.dynamics accepts it."""

    def __init__(self, bsp, epoch: float, t0: float, t1: float, step: float = 60.0):
        from jplephem.spk import SPK

        self.kernel = SPK.open(str(bsp))
        self.epoch = float(epoch)
        n = int(math.ceil((t1 - t0) / step)) + 8
        self.grid = t0 - 4 * step + step * np.arange(n + 1)
        self.step = step
        self.spl = CubicSpline(self.grid, self.direct(self.grid).T)

    def direct(self, t) -> np.ndarray:
        """(6, n) [r_E; r_S] straight from the SPK segments."""
        t = np.atleast_1d(np.asarray(t, float))
        days = np.floor(self.epoch / DAY)
        tdb = J2000_JD + days
        tdb2 = ((self.epoch - days * DAY) + t) / DAY
        k = self.kernel
        moon = k[3, 301].compute(tdb, tdb2)
        earth = k[3, 399].compute(tdb, tdb2)
        sun = k[0, 10].compute(tdb, tdb2)
        emb = k[0, 3].compute(tdb, tdb2)
        return np.vstack((earth - moon, sun - emb - moon)) * 1000.0

    def __call__(self, t) -> np.ndarray:
        return self.spl(t)

    def earth_sun_rel_moon(self, et1, et2=0.0):
        assert et1 == self.epoch
        y = self.spl(et2)
        return y[:3], y[3:]

    def max_interp_error(self) -> float:
        mid = self.grid[4:-5] + 0.5 * self.step
        return float(np.max(np.linalg.norm((self.spl(mid).T - self.direct(mid))
                                            .reshape(2, 3, -1), axis=1)))


# --------------------------------------------------------------------------------------
# control parametrisation
# --------------------------------------------------------------------------------------
def shifted_legendre(deg: int, s) -> np.ndarray:
    """(deg+1, len(s)) P_l(s) on [0, 1]: P_{n+1} = ((2n+1) x P_n - n P_{n-1})/(n+1), x = 2s-1."""
    s = np.atleast_1d(np.asarray(s, float))
    x = 2.0 * s - 1.0
    P = np.empty((deg + 1, len(s)))
    P[0] = 1.0
    if deg >= 1:
        P[1] = x
    for n in range(1, deg):
        P[n + 1] = ((2 * n + 1) * x * P[n] - n * P[n - 1]) / (n + 1)
    return P


@dataclasses.dataclass
class Param:
    deg: int = 2
    K: int = 4
    a_max: float = 1.0
    alpha_max: float = 1.0

    @property
    def na(self):
        return 3 * (self.deg + 1)

    @property
    def nb(self):
        return 3 * (2 * self.K + 1) + 3

    @property
    def n(self):
        return self.na + self.nb + 1

    def split(self, p):
        p = np.asarray(p, float)
        assert len(p) == self.n, (len(p), self.n)
        return p[:self.na], p[self.na:self.na + self.nb], p[-1]

    # translational
    def u_trans(self, a, s) -> np.ndarray:
        """(len(s), 3)."""
        return shifted_legendre(self.deg, s).T @ np.asarray(a).reshape(self.deg + 1, 3)

    def du_trans(self, s) -> np.ndarray:
        """(len(s), 3, na): d u_trans / d a (linear)."""
        P = shifted_legendre(self.deg, s)
        return np.stack([np.kron(P[:, m], np.eye(3)) for m in range(P.shape[1])])

    # rotational
    def u_rot(self, b, s, jac=False):
        """u (len(s), 3) and, if jac, dU (len(s), 3, nb)."""
        K = self.K
        s = np.atleast_1d(np.asarray(s, float))
        b = np.asarray(b, float)
        al = b[:3 * (K + 1)].reshape(K + 1, 3)
        be = b[3 * (K + 1):3 * (2 * K + 1)].reshape(K, 3)
        tau = b[3 * (2 * K + 1):]
        k = np.arange(1, K + 1, dtype=float)
        arg = k[None, :, None] * tau[None, None, :] * s[:, None, None]  # (M, K, 3)
        c, sn = np.cos(arg), np.sin(arg)
        u = 0.5 * al[0][None, :] + np.einsum("mkj,kj->mj", c, al[1:]) \
            + np.einsum("mkj,kj->mj", sn, be)
        if not jac:
            return u
        M = len(s)
        dU = np.zeros((M, 3, self.nb))
        for j in range(3):
            dU[:, j, j] = 0.5
            for kk in range(1, K + 1):
                dU[:, j, 3 * kk + j] = c[:, kk - 1, j]
                dU[:, j, 3 * (K + 1) + 3 * (kk - 1) + j] = sn[:, kk - 1, j]
            dU[:, j, 3 * (2 * K + 1) + j] = np.sum(
                k[None, :] * s[:, None] * (-al[1:, j][None, :] * sn[:, :, j]
                                           + be[:, j][None, :] * c[:, :, j]), axis=1)
        return u, dU

    # objective
    def cost_trans(self, a, tf):
        a = np.asarray(a).reshape(self.deg + 1, 3)
        w = 1.0 / (2.0 * np.arange(self.deg + 1) + 1.0)
        F = 0.5 * tf * np.sum(w[:, None] * a * a)
        g = tf * (w[:, None] * a).ravel()
        return F, g

    def _gl(self, b):
        tau = np.abs(np.asarray(b)[3 * (2 * self.K + 1):])
        n = 48 + int(math.ceil(2.0 * self.K * float(np.max(tau, initial=0.0))))
        x, w = np.polynomial.legendre.leggauss(n)
        return 0.5 * (x + 1.0), 0.5 * w

    def cost_rot(self, b, tf):
        s, w = self._gl(b)
        u, dU = self.u_rot(b, s, jac=True)
        F = 0.5 * tf * np.sum(w[:, None] * u * u)
        g = tf * np.einsum("m,mj,mjn->n", w, u, dU)
        return F, g

    def cost(self, p):
        a, b, tf = self.split(p)
        return self.cost_trans(a, tf)[0] + self.cost_rot(b, tf)[0]

    def delta_v(self, p):
        """∫ |a_C| dt (composite Gauss-Legendre, 200 panels of 10 nodes)."""
        a, b, tf = self.split(p)
        x, w = np.polynomial.legendre.leggauss(10)
        edges = np.linspace(0.0, 1.0, 201)
        s = (edges[:-1, None] + 0.5 * (x[None, :] + 1) * np.diff(edges)[:, None]).ravel()
        ww = (0.5 * w[None, :] * np.diff(edges)[:, None]).ravel()
        return float(tf * np.sum(ww * np.linalg.norm(self.a_max * self.u_trans(a, s), axis=1)))


# --------------------------------------------------------------------------------------
# problem
# --------------------------------------------------------------------------------------
def _spacecraft(d) -> D.Spacecraft:
    return D.Spacecraft(mass=float(d["mass"]), J=np.asarray(d["inertia"], float),
                        area=float(d["srp_area"]), cr=float(d["srp_cr"]),
                        cp=np.asarray(d["cp"], float))


def _Lmat(q):
    """L(q) with q ⊗ p = L(q) p (scalar-last Hamilton)."""
    x, y, z, w = q
    return np.array([[w, -z, y, x], [z, w, -x, y], [-y, x, w, z], [-x, -y, -z, w]])


def _Rmat(q):
    """R(q) with p ⊗ q = R(q) p."""
    x, y, z, w = q
    return np.array([[w, z, -y, x], [-z, w, x, y], [y, -x, w, z], [-x, -y, -z, w]])


def _skew(v):
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def _dtheta_dq(q):
    """(3, 4): body rotation angle of a quaternion perturbation, 2 vec(q* ⊗ dq)/|q|^2."""
    return 2.0 * _Lmat(att.qconj(q))[:3] / (q @ q)


def torque_and_jac(r, q, r_e, r_s, sc: D.Spacecraft, cfg: D.Config, a_srp=None):
    """Total external torque (body) and d tau / d theta (3x3, body-rotation perturbation,
    rho_B -> rho_B + rho_B × dθ)."""
    tau = np.zeros(3)
    T = np.zeros((3, 3))
    R = att.dcm(q)
    J = sc.J
    if cfg.gravity_gradient:
        # as cislunar's plant: the Sun's gradient only with sun_gravity on (reference.
        # dynamics.torque always includes it; identical with the default switches)
        srcs = [(D.MU_M, np.zeros(3)), (D.MU_E, r_e)] + ([(D.MU_S, r_s)] if cfg.sun_gravity else [])
        for mu, rb in srcs:
            rho = R.T @ (r - rb)
            r2 = rho @ rho
            k = 3.0 * mu / (r2 * r2 * math.sqrt(r2))
            Jr = J @ rho
            tau += k * att.cross(rho, Jr)
            T += k * (_skew(rho) @ J - _skew(Jr)) @ _skew(rho)
    if cfg.srp_torque and cfg.srp:
        if a_srp is None:
            a_srp, _ = D.srp_acceleration(r, r_e, r_s, sc, cfg)
        f = R.T @ (sc.mass * a_srp)
        tau += att.cross(sc.cp, f)
        T += _skew(sc.cp) @ _skew(f)
    return tau, T


def gravity_jacobian(r, r_e, r_s, sc, cfg):
    """d a / d r (3x3) of D.translational_acceleration (nu held fixed)."""
    G = np.zeros((3, 3))
    srcs = [(D.MU_M, np.zeros(3)), (D.MU_E, r_e)]
    if cfg.sun_gravity:
        srcs.append((D.MU_S, r_s))
    if cfg.srp:
        nu = D.sunlit_fraction(r, r_e, r_s, cfg.shadow_combine) if cfg.eclipse else 1.0
        # a_srp = k (r - r_s)/|r - r_s|^3: a point mass of parameter -k at the Sun
        srcs.append((-nu * D.P0 * D.AU ** 2 * sc.cr * sc.area / sc.mass, r_s))
    for mu, rb in srcs:
        d = r - rb
        d2 = d @ d
        nd = math.sqrt(d2)
        G += mu * (3.0 * np.outer(d, d) / (d2 * d2 * nd) - np.eye(3) / (d2 * nd))
    return G


class Problem:
    def __init__(self, js: dict, ephem_step: float = 30.0):
        self.js = js
        self.epoch = float(js["epoch_tdb_s"])
        self.t0 = float(js.get("t0", 0.0))
        self.tf = float(js["tf"])
        assert not js.get("tf_free", False), "tf_free problems are not supported here"
        pz = js["parametrisation"]
        self.par = Param(int(pz["poly_degree"]), int(pz["fourier_order"]),
                         float(pz["a_max"]), float(pz["alpha_max"]))
        st = np.asarray(js["state0"], float)
        assert st.shape == (26,)
        self.rT0, self.vT0, self.qT0, self.wT0 = st[0:3], st[3:6], st[6:10], st[10:13]
        self.x0, self.xd0, self.qC0, self.wC0 = st[13:16], st[16:19], st[19:23], st[23:26]
        self.scT = _spacecraft(js["target"])
        self.scC = _spacecraft(js["chaser"])
        sw = js["switches"]
        self.cfg = D.Config(epoch=self.epoch, sun_gravity=bool(sw["sun_gravity"]),
                            srp=bool(sw["srp"]), eclipse=bool(sw["eclipse"]),
                            gravity_gradient=bool(sw["gravity_gradient"]),
                            srp_torque=bool(sw["srp_torque"]))
        tm = js["terminal"]
        self.x_d = np.asarray(tm["x_d"], float)
        self.xdot_d = np.asarray(tm["xdot_d"], float)
        # attitude free (phase 1 of the Rust sequencer) when dq_d is null: no attitude
        # rows, the rotational controls stay zero
        self.att_free = tm.get("dq_d") is None
        self.dq_d = np.array([0.0, 0.0, 0.0, 1.0]) if self.att_free else np.asarray(tm["dq_d"], float)
        self.dw_d = np.zeros(3) if self.att_free else np.asarray(tm["dw_d"], float)
        self.bound_nodes = int(js["bound_nodes"])
        path = js.get("path") or {}
        # path constraints (fmus/rendezvous/src/nlp.rs): at k interior nodes s_i = i/(k+1):
        # speed of x seen in the target body frame |R_T^T (xdot - w_T,I × x)| <= speed_max,
        # keep-out |x| >= keep_out, corridor |P (R_T^T x - origin)| <= radius (target body)
        self.speed_max = path.get("speed_max")
        self.keep_out = path.get("keep_out")
        self.corridor = path.get("corridor")
        self.path_k = int(path.get("nodes", path.get("speed_nodes")) or 0)
        if self.speed_max is None and self.keep_out is None and self.corridor is None:
            self.path_k = 0
        self.bsp = resolve_bsp(js.get("ephemeris"))
        self.eph = SplineEphem(self.bsp, self.epoch, self.t0, self.t0 + self.tf, ephem_step)
        self.JinvT = np.linalg.inv(self.scT.J)
        self.JinvC = np.linalg.inv(self.scC.J)
        self.cfg_fast = self.cfg
        self.sunlit = None
        self._target = None
        self.terminal_frame = tm.get("frame") or "MCI"
        if self.terminal_frame.lower() not in ("mci", "inertial"):
            self._map_terminal()

    def _map_terminal(self):
        """x_d, xdot_d given as constant components in a target frame (as nlp.rs::desired):
        x_d = M x, xdot_d = M v + w_I × x_d at t_f, M frame -> MCI, w_I its rate (MCI)."""
        yf = self.target()["sol"].y[:, -1]
        fr = self.terminal_frame.lower().replace("_", "")
        if fr in ("targetbody", "body"):
            M = att.dcm(yf[6:10])
            wI = M @ yf[10:13]
        elif fr == "lvlh":
            r, v = yf[:3], yf[3:6]
            re, rs = self.eph.earth_sun_rel_moon(self.epoch, self.t0 + self.tf)
            aT = D.translational_acceleration(r, re, rs, self.scT, self.cfg)
            C = D.lvlh_matrix(r, v)
            M = C.T
            wI = C.T @ D.lvlh_rate(r, v, aT)
        else:
            raise ValueError(f"terminal frame {self.terminal_frame!r}")
        xb, vb = self.x_d.copy(), self.xdot_d.copy()
        self.x_d = M @ xb
        self.xdot_d = M @ vb + np.cross(wI, self.x_d)

    @classmethod
    def from_file(cls, path, **kw):
        return cls(json.loads(pathlib.Path(path).read_text()), **kw)

    # times: the control uses s = (t - t0)/tf; propagation from t0 to t0 + tf
    def s_of(self, t):
        return (np.asarray(t) - self.t0) / self.tf

    def nodes(self, n):
        """Bound nodes: n equally spaced s in [0, 1], ends included (n = 1: s = 0)."""
        return np.linspace(0.0, 1.0, n) if n > 1 else np.array([0.0])

    def path_nodes(self):
        k = self.path_k
        return np.arange(1, k + 1) / (k + 1.0)

    def _target_frames(self, t):
        """(A (m,3,3) MCI -> target body, w_I (m,3)) of the uncontrolled target at times t."""
        y = self.target()["sol"].sol(np.atleast_1d(t))
        A = np.stack([att.dcm(y[6:10, i]).T for i in range(y.shape[1])])
        wI = np.stack([A[i].T @ y[10:13, i] for i in range(y.shape[1])])
        return A, wI

    def path_values(self, Y, tn, S=None):
        """Path rows c >= 0 (scaled O(1)) at node times tn from trans states Y (m, 12+..) and,
        if S (m, 6, na) is given, their Jacobians."""
        if not self.path_k:
            return np.zeros(0), np.zeros((0, 0 if S is None else S.shape[2])), {}
        A, wI = self._target_frames(tn)
        x, xd = Y[:, 6:9], Y[:, 9:12]
        c, J, vals = [], [], {}
        if self.speed_max is not None:
            vB = np.einsum("mij,mj->mi", A, xd - np.cross(wI, x))
            c.append(1.0 - np.sum(vB ** 2, axis=1) / self.speed_max ** 2)
            vals["speed_max_nodes"] = float(np.max(np.linalg.norm(vB, axis=1)))
            if S is not None:
                Sx, Sv = S[:, :3], S[:, 3:]
                W = np.stack([_skew(w) for w in wI])
                dv = np.einsum("mij,mjn->min", A, Sv - np.einsum("mij,mjn->min", W, Sx))
                J.append(-2.0 * np.einsum("mi,min->mn", vB, dv) / self.speed_max ** 2)
        if self.keep_out is not None:
            R = float(self.keep_out)
            nx = np.linalg.norm(x, axis=1)
            c.append(nx / R - 1.0)
            vals["min_range_nodes"] = float(np.min(nx))
            if S is not None:
                J.append(np.einsum("mi,min->mn", x / nx[:, None], S[:, :3]) / R)
        if self.corridor is not None:
            o = np.asarray(self.corridor["origin"], float)
            ax = np.asarray(self.corridor["axis"], float)
            ax = ax / np.linalg.norm(ax)
            r = float(self.corridor["radius"])
            P = np.eye(3) - np.outer(ax, ax)
            e = np.einsum("ij,mj->mi", P, np.einsum("mij,mj->mi", A, x) - o)
            c.append(1.0 - np.sum(e ** 2, axis=1) / r ** 2)
            vals["corridor_max_nodes"] = float(np.max(np.linalg.norm(e, axis=1)))
            if S is not None:
                de = np.einsum("ij,mjk,mkn->min", P, A, S[:, :3])
                J.append(-2.0 * np.einsum("mi,min->mn", e, de) / r ** 2)
        cc = np.concatenate(c)
        JJ = np.vstack(J) if S is not None else None
        return cc, JJ, vals

    # ---------------------------------------------------------------- target (uncontrolled)
    def target(self, rtol=1e-12):
        if self._target is not None:
            return self._target
        t1 = self.t0 + self.tf
        y0 = np.concatenate((self.rT0, self.vT0, self.qT0, self.wT0))
        atol = np.array([1e-6] * 3 + [1e-10] * 3 + [1e-15] * 4 + [1e-17] * 3)
        sol = solve_ivp(D.rhs_6dof, (self.t0, t1), y0, method="DOP853", rtol=rtol, atol=atol,
                        args=(self.scT, self.cfg, self.eph, self.JinvT), dense_output=True)
        assert sol.success, sol.message
        grid = np.linspace(self.t0, t1, 121)
        yT = sol.sol(grid)
        # shadow: if target and the chaser's start/end points are in full sunlight on the
        # whole grid, nu = 1 identically and the fast path (eclipse off) is the same model
        if self.cfg.srp and self.cfg.eclipse:
            nus = []
            for k, t in enumerate(grid):
                re, rs = self.eph.earth_sun_rel_moon(self.epoch, t)
                for off in (np.zeros(3), self.x0, self.x_d):
                    nus.append(D.sunlit_fraction(yT[:3, k] + off, re, rs, self.cfg.shadow_combine))
            self.sunlit = bool(np.all(np.asarray(nus) == 1.0))
            if self.sunlit:
                self.cfg_fast = dataclasses.replace(self.cfg, eclipse=False)
        self._target = {"qf": sol.y[6:10, -1], "wf": sol.y[10:13, -1], "rf": sol.y[:3, -1],
                        "sol": sol, "nfev": sol.nfev}
        return self._target

    # ---------------------------------------------------------------- translation
    def propagate_trans(self, a, Da=None, rtol=1e-11, t_eval=None):
        """Target + relative translational state with sensitivities wrt z = a / Da.
        Returns y(t_eval) (n, 12 + 6 na) and the final y."""
        par, cfg, scT, scC = self.par, self.cfg_fast, self.scT, self.scC
        na = par.na
        Da = np.ones(na) if Da is None else np.asarray(Da, float)
        amax, tf, t0 = par.a_max, self.tf, self.t0
        A = np.asarray(a, float).reshape(par.deg + 1, 3)
        eye3 = np.eye(3)

        def rhs(t, y):
            re, rs = self.eph.earth_sun_rel_moon(self.epoch, t)
            rT, vT, x, xd = y[0:3], y[3:6], y[6:9], y[9:12]
            rC = rT + x
            aT = D.translational_acceleration(rT, re, rs, scT, cfg)
            aC = D.translational_acceleration(rC, re, rs, scC, cfg)
            P = shifted_legendre(par.deg, (t - t0) / tf)[:, 0]
            u = P @ A
            S = y[12:].reshape(6, na)
            G = gravity_jacobian(rC, re, rs, scC, cfg)
            B = amax * np.kron(P, eye3) * Da
            dS = np.vstack((S[3:], G @ S[:3] + B))
            return np.concatenate((vT, aT, xd, aC - aT + amax * u, dS.ravel()))

        y0 = np.concatenate((self.rT0, self.vT0, self.x0, self.xd0, np.zeros(6 * na)))
        atol = np.concatenate(([1e-5] * 3, [1e-9] * 3, [1e-8] * 3, [1e-12] * 3,
                               [1e-7] * (3 * na), [1e-11] * (3 * na)))
        t1 = t0 + tf
        te = np.asarray([t1] if t_eval is None else t_eval, float)
        sol = solve_ivp(rhs, (t0, t1), y0, method="DOP853", rtol=rtol, atol=atol, t_eval=te)
        assert sol.success, sol.message
        return sol.y.T, sol.y[:, -1], sol.nfev

    # ---------------------------------------------------------------- chaser attitude
    def rc_spline(self, ytrans_grid, grid):
        rE_rS = self.eph(grid).T  # (6, n)
        rC = (ytrans_grid[:, 0:3] + ytrans_grid[:, 6:9]).T
        return CubicSpline(grid, np.vstack((rE_rS, rC)).T)

    def propagate_att(self, b, spl, Db=None, rtol=1e-11, sens=True):
        par, cfg, sc = self.par, self.cfg_fast, self.scC
        nb = par.nb
        Db = np.ones(nb) if Db is None else np.asarray(Db, float)
        J, Jinv = sc.J, self.JinvC
        alm, tf, t0 = par.alpha_max, self.tf, self.t0
        b = np.asarray(b, float)

        def rhs(t, y):
            e = spl(t)
            re, rs, rC = e[0:3], e[3:6], e[6:9]
            q, w = y[0:4], y[4:7]
            u, dU = par.u_rot(b, (t - t0) / tf, jac=True)
            a_srp = D.srp_acceleration(rC, re, rs, sc, cfg)[0] if cfg.srp else None
            tau, T = torque_and_jac(rC, q, re, rs, sc, cfg, a_srp)
            Jw = J @ w
            qd = 0.5 * att.qmul(q, np.array([w[0], w[1], w[2], 0.0]))
            wd = Jinv @ (tau - att.cross(w, Jw)) + alm * u[0]
            if not sens:
                return np.concatenate((qd, wd))
            Sq = y[7:7 + 4 * nb].reshape(4, nb)
            Sw = y[7 + 4 * nb:].reshape(3, nb)
            dSq = 0.5 * (_Rmat(np.array([w[0], w[1], w[2], 0.0])) @ Sq + _Lmat(q)[:, :3] @ Sw)
            Aw = Jinv @ (-_skew(w) @ J + _skew(Jw))
            Aq = Jinv @ T @ _dtheta_dq(q)
            dSw = Aq @ Sq + Aw @ Sw + alm * dU[0] * Db
            return np.concatenate((qd, wd, dSq.ravel(), dSw.ravel()))

        y0 = np.concatenate((self.qC0, self.wC0))
        atol = [1e-14] * 4 + [1e-16] * 3
        if sens:
            y0 = np.concatenate((y0, np.zeros(7 * nb)))
            atol += [1e-11] * (4 * nb) + [1e-14] * (3 * nb)
        sol = solve_ivp(rhs, (t0, t0 + tf), y0, method="DOP853", rtol=rtol,
                        atol=np.asarray(atol), t_eval=[t0 + tf])
        assert sol.success, sol.message
        return sol.y[:, -1], sol.nfev

    # ---------------------------------------------------------------- terminal conditions
    def attitude_terminal(self, qC, wC):
        """(vec(δq_ε) (3), δω - δω_d (3), H, d/dqC (6x4), d/dwC (6x3))."""
        tg = self.target()
        qT = att.qnormalize(tg["qf"])
        wT = tg["wf"]
        qCn = att.qnormalize(qC)
        dq = att.qmul(att.qconj(qT), qCn)
        dqe = att.qmul(dq, att.qconj(att.qnormalize(self.dq_d)))
        H = 1.0 - dqe[3] ** 2
        M = (_Rmat(att.qconj(att.qnormalize(self.dq_d))) @ _Lmat(att.qconj(qT)))
        # d vec(dqe)/d qC including the normalisation qC/|qC|
        nq = np.linalg.norm(qC)
        dN = (np.eye(4) - np.outer(qCn, qCn)) / nq
        Jq = M[:3] @ dN
        Rt_wT = att.dcm(dq).T @ wT
        dw = wC - Rt_wT - self.dw_d
        # chaser perturbed by a body rotation dθ: R(δq) -> R(δq)(I + [dθ×]), so
        # R^T wT -> R^T wT + (R^T wT) × dθ and δω -> δω - [(R^T wT)×] dθ
        Jw_q = -_skew(Rt_wT) @ _dtheta_dq(qC)
        Jac_q = np.vstack((Jq, Jw_q))
        Jac_w = np.vstack((np.zeros((3, 3)), np.eye(3)))
        return dqe[:3], dw, H, Jac_q, Jac_w

    # ---------------------------------------------------------------- evaluation of a p
    def evaluate(self, p, rtol=1e-12, grid_n=241):
        """Full-model propagation of a parameter vector: residuals, cost, path values."""
        par = self.par
        a, b, tf_p = par.split(p)
        grid = self.t0 + self.tf * np.linspace(0.0, 1.0, grid_n)
        sn = self.t0 + self.tf * self.path_nodes()
        te = np.unique(np.concatenate((grid, sn)))
        Y, yf, nfev_t = self.propagate_trans(a, rtol=rtol, t_eval=te)
        spl = self.rc_spline(Y, te)
        ya, nfev_a = self.propagate_att(b, spl, rtol=rtol, sens=False)
        vq, dw, H, _, _ = self.attitude_terminal(ya[:4], ya[4:7])
        if self.att_free:
            vq, dw, H = np.zeros(3), np.zeros(3), 0.0
        sb = self.nodes(self.bound_nodes)
        ut = par.u_trans(a, sb)
        ur = par.u_rot(b, sb)
        out = {"x_err": yf[6:9] - self.x_d, "v_err": yf[9:12] - self.xdot_d,
               "dq_vec": vq, "dw_err": dw, "H": H, "cost": par.cost(p),
               "cost_trans": par.cost_trans(a, self.tf)[0], "cost_rot": par.cost_rot(b, self.tf)[0],
               "dv": par.delta_v(p), "u_max": float(np.max(np.abs(np.hstack((ut, ur))))),
               "tf_p": tf_p, "nfev": nfev_t + nfev_a}
        if self.path_k:
            idx = np.searchsorted(te, sn)
            c, _, vals = self.path_values(Y[idx], sn)
            out.update(vals)
            out["path_min"] = float(np.min(c))
        return out

    # ---------------------------------------------------------------- SLSQP solve
    def solve(self, tau0=2.0, seed=None, maxiter=200, ftol=1e-8, free_tau=False, verbose=False):
        """Independent SLSQP solve; returns (p, info). Starts from zero coefficients
        (or a seeded random guess) and tau = tau0."""
        par = self.par
        tf = self.tf
        self.target()
        info = {}
        rng = np.random.default_rng(seed) if seed is not None else None

        # ----- (1) translational block
        a_opt, info["trans"] = self.solve_trans(rng, maxiter, ftol)
        res_a_success = info["trans"]["success"]
        if verbose:
            print("trans", info["trans"])

        # ----- (2) rotational block on the final r_C(t)
        grid = self.t0 + tf * np.linspace(0.0, 1.0, 241)
        Y, _, _ = self.propagate_trans(a_opt, t_eval=grid)
        spl = self.rc_spline(Y, grid)
        nb, ntau = par.nb, 3
        b0 = np.zeros(nb)
        b0[-ntau:] = tau0
        if rng is not None:
            b0[:-ntau] = 0.3 * rng.standard_normal(nb - ntau) * self._scale_b()
        # frequencies tau fixed at tau0 (u_rot is then linear in the coefficients); with
        # free_tau a second SLSQP frees them too (ill-conditioned: F_rot is flat in tau
        # for tau <~ 4.5, see the module docstring, so it is off by default)
        fixed = np.zeros(nb, bool)
        fixed[-ntau:] = True
        if self.att_free:
            b_opt = b0 * fixed
            ib = {"status": 0, "message": "attitude free: rotational controls zero", "nit": 0,
                  "nprop": 0, "nfev": 0, "ceq": np.zeros(0), "success": True, "cost": 0.0}
        else:
            b_opt, ib = self.solve_rot(spl, b0, fixed, maxiter, ftol)
        info["rot"] = ib
        if free_tau and not self.att_free:
            b2, i2 = self.solve_rot(spl, b_opt, np.zeros(nb, bool), maxiter, ftol)
            info["rot_free_tau"] = i2
            if i2["success"] and i2["cost"] < ib["cost"]:
                b_opt, info["rot"] = b2, i2
        if verbose:
            print("rot", info["rot"])
        p = np.concatenate((a_opt, b_opt, [tf]))
        info["success"] = bool(res_a_success and info["rot"]["success"])
        return p, info

    def solve_trans(self, rng=None, maxiter=200, ftol=1e-8):
        """SLSQP over the translational coefficients a_l: min F_trans s.t. x(tf) = x_d,
        xdot(tf) = xdot_d, |u_trans(t_k)| <= 1 and the speed path constraint."""
        par, tf = self.par, self.tf
        dx = self.x_d - self.x0 - self.xd0 * tf
        scale_a = (6.0 * np.linalg.norm(dx) / tf ** 2 + 2.0 * np.linalg.norm(self.xdot_d - self.xd0) / tf
                   + 1e-9) / par.a_max
        Da = np.full(par.na, scale_a)
        Fs_a = 0.5 * tf * scale_a ** 2
        sb = self.nodes(self.bound_nodes)
        dUt = par.du_trans(sb)  # (M, 3, na)
        sn = self.path_nodes() if self.path_k else None
        te = self.t0 + tf * (np.append(sn, 1.0) if sn is not None else np.array([1.0]))
        cache = {}

        def prop(z):
            key = z.tobytes()
            if key not in cache:
                cache.clear()
                Y, yf, nfev = prop.last = self.propagate_trans(z * Da, Da, t_eval=te)
                prop.nfev += nfev
                prop.n += 1
                cache[key] = (Y, yf)
            return cache[key]
        prop.nfev = 0
        prop.n = 0
        na = par.na

        def f(z):
            return par.cost_trans(z * Da, tf)[0] / Fs_a

        def g(z):
            return par.cost_trans(z * Da, tf)[1] * Da / Fs_a

        def ceq(z):
            _, yf = prop(z)
            return np.concatenate(((yf[6:9] - self.x_d) / SCALE_X, (yf[9:12] - self.xdot_d) / SCALE_V))

        def ceq_j(z):
            _, yf = prop(z)
            S = yf[12:].reshape(6, na)
            return np.vstack((S[:3] / SCALE_X, S[3:] / SCALE_V))

        Mb = dUt.reshape(-1, na) * Da  # u_trans at bound nodes = Mb z

        def cin(z):
            u = Mb @ z
            c = [1.0 - u, 1.0 + u]
            if sn is not None:
                Y, _ = prop(z)
                c.append(self.path_values(Y[:-1], te[:-1])[0])
            return np.concatenate(c)

        def cin_j(z):
            rows = [-Mb, Mb]
            if sn is not None:
                Y, _ = prop(z)
                S = Y[:-1, 12:].reshape(len(Y) - 1, 6, na)
                rows.append(self.path_values(Y[:-1], te[:-1], S)[1])
            return np.vstack(rows)

        z0 = np.zeros(na) if rng is None else 0.3 * rng.standard_normal(na)
        res_a = minimize(f, z0, jac=g, method="SLSQP",
                         constraints=[{"type": "eq", "fun": ceq, "jac": ceq_j},
                                      {"type": "ineq", "fun": cin, "jac": cin_j}],
                         options={"maxiter": maxiter, "ftol": ftol})
        a_opt = res_a.x * Da
        info = {"status": res_a.status, "message": res_a.message, "nit": res_a.nit,
                "nprop": prop.n, "nfev": prop.nfev, "ceq": ceq(res_a.x),
                "success": bool(res_a.success), "cost": par.cost_trans(a_opt, tf)[0]}
        return a_opt, info


    def _scale_b(self):
        """Typical angular-acceleration coefficient: 4 θ/tf² + 2 |δω0|/tf (normalised)."""
        tf = self.tf
        dq0 = att.qmul(att.qmul(att.qconj(att.qnormalize(self.qT0)), att.qnormalize(self.qC0)),
                       att.qconj(att.qnormalize(self.dq_d)))
        ang = 2.0 * math.atan2(np.linalg.norm(dq0[:3]), abs(dq0[3]))
        ang += (np.linalg.norm(self.wC0) + np.linalg.norm(self.wT0)) * tf
        dw0 = self.attitude_terminal(self.qC0, self.wC0)[1]
        return (4.0 * ang / tf ** 2 + 2.0 * np.linalg.norm(dw0) / tf + 1e-12) / self.par.alpha_max

    def solve_rot(self, spl, b_start, fixed, maxiter=200, ftol=1e-8):
        """SLSQP over the rotational parameters not in ``fixed`` (the others stay at
        b_start): min F_rot s.t. vec(δq_ε) = 0, δω_ε = 0, |u_rot(t_k)| <= 1."""
        par, tf = self.par, self.tf
        nb = par.nb
        free = ~np.asarray(fixed, bool)
        scale_b = self._scale_b()
        Db_all = np.concatenate((np.full(nb - 3, scale_b), np.ones(3)))
        Db = Db_all[free]
        Fs_b = 0.5 * tf * scale_b ** 2
        sb = self.nodes(self.bound_nodes)
        base = np.asarray(b_start, float).copy()
        cache = {}

        def full(z):
            b = base.copy()
            b[free] = z * Db
            return b

        def propb(z):
            key = z.tobytes()
            if key not in cache:
                cache.clear()
                yf, nfev = self.propagate_att(full(z), spl, Db_all)
                propb.nfev += nfev
                propb.n += 1
                cache[key] = yf
            return cache[key]
        propb.nfev = 0
        propb.n = 0

        def fb(z):
            return par.cost_rot(full(z), tf)[0] / Fs_b

        def gb(z):
            return par.cost_rot(full(z), tf)[1][free] * Db / Fs_b

        def ceqb(z):
            y = propb(z)
            vq, dw, _, _, _ = self.attitude_terminal(y[:4], y[4:7])
            return np.concatenate((vq / SCALE_Q, dw / SCALE_W))

        def ceqb_j(z):
            y = propb(z)
            _, _, _, Jq, Jw = self.attitude_terminal(y[:4], y[4:7])
            Sq = y[7:7 + 4 * nb].reshape(4, nb)[:, free]
            Sw = y[7 + 4 * nb:].reshape(3, nb)[:, free]
            Jc = Jq @ Sq + Jw @ Sw
            return np.vstack((Jc[:3] / SCALE_Q, Jc[3:] / SCALE_W))

        def cinb(z):
            u = par.u_rot(full(z), sb).ravel()
            return np.concatenate((1.0 - u, 1.0 + u))

        def cinb_j(z):
            _, dU = par.u_rot(full(z), sb, jac=True)
            M = dU.reshape(-1, nb)[:, free] * Db
            return np.vstack((-M, M))

        z0 = base[free] / Db
        res = minimize(fb, z0, jac=gb, method="SLSQP",
                       constraints=[{"type": "eq", "fun": ceqb, "jac": ceqb_j},
                                    {"type": "ineq", "fun": cinb, "jac": cinb_j}],
                       options={"maxiter": maxiter, "ftol": ftol})
        info = {"status": res.status, "message": res.message, "nit": res.nit,
                "nprop": propb.n, "nfev": propb.nfev, "ceq": ceqb(res.x),
                "success": bool(res.success), "cost": par.cost_rot(full(res.x), tf)[0]}
        return full(res.x), info


# --------------------------------------------------------------------------------------
# Jacobian self-check (variational vs central finite differences)
# --------------------------------------------------------------------------------------
def fd_check(prob: Problem, p, rel_step=1e-5, cols_a=None, cols_b=None):
    """Max relative difference between the variational terminal sensitivities and central
    differences, for the translational and the attitude blocks."""
    par = prob.par
    a, b, _ = par.split(p)
    _, yf, _ = prob.propagate_trans(a)
    S = yf[12:].reshape(6, par.na)
    cols_a = range(par.na) if cols_a is None else cols_a
    cols_b = range(par.nb) if cols_b is None else cols_b
    S = S[:, list(cols_a)]
    Sfd = np.empty_like(S)
    for c, i in enumerate(cols_a):
        h = rel_step * max(1e-4, abs(a[i]))
        ap, am = a.copy(), a.copy()
        ap[i] += h
        am[i] -= h
        Sfd[:, c] = (prob.propagate_trans(ap)[1][6:12] - prob.propagate_trans(am)[1][6:12]) / (2 * h)
    err_t = np.max(np.abs(S - Sfd)) / np.max(np.abs(S))
    grid = prob.t0 + prob.tf * np.linspace(0.0, 1.0, 241)
    Y, _, _ = prob.propagate_trans(a, t_eval=grid)
    spl = prob.rc_spline(Y, grid)
    y = prob.propagate_att(b, spl)[0]
    nb = par.nb
    Sa = np.vstack((y[7:7 + 4 * nb].reshape(4, nb), y[7 + 4 * nb:].reshape(3, nb)))
    Sa = Sa[:, list(cols_b)]
    Safd = np.empty_like(Sa)
    for c, i in enumerate(cols_b):
        h = rel_step * max(1e-3 if i >= nb - 3 else 1e-7, abs(b[i]))
        bp, bm = b.copy(), b.copy()
        bp[i] += h
        bm[i] -= h
        Safd[:, c] = (prob.propagate_att(bp, spl, sens=False)[0]
                      - prob.propagate_att(bm, spl, sens=False)[0]) / (2 * h)
    err_q = np.max(np.abs(Sa[:4] - Safd[:4])) / np.max(np.abs(Sa[:4]))
    err_w = np.max(np.abs(Sa[4:] - Safd[4:])) / np.max(np.abs(Sa[4:]))
    return {"trans": float(err_t), "att_q": float(err_q), "att_w": float(err_w)}


# --------------------------------------------------------------------------------------
# dev fixture (stands in for `harness guidance nlp` until it exists)
# --------------------------------------------------------------------------------------
def make_dev_problem(out_path, speed_max=None, keep_out=200.0, solve=True, seed=None):
    """A closing-phase problem built from the reference alone: target at the 9:2 NRHO
    apolune (readme synodic map) spinning at 2e-4 rad/s about body z, chaser 1 km behind
    on V-bar rotated 30° about body x, brought in 1 h to +200 m on the target's body x
    axis (the far side: the keep-out sphere |x| >= 200 m at 20 interior nodes is active),
    at rest in the target frame, attitude aligned, rates matched. ``result`` is this
    module's own solution (tau0 = 3, or a seeded random start if seed is not None)."""
    from . import cr3bp

    epoch = D.DEFAULT_EPOCH
    rT, vT = cr3bp.synodic_to_mci(cr3bp.NRHO_9_2, 0.0, epoch)
    C0 = D.lvlh_matrix(rT, vT)
    x0 = C0.T @ np.array([-1000.0, 0.0, 0.0])
    h = 0.5 * math.radians(30.0)
    qC0 = np.array([math.sin(h), 0.0, 0.0, math.cos(h)])
    tgt = {"mass": 40000.0, "inertia": np.diag([40000.0 * 416 / 12] * 2 + [40000.0 * 32 / 12]).tolist(),
           "srp_area": 400.0, "srp_cr": 1.3, "cp": [0.0, 0.0, 0.1]}
    chs = {"mass": 10000.0, "inertia": [[3.75e4, 0, 0], [0, 3.75e4, 0], [0, 0, 1.5e4]],
           "srp_area": 50.0, "srp_cr": 1.3, "cp": [0.0, 0.0, 0.05]}
    tf = 3600.0
    wT0 = np.array([0.0, 0.0, 2e-4])
    js = {"epoch_tdb_s": epoch, "t0": 0.0, "tf": tf, "tf_free": False,
          "state0": np.concatenate((rT, vT, [0, 0, 0, 1], wT0, x0, [0, 0, 0],
                                    qC0, [0, 0, 0])).tolist(),
          "target": tgt, "chaser": chs,
          "switches": {"sun_gravity": True, "srp": True, "eclipse": True,
                       "gravity_gradient": True, "srp_torque": True},
          "ephemeris": str(DEFAULT_BSP),
          "parametrisation": {"poly_degree": 2, "fourier_order": 4, "a_max": 1.0, "alpha_max": 1.0},
          "terminal": {"x_d": [0.0] * 3, "xdot_d": [0.0] * 3, "dq_d": [0, 0, 0, 1], "dw_d": [0.0] * 3},
          "bound_nodes": 21, "path": {"speed_max": speed_max, "keep_out": keep_out, "corridor": None, "nodes": 20},
          "notes": "python-check dev fixture (reference.guidance.make_dev_problem)"}
    # x_d: +200 m on the target body x axis at t_f, at rest in the target frame
    prob = Problem(js)
    yf = prob.target()["sol"].y[:, -1]
    RT = att.dcm(yf[6:10])
    x_d = RT @ np.array([200.0, 0.0, 0.0])
    js["terminal"]["x_d"] = x_d.tolist()
    js["terminal"]["xdot_d"] = np.cross(RT @ yf[10:13], x_d).tolist()
    if solve:
        prob = Problem(js)
        p, info = prob.solve(seed=seed, tau0=3.0)
        ev = prob.evaluate(p)
        js["result"] = {"p": p.tolist(), "cost": ev["cost"], "dv": ev["dv"],
                        "iterations": int(info["trans"]["nit"] + info["rot"]["nit"]),
                        "status": "converged" if info["success"] else "failed",
                        "con_violation": float(max(np.max(np.abs(ev["x_err"])),
                                                   np.max(np.abs(ev["v_err"])), abs(ev["H"])))}
    pathlib.Path(out_path).write_text(json.dumps(js, indent=1))
    return js
