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
//! Serialization writes the parameters, the parsed recording (not the file: the state
//! is self-contained) and the journal of output times; deserializing rebuilds the source
//! and replays the journal, which by determinism restores the state bit for bit.

use std::borrow::Cow;
use std::path::{Path, PathBuf};

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use uavtrack_fmu_export::{
    ByteReader, DefaultExperiment, FmuModel, InstantiateContext, Logger, ModelInfo,
    STANDARD_LOG_CATEGORIES, StepOutcome, ValueRef, Variable, export_fmu,
};
use uavtrack_io::{LineLimits, Lines};
use uavtrack_models::tracking::targets::{
    CsvParser, GroupSettings, GroupTargets, Measurement, MeasurementModel, MeasurementSettings,
    RecordedTargets, RogueSettings, SyntheticKind, SyntheticSettings, SyntheticTargets, TargetKind,
    TargetSource, TargetTruth,
};

/// Number of target slots.
pub const N_SLOTS: usize = 16;

/// Float64 parameters (name, unit, min, max, start, description): vr 1.. in order.
const F64_PARAMS: &[(&str, &str, f64, f64, f64, &str)] = &[
    (
        "spread_m",
        "m",
        0.0,
        1e5,
        40.0,
        "Synthetic: diameter of the disc of initial positions (group: of the slots)",
    ),
    ("center_x_m", "m", -1e7, 1e7, 0.0, "Synthetic: center of that disc, east"),
    ("center_y_m", "m", -1e7, 1e7, 0.0, "Synthetic: center of that disc, north"),
    (
        "roam_radius_m",
        "m",
        0.0,
        1e6,
        20.0,
        "Synthetic: targets turn back beyond this distance from the center (0 = free)",
    ),
    ("rate_hz", "1/s", 0.01, 1000.0, 5.0, "Measurement rate"),
    (
        "noise_sigma_m",
        "m",
        0.0,
        100.0,
        0.0,
        "Standard deviation of the Gaussian measurement noise per axis",
    ),
    ("dropout_prob", "1", 0.0, 1.0, 0.0, "Probability that a measurement is lost"),
    ("rogue_start_s", "s", 0.0, 1e7, 15.0, "Rogue target: time it starts leaving"),
    ("rogue_speed_m_s", "m/s", 0.0, 100.0, 5.0, "Rogue target: its speed from then on"),
    (
        "rogue_heading_rad",
        "rad",
        -10.0,
        10.0,
        1.0,
        "Rogue target: its heading from north toward east",
    ),
];

/// Int32 parameters (name, min, max, start, description): vr 30.. in order.
const I32_PARAMS: &[(&str, i32, i32, i32, &str)] = &[
    ("count", 1, N_SLOTS as i32, 5, "Synthetic: number of targets; CSV: most targets replayed"),
    ("seed", 0, i32::MAX, 42, "Seed of the synthetic targets"),
    ("measurement_seed", 0, i32::MAX, 7, "Seed of the measurement noise and dropouts"),
    ("rogue_index", -1, N_SLOTS as i32 - 1, -1, "Synthetic: index of the rogue target (-1: none)"),
    (
        "csv_max_rows",
        1,
        i32::MAX,
        uavtrack_io::limits::CSV_LINES as i32,
        "CSV: most lines read from csv_path (header and blank lines count); a longer file is refused",
    ),
];

/// String parameters (name, start, description): vr 40.. in order.
const STR_PARAMS: &[(&str, &str, &str)] = &[
    ("source", "synthetic", "synthetic | group | csv"),
    ("kind", "walk", "Synthetic: walk | bike | car | mixed"),
    (
        "csv_path",
        "",
        "CSV file t_s,target_id,x_m,y_m,kind (relative: resources, then working directory)",
    ),
    ("target_ids", "", "CSV: comma-separated ids to replay (empty: the `count` longest present)"),
];

/// Value reference of the first Int32 parameter (the String ones start at 40).
const VR_I32: ValueRef = 30;
const _: () = assert!(I32_PARAMS.len() <= 10);
const VR_SLOT0: ValueRef = 100;
/// Per slot: id, valid, kind, x, y, vx, vy, measured, x_meas, y_meas, t_meas.
const SLOT: u32 = 11;
const VR_VALID_COUNT: ValueRef = 90;

