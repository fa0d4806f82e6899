//! The condensed linear MPC (`docs/tracking.md` §9, paper Sec. II.E) with box limits on the
//! commanded attitude, the thrust and the command rates, solved as a dense QP.
//!
//! Over a horizon of K steps the stacked controls U = [u₀; …; u_{K−1}] (3K) predict
//! the outputs at steps 1..K as
//!
//! ```text
//! Y = K_ca x₀ + K_cab U,   K_ca = [C A; C A²; …; C A^K],
//! K_cab[j, l] = C A^(j−l) B  for l ≤ j (block lower-triangular, zero-based blocks)
//! ```
//!
//! and the cost J = (Y − Y_R)ᵀ Q̄ (Y − Y_R) + Uᵀ R̄ U (Q̄, R̄ diagonal, repeating the
//! per-output weights q and per-control weights r) becomes the QP
//!
//! ```text
//! minimize ½ Uᵀ H U + fᵀ U   subject to   A_in U ≤ b_in
//! H = 2 (K_cabᵀ Q̄ K_cab + R̄),   f = 2 K_cabᵀ Q̄ (K_ca x₀ − Y_R)
//! ```
//!
//! The constraint rows (10K of them) are, in this order: the upper bounds of
//! [φ_c, θ_c, T̃] (states 8, 9, 10) at steps 1..K (3 per step; tilt_max, tilt_max,
//! thrust_max − 1), the same lower bounds negated, the upper bounds of [φ̇_c, θ̇_c]
//! (controls 0, 1) at steps 0..K−1 (rate_max), and those lower bounds negated. The
//! state rows come from the same condensed prediction with the selection S of states
//! 8–10 in place of C: X_S = S_ca x₀ + S_cab U. T̃ is the deviation of the normalized
//! thrust from hover, so the total thrust is 1 + T̃.
//!
//! Solving. Everything that depends only on the altitude band is computed once in
//! [`CondensedMpc::new`]: H and its Cholesky factor, the map from the free-response
//! output error K_ca x₀ − Y_R to f, the distinct constraint rows D (each row of A_in is
//! ± a row of D), H⁻¹ Dᵀ and the Gram matrix G = D H⁻¹ Dᵀ. The QP is split into its
//! independent blocks (variables coupled neither through H nor through a shared row;
//! found exactly from the zero pattern): for the hover model the roll (φ̇_c), pitch
//! (θ̇_c) and thrust (T̃_c) channels do not couple, so each step solves three small QPs
//! (25 variables each). Any model that couples them simply gives fewer, larger blocks.
//! A step then
//!
//! 1. computes the unconstrained optimum U* = −H⁻¹ f with the cached factor; if it
//!    satisfies every row it is the constrained optimum too ([`MpcStatus::Unconstrained`]);
//! 2. otherwise runs a dense dual active-set method (Goldfarb–Idnani in the dual,
//!    working only with G and an LDLᵀ factor of the active block, updated as rows
//!    enter and leave), started from U* or warm-started from the rows active in the
//!    shifted previous plan; its result is an exact solve of the KKT system of the
//!    final active set, refined once and verified (feasibility, multiplier signs);
//! 3. if that fails, solves the QP with Clarabel (interior point) and polishes the
//!    result: the rows with multiplier above slack are taken as the active set, whose
//!    equality-constrained KKT system is solved exactly and verified (if a nearly
//!    degenerate row makes that set slightly wrong, dual active-set iterations started
//!    from it correct it); if the polish does not verify, Clarabel's own solution is
//!    returned ([`QpMethod::Clarabel`]);
//! 4. if Clarabel fails too, returns a [`MpcStatus::Fallback`] command: the previous
//!    plan shifted by one step (last step repeated), else hover (all zeros).
//!
//! Nothing here panics on bad numbers: non-finite inputs give a fallback with
//! [`FallbackReason::InvalidInput`].

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT::NonnegativeConeT,
};
use nalgebra::{Cholesky, DMatrix, DVector};

use crate::SettingsError;
use crate::error::{non_negative, positive};
use crate::linear::{Discrete, NU, NX, ix};

/// Number of state rows constrained per step (φ_c, θ_c, T̃).
const NS: usize = 3;
/// Number of rate rows constrained per step (φ̇_c, θ̇_c).
const NR: usize = 2;
/// The constrained states, in row order.
const STATE_ROWS: [usize; NS] = [ix::PHI_C, ix::THETA_C, ix::THRUST];
/// A candidate row whose Schur complement is below this fraction of its Gram diagonal
/// is treated as linearly dependent on the active rows.
const DEPENDENCE_TOL: f64 = 1e-11;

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
    /// ½UᵀHU + fᵀU plus its constant term); NaN on fallback.
    pub objective: f64,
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

/// Reasons the QP solvers stop without a solution (internal).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum QpFailure {
    Infeasible,
    IterationLimit,
    Numerical,
}

impl From<QpFailure> for FallbackReason {
    fn from(f: QpFailure) -> Self {
        match f {
            QpFailure::Infeasible => Self::Infeasible,
            QpFailure::IterationLimit => Self::IterationLimit,
            QpFailure::Numerical => Self::Numerical,
        }
    }
}

/// The LDLᵀ factor of the Gram block of the active rows, and the rows themselves.
#[derive(Debug, Clone)]
struct ActiveSet {
    /// Row stride of `l` (maximum number of active rows).
    cap: usize,
    /// Unit lower-triangular L, row-major (`l[i * cap + j]`, j < i).
    l: Vec<f64>,
    /// Diagonal D.
    d: Vec<f64>,
    /// Active distinct rows (local index), in factor order.
    base: Vec<usize>,
    /// Their signs: +1 for the upper bound, −1 for the lower bound.
    sign: Vec<f64>,
    /// Their multipliers.
    lam: Vec<f64>,
    /// Whether a distinct row (either bound) is active.
    is_active: Vec<bool>,
}

impl ActiveSet {
    fn new(cap: usize, n_base: usize) -> Self {
        Self {
            cap,
            l: vec![0.0; cap * cap],
            d: Vec::with_capacity(cap),
            base: Vec::with_capacity(cap),
            sign: Vec::with_capacity(cap),
            lam: Vec::with_capacity(cap),
            is_active: vec![false; n_base],
        }
    }

    fn len(&self) -> usize {
        self.base.len()
    }

    fn clear(&mut self) {
        self.d.clear();
        self.base.clear();
        self.sign.clear();
        self.lam.clear();
        self.is_active.fill(false);
    }

    /// x ← L⁻¹ x (first `len` entries).
    fn forward(&self, x: &mut [f64]) {
        for i in 1..self.len() {
            let (done, rest) = x.split_at_mut(i);
            rest[0] -= dot(&self.l[i * self.cap..i * self.cap + i], done);
        }
    }

    /// x ← L⁻ᵀ x (first `len` entries).
    fn backward(&self, x: &mut [f64]) {
        for r in (1..self.len()).rev() {
            let xr = x[r];
            if xr != 0.0 {
                axpy(-xr, &self.l[r * self.cap..r * self.cap + r], &mut x[..r]);
            }
        }
    }

    /// x ← (L D Lᵀ)⁻¹ x.
    fn solve(&self, x: &mut [f64]) {
        self.forward(x);
        for (xi, di) in x.iter_mut().zip(&self.d) {
            *xi /= di;
        }
        self.backward(x);
    }

    /// Appends distinct row `r` with sign `sign`, L row `l_row` (= D⁻¹L⁻¹m), pivot
    /// `d_new` and multiplier `lam`.
    fn push(&mut self, r: usize, sign: f64, l_row: &[f64], d_new: f64, lam: f64) {
        let q = self.len();
        self.l[q * self.cap..q * self.cap + q].copy_from_slice(&l_row[..q]);
        self.d.push(d_new);
        self.base.push(r);
        self.sign.push(sign);
        self.lam.push(lam);
        self.is_active[r] = true;
    }

    /// Removes the active row at position `k`, updating the factor (a rank-one
    /// LDLᵀ update of the trailing block, Gill–Golub–Murray–Saunders method C1).
    fn remove(&mut self, k: usize, w: &mut Vec<f64>) {
        let q = self.len();
        let cap = self.cap;
        w.clear();
        w.extend((k + 1..q).map(|i| self.l[i * cap + k]));
        let mut alpha = self.d[k];
        for i in k + 1..q {
            let src = i * cap;
            let dst = (i - 1) * cap;
            self.l.copy_within(src..src + k, dst);
            self.l.copy_within(src + k + 1..src + i, dst + k);
        }
        self.is_active[self.base[k]] = false;
        self.d.remove(k);
        self.base.remove(k);
        self.sign.remove(k);
        self.lam.remove(k);
        let q = q - 1;
        for j in k..q {
            let p = w[j - k];
            if p == 0.0 {
                continue;
            }
            let dj = self.d[j];
            let dn = dj + alpha * p * p;
            let beta = p * alpha / dn;
            alpha = dj * alpha / dn;
            self.d[j] = dn;
            for r in j + 1..q {
                let lr = &mut self.l[r * cap + j];
                w[r - k] -= p * *lr;
                *lr += beta * w[r - k];
            }
        }
    }
}

