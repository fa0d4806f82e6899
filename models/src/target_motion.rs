//! TODO: target_motion (being written).
