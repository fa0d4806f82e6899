//! The dense dual active-set solver.
//!
//! At construction ([`DualActiveSet::new`]) the rows of A are grouped into distinct
//! rows D (each row of A is + or − one of them: a pair of opposite rows becomes one
//! two-sided row lo ≤ D_r x ≤ hi, a lone row has the other bound infinite) and the QP
//! is split into its independent blocks (`split.rs`). Per block everything that
//! depends only on H and D is computed once: the Cholesky factor of its block of H,
//! H⁻¹ Dᵀ and the Gram matrix G = D H⁻¹ Dᵀ (`block.rs`). A solve then
//!
//! 1. computes the unconstrained optimum x* = −H⁻¹ f with the cached factors; if it
//!    meets every row it is the solution ([`DualActiveSet::solve_unconstrained`],
//!    [`QpSolution::closed_form`]);
//! 2. otherwise runs the dual active-set method block by block, from x* or from the
//!    rows the warm-start guess holds within `warm_start_slack_tol` of their bound,
//!    working only with G and an LDLᵀ factor of the active block (`ldl.rs`), and ends
//!    with an exact solve of the KKT system of the final set, refined once and
//!    verified (feasibility, multiplier signs).
//!
//! [`DualActiveSet::polish`] turns an approximate active set (an interior point's
//! rows with multiplier above slack) into an exact, verified solution the same way,
//! correcting a slightly wrong set with dual iterations started from it.
//!
//! A row of A that is zero involves no variable: it is met (or the QP is infeasible)
//! whatever x is.

mod block;
mod ldl;
mod split;

use nalgebra::{DVector, DVectorView};

use self::block::Part;
use self::split::{Blocks, DistinctRows};
use crate::qp::problem::{
    Qp, QpFailure, QpMatrices, QpResult, QpSetupError, QpSolution, QpSolver, WarmStart,
    check_vectors,
};

/// Settings of the dual active-set method.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ActiveSetSettings {
    /// Tolerance on every row, in the row's unit (default 1e-9).
    pub feasibility_tol: f64,
    /// Accepted negative multiplier, relative to the largest multiplier (default 1e-9).
    pub multiplier_tol: f64,
    /// Iteration limit, rows added plus rows dropped over all blocks (default 1000).
    pub max_iter: u32,
    /// Rows with at most this slack under the warm-start guess form the starting set
    /// (default 1e-3).
    pub warm_start_slack_tol: f64,
}

impl Default for ActiveSetSettings {
    fn default() -> Self {
        Self {
            feasibility_tol: 1e-9,
            multiplier_tol: 1e-9,
            max_iter: 1000,
            warm_start_slack_tol: 1e-3,
        }
    }
}

impl ActiveSetSettings {
    fn check(&self) -> Result<(), QpSetupError> {
        let bad = |what| Err(QpSetupError::Setting { what });
        if !(self.feasibility_tol.is_finite() && self.feasibility_tol > 0.0) {
            return bad("feasibility_tol");
        }
        if !(self.multiplier_tol.is_finite() && self.multiplier_tol >= 0.0) {
            return bad("multiplier_tol");
        }
        if self.max_iter == 0 {
            return bad("max_iter");
        }
        if !(self.warm_start_slack_tol.is_finite() && self.warm_start_slack_tol >= 0.0) {
            return bad("warm_start_slack_tol");
        }
        Ok(())
    }
}

/// The dual active-set solver for fixed H and A. `Clone` copies its complete state.
#[derive(Debug, Clone)]
pub struct DualActiveSet {
    n: usize,
    m: usize,
    settings: ActiveSetSettings,
    rows: DistinctRows,
    /// For each distinct row: (block, local index), or None for a row on no variable.
    row_part: Vec<Option<(usize, usize)>>,
    parts: Vec<Part>,
    /// Scratch: x*, and the warm-start rows of one block.
    x_star: DVector<f64>,
    warm: Vec<(usize, f64)>,
    /// Whether the blocks hold the vectors of the last `solve_unconstrained`.
    prepared: bool,
}

