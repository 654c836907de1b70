//! The communication-step schedule: the communication points of a run (docs/fmi.md §Communication-step schedule).
//!
//! Window i covers [from_i, from_{i+1}) (the last one [from_last, stop)) with its step h_i; its length must be a
//! whole number n_i of steps (to a relative 1e-9). Its points are from_i + j·h_i for j = 0 … n_i − 1, computed by
//! one multiplication each, never by summing steps, so every window boundary and the stop time are points exactly.

use serde::Deserialize;

/// One window of the `"schedule"` of a system file: from system time `from` (s) on, the communication step `step`
/// (s).
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Window {
    pub from: f64,
    pub step: f64,
}

/// Why windows and a stop time make no grid: the system-file key (e.g. `schedule[2].step`) and the reason.
#[derive(Debug, Clone, PartialEq)]
pub struct GridError {
    pub key: String,
    pub reason: String,
}

/// Relative tolerance to which a window's length must be a whole number of its steps, and a time a point.
const TOL: f64 = 1e-9;

/// The communication points t_0 = 0 < t_1 < … < t_N = stop of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    /// Per window: start time, step, index of its first point.
    windows: Vec<(f64, f64, usize)>,
    stop: f64,
    /// N, the number of communication steps.
    steps: usize,
}

impl Grid {
    /// The grid of `windows` up to `stop`; windows from `stop` on are not used. `key(i)` names window `i`'s
    /// step in errors (`schedule[i]`, or `step` for a fixed-step file).
    pub fn new(windows: &[Window], stop: f64, key: impl Fn(usize) -> String) -> Result<Grid, GridError> {
        let bad = |key: String, reason: String| Err(GridError { key, reason });
        if !(stop > 0.0 && stop.is_finite()) {
            return bad("stop".into(), format!("{stop} must be finite and > 0"));
        }
        match windows.first() {
            None => return bad(key(0), "the schedule has no window".into()),
            Some(w) if w.from != 0.0 => return bad(format!("{}.from", key(0)), format!("{} must be 0", w.from)),
            _ => {}
        }
        for (i, w) in windows.iter().enumerate() {
            if !(w.step > 0.0 && w.step.is_finite()) {
                return bad(format!("{}.step", key(i)), format!("{} must be finite and > 0", w.step));
            }
            if i > 0 && !(w.from > windows[i - 1].from && w.from.is_finite()) {
                let why =
                    format!("{} must be finite and after the previous window's from ({})", w.from, windows[i - 1].from);
                return bad(format!("{}.from", key(i)), why);
            }
        }
        let used: Vec<&Window> = windows.iter().filter(|w| w.from < stop).collect();
        let mut out = Vec::with_capacity(used.len());
        let mut first = 0;
        for (i, w) in used.iter().enumerate() {
            let (end, until) = match used.get(i + 1) {
                Some(next) => (next.from, format!("the next window's from ({})", next.from)),
                None => (stop, format!("stop ({stop})")),
            };
            let len = end - w.from;
            let n = (len / w.step).round();
            if n < 1.0 || (n * w.step - len).abs() > TOL * len {
                let why = format!(
                    "the window from {} to {until} is {len} s long, not a whole number of steps of {} s ({} steps)",
                    w.from,
                    w.step,
                    len / w.step
                );
                return bad(format!("{}.step", key(i)), why);
            }
            out.push((w.from, w.step, first));
            first += n as usize;
        }
        Ok(Grid { windows: out, stop, steps: first })
    }

    /// N, the number of communication steps from 0 to stop.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// The window holding the steps from point `k` on (`k` < N).
    fn window(&self, k: usize) -> (f64, f64, usize) {
        self.windows[self.windows.partition_point(|w| w.2 <= k) - 1]
    }

    /// t_k, s: the window's from + j·step; t_N is stop.
    pub fn t(&self, k: usize) -> f64 {
        assert!(k <= self.steps, "point {k} after the last, {}", self.steps);
        if k == self.steps {
            return self.stop;
        }
        let (from, step, first) = self.window(k);
        from + (k - first) as f64 * step
    }

    /// The step from point `a` to point `b` > `a`: (b − a)·step when the steps a … b − 1 lie in one window (so a
    /// single step is the window's step exactly), else t_b − t_a.
    pub fn span(&self, a: usize, b: usize) -> f64 {
        assert!(a < b && b <= self.steps, "span {a} → {b} of {} steps", self.steps);
        let (_, step, first) = self.window(a);
        if self.window(b - 1).2 == first {
            (b - a) as f64 * step
        } else {
            self.t(b) - self.t(a)
        }
    }

