//! The camera model through its variable table: projection against an independent composition of absolute
//! attitudes, noise statistics and reproducibility, sampling, state restore, and bad input.

use cislunar_camera::CameraModel;
use fmi2::FmuError;
use nalgebra::{UnitQuaternion, Vector3};

type Sim = fmi2::testing::Sim<CameraModel>;

/// Camera readings on top of the shared [`fmi2::testing::Sim`].
trait Camera {
    fn pose(&mut self, x: Vector3<f64>, q_c: UnitQuaternion<f64>, q_t: UnitQuaternion<f64>) -> &mut Self;
    fn valid(&self, i: usize) -> bool;
    fn z(&self, i: usize) -> [f64; 4];
    fn marker(&self, i: usize) -> Vector3<f64>;
}

impl Camera for Sim {
    fn pose(&mut self, x: Vector3<f64>, q_c: UnitQuaternion<f64>, q_t: UnitQuaternion<f64>) -> &mut Self {
        self.set_vec("rel.x", x.as_slice());
        self.set_vec("chaser.q", q_c.as_ref().coords.as_slice());
        self.set_vec("target.q", q_t.as_ref().coords.as_slice())
    }
    fn valid(&self, i: usize) -> bool {
        self.bool(&format!("meas[{i}].valid"))
    }
    fn z(&self, i: usize) -> [f64; 4] {
        ["uL", "vL", "uR", "vR"].map(|c| self.get(&format!("meas[{i}].{c}")))
    }
    fn marker(&self, i: usize) -> Vector3<f64> {
        Vector3::from_fn(|k, _| self.get(&format!("marker[{i}].P[{}]", k + 1)))
    }
}

/// Chaser 40 m from the target, looking at it along its +z boresight, both attitudes generic.
fn looking_pose() -> (Vector3<f64>, UnitQuaternion<f64>, UnitQuaternion<f64>) {
    let q_t = UnitQuaternion::from_euler_angles(0.4, -0.3, 1.2);
    let q_c = UnitQuaternion::from_euler_angles(-0.2, 0.5, 2.0);
    // Target centre at +40 m on the chaser boresight: x = r_C − r_T = −q_C (0, 0, 40) + a small offset.
    let x = -(q_c * Vector3::new(0.5, -0.3, 40.0));
    (x, q_c, q_t)
}

#[test]
fn table_passes_the_layer_checks() {
    fmi2::check_model::<CameraModel>().unwrap();
}

#[test]
fn checked_in_model_description_is_current() {
    fmi2::testing::check_model_description::<CameraModel>(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../modelDescription/StereoCamera.xml"
    )));
}

#[test]
fn readme_interface_table_is_current() {
    fmi2::testing::check_interface_table::<CameraModel>(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/readme.md"
    )));
}

/// Eqs. (26)–(29) with ρ = q_C⁻¹ (q_T P − x) computed from the absolute attitudes (not from δq).
#[test]
fn noise_free_projection_matches_absolute_attitude_composition() {
    let (x, q_c, q_t) = looking_pose();
    let mut s = Sim::default();
    s.set("sigma_pix", 0.0).pose(x, q_c, q_t);
    s.init().unwrap();
    let f = 0.03 / 5.5e-6;
    let mut seen = 0;
    for i in 1..=25 {
        let p = s.marker(i);
        let rho = q_c.inverse() * (q_t * p - x);
        let expect = [
            1024.0 + f * rho[0] / rho[2],
            1024.0 + f * rho[1] / rho[2],
            1024.0 + f * (rho[0] + 1.0) / rho[2],
            1024.0 + f * rho[1] / rho[2],
        ];
        let inside = expect.iter().all(|c| (0.0..=2048.0).contains(c)) && rho[2] > 0.0;
        assert_eq!(s.valid(i), inside, "marker {i}");
        if inside {
            seen += 1;
            let z = s.z(i);
            for c in 0..4 {
                assert!((z[c] - expect[c]).abs() < 1e-9, "marker {i} coordinate {c}: {} vs {}", z[c], expect[c]);
            }
        } else {
            assert_eq!(s.z(i), [cislunar_camera::NO_PIXEL; 4]);
        }
    }
    assert_eq!(seen, 25, "at 40 m every marker of the 4 m target is in view");
    assert_eq!(s.int("meas.count"), 25);
    // Unused slots carry no value.
    assert!(!s.valid(26) && s.z(26) == [cislunar_camera::NO_PIXEL; 4] && s.marker(26)[0].is_nan());
}

