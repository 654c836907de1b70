//! StereoCamera: the sensor of the vision navigation chain (paper §4.1.2, §5.2.3–5.2.4) as an FMI 2.0
//! Co-Simulation model. Truth relative pose in, noisy stereo pixel coordinates of the target markers out.
//! Geometry in [`cislunar_vision`]; interface and sampling rules in this folder's readme.md.

use cislunar_fmu_params::rig::{self, RigVars};
use cislunar_vision::{marker_checksum, StereoRig, MAX_MARKERS, PIXEL_NAMES};
use fmi2::{Bool, Context, FmuError, FmuModel, Int, Real, TableBuilder, ValueRef, Values, Variable};
use nalgebra::{UnitQuaternion, Vector3};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;
use serde::{Deserialize, Serialize};

#[cfg(feature = "export")]
mod fmu;

/// Value references of one marker slot's outputs.
#[derive(Debug, Clone)]
pub struct SlotVars {
    /// uL, vL, uR, vR.
    pub z: [Real; 4],
    pub valid: Bool,
}

/// Pixel outputs of a slot that holds no measurement (marker not valid, or slot unused). It is not a
/// measurement: `meas[i].valid` is false. FMI importers (and this project's layer) reject NaN inputs, so a
/// finite fill is needed to pass the outputs on; −1 lies outside every image.
pub const NO_PIXEL: f64 = -1.0;

#[derive(Debug, Clone)]
struct Layout {
    rig: RigVars,
    sigma_pix: Real,
    noise_seed: Int,
    noise_stream: Int,
    rate: Real,
    rel_x: [Real; 3],
    chaser_q: [Real; 4],
    target_q: [Real; 4],
    meas_t: Real,
    meas_k: Int,
    meas_count: Int,
    slots: Vec<SlotVars>,
    checksum: Int,
    time: Real,
    inputs_at_end: Bool,
}

fn build_table() -> (Layout, Vec<Variable>) {
    let mut t = TableBuilder::new();
    let rig = rig::declare(&mut t);
    let sigma_pix =
        t.param_real("sigma_pix", 1.0, Some("px"), "standard deviation of the Gaussian pixel noise on each coordinate");
    let noise_seed = t.param_integer("noise.seed", 1, "seed of the pixel-noise ChaCha8 generator");
    let noise_stream =
        t.param_integer("noise.stream", 0, "ChaCha8 stream of the pixel noise (one per Monte Carlo run)");
    let rate = t.param_real("rate", 1.0, Some("Hz"), "measurement rate: samples at t = k / rate");
    let rel_x =
        t.input_reals("rel.x", [0.0, 0.0, -50.0], Some("m"), "truth relative position r_C - r_T, inertial axes");
    let chaser_q = t.input_reals("chaser.q", [0.0, 0.0, 0.0, 1.0], None, "truth chaser attitude q_IC, scalar last");
    let target_q = t.input_reals("target.q", [0.0, 0.0, 0.0, 1.0], None, "truth target attitude q_IT, scalar last");
    let meas_t = t.output_real("meas.t", Some("s"), "time tag of the current measurement");
    let meas_k = t.output_integer("meas.k", "sample counter of the current measurement (0 at t = 0)");
    let meas_count = t.output_integer("meas.count", "number of valid markers in the current measurement");
    let slots: Vec<SlotVars> = (1..=MAX_MARKERS)
        .map(|i| SlotVars {
            z: std::array::from_fn(|k| {
                t.output_real(
                    &format!("meas[{i}].{}", PIXEL_NAMES[k]),
                    Some("px"),
                    "stereo pixel coordinate of the marker (-1 when not valid)",
                )
            }),
            valid: t.output_boolean(
                &format!("meas[{i}].valid"),
                "the marker is in front of both cameras and inside both images",
            ),
        })
        .collect();
    let inputs: Vec<ValueRef> = rel_x.iter().chain(&chaser_q).chain(&target_q).map(|h| h.vr()).collect();
    for s in &slots {
        for &o in &s.z {
            t.feedthrough(o, &inputs);
        }
        t.feedthrough(s.valid, &inputs);
    }
    t.feedthrough(meas_count, &inputs);
    let checksum = t.output_integer(
        "markers.checksum",
        "fingerprint of the marker map imaged (FNV-1a 32 of the coordinates; connect to the navigation's markers.checksum)",
    );
    let time = t.time();
    let inputs_at_end = t.param_boolean(
        "sample.inputs_at_end",
        true,
        "true: the inputs of doStep(t, h) hold the truth at t + h (a Gauss-Seidel master stepping the plant before the \
         camera), a sample instant in (t, t + h] is sampled and tagged t + h; false: they hold the truth at t (FMI's \
         convention, Jacobi masters), a sample instant in [t, t + h) is sampled and tagged t (readme: Time tags)",
    );
    (
        Layout {
            rig,
            sigma_pix,
            noise_seed,
            noise_stream,
            rate,
            rel_x,
            chaser_q,
            target_q,
            meas_t,
            meas_k,
            meas_count,
            slots,
            checksum,
            time,
            inputs_at_end,
        },
        t.finish(),
    )
}

