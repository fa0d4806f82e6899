//! Camera-independent homography visual servo tracking (Mehta & Dixon, teach by
//! showing): a camera must follow a trajectory recorded earlier as a sequence of images
//! by another camera, both calibrations known only approximately. Output: 6-DOF
//! velocity commands (v_c, ω_c) in the live camera frame. Math: `docs/servo.md`.
//!
//! - [`camera`]: pinhole camera, intrinsics A, pixel noise, image bounds.
//! - [`homography`]: normalized DLT, Ĥ = Â⁻¹ G Â, decomposition and selection.
//! - [`rotation`]: SO(3) exp/log robust near 0 and π.
//! - [`control`]: errors ê_v, ẽ_ωn, interaction matrices, the two laws, the controller.
//! - [`body`]: the 6-DOF camera body integrated on SO(3).
//! - [`teach`]: scripted teach trajectories, the taught sequence, desired rates.
//! - [`sim`]: the closed loop, teach then servo.
//!
//! Camera frame (this module): z optical axis, x image right, y image down.
//!
//! # Example: regulation to the reference image
//!
//! ```
//! use uavtrack_models::servo::sim::{ClosedLoopSettings, Scene, run};
//!
//! let settings = ClosedLoopSettings { duration_s: 8.0, ..ClosedLoopSettings::default() };
//! let result = run(&settings, &Scene::default()).unwrap();
//! let last = result.records.last().unwrap();
//! assert!(last.e_v_norm < 1e-2 && last.rot_err_rad < 1e-2);
//! ```

pub mod body;
pub mod camera;
pub mod control;
pub mod homography;
pub mod rotation;
pub mod sim;
pub mod teach;
