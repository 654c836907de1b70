//! DAF/SPK file structure and SPK type-2 (Chebyshev position) segments.
//!
//! DAF ("Double precision Array File") layout, as used here (NAIF DAF Required Reading; all words are
//! 8 bytes and word addresses are 1-based, word `w` starts at byte `8 (w - 1)`):
//!
//! * Record 1 (file record, 1024 bytes): `LOCIDW` (8 chars, `"DAF/SPK "`), `ND` (i32, 2 for SPK),
//!   `NI` (i32, 6 for SPK), `LOCIFN` (60 chars), `FWARD`, `BWARD`, `FREE` (i32), `LOCFMT` (8 chars,
//!   `"LTL-IEEE"` or `"BIG-IEEE"`), 603 NULs, `FTPSTR` (28 bytes), 297 NULs.
//! * Summary records form a doubly linked list starting at record `FWARD`: three doubles `NEXT`,
//!   `PREV`, `NSUM`, then `NSUM` summaries of `ND + (NI + 1) / 2 = 5` words each:
//!   `f64 ET_start, f64 ET_end, i32 target, i32 center, i32 frame, i32 type, i32 start_word, i32 end_word`.
//!   The record after each summary record holds the 40-character segment names.
//! * A type-2 segment holds `N` records of `RSIZE = 2 + 3 n` doubles `[MID, RADIUS, X_0..X_{n-1},
//!   Y_0.., Z_0..]` followed by the directory `[INIT, INTLEN, RSIZE, N]`. Position (km) is
//!   `Σ c_k T_k(s)` with `s = (ET - MID) / RADIUS`; velocity (km/s) is `Σ c_k T_k'(s) / RADIUS`.
//!
//! Every read from the byte buffer is bounds-checked; malformed input yields
//! [`EphemerisError::Format`], never a panic.

use super::EphemerisError;

/// DAF record length in bytes.
pub(crate) const RECORD_BYTES: usize = 1024;
/// The FTP validation string of the DAF file record (CSPICE checks it to detect ASCII-mode transfers).
pub(crate) const FTPSTR: &[u8; 28] = b"FTPSTR:\r:\n:\r\n:\r\x00:\x81:\x10\xce:ENDFTP";
/// Summaries per summary record: (1024 - 3 * 8) / 40.
const MAX_SUMMARIES_PER_RECORD: usize = 25;
/// Largest number of Chebyshev coefficients per axis accepted (DE files use at most 14).
pub(crate) const MAX_COEFFS: usize = 64;

fn format<T>(msg: String) -> Result<T, EphemerisError> {
    Err(EphemerisError::Format(msg))
}

fn bytes_at(bytes: &[u8], offset: usize, len: usize) -> Option<&[u8]> {
    bytes.get(offset..offset.checked_add(len)?)
}

fn le_i32(bytes: &[u8], offset: usize) -> Option<i32> {
    bytes_at(bytes, offset, 4).map(|b| i32::from_le_bytes([b[0], b[1], b[2], b[3]]))
}

fn le_f64(bytes: &[u8], offset: usize) -> Option<f64> {
    bytes_at(bytes, offset, 8).map(|b| {
        let mut a = [0u8; 8];
        a.copy_from_slice(b);
        f64::from_le_bytes(a)
    })
}

/// Double at 1-based DAF word address `word`.
fn word_f64(bytes: &[u8], word: usize) -> Option<f64> {
    le_f64(bytes, word.checked_sub(1)?.checked_mul(8)?)
}

/// A double that must hold a non-negative integer no larger than `max` (DAF counts and record numbers).
fn as_count(x: f64, max: usize) -> Option<usize> {
    if x.is_finite() && x >= 0.0 && x.fract() == 0.0 && x <= max as f64 {
        Some(x as usize)
    } else {
        None
    }
}

fn printable(raw: &[u8]) -> String {
    raw.iter().map(|&b| if (0x20..0x7f).contains(&b) { b as char } else { '.' }).collect()
}

/// One segment descriptor of an SPK file.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Summary {
    pub name: String,
    pub start_et: f64,
    pub end_et: f64,
    pub target: i32,
    pub center: i32,
    pub frame: i32,
    pub data_type: i32,
    pub start_word: i32,
    pub end_word: i32,
}

