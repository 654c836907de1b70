//! RendezvousGuidance: the energy-optimal 6-DOF direct guidance and control of [`cislunar_rendezvous`] (paper §3,
//! eqs. 15–24), closed loop over the rendezvous phases of §5.1, as an FMI 2.0 Co-Simulation FMU. Interface in
//! this folder's readme.md.
//!
//! - [`model`]: the FMU model (variables, inputs → commands).

pub mod model;

pub use model::GuidanceModel;

#[cfg(feature = "export")]
mod fmu;
