//! The QP layer: dense strictly convex quadratic programs
//!
//! ```text
//! minimize ½ xᵀ H x + fᵀ x   subject to   A x ≤ b
//! ```
//!
//! with H (n × n) symmetric positive definite and A (m × n) fixed when a solver is
//! built ([`QpMatrices`]), and f, b given at every solve ([`Qp`]). This is what changes
//! between the steps of an MPC: the structure stays, the linear term and the bounds
//! move. Nothing here knows of the MPC; the formulation (`tracking::mpc`) builds the
//! matrices once per model and the vectors once per step.
//!
//! Two solvers implement [`QpSolver`]:
//!
//! - [`DualActiveSet`] (`active_set/`): an exact dual active-set method (Goldfarb–Idnani)
//!   on the QP split into its independent blocks, with a cached Cholesky factor of H,
//!   an updated LDLᵀ factor of the active rows, an optional primal warm start, and an
//!   exact polish of an approximate active set ([`DualActiveSet::polish`]);
//! - [`ClarabelQp`] (`clarabel.rs`): the Clarabel interior-point solver, built once and
//!   reused between solves through its data-update functions.
//!
//! Multipliers are reported one per row of A, in A's order, ≥ 0 at a solution; the
//! KKT conditions are H x + f + Aᵀ λ = 0, A x ≤ b, λ ≥ 0, λᵢ (b − A x)ᵢ = 0.

pub mod active_set;
pub mod clarabel;
mod problem;
pub(crate) mod sparse;

pub use active_set::{ActiveSetSettings, DualActiveSet};
pub use clarabel::{ClarabelQp, ClarabelSettings};
pub use problem::{
    Qp, QpFailure, QpMatrices, QpResult, QpSetupError, QpSolution, QpSolver, WarmStart,
};

#[cfg(test)]
mod tests;
