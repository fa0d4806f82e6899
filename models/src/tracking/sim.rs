//! A pure-Rust closed loop — plant, targets, measurements, wind and tracker — for
//! tests, examples and trade studies without FMI.
//!
//! Time is an integer tick count: t = n · plant_step_s, never accumulated. Each tick:
//! read the targets' truth at t, let the measurement model sample it, run the
//! tracker when n is a multiple of (control period / plant step) with the
//! measurements gathered since its last run, record, then advance the plant by one
//! plant step with the held command and the wind at t.
//!
//! Wind: a constant mean plus a first-order Gauss–Markov gust per horizontal axis,
//! g⁺ = a g + σ √(1 − a²) ξ with a = e^{−h/τ}, ξ ~ N(0, 1) from the seeded generator.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};

use crate::SettingsError;
use crate::error::{in_range, non_negative, positive};
use crate::tracking::camera::{CameraModel, CameraPose};
use crate::tracking::plant::{PlantCommand, PlantParams, PlantState, advance};
use crate::tracking::reference::{GroundBox, required_altitude};
use crate::tracking::rigid_body::{self, RigidBodyParams, RigidBodyState};
use crate::tracking::targets::{
    Measurement, MeasurementModel, MeasurementSettings, TargetSource, TargetTruth,
};
use crate::tracking::tracker::{Tracker, TrackerError, TrackerOutput, TrackerSettings};

/// Wind acting on the plant (inertial frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WindSettings {
    /// Mean wind velocity in I, m/s (default (2, 1, 0)).
    pub mean_m_s: [f64; 3],
    /// Standard deviation of the horizontal gust, m/s (default 0.5).
    pub gust_sigma_m_s: f64,
    /// Correlation time of the gust, s (default 3.0).
    pub gust_tau_s: f64,
}

impl Default for WindSettings {
    fn default() -> Self {
        Self { mean_m_s: [2.0, 1.0, 0.0], gust_sigma_m_s: 0.5, gust_tau_s: 3.0 }
    }
}

impl WindSettings {
    /// No wind at all.
    pub const CALM: Self = Self { mean_m_s: [0.0; 3], gust_sigma_m_s: 0.0, gust_tau_s: 1.0 };

    /// Checks every field.
    pub fn validate(&self) -> Result<(), SettingsError> {
        for (i, v) in self.mean_m_s.iter().enumerate() {
            let name = ["wind.mean_m_s[0]", "wind.mean_m_s[1]", "wind.mean_m_s[2]"][i];
            in_range(name, *v, -50.0, 50.0)?;
        }
        non_negative("wind.gust_sigma_m_s", self.gust_sigma_m_s)?;
        positive("wind.gust_tau_s", self.gust_tau_s)
    }
}

/// Settings of a closed-loop run.
#[derive(Debug, Clone, PartialEq)]
pub struct ClosedLoopSettings {
    /// Simulated time, s (default 120).
    pub duration_s: f64,
    /// Plant integration and recording step, s (default 0.01). The tracker period
    /// must be a whole multiple of it.
    pub plant_step_s: f64,
    /// The true plant (may differ from the tracker's model) when `rigid_body` is None.
    pub plant: PlantParams,
    /// `Some`: the truth is the 6-DOF rigid body with its attitude inner loop
    /// ([`crate::tracking::rigid_body`], the multirotor FMU's `plant = rigid-body`) with
    /// these parameters, and `plant` is unused; `None` (default): the lag plant `plant`.
    /// The tracker and the scores see its position, velocity, roll, pitch and thrust
    /// (yaw is held at 0 by its own loop).
    pub rigid_body: Option<RigidBodyParams>,
    /// Initial vehicle position; `None` = hovering over the centroid of the targets
    /// valid at t = 0 at the altitude the reference asks for (default None).
    pub initial_pos_m: Option<[f64; 3]>,
    /// Wind.
    pub wind: WindSettings,
    /// The controller.
    pub tracker: TrackerSettings,
    /// How targets are measured.
    pub measurement: MeasurementSettings,
    /// Seed of wind gusts and measurement noise (default 7).
    pub seed: u64,
    /// Record every n-th plant step (default 1).
    pub record_every: usize,
}

