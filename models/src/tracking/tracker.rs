//! The multi-target tracking controller: accumulator → particle prediction →
//! rejection → minimum-altitude reference → condensed MPC (`docs/tracking.md` §5–§11).
//!
//! [`Tracker::step`] runs once per control period (default 0.2 s, the MPC's Δt). It
//! takes the vehicle state and the target measurements that arrived since the last
//! step and returns the attitude/thrust command for the plant plus diagnostics.
//!
//! The controller integrates its own commanded angles: the MPC's controls are the
//! rates φ̇_c, θ̇_c (states 8–9 of the linear model are φ_c, θ_c), so after each
//! solve φ_c ← φ_c + Δt·φ̇_c, θ_c ← θ_c + Δt·θ̇_c, and T̃_c = 1 + u₂ is sent with them.
//!
//! Wind (beyond the paper, whose linear model has none): the plant's drag acts on the
//! air-relative velocity, v̇ = g θ − c̃ (v − w), so a steady wind leaves a hover
//! controller with a standing position error — and a fixed camera with a standing
//! footprint error, since holding station in wind takes tilt. The tracker estimates
//! the horizontal wind ŵ with a disturbance observer (the one-step prediction error of
//! the velocity, ŵ ← ŵ + γ e / (1 − e^{−c̃ Δt})) and plans in the air-mass frame:
//! with ṽ = v − ŵ and x̃ = x − ŵ t the linear model is exactly wind-free, so the MPC
//! is given ṽ as its velocity state and references shifted by −ŵ t_k. This is
//! offset-free MPC for a constant wind; γ = 0 turns it off.

use std::collections::BTreeMap;

use nalgebra::{DMatrix, DVector};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::SettingsError;
use crate::error::{in_range, positive};
use crate::frames::nadir_boresight_offset;
use crate::tracking::accumulator::{AccumulatorSettings, TargetHistory};
use crate::tracking::camera::{CameraModel, CameraPose};
use crate::tracking::linear::{
    AltitudeBands, Discrete, LinearParams, NX, ix, output_count, output_matrix, zoh,
};
use crate::tracking::mpc::{CondensedMpc, MpcLimits, MpcSettings, MpcStatus, MpcWeights};
use crate::tracking::particles::{
    ParticlePrecision, ParticlePredictor, ParticleSettings, TargetPrediction,
};
use crate::tracking::plant::{PlantCommand, PlantParams, PlantState};
use crate::tracking::reference::{
    ReferencePoint, ReferenceSettings, reference_point, write_output_reference,
};
use crate::tracking::rejection::{
    Candidate, Geometry, RejectionEvent, RejectionSettings, Rejector,
};
use crate::tracking::targets::Measurement;

/// Output weights Q (diagonal) and control weights R of the MPC cost.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackerWeights {
    /// Weight on horizontal position error (x and y), 1/m² (default 1.0).
    pub q_xy: f64,
    /// Weight on altitude error, 1/m² (default 0.5).
    pub q_z: f64,
    /// Weight on roll and pitch (regulated to zero), 1/rad² (default 5.0).
    pub q_attitude: f64,
    /// Fixed camera only: weight on the footprint-center error, 1/m² (default 1.0).
    pub q_footprint: f64,
    /// Weight on commanded roll/pitch rates, s²/rad² (default 20.0).
    pub r_rate: f64,
    /// Weight on the thrust command deviation from hover (default 1.0).
    pub r_thrust: f64,
}

impl Default for TrackerWeights {
    fn default() -> Self {
        Self { q_xy: 1.0, q_z: 0.5, q_attitude: 5.0, q_footprint: 1.0, r_rate: 20.0, r_thrust: 1.0 }
    }
}

impl TrackerWeights {
    /// Checks every field.
    pub fn validate(&self) -> Result<(), SettingsError> {
        crate::error::non_negative("q_xy", self.q_xy)?;
        crate::error::non_negative("q_z", self.q_z)?;
        crate::error::non_negative("q_attitude", self.q_attitude)?;
        crate::error::non_negative("q_footprint", self.q_footprint)?;
        positive("r_rate", self.r_rate)?;
        positive("r_thrust", self.r_thrust)
    }

    /// The MPC weights for a camera with `ny` outputs (5 gimbaled, 7 fixed).
    #[must_use]
    pub fn mpc_weights(&self, ny: usize) -> MpcWeights {
        let mut q = vec![self.q_xy, self.q_xy, self.q_z, self.q_attitude, self.q_attitude];
        if ny == 7 {
            q.extend([self.q_footprint, self.q_footprint]);
        }
        MpcWeights { q, r: [self.r_rate, self.r_rate, self.r_thrust] }
    }
}

