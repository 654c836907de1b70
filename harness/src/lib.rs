//! harness: the Rust FMI 2.0 master of cislunar-gnc.
//!
//! - [`fmi`]: a thin FMI 2.0 Co-Simulation importer (load an `.fmu`, instantiate, step,
//!   get/set values and FMU states, collect the FMU's log).

pub mod fmi;