impl Default for ClosedLoopSettings {
    fn default() -> Self {
        Self {
            duration_s: 120.0,
            plant_step_s: 0.01,
            plant: PlantParams::default(),
            rigid_body: None,
            initial_pos_m: None,
            wind: WindSettings::default(),
            tracker: TrackerSettings::default(),
            measurement: MeasurementSettings::default(),
            seed: 7,
            record_every: 1,
        }
    }
}

impl ClosedLoopSettings {
    /// Checks every field, including that the control period is a whole number of
    /// plant steps.
    pub fn validate(&self) -> Result<(), SettingsError> {
        in_range("duration_s", self.duration_s, 0.0, 1e6)?;
        in_range("plant_step_s", self.plant_step_s, 1e-5, 1.0)?;
        self.plant.validate()?;
        if let Some(rb) = &self.rigid_body {
            rb.validate()?;
        }
        if let Some(p) = self.initial_pos_m
            && !p.iter().all(|v| v.is_finite())
        {
            return Err(SettingsError::new("initial_pos_m", format!("{p:?}"), "must be finite"));
        }
        self.wind.validate()?;
        self.tracker.validate()?;
        self.measurement.validate()?;
        if self.record_every == 0 {
            return Err(SettingsError::new("record_every", 0, "must be at least 1"));
        }
        let ratio = self.tracker.control_period_s / self.plant_step_s;
        if (ratio - ratio.round()).abs() > 1e-9 || ratio.round() < 1.0 {
            return Err(SettingsError::new(
                "tracker.control_period_s",
                self.tracker.control_period_s,
                format!("must be a whole multiple of plant_step_s = {}", self.plant_step_s),
            ));
        }
        Ok(())
    }
}

/// Errors of a closed-loop run.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    /// A setting is out of range.
    #[error(transparent)]
    Settings(#[from] SettingsError),
    /// The tracker could not be built.
    #[error(transparent)]
    Tracker(#[from] TrackerError),
    /// The plant state became non-finite.
    #[error("plant state became non-finite at t = {t_s} s")]
    Diverged {
        /// Time, s.
        t_s: f64,
    },
}

/// One recorded instant.
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    /// Time, s.
    pub t_s: f64,
    /// Vehicle state.
    pub vehicle: PlantState,
    /// Command held over the following plant step.
    pub command: PlantCommand,
    /// Wind in I, m/s.
    pub wind_m_s: [f64; 3],
    /// True state of every target slot.
    pub targets: Vec<TargetTruth>,
}

/// The time series of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct ClosedLoopResult {
    /// Recorded instants (every `record_every` plant steps).
    pub samples: Vec<Sample>,
    /// Every tracker step's output.
    pub tracker: Vec<TrackerOutput>,
    /// The camera of the run (for scoring).
    pub camera: CameraModel,
}

