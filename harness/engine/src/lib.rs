//! cosim: an FMI 2.0 Co-Simulation engine (README.md): it loads FMUs, reads and writes SSP 1.0 system files, and
//! runs a system of FMUs to its stop time.
//!
//! - [`fmi`]: the importer (unpack an `.fmu` with limits, parse its modelDescription.xml, dlopen its binary,
//!   instantiate, step, get/set values and FMU states, collect its log).
//! - [`master`]: the master: a system ([`master::ssp::Ssd`], from an `.ssp`, an `.ssd` or a JSON system file) is
//!   built into a [`master::Plan`] and run by a [`master::System`], Gauss-Seidel or Jacobi, per-FMU step
//!   multiples, a communication-step schedule, late-joining FMUs on one time axis, system snapshots
//!   ([`master::Snapshot`]) and step rejection with rollback; [`master::Plan::delay_report`] says which inputs
//!   see values from t and which from t + h.
//!
//! It knows nothing of the FMUs it runs: the cislunar-gnc harness stands on it (harness/src), and its own
//! example (`examples/coupled.rs`) runs test FMUs that are not cislunar-gnc's.

pub mod fmi;
pub mod master;
