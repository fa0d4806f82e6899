//! The Clarabel interior-point solver behind [`QpSolver`], reused between solves.
//!
//! The QP goes to Clarabel as P = the upper triangle of H, q = f, A, b with one
//! nonnegative cone of dimension m (s = b − A x ≥ 0). The solver object is built at the
//! first solve, with that solve's f and b (so a first solve equals a fresh solver's);
//! later solves only overwrite q and b through `update_q` / `update_b` — H and A never
//! change, so the symbolic and equilibration work is not redone. Presolve is off (it
//! would only drop rows with |b| > 1e20, and a presolved problem refuses data updates),
//! zeros are dropped here, before Clarabel sees the matrices.
//!
//! Clarabel's cost scaling is computed from the f of the build, so a reused solver and
//! a fresh one differ at the level of the solver tolerance, not bitwise. `Clone`
//! rebuilds the solver from the f and b it was first built with: a clone continues
//! bit-identically to the original. Clarabel has no warm start; `warm` is ignored.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT::NonnegativeConeT,
};
use nalgebra::{DMatrix, DVector};

use crate::qp::problem::{
    Qp, QpFailure, QpMatrices, QpResult, QpSetupError, QpSolution, QpSolver, WarmStart,
    check_vectors,
};
use crate::qp::sparse::dot;

/// Settings of the Clarabel adapter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClarabelSettings {
    /// Gap and feasibility tolerances (default 1e-10); the KKT-ratio tolerance is
    /// min(√tol, 1e-6).
    pub tol: f64,
    /// Iteration limit (default 200).
    pub max_iter: u32,
}

impl Default for ClarabelSettings {
    fn default() -> Self {
        Self { tol: 1e-10, max_iter: 200 }
    }
}

/// A Clarabel solver object with the f and b it was built with.
type Built = (Box<DefaultSolver<f64>>, Vec<f64>, Vec<f64>);

/// Clarabel on fixed H and A.
pub struct ClarabelQp {
    n: usize,
    m: usize,
    settings: ClarabelSettings,
    /// H, dense, for the objective.
    h: DMatrix<f64>,
    /// The upper triangle of H and A, as CSC.
    p_csc: CscMatrix<f64>,
    a_csc: CscMatrix<f64>,
    /// The solver, and the f and b it was built with.
    solver: Option<Built>,
    /// Slacks s = b − A x of the last solution.
    slacks: Vec<f64>,
    /// How many times a Clarabel solver object was built.
    builds: u32,
}

impl std::fmt::Debug for ClarabelQp {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ClarabelQp")
            .field("n", &self.n)
            .field("m", &self.m)
            .field("settings", &self.settings)
            .field("built", &self.solver.is_some())
            .field("builds", &self.builds)
            .finish_non_exhaustive()
    }
}

impl Clone for ClarabelQp {
    fn clone(&self) -> Self {
        let solver = self.solver.as_ref().and_then(|(_, f, b)| {
            let s = self.build(f, b).ok()?;
            Some((s, f.clone(), b.clone()))
        });
        Self {
            n: self.n,
            m: self.m,
            settings: self.settings,
            h: self.h.clone(),
            p_csc: self.p_csc.clone(),
            a_csc: self.a_csc.clone(),
            solver,
            slacks: self.slacks.clone(),
            builds: self.builds,
        }
    }
}

impl ClarabelQp {
    /// Converts H and A to Clarabel's format; the solver itself is built at the first
    /// solve.
    pub fn new(qp: &QpMatrices, settings: ClarabelSettings) -> Result<Self, QpSetupError> {
        if !(settings.tol.is_finite() && settings.tol > 0.0) {
            return Err(QpSetupError::Setting { what: "tol" });
        }
        if settings.max_iter == 0 {
            return Err(QpSetupError::Setting { what: "max_iter" });
        }
        Ok(Self {
            n: qp.n(),
            m: qp.m(),
            settings,
            h: qp.h().clone(),
            p_csc: dense_to_csc(qp.h(), true),
            a_csc: dense_to_csc(qp.a(), false),
            solver: None,
            slacks: Vec::new(),
            builds: 0,
        })
    }

    /// The slacks s = b − A x Clarabel reported with its last solution.
    #[must_use]
    pub fn slacks(&self) -> &[f64] {
        &self.slacks
    }

