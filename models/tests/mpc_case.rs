//! Known-answer test of the condensed MPC against `fixtures/mpc/qp_case_gimbaled.json`
//! (an independently built and solved QP of `docs/tracking.md` §9, KKT-verified to ~1e-12).

use nalgebra::{DMatrix, DVector};
use serde_json::Value;
use uavtrack_models::tracking::linear::Discrete;
use uavtrack_models::tracking::mpc::{
    CondensedMpc, MpcLimits, MpcSettings, MpcStatus, MpcWeights, QpMethod, shift_plan,
};

const CASE: &str = "mpc/qp_case_gimbaled.json"; // in fixtures/

struct Case {
    json: Value,
    discrete: Discrete,
    c: DMatrix<f64>,
    weights: MpcWeights,
    x0: DVector<f64>,
    yr: DVector<f64>,
}

fn vector(v: &Value) -> DVector<f64> {
    DVector::from_iterator(
        v.as_array().unwrap().len(),
        v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()),
    )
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

fn load() -> Case {
    let json: Value = serde_json::from_str(&uavtrack_fixtures::read(CASE)).unwrap();
    let discrete = Discrete {
        a: matrix(&json["Ad"]),
        b: matrix(&json["Bd"]),
        dt_s: json["dt"].as_f64().unwrap(),
    };
    let c = matrix(&json["C"]);
    let r = vector(&json["R"]);
    let weights = MpcWeights { q: vector(&json["Q"]).as_slice().to_vec(), r: [r[0], r[1], r[2]] };
    let x0 = vector(&json["x0"]);
    let yr = vector(&json["Yr"]);
    Case { json, discrete, c, weights, x0, yr }
}

/// The case's limits: tilt 30°, total thrust [0.3, 2.0], rate 1 rad/s.
fn limits() -> MpcLimits {
    MpcLimits {
        tilt_max_rad: 30f64.to_radians(),
        thrust_min: 0.3,
        thrust_max: 2.0,
        rate_max_rad_s: 1.0,
    }
}

fn build(case: &Case, settings: &MpcSettings) -> CondensedMpc {
    assert_eq!(case.json["K"].as_u64().unwrap() as usize, settings.horizon_steps);
    CondensedMpc::new(&case.discrete, &case.c, &case.weights, &limits(), settings).unwrap()
}

/// max |a − b| / max(1, max |b|).
fn rel_err(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let scale = b.iter().fold(1.0f64, |m, v| m.max(v.abs()));
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max) / scale
}

fn max_abs_diff(a: &DVector<f64>, b: &DVector<f64>) -> f64 {
    (a - b).amax()
}

#[test]
fn qp_matrices_match_the_reference_case() {
    // H, f, A_in, b_in equal the file's to 1e-9 relative (to the largest entry of each).
    let case = load();
    let mpc = build(&case, &MpcSettings::default());
    let qp = mpc.qp(&case.x0, &case.yr);
    let h = matrix(&case.json["H"]);
    let a = matrix(&case.json["A_ineq"]);
    assert_eq!(qp.h.shape(), h.shape());
    assert_eq!(qp.a_ineq.shape(), a.shape());
    // Compare row-major flattenings.
    let flat = |m: &DMatrix<f64>| m.transpose().as_slice().to_vec();
    assert!(rel_err(&flat(&qp.h), &flat(&h)) <= 1e-9, "H: {}", rel_err(&flat(&qp.h), &flat(&h)));
    let f = vector(&case.json["f"]);
    assert!(rel_err(qp.f.as_slice(), f.as_slice()) <= 1e-9);
    assert!(rel_err(&flat(&qp.a_ineq), &flat(&a)) <= 1e-9);
    let b = vector(&case.json["b_ineq"]);
    assert!(rel_err(qp.b_ineq.as_slice(), b.as_slice()) <= 1e-9);
}

fn check_solution(case: &Case, mpc: &mut CondensedMpc, previous: Option<&DVector<f64>>) {
    let u_opt = vector(&case.json["U_opt"]);
    let sol = mpc.solve(&case.x0, &case.yr, previous);
    assert_eq!(sol.status, MpcStatus::Constrained);
    // U matches U_opt to 1e-8 absolute.
    let err = max_abs_diff(&sol.u, &u_opt);
    assert!(err <= 1e-8, "max |U − U_opt| = {err:e} ({:?})", sol.method);
    // The active rows are the file's 48.
    let active: Vec<usize> =
        (0..sol.multipliers.len()).filter(|&i| sol.multipliers[i] > 0.0).collect();
    let expected: Vec<usize> = case.json["active_rows"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_u64().unwrap() as usize)
        .collect();
    assert_eq!(active, expected);
    assert_eq!(sol.active_constraints, 48);
    // Multipliers match lambda_opt to 1e-7 relative to the largest.
    let lam = vector(&case.json["lambda_opt"]);
    assert!(rel_err(sol.multipliers.as_slice(), lam.as_slice()) <= 1e-7);
    // Objective = objective_qp + objective_const, 1e-9 relative.
    let j = case.json["objective_qp"].as_f64().unwrap()
        + case.json["objective_const"].as_f64().unwrap();
    let objective = sol.objective.expect("a solution has a cost");
    assert!((objective - j).abs() <= 1e-9 * j.abs(), "{objective} vs {j}");
}

#[test]
fn active_set_solution_matches_the_reference_case() {
    let case = load();
    let mut mpc = build(&case, &MpcSettings::default());
    check_solution(&case, &mut mpc, None);
}

#[test]
fn clarabel_polished_solution_matches_the_reference_case() {
    let case = load();
    let settings = MpcSettings { active_set_enable: false, ..MpcSettings::default() };
    let mut mpc = build(&case, &settings);
    let sol = mpc.solve(&case.x0, &case.yr, None);
    assert_eq!(sol.method, QpMethod::ClarabelPolished);
    check_solution(&case, &mut mpc, None);
}

#[test]
fn warm_started_closed_loop_agrees_with_cold_solves() {
    // Ten closed-loop steps on the linear model: the warm-started solve (previous plan
    // given) and a cold solve of the same step agree to 1e-9 absolute.
    let case = load();
    let mut warm = build(&case, &MpcSettings::default());
    let mut cold = build(&case, &MpcSettings::default());
    let mut x = case.x0.clone();
    let mut previous: Option<DVector<f64>> = None;
    for step in 0..10 {
        let sw = warm.solve(&x, &case.yr, previous.as_ref());
        let sc = cold.solve(&x, &case.yr, None);
        assert_eq!(sw.status, sc.status, "step {step}");
        let err = max_abs_diff(&sw.u, &sc.u);
        assert!(err <= 1e-9, "step {step}: {err:e}");
        let u0 = DVector::from_column_slice(&sw.first_control());
        x = &case.discrete.a * &x + &case.discrete.b * u0;
        previous = Some(sw.u);
    }
    // The shifted plan helper repeats the last step.
    let p = previous.unwrap();
    let s = shift_plan(&p);
    assert_eq!(s.rows(0, 72), p.rows(3, 72));
    assert_eq!(s.rows(72, 3), p.rows(72, 3));
}
