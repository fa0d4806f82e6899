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

use nalgebra::{DMatrix, DVector};
use serde_json::{Value, json};
use uavtrack_models::tracking::linear::Discrete;
use uavtrack_models::tracking::mpc::{
    CondensedMpc, MpcLimits, MpcSettings, MpcSolution, MpcWeights, QpData,
};

const CASE: &str = "mpc/qp_case_gimbaled.json"; // in fixtures/

fn vector(v: &Value) -> DVector<f64> {
    let a = v.as_array().expect("an array");
    DVector::from_iterator(a.len(), a.iter().map(|x| x.as_f64().expect("a number")))
}

fn matrix(v: &Value) -> DMatrix<f64> {
    let rows = v.as_array().expect("an array of rows");
    let nc = rows[0].as_array().expect("a row").len();
    DMatrix::from_row_iterator(
        rows.len(),
        nc,
        rows.iter().flat_map(|r| {
            r.as_array().expect("a row").iter().map(|x| x.as_f64().expect("a number"))
        }),
    )
}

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
    let case: Value =
        serde_json::from_str(&uavtrack_fixtures::read(CASE)).expect("the fixture is JSON");
    let discrete = Discrete { a: matrix(&case["Ad"]), b: matrix(&case["Bd"]), dt_s: 0.2 };
    let r = vector(&case["R"]);
    let weights = MpcWeights { q: vector(&case["Q"]).as_slice().to_vec(), r: [r[0], r[1], r[2]] };
    // The limits of benches/mpc.rs.
    let limits = MpcLimits {
        tilt_max_rad: 30f64.to_radians(),
        thrust_min: 0.3,
        thrust_max: 2.0,
        rate_max_rad_s: 1.0,
    };
    let mut mpc = CondensedMpc::new(
        &discrete,
        &matrix(&case["C"]),
        &weights,
        &limits,
        &MpcSettings::default(),
    )
    .expect("the fixture's MPC builds");
    let (x0, yr) = (vector(&case["x0"]), vector(&case["Yr"]));
    let cold = mpc.solve(&x0, &yr, None);
    let x1 = &discrete.a * &x0 + &discrete.b * cold.u.rows(0, 3);
    let warm = mpc.solve(&x1, &yr, Some(&cold.u));
    let doc = json!({
        "case": CASE,
        "objective": "minimize 0.5 U'HU + f'U subject to A U <= b",
        "cold": export(&mpc.qp(&x0, &yr), &cold),
        "warm": export(&mpc.qp(&x1, &yr), &warm),
    });
    let mut f = std::fs::File::create(&out).unwrap_or_else(|e| panic!("creating {out}: {e}"));
    f.write_all(doc.to_string().as_bytes()).unwrap_or_else(|e| panic!("writing {out}: {e}"));
}