/// Everything the tracker needs, with documented defaults.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackerSettings {
    /// Control period = MPC sample time = particle step, s (default 0.2).
    pub control_period_s: f64,
    /// Planning horizon in steps K (default 25, i.e. 5 s).
    pub horizon_steps: usize,
    /// Particles per target N_p (default 200).
    pub n_particles: usize,
    /// Arithmetic of the particle kernel (default f64; f32 is faster and differs by
    /// rounding within the bound of `docs/tracking.md` §6).
    pub particle_precision: ParticlePrecision,
    /// The vehicle model the controller plans with (linearized) and its limits.
    pub plant: PlantParams,
    /// The camera: mount and field of view.
    pub camera: CameraModel,
    /// Reference generator: buffer, z_min, ceiling.
    pub reference: ReferenceSettings,
    /// Target rejection.
    pub rejection: RejectionSettings,
    /// Target-motion estimation from the measurement history.
    pub accumulator: AccumulatorSettings,
    /// MPC cost weights.
    pub weights: TrackerWeights,
    /// Rate limit of the commanded roll and pitch, rad/s (default 1.0).
    pub rate_max_rad_s: f64,
    /// Solver settings of the MPC.
    pub mpc: MpcSettings,
    /// Number of log-spaced altitude bands between z_min and the ceiling (default 10).
    pub altitude_bands: usize,
    /// A target not measured for this long is dropped from the set, s (default 1.0).
    pub target_timeout_s: f64,
    /// Seed of the particle generator (default 1).
    pub seed: u64,
    /// Gain γ of the wind observer per control step, in [0, 1] (default 0.3; 0 = off,
    /// the MPC then assumes calm air like the paper's linear model).
    pub wind_observer_gain: f64,
    /// Largest wind speed the observer may estimate per axis, m/s (default 25).
    pub wind_max_m_s: f64,
    /// Reference roll/pitch = the steady attitude that flies the reference's
    /// air-relative velocity, and for the fixed camera the position reference moved so
    /// the tilted boresight lands on the box center (default true). False: the
    /// paper's zero attitude reference.
    pub attitude_feedforward: bool,
    /// Fixed camera only: buffer added per metre of the measurement noise σ the
    /// accumulator assumes (`accumulator.meas_noise_m`), m/m (default 6; nothing is added
    /// with exact measurements or a gimbaled camera). The fixed camera moves its footprint
    /// by tilting, so the noise left in the filtered estimates becomes attitude jitter
    /// that swings the footprint; this margin pays for it in altitude (docs/tracking.md
    /// §5.2, docs/trade-studies.md "Measurement noise").
    pub fixed_noise_buffer_gain: f64,
}

impl Default for TrackerSettings {
    fn default() -> Self {
        Self {
            control_period_s: 0.2,
            horizon_steps: 25,
            n_particles: 200,
            particle_precision: ParticlePrecision::F64,
            plant: PlantParams::default(),
            camera: CameraModel::default(),
            reference: ReferenceSettings::default(),
            rejection: RejectionSettings::default(),
            accumulator: AccumulatorSettings::default(),
            weights: TrackerWeights::default(),
            rate_max_rad_s: 1.0,
            mpc: MpcSettings::default(),
            altitude_bands: 10,
            target_timeout_s: 1.0,
            seed: 1,
            wind_observer_gain: 0.3,
            wind_max_m_s: 25.0,
            attitude_feedforward: true,
            fixed_noise_buffer_gain: 6.0,
        }
    }
}

impl TrackerSettings {
    /// Checks every field and the sub-settings.
    pub fn validate(&self) -> Result<(), SettingsError> {
        in_range("control_period_s", self.control_period_s, 1e-3, 10.0)?;
        if !(1..=200).contains(&self.horizon_steps) {
            return Err(SettingsError::new(
                "horizon_steps",
                self.horizon_steps,
                "must be in 1..=200",
            ));
        }
        if !(1..=100_000).contains(&self.n_particles) {
            return Err(SettingsError::new(
                "n_particles",
                self.n_particles,
                "must be in 1..=100000",
            ));
        }
        if !(1..=100).contains(&self.altitude_bands) {
            return Err(SettingsError::new(
                "altitude_bands",
                self.altitude_bands,
                "must be in 1..=100",
            ));
        }
        self.plant.validate()?;
        self.camera.validate()?;
        self.reference.validate()?;
        self.rejection.validate()?;
        self.accumulator.validate()?;
        self.weights.validate()?;
        in_range("rate_max_rad_s", self.rate_max_rad_s, 1e-3, 100.0)?;
        self.mpc.validate()?;
        positive("target_timeout_s", self.target_timeout_s)?;
        in_range("wind_observer_gain", self.wind_observer_gain, 0.0, 1.0)?;
        positive("wind_max_m_s", self.wind_max_m_s)?;
        in_range("fixed_noise_buffer_gain", self.fixed_noise_buffer_gain, 0.0, 1000.0)?;
        self.particle_settings().validate()?;
        self.mpc_limits().validate()
    }

    /// The reference generator's settings with the buffer the controller uses: `buffer_m`
    /// plus, for a fixed camera, `fixed_noise_buffer_gain · accumulator.meas_noise_m`.
    #[must_use]
    pub fn effective_reference(&self) -> ReferenceSettings {
        let mut r = self.reference;
        if !self.camera.mount.is_gimbaled() {
            r.buffer_m += self.fixed_noise_buffer_gain * self.accumulator.meas_noise_m;
        }
        r
    }

    fn particle_settings(&self) -> ParticleSettings {
        ParticleSettings {
            n_particles: self.n_particles,
            horizon_steps: self.horizon_steps,
            dt_s: self.control_period_s,
            precision: self.particle_precision,
        }
    }

    fn mpc_limits(&self) -> MpcLimits {
        MpcLimits {
            tilt_max_rad: self.plant.tilt_max_rad,
            thrust_min: self.plant.thrust_min,
            thrust_max: self.plant.thrust_max,
            rate_max_rad_s: self.rate_max_rad_s,
        }
    }
}