/// Dot product with four accumulators (lets the compiler vectorize).
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut acc = [0.0; 4];
    let ca = a.chunks_exact(4);
    let cb = b.chunks_exact(4);
    let tail: f64 = ca.remainder().iter().zip(cb.remainder()).map(|(x, y)| x * y).sum();
    for (x, y) in ca.zip(cb) {
        for t in 0..4 {
            acc[t] += x[t] * y[t];
        }
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

/// y ← y + a x.
fn axpy(a: f64, x: &[f64], y: &mut [f64]) {
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi += a * xi;
    }
}

/// A sparse matrix holding the nonzero entries of a dense one (exact zeros
/// dropped), row by row as runs of consecutive columns, so that products use
/// contiguous dot products. Products equal the dense ones up to summation order.
#[derive(Debug, Clone)]
struct Csr {
    /// Runs of row r: `runs[ptr[r]..ptr[r + 1]]`.
    ptr: Vec<usize>,
    /// (first column, offset into `val`, length).
    runs: Vec<(usize, usize, usize)>,
    val: Vec<f64>,
}

impl Csr {
    fn from_dense(m: &DMatrix<f64>) -> Self {
        let mut ptr = Vec::with_capacity(m.nrows() + 1);
        let mut runs = Vec::new();
        let mut val = Vec::new();
        ptr.push(0);
        for i in 0..m.nrows() {
            let mut j = 0;
            while j < m.ncols() {
                if m[(i, j)] == 0.0 {
                    j += 1;
                    continue;
                }
                let (c0, v0) = (j, val.len());
                while j < m.ncols() && m[(i, j)] != 0.0 {
                    val.push(m[(i, j)]);
                    j += 1;
                }
                runs.push((c0, v0, j - c0));
            }
            ptr.push(runs.len());
        }
        Self { ptr, runs, val }
    }

    fn row_dot(&self, r: usize, x: &[f64]) -> f64 {
        let mut sum = 0.0;
        for &(c, v, len) in &self.runs[self.ptr[r]..self.ptr[r + 1]] {
            sum += if len < 4 {
                self.val[v..v + len].iter().zip(&x[c..c + len]).map(|(a, b)| a * b).sum()
            } else {
                dot(&self.val[v..v + len], &x[c..c + len])
            };
        }
        sum
    }

    /// out ← beta·out + M x.
    fn mul(&self, x: &[f64], out: &mut [f64], beta: f64) {
        for (r, o) in out.iter_mut().enumerate() {
            *o = beta * *o + self.row_dot(r, x);
        }
    }
}

/// One independent block of the QP: the variables coupled (through H or a shared
/// constraint row) to each other and to no one else, with the distinct constraint
/// rows that involve them. For the hover model the roll, pitch and thrust channels
/// are three such blocks.
#[derive(Debug, Clone)]
struct Part {
    /// Global indices of the variables.
    vars: Vec<usize>,
    /// Global indices of the distinct rows.
    base: Vec<usize>,
    /// The distinct rows over the local variables.
    d: Csr,
    /// f of the local variables from the output errors (output-major order):
    /// f_c = 2 (K_cabᵀ Q̄)_c (K_ca x₀ − Y_R).
    f_map: Csr,
    /// The block of H, for the objective.
    h_cc: Csr,
    /// Cholesky factor L of the block of H (H_cc = L Lᵀ), row-major, and the
    /// reciprocals of its diagonal.
    chol_l: Vec<f64>,
    chol_inv_diag: Vec<f64>,
    /// H⁻¹ Dᵀ (nv × nb, column-major so a row's column is contiguous).
    hinv_dt: DMatrix<f64>,
    /// G = D H⁻¹ Dᵀ (nb × nb).
    gram: DMatrix<f64>,
    act: ActiveSet,
    /// Per step: the unconstrained optimum, D U*, D U at the current multipliers,
    /// the bounds lo ≤ D U ≤ hi, and the solution.
    u_star: DVector<f64>,
    f: Vec<f64>,
    d_star: Vec<f64>,
    du: Vec<f64>,
    hi: Vec<f64>,
    lo: Vec<f64>,
    u: Vec<f64>,
    /// Scratch.
    y: Vec<f64>,
    z: Vec<f64>,
    w: Vec<f64>,
    coef: Vec<(usize, f64)>,
}

impl Part {
    fn new(
        h: &DMatrix<f64>,
        d: &DMatrix<f64>,
        f_map: &DMatrix<f64>,
        vars: Vec<usize>,
        base: Vec<usize>,
    ) -> Option<Self> {
        let nv = vars.len();
        let nb = base.len();
        let h_cc = DMatrix::from_fn(nv, nv, |i, j| h[(vars[i], vars[j])]);
        let f_c = DMatrix::from_fn(nv, f_map.ncols(), |i, j| f_map[(vars[i], j)]);
        let h_sp = Csr::from_dense(&h_cc);
        let chol = Cholesky::new(h_cc)?;
        let d_c = DMatrix::from_fn(nb, nv, |i, j| d[(base[i], vars[j])]);
        // V = L⁻¹ Dᵀ, G = Vᵀ V, H⁻¹ Dᵀ = L⁻ᵀ V.
        let l = chol.l();
        let v = l.solve_lower_triangular(&d_c.transpose())?;
        let gram = v.transpose() * &v;
        let gram = (&gram + gram.transpose()) * 0.5;
        let hinv_dt = l.transpose().solve_upper_triangular(&v)?;
        let cap = nv.min(nb);
        let chol_l = (0..nv).flat_map(|i| (0..nv).map(move |j| (i, j))).map(|(i, j)| l[(i, j)]);
        Some(Self {
            d: Csr::from_dense(&d_c),
            f_map: Csr::from_dense(&f_c),
            h_cc: h_sp,
            chol_l: chol_l.collect(),
            chol_inv_diag: (0..nv).map(|i| 1.0 / l[(i, i)]).collect(),
            hinv_dt,
            gram,
            act: ActiveSet::new(cap, nb),
            u_star: DVector::zeros(nv),
            f: vec![0.0; nv],
            d_star: vec![0.0; nb],
            du: vec![0.0; nb],
            hi: vec![0.0; nb],
            lo: vec![0.0; nb],
            u: vec![0.0; nv],
            y: vec![0.0; nv.max(1)],
            z: vec![0.0; nv.max(1)],
            w: Vec::with_capacity(nv),
            coef: Vec::with_capacity(cap + 1),
            vars,
            base,
        })
    }

    /// f, U* = −H_cc⁻¹ f (with the cached factor) and D U* from the output errors
    /// `e` (output-major); returns whether U* meets every bound.
    fn unconstrained(&mut self, e: &[f64], tol: f64) -> bool {
        self.f_map.mul(e, &mut self.f, 0.0);
        let nv = self.vars.len();
        let x = self.u_star.as_mut_slice();
        x.copy_from_slice(&self.f);
        // L y = −f.
        for i in 0..nv {
            let (done, rest) = x.split_at_mut(i);
            rest[0] =
                (-rest[0] - dot(&self.chol_l[i * nv..i * nv + i], done)) * self.chol_inv_diag[i];
        }
        // Lᵀ x = y.
        for r in (0..nv).rev() {
            let xr = x[r] * self.chol_inv_diag[r];
            x[r] = xr;
            axpy(-xr, &self.chol_l[r * nv..r * nv + r], &mut x[..r]);
        }
        self.d.mul(self.u_star.as_slice(), &mut self.d_star, 0.0);
        self.d_star
            .iter()
            .zip(self.hi.iter().zip(&self.lo))
            .all(|(&v, (&hi, &lo))| hi - v >= -tol && v - lo >= -tol)
    }

    /// ½ uᵀ H_cc u + fᵀ u of the local solution `u`.
    fn objective(&self) -> f64 {
        let quad: f64 = (0..self.u.len()).map(|i| self.u[i] * self.h_cc.row_dot(i, &self.u)).sum();
        0.5 * quad + dot(&self.f, &self.u)
    }

    /// Slack of the bound `sign` of distinct row `r` given D U = `du`.
    fn slack(&self, r: usize, sign: f64, du: &[f64]) -> f64 {
        if sign > 0.0 { self.hi[r] - du[r] } else { du[r] - self.lo[r] }
    }

