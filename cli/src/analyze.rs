//! `uavtrack analyze LOG...`: tracking and servo scores of flight logs, recomputed from truth.
//!
//! Exit code: 0 when every score asked for was computed; 1 when one was not (a log that
//! cannot be opened, `--tracking`/`--servo` without the data, or a log with no score at
//! all); 2 for a usage or output error. What is missing is named on stderr, with a summary
//! of what the file does contain.

use std::fmt::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context as _;

use uavtrack_analyzer::analyze::geometry::FrameConvention;
use uavtrack_analyzer::analyze::report::Report;
use uavtrack_analyzer::analyze::{AnalyzeOptions, analyze_file};
use uavtrack_analyzer::mapping::{CameraMount, Mapping};
use uavtrack_analyzer::table::{TableFormat, write_tables};

/// Arguments of `uavtrack analyze`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// MCAP flight logs or PX4 ULog files (several: one row each).
    #[arg(required = true, value_name = "LOG")]
    pub logs: Vec<PathBuf>,
    /// Print the full report as JSON (one object; an array for several logs).
    #[arg(long)]
    pub json: bool,
    /// Write per-run rows to this CSV file (per-target rows to `<stem>_targets.csv`).
    #[arg(long, value_name = "FILE", conflicts_with = "parquet")]
    pub csv: Option<PathBuf>,
    /// Write per-run rows to this Parquet file (per-target rows to `<stem>_targets.parquet`).
    #[arg(long, value_name = "FILE")]
    pub parquet: Option<PathBuf>,
    /// Write plots (PNG and SVG) into this directory.
    #[arg(long, value_name = "DIR")]
    pub plots: Option<PathBuf>,
    /// Start scoring at this time, s since the log start (skip the climb).
    #[arg(long = "from", value_name = "S", default_value_t = 0.0)]
    pub from_s: f64,
    /// Acquisition grace of a target that has just become valid, s.
    #[arg(long = "grace", value_name = "S", default_value_t = 2.0)]
    pub grace_s: f64,
    /// Shrink the image by this many pixels on every side for the in-view rule.
    #[arg(long = "margin", value_name = "PX", default_value_t = 0.0)]
    pub margin_px: f64,
    /// Floor of the geometric minimum altitude, m.
    #[arg(long = "altitude-floor", value_name = "M", default_value_t = 10.0)]
    pub altitude_floor_m: f64,
    /// Require the tracking scores (exit 1 when they cannot be computed).
    #[arg(long)]
    pub tracking: bool,
    /// Require the servo scores (exit 1 when they cannot be computed).
    #[arg(long)]
    pub servo: bool,
    /// ULog files: the instance (multi_id) of vehicle_local_position and vehicle_attitude
    /// the pose is taken from.
    #[arg(long, value_name = "N", default_value_t = 0)]
    pub ulog_instance: u8,
    /// Topic mapping for logs from other tools.
    #[command(flatten)]
    pub mapping: Box<MappingArgs>,
}

