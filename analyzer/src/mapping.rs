//! Topic mapping: where the analyzer finds each quantity, so logs from other tools whose
//! topics, frames or conventions differ can be analyzed. The defaults are the project's own
//! log format ([`crate::format::topics`]).

use std::path::PathBuf;

use crate::analyze::geometry::FrameConvention;
use crate::format::{FRAME_CAMERA, FRAME_VEHICLE, topics};

/// How the camera is mounted when the log has no vehicle→camera transform.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum CameraMount {
    /// Stabilized, looking straight down whatever the attitude; image right = east, image
    /// down = south.
    Nadir,
    /// Fixed to the body, looking along the body's down axis; image right = body forward.
    Body,
}

/// Where each quantity is found. Defaults: the project's topics and frames.
#[derive(Debug, Clone, PartialEq)]
pub struct Mapping {
    /// `foxglove.PoseInFrame` of the vehicle in the world (default `/vehicle/pose`). When the
    /// log has no such topic, the `/tf` transform whose child is `vehicle_frame` is used.
    pub pose_topic: String,
    /// `foxglove.FrameTransforms` (default `/tf`): vehicle→camera, and the vehicle pose when
    /// there is no pose topic.
    pub tf_topic: String,
    /// `foxglove.CameraCalibration` of the tracking camera (default `/camera/calibration`).
    pub calibration_topic: String,
    /// `uavtrack.Targets` ground truth (default `/targets/truth`).
    pub truth_topic: String,
    /// `uavtrack.TrackerStatus` (default `/tracker/status`).
    pub status_topic: String,
    /// `uavtrack.ServoState` (default `/servo/state`).
    pub servo_state_topic: String,
    /// `uavtrack.ServoCalibration` (default `/servo/calibration`).
    pub servo_calibration_topic: String,
    /// `uavtrack.ServoFeatures` (default `/servo/features`).
    pub servo_features_topic: String,
    /// Live camera ground-truth pose (default `/camera/pose/live`).
    pub camera_pose_live_topic: String,
    /// Desired camera ground-truth pose (default `/camera/pose/desired`).
    pub camera_pose_desired_topic: String,
    /// Vehicle frame id in `/tf` (default `vehicle`).
    pub vehicle_frame: String,
    /// Camera frame id in `/tf` (default `camera`).
    pub camera_frame: String,
    /// Convention of the world and body frames (default ENU).
    pub frame_convention: FrameConvention,
    /// Ground-truth targets from a CSV file `t_s,target_id,x_m,y_m,kind` instead of the truth
    /// topic (t_s in seconds since the log start; x east, y north, m).
    pub targets_csv: Option<PathBuf>,
    /// Camera fields of view (horizontal, vertical), rad, used when no calibration is logged
    /// (or always, when `force_camera` is set).
    pub camera_fov_rad: Option<(f64, f64)>,
    /// Camera mount used when there is no vehicle→camera transform (or always, when
    /// `force_camera` is set).
    pub camera_mount: Option<CameraMount>,
    /// Use `camera_fov_rad` / `camera_mount` even when the log has a calibration / transform.
    pub force_camera: bool,
}

impl Default for Mapping {
    fn default() -> Self {
        Self {
            pose_topic: topics::VEHICLE_POSE.into(),
            tf_topic: topics::TF.into(),
            calibration_topic: topics::CAMERA_CALIBRATION.into(),
            truth_topic: topics::TARGETS_TRUTH.into(),
            status_topic: topics::TRACKER_STATUS.into(),
            servo_state_topic: topics::SERVO_STATE.into(),
            servo_calibration_topic: topics::SERVO_CALIBRATION.into(),
            servo_features_topic: topics::SERVO_FEATURES.into(),
            camera_pose_live_topic: topics::CAMERA_POSE_LIVE.into(),
            camera_pose_desired_topic: topics::CAMERA_POSE_DESIRED.into(),
            vehicle_frame: FRAME_VEHICLE.into(),
            camera_frame: FRAME_CAMERA.into(),
            frame_convention: FrameConvention::Enu,
            targets_csv: None,
            camera_fov_rad: None,
            camera_mount: None,
            force_camera: false,
        }
    }
}

