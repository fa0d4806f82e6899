//! The LDLᵀ factor of the Gram block of the active (working) rows, updated as rows
//! enter (a new factor row) and leave (a rank-one update of the trailing block).

use crate::qp::sparse::{axpy, dot};

/// The LDLᵀ factor of the Gram block of the active rows, and the rows themselves.
#[derive(Debug, Clone)]
pub(super) struct ActiveSet {
    /// Row stride of `l` (maximum number of active rows).
    pub(super) cap: usize,
    /// Unit lower-triangular L, row-major (`l[i * cap + j]`, j < i).
    pub(super) l: Vec<f64>,
    /// Diagonal D.
    pub(super) d: Vec<f64>,
    /// Active distinct rows (local index), in factor order.
    pub(super) base: Vec<usize>,
    /// Their signs: +1 for the upper bound, −1 for the lower bound.
    pub(super) sign: Vec<f64>,
    /// Their multipliers.
    pub(super) lam: Vec<f64>,
    /// Whether a distinct row (either bound) is active.
    pub(super) is_active: Vec<bool>,
}

impl ActiveSet {
    pub(super) fn new(cap: usize, n_base: usize) -> Self {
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

    pub(super) fn len(&self) -> usize {
        self.base.len()
    }

    pub(super) fn clear(&mut self) {
        self.d.clear();
        self.base.clear();
        self.sign.clear();
        self.lam.clear();
        self.is_active.fill(false);
    }

    /// x ← L⁻¹ x (first `len` entries).
    pub(super) fn forward(&self, x: &mut [f64]) {
        for i in 1..self.len() {
            let (done, rest) = x.split_at_mut(i);
            rest[0] -= dot(&self.l[i * self.cap..i * self.cap + i], done);
        }
    }

    /// x ← L⁻ᵀ x (first `len` entries).
    pub(super) fn backward(&self, x: &mut [f64]) {
        for r in (1..self.len()).rev() {
            let xr = x[r];
            if xr != 0.0 {
                axpy(-xr, &self.l[r * self.cap..r * self.cap + r], &mut x[..r]);
            }
        }
    }

    /// x ← (L D Lᵀ)⁻¹ x.
    pub(super) fn solve(&self, x: &mut [f64]) {
        self.forward(x);
        for (xi, di) in x.iter_mut().zip(&self.d) {
            *xi /= di;
        }
        self.backward(x);
    }

    /// Appends distinct row `r` with sign `sign`, L row `l_row` (= D⁻¹L⁻¹m), pivot
    /// `d_new` and multiplier `lam`.
    pub(super) fn push(&mut self, r: usize, sign: f64, l_row: &[f64], d_new: f64, lam: f64) {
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
    pub(super) fn remove(&mut self, k: usize, w: &mut Vec<f64>) {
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

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, DVector};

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
}
