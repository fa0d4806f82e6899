//! The analyzer: one streaming pass over a log computes every tracking and servo score.
//!
//! Messages arrive in log-time order ([`crate::read`]). Truth samples wait in a short queue
//! until the vehicle pose after them has arrived (the pose is interpolated to each truth
//! time: linear position, slerp attitude; likewise a time-varying vehicle→camera transform)
//! and until a later message shows that nothing else at that time is still coming; then they
//! are scored ([`tracking`]) and the buffers are pruned. Memory is bounded by the queue
//! (at most [`PENDING_MAX`] samples), never by the log length.

pub mod geometry;
pub mod input;
pub mod report;
pub mod servo;
pub mod stats;
pub mod tracking;

use std::collections::{BTreeMap, BTreeSet, HashMap, VecDeque};
use std::path::Path;

use geometry::{BODY_FROM_CAMERA_DOWN, Pinhole, PoseSample, Quat, Rigid};
use report::Report;
use servo::{ServoAcc, ServoOptions, ServoPlotData};
use tracking::{
    ControllerAcc, Sample, TrackingAcc, TrackingOptions, TrackingPlotData, TruthTarget,
};

use crate::decode::Decoder;
use crate::format::{CameraCalibration, FrameTransforms, PoseInFrame};
use crate::mapping::{CameraMount, Mapping};
use crate::read::{LogFile, ReadError, printable};
use input::{ServoCalibrationIn, ServoFeaturesIn, ServoStateIn, TargetsIn, TrackerStatusIn};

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

