//! Identification of the controller's lag model from the rigid-body plant (the
//! paper's Sec. III: the simulation model's constants are fitted to the vehicle's
//! measured step responses).
//!
//! The controller ([`crate::tracking::linear`], [`crate::tracking::plant`]) models the
//! closed inner loop as first-order lags φ̇ = (φ_c − φ)/τ_φ, θ̇ = (θ_c − θ)/τ_θ,
//! dT̃/dt = (T̃_c − T̃)/τ_T and the drag as v̇x = g θ − g c_dx vx, v̇y = −g φ − g c_dy vy
//! (about hover). Here the "vehicle" is the rigid body ([`crate::tracking::rigid_body`])
//! with its autopilot, flown from hover through small steps:
//!
//! - **roll / pitch**: a step of [`StepTest::angle_step_rad`] in φ_c (θ_c), the angle
//!   recorded every [`StepTest::sample_s`] over [`StepTest::angle_window_s`];
//! - **thrust**: a step of T̃_c from 1 by [`StepTest::thrust_step`];
//! - **drag**: the same angle step held over [`StepTest::drag_window_s`], the velocity
//!   along the tilt recorded.
//!
//! Each constant is the **output-error least-squares** fit: the value that minimizes
//! Σ (y_k − ŷ_k(τ))² between the recorded response y_k and the lag model's response ŷ_k
//! to the same command (the angle model is the closed form φ_c (1 − e^{−t/τ}); the drag
//! model is integrated from the *recorded* angle, so the fit isolates c_d from the
//! attitude dynamics). The one-dimensional minimum is found by golden-section search on
//! a bracket, to a relative tolerance of 1e-9. The residual is reported as the RMS of
//! y − ŷ and relative to the step size.

use crate::tracking::plant::{PlantCommand, PlantParams};
use crate::tracking::rigid_body::{self, RigidBodyParams, RigidBodyState};

/// The experiment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepTest {
    /// Roll and pitch command step, rad (default 0.1).
    pub angle_step_rad: f64,
    /// Thrust command step above hover (default 0.2).
    pub thrust_step: f64,
    /// Recording window of the angle and thrust steps, s (default 1.5).
    pub angle_window_s: f64,
    /// Recording window of the drag fit, s (default 8).
    pub drag_window_s: f64,
    /// Sampling period, s (default 0.01).
    pub sample_s: f64,
}

impl Default for StepTest {
    fn default() -> Self {
        Self {
            angle_step_rad: 0.1,
            thrust_step: 0.2,
            angle_window_s: 1.5,
            drag_window_s: 8.0,
            sample_s: 0.01,
        }
    }
}

/// One fitted constant with its residual.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fit {
    /// The fitted value (s for time constants, s/m for drag coefficients).
    pub value: f64,
    /// RMS of recorded − modeled response (rad, 1 or m/s).
    pub residual_rms: f64,
    /// `residual_rms` divided by the size of the response (the step, or the final
    /// velocity for drag).
    pub residual_rel: f64,
}

/// The identified lag model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Identified {
    /// Roll lag τ_φ.
    pub tau_roll: Fit,
    /// Pitch lag τ_θ.
    pub tau_pitch: Fit,
    /// Thrust lag τ_T.
    pub tau_thrust: Fit,
    /// Drag along I_B (from the pitch step).
    pub c_dx: Fit,
    /// Drag along J_B (from the roll step).
    pub c_dy: Fit,
}

impl Identified {
    /// `base` with the identified lag and drag constants in place.
    #[must_use]
    pub fn apply_to(&self, base: PlantParams) -> PlantParams {
        PlantParams {
            tau_roll_s: self.tau_roll.value,
            tau_pitch_s: self.tau_pitch.value,
            tau_thrust_s: self.tau_thrust.value,
            c_dx_s_m: self.c_dx.value,
            c_dy_s_m: self.c_dy.value,
            ..base
        }
    }
}

