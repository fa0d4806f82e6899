//! Foxglove's well-known message types (`foxglove.*`): their schema names and field names,
//! so Foxglove's panels open the log without configuration; every field `#[serde(default)]`
//! so JSON written by other tools that omit fields reads too.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use crate::Message;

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

/// `foxglove.Log`: a text message (`level`: 0 unknown, 1 debug, 2 info, 3 warning, 4 error,
/// 5 fatal).
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(default)]
pub struct Log {
    /// Time of the message.
    pub timestamp: Timestamp,
    /// Level (0 unknown … 5 fatal).
    pub level: u8,
    /// The text.
    pub message: String,
    /// Name of the source.
    pub name: String,
    /// Source file.
    pub file: String,
    /// Source line.
    pub line: u32,
}
impl Message for Log {
    const SCHEMA_NAME: &'static str = "foxglove.Log";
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
