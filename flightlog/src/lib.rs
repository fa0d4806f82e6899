//! The flight-log format, defined once for the recorder and the analyzer: topics, schema
//! names, frames and the message types (`docs/flight-log.md`).
//!
//! What it must not know: MCAP (no writer, no reader: `uavtrack-recorder` writes and
//! `uavtrack-analyzer` reads these types), FMI, the master, the command line.
//!
//! Every channel is JSON-encoded (`message_encoding = "json"`) with a `jsonschema` schema
//! generated from the Rust type below ([`schema_json`]), so a reader that has never seen the
//! project can decode and validate every message. Foxglove's well-known schemas keep their
//! names (`foxglove.PoseInFrame`, …) and field names, so Foxglove's panels open them without
//! configuration; the project's own schemas are named `uavtrack.*`.
//!
//! Conventions:
//! - Time: simulation time; `log_time` = `publish_time` = nanoseconds since the start of the
//!   run, and every message's `timestamp` is the same instant ([`Timestamp::from_seconds`]).
//! - World frame [`FRAME_WORLD`]: z up, x east, y north, meters. The vehicle frame
//!   [`FRAME_VEHICLE`] is the body frame (x forward = east at zero yaw, z up). Camera frames
//!   use Foxglove's optical convention: +x right, +y down, +z forward along the optical axis.
//! - Angles in radians, positions in meters, pixels with the origin at the top-left corner of
//!   the top-left pixel, u to the right and v down.
//!
//! The Foxglove types deserialize with `#[serde(default)]` on every field, so the analyzer
//! reads JSON written by other tools that omit fields.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// World frame id (z up, x east, y north).
pub const FRAME_WORLD: &str = "world";
/// Vehicle body frame id (tracking runs).
pub const FRAME_VEHICLE: &str = "vehicle";
/// Tracking camera frame id (optical convention).
pub const FRAME_CAMERA: &str = "camera";
/// Servo: live camera frame id (optical convention).
pub const FRAME_CAMERA_LIVE: &str = "camera_live";
/// Servo: teaching (desired) camera frame id (optical convention).
pub const FRAME_CAMERA_DESIRED: &str = "camera_desired";

/// Topic names and their schemas.
pub mod topics {
    /// `foxglove.FrameTransforms`: world→vehicle, vehicle→camera (tracking); world→camera_live,
    /// world→camera_desired (servo).
    pub const TF: &str = "/tf";
    /// `foxglove.PoseInFrame`: the vehicle pose in world.
    pub const VEHICLE_POSE: &str = "/vehicle/pose";
    /// `uavtrack.VehicleState`: velocities, attitude, thrust, commands.
    pub const VEHICLE_STATE: &str = "/vehicle/state";
    /// `foxglove.CameraCalibration`: intrinsics of the (live) camera.
    pub const CAMERA_CALIBRATION: &str = "/camera/calibration";
    /// `foxglove.CameraCalibration`: intrinsics of the teaching camera (servo runs).
    pub const CAMERA_DESIRED_CALIBRATION: &str = "/camera/desired/calibration";
    /// `uavtrack.Targets`: ground truth of every target slot.
    pub const TARGETS_TRUTH: &str = "/targets/truth";
    /// `uavtrack.TargetMeasurements`: what the controller was given.
    pub const TARGETS_MEASURED: &str = "/targets/measured";
    /// `uavtrack.TrackerStatus`.
    pub const TRACKER_STATUS: &str = "/tracker/status";
    /// `foxglove.SceneUpdate`: targets, footprint, reference point.
    pub const SCENE: &str = "/scene";
    /// `uavtrack.ServoFeatures`.
    pub const SERVO_FEATURES: &str = "/servo/features";
    /// `uavtrack.ServoState`.
    pub const SERVO_STATE: &str = "/servo/state";
    /// `uavtrack.ServoCalibration`: gains and calibration guesses (once, at t = 0).
    pub const SERVO_CALIBRATION: &str = "/servo/calibration";
    /// `foxglove.ImageAnnotations`: current vs desired features.
    pub const CAMERA_ANNOTATIONS: &str = "/camera/annotations";
    /// `foxglove.PoseInFrame`: ground-truth pose of the live camera.
    pub const CAMERA_POSE_LIVE: &str = "/camera/pose/live";
    /// `foxglove.PoseInFrame`: ground-truth pose of the teaching camera.
    pub const CAMERA_POSE_DESIRED: &str = "/camera/pose/desired";
}

