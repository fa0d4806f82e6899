//! [`analyze_file`] in named stages:
//!
//! 1. [`targets_csv`]: the options checked, the targets CSV read (when truth comes from one);
//! 2. [`open`]: the log opened, its summary read, a stream over the mapped topics only;
//! 3. [`Driver::new`] then [`stream_and_accumulate`]: one pass in log-time order, every message
//!    decoded and handed to the accumulators ([`Driver::accept`]);
//! 4. [`score_tracking`], [`score_servo`]: each accumulator finished into its part of the
//!    report, with what was missing for it (named against the file's channels, [`Present`]);
//! 5. [`file_warnings`]: what the pass saw about the file itself (undecodable messages,
//!    unknown channels, a linear scan, a frame name that contradicts the convention);
//! 6. the [`Report`].
//!
//! Only stage 3 reads messages; the others are bounded by the number of channels.
//!
//! A PX4 ULog file (recognized by its magic) takes `analyze_ulog` instead: the same stages
//! with the ULog reader as the source of stage 3 (the pose of [`crate::ulog::pose`]).

use std::collections::{BTreeMap, HashMap, VecDeque};
use std::path::Path;
use std::sync::Arc;

use super::geometry::{self, Pinhole, PoseSample, Quat};
use super::input::{ServoCalibrationIn, ServoFeaturesIn, ServoStateIn, TargetsIn, TrackerStatusIn};
use super::report::{Report, ServoReport, TrackingReport};
use super::servo::{ServoAcc, ServoOptions, ServoPlotData};
use super::tracking::{ControllerAcc, TrackingAcc, TrackingOptions, TrackingPlotData, TruthTarget};
use super::{Analysis, AnalyzeError, AnalyzeOptions, Driver, Series, pose_sample};
use crate::decode::Decoder;
use crate::format::{CameraCalibration, FrameTransforms, PoseInFrame};
use crate::mapping::{CameraMount, Mapping};
use crate::read::{ChannelInfo, LogFile, MessageStream, printable};

/// Truth samples of a targets CSV, grouped by time.
type CsvTruth = VecDeque<(f64, Vec<TruthTarget>)>;

/// What a log lacked for a score (`missing`) and what is doubtful (`warnings`), in the order
/// found.
#[derive(Default)]
struct Notes {
    missing: Vec<String>,
    warnings: Vec<String>,
}

/// Analyzes one log.
///
/// # Errors
/// The file cannot be opened or is not MCAP, invalid options, an unreadable targets CSV.
/// Everything else (missing channels, a corrupt tail, undecodable messages) is in the report.
pub fn analyze_file(path: &Path, opts: &AnalyzeOptions) -> Result<Analysis, AnalyzeError> {
    if crate::ulog::sniff(path) {
        return analyze_ulog(path, opts);
    }
    let csv = targets_csv(opts)?;
    let (auto_opts, auto_notes) = crate::ros2::auto::resolve(path, opts);
    let opts = auto_opts.as_ref().unwrap_or(opts);
    let (log, mut stream) = open(path, &opts.mapping)?;
    let start_ns = log.summary().and_then(|s| s.stats.as_ref()).map(|s| s.message_start_time);
    let mut d = Driver::new(opts, start_ns, csv);
    let read_error = stream_and_accumulate(&mut d, &mut stream);

    let channels = stream.channels();
    let present = Present { channels: &channels };
    let mut notes = Notes { warnings: auto_notes, ..Notes::default() };
    let (tracking, tracking_plot) = score_tracking(&mut d, &present, &mut notes);
    let (servo, servo_plot) = score_servo(&mut d, &present, tracking.is_some(), &mut notes);
    file_warnings(&d, &stream, &log, read_error.is_some(), &mut notes);

    let report = Report {
        file: path.display().to_string(),
        size_bytes: log.size_bytes(),
        messages_read: stream.messages_read(),
        indexed: stream.is_indexed(),
        log_start_ns: d.start_ns,
        tracking,
        servo,
        missing: notes.missing.iter().map(|s| printable(s)).collect(),
        warnings: notes.warnings.iter().map(|s| printable(s)).collect(),
        read_error: read_error.map(|s| printable(&s)),
    };
    Ok(Analysis { report, tracking_plot, servo_plot })
}

