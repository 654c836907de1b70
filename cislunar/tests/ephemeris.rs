//! Tests of the SPK type-2 reader against independent references:
//! DE421 check values (docs/constants.md §Ephemeris, computed with jplephem/spiceypy/skyfield), finite
//! differences, record-boundary continuity, analytic polynomials written into synthetic kernels,
//! and malformed input.

use cislunar::ephemeris::{bundled_path, Ephemeris, EphemerisError, DEFAULT_FILE_NAME};
use nalgebra::Vector3;
use std::path::PathBuf;
use std::sync::OnceLock;

const DAY: f64 = 86_400.0;
/// 2027-01-01 00:00:00 TDB (JD 2461406.5).
const ET_2027: f64 = 852_033_600.0;
/// 2026-01-01 00:00:00 TDB (JD 2461041.5) and 2036-01-01 00:00:00 TDB (JD 2464693.5).
const ET_2026: f64 = 820_497_600.0;
const ET_2036: f64 = 1_136_030_400.0;
/// DE421 records start at JD 2414992.5 (jalpha) and last 4 d (Moon) / 16 d (EMB, Sun); the
/// 4-day grid therefore contains every record boundary. ET of JD 2414992.5:
const ET_JALPHA: f64 = (2_414_992.5 - 2_451_545.0) * DAY;

fn bundled() -> &'static Ephemeris {
    static E: OnceLock<Ephemeris> = OnceLock::new();
    E.get_or_init(|| Ephemeris::from_file(&bundled_path()).expect("bundled excerpt loads"))
}

fn bundled_bytes() -> Vec<u8> {
    std::fs::read(bundled_path()).unwrap()
}

fn km(v: [f64; 3]) -> Vector3<f64> {
    Vector3::new(v[0], v[1], v[2]) * 1000.0
}

fn tmp_path(tag: &str) -> PathBuf {
    std::env::temp_dir().join(format!("cislunar-eph-test-{}-{tag}.bsp", std::process::id()))
}

// ---------------------------------------------------------------------------------------------
// (a) Reference values at 2027-01-01 00:00 TDB (docs/constants.md §Ephemeris, EMB-relative, ICRF/J2000, km).

#[test]
fn reference_values_2027_01_01() {
    let earth_emb = [4_323.985913, 1_632.742313, 1_124.888964];
    let moon_emb = [-351_542.515372, -132_742.879227, -91_454.112913];
    let sun_emb = [25_410_474.747, -132_940_847.410, -57_627_172.267];
    let eph = bundled();
    let [r_e, r_s] = eph.earth_sun_from_moon(ET_2027).unwrap();

    // Earth wrt Moon = Earth_EMB - Moon_EMB: both printed to 1e-6 km, so the difference is known to
    // 2 x 0.5e-6 km = 1 mm per component.
    let want_e = km(earth_emb) - km(moon_emb);
    for i in 0..3 {
        assert!((r_e[i] - want_e[i]).abs() <= 1.0e-3 + 1e-9, "Earth wrt Moon [{i}]: {} m vs {} m", r_e[i], want_e[i]);
    }
    // |Moon wrt Earth| = 391 495.397 km (printed to 1 m).
    assert!((r_e.norm() - 391_495_397.0).abs() <= 0.5, "|r_earth| = {} m", r_e.norm());

    // Sun wrt Moon = Sun_EMB - Moon_EMB: Sun printed to 1e-3 km -> 0.5 m + 0.5 mm.
    // Exception: the table's Sun x (25 410 474.747 km) is 0.54 m off the value that both
    // jplephem.ephem (legacy de421 arrays) and jplephem.spk give for the same DE421 data at this
    // epoch (25 410 474.746459 km), while its y and z agree with them to the printed digits. The
    // offset matches an 18 us epoch shift in the table's computation (Sun - EMB moves at 29.8 km/s
    // along x, and the shift changes y, z by < 0.1 m). So x is held to 0.6 m, y and z to 0.5005 m.
    let want_s = km(sun_emb) - km(moon_emb);
    for i in 0..3 {
        let tol = if i == 0 { 0.6 } else { 0.5005 };
        assert!((r_s[i] - want_s[i]).abs() <= tol, "Sun wrt Moon [{i}]: {} m vs {} m", r_s[i], want_s[i]);
    }
    // Sun wrt EMB = Sun wrt Moon + Moon wrt EMB; the Moon's share of the geocentric vector is
    // EMRAT/(1+EMRAT) (DE421 EMRAT). |Sun_EMB| = 147 104 901.8 km (printed to 100 m).
    let emrat = 81.300_569_069_915_3;
    let moon_wrt_emb = -r_e * (emrat / (1.0 + emrat));
    assert!(((r_s + moon_wrt_emb).norm() - 147_104_901.8e3).abs() <= 50.0);
    // ...and the EMB-relative Moon reconstructed this way matches the table to 1 mm.
    for i in 0..3 {
        assert!((moon_wrt_emb[i] - km(moon_emb)[i]).abs() < 1.0e-3);
    }

    // |v| of the Moon wrt the Earth = 0.999962 km/s (printed to 1 mm/s).
    let st = eph.states_from_moon(ET_2027).unwrap();
    assert!((st.earth_v.norm() - 999.962).abs() <= 0.5e-3, "|v| = {} m/s", st.earth_v.norm());
    // states_from_moon uses the same series as earth_sun_from_moon.
    assert!((st.earth_r - r_e).norm() < 1e-6);
    assert!((st.sun_r - r_s).norm() < 1e-4);
}

