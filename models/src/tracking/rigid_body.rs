//! The rigid-body multirotor (`docs/tracking.md`, "Rigid-body plant"; paper Eqs. 1–5):
//! six degrees of freedom with inertia, Euler-angle kinematics, the moment equations,
//! a rotor lag with saturation and the attitude inner loop of a stabilized vehicle.
//!
//! This is the **truth plant** of the built-in tracking scenarios. The controller's
//! model ([`crate::tracking::plant`], first-order lags) is a *model* of it whose time
//! constants are identified from its step responses ([`crate::tracking::identify`]),
//! as in the paper's Sec. III.
//!
//! **Frames.** Inertial I: flat Earth, z up, x east, y north. Body B: reached from I by
//! yaw ψ about K_I, pitch θ about the new y axis, roll φ about I_B (the 3-2-1 sequence),
//! `R = R_z(ψ) R_y(θ) R_x(φ)` (body → inertial). At ψ = 0 this is the project's
//! R_y(θ) R_x(φ) (`crate::frames`), so roll and pitch mean what they mean everywhere else.
//!
//! **Equations.** State r, v (in I), φ, θ, ψ, body rates ω = (p, q, r), normalized
//! thrust T̃ = T/(m g), body torque M (what the rotors deliver):
//!
//! ```text
//! ṙ = v
//! v̇ = g T̃ K_B − g T̃ R diag(c_dx, c_dy, 0) Rᵀ (v − w) − g K_I          (Eqs. 3, 5)
//! φ̇ = p + (q sin φ + r cos φ) tan θ                                      (Eq. 2 and
//! θ̇ = q cos φ − r sin φ                                                   its yaw row)
//! ψ̇ = (q sin φ + r cos φ) / cos θ
//! ω̇ = I_B⁻¹ (M − ω × I_B ω)                                               (Eq. 4)
//! dT̃/dt = (sat(T̃_c) − T̃)/τ_rotor,   dM/dt = (sat(M_c) − M)/τ_rotor       (rotor lag)
//! ```
//!
//! **Inner loop** (the autopilot, a cascaded P-angle / P-rate loop — a PD on the
//! angles, like the default attitude controllers of common open autopilots): commanded
//! roll and pitch saturated at `tilt_max_rad`, yaw held at ψ_c = 0 by its own loop,
//!
//! ```text
//! (φ̇, θ̇, ψ̇)_d = k_angle ⊙ ((φ_c, θ_c, 0) − (φ, θ, ψ))        (k_yaw on the yaw row)
//! ω_c = sat_rate( W(φ, θ)⁻¹ (φ̇, θ̇, ψ̇)_d )                    (inverse of Eq. 2)
//! M_c = sat_torque( I_B k_rate (ω_c − ω) )
//! ```
//!
//! so each angle closes as a second-order loop ω_n² = k_angle k_rate, 2ζω_n = k_rate
//! (plus the rotor lag). No integral term: nothing in the model puts a steady torque on
//! the vehicle (drag acts at the mass center), so a PD has no steady error here.
//!
//! Integration: classical RK4 with an internal step no longer than
//! [`RigidBodyParams::max_step_s`] (default 2.5 ms: the fastest poles, rate loop and
//! rotor lag, are near 20–25 rad/s, h λ ≈ 0.06, RK4's local error ~(hλ)⁵/120 ≈ 1e-8).

use crate::SettingsError;
use crate::error::{in_range, non_negative, positive};
use crate::frames::{Mat3, mat_mul, mat_t_vec, mat_vec, rot_x, rot_y};
use crate::tracking::plant::{PlantCommand, PlantState, substeps};

