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
//! State save/restore: get/set clones the model. Serialization writes the parameters
//! and the inputs of every controller run; deserializing replays them, which by
//! determinism restores the selection continuity bit for bit.

use std::borrow::Cow;

use nalgebra::{SVD, Vector3};
use uavtrack_fmu_export::{
    ByteReader, DefaultExperiment, FmuModel, InstantiateContext, Logger, ModelInfo,
    STANDARD_LOG_CATEGORIES, StepOutcome, ValueRef, Variable, export_fmu,
};
use uavtrack_models::servo::camera::{Feature, Intrinsics};
use uavtrack_models::servo::control::{
    DesiredRates, ServoController, ServoOutput, ServoSettings, ServoStatus, View, ViewTracker,
};
use uavtrack_models::servo::homography::{HomographyStatus, decompose, euclidean_homography};

/// Number of feature slots.
pub const N_SLOTS: usize = 8;

/// Value references.
pub mod vr {
    #![allow(missing_docs)]
    use super::ValueRef;
    /// Float64 parameters 1.. in the order of `F64_PARAMS`.
    pub const F64_PARAM0: ValueRef = 1;
    pub const N_POINTS: ValueRef = 30;
    pub const REQUIRE_IN_IMAGE: ValueRef = 31;
    /// Live features: u, v (Float64), in_front, in_image (Boolean) at 100 + 4 i.
    pub const FEATURE0: ValueRef = 100;
    /// Desired: u, v, du, dv at 140 + 4 i.
    pub const DESIRED0: ValueRef = 140;
    /// Reference p*: u, v at 180 + 2 i.
    pub const REFERENCE0: ValueRef = 180;
    /// Float64 outputs 300.. in the order of `F64_OUT`.
    pub const OUT0: ValueRef = 300;
    /// Int32 outputs 330.. in the order of `I32_OUT`.
    pub const STATUS: ValueRef = 330;
    pub const LIVE_PURE_ROTATION: ValueRef = 340;
}

/// Float64 parameters: (name, unit, min, max, description); value references 1.. in order.
const F64_PARAMS: &[(&str, &str, f64, f64, &str)] = &[
    ("k_v", "1/s", 1e-6, 1e3, "Translation gain k_v"),
    ("k_w", "1/s", 1e-6, 1e3, "Rotation gain k_w"),
    ("z1_star_hat_m", "m", 1e-6, 1e6, "Constant estimate of the reference depth of point 0"),
    ("a_hat_fx_px", "px", 1e-3, 1e7, "Live camera guess A^: focal length x"),
    ("a_hat_fy_px", "px", 1e-3, 1e7, "Live camera guess A^: focal length y"),
    ("a_hat_skew_px", "px", -1e6, 1e6, "Live camera guess A^: skew"),
    ("a_hat_cx_px", "px", -1e6, 1e6, "Live camera guess A^: principal point x"),
    ("a_hat_cy_px", "px", -1e6, 1e6, "Live camera guess A^: principal point y"),
    ("a_d_hat_fx_px", "px", 1e-3, 1e7, "Teaching camera guess A^_d: focal length x"),
    ("a_d_hat_fy_px", "px", 1e-3, 1e7, "Teaching camera guess A^_d: focal length y"),
    ("a_d_hat_skew_px", "px", -1e6, 1e6, "Teaching camera guess A^_d: skew"),
    ("a_d_hat_cx_px", "px", -1e6, 1e6, "Teaching camera guess A^_d: principal point x"),
    ("a_d_hat_cy_px", "px", -1e6, 1e6, "Teaching camera guess A^_d: principal point y"),
    ("normal_x", "1", -1.0, 1.0, "Approximate plane normal in F* (estimated coordinates) x"),
    ("normal_y", "1", -1.0, 1.0, "Approximate plane normal in F* (estimated coordinates) y"),
    ("normal_z", "1", -1.0, 1.0, "Approximate plane normal in F* (estimated coordinates) z"),
    ("rate_step_s", "s", 1e-6, 1.0, "Time step tau of the directional difference of the rates"),
];