/// The minimum of `f` on [lo, hi] by golden-section search (f unimodal there).
fn golden_min(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let r = (5f64.sqrt() - 1.0) / 2.0;
    let mut a = hi - r * (hi - lo);
    let mut b = lo + r * (hi - lo);
    let (mut fa, mut fb) = (f(a), f(b));
    while (hi - lo) > 1e-9 * (lo.abs() + hi.abs()) {
        if fa < fb {
            hi = b;
            b = a;
            fb = fa;
            a = hi - r * (hi - lo);
            fa = f(a);
        } else {
            lo = a;
            a = b;
            fa = fb;
            b = lo + r * (hi - lo);
            fb = f(b);
        }
    }
    0.5 * (lo + hi)
}

/// Records `n` samples (after t = 0) of `pick(state)` for a held command.
fn record(
    p: &RigidBodyParams,
    c: PlantCommand,
    n: usize,
    h: f64,
    pick: impl Fn(&RigidBodyState) -> f64,
) -> Vec<f64> {
    let mut s = RigidBodyState::hover_at([0.0, 0.0, 50.0]);
    let mut out = Vec::with_capacity(n + 1);
    out.push(pick(&s));
    for _ in 0..n {
        s = rigid_body::advance(p, &s, &c, [0.0; 3], h);
        out.push(pick(&s));
    }
    out
}

/// Output-error fit of a first-order lag y(t) = y0 + step (1 − e^{−t/τ}) to `y`.
fn fit_lag(y: &[f64], y0: f64, step: f64, h: f64) -> Fit {
    let sse = |tau: f64| {
        y.iter()
            .enumerate()
            .map(|(k, v)| {
                let m = y0 + step * (1.0 - (-(k as f64) * h / tau).exp());
                (v - m).powi(2)
            })
            .sum::<f64>()
    };
    let tau = golden_min(sse, 1e-3, 2.0);
    let rms = (sse(tau) / y.len() as f64).sqrt();
    Fit { value: tau, residual_rms: rms, residual_rel: rms / step.abs() }
}

/// Output-error fit of c in v̇ = g a_k − g c v (a_k the recorded tilt term, held over
/// each sample period, integrated exactly) to the recorded velocity `v`.
fn fit_drag(v: &[f64], tilt: &[f64], g: f64, h: f64) -> Fit {
    let model = |c: f64| {
        let k = g * c;
        let e = (-k * h).exp();
        let mut m = Vec::with_capacity(v.len());
        let mut x = v[0];
        m.push(x);
        for a in &tilt[..v.len() - 1] {
            // v̇ = g a − k v, a held: v⁺ = a g/k + (v − a g/k) e^{−k h}.
            let vinf = g * a / k;
            x = vinf + (x - vinf) * e;
            m.push(x);
        }
        m
    };
    let sse = |c: f64| model(c).iter().zip(v).map(|(a, b)| (a - b).powi(2)).sum::<f64>();
    let c = golden_min(sse, 1e-4, 1.0);
    let rms = (sse(c) / v.len() as f64).sqrt();
    let scale = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    Fit { value: c, residual_rms: rms, residual_rel: rms / scale }
}

