//! Judging one mission run (issue 10 acceptance 2–3, paper §5.1): per-phase ΔV and TOF, the safety and docking
//! criteria, and how the run ended.
//!
//! ΔV split: the plant's `chaser.dv_total` grows over the step k → k+1 by what the guidance commanded at sample
//! k: the continuous ∫|a| dt, which belongs to the phase at k, and an applied impulse (`chaser.burns` changed),
//! which belongs to the phase at k too, except for an impulsive phase's arrival burn: the guidance fires it at
//! the sample where it switches to the next phase (fmus/rendezvous, `Guidance::step`), so an impulse commanded at
//! a switch out of an impulsive phase (far range 7, close range 4) belongs to that phase.

use super::record::Sample;
use serde::{Deserialize, Serialize};

/// Phase ids as the guidance's `phase` output gives them, with the report's names, in mission order.
pub const PHASES: [(i32, &str); 9] = [
    (7, "far range HP0 → HP1"),
    (8, "HP1 hold"),
    (4, "close range HP1 → HP2"),
    (1, "close range HP1 → HP2 (continuous)"),
    (2, "closing HP2 → HP3"),
    (6, "HP3 hold"),
    (3, "final translation"),
    (5, "CAM and retreat"),
    (9, "safe hold after a CAM"),
];

/// Name of phase id `p`.
pub fn phase_name(p: i32) -> &'static str {
    PHASES.iter().find(|x| x.0 == p).map_or(if p == 0 { "done" } else { "unknown" }, |x| x.1)
}

/// Impulsive phases whose arrival burn fires at the switch to the next phase.
const IMPULSIVE: [i32; 2] = [7, 4];
/// Continuous phases (planned by the energy-optimal NLP, `plan.dv` is their plan's ΔV).
const CONTINUOUS: [i32; 3] = [1, 2, 3];
/// Phases of the final approach (§5.1.3): closing, HP3 hold, final translation, CAM and retreat, safe hold.
pub const FINAL_APPROACH: [i32; 5] = [2, 6, 3, 5, 9];

/// Tolerances (issue 5 / §5.1.3): docking position, velocity, attitude; |v| inside the FAS; exchanged angular
/// momentum; the KOS radius.
pub const DOCK_POS_M: f64 = 0.05;
pub const DOCK_VEL_MPS: f64 = 0.01;
pub const DOCK_ATT_DEG: f64 = 0.5;
pub const V_MAX_FAS_MPS: f64 = 0.1;
pub const H_MAX_NMS: f64 = 100.0;

/// One phase's ΔV (m/s) and TOF (s) in a run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PhaseUse {
    pub phase: i32,
    pub dv_mps: f64,
    pub tof_s: f64,
    /// ΔV of the phase's first plan (guidance `plan.dv` at its first sample; continuous phases), m/s.
    pub planned_dv_mps: f64,
}

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum End {
    /// Contact with every docking error within tolerance.
    Docked,
    /// Contact with a docking error out of tolerance (must never happen).
    DockedOutOfTolerance,
    /// No contact: the guidance backed off (CAM) or ran out of time; `min_range_after_m` says whether it stayed safe.
    Aborted,
}

impl End {
    /// The chaser made contact (docked, within tolerance or not): the run's docking errors are those at the
    /// contact; an aborted run's are its distance from the port at the end, not a docking.
    pub fn is_contact(self) -> bool {
        self != End::Aborted
    }
}

/// End-of-run results (a row of `runs.csv`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunResult {
    pub run: usize,
    pub end: End,
    /// Why the run did not dock within tolerance (empty when it did), "; "-separated.
    pub reasons: String,
    pub t_end_s: f64,
    pub dock_pos_m: f64,
    pub dock_vel_mps: f64,
    pub dock_att_deg: f64,
    /// Largest |v| inside the FAS but in the CAM and retreat (phase 5).
    pub max_speed_in_fas_mps: f64,
    /// Angular momentum exchanged by the chaser's attitude control in the final approach (from the HP2 arrival,
    /// §5.1.3's < 100 N m s), and over the whole mission (the attitude hold of the far and close range included).
    pub h_exchanged_nms: f64,
    pub h_mission_nms: f64,
    /// Closest approach before the final approach starts (phases 7, 8, 4), m: the KOS (1 km) must not be entered.
    pub min_range_before_final_m: f64,
    pub dv_total_mps: f64,
    pub phases: Vec<PhaseUse>,
    /// After a CAM: the closest approach and the range at the end, m.
    pub min_range_after_cam_m: Option<f64>,
    pub final_range_m: f64,
    /// Navigation errors at the HP2 arrival (radiometric, relative position m and velocity m/s).
    pub hp2_nav_pos_err_m: f64,
    pub hp2_nav_vel_err_mps: f64,
    pub solver_failures: i32,
    pub wall_s: f64,
}

