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
use serde::Serialize;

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

mod foxglove;
mod project;

pub use foxglove::*;
pub use project::*;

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
