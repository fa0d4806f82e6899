//! The `targets` FMU: ground targets for the tracker — synthetic (seeded walkers,
//! bikers, cars, optionally as a group, optionally one rogue) or replayed from a
//! `t_s,target_id,x_m,y_m,kind` CSV file — and their measurements (rate, Gaussian
//! noise, dropouts), in `N_SLOTS` fixed slots.
//!
//! The outputs read after `doStep(t, h)` are the truth at t + h and the newest
//! measurement of each slot taken at or before t + h. Measurements are sampled at the
//! communication points only: with communication points on the grid k / rate_hz (a
//! step that divides 1 / rate_hz) they are taken at t_k = k / rate_hz; otherwise at
//! most one is taken per step, at the first communication point at or after a due
//! sample time, and stamped with that point's time (e.g. rate 5 Hz, step 0.25 s:
//! measurements at 0.25, 0.5, 0.75 … s).
//! A CSV path that is relative is looked up in the FMU's resources directory first,
//! then in the working directory of the process.
//!
//! The CSV is read at initialization through `uavtrack-io`, one line at a time and never
//! as a whole: it must be a regular file (a FIFO, device or directory is refused without
//! being opened for reading, so nothing blocks), of at most `csv_max_rows` lines (default
//! 1,000,000, header and blank lines included) of at most 64 KiB each, with at most
//! 100,000 distinct target ids. Past a limit, initialization fails with an Error status
//! and a logged message naming the file, the limit and the parameter that raises it; the
//! host process is never at risk (memory stays near 24 bytes per row read).
//!
//! Serialization writes a format version ([`FMU_STATE_VERSION`]), the parameters, the
//! parsed recording (not the file: the state is self-contained), the source's state
//! (synthetic targets: each one's generator position, kinematics and maneuver;
//! `uavtrack_models::state`), the measurement model's next sample, the measurement
//! generator's position and the slots; deserializing rebuilds the source from the
//! parameters and restores that state into it, bit for bit. Its size does not depend
//! on the run's length.

use std::path::{Path, PathBuf};

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use uavtrack_fmu_export::{
    ByteReader, DefaultExperiment, Field, FmuModel, InstantiateContext, Logger, ModelError,
    ModelInfo, STANDARD_LOG_CATEGORIES, StepOutcome, Variable, export_fmu, field, fields,
};
use uavtrack_io::{LineLimits, Lines};
use uavtrack_models::state::{SaveState as _, StateError, StateReader, StateWriter};
use uavtrack_models::tracking::targets::{
    CsvParser, GroupSettings, GroupTargets, Measurement, MeasurementModel, MeasurementSettings,
    RecordedTargets, RogueSettings, SyntheticKind, SyntheticSettings, SyntheticTargets, TargetKind,
    TargetSource, TargetTruth,
};

/// Number of target slots.
pub const N_SLOTS: usize = 16;

/// Longest communication step one `doStep` takes, s (longer ones are refused with an
/// Error: the synthetic targets would need more than 10⁵ internal steps).
pub const MAX_STEP_S: f64 = 1e4;

/// Value-reference stride of the per-slot outputs `target[i].*` (base 100).
const SLOT: u32 = 11;

