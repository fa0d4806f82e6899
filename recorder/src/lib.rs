//! The MCAP flight-log recorder: a [`Sink`] of the co-simulation master that writes the
//! log of `docs/flight-log.md` in the format of [`uavtrack_flightlog`].
//!
//! What it must not know: the analyzer, the command line, and the scenario's text (every
//! parameter and input of the run comes from the master's [`RunInfo`], as data).
//!
//! The file: chunked, zstd-compressed (single-threaded, so the bytes do not depend on the
//! machine), with message indexes, chunk indexes, statistics and a summary section, written
//! by [`mcap_out::FlatWriter`], whose memory does not grow with the log (chunk indexes go to
//! a temporary file until the summary is written). One
//! channel per topic of the run kind, JSON-encoded with the `jsonschema` of its message type
//! ([`uavtrack_flightlog::schema_json`]); log time = publish time = nanoseconds of simulation
//! time since the start. Before the first message: the run's metadata record, one metadata
//! record per FMU instance ([`uavtrack_flightlog::records`]) and the resolved scenario as the
//! attachment `scenario.toml` — or, for a run whose source is another file (an SSP system's
//! `SystemStructure.ssd`), that file in its place ([`McapRecorder::with_source`]).
//!
//! Determinism: nothing reads the wall clock (attachment times are 0), every map is ordered,
//! messages are written in a fixed topic order per sample, floats are printed in their
//! shortest round-trip form, and compression runs on the calling thread. The same run gives
//! the same bytes.
//!
//! The FMU instances are found by model identifier, not by instance name: tracking runs need
//! `multirotor`, `targets` and `tracker`; servo runs two `camera` instances (parameter `mode`
//! = `servo` for the live camera, `teach` for the teaching camera) and `servo`. Per-slot
//! variables are paired by slot index (the targets FMU's slot i feeds the tracker's slot i,
//! the camera's feature i the servo's feature i). What is logged on each topic is described
//! in [`tracking`] and [`servo`].
//!
//! Rates: the master hands over every macro step (0.01 s in the built-ins); the recorder
//! writes each topic on its own grid of simulation time ([`RecorderOptions`]: 20 Hz for the
//! vehicle and servo state, 10 Hz for targets, tracker status, scene and annotations, 1 Hz
//! for the camera calibrations), always including t = 0; a topic is written at the first
//! sample at or after each multiple of its period. [`RecorderOptions::full_rate`] writes
//! every sample.
//!
//! Non-finite numbers cannot be written as JSON numbers: a non-finite FMU output is logged as
//! 0 and counted; the count is in the metadata record `uavtrack.run.end`
//! ([`RUN_END_METADATA`]) written when the run finishes.

pub mod geometry;
pub mod mcap_out;
pub mod servo;
pub mod tracking;

use std::collections::BTreeMap;
use std::fs::File;
use std::io::{BufWriter, Seek, Write};
use std::path::Path;

use uavtrack_master::{FmuInfo, RunInfo, Sink, SinkError, Snapshot, Value};

use uavtrack_flightlog::{self as format, Message, Timestamp};

pub use uavtrack_flightlog::records::RUN_END_METADATA;