/// Errors building a tracker.
#[derive(Debug, thiserror::Error)]
pub enum TrackerError {
    /// A setting is out of range.
    #[error(transparent)]
    Settings(#[from] SettingsError),
    /// The MPC could not be set up for these settings.
    #[error("MPC setup failed: {0}")]
    Mpc(String),
}

/// What the tracker reports about one target it knows of.
#[derive(Debug, Clone, PartialEq)]
pub struct TargetStatus {
    /// Target id.
    pub id: u32,
    /// In the set the reference is built from.
    pub tracked: bool,
    /// Removed by target rejection.
    pub rejected: bool,
    /// The estimated position is inside the camera's field of view at the current pose.
    pub predicted_in_view: bool,
    /// Estimated position now, m; `None` while too few measurements exist for an
    /// estimate.
    pub pos_m: Option<[f64; 2]>,
    /// Expected position at the end of the horizon, m; `None` without an estimate.
    pub end_mean_m: Option<[f64; 2]>,
    /// Predicted position spread (√trace of the covariance) at the end of the horizon,
    /// m; `None` without an estimate (or with a single particle).
    pub end_spread_m: Option<f64>,
}

/// The result of one tracker step.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackerOutput {
    /// Time of the step, s.
    pub t_s: f64,
    /// Command for the plant.
    pub command: PlantCommand,
    /// How the MPC solved (fast path, QP, or fallback with its reason).
    pub status: MpcStatus,
    /// Active inequality constraints at the solution.
    pub active_constraints: usize,
    /// Solver iterations (0 on the fast path).
    pub iterations: u32,
    /// Altitude band used for the MPC matrices.
    pub band: usize,
    /// Reference at the first horizon step (None when no target is tracked: the
    /// vehicle then holds its position).
    pub reference: Option<ReferencePoint>,
    /// Largest unclamped required altitude of the tracked set over the horizon, m.
    pub z_required_m: f64,
    /// One entry per known target, by increasing id.
    pub targets: Vec<TargetStatus>,
    /// Rejection events of this step.
    pub events: Vec<RejectionEvent>,
    /// Estimated horizontal wind (east, north) the plan accounts for, m/s.
    pub wind_estimate_m_s: [f64; 2],
}

#[derive(Debug, Clone)]
struct Known {
    history: TargetHistory,
    last_seen_s: f64,
    prediction: TargetPrediction,
    /// Estimated position at the last step; `None` while too few samples exist.
    estimate_pos_m: Option<[f64; 2]>,
}

/// The controller. Owns its settings and all state; deterministic for a given seed.
/// `Clone` copies the complete state (an FMU's get/set state relies on it).
#[derive(Debug, Clone)]
pub struct Tracker {
    settings: TrackerSettings,
    bands: AltitudeBands,
    mpcs: Vec<CondensedMpc>,
    ny: usize,
    predictor: ParticlePredictor,
    rejector: Rejector,
    rng: ChaCha8Rng,
    known: BTreeMap<u32, Known>,
    commanded: [f64; 2],
    plan: Option<DVector<f64>>,
    y_ref: DVector<f64>,
    x0: DVector<f64>,
    discrete: Discrete,
    ref_points: Vec<ReferencePoint>,
    wind_m_s: [f64; 2],
    /// Model state and first control of the last step, for the wind observer.
    last: Option<(f64, DVector<f64>, DVector<f64>)>,
}

impl Tracker {
    /// Validates the settings and precomputes the MPC matrices of every band.
    pub fn new(settings: TrackerSettings) -> Result<Self, TrackerError> {
        settings.validate()?;
        let r = &settings.reference;
        let bands = AltitudeBands::new(r.z_min_m, r.z_ceiling_m, settings.altitude_bands)?;
        let lin = LinearParams::from(&settings.plant);
        let a = DMatrix::from_fn(NX, NX, |i, j| lin.a()[(i, j)]);
        let b = DMatrix::from_fn(NX, 3, |i, j| lin.b()[(i, j)]);
        let discrete = zoh(&a, &b, settings.control_period_s);
        let mount = settings.camera.mount;
        let ny = output_count(&mount);
        let weights = settings.weights.mpc_weights(ny);
        let limits = settings.mpc_limits();
        let mut mpc_settings = settings.mpc;
        mpc_settings.horizon_steps = settings.horizon_steps;
        // The gimbaled output matrix does not depend on altitude: one MPC serves all bands.
        let n_mpc = if mount.is_gimbaled() { 1 } else { bands.len() };
        let mpcs = (0..n_mpc)
            .map(|i| {
                let c = output_matrix(&mount, bands.center_m(i));
                CondensedMpc::new(&discrete, &c, &weights, &limits, &mpc_settings)
                    .map_err(|e| TrackerError::Mpc(e.to_string()))
            })
            .collect::<Result<Vec<_>, _>>()?;
        let predictor = ParticlePredictor::new(settings.particle_settings())?;
        let k = settings.horizon_steps;
        Ok(Self {
            rng: ChaCha8Rng::seed_from_u64(settings.seed),
            bands,
            mpcs,
            ny,
            predictor,
            rejector: Rejector::new(),
            known: BTreeMap::new(),
            commanded: [0.0; 2],
            plan: None,
            y_ref: DVector::zeros(ny * k),
            x0: DVector::zeros(NX),
            discrete,
            ref_points: Vec::with_capacity(k),
            wind_m_s: [0.0; 2],
            last: None,
            settings,
        })
    }

    /// The settings in use.
    #[must_use]
    pub fn settings(&self) -> &TrackerSettings {
        &self.settings
    }

    /// Back to the state right after [`Tracker::new`] (same seed).
    pub fn reset(&mut self) {
        self.rng = ChaCha8Rng::seed_from_u64(self.settings.seed);
        self.rejector.clear();
        self.known.clear();
        self.commanded = [0.0; 2];
        self.plan = None;
        self.wind_m_s = [0.0; 2];
        self.last = None;
    }

