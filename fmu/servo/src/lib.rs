//! The `servo` FMU: the homography visual servo controller of
//! `uavtrack_models::servo::control` (`docs/servo.md` §2–6, Mehta & Dixon,
//! teach by showing) as a Co-Simulation FMU.
//!
//! Inputs (fixed slots i = 0 … 7, the first `n_points` used):
//! - `feature[i].u_px`, `.v_px`, `.in_front`, `.in_image`: the live image p(t) (wire
//!   from a `camera` FMU in servo mode, same names);
//! - `desired[i].u_px`, `.v_px`, `.du_px_s`, `.dv_px_s`: the desired image p_d(t) and its
//!   pixel rates dp_d/dt (wire from a `camera` FMU in teach mode: its `feature[i].*`);
//! - `reference[i].u_px`, `.v_px`: the reference image p* (the teach camera's
//!   `reference[i].*`). When p* changes the controller restarts (no continuity).
//!
//! Desired-signal rates: the controller needs dê_ωd/dt and dm̂_ed/dt. They are formed
//! here from the pixel rates by a directional central difference of the desired
//! signals (ê_ωd, m̂_ed as functions of the desired pixels, with Â_d and the selection
//! continuity of the previous step): (f(p_d + τ ṗ_d) − f(p_d − τ ṗ_d)) / 2τ with
//! τ = `rate_step_s`. With ṗ_d = 0 (regulation, or after the last taught frame) the
//! rates are exactly zero. This is a pixel-level wiring (any master can connect the
//! teach camera to it); `uavtrack_models::servo::sim::run` instead differences ê_ωd and
//! m̂_ed over neighbouring frames, so the two agree exactly for regulation and to
//! O(Δt²) while tracking a moving trajectory.
//!
//! Timing: each `doStep(t, h)` runs the controller once with the inputs at t; the
//! outputs read after it are the command for [t, t + h) (hold it on the camera). Before
//! the first `doStep` the command is zero and `status` is −1.
//!
//! `status` (Int32): −1 not run yet; 0 ok; 1 live feature behind the camera
//! (`status_index`); 2 live feature outside the image (`status_index`, only with
//! `require_in_image`); 3 live homography failed (`homography_status`); 4 desired
//! homography failed (`homography_status`); 5 L̂_ω singular; 6 L̂_v singular (Ẑ_1 ≤ 0);
//! 7 non-finite rate or result; 8 feature counts differ (internal); 9 the desired-rate
//! difference failed (a perturbed desired homography failed). Every status but 0 comes
//! with a zero command, never NaN.
//!
//! `homography_status`: 0 none; 1 too few points; 2 count mismatch; 3 degenerate
//! (collinear or coincident points); 4 non-finite; 5 inconsistent depth signs; 6 no
//! positive-depth solution.
//!
//! Diagnostics of the live (Ĥ_n) and desired (Ĥ_d) homographies, computed from the same
//! inputs: `*_h_condition` = σ₁/σ₃ of Ĥ (0 if it could not be estimated),
//! `*_solutions` (decompositions: 4 in general, 1 for a pure rotation) and
//! `*_valid_solutions` (those passing the positive-depth test).
//!
//! State save/restore: get/set clones the model. Serialization writes a format version
//! ([`FMU_STATE_VERSION`]), the parameters, the inputs, the outputs and, once the
//! controller runs, its reference image and the selection continuity of its three view
//! trackers (`uavtrack_models::state`); deserializing builds the controller for that
//! reference and restores the continuity into it, bit for bit. Its size does not depend
//! on the run's length.

