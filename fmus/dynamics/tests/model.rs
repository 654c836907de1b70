//! The dynamics model driven in-process through its variable table (the FMI calls themselves are tested in
//! harness/tests and python-check): interface conventions, parameter validation, and the reference result.

use cislunar_dynamics::DynamicsModel;
use fmi2::{FmuError, FmuModel};

type Sim = fmi2::testing::Sim<DynamicsModel>;

#[test]
fn table_passes_the_layer_checks() {
    fmi2::check_table(&DynamicsModel::variables()).unwrap();
}

#[test]
fn checked_in_model_description_is_current() {
    fmi2::testing::check_model_description::<DynamicsModel>(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../modelDescription/CislunarDynamics.xml"
    )));
}

#[test]
fn readme_interface_table_is_current() {
    fmi2::testing::check_interface_table::<DynamicsModel>(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/readme.md"
    )));
}

#[test]
fn default_chaser_is_one_km_behind_on_vbar_and_aligned() {
    let mut s = Sim::default();
    s.init().unwrap();
    let x = s.get_vec::<3>("rel.x_lvlh");
    assert!((x[0] + 1000.0).abs() < 1e-9 && x[1].abs() < 1e-9 && x[2].abs() < 1e-9, "{x:?}");
    let v = s.get_vec::<3>("rel.v_lvlh");
    assert!(v.iter().all(|c| c.abs() < 1e-12), "{v:?}");
    assert!((s.get("rel.range") - 1000.0).abs() < 1e-9);
    assert_eq!(s.get("rel.dq[4]"), 1.0);
    // The target starts at the 9:2 NRHO apolune: r_a = 71 222 km (docs/constants.md §NRHO).
    let r = s.get_vec::<3>("target.r");
    let rn = (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt();
    assert!((rn / 1e3 - 71_222.1).abs() < 1.0, "apolune radius {} km", rn / 1e3);
}

/// Eq. (7)/(11) through the interface: a chaser with a known attitude offset reports δq and δω consistent with
/// its absolute attitude outputs.
#[test]
fn relative_attitude_outputs_compose_absolute_attitudes() {
    let mut s = Sim::default();
    s.set_int("chaser.att_init", 1);
    let q = nalgebra::UnitQuaternion::from_euler_angles(0.1, -0.2, 0.3).into_inner().coords;
    for k in 0..4 {
        s.set(&format!("chaser.q0[{}]", k + 1), q[k]);
    }
    s.set("chaser.w0[1]", 1e-3).set("target.w0[3]", 2e-3);
    s.init().unwrap();
    s.step(60.0).unwrap();
    let quat = |name: &str| {
        let c = [1, 2, 3, 4].map(|k| s.get(&format!("{name}[{k}]")));
        nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(c[3], c[0], c[1], c[2]))
    };
    let (qt, qc, dq) = (quat("target.q"), quat("chaser.q"), quat("rel.dq"));
    assert!(((qt * dq).angle_to(&qc)).abs() < 1e-12);
    let (wt, wc) =
        (nalgebra::Vector3::from(s.get_vec::<3>("target.w")), nalgebra::Vector3::from(s.get_vec::<3>("chaser.w")));
    let dw_expected = qc.inverse() * (qc * wc - qt * wt);
    assert!((nalgebra::Vector3::from(s.get_vec::<3>("rel.dw")) - dw_expected).amax() < 1e-15);
}

#[test]
fn impulse_is_applied_once_per_counter_change() {
    let mut s = Sim::default();
    // Without execution errors (exec.sigma_mag = 0); the errors are tested in tests/execution.rs.
    s.set_int("model", 3).set("exec.sigma_mag", 0.0);
    s.init().unwrap();
    s.step(1.0).unwrap();
    let v0 = s.get_vec::<3>("rel.xdot");
    s.set("chaser.u.dv[1]", 0.05).set_int("chaser.u.dv_count", 1);
    s.step(1.0).unwrap();
    s.step(1.0).unwrap();
    let v1 = s.get_vec::<3>("rel.xdot");
    assert!((v1[0] - v0[0] - 0.05).abs() < 1e-6, "{v0:?} -> {v1:?}");
    assert!((s.get("chaser.dv_total") - 0.05).abs() < 1e-15);
}

/// Every Real output and local, bit for bit (the inputs differ on purpose).
fn outputs(s: &Sim) -> Vec<(String, u64)> {
    s.vars
        .iter()
        .filter(|v| v.ty == fmi2::VarType::Real && v.causality != fmi2::Causality::Input)
        .map(|v| (v.name.clone(), s.get(&v.name).to_bits()))
        .collect()
}