/// Parameters of the rigid-body plant and its inner loop. Defaults: a 1.5 kg
/// quadrotor of the 450–550 mm class (see `docs/tracking.md` for where each typical
/// value comes from).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidBodyParams {
    /// Vehicle mass, kg (default 1.5).
    pub mass_kg: f64,
    /// Gravitational acceleration, m/s² (default 9.81).
    pub g_m_s2: f64,
    /// Principal moments of inertia about the body axes, kg m² (default
    /// (0.029, 0.029, 0.055)).
    pub inertia_kg_m2: [f64; 3],
    /// Induced-drag coefficient along I_B, s/m (default 0.03).
    pub c_dx_s_m: f64,
    /// Induced-drag coefficient along J_B, s/m (default 0.03).
    pub c_dy_s_m: f64,
    /// Rotor (motor + propeller + ESC) time constant of thrust and torque, s (default 0.04).
    pub tau_rotor_s: f64,
    /// Saturation of the roll and pitch commands, rad (default 30°).
    pub tilt_max_rad: f64,
    /// Lower saturation of the normalized thrust command (default 0.3).
    pub thrust_min: f64,
    /// Upper saturation of the normalized thrust command (default 2.0).
    pub thrust_max: f64,
    /// Angle-loop gain of roll and pitch, 1/s (default 6.5).
    pub k_angle_1_s: f64,
    /// Angle-loop gain of yaw, 1/s (default 2.8).
    pub k_yaw_1_s: f64,
    /// Rate-loop gain of all three axes, 1/s (default 20).
    pub k_rate_1_s: f64,
    /// Limit of the roll and pitch rate commands, rad/s (default 220°/s = 3.84).
    pub rate_max_rad_s: f64,
    /// Limit of the yaw rate command, rad/s (default 200°/s = 3.49).
    pub yaw_rate_max_rad_s: f64,
    /// Limit of the roll and pitch torque commands, N m (default 1.0).
    pub torque_max_n_m: f64,
    /// Limit of the yaw torque command, N m (default 0.15).
    pub yaw_torque_max_n_m: f64,
    /// Longest internal RK4 step, s (default 0.0025).
    pub max_step_s: f64,
}

impl Default for RigidBodyParams {
    fn default() -> Self {
        Self {
            mass_kg: 1.5,
            g_m_s2: 9.81,
            inertia_kg_m2: [0.029, 0.029, 0.055],
            c_dx_s_m: 0.03,
            c_dy_s_m: 0.03,
            tau_rotor_s: 0.04,
            tilt_max_rad: 30f64.to_radians(),
            thrust_min: 0.3,
            thrust_max: 2.0,
            k_angle_1_s: 6.5,
            k_yaw_1_s: 2.8,
            k_rate_1_s: 30.0,
            rate_max_rad_s: 220f64.to_radians(),
            yaw_rate_max_rad_s: 200f64.to_radians(),
            torque_max_n_m: 1.0,
            yaw_torque_max_n_m: 0.15,
            max_step_s: 0.0025,
        }
    }
}

impl RigidBodyParams {
    /// Checks every field: positive physical constants and gains, thrust_min < 1 <
    /// thrust_max (the vehicle can hover).
    pub fn validate(&self) -> Result<(), SettingsError> {
        positive("mass_kg", self.mass_kg)?;
        positive("g_m_s2", self.g_m_s2)?;
        positive("inertia_xx_kg_m2", self.inertia_kg_m2[0])?;
        positive("inertia_yy_kg_m2", self.inertia_kg_m2[1])?;
        positive("inertia_zz_kg_m2", self.inertia_kg_m2[2])?;
        non_negative("c_dx_s_m", self.c_dx_s_m)?;
        non_negative("c_dy_s_m", self.c_dy_s_m)?;
        positive("tau_rotor_s", self.tau_rotor_s)?;
        in_range("tilt_max_rad", self.tilt_max_rad, 1e-3, 1.5)?;
        if self.thrust_min >= self.thrust_max {
            return Err(SettingsError::new(
                "thrust_min",
                self.thrust_min,
                format!("must be below thrust_max = {}", self.thrust_max),
            ));
        }
        in_range("thrust_min", self.thrust_min, 0.0, 1.0 - 1e-9)?;
        if !(self.thrust_max.is_finite() && self.thrust_max > 1.0) {
            return Err(SettingsError::new(
                "thrust_max",
                self.thrust_max,
                "must be finite and > 1 (hover)",
            ));
        }
        positive("k_angle_1_s", self.k_angle_1_s)?;
        positive("k_yaw_1_s", self.k_yaw_1_s)?;
        positive("k_rate_1_s", self.k_rate_1_s)?;
        positive("rate_max_rad_s", self.rate_max_rad_s)?;
        positive("yaw_rate_max_rad_s", self.yaw_rate_max_rad_s)?;
        positive("torque_max_n_m", self.torque_max_n_m)?;
        positive("yaw_torque_max_n_m", self.yaw_torque_max_n_m)?;
        in_range("max_step_s", self.max_step_s, 1e-6, 1.0)
    }