    /// Wind observer: corrects ŵ from the velocity the last step's plan predicted.
    fn observe_wind(&mut self, t_s: f64, vehicle: &PlantState) {
        let s = &self.settings;
        let dt = s.control_period_s;
        let Some((t_last, x_last, u_last)) = &self.last else { return };
        if s.wind_observer_gain == 0.0 || ((t_s - t_last) - dt).abs() > 1e-6 * dt {
            return;
        }
        let pred = &self.discrete.a * x_last + &self.discrete.b * u_last;
        let drag = [s.plant.g_m_s2 * s.plant.c_dx_s_m, s.plant.g_m_s2 * s.plant.c_dy_s_m];
        for (i, (ix_v, c)) in [(ix::VX, drag[0]), (ix::VY, drag[1])].into_iter().enumerate() {
            let sensitivity = 1.0 - (-c * dt).exp();
            if sensitivity <= 1e-9 {
                continue; // no drag: the wind cannot be seen in the velocity
            }
            let error = vehicle.vel_m_s[i] - (pred[ix_v] + self.wind_m_s[i]);
            let w = self.wind_m_s[i] + s.wind_observer_gain * error / sensitivity;
            if w.is_finite() {
                self.wind_m_s[i] = w.clamp(-s.wind_max_m_s, s.wind_max_m_s);
            }
        }
    }

    /// The altitude bands.
    #[must_use]
    pub fn bands(&self) -> &AltitudeBands {
        &self.bands
    }

