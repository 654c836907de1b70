//! JPL planetary ephemerides from SPK type-2 kernels (DE4xx), for the FER4BP model.
//!
//! This is a small hand-written DAF/SPK type-2 reader rather than a full SPICE stack. A complete
//! implementation such as the `anise` crate pulls in ~63 crates (and a long build) to answer a single
//! question, "where are the Earth and the Sun relative to the Moon at TDB epoch `et`?", and that
//! question is asked inside the ODE right-hand side, several times per integration step, so it must be
//! allocation-free and fast. The reader loads only the four segments the model needs, copies their
//! Chebyshev records into one owned buffer, and evaluates them with the Clenshaw recurrence
//! (O(1) record lookup, no allocation, no locking, `Send + Sync`).
//!
//! Needed segments (NAIF ids: 0 SSB, 3 Earth–Moon barycentre, 10 Sun, 301 Moon, 399 Earth):
//! `0→3`, `0→10`, `3→301`, `3→399`, all in frame 1 (J2000 = ICRF axes). Chaining:
//! Earth wrt Moon = (3→399) − (3→301); Sun wrt Moon = (0→10) − (0→3) − (3→301).
//!
//! Any conforming little-endian SPK kernel whose needed segments are type 2 works (e.g. a full
//! `de440.bsp` with its other segments ignored). If several segments cover the same pair, the one
//! covering `et` is used, and where they overlap the one later in the file wins (the SPICE rule).
//! Time argument: TDB seconds past J2000 ("ET"); results in metres and metres per second.

mod spk;

use nalgebra::Vector3;
use std::fmt;
use std::path::{Path, PathBuf};

use spk::{read_summaries, Type2Segment};

/// File name of the bundled DE421 excerpt (2026-01-01 .. 2036-01-01 TDB).
pub const DEFAULT_FILE_NAME: &str = "de421_2026_2036.bsp";

/// The bundled excerpt, for tests and for tools that have no resources/ folder.
pub fn bundled_path() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/data/de421_2026_2036.bsp"))
}

/// Why an ephemeris could not be loaded or evaluated.
#[derive(Debug, Clone, PartialEq)]
pub enum EphemerisError {
    /// The file could not be read.
    Io { path: String, reason: String },
    /// The bytes are not a usable little-endian DAF/SPK type-2 kernel.
    Format(String),
    /// No segment for `target` relative to `center` (NAIF ids).
    MissingSegment { target: i32, center: i32 },
    /// `et` (TDB s past J2000) lies outside the covered interval `[start, end]`.
    OutOfRange { et: f64, start: f64, end: f64 },
}

fn body_name(id: i32) -> &'static str {
    match id {
        0 => "solar-system barycentre",
        3 => "Earth-Moon barycentre",
        10 => "Sun",
        301 => "Moon",
        399 => "Earth",
        _ => "body",
    }
}

/// `et` (TDB s past J2000) as a calendar date `YYYY-MM-DD hh:mm:ss TDB`.
fn tdb_date(et: f64) -> String {
    if !et.is_finite() || et.abs() > 1e14 {
        return format!("{et} s");
    }
    // Seconds since 2000-01-01 00:00 TDB, split into days and seconds of day.
    let t = (et + 43_200.0).round() as i64;
    let (days, sod) = (t.div_euclid(86_400), t.rem_euclid(86_400));
    // Civil date from days since 1970-01-01 (H. Hinnant's algorithm); 2000-01-01 is day 10957.
    let z = days + 10_957 + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    format!("{y:04}-{m:02}-{d:02} {:02}:{:02}:{:02} TDB", sod / 3600, sod / 60 % 60, sod % 60)
}

impl fmt::Display for EphemerisError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EphemerisError::Io { path, reason } => {
                write!(f, "cannot read ephemeris file '{path}': {reason}")
            }
            EphemerisError::Format(msg) => write!(f, "invalid SPK ephemeris: {msg}"),
            EphemerisError::MissingSegment { target, center } => write!(
                f,
                "SPK ephemeris has no segment for target {target} ({}) relative to centre {center} ({}); \
                 the model needs 0->3, 0->10, 3->301 and 3->399",
                body_name(*target),
                body_name(*center)
            ),
            EphemerisError::OutOfRange { et, start, end } => write!(
                f,
                "epoch ET = {et} s ({}) is outside the ephemeris coverage [{start}, {end}] s ({} .. {})",
                tdb_date(*et),
                tdb_date(*start),
                tdb_date(*end)
            ),
        }
    }
}

impl std::error::Error for EphemerisError {}

