//! TODO: rejection (being written).
