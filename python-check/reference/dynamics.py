"""FER4BP 6-DOF reference (Moon-centred J2000), written from fmus/dynamics/readme.md.

Translational (per spacecraft, MCI):
  a = -mu_M r/|r|^3
      - mu_E [(r - r_E)/|r - r_E|^3 + r_E/|r_E|^3]
      - mu_S [(r - r_S)/|r - r_S|^3 + r_S/|r_S|^3]   (if enable.sun_gravity)
      + a_SRP + u_a
  a_SRP = nu P0 (AU/d)^2 C_R (A/m) (-s_hat), s_hat spacecraft -> Sun, d = |r_S - r|
  nu = sunlit fraction, conical Earth and Moon shadow (Montenbruck & Gill §3.4.2)

Attitude: see reference.attitude; torques = gravity gradient from Earth, Moon,
Sun (+ r_cp × F_SRP,B).

The ephemeris comes from reference.ephem (de421 legacy arrays), never from the
FMU's bundled SPK excerpt.
"""
from __future__ import annotations

import dataclasses
import math

import numpy as np
from scipy.integrate import solve_ivp

from . import attitude as att
from .ephem import legacy

# Constants (readme "Constants (DE421)" and SRP paragraph)
MU_E = 3.98600436233340e14
MU_M = 4.902800076228e12
MU_S = 1.32712440040944595e20
P0 = 4.54e-6  # N/m^2 at 1 AU
AU = 149597870700.0
R_EARTH = 6378136.3
R_MOON = 1737400.0
R_SUN = 695700000.0

DEFAULT_EPOCH = 852033600.0


# --------------------------------------------------------------------------------------
# configuration (readme parameter table)
# --------------------------------------------------------------------------------------
@dataclasses.dataclass
class Config:
    epoch: float = DEFAULT_EPOCH
    sun_gravity: bool = True
    srp: bool = True
    eclipse: bool = True
    gravity_gradient: bool = True
    srp_torque: bool = True
    # how the Earth and Moon sunlit fractions are combined (readme is silent)
    shadow_combine: str = "product"


@dataclasses.dataclass
class Spacecraft:
    mass: float
    J: np.ndarray
    area: float
    cr: float
    cp: np.ndarray


READ_ME_DEFAULTS = {
    "epoch": 852033600.0,
    "model": 3,
    "enable.sun_gravity": True,
    "enable.srp": True,
    "enable.eclipse": True,
    "enable.gravity_gradient": True,
    "enable.srp_torque": True,
    "rtol": 1e-12,
    "atol.r": 1e-6,
    "atol.v": 1e-9,
    "atol.q": 1e-13,
    "atol.w": 1e-14,
    "target.orbit": 1,
    "target.mass": 40000.0,
    # readme: 40 t box of 4 x 4 x 20 m, I = m (b^2 + c^2) / 12
    "target.inertia.xx": 40000.0 * (4.0**2 + 20.0**2) / 12.0,
    "target.inertia.yy": 40000.0 * (4.0**2 + 20.0**2) / 12.0,
    "target.inertia.zz": 40000.0 * (4.0**2 + 4.0**2) / 12.0,
    "target.inertia.xy": 0.0,
    "target.inertia.xz": 0.0,
    "target.inertia.yz": 0.0,
    "target.srp.area": 400.0,
    "target.srp.cr": 1.3,
    "target.srp.cp[1]": 0.0,
    "target.srp.cp[2]": 0.0,
    "target.srp.cp[3]": 0.1,
    "target.q0[1]": 0.0,
    "target.q0[2]": 0.0,
    "target.q0[3]": 0.0,
    "target.q0[4]": 1.0,
    "target.w0[1]": 0.0,
    "target.w0[2]": 0.0,
    "target.w0[3]": 0.0,
    "chaser.init_frame": 0,
    "chaser.x0_lvlh[1]": -1000.0,
    "chaser.x0_lvlh[2]": 0.0,
    "chaser.x0_lvlh[3]": 0.0,
    "chaser.v0_lvlh[1]": 0.0,
    "chaser.v0_lvlh[2]": 0.0,
    "chaser.v0_lvlh[3]": 0.0,
    "chaser.att_init": 0,
    "chaser.mass": 10000.0,
    "chaser.inertia.xx": 3.75e4,
    "chaser.inertia.yy": 3.75e4,
    "chaser.inertia.zz": 1.5e4,
    "chaser.inertia.xy": 0.0,
    "chaser.inertia.xz": 0.0,
    "chaser.inertia.yz": 0.0,
    "chaser.srp.area": 50.0,
    "chaser.srp.cr": 1.3,
    "chaser.srp.cp[1]": 0.0,
    "chaser.srp.cp[2]": 0.0,
    "chaser.srp.cp[3]": 0.05,
}
for _p in ("target", "chaser"):
    for _i in (1, 2, 3):
        READ_ME_DEFAULTS.setdefault(f"{_p}.r0[{_i}]", 0.0)
        READ_ME_DEFAULTS.setdefault(f"{_p}.v0[{_i}]", 0.0)
