//! The linear model the MPC plans with (`docs/tracking.md` §3, paper Eqs. 9–22).
//!
//! Linearized about hover (T̃₀ = 1, φ₀ = θ₀ = 0, no relative wind), with
//! c̃_dx = g c_dx and c̃_dy = g c_dy:
//!
//! ```text
//! v̇x =  g θ − c̃_dx vx        φ̇ = (φ_c − φ)/τ_φ       φ̇_c = u₀
//! v̇y = −g φ − c̃_dy vy        θ̇ = (θ_c − θ)/τ_θ       θ̇_c = u₁
//! v̇z =  g T̃                  dT̃/dt = (u₂ − T̃)/τ_T
//! ```
//!
//! State x = [x, y, z, φ, θ, vx, vy, vz, φ_c, θ_c, T̃] (T̃ is the deviation of the
//! normalized thrust from hover), control u = [φ̇_c, θ̇_c, T̃_c]. The commanded angles
//! are states and their rates are controls, so the MPC can weigh both.
//!
//! Outputs: gimbaled y_G = [x, y, z, φ, θ]; fixed camera y_NG = y_G plus the
//! small-angle footprint x_cam ≈ x − z_i θ, y_cam ≈ y + z_i φ, linearized at the
//! altitude z_i of the band the vehicle is in ([`AltitudeBands`]).
//!
//! Dependencies: this module derives its constants from the plant's parameters
//! (`LinearParams::from(&PlantParams)`) and picks the outputs by camera mount; the
//! plant and the camera know nothing of it.

use nalgebra::{DMatrix, SMatrix};

use crate::SettingsError;
use crate::error::positive;
use crate::tracking::camera::CameraMount;
use crate::tracking::plant::PlantParams;

/// Number of states of the linear model.
pub const NX: usize = 11;
/// Number of controls of the linear model.
pub const NU: usize = 3;

/// Indices into the state vector of the linear model.
pub mod ix {
    /// Position east, m.
    pub const X: usize = 0;
    /// Position north, m.
    pub const Y: usize = 1;
    /// Altitude, m.
    pub const Z: usize = 2;
    /// Roll, rad.
    pub const PHI: usize = 3;
    /// Pitch, rad.
    pub const THETA: usize = 4;
    /// Velocity east, m/s.
    pub const VX: usize = 5;
    /// Velocity north, m/s.
    pub const VY: usize = 6;
    /// Vertical velocity, m/s.
    pub const VZ: usize = 7;
    /// Commanded roll, rad.
    pub const PHI_C: usize = 8;
    /// Commanded pitch, rad.
    pub const THETA_C: usize = 9;
    /// Normalized thrust minus hover (T/(m g) − 1).
    pub const THRUST: usize = 10;
}

/// Indices into the control vector of the linear model.
pub mod iu {
    /// Commanded roll rate, rad/s.
    pub const PHI_C_RATE: usize = 0;
    /// Commanded pitch rate, rad/s.
    pub const THETA_C_RATE: usize = 1;
    /// Commanded normalized thrust minus hover.
    pub const THRUST_C: usize = 2;
}

/// Continuous-time state matrix.
pub type MatA = SMatrix<f64, NX, NX>;
/// Continuous-time input matrix.
pub type MatB = SMatrix<f64, NX, NU>;

/// Physical constants the linear model depends on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearParams {
    /// Gravitational acceleration, m/s².
    pub g_m_s2: f64,
    /// Induced-drag coefficient along I_B, s/m.
    pub c_dx_s_m: f64,
    /// Induced-drag coefficient along J_B, s/m.
    pub c_dy_s_m: f64,
    /// Roll lag time constant, s.
    pub tau_roll_s: f64,
    /// Pitch lag time constant, s.
    pub tau_pitch_s: f64,
    /// Thrust lag time constant, s.
    pub tau_thrust_s: f64,
}

impl Default for LinearParams {
    /// The constants of the default plant.
    fn default() -> Self {
        Self::from(&PlantParams::default())
    }
}

impl From<&PlantParams> for LinearParams {
    /// The constants of the linearization of the plant `p`.
    fn from(p: &PlantParams) -> Self {
        Self {
            g_m_s2: p.g_m_s2,
            c_dx_s_m: p.c_dx_s_m,
            c_dy_s_m: p.c_dy_s_m,
            tau_roll_s: p.tau_roll_s,
            tau_pitch_s: p.tau_pitch_s,
            tau_thrust_s: p.tau_thrust_s,
        }
    }
}

