//! Unit tests of the condensed MPC: closed forms, KKT conditions, agreement of the
//! solvers, fallbacks.

use super::*;
use crate::tracking::camera::CameraMount;
use crate::tracking::linear::{LinearParams, output_matrix, zoh};
use proptest::prelude::*;

fn model() -> Discrete {
    let p = LinearParams::default();
    let a = DMatrix::from_row_slice(NX, NX, p.a().transpose().as_slice());
    let b = DMatrix::from_row_slice(NX, NU, p.b().transpose().as_slice());
    zoh(&a, &b, 0.2)
}

fn weights(ny: usize) -> MpcWeights {
    let mut q = vec![1.0, 1.0, 0.5, 5.0, 5.0];
    q.resize(ny, 2.0);
    MpcWeights { q, r: [20.0, 20.0, 1.0] }
}

fn hover(z_m: f64) -> DVector<f64> {
    let mut x = DVector::zeros(NX);
    x[ix::Z] = z_m;
    x
}

/// A static reference: position (x, y, z), zero attitude, and for the fixed camera
/// the footprint at (x, y).
fn reference(ny: usize, k: usize, pos: [f64; 3]) -> DVector<f64> {
    let mut y = DVector::zeros(ny * k);
    for j in 0..k {
        y[ny * j] = pos[0];
        y[ny * j + 1] = pos[1];
        y[ny * j + 2] = pos[2];
        if ny == 7 {
            y[ny * j + 5] = pos[0];
            y[ny * j + 6] = pos[1];
        }
    }
    y
}

/// Outputs at steps 1..K by direct simulation of x⁺ = A x + B u, y = C x.
fn simulate(d: &Discrete, c: &DMatrix<f64>, x0: &DVector<f64>, u: &DVector<f64>) -> DVector<f64> {
    let k = u.len() / NU;
    let ny = c.nrows();
    let mut x = x0.clone();
    let mut y = DVector::zeros(ny * k);
    for j in 0..k {
        x = &d.a * &x + &d.b * u.rows(NU * j, NU);
        y.rows_mut(ny * j, ny).copy_from(&(c * &x));
    }
    y
}

#[test]
fn settings_validation_names_the_field() {
    assert!(MpcLimits::default().validate().is_ok());
    assert!(MpcSettings::default().validate().is_ok());
    assert!(MpcWeights::default().validate().is_ok());
    let bad = MpcLimits { thrust_min: 1.2, ..MpcLimits::default() };
    assert_eq!(bad.validate().unwrap_err().field, "thrust_min");
    let bad = MpcLimits { tilt_max_rad: 2.0, ..MpcLimits::default() };
    assert_eq!(bad.validate().unwrap_err().field, "tilt_max_rad");
    let bad = MpcLimits { thrust_max: f64::NAN, ..MpcLimits::default() };
    assert_eq!(bad.validate().unwrap_err().field, "thrust_max");
    let bad = MpcSettings { horizon_steps: 0, ..MpcSettings::default() };
    assert_eq!(bad.validate().unwrap_err().field, "horizon_steps");
    let bad = MpcWeights { r: [1.0, 0.0, 1.0], ..MpcWeights::default() };
    assert_eq!(bad.validate().unwrap_err().field, "r");
    // Shape errors from new().
    let d = model();
    let c = output_matrix(&CameraMount::Gimbaled, 20.0);
    let err =
        CondensedMpc::new(&d, &c, &weights(7), &MpcLimits::default(), &MpcSettings::default());
    assert!(matches!(err, Err(MpcError::Shape { what: "weights.q", .. })));
}

#[test]
fn hover_models_split_into_three_channels() {
    for mount in [CameraMount::Gimbaled, CameraMount::FIXED_NADIR] {
        let c = output_matrix(&mount, 35.0);
        let mpc = CondensedMpc::new(
            &model(),
            &c,
            &weights(c.nrows()),
            &MpcLimits::default(),
            &MpcSettings::default(),
        )
        .unwrap();
        assert_eq!(mpc.block_count(), 3);
    }
}