    /// The roll, pitch and thrust commands after saturation.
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

/// Number of state components of the rigid body.
pub const N_STATES: usize = 16;

/// State of the rigid body, inertial frame I (z up) and body frame B.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RigidBodyState {
    /// Position of the mass center in I, m.
    pub pos_m: [f64; 3],
    /// Velocity in I, m/s.
    pub vel_m_s: [f64; 3],
    /// Roll φ, pitch θ, yaw ψ (3-2-1 sequence), rad.
    pub euler_rad: [f64; 3],
    /// Body rates p, q, r (about I_B, J_B, K_B), rad/s.
    pub rate_rad_s: [f64; 3],
    /// Normalized thrust T/(m g) (1 = hover).
    pub thrust: f64,
    /// Torque the rotors deliver about I_B, J_B, K_B, N m.
    pub torque_n_m: [f64; 3],
}

impl RigidBodyState {
    /// Hovering at rest, level, at `pos_m`.
    #[must_use]
    pub fn hover_at(pos_m: [f64; 3]) -> Self {
        Self { pos_m, thrust: 1.0, ..Self::default() }
    }

    /// The lag plant's view of this state (position, velocity, roll, pitch, thrust):
    /// what the tracker and the camera read.
    #[must_use]
    pub fn pose(&self) -> PlantState {
        PlantState {
            pos_m: self.pos_m,
            vel_m_s: self.vel_m_s,
            roll_rad: self.euler_rad[0],
            pitch_rad: self.euler_rad[1],
            thrust: self.thrust,
        }
    }

    /// The state as an array, in field order.
    #[must_use]
    pub fn to_array(&self) -> [f64; N_STATES] {
        let mut a = [0.0; N_STATES];
        a[0..3].copy_from_slice(&self.pos_m);
        a[3..6].copy_from_slice(&self.vel_m_s);
        a[6..9].copy_from_slice(&self.euler_rad);
        a[9..12].copy_from_slice(&self.rate_rad_s);
        a[12] = self.thrust;
        a[13..16].copy_from_slice(&self.torque_n_m);
        a
    }

    /// The state from an array in field order.
    #[must_use]
    pub fn from_array(a: &[f64; N_STATES]) -> Self {
        let v3 = |i: usize| [a[i], a[i + 1], a[i + 2]];
        Self {
            pos_m: v3(0),
            vel_m_s: v3(3),
            euler_rad: v3(6),
            rate_rad_s: v3(9),
            thrust: a[12],
            torque_n_m: v3(13),
        }
    }

    /// True when every component is finite.
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.to_array().iter().all(|v| v.is_finite())
    }
}

/// R = R_z(ψ) R_y(θ) R_x(φ), body → inertial; its columns are I_B, J_B, K_B in I.
#[must_use]
pub fn inertial_from_body(euler_rad: [f64; 3]) -> Mat3 {
    let (s, c) = euler_rad[2].sin_cos();
    let rz = [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]];
    mat_mul(&rz, &mat_mul(&rot_y(euler_rad[1]), &rot_x(euler_rad[0])))
}