/// Earth and Sun wrt Moon (km, km/s) computed by an independent reader, jplephem 2.24 `jplephem.spk`
/// (direct Chebyshev sums, not Clenshaw), from the bundled file, at epochs on a 84.375 s grid so that
/// its (JD, fraction) time argument is exact: (et, r_earth, r_sun, v_earth, v_sun).
#[allow(clippy::type_complexity)]
const JPLEPHEM_SPK: [(f64, [f64; 3], [f64; 3], [f64; 3], [f64; 3]); 5] = [
    (
        820497684.375,
        [-144240.989812, -289616.539509, -160173.475169],
        [25930410.834863, -133120902.450173, -57739891.296748],
        [1.004419583, -0.383706917, -0.172419690],
        [30.793257769, 4.567902532, 1.973917848],
    ),
    (
        830914284.375,
        [311117.881743, 218825.801097, 128986.349179],
        [114362881.403569, 90629604.271648, 39319300.230974],
        [-0.600638505, 0.696877271, 0.347675665],
        [-19.584821796, 21.472027270, 9.352883430],
    ),
    (
        904872853.125,
        [-371521.560518, 158194.851348, 40823.748876],
        [-143176438.094858, 44826404.587311, 19404655.055705],
        [-0.392197038, -0.790200848, -0.410262164],
        [-9.514836848, -26.548584869, -11.574992652],
    ),
    (
        1018414265.625,
        [-356791.363451, -79061.974020, -49685.880999],
        [140519718.356903, 46823879.862951, 20280361.108010],
        [0.229209081, -0.989995025, -0.333846782],
        [-9.448969908, 24.816908473, 10.851508461],
    ),
    (
        1132685184.375,
        [363697.771160, -94975.465991, -49394.440545],
        [-72851839.145056, -117840151.742895, -51085850.349849],
        [0.334710653, 0.928702700, 0.305304375],
        [26.689781652, -12.522715734, -5.524279506],
    ),
];

#[test]
fn agrees_with_jplephem_across_the_decade() {
    // Printed to 1e-6 km and 1e-9 km/s: 0.5 mm and 0.5 um/s, plus < 0.1 mm of rounding differences
    // between the two evaluations of 1.5e8 km Sun vectors.
    let eph = bundled();
    for (et, re, rs, ve, vs) in JPLEPHEM_SPK {
        let st = eph.states_from_moon(et).unwrap();
        let [pe, ps] = eph.earth_sun_from_moon(et).unwrap();
        for i in 0..3 {
            assert!((pe[i] - km(re)[i]).abs() < 0.6e-3, "et {et} Earth [{i}]: {} vs {}", pe[i], km(re)[i]);
            assert!((ps[i] - km(rs)[i]).abs() < 0.6e-3, "et {et} Sun [{i}]: {} vs {}", ps[i], km(rs)[i]);
            assert!((st.earth_r[i] - km(re)[i]).abs() < 0.6e-3);
            assert!((st.sun_r[i] - km(rs)[i]).abs() < 0.6e-3);
            assert!((st.earth_v[i] - km(ve)[i]).abs() < 0.6e-6, "et {et} v_E [{i}]: {}", st.earth_v[i]);
            assert!((st.sun_v[i] - km(vs)[i]).abs() < 0.6e-6, "et {et} v_S [{i}]: {}", st.sun_v[i]);
        }
    }
}

#[test]
fn geometry_is_plausible_over_the_whole_excerpt() {
    // Independent physical bounds (docs/constants.md §Ephemeris): Earth-Moon 356 000..407 000 km, Sun 0.98..1.02 AU.
    let eph = bundled();
    let au = 149_597_870.7e3;
    let mut et = ET_2026;
    while et <= ET_2036 {
        let [r_e, r_s] = eph.earth_sun_from_moon(et).unwrap();
        assert!((3.55e8..4.08e8).contains(&r_e.norm()), "et {et}: |r_e| {}", r_e.norm());
        assert!((0.975 * au..1.025 * au).contains(&r_s.norm()), "et {et}: |r_s| {}", r_s.norm());
        et += 0.37 * DAY;
    }
}

// ---------------------------------------------------------------------------------------------
// (b) Velocity = derivative of position.

/// True if [et - h, et + h] contains a DE421 record boundary (then the difference quotient would
/// straddle two polynomials, whose mm-level mismatch is not what is being tested).
fn straddles_boundary(et: f64, h: f64) -> bool {
    let phase = (et - ET_JALPHA).rem_euclid(4.0 * DAY);
    phase <= h || phase >= 4.0 * DAY - h
}