    /// M_jp = σ_j σ_p G[r_j, r_p] for every active row j, into `y`; returns G[r_p, r_p].
    fn gram_column(&mut self, rp: usize, sp: f64) -> f64 {
        let nb = self.gram.nrows();
        let col = &self.gram.as_slice()[rp * nb..(rp + 1) * nb];
        for (j, (&rj, &sj)) in self.act.base.iter().zip(&self.act.sign).enumerate() {
            self.y[j] = sj * sp * col[rj];
        }
        col[rp]
    }

    /// The factor row of candidate (r_p, σ_p) into `z` (D⁻¹L⁻¹m) and its pivot (the
    /// Schur complement: the slack gained per unit of λ_p); also returns M_pp.
    fn candidate(&mut self, rp: usize, sp: f64) -> (f64, f64) {
        let mpp = self.gram_column(rp, sp);
        let q = self.act.len();
        self.act.forward(&mut self.y[..q]);
        let mut d_new = mpp;
        for j in 0..q {
            self.z[j] = self.y[j] / self.act.d[j];
            d_new -= self.y[j] * self.z[j];
        }
        (d_new, mpp)
    }

    /// du ← D U* − Σ σ_j λ_j G[:, r_j] over the active rows and `extra`.
    fn recompute_du(&mut self, extra: Option<(usize, f64, f64)>) {
        let nb = self.gram.nrows();
        let g = self.gram.as_slice();
        self.coef.clear();
        let terms = self.act.base.iter().zip(&self.act.sign).zip(&self.act.lam);
        for ((&r, &s), &l) in terms {
            if l != 0.0 {
                self.coef.push((r, s * l));
            }
        }
        if let Some((r, s, l)) = extra {
            if l != 0.0 {
                self.coef.push((r, s * l));
            }
        }
        self.du.copy_from_slice(&self.d_star);
        let col = |r: usize| &g[r * nb..(r + 1) * nb];
        for chunk in self.coef.chunks(4) {
            if let [(r0, c0), (r1, c1), (r2, c2), (r3, c3)] = *chunk {
                let cols = col(r0).iter().zip(col(r1)).zip(col(r2)).zip(col(r3));
                for (du, (((g0, g1), g2), g3)) in self.du.iter_mut().zip(cols) {
                    *du -= (c0 * g0 + c1 * g1) + (c2 * g2 + c3 * g3);
                }
            } else {
                for &(r, c) in chunk {
                    axpy(-c, col(r), &mut self.du);
                }
            }
        }
    }

    /// The dual active-set method from U* (λ = 0) or from the warm-start rows.
    /// Returns the number of iterations (rows added plus rows dropped).
    fn dual(&mut self, warm: &[(usize, f64)], tol: f64, max_iter: u32) -> Result<u32, QpFailure> {
        self.act.clear();
        let mut iterations = 0u32;
        if !warm.is_empty() {
            iterations += self.warm_start(warm);
        }
        self.recompute_du(None);
        let nb = self.base.len();
        loop {
            // The most violated bound of a row not already active (the other bound of
            // an active row cannot be violated: the bounds are separated).
            let mut best: Option<(usize, f64)> = None;
            let mut best_s = -tol;
            for r in 0..nb {
                if self.act.is_active[r] {
                    continue;
                }
                let s_hi = self.hi[r] - self.du[r];
                let s_lo = self.du[r] - self.lo[r];
                if s_hi < best_s {
                    best_s = s_hi;
                    best = Some((r, 1.0));
                }
                if s_lo < best_s {
                    best_s = s_lo;
                    best = Some((r, -1.0));
                }
            }
            let Some((rp, sp)) = best else {
                return Ok(iterations);
            };
            let mut lam_p = 0.0;
            loop {
                iterations += 1;
                if iterations > max_iter {
                    return Err(QpFailure::IterationLimit);
                }
                let (d_new, mpp) = self.candidate(rp, sp);
                let q = self.act.len();
                // Δλ_W = −L⁻ᵀ (D⁻¹L⁻¹m) keeps the active slacks at zero; y ← −Δλ_W.
                self.y[..q].copy_from_slice(&self.z[..q]);
                self.act.backward(&mut self.y[..q]);
                let s_p = self.slack(rp, sp, &self.du);
                if !(d_new.is_finite() && s_p.is_finite()) {
                    return Err(QpFailure::Numerical);
                }
                // A full factor means the candidate is dependent on the active rows.
                let t_full = if q < self.act.cap && d_new > DEPENDENCE_TOL * mpp {
                    (-s_p / d_new).max(0.0)
                } else {
                    f64::INFINITY
                };
                let mut t_part = f64::INFINITY;
                let mut block = 0;
                for j in 0..q {
                    if self.y[j] > 0.0 {
                        let t = self.act.lam[j] / self.y[j];
                        if t < t_part {
                            t_part = t;
                            block = j;
                        }
                    }
                }
                if t_full.is_infinite() && t_part.is_infinite() {
                    return Err(QpFailure::Infeasible);
                }
                let t = t_full.min(t_part);
                for j in 0..q {
                    self.act.lam[j] -= t * self.y[j];
                }
                lam_p += t;
                if t_full <= t_part {
                    let z = std::mem::take(&mut self.z);
                    self.act.push(rp, sp, &z, d_new, lam_p);
                    self.z = z;
                    self.recompute_du(None);
                    break;
                }
                self.act.remove(block, &mut self.w);
                self.recompute_du(Some((rp, sp, lam_p)));
            }
        }
    }

    /// Appends (r, σ) to the factor unless it is dependent on the active rows;
    /// returns whether it was added.
    fn try_push(&mut self, r: usize, sign: f64) -> bool {
        if self.act.is_active[r] || self.act.len() == self.act.cap {
            return false;
        }
        let (d_new, mpp) = self.candidate(r, sign);
        if d_new > DEPENDENCE_TOL * mpp && d_new.is_finite() {
            let z = std::mem::take(&mut self.z);
            self.act.push(r, sign, &z, d_new, 0.0);
            self.z = z;
            true
        } else {
            false
        }
    }

    /// λ_W = −M_WW⁻¹ s*_W: the multipliers that zero the active slacks, into `y`.
    /// Returns false if they are not finite.
    fn active_multipliers(&mut self) -> bool {
        let q = self.act.len();
        for j in 0..q {
            self.y[j] = -self.slack(self.act.base[j], self.act.sign[j], &self.d_star);
        }
        self.act.solve(&mut self.y[..q]);
        self.y[..q].iter().all(|v| v.is_finite())
    }

    /// Factors the warm-start rows (skipping dependent ones), then drops rows with
    /// negative multipliers until the set is dual feasible. Returns the drops.
    fn warm_start(&mut self, rows: &[(usize, f64)]) -> u32 {
        for &(r, sign) in rows {
            self.try_push(r, sign);
        }
        let mut drops = 0;
        while self.act.len() > 0 {
            if !self.active_multipliers() {
                self.act.clear();
                return drops;
            }
            let q = self.act.len();
            let (mut worst, mut worst_l) = (0, 0.0);
            for j in 0..q {
                if self.y[j] < worst_l {
                    worst_l = self.y[j];
                    worst = j;
                }
            }
            if worst_l >= 0.0 {
                self.act.lam.copy_from_slice(&self.y[..q]);
                break;
            }
            self.act.remove(worst, &mut self.w);
            drops += 1;
        }
        drops
    }

    /// u ← U* − Σ σ_j λ_j H⁻¹ D_{r_j}ᵀ over the active rows.
    fn primal_from_active(&mut self) {
        let nv = self.vars.len();
        let hd = self.hinv_dt.as_slice();
        self.u.copy_from_slice(self.u_star.as_slice());
        let terms = self.act.base.iter().zip(&self.act.sign).zip(&self.act.lam);
        for ((&r, &s), &l) in terms {
            axpy(-s * l, &hd[r * nv..(r + 1) * nv], &mut self.u);
        }
    }

    /// From the final active set: u, one refinement of λ against the exact active
    /// slacks, and verification. Returns false if the result does not verify.
    fn finish(&mut self, tol: f64, multiplier_tol: f64) -> bool {
        self.primal_from_active();
        let q = self.act.len();
        if q > 0 {
            // δλ = −M_WW⁻¹ s_W(u).
            for j in 0..q {
                let r = self.act.base[j];
                let v = self.d.row_dot(r, &self.u);
                self.y[j] = if self.act.sign[j] > 0.0 { v - self.hi[r] } else { self.lo[r] - v };
            }
            self.act.solve(&mut self.y[..q]);
            if self.y[..q].iter().all(|v| v.is_finite()) {
                let old_lam = self.act.lam.clone();
                let old_u = self.u.clone();
                for (l, d) in self.act.lam.iter_mut().zip(&self.y[..q]) {
                    *l += d;
                }
                self.primal_from_active();
                if !self.verify(tol, multiplier_tol) {
                    self.act.lam = old_lam;
                    self.u = old_u;
                }
            }
        }
        self.verify(tol, multiplier_tol)
    }