/// The variable table, built for each instance (see `FmuModel::variables`).
fn table() -> Vec<Variable> {
    let mut v = vec![Variable::time(0)];
    for (i, (name, unit, lo, hi, start, desc)) in F64_PARAMS.iter().enumerate() {
        v.push(
            Variable::float64(1 + i as u32, name)
                .parameter()
                .start_f64(*start)
                .range(*lo, *hi)
                .unit(unit)
                .description(desc),
        );
    }
    for (i, (name, lo, hi, start, desc)) in I32_PARAMS.iter().enumerate() {
        v.push(
            Variable::int32(VR_I32 + i as u32, name)
                .parameter()
                .start_i32(*start)
                .range(f64::from(*lo), f64::from(*hi))
                .description(desc),
        );
    }
    for (i, (name, start, desc)) in STR_PARAMS.iter().enumerate() {
        v.push(
            Variable::string(40 + i as u32, name).parameter().start_str(start).description(desc),
        );
    }
    v.push(
        Variable::int32(VR_VALID_COUNT, "valid_count")
            .output()
            .description("Number of slots with a valid target"),
    );
    for s in 0..N_SLOTS as u32 {
        let r = VR_SLOT0 + s * SLOT;
        let slot = |x: Variable| x.in_array("target", s as usize);
        v.push(
            slot(Variable::int32(r, "id"))
                .output()
                .description("Target id in this slot (-1: empty)"),
        );
        v.push(
            slot(Variable::boolean(r + 1, "valid")).output().description("The target exists now"),
        );
        v.push(
            slot(Variable::int32(r + 2, "kind"))
                .output()
                .description("0 walk, 1 bike, 2 car, 3 other"),
        );
        for (k, (name, unit, desc)) in [
            ("x_m", "m", "True position east"),
            ("y_m", "m", "True position north"),
            ("vx_m_s", "m/s", "True velocity east"),
            ("vy_m_s", "m/s", "True velocity north"),
        ]
        .iter()
        .enumerate()
        {
            v.push(
                slot(Variable::float64(r + 3 + k as u32, name))
                    .output()
                    .unit(unit)
                    .description(desc),
            );
        }
        v.push(
            slot(Variable::boolean(r + 7, "measured"))
                .output()
                .description("A measurement of this target is available"),
        );
        for (k, (name, unit, desc)) in [
            ("x_meas_m", "m", "Newest measured position east"),
            ("y_meas_m", "m", "Newest measured position north"),
            ("t_meas_s", "s", "Time of the newest measurement"),
        ]
        .iter()
        .enumerate()
        {
            v.push(
                slot(Variable::float64(r + 8 + k as u32, name))
                    .output()
                    .discrete()
                    .unit(unit)
                    .description(desc),
            );
        }
    }
    v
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
    f64p: Vec<f64>,
    i32p: Vec<i32>,
    strp: Vec<String>,
    resource_dir: Option<PathBuf>,
    /// The recording of a deserialized state, used by the next build instead of the file.
    restored: Option<RecordedTargets>,
    source: Option<Source>,
    measure: Option<MeasurementModel>,
    rng: ChaCha8Rng,
    slots: [Slot; N_SLOTS],
    truth: Vec<TargetTruth>,
    batch: Vec<Measurement>,
    /// Every time the outputs were computed for (initialization, then each step end).
    journal: Vec<f64>,
}

fn kind_code(k: TargetKind) -> i32 {
    match k {
        TargetKind::Walk => 0,
        TargetKind::Bike => 1,
        TargetKind::Car => 2,
        TargetKind::Other => 3,
    }
}

impl TargetsFmu {
    fn f(&self, name: &str) -> f64 {
        self.f64p[F64_PARAMS.iter().position(|p| p.0 == name).expect("known parameter")]
    }

    fn i(&self, name: &str) -> i32 {
        self.i32p[I32_PARAMS.iter().position(|p| p.0 == name).expect("known parameter")]
    }