#[test]
fn velocity_matches_central_difference() {
    // Bound for the central difference (p(t+h) - p(t-h)) / 2h with h = 32 s:
    //  * truncation h^2/6 |p'''|. Earth wrt Moon: |p'''| ~ n^3 |r| ~ (2.66e-6 s^-1)^3 x 4.07e8 m
    //    = 7.7e-9 m/s^3 (n = lunar mean motion); solar perturbation and eccentricity change this by
    //    tens of per cent, so take 2e-8 -> 3.4e-6 m/s. Sun wrt Moon: the Moon's motion about the EMB
    //    (same jerk x 81.3/82.3) plus the EMB's heliocentric jerk (2e-7^3 x 1.5e11 = 1.2e-9) -> also
    //    < 3.4e-6 m/s.
    //  * rounding: the positions are differences of km-valued doubles, error <~ 4 ulp(|r|), i.e.
    //    4 x 6e-8 m (Earth, 4e8 m) and 4 x 3e-5 m (Sun, 1.5e11 m), divided by 2h: 4e-9 and 1.9e-6 m/s.
    //    The epochs are integers and h is a power of two, so et +- h is exact.
    // Hence 4e-6 m/s (Earth) and 6e-6 m/s (Sun): 4e-9 of the ~1 km/s and 1e-10 of the ~30 km/s speeds.
    let eph = bundled();
    let h = 32.0;
    let (mut worst_e, mut worst_s, mut n) = (0.0f64, 0.0f64, 0);
    let mut et = ET_2026 + 1234.0;
    while et < ET_2036 {
        if !straddles_boundary(et, h) {
            let st = eph.states_from_moon(et).unwrap();
            let [pe_p, ps_p] = eph.earth_sun_from_moon(et + h).unwrap();
            let [pe_m, ps_m] = eph.earth_sun_from_moon(et - h).unwrap();
            let fd_e = (pe_p - pe_m) / (2.0 * h);
            let fd_s = (ps_p - ps_m) / (2.0 * h);
            worst_e = worst_e.max((st.earth_v - fd_e).norm());
            worst_s = worst_s.max((st.sun_v - fd_s).norm());
            n += 1;
        }
        et += 0.731 * DAY + 17.0;
    }
    println!("central difference: max |dv| Earth {worst_e:.3e} m/s, Sun {worst_s:.3e} m/s over {n} epochs");
    assert!(n > 4000);
    assert!(worst_e < 4e-6, "Earth velocity vs finite difference: {worst_e} m/s");
    assert!(worst_s < 6e-6, "Sun velocity vs finite difference: {worst_s} m/s");
}

// ---------------------------------------------------------------------------------------------
// (c) Continuity across record boundaries.

#[test]
fn continuous_across_record_boundaries() {
    // At each boundary t_b the left record is evaluated at t_m = the double just below t_b and the
    // right record at t_b (the lookup is floor((et - INIT)/INTLEN)). The jumps, corrected for the
    // motion during t_b - t_m (1 or 2 ulp of et, 1.2e-7 or 2.4e-7 s), measure the mismatch of the two
    // polynomials. The DE421 fits are continuous far below the bounds: from the legacy arrays
    // directly, max jumps over 2026-2036 are 2.7e-7 m and 9.4e-13 m/s (geocentric Moon), 1.5e-4 m
    // and 2.2e-11 m/s (EMB), 3.7e-7 m (Sun). A wrong record index, MID or RADIUS gives jumps of
    // kilometres. Bounds: Earth 1e-6 m, 1e-10 m/s; Sun (which contains the EMB series and rounding of
    // 1.5e11 m, ~3e-5 m) 1e-3 m, 1e-9 m/s.
    let eph = bundled();
    let (start, end) = eph.coverage();
    let first = ((start - ET_JALPHA) / (4.0 * DAY)).ceil() as i64 + 1;
    let (mut jp_e, mut jp_s, mut jv_e, mut jv_s, mut n) = (0.0f64, 0.0f64, 0.0f64, 0.0f64, 0);
    let mut k = first;
    loop {
        let tb = ET_JALPHA + k as f64 * 4.0 * DAY;
        if tb >= end {
            break;
        }
        let tm = f64::from_bits(tb.to_bits() - 1);
        let dt = tb - tm; // exact
        let a = eph.states_from_moon(tm).unwrap();
        let b = eph.states_from_moon(tb).unwrap();
        jp_e = jp_e.max((b.earth_r - a.earth_r - b.earth_v * dt).norm());
        jp_s = jp_s.max((b.sun_r - a.sun_r - b.sun_v * dt).norm());
        // Acceleration from velocities 1 s either side, to remove a * dt (up to 3e-3 m/s^2 x 2.4e-7 s).
        let (p1, m1) = (eph.states_from_moon(tb + 1.0).unwrap(), eph.states_from_moon(tb - 1.0).unwrap());
        let acc_e = (p1.earth_v - m1.earth_v) / 2.0;
        let acc_s = (p1.sun_v - m1.sun_v) / 2.0;
        jv_e = jv_e.max((b.earth_v - a.earth_v - acc_e * dt).norm());
        jv_s = jv_s.max((b.sun_v - a.sun_v - acc_s * dt).norm());
        n += 1;
        k += 1;
    }
    println!("record boundaries: {n}; max jumps: Earth {jp_e:.2e} m, {jv_e:.2e} m/s; Sun {jp_s:.2e} m, {jv_s:.2e} m/s");
    assert!(n > 900, "{n} boundaries");
    assert!(jp_e < 1e-6, "Earth position jump {jp_e} m");
    assert!(jp_s < 1e-3, "Sun position jump {jp_s} m");
    assert!(jv_e < 1e-10, "Earth velocity jump {jv_e} m/s");
    assert!(jv_s < 1e-9, "Sun velocity jump {jv_s} m/s");
}