fmi2::variable_table!(Layout, build_table);

/// Last sample index k with k / rate <= t (a small tolerance absorbs round-off of accumulated times).
fn sample_index(t: f64, rate: f64) -> i64 {
    ((t * rate) + 1e-9 * (1.0 + t * rate)).floor() as i64
}

/// One stereo measurement of every marker slot.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct Measurement {
    pub t: f64,
    pub k: i64,
    /// Per marker in use: pixels (noisy) or `None` when not visible.
    pub z: Vec<Option<[f64; 4]>>,
}

/// The camera model. Its RNG is part of the (serialised) FMU state, so a restored state replays bit-identically.
#[derive(Clone, Serialize, Deserialize)]
pub struct CameraModel {
    #[serde(skip, default = "layout")]
    layout: Layout,
    rig: Option<StereoRig>,
    markers: Vec<Vector3<f64>>,
    sigma: f64,
    rate: f64,
    /// `sample.inputs_at_end`.
    inputs_at_end: bool,
    rng: ChaCha8Rng,
    last: Option<Measurement>,
    /// [`marker_checksum`] of `markers`.
    checksum: i32,
}

/// Reads a finite real input vector, or a Discard naming the variable.
fn finite_input<const N: usize>(v: &Values, vrs: &[Real; N], name: &str) -> Result<[f64; N], FmuError> {
    let x = v.reals(vrs);
    if let Some(k) = x.iter().position(|c| !c.is_finite()) {
        return Err(FmuError::Discard(format!("input {name}[{}] = {}: must be finite", k + 1, x[k])));
    }
    Ok(x)
}

impl CameraModel {
    /// Ideal (noise-free) measurement of every marker from a truth relative pose.
    pub fn ideal(
        rig: &StereoRig,
        markers: &[Vector3<f64>],
        x: &Vector3<f64>,
        q_c: &UnitQuaternion<f64>,
        q_t: &UnitQuaternion<f64>,
    ) -> Vec<Option<[f64; 4]>> {
        let dq = cislunar::relative::delta_q(q_t, q_c);
        let r_tc = cislunar::relative::target_to_chaser(&dq);
        let a_ci = q_c.inverse().to_rotation_matrix().into_inner();
        markers.iter().map(|p| rig.measure(&StereoRig::rho_body(&r_tc, &a_ci, x, p))).collect()
    }

    fn sample(&mut self, v: &Values, t: f64, k: i64) -> Result<Measurement, FmuError> {
        let l = &self.layout;
        let x = Vector3::from(finite_input(v, &l.rel_x, "rel.x")?);
        let q_c = rig::unit_quaternion(finite_input(v, &l.chaser_q, "chaser.q")?, "input chaser.q")
            .map_err(FmuError::Discard)?;
        let q_t = rig::unit_quaternion(finite_input(v, &l.target_q, "target.q")?, "input target.q")
            .map_err(FmuError::Discard)?;
        let rig = self.rig.as_ref().expect("rig built at initialisation");
        let mut z = Self::ideal(rig, &self.markers, &x, &q_c, &q_t);
        // Four draws per marker in use, visible or not, so the stream does not depend on visibility.
        for zi in z.iter_mut() {
            let n: [f64; 4] = std::array::from_fn(|_| self.rng.sample::<f64, _>(StandardNormal) * self.sigma);
            if let Some(p) = zi {
                for c in 0..4 {
                    p[c] += n[c];
                }
            }
        }
        Ok(Measurement { t, k, z })
    }

