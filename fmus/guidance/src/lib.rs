//! RendezvousGuidance: the energy-optimal 6-DOF direct guidance and control of [`cislunar_rendezvous`] (paper §3,
//! eqs. 15–24), closed loop over the rendezvous phases of §5.1, as an FMI 2.0 Co-Simulation FMU. Interface in
//! this folder's readme.md.
//!
//! - [`model`]: the FMU model (variables, inputs → commands).
//! - [`monitor`]: the variables of the safety monitor (its settings, the navigation-health inputs, its outputs).
//! - [`recovery`]: the variables of the safe hold, the retry and the docking gate.

pub mod model;
pub mod monitor;
pub mod recovery;

pub use model::GuidanceModel;

#[cfg(feature = "export")]
mod fmu;