#[test]
fn unconstrained_step_equals_the_closed_form() {
    // Loose limits: U = (K_cabᵀQ̄K_cab + R̄)⁻¹ K_cabᵀQ̄ (Y_R − K_ca x₀) with K_ca,
    // K_cab built here by direct simulation and the system solved by full LU.
    // Tolerance 1e-10 relative to max |U|.
    let d = model();
    let loose =
        MpcLimits { tilt_max_rad: 1.5, thrust_min: 0.01, thrust_max: 10.0, rate_max_rad_s: 100.0 };
    for mount in [CameraMount::Gimbaled, CameraMount::FIXED_NADIR] {
        let c = output_matrix(&mount, 25.0);
        let ny = c.nrows();
        let w = weights(ny);
        let settings = MpcSettings::default();
        let k = settings.horizon_steps;
        let n = NU * k;
        let mut mpc = CondensedMpc::new(&d, &c, &w, &loose, &settings).unwrap();
        let mut x0 = hover(20.0);
        x0[ix::VX] = 1.0;
        x0[ix::THETA_C] = 0.05;
        let y_ref = reference(ny, k, [3.0, -2.0, 22.0]);

        let free = simulate(&d, &c, &x0, &DVector::zeros(n));
        let mut kcab = DMatrix::zeros(ny * k, n);
        for l in 0..n {
            let mut e = DVector::zeros(n);
            e[l] = 1.0;
            kcab.set_column(l, &simulate(&d, &c, &DVector::zeros(NX), &e));
        }
        let qbar = DMatrix::from_diagonal(&DVector::from_fn(ny * k, |i, _| w.q[i % ny]));
        let rbar = DMatrix::from_diagonal(&DVector::from_fn(n, |i, _| w.r[i % NU]));
        let lhs = kcab.transpose() * &qbar * &kcab + rbar;
        let rhs = kcab.transpose() * &qbar * (&y_ref - &free);
        let u_ref = lhs.full_piv_lu().solve(&rhs).unwrap();

        let sol = mpc.solve(&x0, &y_ref, None);
        assert_eq!(sol.status, MpcStatus::Unconstrained);
        assert_eq!(sol.active_constraints, 0);
        let err = (&sol.u - &u_ref).amax() / u_ref.amax().max(1.0);
        assert!(err <= 1e-10, "{mount:?}: relative error {err:e}");
        // The reported cost is J of the plan, by simulation; 1e-9 relative.
        let e = simulate(&d, &c, &x0, &sol.u) - &y_ref;
        let j = (e.transpose() * &qbar * &e)[0]
            + sol.u.iter().enumerate().map(|(i, u)| w.r[i % NU] * u * u).sum::<f64>();
        let objective = sol.objective.unwrap();
        assert!((objective - j).abs() <= 1e-9 * j.abs(), "{objective} vs {j}");
    }
}

