//! The MPC's settings, errors and results: cost weights, limits, horizon and solver
//! settings, the step status, the plan.

use nalgebra::{DMatrix, DVector};

use crate::SettingsError;
use crate::error::{non_negative, positive};
use crate::qp::{ActiveSetSettings, ClarabelSettings, QpFailure, QpSetupError};
use crate::tracking::linear::NU;

/// Diagonal cost weights.
#[derive(Debug, Clone, PartialEq)]
pub struct MpcWeights {
    /// Weight of each output (length ny; default, gimbaled: [1, 1, 0.5, 5, 5]).
    pub q: Vec<f64>,
    /// Weight of each control [φ̇_c, θ̇_c, T̃_c] (default [20, 20, 1]).
    pub r: [f64; NU],
}

impl Default for MpcWeights {
    fn default() -> Self {
        Self { q: vec![1.0, 1.0, 0.5, 5.0, 5.0], r: [20.0, 20.0, 1.0] }
    }
}

impl MpcWeights {
    /// Checks every weight: output weights finite and ≥ 0, control weights finite
    /// and > 0 (which keeps H positive definite).
    pub fn validate(&self) -> Result<(), SettingsError> {
        for &q in &self.q {
            non_negative("q", q)?;
        }
        for &r in &self.r {
            positive("r", r)?;
        }
        Ok(())
    }
}

/// Limits enforced at every step of the horizon.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MpcLimits {
    /// Bound on |φ_c| and |θ_c|, rad (default 30° = 0.5236).
    pub tilt_max_rad: f64,
    /// Minimum total normalized thrust, hover = 1 (default 0.3).
    pub thrust_min: f64,
    /// Maximum total normalized thrust, hover = 1 (default 2.0).
    pub thrust_max: f64,
    /// Bound on |φ̇_c| and |θ̇_c|, rad/s (default 1.0).
    pub rate_max_rad_s: f64,
}

impl Default for MpcLimits {
    fn default() -> Self {
        Self {
            tilt_max_rad: 30f64.to_radians(),
            thrust_min: 0.3,
            thrust_max: 2.0,
            rate_max_rad_s: 1.0,
        }
    }
}

impl MpcLimits {
    /// Checks every field: 0 < tilt_max < π/2, 0 ≤ thrust_min < 1 < thrust_max
    /// (hover must be allowed), rate_max > 0.
    pub fn validate(&self) -> Result<(), SettingsError> {
        positive("tilt_max_rad", self.tilt_max_rad)?;
        if self.tilt_max_rad >= std::f64::consts::FRAC_PI_2 {
            return Err(SettingsError::new("tilt_max_rad", self.tilt_max_rad, "must be < π/2"));
        }
        non_negative("thrust_min", self.thrust_min)?;
        if self.thrust_min >= 1.0 {
            return Err(SettingsError::new(
                "thrust_min",
                self.thrust_min,
                "must be < 1 (hover thrust)",
            ));
        }
        if !(self.thrust_max.is_finite() && self.thrust_max > 1.0) {
            return Err(SettingsError::new(
                "thrust_max",
                self.thrust_max,
                "must be finite and > 1 (hover thrust)",
            ));
        }
        positive("rate_max_rad_s", self.rate_max_rad_s)
    }
}

/// Horizon and solver settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MpcSettings {
    /// Horizon length K, steps (default 25).
    pub horizon_steps: usize,
    /// Tolerance on every constraint row, in the row's unit (rad, normalized thrust, rad/s) (default 1e-9).
    pub feasibility_tol: f64,
    /// Accepted negative multiplier, relative to the largest multiplier (default 1e-9).
    pub multiplier_tol: f64,
    /// Solve with the dense dual active-set method first, Clarabel only if it fails (default true).
    pub active_set_enable: bool,
    /// Iteration limit of the active-set method, rows added plus rows dropped (default 1000).
    pub active_set_max_iter: u32,
    /// Rows with at most this slack under the shifted previous plan form the warm-start set (default 1e-3).
    pub warm_start_slack_tol: f64,
    /// Clarabel's gap and feasibility tolerances (default 1e-10).
    pub clarabel_tol: f64,
    /// Clarabel's iteration limit (default 200).
    pub clarabel_max_iter: u32,
}

impl Default for MpcSettings {
    fn default() -> Self {
        Self {
            horizon_steps: 25,
            feasibility_tol: 1e-9,
            multiplier_tol: 1e-9,
            active_set_enable: true,
            active_set_max_iter: 1000,
            warm_start_slack_tol: 1e-3,
            clarabel_tol: 1e-10,
            clarabel_max_iter: 200,
        }
    }
}

impl MpcSettings {
    /// Checks every field.
    pub fn validate(&self) -> Result<(), SettingsError> {
        if self.horizon_steps == 0 {
            return Err(SettingsError::new("horizon_steps", 0, "must be at least 1"));
        }
        positive("feasibility_tol", self.feasibility_tol)?;
        non_negative("multiplier_tol", self.multiplier_tol)?;
        if self.active_set_max_iter == 0 {
            return Err(SettingsError::new("active_set_max_iter", 0, "must be at least 1"));
        }
        non_negative("warm_start_slack_tol", self.warm_start_slack_tol)?;
        positive("clarabel_tol", self.clarabel_tol)?;
        if self.clarabel_max_iter == 0 {
            return Err(SettingsError::new("clarabel_max_iter", 0, "must be at least 1"));
        }
        Ok(())
    }