/// Stage 1: the options checked; the truth samples of `--targets-csv`, when given.
fn targets_csv(opts: &AnalyzeOptions) -> Result<Option<CsvTruth>, AnalyzeError> {
    opts.validate()?;
    let Some(p) = &opts.mapping.targets_csv else { return Ok(None) };
    let csv = crate::mapping::read_targets_csv(p, opts.mapping.targets_csv_max_rows)
        .map_err(AnalyzeError::TargetsCsv)?;
    let mut out = CsvTruth::new();
    for r in &csv.rows {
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
    Ok(Some(out))
}

/// Stage 2: the log and a stream of the mapped topics.
fn open(path: &Path, m: &Mapping) -> Result<(LogFile, MessageStream), AnalyzeError> {
    let log = LogFile::open(path)?;
    let stream = log.messages(Some(&m.topics()))?;
    Ok((log, stream))
}

/// Stage 3: every message of the stream into the accumulators; the read error that ended the
/// pass early, if any (what was read before it is still scored).
fn stream_and_accumulate(d: &mut Driver<'_>, stream: &mut MessageStream) -> Option<String> {
    let mut decoders: HashMap<u16, Decoder> = HashMap::new();
    let use_csv = d.csv_given;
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
        let ch = Arc::clone(msg.channel);
        d.accept(&mut decoders, &ch, t, msg.data, use_csv);
    }
    if use_csv {
        d.feed_csv(None);
    }
    d.evaluate(None);
    read_error
}

impl<'a> Driver<'a> {
    /// An empty pass: nothing seen yet; `csv` the truth of a targets CSV (`None`: the truth
    /// topic).
    fn new(opts: &'a AnalyzeOptions, start_ns: Option<u64>, csv: Option<CsvTruth>) -> Self {
        Driver {
            opts,
            start_ns,
            pose_topic: Series::default(),
            pose_tf: Series::default(),
            mount_tf: Series::default(),
            calibration: None,
            calibration_problem: None,
            status: Series::default(),
            pending: VecDeque::new(),
            csv_given: csv.is_some(),
            csv: csv.unwrap_or_default(),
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
        }
    }

    /// One message at log time `t` of channel `ch`, by the mapped topic it is on.
    fn accept(
        &mut self,
        decoders: &mut HashMap<u16, Decoder>,
        ch: &ChannelInfo,
        t: u64,
        data: &[u8],
        use_csv: bool,
    ) {
        let m = &self.opts.mapping;
        let topic = ch.topic.as_str();
        if topic == m.pose_topic {
            if let Some(p) = self.decode::<PoseInFrame>(decoders, ch, data) {
                self.pose_topic.push(t, pose_sample(&p.pose));
                if self.pose_frame.is_none() {
                    self.pose_frame = Some(p.frame_id);
                }
            }
        } else if topic == m.tf_topic || topic == m.tf_static_topic {
            if let Some(tf) = self.decode::<FrameTransforms>(decoders, ch, data) {
                let m = &self.opts.mapping;
                for x in &tf.transforms {
                    let s = PoseSample {
                        p: [x.translation.x, x.translation.y, x.translation.z],
                        q: Quat::of(&x.rotation),
                    };
                    if x.child_frame_id == m.vehicle_frame {
                        self.pose_tf.push(t, s);
                    } else if x.parent_frame_id == m.vehicle_frame
                        && x.child_frame_id == m.camera_frame
                    {
                        self.mount_tf.push(t, s);
                    }
                }
            }
        } else if topic == m.calibration_topic {
            if let Some(c) = self.decode::<CameraCalibration>(decoders, ch, data) {
                match Pinhole::of_calibration(&c) {
                    Ok(p) => self.calibration = Some(p),
                    Err(e) => self.calibration_problem = Some(e),
                }
            }
        } else if topic == m.truth_topic && !use_csv {
            if let Some(tr) = self.decode::<TargetsIn>(decoders, ch, data) {
                let conv = self.opts.mapping.frame_convention;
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
                self.truth_samples += 1;
                self.pending.push_back((t, targets));
            }
        } else if topic == m.status_topic {
            if let Some(st) = self.decode::<TrackerStatusIn>(decoders, ch, data) {
                let ts = self.t_s(t);
                self.controller.add(ts, &st);
                self.status.push(
                    t,
                    (
                        st.rejected_ids.iter().copied().collect(),
                        st.z_required_m.unwrap_or(f64::NAN),
                    ),
                );
            }
        } else if topic == m.servo_state_topic {
            if let Some(st) = self.decode::<ServoStateIn>(decoders, ch, data) {
                let ts = self.t_s(t);
                self.servo.add_state(ts, &st);
            }
        } else if topic == m.servo_calibration_topic {
            if let Some(c) = self.decode::<ServoCalibrationIn>(decoders, ch, data) {
                self.servo.add_calibration(c.k_v, c.k_w, c.cameras_differ());
            }
        } else if topic == m.servo_features_topic {
            if let Some(f) = self.decode::<ServoFeaturesIn>(decoders, ch, data) {
                let ts = self.t_s(t);
                self.servo.add_features(ts, &f);
            }
        } else if topic == m.camera_pose_live_topic {
            if let Some(p) = self.decode::<PoseInFrame>(decoders, ch, data) {
                self.servo.live = Some(p.pose);
            }
        } else if topic == m.camera_pose_desired_topic
            && let Some(p) = self.decode::<PoseInFrame>(decoders, ch, data)
        {
            self.servo.desired = Some(p.pose);
        }
    }
}