/// Float64 outputs (name, unit, description), value references 300.. in order.
const F64_OUT: &[(&str, &str, &str)] = &[
    ("v_c_x_m_s", "m/s", "Linear velocity command, camera frame x"),
    ("v_c_y_m_s", "m/s", "Linear velocity command, camera frame y"),
    ("v_c_z_m_s", "m/s", "Linear velocity command, camera frame z (optical axis)"),
    ("w_c_x_rad_s", "rad/s", "Angular velocity command, camera frame x"),
    ("w_c_y_rad_s", "rad/s", "Angular velocity command, camera frame y"),
    ("w_c_z_rad_s", "rad/s", "Angular velocity command, camera frame z"),
    ("e_v_x", "1", "Translation error e_v = m_e - m_ed, x (normalized coordinate)"),
    ("e_v_y", "1", "Translation error e_v, y (normalized coordinate)"),
    ("e_v_z", "1", "Translation error e_v, z (log depth ratio)"),
    ("e_wn_x_rad", "rad", "Rotation tracking error e_wn = e_w - e_wd, x"),
    ("e_wn_y_rad", "rad", "Rotation tracking error e_wn, y"),
    ("e_wn_z_rad", "rad", "Rotation tracking error e_wn, z"),
    ("e_v_norm", "1", "Norm of e_v"),
    ("e_wn_norm_rad", "rad", "Norm of e_wn"),
    ("z1_hat_m", "m", "Depth estimate of point 0: alpha_1 * z1_star_hat_m"),
    ("de_wd_x_rad_s", "rad/s", "Desired rotation-error rate used, x"),
    ("de_wd_y_rad_s", "rad/s", "Desired rotation-error rate used, y"),
    ("de_wd_z_rad_s", "rad/s", "Desired rotation-error rate used, z"),
    ("dm_ed_x_1_s", "1/s", "Desired extended-coordinate rate used, x"),
    ("dm_ed_y_1_s", "1/s", "Desired extended-coordinate rate used, y"),
    ("dm_ed_z_1_s", "1/s", "Desired extended-coordinate rate used, z"),
    ("live_h_condition", "1", "sigma_1 / sigma_3 of the live homography (0: not estimated)"),
    ("desired_h_condition", "1", "sigma_1 / sigma_3 of the desired homography (0: not estimated)"),
];

/// Int32 outputs (name, description), value references 330.. in order.
const I32_OUT: &[(&str, &str)] = &[
    (
        "status",
        "-1 not run; 0 ok; 1 behind camera; 2 out of image; 3 live H; 4 desired H; \
         5 L_w singular; 6 L_v singular; 7 non-finite; 8 count mismatch; 9 rate difference",
    ),
    ("status_index", "Feature index for status 1 and 2, else -1"),
    (
        "homography_status",
        "For status 3, 4, 9: 1 too few points, 2 count mismatch, 3 degenerate, 4 non-finite, \
         5 inconsistent depth, 6 no positive-depth solution; else 0",
    ),
    ("live_solutions", "Decompositions of the live homography (4 general, 1 pure rotation)"),
    ("live_valid_solutions", "Live decompositions passing the positive-depth test"),
    ("desired_solutions", "Decompositions of the desired homography"),
    ("desired_valid_solutions", "Desired decompositions passing the positive-depth test"),
];

fn default_params() -> Vec<f64> {
    let s = ServoSettings::default();
    let k = |a: Intrinsics| [a.fx_px, a.fy_px, a.skew_px, a.cx_px, a.cy_px];
    let mut f = vec![s.k_v_per_s, s.k_w_per_s, s.z1_star_hat_m];
    f.extend(k(s.a_hat));
    f.extend(k(s.a_d_hat));
    f.extend(s.normal_ref);
    f.push(1e-3);
    debug_assert_eq!(f.len(), F64_PARAMS.len());
    f
}