for _i in (1, 2, 3):
    READ_ME_DEFAULTS[f"chaser.q0[{_i}]"] = 0.0
    READ_ME_DEFAULTS[f"chaser.w0[{_i}]"] = 0.0
READ_ME_DEFAULTS["chaser.q0[4]"] = 1.0


def _get(params: dict, name: str):
    return params.get(name, READ_ME_DEFAULTS[name])


def config_from_params(params: dict | None = None, **kw) -> Config:
    params = params or {}
    return Config(
        epoch=float(_get(params, "epoch")),
        sun_gravity=bool(_get(params, "enable.sun_gravity")),
        srp=bool(_get(params, "enable.srp")),
        eclipse=bool(_get(params, "enable.eclipse")),
        gravity_gradient=bool(_get(params, "enable.gravity_gradient")),
        srp_torque=bool(_get(params, "enable.srp_torque")),
        **kw,
    )


def spacecraft_from_params(prefix: str, params: dict | None = None) -> Spacecraft:
    params = params or {}
    g = lambda n: float(_get(params, f"{prefix}.{n}"))  # noqa: E731
    J = att.inertia_matrix(g("inertia.xx"), g("inertia.yy"), g("inertia.zz"),
                           g("inertia.xy"), g("inertia.xz"), g("inertia.yz"))
    cp = np.array([g("srp.cp[1]"), g("srp.cp[2]"), g("srp.cp[3]")])
    return Spacecraft(mass=g("mass"), J=J, area=g("srp.area"), cr=g("srp.cr"), cp=cp)


# --------------------------------------------------------------------------------------
# shadow (Montenbruck & Gill, Satellite Orbits, §3.4.2, conical model)
# --------------------------------------------------------------------------------------
def occultation_fraction(r_sc: np.ndarray, r_body: np.ndarray, r_sun: np.ndarray,
                         radius_body: float) -> float:
    """Sunlit fraction nu in [0, 1] with one spherical occulting body.

    a = asin(R_sun / |r_sun - r|)         apparent Sun radius
    b = asin(R_B / |r - r_B|)             apparent body radius
    c = acos(-s.(r_sun - r) / (|s||r_sun - r|)), s = r - r_B, apparent separation
    a + b <= c        : nu = 1
    c <= b - a        : nu = 0 (total)
    c <= a - b        : nu = 1 - b^2/a^2 (annular)
    otherwise         : x = (c^2 + a^2 - b^2)/(2c), y = sqrt(a^2 - x^2),
                        A = a^2 acos(x/a) + b^2 acos((c - x)/b) - c y,
                        nu = 1 - A / (pi a^2)
    """
    s = r_sc - r_body
    d = r_sun - r_sc
    ns = np.linalg.norm(s)
    nd = np.linalg.norm(d)
    a = math.asin(R_SUN / nd)
    b = math.asin(min(1.0, radius_body / ns))
    cosc = -(s @ d) / (ns * nd)
    c = math.acos(max(-1.0, min(1.0, cosc)))
    if a + b <= c:
        return 1.0
    if c <= b - a:
        return 0.0
    if c <= a - b:
        return 1.0 - (b * b) / (a * a)
    x = (c * c + a * a - b * b) / (2.0 * c)
    y = math.sqrt(max(0.0, a * a - x * x))
    area = a * a * math.acos(max(-1.0, min(1.0, x / a))) \
        + b * b * math.acos(max(-1.0, min(1.0, (c - x) / b))) - c * y
    return 1.0 - area / (math.pi * a * a)