/// Runs the closed loop with `targets` as ground truth.
pub fn run(
    settings: &ClosedLoopSettings,
    targets: &mut dyn TargetSource,
) -> Result<ClosedLoopResult, SimError> {
    settings.validate()?;
    let mut tracker = Tracker::new(settings.tracker.clone())?;
    let mut measure = MeasurementModel::new(settings.measurement)?;
    let mut rng = ChaCha8Rng::seed_from_u64(settings.seed);
    let h = settings.plant_step_s;
    let per_control = (settings.tracker.control_period_s / h).round() as u64;
    let n_steps = (settings.duration_s / h).round() as u64;
    let a = (-h / settings.wind.gust_tau_s).exp();
    let gust_gain = settings.wind.gust_sigma_m_s * (1.0 - a * a).sqrt();
    let mut gust = [0.0f64; 2];

    let mut truth = Vec::new();
    targets.truth_at(0.0, &mut truth);
    let start =
        settings.initial_pos_m.unwrap_or_else(|| initial_position(&settings.tracker, &truth));
    let mut vehicle = PlantState::hover_at(start);
    let mut body = settings.rigid_body.map(|_| RigidBodyState::hover_at(start));
    let mut command = PlantCommand::HOVER;
    let mut pending: Vec<Measurement> = Vec::new();
    let mut samples = Vec::with_capacity((n_steps / settings.record_every as u64 + 1) as usize);
    let mut outputs = Vec::with_capacity((n_steps / per_control + 1) as usize);
    for n in 0..=n_steps {
        let t = n as f64 * h;
        if n > 0 {
            targets.truth_at(t, &mut truth);
        }
        measure.measure(t, &truth, &mut rng, &mut pending);
        if n % per_control == 0 {
            let out = tracker.step(t, &vehicle, &pending);
            pending.clear();
            command = out.command;
            outputs.push(out);
        }
        let wind = [
            settings.wind.mean_m_s[0] + gust[0],
            settings.wind.mean_m_s[1] + gust[1],
            settings.wind.mean_m_s[2],
        ];
        if n % settings.record_every as u64 == 0 {
            samples.push(Sample {
                t_s: t,
                vehicle,
                command,
                wind_m_s: wind,
                targets: truth.clone(),
            });
        }
        if n == n_steps {
            break;
        }
        match (&settings.rigid_body, &mut body) {
            (Some(p), Some(b)) => {
                *b = rigid_body::advance(p, b, &command, wind, h);
                vehicle = b.pose();
            }
            _ => vehicle = advance(&settings.plant, &vehicle, &command, wind, h),
        }
        if !vehicle.is_finite() {
            return Err(SimError::Diverged { t_s: t + h });
        }
        if gust_gain > 0.0 {
            for g in &mut gust {
                let xi: f64 = StandardNormal.sample(&mut rng);
                *g = a * *g + gust_gain * xi;
            }
        }
    }
    Ok(ClosedLoopResult { samples, tracker: outputs, camera: settings.tracker.camera })
}

/// Hover over the centroid of the valid targets at the reference's altitude for them.
fn initial_position(ts: &TrackerSettings, truth: &[TargetTruth]) -> [f64; 3] {
    let valid: Vec<[f64; 2]> = truth.iter().filter(|t| t.valid).map(|t| t.pos_m).collect();
    let Some(bbox) = GroundBox::of(valid.iter().copied()) else {
        return [0.0, 0.0, ts.reference.z_min_m];
    };
    let z =
        required_altitude(&bbox, ts.reference.buffer_m, ts.camera.fov_x_rad, ts.camera.fov_y_rad)
            .clamp(ts.reference.z_min_m, ts.reference.z_ceiling_m);
    let c = bbox.center_m();
    [c[0], c[1], z]
}

/// Field-of-view retention and altitude scores of a run, recomputed from truth.
#[derive(Debug, Clone, PartialEq)]
pub struct Scores {
    /// Fraction of scored samples with every valid (and, if `exclude` given, not
    /// excluded) target in view at once.
    pub all_in_view_frac: f64,
    /// Per target id: fraction of its scored samples in view.
    pub retention: Vec<(u32, f64)>,
    /// Mean of per-target retention.
    pub mean_retention: f64,
    /// Lowest per-target retention.
    pub min_retention: f64,
    /// Mean vehicle altitude over the scored samples, m.
    pub mean_altitude_m: f64,
    /// Mean geometric minimum altitude: the altitude at which a nadir camera centered
    /// over the valid targets would just see them all (no buffer), clamped below at
    /// `z_floor_m`, m.
    pub mean_min_altitude_m: f64,
    /// mean_altitude_m / mean_min_altitude_m.
    pub altitude_ratio: f64,
    /// Highest altitude flown, m.
    pub max_altitude_m: f64,
    /// Number of scored samples.
    pub samples: usize,
}

