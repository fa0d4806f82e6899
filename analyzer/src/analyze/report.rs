//! The analysis report: the `--json` output (keys documented in `docs/analyzer.md`; they are
//! a contract). Values that cannot be computed are `null`, never NaN.

use std::collections::BTreeMap;

use serde::Serialize;

/// The report of one log.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Report {
    /// The log's path as given.
    pub file: String,
    /// File size, bytes.
    pub size_bytes: u64,
    /// Messages read (of the analyzed topics).
    pub messages_read: u64,
    /// Whether messages were read through the chunk index (log-time order) or by a scan.
    pub indexed: bool,
    /// Log start (first message), ns of log time; report times are seconds since this.
    pub log_start_ns: Option<u64>,
    /// Tracking scores (`null` when the log has no tracking data).
    pub tracking: Option<TrackingReport>,
    /// Servo scores (`null` when the log has no servo data).
    pub servo: Option<ServoReport>,
    /// What is missing for a score, one sentence each, naming the channel.
    pub missing: Vec<String>,
    /// Non-fatal problems (undecodable messages, unscored samples, …).
    pub warnings: Vec<String>,
    /// The error that ended reading early (corrupt or truncated file), if any; the scores
    /// are then over the messages read before it.
    pub read_error: Option<String>,
}

impl Report {
    /// The report of a log that could not be read at all (`error`, when given, is both the
    /// missing-score reason and the read error).
    #[must_use]
    pub fn empty(file: String, error: Option<String>) -> Self {
        Self {
            file,
            size_bytes: 0,
            messages_read: 0,
            indexed: false,
            log_start_ns: None,
            tracking: None,
            servo: None,
            missing: error.iter().cloned().collect(),
            warnings: Vec::new(),
            read_error: error,
        }
    }
}

/// Mean, p95, max and min of a quantity.
#[derive(Debug, Clone, Copy, Serialize, PartialEq, Default)]
pub struct Spread {
    /// Mean.
    pub mean: Option<f64>,
    /// 95th percentile.
    pub p95: Option<f64>,
    /// Maximum.
    pub max: Option<f64>,
    /// Minimum.
    pub min: Option<f64>,
}

/// Field-of-view retention scores of a tracking run.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct TrackingReport {
    /// Scored truth samples (t ≥ from, at least one scored target).
    pub samples: u64,
    /// Time from the first to the last scored sample, s.
    pub duration_s: Option<f64>,
    /// Scoring start, s since the log start.
    pub from_s: f64,
    /// Acquisition grace, s.
    pub grace_s: f64,
    /// Image margin of the in-view rule, px.
    pub margin_px: f64,
    /// Share of samples with every tracked (valid, not rejected) target in view.
    pub all_in_view_fraction: Option<f64>,
    /// Share of samples with every valid target in view, rejected ones included.
    pub all_in_view_fraction_all_valid: Option<f64>,
    /// Mean of the per-target retention.
    pub mean_retention: Option<f64>,
    /// Lowest per-target retention.
    pub min_retention: Option<f64>,
    /// Mean of the per-target retention over tracked time.
    pub mean_retention_tracked: Option<f64>,
    /// Vehicle altitude (world z) over the scored samples, m.
    pub altitude_m: Spread,
    /// Geometric minimum altitude over the tracked targets (floored), m.
    pub geometric_min_altitude_m: Spread,
    /// Floor of the geometric minimum altitude, m.
    pub altitude_floor_m: f64,
    /// Mean over samples of altitude / geometric minimum altitude.
    pub altitude_ratio_mean: Option<f64>,
    /// Mean altitude / mean geometric minimum altitude.
    pub altitude_ratio_of_means: Option<f64>,
    /// Normalized eccentricity: per sample the largest max(|u−W/2|/(W/2), |v−H/2|/(H/2))
    /// over the tracked targets in front of the camera (1 = image edge).
    pub eccentricity: Spread,
    /// Controller health from the tracker status topic (`null` without it).
    pub controller: Option<ControllerReport>,
    /// Per target.
    pub targets: Vec<TargetReport>,
    /// Which data the scores came from.
    pub sources: BTreeMap<String, String>,
    /// Truth samples that could not be scored (no pose, camera or calibration at that time).
    pub unscored_samples: u64,
}