def occultation_fraction_ld(r_sc, r_body, r_sun, radius_body) -> float:
    """The same formula in x87 extended precision (np.longdouble, 64-bit mantissa).

    With the Moon seen from low altitude (b >> a) the partial-occultation formula is
    ill-conditioned: A is a ~1e-2 cancellation of terms b^2 acos(u) and c y with u ~ 1,
    so a double evaluation carries ~1e-9 absolute error in nu.  This variant is the
    reference for the FMU's `shadow` outputs.
    """
    LD = np.longdouble
    r_sc, r_body, r_sun = (np.asarray(v, dtype=LD) for v in (r_sc, r_body, r_sun))
    s = r_sc - r_body
    d = r_sun - r_sc
    ns = np.sqrt(s @ s)
    nd = np.sqrt(d @ d)
    a = np.arcsin(LD(R_SUN) / nd)
    b = np.arcsin(min(LD(1), LD(radius_body) / ns))
    c = np.arccos(max(LD(-1), min(LD(1), -(s @ d) / (ns * nd))))
    if a + b <= c:
        return 1.0
    if c <= b - a:
        return 0.0
    if c <= a - b:
        return float(1 - (b * b) / (a * a))
    x = (c * c + a * a - b * b) / (2 * c)
    y = np.sqrt(max(LD(0), a * a - x * x))
    area = a * a * np.arccos(max(LD(-1), min(LD(1), x / a))) \
        + b * b * np.arccos(max(LD(-1), min(LD(1), (c - x) / b))) - c * y
    return float(1 - area / (np.arccos(LD(-1)) * a * a))


def sunlit_fraction(r: np.ndarray, r_e: np.ndarray, r_s: np.ndarray,
                    combine: str = "product", extended: bool = False) -> float:
    f = occultation_fraction_ld if extended else occultation_fraction
    nu_e = f(r, r_e, r_s, R_EARTH)
    nu_m = f(r, np.zeros(3), r_s, R_MOON)
    if combine == "product":
        return nu_e * nu_m
    if combine == "min":
        return min(nu_e, nu_m)
    raise ValueError(combine)


# --------------------------------------------------------------------------------------
# accelerations
# --------------------------------------------------------------------------------------
def _third_body(mu, r, rb):
    d = r - rb
    return -mu * (d / (d @ d) ** 1.5 + rb / (rb @ rb) ** 1.5)


def srp_acceleration(r, r_e, r_s, sc: Spacecraft, cfg: Config) -> tuple[np.ndarray, float]:
    """(a_SRP in MCI, nu)."""
    d = r_s - r
    dist = np.linalg.norm(d)
    nu = sunlit_fraction(r, r_e, r_s, cfg.shadow_combine) if cfg.eclipse else 1.0
    a = -nu * P0 * (AU / dist) ** 2 * sc.cr * (sc.area / sc.mass) * (d / dist)
    return a, nu


def translational_acceleration(r, r_e, r_s, sc: Spacecraft, cfg: Config, u_a=None,
                               a_srp=None):
    a = -MU_M * r / (r @ r) ** 1.5 + _third_body(MU_E, r, r_e)
    if cfg.sun_gravity:
        a = a + _third_body(MU_S, r, r_s)
    if cfg.srp:
        a = a + (srp_acceleration(r, r_e, r_s, sc, cfg)[0] if a_srp is None else a_srp)
    if u_a is not None:
        a = a + u_a
    return a