/// The file's channels, for naming what is missing.
struct Present<'c> {
    channels: &'c BTreeMap<u16, Arc<ChannelInfo>>,
}

impl Present<'_> {
    fn has(&self, topic: &str) -> Option<&ChannelInfo> {
        self.channels.values().find(|c| c.topic == topic).map(|c| &**c)
    }

    /// Why no message of `topic` (schema `schema`) could be used.
    fn describe(&self, topic: &str, schema: &str) -> String {
        let undecodable = self.has(topic).and_then(|c| match Decoder::for_channel(c) {
            Decoder::Undecodable(r) => Some(r),
            _ => None,
        });
        match (self.has(topic), undecodable) {
            (None, _) => format!("channel {topic} ({schema}) is not in the file"),
            (Some(_), Some(r)) => {
                format!("channel {topic} is in the file but cannot be decoded: {r}")
            }
            (Some(_), None) => format!("channel {topic} ({schema}) has no decodable message"),
        }
    }
}

/// Stage 4a: the tracking scores, when there is truth; else whether their absence is worth
/// naming.
fn score_tracking(
    d: &mut Driver<'_>,
    present: &Present<'_>,
    notes: &mut Notes,
) -> (Option<TrackingReport>, Option<TrackingPlotData>) {
    let opts = d.opts;
    let m = &opts.mapping;
    let use_csv = d.csv_given;
    let truth_present = use_csv || d.truth_samples > 0;
    let servo_present = d.servo.has_state();
    // A servo log carries `/camera/calibration` too (the live camera): alone it does not
    // make a log a tracking log, so a servo run is not reported as missing tracking truth.
    let tracking_related = opts.want_tracking
        || (!servo_present && !opts.want_servo)
        || [&m.pose_topic, &m.status_topic].iter().any(|t| present.has(t).is_some())
        || (!servo_present && present.has(&m.calibration_topic).is_some());
    if !truth_present {
        if tracking_related || present.has(&m.truth_topic).is_some() {
            notes.missing.push(format!(
                "tracking: no ground truth: {} (map with --truth-topic, or give --targets-csv FILE)",
                present.describe(&m.truth_topic, "uavtrack.Targets")
            ));
        }
        return (None, None);
    }
    let missing = &mut notes.missing;
    if d.pose_topic.is_empty() && d.pose_tf.is_empty() {
        missing.push(format!(
            "tracking: no vehicle pose: {}, and {} has no transform to frame `{}` (map with --pose-topic / --tf-topic / --vehicle-frame)",
            present.describe(&m.pose_topic, "foxglove.PoseInFrame"),
            m.tf_topic,
            m.vehicle_frame
        ));
    }
    if d.calibration.is_none() && m.camera_fov_rad.is_none() {
        let mut s = format!(
            "tracking: no camera intrinsics: {} (map with --calibration-topic, or give --camera-fov-deg H,V)",
            present.describe(&m.calibration_topic, "foxglove.CameraCalibration")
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
    let sources = tracking_sources(d, m);
    if present.has(&m.status_topic).is_none() && !use_csv {
        notes.warnings.push(format!(
            "tracking: channel {} (uavtrack.TrackerStatus) is not in the file: no rejected ids, every valid target counts as tracked",
            m.status_topic
        ));
    }
    let controller = d.controller.finish();
    let finished =
        TrackingOptions { from_s: 0.0, grace_s: 0.0, margin_px: 0.0, altitude_floor_m: 0.0 };
    let acc = std::mem::replace(&mut d.tracking, TrackingAcc::new(finished, false));
    let (r, p) = acc.finish(controller, sources);
    if r.samples == 0 && notes.missing.is_empty() {
        notes.missing.push(format!(
            "tracking: no truth sample could be scored ({} truth samples; {})",
            d.truth_samples,
            if d.unscored_reasons.is_empty() {
                "all before --from or within the grace period".to_string()
            } else {
                reasons(&d.unscored_reasons)
            }
        ));
    } else if !d.unscored_reasons.is_empty() && r.samples > 0 {
        notes
            .warnings
            .push(format!("tracking: unscored truth samples: {}", reasons(&d.unscored_reasons)));
    }
    if notes.missing.is_empty() || r.samples > 0 { (Some(r), p) } else { (None, None) }
}

/// Where each input of the tracking scores came from (`tracking.sources` of the report).
fn tracking_sources(d: &Driver<'_>, m: &Mapping) -> BTreeMap<String, String> {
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
    sources
        .insert("frame_convention".to_string(), format!("{:?}", m.frame_convention).to_lowercase());
    sources
}

/// Stage 4b: the servo scores, and what they lacked.
fn score_servo(
    d: &mut Driver<'_>,
    present: &Present<'_>,
    tracking_scored: bool,
    notes: &mut Notes,
) -> (Option<ServoReport>, Option<ServoPlotData>) {
    let opts = d.opts;
    let m = &opts.mapping;
    let servo_related = opts.want_servo
        || (!tracking_scored && !opts.want_tracking)
        || [&m.servo_features_topic, &m.servo_calibration_topic, &m.camera_pose_live_topic]
            .iter()
            .any(|t| present.has(t).is_some());
    let (report, plot) =
        std::mem::replace(&mut d.servo, ServoAcc::new(ServoOptions::default(), false)).finish();
    if report.is_none() && (servo_related || present.has(&m.servo_state_topic).is_some()) {
        notes.missing.push(format!(
            "servo: no servo errors: {} (map with --servo-state-topic)",
            present.describe(&m.servo_state_topic, "uavtrack.ServoState")
        ));
    }
    if let Some(s) = &report {
        if s.pixel_rms_final_px.is_none() {
            notes.warnings.push(format!(
                "servo: {}: no pixel RMS",
                present.describe(&m.servo_features_topic, "uavtrack.ServoFeatures")
            ));
        }
        if s.final_position_error_m.is_none() {
            notes.warnings.push(format!(
                "servo: no Euclidean residual: needs {} and {} (foxglove.PoseInFrame)",
                m.camera_pose_live_topic, m.camera_pose_desired_topic
            ));
        }
    }
    (report, plot)
}

/// Stage 5: what the pass saw about the file itself.
fn file_warnings(
    d: &Driver<'_>,
    stream: &MessageStream,
    log: &LogFile,
    read_error: bool,
    notes: &mut Notes,
) {
    let mut topic_names: Vec<&String> = d.topics.keys().collect();
    topic_names.sort();
    for name in topic_names {
        let st = &d.topics[name];
        if st.failed > 0 {
            notes.warnings.push(format!(
                "{} of {} messages could not be decoded; first: {}",
                st.failed,
                st.failed + st.decoded,
                st.first_error.as_deref().unwrap_or("")
            ));
        }
    }
    if stream.unknown_channel_messages() > 0 {
        notes.warnings.push(format!(
            "{} messages refer to an undefined channel and were skipped",
            stream.unknown_channel_messages()
        ));
    }
    if let Some(p) = log.summary_problem()
        && !read_error
        && !p.contains("no summary section")
    {
        notes.warnings.push(format!("read by a linear scan: {p}"));
    }
    if let Some(frame) = &d.pose_frame
        && frame.to_ascii_lowercase().contains("ned")
        && d.opts.mapping.frame_convention == geometry::FrameConvention::Enu
    {
        notes.warnings.push(format!(
            "the vehicle pose is in frame `{frame}`, read as ENU; give --frame-convention ned if it is north-east-down"
        ));
    }
}

fn reasons(r: &BTreeMap<&'static str, u64>) -> String {
    r.iter().map(|(k, v)| format!("{v} {k}")).collect::<Vec<_>>().join(", ")
}

/// [`analyze_file`] of a PX4 ULog file: the same stages with a ULog source in place of the
/// MCAP stream. The pose comes from [`crate::ulog::pose`] (`vehicle_local_position` and
/// `vehicle_attitude` of instance `opts.ulog_instance`), in NED/FRD whatever
/// `--frame-convention` says; times are [`crate::ulog::log_time_of_us`] and the log start is
/// the earliest of them over the data and logged-text messages (what `convert` writes as the
/// MCAP's first log time), found by a first pass.
fn analyze_ulog(path: &Path, opts: &AnalyzeOptions) -> Result<Analysis, AnalyzeError> {
    use crate::ulog::pose::{ATTITUDE_TOPIC, POSITION_TOPIC, PairingQueue};
    let csv = targets_csv(opts)?;
    let mut uopts = opts.clone();
    uopts.mapping.frame_convention = geometry::FrameConvention::Ned;
    uopts.mapping.pose_topic =
        format!("ulog:{POSITION_TOPIC}+{ATTITUDE_TOPIC} (instance {})", opts.ulog_instance);
    let (start_ns, _) = crate::ulog::first_log_time_ns(path)?;
    let mut reader = crate::ulog::UlogReader::open(path)?;
    let size_bytes = reader.size_bytes();
    let header_us = reader.header_timestamp_us;
    let mut d = Driver::new(&uopts, start_ns, csv);
    let use_csv = d.csv_given;
    let mut pairing = PairingQueue::new(opts.ulog_instance);
    let mut poses = Vec::new();
    let mut read_error = None;
    let mut dropouts = (0u64, 0u64);
    while let Some(e) = reader.next_event() {
        let e = match e {
            Ok(e) => e,
            Err(e) => {
                read_error = Some(e.to_string());
                break;
            }
        };
        if let crate::ulog::Event::Dropout(ms) = e {
            dropouts.0 += 1;
            dropouts.1 += u64::from(ms);
        }
        pairing.accept(&e, &mut poses);
        for (t_us, p) in poses.drain(..) {
            let Some(t) = crate::ulog::log_time_of_us(header_us, t_us) else { continue };
            if d.start_ns.is_none() {
                d.start_ns = Some(t);
            }
            if use_csv {
                d.feed_csv(Some(t));
            }
            d.evaluate(Some(t));
            d.pose_topic.push(t, p);
            if d.pose_frame.is_none() {
                d.pose_frame = Some(crate::ulog::convert::WORLD_FRAME.to_string());
            }
        }
    }
    pairing.finish();
    if use_csv {
        d.feed_csv(None);
    }
    d.evaluate(None);

    let channels = BTreeMap::new();
    let present = Present { channels: &channels };
    let mut notes = Notes::default();
    if let Some(p) = &pairing.problem {
        notes.missing.push(format!("tracking: no vehicle pose: {p}"));
    } else if pairing.positions == 0 || pairing.attitude_samples == 0 {
        notes.missing.push(format!(
            "tracking: no vehicle pose: the ULog file has {} {POSITION_TOPIC} and {} {ATTITUDE_TOPIC} messages of instance {} (choose another with --ulog-instance)",
            pairing.positions, pairing.attitude_samples, opts.ulog_instance
        ));
    }
    let (tracking, tracking_plot) = if notes.missing.is_empty() {
        score_tracking(&mut d, &present, &mut notes)
    } else {
        (None, None)
    };
    let dr = pairing.dropped;
    let dropped =
        dr.before_attitude + dr.after_attitude + dr.out_of_order + dr.overflow + dr.non_finite;
    if dropped > 0 {
        notes.warnings.push(format!(
            "ULog pose: {dropped} samples without a pose ({} positions before the first attitude, {} after the last, {} out of time order, {} non-finite, {} over the waiting limit)",
            dr.before_attitude, dr.after_attitude, dr.out_of_order, dr.non_finite, dr.overflow
        ));
    }
    if dropouts.0 > 0 {
        notes.warnings.push(format!(
            "the ULog file has {} dropouts ({} ms of data lost in all)",
            dropouts.0, dropouts.1
        ));
    }
    let report = Report {
        file: path.display().to_string(),
        size_bytes,
        messages_read: pairing.positions + pairing.attitude_samples,
        indexed: false,
        log_start_ns: d.start_ns,
        tracking,
        servo: None,
        missing: notes.missing.iter().map(|s| printable(s)).collect(),
        warnings: notes.warnings.iter().map(|s| printable(s)).collect(),
        read_error: read_error.map(|s| printable(&s)),
    };
    Ok(Analysis { report, tracking_plot, servo_plot: None })
}