    /// The settings of the dual active-set solver.
    #[must_use]
    pub fn active_set(&self) -> ActiveSetSettings {
        ActiveSetSettings {
            feasibility_tol: self.feasibility_tol,
            multiplier_tol: self.multiplier_tol,
            max_iter: self.active_set_max_iter,
            warm_start_slack_tol: self.warm_start_slack_tol,
        }
    }

    /// The settings of the Clarabel solver.
    #[must_use]
    pub fn clarabel(&self) -> ClarabelSettings {
        ClarabelSettings { tol: self.clarabel_tol, max_iter: self.clarabel_max_iter }
    }
}

/// Why [`CondensedMpc::new`] refused its inputs.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MpcError {
    /// A weight, limit or setting is out of range.
    #[error(transparent)]
    Settings(#[from] SettingsError),
    /// A matrix or vector has the wrong size.
    #[error("{what} has shape {got}, expected {expected}")]
    Shape {
        /// Which input.
        what: &'static str,
        /// The size required.
        expected: String,
        /// The size given.
        got: String,
    },
    /// A model matrix holds NaN or infinity.
    #[error("{what} is not finite")]
    NonFinite {
        /// Which input.
        what: &'static str,
    },
    /// H is not numerically positive definite (Cholesky failed).
    #[error("the QP Hessian is not positive definite")]
    NotPositiveDefinite,
    /// The QP layer refused the matrices for another reason.
    #[error("QP setup: {0}")]
    Qp(QpSetupError),
}

impl From<QpSetupError> for MpcError {
    fn from(e: QpSetupError) -> Self {
        match e {
            QpSetupError::NotPositiveDefinite => Self::NotPositiveDefinite,
            other => Self::Qp(other),
        }
    }
}

/// Why a step fell back to the safe command.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FallbackReason {
    /// x₀, Y_R or the previous plan had the wrong length or non-finite values.
    InvalidInput,
    /// The constraints cannot all be met (e.g. the current commanded tilt is
    /// beyond what the rate limit can bring back inside tilt_max in one step).
    Infeasible,
    /// The solver hit its iteration limit.
    IterationLimit,
    /// The solver reported a numerical failure or returned non-finite values.
    Numerical,
}

/// How a step ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MpcStatus {
    /// The unconstrained optimum satisfies every constraint (fast path).
    Unconstrained,
    /// A constraint is active and the QP was solved.
    Constrained,
    /// Both solvers failed; `u` is the shifted previous plan, or hover (zeros).
    Fallback {
        /// What went wrong.
        reason: FallbackReason,
    },
}

/// Which method produced a solution.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum QpMethod {
    /// The unconstrained closed form (cached Cholesky factor).
    Unconstrained,
    /// The dense dual active-set method.
    ActiveSet,
    /// Clarabel, with its active set polished to an exact KKT solve (corrected by
    /// dual active-set iterations where Clarabel left a nearly degenerate row
    /// unresolved).
    ClarabelPolished,
    /// Clarabel's own solution (the polish did not verify).
    Clarabel,
    /// No solution: a fallback command.
    None,
}

/// The result of one MPC step.
#[derive(Debug, Clone, PartialEq)]
pub struct MpcSolution {
    /// The plan U = [u₀; …; u_{K−1}] (3K), u = [φ̇_c, θ̇_c, T̃_c].
    pub u: DVector<f64>,
    /// How the step ended.
    pub status: MpcStatus,
    /// Which method produced `u`.
    pub method: QpMethod,
    /// Number of constraint rows active at the solution.
    pub active_constraints: usize,
    /// Solver iterations (active-set rows added and dropped, or Clarabel iterations).
    pub iterations: u32,
    /// The full cost J = (Y − Y_R)ᵀ Q̄ (Y − Y_R) + Uᵀ R̄ U of `u` (the QP objective
    /// ½UᵀHU + fᵀU plus its constant term); `None` on fallback.
    pub objective: Option<f64>,
    /// Multipliers of the 10K constraint rows (zeros for inactive rows and on fallback).
    pub multipliers: DVector<f64>,
}

impl MpcSolution {
    /// The first control u₀ = [φ̇_c, θ̇_c, T̃_c], the one to apply.
    #[must_use]
    pub fn first_control(&self) -> [f64; NU] {
        [self.u[0], self.u[1], self.u[2]]
    }
}

/// The QP of one step, for tests and diagnostics: minimize ½UᵀHU + fᵀU subject to
/// A_in U ≤ b_in.
#[derive(Debug, Clone, PartialEq)]
pub struct QpData {
    /// Hessian H (3K × 3K).
    pub h: DMatrix<f64>,
    /// Linear term f (3K).
    pub f: DVector<f64>,
    /// Constraint matrix A_in (10K × 3K).
    pub a_ineq: DMatrix<f64>,
    /// Constraint bounds b_in (10K).
    pub b_ineq: DVector<f64>,
}

impl From<QpFailure> for FallbackReason {
    fn from(f: QpFailure) -> Self {
        match f {
            QpFailure::Infeasible => Self::Infeasible,
            QpFailure::IterationLimit => Self::IterationLimit,
            QpFailure::Numerical => Self::Numerical,
            QpFailure::BadInput => Self::InvalidInput,
        }
    }
}
