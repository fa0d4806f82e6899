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
//! Solving is the QP layer's job ([`crate::qp`]): this module builds H and A_in once
//! per altitude band in [`CondensedMpc::new`] and, at every step, f and b_in from x₀
//! and Y_R; the solvers are built once with H and A_in and reused. The QP layer finds
//! the distinct rows (each row of A_in is ± a row of D = [S_cab; rate selections]) and
//! splits the QP into its independent blocks: for the hover model the roll (φ̇_c),
//! pitch (θ̇_c) and thrust (T̃_c) channels do not couple, so each step solves three
//! small QPs (25 variables each); a model that couples them gives fewer, larger
//! blocks. A step then
//!
//! 1. computes the unconstrained optimum U* = −H⁻¹ f with the cached factor; if it
//!    satisfies every row it is the constrained optimum too ([`MpcStatus::Unconstrained`]);
//! 2. otherwise runs the dense dual active-set method ([`crate::qp::DualActiveSet`]),
//!    started from U* or warm-started from the rows active in the shifted previous
//!    plan; its result is an exact solve of the KKT system of the final active set,
//!    refined once and verified (feasibility, multiplier signs);
//! 3. if that fails, solves the QP with Clarabel ([`crate::qp::ClarabelQp`], interior
//!    point, one solver object per band updated in place) and polishes the result: the
//!    rows with multiplier above slack are taken as the active set, whose
//!    equality-constrained KKT system is solved exactly and verified (if a nearly
//!    degenerate row makes that set slightly wrong, dual active-set iterations started
//!    from it correct it); if the polish does not verify, Clarabel's own solution is
//!    returned ([`QpMethod::Clarabel`]);
//! 4. if Clarabel fails too, returns a [`MpcStatus::Fallback`] command: the previous
//!    plan shifted by one step (last step repeated), else hover (all zeros).
//!
//! Nothing here panics on bad numbers: non-finite inputs give a fallback with
//! [`FallbackReason::InvalidInput`].

mod settings;
#[cfg(test)]
mod tests;

use nalgebra::{DMatrix, DVector};

pub use self::settings::{
    FallbackReason, MpcError, MpcLimits, MpcSettings, MpcSolution, MpcStatus, MpcWeights, QpData,
    QpMethod,
};
use crate::qp::sparse::Csr;
use crate::qp::{
    ClarabelQp, DualActiveSet, Qp, QpFailure, QpMatrices, QpSolution, QpSolver, WarmStart,
};
use crate::tracking::linear::{Discrete, NU, NX, ix};

/// Number of state rows constrained per step (φ_c, θ_c, T̃).
const NS: usize = 3;
/// Number of rate rows constrained per step (φ̇_c, θ̇_c).
const NR: usize = 2;
/// The constrained states, in row order.
const STATE_ROWS: [usize; NS] = [ix::PHI_C, ix::THETA_C, ix::THRUST];

/// Solve-time scratch space of the whole problem, allocated once per instance.
#[derive(Debug, Clone)]
struct Workspace {
    /// f of the current step.
    f: Vec<f64>,
    /// b_in of the current step.
    b: Vec<f64>,
    /// S_ca x₀ (free response of the constrained states).
    sx: Vec<f64>,
    /// K_ca x₀ − Y_R in output-major order (index o K + j for output o at step j+1).
    e0: Vec<f64>,
    /// The shifted previous plan.
    u_warm: Vec<f64>,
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
    /// K_ca with its rows in output-major order, and S_ca, for the per-step products.
    k_ca_om: Csr,
    s_ca_sp: Csr,
    /// f = F e from the output errors e = K_ca x₀ − Y_R (output-major):
    /// F = 2 K_cabᵀ Q̄ with its columns in output-major order.
    f_map: Csr,
    /// The output weights in output-major order.
    q_om: Vec<f64>,
    /// H and A_in (10K × 3K). Row i of A_in is ± a row of the distinct rows D (5K × 3K:
    /// S_cab, then the rate selections).
    matrices: QpMatrices,
    active_set: DualActiveSet,
    clarabel: ClarabelQp,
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

        let n_rows = 2 * n_base;
        let mut a_ineq = DMatrix::zeros(n_rows, n);
        for i in 0..n_rows {
            let (r, sg) = row_map(k, i);
            for j in 0..n {
                a_ineq[(i, j)] = sg * d[(r, j)];
            }
        }
        let matrices = QpMatrices::new(h, a_ineq)?;
        let active_set = DualActiveSet::new(&matrices, settings.active_set())?;
        let clarabel = ClarabelQp::new(&matrices, settings.clarabel())?;