/// Positions (m) and velocities (m/s) of the Earth and the Sun relative to the Moon centre, J2000 axes.
#[derive(Debug, Clone, Copy)]
pub struct BodyStates {
    pub earth_r: Vector3<f64>,
    pub earth_v: Vector3<f64>,
    pub sun_r: Vector3<f64>,
    pub sun_v: Vector3<f64>,
}

/// (target, center) of the needed segments, in the order of `Ephemeris::pairs`.
const PAIRS: [(i32, i32); 4] = [(3, 0), (10, 0), (301, 3), (399, 3)];
const EMB: usize = 0;
const SUN: usize = 1;
const MOON: usize = 2;
const EARTH: usize = 3;

/// Earth and Sun relative to the Moon from an SPK type-2 kernel (see the module documentation).
#[derive(Debug, Clone)]
pub struct Ephemeris {
    /// Chebyshev records of all loaded segments, back to back (km, TDB s).
    coeffs: Vec<f64>,
    /// Loaded segments per needed pair (`PAIRS` order), in file order.
    pairs: [Vec<Type2Segment>; 4],
    /// Coefficients per axis of every stored record (the largest in the file's needed segments;
    /// shorter series are padded with zeros, which leaves their values unchanged).
    ncoef: usize,
    /// Interval covered by all four pairs.
    coverage: (f64, f64),
}

/// The longest contiguous interval covered by a set of segments.
fn longest_run(segs: &[Type2Segment]) -> (f64, f64) {
    let mut iv: Vec<(f64, f64)> = segs.iter().map(|s| (s.start_et, s.end_et)).collect();
    iv.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut best = iv[0];
    let mut cur = iv[0];
    for &(a, b) in &iv[1..] {
        if a <= cur.1 {
            cur.1 = cur.1.max(b);
        } else {
            cur = (a, b);
        }
        if cur.1 - cur.0 > best.1 - best.0 {
            best = cur;
        }
    }
    best
}

impl Ephemeris {
    /// Load the four needed segments from an SPK kernel file.
    /// Only a regular file is read ([`crate::regular_file`]).
    pub fn from_file(path: &Path) -> Result<Self, EphemerisError> {
        let bytes = crate::regular_file::read(path)
            .map_err(|e| EphemerisError::Io { path: path.display().to_string(), reason: e.to_string() })?;
        Self::from_bytes(&bytes).map_err(|e| match e {
            EphemerisError::Format(msg) => EphemerisError::Format(format!("{}: {msg}", path.display())),
            other => other,
        })
    }