/// Metadata record names and attachment names.
pub mod records {
    /// Metadata record describing the run: `scenario_name`, `scenario_kind`, `seed`,
    /// `software_version`, `fmi_version`, `start_time_s`, `stop_time_s`, `step_s`,
    /// `fmus` (comma list of instance names).
    pub const RUN_METADATA: &str = "uavtrack.run";
    /// Prefix of one metadata record per FMU instance (`uavtrack.fmu.<instance>`): `model_identifier`,
    /// `fmi_version`, `instantiation_token`, `path`, `step_s`, and `param.<name>` for every
    /// parameter value. (`path` is the archive's file name, e.g. `tracker.fmu`: the
    /// directory depends on the machine and a log must not.)
    pub const FMU_METADATA_PREFIX: &str = "uavtrack.fmu.";
    /// Metadata record written when the run has finished (after the last message):
    /// `samples` (snapshots recorded), `messages`, `nonfinite_values` (FMU outputs that were
    /// NaN or infinite, logged as 0 because JSON numbers cannot hold them), `end_time_s`.
    /// Absent in a log whose run did not finish.
    pub const RUN_END_METADATA: &str = "uavtrack.run.end";
    /// Attachment holding the resolved scenario (media type `application/toml`).
    pub const SCENARIO_ATTACHMENT: &str = "scenario.toml";
}

/// A message type with a schema name.
pub trait Message: Serialize + JsonSchema {
    /// The MCAP schema name (e.g. `foxglove.PoseInFrame`).
    const SCHEMA_NAME: &'static str;
}

/// The `jsonschema` text (draft 2020-12) of a message type, as embedded in the log.
#[must_use]
pub fn schema_json<T: JsonSchema>() -> String {
    let schema = schemars::schema_for!(T);
    serde_json::to_string(&schema).expect("a generated schema is valid JSON")
}

// ---------------------------------------------------------------- Foxglove well-known types

/// `foxglove.Timestamp`-compatible time (seconds and nanoseconds).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(default)]
pub struct Timestamp {
    /// Whole seconds.
    pub sec: u32,
    /// Nanoseconds, 0 ≤ nsec < 1e9.
    pub nsec: u32,
}

impl Timestamp {
    /// From log-time nanoseconds.
    #[must_use]
    pub fn from_nanos(ns: u64) -> Self {
        Self { sec: (ns / 1_000_000_000) as u32, nsec: (ns % 1_000_000_000) as u32 }
    }
    /// The log time of a simulation time: nanoseconds, rounded to nearest (negative → 0).
    #[must_use]
    pub fn nanos_of_seconds(t_s: f64) -> u64 {
        if t_s.is_finite() && t_s > 0.0 { (t_s * 1e9).round() as u64 } else { 0 }
    }
    /// From simulation seconds (see [`Timestamp::nanos_of_seconds`]).
    #[must_use]
    pub fn from_seconds(t_s: f64) -> Self {
        Self::from_nanos(Self::nanos_of_seconds(t_s))
    }
    /// Nanoseconds.
    #[must_use]
    pub fn as_nanos(&self) -> u64 {
        u64::from(self.sec) * 1_000_000_000 + u64::from(self.nsec)
    }
    /// Seconds.
    #[must_use]
    pub fn as_seconds(&self) -> f64 {
        f64::from(self.sec) + f64::from(self.nsec) * 1e-9
    }
}

/// `foxglove.Vector3`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default)]
pub struct Vector3 {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
    pub z: f64,
}

/// `foxglove.Quaternion` (Hamilton, w scalar).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default)]
pub struct Quaternion {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
    pub z: f64,
    /// w (scalar part).
    pub w: f64,
}

impl Default for Quaternion {
    fn default() -> Self {
        Self { x: 0.0, y: 0.0, z: 0.0, w: 1.0 }
    }
}

/// `foxglove.Pose`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default)]
pub struct Pose {
    /// Position, m.
    pub position: Vector3,
    /// Orientation.
    pub orientation: Quaternion,
}

/// `foxglove.PoseInFrame`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default)]
pub struct PoseInFrame {
    /// Time of the pose.
    pub timestamp: Timestamp,
    /// Frame the pose is expressed in.
    pub frame_id: String,
    /// The pose.
    pub pose: Pose,
}
impl Message for PoseInFrame {
    const SCHEMA_NAME: &'static str = "foxglove.PoseInFrame";
}

/// `foxglove.FrameTransform`: the pose of `child_frame_id` in `parent_frame_id`
/// (p_parent = rotation · p_child + translation).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default)]
pub struct FrameTransform {
    /// Time of the transform.
    pub timestamp: Timestamp,
    /// Parent frame.
    pub parent_frame_id: String,
    /// Child frame.
    pub child_frame_id: String,
    /// Child origin in the parent frame, m.
    pub translation: Vector3,
    /// Child orientation in the parent frame.
    pub rotation: Quaternion,
}

