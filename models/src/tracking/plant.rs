//! The nonlinear 5-DOF multirotor plant (`docs/tracking.md` §2, paper Eqs. 1, 3, 5–7).
//!
//! State: position r and velocity v of the mass center in I, roll φ, pitch θ and
//! normalized thrust T̃ = T/(m g). With R = R_y(θ) R_x(φ) (body → inertial) and the
//! relative wind v_w = v − w,
//!
//! ```text
//! ṙ = v
//! v̇ = g T̃ K_B − g T̃ R diag(c_dx, c_dy, 0) Rᵀ v_w − g K_I      (m cancels)
//! φ̇ = (φ_c − φ)/τ_φ,   θ̇ = (θ_c − θ)/τ_θ,   dT̃/dt = (T̃_c − T̃)/τ_T
//! ```
//!
//! The attitude and thrust lags model the closed inner loop of a stabilized
//! vehicle; their τ are **time constants in seconds** (the paper writes rates).
//! Commands are saturated before they enter the lags. There is no ground contact
//! model: the plant is meant to fly, and altitude may go negative if commanded so.
//!
//! Integration: classical RK4 with an internal step no longer than
//! [`PlantParams::max_step_s`]; any communication step is accepted and split into
//! equal sub-steps.

use crate::SettingsError;
use crate::error::{in_range, non_negative, positive};
use crate::frames::{body_axes, nadir_boresight_ground_point};

/// Physical parameters of the plant. The lag and drag defaults are the values
/// identified from the rigid-body plant's step responses (`tracking::identify`, the
/// paper's Sec. III; `docs/tracking.md`), rounded to three digits; the rest is typical
/// of a 1.5 kg quadrotor. These are also the controller's model
/// (`TrackerSettings::plant`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlantParams {
    /// Vehicle mass, kg (default 1.5). Cancels in the dynamics; kept for force outputs.
    pub mass_kg: f64,
    /// Gravitational acceleration, m/s² (default 9.81).
    pub g_m_s2: f64,
    /// Induced-drag coefficient along I_B, s/m (default 0.0298, identified).
    pub c_dx_s_m: f64,
    /// Induced-drag coefficient along J_B, s/m (default 0.0298, identified).
    pub c_dy_s_m: f64,
    /// Roll lag time constant, s (default 0.154, identified).
    pub tau_roll_s: f64,
    /// Pitch lag time constant, s (default 0.154, identified).
    pub tau_pitch_s: f64,
    /// Thrust lag time constant, s (default 0.040, identified).
    pub tau_thrust_s: f64,
    /// Command saturation |φ_c|, |θ_c| ≤ tilt_max, rad (default 30° = 0.5236).
    pub tilt_max_rad: f64,
    /// Lower saturation of the normalized thrust command (default 0.3).
    pub thrust_min: f64,
    /// Upper saturation of the normalized thrust command (default 2.0).
    pub thrust_max: f64,
    /// Longest internal RK4 step, s (default 0.01).
    pub max_step_s: f64,
}

impl Default for PlantParams {
    fn default() -> Self {
        Self {
            mass_kg: 1.5,
            g_m_s2: 9.81,
            c_dx_s_m: 0.0298,
            c_dy_s_m: 0.0298,
            tau_roll_s: 0.154,
            tau_pitch_s: 0.154,
            tau_thrust_s: 0.040,
            tilt_max_rad: 30f64.to_radians(),
            thrust_min: 0.3,
            thrust_max: 2.0,
            max_step_s: 0.01,
        }
    }
}

