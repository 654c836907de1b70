//! After a CAM on an estimate that is recovering (RadiometricNavigation's recovery from a gate lock-out, its
//! readme): the retreat and the safe hold coast while the estimate's velocity 1σ is above `retry.sigma_v`, and
//! fly to and keep the safe hold point once it has re-converged (`cislunar_rendezvous::recovery`,
//! fmus/guidance/readme.md §Safe hold and retry). Closed loop on the plant with the truth as the estimate; only
//! the navigation's 1σ is scripted.

mod common;

use cislunar::integrate::Dop853;
use cislunar::plant::{idx, tolerances, Control};
use cislunar_rendezvous::guidance::{Config, Guidance, Knowledge, Phase, PHASE_SAFE_HOLD};
use cislunar_rendezvous::monitor::Health;
use cislunar_rendezvous::recovery::Sigma;
use nalgebra::{UnitQuaternion, Vector3};

/// A CAM from the HP3 hold (`hold.max` 60 s without a precise estimate) while the navigation reports a
/// velocity 1σ of 5 cm/s for 900 s, then 0.1 mm/s: no acceleration is commanded while it is above
/// `retry.sigma_v`; afterwards every step is flown (the retreat starts again with its full TOF), and the chaser
/// ends at rest at the safe hold point outside the FAS.
#[test]
fn the_recovery_coasts_on_a_poor_estimate_and_holds_once_it_has_re_converged() {
    let p = common::plant();
    let cfg = Config { hold_max: 60.0, ..Config::default() };
    let hp3 = cfg.docking.on_axis(cfg.fas);
    let mut s = common::state(&p, cislunar::frames::body_to_lvlh(&hp3), Vector3::zeros(), UnitQuaternion::identity());
    let mut g = Guidance::new(cfg.clone(), 0.0).unwrap();
    // The closing ends at t = 0: the HP3 hold starts at once.
    g.phase_start = -cfg.tof(Phase::Closing);
    let mut ode = Dop853::new(tolerances(1e-12, [1e-6, 1e-9, 1e-13, 1e-14]));
    let (h, poor_for, t_end) = (10.0, 900.0, 4000.0);
    let (mut t, mut count, mut notes) = (0.0, 0, Vec::new());
    let (mut coasting_thrust, mut flown, mut min_range) = (0.0f64, 0, f64::INFINITY);
    loop {
        let vel = match g.recovery {
            Some(r) if t < r.cam_t + poor_for => 0.05,
            _ => 1e-4,
        };
        let sigma = Sigma { pos: 1.0, vel, att: f64::NAN };
        let k = Knowledge { precise: false, sigma, health: Health { sigma, ..Health::UNKNOWN }, fallback: None };
        let cmd = g.step_monitored(&p, t, &s, &k);
        notes.extend(g.log.iter().map(|n| n.text.clone()));
        if cmd.dv_count != count {
            count = cmd.dv_count;
            let v = s.fixed_rows::<3>(idx::XDOT) + cmd.dv;
            s.fixed_rows_mut::<3>(idx::XDOT).copy_from(&v);
        }
        if let Some(r) = g.recovery {
            if t > r.cam_t && t < r.cam_t + poor_for {
                coasting_thrust = coasting_thrust.max(cmd.a.norm());
            } else if t >= r.cam_t + poor_for {
                flown += (cmd.a.norm() > 0.0) as usize;
            }
        }
        min_range = min_range.min(s.fixed_rows::<3>(idx::X).norm());
        if t >= t_end - 1e-9 {
            break;
        }
        let c = Control { a: cmd.a, alpha: cmd.alpha };
        s = p.propagate(&mut ode, t, &s, t + h, &Control::default(), &c).unwrap();
        t += h;
    }
    let r = g.recovery.expect("a CAM was made");
    assert_eq!(coasting_thrust, 0.0, "no thrust while the estimate's velocity 1σ is above retry.sigma_v");
    assert!(notes.iter().any(|n| n.contains("coasting") && n.contains("retry.sigma_v")), "{notes:#?}");
    assert!(notes.iter().any(|n| n.contains("re-converged")), "{notes:#?}");
    let after = ((t_end - r.cam_t - poor_for) / h) as usize;
    assert!(flown + 5 >= after, "{flown} of {after} steps after the re-convergence commanded a thrust");
    assert_eq!(g.phase_id(), PHASE_SAFE_HOLD);
    assert!(min_range > cfg.fas, "closest approach {min_range} m inside the FAS");
    let q_t = cislunar::attitude::from_xyzw(&s.fixed_rows::<4>(idx::Q_T).into_owned());
    let xb = q_t.inverse() * s.fixed_rows::<3>(idx::X).into_owned();
    let off = (xb - cfg.docking.on_axis(cfg.retry.dist)).norm();
    let speed = s.fixed_rows::<3>(idx::XDOT).norm();
    eprintln!("CAM at {} s; at the end {off:.3} m from the hold point, |xdot| {speed:.2e} m/s", r.cam_t);
    assert!(off < 5.0 && speed < 0.01, "{off} m from the safe hold point, {speed} m/s at the end");
}
