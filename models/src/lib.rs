//! `uavtrack-models`: the math of uavtrack as a plain Rust library.
//!
//! Everything a controller or plant needs — the nonlinear multirotor plant, its
//! linearization, target motion prediction, the minimum-altitude reference, the
//! condensed MPC, target rejection, camera geometry — lives here and is testable
//! without loading a shared library.
//!
//! Architecture invariant: this crate knows nothing about FMI, MCAP or files. It does
//! no I/O and holds no global state; randomness comes only from a seeded generator
//! handed in by the caller.
//!
//! Frames: the inertial frame I is flat-Earth, **z up**, x east, y north. The body
//! frame B is reached from I by pitch θ about J_I, then roll φ about I_B; yaw is zero.
//! Units are SI; angles are radians.

pub mod accumulator;
pub mod camera;
pub mod error;
pub mod linear;
pub mod mpc;
pub mod particles;
pub mod plant;
pub mod reference;
pub mod rejection;
pub mod sim;
pub mod target_motion;
pub mod targets;
pub mod tracker;

pub use error::SettingsError;
