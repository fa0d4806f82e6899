//! The `targets` FMU's outputs: a seeded `SyntheticTargets` (or `GroupTargets`) source
//! and a `MeasurementModel` whose generator is ChaCha8 seeded with `measurement_seed`,
//! both sampled at every communication point (t = 0, then the end of each step).
//!
//! Slot semantics (the FMU's crate doc): slot i shows the source's i-th target; the
//! measurement outputs hold the newest measurement of that target taken at or before
//! the output time, and are cleared while the target is not valid. Empty slots read
//! id −1, kind 3 (other), zeros. The FMU's `csv` source is not reproduced here.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use uavtrack_models::tracking::targets::{
    GroupSettings, GroupTargets, Measurement, MeasurementModel, MeasurementSettings, RogueSettings,
    SyntheticKind, SyntheticSettings, SyntheticTargets, TargetKind, TargetSource, TargetTruth,
};

use crate::Case;
use crate::io::{BoundInputs, Cell, OutputTable, parse_f64, parse_i32};

/// Number of target slots of the FMU.
const N_SLOTS: usize = 16;

/// The FMU's parameters, with their start values.
#[derive(Debug, Clone)]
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
    source: String,
    kind: String,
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
            source: "synthetic".into(),
            kind: "walk".into(),
        }
    }
}

impl Params {
    fn set(&mut self, name: &str, v: &str) -> Result<(), String> {
        let f = || parse_f64(name, v);
        let i = || parse_i32(name, v);
        match name {
            "spread_m" => self.spread_m = f()?,
            "center_x_m" => self.center_m[0] = f()?,
            "center_y_m" => self.center_m[1] = f()?,
            "roam_radius_m" => self.roam_radius_m = f()?,
            "rate_hz" => self.rate_hz = f()?,
            "noise_sigma_m" => self.noise_sigma_m = f()?,
            "dropout_prob" => self.dropout_prob = f()?,
            "rogue_start_s" => self.rogue_start_s = f()?,
            "rogue_speed_m_s" => self.rogue_speed_m_s = f()?,
            "rogue_heading_rad" => self.rogue_heading_rad = f()?,
            "count" => self.count = i()?,
            "seed" => self.seed = i()?,
            "measurement_seed" => self.measurement_seed = i()?,
            "rogue_index" => self.rogue_index = i()?,
            "source" => self.source = v.to_string(),
            "kind" => self.kind = v.to_string(),
            _ => return Err(format!("--set {name}: the targets FMU has no such parameter")),
        }
        Ok(())
    }

    fn source(&self) -> Result<Box<dyn TargetSource>, String> {
        if !(1..=N_SLOTS as i32).contains(&self.count) {
            return Err(format!("count = {} must be in 1..={N_SLOTS}", self.count));
        }
        let kind = match self.kind.as_str() {
            "walk" => SyntheticKind::Walk,
            "bike" => SyntheticKind::Bike,
            "car" => SyntheticKind::Car,
            "mixed" => SyntheticKind::Mixed,
            k => return Err(format!("kind = `{k}`: expected walk, bike, car or mixed")),
        };
        let rogue = (self.rogue_index >= 0).then_some(RogueSettings {
            index: self.rogue_index as usize,
            start_s: self.rogue_start_s,
            speed_m_s: self.rogue_speed_m_s,
            heading_rad: self.rogue_heading_rad,
        });
        let settings = SyntheticSettings {
            count: self.count as usize,
            kind,
            spread_m: self.spread_m,
            center_m: self.center_m,
            roam_radius_m: (self.roam_radius_m > 0.0).then_some(self.roam_radius_m),
            rogue,
            ..SyntheticSettings::default()
        };
        let seed = u64::try_from(self.seed).map_err(|_| "seed must be >= 0".to_string())?;
        Ok(match self.source.as_str() {
            "synthetic" => {
                Box::new(SyntheticTargets::new(settings, seed).map_err(|e| e.to_string())?)
            }
            "group" => Box::new(
                GroupTargets::new(GroupSettings { leader: settings, ..Default::default() }, seed)
                    .map_err(|e| e.to_string())?,
            ),
            s => return Err(format!("source = `{s}`: the reference covers synthetic and group")),
        })
    }
}