/// The variable table: each variable with its explicit, stable value reference and
/// the field it reads or writes (see `uavtrack_fmu_export::fields`); start values
/// from `Params::default()`. Value references: Float64 parameters 1..10, Int32
/// 30..34, String 40..43, `valid_count` 90, per slot i the outputs at 100 + 11 i
/// (id, valid, kind, x, y, vx, vy, measured, x_meas, y_meas, t_meas). Never renumber:
/// the committed modelDescriptions are the golden list.
const FIELDS: &[Field<TargetsFmu>] = &[
    Field::time(0),
    field!(
        f64,
        Variable::float64(1, "spread_m").parameter().range(0.0, 1e5).unit("m").description(
            "Synthetic: diameter of the disc of initial positions (group: of the slots)"
        ),
        |m, _| m.p.spread_m
    ),
    field!(
        f64,
        Variable::float64(2, "center_x_m")
            .parameter()
            .range(-1e7, 1e7)
            .unit("m")
            .description("Synthetic: center of that disc, east"),
        |m, _| m.p.center_m[0]
    ),
    field!(
        f64,
        Variable::float64(3, "center_y_m")
            .parameter()
            .range(-1e7, 1e7)
            .unit("m")
            .description("Synthetic: center of that disc, north"),
        |m, _| m.p.center_m[1]
    ),
    field!(
        f64,
        Variable::float64(4, "roam_radius_m").parameter().range(0.0, 1e6).unit("m").description(
            "Synthetic: targets turn back beyond this distance from the center (0 = free)"
        ),
        |m, _| m.p.roam_radius_m
    ),
    field!(
        f64,
        Variable::float64(5, "rate_hz")
            .parameter()
            .range(0.01, 1000.0)
            .unit("1/s")
            .description("Measurement rate"),
        |m, _| m.p.rate_hz
    ),
    field!(
        f64,
        Variable::float64(6, "noise_sigma_m")
            .parameter()
            .range(0.0, 100.0)
            .unit("m")
            .description("Standard deviation of the Gaussian measurement noise per axis"),
        |m, _| m.p.noise_sigma_m
    ),
    field!(
        f64,
        Variable::float64(7, "dropout_prob")
            .parameter()
            .range(0.0, 1.0)
            .unit("1")
            .description("Probability that a measurement is lost"),
        |m, _| m.p.dropout_prob
    ),
    field!(
        f64,
        Variable::float64(8, "rogue_start_s")
            .parameter()
            .range(0.0, 1e7)
            .unit("s")
            .description("Rogue target: time it starts leaving"),
        |m, _| m.p.rogue_start_s
    ),
    field!(
        f64,
        Variable::float64(9, "rogue_speed_m_s")
            .parameter()
            .range(0.0, 100.0)
            .unit("m/s")
            .description("Rogue target: its speed from then on"),
        |m, _| m.p.rogue_speed_m_s
    ),
    field!(
        f64,
        Variable::float64(10, "rogue_heading_rad")
            .parameter()
            .range(-10.0, 10.0)
            .unit("rad")
            .description("Rogue target: its heading from north toward east"),
        |m, _| m.p.rogue_heading_rad
    ),
    field!(
        i32,
        Variable::int32(30, "count")
            .parameter()
            .range(1.0, N_SLOTS as f64)
            .description("Synthetic: number of targets; CSV: most targets replayed"),
        |m, _| m.p.count
    ),
    field!(
        i32,
        Variable::int32(31, "seed")
            .parameter()
            .range(0.0, i32::MAX as f64)
            .description("Seed of the synthetic targets"),
        |m, _| m.p.seed
    ),
    field!(
        i32,
        Variable::int32(32, "measurement_seed")
            .parameter()
            .range(0.0, i32::MAX as f64)
            .description("Seed of the measurement noise and dropouts"),
        |m, _| m.p.measurement_seed
    ),
    field!(
        i32,
        Variable::int32(33, "rogue_index")
            .parameter()
            .range(-1.0, (N_SLOTS - 1) as f64)
            .description("Synthetic: index of the rogue target (-1: none)"),
        |m, _| m.p.rogue_index
    ),
    field!(
        i32,
        Variable::int32(34, "csv_max_rows").parameter().range(1.0, i32::MAX as f64).description(
            "CSV: most lines read from csv_path (header and blank lines count); a longer file is refused"
        ),
        |m, _| m.p.csv_max_rows
    ),
    field!(
        str,
        Variable::string(40, "source")
            .parameter()
            .start_str("synthetic")
            .description("synthetic | group | csv"),
        |m, _| m.p.source
    ),
    field!(
        str,
        Variable::string(41, "kind")
            .parameter()
            .start_str("walk")
            .description("Synthetic: walk | bike | car | mixed"),
        |m, _| m.p.kind
    ),
    field!(
        str,
        Variable::string(42, "csv_path").parameter().start_str("").description(
            "CSV file t_s,target_id,x_m,y_m,kind (relative: resources, then working directory)",
        ),
        |m, _| m.p.csv_path
    ),
    field!(
        str,
        Variable::string(43, "target_ids")
            .parameter()
            .start_str("")
            .description("CSV: comma-separated ids to replay (empty: the `count` longest present)"),
        |m, _| m.p.target_ids
    ),
    field!(
        ro i32,
        Variable::int32(90, "valid_count").output().description("Number of slots with a valid target"),
        |m, _| m.slots.iter().filter(|s| s.truth.is_some_and(|t| t.valid)).count() as i32
    ),
    field!(
        ro i32,
        Variable::int32(100, "id").output().description("Target id in this slot (-1: empty)"),
        |m, i| m.slots[i].truth.map_or(-1, |t| t.id as i32),
        array("target", N_SLOTS as u32, SLOT)
    ),
    field!(
        ro bool,
        Variable::boolean(101, "valid").output().description("The target exists now"),
        |m, i| m.slots[i].truth.is_some_and(|t| t.valid),
        array("target", N_SLOTS as u32, SLOT)
    ),
    field!(
        ro i32,
        Variable::int32(102, "kind").output().description("0 walk, 1 bike, 2 car, 3 other"),
        |m, i| m.slots[i].truth.map_or(3, |t| kind_code(t.kind)),
        array("target", N_SLOTS as u32, SLOT)
    ),
    field!(
        ro f64,
        Variable::float64(103, "x_m").output().unit("m").description("True position east"),
        |m, i| m.slots[i].truth.map_or(0.0, |t| t.pos_m[0]),
        array("target", N_SLOTS as u32, SLOT)
    ),
    field!(
        ro f64,
        Variable::float64(104, "y_m").output().unit("m").description("True position north"),
        |m, i| m.slots[i].truth.map_or(0.0, |t| t.pos_m[1]),
        array("target", N_SLOTS as u32, SLOT)
    ),
    field!(
        ro f64,
        Variable::float64(105, "vx_m_s").output().unit("m/s").description("True velocity east"),
        |m, i| m.slots[i].truth.map_or(0.0, |t| t.vel_m_s[0]),
        array("target", N_SLOTS as u32, SLOT)
    ),
    field!(
        ro f64,
        Variable::float64(106, "vy_m_s").output().unit("m/s").description("True velocity north"),
        |m, i| m.slots[i].truth.map_or(0.0, |t| t.vel_m_s[1]),
        array("target", N_SLOTS as u32, SLOT)
    ),
    field!(
        ro bool,
        Variable::boolean(107, "measured").output().description("A measurement of this target is available"),
        |m, i| m.slots[i].meas.is_some(),
        array("target", N_SLOTS as u32, SLOT)
    ),
    field!(
        ro f64,
        Variable::float64(108, "x_meas_m").output().discrete().unit("m").description("Newest measured position east"),
        |m, i| m.slots[i].meas.map_or(0.0, |x| x.pos_m[0]),
        array("target", N_SLOTS as u32, SLOT)
    ),
    field!(
        ro f64,
        Variable::float64(109, "y_meas_m").output().discrete().unit("m").description("Newest measured position north"),
        |m, i| m.slots[i].meas.map_or(0.0, |x| x.pos_m[1]),
        array("target", N_SLOTS as u32, SLOT)
    ),
    field!(
        ro f64,
        Variable::float64(110, "t_meas_s").output().discrete().unit("s").description("Time of the newest measurement"),
        |m, i| m.slots[i].meas.map_or(0.0, |x| x.t_s),
        array("target", N_SLOTS as u32, SLOT)
    ),
];