use nalgebra::{SVD, Vector3};
use uavtrack_fmu_export::{
    ByteReader, DefaultExperiment, Field, FmuModel, InstantiateContext, Logger, ModelError,
    ModelInfo, STANDARD_LOG_CATEGORIES, StepOutcome, Variable, export_fmu, field, fields,
};
use uavtrack_models::servo::camera::{Feature, Intrinsics};
use uavtrack_models::servo::control::{
    DesiredRates, ServoController, ServoOutput, ServoSettings, ServoStatus, View, ViewTracker,
};
use uavtrack_models::servo::homography::{HomographyStatus, decompose, euclidean_homography};
use uavtrack_models::state::{SaveState as _, StateReader, StateWriter};

mod vars;
use vars::FIELDS;

/// Number of feature slots.
pub const N_SLOTS: usize = 8;

/// The desired image of one slot: p_d and its rate.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Desired {
    u_px: f64,
    v_px: f64,
    du_px_s: f64,
    dv_px_s: f64,
}

/// The inputs at one controller run.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Inputs {
    /// u, v per slot.
    live: [[f64; 2]; N_SLOTS],
    in_front: [bool; N_SLOTS],
    in_image: [bool; N_SLOTS],
    /// u, v, du, dv per slot.
    desired: [Desired; N_SLOTS],
    reference: [[f64; 2]; N_SLOTS],
}

impl Default for Inputs {
    fn default() -> Self {
        Self {
            live: [[0.0; 2]; N_SLOTS],
            in_front: [true; N_SLOTS],
            in_image: [true; N_SLOTS],
            desired: [Desired::default(); N_SLOTS],
            reference: [[0.0; 2]; N_SLOTS],
        }
    }
}

impl Inputs {
    fn write(&self, b: &mut Vec<u8>) {
        self.live.iter().flatten().for_each(|v| b.extend(v.to_le_bytes()));
        b.extend(self.in_front.iter().map(|&x| u8::from(x)));
        b.extend(self.in_image.iter().map(|&x| u8::from(x)));
        for d in &self.desired {
            for v in [d.u_px, d.v_px, d.du_px_s, d.dv_px_s] {
                b.extend(v.to_le_bytes());
            }
        }
        self.reference.iter().flatten().for_each(|v| b.extend(v.to_le_bytes()));
    }

    fn read(r: &mut ByteReader<'_>) -> Result<Self, String> {
        let mut x = Self::default();
        for v in x.live.iter_mut().flatten() {
            *v = r.f64()?;
        }
        for v in &mut x.in_front {
            *v = r.u8()? != 0;
        }
        for v in &mut x.in_image {
            *v = r.u8()? != 0;
        }
        for d in &mut x.desired {
            for v in [&mut d.u_px, &mut d.v_px, &mut d.du_px_s, &mut d.dv_px_s] {
                *v = r.f64()?;
            }
        }
        for v in x.reference.iter_mut().flatten() {
            *v = r.f64()?;
        }
        Ok(x)
    }
}

/// The outputs of the last controller run.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Outputs {
    v_c_m_s: [f64; 3],
    w_c_rad_s: [f64; 3],
    e_v: [f64; 3],
    e_wn_rad: [f64; 3],
    e_v_norm: f64,
    e_wn_norm_rad: f64,
    z1_hat_m: f64,
    de_wd_rad_s: [f64; 3],
    dm_ed_1_s: [f64; 3],
    live_h_condition: f64,
    desired_h_condition: f64,
    status: i32,
    status_index: i32,
    homography_status: i32,
    live_solutions: i32,
    live_valid_solutions: i32,
    desired_solutions: i32,
    desired_valid_solutions: i32,
    live_pure_rotation: bool,
}

impl Default for Outputs {
    fn default() -> Self {
        Self {
            v_c_m_s: [0.0; 3],
            w_c_rad_s: [0.0; 3],
            e_v: [0.0; 3],
            e_wn_rad: [0.0; 3],
            e_v_norm: 0.0,
            e_wn_norm_rad: 0.0,
            z1_hat_m: 0.0,
            de_wd_rad_s: [0.0; 3],
            dm_ed_1_s: [0.0; 3],
            live_h_condition: 0.0,
            desired_h_condition: 0.0,
            status: -1,
            status_index: -1,
            homography_status: 0,
            live_solutions: 0,
            live_valid_solutions: 0,
            desired_solutions: 0,
            desired_valid_solutions: 0,
            live_pure_rotation: false,
        }
    }
}

