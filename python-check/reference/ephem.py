"""DE421 ephemeris reference from the ``de421`` PyPI package's legacy arrays.

The arrays are opened with the (deprecated) ``jplephem.ephem.Ephemeris(de421)``
API -- *not* with the SPK excerpt bundled in the FMU.

Array layout (DE convention, km):
  * ``moon``      Moon w.r.t. Earth (geocentric), 4-day records, 13 coefficients
  * ``earthmoon`` Earth-Moon barycentre w.r.t. SSB, 16-day records
  * ``sun``       Sun w.r.t. SSB, 16-day records

Hence, relative to the Moon:
  r_Earth = -moon
  r_Sun   = sun - earthmoon - moon * EMRAT / (1 + EMRAT)

Two evaluators are provided:

``jpl_earth_sun_rel_moon(et1, et2)``
    calls jplephem's own ``Ephemeris.position(name, tdb, tdb2)`` with a two-part
    Julian date.  jplephem internally forms ``(tdb - jalpha) + tdb2`` in days,
    which rounds to ~7e-12 d = 0.6 us (≈ 2 cm of Sun motion relative to the Moon)
    unless the date is exactly representable (e.g. whole multiples of 1/2^k day,
    such as the 6 h output grid used by the tests, where it is exact).

``LegacyDE421.earth_sun_rel_moon(et1, et2)``
    evaluates the same Chebyshev coefficients with the time argument handled in
    seconds (record start is an exact integer number of seconds past J2000), so
    the offset inside the record is exact for any double ``et1 + et2`` split.
    This is what the dynamics reference uses inside the integrator.
"""
from __future__ import annotations

import math

import de421
import numpy as np
from jplephem.ephem import Ephemeris

J2000_JD = 2451545.0
DAY = 86400.0
KM = 1000.0

_EPH = None


def ephemeris() -> Ephemeris:
    """The shared jplephem legacy Ephemeris object on the de421 package."""
    global _EPH
    if _EPH is None:
        _EPH = Ephemeris(de421)
    return _EPH


def _split_jd(et1: float, et2: float = 0.0) -> tuple[float, float]:
    """TDB seconds past J2000 (et1 + et2) -> (whole-day JD, fractional day)."""
    days1 = math.floor(et1 / DAY)
    rem = (et1 - days1 * DAY) + et2  # exact for integer-second et1
    return J2000_JD + days1, rem / DAY


def jpl_earth_sun_rel_moon(et1: float, et2: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Earth and Sun w.r.t. the Moon (m, J2000) from jplephem's position()."""
    e = ephemeris()
    tdb, tdb2 = _split_jd(et1, et2)
    moon = np.asarray(e.position("moon", tdb, tdb2)).reshape(3)
    emb = np.asarray(e.position("earthmoon", tdb, tdb2)).reshape(3)
    sun = np.asarray(e.position("sun", tdb, tdb2)).reshape(3)
    r_earth = -moon
    r_sun = (sun - emb) - moon * e.moon_share
    return r_earth * KM, r_sun * KM


class _Series:
    """One legacy coefficient array, evaluated with second-based time."""

    def __init__(self, coeffs: np.ndarray, jalpha: float, jomega: float):
        self.c = np.ascontiguousarray(coeffs)  # (n, 3, ncoef)
        self.n = coeffs.shape[0]
        days = (jomega - jalpha) / self.n
        assert days == round(days)
        self.span = days * DAY  # exact integer seconds
        self.t0 = (jalpha - J2000_JD) * DAY  # exact: (half-)integer days
        self.ncoef = coeffs.shape[2]

    def __call__(self, et1: float, et2: float = 0.0, deriv: bool = False):
        k = int(math.floor(((et1 - self.t0) + et2) / self.span))
        if k < 0 or k > self.n:
            raise ValueError("epoch outside DE421 legacy arrays")
        if k == self.n:
            k -= 1
        start = self.t0 + k * self.span  # exact integer
        off = (et1 - start) + et2
        s = 2.0 * off / self.span - 1.0
        c = self.c[k]
        n = self.ncoef
        T = np.empty(n)
        T[0] = 1.0
        T[1] = s
        for i in range(2, n):
            T[i] = 2.0 * s * T[i - 1] - T[i - 2]
        pos = c @ T
        if not deriv:
            return pos
        dT = np.empty(n)
        dT[0] = 0.0
        dT[1] = 1.0
        for i in range(2, n):
            dT[i] = 2.0 * T[i - 1] + 2.0 * s * dT[i - 1] - dT[i - 2]
        vel = (c @ dT) * (2.0 / self.span)
        return pos, vel


class LegacyDE421:
    """Earth/Sun relative to the Moon, metres, from the legacy de421 arrays."""

    def __init__(self):
        e = ephemeris()
        self.emrat = float(e.EMRAT)
        self.moon_share = self.emrat / (1.0 + self.emrat)
        self.moon = _Series(e.load("moon"), e.jalpha, e.jomega)
        self.emb = _Series(e.load("earthmoon"), e.jalpha, e.jomega)
        self.sun = _Series(e.load("sun"), e.jalpha, e.jomega)
        self.constants = {
            "AU_km": float(e.AU),
            "EMRAT": self.emrat,
            "GMB_au3d2": float(e.GMB),
            "GMS_au3d2": float(e.GMS),
        }

    def earth_sun_rel_moon(self, et1: float, et2: float = 0.0):
        moon = self.moon(et1, et2)
        emb = self.emb(et1, et2)
        sun = self.sun(et1, et2)
        return -moon * KM, ((sun - emb) - moon * self.moon_share) * KM

    def earth_sun_rel_moon_pv(self, et1: float, et2: float = 0.0):
        """Positions (m) and velocities (m/s) of Earth and Sun w.r.t. the Moon."""
        mp, mv = self.moon(et1, et2, True)
        ep, ev = self.emb(et1, et2, True)
        sp, sv = self.sun(et1, et2, True)
        return (-mp * KM, -mv * KM,
                ((sp - ep) - mp * self.moon_share) * KM,
                ((sv - ev) - mv * self.moon_share) * KM)


_LEGACY = None


def legacy() -> LegacyDE421:
    global _LEGACY
    if _LEGACY is None:
        _LEGACY = LegacyDE421()
    return _LEGACY


def de421_gms_m3s2() -> dict[str, float]:
    """GM_E, GM_M, GM_S (m^3/s^2) recomputed from the de421 header constants."""
    e = ephemeris()
    au_m = float(e.AU) * KM
    k = au_m ** 3 / DAY ** 2
    gmb = float(e.GMB) * k
    return {
        "E": gmb * e.EMRAT / (1.0 + e.EMRAT),
        "M": gmb / (1.0 + e.EMRAT),
        "S": float(e.GMS) * k,
    }


def tdb_seconds_past_j2000(year, month, day, hour=0, minute=0, second=0.0) -> float:
    """Calendar date on the TDB scale -> TDB seconds past J2000 (no leap seconds)."""
    import datetime as _dt

    d = _dt.datetime(year, month, day, hour, minute) - _dt.datetime(2000, 1, 1, 12)
    return d.days * DAY + d.seconds + d.microseconds * 1e-6 + second
