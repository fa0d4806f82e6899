//! Known-answer tests of the QP layer: small QPs solved by hand, run through
//! [`QpSolver`] for both solvers. Tolerances: the active-set method is exact to
//! rounding (1e-12); Clarabel stops at its tolerance 1e-10 on the gap and residuals,
//! which leaves x within 1e-7 here.

use nalgebra::{DMatrix, DVector};

use super::*;

const EXACT: f64 = 1e-12;
const INTERIOR: f64 = 1e-7;

fn matrices(h: &[f64], a: &[f64], n: usize) -> QpMatrices {
    QpMatrices::new(DMatrix::from_row_slice(n, n, h), DMatrix::from_row_slice(a.len() / n, n, a))
        .unwrap()
}

fn active_set(m: &QpMatrices) -> DualActiveSet {
    DualActiveSet::new(m, ActiveSetSettings::default()).unwrap()
}

fn clarabel(m: &QpMatrices) -> ClarabelQp {
    ClarabelQp::new(m, ClarabelSettings::default()).unwrap()
}

fn close(got: &DVector<f64>, want: &[f64], tol: f64) {
    assert_eq!(got.len(), want.len());
    for (g, w) in got.iter().zip(want) {
        assert!((g - w).abs() <= tol, "{got:?} vs {want:?} (tolerance {tol:e})");
    }
}

/// Feasibility, λ ≥ 0, stationarity and complementarity of `s`, each to `tol`.
fn kkt(m: &QpMatrices, qp: &Qp<'_>, s: &QpSolution, tol: f64) {
    let f = DVector::from_column_slice(qp.f);
    let b = DVector::from_column_slice(qp.b);
    let slack = &b - m.a() * &s.x;
    assert!(slack.iter().all(|&v| v >= -tol), "slack {slack:?}");
    assert!(s.multipliers.iter().all(|&l| l >= -tol), "λ {:?}", s.multipliers);
    let stat = m.h() * &s.x + &f + m.a().transpose() * &s.multipliers;
    assert!(stat.amax() <= tol, "stationarity {stat:?}");
    let compl = s.multipliers.iter().zip(slack.iter()).map(|(l, s)| (l * s).abs());
    assert!(compl.fold(0.0, f64::max) <= tol);
}

/// H = [[2, 1], [1, 2]], f = (−3, −3): x* = (1, 1), objective −3 (½·6 − 6). The rows
/// x₀ ≤ 5, −x₀ ≤ 5, x₁ ≤ 5 are slack.
#[test]
fn unconstrained_optimum_is_the_closed_form() {
    let m = matrices(&[2.0, 1.0, 1.0, 2.0], &[1.0, 0.0, -1.0, 0.0, 0.0, 1.0], 2);
    let qp = Qp { f: &[-3.0, -3.0], b: &[5.0, 5.0, 5.0] };
    let s = active_set(&m).solve(&qp, None).unwrap();
    assert!(s.closed_form);
    assert_eq!((s.iterations, s.active.len()), (0, 0));
    close(&s.x, &[1.0, 1.0], EXACT);
    assert!((s.objective + 3.0).abs() <= EXACT);
    assert_eq!(s.multipliers, DVector::zeros(3));
    let c = clarabel(&m).solve(&qp, None).unwrap();
    assert!(!c.closed_form && c.active.is_empty());
    close(&c.x, &[1.0, 1.0], INTERIOR);
    assert!((c.objective + 3.0).abs() <= INTERIOR);
}