impl Outputs {
    /// Sets (status, status_index, homography_status).
    fn set_status(&mut self, [s, i, h]: [i32; 3]) {
        (self.status, self.status_index, self.homography_status) = (s, i, h);
    }
}

/// The running controller.
#[derive(Debug, Clone)]
struct Running {
    controller: ServoController,
    /// Follows the desired image for the directional rate difference (own continuity).
    rates: ViewTracker,
    reference: Vec<[f64; 2]>,
}

/// The servo controller model behind the FMU.
#[derive(Debug, Clone)]
pub struct ServoFmu {
    /// The parameters, bound field by field in `FIELDS`.
    p: ServoSettings,
    /// Time step tau of the directional difference of the desired rates.
    rate_step_s: f64,
    n_points: i32,
    inputs: Inputs,
    /// The settings in use, from the end of initialization.
    settings: Option<ServoSettings>,
    running: Option<Running>,
    out: Outputs,
}

/// Format version of the servo FMU's model bytes in a serialized FMU state (the first
/// byte). Version 1 was the inputs of every controller run, replayed on restore; 2 is
/// the state itself. Raise it when the layout changes.
pub const FMU_STATE_VERSION: u8 = 2;

fn homography_code(s: HomographyStatus) -> i32 {
    match s {
        HomographyStatus::TooFewPoints { .. } => 1,
        HomographyStatus::CountMismatch => 2,
        HomographyStatus::Degenerate => 3,
        HomographyStatus::NonFinite => 4,
        HomographyStatus::InconsistentDepth => 5,
        HomographyStatus::NoPositiveDepthSolution => 6,
    }
}

/// (status, status_index, homography_status) of a controller status.
fn status_codes(s: ServoStatus) -> [i32; 3] {
    match s {
        ServoStatus::Ok => [0, -1, 0],
        ServoStatus::FeatureBehindCamera { index } => [1, index as i32, 0],
        ServoStatus::FeatureOutOfImage { index } => [2, index as i32, 0],
        ServoStatus::Homography { view: View::Live, status } => [3, -1, homography_code(status)],
        ServoStatus::Homography { view: View::Desired, status } => [4, -1, homography_code(status)],
        ServoStatus::SingularLw => [5, -1, 0],
        ServoStatus::SingularLv => [6, -1, 0],
        ServoStatus::NonFinite => [7, -1, 0],
        ServoStatus::FeatureCountMismatch => [8, -1, 0],
    }
}

/// (σ₁/σ₃, solutions, valid solutions) of the homography `from` → `to` seen with `k`.
fn homography_diagnostics(
    from: &[[f64; 2]],
    to: &[[f64; 2]],
    k: &Intrinsics,
    s: &ServoSettings,
) -> (f64, i32, i32) {
    let Ok(eh) = euclidean_homography(from, to, k, &s.tolerances) else { return (0.0, 0, 0) };
    let sv = SVD::new(eh.h, false, false).singular_values;
    let (hi, lo) = (sv.max(), sv.min());
    let cond = if lo > 0.0 && (hi / lo).is_finite() { hi / lo } else { 0.0 };
    let n = Vector3::from(s.normal_ref).normalize();
    let cands = decompose(&eh.h, &n, &s.tolerances);
    let valid = cands
        .iter()
        .filter(|c| c.pure_rotation || eh.m_from.iter().all(|m| c.normal.dot(m) > 0.0))
        .count();
    (cond, cands.len() as i32, valid as i32)
}

impl ServoFmu {
    /// The model with every parameter and input at its default.
    fn fresh() -> Self {
        Self {
            p: ServoSettings::default(),
            rate_step_s: 1e-3,
            n_points: 4,
            inputs: Inputs::default(),
            settings: None,
            running: None,
            out: Outputs::default(),
        }
    }