/// Check the file record and return all segment summaries, in file order.
pub(crate) fn read_summaries(bytes: &[u8]) -> Result<Vec<Summary>, EphemerisError> {
    if bytes.len() < RECORD_BYTES {
        return format(format!(
            "file is {} bytes long, shorter than one {RECORD_BYTES}-byte DAF record (truncated, or not an SPK kernel)",
            bytes.len()
        ));
    }
    let locidw = &bytes[0..8];
    let idw = printable(locidw);
    if locidw.starts_with(b"NAIF/DAF") {
        return format(
            "pre-1995 'NAIF/DAF' file identification is not supported; re-save the kernel with a current SPICE toolkit"
                .to_string(),
        );
    }
    if !locidw.starts_with(b"DAF/") {
        return format(format!(
            "not a DAF file: the file identification word (LOCIDW) is \"{idw}\", expected \"DAF/SPK\""
        ));
    }
    if idw.trim_end() != "DAF/SPK" {
        return format(format!(
            "DAF file of type \"{}\", not an SPK kernel (LOCIDW must be \"DAF/SPK\")",
            idw.trim_end()
        ));
    }
    let locfmt = &bytes[88..96];
    match locfmt {
        b"LTL-IEEE" => {}
        b"BIG-IEEE" => {
            return format(
                "big-endian (\"BIG-IEEE\") kernels are not supported, only little-endian \"LTL-IEEE\"; \
                 convert the file with the SPICE utility TOXFR/SPACIT or 'bingo'"
                    .to_string(),
            )
        }
        _ => {
            return format(format!(
                "unknown binary file format (LOCFMT) \"{}\", expected \"LTL-IEEE\"",
                printable(locfmt)
            ))
        }
    }
    // FTP validation string: absent (all NUL) in some very old files, otherwise it must be intact.
    let ftp_area = &bytes[500..1000];
    if ftp_area.iter().any(|&b| b != 0) {
        let intact = bytes.get(699..727) == Some(&FTPSTR[..]);
        if !intact {
            return format(
                "the FTP validation string of the file record is damaged (file transferred in text mode?)".to_string(),
            );
        }
    }
    let nd = le_i32(bytes, 8).unwrap_or(-1);
    let ni = le_i32(bytes, 12).unwrap_or(-1);
    if nd != 2 || ni != 6 {
        return format(format!("DAF summary format ND={nd}, NI={ni}; an SPK kernel has ND=2, NI=6"));
    }
    let fward = le_i32(bytes, 76).unwrap_or(-1);
    let n_records = bytes.len().div_ceil(RECORD_BYTES);
    if fward < 2 || fward as usize > n_records {
        return format(format!(
            "first summary record number FWARD={fward} is outside the file's {n_records} records (truncated or corrupt file)"
        ));
    }

    let mut summaries = Vec::new();
    let mut record = fward as usize;
    let mut visited = 0usize;
    while record != 0 {
        visited += 1;
        if visited > n_records {
            return format("the chain of DAF summary records loops".to_string());
        }
        let base = (record - 1) * RECORD_BYTES;
        let (Some(next), Some(nsum)) = (le_f64(bytes, base), le_f64(bytes, base + 16)) else {
            return format(format!(
                "summary record {record} lies beyond the end of the file ({} bytes; truncated file)",
                bytes.len()
            ));
        };
        let Some(next) = as_count(next, n_records) else {
            return format(format!(
                "summary record {record}: invalid NEXT pointer {next} (file has {n_records} records)"
            ));
        };
        let Some(nsum) = as_count(nsum, MAX_SUMMARIES_PER_RECORD) else {
            return format(format!("summary record {record}: invalid summary count NSUM = {nsum}"));
        };
        for i in 0..nsum {
            let off = base + 24 + 40 * i;
            let (Some(start_et), Some(end_et)) = (le_f64(bytes, off), le_f64(bytes, off + 8)) else {
                return format(format!("summary record {record} is truncated"));
            };
            let mut ints = [0i32; 6];
            for (j, v) in ints.iter_mut().enumerate() {
                match le_i32(bytes, off + 16 + 4 * j) {
                    Some(x) => *v = x,
                    None => return format(format!("summary record {record} is truncated")),
                }
            }
            // Names live in the following record; a missing name record is tolerated.
            let name = bytes_at(bytes, base + RECORD_BYTES + 40 * i, 40)
                .map(|raw| printable(raw).trim_end_matches(['.', ' ']).to_string())
                .unwrap_or_default();
            summaries.push(Summary {
                name,
                start_et,
                end_et,
                target: ints[0],
                center: ints[1],
                frame: ints[2],
                data_type: ints[3],
                start_word: ints[4],
                end_word: ints[5],
            });
        }
        record = next;
    }
    Ok(summaries)
}

