//! The sequencer flown in closed loop on a perfect estimate: the truth 26-state propagated by the plant
//! (`Plant::propagate`, the CislunarDynamics integrator; nothing of the guidance's targeting), the commands held
//! over each communication step, the impulses applied at the step they are commanded.

use cislunar::integrate::Dop853;
use cislunar::plant::{idx, tolerances, Control, Plant, State};
use cislunar_rendezvous::guidance::{Command, Config, Guidance};
use cislunar_rendezvous::recovery::Sigma;
use nalgebra::Vector3;

/// A flight: the guidance after the last step, the truth at its end and every step's log notes.
pub struct Flight {
    pub g: Guidance,
    pub s: State,
    pub notes: Vec<String>,
}

/// Flies `cfg` from `s0` at t = 0 to `t_end` in steps of `h` s; the `k`-th commanded impulse (from 0) is
/// executed scaled by `scale(k)` (an execution error of the test's, unknown to the guidance).
pub fn fly(p: &Plant, cfg: Config, s0: &State, t_end: f64, h: f64, scale: impl Fn(i32) -> f64) -> Flight {
    let g = Guidance::new(cfg, 0.0).unwrap();
    fly_from(p, g, s0, t_end, h, scale, |_, _| (false, Sigma::EXACT), |_, _, _| {})
}

/// [`fly`] from the guidance `g`, with the estimate's quality scripted by the test: `knowledge(t, g)` gives the
/// `precise` flag and the 1σ the guidance gets at `t` (the estimate itself stays the truth), and `watch(t, s, g)`
/// sees the truth and the guidance after each step.
#[allow(clippy::too_many_arguments)]
pub fn fly_from(
    p: &Plant,
    mut g: Guidance,
    s0: &State,
    t_end: f64,
    h: f64,
    scale: impl Fn(i32) -> f64,
    mut knowledge: impl FnMut(f64, &Guidance) -> (bool, Sigma),
    mut watch: impl FnMut(f64, &State, &Guidance),
) -> Flight {
    let mut ode = Dop853::new(tolerances(1e-12, [1e-6, 1e-9, 1e-13, 1e-14]));
    let (mut s, mut t, mut count, mut notes) = (*s0, 0.0, 0, Vec::new());
    loop {
        let (precise, sigma) = knowledge(t, &g);
        let cmd: Command = g.step_with(p, t, &s, precise, &sigma);
        notes.extend(g.log.iter().map(|n| n.text.clone()));
        if cmd.dv_count != count {
            let dv: Vector3<f64> = cmd.dv * scale(count);
            count = cmd.dv_count;
            let v = s.fixed_rows::<3>(idx::XDOT) + dv;
            s.fixed_rows_mut::<3>(idx::XDOT).copy_from(&v);
        }
        watch(t, &s, &g);
        if t >= t_end - 1e-9 {
            return Flight { g, s, notes };
        }
        let t1 = t + h;
        s = p.propagate(&mut ode, t, &s, t1, &Control::default(), &Control { a: cmd.a, alpha: cmd.alpha }).unwrap();
        t = t1;
    }
}

/// LVLH position and velocity (seen in LVLH) of the chaser of `s` at `t`.
pub fn lvlh(p: &Plant, t: f64, s: &State) -> (Vector3<f64>, Vector3<f64>) {
    let x = s.fixed_rows::<3>(idx::X).into_owned();
    let v = s.fixed_rows::<3>(idx::XDOT).into_owned();
    p.lvlh(t, s, &Control::default()).to_lvlh(&x, &v)
}

/// Angle of δq = q_T⁻¹ q_C (eq. 7) and |δω| (eq. 11) of `s`.
pub fn attitude_error(s: &State) -> (f64, f64) {
    let q = |i: usize| cislunar::attitude::from_xyzw(&s.fixed_rows::<4>(i).into_owned());
    let dq = cislunar::relative::delta_q(&q(idx::Q_T), &q(idx::Q_C));
    let dw = cislunar::relative::delta_omega(
        &dq,
        &s.fixed_rows::<3>(idx::W_T).into_owned(),
        &s.fixed_rows::<3>(idx::W_C).into_owned(),
    );
    (cislunar::attitude::angle(&dq), dw.norm())
}