/// Checks feasibility and the KKT conditions of `sol` for the QP `qp`.
fn check_kkt(qp: &QpData, sol: &MpcSolution) -> Result<(), TestCaseError> {
    let u = &sol.u;
    let lam = &sol.multipliers;
    let s = &qp.b_ineq - &qp.a_ineq * u;
    // Every row satisfied to 1e-9.
    prop_assert!(s.min() >= -1e-9, "violation {:e}", -s.min());
    // Multipliers nonnegative: λ ≥ −1e-9.
    prop_assert!(lam.min() >= -1e-9, "λ min {:e}", lam.min());
    // Stationarity ‖HU + f + Aᵀλ‖∞ ≤ 1e-7 · max(1, ‖f‖∞, ‖HU‖∞).
    let hu = &qp.h * u;
    let scale = 1f64.max(qp.f.amax()).max(hu.amax());
    let stat = (&hu + &qp.f + qp.a_ineq.transpose() * lam).amax();
    prop_assert!(stat <= 1e-7 * scale, "stationarity {stat:e} (scale {scale:e})");
    // Complementarity |λ_i s_i| ≤ 1e-9 · max(1, max λ).
    let lmax = lam.amax().max(1.0);
    let compl = lam.iter().zip(s.iter()).map(|(l, s)| (l * s).abs()).fold(0.0, f64::max);
    prop_assert!(compl <= 1e-9 * lmax, "complementarity {compl:e}");
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn constrained_steps_satisfy_kkt_and_agree_with_clarabel(
        fixed in any::<bool>(),
        target in (-80.0..80.0f64, -80.0..80.0f64, 10.0..120.0f64),
        z0 in 10.0..100.0f64,
        vel in (-6.0..6.0f64, -6.0..6.0f64, -3.0..3.0f64),
        cmd in (-0.45..0.45f64, -0.45..0.45f64, -0.6..0.9f64),
        att in (-0.3..0.3f64, -0.3..0.3f64),
        ref_vel in (-10.0..10.0f64, -10.0..10.0f64),
    ) {
        let d = model();
        let mount = if fixed { CameraMount::FIXED_NADIR } else { CameraMount::Gimbaled };
        let c = output_matrix(&mount, z0);
        let ny = c.nrows();
        let settings = MpcSettings::default();
        let k = settings.horizon_steps;
        let limits = MpcLimits::default();
        let mut mpc = CondensedMpc::new(&d, &c, &weights(ny), &limits, &settings).unwrap();
        let clarabel_only = MpcSettings { active_set_enable: false, ..settings };
        let mut clar =
            CondensedMpc::new(&d, &c, &weights(ny), &limits, &clarabel_only).unwrap();
        let mut x0 = hover(z0);
        x0[ix::VX] = vel.0;
        x0[ix::VY] = vel.1;
        x0[ix::VZ] = vel.2;
        x0[ix::PHI_C] = cmd.0;
        x0[ix::THETA_C] = cmd.1;
        x0[ix::THRUST] = cmd.2;
        x0[ix::PHI] = att.0;
        x0[ix::THETA] = att.1;
        let mut y_ref = reference(ny, k, [target.0, target.1, target.2]);
        for j in 0..k {
            let t = 0.2 * (j + 1) as f64;
            y_ref[ny * j] += ref_vel.0 * t;
            y_ref[ny * j + 1] += ref_vel.1 * t;
            if ny == 7 {
                y_ref[ny * j + 5] += ref_vel.0 * t;
                y_ref[ny * j + 6] += ref_vel.1 * t;
            }
        }
        let qp = mpc.qp(&x0, &y_ref);
        let sol = mpc.solve(&x0, &y_ref, None);
        prop_assert_eq!(sol.status, MpcStatus::Constrained);
        check_kkt(&qp, &sol)?;
        let sc = clar.solve(&x0, &y_ref, None);
        prop_assert_eq!(sc.status, MpcStatus::Constrained);
        prop_assert_eq!(sc.method, QpMethod::ClarabelPolished);
        check_kkt(&qp, &sc)?;
        // Active set and Clarabel (polished) agree to 1e-7.
        let diff = (&sol.u - &sc.u).amax();
        prop_assert!(diff <= 1e-7, "|U_as − U_clarabel| = {diff:e} ({:?})", sc.method);
        // A warm-started re-solve from the shifted plan gives the same plan, 1e-9.
        let again = mpc.solve(&x0, &y_ref, Some(&sol.u));
        prop_assert!((&again.u - &sol.u).amax() <= 1e-9);
    }
}

fn far_case() -> (Discrete, DMatrix<f64>, DVector<f64>, DVector<f64>) {
    let c = output_matrix(&CameraMount::Gimbaled, 20.0);
    (model(), c, hover(20.0), reference(5, 25, [30.0, 20.0, 60.0]))
}

#[test]
fn solver_failure_falls_back_to_the_shifted_previous_plan() {
    // Clarabel limited to one iteration, active set disabled: the step fails and
    // returns the previous plan shifted by one step (exactly), or hover.
    let (d, c, x0, y_ref) = far_case();
    let settings =
        MpcSettings { active_set_enable: false, clarabel_max_iter: 1, ..Default::default() };
    let mut mpc = CondensedMpc::new(&d, &c, &weights(5), &MpcLimits::default(), &settings).unwrap();
    let previous = DVector::from_fn(75, |i, _| 0.01 * i as f64);
    let sol = mpc.solve(&x0, &y_ref, Some(&previous));
    assert_eq!(sol.status, MpcStatus::Fallback { reason: FallbackReason::IterationLimit });
    assert_eq!(sol.method, QpMethod::None);
    assert_eq!(sol.u, shift_plan(&previous));
    assert!(sol.u.iter().all(|v| v.is_finite()));
    let sol = mpc.solve(&x0, &y_ref, None);
    assert!(matches!(sol.status, MpcStatus::Fallback { .. }));
    assert_eq!(sol.u, DVector::zeros(75));
}