/// Topic mapping options.
#[derive(Debug, clap::Args)]
pub struct MappingArgs {
    /// Vehicle pose topic (foxglove.PoseInFrame).
    #[arg(long, value_name = "TOPIC", default_value = uavtrack_flightlog::topics::VEHICLE_POSE)]
    pub pose_topic: String,
    /// Transforms topic (foxglove.FrameTransforms).
    #[arg(long, value_name = "TOPIC", default_value = uavtrack_flightlog::topics::TF)]
    pub tf_topic: String,
    /// Static transforms topic, read like --tf-topic (ROS 2 tf2_msgs/TFMessage).
    #[arg(long, value_name = "TOPIC", default_value = uavtrack_analyzer::mapping::TF_STATIC)]
    pub tf_static_topic: String,
    /// Camera calibration topic (foxglove.CameraCalibration).
    #[arg(long, value_name = "TOPIC", default_value = uavtrack_flightlog::topics::CAMERA_CALIBRATION)]
    pub calibration_topic: String,
    /// Ground-truth targets topic (uavtrack.Targets).
    #[arg(long, value_name = "TOPIC", default_value = uavtrack_flightlog::topics::TARGETS_TRUTH)]
    pub truth_topic: String,
    /// Tracker status topic (uavtrack.TrackerStatus).
    #[arg(long, value_name = "TOPIC", default_value = uavtrack_flightlog::topics::TRACKER_STATUS)]
    pub status_topic: String,
    /// Servo state topic (uavtrack.ServoState).
    #[arg(long, value_name = "TOPIC", default_value = uavtrack_flightlog::topics::SERVO_STATE)]
    pub servo_state_topic: String,
    /// Servo features topic (uavtrack.ServoFeatures).
    #[arg(long, value_name = "TOPIC", default_value = uavtrack_flightlog::topics::SERVO_FEATURES)]
    pub servo_features_topic: String,
    /// Servo calibration topic (uavtrack.ServoCalibration).
    #[arg(long, value_name = "TOPIC", default_value = uavtrack_flightlog::topics::SERVO_CALIBRATION)]
    pub servo_calibration_topic: String,
    /// Live camera pose topic (foxglove.PoseInFrame).
    #[arg(long, value_name = "TOPIC", default_value = uavtrack_flightlog::topics::CAMERA_POSE_LIVE)]
    pub camera_pose_live_topic: String,
    /// Desired camera pose topic (foxglove.PoseInFrame).
    #[arg(long, value_name = "TOPIC", default_value = uavtrack_flightlog::topics::CAMERA_POSE_DESIRED)]
    pub camera_pose_desired_topic: String,
    /// Vehicle frame id in the transforms.
    #[arg(long, value_name = "FRAME", default_value = uavtrack_flightlog::FRAME_VEHICLE)]
    pub vehicle_frame: String,
    /// Camera frame id in the transforms.
    #[arg(long, value_name = "FRAME", default_value = uavtrack_flightlog::FRAME_CAMERA)]
    pub camera_frame: String,
    /// World/body frame convention of the log's poses.
    #[arg(long, value_enum, default_value_t = FrameConventionArg::Enu)]
    pub frame_convention: FrameConventionArg,
    /// Ground-truth targets from a CSV `t_s,target_id,x_m,y_m,kind` (t since the log start;
    /// x east, y north) instead of the truth topic.
    #[arg(long, value_name = "FILE")]
    pub targets_csv: Option<PathBuf>,
    /// Most lines read from --targets-csv (header and blank lines count); a longer file is
    /// refused. Lines are at most 64 KiB.
    #[arg(long, value_name = "N", default_value_t = uavtrack_io::limits::CSV_LINES,
          value_parser = clap::value_parser!(u64).range(1..))]
    pub targets_csv_max_rows: u64,
    /// Camera fields of view "H,V" in degrees, when no calibration is logged.
    #[arg(long, value_name = "H,V")]
    pub camera_fov_deg: Option<String>,
    /// Camera mounting, when the transforms have no vehicle→camera.
    #[arg(long, value_enum)]
    pub camera_mount: Option<CameraMountArg>,
    /// Use --camera-fov-deg / --camera-mount even when the log has a calibration / mount.
    #[arg(long)]
    pub force_camera: bool,
}

/// [`FrameConvention`] on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum FrameConventionArg {
    /// World x east, y north, z up; body x forward, y left, z up (the project's).
    #[default]
    Enu,
    /// World x north, y east, z down; body x forward, y right, z down (PX4, aerospace).
    Ned,
}

impl From<FrameConventionArg> for FrameConvention {
    fn from(a: FrameConventionArg) -> Self {
        match a {
            FrameConventionArg::Enu => Self::Enu,
            FrameConventionArg::Ned => Self::Ned,
        }
    }
}

/// [`CameraMount`] on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum CameraMountArg {
    /// Stabilized, looking straight down whatever the attitude; image right = east, image
    /// down = south.
    Nadir,
    /// Fixed to the body, looking along the body's down axis; image right = body forward.
    Body,
}

impl From<CameraMountArg> for CameraMount {
    fn from(a: CameraMountArg) -> Self {
        match a {
            CameraMountArg::Nadir => Self::Nadir,
            CameraMountArg::Body => Self::Body,
        }
    }
}

impl MappingArgs {
    fn mapping(&self) -> anyhow::Result<Mapping> {
        let fov = match &self.camera_fov_deg {
            None => None,
            Some(s) => {
                let v: Vec<f64> = s
                    .split(',')
                    .map(|x| x.trim().parse::<f64>())
                    .collect::<Result<_, _>>()
                    .with_context(|| format!("--camera-fov-deg `{s}`: expected H,V in degrees"))?;
                match v[..] {
                    [h, v] => Some((h.to_radians(), v.to_radians())),
                    [h] => Some((h.to_radians(), h.to_radians())),
                    _ => anyhow::bail!("--camera-fov-deg `{s}`: expected H,V in degrees"),
                }
            }
        };
        Ok(Mapping {
            pose_topic: self.pose_topic.clone(),
            tf_topic: self.tf_topic.clone(),
            tf_static_topic: self.tf_static_topic.clone(),
            calibration_topic: self.calibration_topic.clone(),
            truth_topic: self.truth_topic.clone(),
            status_topic: self.status_topic.clone(),
            servo_state_topic: self.servo_state_topic.clone(),
            servo_calibration_topic: self.servo_calibration_topic.clone(),
            servo_features_topic: self.servo_features_topic.clone(),
            camera_pose_live_topic: self.camera_pose_live_topic.clone(),
            camera_pose_desired_topic: self.camera_pose_desired_topic.clone(),
            vehicle_frame: self.vehicle_frame.clone(),
            camera_frame: self.camera_frame.clone(),
            frame_convention: self.frame_convention.into(),
            targets_csv: self.targets_csv.clone(),
            targets_csv_max_rows: self.targets_csv_max_rows,
            camera_fov_rad: fov,
            camera_mount: self.camera_mount.map(Into::into),
            force_camera: self.force_camera,
        })
    }
}