/// Euler-angle rates from body rates (paper Eq. 2 with its yaw row).
#[must_use]
pub fn euler_rates(euler_rad: [f64; 3], rate_rad_s: [f64; 3]) -> [f64; 3] {
    let (sp, cp) = euler_rad[0].sin_cos();
    let (st, ct) = euler_rad[1].sin_cos();
    let [p, q, r] = rate_rad_s;
    let a = q * sp + r * cp;
    [p + a * st / ct, q * cp - r * sp, a / ct]
}

/// Body rates from Euler-angle rates (the inverse of [`euler_rates`]).
#[must_use]
pub fn body_rates(euler_rad: [f64; 3], euler_rate_rad_s: [f64; 3]) -> [f64; 3] {
    let (sp, cp) = euler_rad[0].sin_cos();
    let (st, ct) = euler_rad[1].sin_cos();
    let [dphi, dtheta, dpsi] = euler_rate_rad_s;
    [dphi - st * dpsi, cp * dtheta + sp * ct * dpsi, -sp * dtheta + cp * ct * dpsi]
}

/// The inner loop's torque command for a (saturated) attitude command: angle loop,
/// rate limit, rate loop, torque limit.
#[must_use]
pub fn torque_command(p: &RigidBodyParams, s: &RigidBodyState, c: &PlantCommand) -> [f64; 3] {
    let e = s.euler_rad;
    let d = [
        p.k_angle_1_s * (c.roll_rad - e[0]),
        p.k_angle_1_s * (c.pitch_rad - e[1]),
        p.k_yaw_1_s * (0.0 - e[2]),
    ];
    let w = body_rates(e, d);
    let lim = [p.rate_max_rad_s, p.rate_max_rad_s, p.yaw_rate_max_rad_s];
    let tlim = [p.torque_max_n_m, p.torque_max_n_m, p.yaw_torque_max_n_m];
    let mut m = [0.0; 3];
    for i in 0..3 {
        let wc = w[i].clamp(-lim[i], lim[i]);
        m[i] =
            (p.inertia_kg_m2[i] * p.k_rate_1_s * (wc - s.rate_rad_s[i])).clamp(-tlim[i], tlim[i]);
    }
    m
}

/// Time derivative of the state for a saturated command `c` and wind `wind_m_s` in I.
#[must_use]
pub fn derivative(
    p: &RigidBodyParams,
    s: &RigidBodyState,
    c: &PlantCommand,
    wind_m_s: [f64; 3],
) -> RigidBodyState {
    let r = inertial_from_body(s.euler_rad);
    let g = p.g_m_s2;
    let vw = [s.vel_m_s[0] - wind_m_s[0], s.vel_m_s[1] - wind_m_s[1], s.vel_m_s[2] - wind_m_s[2]];
    // Relative wind in B; drag along I_B and J_B only, scaled by thrust (Eq. 5).
    let vb = mat_t_vec(&r, vw);
    let thrust_b = [-p.c_dx_s_m * vb[0], -p.c_dy_s_m * vb[1], 1.0];
    let f = mat_vec(&r, thrust_b);
    let gt = g * s.thrust;
    let acc = [gt * f[0], gt * f[1], gt * f[2] - g];
    let i = p.inertia_kg_m2;
    let w = s.rate_rad_s;
    let iw = [i[0] * w[0], i[1] * w[1], i[2] * w[2]];
    let gyro =
        [w[1] * iw[2] - w[2] * iw[1], w[2] * iw[0] - w[0] * iw[2], w[0] * iw[1] - w[1] * iw[0]];
    let m = s.torque_n_m;
    let mc = torque_command(p, s, c);
    let tr = p.tau_rotor_s;
    RigidBodyState {
        pos_m: s.vel_m_s,
        vel_m_s: acc,
        euler_rad: euler_rates(s.euler_rad, w),
        rate_rad_s: [(m[0] - gyro[0]) / i[0], (m[1] - gyro[1]) / i[1], (m[2] - gyro[2]) / i[2]],
        thrust: (c.thrust - s.thrust) / tr,
        torque_n_m: [(mc[0] - m[0]) / tr, (mc[1] - m[1]) / tr, (mc[2] - m[2]) / tr],
    }
}