    /// One control step at time `t_s` with the vehicle state and the measurements
    /// received since the previous step (non-finite measurements are ignored).
    pub fn step(
        &mut self,
        t_s: f64,
        vehicle: &PlantState,
        measurements: &[Measurement],
    ) -> TrackerOutput {
        self.observe_wind(t_s, vehicle);
        let s = &self.settings;
        // 1. Measurement history; forget targets not seen for a while.
        for m in measurements {
            if !(m.t_s.is_finite() && m.pos_m.iter().all(|v| v.is_finite())) {
                continue;
            }
            let acc = s.accumulator;
            let k = self.known.entry(m.id).or_insert_with(|| Known {
                history: TargetHistory::new(acc),
                last_seen_s: m.t_s,
                prediction: TargetPrediction::default(),
                estimate_pos_m: None,
            });
            k.history.push(m.t_s, m.pos_m);
            k.last_seen_s = k.last_seen_s.max(m.t_s);
        }
        let timeout = s.target_timeout_s;
        self.known.retain(|_, k| t_s - k.last_seen_s <= timeout);

        // 2. Particle prediction, in id order from one generator (deterministic).
        for k in self.known.values_mut() {
            k.estimate_pos_m = k.history.estimate(t_s).map(|est| {
                self.predictor.predict(&est, &mut self.rng, &mut k.prediction);
                est.pos_m
            });
        }

        // 3. Rejection over the targets with a prediction.
        let reference = s.effective_reference();
        let geom = Geometry {
            buffer_m: reference.buffer_m,
            fov_x_rad: s.camera.fov_x_rad,
            fov_y_rad: s.camera.fov_y_rad,
            z_ceiling_m: s.reference.z_ceiling_m,
            z_vehicle_m: vehicle.pos_m[2],
            step_s: s.control_period_s,
        };
        let predicted: Vec<(u32, &TargetPrediction)> = self
            .known
            .iter()
            .filter(|(_, k)| k.estimate_pos_m.is_some())
            .map(|(id, k)| (*id, &k.prediction))
            .collect();
        let cands: Vec<Candidate<'_>> = predicted
            .iter()
            .map(|(id, p)| Candidate {
                id: *id,
                mean_m: &p.mean_m,
                spread_end_m: p.spread_m(p.mean_m.len() - 1).unwrap_or(0.0),
            })
            .collect();
        let mut tracked = Vec::with_capacity(cands.len());
        let mut events = Vec::new();
        self.rejector.update(&s.rejection, &geom, t_s, &cands, &mut tracked, &mut events);
        let z_required_m =
            crate::tracking::rejection::set_required_altitude(&geom, &cands, &tracked);

        // 4. Reference over the horizon.
        let kh = s.horizon_steps;
        let ny = self.ny;
        let any_tracked = tracked.iter().any(|t| *t);
        self.ref_points.clear();
        for k in 0..kh {
            let point = if any_tracked {
                let pts = cands.iter().zip(&tracked).filter(|(_, t)| **t).map(|(c, _)| c.mean_m[k]);
                reference_point(&reference, s.camera.fov_x_rad, s.camera.fov_y_rad, pts)
            } else {
                None
            };
            self.ref_points.push(point.unwrap_or(ReferencePoint {
                // Nothing to track: hold the current position (altitude within limits).
                center_m: [vehicle.pos_m[0], vehicle.pos_m[1]],
                z_m: vehicle.pos_m[2].clamp(s.reference.z_min_m, s.reference.z_ceiling_m),
                z_required_m: 0.0,
            }));
        }
        let first_ref = any_tracked.then(|| self.ref_points[0]);
        let dt = s.control_period_s;
        for k in 0..kh {
            let point = &self.ref_points[k];
            let seg = &mut self.y_ref.as_mut_slice()[k * ny..(k + 1) * ny];
            write_output_reference(point, seg);
            if s.attitude_feedforward && kh > 1 {
                // Steady attitude for the reference's air-relative velocity ṽ:
                // 0 = g θ − c̃_dx ṽx, 0 = −g φ − c̃_dy ṽy.
                let (lo, hi) = (k.saturating_sub(1), (k + 1).min(kh - 1));
                let span = (hi - lo) as f64 * dt;
                let p = &self.ref_points;
                let v_air = [
                    (p[hi].center_m[0] - p[lo].center_m[0]) / span - self.wind_m_s[0],
                    (p[hi].center_m[1] - p[lo].center_m[1]) / span - self.wind_m_s[1],
                ];
                let lim = s.plant.tilt_max_rad / 2.0;
                let theta = (s.plant.c_dx_s_m * v_air[0]).clamp(-lim, lim);
                let phi = (-s.plant.c_dy_s_m * v_air[1]).clamp(-lim, lim);
                seg[3] = phi;
                seg[4] = theta;
                if ny == 7 {
                    // Fixed camera: fly where the tilted boresight lands on the center
                    // (the footprint offset of paper Eqs. 6–7, inverted).
                    let [dx, dy] = nadir_boresight_offset(point.z_m, phi, theta);
                    seg[0] -= dx;
                    seg[1] -= dy;
                }
            }
            // Air-mass frame: x̃ = x − ŵ t_k (the footprint outputs shift alike).
            let t_k = (k + 1) as f64 * dt;
            for (axis, w) in self.wind_m_s.iter().enumerate() {
                seg[axis] -= w * t_k;
                if ny == 7 {
                    seg[5 + axis] -= w * t_k;
                }
            }
        }

        // 5. MPC in the band of the current altitude.
        let band = self.bands.band_of(vehicle.pos_m[2]);
        let x0 = self.x0.as_mut_slice();
        x0[ix::X] = vehicle.pos_m[0];
        x0[ix::Y] = vehicle.pos_m[1];
        x0[ix::Z] = vehicle.pos_m[2];
        x0[ix::PHI] = vehicle.roll_rad;
        x0[ix::THETA] = vehicle.pitch_rad;
        x0[ix::VX] = vehicle.vel_m_s[0] - self.wind_m_s[0];
        x0[ix::VY] = vehicle.vel_m_s[1] - self.wind_m_s[1];
        x0[ix::VZ] = vehicle.vel_m_s[2];
        x0[ix::PHI_C] = self.commanded[0];
        x0[ix::THETA_C] = self.commanded[1];
        x0[ix::THRUST] = vehicle.thrust - 1.0;
        let mpc_index = band.min(self.mpcs.len() - 1);
        let mpc = &mut self.mpcs[mpc_index];
        let sol = mpc.solve(&self.x0, &self.y_ref, self.plan.as_ref());
        let tilt = s.plant.tilt_max_rad;
        self.commanded[0] = (self.commanded[0] + dt * sol.u[0]).clamp(-tilt, tilt);
        self.commanded[1] = (self.commanded[1] + dt * sol.u[1]).clamp(-tilt, tilt);
        let command = PlantCommand {
            roll_rad: self.commanded[0],
            pitch_rad: self.commanded[1],
            thrust: (1.0 + sol.u[2]).clamp(s.plant.thrust_min, s.plant.thrust_max),
        };

        // 6. Diagnostics.
        let pose = CameraPose::from(vehicle);
        let mut targets = Vec::with_capacity(self.known.len());
        let mut ci = 0;
        for (id, k) in &self.known {
            let pos = k.estimate_pos_m;
            let (is_tracked, end_mean_m, end_spread_m) = if pos.is_some() {
                let p = &k.prediction;
                let r = (tracked[ci], Some(*p.mean_m.last().expect("K >= 1")), p.spread_m(kh - 1));
                ci += 1;
                r
            } else {
                (false, None, None)
            };
            targets.push(TargetStatus {
                id: *id,
                tracked: is_tracked,
                rejected: self.rejector.is_rejected(*id),
                predicted_in_view: pos.is_some_and(|p| s.camera.in_view(&pose, [p[0], p[1], 0.0])),
                pos_m: pos,
                end_mean_m,
                end_spread_m,
            });
        }
        let u_first = DVector::from_column_slice(&sol.u.as_slice()[..3]);
        self.last = Some((t_s, self.x0.clone(), u_first));
        self.plan = Some(sol.u.clone());
        TrackerOutput {
            t_s,
            command,
            status: sol.status,
            active_constraints: sol.active_constraints,
            iterations: sol.iterations,
            band,
            reference: first_ref,
            z_required_m,
            targets,
            events,
            wind_estimate_m_s: self.wind_m_s,
        }
    }
}

/// Format version of [`Tracker`]'s state bytes (the first byte). Raise it whenever a
/// field is added to, removed from or reordered in the state of the tracker or of a
/// part it owns (accumulator, rejector, MPC, …): bytes of another version are refused.
pub const TRACKER_STATE_VERSION: u8 = 2;

