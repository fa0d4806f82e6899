//! TODO: targets (being written).
