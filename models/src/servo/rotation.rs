//! SO(3) helpers: cross-product matrix, exponential and logarithm maps, the SE(3)
//! left Jacobian used to integrate a constant twist exactly, projection onto SO(3).
//!
//! The logarithm goes through a unit quaternion extracted with Shepperd's
//! largest-component rule and θ = 2 atan2(‖q_v‖, q_w) with q_w ≥ 0, which is accurate
//! at θ → 0 (no 0/0) and at θ → π (no ill-conditioned acos); θ ∈ [0, π].

use nalgebra::{Matrix3, SVD, Vector3};

/// Below this angle (rad) the series expansions replace the closed forms.
const SMALL_ANGLE_RAD: f64 = 1e-4;

/// The cross-product matrix [v]×, so that `skew(a) * b == a.cross(&b)`.
#[must_use]
#[rustfmt::skip]
pub fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(
        0.0, -v.z, v.y,
        v.z, 0.0, -v.x,
        -v.y, v.x, 0.0,
    )
}

/// The exponential map: the rotation by angle ‖φ‖ about φ/‖φ‖ (Rodrigues).
#[must_use]
pub fn exp_so3(phi: &Vector3<f64>) -> Matrix3<f64> {
    let th = phi.norm();
    let k = skew(phi);
    let (a, b) = if th < SMALL_ANGLE_RAD {
        let t2 = th * th;
        (1.0 - t2 / 6.0, 0.5 - t2 / 24.0)
    } else {
        (th.sin() / th, (1.0 - th.cos()) / (th * th))
    };
    Matrix3::identity() + k * a + k * k * b
}

/// The logarithm map: φ = u θ with θ ∈ [0, π] for a rotation matrix `r`.
///
/// Robust near θ = 0 and θ = π (see the module doc). At exactly θ = π the sign of the
/// axis is arbitrary (both are correct). Input that is not exactly orthonormal is
/// treated through its nearest quaternion, which is adequate for round-off errors.
#[must_use]
pub fn log_so3(r: &Matrix3<f64>) -> Vector3<f64> {
    let (w, v) = quaternion_from_matrix(r);
    let s = v.norm();
    if s < 1e-12 {
        // θ ≈ 2 s / w; φ = v θ / s ≈ 2 v / w.
        return v * (2.0 / w.max(1e-300));
    }
    let th = 2.0 * s.atan2(w);
    v * (th / s)
}

/// The rotation angle θ ∈ [0, π] of `r`.
#[must_use]
pub fn rotation_angle(r: &Matrix3<f64>) -> f64 {
    let (w, v) = quaternion_from_matrix(r);
    2.0 * v.norm().atan2(w)
}

/// Unit quaternion (w, v) of `r` with w ≥ 0 (Shepperd's method).
fn quaternion_from_matrix(r: &Matrix3<f64>) -> (f64, Vector3<f64>) {
    let tr = r[(0, 0)] + r[(1, 1)] + r[(2, 2)];
    let (w, x, y, z);
    if tr >= r[(0, 0)] && tr >= r[(1, 1)] && tr >= r[(2, 2)] {
        let q = 0.5 * (1.0 + tr).max(0.0).sqrt();
        let f = 0.25 / q;
        w = q;
        x = (r[(2, 1)] - r[(1, 2)]) * f;
        y = (r[(0, 2)] - r[(2, 0)]) * f;
        z = (r[(1, 0)] - r[(0, 1)]) * f;
    } else if r[(0, 0)] >= r[(1, 1)] && r[(0, 0)] >= r[(2, 2)] {
        let q = 0.5 * (1.0 + r[(0, 0)] - r[(1, 1)] - r[(2, 2)]).max(0.0).sqrt();
        let f = 0.25 / q;
        x = q;
        w = (r[(2, 1)] - r[(1, 2)]) * f;
        y = (r[(0, 1)] + r[(1, 0)]) * f;
        z = (r[(0, 2)] + r[(2, 0)]) * f;
    } else if r[(1, 1)] >= r[(2, 2)] {
        let q = 0.5 * (1.0 - r[(0, 0)] + r[(1, 1)] - r[(2, 2)]).max(0.0).sqrt();
        let f = 0.25 / q;
        y = q;
        w = (r[(0, 2)] - r[(2, 0)]) * f;
        x = (r[(0, 1)] + r[(1, 0)]) * f;
        z = (r[(1, 2)] + r[(2, 1)]) * f;
    } else {
        let q = 0.5 * (1.0 - r[(0, 0)] - r[(1, 1)] + r[(2, 2)]).max(0.0).sqrt();
        let f = 0.25 / q;
        z = q;
        w = (r[(1, 0)] - r[(0, 1)]) * f;
        x = (r[(0, 2)] + r[(2, 0)]) * f;
        y = (r[(1, 2)] + r[(2, 1)]) * f;
    }
    let n = (w * w + x * x + y * y + z * z).sqrt();
    let sign = if w < 0.0 { -1.0 } else { 1.0 };
    (sign * w / n, Vector3::new(x, y, z) * (sign / n))
}