#[test]
fn markers_behind_the_camera_or_outside_the_image_are_invalid() {
    let (x, q_c, q_t) = looking_pose();
    let mut s = Sim::default();
    s.pose(-x, q_c, q_t); // target behind the chaser
    s.init().unwrap();
    assert!((1..=25).all(|i| !s.valid(i)));
    assert_eq!(s.int("meas.count"), 0);
    // At 6 m the 4 m target overflows the 21.3° field of view: some, not all, markers are lost.
    let mut s = Sim::default();
    s.pose(x * (6.0 / 40.0), q_c, q_t);
    s.init().unwrap();
    let n = (1..=25).filter(|&i| s.valid(i)).count();
    assert!(n > 0 && n < 25, "{n} valid at 6 m");
}

#[test]
fn pixel_noise_has_the_requested_standard_deviation_and_is_seeded() {
    let (x, q_c, q_t) = looking_pose();
    let run = |sigma: f64, stream: i32| {
        let mut s = Sim::default();
        s.set("sigma_pix", sigma).set_int("noise.stream", stream).pose(x, q_c, q_t);
        s.init().unwrap();
        let mut out = Vec::new();
        for _ in 0..200 {
            s.step(1.0).unwrap();
            for i in 1..=25 {
                out.extend(s.z(i));
            }
        }
        out
    };
    let ideal = run(0.0, 0);
    let noisy = run(1.5, 0);
    let e: Vec<f64> = noisy.iter().zip(&ideal).map(|(a, b)| a - b).collect();
    let n = e.len() as f64; // 20 000 draws
    let mean = e.iter().sum::<f64>() / n;
    let sd = (e.iter().map(|d| (d - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    // Standard errors: mean 1.5/√n = 0.011, sd 1.5/√(2n) = 0.0075; bounds at 4 standard errors.
    assert!(mean.abs() < 0.045, "mean {mean}");
    assert!((sd - 1.5).abs() < 0.03, "sd {sd}");
    assert_eq!(noisy, run(1.5, 0), "same seed and stream: identical");
    assert_ne!(noisy, run(1.5, 1), "another stream: different noise");
}

#[test]
fn samples_at_the_rate_and_tags_the_time() {
    let (x, q_c, q_t) = looking_pose();
    let mut s = Sim::default();
    s.set("rate", 0.5).pose(x, q_c, q_t);
    s.init().unwrap();
    let mut tags = Vec::new();
    for _ in 0..6 {
        s.step(1.0).unwrap();
        tags.push((s.get("meas.t"), s.int("meas.k")));
    }
    assert_eq!(tags, vec![(0.0, 0), (2.0, 1), (2.0, 1), (4.0, 2), (4.0, 2), (6.0, 3)]);
}

#[test]
fn restored_state_replays_bit_identically() {
    let (x, q_c, q_t) = looking_pose();
    let mut s = Sim::default();
    s.pose(x, q_c, q_t);
    s.init().unwrap();
    s.step(1.0).unwrap();
    let bytes = postcard::to_allocvec(&s.m).unwrap();
    let mut copy = s.clone();
    copy.m = postcard::from_bytes(&bytes).unwrap();
    for _ in 0..5 {
        s.step(1.0).unwrap();
        copy.step(1.0).unwrap();
        for i in 1..=25 {
            assert_eq!(s.z(i).map(f64::to_bits), copy.z(i).map(f64::to_bits));
        }
    }
}

#[test]
fn bad_parameters_are_rejected_with_the_variable_named() {
    assert!(Sim::init_error(|s| {
        s.set_int("markers.count", 65);
    })
    .contains("markers.count"));
    assert!(Sim::init_error(|s| {
        s.set_int("markers.count", 0);
    })
    .contains("markers.count"));
    assert!(Sim::init_error(|s| {
        s.set("baseline", 0.0);
    })
    .contains("baseline"));
    assert!(Sim::init_error(|s| {
        s.set("focal_length", 0.0);
    })
    .contains("focal_length"));
    assert!(Sim::init_error(|s| {
        s.set("pixel_pitch", f64::NAN);
    })
    .contains("pixel_pitch"));
    assert!(Sim::init_error(|s| {
        s.set("sigma_pix", -1.0);
    })
    .contains("sigma_pix"));
    assert!(Sim::init_error(|s| {
        s.set("rate", 0.0);
    })
    .contains("rate"));
    assert!(Sim::init_error(|s| {
        s.set_vec("mount.q", &[0.0; 4]);
    })
    .contains("mount.q"));
    assert!(Sim::init_error(|s| {
        s.set_vec("chaser.q", &[0.0; 4]);
    })
    .contains("chaser.q"));
    let dir = std::env::temp_dir().join(format!("camera-markers-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.txt");
    std::fs::write(&bad, "0 0 0\n1.0 oops 2\n").unwrap();
    let m = Sim::init_error(|s| {
        s.set_str("markers.file", bad.to_str().unwrap());
        s.set_int("markers.count", 2);
    });
    assert!(m.contains("markers.file") && m.contains("line 2"), "{m}");
    let good = dir.join("good.txt");
    std::fs::write(&good, "0 0 0\n1 1 1\n0.5 -2 1\n").unwrap();
    let m = Sim::init_error(|s| {
        s.set_str("markers.file", good.to_str().unwrap());
    });
    assert!(m.contains("markers.count") && m.contains("3 markers"), "{m}");
    assert!(Sim::init_error(|s| {
        s.set_str("markers.file", dir.join("missing.txt").to_str().unwrap());
    })
    .contains("cannot be read"));
}

#[test]
fn marker_file_is_used() {
    let dir = std::env::temp_dir().join(format!("camera-markers-ok-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let good = dir.join("good.txt");
    std::fs::write(&good, "0 0 0\n1 1 1\n0.5 -2 1\n").unwrap();
    let (x, q_c, q_t) = looking_pose();
    let mut s = Sim::default();
    s.set_str("markers.file", good.to_str().unwrap());
    s.set_int("markers.count", 3).pose(x, q_c, q_t);
    s.init().unwrap();
    assert_eq!(s.marker(3), Vector3::new(0.5, -2.0, 1.0));
    assert!(s.valid(3) && !s.valid(4));
    let file_map = [Vector3::zeros(), Vector3::new(1.0, 1.0, 1.0), Vector3::new(0.5, -2.0, 1.0)];
    assert_eq!(s.int("markers.checksum"), cislunar_vision::marker_checksum(&file_map));
}

/// `markers.checksum` is the fingerprint of the map in use (drawn from markers.seed/count/box here), constant
/// over the run, and differs for another seed.
#[test]
fn markers_checksum_is_the_fingerprint_of_the_map_imaged() {
    use cislunar_vision::{marker_checksum, random_markers, PAPER_BOX};
    let (x, q_c, q_t) = looking_pose();
    let mut s = Sim::default();
    s.pose(x, q_c, q_t);
    s.init().unwrap();
    let own = marker_checksum(&random_markers(25, 1, PAPER_BOX.0, PAPER_BOX.1));
    assert_ne!(own, 0);
    assert_eq!(s.int("markers.checksum"), own);
    for _ in 0..3 {
        s.step(1.0).unwrap();
        assert_eq!(s.int("markers.checksum"), own);
    }
    let mut other = Sim::default();
    other.set_int("markers.seed", 2).pose(x, q_c, q_t);
    other.init().unwrap();
    assert_eq!(other.int("markers.checksum"), marker_checksum(&random_markers(25, 2, PAPER_BOX.0, PAPER_BOX.1)));
    assert_ne!(other.int("markers.checksum"), own);
}

#[test]
fn non_finite_input_discards_the_step_naming_it() {
    let (x, q_c, q_t) = looking_pose();
    let mut s = Sim::default();
    s.pose(x, q_c, q_t);
    s.init().unwrap();
    s.set("rel.x[2]", f64::NAN);
    match s.step(1.0) {
        Err(FmuError::Discard(m)) => assert!(m.contains("rel.x[2]"), "{m}"),
        other => panic!("{other:?}"),
    }
}

/// Regression against the committed reference result (fmus/camera/reference.csv): 20 noisy samples (σ = 1 px,
/// default seed) of the first 5 markers, the chaser closing along its boresight from 40 m. Regenerate
/// deliberately with `CISLUNAR_UPDATE_REFERENCE=1`.
#[test]
fn reference_result_regression() {
    let (x0, q_c, q_t) = looking_pose();
    let mut s = Sim::default();
    s.pose(x0, q_c, q_t);
    s.init().unwrap();
    let mut rows: Vec<Vec<f64>> = vec![];
    let mut header = vec!["time".to_string()];
    for i in 1..=5 {
        header.extend(["uL", "vL", "uR", "vR"].map(|c| format!("meas[{i}].{c}")));
    }
    for k in 1..=20 {
        let x = x0 * (1.0 - 0.02 * k as f64);
        s.pose(x, q_c, q_t);
        s.step(1.0).unwrap();
        let mut row = vec![s.t];
        for i in 1..=5 {
            row.extend(s.z(i));
        }
        rows.push(row);
    }
    // 1e-9 px: far below the pixel noise, above floating-point noise.
    fmi2::testing::check_reference(
        std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/reference.csv")),
        &header,
        &rows,
        |_, _| 1e-9,
    );
}