impl LinearParams {
    /// Checks every field.
    pub fn validate(&self) -> Result<(), SettingsError> {
        positive("g_m_s2", self.g_m_s2)?;
        crate::error::non_negative("c_dx_s_m", self.c_dx_s_m)?;
        crate::error::non_negative("c_dy_s_m", self.c_dy_s_m)?;
        positive("tau_roll_s", self.tau_roll_s)?;
        positive("tau_pitch_s", self.tau_pitch_s)?;
        positive("tau_thrust_s", self.tau_thrust_s)
    }

    /// The continuous-time A matrix (11×11).
    #[must_use]
    pub fn a(&self) -> MatA {
        let g = self.g_m_s2;
        let mut a = MatA::zeros();
        a[(ix::X, ix::VX)] = 1.0;
        a[(ix::Y, ix::VY)] = 1.0;
        a[(ix::Z, ix::VZ)] = 1.0;
        a[(ix::PHI, ix::PHI)] = -1.0 / self.tau_roll_s;
        a[(ix::PHI, ix::PHI_C)] = 1.0 / self.tau_roll_s;
        a[(ix::THETA, ix::THETA)] = -1.0 / self.tau_pitch_s;
        a[(ix::THETA, ix::THETA_C)] = 1.0 / self.tau_pitch_s;
        a[(ix::VX, ix::THETA)] = g;
        a[(ix::VX, ix::VX)] = -g * self.c_dx_s_m;
        a[(ix::VY, ix::PHI)] = -g;
        a[(ix::VY, ix::VY)] = -g * self.c_dy_s_m;
        a[(ix::VZ, ix::THRUST)] = g;
        a[(ix::THRUST, ix::THRUST)] = -1.0 / self.tau_thrust_s;
        a
    }

    /// The continuous-time B matrix (11×3).
    #[must_use]
    pub fn b(&self) -> MatB {
        let mut b = MatB::zeros();
        b[(ix::PHI_C, iu::PHI_C_RATE)] = 1.0;
        b[(ix::THETA_C, iu::THETA_C_RATE)] = 1.0;
        b[(ix::THRUST, iu::THRUST_C)] = 1.0 / self.tau_thrust_s;
        b
    }
}

/// Number of outputs for a camera mount: 5 gimbaled, 7 fixed.
#[must_use]
pub fn output_count(mount: &CameraMount) -> usize {
    if mount.is_gimbaled() { 5 } else { 7 }
}

/// The output matrix C (5×11 gimbaled, 7×11 fixed). For the fixed camera the
/// footprint rows are linearized at altitude `z_band_m`.
#[must_use]
pub fn output_matrix(mount: &CameraMount, z_band_m: f64) -> DMatrix<f64> {
    let ny = output_count(mount);
    let mut c = DMatrix::zeros(ny, NX);
    for i in 0..5 {
        c[(i, i)] = 1.0;
    }
    if ny == 7 {
        // x_cam ≈ x − z_i θ, y_cam ≈ y + z_i φ.
        c[(5, ix::X)] = 1.0;
        c[(5, ix::THETA)] = -z_band_m;
        c[(6, ix::Y)] = 1.0;
        c[(6, ix::PHI)] = z_band_m;
    }
    c
}

/// A discrete-time model x⁺ = A_d x + B_d u under a zero-order hold.
#[derive(Debug, Clone, PartialEq)]
pub struct Discrete {
    /// Discrete state matrix.
    pub a: DMatrix<f64>,
    /// Discrete input matrix.
    pub b: DMatrix<f64>,
    /// Sample period, s.
    pub dt_s: f64,
}

/// Zero-order-hold discretization of (A, B) with period `dt_s`: the matrix
/// exponential of the augmented matrix [[A, B], [0, 0]]·dt, whose top blocks are
/// A_d = e^{A dt} and B_d = ∫₀^dt e^{A s} ds B.
#[must_use]
pub fn zoh(a: &DMatrix<f64>, b: &DMatrix<f64>, dt_s: f64) -> Discrete {
    let n = a.nrows();
    let m = b.ncols();
    let mut aug = DMatrix::zeros(n + m, n + m);
    aug.view_mut((0, 0), (n, n)).copy_from(&(a * dt_s));
    aug.view_mut((0, n), (n, m)).copy_from(&(b * dt_s));
    let e = expm(&aug);
    Discrete {
        a: e.view((0, 0), (n, n)).into_owned(),
        b: e.view((0, n), (n, m)).into_owned(),
        dt_s,
    }
}