/// Two blocks: x₀, x₁ coupled by H = [[2, 1], [1, 2]] with f = (−3, −3), and x₂ with
/// H = 1, f = 1 (x* = (1, 1, −1)). Rows: x₀ ≤ 0.5 (0), −x₀ ≤ 5 (1), −x₂ ≤ 0.5 (2),
/// x₁ ≤ 5 (3). By hand: x₀ = 0.5 is active, so 0.5 + 2x₁ = 3 → x₁ = 1.25 and
/// 2·0.5 + 1.25 − 3 + λ₀ = 0 → λ₀ = 0.75; x₂ ≥ −0.5 is active, −0.5 + 1 − λ₂ = 0 →
/// λ₂ = 0.5. Objective ½(0.5 + 1.25 + 3.125) − 5.25 + (0.125 − 0.5) = −3.1875.
fn two_blocks() -> (QpMatrices, [f64; 3], [f64; 4]) {
    #[rustfmt::skip]
    let h = [
        2.0, 1.0, 0.0,
        1.0, 2.0, 0.0,
        0.0, 0.0, 1.0,
    ];
    #[rustfmt::skip]
    let a = [
        1.0, 0.0, 0.0,
        -1.0, 0.0, 0.0,
        0.0, 0.0, -1.0,
        0.0, 1.0, 0.0,
    ];
    (matrices(&h, &a, 3), [-3.0, -3.0, 1.0], [0.5, 5.0, 0.5, 5.0])
}

#[test]
fn one_active_bound_per_block() {
    let (m, f, b) = two_blocks();
    let qp = Qp { f: &f, b: &b };
    let x = [0.5, 1.25, -0.5];
    let lam = [0.75, 0.0, 0.5, 0.0];
    let mut a = active_set(&m);
    assert_eq!(a.block_count(), 2);
    let s = a.solve(&qp, None).unwrap();
    assert!(!s.closed_form);
    assert_eq!(s.active, vec![0, 2]);
    assert_eq!(s.iterations, 2);
    close(&s.x, &x, EXACT);
    close(&s.multipliers, &lam, EXACT);
    assert!((s.objective + 3.1875).abs() <= EXACT, "{}", s.objective);
    kkt(&m, &qp, &s, EXACT);

    let mut c = clarabel(&m);
    let sc = c.solve(&qp, None).unwrap();
    assert_eq!(sc.active, vec![0, 2]);
    close(&sc.x, &x, INTERIOR);
    close(&sc.multipliers, &lam, INTERIOR);
    kkt(&m, &qp, &sc, INTERIOR);
    // Clarabel's active rows, polished, give the exact answer.
    let p = a.polish(&qp, &sc.active).unwrap();
    assert_eq!(p.iterations, 0);
    close(&p.x, &x, EXACT);
    close(&p.multipliers, &lam, EXACT);
    // A slightly wrong set (row 3 added, row 2 missing) is corrected by dual iterations.
    let p = a.polish(&qp, &[0, 3]).unwrap();
    assert!(p.iterations > 0);
    close(&p.x, &x, EXACT);
}

#[test]
fn a_warm_start_gives_the_same_solution() {
    // From the solution itself (both active rows within the warm-start slack) and from
    // a poor guess (x₀ far below its lower bound): the same x to 1e-12.
    let (m, f, b) = two_blocks();
    let qp = Qp { f: &f, b: &b };
    let mut a = active_set(&m);
    for guess in [[0.5, 1.25, -0.5], [-9.0, 0.0, 3.0]] {
        let s = a.solve(&qp, Some(&WarmStart { x: &guess })).unwrap();
        close(&s.x, &[0.5, 1.25, -0.5], EXACT);
        assert_eq!(s.active, vec![0, 2]);
    }
    // Warm-started from the solution nothing is added or dropped.
    let s = a.solve(&qp, Some(&WarmStart { x: &[0.5, 1.25, -0.5] })).unwrap();
    assert_eq!(s.iterations, 0);
}

