//! FMI 2.0 Co-Simulation export layer (placeholder until written).