#[test]
fn infeasible_limits_fall_back() {
    // φ_c = 0.9 rad cannot return inside 30° in one step at 1 rad/s (0.2 rad per
    // step): both solvers report infeasibility and the command is hover.
    let (d, c, mut x0, y_ref) = far_case();
    x0[ix::PHI_C] = 0.9;
    for active_set_enable in [true, false] {
        let settings = MpcSettings { active_set_enable, ..Default::default() };
        let mut mpc =
            CondensedMpc::new(&d, &c, &weights(5), &MpcLimits::default(), &settings).unwrap();
        let sol = mpc.solve(&x0, &y_ref, None);
        assert_eq!(sol.status, MpcStatus::Fallback { reason: FallbackReason::Infeasible });
        assert_eq!(sol.u, DVector::zeros(75));
    }
}

#[test]
fn invalid_input_falls_back() {
    let (d, c, x0, y_ref) = far_case();
    let mut mpc =
        CondensedMpc::new(&d, &c, &weights(5), &MpcLimits::default(), &MpcSettings::default())
            .unwrap();
    let invalid = MpcStatus::Fallback { reason: FallbackReason::InvalidInput };
    let previous = mpc.solve(&x0, &y_ref, None).u;
    let mut bad_x = x0.clone();
    bad_x[ix::VX] = f64::NAN;
    let sol = mpc.solve(&bad_x, &y_ref, Some(&previous));
    assert_eq!(sol.status, invalid);
    assert_eq!(sol.u, shift_plan(&previous));
    let mut bad_y = y_ref.clone();
    bad_y[7] = f64::INFINITY;
    let sol = mpc.solve(&x0, &bad_y, None);
    assert_eq!(sol.status, invalid);
    assert_eq!(sol.u, DVector::zeros(75));
    assert_eq!(mpc.solve(&x0, &y_ref.rows(0, 10).into_owned(), None).status, invalid);
    let mut bad_prev = previous.clone();
    bad_prev[3] = f64::NAN;
    let sol = mpc.solve(&x0, &y_ref, Some(&bad_prev));
    assert_eq!(sol.status, invalid);
    assert!(sol.u.iter().all(|v| v.is_finite()));
    // A valid call afterwards still solves.
    assert_eq!(mpc.solve(&x0, &y_ref, Some(&previous)).status, MpcStatus::Constrained);
}

#[test]
fn shift_plan_repeats_the_last_step() {
    let u = DVector::from_fn(9, |i, _| i as f64);
    let s = shift_plan(&u);
    assert_eq!(s.as_slice(), &[3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 6.0, 7.0, 8.0]);
}

#[test]
fn a_fallback_has_no_objective() {
    let (d, c, mut x0, y_ref) = far_case();
    x0[ix::PHI_C] = 0.9;
    let mut mpc =
        CondensedMpc::new(&d, &c, &weights(5), &MpcLimits::default(), &MpcSettings::default())
            .unwrap();
    let sol = mpc.solve(&x0, &y_ref, None);
    assert!(matches!(sol.status, MpcStatus::Fallback { .. }));
    assert_eq!(sol.objective, None);
}

#[test]
fn a_reused_clarabel_gives_the_plans_of_fresh_ones() {
    // Twelve closed-loop steps of the Clarabel-only MPC (one Clarabel object per MPC,
    // updated in place) against a new MPC for every step: same status and method, and
    // plans equal to 1e-9 (both are polished to an exact KKT solve of the same active
    // set; tolerance for the rounding of the raw interior points that pick the set).
    let (d, c, mut x, y_ref) = far_case();
    let settings = MpcSettings { active_set_enable: false, ..MpcSettings::default() };
    let build =
        || CondensedMpc::new(&d, &c, &weights(5), &MpcLimits::default(), &settings).unwrap();
    let mut reused = build();
    let mut constrained = 0;
    for step in 0..12 {
        let a = reused.solve(&x, &y_ref, None);
        let b = build().solve(&x, &y_ref, None);
        assert_eq!((a.status, a.method), (b.status, b.method), "step {step}");
        let diff = (&a.u - &b.u).amax();
        assert!(diff <= 1e-9, "step {step}: {diff:e}");
        constrained += usize::from(a.method == QpMethod::ClarabelPolished);
        x = &d.a * &x + &d.b * a.u.rows(0, NU);
    }
    assert!(constrained >= 6, "{constrained} constrained steps");
    assert_eq!(reused.clarabel.builds(), 1);
}