/// One classical RK4 step of length `h_s` with the (saturated) command held.
#[must_use]
pub fn rk4_step(
    p: &RigidBodyParams,
    s: &RigidBodyState,
    c: &PlantCommand,
    wind_m_s: [f64; 3],
    h_s: f64,
) -> RigidBodyState {
    let x = s.to_array();
    let add = |k: &[f64; N_STATES], f: f64| {
        let mut y = x;
        for (yi, ki) in y.iter_mut().zip(k) {
            *yi += f * ki;
        }
        RigidBodyState::from_array(&y)
    };
    let k1 = derivative(p, s, c, wind_m_s).to_array();
    let k2 = derivative(p, &add(&k1, h_s / 2.0), c, wind_m_s).to_array();
    let k3 = derivative(p, &add(&k2, h_s / 2.0), c, wind_m_s).to_array();
    let k4 = derivative(p, &add(&k3, h_s), c, wind_m_s).to_array();
    let mut y = x;
    for j in 0..N_STATES {
        y[j] += h_s / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
    }
    RigidBodyState::from_array(&y)
}

/// Advances the state by `dt_s` (any length ≥ 0) with the command saturated and held
/// and the wind constant: ⌈dt/max_step⌉ equal RK4 sub-steps.
#[must_use]
pub fn advance(
    p: &RigidBodyParams,
    s: &RigidBodyState,
    command: &PlantCommand,
    wind_m_s: [f64; 3],
    dt_s: f64,
) -> RigidBodyState {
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

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use proptest::prelude::*;

    #[test]
    fn hover_is_an_equilibrium() {
        let p = RigidBodyParams::default();
        let s = RigidBodyState::hover_at([1.0, 2.0, 30.0]);
        let s2 = advance(&p, &s, &PlantCommand::HOVER, [0.0; 3], 10.0);
        assert_eq!(s2, s);
    }

    #[test]
    fn at_zero_yaw_the_rotation_is_the_projects() {
        let (phi, theta) = (0.2, -0.3);
        let a = inertial_from_body([phi, theta, 0.0]);
        let b = crate::frames::inertial_from_body(phi, theta);
        for i in 0..3 {
            for j in 0..3 {
                assert_relative_eq!(a[i][j], b[i][j], epsilon = 1e-15);
            }
        }
    }

    proptest! {
        #[test]
        fn euler_rates_invert_body_rates(
            phi in -1.0f64..1.0, theta in -1.2f64..1.2, psi in -3.0f64..3.0,
            p in -5.0f64..5.0, q in -5.0f64..5.0, r in -5.0f64..5.0,
        ) {
            let e = [phi, theta, psi];
            let d = euler_rates(e, [p, q, r]);
            let w = body_rates(e, d);
            for (a, b) in w.iter().zip([p, q, r]) {
                prop_assert!((a - b).abs() < 1e-9 * (1.0 + b.abs()));
            }
        }

        #[test]
        fn euler_rates_are_the_derivative_of_the_rotation(
            phi in -1.0f64..1.0, theta in -1.2f64..1.2, psi in -3.0f64..3.0,
            p in -2.0f64..2.0, q in -2.0f64..2.0, r in -2.0f64..2.0,
        ) {
            // Ṙ = R [ω]×: a finite difference of R along the Euler rates equals R [ω]×.
            let e = [phi, theta, psi];
            let d = euler_rates(e, [p, q, r]);
            let h = 1e-6;
            let rp = inertial_from_body([e[0] + h * d[0], e[1] + h * d[1], e[2] + h * d[2]]);
            let rm = inertial_from_body([e[0] - h * d[0], e[1] - h * d[1], e[2] - h * d[2]]);
            let r0 = inertial_from_body(e);
            let wx = [[0.0, -r, q], [r, 0.0, -p], [-q, p, 0.0]];
            let expected = mat_mul(&r0, &wx);
            for i in 0..3 {
                for j in 0..3 {
                    let fd = (rp[i][j] - rm[i][j]) / (2.0 * h);
                    prop_assert!((fd - expected[i][j]).abs() < 1e-6, "{i}{j}: {fd} vs {}", expected[i][j]);
                }
            }
        }
    }

    #[test]
    fn torque_free_rotation_conserves_angular_momentum_and_energy() {
        // With M = 0, Euler's equations ω̇ = −I⁻¹ (ω × I ω) conserve |I ω| and ωᵀ I ω:
        // integrate them alone, then check that the plant's ω̇ is this one.
        let p = RigidBodyParams { inertia_kg_m2: [0.02, 0.03, 0.05], ..RigidBodyParams::default() };
        let i = p.inertia_kg_m2;
        let mut w = [1.0, -0.5, 0.3];
        let f = |w: [f64; 3]| {
            let iw = [i[0] * w[0], i[1] * w[1], i[2] * w[2]];
            let g = [
                w[1] * iw[2] - w[2] * iw[1],
                w[2] * iw[0] - w[0] * iw[2],
                w[0] * iw[1] - w[1] * iw[0],
            ];
            [-g[0] / i[0], -g[1] / i[1], -g[2] / i[2]]
        };
        let inv = |w: [f64; 3]| {
            let l = (0..3).map(|k| (i[k] * w[k]).powi(2)).sum::<f64>();
            let e = (0..3).map(|k| i[k] * w[k] * w[k]).sum::<f64>();
            (l, e)
        };
        let (l0, e0) = inv(w);
        let h = 1e-3;
        for _ in 0..5000 {
            let k1 = f(w);
            let k2 = f(std::array::from_fn(|k| w[k] + h / 2.0 * k1[k]));
            let k3 = f(std::array::from_fn(|k| w[k] + h / 2.0 * k2[k]));
            let k4 = f(std::array::from_fn(|k| w[k] + h * k3[k]));
            w = std::array::from_fn(|k| {
                w[k] + h / 6.0 * (k1[k] + 2.0 * k2[k] + 2.0 * k3[k] + k4[k])
            });
        }
        let (l1, e1) = inv(w);
        assert_relative_eq!(l1, l0, max_relative = 1e-9);
        assert_relative_eq!(e1, e0, max_relative = 1e-9);
        // And the plant's own derivative has exactly this ω̇ when M = 0.
        let s =
            RigidBodyState { rate_rad_s: [1.0, -0.5, 0.3], ..RigidBodyState::hover_at([0.0; 3]) };
        let d = derivative(&p, &s, &PlantCommand::HOVER, [0.0; 3]);
        let expect = f([1.0, -0.5, 0.3]);
        for k in 0..3 {
            assert_relative_eq!(d.rate_rad_s[k], expect[k], epsilon = 1e-12);
        }
    }

    #[test]
    fn roll_step_settles_like_a_damped_second_order_loop() {
        // A 0.1 rad roll step: settles to the command, overshoot small (ζ ≈ 0.88 before
        // the rotor lag), yaw stays held, and the vehicle accelerates toward −y.
        let p = RigidBodyParams::default();
        let s = RigidBodyState::hover_at([0.0, 0.0, 50.0]);
        let c = PlantCommand { roll_rad: 0.1, pitch_rad: 0.0, thrust: 1.0 };
        let mut x = s;
        let mut peak = 0.0f64;
        for _ in 0..200 {
            x = advance(&p, &x, &c, [0.0; 3], 0.01);
            peak = peak.max(x.euler_rad[0]);
        }
        assert_relative_eq!(x.euler_rad[0], 0.1, epsilon = 1e-4);
        assert!(peak < 0.1 * 1.10, "overshoot: {peak}");
        assert!(x.euler_rad[2].abs() < 1e-9, "yaw {}", x.euler_rad[2]);
        assert!(x.vel_m_s[1] < -1.0);
    }

    #[test]
    fn yaw_loop_returns_to_zero_and_limits_hold() {
        let p = RigidBodyParams::default();
        let mut s = RigidBodyState::hover_at([0.0, 0.0, 50.0]);
        s.euler_rad[2] = 0.5;
        // Huge commands: tilt clamped, torque command within its limits.
        let c = p.saturate(PlantCommand { roll_rad: 3.0, pitch_rad: -3.0, thrust: 9.0 });
        let m = torque_command(&p, &s, &c);
        assert!(m[0].abs() <= p.torque_max_n_m && m[1].abs() <= p.torque_max_n_m);
        assert!(m[2].abs() <= p.yaw_torque_max_n_m);
        let mut x = s;
        let mut max_rate = 0.0f64;
        for _ in 0..500 {
            x = advance(&p, &x, &c, [0.0; 3], 0.01);
            max_rate = max_rate.max(x.rate_rad_s[0].abs()).max(x.rate_rad_s[1].abs());
        }
        assert!(x.euler_rad[2].abs() < 1e-3, "yaw {}", x.euler_rad[2]);
        assert_relative_eq!(x.euler_rad[0], p.tilt_max_rad, epsilon = 1e-3);
        assert_relative_eq!(x.thrust, p.thrust_max, epsilon = 1e-9);
        // The rate command is limited; the rate itself overshoots it only by the rate
        // loop's lag.
        assert!(max_rate < 1.1 * p.rate_max_rad_s, "{max_rate}");
    }

    #[test]
    fn drag_alone_gives_the_induced_drag_velocity_decay() {
        // Level, thrust 1, initial velocity: v̇ = −g c_d v as in the lag plant.
        let p = RigidBodyParams::default();
        let mut s = RigidBodyState::hover_at([0.0, 0.0, 50.0]);
        s.vel_m_s = [3.0, -2.0, 0.0];
        let s2 = advance(&p, &s, &PlantCommand::HOVER, [0.0; 3], 4.0);
        let k = (-p.g_m_s2 * p.c_dx_s_m * 4.0).exp();
        assert_relative_eq!(s2.vel_m_s[0], 3.0 * k, max_relative = 1e-9);
        assert_relative_eq!(s2.vel_m_s[1], -2.0 * k, max_relative = 1e-9);
    }

    #[test]
    fn substeps_make_any_step_length_consistent() {
        let p = RigidBodyParams::default();
        let s = RigidBodyState::hover_at([0.0, 0.0, 20.0]);
        let c = PlantCommand { roll_rad: 0.1, pitch_rad: 0.2, thrust: 1.1 };
        let a = advance(&p, &s, &c, [1.0, 0.5, 0.0], 1.0);
        let mut b = s;
        for _ in 0..100 {
            b = advance(&p, &b, &c, [1.0, 0.5, 0.0], 0.01);
        }
        for (u, v) in a.to_array().iter().zip(b.to_array()) {
            assert!((u - v).abs() < 1e-11, "{u} vs {v}");
        }
    }

    #[test]
    fn validate_names_the_field() {
        assert!(RigidBodyParams::default().validate().is_ok());
        let p = RigidBodyParams { inertia_kg_m2: [0.03, -1.0, 0.05], ..Default::default() };
        assert_eq!(p.validate().unwrap_err().field, "inertia_yy_kg_m2");
        let p = RigidBodyParams { k_rate_1_s: f64::NAN, ..Default::default() };
        assert_eq!(p.validate().unwrap_err().field, "k_rate_1_s");
        let p = RigidBodyParams { thrust_min: 1.5, ..Default::default() };
        assert_eq!(p.validate().unwrap_err().field, "thrust_min");
    }
}