impl DualActiveSet {
    /// Groups the rows, splits the QP into blocks and factors every block.
    pub fn new(qp: &QpMatrices, settings: ActiveSetSettings) -> Result<Self, QpSetupError> {
        settings.check()?;
        let h = qp.h();
        let rows = DistinctRows::of(qp.a());
        let blocks = Blocks::of(h, &rows.d);
        let parts = blocks
            .vars
            .into_iter()
            .zip(blocks.rows)
            .map(|(vars, base)| Part::new(h, &rows.d, vars, base))
            .collect::<Option<Vec<_>>>()
            .ok_or(QpSetupError::NotPositiveDefinite)?;
        Ok(Self {
            n: qp.n(),
            m: qp.m(),
            settings,
            row_part: blocks.of_row,
            rows,
            parts,
            x_star: DVector::zeros(qp.n()),
            warm: Vec::with_capacity(qp.m()),
            prepared: false,
        })
    }

    /// Number of independent blocks.
    #[must_use]
    pub fn block_count(&self) -> usize {
        self.parts.len()
    }

    /// The settings in use.
    #[must_use]
    pub fn settings(&self) -> &ActiveSetSettings {
        &self.settings
    }

    /// Bounds, f and x* of every block for `qp`; returns whether x* meets every row.
    fn prepare(&mut self, qp: &Qp<'_>) -> Result<bool, QpFailure> {
        self.prepared = false;
        if !check_vectors(self.n, self.m, qp, None) {
            return Err(QpFailure::BadInput);
        }
        let tol = self.settings.feasibility_tol;
        let hi = |r: usize| self.rows.upper[r].map_or(f64::INFINITY, |i| qp.b[i]);
        let lo = |r: usize| self.rows.lower[r].map_or(f64::NEG_INFINITY, |i| -qp.b[i]);
        let mut feasible = true;
        for part in &mut self.parts {
            for (l, &gb) in part.base.iter().enumerate() {
                part.hi[l] = hi(gb);
                part.lo[l] = lo(gb);
            }
            // The dual method needs lo ≤ hi (an active bound's partner is never violated).
            if part.hi.iter().zip(&part.lo).any(|(h, l)| h - l < -tol) {
                return Err(QpFailure::Infeasible);
            }
            for (i, &j) in part.vars.iter().enumerate() {
                part.f[i] = qp.f[j];
            }
            feasible &= part.unconstrained(tol);
            for (i, &j) in part.vars.iter().enumerate() {
                self.x_star[j] = part.u_star[i];
            }
        }
        if self.x_star.iter().any(|v| !v.is_finite()) {
            return Err(QpFailure::Numerical);
        }
        // A row on no variable cannot be changed by x.
        for (r, place) in self.row_part.iter().enumerate() {
            if place.is_none() && (hi(r) < -tol || lo(r) > tol) {
                return Err(QpFailure::Infeasible);
            }
        }
        self.prepared = true;
        Ok(feasible)
    }

    /// Step 1 alone: the unconstrained optimum x* = −H⁻¹ f, returned when it meets
    /// every row (`Ok(None)` when it does not). Afterwards [`Self::solve_prepared`]
    /// continues with the same vectors.
    pub fn solve_unconstrained(&mut self, qp: &Qp<'_>) -> Result<Option<QpSolution>, QpFailure> {
        if !self.prepare(qp)? {
            return Ok(None);
        }
        let x = self.x_star.clone();
        // At x*, ½xᵀHx + fᵀx = ½ fᵀx*.
        let objective = 0.5 * DVectorView::from_slice(qp.f, self.n).dot(&x);
        Ok(Some(QpSolution {
            x,
            multipliers: DVector::zeros(self.m),
            active: Vec::new(),
            iterations: 0,
            objective,
            closed_form: true,
        }))
    }

