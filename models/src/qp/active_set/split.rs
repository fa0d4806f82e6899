//! The structure the dual active-set method works on: the distinct rows of A (each
//! row of A is + or − one of them, so a pair of opposite rows is one two-sided row
//! lo ≤ D_r x ≤ hi) and the independent blocks of the QP (variables coupled neither
//! through H nor through a shared row), found exactly from the zero pattern with a
//! union–find.

use nalgebra::DMatrix;

/// The distinct rows of A, in order of first appearance.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct DistinctRows {
    /// D (distinct × n).
    pub(super) d: DMatrix<f64>,
    /// Row of A equal to +D_r, if any.
    pub(super) upper: Vec<Option<usize>>,
    /// Row of A equal to −D_r, if any.
    pub(super) lower: Vec<Option<usize>>,
    /// For each row of A: (distinct row, +1 or −1).
    pub(super) of_row: Vec<(usize, f64)>,
}

impl DistinctRows {
    /// Pairs every row of A with an earlier row that is exactly its negation and has no
    /// partner yet; every other row starts a new distinct row (a repeated row is a new,
    /// linearly dependent distinct row).
    pub(super) fn of(a: &DMatrix<f64>) -> Self {
        let (m, n) = a.shape();
        let first_nz = |i: usize| (0..n).find(|&j| a[(i, j)] != 0.0);
        let mut rows: Vec<usize> = Vec::new();
        let mut upper = Vec::new();
        let mut lower: Vec<Option<usize>> = Vec::new();
        let mut of_row = Vec::with_capacity(m);
        let mut keys: Vec<Option<usize>> = Vec::new();
        for i in 0..m {
            let key = first_nz(i);
            let partner = (0..rows.len()).find(|&r| {
                lower[r].is_none()
                    && keys[r] == key
                    && (0..n).all(|j| a[(i, j)] == -a[(rows[r], j)])
            });
            if let Some(r) = partner {
                lower[r] = Some(i);
                of_row.push((r, -1.0));
            } else {
                of_row.push((rows.len(), 1.0));
                rows.push(i);
                keys.push(key);
                upper.push(Some(i));
                lower.push(None);
            }
        }
        let d = DMatrix::from_fn(rows.len(), n, |r, j| a[(rows[r], j)]);
        Self { d, upper, lower, of_row }
    }
}

/// The independent blocks: for each, its variables and its distinct rows (increasing),
/// and for each distinct row its (block, local index), `None` for a row on no variable.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Blocks {
    pub(super) vars: Vec<Vec<usize>>,
    pub(super) rows: Vec<Vec<usize>>,
    pub(super) of_row: Vec<Option<(usize, usize)>>,
}

impl Blocks {
    /// Variables joined by a nonzero of H or by a shared row of D are in one block;
    /// blocks are numbered by their first variable.
    pub(super) fn of(h: &DMatrix<f64>, d: &DMatrix<f64>) -> Self {
        let n = h.nrows();
        let n_base = d.nrows();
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
        let mut vars: Vec<Vec<usize>> = Vec::new();
        let mut var_part = vec![0; n];
        for j in 0..n {
            let root = uf.find(j);
            let idx = roots.iter().position(|&r| r == root).unwrap_or_else(|| {
                roots.push(root);
                vars.push(Vec::new());
                roots.len() - 1
            });
            vars[idx].push(j);
            var_part[j] = idx;
        }
        let mut rows: Vec<Vec<usize>> = vec![Vec::new(); vars.len()];
        let mut of_row = vec![None; n_base];
        for r in 0..n_base {
            if let Some(j) = (0..n).find(|&j| d[(r, j)] != 0.0) {
                let pi = var_part[j];
                of_row[r] = Some((pi, rows[pi].len()));
                rows[pi].push(r);
            }
        }
        Self { vars, rows, of_row }
    }
}

/// Union–find over the variables (path halving, smaller root wins).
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn opposite_rows_pair_and_repeats_do_not() {
        // Rows: x0 ≤ ., −x0 ≤ ., x1 + x2 ≤ ., x0 ≤ . (a repeat), −x1 − x2 ≤ ., 0 ≤ ., 0 ≤ .
        #[rustfmt::skip]
        let a = DMatrix::from_row_slice(7, 3, &[
            1.0, 0.0, 0.0,
            -1.0, 0.0, 0.0,
            0.0, 1.0, 1.0,
            1.0, 0.0, 0.0,
            0.0, -1.0, -1.0,
            0.0, 0.0, 0.0,
            0.0, 0.0, 0.0,
        ]);
        let rows = DistinctRows::of(&a);
        assert_eq!(rows.d.nrows(), 4);
        assert_eq!(rows.upper, vec![Some(0), Some(2), Some(3), Some(5)]);
        assert_eq!(rows.lower, vec![Some(1), Some(4), None, Some(6)]);
        assert_eq!(
            rows.of_row,
            vec![(0, 1.0), (0, -1.0), (1, 1.0), (2, 1.0), (1, -1.0), (3, 1.0), (3, -1.0)]
        );
    }

    #[test]
    fn blocks_follow_the_coupling() {
        // H couples x0–x1; a row couples x2–x3; x4 is alone; the last row is on no
        // variable.
        let mut h = DMatrix::identity(5, 5);
        h[(0, 1)] = 0.5;
        h[(1, 0)] = 0.5;
        #[rustfmt::skip]
        let d = DMatrix::from_row_slice(4, 5, &[
            0.0, 0.0, 1.0, -1.0, 0.0,
            1.0, 0.0, 0.0, 0.0, 0.0,
            0.0, 0.0, 0.0, 0.0, 2.0,
            0.0, 0.0, 0.0, 0.0, 0.0,
        ]);
        let b = Blocks::of(&h, &d);
        assert_eq!(b.vars, vec![vec![0, 1], vec![2, 3], vec![4]]);
        assert_eq!(b.rows, vec![vec![1], vec![0], vec![2]]);
        assert_eq!(b.of_row, vec![Some((1, 0)), Some((0, 0)), Some((2, 0)), None]);
    }
}
