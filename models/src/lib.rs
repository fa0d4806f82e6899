//! `uavtrack-models`: the math of uavtrack as a plain Rust library.
//!
//! Everything a controller or plant needs — the nonlinear multirotor plant, its
//! linearization, target motion prediction, the minimum-altitude reference, the
//! condensed MPC, target rejection, camera geometry, the homography visual servo —
//! lives here and is testable without loading a shared library.
//!
//! - [`tracking`]: multi-target tracking from a multirotor (Miller & Rogers 2015), one
//!   file per section of the paper (see its module docs for the table and the
//!   dependency order);
//! - [`servo`]: camera-independent homography visual servo tracking (Mehta & Dixon);
//! - [`qp`]: the QP layer — dense convex QPs behind the [`qp::QpSolver`] trait, a dual
//!   active-set solver and a reused Clarabel solver — which the tracking MPC
//!   formulates its problems for;
//! - [`frames`]: the leaf every module may use: rotation conventions and the ground
//!   geometry of a camera (ray to ground, the nadir footprint, computed once);
//! - [`error`]: the [`SettingsError`] of every settings struct's `validate()`;
//! - [`state`]: saving and restoring the state of the stateful parts (an FMU's
//!   serialized FMU state), bounded by the settings, never by the run's length.
//!
//! Architecture invariant: this crate knows nothing about FMI, MCAP or files. It does
//! no I/O and holds no global state; randomness comes only from a seeded generator
//! handed in by the caller.
//!
//! Frames ([`frames`]): the inertial frame I is flat-Earth, **z up**, x east, y north.
//! The body frame B is reached from I by pitch θ about J_I, then roll φ about I_B; yaw
//! is zero. Units are SI; angles are radians.
//!
//! # Example: a closed loop
//!
//! ```
//! use uavtrack_models::tracking::sim::{ClosedLoopSettings, ScoreOptions, run, score};
//! use uavtrack_models::tracking::targets::{SyntheticSettings, SyntheticTargets};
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
//! use uavtrack_models::tracking::plant::PlantState;
//! use uavtrack_models::tracking::targets::Measurement;
//! use uavtrack_models::tracking::tracker::{Tracker, TrackerSettings};
//!
//! let mut tracker = Tracker::new(TrackerSettings::default()).unwrap();
//! let vehicle = PlantState::hover_at([0.0, 0.0, 30.0]);
//! let seen = [Measurement { id: 7, t_s: 0.0, pos_m: [12.0, -3.0] }];
//! let out = tracker.step(0.0, &vehicle, &seen);
//! assert!(out.command.thrust.is_finite());
//! ```

pub mod error;
pub mod frames;
pub mod qp;
pub mod servo;
pub mod state;
pub mod tracking;

pub use error::SettingsError;
