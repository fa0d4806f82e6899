//! TODO: mpc (being written).
