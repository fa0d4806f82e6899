//! Topic mapping: where the analyzer finds each quantity, so logs from other tools whose
//! topics, frames or conventions differ can be analyzed. The defaults are the project's own
//! log format ([`crate::format::topics`]).

use std::collections::BTreeMap;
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
    /// Static transforms, read like `tf_topic` (default `/tf_static`, where ROS 2 puts the
    /// fixed vehicle→camera transform).
    pub tf_static_topic: String,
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
    /// Most lines read from `targets_csv` (header and blank lines count), default
    /// [`uavtrack_io::limits::CSV_LINES`]; a longer file is refused.
    pub targets_csv_max_rows: u64,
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
            tf_static_topic: TF_STATIC.into(),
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
            targets_csv_max_rows: uavtrack_io::limits::CSV_LINES,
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
            self.tf_static_topic.clone(),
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

/// The default static-transforms topic (ROS 2's).
pub const TF_STATIC: &str = "/tf_static";

/// Longest `kind` value of a targets CSV, bytes.
pub const CSV_KIND_BYTES: usize = 64;
/// Most distinct `kind` values of a targets CSV.
pub const CSV_MAX_KINDS: usize = 1024;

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
    /// Kind: an index into [`TargetsCsv::kinds`].
    pub kind: u16,
}

/// A targets CSV: its rows sorted by time (then id), and the distinct kinds they name.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TargetsCsv {
    /// The rows.
    pub rows: Vec<CsvTargetRow>,
    /// Kind names, in order of first appearance.
    pub kinds: Vec<String>,
}

/// Reads a targets CSV in the common format `t_s,target_id,x_m,y_m,kind` (header line
/// required, extra columns ignored, `kind` optional: `other`; rows sorted by time on
/// return). The file is streamed line by line through `uavtrack_io`: a regular file of at
/// most `max_rows` lines (header and blank lines count) of at most
/// [`uavtrack_io::limits::LINE_BYTES`] each, kinds of at most [`CSV_KIND_BYTES`] bytes and
/// at most [`CSV_MAX_KINDS`] of them; memory is about 40 bytes per row.
///
/// # Errors
/// A file that is refused or unreadable, a limit exceeded, a missing column, or a value that
/// is not a number (with the line).
pub fn read_targets_csv(path: &std::path::Path, max_rows: u64) -> Result<TargetsCsv, String> {
    let limits = uavtrack_io::LineLimits {
        max_lines: max_rows,
        lines_hint: Some("raise it with --targets-csv-max-rows N".into()),
        ..uavtrack_io::LineLimits::default()
    };
    let io = |e: uavtrack_io::InputError| format!("{}: {}", path.display(), e.detail());
    let mut lines = uavtrack_io::Lines::open(path, "targets CSV", limits).map_err(io)?;
    let header = loop {
        match lines.next_line().map_err(io)? {
            None => return Err(format!("{}: empty file", path.display())),
            Some(l) if l.trim().is_empty() => {}
            Some(l) => break l.to_owned(),
        }
    };
    let cols: Vec<&str> = header.split(',').map(str::trim).collect();
    let col = |name: &str| {
        cols.iter().position(|c| *c == name).ok_or_else(|| {
            format!("{}: no column `{name}` in the header `{header}`", path.display())
        })
    };
    let (it, iid, ix, iy) = (col("t_s")?, col("target_id")?, col("x_m")?, col("y_m")?);
    let ikind = cols.iter().position(|c| *c == "kind");
    let mut out = TargetsCsv::default();
    let mut kind_index: BTreeMap<String, u16> = BTreeMap::new();
    let mut sorted = true;
    // The line number, counted here: `lines` stays borrowed while `line` lives.
    let mut n = lines.line_number();
    while let Some(line) = lines.next_line().map_err(io)? {
        n += 1;
        if line.trim().is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split(',').map(str::trim).collect();
        let get = |i: usize| f.get(i).copied().unwrap_or("");
        let num = |i: usize, what: &str| {
            get(i).parse::<f64>().ok().filter(|v| v.is_finite()).ok_or_else(|| {
                format!("{}:{n}: `{}` is not a number ({what})", path.display(), get(i))
            })
        };
        let id = get(iid).parse::<i64>().map_err(|_| {
            format!("{}:{n}: `{}` is not an integer (target_id)", path.display(), get(iid))
        })?;
        let kind_text = ikind.map_or("other", get);
        let kind = match kind_index.get(kind_text) {
            Some(&k) => k,
            None => {
                if kind_text.len() > CSV_KIND_BYTES {
                    return Err(format!(
                        "{}:{n}: a kind longer than the limit of {CSV_KIND_BYTES} bytes",
                        path.display()
                    ));
                }
                if out.kinds.len() >= CSV_MAX_KINDS {
                    return Err(format!(
                        "{}:{n}: kind `{kind_text}` is one more than the limit of \
                         {CSV_MAX_KINDS} distinct kinds",
                        path.display()
                    ));
                }
                let k = out.kinds.len() as u16;
                out.kinds.push(kind_text.to_owned());
                kind_index.insert(kind_text.to_owned(), k);
                k
            }
        };
        let row = CsvTargetRow {
            t_s: num(it, "t_s")?,
            id,
            x_m: num(ix, "x_m")?,
            y_m: num(iy, "y_m")?,
            kind,
        };
        if let Some(last) = out.rows.last() {
            sorted &= last.t_s.total_cmp(&row.t_s).then(last.id.cmp(&row.id)).is_le();
        }
        out.rows.push(row);
    }
    if !sorted {
        out.rows.sort_by(|a, b| a.t_s.total_cmp(&b.t_s).then(a.id.cmp(&b.id)));
    }
    Ok(out)
}
