//! Multi-target tracking from a multirotor (Miller & Rogers, JAIS 2015): one camera,
//! several moving ground targets, the lowest altitude that keeps them all in view.
//!
//! The files follow the paper (Sec. II, "Problem formulation") and the spec
//! (`tracking.md`):
//!
//! | module | paper | spec | contents |
//! |---|---|---|---|
//! | [`plant`] | Eqs. 1, 3, 5–7 | §1 | the nonlinear 5-DOF plant, RK4 |
//! | [`rigid_body`] | Eqs. 1–5 | §1 | the 6-DOF rigid body with its inner loop: the truth plant |
//! | [`identify`] | Sec. III | §1 | the lag model's constants fitted to the rigid body's step responses |
//! | [`dryden`] | — | — | Dryden turbulence (MIL-F-8785C low altitude), seeded |
//! | [`camera`] | Eqs. 6–7 | §1 | mounting, field of view, exact in-view test, footprint |
//! | [`linear`] | Eqs. 9–22 | §2 | the linear model about hover, ZOH, altitude bands |
//! | [`target_motion`] | Eqs. 23–26 | §3 | constant-acceleration target motion, closed form |
//! | [`accumulator`] | (omitted) | §3 | motion estimates from a target's measured positions |
//! | [`ca_filter`] | (omitted) | §3 | the accumulator's constant-acceleration Kalman filter (noisy measurements) |
//! | [`particles`] | Eqs. 27–31 | §3 | particle prediction over the horizon |
//! | [`reference`] | Sec. II.D | §4 | the minimum-altitude reference |
//! | [`mpc`] | Sec. II.E | §5 | the condensed MPC: prediction, constraints, cost, plan |
//! | [`rejection`] | (after the extract) | §6 | rejection and re-admission of rogue targets |
//! | [`tracker`] | Fig. 1 | §3–§6 | the controller: the above, once per control period |
//! | [`targets`] | — | §7 | ground truth sources and the measurement model |
//! | [`sim`] | — | — | the pure-Rust closed loop and its truth-based scores |
//!
//! **Dependencies** go one way, down this list, and never in a circle:
//!
//! ```text
//! crate::frames, crate::error      leaves: rotations, ground geometry, SettingsError
//! plant        → frames
//! rigid_body   → frames, plant            (its pose is a PlantState)
//! identify     → rigid_body, plant
//! dryden                                  (no crate module)
//! camera       → frames, plant            (a PlantState is a camera pose)
//! linear       → plant, camera            (LinearParams from PlantParams; the mount
//!                                          picks the outputs)
//! target_motion, targets                  (no crate module)
//! ca_filter                              (no crate module)
//! accumulator  → target_motion, ca_filter
//! particles    → accumulator, target_motion
//! reference    → frames
//! rejection    → reference
//! mpc          → linear, crate::qp        (the formulation; solving is the QP layer's)
//! tracker      → all of the above but sim
//! sim          → tracker, plant, camera, reference, targets
//! ```
//!
//! In particular the plant knows nothing of its linearization: [`linear`] derives its
//! constants from [`plant::PlantParams`] (`LinearParams::from`), and the camera
//! footprint is computed once, in [`crate::frames`], for the plant, the camera, the
//! reference and the scores.

pub mod accumulator;
pub mod ca_filter;
pub mod camera;
pub mod dryden;
pub mod identify;
pub mod linear;
pub mod mpc;
pub mod particles;
pub mod plant;
pub mod reference;
pub mod rejection;
pub mod rigid_body;
pub mod sim;
pub mod target_motion;
pub mod targets;
pub mod tracker;
