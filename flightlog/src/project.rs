//! The project's own message types (`uavtrack.*`): target truth and measurements, vehicle
//! state, tracker status, the servo's features, state and calibration.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use crate::Message;
// In scope for the doc links [`FRAME_WORLD`]: a path inside the link would change the JSON
// schemas the logs embed (they are generated from these doc comments).
#[allow(unused_imports)]
use crate::FRAME_WORLD;
use crate::foxglove::*;

/// Ground truth of one target slot.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct TargetTruth {
    /// Slot index (0-based) in the FMUs' target arrays.
    pub slot: u32,
    /// Target id (stable across the run; −1 for an empty slot).
    pub id: i64,
    /// `walk`, `bike`, `car` or `other`.
    pub kind: String,
    /// Whether the slot holds a present target at this time.
    pub valid: bool,
    /// East position in world, m.
    pub x_m: f64,
    /// North position in world, m.
    pub y_m: f64,
    /// Height in world, m (ground targets: 0).
    pub z_m: f64,
    /// East velocity, m/s.
    pub vx_m_s: f64,
    /// North velocity, m/s.
    pub vy_m_s: f64,
}

/// `uavtrack.Targets`: every target slot's ground truth at one time.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct Targets {
    /// Time.
    pub timestamp: Timestamp,
    /// Frame of the positions ([`FRAME_WORLD`]).
    pub frame_id: String,
    /// One entry per slot (valid or not).
    pub targets: Vec<TargetTruth>,
}
impl Message for Targets {
    const SCHEMA_NAME: &'static str = "uavtrack.Targets";
}

/// What the controller was given for one slot.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct TargetMeasurement {
    /// Slot index.
    pub slot: u32,
    /// Target id (−1: empty slot).
    pub id: i64,
    /// Whether a measurement is available (false: dropped or absent).
    pub measured: bool,
    /// Measured east position, m (noisy).
    pub x_m: f64,
    /// Measured north position, m (noisy).
    pub y_m: f64,
    /// Time the measurement was taken, s (may lag the message time).
    pub t_meas_s: f64,
}

/// `uavtrack.TargetMeasurements`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct TargetMeasurements {
    /// Time.
    pub timestamp: Timestamp,
    /// Frame of the positions ([`FRAME_WORLD`]).
    pub frame_id: String,
    /// One entry per slot.
    pub targets: Vec<TargetMeasurement>,
}
impl Message for TargetMeasurements {
    const SCHEMA_NAME: &'static str = "uavtrack.TargetMeasurements";
}

/// `uavtrack.VehicleState`: the multirotor's state and the commands it received.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct VehicleState {
    /// Time.
    pub timestamp: Timestamp,
    /// Position in world, m.
    pub position_m: Vector3,
    /// Velocity in world, m/s.
    pub velocity_m_s: Vector3,
    /// Roll angle, rad.
    pub roll_rad: f64,
    /// Pitch angle, rad.
    pub pitch_rad: f64,
    /// Normalized thrust (1 = hover).
    pub thrust: f64,
    /// Commanded roll, rad.
    pub roll_cmd_rad: f64,
    /// Commanded pitch, rad.
    pub pitch_cmd_rad: f64,
    /// Commanded normalized thrust.
    pub thrust_cmd: f64,
    /// Wind acting on the vehicle, m/s (world).
    pub wind_m_s: Vector3,
    /// Gimbal roll angle, rad (0 for a fixed camera).
    pub gimbal_roll_rad: f64,
    /// Gimbal pitch angle, rad (0 for a fixed camera).
    pub gimbal_pitch_rad: f64,
}
impl Message for VehicleState {
    const SCHEMA_NAME: &'static str = "uavtrack.VehicleState";
}

/// `uavtrack.TrackerStatus`: the tracker's view of the world at one time (its claims; the
/// analyzer recomputes in-view from truth).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct TrackerStatus {
    /// Time.
    pub timestamp: Timestamp,
    /// Reference position (world), m.
    pub reference_m: Vector3,
    /// Minimum altitude that fits the tracked targets' predictions, m.
    pub z_required_m: f64,
    /// Altitude band index of the linear model in use.
    pub band: i64,
    /// Ids of tracked targets.
    pub tracked_ids: Vec<i64>,
    /// Ids of rejected targets.
    pub rejected_ids: Vec<i64>,
    /// Ids the tracker predicts in view.
    pub predicted_in_view_ids: Vec<i64>,
    /// MPC status code (the tracker FMU's `mpc_status`).
    pub mpc_status: i64,
    /// MPC status as text.
    pub mpc_status_text: String,
    /// Active constraints at the MPC solution.
    pub active_constraints: i64,
    /// Fallbacks used so far (cumulative).
    pub fallback_count: i64,
    /// Rejection events so far (cumulative).
    pub rejection_events: i64,
    /// Estimated wind (world), m/s.
    pub wind_estimate_m_s: Vector3,
    /// Commanded roll, rad.
    pub roll_cmd_rad: f64,
    /// Commanded pitch, rad.
    pub pitch_cmd_rad: f64,
    /// Commanded normalized thrust.
    pub thrust_cmd: f64,
    /// Roll/pitch/thrust limits reached by the command (saturation).
    pub saturated: bool,
}
impl Message for TrackerStatus {
    const SCHEMA_NAME: &'static str = "uavtrack.TrackerStatus";
}

