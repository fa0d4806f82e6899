//! The analyzer: one streaming pass over a log computes every tracking and servo score.
//!
//! Messages arrive in log-time order ([`crate::read`]). Truth samples wait in a short queue
//! until the vehicle pose after them has arrived (the pose is interpolated to each truth
//! time: linear position, slerp attitude; likewise a time-varying vehicle→camera transform)
//! and until a later message shows that nothing else at that time is still coming; then they
//! are scored ([`tracking`]) and the buffers are pruned. Memory is bounded by the queue
//! (at most [`PENDING_MAX`] samples), never by the log length.

mod file;
pub mod geometry;
pub mod input;
pub mod report;
pub mod servo;
pub mod stats;
pub mod tracking;

use std::collections::{BTreeMap, BTreeSet, HashMap, VecDeque};

use geometry::{BODY_FROM_CAMERA_DOWN, Pinhole, PoseSample, Quat, Rigid};
use report::Report;
use servo::{ServoAcc, ServoOptions, ServoPlotData};
use tracking::{ControllerAcc, Sample, TrackingAcc, TrackingPlotData, TruthTarget};

use crate::decode::Decoder;
use crate::mapping::{CameraMount, Mapping};
use crate::read::ReadError;

pub use file::analyze_file;

/// Truth samples waiting for their pose, at most.
pub const PENDING_MAX: usize = 4096;

/// What the analyzer computes and how.
#[derive(Debug, Clone, PartialEq)]
pub struct AnalyzeOptions {
    /// Score from this time on, s since the log start (default 0).
    pub from_s: f64,
    /// Acquisition grace of a target that has just become valid, s (default 2).
    pub grace_s: f64,
    /// Margin by which the image is shrunk for the in-view rule, px (default 0).
    pub margin_px: f64,
    /// Floor of the geometric minimum altitude, m (default 10, the tracker's z_min).
    pub altitude_floor_m: f64,
    /// Where the quantities are found.
    pub mapping: Mapping,
    /// Servo scoring options (its `from_s` is overridden by `from_s`).
    pub servo: ServoOptions,
    /// Keep plot data.
    pub plots: bool,
    /// Name what is missing for the tracking scores even when the log has no tracking
    /// channel at all (the user asked for them).
    pub want_tracking: bool,
    /// Same for the servo scores.
    pub want_servo: bool,
    /// ULog files: the instance (`multi_id`) of `vehicle_local_position` and
    /// `vehicle_attitude` the pose is taken from (default 0).
    pub ulog_instance: u8,
}

impl Default for AnalyzeOptions {
    fn default() -> Self {
        Self {
            from_s: 0.0,
            grace_s: 2.0,
            margin_px: 0.0,
            altitude_floor_m: 10.0,
            mapping: Mapping::default(),
            servo: ServoOptions::default(),
            plots: false,
            want_tracking: false,
            want_servo: false,
            ulog_instance: 0,
        }
    }
}

impl AnalyzeOptions {
    /// Checks the values.
    ///
    /// # Errors
    /// A negative or non-finite value, or an invalid mapping.
    pub fn validate(&self) -> Result<(), AnalyzeError> {
        let bad = |field: &str, v: f64| {
            AnalyzeError::Options(format!("{field} must be a finite number ≥ 0, got {v}"))
        };
        if !self.from_s.is_finite() {
            return Err(bad("--from", self.from_s));
        }
        for (f, v) in [
            ("--grace", self.grace_s),
            ("--margin", self.margin_px),
            ("--altitude-floor", self.altitude_floor_m),
            ("servo fit floor fraction", self.servo.fit_floor_fraction),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(bad(f, v));
            }
        }
        self.mapping.validate().map_err(AnalyzeError::Options)
    }
}

