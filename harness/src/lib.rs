//! harness (placeholder until written).