#[test]
fn degenerate_repeated_and_redundant_rows() {
    // The two-block QP with x₀ ≤ 0.5 repeated and x₀ + x₁ ≤ 1.75, which passes through
    // the solution: three rows active at (0.5, 1.25), linearly dependent. x is unique,
    // the multipliers are not: check x and the KKT conditions.
    #[rustfmt::skip]
    let a = [
        1.0, 0.0, 0.0,
        1.0, 0.0, 0.0,
        1.0, 1.0, 0.0,
        0.0, 0.0, -1.0,
    ];
    let (base, f, _) = two_blocks();
    let m = QpMatrices::new(base.h().clone(), DMatrix::from_row_slice(4, 3, &a)).unwrap();
    let b = [0.5, 0.5, 1.75, 0.5];
    let qp = Qp { f: &f, b: &b };
    let x = [0.5, 1.25, -0.5];
    let mut a = active_set(&m);
    let s = a.solve(&qp, None).unwrap();
    close(&s.x, &x, EXACT);
    kkt(&m, &qp, &s, EXACT);
    // The interior point converges slowly onto a degenerate vertex: 1e-5 here (this is
    // why the MPC polishes Clarabel's result). The polish of its active rows is exact.
    let c = clarabel(&m).solve(&qp, None).unwrap();
    close(&c.x, &x, 1e-5);
    kkt(&m, &qp, &c, 1e-5);
    let p = a.polish(&qp, &c.active).unwrap();
    close(&p.x, &x, EXACT);
    kkt(&m, &qp, &p, EXACT);
}

#[test]
fn infeasible_rows_are_reported() {
    // x₀ ≤ −1 and x₀ ≥ 1 (one two-sided row with lo > hi); and x₀ + x₁ ≤ −1 with
    // x₀, x₁ ≥ 0 (found by the dual iterations).
    let (h, f) = ([2.0, 1.0, 1.0, 2.0], [-3.0, -3.0]);
    let m = matrices(&h, &[1.0, 0.0, -1.0, 0.0], 2);
    let qp = Qp { f: &f, b: &[-1.0, -1.0] };
    assert_eq!(active_set(&m).solve(&qp, None), Err(QpFailure::Infeasible));
    assert_eq!(clarabel(&m).solve(&qp, None), Err(QpFailure::Infeasible));
    let m = matrices(&h, &[1.0, 1.0, -1.0, 0.0, 0.0, -1.0], 2);
    let qp = Qp { f: &f, b: &[-1.0, 0.0, 0.0] };
    assert_eq!(active_set(&m).solve(&qp, None), Err(QpFailure::Infeasible));
    assert_eq!(clarabel(&m).solve(&qp, None), Err(QpFailure::Infeasible));
    // A zero row with b < 0 can never be met; with b ≥ 0 it is ignored.
    let m = matrices(&h, &[0.0, 0.0], 2);
    assert_eq!(active_set(&m).solve(&Qp { f: &f, b: &[-1.0] }, None), Err(QpFailure::Infeasible));
    let s = active_set(&m).solve(&Qp { f: &f, b: &[0.0] }, None).unwrap();
    close(&s.x, &[1.0, 1.0], EXACT);
}