/// Runs `uavtrack analyze`.
///
/// # Errors
/// Invalid options, or an output file that cannot be written.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let opts = AnalyzeOptions {
        from_s: args.from_s,
        grace_s: args.grace_s,
        margin_px: args.margin_px,
        altitude_floor_m: args.altitude_floor_m,
        mapping: args.mapping.mapping()?,
        plots: args.plots.is_some(),
        want_tracking: args.tracking || args.mapping.targets_csv.is_some(),
        want_servo: args.servo,
        ulog_instance: args.ulog_instance,
        ..AnalyzeOptions::default()
    };
    opts.validate()?;
    let want_tracking = args.tracking || opts.mapping.targets_csv.is_some();
    let mut failed = false;
    let mut reports = Vec::new();
    for (i, path) in args.logs.iter().enumerate() {
        let analysis = match analyze_file(path, &opts) {
            Ok(a) => a,
            Err(e @ uavtrack_analyzer::analyze::AnalyzeError::Options(_)) => return Err(e.into()),
            Err(e @ uavtrack_analyzer::analyze::AnalyzeError::TargetsCsv(_)) => {
                return Err(e.into());
            }
            Err(e) => {
                eprintln!("error: {e}");
                failed = true;
                reports.push(Report::empty(path.display().to_string(), Some(e.to_string())));
                continue;
            }
        };
        let r = &analysis.report;
        let lacks_tracking = want_tracking && r.tracking.is_none();
        let lacks_servo = args.servo && r.servo.is_none();
        let nothing = r.tracking.is_none() && r.servo.is_none();
        for m in &r.missing {
            eprintln!("{}: missing: {m}", r.file);
        }
        if let Some(e) = &r.read_error {
            eprintln!("{}: read error (scores cover the messages before it): {e}", r.file);
        }
        if lacks_tracking || lacks_servo || nothing {
            failed = true;
            if nothing && r.missing.is_empty() {
                eprintln!("{}: no tracking or servo data to score", r.file);
            }
            if uavtrack_analyzer::ulog::sniff(path) {
                if let Ok(info) = uavtrack_analyzer::ulog::info::ulog_info(path) {
                    eprintln!("{}: what the file contains:\n{}", r.file, indent(&info.to_text()));
                }
            } else if let Ok(info) = uavtrack_analyzer::info::file_info(path, false) {
                eprintln!("{}: what the file contains:\n{}", r.file, indent(&info.to_text()));
            }
        }
        if let Some(dir) = &args.plots {
            let stem = path
                .file_stem()
                .map_or_else(|| format!("log{i}"), |s| s.to_string_lossy().into_owned());
            let prefix = if args.logs.len() > 1 { format!("{i:02}_{stem}") } else { stem };
            let files = uavtrack_analyzer::plot::write_plots(
                dir,
                &prefix,
                r,
                analysis.tracking_plot.as_ref(),
                analysis.servo_plot.as_ref(),
            )?;
            for f in files {
                eprintln!("wrote {}", f.display());
            }
        }
        reports.push(analysis.report);
    }
    if let Some(p) = &args.csv {
        let t = write_tables(&reports, p, TableFormat::Csv)?;
        eprintln!("wrote {} and {}", p.display(), t.display());
    }
    if let Some(p) = &args.parquet {
        let t = write_tables(&reports, p, TableFormat::Parquet)?;
        eprintln!("wrote {} and {}", p.display(), t.display());
    }
    if args.json {
        let text = if reports.len() == 1 {
            serde_json::to_string_pretty(&reports[0])?
        } else {
            serde_json::to_string_pretty(&reports)?
        };
        crate::outln!("{text}");
    } else {
        crate::out!("{}", text_report(&reports));
    }
    Ok(if failed { ExitCode::from(1) } else { ExitCode::SUCCESS })
}

fn indent(s: &str) -> String {
    s.lines().map(|l| format!("  {l}\n")).collect()
}

fn f(v: Option<f64>, digits: usize) -> String {
    v.map_or("-".to_string(), |x| format!("{x:.digits$}"))
}