/// The variable table, built for each instance (see `FmuModel::variables`).
fn table() -> Vec<Variable> {
    let d = default_params();
    let mut v = vec![Variable::time(0)];
    for (i, (name, unit, lo, hi, desc)) in F64_PARAMS.iter().enumerate() {
        v.push(
            Variable::float64(vr::F64_PARAM0 + i as u32, name)
                .parameter()
                .start_f64(d[i])
                .range(*lo, *hi)
                .unit(unit)
                .description(desc),
        );
    }
    v.push(
        Variable::int32(vr::N_POINTS, "n_points")
            .parameter()
            .start_i32(4)
            .range(4.0, N_SLOTS as f64)
            .description("Number of feature points used (slots 0 .. n_points-1)"),
    );
    v.push(
        Variable::boolean(vr::REQUIRE_IN_IMAGE, "require_in_image")
            .parameter()
            .start_bool(true)
            .description("Refuse live features flagged outside the image (status 2)"),
    );
    for i in 0..N_SLOTS {
        let r = vr::FEATURE0 + 4 * i as u32;
        for (k, n) in ["u_px", "v_px"].iter().enumerate() {
            v.push(
                Variable::float64(r + k as u32, n)
                    .in_array("feature", i)
                    .input()
                    .start_f64(0.0)
                    .range(-1e7, 1e7)
                    .unit("px")
                    .description("Live image p(t): pixel of the point"),
            );
        }
        v.push(
            Variable::boolean(r + 2, "in_front")
                .in_array("feature", i)
                .input()
                .start_bool(true)
                .description("The live point is in front of the camera"),
        );
        v.push(
            Variable::boolean(r + 3, "in_image")
                .in_array("feature", i)
                .input()
                .start_bool(true)
                .description("The live point is inside the image"),
        );
        let r = vr::DESIRED0 + 4 * i as u32;
        for (k, (n, unit, desc)) in [
            ("u_px", "px", "Desired image p_d(t): pixel u"),
            ("v_px", "px", "Desired image p_d(t): pixel v"),
            ("du_px_s", "px/s", "Desired pixel rate dp_d/dt: u"),
            ("dv_px_s", "px/s", "Desired pixel rate dp_d/dt: v"),
        ]
        .iter()
        .enumerate()
        {
            v.push(
                Variable::float64(r + k as u32, n)
                    .in_array("desired", i)
                    .input()
                    .start_f64(0.0)
                    .range(-1e7, 1e7)
                    .unit(unit)
                    .description(desc),
            );
        }
        for (k, n) in ["u_px", "v_px"].iter().enumerate() {
            v.push(
                Variable::float64(vr::REFERENCE0 + 2 * i as u32 + k as u32, n)
                    .in_array("reference", i)
                    .input()
                    .start_f64(0.0)
                    .range(-1e7, 1e7)
                    .unit("px")
                    .description("Reference image p* (last taught frame)"),
            );
        }
    }
    for (i, (name, unit, desc)) in F64_OUT.iter().enumerate() {
        v.push(
            Variable::float64(vr::OUT0 + i as u32, name)
                .output()
                .unit(unit)
                .description(desc)
                .discrete(),
        );
    }
    for (i, (name, desc)) in I32_OUT.iter().enumerate() {
        v.push(Variable::int32(vr::STATUS + i as u32, name).output().description(desc));
    }
    v.push(
        Variable::boolean(vr::LIVE_PURE_ROTATION, "live_pure_rotation")
            .output()
            .description("The live decomposition was treated as a pure rotation"),
    );
    v
}

/// The inputs at one controller run.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Inputs {
    /// u, v per slot.
    live: [[f64; 2]; N_SLOTS],
    in_front: [bool; N_SLOTS],
    in_image: [bool; N_SLOTS],
    /// u, v, du, dv per slot.
    desired: [[f64; 4]; N_SLOTS],
    reference: [[f64; 2]; N_SLOTS],
}