/// A validated type-2 segment. After [`Type2Segment::copy_into`] its records live in the owner's
/// coefficient buffer as `[MID, RADIUS, x_0, y_0, z_0, x_1, y_1, z_1, ...]` (k-major, unlike the
/// file), padded with zero coefficients to a common count per axis, so that the segments of
/// different bodies can be evaluated in one interleaved loop without bounds checks per axis.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Type2Segment {
    pub start_et: f64,
    pub end_et: f64,
    init: f64,
    intlen: f64,
    n_records: usize,
    /// Coefficients per axis in the file.
    pub ncoef: usize,
    /// Record length in the file (2 + 3 ncoef).
    rsize: usize,
    /// First data word (1-based) in the file.
    first_word: usize,
    /// Coefficients per axis in the buffer (>= ncoef).
    stride_ncoef: usize,
    /// Index of the segment's first record (its MID word) in the coefficient buffer.
    offset: usize,
}

/// One record located for an epoch: coefficients (`3 n` values, k-major: `x_0, y_0, z_0, x_1, ...`)
/// and the argument `s`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Record<'a> {
    pub coef: &'a [f64],
    pub s: f64,
    pub radius: f64,
}

impl Type2Segment {
    /// Validate the segment described by `s` (type, frame, addresses, directory).
    pub(crate) fn parse(bytes: &[u8], s: &Summary) -> Result<Self, EphemerisError> {
        let what = describe(s);
        if s.data_type != 2 {
            return format(format!(
                "{what} is of SPK data type {}; only type 2 (Chebyshev position) is supported",
                s.data_type
            ));
        }
        if s.frame != 1 {
            return format(format!("{what} uses reference frame {}; only frame 1 (J2000) is supported", s.frame));
        }
        if !(s.start_et.is_finite() && s.end_et.is_finite() && s.start_et <= s.end_et) {
            return format(format!("{what}: invalid time interval [{}, {}]", s.start_et, s.end_et));
        }
        let n_words = bytes.len() / 8;
        if s.start_word < 1 || s.end_word < s.start_word || s.end_word as usize > n_words {
            return format(format!(
                "{what}: data address range lies outside the file ({n_words} words; truncated or corrupt file)"
            ));
        }
        let (first, last) = (s.start_word as usize, s.end_word as usize);
        let len = last - first + 1;
        if len < 4 + 5 {
            return format(format!("{what}: too short ({len} words) for a type-2 segment"));
        }
        let dir = |k: usize| word_f64(bytes, last - 3 + k).unwrap_or(f64::NAN);
        let (init, intlen, rsize_f, n_f) = (dir(0), dir(1), dir(2), dir(3));
        let rsize = as_count(rsize_f, 2 + 3 * MAX_COEFFS).filter(|&r| r >= 5 && (r - 2) % 3 == 0);
        let n_records = as_count(n_f, len).filter(|&n| n >= 1);
        let (Some(rsize), Some(n_records)) = (rsize, n_records) else {
            return format(format!("{what}: invalid type-2 directory RSIZE = {rsize_f}, N = {n_f}"));
        };
        if !(init.is_finite() && intlen.is_finite() && intlen > 0.0) {
            return format(format!("{what}: invalid type-2 directory INIT = {init}, INTLEN = {intlen}"));
        }
        if n_records.checked_mul(rsize).and_then(|w| w.checked_add(4)) != Some(len) {
            return format(format!(
                "{what}: {n_records} records of {rsize} words plus a 4-word directory do not fill its {len} words"
            ));
        }
        // The summary interval must lie inside the records (1 s slack for rounding in writers).
        let rec_end = init + intlen * n_records as f64;
        if s.start_et < init - 1.0 || s.end_et > rec_end + 1.0 {
            return format(format!(
                "{what}: interval [{}, {}] exceeds the records' span [{init}, {rec_end}]",
                s.start_et, s.end_et
            ));
        }
        let ncoef = (rsize - 2) / 3;
        Ok(Type2Segment {
            start_et: s.start_et,
            end_et: s.end_et,
            init,
            intlen,
            n_records,
            ncoef,
            rsize,
            first_word: first,
            stride_ncoef: ncoef,
            offset: 0,
        })
    }

