//! The connection-delay report (docs/fmi.md §Connection delays): per connection, whether its destination sees the
//! source's value at the start t or at the end t + h of the step the destination takes, under the system's
//! algorithm and order.

use super::{Algorithm, Plan};

/// When the destination of a connection sees the source's value, for a step t → t + h of the destination.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Delay {
    /// The value at t + h: under Gauss-Seidel the source is stepped before the destination in the order.
    EndOfStep,
    /// The value at t, one step old: under Jacobi always, under Gauss-Seidel when the source is stepped after
    /// the destination (feedback).
    StartOfStep,
}

/// One line of [`Plan::delay_report`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ConnectionDelay {
    /// `<component>.<connector>` of the source output.
    pub from: String,
    /// `<component>.<connector>` of the destination input.
    pub to: String,
    pub delay: Delay,
}

impl std::fmt::Display for ConnectionDelay {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let when = match self.delay {
            Delay::EndOfStep => "t + h (the source steps first)",
            Delay::StartOfStep => "t (the value at the step's start)",
        };
        write!(f, "{} -> {}: {when}", self.from, self.to)
    }
}

impl Plan {
    /// Per connection of the system, in its order: when its destination sees the source's value. A source with
    /// `"every"` > 1 delivers, between its steps, the value of its last step end (docs/fmi.md §Communication-step
    /// schedule); the report states the rule for the steps in which both step.
    pub fn delay_report(&self) -> Vec<ConnectionDelay> {
        let position = |c: &str| self.names.iter().position(|n| n == c);
        self.spec
            .connections
            .iter()
            .map(|k| {
                let before = matches!((position(&k.from.0), position(&k.to.0)), (Some(s), Some(d)) if s < d);
                let delay = match self.spec.algorithm {
                    Algorithm::GaussSeidel if before => Delay::EndOfStep,
                    _ => Delay::StartOfStep,
                };
                let from = format!("{}.{}", k.from.0, k.from.1);
                ConnectionDelay { from, to: format!("{}.{}", k.to.0, k.to.1), delay }
            })
            .collect()
    }
}
