//! TODO: sim (being written).
