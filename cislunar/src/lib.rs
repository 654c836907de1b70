//! cislunar: physics and mathematics of the 6-DOF cislunar rendezvous problem
//! (Colagrossi et al. 2021, "GNC for 6DOF rendezvous in cislunar multi-body environment").
//! No FMI here: the FMUs and the harness both build on this crate.

pub mod attitude;
pub mod constants;
pub mod cr3bp;
pub mod docking;
pub mod earth;
pub mod eigen;
pub mod ephemeris;
pub mod forces;
pub mod frames;
pub mod holding;
pub mod integrate;
pub mod periodic;
pub mod plant;
pub mod regular_file;
pub mod relative;
pub mod spacecraft;
pub mod targeting;
pub mod tracking;
pub mod transition;
pub mod variational;

/// Time-tagged position–velocity states `(t s, [r m, v m/s])` sampled along a trajectory.
pub type StateSamples = Vec<(f64, nalgebra::Vector6<f64>)>;