/// What can go wrong while recording.
#[derive(Debug, thiserror::Error)]
pub enum RecordError {
    /// The output file could not be created or written.
    #[error("cannot create `{path}`")]
    Create {
        /// The file.
        path: String,
        /// The cause.
        source: std::io::Error,
    },
    /// Writing or flushing failed.
    #[error("write error: {0}")]
    Io(#[from] std::io::Error),
    /// A scenario kind the recorder has no channel set for.
    #[error("scenario kind `{0}`: the recorder writes `tracking` and `servo` runs")]
    UnknownKind(String),
    /// A needed FMU is not part of the run.
    #[error("a {kind} run needs {what}; the run has {have}")]
    MissingFmu {
        /// Run kind.
        kind: &'static str,
        /// What is missing.
        what: String,
        /// The instances there are (`instance (model)`).
        have: String,
    },
    /// A needed variable is missing from a snapshot or the parameters.
    #[error("{instance}: no {what} `{variable}`")]
    MissingVariable {
        /// Instance.
        instance: String,
        /// `output` or `parameter`.
        what: &'static str,
        /// Variable name.
        variable: String,
    },
    /// A variable has the wrong type.
    #[error("{instance}.{variable}: expected {expected}, got {got:?}")]
    WrongType {
        /// Instance.
        instance: String,
        /// Variable name.
        variable: String,
        /// The expected type.
        expected: &'static str,
        /// The value found.
        got: Value,
    },
    /// A parameter value the recorder cannot use.
    #[error("{instance}.{variable}: {reason}")]
    BadParameter {
        /// Instance.
        instance: String,
        /// Parameter name.
        variable: String,
        /// Why.
        reason: String,
    },
    /// `sample` or `finish` before `start`, or anything after `finish`.
    #[error("recorder used out of order: {0}")]
    Order(&'static str),
}

impl From<RecordError> for SinkError {
    fn from(e: RecordError) -> Self {
        SinkError(e.to_string())
    }
}

/// A file attached to the log as the run's source, in place of `scenario.toml`
/// ([`McapRecorder::with_source`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SourceFile {
    /// Attachment name, e.g. `SystemStructure.ssd`.
    pub name: String,
    /// Media type, e.g. `application/x-ssp-definition`.
    pub media_type: String,
    /// The file's bytes.
    pub data: Vec<u8>,
}

/// Recorder settings.
#[derive(Clone, Debug, PartialEq)]
pub struct RecorderOptions {
    /// Image width of the tracking camera's derived pinhole, px (default 1280; see
    /// [`geometry::TrackingIntrinsics`]).
    pub image_width_px: u32,
    /// zstd level (default 0 = zstd's default, 3).
    pub zstd_level: u32,
    /// Target uncompressed chunk size, bytes (default 1 MiB).
    pub chunk_size_bytes: u64,
    /// Period of the fast topics, s (default 0.05 = 20 Hz; 0 = every sample): tracking
    /// `/tf`, `/vehicle/pose`, `/vehicle/state`; servo `/tf`, `/servo/features`,
    /// `/servo/state`, `/camera/pose/*`.
    pub state_period_s: f64,
    /// Tracking: period of `/targets/truth`, `/targets/measured` and `/tracker/status`, s
    /// (default 0.1; 0 = every sample). The vehicle topics follow `state_period_s`.
    pub targets_period_s: f64,
    /// Tracking: period of `/scene`, s (default 0.1; 0 = every sample).
    pub scene_period_s: f64,
    /// Servo: period of `/camera/annotations`, s (default 0.1; 0 = every sample).
    pub annotations_period_s: f64,
}

impl RecorderOptions {
    /// Every topic at every sample (calibrations still once per second).
    #[must_use]
    pub fn full_rate() -> Self {
        Self {
            state_period_s: 0.0,
            targets_period_s: 0.0,
            scene_period_s: 0.0,
            annotations_period_s: 0.0,
            ..Self::default()
        }
    }
}

impl Default for RecorderOptions {
    fn default() -> Self {
        Self {
            image_width_px: 1280,
            zstd_level: 0,
            chunk_size_bytes: 1024 * 1024,
            state_period_s: 0.05,
            targets_period_s: 0.1,
            scene_period_s: 0.1,
            annotations_period_s: 0.1,
        }
    }
}

/// One channel: topic, schema name and schema text.
#[derive(Clone, Debug)]
pub struct ChannelSpec {
    /// Topic.
    pub topic: &'static str,
    /// Schema name.
    pub schema_name: &'static str,
    /// The `jsonschema` text.
    pub schema: String,
}

impl ChannelSpec {
    /// The channel of message type `T` on `topic`.
    #[must_use]
    pub fn of<T: Message>(topic: &'static str) -> Self {
        Self { topic, schema_name: T::SCHEMA_NAME, schema: format::schema_json::<T>() }
    }
}

/// The messages of one sample, in writing order.
#[derive(Debug, Default)]
pub struct Batch {
    items: Vec<(&'static str, Vec<u8>)>,
}

impl Batch {
    /// Appends a message on `topic`.
    pub fn push<T: Message>(&mut self, topic: &'static str, msg: &T) {
        let bytes = serde_json::to_vec(msg).expect("message types serialize to JSON");
        self.items.push((topic, bytes));
    }