// ---------------------------------------------------------------------------------------------
// (e) Coverage.

#[test]
fn coverage_spans_2026_to_2036() {
    let eph = bundled();
    let (start, end) = eph.coverage();
    assert!(start <= ET_2026 && end >= ET_2036, "coverage [{start}, {end}]");
    // Whole records only: at most one 16-day record beyond each end.
    assert!(start > ET_2026 - 16.0 * DAY && end < ET_2036 + 16.0 * DAY);
    assert!(eph.earth_sun_from_moon(start).is_ok());
    assert!(eph.earth_sun_from_moon(end).is_ok());
    assert!(eph.states_from_moon(end).is_ok());
    assert!(bundled_path().ends_with(DEFAULT_FILE_NAME));
}

// ---------------------------------------------------------------------------------------------
// (d) Error cases.

#[test]
fn out_of_range_epochs() {
    let eph = bundled();
    let (start, end) = eph.coverage();
    for et in [start - 1.0, end + 1.0, -1e9, 3e9, f64::NAN, f64::INFINITY] {
        let e = eph.earth_sun_from_moon(et).unwrap_err();
        match &e {
            EphemerisError::OutOfRange { start: s, end: t, .. } => assert_eq!((*s, *t), (start, end)),
            other => panic!("{other:?}"),
        }
        assert!(matches!(eph.states_from_moon(et), Err(EphemerisError::OutOfRange { .. })));
        let msg = e.to_string();
        assert!(msg.contains("outside the ephemeris coverage"), "{msg}");
    }
    let msg = eph.earth_sun_from_moon(end + DAY).unwrap_err().to_string();
    // The message names the epoch and the covered interval, also as calendar dates.
    assert!(msg.contains("2025-12-31") && msg.contains("2036-01-12"), "{msg}");
    assert!(msg.contains(&format!("{}", end + DAY)), "{msg}");
}

#[test]
fn missing_file() {
    let p = PathBuf::from("/nonexistent/dir/no_such_kernel.bsp");
    let e = Ephemeris::from_file(&p).unwrap_err();
    assert!(matches!(&e, EphemerisError::Io { path, .. } if path.contains("no_such_kernel.bsp")), "{e:?}");
    let msg = e.to_string();
    assert!(msg.contains("/nonexistent/dir/no_such_kernel.bsp") && msg.contains("cannot read"), "{msg}");
}

#[test]
fn truncated_files() {
    let bytes = bundled_bytes();
    // Lengths: inside the file record, after the comment record (summary record missing), inside
    // the name record, inside the segment data.
    for len in [0usize, 500, 1023, 2048, 2100, 3 * 1024 + 10, 100_000, bytes.len() - 1024] {
        let e = Ephemeris::from_bytes(&bytes[..len]).unwrap_err();
        let msg = e.to_string();
        assert!(matches!(e, EphemerisError::Format(_)), "len {len}: {e:?}");
        assert!(msg.contains("truncated"), "len {len}: {msg}");
    }
    // The same through a file: the message names the file.
    let p = tmp_path("truncated");
    std::fs::write(&p, &bytes[..100_000]).unwrap();
    let e = Ephemeris::from_file(&p).unwrap_err();
    std::fs::remove_file(&p).ok();
    let msg = e.to_string();
    assert!(msg.contains(p.to_str().unwrap()) && msg.contains("truncated"), "{msg}");
}

#[test]
fn garbage_bytes() {
    let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
    let garbage: Vec<u8> = (0..8192)
        .map(|_| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 24) as u8
        })
        .collect();
    let e = Ephemeris::from_bytes(&garbage).unwrap_err();
    assert!(matches!(e, EphemerisError::Format(_)));
    assert!(e.to_string().contains("not a DAF file"), "{e}");
    let text = b"This is a text file, not a kernel.\n".repeat(100);
    assert!(Ephemeris::from_bytes(&text).unwrap_err().to_string().contains("LOCIDW"));
    let zeros = vec![0u8; 4096];
    assert!(matches!(Ephemeris::from_bytes(&zeros), Err(EphemerisError::Format(_))));
}

/// Byte offset of the summary of segment (target, center) in the bundled kernel.
fn summary_offset(bytes: &[u8], target: i32, center: i32) -> usize {
    let fward = i32::from_le_bytes(bytes[76..80].try_into().unwrap()) as usize;
    let base = (fward - 1) * 1024;
    let nsum = f64::from_le_bytes(bytes[base + 16..base + 24].try_into().unwrap()) as usize;
    (0..nsum)
        .map(|i| base + 24 + 40 * i)
        .find(|&o| {
            let t = i32::from_le_bytes(bytes[o + 16..o + 20].try_into().unwrap());
            let c = i32::from_le_bytes(bytes[o + 20..o + 24].try_into().unwrap());
            (t, c) == (target, center)
        })
        .expect("segment present")
}

