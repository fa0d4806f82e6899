//! TODO: particles (being written).
