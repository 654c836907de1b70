//! The stereo-rig and marker parameters that StereoCamera and VisionNavigation both declare (same names, defaults
//! and checks), so the camera and the filter are configured from one description of the geometry of
//! [`cislunar_vision`] (paper eqs. 26–30, §5.2.3–5.2.4).

use cislunar_vision::{parse_markers, random_markers, StereoRig, MAX_MARKERS, PAPER_BOX};
use fmi2::{Bool, FmuError, Int, Real, Str, TableBuilder, Values};
use nalgebra::{Quaternion, UnitQuaternion, Vector3};

/// Value references of the rig and marker parameters.
#[derive(Debug, Clone)]
pub struct RigVars {
    focal_length: Real,
    pixel_pitch: Real,
    image_size: [Int; 2],
    principal_point: [Real; 2],
    baseline: Real,
    mount_q: [Real; 4],
    mount_r: [Real; 3],
    fov_limit: Bool,
    count: Int,
    seed: Int,
    file: Str,
    lo: [Real; 3],
    hi: [Real; 3],
    /// `marker[i].P[1..3]`: the marker set in use (calculated parameters).
    pub marker_p: Vec<[Real; 3]>,
}

fn err(msg: String) -> FmuError {
    FmuError::Error(msg)
}

/// Declares the parameters (paper §5.2.3: f = 30 mm, 2048 × 2048; pitch 5.5 µm, b = 1 m: docs/constants.md §Camera).
pub fn declare(t: &mut TableBuilder) -> RigVars {
    let focal_length = t.param_real("focal_length", 0.03, Some("m"), "focal length f of both cameras (paper 5.2.3)");
    let pixel_pitch = t.param_real("pixel_pitch", 5.5e-6, Some("m"), "pixel pitch; f_px = focal_length / pixel_pitch");
    let image_size = [
        t.param_integer("image.width", 2048, "image width, pixels"),
        t.param_integer("image.height", 2048, "image height, pixels"),
    ];
    let principal_point = t.param_reals(
        "principal_point",
        [1024.0, 1024.0],
        Some("px"),
        "principal point (u, v), pixels from the image corner",
    );
    let baseline = t.param_real(
        "baseline",
        1.0,
        Some("m"),
        "stereo baseline b: right camera centre at -b along the left camera x axis (eq. 28)",
    );
    let mount_q =
        t.param_reals("mount.q", [0.0, 0.0, 0.0, 1.0], None, "left camera to chaser body rotation q_CK, scalar last");
    let mount_r = t.param_reals("mount.r", [0.0; 3], Some("m"), "left camera centre of projection in chaser body axes");
    let fov_limit = t.param_boolean("fov_limit", true, "markers projecting outside either image are invalid");
    let count = t.param_integer("markers.count", 25, "number of target markers (<= 64 slots)");
    let seed = t.param_integer("markers.seed", 1, "seed of the uniform marker draw (ChaCha8)");
    let file =
        t.param_string("markers.file", "", "marker file (x y z per line, m, target body axes); empty = random draw");
    let lo = t.param_reals("markers.lo", PAPER_BOX.0, Some("m"), "lower corner of the marker box (paper 5.2.4)");
    let hi = t.param_reals("markers.hi", PAPER_BOX.1, Some("m"), "upper corner of the marker box (paper 5.2.4)");
    let marker_p = (1..=MAX_MARKERS)
        .map(|i| {
            std::array::from_fn(|k| {
                t.calculated_param_real(
                    &format!("marker[{i}].P[{}]", k + 1),
                    Some("m"),
                    "marker position in target body axes (NaN for an unused slot)",
                )
            })
        })
        .collect();
    RigVars {
        focal_length,
        pixel_pitch,
        image_size,
        principal_point,
        baseline,
        mount_q,
        mount_r,
        fov_limit,
        count,
        seed,
        file,
        lo,
        hi,
        marker_p,
    }
}

fn positive(v: &Values, vr: Real, name: &str) -> Result<f64, FmuError> {
    let x = v.real(vr);
    if !(x > 0.0 && x.is_finite()) {
        return Err(err(format!("{name} = {x}: must be finite and > 0")));
    }
    Ok(x)
}