/// The latch: a new u.dv with an unchanged dv_count is ignored (the state equals a run without it, bit for bit);
/// the next counter change applies it once, and a further step with the same counter does not apply it again.
#[test]
fn impulse_vector_is_latched_by_the_counter() {
    let (mut a, mut b) = (Sim::default(), Sim::default());
    for s in [&mut a, &mut b] {
        s.set_int("model", 3).set("exec.sigma_mag", 0.0);
        s.init().unwrap();
        s.step(1.0).unwrap();
    }
    b.set("chaser.u.dv[1]", 0.05).set("chaser.u.dv[3]", -0.02);
    a.step(1.0).unwrap();
    b.step(1.0).unwrap();
    let (oa, ob) = (outputs(&a), outputs(&b));
    assert!(oa.len() > 20, "{} outputs", oa.len());
    for (x, y) in oa.iter().zip(&ob) {
        assert_eq!(x, y, "u.dv without a counter change moved {}", x.0);
    }
    b.set_int("chaser.u.dv_count", 1);
    a.step(1.0).unwrap();
    b.step(1.0).unwrap();
    let (va, vb) = (a.get_vec::<3>("rel.xdot"), b.get_vec::<3>("rel.xdot"));
    // Over 1 s the gravity-gradient difference of the two trajectories is ~n² × 0.05 m ≈ 1e-12 m/s.
    for (k, dv) in [0.05, 0.0, -0.02].iter().enumerate() {
        assert!((vb[k] - va[k] - dv).abs() < 1e-9, "axis {k}: {va:?} vs {vb:?}");
    }
    let total = (0.05f64 * 0.05 + 0.02 * 0.02).sqrt();
    assert!((b.get("chaser.dv_total") - total).abs() < 1e-15 && a.get("chaser.dv_total") == 0.0);
    a.step(1.0).unwrap();
    b.step(1.0).unwrap();
    assert!((b.get("chaser.dv_total") - total).abs() < 1e-15, "applied again without a counter change");
    let (va, vb) = (a.get_vec::<3>("rel.xdot"), b.get_vec::<3>("rel.xdot"));
    assert!((vb[0] - va[0] - 0.05).abs() < 1e-9, "{va:?} vs {vb:?}");
}

#[test]
fn control_accumulators_integrate_held_inputs() {
    let mut s = Sim::default();
    s.init().unwrap();
    s.set("chaser.u.a[2]", 3e-3).set("chaser.u.alpha[3]", 1e-4);
    for _ in 0..10 {
        s.step(10.0).unwrap();
    }
    assert!((s.get("chaser.dv_total") - 0.3).abs() < 1e-12);
    // J_zz = 1.5e4 kg m² by default: 100 s × 1e-4 rad/s² × 1.5e4 = 150 N m s.
    assert!((s.get("chaser.h_ctrl_total") - 150.0).abs() < 1e-9);
    assert!((s.get("chaser.h_ctrl[3]") - 150.0).abs() < 1e-9);
}

#[test]
fn bad_parameters_are_rejected_with_the_variable_named() {
    assert!(Sim::init_error(|s| {
        s.set("chaser.mass", -1.0);
    })
    .contains("chaser.mass"));
    assert!(Sim::init_error(|s| {
        s.set("target.mass", 0.0);
    })
    .contains("target.mass"));
    assert!(Sim::init_error(|s| {
        s.set("target.inertia.xx", -5.0);
    })
    .contains("target.inertia"));
    assert!(Sim::init_error(|s| {
        s.set("chaser.inertia.zz", 1e9);
    })
    .contains("chaser.inertia"));
    assert!(Sim::init_error(|s| {
        s.set_int("model", 7);
    })
    .contains("model"));
    assert!(Sim::init_error(|s| {
        s.set("rtol", 0.0);
    })
    .contains("rtol"));
    assert!(Sim::init_error(|s| {
        s.set("atol.w", -1.0);
    })
    .contains("atol.w"));
    assert!(Sim::init_error(|s| {
        s.set("target.q0[4]", 0.0);
    })
    .contains("target.q0"));
    assert!(Sim::init_error(|s| {
        s.set_int("target.orbit", 0);
    })
    .contains("target.r0"));
    let far = Sim::init_error(|s| {
        s.set("epoch", 3.0e9);
    });
    assert!(far.contains("epoch") && far.contains("outside"), "{far}");
}

#[test]
fn missing_or_corrupt_ephemeris_file_is_named() {
    let mut s = Sim::default();
    s.set_str("ephemeris_file", "/nonexistent/de440.bsp");
    let m = match s.init() {
        Err(FmuError::Error(m)) => m,
        other => panic!("{other:?}"),
    };
    assert!(m.contains("/nonexistent/de440.bsp"), "{m}");
    let bad = std::env::temp_dir().join(format!("corrupt-{}.bsp", std::process::id()));
    std::fs::write(&bad, vec![7u8; 5000]).unwrap();
    let mut s = Sim::default();
    s.set_str("ephemeris_file", bad.to_str().unwrap());
    let m = match s.init() {
        Err(FmuError::Error(m)) => m,
        other => panic!("{other:?}"),
    };
    std::fs::remove_file(&bad).ok();
    assert!(m.contains("corrupt-"), "{m}");
}