/// The tracker's state: [`TRACKER_STATE_VERSION`], the particle generator's position,
/// per known target (by id) its last-seen time and measurement window, the rejector,
/// the commanded angles, the previous plan (the MPC's warm start and fallback), the wind
/// estimate and the observer's last model state and control, and each band MPC's
/// solver state. Its size depends on the number of targets, their measurement rate ×
/// window and the horizon, never on the run's length. Settings, matrices and scratch
/// are not in it: restore into a tracker built with the same settings.
impl crate::state::SaveState for Tracker {
    fn save_state(&self, w: &mut crate::state::StateWriter) {
        w.u8(TRACKER_STATE_VERSION);
        w.rng(&self.rng);
        w.len(self.known.len());
        for (id, k) in &self.known {
            w.u32(*id);
            w.f64(k.last_seen_s);
            k.history.save_state(w);
        }
        self.rejector.save_state(w);
        w.f64s(&self.commanded);
        w.bool(self.plan.is_some());
        if let Some(p) = &self.plan {
            w.f64s(p.as_slice());
        }
        w.f64s(&self.wind_m_s);
        w.bool(self.last.is_some());
        if let Some((t, x, u)) = &self.last {
            w.f64(*t);
            w.f64s(x.as_slice());
            w.f64s(u.as_slice());
        }
        w.len(self.mpcs.len());
        for m in &self.mpcs {
            m.save_state(w);
        }
    }

    fn restore_state(
        &mut self,
        r: &mut crate::state::StateReader<'_>,
    ) -> Result<(), crate::state::StateError> {
        use crate::state::StateError;
        let version = r.u8("tracker state version")?;
        if version != TRACKER_STATE_VERSION {
            return Err(StateError::new(
                "tracker state version",
                format!("{version}, this build reads {TRACKER_STATE_VERSION}"),
            ));
        }
        // In place (a copy would rebuild every band's solver): on error the tracker
        // is valid but its state unspecified, see `SaveState`.
        let next = self;
        next.reset();
        r.rng("tracker rng", &mut next.rng)?;
        let n = r.len("tracker known targets", 20)?;
        for _ in 0..n {
            let id = r.u32("tracker known target id")?;
            let last_seen_s = r.finite("tracker known target last_seen_s")?;
            let mut history = TargetHistory::new(next.settings.accumulator);
            history.restore_state(r)?;
            let k = Known {
                history,
                last_seen_s,
                prediction: TargetPrediction::default(),
                estimate_pos_m: None,
            };
            if next.known.insert(id, k).is_some() {
                return Err(StateError::new("tracker known targets", format!("id {id} twice")));
            }
        }
        next.rejector.restore_state(r)?;
        r.finite_into("tracker commanded", &mut next.commanded)?;
        let control_len = 3 * next.settings.horizon_steps;
        next.plan = if r.bool("tracker plan")? {
            let mut p = DVector::zeros(control_len);
            r.finite_into("tracker plan", p.as_mut_slice())?;
            Some(p)
        } else {
            None
        };
        r.finite_into("tracker wind estimate", &mut next.wind_m_s)?;
        next.last = if r.bool("tracker last step")? {
            let t = r.finite("tracker last step time")?;
            let mut x = DVector::zeros(NX);
            let mut u = DVector::zeros(3);
            r.finite_into("tracker last step state", x.as_mut_slice())?;
            r.finite_into("tracker last step control", u.as_mut_slice())?;
            Some((t, x, u))
        } else {
            None
        };
        r.len_eq("tracker band MPCs", next.mpcs.len())?;
        for m in &mut next.mpcs {
            m.restore_state(r)?;
        }
        Ok(())
    }
}

impl Tracker {
    /// The state as bytes ([`crate::state::SaveState`]).
    #[must_use]
    pub fn state_bytes(&self) -> Vec<u8> {
        use crate::state::SaveState as _;
        let mut w = crate::state::StateWriter::new();
        self.save_state(&mut w);
        w.into_bytes()
    }

