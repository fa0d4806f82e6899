//! Small dense-vector kernels and a run-length sparse matrix, shared by the QP solvers
//! and the MPC formulation's per-step products.

use nalgebra::DMatrix;

/// Dot product with four accumulators (lets the compiler vectorize).
#[must_use]
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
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
pub fn axpy(a: f64, x: &[f64], y: &mut [f64]) {
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi += a * xi;
    }
}

/// A sparse matrix holding the nonzero entries of a dense one (exact zeros
/// dropped), row by row as runs of consecutive columns, so that products use
/// contiguous dot products. Products equal the dense ones up to summation order.
#[derive(Debug, Clone)]
pub struct Csr {
    /// Runs of row r: `runs[ptr[r]..ptr[r + 1]]`.
    ptr: Vec<usize>,
    /// (first column, offset into `val`, length).
    runs: Vec<(usize, usize, usize)>,
    val: Vec<f64>,
}

impl Csr {
    /// The nonzero entries of `m`.
    #[must_use]
    pub fn from_dense(m: &DMatrix<f64>) -> Self {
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

    /// Row `r` times `x`.
    #[must_use]
    pub fn row_dot(&self, r: usize, x: &[f64]) -> f64 {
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
    pub fn mul(&self, x: &[f64], out: &mut [f64], beta: f64) {
        for (r, o) in out.iter_mut().enumerate() {
            *o = beta * *o + self.row_dot(r, x);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csr_products_equal_the_dense_ones() {
        // Runs shorter and longer than 4, empty rows, a zero inside a row. Integer
        // entries: every product is exact.
        #[rustfmt::skip]
        let m = DMatrix::from_row_slice(4, 7, &[
            1.0, 2.0, 0.0, 3.0, 4.0, 5.0, 6.0,
            0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
            0.0, 7.0, 8.0, 9.0, 1.0, 2.0, 0.0,
            -1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0,
        ]);
        let x = [1.0, -2.0, 3.0, 0.5, -1.0, 2.0, 4.0];
        let s = Csr::from_dense(&m);
        let dense = &m * nalgebra::DVector::from_column_slice(&x);
        let mut out = [10.0; 4];
        s.mul(&x, &mut out, 0.0);
        assert_eq!(out.as_slice(), dense.as_slice());
        s.mul(&x, &mut out, 1.0);
        for (o, d) in out.iter().zip(dense.iter()) {
            assert_eq!(*o, 2.0 * d);
        }
        assert_eq!(dot(&[1.0, 2.0, 3.0, 4.0, 5.0], &[1.0; 5]), 15.0);
        let mut y = [1.0, 1.0];
        axpy(2.0, &[1.0, -1.0], &mut y);
        assert_eq!(y, [3.0, -1.0]);
    }
}