def torque(r, q, r_e, r_s, sc: Spacecraft, cfg: Config, a_srp=None) -> np.ndarray:
    tau = np.zeros(3)
    R = att.dcm(q)
    if cfg.gravity_gradient:
        for mu, rb in ((MU_M, np.zeros(3)), (MU_E, r_e), (MU_S, r_s)):
            rho_b = R.T @ (r - rb)
            tau = tau + att.gravity_gradient_torque(mu, rho_b, sc.J)
    if cfg.srp_torque and cfg.srp:
        if a_srp is None:
            a_srp, _ = srp_acceleration(r, r_e, r_s, sc, cfg)
        f_b = R.T @ (sc.mass * a_srp)
        tau = tau + att.cross(sc.cp, f_b)
    return tau


# --------------------------------------------------------------------------------------
# propagation
# --------------------------------------------------------------------------------------
def rhs_translation(t, y, sc, cfg, eph, u_a=None):
    r_e, r_s = eph.earth_sun_rel_moon(cfg.epoch, t)
    r = y[:3]
    return np.concatenate((y[3:6], translational_acceleration(r, r_e, r_s, sc, cfg, u_a)))


def rhs_6dof(t, y, sc, cfg, eph, Jinv, u_a=None, u_alpha=None):
    r_e, r_s = eph.earth_sun_rel_moon(cfg.epoch, t)
    r, v, q, w = y[:3], y[3:6], y[6:10], y[10:13]
    a_srp = srp_acceleration(r, r_e, r_s, sc, cfg)[0] if cfg.srp else None
    a = translational_acceleration(r, r_e, r_s, sc, cfg, u_a, a_srp)
    tau = torque(r, q, r_e, r_s, sc, cfg, a_srp)
    qd, wd = att.attitude_rhs(q, w, sc.J, Jinv, tau, u_alpha)
    return np.concatenate((v, a, qd, wd))


def _contact_functions(cfg: Config):
    """Event functions whose zeros are the shadow contacts (penumbra / umbra / annular
    boundaries for the Earth and the Moon).  The sunlit fraction is only C^1 there,
    so the reference restarts the integrator at each contact."""
    eph = legacy()

    def angles(t, y, body):
        r = y[:3]
        r_e, r_s = eph.earth_sun_rel_moon(cfg.epoch, t)
        rb, Rb = (r_e, R_EARTH) if body == "E" else (np.zeros(3), R_MOON)
        s = r - rb
        d = r_s - r
        ns, nd = np.linalg.norm(s), np.linalg.norm(d)
        a = math.asin(R_SUN / nd)
        b = math.asin(min(1.0, Rb / ns))
        c = math.acos(max(-1.0, min(1.0, -(s @ d) / (ns * nd))))
        return a, b, c

    funcs = []
    for body in ("E", "M"):
        funcs.append(lambda t, y, *_, body=body: (lambda a, b, c: c - (a + b))(*angles(t, y, body)))
        funcs.append(lambda t, y, *_, body=body: (lambda a, b, c: c - abs(b - a))(*angles(t, y, body)))
    return funcs


def _propagate(fun, y0, t_eval, atol, rtol, args, cfg: Config, split_at_contacts: bool):
    t_eval = np.asarray(t_eval, dtype=float)
    t0, t1 = float(t_eval[0]), float(t_eval[-1])
    breaks = []
    if split_at_contacts and cfg.srp and cfg.eclipse:
        # the contacts depend on r(t) only: find them on the translational motion
        sc, eph = args[0], args[2]
        u_a = args[4] if fun is rhs_6dof else args[3]
        probe = solve_ivp(rhs_translation, (t0, t1), np.asarray(y0[:6], float),
                          method="DOP853", rtol=rtol, atol=atol[:6], args=(sc, cfg, eph, u_a),
                          events=_contact_functions(cfg))
        assert probe.success, probe.message
        breaks = sorted(float(te) for ev in probe.t_events for te in ev if t0 < te < t1)
    edges = [t0] + breaks + [t1]
    ys = np.empty((len(t_eval), len(y0)))
    y = np.asarray(y0, dtype=float)
    nfev = 0
    for a, b in zip(edges[:-1], edges[1:]):
        last = b == t1
        sel = (t_eval >= a) & ((t_eval <= b) if last else (t_eval < b))
        te = np.concatenate((t_eval[sel], [b])) if not last else t_eval[sel]
        if len(te) == 0 or te[-1] != b:
            te = np.concatenate((te, [b]))
        sol = solve_ivp(fun, (a, b), y, method="DOP853", t_eval=te, rtol=rtol, atol=atol,
                        args=args)
        assert sol.success, sol.message
        nfev += sol.nfev
        n = np.count_nonzero(sel)
        ys[sel] = sol.y.T[:n]
        y = sol.y[:, -1]
    return ys, nfev, breaks