    /// Restores bytes of [`Tracker::state_bytes`] into this tracker (built with the
    /// same settings); unchanged on error.
    ///
    /// # Errors
    /// Malformed bytes, naming the field.
    pub fn restore_state_bytes(&mut self, bytes: &[u8]) -> Result<(), crate::state::StateError> {
        use crate::state::SaveState as _;
        let mut r = crate::state::StateReader::new(bytes);
        let mut next = self.clone();
        next.restore_state(&mut r)?;
        r.finish("tracker state")?;
        *self = next;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tracking::camera::CameraMount;
    use crate::tracking::mpc::FallbackReason;

    fn meas(id: u32, t_s: f64, x: f64, y: f64) -> Measurement {
        Measurement { id, t_s, pos_m: [x, y] }
    }

    #[test]
    fn the_fixed_camera_alone_buys_a_noise_margin() {
        let mut s = TrackerSettings::default();
        let b = s.reference.buffer_m;
        // Gimbaled, or exact measurements: the buffer as set.
        s.accumulator.meas_noise_m = 0.3;
        assert_eq!(s.effective_reference(), s.reference);
        s.camera.mount = CameraMount::Fixed { tilt_pitch_rad: 0.0, tilt_roll_rad: 0.0 };
        s.accumulator.meas_noise_m = 0.0;
        assert_eq!(s.effective_reference(), s.reference);
        // Fixed and noisy: buffer + gain · σ, nothing else changed.
        s.accumulator.meas_noise_m = 0.3;
        let r = s.effective_reference();
        assert!((r.buffer_m - (b + 6.0 * 0.3)).abs() < 1e-12, "{}", r.buffer_m);
        assert_eq!(ReferenceSettings { buffer_m: b, ..r }, s.reference);
        // The controller asks for the altitude of the larger buffer.
        let mut hi = Tracker::new(s.clone()).unwrap();
        s.fixed_noise_buffer_gain = 0.0;
        let mut lo = Tracker::new(s.clone()).unwrap();
        let v = PlantState::hover_at([0.0, 0.0, 20.0]);
        let (mut zh, mut zl) = (0.0, 0.0);
        for k in 0..10 {
            let t = f64::from(k) * 0.2;
            let m = [meas(1, t, -10.0, 0.0), meas(2, t, 10.0, 0.0)];
            zh = hi.step(t, &v, &m).z_required_m;
            zl = lo.step(t, &v, &m).z_required_m;
        }
        assert!(zh > zl + 1.0, "{zh} vs {zl}");
        s.fixed_noise_buffer_gain = -1.0;
        assert!(Tracker::new(s).err().unwrap().to_string().contains("fixed_noise_buffer_gain"));
    }

    #[test]
    fn validate_names_the_field() {
        let bad = |s: TrackerSettings| Tracker::new(s).err().map(|e| e.to_string()).unwrap();
        let d = TrackerSettings::default();
        assert!(bad(TrackerSettings { n_particles: 0, ..d.clone() }).contains("`n_particles`"));
        let mut s = d.clone();
        s.plant.thrust_min = 1.5;
        assert!(bad(s).contains("`thrust_min`"));
        let mut s = d.clone();
        s.reference.z_ceiling_m = 5.0;
        assert!(bad(s).contains("z_ceiling_m"));
        assert!(
            bad(TrackerSettings { wind_observer_gain: 2.0, ..d }).contains("wind_observer_gain")
        );
    }

    #[test]
    fn without_targets_it_holds_position() {
        let mut tr = Tracker::new(TrackerSettings::default()).unwrap();
        let v = PlantState::hover_at([3.0, -4.0, 30.0]);
        for k in 0..10 {
            let out = tr.step(0.2 * f64::from(k), &v, &[]);
            assert!(out.reference.is_none());
            assert!(out.targets.is_empty());
            assert_eq!(out.status, MpcStatus::Unconstrained);
            // Hover is the exact optimum of the hold reference (tolerance 1e-9).
            assert!(out.command.roll_rad.abs() < 1e-9 && out.command.pitch_rad.abs() < 1e-9);
            assert!((out.command.thrust - 1.0).abs() < 1e-9);
        }
    }

    #[test]
    fn non_finite_measurements_are_ignored() {
        let mut tr = Tracker::new(TrackerSettings::default()).unwrap();
        let v = PlantState::hover_at([0.0, 0.0, 20.0]);
        for k in 0..20 {
            let t = 0.2 * f64::from(k);
            let m = [
                meas(1, t, 1.0 + 0.3 * t, 2.0),
                meas(2, t, f64::NAN, 0.0),
                meas(3, f64::INFINITY, 0.0, 0.0),
            ];
            let out = tr.step(t, &v, &m);
            assert!(out.targets.iter().all(|s| s.id == 1), "{:?}", out.targets);
            assert!(out.command.roll_rad.is_finite() && out.command.thrust.is_finite());
        }
    }

    #[test]
    fn a_solver_failure_is_reported_and_flying_goes_on() {
        // Active set disabled and Clarabel limited to one iteration: a far reference
        // needs constraints, so the solve fails; the tracker reports a fallback and
        // sends a finite, saturated command.
        let mut s = TrackerSettings::default();
        s.mpc.active_set_enable = false;
        s.mpc.clarabel_max_iter = 1;
        let mut tr = Tracker::new(s).unwrap();
        let v = PlantState::hover_at([0.0, 0.0, 20.0]);
        let mut fallbacks = 0;
        for k in 0..15 {
            let t = 0.2 * f64::from(k);
            let out = tr.step(t, &v, &[meas(1, t, 200.0, 150.0), meas(2, t, 260.0, 150.0)]);
            if let MpcStatus::Fallback { reason } = out.status {
                assert_eq!(reason, FallbackReason::IterationLimit);
                fallbacks += 1;
            }
            let c = out.command;
            let tilt = std::f64::consts::FRAC_PI_6 + 1e-12;
            assert!(c.roll_rad.abs() <= tilt && c.pitch_rad.abs() <= tilt);
            assert!((0.3..=2.0).contains(&c.thrust));
        }
        assert!(fallbacks > 0);
    }

    #[test]
    fn reset_reproduces_the_run() {
        let mut tr = Tracker::new(TrackerSettings::default()).unwrap();
        let v = PlantState::hover_at([0.0, 0.0, 25.0]);
        let run = |tr: &mut Tracker| {
            (0..30)
                .map(|k| {
                    let t = 0.2 * f64::from(k);
                    tr.step(t, &v, &[meas(1, t, 0.5 * t, 0.0), meas(2, t, 10.0, 0.8 * t)])
                })
                .collect::<Vec<_>>()
        };
        let a = run(&mut tr);
        tr.reset();
        let b = run(&mut tr);
        assert_eq!(a, b);
        assert!(a.last().unwrap().targets.iter().all(|t| t.tracked));
    }

    #[test]
    fn a_clone_continues_bit_identically() {
        let mut tr = Tracker::new(TrackerSettings::default()).unwrap();
        let v = PlantState::hover_at([0.0, 0.0, 25.0]);
        let ms = |t: f64| [meas(1, t, 0.5 * t, 0.0), meas(2, t, 10.0, 0.8 * t)];
        for k in 0..12 {
            let t = 0.2 * f64::from(k);
            tr.step(t, &v, &ms(t));
        }
        let mut copy = tr.clone();
        for k in 12..30 {
            let t = 0.2 * f64::from(k);
            assert_eq!(tr.step(t, &v, &ms(t)), copy.step(t, &v, &ms(t)));
        }
    }

    /// A closed-loop-like feed: a vehicle drifting in wind, five targets of which one
    /// leaves (rejection), one is lost for a while (timeout), measurements at 5 Hz.
    fn feed(k: u32) -> (f64, PlantState, Vec<Measurement>) {
        let t = 0.2 * f64::from(k);
        let mut v = PlantState::hover_at([0.3 * t, -0.1 * t, 22.0 + (0.1 * t).sin()]);
        v.vel_m_s = [0.3 + 0.2 * (0.5 * t).cos(), -0.1, 0.0];
        let mut ms = vec![
            meas(1, t, 3.0 * (0.2 * t).cos(), 3.0 * (0.2 * t).sin()),
            meas(2, t, 8.0 + 0.4 * t, 2.0),
            meas(3, t, -6.0, 4.0 + 0.3 * t),
            meas(5, t, if t > 8.0 { 15.0 * (t - 8.0) } else { 1.0 }, -5.0),
        ];
        if !(10.0..14.0).contains(&t) {
            ms.push(meas(4, t, -2.0, -3.0 - 0.2 * t));
        }
        (t, v, ms)
    }

    fn settings_variants() -> Vec<TrackerSettings> {
        let d = TrackerSettings::default();
        let mut fixed = d.clone();
        fixed.camera.mount = CameraMount::Fixed { tilt_pitch_rad: 0.1, tilt_roll_rad: 0.0 };
        fixed.n_particles = 40;
        let mut clarabel = d.clone();
        clarabel.mpc.active_set_enable = false;
        clarabel.n_particles = 40;
        // The Kalman filter of the accumulator on (its state is in the FMU state too).
        let mut filtered = d.clone();
        filtered.accumulator.meas_noise_m = 0.3;
        filtered.n_particles = 40;
        vec![d, fixed, clarabel, filtered]
    }

    #[test]
    fn a_restored_tracker_continues_bit_identically() {
        for s in settings_variants() {
            let mut tr = Tracker::new(s.clone()).unwrap();
            let mut saved = Vec::new();
            let mut outs = Vec::new();
            for k in 0..120 {
                if k % 17 == 3 {
                    saved.push((k, tr.state_bytes()));
                }
                let (t, v, ms) = feed(k);
                outs.push(tr.step(t, &v, &ms));
            }
            assert!(outs.iter().any(|o| !o.events.is_empty()), "rejection is exercised");
            for (k0, bytes) in saved {
                // A fresh tracker, built from the settings only.
                let mut fresh = Tracker::new(s.clone()).unwrap();
                fresh.restore_state_bytes(&bytes).unwrap();
                assert_eq!(fresh.state_bytes(), bytes, "restore then save is the identity");
                for k in k0..120 {
                    let (t, v, ms) = feed(k);
                    assert_eq!(fresh.step(t, &v, &ms), outs[k as usize], "step {k} after {k0}");
                }
            }
        }
    }

    #[test]
    fn the_state_size_does_not_grow_with_the_run() {
        let mut tr = Tracker::new(TrackerSettings::default()).unwrap();
        let mut sizes = Vec::new();
        for k in 0..400 {
            let t = 0.2 * f64::from(k);
            let v = PlantState::hover_at([0.0, 0.0, 25.0]);
            tr.step(t, &v, &[meas(1, t, 0.5 * t, 0.0), meas(2, t, 10.0, 0.8 * t)]);
            sizes.push(tr.state_bytes().len());
        }
        // Two targets with full windows: the same size at 20 s and at 80 s.
        assert_eq!(sizes[99], sizes[399]);
    }

    #[test]
    fn malformed_state_bytes_are_refused_by_name_and_leave_the_tracker_alone() {
        let s = TrackerSettings { n_particles: 20, ..TrackerSettings::default() };
        let mut tr = Tracker::new(s.clone()).unwrap();
        for k in 0..30 {
            let (t, v, ms) = feed(k);
            tr.step(t, &v, &ms);
        }
        let bytes = tr.state_bytes();
        let mut other = Tracker::new(s.clone()).unwrap();
        let before = other.state_bytes();
        // Every truncation, and every byte flipped (some flips are valid states: the
        // envelope's checksum catches those in an FMU; none may panic).
        for n in 0..bytes.len() {
            let e = other.restore_state_bytes(&bytes[..n]).unwrap_err();
            assert!(!e.what.is_empty(), "{e}");
            assert_eq!(other.state_bytes(), before);
        }
        for i in 0..bytes.len() {
            let mut b = bytes.clone();
            b[i] ^= 0xA5;
            let mut t = Tracker::new(s.clone()).unwrap();
            if t.restore_state_bytes(&b).is_ok() {
                let (t_s, v, ms) = feed(30);
                assert!(t.step(t_s, &v, &ms).command.thrust.is_finite());
            }
        }
        let mut b = bytes.clone();
        b[0] = TRACKER_STATE_VERSION + 1;
        let e = other.restore_state_bytes(&b).unwrap_err().to_string();
        assert!(e.starts_with("tracker state version: "), "{e}");
        let mut b = bytes;
        b.push(0);
        assert!(other.restore_state_bytes(&b).unwrap_err().to_string().contains("trailing"));
        // Bytes of a tracker with a longer horizon do not fit these settings.
        let long = Tracker::new(TrackerSettings { horizon_steps: 30, ..s.clone() }).unwrap();
        let mut l = long;
        let (t, v, ms) = feed(0);
        l.step(t, &v, &ms);
        assert!(other.restore_state_bytes(&l.state_bytes()).is_err());
    }
}