    /// The index of the point at time `t` (to a relative 1e-9), if `t` is one.
    pub fn index(&self, t: f64) -> Option<usize> {
        if !(0.0..=self.stop * (1.0 + TOL)).contains(&t) {
            return None;
        }
        let i = self.windows.partition_point(|w| w.0 <= t * (1.0 + TOL)).max(1) - 1;
        let (from, step, first) = self.windows[i];
        let j = ((t - from) / step).round();
        let k = first + j as usize;
        (j >= 0.0 && k <= self.steps && (self.t(k) - t).abs() <= TOL * t.abs().max(step)).then_some(k)
    }

    /// t_0 … t_N.
    pub fn points(&self) -> impl Iterator<Item = f64> + '_ {
        (0..=self.steps).map(|k| self.t(k))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(w: &[(f64, f64)], stop: f64) -> Result<Grid, GridError> {
        let w: Vec<Window> = w.iter().map(|&(from, step)| Window { from, step }).collect();
        Grid::new(&w, stop, |i| format!("schedule[{i}]"))
    }

    #[test]
    fn boundaries_and_stop_are_points_exactly() {
        // 0.1 s steps: summing ten of them gives 0.9999999999999999, not the boundary 1.0.
        assert_ne!((0..10).fold(0.0, |t, _| t + 0.1), 1.0);
        let g = grid(&[(0.0, 0.1), (1.0, 0.3), (1.9, 60.0)], 121.9).unwrap();
        assert_eq!(g.steps(), 10 + 3 + 2);
        let p: Vec<f64> = g.points().collect();
        assert_eq!(p.len(), 16);
        assert_eq!((p[0], p[10], p[13], p[15]), (0.0, 1.0, 1.9, 121.9));
        assert_eq!(p[14], 1.9 + 60.0);
        assert!(p.windows(2).all(|w| w[1] > w[0]), "{p:?}");
        // A step is the window's step exactly; a span across a boundary ends on the boundary.
        assert_eq!((g.span(3, 4), g.span(10, 11), g.span(14, 15)), (0.1, 0.3, 60.0));
        assert_eq!(g.span(8, 11), g.t(11) - g.t(8));
        assert_eq!(g.t(8) + g.span(8, 10), 1.0);
        assert_eq!((g.index(1.0), g.index(1.9), g.index(121.9), g.index(0.35)), (Some(10), Some(13), Some(15), None));
    }

    #[test]
    fn a_mission_grid_of_four_days() {
        let g = grid(&[(0.0, 60.0), (345_600.0, 1.0), (346_800.0, 60.0)], 352_800.0).unwrap();
        assert_eq!(g.steps(), 5760 + 1200 + 100);
        assert_eq!((g.t(5760), g.t(6960), g.t(7060)), (345_600.0, 346_800.0, 352_800.0));
        // A shorter stop drops the windows from it on.
        assert_eq!(grid(&[(0.0, 60.0), (600.0, 1.0)], 600.0).unwrap().steps(), 10);
    }

    #[test]
    fn bad_windows_name_the_key_and_the_reason() {
        let e = |w: &[(f64, f64)], stop: f64| {
            let e = grid(w, stop).unwrap_err();
            format!("{}: {}", e.key, e.reason)
        };
        let s = e(&[(1.0, 1.0)], 10.0);
        assert!(s.starts_with("schedule[0].from: 1 must be 0"), "{s}");
        let s = e(&[(0.0, 1.0), (5.0, 0.0)], 10.0);
        assert!(s.starts_with("schedule[1].step: 0 must be finite and > 0"), "{s}");
        let s = e(&[(0.0, 1.0), (5.0, f64::NAN)], 10.0);
        assert!(s.starts_with("schedule[1].step"), "{s}");
        let s = e(&[(0.0, 1.0), (5.0, 1.0), (3.0, 1.0)], 10.0);
        assert!(s.starts_with("schedule[2].from: 3 must be finite and after the previous window's from (5)"), "{s}");
        let s = e(&[(0.0, 1.0), (5.0, 1.0), (5.0, 2.0)], 10.0);
        assert!(s.starts_with("schedule[2].from"), "{s}");
        let s = e(&[(0.0, 2.0), (5.0, 1.0)], 10.0);
        assert!(
            s.starts_with("schedule[0].step") && s.contains("not a whole number of steps of 2 s (2.5 steps)"),
            "{s}"
        );
        let s = e(&[(0.0, 1.0), (5.0, 2.0)], 10.0);
        assert!(s.starts_with("schedule[1].step") && s.contains("stop (10)"), "{s}");
        assert!(e(&[], 10.0).contains("no window"));
    }
}