    /// The messages (topic, JSON bytes).
    #[must_use]
    pub fn items(&self) -> &[(&'static str, Vec<u8>)] {
        &self.items
    }
}

/// Typed access to one snapshot's outputs (non-finite reals are counted and read as 0).
pub struct Outputs<'a> {
    snap: &'a Snapshot,
    nonfinite: u64,
}

impl<'a> Outputs<'a> {
    /// Wraps a snapshot.
    #[must_use]
    pub fn new(snap: &'a Snapshot) -> Self {
        Self { snap, nonfinite: 0 }
    }

    /// Non-finite reals read so far.
    #[must_use]
    pub fn nonfinite(&self) -> u64 {
        self.nonfinite
    }

    fn value(&self, instance: &str, variable: &str) -> Result<&'a Value, RecordError> {
        self.snap.get(instance, variable).ok_or_else(|| RecordError::MissingVariable {
            instance: instance.into(),
            what: "output",
            variable: variable.into(),
        })
    }

    /// Whether the output exists.
    #[must_use]
    pub fn has(&self, instance: &str, variable: &str) -> bool {
        self.snap.get(instance, variable).is_some()
    }

    /// A real (or integer / boolean) output.
    pub fn real(&mut self, instance: &str, variable: &str) -> Result<f64, RecordError> {
        let v = self.value(instance, variable)?;
        let x = v.as_f64().ok_or_else(|| wrong(instance, variable, "a number", v))?;
        if x.is_finite() {
            Ok(x)
        } else {
            self.nonfinite += 1;
            Ok(0.0)
        }
    }

    /// An integer output.
    pub fn int(&self, instance: &str, variable: &str) -> Result<i64, RecordError> {
        let v = self.value(instance, variable)?;
        v.as_i64().ok_or_else(|| wrong(instance, variable, "an integer", v))
    }

    /// A boolean output.
    pub fn boolean(&self, instance: &str, variable: &str) -> Result<bool, RecordError> {
        let v = self.value(instance, variable)?;
        v.as_bool().ok_or_else(|| wrong(instance, variable, "a boolean", v))
    }
}

fn wrong(instance: &str, variable: &str, expected: &'static str, got: &Value) -> RecordError {
    RecordError::WrongType {
        instance: instance.into(),
        variable: variable.into(),
        expected,
        got: got.clone(),
    }
}

/// Typed access to one instance's parameters.
pub struct Params<'a> {
    fmu: &'a FmuInfo,
}

impl<'a> Params<'a> {
    /// Wraps an instance's info.
    #[must_use]
    pub fn new(fmu: &'a FmuInfo) -> Self {
        Self { fmu }
    }

    fn value(&self, name: &str) -> Result<&'a Value, RecordError> {
        self.fmu.parameters.get(name).ok_or_else(|| RecordError::MissingVariable {
            instance: self.fmu.instance.clone(),
            what: "parameter",
            variable: name.into(),
        })
    }

    /// A real parameter (must be finite).
    pub fn real(&self, name: &str) -> Result<f64, RecordError> {
        let v = self.value(name)?;
        match v.as_f64() {
            Some(x) if x.is_finite() => Ok(x),
            _ => Err(wrong(&self.fmu.instance, name, "a finite number", v)),
        }
    }

    /// A string parameter.
    pub fn string(&self, name: &str) -> Result<&'a str, RecordError> {
        match self.value(name)? {
            Value::Str(s) => Ok(s),
            v => Err(wrong(&self.fmu.instance, name, "a string", v)),
        }
    }

    /// An integer parameter.
    pub fn int(&self, name: &str) -> Result<i64, RecordError> {
        let v = self.value(name)?;
        v.as_i64().ok_or_else(|| wrong(&self.fmu.instance, name, "an integer", v))
    }
}