    /// Append the records to `coeffs`, each axis padded with zeros to `ncoef_pad` (>= `ncoef`)
    /// coefficients; check that every value is finite and every RADIUS positive.
    pub(crate) fn copy_into(
        &mut self,
        bytes: &[u8],
        s: &Summary,
        ncoef_pad: usize,
        coeffs: &mut Vec<f64>,
    ) -> Result<(), EphemerisError> {
        let n = self.ncoef;
        let pad = ncoef_pad.max(n);
        let data = bytes_at(bytes, (self.first_word - 1) * 8, self.n_records * self.rsize * 8)
            .ok_or_else(|| EphemerisError::Format(format!("{}: data beyond end of file", describe(s))))?;
        let offset = coeffs.len();
        coeffs.reserve(self.n_records * (2 + 3 * pad));
        let word = |rec: &[u8], w: usize| le_f64(rec, 8 * w).unwrap_or(f64::NAN);
        for (r, rec) in data.chunks_exact(self.rsize * 8).enumerate() {
            let (mid, radius) = (word(rec, 0), word(rec, 1));
            let mut ok = mid.is_finite() && radius.is_finite() && radius > 0.0;
            coeffs.push(mid);
            coeffs.push(radius);
            // File order is axis-major (X_0..X_{n-1}, Y_.., Z_..); store k-major [x_k, y_k, z_k].
            for k in 0..pad {
                for axis in 0..3 {
                    let v = if k < n { word(rec, 2 + axis * n + k) } else { 0.0 };
                    ok &= v.is_finite();
                    coeffs.push(v);
                }
            }
            if !ok {
                coeffs.truncate(offset);
                return format(format!(
                    "{}: record {} holds a non-finite value or a non-positive RADIUS",
                    describe(s),
                    r + 1
                ));
            }
        }
        self.stride_ncoef = pad;
        self.offset = offset;
        Ok(())
    }

    /// The record covering `et` (clamped to the first/last record), and the Chebyshev argument.
    #[inline(always)]
    pub(crate) fn record<'a>(&self, coeffs: &'a [f64], et: f64) -> Option<Record<'a>> {
        // floor((et - INIT) / INTLEN), clamped to [0, N - 1]. `as usize` truncates towards zero and
        // saturates (negative and NaN -> 0, huge -> usize::MAX), which is the same as floor followed
        // by the clamp, and avoids a libm `floor` call on targets without SSE4.1.
        let idx = (((et - self.init) / self.intlen) as usize).min(self.n_records - 1);
        let len = 2 + 3 * self.stride_ncoef;
        let start = self.offset + idx * len;
        let rec = coeffs.get(start..start + len)?;
        let radius = rec[1];
        Some(Record { coef: &rec[2..], s: (et - rec[0]) / radius, radius })
    }

    /// Coefficients per axis of the records in the buffer.
    #[inline(always)]
    pub(crate) fn stride_ncoef(&self) -> usize {
        self.stride_ncoef
    }
}

fn describe(s: &Summary) -> String {
    format!("segment \"{}\" (target {}, centre {}, words {}..{})", s.name, s.target, s.center, s.start_word, s.end_word)
}

/// `Σ_k c_k T_k(s)` for `P` records at once, each with its own argument `s[p]` and 3 axes, the
/// coefficients of record `p` stored k-major in `c[p]` (`x_0, y_0, z_0, x_1, ...`); `n` terms (at
/// most `c[p].len() / 3` are used). Clenshaw recurrence `b_k = c_k + 2 s b_{k+1} - b_{k+2}`, result
/// `c_0 + s b_1 - b_2`.
///
/// All `3 P` recurrences run in one loop so that their chains of dependent multiply-adds overlap in
/// the pipeline instead of running one after the other.
#[inline(always)]
pub(crate) fn clenshaw<const P: usize>(c: [&[f64]; P], s: [f64; P], n: usize) -> [[f64; 3]; P] {
    let n = c.iter().fold(n, |m, x| m.min(x.len() / 3));
    let mut out = [[0.0f64; 3]; P];
    if n == 0 {
        return out;
    }
    let mut cc: [&[f64]; P] = [&[]; P];
    let mut s2 = [0.0f64; P];
    for p in 0..P {
        cc[p] = &c[p][..3 * n];
        s2[p] = 2.0 * s[p];
    }
    let (mut b1, mut b2) = ([[0.0f64; 3]; P], [[0.0f64; 3]; P]);
    for k in (1..n).rev() {
        for p in 0..P {
            let ck = &cc[p][3 * k..3 * k + 3];
            for a in 0..3 {
                // (c_k - b_{k+2}) does not depend on the previous step: the loop-carried chain is
                // one multiply and one add.
                let b0 = (ck[a] - b2[p][a]) + s2[p] * b1[p][a];
                b2[p][a] = b1[p][a];
                b1[p][a] = b0;
            }
        }
    }
    for p in 0..P {
        for a in 0..3 {
            out[p][a] = (cc[p][a] - b2[p][a]) + s[p] * b1[p][a];
        }
    }
    out
}

