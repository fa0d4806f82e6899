//! Unit tests of the safe core.