    fn settings_from_params(&self) -> Result<ServoSettings, String> {
        let s = self.p;
        if Vector3::from(s.normal_ref).norm() < 1e-6 {
            let [x, y, z] = s.normal_ref;
            return Err(format!(
                "normal_x, normal_y, normal_z = ({x}, {y}, {z}): the normal must not be zero"
            ));
        }
        s.validate().map_err(|e| e.to_string())?;
        Ok(s)
    }

    /// Runs the controller once on the current inputs.
    fn run_controller(&mut self) -> Result<(), String> {
        let s = self.settings.ok_or("controller run before initialization")?;
        let n = self.n_points as usize;
        let inp = self.inputs;
        let reference: Vec<[f64; 2]> = inp.reference[..n].to_vec();
        if self.running.as_ref().is_none_or(|r| r.reference != reference) {
            self.running = Some(Running {
                controller: ServoController::new(s, reference.clone())
                    .map_err(|e| e.to_string())?,
                rates: ViewTracker::new(s.a_d_hat, reference.clone()),
                reference,
            });
        }
        let run = self.running.as_mut().expect("just built");
        let live: Vec<Feature> = (0..n)
            .map(|i| Feature {
                pixel_px: inp.in_front[i].then_some(inp.live[i]),
                in_image: inp.in_image[i],
            })
            .collect();
        let desired: Vec<[f64; 2]> = inp.desired[..n].iter().map(|d| [d.u_px, d.v_px]).collect();
        let moving = inp.desired[..n].iter().any(|d| d.du_px_s != 0.0 || d.dv_px_s != 0.0);
        // The rate tracker follows p_d for its continuity; its clones evaluate the
        // desired signals at p_d ± τ ṗ_d.
        let here = run.rates.update(&desired, &s);
        if here.is_err() {
            run.rates.reset();
        }
        let mut rates = DesiredRates::default();
        let mut rate_failure = None;
        if moving && here.is_ok() {
            let tau = self.rate_step_s;
            let shifted = |sign: f64| -> Vec<[f64; 2]> {
                inp.desired[..n]
                    .iter()
                    .map(|d| [d.u_px + sign * tau * d.du_px_s, d.v_px + sign * tau * d.dv_px_s])
                    .collect()
            };
            let plus = run.rates.clone().update(&shifted(1.0), &s);
            let minus = run.rates.clone().update(&shifted(-1.0), &s);
            match (plus, minus) {
                (Ok(p), Ok(m)) => {
                    rates = DesiredRates {
                        de_wd_dt: (p.e_w - m.e_w) / (2.0 * tau),
                        dm_ed_dt: (p.m_e - m.m_e) / (2.0 * tau),
                    };
                }
                (Err(e), _) | (_, Err(e)) => rate_failure = Some(e),
            }
        }
        let out = match rate_failure {
            Some(e) => {
                let mut o = Outputs::default();
                o.set_status([9, -1, homography_code(e)]);
                o
            }
            None => {
                let o = run.controller.step(0.0, &live, &desired, &rates);
                Self::outputs_of(&o, &rates)
            }
        };
        self.out = out;
        // Diagnostics of both homographies from the same inputs.
        if live.iter().all(|f| f.pixel_px.is_some()) {
            let px: Vec<[f64; 2]> = live.iter().filter_map(|f| f.pixel_px).collect();
            let (c, a, b) = homography_diagnostics(&px, &reference_of(&inp, n), &s.a_hat, &s);
            self.out.live_h_condition = c;
            self.out.live_solutions = a;
            self.out.live_valid_solutions = b;
        }
        let (c, a, b) = homography_diagnostics(&desired, &reference_of(&inp, n), &s.a_d_hat, &s);
        self.out.desired_h_condition = c;
        self.out.desired_solutions = a;
        self.out.desired_valid_solutions = b;
        Ok(())
    }