/// Flies the step tests on the rigid body `p` and fits the lag model to them.
#[must_use]
pub fn identify(p: &RigidBodyParams, t: &StepTest) -> Identified {
    let h = t.sample_s;
    let n = (t.angle_window_s / h).round() as usize;
    let nd = (t.drag_window_s / h).round() as usize;
    let a = t.angle_step_rad;
    let roll_cmd = PlantCommand { roll_rad: a, ..PlantCommand::HOVER };
    let pitch_cmd = PlantCommand { pitch_rad: a, ..PlantCommand::HOVER };
    let thrust_cmd = PlantCommand { thrust: 1.0 + t.thrust_step, ..PlantCommand::HOVER };
    let tau_roll = fit_lag(&record(p, roll_cmd, n, h, |s| s.euler_rad[0]), 0.0, a, h);
    let tau_pitch = fit_lag(&record(p, pitch_cmd, n, h, |s| s.euler_rad[1]), 0.0, a, h);
    let tau_thrust = fit_lag(&record(p, thrust_cmd, n, h, |s| s.thrust), 1.0, t.thrust_step, h);
    // Drag: the linear model's v̇x = g θ − g c_dx vx and v̇y = −g φ − g c_dy vy, with the
    // recorded angle (mid-interval value) as the input.
    let mid = |x: &[f64]| -> Vec<f64> { x.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect() };
    let vx = record(p, pitch_cmd, nd, h, |s| s.vel_m_s[0]);
    let th = record(p, pitch_cmd, nd, h, |s| s.euler_rad[1]);
    let c_dx = fit_drag(&vx, &mid(&th), p.g_m_s2, h);
    let vy = record(p, roll_cmd, nd, h, |s| s.vel_m_s[1]);
    let ph: Vec<f64> = record(p, roll_cmd, nd, h, |s| -s.euler_rad[0]);
    let c_dy = fit_drag(&vy, &mid(&ph), p.g_m_s2, h);
    Identified { tau_roll, tau_pitch, tau_thrust, c_dx, c_dy }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn golden_section_finds_a_known_minimum() {
        let x = golden_min(|x| (x - 0.37).powi(2) + 1.0, 0.0, 2.0);
        assert_relative_eq!(x, 0.37, epsilon = 1e-6);
    }

    #[test]
    fn fits_recover_the_constants_of_an_exact_lag_model() {
        // Synthetic records from the lag model itself: the fits return its constants
        // with zero residual (to the search tolerance).
        let h = 0.01;
        let y: Vec<f64> = (0..150).map(|k| 0.1 * (1.0 - (-(k as f64) * h / 0.23).exp())).collect();
        let f = fit_lag(&y, 0.0, 0.1, h);
        assert_relative_eq!(f.value, 0.23, max_relative = 1e-7);
        assert!(f.residual_rel < 1e-8);
        let tilt = vec![0.05; 600];
        let (g, c) = (9.81, 0.04);
        let k = g * c;
        let v: Vec<f64> =
            (0..=600).map(|i| g * 0.05 / k * (1.0 - (-(k * h * i as f64)).exp())).collect();
        let f = fit_drag(&v, &tilt, g, h);
        assert_relative_eq!(f.value, c, max_relative = 1e-7);
    }

    #[test]
    fn the_controllers_defaults_are_the_identified_lag_model() {
        // The paper's Sec. III on the rigid body: the fitted constants, their residuals,
        // and PlantParams::default() (the controller's model) equal to them as rounded
        // in its doc (3 significant digits). Numbers in docs/tracking.md.
        let id = identify(&RigidBodyParams::default(), &StepTest::default());
        eprintln!("{id:#?}");
        let d = PlantParams::default();
        assert_relative_eq!(d.tau_roll_s, id.tau_roll.value, max_relative = 5e-3);
        assert_relative_eq!(d.tau_pitch_s, id.tau_pitch.value, max_relative = 5e-3);
        assert_relative_eq!(d.tau_thrust_s, id.tau_thrust.value, max_relative = 5e-3);
        assert_relative_eq!(d.c_dx_s_m, id.c_dx.value, max_relative = 5e-3);
        assert_relative_eq!(d.c_dy_s_m, id.c_dy.value, max_relative = 5e-3);
        // The rotor lag is first order: the thrust fit is exact.
        assert!(id.tau_thrust.residual_rel < 1e-6, "{:?}", id.tau_thrust);
        // The inner loop is second order plus the rotor lag (≈ 60 ms of effective delay
        // a first-order lag cannot have): the fit reproduces its step to 5.2 % of the
        // step (RMS over 1.5 s).
        for f in [id.tau_roll, id.tau_pitch] {
            assert!(f.residual_rel < 0.06, "{f:?}");
        }
        // The drag of the rigid body is the model's (about hover): close fit.
        for f in [id.c_dx, id.c_dy] {
            assert!(f.residual_rel < 0.01, "{f:?}");
        }
    }
}