    /// Primal feasibility of `u` on every row of the part and the signs of the
    /// active multipliers.
    fn verify(&self, tol: f64, multiplier_tol: f64) -> bool {
        if self.u.iter().any(|v| !v.is_finite()) {
            return false;
        }
        let lam_max = self.act.lam.iter().fold(1.0f64, |a, &l| a.max(l.abs()));
        let floor = -multiplier_tol * lam_max;
        if !self.act.lam.iter().all(|&l| l >= floor) {
            return false;
        }
        (0..self.base.len()).all(|r| {
            let v = self.d.row_dot(r, &self.u);
            self.hi[r] - v >= -tol && v - self.lo[r] >= -tol
        })
    }
}

/// Solve-time scratch space of the whole problem, allocated once per instance.
#[derive(Debug, Clone)]
struct Workspace {
    /// f of the current step.
    f: DVector<f64>,
    /// Unconstrained optimum U*.
    u_star: DVector<f64>,
    /// b_in of the current step.
    b: Vec<f64>,
    /// S_ca x₀ (free response of the constrained states).
    sx: Vec<f64>,
    /// K_ca x₀ − Y_R in output-major order (index o K + j for output o at step j+1).
    e0: Vec<f64>,
    /// The shifted previous plan, if any, and the warm-start rows of one block.
    u_warm: Vec<f64>,
    warm: Vec<(usize, f64)>,
}

/// The condensed MPC of one altitude band: all matrices precomputed.
#[derive(Debug, Clone)]
pub struct CondensedMpc {
    k: usize,
    ny: usize,
    limits: MpcLimits,
    settings: MpcSettings,
    q_bar: DVector<f64>,
    k_ca: DMatrix<f64>,
    k_cab: DMatrix<f64>,
    s_ca: DMatrix<f64>,
    s_cab: DMatrix<f64>,
    h: DMatrix<f64>,
    /// K_ca with its rows in output-major order, and S_ca, for the per-step products.
    k_ca_om: Csr,
    s_ca_sp: Csr,
    /// The output weights in output-major order.
    q_om: Vec<f64>,
    /// The independent blocks of the QP. Row i of A_in is ± a row of the distinct
    /// rows D (5K × 3K: S_cab, then the rate selections), each in one block.
    parts: Vec<Part>,
    /// For each distinct row: (part, local index), or None for a row that involves
    /// no variable.
    base_part: Vec<Option<(usize, usize)>>,
    /// Whether any distinct row involves no variable.
    has_constant_rows: bool,
    /// A_in, dense and as Clarabel's CSC.
    a_ineq: DMatrix<f64>,
    a_csc: CscMatrix<f64>,
    /// The upper triangle of H as CSC.
    p_csc: CscMatrix<f64>,
    ws: Workspace,
}

impl CondensedMpc {
    /// Precomputes the condensed prediction, the QP Hessian and its factor, and the
    /// constraint structure for the band whose model is `discrete` with output
    /// matrix `c` (ny × 11).
    pub fn new(
        discrete: &Discrete,
        c: &DMatrix<f64>,
        weights: &MpcWeights,
        limits: &MpcLimits,
        settings: &MpcSettings,
    ) -> Result<Self, MpcError> {
        settings.validate()?;
        limits.validate()?;
        weights.validate()?;
        let shape = |m: &DMatrix<f64>| format!("{}×{}", m.nrows(), m.ncols());
        if discrete.a.shape() != (NX, NX) {
            return Err(MpcError::Shape {
                what: "discrete.a",
                expected: format!("{NX}×{NX}"),
                got: shape(&discrete.a),
            });
        }
        if discrete.b.shape() != (NX, NU) {
            return Err(MpcError::Shape {
                what: "discrete.b",
                expected: format!("{NX}×{NU}"),
                got: shape(&discrete.b),
            });
        }
        let ny = c.nrows();
        if c.ncols() != NX || ny == 0 {
            return Err(MpcError::Shape {
                what: "c",
                expected: format!("ny×{NX} with ny ≥ 1"),
                got: shape(c),
            });
        }
        if weights.q.len() != ny {
            return Err(MpcError::Shape {
                what: "weights.q",
                expected: format!("{ny} entries"),
                got: format!("{} entries", weights.q.len()),
            });
        }
        for (what, m) in [("discrete.a", &discrete.a), ("discrete.b", &discrete.b), ("c", c)] {
            if m.iter().any(|v| !v.is_finite()) {
                return Err(MpcError::NonFinite { what });
            }
        }

        let k = settings.horizon_steps;
        let n = NU * k;
        let a = &discrete.a;
        let b = &discrete.b;
        let mut sel = DMatrix::zeros(NS, NX);
        for (i, &s) in STATE_ROWS.iter().enumerate() {
            sel[(i, s)] = 1.0;
        }

        // A^(j+1) and A^j B for j = 0..K−1.
        let mut a_pow = Vec::with_capacity(k);
        let mut ab = Vec::with_capacity(k);
        let mut p = a.clone();
        let mut m = b.clone();
        for _ in 0..k {
            a_pow.push(p.clone());
            ab.push(m.clone());
            p = a * &p;
            m = a * &m;
        }
        let condense = |out: &DMatrix<f64>| {
            let no = out.nrows();
            let mut free = DMatrix::zeros(no * k, NX);
            let mut forced = DMatrix::zeros(no * k, n);
            let blocks: Vec<DMatrix<f64>> = ab.iter().map(|m| out * m).collect();
            for j in 0..k {
                free.view_mut((no * j, 0), (no, NX)).copy_from(&(out * &a_pow[j]));
                for l in 0..=j {
                    forced.view_mut((no * j, NU * l), (no, NU)).copy_from(&blocks[j - l]);
                }
            }
            (free, forced)
        };
        let (k_ca, k_cab) = condense(c);
        let (s_ca, s_cab) = condense(&sel);

        let q_bar = DVector::from_fn(ny * k, |i, _| weights.q[i % ny]);
        let r_bar = DVector::from_fn(n, |i, _| weights.r[i % NU]);
        // Q̄ K_cab, then H = 2 (K_cabᵀ Q̄ K_cab + R̄).
        let mut qk = k_cab.clone();
        for (i, mut row) in qk.row_iter_mut().enumerate() {
            row *= q_bar[i];
        }
        let mut h = k_cab.transpose() * &qk * 2.0;
        for i in 0..n {
            h[(i, i)] += 2.0 * r_bar[i];
        }
        let h = (&h + h.transpose()) * 0.5;
        // f = 2 K_cabᵀ Q̄ e with e = K_ca x₀ − Y_R taken in output-major order.
        let om = |i: usize| (i % k) * ny + i / k;
        let f_map = DMatrix::from_fn(n, ny * k, |v, i| 2.0 * qk[(om(i), v)]);
        let k_ca_om = DMatrix::from_fn(ny * k, NX, |i, j| k_ca[(om(i), j)]);

        // Distinct rows: the state selections, then the rate selections.
        let n_base = (NS + NR) * k;
        let mut d = DMatrix::zeros(n_base, n);
        d.view_mut((0, 0), (NS * k, n)).copy_from(&s_cab);
        for step in 0..k {
            for c in 0..NR {
                d[(NS * k + NR * step + c, NU * step + c)] = 1.0;
            }
        }

        // Independent blocks: variables joined by H or by a shared row.
        let mut uf = UnionFind::new(n);
        for j in 0..n {
            for i in 0..j {
                if h[(i, j)] != 0.0 {
                    uf.union(i, j);
                }
            }
        }
        for r in 0..n_base {
            let cols: Vec<usize> = (0..n).filter(|&j| d[(r, j)] != 0.0).collect();
            for w in cols.windows(2) {
                uf.union(w[0], w[1]);
            }
        }
        let mut roots: Vec<usize> = Vec::new();
        let mut part_vars: Vec<Vec<usize>> = Vec::new();
        let mut var_part = vec![0; n];
        for j in 0..n {
            let root = uf.find(j);
            let idx = roots.iter().position(|&r| r == root).unwrap_or_else(|| {
                roots.push(root);
                part_vars.push(Vec::new());
                roots.len() - 1
            });
            part_vars[idx].push(j);
            var_part[j] = idx;
        }
        let mut part_base: Vec<Vec<usize>> = vec![Vec::new(); part_vars.len()];
        let mut base_part = vec![None; n_base];
        for r in 0..n_base {
            if let Some(j) = (0..n).find(|&j| d[(r, j)] != 0.0) {
                let pi = var_part[j];
                base_part[r] = Some((pi, part_base[pi].len()));
                part_base[pi].push(r);
            }
        }
        let parts = part_vars
            .into_iter()
            .zip(part_base)
            .map(|(vars, base)| Part::new(&h, &d, &f_map, vars, base))
            .collect::<Option<Vec<_>>>()
            .ok_or(MpcError::NotPositiveDefinite)?;

        let n_rows = 2 * n_base;
        let mut a_ineq = DMatrix::zeros(n_rows, n);
        for i in 0..n_rows {
            let (r, sg) = row_map(k, i);
            for j in 0..n {
                a_ineq[(i, j)] = sg * d[(r, j)];
            }
        }
        let a_csc = dense_to_csc(&a_ineq, false);
        let p_csc = dense_to_csc(&h, true);

        let ws = Workspace {
            f: DVector::zeros(n),
            u_star: DVector::zeros(n),
            b: vec![0.0; n_rows],
            sx: vec![0.0; NS * k],
            e0: vec![0.0; ny * k],
            u_warm: vec![0.0; n],
            warm: Vec::with_capacity(n_rows),
        };
        Ok(Self {
            k,
            ny,
            limits: *limits,
            settings: *settings,
            q_om: (0..ny * k).map(|i| weights.q[i / k]).collect(),
            q_bar,
            k_ca_om: Csr::from_dense(&k_ca_om),
            s_ca_sp: Csr::from_dense(&s_ca),
            k_ca,
            k_cab,
            s_ca,
            s_cab,
            h,
            parts,
            has_constant_rows: base_part.iter().any(Option::is_none),
            base_part,
            a_ineq,
            a_csc,
            p_csc,
            ws,
        })
    }