/// The instances of `model` in the run.
pub(crate) fn instances_of<'a>(info: &'a RunInfo, model: &str) -> Vec<&'a FmuInfo> {
    info.fmus.iter().filter(|f| f.model_identifier == model).collect()
}

/// Exactly one instance of `model`.
pub(crate) fn one_of<'a>(
    info: &'a RunInfo,
    kind: &'static str,
    model: &str,
) -> Result<&'a FmuInfo, RecordError> {
    match instances_of(info, model).as_slice() {
        [one] => Ok(one),
        found => Err(RecordError::MissingFmu {
            kind,
            what: format!("exactly one `{model}` FMU (found {})", found.len()),
            have: describe_fmus(info),
        }),
    }
}

pub(crate) fn describe_fmus(info: &RunInfo) -> String {
    let v: Vec<String> =
        info.fmus.iter().map(|f| format!("{} ({})", f.instance, f.model_identifier)).collect();
    if v.is_empty() { "none".into() } else { v.join(", ") }
}

enum Layout {
    Tracking(tracking::TrackingLayout),
    Servo(servo::ServoLayout),
}

impl Layout {
    fn channels(&self) -> Vec<ChannelSpec> {
        match self {
            Layout::Tracking(_) => tracking::TrackingLayout::channels(),
            Layout::Servo(_) => servo::ServoLayout::channels(),
        }
    }
}

struct Started<W: Write + Seek> {
    writer: mcap_out::FlatWriter<W>,
    layout: Layout,
    /// topic → (channel id, next sequence number).
    channels: BTreeMap<&'static str, (u16, u32)>,
    samples: u64,
    messages: u64,
    nonfinite: u64,
    last_time_ns: Option<u64>,
}

/// The MCAP recorder; see the module docs.
pub struct McapRecorder<W: Write + Seek> {
    options: RecorderOptions,
    source: Option<SourceFile>,
    pending: Option<W>,
    started: Option<Started<W>>,
    finished: Option<W>,
}

impl McapRecorder<BufWriter<File>> {
    /// A recorder writing to a new file at `path` (truncated if it exists).
    ///
    /// # Errors
    /// The file cannot be created.
    pub fn create(path: &Path, options: RecorderOptions) -> Result<Self, RecordError> {
        let file = File::create(path)
            .map_err(|source| RecordError::Create { path: path.display().to_string(), source })?;
        Ok(Self::new(BufWriter::new(file), options))
    }
}

impl<W: Write + Seek> McapRecorder<W> {
    /// A recorder writing to `writer`.
    #[must_use]
    pub fn new(writer: W, options: RecorderOptions) -> Self {
        Self { options, source: None, pending: Some(writer), started: None, finished: None }
    }

    /// Attaches `source` in place of `scenario.toml`: the file the run was read from when
    /// that is not a scenario TOML (e.g. an SSP system's `SystemStructure.ssd`). Everything
    /// else of the log stays as it is.
    #[must_use]
    pub fn with_source(mut self, source: SourceFile) -> Self {
        self.source = Some(source);
        self
    }

    /// The underlying writer after [`Sink::finish`] (e.g. the bytes of a `Cursor`).
    #[must_use]
    pub fn into_inner(self) -> Option<W> {
        self.finished
    }

    /// Samples recorded so far.
    #[must_use]
    pub fn samples(&self) -> u64 {
        self.started.as_ref().map_or(0, |s| s.samples)
    }