/// Values and `d/ds` of the series of [`clenshaw`]: the recurrence and its derivative
/// `b'_k = 2 b_{k+1} + 2 s b'_{k+1} - b'_{k+2}`, `f' = b_1 + s b'_1 - b'_2`.
#[inline(always)]
#[allow(clippy::type_complexity)]
pub(crate) fn clenshaw_with_derivative<const P: usize>(
    c: [&[f64]; P],
    s: [f64; P],
    n: usize,
) -> ([[f64; 3]; P], [[f64; 3]; P]) {
    let n = c.iter().fold(n, |m, x| m.min(x.len() / 3));
    let (mut p_out, mut d_out) = ([[0.0f64; 3]; P], [[0.0f64; 3]; P]);
    if n == 0 {
        return (p_out, d_out);
    }
    let mut cc: [&[f64]; P] = [&[]; P];
    let mut s2 = [0.0f64; P];
    for p in 0..P {
        cc[p] = &c[p][..3 * n];
        s2[p] = 2.0 * s[p];
    }
    let (mut b1, mut b2) = ([[0.0f64; 3]; P], [[0.0f64; 3]; P]);
    let (mut d1, mut d2) = ([[0.0f64; 3]; P], [[0.0f64; 3]; P]);
    for k in (1..n).rev() {
        for p in 0..P {
            let ck = &cc[p][3 * k..3 * k + 3];
            for a in 0..3 {
                let b0 = (ck[a] - b2[p][a]) + s2[p] * b1[p][a];
                let d0 = (2.0 * b1[p][a] - d2[p][a]) + s2[p] * d1[p][a];
                b2[p][a] = b1[p][a];
                b1[p][a] = b0;
                d2[p][a] = d1[p][a];
                d1[p][a] = d0;
            }
        }
    }
    for p in 0..P {
        for a in 0..3 {
            p_out[p][a] = (cc[p][a] - b2[p][a]) + s[p] * b1[p][a];
            d_out[p][a] = (b1[p][a] - d2[p][a]) + s[p] * d1[p][a];
        }
    }
    (p_out, d_out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// T_k(s) and T_k'(s) straight from the trigonometric definition (|s| < 1).
    fn cheb_direct(c: &[f64], s: f64) -> (f64, f64) {
        let th = s.acos();
        let mut p = 0.0;
        let mut d = 0.0;
        for (k, &ck) in c.iter().enumerate() {
            let kf = k as f64;
            p += ck * (kf * th).cos();
            // d/ds cos(k θ) = k sin(k θ) / sin θ
            d += ck * kf * (kf * th).sin() / th.sin();
        }
        (p, d)
    }

    #[test]
    fn record_lookup_at_boundaries() {
        let bytes = std::fs::read(crate::ephemeris::bundled_path()).unwrap();
        let sums = read_summaries(&bytes).unwrap();
        let moon = sums.iter().find(|s| (s.target, s.center) == (301, 3)).unwrap();
        assert_eq!(moon.name, "DE-0421LE-0421");
        let mut coeffs = vec![7.0];
        let mut seg = Type2Segment::parse(&bytes, moon).unwrap();
        assert_eq!((seg.intlen, seg.ncoef, seg.rsize), (345_600.0, 13, 41));
        seg.copy_into(&bytes, moon, 15, &mut coeffs).unwrap();
        assert_eq!(coeffs.len(), 1 + seg.n_records * 47);
        assert_eq!(seg.stride_ncoef(), 15);
        // k-major storage: [x_0, y_0, z_0, x_1, ...], with padding k = 13, 14 zero.
        let rec = seg.record(&coeffs, seg.init + 1.0).unwrap();
        assert_eq!(rec.coef.len(), 45);
        assert!(rec.coef[36..39].iter().all(|&v| v != 0.0));
        assert!(rec.coef[39..].iter().all(|&v| v == 0.0));
        let first_y = le_f64(&bytes, (moon.start_word as usize - 1 + 2 + 13) * 8).unwrap();
        assert_eq!(rec.coef[1], first_y);
        for k in 1..seg.n_records {
            let tb = seg.init + k as f64 * seg.intlen;
            let below = f64::from_bits(tb.to_bits() - 1);
            let right = seg.record(&coeffs, tb).unwrap();
            let (s_right, r) = (right.s, right.radius);
            let s_left = seg.record(&coeffs, below).unwrap().s;
            assert_eq!((s_right, r), (-1.0, 172_800.0), "boundary {k}");
            assert!(s_left > 1.0 - 1e-11 && s_left < 1.0, "boundary {k}: {s_left}");
        }
        // Clamped at both ends.
        let s0 = seg.record(&coeffs, seg.init - 10.0).unwrap().s;
        let end = seg.init + seg.n_records as f64 * seg.intlen;
        let s1 = seg.record(&coeffs, end).unwrap().s;
        assert!(s0 < -1.0 && s1 == 1.0);
    }

    /// Interleave three axis-major coefficient lists into the k-major layout.
    fn kmajor(x: &[f64], y: &[f64], z: &[f64]) -> Vec<f64> {
        (0..x.len()).flat_map(|k| [x[k], y[k], z[k]]).collect()
    }

    #[test]
    fn clenshaw_matches_trigonometric_definition() {
        let c: Vec<f64> = (0..13).map(|k| ((k * 7 + 3) % 11) as f64 - 5.0 + 0.1 * k as f64).collect();
        let cy: Vec<f64> = c.iter().map(|v| -2.0 * v).collect();
        let cz: Vec<f64> = c.iter().rev().copied().collect();
        let km = kmajor(&c, &cy, &cz);
        for i in 0..=40 {
            let s = -0.975 + 1.95 * i as f64 / 40.0;
            let [p] = clenshaw([&km[..]], [s], 13);
            let ([p2], [d2]) = clenshaw_with_derivative([&km[..]], [s], 13);
            for (a, coef) in [&c, &cy, &cz].into_iter().enumerate() {
                let (pe, de) = cheb_direct(coef, s);
                assert!((p[a] - pe).abs() < 1e-12, "p {s} {a}: {} vs {pe}", p[a]);
                assert_eq!(p[a], p2[a]);
                assert!((d2[a] - de).abs() < 1e-10 * (1.0 + de.abs()), "d {s} {a}: {} vs {de}", d2[a]);
            }
            // Several records with their own arguments, one zero-padded, give the same values.
            let padded: Vec<f64> = km.iter().copied().chain([0.0; 6]).collect();
            let q = clenshaw([&padded[..], &km[..], &padded[..]], [0.3, s, s], 15);
            assert_eq!(q[1], p);
            assert_eq!(q[2], p);
            assert_eq!(q[0], clenshaw([&km[..]], [0.3], 13)[0]);
        }
        // End points: T_k(1) = 1, T_k'(1) = k^2; T_k(-1) = (-1)^k, T_k'(-1) = (-1)^(k+1) k^2.
        let ones = [1.0; 15];
        let ([p], [d]) = clenshaw_with_derivative([&ones[..]], [1.0], 5);
        assert_eq!(p, [5.0; 3]);
        assert_eq!(d[0], (0..5).map(|k| (k * k) as f64).sum::<f64>());
        let ([p], [d]) = clenshaw_with_derivative([&ones[..]], [-1.0], 5);
        assert_eq!(p[0], 1.0);
        assert_eq!(d[0], 1.0 - 4.0 + 9.0 - 16.0);
        // Degenerate lengths: a single term, a too-short record, none.
        assert_eq!(clenshaw([&[2.5, 1.0, 0.0][..]], [0.3], 1), [[2.5, 1.0, 0.0]]);
        assert_eq!(clenshaw([&[2.5, 1.0, 0.0, 9.0][..]], [0.3], 2), [[2.5, 1.0, 0.0]]);
        assert_eq!(clenshaw([&[1.0, 2.0][..]], [0.5], 3), [[0.0; 3]]);
    }
}
