//! Physical constants in SI units (m, s, kg). Gravitational parameters are those of DE421
//! (docs/constants.md §GM), so that the FER4BP model is consistent with the ephemeris it reads.

/// GM of the Sun, m³/s² (DE421 GMS).
#[allow(clippy::excessive_precision)] // the DE421 header value as published; it rounds to the nearest f64
pub const GM_SUN: f64 = 1.327_124_400_409_445_95e20;
/// GM of the Earth, m³/s² (DE421 GMB·EMRAT/(1+EMRAT)).
pub const GM_EARTH: f64 = 3.986_004_362_333_40e14;
/// GM of the Moon, m³/s² (DE421 GMB/(1+EMRAT)).
pub const GM_MOON: f64 = 4.902_800_076_228e12;

/// Astronomical unit, m (IAU 2012).
pub const AU: f64 = 149_597_870_700.0;
/// Solar radiation pressure at 1 AU, N/m² (1361 W/m² / c, IAU 2015 nominal solar constant).
pub const SRP_P0: f64 = 4.54e-6;

/// One standard gravity, m/s² (the unit "g" of accelerometer specifications; 3rd CGPM, 1901).
pub const G0: f64 = 9.806_65;

/// Mean radius of the Moon, m.
pub const R_MOON: f64 = 1_737_400.0;
/// Equatorial radius of the Earth, m (DE421 RE).
pub const R_EARTH: f64 = 6_378_136.3;
/// Nominal radius of the Sun, m (IAU 2015 B3).
pub const R_SUN: f64 = 695_700_000.0;

/// Seconds per day.
pub const DAY: f64 = 86_400.0;
/// Julian date of J2000 (2000-01-01 12:00 TDB).
pub const JD_J2000: f64 = 2_451_545.0;
/// Default scenario epoch: 2027-01-01 00:00:00 TDB, in TDB seconds past J2000.
pub const DEFAULT_EPOCH: f64 = (2_461_406.5 - JD_J2000) * DAY;
