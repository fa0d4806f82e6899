//! The depth estimate Ẑ*₁ of the homography servo off by 0.5× to 2× the true 1.5 m
//! (`docs/servo.md` §9.1): measured convergence rates against the first-order analysis.
//! Exact calibration, one camera, regulation to F*, the built-in servo gains
//! (k_v = 0.8, k_ω = 1.2 s⁻¹), Δt = 0.01 s. Prints the table of docs/servo.md §9.1
//! (`cargo test -p uavtrack-models --test servo_depth -- --nocapture`).
//!
//! Analysis: with ρ = Ẑ*₁ / Z*₁ the law's L̂_v is L_v / ρ, so
//! ė_v = −ρ k_v e_v + (1 − ρ) L_vω ω_c, and ẽ_ωn decays at k_ω untouched (the rotation
//! law has no depth). Translation-only offsets (ω_c ≡ 0): e_v decays at ρ k_v, sampled
//! −ln(1 − ρ k_v Δt)/Δt. With a rotation offset the coupling term adds the mode k_ω:
//! the slowest of ρ k_v and k_ω wins once the faster has died out (ρ = 1 has no coupling).

use uavtrack_models::servo::control::ServoSettings;
use uavtrack_models::servo::sim::{ClosedLoopSettings, Scene, fit_decay_rate, run};

const K_V: f64 = 0.8;
const K_W: f64 = 1.2;
const Z1_STAR_M: f64 = 1.5;
const RHOS: [f64; 5] = [0.5, 0.75, 1.0, 1.5, 2.0];

/// Fitted translation rate of a regulation run with depth ratio `rho` over the samples
/// with e_v between `lo` and `hi` times its initial value; also ‖ẽ_ωn(0)‖.
fn rate(rho: f64, rot: [f64; 3], lo: f64, hi: f64) -> (f64, f64) {
    let s = ClosedLoopSettings {
        servo: ServoSettings {
            k_v_per_s: K_V,
            k_w_per_s: K_W,
            z1_star_hat_m: rho * Z1_STAR_M,
            ..Default::default()
        },
        initial_rot_rad: rot,
        duration_s: 30.0,
        ..Default::default()
    };
    let r = run(&s, &Scene::default()).unwrap();
    let t: Vec<f64> = r.records.iter().map(|x| x.t_s).collect();
    let e: Vec<f64> = r.records.iter().map(|x| x.e_v_norm).collect();
    let k = fit_decay_rate(&t, &e, 0.0, lo * e[0], hi * e[0]).unwrap();
    (k, r.records[0].e_wn_norm)
}

#[test]
fn translation_rate_scales_with_the_depth_ratio() {
    // Translation-only offset: the rate is ρ k_v exactly (sampled); tolerance 0.5 %.
    eprintln!(
        "| Ẑ*₁ / Z*₁ | predicted ρ k_v (sampled) | fitted, translation offset | fitted, rotation + translation offset | predicted min(ρ k_v, k_ω) |"
    );
    eprintln!("|---|---|---|---|---|");
    let dt = 0.01;
    for rho in RHOS {
        let predicted = -(1.0 - rho * K_V * dt).ln() / dt;
        let (k, ew0) = rate(rho, [0.0; 3], 1e-6, 0.5);
        assert!(ew0 < 1e-12, "translation-only start has no rotation error: {ew0}");
        assert!((k / predicted - 1.0).abs() <= 5e-3, "ρ {rho}: fitted {k}, predicted {predicted}");
        // With the default rotation offset, fitted over 1e-3 … 1e-6 of the initial error
        // (the tail): the slower mode, within 5 % (ρ = 1.5 puts both modes at 1.2 and a
        // t·e^{−1.2 t} term: fitted a little below; tolerance 10 % there).
        let (k_rot, _) = rate(rho, [0.1, -0.15, 0.3], 1e-6, 1e-3);
        let slow = (rho * K_V).min(K_W);
        let tol = if (rho * K_V - K_W).abs() < 1e-9 { 0.10 } else { 0.05 };
        eprintln!("| {rho} | {predicted:.4} | {k:.4} | {k_rot:.4} | {slow:.2} |");
        assert!((k_rot / slow - 1.0).abs() <= tol, "ρ {rho}: tail rate {k_rot}, slow mode {slow}");
    }
}