/// Matrix exponential by scaling and squaring with a degree-13 Padé approximant
/// (Higham 2005, "The scaling and squaring method for the matrix exponential
/// revisited"), accurate to roughly machine precision for the well-scaled matrices
/// used here.
#[must_use]
pub fn expm(a: &DMatrix<f64>) -> DMatrix<f64> {
    #[rustfmt::skip]
    const B: [f64; 14] = [
        64764752532480000.0, 32382376266240000.0, 7771770303897600.0,
        1187353796428800.0, 129060195264000.0, 10559470521600.0,
        670442572800.0, 33522128640.0, 1323241920.0,
        40840800.0, 960960.0, 16380.0, 182.0, 1.0,
    ];
    const THETA_13: f64 = 5.371920351148152;
    let n = a.nrows();
    let norm1 =
        (0..n).map(|j| a.column(j).iter().map(|v| v.abs()).sum::<f64>()).fold(0.0, f64::max);
    let s = if norm1 > THETA_13 { (norm1 / THETA_13).log2().ceil() as i32 } else { 0 };
    let a = a * 2f64.powi(-s);
    let id = DMatrix::<f64>::identity(n, n);
    let a2 = &a * &a;
    let a4 = &a2 * &a2;
    let a6 = &a4 * &a2;
    let u_inner = &a6 * (&a6 * B[13] + &a4 * B[11] + &a2 * B[9])
        + &a6 * B[7]
        + &a4 * B[5]
        + &a2 * B[3]
        + &id * B[1];
    let u = &a * u_inner;
    let v = &a6 * (&a6 * B[12] + &a4 * B[10] + &a2 * B[8])
        + &a6 * B[6]
        + &a4 * B[4]
        + &a2 * B[2]
        + &id * B[0];
    let p = &v + &u;
    let q = &v - &u;
    let mut r = q.lu().solve(&p).expect("Padé denominator is nonsingular for scaled matrices");
    for _ in 0..s {
        r = &r * &r;
    }
    r
}

/// Ten (by default) logarithmically spaced altitude bands between the minimum
/// altitude and the ceiling. The controller precomputes one set of MPC matrices per
/// band and uses the band containing the current altitude; a band is linearized at
/// its geometric center.
#[derive(Debug, Clone, PartialEq)]
pub struct AltitudeBands {
    edges_m: Vec<f64>,
}

impl AltitudeBands {
    /// `count` bands with log-spaced edges from `z_min_m` to `z_max_m`.
    pub fn new(z_min_m: f64, z_max_m: f64, count: usize) -> Result<Self, SettingsError> {
        positive("z_min_m", z_min_m)?;
        if !(z_max_m.is_finite() && z_max_m > z_min_m) {
            return Err(SettingsError::new(
                "z_ceiling_m",
                z_max_m,
                "must be finite and above z_min_m",
            ));
        }
        if count == 0 {
            return Err(SettingsError::new("altitude_bands", count, "must be at least 1"));
        }
        let ratio = (z_max_m / z_min_m).ln();
        let edges_m =
            (0..=count).map(|i| z_min_m * (ratio * i as f64 / count as f64).exp()).collect();
        Ok(Self { edges_m })
    }

    /// Number of bands.
    #[must_use]
    pub fn len(&self) -> usize {
        self.edges_m.len() - 1
    }

    /// Always false: there is at least one band.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Band edges, m (len + 1 values, increasing).
    #[must_use]
    pub fn edges_m(&self) -> &[f64] {
        &self.edges_m
    }

    /// Geometric center of band `i`, m.
    #[must_use]
    pub fn center_m(&self, i: usize) -> f64 {
        (self.edges_m[i] * self.edges_m[i + 1]).sqrt()
    }