/// `foxglove.FrameTransforms`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default)]
pub struct FrameTransforms {
    /// The transforms.
    pub transforms: Vec<FrameTransform>,
}
impl Message for FrameTransforms {
    const SCHEMA_NAME: &'static str = "foxglove.FrameTransforms";
}

/// `foxglove.CameraCalibration` (pinhole; `K`, `R`, `P` row-major).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default)]
#[allow(non_snake_case)]
pub struct CameraCalibration {
    /// Time of the calibration.
    pub timestamp: Timestamp,
    /// Camera frame (optical convention).
    pub frame_id: String,
    /// Image width, px.
    pub width: u32,
    /// Image height, px.
    pub height: u32,
    /// Distortion model name (`plumb_bob`; all `D` zero: no distortion).
    pub distortion_model: String,
    /// Distortion coefficients.
    pub D: Vec<f64>,
    /// Intrinsic matrix, 3×3 row-major.
    pub K: Vec<f64>,
    /// Rectification matrix, 3×3 row-major (identity).
    pub R: Vec<f64>,
    /// Projection matrix, 3×4 row-major.
    pub P: Vec<f64>,
}
impl Message for CameraCalibration {
    const SCHEMA_NAME: &'static str = "foxglove.CameraCalibration";
}

/// `foxglove.Color`, components in [0, 1].
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default)]
pub struct Color {
    /// Red.
    pub r: f64,
    /// Green.
    pub g: f64,
    /// Blue.
    pub b: f64,
    /// Alpha.
    pub a: f64,
}

/// `foxglove.Duration`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(default)]
pub struct Duration {
    /// Seconds.
    pub sec: i32,
    /// Nanoseconds.
    pub nsec: u32,
}

/// `foxglove.Point2`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default)]
pub struct Point2 {
    /// x (pixels: u).
    pub x: f64,
    /// y (pixels: v).
    pub y: f64,
}

/// `foxglove.Point3`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default)]
pub struct Point3 {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
    pub z: f64,
}

/// `foxglove.KeyValuePair`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default)]
pub struct KeyValuePair {
    /// Key.
    pub key: String,
    /// Value.
    pub value: String,
}

/// `foxglove.SpherePrimitive`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default)]
pub struct SpherePrimitive {
    /// Center and orientation.
    pub pose: Pose,
    /// Size along each axis, m.
    pub size: Vector3,
    /// Color.
    pub color: Color,
}

/// `foxglove.LinePrimitive` (`type`: 0 strip, 1 loop, 2 list).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default)]
pub struct LinePrimitive {
    /// 0 = LINE_STRIP, 1 = LINE_LOOP, 2 = LINE_LIST.
    #[serde(rename = "type")]
    pub line_type: i32,
    /// Origin of the points.
    pub pose: Pose,
    /// Thickness (m, or px when `scale_invariant`).
    pub thickness: f64,
    /// Thickness in screen pixels instead of meters.
    pub scale_invariant: bool,
    /// Points.
    pub points: Vec<Point3>,
    /// Color of the whole line.
    pub color: Color,
    /// Per-point colors (empty: use `color`).
    pub colors: Vec<Color>,
    /// Indices into `points` (empty: all in order).
    pub indices: Vec<u32>,
}

/// `foxglove.TextPrimitive`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default)]
pub struct TextPrimitive {
    /// Position and orientation.
    pub pose: Pose,
    /// Always face the camera.
    pub billboard: bool,
    /// Font size (m, or px when `scale_invariant`).
    pub font_size: f64,
    /// Font size in screen pixels.
    pub scale_invariant: bool,
    /// Color.
    pub color: Color,
    /// Text.
    pub text: String,
}

/// `foxglove.SceneEntity` (only the primitive kinds the project draws are typed; the other
/// arrays are written empty and read as raw JSON).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default)]
pub struct SceneEntity {
    /// Time of the entity.
    pub timestamp: Timestamp,
    /// Frame the primitives are in.
    pub frame_id: String,
    /// Entity id (replaces an entity with the same id).
    pub id: String,
    /// Lifetime (zero: until replaced or deleted).
    pub lifetime: Duration,
    /// Follow the frame when it moves.
    pub frame_locked: bool,
    /// Metadata shown in the panel.
    pub metadata: Vec<KeyValuePair>,
    /// Arrows (unused).
    pub arrows: Vec<serde_json::Value>,
    /// Cubes (unused).
    pub cubes: Vec<serde_json::Value>,
    /// Spheres.
    pub spheres: Vec<SpherePrimitive>,
    /// Cylinders (unused).
    pub cylinders: Vec<serde_json::Value>,
    /// Lines.
    pub lines: Vec<LinePrimitive>,
    /// Triangles (unused).
    pub triangles: Vec<serde_json::Value>,
    /// Texts.
    pub texts: Vec<TextPrimitive>,
    /// Models (unused).
    pub models: Vec<serde_json::Value>,
}