    /// How many times a Clarabel solver object was built (1 after any number of solves
    /// when reuse works).
    #[must_use]
    pub fn builds(&self) -> u32 {
        self.builds
    }

    fn build(&self, f: &[f64], b: &[f64]) -> Result<Box<DefaultSolver<f64>>, QpFailure> {
        let tol = self.settings.tol;
        let settings = DefaultSettings {
            verbose: false,
            max_iter: self.settings.max_iter,
            tol_gap_abs: tol,
            tol_gap_rel: tol,
            tol_feas: tol,
            tol_ktratio: tol.sqrt().min(1e-6),
            presolve_enable: false,
            ..DefaultSettings::default()
        };
        let cones = [NonnegativeConeT(self.m)];
        DefaultSolver::new(&self.p_csc, f, &self.a_csc, b, &cones, settings)
            .map(Box::new)
            .map_err(|_| QpFailure::Numerical)
    }

    /// The solver object holding `qp`'s vectors: updated in place, or built.
    fn ready(&mut self, qp: &Qp<'_>) -> Result<&mut DefaultSolver<f64>, QpFailure> {
        let updated = match &mut self.solver {
            Some((s, _, _)) => {
                s.update_q(&qp.f.to_vec()).is_ok() && s.update_b(&qp.b.to_vec()).is_ok()
            }
            None => false,
        };
        if !updated {
            let s = self.build(qp.f, qp.b)?;
            self.builds += 1;
            self.solver = Some((s, qp.f.to_vec(), qp.b.to_vec()));
        }
        Ok(self.solver.as_mut().map(|(s, _, _)| s.as_mut()).expect("built above"))
    }
}

/// The state of a reused Clarabel solver: the f and b it was built with (a restore
/// builds it again from them, as `Clone` does, so the in-place updates that follow give
/// the same iterates), the build count and the last slacks. H and A come from the
/// settings.
impl crate::state::SaveState for ClarabelQp {
    fn save_state(&self, w: &mut crate::state::StateWriter) {
        w.u32(self.builds);
        w.bool(self.solver.is_some());
        if let Some((_, f, b)) = &self.solver {
            w.f64s(f);
            w.f64s(b);
        }
        w.len(self.slacks.len());
        w.f64s(&self.slacks);
    }

    fn restore_state(
        &mut self,
        r: &mut crate::state::StateReader<'_>,
    ) -> Result<(), crate::state::StateError> {
        use crate::state::StateError;
        let builds = r.u32("clarabel builds")?;
        let solver = if r.bool("clarabel built")? {
            let mut f = vec![0.0; self.n];
            let mut b = vec![0.0; self.m];
            r.finite_into("clarabel f", &mut f)?;
            r.finite_into("clarabel b", &mut b)?;
            let s = self
                .build(&f, &b)
                .map_err(|_| StateError::new("clarabel", "the solver could not be built"))?;
            Some((s, f, b))
        } else {
            None
        };
        let n = r.len("clarabel slacks", 8)?;
        if n != 0 && n != self.m {
            return Err(StateError::new(
                "clarabel slacks",
                format!("length {n}, expected {}", self.m),
            ));
        }
        let mut slacks = vec![0.0; n];
        for v in &mut slacks {
            *v = r.f64("clarabel slacks")?;
        }
        (self.builds, self.solver, self.slacks) = (builds, solver, slacks);
        Ok(())
    }
}

impl QpSolver for ClarabelQp {
    fn solve(&mut self, qp: &Qp<'_>, warm: Option<&WarmStart<'_>>) -> QpResult {
        if !check_vectors(self.n, self.m, qp, warm) {
            return Err(QpFailure::BadInput);
        }
        let m = self.m;
        let solver = self.ready(qp)?;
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
        let x = DVector::from_column_slice(&sol.x);
        let active = (0..m).filter(|&i| sol.z[i] > sol.s[i]).collect();
        let multipliers = DVector::from_column_slice(&sol.z);
        let iterations = sol.iterations;
        let slacks = sol.s.clone();
        self.slacks = slacks;
        let hx = &self.h * &x;
        let objective = 0.5 * dot(x.as_slice(), hx.as_slice()) + dot(qp.f, x.as_slice());
        Ok(QpSolution { x, multipliers, active, iterations, objective, closed_form: false })
    }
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