fn put_i32(bytes: &mut [u8], off: usize, v: i32) {
    bytes[off..off + 4].copy_from_slice(&v.to_le_bytes());
}

#[test]
fn header_and_segment_defects() {
    let good = bundled_bytes();

    let mut b = good.clone();
    b[88..96].copy_from_slice(b"BIG-IEEE");
    let msg = Ephemeris::from_bytes(&b).unwrap_err().to_string();
    assert!(msg.contains("BIG-IEEE") && msg.contains("big-endian"), "{msg}");

    let mut b = good.clone();
    b[0..8].copy_from_slice(b"DAF/PCK ");
    let msg = Ephemeris::from_bytes(&b).unwrap_err().to_string();
    assert!(msg.contains("not an SPK kernel") && msg.contains("DAF/PCK"), "{msg}");

    let mut b = good.clone();
    b[0..8].copy_from_slice(b"XYZ/SPK ");
    let msg = Ephemeris::from_bytes(&b).unwrap_err().to_string();
    assert!(msg.contains("LOCIDW") && msg.contains("XYZ/SPK"), "{msg}");

    let mut b = good.clone();
    b[705] = b'\n'; // inside FTPSTR, as a text-mode transfer would do
    assert!(Ephemeris::from_bytes(&b).unwrap_err().to_string().contains("FTP"));

    let mut b = good.clone();
    put_i32(&mut b, 8, 3); // ND
    assert!(Ephemeris::from_bytes(&b).unwrap_err().to_string().contains("ND=3"));

    // Needed segment of another SPK type.
    let mut b = good.clone();
    let o = summary_offset(&b, 301, 3);
    put_i32(&mut b, o + 28, 3);
    let msg = Ephemeris::from_bytes(&b).unwrap_err().to_string();
    assert!(msg.contains("target 301") && msg.contains("type 3") && msg.contains("only type 2"), "{msg}");

    // Needed segment in another frame.
    let mut b = good.clone();
    let o = summary_offset(&b, 10, 0);
    put_i32(&mut b, o + 24, 17);
    let msg = Ephemeris::from_bytes(&b).unwrap_err().to_string();
    assert!(msg.contains("target 10") && msg.contains("frame 17"), "{msg}");

    // Missing segment: relabel 3->399 as 3->398.
    let mut b = good.clone();
    let o = summary_offset(&b, 399, 3);
    put_i32(&mut b, o + 16, 398);
    let e = Ephemeris::from_bytes(&b).unwrap_err();
    assert_eq!(e, EphemerisError::MissingSegment { target: 399, center: 3 });
    assert!(e.to_string().contains("target 399 (Earth)") && e.to_string().contains("centre 3"));

    // Segment end word beyond the file.
    let mut b = good.clone();
    let o = summary_offset(&b, 3, 0);
    put_i32(&mut b, o + 36, (good.len() / 8 + 10) as i32);
    assert!(Ephemeris::from_bytes(&b).unwrap_err().to_string().contains("outside the file"));

    // Inconsistent type-2 directory (RSIZE).
    let mut b = good.clone();
    let o = summary_offset(&b, 3, 0);
    let end_word = i32::from_le_bytes(b[o + 36..o + 40].try_into().unwrap()) as usize;
    let rsize_off = (end_word - 2) * 8; // word end_word - 1 (RSIZE), 1-based
    b[rsize_off..rsize_off + 8].copy_from_slice(&38.0f64.to_le_bytes());
    assert!(Ephemeris::from_bytes(&b).unwrap_err().to_string().contains("do not fill"));

    // Summary record count garbage.
    let mut b = good.clone();
    b[2 * 1024 + 16..2 * 1024 + 24].copy_from_slice(&1e300f64.to_le_bytes());
    assert!(Ephemeris::from_bytes(&b).unwrap_err().to_string().contains("NSUM"));

    // The untouched file still loads.
    assert!(Ephemeris::from_bytes(&good).is_ok());
}

#[test]
fn corrupted_bytes_never_panic() {
    let good = bundled_bytes();
    let mut x: u64 = 0x2545_F491_4F6C_DD1D;
    let mut rnd = move || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        x
    };
    let mut loaded = 0;
    for trial in 0..300 {
        let mut b = good.clone();
        // Flip 1-8 random bytes in the header/summary/name records or a directory/record word.
        for _ in 0..(1 + rnd() % 8) {
            let pos = if trial % 3 == 0 { (rnd() as usize) % b.len() } else { (rnd() as usize) % 4096 };
            b[pos] = rnd() as u8;
        }
        let cut = if trial % 5 == 0 { (rnd() as usize) % b.len() } else { b.len() };
        if let Ok(e) = Ephemeris::from_bytes(&b[..cut]) {
            loaded += 1;
            let (s, t) = e.coverage();
            for et in [s, t, 0.5 * (s + t), s - 1.0, ET_2027] {
                let _ = e.earth_sun_from_moon(et);
                let _ = e.states_from_moon(et);
            }
        }
    }
    // Some mutations hit padding or names and leave a loadable file.
    assert!(loaded > 0);
}

// ---------------------------------------------------------------------------------------------
// Synthetic kernels: any conforming SPK type-2 file, many segments, several summary records.