    fn outputs_of(o: &ServoOutput, rates: &DesiredRates) -> Outputs {
        let d = &o.diagnostics;
        let v = |x: &Vector3<f64>| [x.x, x.y, x.z];
        let mut out = Outputs {
            v_c_m_s: v(&o.v_c_mps),
            w_c_rad_s: v(&o.w_c_radps),
            e_v: v(&d.e_v),
            e_wn_rad: v(&d.e_wn),
            e_v_norm: d.e_v.norm(),
            e_wn_norm_rad: d.e_wn.norm(),
            z1_hat_m: d.z1_hat_m,
            de_wd_rad_s: v(&rates.de_wd_dt),
            dm_ed_1_s: v(&rates.dm_ed_dt),
            live_pure_rotation: d.live_pure_rotation,
            ..Outputs::default()
        };
        out.set_status(status_codes(o.status));
        out
    }
}

fn reference_of(inp: &Inputs, n: usize) -> Vec<[f64; 2]> {
    inp.reference[..n].to_vec()
}

impl FmuModel for ServoFmu {
    const INFO: ModelInfo = ModelInfo {
        model_name: "servo",
        model_identifier: "servo",
        instantiation_token: "{9a61f3c8-5e27-4b9d-8f40-2c7d1e6b3a95}",
        description: "Camera-independent homography visual servo (Mehta & Dixon, teach by \
                      showing): 6-DOF velocity commands from live, desired and reference pixels",
        generation_tool: concat!("uavtrack ", env!("CARGO_PKG_VERSION")),
        default_experiment: DefaultExperiment {
            start_time_s: 0.0,
            stop_time_s: 15.0,
            step_size_s: 0.01,
        },
        can_handle_variable_step: true,
        supports_model_exchange: false,
        log_categories: STANDARD_LOG_CATEGORIES,
    };

    const FIELDS: &'static [Field<Self>] = FIELDS;

    fn start_values() -> Option<Self> {
        Some(Self::fresh())
    }

    fn new(_ctx: &InstantiateContext) -> Result<Self, ModelError> {
        Ok(Self::fresh())
    }

    fn exit_initialization(&mut self, _log: &mut Logger) -> Result<(), ModelError> {
        self.settings = Some(self.settings_from_params()?);
        self.running = None;
        self.out = Outputs::default();
        Ok(())
    }

    fn do_step(
        &mut self,
        _t_s: f64,
        _h_s: f64,
        _log: &mut Logger,
    ) -> Result<StepOutcome, ModelError> {
        self.run_controller()?;
        Ok(StepOutcome::Continue)
    }

    fn serialize(&self) -> Vec<u8> {
        let mut b = vec![FMU_STATE_VERSION];
        fields::write_parameters(FIELDS, self, &mut b);
        b.push(u8::from(self.settings.is_some()));
        self.inputs.write(&mut b);
        self.out.write(&mut b);
        let mut w = StateWriter::new();
        w.bool(self.running.is_some());
        if let Some(run) = &self.running {
            w.len(run.reference.len());
            run.reference.iter().for_each(|p| w.f64s(p));
            run.controller.save_state(&mut w);
            run.rates.save_state(&mut w);
        }
        let state = w.into_bytes();
        b.extend((state.len() as u64).to_le_bytes());
        b.extend(state);
        b
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = ByteReader::new(bytes, "servo state");
        let version = r.u8()?;
        if version != FMU_STATE_VERSION {
            return Err(format!(
                "servo state: format version {version}, this FMU reads {FMU_STATE_VERSION} \
                 (a state of another build)"
            )
            .into());
        }
        let mut next = Self::fresh();
        fields::read_parameters(FIELDS, &mut next, &mut r)
            .map_err(|e| format!("servo state: {e}"))?;
        let initialized = r.u8()? != 0;
        next.inputs = Inputs::read(&mut r)?;
        next.out = Outputs::read(&mut r)?;
        let len = usize::try_from(r.u64()?).map_err(|_| "servo state: truncated")?;
        let state = r.take(len)?;
        r.finish()?;
        let mut sr = StateReader::new(state);
        let running = sr.bool("servo running").map_err(|e| format!("servo state: {e}"))?;
        if initialized {
            let s = next.settings_from_params()?;
            next.settings = Some(s);
            if running {
                next.running = Some(
                    Self::restore_running(s, &mut sr).map_err(|e| format!("servo state: {e}"))?,
                );
            }
        } else if running {
            return Err("servo state: a controller run before initialization".into());
        }
        sr.finish("servo state").map_err(|e| e.to_string())?;
        *self = next;
        Ok(())
    }
}

