//! Energy-optimal 6-DOF direct guidance and control for cislunar rendezvous (paper §3, eqs. 15–24), closed loop
//! over the rendezvous phases of §5.1. A library without FMI: the RendezvousGuidance FMU (`fmus/guidance`) and the
//! harness's guidance NLP command build on it.
//!
//! - [`error`]: [`GuidanceError`], the error of every fallible function here.
//! - [`control`]: the control parametrisation of eqs. (22)–(23) and the objective of eq. (21).
//! - [`shooting`]: controlled FER4BP 6-DOF propagation with sensitivities to the parameters.
//! - [`sqp`]: a dense SQP (BFGS, L1 merit, QP subproblems by clarabel).
//! - [`nlp`]: one phase's NLP (eqs. 17–24) on top of the three.
//! - [`guidance`]: the phase sequencer, shrinking-horizon replanning, impulses and the CAM.
//! - [`transfer`]: the impulsive transfers (far range, impulsive close range) with their TCMs.
//! - [`attitude_hold`]: the PD attitude hold of the impulsive and hold phases.
//! - [`events`]: the phase events.
//! - [`monitor`]: the safety monitor on the estimate from the KOS inwards (trajectory and estimate-trust checks).
//! - [`recovery`]: the safe hold and retry after a CAM, and the docking gate.
//! - [`scenario`]: the default scenario (spacecraft, target orbit and attitude) for tests and tools.

pub mod attitude_hold;
pub mod control;
pub mod error;
pub mod events;
pub mod guidance;
pub mod monitor;
pub mod nlp;
pub mod recovery;
pub mod scenario;
pub mod shooting;
pub mod sqp;
pub mod transfer;

pub use error::GuidanceError;
