//! TODO: reference (being written).
