//! Writes the condensed QPs of the MPC benchmark (`benches/mpc.rs`) as JSON, so that other
//! solvers (DAQP from Python in `scripts/bench/bench_daqp.py`) solve the identical
//! problems and their answers can be compared with this crate's.
//!
//! ```text
//! cargo run --release -p uavtrack-models --example export_qp -- OUT.json
//! ```
//!
//! The case is the known-answer fixture `fixtures/mpc/qp_case_gimbaled.json` (K = 25,
//! 75 variables, 250 rows), the same setup as the benchmark: `cold` is the QP of its
//! state x₀, `warm` the QP of the next closed-loop step x₁ = A x₀ + B u₀ (what the
//! `mpc_constrained_warm_next_step` benchmark solves, warm-started from the plan of x₀).
//! Each QP is "minimize ½ UᵀHU + fᵀU subject to A U ≤ b" (H row-major, A row-major), with
//! this crate's solution `u`, its status and the rows active at that solution
//! (|A U − b| ≤ 1e-9, as indices).

// An example, not a library: its one function needs no docs.
#![allow(missing_docs)]

use std::io::Write as _;

use nalgebra::DMatrix;
use serde_json::{Value, json};
use uavtrack_models::tracking::mpc::{MpcSettings, MpcSolution, QpData};

#[path = "../benches/common/inputs.rs"]
mod inputs;

fn rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows()).map(|i| m.row(i).iter().copied().collect()).collect()
}

fn export(qp: &QpData, sol: &MpcSolution) -> Value {
    let slack = &qp.a_ineq * &sol.u - &qp.b_ineq;
    let active: Vec<usize> = (0..slack.len()).filter(|&i| slack[i].abs() <= 1e-9).collect();
    json!({
        "H": rows(&qp.h),
        "f": qp.f.as_slice(),
        "A": rows(&qp.a_ineq),
        "b": qp.b_ineq.as_slice(),
        "u": sol.u.as_slice(),
        "status": format!("{:?}", sol.status),
        "active_rows": active,
    })
}

fn main() {
    let Some(out) = std::env::args().nth(1) else {
        eprintln!("usage: export_qp OUT.json");
        std::process::exit(2);
    };
    // The case and the setup of benches/mpc.rs.
    let (mut mpc, discrete, x0, yr) = inputs::mpc_case(&MpcSettings::default());
    let cold = mpc.solve(&x0, &yr, None);
    let x1 = &discrete.a * &x0 + &discrete.b * cold.u.rows(0, 3);
    let warm = mpc.solve(&x1, &yr, Some(&cold.u));
    let doc = json!({
        "case": inputs::MPC_CASE,
        "objective": "minimize 0.5 U'HU + f'U subject to A U <= b",
        "cold": export(&mpc.qp(&x0, &yr), &cold),
        "warm": export(&mpc.qp(&x1, &yr), &warm),
    });
    let mut f = std::fs::File::create(&out).unwrap_or_else(|e| panic!("creating {out}: {e}"));
    f.write_all(doc.to_string().as_bytes()).unwrap_or_else(|e| panic!("writing {out}: {e}"));
}