impl PlantParams {
    /// Checks every field and their consistency: thrust_min < thrust_max first (the
    /// error names both), then thrust_min < 1 < thrust_max so the vehicle can hover.
    pub fn validate(&self) -> Result<(), SettingsError> {
        positive("mass_kg", self.mass_kg)?;
        positive("g_m_s2", self.g_m_s2)?;
        non_negative("c_dx_s_m", self.c_dx_s_m)?;
        non_negative("c_dy_s_m", self.c_dy_s_m)?;
        positive("tau_roll_s", self.tau_roll_s)?;
        positive("tau_pitch_s", self.tau_pitch_s)?;
        positive("tau_thrust_s", self.tau_thrust_s)?;
        in_range("tilt_max_rad", self.tilt_max_rad, 1e-3, 1.5)?;
        // The pair first: each bound alone may pass its own range (thrust_min =
        // thrust_max = 1 would otherwise be reported as a bad thrust_max only).
        if self.thrust_min >= self.thrust_max {
            return Err(SettingsError::new(
                "thrust_min",
                self.thrust_min,
                format!("must be below thrust_max = {}", self.thrust_max),
            ));
        }
        in_range("thrust_min", self.thrust_min, 0.0, 1.0)?;
        if !(self.thrust_max.is_finite() && self.thrust_max > 1.0) {
            return Err(SettingsError::new(
                "thrust_max",
                self.thrust_max,
                "must be finite and > 1 (hover)",
            ));
        }
        if self.thrust_min >= 1.0 {
            return Err(SettingsError::new(
                "thrust_min",
                self.thrust_min,
                "must be < 1 (hover) and < thrust_max",
            ));
        }
        in_range("max_step_s", self.max_step_s, 1e-6, 1.0)
    }

    /// The command after saturation.
    #[must_use]
    pub fn saturate(&self, c: PlantCommand) -> PlantCommand {
        let t = self.tilt_max_rad;
        PlantCommand {
            roll_rad: c.roll_rad.clamp(-t, t),
            pitch_rad: c.pitch_rad.clamp(-t, t),
            thrust: c.thrust.clamp(self.thrust_min, self.thrust_max),
        }
    }
}

/// Plant state, inertial frame I (z up).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PlantState {
    /// Position of the mass center in I, m.
    pub pos_m: [f64; 3],
    /// Velocity in I, m/s.
    pub vel_m_s: [f64; 3],
    /// Roll φ, rad.
    pub roll_rad: f64,
    /// Pitch θ, rad.
    pub pitch_rad: f64,
    /// Normalized thrust T/(m g) (1 = hover).
    pub thrust: f64,
}

impl PlantState {
    /// Hovering at rest at `pos_m`.
    #[must_use]
    pub fn hover_at(pos_m: [f64; 3]) -> Self {
        Self { pos_m, thrust: 1.0, ..Self::default() }
    }

    fn to_array(self) -> [f64; 9] {
        let [x, y, z] = self.pos_m;
        let [vx, vy, vz] = self.vel_m_s;
        [x, y, z, vx, vy, vz, self.roll_rad, self.pitch_rad, self.thrust]
    }

    fn from_array(a: [f64; 9]) -> Self {
        Self {
            pos_m: [a[0], a[1], a[2]],
            vel_m_s: [a[3], a[4], a[5]],
            roll_rad: a[6],
            pitch_rad: a[7],
            thrust: a[8],
        }
    }

    /// True when every component is finite.
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.to_array().iter().all(|v| v.is_finite())
    }
}

/// Attitude and thrust commands into the plant (before saturation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlantCommand {
    /// Commanded roll φ_c, rad.
    pub roll_rad: f64,
    /// Commanded pitch θ_c, rad.
    pub pitch_rad: f64,
    /// Commanded normalized thrust T̃_c (1 = hover).
    pub thrust: f64,
}

