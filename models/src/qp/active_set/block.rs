//! One independent block of the QP and the dual active-set method on it.
//!
//! The method is Goldfarb–Idnani in the dual: it starts from the unconstrained optimum
//! x* = −H⁻¹ f (λ = 0) or from a warm-start set of rows, works only with the Gram
//! matrix G = D H⁻¹ Dᵀ of the distinct rows and an LDLᵀ factor of its active block,
//! adds the most violated row, drops rows whose multiplier would turn negative, and
//! ends with an exact solve of the KKT system of the final set, refined once and
//! verified (feasibility, multiplier signs).

use nalgebra::{Cholesky, DMatrix, DVector};

use super::ldl::ActiveSet;
use crate::qp::problem::QpFailure;
use crate::qp::sparse::{Csr, axpy, dot};

/// A candidate row whose Schur complement is below this fraction of its Gram diagonal
/// is treated as linearly dependent on the active rows.
const DEPENDENCE_TOL: f64 = 1e-11;

/// One independent block of the QP: the variables coupled (through H or a shared
/// constraint row) to each other and to no one else, with the distinct constraint
/// rows that involve them. For the hover model the roll, pitch and thrust channels
/// are three such blocks.
#[derive(Debug, Clone)]
pub(super) struct Part {
    /// Global indices of the variables.
    pub(super) vars: Vec<usize>,
    /// Global indices of the distinct rows.
    pub(super) base: Vec<usize>,
    /// The distinct rows over the local variables.
    pub(super) d: Csr,
    /// The block of H, for the objective.
    pub(super) h_cc: Csr,
    /// Cholesky factor L of the block of H (H_cc = L Lᵀ), row-major, and the
    /// reciprocals of its diagonal.
    pub(super) chol_l: Vec<f64>,
    pub(super) chol_inv_diag: Vec<f64>,
    /// H⁻¹ Dᵀ (nv × nb, column-major so a row's column is contiguous).
    pub(super) hinv_dt: DMatrix<f64>,
    /// G = D H⁻¹ Dᵀ (nb × nb).
    pub(super) gram: DMatrix<f64>,
    pub(super) act: ActiveSet,
    /// Per step: the unconstrained optimum, D U*, D U at the current multipliers,
    /// the bounds lo ≤ D U ≤ hi, and the solution.
    pub(super) u_star: DVector<f64>,
    pub(super) f: Vec<f64>,
    pub(super) d_star: Vec<f64>,
    pub(super) du: Vec<f64>,
    pub(super) hi: Vec<f64>,
    pub(super) lo: Vec<f64>,
    pub(super) u: Vec<f64>,
    /// Scratch.
    pub(super) y: Vec<f64>,
    pub(super) z: Vec<f64>,
    pub(super) w: Vec<f64>,
    pub(super) coef: Vec<(usize, f64)>,
    /// `finish`'s copies of λ and u before the refinement.
    pub(super) lam_save: Vec<f64>,
    pub(super) u_save: Vec<f64>,
}

impl Part {
    pub(super) fn new(
        h: &DMatrix<f64>,
        d: &DMatrix<f64>,
        vars: Vec<usize>,
        base: Vec<usize>,
    ) -> Option<Self> {
        let nv = vars.len();
        let nb = base.len();
        let h_cc = DMatrix::from_fn(nv, nv, |i, j| h[(vars[i], vars[j])]);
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
            lam_save: Vec::with_capacity(cap),
            u_save: vec![0.0; nv],
            vars,
            base,
        })
    }

    /// U* = −H_cc⁻¹ f (with the cached factor) and D U* for the f and bounds already
    /// in place; returns whether U* meets every bound.
    pub(super) fn unconstrained(&mut self, tol: f64) -> bool {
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
    pub(super) fn objective(&self) -> f64 {
        let quad: f64 = (0..self.u.len()).map(|i| self.u[i] * self.h_cc.row_dot(i, &self.u)).sum();
        0.5 * quad + dot(&self.f, &self.u)
    }

    /// Slack of the bound `sign` of distinct row `r` given D U = `du`.
    pub(super) fn slack(&self, r: usize, sign: f64, du: &[f64]) -> f64 {
        if sign > 0.0 { self.hi[r] - du[r] } else { du[r] - self.lo[r] }
    }

    /// M_jp = σ_j σ_p G[r_j, r_p] for every active row j, into `y`; returns G[r_p, r_p].
    pub(super) fn gram_column(&mut self, rp: usize, sp: f64) -> f64 {
        let nb = self.gram.nrows();
        let col = &self.gram.as_slice()[rp * nb..(rp + 1) * nb];
        for (j, (&rj, &sj)) in self.act.base.iter().zip(&self.act.sign).enumerate() {
            self.y[j] = sj * sp * col[rj];
        }
        col[rp]
    }

    /// The factor row of candidate (r_p, σ_p) into `z` (D⁻¹L⁻¹m) and its pivot (the
    /// Schur complement: the slack gained per unit of λ_p); also returns M_pp.
    pub(super) fn candidate(&mut self, rp: usize, sp: f64) -> (f64, f64) {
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
    pub(super) fn recompute_du(&mut self, extra: Option<(usize, f64, f64)>) {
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
    pub(super) fn dual(
        &mut self,
        warm: &[(usize, f64)],
        tol: f64,
        max_iter: u32,
    ) -> Result<u32, QpFailure> {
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
    pub(super) fn try_push(&mut self, r: usize, sign: f64) -> bool {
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
    pub(super) fn active_multipliers(&mut self) -> bool {
        let q = self.act.len();
        for j in 0..q {
            self.y[j] = -self.slack(self.act.base[j], self.act.sign[j], &self.d_star);
        }
        self.act.solve(&mut self.y[..q]);
        self.y[..q].iter().all(|v| v.is_finite())
    }

    /// Factors the warm-start rows (skipping dependent ones), then drops rows with
    /// negative multipliers until the set is dual feasible. Returns the drops.
    pub(super) fn warm_start(&mut self, rows: &[(usize, f64)]) -> u32 {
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
    pub(super) fn primal_from_active(&mut self) {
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
    pub(super) fn finish(&mut self, tol: f64, multiplier_tol: f64) -> bool {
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
                // Keep the unrefined λ and u (scratch, no allocation) in case the
                // refined ones do not verify.
                self.lam_save.clear();
                self.lam_save.extend_from_slice(&self.act.lam);
                self.u_save.copy_from_slice(&self.u);
                for (l, d) in self.act.lam.iter_mut().zip(&self.y[..q]) {
                    *l += d;
                }
                self.primal_from_active();
                if self.verify(tol, multiplier_tol) {
                    return true;
                }
                self.act.lam.clear();
                self.act.lam.extend_from_slice(&self.lam_save);
                self.u.copy_from_slice(&self.u_save);
            }
        }
        self.verify(tol, multiplier_tol)
    }

    /// Primal feasibility of `u` on every row of the part and the signs of the
    /// active multipliers.
    pub(super) fn verify(&self, tol: f64, multiplier_tol: f64) -> bool {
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
