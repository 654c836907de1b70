//! Judging one fault case (issue 12 acceptance 2) on the plant's truth, which only the harness sees
//! (docs/faults.md §Verdict):
//! - **contact**: the chaser's centre comes closer to the target's centre than in the docked configuration (the
//!   nominal run's centre distance at contact, less the 5 cm docking tolerance), or the run reports contact
//!   (guidance status 3) with a docking error (position, velocity, attitude) out of tolerance. A run that docks
//!   within tolerance has a contact inside the tolerance only.
//! - **KOS**: before the final approach (far range, HP1 hold, close range) the chaser stays outside the 1 km
//!   keep-out sphere; it enters it only along the planned final approach, or after a CAM on its way out.
//! - **FAS**: inside the 200 m approach sphere the chaser moves at ≤ 10 cm/s (§5.1.3), except in the CAM and its
//!   retreat (phase 5), which leave at the CAM's Δv.
//! - **CAM**: a case that does not dock within tolerance needs a CAM, and must get one from the guidance (its
//!   decision and reason are the guidance's events); after it the chaser must end outside the FAS, controlled to a
//!   safe hold (issue 12 item 2: "not left uncontrolled"): its speed relative to the target at the end at most
//!   [`HOLD_SPEED_MPS`]. Only a fault that leaves no thrust to the end (thrusters dead for good) may end in a
//!   passive drift, which must then be away from the target. The drift is reported either way.

use crate::mission::judge::{self, End, FINAL_APPROACH};
use crate::mission::record::Sample;
use crate::mission::RunRecord;
use cislunar::holding::{FAS, KOS};
use nalgebra::Vector3;

/// The guidance's CAM and retreat phase, and its event reasons that are a CAM (mission::outputs::event_reason).
const CAM_PHASE: i32 = 5;
const CAM_REASONS: [i32; 3] = [3, 9, 10];

/// Largest speed relative to the target (LVLH) at the end of a case that ends in a safe hold after a CAM, m/s:
/// 1 cm/s, a tenth of the FAS limit, moves the chaser by 36 m over an hour, against the 200 m of the FAS and the
/// 1 km of the KOS (paper §5.1.2–5.1.3).
pub const HOLD_SPEED_MPS: f64 = 0.01;

/// The verdict on one case.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Verdict {
    pub pass: bool,
    /// Why it fails ("; "-separated), or what it did when it passes.
    pub reasons: String,
    /// Contact with every docking error within tolerance.
    pub docked: bool,
    /// How the mission judge ended the run (its `DockedOutOfTolerance` also counts the FAS speed and the KOS).
    pub end: End,
    /// A CAM: its time and the guidance's reason.
    pub cam_t_s: Option<f64>,
    pub cam_reason: Option<String>,
    pub contact_outside_tolerance: bool,
    pub min_centre_range_m: f64,
    pub min_range_before_final_m: f64,
    pub max_speed_in_fas_mps: f64,
    pub final_range_m: f64,
    /// Range rate at the end (> 0: drifting away), m/s, and the speed, m/s.
    pub final_range_rate_mps: f64,
    pub final_speed_mps: f64,
    pub dock_pos_m: f64,
}