    /// Load the four needed segments from the bytes of an SPK kernel.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, EphemerisError> {
        let summaries = read_summaries(bytes)?;
        // Pass 1: validate the needed segments. Pass 2: copy their records, padded to a common
        // number of coefficients per axis so that all four bodies are evaluated in one loop.
        let mut found: [Vec<(usize, Type2Segment)>; 4] = Default::default();
        for (i, s) in summaries.iter().enumerate() {
            if let Some(p) = PAIRS.iter().position(|&(t, c)| t == s.target && c == s.center) {
                found[p].push((i, Type2Segment::parse(bytes, s)?));
            }
        }
        let ncoef = found.iter().flatten().map(|(_, seg)| seg.ncoef).max().unwrap_or(0);
        let mut coeffs = Vec::new();
        let mut pairs: [Vec<Type2Segment>; 4] = Default::default();
        for (p, list) in found.into_iter().enumerate() {
            for (i, mut seg) in list {
                seg.copy_into(bytes, &summaries[i], ncoef, &mut coeffs)?;
                pairs[p].push(seg);
            }
        }
        let mut coverage = (f64::NEG_INFINITY, f64::INFINITY);
        for (segs, &(target, center)) in pairs.iter().zip(PAIRS.iter()) {
            if segs.is_empty() {
                return Err(EphemerisError::MissingSegment { target, center });
            }
            let (a, b) = longest_run(segs);
            coverage = (coverage.0.max(a), coverage.1.min(b));
        }
        if coverage.0 > coverage.1 {
            return Err(EphemerisError::Format(
                "the segments 0->3, 0->10, 3->301 and 3->399 have no time interval in common".to_string(),
            ));
        }
        Ok(Ephemeris { coeffs, pairs, ncoef, coverage })
    }

    /// [start, end] TDB seconds past J2000 covered by all four needed segments.
    pub fn coverage(&self) -> (f64, f64) {
        self.coverage
    }

    #[inline(always)]
    fn out_of_range(&self, et: f64) -> EphemerisError {
        EphemerisError::OutOfRange { et, start: self.coverage.0, end: self.coverage.1 }
    }

    /// The segment of pair `p` covering `et` (later segments first).
    #[inline(always)]
    fn segment(&self, p: usize, et: f64) -> Result<&Type2Segment, EphemerisError> {
        let segs = &self.pairs[p];
        // Fast path: a single segment per pair (any kernel from one DE run); coverage already checked.
        if segs.len() == 1 {
            return Ok(&segs[0]);
        }
        segs.iter().rev().find(|s| s.start_et <= et && et <= s.end_et).ok_or_else(|| self.out_of_range(et))
    }

    /// The records of the four pairs (`PAIRS` order) at `et`: coefficients, Chebyshev arguments
    /// and radii.
    #[inline(always)]
    #[allow(clippy::type_complexity)]
    fn records(&self, et: f64) -> Result<([&[f64]; 4], [f64; 4], [f64; 4]), EphemerisError> {
        let mut c: [&[f64]; 4] = [&[]; 4];
        let mut s = [0.0; 4];
        let mut radius = [0.0; 4];
        for p in 0..4 {
            let seg = self.segment(p, et)?;
            debug_assert_eq!(seg.stride_ncoef(), self.ncoef);
            let rec = seg.record(&self.coeffs, et).ok_or_else(|| self.out_of_range(et))?;
            c[p] = rec.coef;
            s[p] = rec.s;
            radius[p] = rec.radius;
        }
        Ok((c, s, radius))
    }

    #[inline(always)]
    fn check_range(&self, et: f64) -> Result<(), EphemerisError> {
        // Written so that NaN is rejected too.
        if et >= self.coverage.0 && et <= self.coverage.1 {
            Ok(())
        } else {
            Err(self.out_of_range(et))
        }
    }

    /// Earth and Sun positions relative to the Moon centre, J2000 axes, metres: [r_earth, r_sun].
    pub fn earth_sun_from_moon(&self, et: f64) -> Result<[Vector3<f64>; 2], EphemerisError> {
        self.check_range(et)?;
        let (c, s, _) = self.records(et)?;
        let p = spk::clenshaw(c, s, self.ncoef);
        Ok([earth_wrt_moon(&p), sun_wrt_moon(&p)])
    }

    /// Positions (m) and velocities (m/s), relative to the Moon centre, J2000 axes.
    pub fn states_from_moon(&self, et: f64) -> Result<BodyStates, EphemerisError> {
        self.check_range(et)?;
        let (c, s, radius) = self.records(et)?;
        let (p, mut v) = spk::clenshaw_with_derivative(c, s, self.ncoef);
        for (v, r) in v.iter_mut().zip(radius) {
            let inv = 1.0 / r;
            for x in v.iter_mut() {
                *x *= inv;
            }
        }
        Ok(BodyStates {
            earth_r: earth_wrt_moon(&p),
            earth_v: earth_wrt_moon(&v),
            sun_r: sun_wrt_moon(&p),
            sun_v: sun_wrt_moon(&v),
        })
    }
}

/// (3->399) - (3->301), km -> m.
#[inline(always)]
fn earth_wrt_moon(v: &[[f64; 3]; 4]) -> Vector3<f64> {
    let (e, m) = (v[EARTH], v[MOON]);
    Vector3::new(e[0] - m[0], e[1] - m[1], e[2] - m[2]) * 1000.0
}

/// (0->10) - (0->3) - (3->301), km -> m.
#[inline(always)]
fn sun_wrt_moon(v: &[[f64; 3]; 4]) -> Vector3<f64> {
    let (s, b, m) = (v[SUN], v[EMB], v[MOON]);
    Vector3::new((s[0] - b[0]) - m[0], (s[1] - b[1]) - m[1], (s[2] - b[2]) - m[2]) * 1000.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn calendar_dates() {
        assert_eq!(tdb_date(0.0), "2000-01-01 12:00:00 TDB");
        assert_eq!(tdb_date(852_033_600.0), "2027-01-01 00:00:00 TDB");
        assert_eq!(tdb_date(-43_200.0 - 86_400.0), "1999-12-31 00:00:00 TDB");
        assert_eq!(tdb_date(59.0 * 86_400.0 - 43_200.0), "2000-02-29 00:00:00 TDB");
        assert_eq!(tdb_date(1_136_030_400.0), "2036-01-01 00:00:00 TDB");
        assert_eq!(tdb_date(f64::NAN), "NaN s");
    }

    #[test]
    fn send_sync() {
        fn check<T: Send + Sync>() {}
        check::<Ephemeris>();
        check::<EphemerisError>();
    }
}
