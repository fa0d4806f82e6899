//! TODO: accumulator (being written).