impl ServoFmu {
    /// The running controller of a state: built for its reference image, with the
    /// selection continuity restored.
    fn restore_running(s: ServoSettings, r: &mut StateReader<'_>) -> Result<Running, String> {
        let n = r.len("servo reference", 16).map_err(|e| e.to_string())?;
        let mut reference = vec![[0.0; 2]; n];
        for p in &mut reference {
            r.finite_into("servo reference", p).map_err(|e| e.to_string())?;
        }
        let mut controller =
            ServoController::new(s, reference.clone()).map_err(|e| e.to_string())?;
        controller.restore_state(r).map_err(|e| e.to_string())?;
        let mut rates = ViewTracker::new(s.a_d_hat, reference.clone());
        rates.restore_state(r).map_err(|e| e.to_string())?;
        Ok(Running { controller, rates, reference })
    }
}

impl Outputs {
    /// The Float64 outputs in declaration order, then the Int32, then the flag.
    fn write(&self, b: &mut Vec<u8>) {
        let mid = [self.e_v_norm, self.e_wn_norm_rad, self.z1_hat_m];
        let cond = [self.live_h_condition, self.desired_h_condition];
        let f = self
            .v_c_m_s
            .iter()
            .chain(&self.w_c_rad_s)
            .chain(&self.e_v)
            .chain(&self.e_wn_rad)
            .chain(&mid)
            .chain(&self.de_wd_rad_s)
            .chain(&self.dm_ed_1_s)
            .chain(&cond);
        f.for_each(|v| b.extend(v.to_le_bytes()));
        let i = [
            self.status,
            self.status_index,
            self.homography_status,
            self.live_solutions,
            self.live_valid_solutions,
            self.desired_solutions,
            self.desired_valid_solutions,
        ];
        i.iter().for_each(|v| b.extend(v.to_le_bytes()));
        b.push(u8::from(self.live_pure_rotation));
    }

    fn read(r: &mut ByteReader<'_>) -> Result<Self, String> {
        let mut o = Self::default();
        for v in o
            .v_c_m_s
            .iter_mut()
            .chain(&mut o.w_c_rad_s)
            .chain(&mut o.e_v)
            .chain(&mut o.e_wn_rad)
            .chain([&mut o.e_v_norm, &mut o.e_wn_norm_rad, &mut o.z1_hat_m])
            .chain(&mut o.de_wd_rad_s)
            .chain(&mut o.dm_ed_1_s)
            .chain([&mut o.live_h_condition, &mut o.desired_h_condition])
        {
            *v = r.f64()?;
        }
        for v in [
            &mut o.status,
            &mut o.status_index,
            &mut o.homography_status,
            &mut o.live_solutions,
            &mut o.live_valid_solutions,
            &mut o.desired_solutions,
            &mut o.desired_valid_solutions,
        ] {
            *v = r.i32()?;
        }
        o.live_pure_rotation = r.u8()? != 0;
        Ok(o)
    }
}

export_fmu!(ServoFmu);

#[cfg(test)]
mod tests;

uavtrack_fmu_export::model_description_drift_test!(ServoFmu);