/// `foxglove.SceneEntityDeletion` (`type`: 0 matching id, 1 all).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default)]
pub struct SceneEntityDeletion {
    /// Time of the deletion.
    pub timestamp: Timestamp,
    /// 0 = MATCHING_ID, 1 = ALL.
    #[serde(rename = "type")]
    pub deletion_type: i32,
    /// Id to delete.
    pub id: String,
}

/// `foxglove.SceneUpdate`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default)]
pub struct SceneUpdate {
    /// Deletions.
    pub deletions: Vec<SceneEntityDeletion>,
    /// Entities.
    pub entities: Vec<SceneEntity>,
}
impl Message for SceneUpdate {
    const SCHEMA_NAME: &'static str = "foxglove.SceneUpdate";
}

/// `foxglove.CircleAnnotation`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default)]
pub struct CircleAnnotation {
    /// Time.
    pub timestamp: Timestamp,
    /// Center, px.
    pub position: Point2,
    /// Diameter, px.
    pub diameter: f64,
    /// Outline thickness, px.
    pub thickness: f64,
    /// Fill color.
    pub fill_color: Color,
    /// Outline color.
    pub outline_color: Color,
}

/// `foxglove.PointsAnnotation` (`type`: 1 points, 2 loop, 3 strip, 4 list).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default)]
pub struct PointsAnnotation {
    /// Time.
    pub timestamp: Timestamp,
    /// 0 unknown, 1 POINTS, 2 LINE_LOOP, 3 LINE_STRIP, 4 LINE_LIST.
    #[serde(rename = "type")]
    pub points_type: i32,
    /// Points, px.
    pub points: Vec<Point2>,
    /// Outline color.
    pub outline_color: Color,
    /// Per-point outline colors.
    pub outline_colors: Vec<Color>,
    /// Fill color.
    pub fill_color: Color,
    /// Thickness, px.
    pub thickness: f64,
}

/// `foxglove.TextAnnotation`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default)]
pub struct TextAnnotation {
    /// Time.
    pub timestamp: Timestamp,
    /// Anchor, px.
    pub position: Point2,
    /// Text.
    pub text: String,
    /// Font size, px.
    pub font_size: f64,
    /// Text color.
    pub text_color: Color,
    /// Background color.
    pub background_color: Color,
}

/// `foxglove.ImageAnnotations`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default)]
pub struct ImageAnnotations {
    /// Circles.
    pub circles: Vec<CircleAnnotation>,
    /// Points and polylines.
    pub points: Vec<PointsAnnotation>,
    /// Texts.
    pub texts: Vec<TextAnnotation>,
}
impl Message for ImageAnnotations {
    const SCHEMA_NAME: &'static str = "foxglove.ImageAnnotations";
}

// ---------------------------------------------------------------- project schemas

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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn timestamp_round_trips_nanoseconds() {
        for ns in [0u64, 1, 999_999_999, 1_000_000_000, 123_456_789_012] {
            assert_eq!(Timestamp::from_nanos(ns).as_nanos(), ns);
        }
        // 0.1 s steps land on whole nanoseconds (rounded, not truncated).
        assert_eq!(Timestamp::nanos_of_seconds(0.1 * 3.0), 300_000_000);
        assert_eq!(Timestamp::nanos_of_seconds(-1.0), 0);
        assert_eq!(Timestamp::nanos_of_seconds(f64::NAN), 0);
    }

    #[test]
    fn schemas_are_objects_titled_after_the_type() {
        let s: serde_json::Value = serde_json::from_str(&schema_json::<PoseInFrame>()).unwrap();
        assert_eq!(s["type"], "object");
        assert!(s["properties"]["pose"].is_object());
        let s: serde_json::Value = serde_json::from_str(&schema_json::<Targets>()).unwrap();
        assert!(s["properties"]["targets"].is_object());
    }

    #[test]
    fn foxglove_types_read_json_with_missing_fields() {
        let p: PoseInFrame =
            serde_json::from_str(r#"{"frame_id":"ned","pose":{"position":{"x":1}}}"#).unwrap();
        assert_eq!(p.frame_id, "ned");
        assert_eq!(p.pose.position.x, 1.0);
        assert_eq!(p.pose.orientation.w, 1.0);
    }
}