def propagate_translation(r0, v0, t_eval, sc: Spacecraft, cfg: Config, rtol=1e-13,
                          split_at_contacts=True, u_a=None):
    """DOP853, rtol 1e-13 (restarted at shadow contacts); returns (t, r (n,3), v (n,3)).
    u_a: optional constant control acceleration (MCI)."""
    eph = legacy()
    y0 = np.concatenate((r0, v0)).astype(float)
    atol = np.array([1e-9] * 3 + [1e-12] * 3)
    u_a = None if u_a is None else np.asarray(u_a, float)
    ys, _, _ = _propagate(rhs_translation, y0, t_eval, atol, rtol, (sc, cfg, eph, u_a), cfg,
                          split_at_contacts)
    return np.asarray(t_eval, float), ys[:, :3], ys[:, 3:6]


def propagate_6dof(r0, v0, q0, w0, t_eval, sc: Spacecraft, cfg: Config, rtol=1e-13,
                   split_at_contacts=True, u_a=None, u_alpha=None):
    """DOP853, rtol 1e-13 (restarted at shadow contacts); dict with t, r, v, q, w.
    u_a (MCI, m/s^2) and u_alpha (body, rad/s^2): optional constant controls."""
    eph = legacy()
    Jinv = np.linalg.inv(sc.J)
    y0 = np.concatenate((r0, v0, q0, w0)).astype(float)
    atol = np.array([1e-9] * 3 + [1e-12] * 3 + [1e-16] * 4 + [1e-18] * 3)
    u_a = None if u_a is None else np.asarray(u_a, float)
    u_alpha = None if u_alpha is None else np.asarray(u_alpha, float)
    y, nfev, breaks = _propagate(rhs_6dof, y0, t_eval, atol, rtol,
                                 (sc, cfg, eph, Jinv, u_a, u_alpha), cfg, split_at_contacts)
    return {"t": np.asarray(t_eval, float), "r": y[:, :3], "v": y[:, 3:6], "q": y[:, 6:10],
            "w": y[:, 10:13], "nfev": nfev, "contacts": breaks}


def acceleration_at(t, r, sc, cfg):
    eph = legacy()
    r_e, r_s = eph.earth_sun_rel_moon(cfg.epoch, t)
    return translational_acceleration(np.asarray(r, float), r_e, r_s, sc, cfg)


def shadow_at(t, r, cfg, extended=False):
    eph = legacy()
    r_e, r_s = eph.earth_sun_rel_moon(cfg.epoch, t)
    return sunlit_fraction(np.asarray(r, float), r_e, r_s, cfg.shadow_combine, extended)


# --------------------------------------------------------------------------------------
# LVLH (readme "Frames")
# --------------------------------------------------------------------------------------
def lvlh_matrix(r, v) -> np.ndarray:
    """Rows = LVLH axes in MCI: z = -r/|r|, y = -h/|h|, x = y × z; x_lvlh = C x_mci."""
    h = np.cross(r, v)
    z = -r / np.linalg.norm(r)
    y = -h / np.linalg.norm(h)
    x = np.cross(y, z)
    return np.vstack((x, y, z))


def lvlh_rate(r, v, a) -> np.ndarray:
    """omega_LVLH (LVLH components) = -(|h|/|r|^2) y_hat - (|r|/|h|^2)(h.a) z_hat."""
    h = np.cross(r, v)
    nh = np.linalg.norm(h)
    nr = np.linalg.norm(r)
    return np.array([0.0, -nh / nr ** 2, -(nr / nh ** 2) * (h @ a)])