    fn start_impl(&mut self, info: &RunInfo) -> Result<(), RecordError> {
        let w = self.pending.take().ok_or(RecordError::Order("start called twice"))?;
        let layout = match info.scenario_kind.as_str() {
            "tracking" => Layout::Tracking(tracking::TrackingLayout::new(info, &self.options)?),
            "servo" => Layout::Servo(servo::ServoLayout::new(info, &self.options)?),
            other => return Err(RecordError::UnknownKind(other.to_owned())),
        };
        let mut writer =
            mcap_out::FlatWriter::new(w, self.options.chunk_size_bytes, self.options.zstd_level)?;
        writer.write_metadata(format::records::RUN_METADATA, &run_metadata(info))?;
        for fmu in &info.fmus {
            writer.write_metadata(
                &format!("{}{}", format::records::FMU_METADATA_PREFIX, fmu.instance),
                &fmu_metadata(fmu),
            )?;
        }
        let (name, media_type, data) = match &self.source {
            Some(f) => (f.name.as_str(), f.media_type.as_str(), f.data.as_slice()),
            None => (
                format::records::SCENARIO_ATTACHMENT,
                "application/toml",
                info.scenario_toml.as_bytes(),
            ),
        };
        writer.attach(0, 0, name, media_type, data)?;
        let mut channels = BTreeMap::new();
        for spec in layout.channels() {
            let schema =
                writer.add_schema(spec.schema_name, "jsonschema", spec.schema.as_bytes())?;
            let id = writer.add_channel(schema, spec.topic, "json", &BTreeMap::new())?;
            channels.insert(spec.topic, (id, 0));
        }
        self.started = Some(Started {
            writer,
            layout,
            channels,
            samples: 0,
            messages: 0,
            nonfinite: 0,
            last_time_ns: None,
        });
        Ok(())
    }

    fn sample_impl(&mut self, snap: &Snapshot) -> Result<(), RecordError> {
        let s = self.started.as_mut().ok_or(RecordError::Order("sample before start"))?;
        let t_ns = Timestamp::nanos_of_seconds(snap.time_s);
        if s.last_time_ns.is_some_and(|last| t_ns <= last) {
            return Err(RecordError::Order("sample times must increase by at least 1 ns"));
        }
        let mut out = Outputs::new(snap);
        let mut batch = Batch::default();
        match &mut s.layout {
            Layout::Tracking(l) => l.sample(&mut out, t_ns, &mut batch)?,
            Layout::Servo(l) => l.sample(&mut out, t_ns, &mut batch)?,
        }
        for (topic, data) in &batch.items {
            let (id, seq) = s.channels.get_mut(topic).expect("every topic has a channel");
            s.writer.write_message(*id, *seq, t_ns, t_ns, data)?;
            *seq = seq.wrapping_add(1);
            s.messages += 1;
        }
        s.nonfinite += out.nonfinite();
        s.samples += 1;
        s.last_time_ns = Some(t_ns);
        Ok(())
    }

    fn finish_impl(&mut self) -> Result<(), RecordError> {
        let mut s = self.started.take().ok_or(RecordError::Order("finish before start"))?;
        let end_s = s.last_time_ns.map_or(0.0, |ns| Timestamp::from_nanos(ns).as_seconds());
        let metadata = BTreeMap::from([
            ("samples".to_string(), s.samples.to_string()),
            ("messages".to_string(), s.messages.to_string()),
            ("nonfinite_values".to_string(), s.nonfinite.to_string()),
            ("end_time_s".to_string(), Value::Real(end_s).to_text()),
        ]);
        s.writer.write_metadata(RUN_END_METADATA, &metadata)?;
        let w = s.writer.finish()?;
        self.finished = Some(w);
        Ok(())
    }
}

