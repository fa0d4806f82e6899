//! TODO: tracker (being written).