/// Why a log could not be analyzed at all (anything less is in the report).
#[derive(Debug, thiserror::Error)]
pub enum AnalyzeError {
    /// The file cannot be opened or is not MCAP.
    #[error(transparent)]
    Read(#[from] ReadError),
    /// Invalid options.
    #[error("invalid option: {0}")]
    Options(String),
    /// The targets CSV cannot be read.
    #[error("targets CSV: {0}")]
    TargetsCsv(String),
    /// A ULog file cannot be opened or its definitions read.
    #[error(transparent)]
    Ulog(#[from] crate::ulog::UlogError),
}

/// The report of one log and the plot data when asked for.
#[derive(Debug)]
pub struct Analysis {
    /// The report.
    pub report: Report,
    /// Tracking plot data.
    pub tracking_plot: Option<TrackingPlotData>,
    /// Servo plot data.
    pub servo_plot: Option<ServoPlotData>,
}

/// A time series sorted by time (ns).
#[derive(Debug)]
struct Series<T> {
    v: VecDeque<(u64, T)>,
}

impl<T> Default for Series<T> {
    fn default() -> Self {
        Self { v: VecDeque::new() }
    }
}

impl<T> Series<T> {
    fn push(&mut self, t: u64, x: T) {
        if self.v.back().is_none_or(|b| b.0 <= t) {
            self.v.push_back((t, x));
        } else {
            let i = self.v.partition_point(|e| e.0 <= t);
            self.v.insert(i, (t, x));
        }
    }
    fn is_empty(&self) -> bool {
        self.v.is_empty()
    }
    fn first_t(&self) -> Option<u64> {
        self.v.front().map(|e| e.0)
    }
    /// The samples around t (equal when t hits one), `None` outside the span.
    #[allow(clippy::type_complexity)]
    fn bracket(&self, t: u64) -> Option<(&(u64, T), &(u64, T))> {
        let i = self.v.partition_point(|e| e.0 <= t);
        if i == 0 {
            return None;
        }
        let a = &self.v[i - 1];
        if a.0 == t {
            return Some((a, a));
        }
        self.v.get(i).map(|b| (a, b))
    }
    fn at_or_before(&self, t: u64) -> Option<&T> {
        let i = self.v.partition_point(|e| e.0 <= t);
        (i > 0).then(|| &self.v[i - 1].1)
    }
    /// Interpolated (bracketed) or the nearest end sample.
    fn nearest(&self, t: u64) -> Option<&(u64, T)> {
        let i = self.v.partition_point(|e| e.0 <= t);
        if i == 0 { self.v.front() } else { self.v.get(i - 1) }
    }
    /// Drops samples no longer needed for times ≥ t (keeps the last one ≤ t).
    fn prune_before(&mut self, t: u64) {
        while self.v.len() >= 2 && self.v[1].0 <= t {
            self.v.pop_front();
        }
    }
}

fn interpolate_pose(s: &Series<PoseSample>, t: u64) -> Option<PoseSample> {
    let (a, b) = s.bracket(t)?;
    Some(if b.0 > a.0 { a.1.interpolate(&b.1, (t - a.0) as f64 / (b.0 - a.0) as f64) } else { a.1 })
}

fn pose_sample(p: &crate::format::Pose) -> PoseSample {
    PoseSample { p: [p.position.x, p.position.y, p.position.z], q: Quat::of(&p.orientation) }
}

#[derive(Default)]
struct TopicStats {
    decoded: u64,
    failed: u64,
    first_error: Option<String>,
}

struct Driver<'a> {
    opts: &'a AnalyzeOptions,
    start_ns: Option<u64>,
    pose_topic: Series<PoseSample>,
    pose_tf: Series<PoseSample>,
    mount_tf: Series<PoseSample>,
    calibration: Option<Pinhole>,
    calibration_problem: Option<String>,
    status: Series<(BTreeSet<i64>, f64)>,
    pending: VecDeque<(u64, Vec<TruthTarget>)>,
    /// Truth comes from a targets CSV (`csv`), not the truth topic.
    csv_given: bool,
    csv: VecDeque<(f64, Vec<TruthTarget>)>,
    tracking: TrackingAcc,
    controller: ControllerAcc,
    servo: ServoAcc,
    truth_samples: u64,
    unscored_reasons: BTreeMap<&'static str, u64>,
    topics: HashMap<String, TopicStats>,
    pose_frame: Option<String>,
}

impl Driver<'_> {
    fn t_s(&self, t_ns: u64) -> f64 {
        let s = self.start_ns.unwrap_or(0);
        if t_ns >= s { (t_ns - s) as f64 * 1e-9 } else { -((s - t_ns) as f64 * 1e-9) }
    }

    fn unscored(&mut self, why: &'static str) {
        *self.unscored_reasons.entry(why).or_default() += 1;
        self.tracking.unscored += 1;
    }

