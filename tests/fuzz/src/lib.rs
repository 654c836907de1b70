//! Fuzzing and soak of the FMI 2.0 C API of the packed FMUs (issue 12 items 3 and 6; docs/fmi.md §Fuzzing and
//! soak).
//!
//! - [`target`]: an unpacked `.fmu`, its library and the raw `fmi2*` function pointers;
//! - [`call`], [`gen`]: call sequences as data, and their seeded generator;
//! - [`oracle`]: the state machine every status is checked against;
//! - [`exec`]: runs a sequence through the C API under the oracle;
//! - [`driver`]: worker children, crash and hang detection, shrinking, reproducers;
//! - [`soak`]: the instantiate → … → free cycle and resident memory.

pub mod call;
pub mod driver;
pub mod exec;
pub mod gen;
pub mod oracle;
pub mod soak;
pub mod target;