/// A unit quaternion from a scalar-last parameter, with an error naming it if its norm is not usable.
pub fn unit_quaternion(c: [f64; 4], name: &str) -> Result<UnitQuaternion<f64>, String> {
    let q = Quaternion::new(c[3], c[0], c[1], c[2]);
    let n = q.norm();
    if !(n > 1e-9 && n.is_finite()) {
        return Err(format!("{name} = {c:?}: quaternion norm must be finite and > 0"));
    }
    Ok(UnitQuaternion::from_quaternion(q))
}

impl RigVars {
    /// The rig, validated.
    pub fn rig(&self, v: &Values) -> Result<StereoRig, FmuError> {
        let f = positive(v, self.focal_length, "focal_length")?;
        let pitch = positive(v, self.pixel_pitch, "pixel_pitch")?;
        let b = positive(v, self.baseline, "baseline")?;
        let mut size = [0.0; 2];
        for (k, name) in ["image.width", "image.height"].iter().enumerate() {
            let n = v.integer(self.image_size[k]);
            if n <= 0 {
                return Err(err(format!("{name} = {n}: must be > 0")));
            }
            size[k] = n as f64;
        }
        let c = v.reals(&self.principal_point);
        if !c.iter().all(|x| x.is_finite()) {
            return Err(err(format!("principal_point = {c:?}: must be finite")));
        }
        let mount_q = unit_quaternion(v.reals(&self.mount_q), "mount.q").map_err(err)?;
        let mount_r = Vector3::from(v.reals(&self.mount_r));
        if !mount_r.iter().all(|x| x.is_finite()) {
            return Err(err(format!("mount.r = {mount_r:?}: must be finite")));
        }
        Ok(StereoRig { f_px: f / pitch, c, size, baseline: b, mount_q, mount_r, fov_limit: v.boolean(self.fov_limit) })
    }

    /// The marker set: read from `markers.file` if set (its count must equal `markers.count`), else drawn.
    pub fn markers(&self, v: &Values) -> Result<Vec<Vector3<f64>>, FmuError> {
        let n = v.integer(self.count);
        if n < 1 || n as usize > MAX_MARKERS {
            return Err(err(format!("markers.count = {n}: must be in 1..={MAX_MARKERS} (the number of marker slots)")));
        }
        let file = v.string(self.file);
        if !file.is_empty() {
            let text = cislunar::regular_file::read_to_string(std::path::Path::new(file))
                .map_err(|e| err(format!("markers.file '{file}': cannot be read: {e}")))?;
            let m = parse_markers(&text).map_err(|e| err(format!("markers.file '{file}': {e}")))?;
            if m.len() != n as usize {
                return Err(err(format!("markers.file '{file}' holds {} markers but markers.count = {n}: they must agree (at most {MAX_MARKERS})", m.len())));
            }
            return Ok(m);
        }
        let seed = v.integer(self.seed);
        if seed < 0 {
            return Err(err(format!("markers.seed = {seed}: must be >= 0")));
        }
        let (lo, hi) = (v.reals(&self.lo), v.reals(&self.hi));
        if let Some(k) = (0..3).find(|&k| !(lo[k].is_finite() && hi[k].is_finite() && lo[k] <= hi[k])) {
            return Err(err(format!(
                "markers.lo[{0}] = {1}, markers.hi[{0}] = {2}: need finite lo <= hi",
                k + 1,
                lo[k],
                hi[k]
            )));
        }
        Ok(random_markers(n as usize, seed as u64, lo, hi))
    }

    /// The marker parameters as set, for messages: `markers.count = 25, markers.seed = 1, markers.lo = [..],
    /// markers.hi = [..]`, or `markers.count = 25, markers.file = 'm.txt'` when a file is given.
    pub fn describe_markers(&self, v: &Values) -> String {
        let (n, file) = (v.integer(self.count), v.string(self.file));
        if file.is_empty() {
            format!(
                "markers.count = {n}, markers.seed = {}, markers.lo = {:?}, markers.hi = {:?}, markers.file = ''",
                v.integer(self.seed),
                v.reals(&self.lo),
                v.reals(&self.hi)
            )
        } else {
            format!("markers.count = {n}, markers.file = '{file}'")
        }
    }

    /// Writes `marker[i].P` (NaN for unused slots).
    pub fn write_markers(&self, v: &mut Values, markers: &[Vector3<f64>]) {
        for (i, vrs) in self.marker_p.iter().enumerate() {
            v.set_reals(vrs, markers.get(i).map_or([f64::NAN; 3], |p| (*p).into()));
        }
    }
}