/// The left Jacobian of SO(3), J(φ) = ∫₀¹ exp(sφ) ds: a constant body twist (v, ω)
/// held for dt moves the origin by R J(ω dt) v dt.
#[must_use]
pub fn left_jacobian(phi: &Vector3<f64>) -> Matrix3<f64> {
    let th = phi.norm();
    let k = skew(phi);
    let (a, b) = if th < SMALL_ANGLE_RAD {
        let t2 = th * th;
        (0.5 - t2 / 24.0, 1.0 / 6.0 - t2 / 120.0)
    } else {
        let t2 = th * th;
        ((1.0 - th.cos()) / t2, (th - th.sin()) / (t2 * th))
    };
    Matrix3::identity() + k * a + k * k * b
}

/// The rotation nearest to `m` in the Frobenius norm (U diag(1, 1, det) Vᵀ); `None` when
/// `m` is not finite.
#[must_use]
pub fn project_to_so3(m: &Matrix3<f64>) -> Option<Matrix3<f64>> {
    if !m.iter().all(|x| x.is_finite()) {
        return None;
    }
    let svd = SVD::new(*m, true, true);
    let (u, vt) = (svd.u?, svd.v_t?);
    let mut d = Matrix3::identity();
    if (u * vt).determinant() < 0.0 {
        d[(2, 2)] = -1.0;
    }
    Some(u * d * vt)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn vec3() -> impl Strategy<Value = Vector3<f64>> {
        (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64).prop_map(|(a, b, c)| Vector3::new(a, b, c))
    }

    proptest! {
        /// log(exp(φ)) = φ for ‖φ‖ < π − 1e-6; tolerance 1e-9 absolute.
        #[test]
        fn log_inverts_exp(dir in vec3(), th in 0.0..(std::f64::consts::PI - 1e-6)) {
            prop_assume!(dir.norm() > 1e-3);
            let phi = dir.normalize() * th;
            let back = log_so3(&exp_so3(&phi));
            prop_assert!((back - phi).norm() < 1e-9, "{phi} -> {back}");
        }

        /// exp(φ) is orthonormal with det 1; tolerance 1e-12.
        #[test]
        fn exp_is_rotation(phi in vec3()) {
            let r = exp_so3(&(phi * 3.0));
            prop_assert!((r.transpose() * r - Matrix3::identity()).norm() < 1e-12);
            prop_assert!((r.determinant() - 1.0).abs() < 1e-12);
        }
    }

    /// Tiny angles: no 0/0, relative error 1e-9 at θ = 1e-10 and 1e-6.
    #[test]
    fn log_near_zero() {
        for th in [1e-10, 1e-6, 1e-4] {
            let phi = Vector3::new(0.3, -0.5, 0.8).normalize() * th;
            let back = log_so3(&exp_so3(&phi));
            assert!((back - phi).norm() < 1e-9 * th, "θ = {th}: {back}");
        }
        assert_eq!(log_so3(&Matrix3::identity()), Vector3::zeros());
    }

    /// θ = π − ε and π: the angle to 1e-9, the axis up to sign to 1e-6.
    #[test]
    fn log_near_pi() {
        let u = Vector3::new(0.2, -0.9, 0.4).normalize();
        for eps in [1e-3, 1e-7, 0.0] {
            let th = std::f64::consts::PI - eps;
            let back = log_so3(&exp_so3(&(u * th)));
            assert!((back.norm() - th).abs() < 1e-9, "ε = {eps}: |φ| = {}", back.norm());
            let d = (back.normalize() - u).norm().min((back.normalize() + u).norm());
            assert!(d < 1e-6, "ε = {eps}: axis {back}");
        }
    }

    /// The left Jacobian equals the numerical integral ∫₀¹ exp(sφ) ds; tolerance 1e-8
    /// (Simpson's rule with 200 panels).
    #[test]
    fn left_jacobian_is_integral() {
        for phi in [Vector3::new(0.3, -1.2, 0.7), Vector3::new(1e-6, 0.0, 2e-6)] {
            let n = 200;
            let mut acc = Matrix3::zeros();
            for i in 0..=n {
                let s = i as f64 / n as f64;
                let w = if i == 0 || i == n {
                    1.0
                } else if i % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                acc += exp_so3(&(phi * s)) * w;
            }
            acc /= 3.0 * n as f64;
            assert!((acc - left_jacobian(&phi)).norm() < 1e-8);
        }
    }
}