/// The readable report: per log its tracking targets and servo summary, then one row per log
/// when there are several.
#[must_use]
pub fn text_report(reports: &[Report]) -> String {
    let mut s = String::new();
    for r in reports {
        let _ = writeln!(s, "== {}", r.file);
        if let Some(t) = &r.tracking {
            let _ = writeln!(
                s,
                "tracking: {} samples over {} s (from {} s, grace {} s, margin {} px)",
                t.samples,
                f(t.duration_s, 1),
                t.from_s,
                t.grace_s,
                t.margin_px
            );
            let _ = writeln!(
                s,
                "  all in view {} (all valid {})   retention mean {} min {}   altitude mean {} m p95 {} m max {} m   ratio {}   eccentricity p95 {}",
                f(t.all_in_view_fraction, 3),
                f(t.all_in_view_fraction_all_valid, 3),
                f(t.mean_retention, 3),
                f(t.min_retention, 3),
                f(t.altitude_m.mean, 1),
                f(t.altitude_m.p95, 1),
                f(t.altitude_m.max, 1),
                f(t.altitude_ratio_mean, 3),
                f(t.eccentricity.p95, 3),
            );
            if let Some(c) = &t.controller {
                let _ = writeln!(
                    s,
                    "  controller: {} steps, {} fallbacks, saturated {}",
                    c.steps,
                    c.fallbacks,
                    f(c.saturated_fraction, 3)
                );
            }
            let _ = writeln!(
                s,
                "  {:>6} {:<6} {:>8} {:>9} {:>9} {:>8} {:>6} {:>10}",
                "id", "kind", "samples", "retention", "tracked", "rejected", "exits", "gap_max_s"
            );
            for x in &t.targets {
                let _ = writeln!(
                    s,
                    "  {:>6} {:<6} {:>8} {:>9.3} {:>9} {:>8.3} {:>6} {:>10.2}",
                    x.id,
                    x.kind,
                    x.samples,
                    x.retention,
                    f(x.retention_tracked, 3),
                    x.rejected_fraction,
                    x.exits,
                    x.longest_gap_s
                );
            }
        }
        if let Some(v) = &r.servo {
            let _ = writeln!(s, "servo: {} samples, converged: {}", v.samples, v.converged);
            for (name, a) in
                [("translation ‖ê_v‖", &v.translation), ("rotation ‖ẽ_ω‖", &v.rotation)]
            {
                let _ = writeln!(
                    s,
                    "  {name}: rate {} 1/s (gain {}, R² {}), {} → {}, settling 5 % {} s, 1 % {} s",
                    f(a.rate_per_s, 4),
                    f(a.gain_per_s, 4),
                    f(a.r_squared, 4),
                    f(a.initial_norm, 4),
                    f(a.final_norm, 6),
                    f(a.settling_time_5pct_s, 2),
                    f(a.settling_time_1pct_s, 2),
                );
            }
            let _ = writeln!(
                s,
                "  pixel RMS {} → {} px;  residual {} m, {} rad",
                f(v.pixel_rms_initial_px, 2),
                f(v.pixel_rms_final_px, 3),
                f(v.final_position_error_m, 4),
                f(v.final_rotation_error_rad, 4)
            );
        }
        for m in &r.missing {
            let _ = writeln!(s, "missing: {m}");
        }
        for w in &r.warnings {
            let _ = writeln!(s, "warning: {w}");
        }
        if let Some(e) = &r.read_error {
            let _ = writeln!(s, "read error: {e}");
        }
    }
    if reports.len() > 1 {
        let _ = writeln!(
            s,
            "\n{:<40} {:>9} {:>9} {:>9} {:>8} {:>9} {:>9} {:>9}",
            "log", "all_in", "mean_ret", "min_ret", "alt_rat", "servo_kv", "servo_kw", "conv"
        );
        for r in reports {
            let t = r.tracking.as_ref();
            let v = r.servo.as_ref();
            let name = r.file.rsplit('/').next().unwrap_or(&r.file);
            let _ = writeln!(
                s,
                "{:<40} {:>9} {:>9} {:>9} {:>8} {:>9} {:>9} {:>9}",
                name,
                f(t.and_then(|t| t.all_in_view_fraction), 3),
                f(t.and_then(|t| t.mean_retention), 3),
                f(t.and_then(|t| t.min_retention), 3),
                f(t.and_then(|t| t.altitude_ratio_mean), 3),
                f(v.and_then(|v| v.translation.rate_per_s), 4),
                f(v.and_then(|v| v.rotation.rate_per_s), 4),
                v.map_or("-".to_string(), |v| v.converged.to_string()),
            );
        }
    }
    s
}