/// Quadratic p(t) = a + b (t - t0) + c (t - t0)^2 (km, s), per axis.
#[derive(Clone, Copy)]
struct Quad {
    a: [f64; 3],
    b: [f64; 3],
    c: [f64; 3],
}

const T0: f64 = 900_000_000.0;

impl Quad {
    fn pos(&self, t: f64) -> [f64; 3] {
        let u = t - T0;
        [0, 1, 2].map(|i| self.a[i] + self.b[i] * u + self.c[i] * u * u)
    }
    fn vel(&self, t: f64) -> [f64; 3] {
        let u = t - T0;
        [0, 1, 2].map(|i| self.b[i] + 2.0 * self.c[i] * u)
    }
}

struct SynSeg {
    target: i32,
    center: i32,
    frame: i32,
    dtype: i32,
    et0: f64,
    et1: f64,
    data: Vec<f64>,
}

/// Type-2 data representing `q` exactly on records of `intlen` from `init`, `ncoef` coefficients
/// per axis (>= 3; extra coefficients are zero). On a record, t = MID + R s, and
/// a + b u + c u^2 with u = t - T0 = m + R s is (a + b m + c m^2 + c R^2/2) T0(s) + R (b + 2 c m) T1(s)
/// + (c R^2 / 2) T2(s), using s^2 = (T0 + T2)/2.
fn type2_data(q: &Quad, init: f64, intlen: f64, n: usize, ncoef: usize) -> Vec<f64> {
    let r = intlen / 2.0;
    let mut d = Vec::new();
    for k in 0..n {
        let mid = init + intlen * k as f64 + r;
        let m = mid - T0;
        d.push(mid);
        d.push(r);
        for i in 0..3 {
            let mut c = vec![0.0; ncoef];
            c[0] = q.a[i] + q.b[i] * m + q.c[i] * m * m + q.c[i] * r * r / 2.0;
            c[1] = r * (q.b[i] + 2.0 * q.c[i] * m);
            c[2] = q.c[i] * r * r / 2.0;
            d.extend(c);
        }
    }
    d.extend([init, intlen, (2 + 3 * ncoef) as f64, n as f64]);
    d
}

fn seg(target: i32, center: i32, q: &Quad, init: f64, intlen: f64, n: usize, ncoef: usize) -> SynSeg {
    SynSeg {
        target,
        center,
        frame: 1,
        dtype: 2,
        et0: init,
        et1: init + intlen * n as f64,
        data: type2_data(q, init, intlen, n, ncoef),
    }
}