/// One feature of the servo at one time.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct ServoFeature {
    /// Feature index.
    pub index: u32,
    /// Current pixel u, px.
    pub u_px: f64,
    /// Current pixel v, px.
    pub v_px: f64,
    /// Desired pixel u (teaching sequence at this time), px.
    pub desired_u_px: f64,
    /// Desired pixel v, px.
    pub desired_v_px: f64,
    /// Reference pixel u (the reference image p*), px.
    pub reference_u_px: f64,
    /// Reference pixel v, px.
    pub reference_v_px: f64,
    /// The point is in front of the live camera.
    pub in_front: bool,
    /// The current pixel is inside the image.
    pub in_image: bool,
}

/// `uavtrack.ServoFeatures`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct ServoFeatures {
    /// Time.
    pub timestamp: Timestamp,
    /// One entry per feature.
    pub features: Vec<ServoFeature>,
}
impl Message for ServoFeatures {
    const SCHEMA_NAME: &'static str = "uavtrack.ServoFeatures";
}

/// `uavtrack.ServoState`: the servo's errors, commands and homography diagnostics.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct ServoState {
    /// Time.
    pub timestamp: Timestamp,
    /// Translation error ê_v (dimensionless: extended image coordinates).
    pub e_v: Vector3,
    /// ‖ê_v‖.
    pub e_v_norm: f64,
    /// Rotation error ẽ_ωn, rad.
    pub e_wn_rad: Vector3,
    /// ‖ẽ_ωn‖, rad.
    pub e_wn_norm_rad: f64,
    /// Commanded linear velocity (live camera frame), m/s.
    pub v_c_m_s: Vector3,
    /// Commanded angular velocity (live camera frame), rad/s.
    pub w_c_rad_s: Vector3,
    /// Translation gain k_v, 1/s.
    pub k_v: f64,
    /// Rotation gain k_ω, 1/s.
    pub k_w: f64,
    /// Estimated depth of feature 1, m.
    pub z1_hat_m: f64,
    /// Servo status code (the servo FMU's `status`; 0 = ok).
    pub status: i64,
    /// Status as text.
    pub status_text: String,
    /// Homography status code.
    pub homography_status: i64,
    /// Condition number of the live homography estimate.
    pub live_h_condition: f64,
    /// Condition number of the desired homography estimate.
    pub desired_h_condition: f64,
    /// Decomposition solutions (live).
    pub live_solutions: i64,
    /// Physically valid decomposition solutions (live).
    pub live_valid_solutions: i64,
    /// Decomposition solutions (desired).
    pub desired_solutions: i64,
    /// Physically valid decomposition solutions (desired).
    pub desired_valid_solutions: i64,
    /// The live homography was classified as pure rotation.
    pub live_pure_rotation: bool,
}
impl Message for ServoState {
    const SCHEMA_NAME: &'static str = "uavtrack.ServoState";
}

/// Pinhole intrinsics (the servo's calibration guesses).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct Intrinsics {
    /// Focal length along u, px.
    pub fx_px: f64,
    /// Focal length along v, px.
    pub fy_px: f64,
    /// Skew, px.
    pub skew_px: f64,
    /// Principal point u, px.
    pub cx_px: f64,
    /// Principal point v, px.
    pub cy_px: f64,
}

/// `uavtrack.ServoCalibration`: the servo's gains and calibration guesses, with the true
/// intrinsics of both cameras (for the analyzer's recomputation and the residual theory).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct ServoCalibration {
    /// Time (t = 0).
    pub timestamp: Timestamp,
    /// Translation gain k_v, 1/s.
    pub k_v: f64,
    /// Rotation gain k_ω, 1/s.
    pub k_w: f64,
    /// Guess of the reference depth Z₁*, m.
    pub z1_star_hat_m: f64,
    /// Guess Â of the live camera's intrinsics.
    pub a_hat: Intrinsics,
    /// Guess Â_d of the teaching camera's intrinsics.
    pub a_d_hat: Intrinsics,
    /// True live intrinsics A.
    pub a_true: Intrinsics,
    /// True teaching intrinsics A_d.
    pub a_d_true: Intrinsics,
}
impl Message for ServoCalibration {
    const SCHEMA_NAME: &'static str = "uavtrack.ServoCalibration";
}