/// Which samples and targets [`score`] counts.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ScoreOptions {
    /// Ignore samples before this time, s.
    pub from_s: f64,
    /// Ignore each target for this long after it (re)appears, s (acquisition grace).
    pub grace_s: f64,
    /// Target ids left out of every score (e.g. a rogue target that is meant to be rejected).
    pub exclude: Vec<u32>,
    /// Floor of the geometric minimum altitude, m (the reference's z_min).
    pub z_floor_m: f64,
}

/// Scores a run against the truth: in-view is recomputed from the true vehicle pose
/// and target positions with the exact camera model, never taken from the tracker.
///
/// These are the rules of the analyzer (`uavtrack analyze`, `docs/analyzer.md`) applied
/// to the run in memory, for the tests and examples of this crate, which cannot read
/// logs: `analyzer/tests/sim_scores.rs` writes a run as a log and checks that the
/// analyzer's all-in-view fraction, retentions and altitudes equal these (to one
/// sample, and 1e-9 relative). A sample with no scored target counts here as "all in
/// view"; the analyzer skips it.
#[must_use]
pub fn score(result: &ClosedLoopResult, opts: &ScoreOptions) -> Scores {
    use std::collections::BTreeMap;
    let cam = &result.camera;
    let mut since: BTreeMap<u32, f64> = BTreeMap::new();
    let mut per: BTreeMap<u32, (usize, usize)> = BTreeMap::new();
    let (mut n, mut all_ok, mut alt, mut min_alt, mut max_alt) =
        (0usize, 0usize, 0.0, 0.0, f64::NEG_INFINITY);
    for s in &result.samples {
        for t in &s.targets {
            if t.valid {
                since.entry(t.id).or_insert(s.t_s);
            } else {
                since.remove(&t.id);
            }
        }
        if s.t_s < opts.from_s - 1e-9 {
            continue;
        }
        let pose = CameraPose {
            pos_m: s.vehicle.pos_m,
            roll_rad: s.vehicle.roll_rad,
            pitch_rad: s.vehicle.pitch_rad,
        };
        let scored: Vec<&TargetTruth> = s
            .targets
            .iter()
            .filter(|t| {
                t.valid
                    && !opts.exclude.contains(&t.id)
                    && s.t_s - since[&t.id] >= opts.grace_s - 1e-9
            })
            .collect();
        let mut all = true;
        for t in &scored {
            let inside = cam.in_view(&pose, [t.pos_m[0], t.pos_m[1], 0.0]);
            let e = per.entry(t.id).or_insert((0, 0));
            e.0 += usize::from(inside);
            e.1 += 1;
            all &= inside;
        }
        n += 1;
        all_ok += usize::from(all);
        alt += s.vehicle.pos_m[2];
        max_alt = max_alt.max(s.vehicle.pos_m[2]);
        let zmin = GroundBox::of(scored.iter().map(|t| t.pos_m))
            .map_or(0.0, |b| required_altitude(&b, 0.0, cam.fov_x_rad, cam.fov_y_rad));
        min_alt += zmin.max(opts.z_floor_m);
    }
    let retention: Vec<(u32, f64)> =
        per.iter().map(|(id, (i, c))| (*id, *i as f64 / *c as f64)).collect();
    let nf = n.max(1) as f64;
    let mean_retention = retention.iter().map(|r| r.1).sum::<f64>() / retention.len().max(1) as f64;
    let min_retention = retention.iter().map(|r| r.1).fold(1.0, f64::min);
    Scores {
        all_in_view_frac: all_ok as f64 / nf,
        retention,
        mean_retention,
        min_retention,
        mean_altitude_m: alt / nf,
        mean_min_altitude_m: min_alt / nf,
        altitude_ratio: alt / min_alt,
        max_altitude_m: max_alt,
        samples: n,
    }
}
