//! The problem every solver of this layer takes: fixed matrices, per-solve vectors,
//! the solution, the failures, and the [`QpSolver`] trait.

use nalgebra::{DMatrix, DVector};

/// The fixed part of a QP: H (n × n, symmetric positive definite) and A (m × n).
#[derive(Debug, Clone, PartialEq)]
pub struct QpMatrices {
    h: DMatrix<f64>,
    a: DMatrix<f64>,
}

impl QpMatrices {
    /// Checks the shapes (H square, n ≥ 1, A with n columns; m = 0 is allowed), that
    /// every entry is finite and that H is exactly symmetric (symmetrize with
    /// (H + Hᵀ)/2 first). Positive definiteness is checked by the solvers.
    pub fn new(h: DMatrix<f64>, a: DMatrix<f64>) -> Result<Self, QpSetupError> {
        let shape = |m: &DMatrix<f64>| format!("{}×{}", m.nrows(), m.ncols());
        let n = h.nrows();
        if n == 0 || h.ncols() != n {
            return Err(QpSetupError::Shape {
                what: "H",
                expected: "n×n with n ≥ 1".into(),
                got: shape(&h),
            });
        }
        if a.ncols() != n {
            return Err(QpSetupError::Shape {
                what: "A",
                expected: format!("m×{n}"),
                got: shape(&a),
            });
        }
        for (what, m) in [("H", &h), ("A", &a)] {
            if m.iter().any(|v| !v.is_finite()) {
                return Err(QpSetupError::NonFinite { what });
            }
        }
        if (0..n).any(|i| (0..i).any(|j| h[(i, j)] != h[(j, i)])) {
            return Err(QpSetupError::NotSymmetric);
        }
        Ok(Self { h, a })
    }

    /// H.
    #[must_use]
    pub fn h(&self) -> &DMatrix<f64> {
        &self.h
    }

    /// A.
    #[must_use]
    pub fn a(&self) -> &DMatrix<f64> {
        &self.a
    }

    /// Number of variables n.
    #[must_use]
    pub fn n(&self) -> usize {
        self.h.nrows()
    }

    /// Number of constraint rows m.
    #[must_use]
    pub fn m(&self) -> usize {
        self.a.nrows()
    }
}

/// Why a solver could not be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum QpSetupError {
    /// A matrix has the wrong size.
    #[error("{what} has shape {got}, expected {expected}")]
    Shape {
        /// Which matrix.
        what: &'static str,
        /// The size required.
        expected: String,
        /// The size given.
        got: String,
    },
    /// A matrix holds NaN or infinity.
    #[error("{what} is not finite")]
    NonFinite {
        /// Which matrix.
        what: &'static str,
    },
    /// H is not exactly symmetric.
    #[error("H is not symmetric")]
    NotSymmetric,
    /// H is not numerically positive definite (Cholesky failed).
    #[error("H is not positive definite")]
    NotPositiveDefinite,
    /// A solver setting is out of range.
    #[error("solver setting `{what}` is out of range")]
    Setting {
        /// Which setting.
        what: &'static str,
    },
    /// Clarabel refused the problem.
    #[error("Clarabel: {0}")]
    Clarabel(String),
}

/// The vectors of one solve: f (n) and b (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Qp<'a> {
    /// Linear term f.
    pub f: &'a [f64],
    /// Right-hand side b of A x ≤ b.
    pub b: &'a [f64],
}

/// A primal guess for the solver to start from (e.g. the previous MPC plan shifted by
/// one step); solvers that cannot warm start ignore it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WarmStart<'a> {
    /// Guess of x (n).
    pub x: &'a [f64],
}

/// A solution of a QP.
#[derive(Debug, Clone, PartialEq)]
pub struct QpSolution {
    /// x (n).
    pub x: DVector<f64>,
    /// One multiplier per row of A, in A's order (0 for inactive rows).
    pub multipliers: DVector<f64>,
    /// The rows the solver reports active, increasing: λᵢ > 0 for the active-set
    /// method, λᵢ > sᵢ (multiplier above slack) for the interior point.
    pub active: Vec<usize>,
    /// Iterations: rows added plus rows dropped (active set), or interior-point
    /// iterations.
    pub iterations: u32,
    /// ½ xᵀ H x + fᵀ x.
    pub objective: f64,
    /// True when x is the unconstrained optimum −H⁻¹ f, which met every row: no
    /// iteration was needed.
    pub closed_form: bool,
}

/// Why a solve ended without a solution.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum QpFailure {
    /// The rows cannot all be met.
    #[error("infeasible")]
    Infeasible,
    /// The iteration limit was reached.
    #[error("iteration limit")]
    IterationLimit,
    /// A numerical failure (non-finite values, a factorization that failed, a result
    /// that does not verify).
    #[error("numerical failure")]
    Numerical,
    /// f, b or the warm start have the wrong length or non-finite values.
    #[error("bad input vectors")]
    BadInput,
}

/// What a solve returns.
pub type QpResult = Result<QpSolution, QpFailure>;

/// A QP solver for the fixed matrices it was built with.
pub trait QpSolver {
    /// Solves the QP with this solver's H and A and the vectors of `qp`, optionally
    /// starting from `warm`. Never panics on bad numbers: they give a [`QpFailure`].
    fn solve(&mut self, qp: &Qp<'_>, warm: Option<&WarmStart<'_>>) -> QpResult;
}

/// Checks the lengths and finiteness of the vectors of a solve.
pub(crate) fn check_vectors(n: usize, m: usize, qp: &Qp<'_>, warm: Option<&WarmStart<'_>>) -> bool {
    qp.f.len() == n
        && qp.b.len() == m
        && qp.f.iter().chain(qp.b).all(|v| v.is_finite())
        && warm.is_none_or(|w| w.x.len() == n && w.x.iter().all(|v| v.is_finite()))
}