    fn write(&self, v: &mut Values) {
        let l = &self.layout;
        let m = self.last.as_ref().expect("a measurement exists after initialisation");
        v.set_real(l.meas_t, m.t);
        v.set_integer(l.meas_k, m.k as i32);
        v.set_integer(l.meas_count, m.z.iter().filter(|z| z.is_some()).count() as i32);
        v.set_integer(l.checksum, self.checksum);
        for (i, s) in l.slots.iter().enumerate() {
            let zi = m.z.get(i).copied().flatten();
            v.set_reals(&s.z, zi.unwrap_or([NO_PIXEL; 4]));
            v.set_boolean(s.valid, zi.is_some());
        }
    }

    /// The latest measurement (for in-process masters and tests).
    pub fn measurement(&self) -> Option<&Measurement> {
        self.last.as_ref()
    }
}

impl FmuModel for CameraModel {
    const MODEL_IDENTIFIER: &'static str = "StereoCamera";
    const MODEL_NAME: &'static str = "StereoCamera";
    const DESCRIPTION: &'static str = "Stereo pinhole camera on the chaser observing target-fixed markers with Gaussian pixel noise, Colagrossi et al. 2021 eqs. 26-30";
    const DEFAULT_EXPERIMENT: (f64, f64, f64) = (0.0, 100.0, 1.0);

    fn variables() -> Vec<Variable> {
        table().1.clone()
    }

    fn new(_resources: Option<std::path::PathBuf>) -> Self {
        Self {
            layout: layout(),
            rig: None,
            markers: Vec::new(),
            sigma: 0.0,
            rate: 1.0,
            inputs_at_end: true,
            rng: ChaCha8Rng::seed_from_u64(0),
            last: None,
            checksum: 0,
        }
    }

    fn initialize(&mut self, v: &mut Values, _ctx: &mut Context) -> Result<(), FmuError> {
        let l = self.layout.clone();
        self.rig = Some(l.rig.rig(v)?);
        self.markers = l.rig.markers(v)?;
        self.checksum = marker_checksum(&self.markers);
        let sigma = v.real(l.sigma_pix);
        if !(sigma >= 0.0 && sigma.is_finite()) {
            return Err(FmuError::Error(format!("sigma_pix = {sigma}: must be finite and >= 0")));
        }
        let rate = v.real(l.rate);
        if !(rate > 0.0 && rate.is_finite()) {
            return Err(FmuError::Error(format!("rate = {rate}: must be finite and > 0")));
        }
        let (seed, stream) = (v.integer(l.noise_seed), v.integer(l.noise_stream));
        if seed < 0 || stream < 0 {
            return Err(FmuError::Error(format!("noise.seed = {seed}, noise.stream = {stream}: must be >= 0")));
        }
        self.sigma = sigma;
        self.rate = rate;
        self.inputs_at_end = v.boolean(l.inputs_at_end);
        self.rng = ChaCha8Rng::seed_from_u64(seed as u64);
        self.rng.set_stream(stream as u64);
        l.rig.write_markers(v, &self.markers);
        // The first sample is taken at the start time (system time, docs/fmi.md §Time axis).
        let t0 = v.real(l.time);
        let m = self.sample(v, t0, sample_index(t0, rate)).map_err(|e| match e {
            FmuError::Discard(m) | FmuError::Error(m) => FmuError::Error(m),
        })?;
        self.last = Some(m);
        self.write(v);
        Ok(())
    }

    fn do_step(&mut self, v: &mut Values, t: f64, h: f64, _ctx: &mut Context) -> Result<(), FmuError> {
        // The instant the inputs hold, and the last sample index at or before it.
        let at = if self.inputs_at_end { t + h } else { t };
        let k1 = sample_index(at, self.rate);
        let k0 = self.last.as_ref().map_or(-1, |m| m.k);
        if k1 > k0 {
            let m = self.sample(v, at, k1)?;
            self.last = Some(m);
        }
        self.write(v);
        Ok(())
    }
}