    /// Horizon length K.
    #[must_use]
    pub fn horizon_steps(&self) -> usize {
        self.k
    }

    /// Number of outputs ny.
    #[must_use]
    pub fn output_count(&self) -> usize {
        self.ny
    }

    /// Number of decision variables, 3K.
    #[must_use]
    pub fn control_len(&self) -> usize {
        NU * self.k
    }

    /// Number of constraint rows, 10K.
    #[must_use]
    pub fn constraint_count(&self) -> usize {
        2 * (NS + NR) * self.k
    }

    /// Number of independent blocks the QP splits into (3 for the hover model: the
    /// roll, pitch and thrust channels do not couple).
    #[must_use]
    pub fn block_count(&self) -> usize {
        self.parts.len()
    }

    /// The limits this instance enforces.
    #[must_use]
    pub fn limits(&self) -> &MpcLimits {
        &self.limits
    }

    /// The settings of this instance.
    #[must_use]
    pub fn settings(&self) -> &MpcSettings {
        &self.settings
    }

    /// K_ca (ny K × 11): the free response of the outputs at steps 1..K.
    #[must_use]
    pub fn k_ca(&self) -> &DMatrix<f64> {
        &self.k_ca
    }

    /// K_cab (ny K × 3K): the forced response of the outputs at steps 1..K.
    #[must_use]
    pub fn k_cab(&self) -> &DMatrix<f64> {
        &self.k_cab
    }

    /// The predicted outputs Y = K_ca x₀ + K_cab U at steps 1..K.
    #[must_use]
    pub fn predict_outputs(&self, x0: &DVector<f64>, u: &DVector<f64>) -> DVector<f64> {
        &self.k_ca * x0 + &self.k_cab * u
    }

    /// The predicted constrained states [φ_c, θ_c, T̃] at steps 1..K (3K).
    #[must_use]
    pub fn predict_constrained_states(&self, x0: &DVector<f64>, u: &DVector<f64>) -> DVector<f64> {
        &self.s_ca * x0 + &self.s_cab * u
    }

    /// The QP of the step from `x0` toward `y_ref` (same conventions as [`Self::solve`];
    /// the inputs must have the right lengths).
    #[must_use]
    pub fn qp(&self, x0: &DVector<f64>, y_ref: &DVector<f64>) -> QpData {
        let f =
            -2.0 * self.k_cab.transpose() * self.q_bar.component_mul(&(y_ref - &self.k_ca * x0));
        let sx = &self.s_ca * x0;
        let mut b = vec![0.0; self.constraint_count()];
        fill_bounds(self.k, &self.limits, sx.as_slice(), &mut b);
        QpData { h: self.h.clone(), f, a_ineq: self.a_ineq.clone(), b_ineq: DVector::from_vec(b) }
    }

    /// One MPC step: the plan from state `x0` (11) toward the stacked reference
    /// `y_ref` = [y_1; …; y_K] (ny K, outputs at steps 1..K). `previous` is the plan
    /// returned at the previous step (3K), if any: shifted by one step it seeds the
    /// active-set warm start and is the fallback command. Never panics; failures are
    /// reported in the status.
    pub fn solve(
        &mut self,
        x0: &DVector<f64>,
        y_ref: &DVector<f64>,
        previous: Option<&DVector<f64>>,
    ) -> MpcSolution {
        let n = self.control_len();
        let previous_ok = previous.filter(|p| p.len() == n && p.iter().all(|v| v.is_finite()));
        if x0.len() != NX
            || y_ref.len() != self.ny * self.k
            || x0.iter().chain(y_ref.iter()).any(|v| !v.is_finite())
            || previous.is_some() && previous_ok.is_none()
        {
            return self.fallback(previous_ok, FallbackReason::InvalidInput);
        }

        // Output errors of the free response, bounds, then block by block f, the
        // unconstrained optimum and its feasibility.
        let ws = &mut self.ws;
        let (k, ny) = (self.k, self.ny);
        self.k_ca_om.mul(x0.as_slice(), &mut ws.e0, 0.0);
        for o in 0..ny {
            for (j, e) in ws.e0[o * k..(o + 1) * k].iter_mut().enumerate() {
                *e -= y_ref[j * ny + o];
            }
        }
        self.s_ca_sp.mul(x0.as_slice(), &mut ws.sx, 0.0);
        fill_bounds(k, &self.limits, &ws.sx, &mut ws.b);
        let tol = self.settings.feasibility_tol;
        let (ns, nr) = (NS * k, NR * k);
        let mut feasible = true;
        for part in &mut self.parts {
            for (l, &gb) in part.base.iter().enumerate() {
                let (up, lo) = bound_rows(ns, nr, gb);
                part.hi[l] = ws.b[up];
                part.lo[l] = -ws.b[lo];
            }
            feasible &= part.unconstrained(&ws.e0, tol);
            for (i, &j) in part.vars.iter().enumerate() {
                ws.f[j] = part.f[i];
                ws.u_star[j] = part.u_star[i];
            }
        }
        if ws.u_star.iter().any(|v| !v.is_finite()) {
            return self.fallback(previous_ok, FallbackReason::Numerical);
        }
        // A row on no variable cannot be changed by U.
        let constant_ok = !self.has_constant_rows
            || (0..ws.b.len()).all(|i| {
                let (r, _) = row_map(k, i);
                self.base_part[r].is_some() || ws.b[i] >= -tol
            });
        if feasible && constant_ok {
            let u = ws.u_star.clone();
            // At U*, ½UᵀHU + fᵀU = ½ fᵀU*.
            let objective = 0.5 * ws.f.dot(&u) + self.constant_cost();
            return MpcSolution {
                u,
                status: MpcStatus::Unconstrained,
                method: QpMethod::Unconstrained,
                active_constraints: 0,
                iterations: 0,
                objective,
                multipliers: DVector::zeros(self.constraint_count()),
            };
        }

        if self.settings.active_set_enable && constant_ok {
            if let Some(iterations) = self.solve_active_set(previous_ok) {
                let (u, lam) = self.assemble();
                return self.solution(u, lam, QpMethod::ActiveSet, iterations);
            }
        }

        match self.solve_clarabel() {
            Ok((u, z, s, iterations)) => {
                let polished = if constant_ok { self.polish(&z, &s) } else { None };
                if let Some(extra) = polished {
                    let (u_p, lam_p) = self.assemble();
                    self.solution(u_p, lam_p, QpMethod::ClarabelPolished, iterations + extra)
                } else {
                    let lam = DVector::from_vec(z);
                    let active = lam.iter().zip(&s).filter(|(z, s)| **z > **s).count();
                    let mut sol = self.solution(u, lam, QpMethod::Clarabel, iterations);
                    sol.active_constraints = active;
                    sol
                }
            }
            Err(reason) => self.fallback(previous_ok, reason.into()),
        }
    }

    /// The dual active-set method on every block; returns the total iterations, or
    /// None if a block failed.
    fn solve_active_set(&mut self, previous: Option<&DVector<f64>>) -> Option<u32> {
        let tol = self.settings.feasibility_tol;
        let mtol = self.settings.multiplier_tol;
        let warm_tol = self.settings.warm_start_slack_tol;
        let max_iter = self.settings.active_set_max_iter;
        if let Some(p) = previous {
            self.ws.u_warm.copy_from_slice(shift_plan(p).as_slice());
        }
        let mut total = 0u32;
        for part in &mut self.parts {
            let warm = &mut self.ws.warm;
            warm.clear();
            if previous.is_some() {
                for (i, &j) in part.vars.iter().enumerate() {
                    part.u[i] = self.ws.u_warm[j];
                }
                for l in 0..part.base.len() {
                    let v = part.d.row_dot(l, &part.u);
                    if part.hi[l] - v <= warm_tol {
                        warm.push((l, 1.0));
                    } else if v - part.lo[l] <= warm_tol {
                        warm.push((l, -1.0));
                    }
                }
            }
            let iterations = part.dual(warm, tol, max_iter.saturating_sub(total)).ok()?;
            total += iterations;
            if !part.finish(tol, mtol) {
                return None;
            }
        }
        Some(total)
    }