#[test]
fn bad_shapes_and_inputs_are_errors() {
    let sq = |n: usize, v: &[f64]| DMatrix::from_row_slice(n, n, v);
    let a = DMatrix::from_row_slice(1, 2, &[1.0, 0.0]);
    let shape = |r: Result<QpMatrices, QpSetupError>| match r {
        Err(QpSetupError::Shape { what, .. }) => what,
        other => panic!("{other:?}"),
    };
    assert_eq!(shape(QpMatrices::new(DMatrix::zeros(2, 3), a.clone())), "H");
    assert_eq!(shape(QpMatrices::new(DMatrix::zeros(0, 0), DMatrix::zeros(0, 0))), "H");
    assert_eq!(shape(QpMatrices::new(DMatrix::identity(3, 3), a.clone())), "A");
    assert_eq!(
        QpMatrices::new(sq(2, &[1.0, f64::NAN, f64::NAN, 1.0]), a.clone()),
        Err(QpSetupError::NonFinite { what: "H" })
    );
    assert_eq!(
        QpMatrices::new(sq(2, &[1.0, 0.5, 0.4, 1.0]), a.clone()),
        Err(QpSetupError::NotSymmetric)
    );
    let indefinite = QpMatrices::new(sq(2, &[1.0, 0.0, 0.0, -1.0]), a.clone()).unwrap();
    assert_eq!(
        DualActiveSet::new(&indefinite, ActiveSetSettings::default()).err(),
        Some(QpSetupError::NotPositiveDefinite)
    );
    let bad = ActiveSetSettings { max_iter: 0, ..ActiveSetSettings::default() };
    assert!(DualActiveSet::new(&indefinite, bad).is_err());
    let m = QpMatrices::new(DMatrix::identity(2, 2), a).unwrap();
    let solvers: [&mut dyn QpSolver; 2] = [&mut active_set(&m), &mut clarabel(&m)];
    for s in solvers {
        let bad = |s: &mut dyn QpSolver, f: &[f64], b: &[f64], w: Option<&[f64]>| {
            s.solve(&Qp { f, b }, w.map(|x| WarmStart { x }).as_ref())
        };
        assert_eq!(bad(s, &[1.0], &[1.0], None), Err(QpFailure::BadInput));
        assert_eq!(bad(s, &[1.0, 1.0], &[], None), Err(QpFailure::BadInput));
        assert_eq!(bad(s, &[1.0, 1.0], &[f64::NAN], None), Err(QpFailure::BadInput));
        assert_eq!(bad(s, &[f64::INFINITY, 1.0], &[1.0], None), Err(QpFailure::BadInput));
        assert_eq!(bad(s, &[1.0, 1.0], &[1.0], Some(&[0.0])), Err(QpFailure::BadInput));
        // ... and a good call afterwards still solves: x = −f = (−1, −1).
        close(&bad(s, &[1.0, 1.0], &[1.0], None).unwrap().x, &[-1.0, -1.0], INTERIOR);
    }
    // Continuing without a prepared QP is refused.
    assert_eq!(active_set(&m).solve_prepared(None), Err(QpFailure::BadInput));
}

/// A sequence of QPs with the same H and A and moving f, b (the MPC's situation).
fn moving(k: usize) -> ([f64; 3], [f64; 4]) {
    let t = k as f64;
    ([-3.0 + 0.4 * t, -3.0 - 0.3 * t, 1.0 - 0.2 * t], [0.5 - 0.05 * t, 5.0, 0.5, 1.0 + 0.1 * t])
}

#[test]
fn a_reused_clarabel_agrees_with_a_fresh_one() {
    // One solver object over 12 solves (built once, then update_q/update_b) against a
    // new one per solve: x and λ agree to 1e-8 (both stop at tolerance 1e-10; their
    // cost scalings differ), and with the exact answer of the active-set method to
    // 1e-7. A clone continues bit-identically.
    let (m, _, _) = two_blocks();
    let mut reused = clarabel(&m);
    let mut exact = active_set(&m);
    for k in 0..12 {
        let (f, b) = moving(k);
        let qp = Qp { f: &f, b: &b };
        let r = reused.solve(&qp, None).unwrap();
        let fresh = clarabel(&m).solve(&qp, None).unwrap();
        assert!((&r.x - &fresh.x).amax() <= 1e-8, "step {k}");
        assert!((&r.multipliers - &fresh.multipliers).amax() <= 1e-8, "step {k}");
        assert_eq!(r.active, fresh.active, "step {k}");
        let e = exact.solve(&qp, None).unwrap();
        assert!((&r.x - &e.x).amax() <= INTERIOR, "step {k}");
        if k == 5 {
            let mut copy = reused.clone();
            let (f, b) = moving(6);
            let qp = Qp { f: &f, b: &b };
            assert_eq!(copy.solve(&qp, None), reused.clone().solve(&qp, None));
        }
    }
    assert_eq!(reused.builds(), 1);
}

#[test]
fn the_solvers_are_send() {
    fn send<T: Send>() {}
    send::<DualActiveSet>();
    send::<ClarabelQp>();
}