#[test]
fn step_beyond_the_ephemeris_is_discarded_and_loses_nothing() {
    let mut s = Sim::default();
    s.set(
        "epoch",
        cislunar::ephemeris::Ephemeris::from_file(&cislunar::ephemeris::bundled_path()).unwrap().coverage().1 - 100.0,
    );
    s.init().unwrap();
    let before = s.get_vec::<3>("target.r");
    match s.step(1000.0) {
        Err(FmuError::Discard(m)) => assert!(m.contains("outside") || m.contains("range"), "{m}"),
        other => panic!("{other:?}"),
    }
    assert_eq!(s.get_vec::<3>("target.r"), before);
    s.step(50.0).unwrap();
}

/// Regression against the committed reference result (fmus/dynamics/reference.csv): one day of the default
/// scenario at 1 h steps. Regenerate deliberately with `CISLUNAR_UPDATE_REFERENCE=1`.
#[test]
fn reference_result_regression() {
    const COLS: [&str; 10] = [
        "target.r[1]",
        "target.r[2]",
        "target.r[3]",
        "rel.x_lvlh[1]",
        "rel.x_lvlh[2]",
        "rel.x_lvlh[3]",
        "target.q[1]",
        "target.q[4]",
        "chaser.w[2]",
        "earth.r[1]",
    ];
    let mut s = Sim::default();
    s.init().unwrap();
    let mut rows = vec![];
    let row = |s: &Sim| {
        let mut r = vec![s.t];
        r.extend(COLS.iter().map(|c| s.get(c)));
        r
    };
    rows.push(row(&s));
    for _ in 0..24 {
        s.step(3600.0).unwrap();
        rows.push(row(&s));
    }
    let header: Vec<String> = std::iter::once("time").chain(COLS).map(String::from).collect();
    // Positions to 1 mm, attitudes and rates to 1e-12: far below any physical effect, above fp noise.
    let tol = |c: &str, _: f64| if c.contains(".r[") || c.contains("x_lvlh") { 1e-3 } else { 1e-12 };
    fmi2::testing::check_reference(
        std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/reference.csv")),
        &header,
        &rows,
        tol,
    );
}

/// `target.orbit = 3`: the target starts on the ephemeris NRHO of the multiple-shooting transition (issue 3) at
/// any epoch inside it, and the FMU's own propagation stays on that trajectory.
#[test]
fn target_from_an_ephemeris_trajectory_file_follows_it() {
    use cislunar::transition::{transition, write_binary, Config, NodeTrajectory};
    let eph =
        std::sync::Arc::new(cislunar::ephemeris::Ephemeris::from_file(&cislunar::ephemeris::bundled_path()).unwrap());
    let tr = transition(&Config { revolutions: 6, ..Config::default() }, eph.clone()).unwrap();
    let file = std::env::temp_dir().join(format!("dynamics-nrho-{}.bin", std::process::id()));
    write_binary(&file, &tr.nodes, false).unwrap();
    let trajectory = NodeTrajectory::new(tr.nodes.clone(), eph, false).unwrap();
    let epoch = tr.nodes[0].et + 9.3 * 86_400.0; // between patch points, in the second revolution
    let mut s = Sim::default();
    s.set_str("target.trajectory_file", file.to_str().unwrap());
    s.set_int("target.orbit", 3).set("epoch", epoch);
    s.set_bool("enable.srp", false);
    s.init().unwrap();
    let expected = trajectory.state_at(epoch).unwrap();
    let r0 = nalgebra::Vector3::from(s.get_vec::<3>("target.r"));
    assert!((r0 - expected.fixed_rows::<3>(0)).norm() < 1e-6);
    for _ in 0..24 {
        s.step(3600.0).unwrap();
    }
    let later = trajectory.state_at(epoch + 86_400.0).unwrap();
    let d = (nalgebra::Vector3::from(s.get_vec::<3>("target.r")) - later.fixed_rows::<3>(0)).norm();
    assert!(d < 1.0, "FMU vs trajectory after 1 d: {d} m");
    // Outside the trajectory's span: an error naming the parameter.
    let mut s = Sim::default();
    s.set_str("target.trajectory_file", file.to_str().unwrap());
    s.set_int("target.orbit", 3).set("epoch", tr.nodes[0].et - 86_400.0);
    let m = match s.init() {
        Err(FmuError::Error(m)) => m,
        other => panic!("{other:?}"),
    };
    std::fs::remove_file(&file).ok();
    assert!(m.contains("target.trajectory_file") && m.contains("outside"), "{m}");
}