    fn feed_csv(&mut self, up_to_ns: Option<u64>) {
        let Some(start) = self.start_ns else { return };
        while let Some((t_s, _)) = self.csv.front() {
            let t_ns =
                if *t_s >= 0.0 { start.saturating_add((t_s * 1e9).round() as u64) } else { 0 };
            if up_to_ns.is_some_and(|u| t_ns > u) {
                break;
            }
            if let Some((_, targets)) = self.csv.pop_front() {
                self.truth_samples += 1;
                self.pending.push_back((t_ns, targets));
            }
        }
    }

    /// Scores the pending truth samples that can be scored; `stream_ns` = `None` at the end.
    fn evaluate(&mut self, stream_ns: Option<u64>) {
        let end = stream_ns.is_none();
        let opts = self.opts;
        let m = &opts.mapping;
        while let Some((t, _)) = self.pending.front() {
            let t = *t;
            if stream_ns.is_some_and(|s| s <= t) {
                break;
            }
            let overflow = self.pending.len() > PENDING_MAX;
            let poses = if self.pose_topic.is_empty() { &self.pose_tf } else { &self.pose_topic };
            let give_up = end || overflow;
            if poses.is_empty() {
                if give_up {
                    self.pending.pop_front();
                    self.unscored("no vehicle pose");
                    continue;
                }
                break;
            }
            if poses.first_t().is_some_and(|f| t < f) {
                self.pending.pop_front();
                self.unscored("before the first vehicle pose");
                continue;
            }
            let Some(body) = interpolate_pose(poses, t) else {
                if give_up {
                    self.pending.pop_front();
                    self.unscored("after the last vehicle pose");
                    continue;
                }
                break;
            };
            let conv = m.frame_convention;
            let world_from_body = conv.world_from_body(body.rigid());
            let mount =
                if m.force_camera || self.mount_tf.is_empty() { m.camera_mount } else { None };
            let world_from_camera = match mount {
                Some(CameraMount::Nadir) => {
                    Rigid { r: BODY_FROM_CAMERA_DOWN, t: world_from_body.t }
                }
                Some(CameraMount::Body) => {
                    world_from_body.then(&Rigid { r: BODY_FROM_CAMERA_DOWN, t: [0.0; 3] })
                }
                None => {
                    let Some(b) = interpolate_pose(&self.mount_tf, t)
                        .or_else(|| self.mount_tf.nearest(t).map(|e| e.1))
                    else {
                        if give_up {
                            self.pending.pop_front();
                            self.unscored("no vehicle→camera transform");
                            continue;
                        }
                        break;
                    };
                    world_from_body.then(&conv.body_from_child(b.rigid()))
                }
            };
            let camera = match (m.camera_fov_rad, self.calibration) {
                (Some((h, v)), c) if m.force_camera || c.is_none() => Pinhole::of_fov(h, v),
                (_, Some(c)) => c,
                _ => {
                    if give_up {
                        self.pending.pop_front();
                        self.unscored("no camera calibration");
                        continue;
                    }
                    break;
                }
            };
            let Some((_, targets)) = self.pending.pop_front() else { break };
            let empty = BTreeSet::new();
            let (rejected, z_req) =
                self.status.at_or_before(t).map_or((&empty, None), |(r, z)| (r, Some(*z)));
            let sample = Sample {
                t_s: self.t_s(t),
                world_from_body,
                world_from_camera,
                camera,
                targets: &targets,
                rejected,
                z_required_m: z_req.filter(|z| z.is_finite()),
            };
            self.tracking.add(&sample);
            let keep = self.pending.front().map_or(t, |p| p.0.min(t));
            self.pose_topic.prune_before(keep);
            self.pose_tf.prune_before(keep);
            self.mount_tf.prune_before(keep);
            self.status.prune_before(keep);
        }
    }

    fn decode<T: serde::de::DeserializeOwned>(
        &mut self,
        decoders: &mut HashMap<u16, Decoder>,
        ch: &crate::read::ChannelInfo,
        data: &[u8],
    ) -> Option<T> {
        let dec = decoders.entry(ch.id).or_insert_with(|| Decoder::for_channel(ch));
        let st = self.topics.entry(ch.topic.clone()).or_default();
        match dec.decode::<T>(&ch.topic, data) {
            Ok(v) => {
                st.decoded += 1;
                Some(v)
            }
            Err(e) => {
                st.failed += 1;
                st.first_error.get_or_insert_with(|| e.to_string());
                None
            }
        }
    }
}
