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
//!
//! # Example: a closed loop
//!
//! ```
//! use uavtrack_models::sim::{ClosedLoopSettings, ScoreOptions, run, score};
//! use uavtrack_models::targets::{SyntheticSettings, SyntheticTargets};
//!
//! let settings = ClosedLoopSettings { duration_s: 20.0, ..ClosedLoopSettings::default() };
//! let walkers = SyntheticSettings { count: 5, roam_radius_m: Some(20.0), ..SyntheticSettings::default() };
//! let mut targets = SyntheticTargets::new(walkers, 42).unwrap();
//! let result = run(&settings, &mut targets).unwrap();
//! let s = score(&result, &ScoreOptions { from_s: 10.0, z_floor_m: 10.0, ..Default::default() });
//! assert!(s.all_in_view_frac > 0.9);
//! println!("all in view {:.1} %, altitude {:.1} m", 100.0 * s.all_in_view_frac, s.mean_altitude_m);
//! ```
//!
//! # Example: one tracker step
//!
//! ```
//! use uavtrack_models::plant::PlantState;
//! use uavtrack_models::targets::Measurement;
//! use uavtrack_models::tracker::{Tracker, TrackerSettings};
//!
//! let mut tracker = Tracker::new(TrackerSettings::default()).unwrap();
//! let vehicle = PlantState::hover_at([0.0, 0.0, 30.0]);
//! let seen = [Measurement { id: 7, t_s: 0.0, pos_m: [12.0, -3.0] }];
//! let out = tracker.step(0.0, &vehicle, &seen);
//! assert!(out.command.thrust.is_finite());
//! ```

pub mod accumulator;
pub mod camera;
pub mod error;
pub mod linear;
pub mod mpc;
pub mod particles;
pub mod plant;
pub mod reference;
pub mod rejection;
pub mod servo;
pub mod sim;
pub mod target_motion;
pub mod targets;
pub mod tracker;

pub use error::SettingsError;
