//! JPL SPK type-2 ephemerides (placeholder until written).