impl PlantCommand {
    /// Level hover command.
    pub const HOVER: Self = Self { roll_rad: 0.0, pitch_rad: 0.0, thrust: 1.0 };
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Time derivative of the state for a (saturated) command and wind `wind_m_s` in I.
#[must_use]
pub fn derivative(
    p: &PlantParams,
    s: &PlantState,
    c: &PlantCommand,
    wind_m_s: [f64; 3],
) -> [f64; 9] {
    let [ib, jb, kb] = body_axes(s.roll_rad, s.pitch_rad);
    let g = p.g_m_s2;
    let vw = [s.vel_m_s[0] - wind_m_s[0], s.vel_m_s[1] - wind_m_s[1], s.vel_m_s[2] - wind_m_s[2]];
    let dx = p.c_dx_s_m * dot(ib, vw);
    let dy = p.c_dy_s_m * dot(jb, vw);
    let gt = g * s.thrust;
    let mut acc = [0.0; 3];
    for i in 0..3 {
        acc[i] = gt * (kb[i] - dx * ib[i] - dy * jb[i]);
    }
    acc[2] -= g;
    [
        s.vel_m_s[0],
        s.vel_m_s[1],
        s.vel_m_s[2],
        acc[0],
        acc[1],
        acc[2],
        (c.roll_rad - s.roll_rad) / p.tau_roll_s,
        (c.pitch_rad - s.pitch_rad) / p.tau_pitch_s,
        (c.thrust - s.thrust) / p.tau_thrust_s,
    ]
}

/// One classical RK4 step of length `h_s` with the command held.
#[must_use]
pub fn rk4_step(
    p: &PlantParams,
    s: &PlantState,
    c: &PlantCommand,
    wind_m_s: [f64; 3],
    h_s: f64,
) -> PlantState {
    let x = s.to_array();
    let add = |k: &[f64; 9], f: f64| -> PlantState {
        let mut y = x;
        for i in 0..9 {
            y[i] += f * k[i];
        }
        PlantState::from_array(y)
    };
    let k1 = derivative(p, s, c, wind_m_s);
    let k2 = derivative(p, &add(&k1, h_s / 2.0), c, wind_m_s);
    let k3 = derivative(p, &add(&k2, h_s / 2.0), c, wind_m_s);
    let k4 = derivative(p, &add(&k3, h_s), c, wind_m_s);
    let mut y = x;
    for i in 0..9 {
        y[i] += h_s / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    PlantState::from_array(y)
}

/// The equal sub-steps of an integration over `dt_s` > 0 with steps of at most
/// `max_step_s`: (⌈dt/max_step⌉, their length). A small relative slack keeps a 0.01 s step
/// at one sub-step despite rounding. Shared by both plants.
pub(crate) fn substeps(dt_s: f64, max_step_s: f64) -> (usize, f64) {
    let n = ((dt_s / max_step_s) * (1.0 - 1e-12)).ceil().max(1.0) as usize;
    (n, dt_s / n as f64)
}

/// Advances the state by `dt_s` (any length ≥ 0) with the command saturated and held
/// and the wind constant: ⌈dt/max_step⌉ equal RK4 sub-steps.
#[must_use]
pub fn advance(
    p: &PlantParams,
    s: &PlantState,
    command: &PlantCommand,
    wind_m_s: [f64; 3],
    dt_s: f64,
) -> PlantState {
    if dt_s <= 0.0 {
        return *s;
    }
    let c = p.saturate(*command);
    let (n, h) = substeps(dt_s, p.max_step_s);
    let mut x = *s;
    for _ in 0..n {
        x = rk4_step(p, &x, &c, wind_m_s, h);
    }
    x
}

/// Ground point hit by the optical axis of a nadir-pointing body-fixed camera
/// (along −K_B), paper Eqs. 6–7: x_cam = x − z tan θ, y_cam = y + z tan φ / cos θ
/// ([`crate::frames::nadir_boresight_ground_point`] of the vehicle's pose).
#[must_use]
pub fn fixed_camera_footprint_center(s: &PlantState) -> [f64; 2] {
    nadir_boresight_ground_point(s.pos_m, s.roll_rad, s.pitch_rad)
}

/// Gimbal angles (roll, pitch) that keep a gimbaled camera nadir: (−φ, −θ).
#[must_use]
pub fn nadir_gimbal_angles(s: &PlantState) -> [f64; 2] {
    [-s.roll_rad, -s.pitch_rad]
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn hover_is_an_equilibrium() {
        let p = PlantParams::default();
        let s = PlantState::hover_at([1.0, 2.0, 30.0]);
        let s2 = advance(&p, &s, &PlantCommand::HOVER, [0.0; 3], 10.0);
        assert_relative_eq!(s2.pos_m[2], 30.0, epsilon = 1e-12);
        assert_eq!(s2.vel_m_s, [0.0; 3]);
    }

    #[test]
    fn drag_alone_gives_the_induced_drag_velocity_decay() {
        // Level hover, thrust held at 1, initial vx: v̇x = −g c_dx vx exactly, so
        // vx(t) = vx0 e^{−g c_dx t}. RK4 at 0.01 s: relative tolerance 1e-9.
        let p = PlantParams::default();
        let mut s = PlantState::hover_at([0.0, 0.0, 50.0]);
        s.vel_m_s = [3.0, -2.0, 0.0];
        let t = 4.0;
        let s2 = advance(&p, &s, &PlantCommand::HOVER, [0.0; 3], t);
        let k = (-p.g_m_s2 * p.c_dx_s_m * t).exp();
        assert_relative_eq!(s2.vel_m_s[0], 3.0 * k, max_relative = 1e-9);
        assert_relative_eq!(s2.vel_m_s[1], -2.0 * k, max_relative = 1e-9);
        // Steady wind: the vehicle drifts toward the wind speed.
        let s3 = advance(
            &p,
            &PlantState::hover_at([0.0; 3]),
            &PlantCommand::HOVER,
            [4.0, 0.0, 0.0],
            60.0,
        );
        assert_relative_eq!(s3.vel_m_s[0], 4.0, max_relative = 1e-6);
    }

    #[test]
    fn lags_and_saturation() {
        // First-order lag: φ(t) = φ_c,sat (1 − e^{−t/τ}); command beyond tilt_max is clamped.
        // RK4's local error on a lag is (h/τ)⁵/120 (≈ 3e-7 for h = 0.01 s, τ = 0.08 s):
        // relative tolerance 1e-6.
        let p = PlantParams::default();
        let s = PlantState::hover_at([0.0, 0.0, 100.0]);
        let c = PlantCommand { roll_rad: 2.0, pitch_rad: -0.1, thrust: 5.0 };
        let s2 = advance(&p, &s, &c, [0.0; 3], 0.3);
        let e = |tau: f64| 1.0 - (-0.3 / tau).exp();
        assert_relative_eq!(s2.roll_rad, p.tilt_max_rad * e(p.tau_roll_s), max_relative = 1e-6);
        assert_relative_eq!(s2.pitch_rad, -0.1 * e(p.tau_pitch_s), max_relative = 1e-6);
        assert_relative_eq!(
            s2.thrust,
            1.0 + (p.thrust_max - 1.0) * e(p.tau_thrust_s),
            max_relative = 1e-6
        );
    }

    #[test]
    fn substeps_make_any_step_length_consistent() {
        // One call of 1 s equals 100 calls of 0.01 s to rounding; a 0.013 s step is
        // split in two. Tolerance 1e-12.
        let p = PlantParams::default();
        let s = PlantState::hover_at([0.0, 0.0, 20.0]);
        let c = PlantCommand { roll_rad: 0.1, pitch_rad: 0.2, thrust: 1.1 };
        let a = advance(&p, &s, &c, [1.0, 0.5, 0.0], 1.0);
        let mut b = s;
        for _ in 0..100 {
            b = advance(&p, &b, &c, [1.0, 0.5, 0.0], 0.01);
        }
        for (u, v) in a.to_array().iter().zip(b.to_array()) {
            assert!((u - v).abs() < 1e-12);
        }
    }

    #[test]
    fn footprint_of_a_fixed_camera() {
        let mut s = PlantState::hover_at([5.0, -3.0, 20.0]);
        s.pitch_rad = 0.1;
        s.roll_rad = -0.05;
        let [xc, yc] = fixed_camera_footprint_center(&s);
        // The ray along −K_B from r hits z = 0 at r − z K_B / K_B,z.
        let [_, _, kb] = crate::frames::body_axes(s.roll_rad, s.pitch_rad);
        assert_relative_eq!(xc, 5.0 - 20.0 * kb[0] / kb[2], epsilon = 1e-12);
        assert_relative_eq!(yc, -3.0 - 20.0 * kb[1] / kb[2], epsilon = 1e-12);
    }

    #[test]
    fn validate_names_the_field() {
        let p = PlantParams { thrust_min: 1.2, ..PlantParams::default() };
        assert_eq!(p.validate().unwrap_err().field, "thrust_min");
        // thrust_min = thrust_max: the message names both bounds.
        let p = PlantParams { thrust_min: 1.0, thrust_max: 1.0, ..PlantParams::default() };
        let msg = p.validate().unwrap_err().to_string();
        assert!(msg.contains("thrust_min") && msg.contains("thrust_max"), "{msg}");
        let p = PlantParams { thrust_min: 0.99, thrust_max: 1.0, ..PlantParams::default() };
        assert_eq!(p.validate().unwrap_err().field, "thrust_max");
        let p = PlantParams { tau_roll_s: f64::NAN, ..PlantParams::default() };
        assert_eq!(p.validate().unwrap_err().field, "tau_roll_s");
        assert!(PlantParams::default().validate().is_ok());
    }
}