    /// Step 2: the dual active-set method for the vectors of the last
    /// [`Self::solve_unconstrained`] (`BadInput` if there was none), from x* or from
    /// the rows `warm` holds near their bound.
    pub fn solve_prepared(&mut self, warm: Option<&WarmStart<'_>>) -> QpResult {
        if !self.prepared || warm.is_some_and(|w| w.x.len() != self.n) {
            return Err(QpFailure::BadInput);
        }
        let s = self.settings;
        let mut total = 0u32;
        for part in &mut self.parts {
            self.warm.clear();
            if let Some(w) = warm {
                for (i, &j) in part.vars.iter().enumerate() {
                    part.u[i] = w.x[j];
                }
                for l in 0..part.base.len() {
                    let v = part.d.row_dot(l, &part.u);
                    if part.hi[l] - v <= s.warm_start_slack_tol {
                        self.warm.push((l, 1.0));
                    } else if v - part.lo[l] <= s.warm_start_slack_tol {
                        self.warm.push((l, -1.0));
                    }
                }
            }
            total += part.dual(&self.warm, s.feasibility_tol, s.max_iter.saturating_sub(total))?;
            if !part.finish(s.feasibility_tol, s.multiplier_tol) {
                return Err(QpFailure::Numerical);
            }
        }
        Ok(self.assemble(total))
    }

    /// An exact, verified solution from an approximate active set `active` (rows of
    /// A, e.g. an interior point's rows with multiplier above slack): the KKT system of
    /// that set is solved exactly; where the set is slightly wrong (a nearly degenerate
    /// row), dual iterations started from it correct it. `None` if no verified
    /// solution is found. The solution's `iterations` counts the correcting ones.
    pub fn polish(&mut self, qp: &Qp<'_>, active: &[usize]) -> Option<QpSolution> {
        self.prepare(qp).ok()?;
        let mut lists: Vec<Vec<(usize, f64)>> = vec![Vec::new(); self.parts.len()];
        for &i in active {
            let &(r, sign) = self.rows.of_row.get(i)?;
            let (pi, l) = self.row_part[r]?;
            lists[pi].push((l, sign));
        }
        let s = self.settings;
        let (tol, mtol) = (s.feasibility_tol, s.multiplier_tol);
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
                extra += part.dual(list, tol, s.max_iter).ok()?;
                if !part.finish(tol, mtol) {
                    return None;
                }
            }
        }
        Some(self.assemble(extra))
    }

    /// The global solution from the blocks' solutions.
    fn assemble(&self, iterations: u32) -> QpSolution {
        let mut x = self.x_star.clone();
        let mut lam = DVector::zeros(self.m);
        for part in &self.parts {
            for (i, &j) in part.vars.iter().enumerate() {
                x[j] = part.u[i];
            }
            let terms = part.act.base.iter().zip(&part.act.sign).zip(&part.act.lam);
            for ((&r, &s), &l) in terms {
                let gb = part.base[r];
                let row = if s > 0.0 { self.rows.upper[gb] } else { self.rows.lower[gb] };
                lam[row.expect("an active bound is a row of A")] = l;
            }
        }
        let active = (0..self.m).filter(|&i| lam[i] > 0.0).collect();
        let objective = self.parts.iter().map(Part::objective).sum();
        QpSolution { x, multipliers: lam, active, iterations, objective, closed_form: false }
    }
}

impl QpSolver for DualActiveSet {
    fn solve(&mut self, qp: &Qp<'_>, warm: Option<&WarmStart<'_>>) -> QpResult {
        if !check_vectors(self.n, self.m, qp, warm) {
            return Err(QpFailure::BadInput);
        }
        match self.solve_unconstrained(qp)? {
            Some(sol) => Ok(sol),
            None => self.solve_prepared(warm),
        }
    }
}