/// The parameters (their defaults are the start values of the FMU).
#[derive(Debug, Clone, PartialEq)]
struct Params {
    spread_m: f64,
    center_m: [f64; 2],
    roam_radius_m: f64,
    rate_hz: f64,
    noise_sigma_m: f64,
    dropout_prob: f64,
    rogue_start_s: f64,
    rogue_speed_m_s: f64,
    rogue_heading_rad: f64,
    count: i32,
    seed: i32,
    measurement_seed: i32,
    rogue_index: i32,
    csv_max_rows: i32,
    source: String,
    kind: String,
    csv_path: String,
    target_ids: String,
}

impl Default for Params {
    fn default() -> Self {
        Self {
            spread_m: 40.0,
            center_m: [0.0, 0.0],
            roam_radius_m: 20.0,
            rate_hz: 5.0,
            noise_sigma_m: 0.0,
            dropout_prob: 0.0,
            rogue_start_s: 15.0,
            rogue_speed_m_s: 5.0,
            rogue_heading_rad: 1.0,
            count: 5,
            seed: 42,
            measurement_seed: 7,
            rogue_index: -1,
            csv_max_rows: uavtrack_io::limits::CSV_LINES as i32,
            source: "synthetic".into(),
            kind: "walk".into(),
            csv_path: String::new(),
            target_ids: String::new(),
        }
    }
}