fn kind_code(k: TargetKind) -> i32 {
    match k {
        TargetKind::Walk => 0,
        TargetKind::Bike => 1,
        TargetKind::Car => 2,
        TargetKind::Other => 3,
    }
}

fn output_names() -> Vec<String> {
    let mut v = vec!["valid_count".to_string()];
    for s in 0..N_SLOTS {
        for f in [
            "id", "valid", "kind", "x_m", "y_m", "vx_m_s", "vy_m_s", "measured", "x_meas_m",
            "y_meas_m", "t_meas_s",
        ] {
            v.push(format!("target[{s}].{f}"));
        }
    }
    v
}

fn cells(truth: &[TargetTruth], meas: &[Option<Measurement>]) -> Vec<Cell> {
    let valid = truth.iter().filter(|t| t.valid).count() as i32;
    let mut c = vec![Cell::I(valid)];
    for s in 0..N_SLOTS {
        let t = truth.get(s);
        let m = meas[s];
        let f = |g: &dyn Fn(&TargetTruth) -> f64| Cell::F(t.map_or(0.0, g));
        c.extend([
            Cell::I(t.map_or(-1, |t| t.id as i32)),
            Cell::B(t.is_some_and(|t| t.valid)),
            Cell::I(t.map_or(3, |t| kind_code(t.kind))),
            f(&|t| t.pos_m[0]),
            f(&|t| t.pos_m[1]),
            f(&|t| t.vel_m_s[0]),
            f(&|t| t.vel_m_s[1]),
            Cell::B(m.is_some()),
            Cell::F(m.map_or(0.0, |m| m.pos_m[0])),
            Cell::F(m.map_or(0.0, |m| m.pos_m[1])),
            Cell::F(m.map_or(0.0, |m| m.t_s)),
        ]);
    }
    c
}

/// The output CSV of the targets FMU for `case` (it has no inputs).
pub fn run(case: &Case) -> Result<String, String> {
    BoundInputs::new(&case.input, &[], Vec::new(), Vec::new(), &case.grid)?;
    let mut p = Params::default();
    for (name, v) in &case.sets {
        p.set(name, v)?;
    }
    let mut source = p.source()?;
    let ms = MeasurementSettings {
        rate_hz: p.rate_hz,
        noise_sigma_m: p.noise_sigma_m,
        dropout_prob: p.dropout_prob,
    };
    let mut measure = MeasurementModel::new(ms).map_err(|e| e.to_string())?;
    let mseed = u64::try_from(p.measurement_seed).map_err(|_| "measurement_seed < 0")?;
    let mut rng = ChaCha8Rng::seed_from_u64(mseed);

    let mut out = OutputTable::new(&output_names());
    let (mut truth, mut batch) = (Vec::new(), Vec::new());
    let mut newest: Vec<Option<Measurement>> = vec![None; N_SLOTS];
    let mut sample = |t_s: f64, out: &mut OutputTable| {
        source.truth_at(t_s, &mut truth);
        measure.measure(t_s, &truth, &mut rng, &mut batch);
        for (s, tr) in truth.iter().enumerate() {
            if !tr.valid {
                newest[s] = None;
            }
            if let Some(m) = batch.iter().find(|m| m.id == tr.id) {
                newest[s] = Some(*m);
            }
        }
        out.row(t_s, &cells(&truth, &newest));
    };
    sample(case.grid[0], &mut out);
    for w in case.grid.windows(2) {
        // The FMU samples at t + h with the master's t and h (= w[1] to within an ulp).
        sample(w[0] + (w[1] - w[0]), &mut out);
    }
    Ok(out.into_text())
}
