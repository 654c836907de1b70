//! The stereo pinhole camera of paper §4.1.2 (eqs. 26–30) and the target marker sets of §5.2.4, shared by the
//! StereoCamera FMU (measurement generation) and the VisionNavigation FMU (measurement model), so the two use
//! one definition of the geometry.
//!
//! Frames: T target body, C chaser body, K left camera (origin at the left camera's centre of projection,
//! +z boresight, +x towards increasing u, +y towards increasing v). The right camera sits at `−b x̂_K`, so a point
//! at `ρ_K = (x, y, z)` has `x + b` in right-camera axes (eq. 28). Pixel coordinates have their origin at the image
//! corner: `u = c_u + f_px x/z`, `v = c_v + f_px y/z` with `f_px = f / pitch` (eqs. 26–29 scaled to pixels).
//! Feature vector (docs/conventions.md §Feature vector): `ρ_C = R_TC P − ᶜAᴵ x`, x = r_C − r_T in inertial axes.

use nalgebra::{Matrix3, SMatrix, UnitQuaternion, Vector3};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// The four pixel coordinates of one marker measurement, in [`Pixels`] order: the variable names `meas[i].uL`, …
/// of the camera's outputs and the navigation's inputs.
pub const PIXEL_NAMES: [&str; 4] = ["uL", "vL", "uR", "vR"];

/// Largest number of marker slots of the two FMUs.
pub const MAX_MARKERS: usize = 64;

/// Paper §5.2.4 box: b_x = [−1.2, 1.2], b_y = [−2, 2], b_z = [−1.2, 1.2] m.
pub const PAPER_BOX: ([f64; 3], [f64; 3]) = ([-1.2, -2.0, -1.2], [1.2, 2.0, 1.2]);

/// `count` target-fixed markers drawn uniformly in the box `[lo, hi]` from one ChaCha8 stream of `seed`
/// (x, y, z per marker, in that order).
pub fn random_markers(count: usize, seed: u64, lo: [f64; 3], hi: [f64; 3]) -> Vec<Vector3<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..count).map(|_| Vector3::from_fn(|k, _| lo[k] + (hi[k] - lo[k]) * rng.random::<f64>())).collect()
}

/// The marker-map fingerprint: FNV-1a (32 bit) over the little-endian bytes of the `f64` bits of every
/// coordinate, x y z per marker, markers in order; 0 is mapped to 1, so that 0 can mean "no fingerprint" (an
/// unconnected input). StereoCamera outputs it as `markers.checksum`, VisionNavigation compares it with the
/// fingerprint of its own map (docs/fmi.md §Marker map agreement). As an FMI Integer it is the same 32 bits read
/// as `i32`.
pub fn marker_checksum(markers: &[Vector3<f64>]) -> i32 {
    const OFFSET: u32 = 0x811c_9dc5;
    const PRIME: u32 = 0x0100_0193;
    let mut h = OFFSET;
    for b in markers.iter().flat_map(|p| p.iter().flat_map(|c| c.to_bits().to_le_bytes())) {
        h ^= u32::from(b);
        h = h.wrapping_mul(PRIME);
    }
    (if h == 0 { 1 } else { h }) as i32
}

/// Parses a marker file: one marker per line, three numbers `x y z` in metres (target body axes), separated by
/// blanks or commas; `#` starts a comment; blank lines are skipped. Errors name the line.
pub fn parse_markers(text: &str) -> Result<Vec<Vector3<f64>>, String> {
    let mut out = Vec::new();
    for (n, raw) in text.lines().enumerate() {
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let fields: Vec<&str> = line.split(|c: char| c == ',' || c.is_whitespace()).filter(|s| !s.is_empty()).collect();
        if fields.len() != 3 {
            return Err(format!(
                "line {}: expected 3 numbers (x y z in m), found {} fields in '{raw}'",
                n + 1,
                fields.len()
            ));
        }
        let mut p = [0.0; 3];
        for (k, f) in fields.iter().enumerate() {
            p[k] = f.parse::<f64>().map_err(|_| format!("line {}: '{f}' is not a number", n + 1))?;
            if !p[k].is_finite() {
                return Err(format!("line {}: '{f}' is not finite", n + 1));
            }
        }
        out.push(Vector3::from(p));
    }
    if out.is_empty() {
        return Err("no marker in the file".to_string());
    }
    Ok(out)
}