impl Default for Inputs {
    fn default() -> Self {
        Self {
            live: [[0.0; 2]; N_SLOTS],
            in_front: [true; N_SLOTS],
            in_image: [true; N_SLOTS],
            desired: [[0.0; 4]; N_SLOTS],
            reference: [[0.0; 2]; N_SLOTS],
        }
    }
}

impl Inputs {
    fn write(&self, b: &mut Vec<u8>) {
        self.live.iter().flatten().for_each(|v| b.extend(v.to_le_bytes()));
        b.extend(self.in_front.iter().map(|&x| u8::from(x)));
        b.extend(self.in_image.iter().map(|&x| u8::from(x)));
        self.desired.iter().flatten().for_each(|v| b.extend(v.to_le_bytes()));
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
        for v in x.desired.iter_mut().flatten() {
            *v = r.f64()?;
        }
        for v in x.reference.iter_mut().flatten() {
            *v = r.f64()?;
        }
        Ok(x)
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct Outputs {
    f64: [f64; 23],
    i32: [i32; 7],
    live_pure_rotation: bool,
}

impl Default for Outputs {
    fn default() -> Self {
        let mut i32 = [0; 7];
        i32[0] = -1;
        i32[1] = -1;
        Self { f64: [0.0; 23], i32, live_pure_rotation: false }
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
    f64: Vec<f64>,
    n_points: i32,
    require_in_image: bool,
    inputs: Inputs,
    settings: Option<ServoSettings>,
    running: Option<Running>,
    out: Outputs,
    /// Inputs of every controller run, for serialization.
    journal: Vec<Inputs>,
}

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
    fn settings_from_params(&self) -> Result<ServoSettings, String> {
        let f = &self.f64;
        let k = |i: usize| Intrinsics {
            fx_px: f[i],
            fy_px: f[i + 1],
            skew_px: f[i + 2],
            cx_px: f[i + 3],
            cy_px: f[i + 4],
        };
        let s = ServoSettings {
            k_v_per_s: f[0],
            k_w_per_s: f[1],
            z1_star_hat_m: f[2],
            a_hat: k(3),
            a_d_hat: k(8),
            normal_ref: [f[13], f[14], f[15]],
            require_in_image: self.require_in_image,
            ..ServoSettings::default()
        };
        if Vector3::from(s.normal_ref).norm() < 1e-6 {
            return Err(format!(
                "normal_x, normal_y, normal_z = ({}, {}, {}): the normal must not be zero",
                f[13], f[14], f[15]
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
        let desired: Vec<[f64; 2]> = inp.desired[..n].iter().map(|d| [d[0], d[1]]).collect();
        let moving = inp.desired[..n].iter().any(|d| d[2] != 0.0 || d[3] != 0.0);
        // The rate tracker follows p_d for its continuity; its clones evaluate the
        // desired signals at p_d ± τ ṗ_d.
        let here = run.rates.update(&desired, &s);
        if here.is_err() {
            run.rates.reset();
        }
        let mut rates = DesiredRates::default();
        let mut rate_failure = None;
        if moving && here.is_ok() {
            let tau = self.f64[16];
            let shifted = |sign: f64| -> Vec<[f64; 2]> {
                inp.desired[..n]
                    .iter()
                    .map(|d| [d[0] + sign * tau * d[2], d[1] + sign * tau * d[3]])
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
                o.i32[..3].copy_from_slice(&[9, -1, homography_code(e)]);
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
            self.out.f64[21] = c;
            self.out.i32[3] = a;
            self.out.i32[4] = b;
        }
        let (c, a, b) = homography_diagnostics(&desired, &reference_of(&inp, n), &s.a_d_hat, &s);
        self.out.f64[22] = c;
        self.out.i32[5] = a;
        self.out.i32[6] = b;
        self.journal.push(inp);
        Ok(())
    }

    fn outputs_of(o: &ServoOutput, rates: &DesiredRates) -> Outputs {
        let d = &o.diagnostics;
        let mut out = Outputs::default();
        let f = &mut out.f64;
        f[0..3].copy_from_slice(o.v_c_mps.as_slice());
        f[3..6].copy_from_slice(o.w_c_radps.as_slice());
        f[6..9].copy_from_slice(d.e_v.as_slice());
        f[9..12].copy_from_slice(d.e_wn.as_slice());
        f[12] = d.e_v.norm();
        f[13] = d.e_wn.norm();
        f[14] = d.z1_hat_m;
        f[15..18].copy_from_slice(rates.de_wd_dt.as_slice());
        f[18..21].copy_from_slice(rates.dm_ed_dt.as_slice());
        out.i32[..3].copy_from_slice(&status_codes(o.status));
        out.live_pure_rotation = d.live_pure_rotation;
        out
    }
}

fn reference_of(inp: &Inputs, n: usize) -> Vec<[f64; 2]> {
    inp.reference[..n].to_vec()
}

fn f64_param_index(r: ValueRef) -> Option<usize> {
    let i = r.checked_sub(vr::F64_PARAM0)? as usize;
    (i < F64_PARAMS.len()).then_some(i)
}

/// Where an input Float64 value reference points: (block, slot, component).
fn input_f64_slot(inputs: &mut Inputs, r: ValueRef) -> Option<&mut f64> {
    let n = N_SLOTS as u32;
    match r {
        r if (vr::FEATURE0..vr::FEATURE0 + 4 * n).contains(&r) => {
            let (i, k) = (((r - vr::FEATURE0) / 4) as usize, ((r - vr::FEATURE0) % 4) as usize);
            (k < 2).then(|| &mut inputs.live[i][k])
        }
        r if (vr::DESIRED0..vr::DESIRED0 + 4 * n).contains(&r) => {
            let i = (r - vr::DESIRED0) as usize;
            Some(&mut inputs.desired[i / 4][i % 4])
        }
        r if (vr::REFERENCE0..vr::REFERENCE0 + 2 * n).contains(&r) => {
            let i = (r - vr::REFERENCE0) as usize;
            Some(&mut inputs.reference[i / 2][i % 2])
        }
        _ => None,
    }
}

fn input_bool_slot(inputs: &mut Inputs, r: ValueRef) -> Option<&mut bool> {
    if !(vr::FEATURE0..vr::FEATURE0 + 4 * N_SLOTS as u32).contains(&r) {
        return None;
    }
    let (i, k) = (((r - vr::FEATURE0) / 4) as usize, (r - vr::FEATURE0) % 4);
    match k {
        2 => Some(&mut inputs.in_front[i]),
        3 => Some(&mut inputs.in_image[i]),
        _ => None,
    }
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

    fn variables() -> Cow<'static, [Variable]> {
        Cow::Owned(table())
    }

    fn new(_ctx: &InstantiateContext) -> Result<Self, String> {
        Ok(Self {
            f64: default_params(),
            n_points: 4,
            require_in_image: true,
            inputs: Inputs::default(),
            settings: None,
            running: None,
            out: Outputs::default(),
            journal: Vec::new(),
        })
    }

    fn get_f64(&self, r: ValueRef) -> Option<f64> {
        if let Some(i) = f64_param_index(r) {
            return Some(self.f64[i]);
        }
        if (vr::OUT0..vr::OUT0 + F64_OUT.len() as u32).contains(&r) {
            return Some(self.out.f64[(r - vr::OUT0) as usize]);
        }
        let mut copy = self.inputs;
        input_f64_slot(&mut copy, r).map(|v| *v)
    }

    fn set_f64(&mut self, r: ValueRef, v: f64) -> Result<(), String> {
        if let Some(i) = f64_param_index(r) {
            self.f64[i] = v;
            return Ok(());
        }
        match input_f64_slot(&mut self.inputs, r) {
            Some(slot) => {
                *slot = v;
                Ok(())
            }
            None => Err(format!("no settable Float64 variable with value reference {r}")),
        }
    }

    fn get_i32(&self, r: ValueRef) -> Option<i32> {
        match r {
            vr::N_POINTS => Some(self.n_points),
            r if (vr::STATUS..vr::STATUS + I32_OUT.len() as u32).contains(&r) => {
                Some(self.out.i32[(r - vr::STATUS) as usize])
            }
            _ => None,
        }
    }

    fn set_i32(&mut self, r: ValueRef, v: i32) -> Result<(), String> {
        if r != vr::N_POINTS {
            return Err(format!("no settable Int32 variable with value reference {r}"));
        }
        self.n_points = v;
        Ok(())
    }

    fn get_bool(&self, r: ValueRef) -> Option<bool> {
        match r {
            vr::REQUIRE_IN_IMAGE => Some(self.require_in_image),
            vr::LIVE_PURE_ROTATION => Some(self.out.live_pure_rotation),
            r => {
                let mut copy = self.inputs;
                input_bool_slot(&mut copy, r).map(|v| *v)
            }
        }
    }

    fn set_bool(&mut self, r: ValueRef, v: bool) -> Result<(), String> {
        if r == vr::REQUIRE_IN_IMAGE {
            self.require_in_image = v;
            return Ok(());
        }
        match input_bool_slot(&mut self.inputs, r) {
            Some(slot) => {
                *slot = v;
                Ok(())
            }
            None => Err(format!("no settable Boolean variable with value reference {r}")),
        }
    }

    fn exit_initialization(&mut self, _log: &mut Logger) -> Result<(), String> {
        self.settings = Some(self.settings_from_params()?);
        self.running = None;
        self.out = Outputs::default();
        self.journal.clear();
        Ok(())
    }

    fn do_step(&mut self, _t_s: f64, _h_s: f64, _log: &mut Logger) -> Result<StepOutcome, String> {
        self.run_controller()?;
        Ok(StepOutcome::Continue)
    }

    fn serialize(&self) -> Vec<u8> {
        let mut b = Vec::new();
        self.f64.iter().for_each(|v| b.extend(v.to_le_bytes()));
        b.extend(self.n_points.to_le_bytes());
        b.push(u8::from(self.require_in_image));
        b.push(u8::from(self.settings.is_some()));
        b.extend((self.journal.len() as u64).to_le_bytes());
        self.journal.iter().for_each(|inp| inp.write(&mut b));
        self.inputs.write(&mut b);
        b
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), String> {
        let mut r = ByteReader::new(bytes, "servo state");
        let mut next = Self::new(&InstantiateContext {
            instance_name: String::new(),
            resource_dir: None,
            interface: uavtrack_fmu_export::InterfaceType::CoSimulation,
            fmi_version: uavtrack_fmu_export::FmiVersion::V3,
        })?;
        for v in &mut next.f64 {
            *v = r.f64()?;
        }
        next.n_points = r.i32()?;
        if !(4..=N_SLOTS as i32).contains(&next.n_points) {
            return Err(format!("servo state: n_points = {} out of range", next.n_points));
        }
        next.require_in_image = r.u8()? != 0;
        let initialized = r.u8()? != 0;
        let n = r.u64()? as usize;
        let mut journal = Vec::with_capacity(n.min(1 << 16));
        for _ in 0..n {
            journal.push(Inputs::read(&mut r)?);
        }
        let inputs = Inputs::read(&mut r)?;
        r.finish()?;
        if initialized {
            next.exit_initialization(&mut Logger::capture(STANDARD_LOG_CATEGORIES))?;
            for inp in journal {
                next.inputs = inp;
                next.run_controller()?;
            }
        } else if !journal.is_empty() {
            return Err("servo state: controller runs before initialization".into());
        }
        next.inputs = inputs;
        *self = next;
        Ok(())
    }
}

export_fmu!(ServoFmu);

#[cfg(test)]
mod tests;

uavtrack_fmu_export::model_description_drift_test!(ServoFmu);