    /// The global plan and multipliers from the blocks' solutions.
    fn assemble(&self) -> (DVector<f64>, DVector<f64>) {
        let mut u = self.ws.u_star.clone();
        let mut lam = DVector::zeros(self.constraint_count());
        let ns = NS * self.k;
        let nr = NR * self.k;
        for part in &self.parts {
            for (i, &j) in part.vars.iter().enumerate() {
                u[j] = part.u[i];
            }
            let terms = part.act.base.iter().zip(&part.act.sign).zip(&part.act.lam);
            for ((&r, &s), &l) in terms {
                let (up, lo) = bound_rows(ns, nr, part.base[r]);
                lam[if s > 0.0 { up } else { lo }] = l;
            }
        }
        (u, lam)
    }

    /// The fallback solution: the shifted previous plan, else hover.
    fn fallback(&self, previous: Option<&DVector<f64>>, reason: FallbackReason) -> MpcSolution {
        let u = previous.map_or_else(|| DVector::zeros(self.control_len()), shift_plan);
        MpcSolution {
            u,
            status: MpcStatus::Fallback { reason },
            method: QpMethod::None,
            active_constraints: 0,
            iterations: 0,
            objective: f64::NAN,
            multipliers: DVector::zeros(self.constraint_count()),
        }
    }

    /// A constrained solution with its multipliers (one per row).
    fn solution(
        &self,
        u: DVector<f64>,
        multipliers: DVector<f64>,
        method: QpMethod,
        iterations: u32,
    ) -> MpcSolution {
        // The blocks hold the solution (both constrained paths end in `finish`).
        let qp: f64 = if method == QpMethod::Clarabel {
            let us = u.as_slice();
            let hu = &self.h * &u;
            0.5 * dot(us, hu.as_slice()) + self.ws.f.dot(&u)
        } else {
            self.parts.iter().map(Part::objective).sum()
        };
        let objective = qp + self.constant_cost();
        let active_constraints = multipliers.iter().filter(|&&l| l > 0.0).count();
        MpcSolution {
            u,
            status: MpcStatus::Constrained,
            method,
            active_constraints,
            iterations,
            objective,
            multipliers,
        }
    }

    /// (K_ca x₀ − Y_R)ᵀ Q̄ (K_ca x₀ − Y_R).
    fn constant_cost(&self) -> f64 {
        self.ws.e0.iter().zip(&self.q_om).map(|(e, q)| q * e * e).sum()
    }

    /// Clarabel on the full QP. Returns (U, z, s, iterations).
    #[allow(clippy::type_complexity)]
    fn solve_clarabel(&self) -> Result<(DVector<f64>, Vec<f64>, Vec<f64>, u32), QpFailure> {
        let tol = self.settings.clarabel_tol;
        let settings = DefaultSettings {
            verbose: false,
            max_iter: self.settings.clarabel_max_iter,
            tol_gap_abs: tol,
            tol_gap_rel: tol,
            tol_feas: tol,
            tol_ktratio: tol.sqrt().min(1e-6),
            ..DefaultSettings::default()
        };
        let cones = [NonnegativeConeT(self.constraint_count())];
        let mut solver = DefaultSolver::new(
            &self.p_csc,
            self.ws.f.as_slice(),
            &self.a_csc,
            &self.ws.b,
            &cones,
            settings,
        )
        .map_err(|_| QpFailure::Numerical)?;
        solver.solve();
        let sol = &solver.solution;
        match sol.status {
            SolverStatus::Solved | SolverStatus::AlmostSolved => {}
            SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
                return Err(QpFailure::Infeasible);
            }
            SolverStatus::MaxIterations | SolverStatus::MaxTime => {
                return Err(QpFailure::IterationLimit);
            }
            _ => return Err(QpFailure::Numerical),
        }
        if sol.x.iter().chain(&sol.z).chain(&sol.s).any(|v| !v.is_finite()) {
            return Err(QpFailure::Numerical);
        }
        Ok((DVector::from_column_slice(&sol.x), sol.z.clone(), sol.s.clone(), sol.iterations))
    }

    /// Exact polish of an interior-point solution: the rows with multiplier above
    /// slack form the active set, whose KKT system is solved exactly and verified.
    /// Where that set is slightly wrong (a nearly degenerate row Clarabel has not
    /// resolved), the dual active-set iterations started from it correct it. Returns
    /// the correcting iterations, or None if no verified solution was found.
    fn polish(&mut self, z: &[f64], s: &[f64]) -> Option<u32> {
        let mut lists: Vec<Vec<(usize, f64)>> = vec![Vec::new(); self.parts.len()];
        for i in 0..self.constraint_count() {
            if z[i] > s[i] {
                let (gb, sign) = row_map(self.k, i);
                let (pi, l) = self.base_part[gb]?;
                lists[pi].push((l, sign));
            }
        }
        let tol = self.settings.feasibility_tol;
        let mtol = self.settings.multiplier_tol;
        let max_iter = self.settings.active_set_max_iter;
        let mut extra = 0;
        for (part, list) in self.parts.iter_mut().zip(&lists) {
            part.act.clear();
            let mut ok =
                list.iter().all(|&(l, sign)| part.try_push(l, sign)) && part.active_multipliers();
            if ok {
                let q = part.act.len();
                part.act.lam.copy_from_slice(&part.y[..q]);
                ok = part.finish(tol, mtol);
            }
            if !ok {
                extra += part.dual(list, tol, max_iter).ok()?;
                if !part.finish(tol, mtol) {
                    return None;
                }
            }
        }
        Some(extra)
    }
}

/// Union–find over the variables, to split the QP into independent blocks.
struct UnionFind {
    parent: Vec<usize>,
}

impl UnionFind {
    fn new(n: usize) -> Self {
        Self { parent: (0..n).collect() }
    }

    fn find(&mut self, mut i: usize) -> usize {
        while self.parent[i] != i {
            self.parent[i] = self.parent[self.parent[i]];
            i = self.parent[i];
        }
        i
    }

    fn union(&mut self, a: usize, b: usize) {
        let (ra, rb) = (self.find(a), self.find(b));
        if ra != rb {
            self.parent[ra.max(rb)] = ra.min(rb);
        }
    }
}

/// Row i of A_in as (distinct row, sign).
fn row_map(k: usize, i: usize) -> (usize, f64) {
    let ns = NS * k;
    let nr = NR * k;
    if i < ns {
        (i, 1.0)
    } else if i < 2 * ns {
        (i - ns, -1.0)
    } else if i < 2 * ns + nr {
        (i - ns, 1.0)
    } else {
        (i - ns - nr, -1.0)
    }
}

/// The (upper, lower) rows of A_in of distinct row `r` (`ns` = 3K state rows, `nr` = 2K
/// rate rows).
fn bound_rows(ns: usize, nr: usize, r: usize) -> (usize, usize) {
    if r < ns { (r, ns + r) } else { (ns + r, ns + nr + r) }
}

/// b_in for the free response `sx` = S_ca x₀ of the constrained states.
fn fill_bounds(k: usize, limits: &MpcLimits, sx: &[f64], b: &mut [f64]) {
    let upper = [limits.tilt_max_rad, limits.tilt_max_rad, limits.thrust_max - 1.0];
    let lower = [-limits.tilt_max_rad, -limits.tilt_max_rad, limits.thrust_min - 1.0];
    let ns = NS * k;
    for i in 0..ns {
        b[i] = upper[i % NS] - sx[i];
        b[ns + i] = sx[i] - lower[i % NS];
    }
    for v in &mut b[2 * ns..] {
        *v = limits.rate_max_rad_s;
    }
}

/// The plan shifted by one step, last step repeated.
#[must_use]
pub fn shift_plan(u: &DVector<f64>) -> DVector<f64> {
    let n = u.len();
    let mut out = u.clone();
    if n >= 2 * NU {
        out.as_mut_slice().copy_within(NU.., 0);
        let (head, tail) = out.as_mut_slice().split_at_mut(n - NU);
        tail.copy_from_slice(&head[n - 2 * NU..]);
    }
    out
}

