//! Benchmarks of one condensed MPC step on the known-answer case
//! `fixtures/mpc/qp_case_gimbaled.json` (K = 25, 75 variables, 250 rows, 48 active),
//! and of the QP layer alone on the same QP: the dual active-set solver, and Clarabel
//! reused between solves against a new Clarabel solver per solve.

// `criterion_group!` generates an undocumented public function.
#![allow(missing_docs)]

use criterion::{Criterion, black_box, criterion_group, criterion_main};
use nalgebra::{DMatrix, DVector};
use serde_json::Value;
use uavtrack_models::qp::{
    ActiveSetSettings, ClarabelQp, ClarabelSettings, DualActiveSet, Qp, QpMatrices, QpSolver,
};
use uavtrack_models::tracking::linear::Discrete;
use uavtrack_models::tracking::mpc::{CondensedMpc, MpcLimits, MpcSettings, MpcStatus, MpcWeights};

const CASE: &str = "mpc/qp_case_gimbaled.json"; // in fixtures/

fn vector(v: &Value) -> DVector<f64> {
    let a = v.as_array().unwrap();
    DVector::from_iterator(a.len(), a.iter().map(|x| x.as_f64().unwrap()))
}

fn matrix(v: &Value) -> DMatrix<f64> {
    let rows = v.as_array().unwrap();
    let nc = rows[0].as_array().unwrap().len();
    DMatrix::from_row_iterator(
        rows.len(),
        nc,
        rows.iter().flat_map(|r| r.as_array().unwrap().iter().map(|x| x.as_f64().unwrap())),
    )
}

fn setup(settings: &MpcSettings) -> (CondensedMpc, Discrete, DVector<f64>, DVector<f64>) {
    let json: Value = serde_json::from_str(&uavtrack_fixtures::read(CASE)).unwrap();
    let discrete = Discrete { a: matrix(&json["Ad"]), b: matrix(&json["Bd"]), dt_s: 0.2 };
    let r = vector(&json["R"]);
    let weights = MpcWeights { q: vector(&json["Q"]).as_slice().to_vec(), r: [r[0], r[1], r[2]] };
    let limits = MpcLimits {
        tilt_max_rad: 30f64.to_radians(),
        thrust_min: 0.3,
        thrust_max: 2.0,
        rate_max_rad_s: 1.0,
    };
    let mpc =
        CondensedMpc::new(&discrete, &matrix(&json["C"]), &weights, &limits, settings).unwrap();
    (mpc, discrete, vector(&json["x0"]), vector(&json["Yr"]))
}

fn bench_mpc(c: &mut Criterion) {
    let (mut mpc, discrete, x0, yr) = setup(&MpcSettings::default());

    // Cold: the known-answer case from scratch (dual active set from U*).
    assert_eq!(mpc.solve(&x0, &yr, None).status, MpcStatus::Constrained);
    c.bench_function("mpc_constrained_cold_json_case", |b| {
        b.iter(|| mpc.solve(black_box(&x0), black_box(&yr), None))
    });

    // Warm: the next closed-loop step (x₁ = A x₀ + B u₀), warm-started from the plan.
    let plan = mpc.solve(&x0, &yr, None).u;
    let x1 = &discrete.a * &x0 + &discrete.b * plan.rows(0, 3);
    assert_eq!(mpc.solve(&x1, &yr, Some(&plan)).status, MpcStatus::Constrained);
    c.bench_function("mpc_constrained_warm_next_step", |b| {
        b.iter(|| mpc.solve(black_box(&x1), black_box(&yr), Some(&plan)))
    });

    // Clarabel (reused between solves) with exact polish (the fallback path).
    let (mut clar, _, _, _) =
        setup(&MpcSettings { active_set_enable: false, ..MpcSettings::default() });
    c.bench_function("mpc_constrained_clarabel_json_case", |b| {
        b.iter(|| clar.solve(black_box(&x0), black_box(&yr), None))
    });

    // Unconstrained: a 2 m offset reference, no limit active.
    let mut y_small = DVector::zeros(yr.len());
    for k in 0..25 {
        y_small[5 * k] = 2.0;
        y_small[5 * k + 1] = -1.0;
        y_small[5 * k + 2] = 20.5;
    }
    assert_eq!(mpc.solve(&x0, &y_small, None).status, MpcStatus::Unconstrained);
    c.bench_function("mpc_unconstrained", |b| {
        b.iter(|| mpc.solve(black_box(&x0), black_box(&y_small), None))
    });
}

fn bench_qp(c: &mut Criterion) {
    let (mpc, _, x0, yr) = setup(&MpcSettings::default());
    let data = mpc.qp(&x0, &yr);
    let matrices = QpMatrices::new(data.h, data.a_ineq).unwrap();
    let (f, b) = (data.f.as_slice().to_vec(), data.b_ineq.as_slice().to_vec());
    let qp = Qp { f: &f, b: &b };

    let mut active_set = DualActiveSet::new(&matrices, ActiveSetSettings::default()).unwrap();
    assert!(!active_set.solve(&qp, None).unwrap().closed_form);
    c.bench_function("qp_active_set_cold", |bch| {
        bch.iter(|| active_set.solve(black_box(&qp), None))
    });

    // Built once (first solve), then only q and b are updated.
    let mut reused = ClarabelQp::new(&matrices, ClarabelSettings::default()).unwrap();
    reused.solve(&qp, None).unwrap();
    c.bench_function("qp_clarabel_reused", |bch| bch.iter(|| reused.solve(black_box(&qp), None)));
    c.bench_function("qp_clarabel_fresh", |bch| {
        bch.iter(|| {
            let mut fresh = ClarabelQp::new(&matrices, ClarabelSettings::default()).unwrap();
            fresh.solve(black_box(&qp), None)
        })
    });
}

criterion_group!(benches, bench_mpc, bench_qp);
criterion_main!(benches);