/// The `uavtrack.run` metadata.
fn run_metadata(info: &RunInfo) -> BTreeMap<String, String> {
    let mut versions: Vec<&str> = info.fmus.iter().map(|f| f.fmi_version.as_str()).collect();
    versions.sort_unstable();
    versions.dedup();
    let fmus: Vec<&str> = info.fmus.iter().map(|f| f.instance.as_str()).collect();
    BTreeMap::from([
        ("scenario_name".into(), info.scenario_name.clone()),
        ("scenario_kind".into(), info.scenario_kind.clone()),
        ("seed".into(), info.seed.to_string()),
        ("software_version".into(), info.software_version.clone()),
        ("fmi_version".into(), versions.join(",")),
        ("start_time_s".into(), Value::Real(info.start_time_s).to_text()),
        ("stop_time_s".into(), Value::Real(info.stop_time_s).to_text()),
        ("step_s".into(), Value::Real(info.step_s).to_text()),
        ("fmus".into(), fmus.join(",")),
    ])
}

/// The `uavtrack.fmu.<instance>` metadata. `path` is the archive's file name only: the
/// directory depends on the machine, and logs must not.
fn fmu_metadata(fmu: &FmuInfo) -> BTreeMap<String, String> {
    let file_name = Path::new(&fmu.path)
        .file_name()
        .map_or_else(|| fmu.path.clone(), |n| n.to_string_lossy().into_owned());
    let mut m = BTreeMap::from([
        ("model_identifier".into(), fmu.model_identifier.clone()),
        ("fmi_version".into(), fmu.fmi_version.as_str().to_owned()),
        ("instantiation_token".into(), fmu.instantiation_token.clone()),
        ("path".into(), file_name),
        ("step_s".into(), Value::Real(fmu.step_s).to_text()),
    ]);
    for (name, value) in &fmu.parameters {
        m.insert(format!("param.{name}"), value.to_text());
    }
    m
}

impl<W: Write + Seek> Sink for McapRecorder<W> {
    fn start(&mut self, info: &RunInfo) -> Result<(), SinkError> {
        Ok(self.start_impl(info)?)
    }

    fn sample(&mut self, snapshot: &Snapshot) -> Result<(), SinkError> {
        Ok(self.sample_impl(snapshot)?)
    }

    fn finish(&mut self) -> Result<(), SinkError> {
        Ok(self.finish_impl()?)
    }
}

/// Colors used in the scene and the image annotations.
pub mod colors {
    use uavtrack_flightlog::Color;

    /// A target in view.
    pub const IN_VIEW: Color = Color { r: 0.1, g: 0.8, b: 0.2, a: 1.0 };
    /// A target out of view.
    pub const OUT_OF_VIEW: Color = Color { r: 0.9, g: 0.15, b: 0.1, a: 1.0 };
    /// A target the tracker rejected (whether in view or not).
    pub const REJECTED: Color = Color { r: 1.0, g: 0.6, b: 0.0, a: 1.0 };
    /// The camera footprint.
    pub const FOOTPRINT: Color = Color { r: 0.2, g: 0.6, b: 1.0, a: 1.0 };
    /// The tracker's reference point.
    pub const REFERENCE: Color = Color { r: 0.8, g: 0.2, b: 0.9, a: 1.0 };
    /// Servo: current features.
    pub const CURRENT: Color = Color { r: 0.1, g: 0.9, b: 0.2, a: 1.0 };
    /// Servo: desired features.
    pub const DESIRED: Color = Color { r: 0.2, g: 0.5, b: 1.0, a: 1.0 };
    /// Servo: the error lines between them.
    pub const ERROR_LINE: Color = Color { r: 1.0, g: 0.85, b: 0.1, a: 1.0 };
    /// Labels.
    pub const TEXT: Color = Color { r: 1.0, g: 1.0, b: 1.0, a: 1.0 };
    /// Transparent.
    pub const NONE: Color = Color { r: 0.0, g: 0.0, b: 0.0, a: 0.0 };
}
