//! The FMI 2.0 Co-Simulation adapter: the 34 `fmi2*` C functions for [`crate::Dahlquist`].
fmi2::export_fmi2_cs!(crate::Dahlquist);