impl Mapping {
    /// Every topic the analyzer reads.
    #[must_use]
    pub fn topics(&self) -> Vec<String> {
        let mut t = vec![
            self.pose_topic.clone(),
            self.tf_topic.clone(),
            self.calibration_topic.clone(),
            self.truth_topic.clone(),
            self.status_topic.clone(),
            self.servo_state_topic.clone(),
            self.servo_calibration_topic.clone(),
            self.servo_features_topic.clone(),
            self.camera_pose_live_topic.clone(),
            self.camera_pose_desired_topic.clone(),
        ];
        t.sort();
        t.dedup();
        t
    }

    /// Checks the values.
    ///
    /// # Errors
    /// A field of view outside (0, π), or an empty topic name.
    pub fn validate(&self) -> Result<(), String> {
        if let Some((h, v)) = self.camera_fov_rad
            && !(h > 0.0 && h < std::f64::consts::PI && v > 0.0 && v < std::f64::consts::PI)
        {
            return Err(format!(
                "camera field of view must be within (0°, 180°), got {:.3}°, {:.3}°",
                h.to_degrees(),
                v.to_degrees()
            ));
        }
        if self.topics().iter().any(String::is_empty) {
            return Err("topic names must not be empty".into());
        }
        Ok(())
    }
}

/// One row of a targets CSV.
#[derive(Debug, Clone, PartialEq)]
pub struct CsvTargetRow {
    /// Time, s since the log start.
    pub t_s: f64,
    /// Target id.
    pub id: i64,
    /// East, m.
    pub x_m: f64,
    /// North, m.
    pub y_m: f64,
    /// Kind.
    pub kind: String,
}

/// Reads a targets CSV in the common format `t_s,target_id,x_m,y_m,kind` (header line
/// required, extra columns ignored, rows sorted by time on return).
///
/// # Errors
/// Unreadable file, a missing column, or a value that is not a number (with the line).
pub fn read_targets_csv(path: &std::path::Path) -> Result<Vec<CsvTargetRow>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut lines = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty());
    let (_, header) = lines.next().ok_or_else(|| format!("{}: empty file", path.display()))?;
    let cols: Vec<&str> = header.split(',').map(str::trim).collect();
    let col = |name: &str| {
        cols.iter().position(|c| *c == name).ok_or_else(|| {
            format!("{}: no column `{name}` in the header `{header}`", path.display())
        })
    };
    let (it, iid, ix, iy) = (col("t_s")?, col("target_id")?, col("x_m")?, col("y_m")?);
    let ikind = cols.iter().position(|c| *c == "kind");
    let mut rows = Vec::new();
    for (n, line) in lines {
        let f: Vec<&str> = line.split(',').map(str::trim).collect();
        let get = |i: usize| f.get(i).copied().unwrap_or("");
        let num = |i: usize, what: &str| {
            get(i).parse::<f64>().ok().filter(|v| v.is_finite()).ok_or_else(|| {
                format!("{}:{}: `{}` is not a number ({what})", path.display(), n + 1, get(i))
            })
        };
        let id = get(iid).parse::<i64>().map_err(|_| {
            format!("{}:{}: `{}` is not an integer (target_id)", path.display(), n + 1, get(iid))
        })?;
        rows.push(CsvTargetRow {
            t_s: num(it, "t_s")?,
            id,
            x_m: num(ix, "x_m")?,
            y_m: num(iy, "y_m")?,
            kind: ikind.map_or_else(|| "other".to_string(), |k| get(k).to_string()),
        });
    }
    rows.sort_by(|a, b| a.t_s.total_cmp(&b.t_s).then(a.id.cmp(&b.id)));
    Ok(rows)
}