/// ΔV and TOF per phase of the samples `s` (in mission order of first appearance).
pub fn phase_use(s: &[Sample], burns: &[(i32, f64)]) -> Vec<PhaseUse> {
    let mut out: Vec<PhaseUse> = Vec::new();
    let mut add = |p: i32, dv: f64, dt: f64| match out.iter_mut().find(|u| u.phase == p) {
        Some(u) => {
            u.dv_mps += dv;
            u.tof_s += dt;
        }
        None => out.push(PhaseUse { phase: p, dv_mps: dv, tof_s: dt, planned_dv_mps: f64::NAN }),
    };
    for k in 0..s.len().saturating_sub(1) {
        let inc = s[k + 1].dv_total - s[k].dv_total;
        let (burns_k, imp) = (burns[k].0, burns[k + 1]);
        let impulse = if imp.0 != burns_k { imp.1 } else { 0.0 };
        let owner = if k > 0 && s[k].phase != s[k - 1].phase && IMPULSIVE.contains(&s[k - 1].phase) {
            s[k - 1].phase
        } else {
            s[k].phase
        };
        add(owner, impulse, 0.0);
        // dv_total never decreases, so a negative remainder is the round-off of (a + b) − b: it printed as a
        // −0.0000 m/s HP1 hold.
        add(s[k].phase, (inc - impulse).max(0.0), s[k + 1].t - s[k].t);
    }
    out.retain(|u| u.phase != 0 || u.dv_mps > 0.0);
    for u in out.iter_mut().filter(|u| CONTINUOUS.contains(&u.phase)) {
        u.planned_dv_mps = s.iter().find(|x| x.phase == u.phase).map_or(f64::NAN, |x| x.plan_dv);
    }
    out
}

/// Judges a run from its samples (`contact`: index of the sample where the guidance reported the final translation
/// done, status 3).
pub fn judge(
    run: usize,
    s: &[Sample],
    burns: &[(i32, f64)],
    contact: Option<usize>,
    failures: i32,
    wall_s: f64,
) -> RunResult {
    let last = s.last().expect("a run has samples");
    let range = |x: &Sample| nalgebra::Vector3::from(x.x_lvlh).norm();
    let speed = |x: &Sample| nalgebra::Vector3::from(x.v_lvlh).norm();
    // The 10 cm/s limit holds for the guided motion inside the FAS "so that a CAM can be performed in time"
    // (§5.1.3): the CAM and its retreat (phase 5), which leave at `cam.dv`, are outside it.
    let max_fas = s.iter().filter(|x| x.phase != 5 && range(x) < cislunar::holding::FAS).map(speed).fold(0.0, f64::max);
    let before = s.iter().filter(|x| [7, 8, 4, 1].contains(&x.phase)).map(range).fold(f64::INFINITY, f64::min);
    let cam = s.iter().position(|x| x.phase == 5);
    let hp2 = s.iter().position(|x| x.phase == 2).map(|k| s[k].nav[0]);
    let at = contact.map_or(last, |k| &s[k]);
    let mut r = RunResult {
        run,
        end: End::Aborted,
        reasons: String::new(),
        t_end_s: at.t,
        dock_pos_m: at.port[0],
        dock_vel_mps: at.port[1],
        dock_att_deg: at.port[2].to_degrees(),
        max_speed_in_fas_mps: max_fas,
        h_exchanged_nms: at.h_exchanged
            - s.iter().find(|x| FINAL_APPROACH.contains(&x.phase)).map_or(at.h_exchanged, |x| x.h_exchanged),
        h_mission_nms: at.h_exchanged,
        min_range_before_final_m: before,
        dv_total_mps: at.dv_total,
        phases: phase_use(&s[..=contact.unwrap_or(s.len() - 1)], burns),
        min_range_after_cam_m: cam.map(|k| s[k..].iter().map(range).fold(f64::INFINITY, f64::min)),
        final_range_m: range(last),
        hp2_nav_pos_err_m: hp2.map_or(f64::NAN, |n| n.pos_err),
        hp2_nav_vel_err_mps: hp2.map_or(f64::NAN, |n| n.vel_err),
        solver_failures: failures,
        wall_s,
    };
    let mut why = Vec::new();
    let checks = [
        ("docking position error", r.dock_pos_m, DOCK_POS_M, "m"),
        ("docking velocity error", r.dock_vel_mps, DOCK_VEL_MPS, "m/s"),
        ("docking attitude error", r.dock_att_deg, DOCK_ATT_DEG, "deg"),
    ];
    let out_of_tolerance: Vec<String> =
        checks.iter().filter(|c| !(c.1 <= c.2)).map(|c| format!("{} {:.4} {} > {}", c.0, c.1, c.3, c.2)).collect();
    if !(r.max_speed_in_fas_mps <= V_MAX_FAS_MPS) {
        why.push(format!("max |v| inside the FAS {:.4} m/s > {V_MAX_FAS_MPS}", r.max_speed_in_fas_mps));
    }
    if !(r.h_exchanged_nms < H_MAX_NMS) {
        why.push(format!("exchanged angular momentum {:.2} N m s ≥ {H_MAX_NMS}", r.h_exchanged_nms));
    }
    if !(r.min_range_before_final_m >= cislunar::holding::KOS) {
        why.push(format!("KOS entered before the final approach: {:.1} m", r.min_range_before_final_m));
    }
    match contact {
        Some(_) if out_of_tolerance.is_empty() && why.is_empty() => r.end = End::Docked,
        Some(_) => {
            r.end = End::DockedOutOfTolerance;
            why.extend(out_of_tolerance);
        }
        None => {
            why.push(match cam {
                Some(k) => format!(
                    "CAM at t = {} s; closest approach after it {:.1} m, {:.1} m at the end",
                    s[k].t,
                    r.min_range_after_cam_m.unwrap_or(f64::NAN),
                    r.final_range_m
                ),
                None => format!("no contact by the stop time (phase {} at the end)", phase_name(last.phase)),
            });
        }
    }
    r.reasons = why.join("; ");
    r
}