/// Analyzes one log.
///
/// # Errors
/// The file cannot be opened or is not MCAP, invalid options, an unreadable targets CSV.
/// Everything else (missing channels, a corrupt tail, undecodable messages) is in the report.
pub fn analyze_file(path: &Path, opts: &AnalyzeOptions) -> Result<Analysis, AnalyzeError> {
    opts.validate()?;
    let m = &opts.mapping;
    let csv = match &m.targets_csv {
        Some(p) => Some(
            crate::mapping::read_targets_csv(p, m.targets_csv_max_rows)
                .map_err(AnalyzeError::TargetsCsv)?,
        ),
        None => None,
    };
    let log = LogFile::open(path)?;
    let topics = m.topics();
    let mut stream = log.messages(Some(&topics))?;
    let start_ns = log.summary().and_then(|s| s.stats.as_ref()).map(|s| s.message_start_time);
    let conv = m.frame_convention;
    let use_csv = csv.is_some();
    let csv_samples: VecDeque<(f64, Vec<TruthTarget>)> = csv
        .map(|csv| {
            let mut out: VecDeque<(f64, Vec<TruthTarget>)> = VecDeque::new();
            for r in csv.rows {
                let t = TruthTarget {
                    id: r.id,
                    kind: csv.kinds[usize::from(r.kind)].clone(),
                    valid: true,
                    pos_m: [r.x_m, r.y_m, 0.0],
                };
                match out.back_mut() {
                    Some((ts, v)) if *ts == r.t_s => v.push(t),
                    _ => out.push_back((r.t_s, vec![t])),
                }
            }
            out
        })
        .unwrap_or_default();
    let mut d = Driver {
        opts,
        start_ns,
        pose_topic: Series::default(),
        pose_tf: Series::default(),
        mount_tf: Series::default(),
        calibration: None,
        calibration_problem: None,
        status: Series::default(),
        pending: VecDeque::new(),
        csv: csv_samples,
        tracking: TrackingAcc::new(
            TrackingOptions {
                from_s: opts.from_s,
                grace_s: opts.grace_s,
                margin_px: opts.margin_px,
                altitude_floor_m: opts.altitude_floor_m,
            },
            opts.plots,
        ),
        controller: ControllerAcc::default(),
        servo: ServoAcc::new(ServoOptions { from_s: opts.from_s, ..opts.servo }, opts.plots),
        truth_samples: 0,
        unscored_reasons: BTreeMap::new(),
        topics: HashMap::new(),
        pose_frame: None,
    };
    let mut decoders: HashMap<u16, Decoder> = HashMap::new();
    let mut read_error = None;
    while let Some(msg) = stream.next_message() {
        let msg = match msg {
            Ok(m) => m,
            Err(e) => {
                read_error = Some(e.to_string());
                break;
            }
        };
        let t = msg.log_time_ns;
        if d.start_ns.is_none() {
            d.start_ns = Some(t);
        }
        if use_csv {
            d.feed_csv(Some(t));
        }
        d.evaluate(Some(t));
        let ch = std::sync::Arc::clone(msg.channel);
        let topic = ch.topic.as_str();
        let data = msg.data;
        if topic == m.pose_topic {
            if let Some(p) = d.decode::<PoseInFrame>(&mut decoders, &ch, data) {
                d.pose_topic.push(t, pose_sample(&p.pose));
                if d.pose_frame.is_none() {
                    d.pose_frame = Some(p.frame_id);
                }
            }
        } else if topic == m.tf_topic {
            if let Some(tf) = d.decode::<FrameTransforms>(&mut decoders, &ch, data) {
                for x in &tf.transforms {
                    let s = PoseSample {
                        p: [x.translation.x, x.translation.y, x.translation.z],
                        q: Quat::of(&x.rotation),
                    };
                    if x.child_frame_id == m.vehicle_frame {
                        d.pose_tf.push(t, s);
                    } else if x.parent_frame_id == m.vehicle_frame
                        && x.child_frame_id == m.camera_frame
                    {
                        d.mount_tf.push(t, s);
                    }
                }
            }
        } else if topic == m.calibration_topic {
            if let Some(c) = d.decode::<CameraCalibration>(&mut decoders, &ch, data) {
                match Pinhole::of_calibration(&c) {
                    Ok(p) => d.calibration = Some(p),
                    Err(e) => d.calibration_problem = Some(e),
                }
            }
        } else if topic == m.truth_topic && !use_csv {
            if let Some(tr) = d.decode::<TargetsIn>(&mut decoders, &ch, data) {
                let targets = tr
                    .targets
                    .iter()
                    .filter(|x| x.id >= 0)
                    .map(|x| TruthTarget {
                        id: x.id,
                        kind: x.kind.clone(),
                        valid: x.valid
                            && x.x_m.is_finite()
                            && x.y_m.is_finite()
                            && x.z_m.is_finite(),
                        pos_m: conv.world_point([x.x_m, x.y_m, x.z_m]),
                    })
                    .collect();
                d.truth_samples += 1;
                d.pending.push_back((t, targets));
            }
        } else if topic == m.status_topic {
            if let Some(st) = d.decode::<TrackerStatusIn>(&mut decoders, &ch, data) {
                let ts = d.t_s(t);
                d.controller.add(ts, &st);
                d.status.push(
                    t,
                    (
                        st.rejected_ids.iter().copied().collect(),
                        st.z_required_m.unwrap_or(f64::NAN),
                    ),
                );
            }
        } else if topic == m.servo_state_topic {
            if let Some(st) = d.decode::<ServoStateIn>(&mut decoders, &ch, data) {
                let ts = d.t_s(t);
                d.servo.add_state(ts, &st);
            }
        } else if topic == m.servo_calibration_topic {
            if let Some(c) = d.decode::<ServoCalibrationIn>(&mut decoders, &ch, data) {
                d.servo.add_calibration(c.k_v, c.k_w, c.cameras_differ());
            }
        } else if topic == m.servo_features_topic {
            if let Some(f) = d.decode::<ServoFeaturesIn>(&mut decoders, &ch, data) {
                let ts = d.t_s(t);
                d.servo.add_features(ts, &f);
            }
        } else if topic == m.camera_pose_live_topic {
            if let Some(p) = d.decode::<PoseInFrame>(&mut decoders, &ch, data) {
                d.servo.live = Some(p.pose);
            }
        } else if topic == m.camera_pose_desired_topic
            && let Some(p) = d.decode::<PoseInFrame>(&mut decoders, &ch, data)
        {
            d.servo.desired = Some(p.pose);
        }
    }
    if use_csv {
        d.feed_csv(None);
    }
    d.evaluate(None);

    // What the file has, for the missing-channel messages.
    let channels = stream.channels();
    let has = |topic: &str| channels.values().find(|c| c.topic == topic);
    let undecodable = |topic: &str| {
        has(topic).and_then(|c| match Decoder::for_channel(c) {
            Decoder::Undecodable(r) => Some(r),
            _ => None,
        })
    };
    let describe = |topic: &str, schema: &str| match (has(topic), undecodable(topic)) {
        (None, _) => format!("channel {topic} ({schema}) is not in the file"),
        (Some(_), Some(r)) => format!("channel {topic} is in the file but cannot be decoded: {r}"),
        (Some(_), None) => format!("channel {topic} ({schema}) has no decodable message"),
    };
    let mut missing = Vec::new();
    let mut warnings = Vec::new();
    let truth_present = use_csv || d.truth_samples > 0;
    let servo_present = d.servo.has_state();
    // A servo log carries `/camera/calibration` too (the live camera): alone it does not
    // make a log a tracking log, so a servo run is not reported as missing tracking truth.
    let tracking_related = opts.want_tracking
        || (!servo_present && !opts.want_servo)
        || [&m.pose_topic, &m.status_topic].iter().any(|t| has(t).is_some())
        || (!servo_present && has(&m.calibration_topic).is_some());
    let mut tracking_report = None;
    let mut tracking_plot = None;
    if truth_present {
        if d.pose_topic.is_empty() && d.pose_tf.is_empty() {
            missing.push(format!(
                "tracking: no vehicle pose: {}, and {} has no transform to frame `{}` (map with --pose-topic / --tf-topic / --vehicle-frame)",
                describe(&m.pose_topic, "foxglove.PoseInFrame"),
                m.tf_topic,
                m.vehicle_frame
            ));
        }
        if d.calibration.is_none() && m.camera_fov_rad.is_none() {
            let mut s = format!(
                "tracking: no camera intrinsics: {} (map with --calibration-topic, or give --camera-fov-deg H,V)",
                describe(&m.calibration_topic, "foxglove.CameraCalibration")
            );
            if let Some(p) = &d.calibration_problem {
                s.push_str(&format!("; the calibration found is unusable: {p}"));
            }
            missing.push(s);
        }
        if d.mount_tf.is_empty() && m.camera_mount.is_none() {
            missing.push(format!(
                "tracking: no camera mounting: {} has no transform `{}`→`{}` (map with --camera-frame, or give --camera-mount nadir|body)",
                m.tf_topic, m.vehicle_frame, m.camera_frame
            ));
        }
        let mut sources = BTreeMap::new();
        sources.insert(
            "truth".to_string(),
            m.targets_csv
                .as_ref()
                .map_or_else(|| m.truth_topic.clone(), |p| format!("csv:{}", p.display())),
        );
        sources.insert(
            "pose".to_string(),
            if d.pose_topic.is_empty() {
                format!("{} (child {})", m.tf_topic, m.vehicle_frame)
            } else {
                m.pose_topic.clone()
            },
        );
        let mount_src = match (m.force_camera || d.mount_tf.is_empty(), m.camera_mount) {
            (true, Some(CameraMount::Nadir)) => "nadir (option)".to_string(),
            (true, Some(CameraMount::Body)) => "body (option)".to_string(),
            _ => format!("{} ({}→{})", m.tf_topic, m.vehicle_frame, m.camera_frame),
        };
        sources.insert("camera_mount".to_string(), mount_src);
        let cal_src = match m.camera_fov_rad {
            Some((h, v)) if m.force_camera || d.calibration.is_none() => {
                format!("fov option {:.3}°×{:.3}°", h.to_degrees(), v.to_degrees())
            }
            _ => m.calibration_topic.clone(),
        };
        sources.insert("calibration".to_string(), cal_src);
        sources.insert(
            "frame_convention".to_string(),
            format!("{:?}", m.frame_convention).to_lowercase(),
        );
        if has(&m.status_topic).is_none() && !use_csv {
            warnings.push(format!(
                "tracking: channel {} (uavtrack.TrackerStatus) is not in the file: no rejected ids, every valid target counts as tracked",
                m.status_topic
            ));
        }
        let controller = d.controller.finish();
        let acc = std::mem::replace(
            &mut d.tracking,
            TrackingAcc::new(
                TrackingOptions {
                    from_s: 0.0,
                    grace_s: 0.0,
                    margin_px: 0.0,
                    altitude_floor_m: 0.0,
                },
                false,
            ),
        );
        let (r, p) = acc.finish(controller, sources);
        if r.samples == 0 && missing.is_empty() {
            missing.push(format!(
                "tracking: no truth sample could be scored ({} truth samples; {})",
                d.truth_samples,
                if d.unscored_reasons.is_empty() {
                    "all before --from or within the grace period".to_string()
                } else {
                    reasons(&d.unscored_reasons)
                }
            ));
        } else if !d.unscored_reasons.is_empty() && r.samples > 0 {
            warnings.push(format!(
                "tracking: unscored truth samples: {}",
                reasons(&d.unscored_reasons)
            ));
        }
        if missing.is_empty() || r.samples > 0 {
            tracking_report = Some(r);
            tracking_plot = p;
        }
    } else if tracking_related || has(&m.truth_topic).is_some() {
        missing.push(format!(
            "tracking: no ground truth: {} (map with --truth-topic, or give --targets-csv FILE)",
            describe(&m.truth_topic, "uavtrack.Targets")
        ));
    }
    let servo_related = opts.want_servo
        || (tracking_report.is_none() && !opts.want_tracking)
        || [&m.servo_features_topic, &m.servo_calibration_topic, &m.camera_pose_live_topic]
            .iter()
            .any(|t| has(t).is_some());
    let (servo_report, servo_plot) =
        std::mem::replace(&mut d.servo, ServoAcc::new(ServoOptions::default(), false)).finish();
    if servo_report.is_none() && (servo_related || has(&m.servo_state_topic).is_some()) {
        missing.push(format!(
            "servo: no servo errors: {} (map with --servo-state-topic)",
            describe(&m.servo_state_topic, "uavtrack.ServoState")
        ));
    }
    if let Some(s) = &servo_report {
        if s.pixel_rms_final_px.is_none() {
            warnings.push(format!(
                "servo: {}: no pixel RMS",
                describe(&m.servo_features_topic, "uavtrack.ServoFeatures")
            ));
        }
        if s.final_position_error_m.is_none() {
            warnings.push(format!(
                "servo: no Euclidean residual: needs {} and {} (foxglove.PoseInFrame)",
                m.camera_pose_live_topic, m.camera_pose_desired_topic
            ));
        }
    }
    let mut topic_names: Vec<&String> = d.topics.keys().collect();
    topic_names.sort();
    for name in topic_names {
        let st = &d.topics[name];
        if st.failed > 0 {
            warnings.push(format!(
                "{} of {} messages could not be decoded; first: {}",
                st.failed,
                st.failed + st.decoded,
                st.first_error.as_deref().unwrap_or("")
            ));
        }
    }
    if stream.unknown_channel_messages() > 0 {
        warnings.push(format!(
            "{} messages refer to an undefined channel and were skipped",
            stream.unknown_channel_messages()
        ));
    }
    if let Some(p) = log.summary_problem()
        && read_error.is_none()
        && !p.contains("no summary section")
    {
        warnings.push(format!("read by a linear scan: {p}"));
    }
    if let Some(frame) = &d.pose_frame
        && frame.to_ascii_lowercase().contains("ned")
        && m.frame_convention == geometry::FrameConvention::Enu
    {
        warnings.push(format!(
            "the vehicle pose is in frame `{frame}`, read as ENU; give --frame-convention ned if it is north-east-down"
        ));
    }
    let missing = missing.iter().map(|s| printable(s)).collect();
    let warnings = warnings.iter().map(|s| printable(s)).collect();
    let read_error = read_error.map(|s| printable(&s));
    let report = Report {
        file: path.display().to_string(),
        size_bytes: log.size_bytes(),
        messages_read: stream.messages_read(),
        indexed: stream.is_indexed(),
        log_start_ns: d.start_ns,
        tracking: tracking_report,
        servo: servo_report,
        missing,
        warnings,
        read_error,
    };
    Ok(Analysis { report, tracking_plot, servo_plot })
}

fn reasons(r: &BTreeMap<&'static str, u64>) -> String {
    r.iter().map(|(k, v)| format!("{v} {k}")).collect::<Vec<_>>().join(", ")
}