    fn s(&self, name: &str) -> &str {
        &self.strp[STR_PARAMS.iter().position(|p| p.0 == name).expect("known parameter")]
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
        let path = self.s("csv_path");
        if path.is_empty() {
            return Err("source = csv needs csv_path".into());
        }
        let full = self.resolve(path);
        let limits = LineLimits {
            max_lines: u64::try_from(self.i("csv_max_rows")).unwrap_or(1),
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
        let count = self.i("count") as usize;
        let kind = match self.s("kind") {
            "walk" => SyntheticKind::Walk,
            "bike" => SyntheticKind::Bike,
            "car" => SyntheticKind::Car,
            "mixed" => SyntheticKind::Mixed,
            other => return Err(format!("kind = `{other}`: expected walk, bike, car or mixed")),
        };
        let roam = self.f("roam_radius_m");
        let rogue_index = self.i("rogue_index");
        if rogue_index >= count as i32 {
            return Err(format!(
                "rogue_index = {rogue_index} must be below count = {count} (or -1)"
            ));
        }
        let synth = SyntheticSettings {
            count,
            kind,
            spread_m: self.f("spread_m"),
            center_m: [self.f("center_x_m"), self.f("center_y_m")],
            roam_radius_m: (roam > 0.0).then_some(roam),
            rogue: (rogue_index >= 0).then(|| RogueSettings {
                index: rogue_index as usize,
                start_s: self.f("rogue_start_s"),
                speed_m_s: self.f("rogue_speed_m_s"),
                heading_rad: self.f("rogue_heading_rad"),
            }),
            ..SyntheticSettings::default()
        };
        let seed = self.i("seed") as u64;
        let source = match self.s("source") {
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
                let ids: Vec<u32> = if self.s("target_ids").trim().is_empty() {
                    rec.auto_subset(count, 0.0)
                } else {
                    self.s("target_ids")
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
            rate_hz: self.f("rate_hz"),
            noise_sigma_m: self.f("noise_sigma_m"),
            dropout_prob: self.f("dropout_prob"),
        };
        self.measure = Some(MeasurementModel::new(ms).map_err(|e| e.to_string())?);
        self.rng = ChaCha8Rng::seed_from_u64(self.i("measurement_seed") as u64);
        self.source = Some(source);
        self.slots = [Slot::default(); N_SLOTS];
        self.journal.clear();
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
        self.journal.push(t_s);
    }

    fn slot_f64(&self, s: usize, k: u32) -> Option<f64> {
        let slot = &self.slots[s];
        let t = slot.truth;
        Some(match k {
            3 => t.map_or(0.0, |t| t.pos_m[0]),
            4 => t.map_or(0.0, |t| t.pos_m[1]),
            5 => t.map_or(0.0, |t| t.vel_m_s[0]),
            6 => t.map_or(0.0, |t| t.vel_m_s[1]),
            8 => slot.meas.map_or(0.0, |m| m.pos_m[0]),
            9 => slot.meas.map_or(0.0, |m| m.pos_m[1]),
            10 => slot.meas.map_or(0.0, |m| m.t_s),
            _ => return None,
        })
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

    fn variables() -> Cow<'static, [Variable]> {
        Cow::Owned(table())
    }

    fn new(ctx: &InstantiateContext) -> Result<Self, String> {
        Ok(Self {
            f64p: F64_PARAMS.iter().map(|p| p.4).collect(),
            i32p: I32_PARAMS.iter().map(|p| p.3).collect(),
            strp: STR_PARAMS.iter().map(|p| p.1.to_string()).collect(),
            resource_dir: ctx.resource_dir.clone(),
            restored: None,
            source: None,
            measure: None,
            rng: ChaCha8Rng::seed_from_u64(0),
            slots: [Slot::default(); N_SLOTS],
            truth: Vec::with_capacity(N_SLOTS),
            batch: Vec::with_capacity(N_SLOTS),
            journal: Vec::new(),
        })
    }

    fn get_f64(&self, r: ValueRef) -> Option<f64> {
        match r {
            1..=10 => Some(self.f64p[r as usize - 1]),
            r if (VR_SLOT0..VR_SLOT0 + SLOT * N_SLOTS as u32).contains(&r) => {
                self.slot_f64(((r - VR_SLOT0) / SLOT) as usize, (r - VR_SLOT0) % SLOT)
            }
            _ => None,
        }
    }

    fn set_f64(&mut self, r: ValueRef, v: f64) -> Result<(), String> {
        match r {
            1..=10 => {
                self.f64p[r as usize - 1] = v;
                Ok(())
            }
            _ => Err(format!("no settable Float64 variable with value reference {r}")),
        }
    }

    fn get_i32(&self, r: ValueRef) -> Option<i32> {
        match r {
            r if (VR_I32..VR_I32 + I32_PARAMS.len() as u32).contains(&r) => {
                Some(self.i32p[(r - VR_I32) as usize])
            }
            VR_VALID_COUNT => {
                Some(self.slots.iter().filter(|s| s.truth.is_some_and(|t| t.valid)).count() as i32)
            }
            r if (VR_SLOT0..VR_SLOT0 + SLOT * N_SLOTS as u32).contains(&r) => {
                let slot = &self.slots[((r - VR_SLOT0) / SLOT) as usize];
                match (r - VR_SLOT0) % SLOT {
                    0 => Some(slot.truth.map_or(-1, |t| t.id as i32)),
                    2 => Some(slot.truth.map_or(3, |t| kind_code(t.kind))),
                    _ => None,
                }
            }
            _ => None,
        }
    }

    fn set_i32(&mut self, r: ValueRef, v: i32) -> Result<(), String> {
        match r {
            r if (VR_I32..VR_I32 + I32_PARAMS.len() as u32).contains(&r) => {
                self.i32p[(r - VR_I32) as usize] = v;
                Ok(())
            }
            _ => Err(format!("no settable Int32 variable with value reference {r}")),
        }
    }

    fn get_bool(&self, r: ValueRef) -> Option<bool> {
        if !(VR_SLOT0..VR_SLOT0 + SLOT * N_SLOTS as u32).contains(&r) {
            return None;
        }
        let slot = &self.slots[((r - VR_SLOT0) / SLOT) as usize];
        match (r - VR_SLOT0) % SLOT {
            1 => Some(slot.truth.is_some_and(|t| t.valid)),
            7 => Some(slot.meas.is_some()),
            _ => None,
        }
    }

    fn get_str(&self, r: ValueRef) -> Option<&str> {
        (40..=43).contains(&r).then(|| self.strp[r as usize - 40].as_str())
    }

    fn set_str(&mut self, r: ValueRef, v: &str) -> Result<(), String> {
        if !(40..=43).contains(&r) {
            return Err(format!("no String variable with value reference {r}"));
        }
        self.strp[r as usize - 40] = v.to_string();
        self.restored = None;
        Ok(())
    }

    fn exit_initialization(&mut self, _log: &mut Logger) -> Result<(), String> {
        self.restored = None;
        self.build()?;
        self.update(0.0);
        Ok(())
    }

    fn enter_initialization(&mut self, start_time_s: f64, _log: &mut Logger) -> Result<(), String> {
        if start_time_s != 0.0 {
            return Err(format!("start time {start_time_s} s: the targets FMU starts at t = 0"));
        }
        Ok(())
    }

    fn do_step(&mut self, t_s: f64, h_s: f64, _log: &mut Logger) -> Result<StepOutcome, String> {
        self.update(t_s + h_s);
        Ok(StepOutcome::Continue)
    }

    fn serialize(&self) -> Vec<u8> {
        let mut b = Vec::new();
        self.f64p.iter().for_each(|v| b.extend(v.to_le_bytes()));
        self.i32p.iter().for_each(|v| b.extend(v.to_le_bytes()));
        for s in &self.strp {
            b.extend((s.len() as u32).to_le_bytes());
            b.extend(s.as_bytes());
        }
        b.push(u8::from(self.source.is_some()));
        match &self.source {
            Some(Source::Recorded(rec)) => {
                b.push(1);
                write_recording(rec, &mut b);
            }
            _ => b.push(0),
        }
        b.extend((self.journal.len() as u64).to_le_bytes());
        self.journal.iter().for_each(|t| b.extend(t.to_le_bytes()));
        b
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), String> {
        let mut r = ByteReader::new(bytes, "targets state");
        let mut next = self.clone();
        for v in &mut next.f64p {
            *v = r.f64()?;
        }
        for v in &mut next.i32p {
            *v = r.i32()?;
        }
        for s in &mut next.strp {
            let n = r.u32()? as usize;
            *s = String::from_utf8(r.take(n)?.to_vec())
                .map_err(|_| "targets state: string is not UTF-8")?;
        }
        let built = r.u8()? != 0;
        let restored = match r.u8()? {
            0 => None,
            _ => Some(read_recording(&mut r)?),
        };
        let n = r.u64()? as usize;
        // Bounded by the bytes present, so a corrupt count cannot allocate wildly.
        let mut times = Vec::with_capacity(n.min(bytes.len() / 8));
        for _ in 0..n {
            times.push(r.f64()?);
        }
        r.finish()?;
        if built && next.s("source") == "csv" && restored.is_none() {
            return Err("targets state: a CSV source without its recording".into());
        }
        next.restored = restored;
        next.source = None;
        if built {
            next.build()?;
            for t in times {
                next.update(t);
            }
        }
        *self = next;
        Ok(())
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
        let kind = match r.u8()? {
            0 => TargetKind::Walk,
            1 => TargetKind::Bike,
            2 => TargetKind::Car,
            3 => TargetKind::Other,
            k => return Err(format!("targets state: bad kind code {k}")),
        };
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