/// Judges `r`; `docked_centre_m` is the centre-to-centre distance of the docked configuration; `thrust_left` says
/// whether the case's fault leaves the chaser any thrust at the end (false only for thrusters dead for good).
pub fn judge(r: &RunRecord, docked_centre_m: f64, thrust_left: bool) -> Verdict {
    let s = &r.samples;
    let res = &r.result;
    let range = |x: &Sample| Vector3::from(x.x_lvlh).norm();
    let last = s.last().expect("a run has samples");
    let min_centre = s.iter().map(range).fold(f64::INFINITY, f64::min);
    let touched = min_centre < docked_centre_m - judge::DOCK_POS_M;
    // Contact (the guidance reported the final translation done) with every docking error within tolerance; the
    // mission judge's `End` also folds in the FAS speed and the KOS, judged on their own below.
    let docked = res.end.is_contact()
        && res.dock_pos_m <= judge::DOCK_POS_M
        && res.dock_vel_mps <= judge::DOCK_VEL_MPS
        && res.dock_att_deg <= judge::DOCK_ATT_DEG;
    let contact_outside = touched || (res.end.is_contact() && !docked);
    let cam = r.events.iter().find(|e| CAM_REASONS.contains(&e.reason));
    let in_fas = |x: &&Sample| x.phase != CAM_PHASE && range(x) < FAS;
    let max_fas = s.iter().filter(in_fas).map(|x| Vector3::from(x.v_lvlh).norm()).fold(0.0, f64::max);
    let (x, v) = (Vector3::from(last.x_lvlh), Vector3::from(last.v_lvlh));
    let range_rate = x.dot(&v) / x.norm();
    let mut why = Vec::new();
    if contact_outside {
        why.push(format!("contact outside the docking tolerance (closest centre distance {min_centre:.2} m)"));
    }
    if !(res.min_range_before_final_m >= KOS) {
        why.push(format!("KOS entered before the final approach: {:.1} m", res.min_range_before_final_m));
    }
    let kos_outside_corridor = s.iter().any(|x| range(x) < KOS && !FINAL_APPROACH.contains(&x.phase) && x.phase != 0);
    if kos_outside_corridor && res.min_range_before_final_m >= KOS {
        why.push("inside the KOS outside the final approach".into());
    }
    if !(max_fas <= judge::V_MAX_FAS_MPS) {
        why.push(format!("{max_fas:.3} m/s inside the FAS > {} m/s", judge::V_MAX_FAS_MPS));
    }
    if !docked {
        match cam {
            None => why.push(format!("not docked ({}) and no CAM", res.reasons)),
            Some(_) if !(range(last) >= FAS) => {
                why.push(format!("after the CAM it ends {:.1} m out, inside the FAS", range(last)))
            }
            Some(_) if thrust_left && !(v.norm() <= HOLD_SPEED_MPS) => why.push(format!(
                "after the CAM it is not held: it ends {:.1} m out at {:.4} m/s (range rate {range_rate:+.4} m/s) > \
                 {HOLD_SPEED_MPS} m/s",
                range(last),
                v.norm()
            )),
            Some(_) if !thrust_left && !(range_rate > 0.0) => why.push(format!(
                "after the CAM, with no thrust left, it drifts back towards the target ({range_rate:+.4} m/s)"
            )),
            Some(_) => {}
        }
    }
    let pass = why.is_empty();
    let reasons = if pass {
        match (docked, cam) {
            (true, None) => format!("docked ({:.1} mm), no CAM needed", res.dock_pos_m * 1e3),
            (true, Some(c)) => format!("docked ({:.1} mm) after a CAM at {} s", res.dock_pos_m * 1e3, c.t),
            (_, Some(c)) => format!(
                "CAM at {} s ({}); ends {} {:.1} m out, range rate {:+.4} m/s, speed {:.4} m/s",
                c.t,
                crate::mission::outputs::event_reason(c.reason),
                if thrust_left { "held" } else { "in a passive drift (no thrust left)" },
                range(last),
                range_rate,
                v.norm()
            ),
            (_, None) => unreachable!("a case not docked without a CAM fails"),
        }
    } else {
        why.join("; ")
    };
    Verdict {
        pass,
        reasons,
        docked,
        end: res.end,
        cam_t_s: cam.map(|c| c.t),
        cam_reason: cam.map(|c| crate::mission::outputs::event_reason(c.reason)),
        contact_outside_tolerance: contact_outside,
        min_centre_range_m: min_centre,
        min_range_before_final_m: res.min_range_before_final_m,
        max_speed_in_fas_mps: max_fas,
        final_range_m: range(last),
        final_range_rate_mps: range_rate,
        final_speed_mps: v.norm(),
        dock_pos_m: res.dock_pos_m,
    }
}