/// Stereo rig: intrinsics (shared by both cameras) and the left camera's mounting on the chaser body.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct StereoRig {
    /// Focal length in pixels, f / pitch.
    pub f_px: f64,
    /// Principal point (pixels).
    pub c: [f64; 2],
    /// Image size (pixels): valid coordinates are `0 ≤ u ≤ width`, `0 ≤ v ≤ height`.
    pub size: [f64; 2],
    /// Baseline b (m): right camera centre at `−b x̂_K`.
    pub baseline: f64,
    /// Camera → chaser-body rotation (v_C = mount_q v_K).
    pub mount_q: UnitQuaternion<f64>,
    /// Left camera centre in chaser-body axes (m).
    pub mount_r: Vector3<f64>,
    /// Reject projections that fall outside either image.
    pub fov_limit: bool,
}

/// One stereo measurement `z_i = [u_L, v_L, u_R, v_R]` (eq. 30), pixels.
pub type Pixels = [f64; 4];

impl StereoRig {
    /// Feature position in chaser-body axes, `ρ_C = R_TC P − ᶜAᴵ x`.
    pub fn rho_body(r_tc: &Matrix3<f64>, a_ci: &Matrix3<f64>, x: &Vector3<f64>, p: &Vector3<f64>) -> Vector3<f64> {
        r_tc * p - a_ci * x
    }

    /// Chaser-body point → left-camera axes.
    pub fn to_camera(&self, rho_c: &Vector3<f64>) -> Vector3<f64> {
        self.mount_q.inverse_transform_vector(&(rho_c - self.mount_r))
    }

    /// Ideal projection of a camera-frame point (eqs. 26–29) in pixels; no visibility check.
    pub fn pixels(&self, k: &Vector3<f64>) -> Pixels {
        let (x, y, z) = (k[0], k[1], k[2]);
        let f = self.f_px;
        [self.c[0] + f * x / z, self.c[1] + f * y / z, self.c[0] + f * (x + self.baseline) / z, self.c[1] + f * y / z]
    }

    /// The inverse of [`Self::pixels`] and of the mounting: the chaser-body point ρ_C seen at `z`. Depth from the
    /// disparity, z = f b / (u_R − u_L) (eqs. 26–29: u_R − u_L = f b / z), then x = (u_L − c_u) z / f and
    /// y = (v̄ − c_v) z / f with v̄ the mean of v_L and v_R (equal without noise). `None` unless the disparity is
    /// positive and finite (a point in front of the rig).
    pub fn triangulate(&self, z: &Pixels) -> Option<Vector3<f64>> {
        let disparity = z[2] - z[0];
        let depth = self.f_px * self.baseline / disparity;
        if !(disparity > 0.0 && depth.is_finite() && z.iter().all(|c| c.is_finite())) {
            return None;
        }
        let v = 0.5 * (z[1] + z[3]);
        let k = Vector3::new((z[0] - self.c[0]) * depth / self.f_px, (v - self.c[1]) * depth / self.f_px, depth);
        Some(self.mount_r + self.mount_q * k)
    }

    /// Is a camera-frame point visible: in front of both cameras (z > 0) and, with `fov_limit`, inside both images?
    pub fn visible(&self, k: &Vector3<f64>, z: &Pixels) -> bool {
        if !(k[2] > 0.0) {
            return false;
        }
        if !self.fov_limit {
            return true;
        }
        let inside = |u: f64, v: f64| (0.0..=self.size[0]).contains(&u) && (0.0..=self.size[1]).contains(&v);
        inside(z[0], z[1]) && inside(z[2], z[3])
    }