/// Scores of one target.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct TargetReport {
    /// Target id.
    pub id: i64,
    /// Kind (`walk`, `bike`, `car`, `other`).
    pub kind: String,
    /// Scored samples of this target.
    pub samples: u64,
    /// In-view fraction over its scored (valid) samples.
    pub retention: f64,
    /// In-view fraction over its samples while tracked (not rejected); `null` if never tracked.
    pub retention_tracked: Option<f64>,
    /// Fraction of its samples the tracker had it rejected.
    pub rejected_fraction: f64,
    /// Transitions from in view to out of view.
    pub exits: u64,
    /// Longest out-of-view stretch, s.
    pub longest_gap_s: f64,
    /// First scored sample, s.
    pub first_t_s: f64,
    /// Last scored sample, s.
    pub last_t_s: f64,
}

/// Tracker health from `/tracker/status`.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ControllerReport {
    /// Status messages (controller steps).
    pub steps: u64,
    /// Steps whose MPC status was not a fallback (solver calls that returned a plan).
    pub solver_ok_steps: u64,
    /// Fallbacks (the last cumulative `fallback_count`).
    pub fallbacks: i64,
    /// Rejection events (the last cumulative `rejection_events`).
    pub rejection_events: i64,
    /// Share of steps with a saturated command.
    pub saturated_fraction: Option<f64>,
    /// Saturated steps × median step interval, s.
    pub saturation_time_s: Option<f64>,
    /// Steps per MPC status text.
    pub mpc_status_counts: BTreeMap<String, u64>,
}

/// Convergence of one servo error norm.
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct AxisReport {
    /// Fitted exponential rate (−slope of ln‖e‖ against t), 1/s.
    pub rate_per_s: Option<f64>,
    /// The controller's gain (k_v or k_ω), 1/s.
    pub gain_per_s: Option<f64>,
    /// rate / gain.
    pub rate_to_gain: Option<f64>,
    /// R² of the fit.
    pub r_squared: Option<f64>,
    /// Start and end of the fit window, s.
    pub fit_window_s: Option<[f64; 2]>,
    /// Samples in the fit.
    pub fit_samples: u64,
    /// First norm.
    pub initial_norm: Option<f64>,
    /// Last norm.
    pub final_norm: Option<f64>,
    /// Time from the first sample until the norm stays ≤ 5 % of the initial norm, s.
    pub settling_time_5pct_s: Option<f64>,
    /// Same for 1 %, s.
    pub settling_time_1pct_s: Option<f64>,
}

/// Homography servo convergence.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ServoReport {
    /// Servo state samples.
    pub samples: u64,
    /// ‖ê_v‖.
    pub translation: AxisReport,
    /// ‖ẽ_ωn‖ (rad).
    pub rotation: AxisReport,
    /// RMS pixel distance current↔desired over the features, first message, px.
    pub pixel_rms_initial_px: Option<f64>,
    /// Same, last message, px.
    pub pixel_rms_final_px: Option<f64>,
    /// Mean over messages, px.
    pub pixel_rms_mean_px: Option<f64>,
    /// Maximum over messages, px.
    pub pixel_rms_max_px: Option<f64>,
    /// Final position error between the live and desired camera, m.
    pub final_position_error_m: Option<f64>,
    /// Final rotation angle between the live and desired camera, rad.
    pub final_rotation_error_rad: Option<f64>,
    /// The verdict.
    pub converged: bool,
    /// Whether the final pixel RMS entered the verdict (false when the live and teaching
    /// cameras differ, A ≠ A_d, or no features are logged).
    pub pixel_criterion_applied: bool,
    /// The thresholds of the verdict.
    pub converged_thresholds: ConvergedThresholds,
}

/// Thresholds of [`ServoReport::converged`].
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub struct ConvergedThresholds {
    /// Both final norms ≤ this fraction of their initial norms.
    pub final_to_initial_max: f64,
    /// Final pixel RMS ≤ this, px (when features are logged).
    pub pixel_rms_final_max_px: f64,
}