        let ws = Workspace {
            f: vec![0.0; n],
            b: vec![0.0; n_rows],
            sx: vec![0.0; NS * k],
            e0: vec![0.0; ny * k],
            u_warm: vec![0.0; n],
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
            f_map: Csr::from_dense(&f_map),
            k_ca,
            k_cab,
            s_ca,
            s_cab,
            matrices,
            active_set,
            clarabel,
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
        self.active_set.block_count()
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
        QpData {
            h: self.matrices.h().clone(),
            f,
            a_ineq: self.matrices.a().clone(),
            b_ineq: DVector::from_vec(b),
        }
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

        // The QP vectors: output errors of the free response, f from them, bounds.
        let ws = &mut self.ws;
        let (k, ny) = (self.k, self.ny);
        self.k_ca_om.mul(x0.as_slice(), &mut ws.e0, 0.0);
        for o in 0..ny {
            for (j, e) in ws.e0[o * k..(o + 1) * k].iter_mut().enumerate() {
                *e -= y_ref[j * ny + o];
            }
        }
        self.f_map.mul(&ws.e0, &mut ws.f, 0.0);
        self.s_ca_sp.mul(x0.as_slice(), &mut ws.sx, 0.0);
        fill_bounds(k, &self.limits, &ws.sx, &mut ws.b);
        let qp = Qp { f: &self.ws.f, b: &self.ws.b };

        // 1. The unconstrained optimum, if it meets every row.
        let prepared = match self.active_set.solve_unconstrained(&qp) {
            Ok(Some(sol)) => {
                return self.solution(sol, MpcStatus::Unconstrained, QpMethod::Unconstrained);
            }
            Ok(None) => true,
            Err(QpFailure::Numerical | QpFailure::BadInput) => {
                return self.fallback(previous_ok, FallbackReason::Numerical);
            }
            // A row no control can change is violated: left to Clarabel to confirm.
            Err(_) => false,
        };
        // 2. The dual active-set method.
        if self.settings.active_set_enable && prepared {
            if let Some(p) = previous_ok {
                shift_plan_into(p.as_slice(), &mut self.ws.u_warm);
            }
            let warm = previous_ok.map(|_| WarmStart { x: &self.ws.u_warm });
            if let Ok(sol) = self.active_set.solve_prepared(warm.as_ref()) {
                return self.solution(sol, MpcStatus::Constrained, QpMethod::ActiveSet);
            }
        }
        // 3. Clarabel, polished to an exact KKT solve where that verifies.
        match self.clarabel.solve(&qp, None) {
            Ok(sol) => match self.active_set.polish(&qp, &sol.active) {
                Some(mut polished) => {
                    polished.iterations += sol.iterations;
                    self.solution(polished, MpcStatus::Constrained, QpMethod::ClarabelPolished)
                }
                None => self.solution(sol, MpcStatus::Constrained, QpMethod::Clarabel),
            },
            // 4. The safe command.
            Err(reason) => self.fallback(previous_ok, reason.into()),
        }
    }

    /// The step's result from a QP solution.
    fn solution(&self, sol: QpSolution, status: MpcStatus, method: QpMethod) -> MpcSolution {
        MpcSolution {
            u: sol.x,
            status,
            method,
            active_constraints: sol.active.len(),
            iterations: sol.iterations,
            objective: Some(sol.objective + self.constant_cost()),
            multipliers: sol.multipliers,
        }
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
            objective: None,
            multipliers: DVector::zeros(self.constraint_count()),
        }
    }

    /// (K_ca x₀ − Y_R)ᵀ Q̄ (K_ca x₀ − Y_R).
    fn constant_cost(&self) -> f64 {
        self.ws.e0.iter().zip(&self.q_om).map(|(e, q)| q * e * e).sum()
    }
}

/// The state of one band's MPC is its Clarabel solver's (the dual active-set solver
/// keeps nothing from one solve to the next: every solve prepares it anew; the
/// previous plan, the warm start, is the tracker's). The matrices come from the
/// settings.
impl crate::state::SaveState for CondensedMpc {
    fn save_state(&self, w: &mut crate::state::StateWriter) {
        self.clarabel.save_state(w);
    }

    fn restore_state(
        &mut self,
        r: &mut crate::state::StateReader<'_>,
    ) -> Result<(), crate::state::StateError> {
        self.clarabel.restore_state(r)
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
    let mut out = u.clone();
    shift_plan_into(u.as_slice(), out.as_mut_slice());
    out
}

/// [`shift_plan`] of `u` into `out` (same length), without allocating.
fn shift_plan_into(u: &[f64], out: &mut [f64]) {
    let n = u.len();
    out.copy_from_slice(u);
    if n >= 2 * NU {
        out.copy_within(NU.., 0);
        let (head, tail) = out.split_at_mut(n - NU);
        tail.copy_from_slice(&head[n - 2 * NU..]);
    }
}