    /// The measurement of a chaser-body point: `Some(pixels)` if visible, else `None`.
    pub fn measure(&self, rho_c: &Vector3<f64>) -> Option<Pixels> {
        let k = self.to_camera(rho_c);
        let z = self.pixels(&k);
        self.visible(&k, &z).then_some(z)
    }

    /// ∂z/∂ρ_C (4×3, pixels per metre) at a chaser-body point: the pinhole derivative in camera axes times the
    /// body → camera rotation.
    pub fn d_pixels_d_rho(&self, rho_c: &Vector3<f64>) -> SMatrix<f64, 4, 3> {
        let k = self.to_camera(rho_c);
        let (x, y, z) = (k[0], k[1], k[2]);
        let f = self.f_px / z;
        let xr = x + self.baseline;
        #[rustfmt::skip]
        let dk = SMatrix::<f64, 4, 3>::new(
            f, 0.0, -f * x / z,
            0.0, f, -f * y / z,
            f, 0.0, -f * xr / z,
            0.0, f, -f * y / z,
        );
        dk * self.mount_q.inverse().to_rotation_matrix().into_inner()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rig() -> StereoRig {
        StereoRig {
            f_px: 0.03 / 5.5e-6,
            c: [1024.0, 1024.0],
            size: [2048.0, 2048.0],
            baseline: 1.0,
            mount_q: UnitQuaternion::from_euler_angles(0.05, -0.02, 0.3),
            mount_r: Vector3::new(0.1, -0.2, 0.3),
            fov_limit: true,
        }
    }

    #[test]
    fn markers_are_reproducible_and_inside_the_paper_box() {
        let (lo, hi) = PAPER_BOX;
        let a = random_markers(64, 7, lo, hi);
        assert_eq!(a, random_markers(64, 7, lo, hi));
        assert_ne!(a, random_markers(64, 8, lo, hi));
        // The first 25 of 64 are the 25 of a 25-marker set: sweep points share markers.
        assert_eq!(a[..25], random_markers(25, 7, lo, hi)[..]);
        for p in &a {
            for k in 0..3 {
                assert!(p[k] >= lo[k] && p[k] < hi[k], "{p:?}");
            }
        }
        // Uniform: the sample mean of 64 draws on b_y = [-2, 2] lies within 4 standard errors of 0.
        let mean_y = a.iter().map(|p| p[1]).sum::<f64>() / 64.0;
        assert!(mean_y.abs() < 4.0 * (16.0f64 / 12.0 / 64.0).sqrt(), "{mean_y}");
    }

    #[test]
    fn marker_checksum_is_fnv1a_of_the_coordinates_and_tells_maps_apart() {
        // FNV-1a 32 of no bytes is the offset basis; of the 24 bytes of one marker at the origin (all zero bits):
        assert_eq!(marker_checksum(&[]) as u32, 0x811c_9dc5);
        let mut h: u32 = 0x811c_9dc5;
        for _ in 0..24 {
            h = h.wrapping_mul(0x0100_0193);
        }
        assert_eq!(marker_checksum(&[Vector3::zeros()]) as u32, h);
        let (lo, hi) = PAPER_BOX;
        let a = random_markers(25, 1, lo, hi);
        assert_eq!(marker_checksum(&a), marker_checksum(&random_markers(25, 1, lo, hi)));
        assert_ne!(marker_checksum(&a), marker_checksum(&random_markers(25, 2, lo, hi)), "seed");
        assert_ne!(marker_checksum(&a), marker_checksum(&random_markers(24, 1, lo, hi)), "count");
        assert_ne!(marker_checksum(&a), marker_checksum(&random_markers(25, 1, lo, [1.3, 2.0, 1.2])), "box");
        let mut b = a.clone();
        b.swap(0, 1);
        assert_ne!(marker_checksum(&a), marker_checksum(&b), "order");
        assert_ne!(marker_checksum(&a), 0);
    }

    #[test]
    fn marker_file_parsing() {
        let m = parse_markers("# x y z\n1 2 3\n\n-0.5, 0.25,1e-1  # comment\n").unwrap();
        assert_eq!(m, vec![Vector3::new(1.0, 2.0, 3.0), Vector3::new(-0.5, 0.25, 0.1)]);
        assert!(parse_markers("1 2\n").unwrap_err().contains("line 1"));
        assert!(parse_markers("1 2 3\n1 x 3\n").unwrap_err().contains("line 2"));
        assert!(parse_markers("1 2 nan\n").unwrap_err().contains("not finite"));
        assert!(parse_markers("# nothing\n").is_err());
    }

    #[test]
    fn projection_matches_eqs_26_to_29_with_identity_mounting() {
        let mut r = rig();
        r.mount_q = UnitQuaternion::identity();
        r.mount_r = Vector3::zeros();
        let k = Vector3::new(0.3, -0.4, 20.0);
        let z = r.measure(&k).unwrap();
        let f = r.f_px;
        assert!((z[0] - (1024.0 + f * 0.3 / 20.0)).abs() < 1e-12);
        assert!((z[1] - (1024.0 - f * 0.4 / 20.0)).abs() < 1e-12);
        assert!((z[2] - (1024.0 + f * 1.3 / 20.0)).abs() < 1e-12);
        assert_eq!(z[1], z[3]);
        // Disparity u_R − u_L = f b / z.
        assert!((z[2] - z[0] - f / 20.0).abs() < 1e-9);
        assert!(r.measure(&Vector3::new(0.0, 0.0, -5.0)).is_none(), "behind the camera");
        assert!(r.measure(&Vector3::new(3.0, 0.0, 10.0)).is_none(), "outside the image (21.3 deg FOV)");
        r.fov_limit = false;
        assert!(r.measure(&Vector3::new(3.0, 0.0, 10.0)).is_some());
        assert!(r.measure(&Vector3::new(0.0, 0.0, -5.0)).is_none());
    }

    #[test]
    fn mounting_composes_rotation_and_offset() {
        let r = rig();
        // A point on the boresight, 30 m out, seen from the body frame lands on the left principal point.
        let rho_c = r.mount_r + r.mount_q * Vector3::new(0.0, 0.0, 30.0);
        let z = r.measure(&rho_c).unwrap();
        assert!((z[0] - 1024.0).abs() < 1e-9 && (z[1] - 1024.0).abs() < 1e-9, "{z:?}");
    }

    #[test]
    fn triangulation_inverts_the_projection() {
        let r = rig();
        for rho in [Vector3::new(0.7, -0.9, 25.0), Vector3::new(-1.5, 2.0, 60.0), Vector3::new(0.2, 0.1, 4.0)] {
            let z = r.pixels(&r.to_camera(&rho));
            let back = r.triangulate(&z).unwrap();
            assert!((back - rho).norm() < 1e-12 * rho.norm(), "{rho:?} -> {back:?}");
        }
        // Zero or negative disparity: no point in front of the rig.
        assert!(r.triangulate(&[1000.0, 1000.0, 1000.0, 1000.0]).is_none());
        assert!(r.triangulate(&[1000.0, 1000.0, 990.0, 1000.0]).is_none());
        assert!(r.triangulate(&[1000.0, f64::NAN, 1010.0, 1000.0]).is_none());
    }

    #[test]
    fn pixel_jacobian_matches_central_differences() {
        let r = rig();
        let rho = Vector3::new(0.7, -0.9, 25.0);
        let j = r.d_pixels_d_rho(&rho);
        for c in 0..3 {
            let h = 1e-4;
            let mut p = rho;
            p[c] += h;
            let mut m = rho;
            m[c] -= h;
            let (zp, zm) = (r.pixels(&r.to_camera(&p)), r.pixels(&r.to_camera(&m)));
            for row in 0..4 {
                let fd = (zp[row] - zm[row]) / (2.0 * h);
                assert!((fd - j[(row, c)]).abs() < 1e-6 * (1.0 + fd.abs()), "({row},{c}) {fd} vs {}", j[(row, c)]);
            }
        }
    }
}