#[derive(Debug, Clone)]
enum Source {
    Synthetic(SyntheticTargets),
    Group(GroupTargets),
    Recorded(RecordedTargets),
}

impl Source {
    fn as_dyn(&mut self) -> &mut dyn TargetSource {
        match self {
            Self::Synthetic(s) => s,
            Self::Group(g) => g,
            Self::Recorded(r) => r,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Slot {
    truth: Option<TargetTruth>,
    meas: Option<Measurement>,
}

/// The targets model behind the FMU.
#[derive(Debug, Clone)]
pub struct TargetsFmu {
    /// The parameters, bound field by field in `FIELDS`.
    p: Params,
    resource_dir: Option<PathBuf>,
    /// The recording of a deserialized state, used by the next build instead of the file.
    restored: Option<RecordedTargets>,
    source: Option<Source>,
    measure: Option<MeasurementModel>,
    rng: ChaCha8Rng,
    slots: [Slot; N_SLOTS],
    truth: Vec<TargetTruth>,
    batch: Vec<Measurement>,
}

/// Format version of the targets FMU's model bytes in a serialized FMU state (the first
/// byte). Version 1 was a journal of output times replayed on restore; 2 is the state
/// itself. Raise it when the layout changes.
pub const FMU_STATE_VERSION: u8 = 2;

fn kind_code(k: TargetKind) -> i32 {
    match k {
        TargetKind::Walk => 0,
        TargetKind::Bike => 1,
        TargetKind::Car => 2,
        TargetKind::Other => 3,
    }
}

impl TargetsFmu {
    /// The model with every parameter at its default.
    fn fresh(resource_dir: Option<PathBuf>) -> Self {
        Self {
            p: Params::default(),
            resource_dir,
            restored: None,
            source: None,
            measure: None,
            rng: ChaCha8Rng::seed_from_u64(0),
            slots: [Slot::default(); N_SLOTS],
            truth: Vec::with_capacity(N_SLOTS),
            batch: Vec::with_capacity(N_SLOTS),
        }
    }

    fn resolve(&self, path: &str) -> PathBuf {
        let p = Path::new(path);
        if p.is_relative()
            && let Some(dir) = &self.resource_dir
        {
            let in_resources = dir.join(p);
            if in_resources.exists() {
                return in_resources;
            }
        }
        p.to_path_buf()
    }

    /// Reads `csv_path` line by line within the limits of the module doc.
    fn read_csv(&self) -> Result<RecordedTargets, String> {
        let path = self.p.csv_path.as_str();
        if path.is_empty() {
            return Err("source = csv needs csv_path".into());
        }
        let full = self.resolve(path);
        let limits = LineLimits {
            max_lines: u64::try_from(self.p.csv_max_rows).unwrap_or(1),
            lines_hint: Some(
                "raise it with the parameter csv_max_rows (uavtrack: --set targets.csv_max_rows=N)"
                    .into(),
            ),
            ..LineLimits::default()
        };
        let mut lines = Lines::open(&full, "csv_path", limits).map_err(|e| e.to_string())?;
        let mut parser = CsvParser::new();
        let parse = |e| format!("csv_path `{}`: {e}", full.display());
        while let Some(line) = lines.next_line().map_err(|e| e.to_string())? {
            parser.push_line(line).map_err(parse)?;
        }
        parser.finish().map_err(parse)
    }

    /// Builds the source and the measurement model from the parameters.
    fn build(&mut self) -> Result<(), String> {
        let p = self.p.clone();
        let count = p.count as usize;
        let kind = match p.kind.as_str() {
            "walk" => SyntheticKind::Walk,
            "bike" => SyntheticKind::Bike,
            "car" => SyntheticKind::Car,
            "mixed" => SyntheticKind::Mixed,
            other => return Err(format!("kind = `{other}`: expected walk, bike, car or mixed")),
        };
        let roam = p.roam_radius_m;
        let rogue_index = p.rogue_index;
        if rogue_index >= count as i32 {
            return Err(format!(
                "rogue_index = {rogue_index} must be below count = {count} (or -1)"
            ));
        }
        let synth = SyntheticSettings {
            count,
            kind,
            spread_m: p.spread_m,
            center_m: p.center_m,
            roam_radius_m: (roam > 0.0).then_some(roam),
            rogue: (rogue_index >= 0).then_some(RogueSettings {
                index: rogue_index as usize,
                start_s: p.rogue_start_s,
                speed_m_s: p.rogue_speed_m_s,
                heading_rad: p.rogue_heading_rad,
            }),
            ..SyntheticSettings::default()
        };
        let seed = p.seed as u64;
        let source = match p.source.as_str() {
            "synthetic" => {
                Source::Synthetic(SyntheticTargets::new(synth, seed).map_err(|e| e.to_string())?)
            }
            "group" => Source::Group(
                GroupTargets::new(
                    GroupSettings { leader: synth, ..GroupSettings::default() },
                    seed,
                )
                .map_err(|e| e.to_string())?,
            ),
            "csv" => {
                let mut rec = match self.restored.take() {
                    Some(r) => r,
                    None => self.read_csv()?,
                };
                let ids: Vec<u32> = if p.target_ids.trim().is_empty() {
                    rec.auto_subset(count, 0.0)
                } else {
                    p.target_ids
                        .split(',')
                        .map(|x| {
                            x.trim()
                                .parse::<u32>()
                                .map_err(|_| format!("target_ids: `{x}` is not an id"))
                        })
                        .collect::<Result<_, _>>()?
                };
                if ids.len() > N_SLOTS {
                    return Err(format!(
                        "target_ids names {} targets; at most {N_SLOTS} slots",
                        ids.len()
                    ));
                }
                rec.select_ids(&ids).map_err(|e| format!("target_ids: {e}"))?;
                Source::Recorded(rec)
            }
            other => return Err(format!("source = `{other}`: expected synthetic, group or csv")),
        };
        let ms = MeasurementSettings {
            rate_hz: p.rate_hz,
            noise_sigma_m: p.noise_sigma_m,
            dropout_prob: p.dropout_prob,
        };
        self.measure = Some(MeasurementModel::new(ms).map_err(|e| e.to_string())?);
        self.rng = ChaCha8Rng::seed_from_u64(self.p.measurement_seed as u64);
        self.source = Some(source);
        self.slots = [Slot::default(); N_SLOTS];
        Ok(())
    }

    /// Truth and measurements at `t_s`.
    fn update(&mut self, t_s: f64) {
        let source = self.source.as_mut().expect("built at initialization").as_dyn();
        source.truth_at(t_s, &mut self.truth);
        self.batch.clear();
        self.measure.as_mut().expect("built").measure(
            t_s,
            &self.truth,
            &mut self.rng,
            &mut self.batch,
        );
        for (slot, tr) in self.slots.iter_mut().zip(&self.truth) {
            slot.truth = Some(*tr);
            if !tr.valid {
                slot.meas = None;
            }
            if let Some(m) = self.batch.iter().find(|m| m.id == tr.id) {
                slot.meas = Some(*m);
            }
        }
    }
}

impl FmuModel for TargetsFmu {
    const INFO: ModelInfo = ModelInfo {
        model_name: "targets",
        model_identifier: "targets",
        instantiation_token: "{9d2e4f70-1b3a-4c58-a6e1-5f7c0d8b3e03}",
        description: "Ground targets (synthetic walkers/bikers/cars or CSV replay) and their measurements",
        generation_tool: concat!("uavtrack ", env!("CARGO_PKG_VERSION")),
        default_experiment: DefaultExperiment {
            start_time_s: 0.0,
            stop_time_s: 60.0,
            step_size_s: 0.2,
        },
        can_handle_variable_step: true,
        supports_model_exchange: false,
        log_categories: STANDARD_LOG_CATEGORIES,
    };

    const FIELDS: &'static [Field<Self>] = FIELDS;

    fn start_values() -> Option<Self> {
        Some(Self::fresh(None))
    }

    fn new(ctx: &InstantiateContext) -> Result<Self, ModelError> {
        Ok(Self::fresh(ctx.resource_dir.clone()))
    }

    fn exit_initialization(&mut self, _log: &mut Logger) -> Result<(), ModelError> {
        // The parameters may have changed since a state was restored: the CSV is read
        // again (the setters need not clear the restored recording).
        self.restored = None;
        self.build()?;
        self.update(0.0);
        Ok(())
    }

    fn enter_initialization(
        &mut self,
        start_time_s: f64,
        _log: &mut Logger,
    ) -> Result<(), ModelError> {
        if start_time_s != 0.0 {
            return Err(
                format!("start time {start_time_s} s: the targets FMU starts at t = 0").into()
            );
        }
        Ok(())
    }

    fn do_step(
        &mut self,
        t_s: f64,
        h_s: f64,
        _log: &mut Logger,
    ) -> Result<StepOutcome, ModelError> {
        if h_s > MAX_STEP_S {
            // Synthetic targets move in internal steps of 0.1 s or less: a step of 1e300 s
            // would never return (found by the FMI call fuzzer).
            return Err(format!(
                "communication step {h_s} s is longer than the {MAX_STEP_S} s this FMU takes \
                 in one doStep (its targets move in internal steps)"
            )
            .into());
        }
        self.update(t_s + h_s);
        Ok(StepOutcome::Continue)
    }

    fn serialize(&self) -> Vec<u8> {
        let mut b = vec![FMU_STATE_VERSION];
        fields::write_parameters(FIELDS, self, &mut b);
        b.push(u8::from(self.source.is_some()));
        match &self.source {
            Some(Source::Recorded(rec)) => {
                b.push(1);
                write_recording(rec, &mut b);
            }
            _ => b.push(0),
        }
        let mut w = StateWriter::new();
        match &self.source {
            Some(Source::Synthetic(s)) => s.save_state(&mut w),
            Some(Source::Group(g)) => g.save_state(&mut w),
            Some(Source::Recorded(_)) | None => {} // a recording has no state of its own
        }
        if let Some(m) = &self.measure {
            m.save_state(&mut w);
        }
        w.rng(&self.rng);
        for slot in &self.slots {
            w.bool(slot.truth.is_some());
            let t = slot.truth.unwrap_or(TargetTruth {
                id: 0,
                kind: TargetKind::Other,
                pos_m: [0.0; 2],
                vel_m_s: [0.0; 2],
                valid: false,
            });
            w.u32(t.id);
            w.u8(kind_code(t.kind) as u8);
            w.f64s(&[t.pos_m[0], t.pos_m[1], t.vel_m_s[0], t.vel_m_s[1]]);
            w.bool(t.valid);
            w.bool(slot.meas.is_some());
            let m = slot.meas.unwrap_or(Measurement { id: 0, t_s: 0.0, pos_m: [0.0; 2] });
            w.u32(m.id);
            w.f64s(&[m.t_s, m.pos_m[0], m.pos_m[1]]);
        }
        let state = w.into_bytes();
        b.extend((state.len() as u64).to_le_bytes());
        b.extend(state);
        b
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = ByteReader::new(bytes, "targets state");
        let version = r.u8()?;
        if version != FMU_STATE_VERSION {
            return Err(format!(
                "targets state: format version {version}, this FMU reads {FMU_STATE_VERSION} \
                 (a state of another build)"
            )
            .into());
        }
        let mut next = self.clone();
        fields::read_parameters(FIELDS, &mut next, &mut r)
            .map_err(|e| format!("targets state: {e}"))?;
        let built = r.u8()? != 0;
        let restored = match r.u8()? {
            0 => None,
            _ => Some(read_recording(&mut r)?),
        };
        let len = usize::try_from(r.u64()?).map_err(|_| "targets state: truncated")?;
        let state = r.take(len)?;
        r.finish()?;
        if built && next.p.source == "csv" && restored.is_none() {
            return Err("targets state: a CSV source without its recording".into());
        }
        next.restored = restored;
        next.source = None;
        next.measure = None;
        if built {
            next.build()?;
            next.restore_dynamic(state).map_err(|e| format!("targets state: {e}"))?;
        } else if !state.is_empty() {
            return Err("targets state: source state of an uninitialized instance".into());
        }
        *self = next;
        Ok(())
    }
}

impl TargetsFmu {
    /// Restores what `serialize` wrote after the recording into a freshly built source.
    fn restore_dynamic(&mut self, bytes: &[u8]) -> Result<(), StateError> {
        let mut r = StateReader::new(bytes);
        match self.source.as_mut() {
            Some(Source::Synthetic(s)) => s.restore_state(&mut r)?,
            Some(Source::Group(g)) => g.restore_state(&mut r)?,
            Some(Source::Recorded(_)) | None => {}
        }
        if let Some(m) = self.measure.as_mut() {
            m.restore_state(&mut r)?;
        }
        r.rng("measurement rng", &mut self.rng)?;
        for slot in &mut self.slots {
            let has_truth = r.bool("slot truth")?;
            let id = r.u32("slot truth id")?;
            let kind = kind_of_code(r.u8("slot truth kind")?)
                .ok_or_else(|| StateError::new("slot truth kind", "bad kind code"))?;
            let mut v = [0.0; 4];
            r.finite_into("slot truth", &mut v)?;
            let valid = r.bool("slot truth valid")?;
            slot.truth = has_truth.then_some(TargetTruth {
                id,
                kind,
                pos_m: [v[0], v[1]],
                vel_m_s: [v[2], v[3]],
                valid,
            });
            let has_meas = r.bool("slot measurement")?;
            let id = r.u32("slot measurement id")?;
            let mut m = [0.0; 3];
            r.finite_into("slot measurement", &mut m)?;
            slot.meas = has_meas.then_some(Measurement { id, t_s: m[0], pos_m: [m[1], m[2]] });
        }
        r.finish("targets state")
    }
}

fn kind_of_code(k: u8) -> Option<TargetKind> {
    match k {
        0 => Some(TargetKind::Walk),
        1 => Some(TargetKind::Bike),
        2 => Some(TargetKind::Car),
        3 => Some(TargetKind::Other),
        _ => None,
    }
}

/// The recording in the state: track count (u64), then per track id (u32), kind code
/// (u8), sample count n (u64), n times and n (x, y) positions (f64 LE).
fn write_recording(rec: &RecordedTargets, b: &mut Vec<u8>) {
    b.extend((rec.tracks().len() as u64).to_le_bytes());
    for t in rec.tracks() {
        b.extend(t.id.to_le_bytes());
        b.push(kind_code(t.kind) as u8);
        b.extend((t.t_s.len() as u64).to_le_bytes());
        t.t_s.iter().for_each(|v| b.extend(v.to_le_bytes()));
        t.pos_m.iter().flatten().for_each(|v| b.extend(v.to_le_bytes()));
    }
}

/// Reads what [`write_recording`] wrote; every count is checked against the bytes left
/// before anything is allocated.
fn read_recording(r: &mut ByteReader<'_>) -> Result<RecordedTargets, String> {
    let n = r.u64()?;
    let mut tracks = Vec::new();
    for _ in 0..n {
        let id = r.u32()?;
        let code = r.u8()?;
        let kind =
            kind_of_code(code).ok_or_else(|| format!("targets state: bad kind code {code}"))?;
        let samples = usize::try_from(r.u64()?).map_err(|_| "targets state: truncated")?;
        let times = r.take(samples.checked_mul(8).ok_or("targets state: truncated")?)?;
        let pos = r.take(samples.checked_mul(16).ok_or("targets state: truncated")?)?;
        let f = |c: &[u8]| f64::from_le_bytes(c.try_into().expect("8 bytes"));
        let t_s: Vec<f64> = times.chunks_exact(8).map(f).collect();
        let pos_m: Vec<[f64; 2]> = pos.chunks_exact(16).map(|c| [f(&c[..8]), f(&c[8..])]).collect();
        tracks.push((id, kind, t_s, pos_m));
    }
    RecordedTargets::from_tracks(tracks).map_err(|e| format!("targets state: {e}"))
}

export_fmu!(TargetsFmu);

uavtrack_fmu_export::model_description_drift_test!(TargetsFmu);