/// A dense matrix as CSC (exact zeros dropped), optionally only its upper triangle.
fn dense_to_csc(m: &DMatrix<f64>, upper: bool) -> CscMatrix<f64> {
    let (nr, nc) = m.shape();
    let mut colptr = Vec::with_capacity(nc + 1);
    let mut rowval = Vec::new();
    let mut nzval = Vec::new();
    colptr.push(0);
    for j in 0..nc {
        let end = if upper { (j + 1).min(nr) } else { nr };
        for i in 0..end {
            let v = m[(i, j)];
            if v != 0.0 {
                rowval.push(i);
                nzval.push(v);
            }
        }
        colptr.push(rowval.len());
    }
    CscMatrix::new(nr, nc, colptr, rowval, nzval)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera::CameraMount;
    use crate::linear::{LinearParams, output_matrix, zoh};
    use proptest::prelude::*;

    fn model() -> Discrete {
        let p = LinearParams::default();
        let a = DMatrix::from_row_slice(NX, NX, p.a().transpose().as_slice());
        let b = DMatrix::from_row_slice(NX, NU, p.b().transpose().as_slice());
        zoh(&a, &b, 0.2)
    }

    fn weights(ny: usize) -> MpcWeights {
        let mut q = vec![1.0, 1.0, 0.5, 5.0, 5.0];
        q.resize(ny, 2.0);
        MpcWeights { q, r: [20.0, 20.0, 1.0] }
    }

    fn hover(z_m: f64) -> DVector<f64> {
        let mut x = DVector::zeros(NX);
        x[ix::Z] = z_m;
        x
    }

    /// A static reference: position (x, y, z), zero attitude, and for the fixed camera
    /// the footprint at (x, y).
    fn reference(ny: usize, k: usize, pos: [f64; 3]) -> DVector<f64> {
        let mut y = DVector::zeros(ny * k);
        for j in 0..k {
            y[ny * j] = pos[0];
            y[ny * j + 1] = pos[1];
            y[ny * j + 2] = pos[2];
            if ny == 7 {
                y[ny * j + 5] = pos[0];
                y[ny * j + 6] = pos[1];
            }
        }
        y
    }

    /// Outputs at steps 1..K by direct simulation of x⁺ = A x + B u, y = C x.
    fn simulate(
        d: &Discrete,
        c: &DMatrix<f64>,
        x0: &DVector<f64>,
        u: &DVector<f64>,
    ) -> DVector<f64> {
        let k = u.len() / NU;
        let ny = c.nrows();
        let mut x = x0.clone();
        let mut y = DVector::zeros(ny * k);
        for j in 0..k {
            x = &d.a * &x + &d.b * u.rows(NU * j, NU);
            y.rows_mut(ny * j, ny).copy_from(&(c * &x));
        }
        y
    }

    #[test]
    fn settings_validation_names_the_field() {
        assert!(MpcLimits::default().validate().is_ok());
        assert!(MpcSettings::default().validate().is_ok());
        assert!(MpcWeights::default().validate().is_ok());
        let bad = MpcLimits { thrust_min: 1.2, ..MpcLimits::default() };
        assert_eq!(bad.validate().unwrap_err().field, "thrust_min");
        let bad = MpcLimits { tilt_max_rad: 2.0, ..MpcLimits::default() };
        assert_eq!(bad.validate().unwrap_err().field, "tilt_max_rad");
        let bad = MpcLimits { thrust_max: f64::NAN, ..MpcLimits::default() };
        assert_eq!(bad.validate().unwrap_err().field, "thrust_max");
        let bad = MpcSettings { horizon_steps: 0, ..MpcSettings::default() };
        assert_eq!(bad.validate().unwrap_err().field, "horizon_steps");
        let bad = MpcWeights { r: [1.0, 0.0, 1.0], ..MpcWeights::default() };
        assert_eq!(bad.validate().unwrap_err().field, "r");
        // Shape errors from new().
        let d = model();
        let c = output_matrix(&CameraMount::Gimbaled, 20.0);
        let err =
            CondensedMpc::new(&d, &c, &weights(7), &MpcLimits::default(), &MpcSettings::default());
        assert!(matches!(err, Err(MpcError::Shape { what: "weights.q", .. })));
    }

    #[test]
    fn hover_models_split_into_three_channels() {
        for mount in [CameraMount::Gimbaled, CameraMount::FIXED_NADIR] {
            let c = output_matrix(&mount, 35.0);
            let mpc = CondensedMpc::new(
                &model(),
                &c,
                &weights(c.nrows()),
                &MpcLimits::default(),
                &MpcSettings::default(),
            )
            .unwrap();
            assert_eq!(mpc.block_count(), 3);
        }
    }

    #[test]
    fn unconstrained_step_equals_the_closed_form() {
        // Loose limits: U = (K_cabᵀQ̄K_cab + R̄)⁻¹ K_cabᵀQ̄ (Y_R − K_ca x₀) with K_ca,
        // K_cab built here by direct simulation and the system solved by full LU.
        // Tolerance 1e-10 relative to max |U|.
        let d = model();
        let loose = MpcLimits {
            tilt_max_rad: 1.5,
            thrust_min: 0.01,
            thrust_max: 10.0,
            rate_max_rad_s: 100.0,
        };
        for mount in [CameraMount::Gimbaled, CameraMount::FIXED_NADIR] {
            let c = output_matrix(&mount, 25.0);
            let ny = c.nrows();
            let w = weights(ny);
            let settings = MpcSettings::default();
            let k = settings.horizon_steps;
            let n = NU * k;
            let mut mpc = CondensedMpc::new(&d, &c, &w, &loose, &settings).unwrap();
            let mut x0 = hover(20.0);
            x0[ix::VX] = 1.0;
            x0[ix::THETA_C] = 0.05;
            let y_ref = reference(ny, k, [3.0, -2.0, 22.0]);

            let free = simulate(&d, &c, &x0, &DVector::zeros(n));
            let mut kcab = DMatrix::zeros(ny * k, n);
            for l in 0..n {
                let mut e = DVector::zeros(n);
                e[l] = 1.0;
                kcab.set_column(l, &simulate(&d, &c, &DVector::zeros(NX), &e));
            }
            let qbar = DMatrix::from_diagonal(&DVector::from_fn(ny * k, |i, _| w.q[i % ny]));
            let rbar = DMatrix::from_diagonal(&DVector::from_fn(n, |i, _| w.r[i % NU]));
            let lhs = kcab.transpose() * &qbar * &kcab + rbar;
            let rhs = kcab.transpose() * &qbar * (&y_ref - &free);
            let u_ref = lhs.full_piv_lu().solve(&rhs).unwrap();

            let sol = mpc.solve(&x0, &y_ref, None);
            assert_eq!(sol.status, MpcStatus::Unconstrained);
            assert_eq!(sol.active_constraints, 0);
            let err = (&sol.u - &u_ref).amax() / u_ref.amax().max(1.0);
            assert!(err <= 1e-10, "{mount:?}: relative error {err:e}");
            // The reported cost is J of the plan, by simulation; 1e-9 relative.
            let e = simulate(&d, &c, &x0, &sol.u) - &y_ref;
            let j = (e.transpose() * &qbar * &e)[0]
                + sol.u.iter().enumerate().map(|(i, u)| w.r[i % NU] * u * u).sum::<f64>();
            assert!((sol.objective - j).abs() <= 1e-9 * j.abs(), "{} vs {j}", sol.objective);
        }
    }

    /// Checks feasibility and the KKT conditions of `sol` for the QP `qp`.
    fn check_kkt(qp: &QpData, sol: &MpcSolution) -> Result<(), TestCaseError> {
        let u = &sol.u;
        let lam = &sol.multipliers;
        let s = &qp.b_ineq - &qp.a_ineq * u;
        // Every row satisfied to 1e-9.
        prop_assert!(s.min() >= -1e-9, "violation {:e}", -s.min());
        // Multipliers nonnegative: λ ≥ −1e-9.
        prop_assert!(lam.min() >= -1e-9, "λ min {:e}", lam.min());
        // Stationarity ‖HU + f + Aᵀλ‖∞ ≤ 1e-7 · max(1, ‖f‖∞, ‖HU‖∞).
        let hu = &qp.h * u;
        let scale = 1f64.max(qp.f.amax()).max(hu.amax());
        let stat = (&hu + &qp.f + qp.a_ineq.transpose() * lam).amax();
        prop_assert!(stat <= 1e-7 * scale, "stationarity {stat:e} (scale {scale:e})");
        // Complementarity |λ_i s_i| ≤ 1e-9 · max(1, max λ).
        let lmax = lam.amax().max(1.0);
        let compl = lam.iter().zip(s.iter()).map(|(l, s)| (l * s).abs()).fold(0.0, f64::max);
        prop_assert!(compl <= 1e-9 * lmax, "complementarity {compl:e}");
        Ok(())
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

        #[test]
        fn constrained_steps_satisfy_kkt_and_agree_with_clarabel(
            fixed in any::<bool>(),
            target in (-80.0..80.0f64, -80.0..80.0f64, 10.0..120.0f64),
            z0 in 10.0..100.0f64,
            vel in (-6.0..6.0f64, -6.0..6.0f64, -3.0..3.0f64),
            cmd in (-0.45..0.45f64, -0.45..0.45f64, -0.6..0.9f64),
            att in (-0.3..0.3f64, -0.3..0.3f64),
            ref_vel in (-10.0..10.0f64, -10.0..10.0f64),
        ) {
            let d = model();
            let mount = if fixed { CameraMount::FIXED_NADIR } else { CameraMount::Gimbaled };
            let c = output_matrix(&mount, z0);
            let ny = c.nrows();
            let settings = MpcSettings::default();
            let k = settings.horizon_steps;
            let limits = MpcLimits::default();
            let mut mpc = CondensedMpc::new(&d, &c, &weights(ny), &limits, &settings).unwrap();
            let clarabel_only = MpcSettings { active_set_enable: false, ..settings };
            let mut clar =
                CondensedMpc::new(&d, &c, &weights(ny), &limits, &clarabel_only).unwrap();
            let mut x0 = hover(z0);
            x0[ix::VX] = vel.0;
            x0[ix::VY] = vel.1;
            x0[ix::VZ] = vel.2;
            x0[ix::PHI_C] = cmd.0;
            x0[ix::THETA_C] = cmd.1;
            x0[ix::THRUST] = cmd.2;
            x0[ix::PHI] = att.0;
            x0[ix::THETA] = att.1;
            let mut y_ref = reference(ny, k, [target.0, target.1, target.2]);
            for j in 0..k {
                let t = 0.2 * (j + 1) as f64;
                y_ref[ny * j] += ref_vel.0 * t;
                y_ref[ny * j + 1] += ref_vel.1 * t;
                if ny == 7 {
                    y_ref[ny * j + 5] += ref_vel.0 * t;
                    y_ref[ny * j + 6] += ref_vel.1 * t;
                }
            }
            let qp = mpc.qp(&x0, &y_ref);
            let sol = mpc.solve(&x0, &y_ref, None);
            prop_assert_eq!(sol.status, MpcStatus::Constrained);
            check_kkt(&qp, &sol)?;
            let sc = clar.solve(&x0, &y_ref, None);
            prop_assert_eq!(sc.status, MpcStatus::Constrained);
            prop_assert_eq!(sc.method, QpMethod::ClarabelPolished);
            check_kkt(&qp, &sc)?;
            // Active set and Clarabel (polished) agree to 1e-7.
            let diff = (&sol.u - &sc.u).amax();
            prop_assert!(diff <= 1e-7, "|U_as − U_clarabel| = {diff:e} ({:?})", sc.method);
            // A warm-started re-solve from the shifted plan gives the same plan, 1e-9.
            let again = mpc.solve(&x0, &y_ref, Some(&sol.u));
            prop_assert!((&again.u - &sol.u).amax() <= 1e-9);
        }
    }

    fn far_case() -> (Discrete, DMatrix<f64>, DVector<f64>, DVector<f64>) {
        let c = output_matrix(&CameraMount::Gimbaled, 20.0);
        (model(), c, hover(20.0), reference(5, 25, [30.0, 20.0, 60.0]))
    }

    #[test]
    fn solver_failure_falls_back_to_the_shifted_previous_plan() {
        // Clarabel limited to one iteration, active set disabled: the step fails and
        // returns the previous plan shifted by one step (exactly), or hover.
        let (d, c, x0, y_ref) = far_case();
        let settings =
            MpcSettings { active_set_enable: false, clarabel_max_iter: 1, ..Default::default() };
        let mut mpc =
            CondensedMpc::new(&d, &c, &weights(5), &MpcLimits::default(), &settings).unwrap();
        let previous = DVector::from_fn(75, |i, _| 0.01 * i as f64);
        let sol = mpc.solve(&x0, &y_ref, Some(&previous));
        assert_eq!(sol.status, MpcStatus::Fallback { reason: FallbackReason::IterationLimit });
        assert_eq!(sol.method, QpMethod::None);
        assert_eq!(sol.u, shift_plan(&previous));
        assert!(sol.u.iter().all(|v| v.is_finite()));
        let sol = mpc.solve(&x0, &y_ref, None);
        assert!(matches!(sol.status, MpcStatus::Fallback { .. }));
        assert_eq!(sol.u, DVector::zeros(75));
    }

    #[test]
    fn infeasible_limits_fall_back() {
        // φ_c = 0.9 rad cannot return inside 30° in one step at 1 rad/s (0.2 rad per
        // step): both solvers report infeasibility and the command is hover.
        let (d, c, mut x0, y_ref) = far_case();
        x0[ix::PHI_C] = 0.9;
        for active_set_enable in [true, false] {
            let settings = MpcSettings { active_set_enable, ..Default::default() };
            let mut mpc =
                CondensedMpc::new(&d, &c, &weights(5), &MpcLimits::default(), &settings).unwrap();
            let sol = mpc.solve(&x0, &y_ref, None);
            assert_eq!(sol.status, MpcStatus::Fallback { reason: FallbackReason::Infeasible });
            assert_eq!(sol.u, DVector::zeros(75));
        }
    }

    #[test]
    fn invalid_input_falls_back() {
        let (d, c, x0, y_ref) = far_case();
        let mut mpc =
            CondensedMpc::new(&d, &c, &weights(5), &MpcLimits::default(), &MpcSettings::default())
                .unwrap();
        let invalid = MpcStatus::Fallback { reason: FallbackReason::InvalidInput };
        let previous = mpc.solve(&x0, &y_ref, None).u;
        let mut bad_x = x0.clone();
        bad_x[ix::VX] = f64::NAN;
        let sol = mpc.solve(&bad_x, &y_ref, Some(&previous));
        assert_eq!(sol.status, invalid);
        assert_eq!(sol.u, shift_plan(&previous));
        let mut bad_y = y_ref.clone();
        bad_y[7] = f64::INFINITY;
        let sol = mpc.solve(&x0, &bad_y, None);
        assert_eq!(sol.status, invalid);
        assert_eq!(sol.u, DVector::zeros(75));
        assert_eq!(mpc.solve(&x0, &y_ref.rows(0, 10).into_owned(), None).status, invalid);
        let mut bad_prev = previous.clone();
        bad_prev[3] = f64::NAN;
        let sol = mpc.solve(&x0, &y_ref, Some(&bad_prev));
        assert_eq!(sol.status, invalid);
        assert!(sol.u.iter().all(|v| v.is_finite()));
        // A valid call afterwards still solves.
        assert_eq!(mpc.solve(&x0, &y_ref, Some(&previous)).status, MpcStatus::Constrained);
    }

    #[test]
    fn ldl_updates_match_the_gram_block() {
        // Rows pushed and removed in an arbitrary order: L D Lᵀ equals the Gram block of
        // the remaining rows to 1e-12 relative.
        let n = 6;
        let v = DMatrix::from_fn(n, 9, |i, j| {
            ((i * 7 + j * 3) % 11) as f64 - 5.0 + (i == j) as u8 as f64 * 9.0
        });
        let g = v.transpose() * &v;
        let mut act = ActiveSet::new(n, 9);
        let mut w = Vec::new();
        let push = |act: &mut ActiveSet, r: usize| {
            let q = act.len();
            let mut y: Vec<f64> = act.base.iter().map(|&b| g[(b, r)]).collect();
            act.forward(&mut y);
            let l: Vec<f64> = (0..q).map(|j| y[j] / act.d[j]).collect();
            let d_new = g[(r, r)] - (0..q).map(|j| y[j] * l[j]).sum::<f64>();
            act.push(r, 1.0, &l, d_new, 0.0);
        };
        for r in [4, 0, 7, 2, 8, 5] {
            push(&mut act, r);
        }
        act.remove(2, &mut w);
        act.remove(0, &mut w);
        push(&mut act, 1);
        act.remove(3, &mut w);
        let q = act.len();
        let mut l = DMatrix::identity(q, q);
        for i in 0..q {
            for j in 0..i {
                l[(i, j)] = act.l[i * act.cap + j];
            }
        }
        let m = &l * DMatrix::from_diagonal(&DVector::from_column_slice(&act.d)) * l.transpose();
        for i in 0..q {
            for j in 0..q {
                let want = g[(act.base[i], act.base[j])];
                assert!((m[(i, j)] - want).abs() <= 1e-12 * g.amax(), "({i},{j})");
            }
        }
    }

    #[test]
    fn shift_plan_repeats_the_last_step() {
        let u = DVector::from_fn(9, |i, _| i as f64);
        let s = shift_plan(&u);
        assert_eq!(s.as_slice(), &[3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 6.0, 7.0, 8.0]);
    }
}
