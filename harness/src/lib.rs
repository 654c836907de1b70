//! harness: the Rust FMI 2.0 master of cislunar-gnc.
//!
//! - [`fmi`]: a thin FMI 2.0 Co-Simulation importer (load an `.fmu`, instantiate, step,
//!   get/set values and FMU states, collect the FMU's log).
//! - [`orbit_run`]: the main job (default target and chaser over one NRHO period).
//! - [`plot`], [`results`]: PNG figures and CSV result files.

pub mod campaign;
pub mod design;
pub mod fmi;
pub mod guidance_nlp;
pub mod master;
pub mod orbit_run;
pub mod plot;
pub mod results;