/// A little-endian DAF/SPK file: all summary/name record pairs first (`per_record` summaries each),
/// then the data, padded to whole records.
fn daf(segs: &[SynSeg], per_record: usize) -> Vec<u8> {
    let nsr = segs.len().div_ceil(per_record).max(1);
    let first_data_record = 2 + 2 * nsr;
    let mut word = (first_data_record - 1) * 128 + 1;
    let mut data = Vec::new();
    let mut sums = Vec::new();
    for s in segs {
        let (a, b) = (word, word + s.data.len() - 1);
        sums.push((s, a as i32, b as i32));
        for v in &s.data {
            data.extend(v.to_le_bytes());
        }
        word = b + 1;
    }
    let mut out = vec![0u8; 1024 * (first_data_record - 1)];
    out[0..8].copy_from_slice(b"DAF/SPK ");
    put_i32(&mut out, 8, 2);
    put_i32(&mut out, 12, 6);
    out[16..76].copy_from_slice(&[b' '; 60]);
    put_i32(&mut out, 76, 2);
    put_i32(&mut out, 80, (2 + 2 * (nsr - 1)) as i32);
    put_i32(&mut out, 84, word as i32);
    out[88..96].copy_from_slice(b"LTL-IEEE");
    out[699..727].copy_from_slice(b"FTPSTR:\r:\n:\r\n:\r\x00:\x81:\x10\xce:ENDFTP");
    for (j, chunk) in sums.chunks(per_record).enumerate() {
        let rec = 2 + 2 * j;
        let base = (rec - 1) * 1024;
        let next = if j + 1 < nsr { (rec + 2) as f64 } else { 0.0 };
        let prev = if j > 0 { (rec - 2) as f64 } else { 0.0 };
        out[base..base + 8].copy_from_slice(&next.to_le_bytes());
        out[base + 8..base + 16].copy_from_slice(&prev.to_le_bytes());
        out[base + 16..base + 24].copy_from_slice(&(chunk.len() as f64).to_le_bytes());
        for (i, (s, a, b)) in chunk.iter().enumerate() {
            let o = base + 24 + 40 * i;
            out[o..o + 8].copy_from_slice(&s.et0.to_le_bytes());
            out[o + 8..o + 16].copy_from_slice(&s.et1.to_le_bytes());
            for (k, v) in [s.target, s.center, s.frame, s.dtype, *a, *b].into_iter().enumerate() {
                put_i32(&mut out, o + 16 + 4 * k, v);
            }
            let name = format!("{:<40}", format!("SYN {}->{}", s.center, s.target));
            out[base + 1024 + 40 * i..base + 1024 + 40 * (i + 1)].copy_from_slice(name.as_bytes());
        }
    }
    out.extend(data);
    out.resize(out.len().div_ceil(1024) * 1024, 0);
    out
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn close(got: Vector3<f64>, want_km: [f64; 3], rel: f64) -> bool {
    let w = km(want_km);
    (got - w).norm() <= rel * (1.0 + w.norm())
}

#[test]
fn synthetic_kernel_many_segments() {
    let q = |a: [f64; 3], b: [f64; 3], c: [f64; 3]| Quad { a, b, c };
    let emb = q([-2.6e7, 1.3e8, 5.6e7], [-29.0, -5.0, -2.2], [1e-7, -2e-7, 3e-8]);
    let sun = q([1.0e5, 2.0e5, -3.0e4], [0.01, -0.002, 0.0005], [1e-12, 2e-12, 0.0]);
    let moon_a = q([3.5e5, 1.3e5, 9.1e4], [-0.3, 0.9, 0.4], [-2e-9, 1e-9, 4e-10]);
    let moon_b = q([3.4e5, 1.4e5, 9.0e4], [-0.31, 0.88, 0.41], [-2.1e-9, 0.9e-9, 4.1e-10]);
    let moon_c = q([3.0e5, -1.0e5, 1.0e4], [0.5, 0.5, -0.5], [1e-9, 1e-9, 1e-9]);
    let earth = q([-4.3e3, -1.6e3, -1.1e3], [0.004, -0.011, -0.005], [2e-8, -1e-8, 5e-9]);
    let junk = q([1e9, 1e9, 1e9], [1.0, 1.0, 1.0], [0.0, 0.0, 0.0]);
    let d = DAY;

    let mut segs = Vec::new();
    // Distractors, including non-type-2 and non-J2000 segments of pairs that are not needed.
    for t in 1..=9 {
        segs.push(seg(t, 0, &junk, T0 - 10.0 * d, 8.0 * d, 20, 4));
    }
    segs.push(seg(301, 3, &moon_a, T0, 2.0 * d, 25, 3)); // [T0, T0 + 50 d]
    for t in [199, 299, 499, 599, 699, 799, 899, 999] {
        segs.push(seg(t, t / 100, &junk, T0 - 10.0 * d, 4.0 * d, 40, 3));
    }
    let mut other_type = seg(301, 399, &junk, T0, 4.0 * d, 5, 3);
    other_type.dtype = 3;
    segs.push(other_type);
    let mut other_frame = seg(401, 4, &junk, T0, 4.0 * d, 5, 3);
    other_frame.frame = 17;
    segs.push(other_frame);
    segs.push(seg(399, 3, &earth, T0 - 5.0 * d, 0.5 * d, 230, 13)); // [T0 - 5 d, T0 + 110 d]
    segs.push(seg(10, 0, &sun, T0, 8.0 * d, 13, 11)); // [T0, T0 + 104 d]
    for t in [-10, -20, -30, 2000001, 2000002] {
        segs.push(seg(t, 399, &junk, T0, 1.0 * d, 3, 3));
    }
    segs.push(seg(301, 3, &moon_b, T0 + 50.0 * d, 2.0 * d, 25, 3)); // [T0 + 50 d, T0 + 100 d]
    segs.push(seg(3, 0, &emb, T0 - 2.0 * d, 1.0 * d, 110, 5)); // [T0 - 2 d, T0 + 108 d]
                                                               // A later segment overlapping moon_b on [T0 + 70 d, T0 + 80 d] takes precedence there.
    segs.push(seg(301, 3, &moon_c, T0 + 70.0 * d, 5.0 * d, 2, 3));
    assert!(segs.len() > 25);

    for per_record in [25, 7, 1] {
        let bytes = daf(&segs, per_record);
        let eph = Ephemeris::from_bytes(&bytes).unwrap();
        assert_eq!(eph.coverage(), (T0, T0 + 100.0 * d));
        let mut t = T0;
        while t <= T0 + 100.0 * d {
            let days = (t - T0) / d;
            let moon = if (70.0..=80.0).contains(&days) {
                moon_c
            } else if days >= 50.0 {
                moon_b
            } else {
                moon_a
            };
            let [r_e, r_s] = eph.earth_sun_from_moon(t).unwrap();
            let want_e = sub(earth.pos(t), moon.pos(t));
            let want_s = sub(sub(sun.pos(t), emb.pos(t)), moon.pos(t));
            assert!(close(r_e, want_e, 1e-13), "t = T0 + {days} d: {r_e:?} vs {want_e:?}");
            assert!(close(r_s, want_s, 1e-13), "t = T0 + {days} d: {r_s:?} vs {want_s:?}");
            let st = eph.states_from_moon(t).unwrap();
            let want_ev = sub(earth.vel(t), moon.vel(t));
            let want_sv = sub(sub(sun.vel(t), emb.vel(t)), moon.vel(t));
            assert!(close(st.earth_v, want_ev, 1e-12), "t = T0 + {days} d: {:?} vs {want_ev:?}", st.earth_v);
            assert!(close(st.sun_v, want_sv, 1e-12), "t = T0 + {days} d: {:?} vs {want_sv:?}", st.sun_v);
            assert!(close(st.earth_r, want_e, 1e-13) && close(st.sun_r, want_s, 1e-13));
            t += 0.25 * d + 0.125;
        }
        // Exactly at the moon_a/moon_b boundary the later segment (moon_b) is used.
        let tb = T0 + 50.0 * d;
        let [r_e, _] = eph.earth_sun_from_moon(tb).unwrap();
        assert!(close(r_e, sub(earth.pos(tb), moon_b.pos(tb)), 1e-13));
        assert!(!close(r_e, sub(earth.pos(tb), moon_a.pos(tb)), 1e-9));
        assert!(matches!(eph.earth_sun_from_moon(T0 - 1.0), Err(EphemerisError::OutOfRange { .. })));
        assert!(matches!(eph.earth_sun_from_moon(T0 + 100.0 * d + 1.0), Err(EphemerisError::OutOfRange { .. })));
    }

    // A needed pair of another type is rejected with a clear error.
    let mut bad = seg(10, 0, &sun, T0, 8.0 * d, 13, 11);
    bad.dtype = 3;
    let mut s2: Vec<SynSeg> = segs.drain(..).filter(|s| !(s.target == 10 && s.center == 0)).collect();
    s2.push(bad);
    let msg = Ephemeris::from_bytes(&daf(&s2, 25)).unwrap_err().to_string();
    assert!(msg.contains("target 10") && msg.contains("type 3"), "{msg}");
    // Without any Sun segment: MissingSegment.
    s2.pop();
    assert_eq!(
        Ephemeris::from_bytes(&daf(&s2, 25)).unwrap_err(),
        EphemerisError::MissingSegment { target: 10, center: 0 }
    );
    // Disjoint coverage.
    s2.push(seg(10, 0, &sun, T0 + 200.0 * d, 8.0 * d, 3, 11));
    let msg = Ephemeris::from_bytes(&daf(&s2, 25)).unwrap_err().to_string();
    assert!(msg.contains("no time interval in common"), "{msg}");
}

#[test]
fn gap_between_segments_limits_coverage() {
    // Moon segments [T0, T0+20 d] and [T0+30 d, T0+100 d]: the coverage is the longest contiguous run.
    let q = Quad { a: [1.0, 2.0, 3.0], b: [0.0; 3], c: [0.0; 3] };
    let d = DAY;
    let segs = vec![
        seg(3, 0, &q, T0, d, 100, 3),
        seg(10, 0, &q, T0, d, 100, 3),
        seg(399, 3, &q, T0, d, 100, 3),
        seg(301, 3, &q, T0, d, 20, 3),
        seg(301, 3, &q, T0 + 30.0 * d, d, 70, 3),
    ];
    let eph = Ephemeris::from_bytes(&daf(&segs, 25)).unwrap();
    assert_eq!(eph.coverage(), (T0 + 30.0 * d, T0 + 100.0 * d));
    assert!(eph.earth_sun_from_moon(T0 + 10.0 * d).is_err());
    assert!(eph.earth_sun_from_moon(T0 + 40.0 * d).is_ok());
}

#[test]
fn clones_and_threads_agree() {
    let eph = bundled().clone();
    let want = bundled().earth_sun_from_moon(ET_2027).unwrap();
    let got = std::thread::spawn(move || eph.earth_sun_from_moon(ET_2027).unwrap()).join().unwrap();
    assert_eq!(got, want);
}

/// Rough timing; run with `cargo test --release -p cislunar --test ephemeris -- --ignored --nocapture`.
/// Reports the fastest of 30 batches, so that other processes on the machine disturb it less.
#[test]
#[ignore]
fn timing() {
    use std::hint::black_box;
    use std::time::Instant;
    let eph = bundled();
    let batch = 100_000;
    let step = (ET_2036 - ET_2026) / batch as f64;
    for (label, states) in [("earth_sun_from_moon", false), ("states_from_moon", true)] {
        for (case, t0, dt) in [("epochs spread over 10 years", ET_2026, step), ("nearby epochs", ET_2027, 0.01)] {
            let mut best = f64::INFINITY;
            let mut acc = 0.0;
            for _ in 0..30 {
                let t = Instant::now();
                for i in 0..batch {
                    let et = black_box(t0 + dt * i as f64);
                    acc += if states {
                        eph.states_from_moon(et).unwrap().sun_v[0]
                    } else {
                        eph.earth_sun_from_moon(et).unwrap()[1][0]
                    };
                }
                best = best.min(t.elapsed().as_secs_f64() * 1e9 / batch as f64);
            }
            black_box(acc);
            println!("{label}: {best:.1} ns/call ({case})");
        }
    }
}

#[test]
fn devices_and_directories_are_refused_without_reading() {
    // Found by the FMI fuzzer (tests/fuzz): ephemeris_file = "/dev/zero" read zeros until the process had 24 GB.
    for p in ["/dev/zero", "/dev/urandom", "/"] {
        match Ephemeris::from_file(std::path::Path::new(p)) {
            Err(EphemerisError::Io { path, reason }) => {
                assert_eq!(path, p);
                assert!(reason.contains("not a regular file"), "{reason}");
            }
            other => panic!("{p}: expected an Io error, got {:?}", other.map(|_| ())),
        }
    }
}
