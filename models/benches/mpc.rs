//! Benchmarks of one condensed MPC step on the known-answer case
//! `fixtures/mpc/qp_case_gimbaled.json` (K = 25, 75 variables, 250 rows, 48 active),
//! and of the QP layer alone on the same QP: the dual active-set solver, and Clarabel
//! reused between solves against a new Clarabel solver per solve.

// `criterion_group!` generates an undocumented public function.
#![allow(missing_docs)]

use criterion::{Criterion, black_box, criterion_group, criterion_main};
use nalgebra::DVector;
use uavtrack_models::qp::{
    ActiveSetSettings, ClarabelQp, ClarabelSettings, DualActiveSet, Qp, QpMatrices, QpSolver,
};
use uavtrack_models::tracking::mpc::{MpcSettings, MpcStatus};

#[path = "common/inputs.rs"]
mod inputs;
use inputs::mpc_case as setup;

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