    /// The band containing altitude `z_m` (altitudes outside map to the end bands).
    #[must_use]
    pub fn band_of(&self, z_m: f64) -> usize {
        let n = self.len();
        // First edge above z, minus one; NaN maps to band 0.
        self.edges_m[1..n].iter().take_while(|&&e| z_m >= e).count()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn zoh_double_integrator_matches_closed_form() {
        // ẋ = v, v̇ = u: A_d = [[1, h], [0, 1]], B_d = [h²/2, h]. Tolerance 1e-14.
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, 0.0, 0.0]);
        let b = DMatrix::from_row_slice(2, 1, &[0.0, 1.0]);
        for h in [0.01, 0.2, 1.0, 7.5] {
            let d = zoh(&a, &b, h);
            assert_relative_eq!(
                d.a,
                DMatrix::from_row_slice(2, 2, &[1.0, h, 0.0, 1.0]),
                epsilon = 1e-14,
                max_relative = 1e-14
            );
            assert_relative_eq!(
                d.b,
                DMatrix::from_row_slice(2, 1, &[h * h / 2.0, h]),
                epsilon = 1e-14,
                max_relative = 1e-13
            );
        }
    }

    #[test]
    fn zoh_first_order_lag_matches_closed_form() {
        // ẋ = (u − x)/τ: A_d = e^{−h/τ}, B_d = 1 − e^{−h/τ}. Relative tolerance 1e-13.
        for tau in [0.01, 0.08, 0.15, 3.0] {
            let a = DMatrix::from_element(1, 1, -1.0 / tau);
            let b = DMatrix::from_element(1, 1, 1.0 / tau);
            let h = 0.2;
            let d = zoh(&a, &b, h);
            let e = (-h / tau).exp();
            assert_relative_eq!(d.a[(0, 0)], e, max_relative = 1e-13, epsilon = 1e-300);
            assert_relative_eq!(d.b[(0, 0)], 1.0 - e, max_relative = 1e-13);
        }
    }

    #[test]
    fn zoh_of_the_tracking_model_matches_the_reference_case() {
        // The discrete matrices of fixtures/mpc/qp_case_gimbaled.json were computed
        // independently (scipy) for the spec's parameters (τ_φ = τ_θ = 0.15 s, τ_T =
        // 0.08 s, c_d = 0.03 s/m; the defaults before they were identified from the
        // rigid body); 1e-12 absolute.
        let text = uavtrack_fixtures::read("mpc/qp_case_gimbaled.json");
        let case: serde_json::Value = serde_json::from_str(&text).unwrap();
        let p = LinearParams::from(&PlantParams {
            tau_roll_s: 0.15,
            tau_pitch_s: 0.15,
            tau_thrust_s: 0.08,
            c_dx_s_m: 0.03,
            c_dy_s_m: 0.03,
            ..PlantParams::default()
        });
        let a = DMatrix::from_row_slice(NX, NX, p.a().transpose().as_slice());
        let b = DMatrix::from_row_slice(NX, NU, p.b().transpose().as_slice());
        let d = zoh(&a, &b, 0.2);
        for (i, row) in case["Ad"].as_array().unwrap().iter().enumerate() {
            for (j, v) in row.as_array().unwrap().iter().enumerate() {
                assert!((d.a[(i, j)] - v.as_f64().unwrap()).abs() < 1e-12, "Ad[{i},{j}]");
            }
        }
        for (i, row) in case["Bd"].as_array().unwrap().iter().enumerate() {
            for (j, v) in row.as_array().unwrap().iter().enumerate() {
                assert!((d.b[(i, j)] - v.as_f64().unwrap()).abs() < 1e-12, "Bd[{i},{j}]");
            }
        }
    }

    #[test]
    fn expm_of_rotation_generator_is_rotation() {
        // exp([[0, −w], [w, 0]]) = [[cos w, −sin w], [sin w, cos w]]; large w exercises
        // the squaring phase. Tolerance 1e-12.
        for w in [0.3, 2.0, 40.0] {
            let a = DMatrix::from_row_slice(2, 2, &[0.0, -w, w, 0.0]);
            let e = expm(&a);
            let r = DMatrix::from_row_slice(2, 2, &[w.cos(), -w.sin(), w.sin(), w.cos()]);
            assert_relative_eq!(e, r, epsilon = 1e-12);
        }
    }

    #[test]
    fn bands_are_log_spaced_and_lookup_is_consistent() {
        let bands = AltitudeBands::new(10.0, 120.0, 10).unwrap();
        assert_eq!(bands.len(), 10);
        let e = bands.edges_m();
        assert_relative_eq!(e[0], 10.0, max_relative = 1e-15);
        assert_relative_eq!(e[10], 120.0, max_relative = 1e-14);
        let r = e[1] / e[0];
        for w in e.windows(2) {
            assert_relative_eq!(w[1] / w[0], r, max_relative = 1e-12);
        }
        assert_eq!(bands.band_of(5.0), 0);
        assert_eq!(bands.band_of(10.0), 0);
        assert_eq!(bands.band_of(500.0), 9);
        for i in 0..10 {
            assert_eq!(bands.band_of(bands.center_m(i)), i);
        }
        assert!(AltitudeBands::new(10.0, 5.0, 10).is_err());
    }
}
