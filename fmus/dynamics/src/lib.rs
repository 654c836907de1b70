//! CislunarDynamics FMU (placeholder until written).
