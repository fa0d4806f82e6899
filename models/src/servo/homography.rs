//! Homographies between two views of the plane π: the normalized DLT on pixels, the
//! Euclidean homography Ĥ = Â⁻¹ G Â scaled and signed, its decomposition
//! Ĥ = R̂ + x̂_h n̂ᵀ with all solutions, and the selection rules.
//!
//! Convention: `from` is the view whose frame F the normal n is expressed in, `to` the
//! view F* it maps to: m̄* = R m̄ + x_f, so m* = α H m with H = R + x_h nᵀ,
//! x_h = x_f / d (d = nᵀ m̄ > 0, the distance from F to π) and α = Z / Z*.
//!
//! Decomposition (Faugeras's SVD method in the form of Ma, Soatto, Košecká and Sastry,
//! *An Invitation to 3-D Vision*, §5.3): with Ĥ scaled to σ₂ = 1 and HᵀH = V Σ² Vᵀ,
//! u₁,₂ = (√(1 − σ₃²) v₁ ± √(σ₁² − 1) v₃) / √(σ₁² − σ₃²); for each u:
//! U = [v₂, u, v₂ × u], W = [Ĥv₂, Ĥu, Ĥv₂ × Ĥu], R = W Uᵀ, n = v₂ × u,
//! x_h = (Ĥ − R) n; and the same with (n, x_h) negated: four solutions. When
//! σ₁² − σ₃² is below a tolerance the motion is a pure rotation: R = Ĥ (projected onto
//! SO(3)), x_h = 0 and the normal is undetermined (a prior is returned).

use nalgebra::{DMatrix, Matrix3, SVD, Vector3};

use super::camera::Intrinsics;
use super::rotation::project_to_so3;

/// Why a homography could not be estimated or decomposed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HomographyStatus {
    /// Fewer than four correspondences.
    TooFewPoints {
        /// Number of correspondences given.
        count: usize,
    },
    /// The two point lists differ in length.
    CountMismatch,
    /// Collinear or coincident points: the normalized design matrix has a null space of
    /// dimension > 1, or the estimate is (nearly) singular.
    Degenerate,
    /// A non-finite input or result.
    NonFinite,
    /// The depth ratios α_i do not all have the same sign.
    InconsistentDepth,
    /// No decomposition passes the positive-depth test n̂ᵀ m̂_i > 0.
    NoPositiveDepthSolution,
}

/// Tolerances of estimation and decomposition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HomographyTolerances {
    /// Degenerate when the second smallest singular value of the normalized design
    /// matrix, or the smallest of the normalized G, is below this fraction of the
    /// largest (default 1e-9).
    pub degenerate_rel: f64,
    /// Pure rotation when σ₁² − σ₃² of the scaled Ĥ is below this (default 1e-10).
    pub pure_rotation: f64,
}

impl Default for HomographyTolerances {
    fn default() -> Self {
        Self { degenerate_rel: 1e-9, pure_rotation: 1e-10 }
    }
}

/// Hartley's normalizing similarity: centroid to the origin, mean distance √2.
fn normalizing_transform(pts: &[[f64; 2]]) -> Option<Matrix3<f64>> {
    let n = pts.len() as f64;
    let cx = pts.iter().map(|p| p[0]).sum::<f64>() / n;
    let cy = pts.iter().map(|p| p[1]).sum::<f64>() / n;
    let md = pts.iter().map(|p| (p[0] - cx).hypot(p[1] - cy)).sum::<f64>() / n;
    if !(md.is_finite() && md > 1e-300) {
        return None;
    }
    let s = std::f64::consts::SQRT_2 / md;
    Some(Matrix3::new(s, 0.0, -s * cx, 0.0, s, -s * cy, 0.0, 0.0, 1.0))
}

/// The projective homography G with `to_i ∝ G from_i`, by the normalized DLT (exact for
/// four points, least squares in the algebraic error beyond). Scaled to unit Frobenius
/// norm; the overall sign is arbitrary.
pub fn dlt_homography(
    from: &[[f64; 2]],
    to: &[[f64; 2]],
    tol: &HomographyTolerances,
) -> Result<Matrix3<f64>, HomographyStatus> {
    if from.len() != to.len() {
        return Err(HomographyStatus::CountMismatch);
    }
    let n = from.len();
    if n < 4 {
        return Err(HomographyStatus::TooFewPoints { count: n });
    }
    if !from.iter().chain(to).all(|p| p[0].is_finite() && p[1].is_finite()) {
        return Err(HomographyStatus::NonFinite);
    }
    let t1 = normalizing_transform(from).ok_or(HomographyStatus::Degenerate)?;
    let t2 = normalizing_transform(to).ok_or(HomographyStatus::Degenerate)?;
    // At least nine rows so that the SVD returns the full 9 × 9 V.
    let mut a = DMatrix::<f64>::zeros((2 * n).max(9), 9);
    for i in 0..n {
        let x = t1 * Vector3::new(from[i][0], from[i][1], 1.0);
        let y = t2 * Vector3::new(to[i][0], to[i][1], 1.0);
        let (u, v) = (y.x, y.y);
        for j in 0..3 {
            a[(2 * i, 3 + j)] = -x[j];
            a[(2 * i, 6 + j)] = v * x[j];
            a[(2 * i + 1, j)] = x[j];
            a[(2 * i + 1, 6 + j)] = -u * x[j];
        }
    }
    let svd = SVD::new(a, false, true);
    let vt = svd.v_t.ok_or(HomographyStatus::NonFinite)?;
    let sv = &svd.singular_values; // sorted descending
    if !sv.iter().all(|s| s.is_finite()) {
        return Err(HomographyStatus::NonFinite);
    }
    if sv[7] <= tol.degenerate_rel * sv[0] {
        return Err(HomographyStatus::Degenerate);
    }
    let h = vt.row(8);
    let hn = Matrix3::new(h[0], h[1], h[2], h[3], h[4], h[5], h[6], h[7], h[8]);
    let t2_inv = t2.try_inverse().ok_or(HomographyStatus::Degenerate)?;
    let g = t2_inv * hn * t1;
    let g = g / g.norm();
    if !g.iter().all(|x| x.is_finite()) {
        return Err(HomographyStatus::NonFinite);
    }
    let gs = SVD::new(t2 * g * t1.try_inverse().ok_or(HomographyStatus::Degenerate)?, false, false)
        .singular_values;
    if gs[2] <= tol.degenerate_rel * gs[0] {
        return Err(HomographyStatus::Degenerate);
    }
    Ok(g)
}

/// A Euclidean homography estimate between two views, scaled and signed.
#[derive(Debug, Clone, PartialEq)]
pub struct EuclideanHomography {
    /// Ĥ = Â⁻¹ G Â, scaled so its middle singular value is 1, signed so α_i > 0.
    pub h: Matrix3<f64>,
    /// Estimated normalized coordinates m̂_i = Â⁻¹ p_i of the `from` view.
    pub m_from: Vec<Vector3<f64>>,
    /// Depth ratios α_i = m̂*_iz / (Ĥ m̂_i)_z = Z_i / Z*_i (all > 0).
    pub alpha: Vec<f64>,
}

/// Estimates Ĥ from pixels `from_px` (view F) to `to_px` (view F*), both interpreted with
/// the intrinsics guess `a_hat`: G by [`dlt_homography`], then Ĥ = Â⁻¹ G Â.
pub fn euclidean_homography(
    from_px: &[[f64; 2]],
    to_px: &[[f64; 2]],
    a_hat: &Intrinsics,
    tol: &HomographyTolerances,
) -> Result<EuclideanHomography, HomographyStatus> {
    let g = dlt_homography(from_px, to_px, tol)?;
    let h = a_hat.inverse() * g * a_hat.matrix();
    let sv = SVD::new(h, false, false).singular_values;
    if !(sv[1].is_finite() && sv[1] > 0.0) {
        return Err(HomographyStatus::Degenerate);
    }
    let mut h = h / sv[1];
    let m_from: Vec<Vector3<f64>> = from_px.iter().map(|p| a_hat.normalize(p)).collect();
    let mut alpha: Vec<f64> = m_from.iter().map(|m| 1.0 / (h * m).z).collect();
    if !alpha.iter().all(|a| a.is_finite()) {
        return Err(HomographyStatus::NonFinite);
    }
    let positive = alpha.iter().filter(|a| **a > 0.0).count();
    if positive == 0 {
        h = -h;
        alpha.iter_mut().for_each(|a| *a = -*a);
    } else if positive != alpha.len() {
        return Err(HomographyStatus::InconsistentDepth);
    }
    Ok(EuclideanHomography { h, m_from, alpha })
}

/// One solution of Ĥ = R + x_h nᵀ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Decomposition {
    /// Rotation R (F to F*: m̄* = R m̄ + x_f).
    pub rotation: Matrix3<f64>,
    /// Scaled translation x_h = x_f / d, in F*.
    pub x_h: Vector3<f64>,
    /// Unit normal n of π in F (nᵀ m̄ = d > 0 for points of π).
    pub normal: Vector3<f64>,
    /// True when the motion was treated as a pure rotation (x_h = 0, `normal` is the
    /// prior, not an estimate).
    pub pure_rotation: bool,
}

/// All solutions of `h` (scaled to σ₂ = 1 internally; the sign must already give
/// positive depths): four in general, one for a pure rotation, whose normal is
/// `prior_normal_to` (a normal in F*) rotated into F. Empty if `h` is not finite.
#[must_use]
pub fn decompose(
    h: &Matrix3<f64>,
    prior_normal_to: &Vector3<f64>,
    tol: &HomographyTolerances,
) -> Vec<Decomposition> {
    if !h.iter().all(|x| x.is_finite()) {
        return Vec::new();
    }
    let svd = SVD::new(*h, false, true);
    let Some(vt) = svd.v_t else { return Vec::new() };
    let sv = svd.singular_values;
    if sv[1].is_nan() || sv[1] <= 0.0 {
        return Vec::new();
    }
    let h = h / sv[1];
    let s1 = (sv[0] / sv[1]).powi(2);
    let s3 = (sv[2] / sv[1]).powi(2);
    if s1 - s3 < tol.pure_rotation {
        let Some(r) = project_to_so3(&h) else { return Vec::new() };
        let n_to = prior_normal_to.try_normalize(1e-300).unwrap_or(Vector3::z());
        return vec![Decomposition {
            rotation: r,
            x_h: Vector3::zeros(),
            normal: r.transpose() * n_to,
            pure_rotation: true,
        }];
    }
    let v1: Vector3<f64> = vt.row(0).transpose();
    let v2: Vector3<f64> = vt.row(1).transpose();
    let v3: Vector3<f64> = vt.row(2).transpose();
    let a = (1.0 - s3).max(0.0).sqrt();
    let b = (s1 - 1.0).max(0.0).sqrt();
    let c = (s1 - s3).sqrt();
    let mut out = Vec::with_capacity(4);
    for u in [(v1 * a + v3 * b) / c, (v1 * a - v3 * b) / c] {
        let big_u = Matrix3::from_columns(&[v2, u, v2.cross(&u)]);
        let (hv2, hu) = (h * v2, h * u);
        let w = Matrix3::from_columns(&[hv2, hu, hv2.cross(&hu)]);
        let r = w * big_u.transpose();
        let n = v2.cross(&u);
        let x = (h - r) * n;
        out.push(Decomposition { rotation: r, x_h: x, normal: n, pure_rotation: false });
        out.push(Decomposition { rotation: r, x_h: -x, normal: -n, pure_rotation: false });
    }
    out
}

/// Below this ‖x_h‖ the parallax is too weak for the normal (and so the positive-depth
/// test) to be trusted under noise: if no candidate passes the test, those with
/// ‖x_h‖ below it are used instead.
pub const WEAK_PARALLAX: f64 = 0.05;

/// Picks one of `candidates`: only those with n̂ᵀ m̂_i > 0 for every point `m_from`
/// (points in front of F; pure-rotation solutions always pass), or if there are none,
/// those with ‖x_h‖ < [`WEAK_PARALLAX`] (near pure rotation, where noise makes the
/// normal arbitrary); then, if `previous` is given, the one closest to it
/// (‖R − R_prev‖_F + ‖n − n_prev‖), otherwise the one whose normal in F*, R n, is closest
/// to `approx_normal_to`. `None` if none qualifies.
#[must_use]
pub fn select(
    candidates: &[Decomposition],
    m_from: &[Vector3<f64>],
    approx_normal_to: &Vector3<f64>,
    previous: Option<&Decomposition>,
) -> Option<Decomposition> {
    let visible =
        |c: &&Decomposition| c.pure_rotation || m_from.iter().all(|m| c.normal.dot(m) > 0.0);
    let any_visible = candidates.iter().any(|c| visible(&c));
    let valid = candidates
        .iter()
        .filter(|c| if any_visible { visible(c) } else { c.x_h.norm() < WEAK_PARALLAX });
    let score = |c: &Decomposition| match previous {
        Some(p) => (c.rotation - p.rotation).norm() + (c.normal - p.normal).norm(),
        None => -(c.rotation * c.normal).dot(approx_normal_to),
    };
    valid.min_by(|a, b| score(a).total_cmp(&score(b))).copied()
}

/// Estimate, decompose and select in one call.
///
/// `previous` enables continuity; `approx_normal_to` is the approximate normal in F*
/// (also the prior normal of a pure rotation when there is no previous solution).
pub fn estimate_and_decompose(
    from_px: &[[f64; 2]],
    to_px: &[[f64; 2]],
    a_hat: &Intrinsics,
    approx_normal_to: &Vector3<f64>,
    previous: Option<&Decomposition>,
    tol: &HomographyTolerances,
) -> Result<(EuclideanHomography, Decomposition), HomographyStatus> {
    let eh = euclidean_homography(from_px, to_px, a_hat, tol)?;
    let prior = previous.map_or(*approx_normal_to, |p| p.rotation * p.normal);
    let cands = decompose(&eh.h, &prior, tol);
    if cands.is_empty() {
        return Err(HomographyStatus::NonFinite);
    }
    let chosen = select(&cands, &eh.m_from, approx_normal_to, previous)
        .ok_or(HomographyStatus::NoPositiveDepthSolution)?;
    Ok((eh, chosen))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::servo::rotation::exp_so3;
    use proptest::prelude::*;

    /// Plane points in F*: the plane Z* = 1.5 (normal (0, 0, 1) in F*).
    fn plane_points_ref() -> Vec<Vector3<f64>> {
        vec![
            Vector3::new(-0.2, -0.15, 1.5),
            Vector3::new(0.25, -0.2, 1.5),
            Vector3::new(0.2, 0.22, 1.5),
            Vector3::new(-0.22, 0.18, 1.5),
            Vector3::new(0.03, 0.05, 1.5),
        ]
    }

    /// A pose of F relative to F*: m̄* = R m̄ + x_f, i.e. m̄ = Rᵀ (m̄* − x_f).
    #[derive(Debug, Clone)]
    struct Case {
        r: Matrix3<f64>,
        x_f: Vector3<f64>,
    }

    impl Case {
        fn live_points(&self, pts_ref: &[Vector3<f64>]) -> Vec<Vector3<f64>> {
            pts_ref.iter().map(|p| self.r.transpose() * (p - self.x_f)).collect()
        }
        /// True normal and distance of π in F.
        fn n_d(&self) -> (Vector3<f64>, f64) {
            let n_ref = Vector3::z();
            let n = self.r.transpose() * n_ref;
            // Points satisfy n_refᵀ m̄* = 1.5 → nᵀ m̄ = 1.5 − n_refᵀ x_f.
            (n, 1.5 - n_ref.dot(&self.x_f))
        }
    }

    fn px(k: &Intrinsics, pts: &[Vector3<f64>]) -> Vec<[f64; 2]> {
        pts.iter().map(|p| k.pixel(&(p / p.z))).collect()
    }

    fn cam_a() -> Intrinsics {
        Intrinsics { fx_px: 780.0, fy_px: 800.0, skew_px: 1.5, cx_px: 310.0, cy_px: 245.0 }
    }
    fn cam_ad() -> Intrinsics {
        Intrinsics { fx_px: 650.0, fy_px: 640.0, skew_px: 0.0, cx_px: 330.0, cy_px: 235.0 }
    }

    fn case() -> impl Strategy<Value = Case> {
        ((-0.3..0.3f64, -0.3..0.3f64, -0.4..0.4f64), (-0.3..0.3f64, -0.3..0.3f64, -0.6..0.5f64))
            .prop_map(|((a, b, c), (x, y, z))| Case {
                r: exp_so3(&Vector3::new(a, b, c)),
                x_f: Vector3::new(x, y, z),
            })
    }

    /// Sign- and scale-free relative difference of two homographies.
    fn rel_diff(a: &Matrix3<f64>, b: &Matrix3<f64>) -> f64 {
        let (a, b) = (a / a.norm(), b / b.norm());
        (a - b).norm().min((a + b).norm())
    }

    proptest! {
        /// Exact correspondences (4 and 5 points, different cameras): G = A_d H A⁻¹
        /// recovered to 1e-9 relative, up to scale and sign.
        #[test]
        fn dlt_recovers_g(c in case(), four in any::<bool>()) {
            let pts_ref = plane_points_ref();
            let pts_ref = if four { pts_ref[..4].to_vec() } else { pts_ref };
            let live = c.live_points(&pts_ref);
            let (n, d) = c.n_d();
            let h_true = c.r + c.x_f * n.transpose() / d;
            let g_true = cam_ad().matrix() * h_true * cam_a().inverse();
            let g = dlt_homography(&px(&cam_a(), &live), &px(&cam_ad(), &pts_ref),
                &HomographyTolerances::default()).unwrap();
            prop_assert!(rel_diff(&g, &g_true) < 1e-9, "diff {}", rel_diff(&g, &g_true));
        }

        /// Exact calibration, one camera: the selected decomposition recovers R, x_h and n
        /// to 1e-7, and α_i = Z_i / Z*_i to 1e-9.
        #[test]
        fn decomposition_recovers_pose(c in case()) {
            let k = cam_a();
            let pts_ref = plane_points_ref();
            let live = c.live_points(&pts_ref);
            let (n, d) = c.n_d();
            let (eh, sol) = estimate_and_decompose(&px(&k, &live), &px(&k, &pts_ref), &k,
                &Vector3::z(), None, &HomographyTolerances::default()).unwrap();
            for (i, a) in eh.alpha.iter().enumerate() {
                prop_assert!((a - live[i].z / pts_ref[i].z).abs() < 1e-9);
            }
            if sol.pure_rotation {
                prop_assert!(c.x_f.norm() < 1e-6);
            } else {
                prop_assert!((sol.rotation - c.r).norm() < 1e-7, "R {} vs {}", sol.rotation, c.r);
                prop_assert!((sol.x_h - c.x_f / d).norm() < 1e-7);
                prop_assert!((sol.normal - n).norm() < 1e-7);
            }
        }

        /// Near pure rotation (‖x_f‖ ∈ [1e-7, 1e-4] m): R to 1e-6 and x_h nᵀ to 1e-9 plus
        /// twice the rotation's error.
        #[test]
        fn near_pure_rotation(c in case(), scale in -7.0..-4.0f64) {
            let c = Case { r: c.r, x_f: c.x_f.normalize() * 10f64.powf(scale) };
            let k = cam_a();
            let pts_ref = plane_points_ref();
            let live = c.live_points(&pts_ref);
            let (n, d) = c.n_d();
            let (_, sol) = estimate_and_decompose(&px(&k, &live), &px(&k, &pts_ref), &k,
                &Vector3::z(), None, &HomographyTolerances::default()).unwrap();
            let r_err = (sol.rotation - c.r).norm();
            prop_assert!(r_err < 1e-6);
            // x_h nᵀ = H − R: the rotation's own error carries straight into it, on top
            // of the 1e-9 of the homography (a seed failed at 1.05e-9 with ‖x_f‖ = 1e-4 m).
            let xn = sol.x_h * sol.normal.transpose();
            let err = (xn - c.x_f * n.transpose() / d).norm();
            prop_assert!(err < 1e-9 + 2.0 * r_err, "x_h n' error {err:e}, R error {r_err:e}");
        }
    }

    /// Exactly pure rotation: one solution, R to 1e-9, x_h = 0, normal = Rᵀ prior.
    #[test]
    fn pure_rotation_returns_prior_normal() {
        let k = cam_a();
        let c = Case { r: exp_so3(&Vector3::new(0.1, -0.2, 0.3)), x_f: Vector3::zeros() };
        let pts_ref = plane_points_ref();
        let live = c.live_points(&pts_ref);
        let tol = HomographyTolerances::default();
        let eh = euclidean_homography(&px(&k, &live), &px(&k, &pts_ref), &k, &tol).unwrap();
        let prior = Vector3::new(0.0, 0.1, 1.0).normalize();
        let sols = decompose(&eh.h, &prior, &tol);
        assert_eq!(sols.len(), 1);
        assert!(sols[0].pure_rotation);
        assert!((sols[0].rotation - c.r).norm() < 1e-9);
        assert_eq!(sols[0].x_h, Vector3::zeros());
        assert!((sols[0].normal - c.r.transpose() * prior).norm() < 1e-9);
    }

    /// All four solutions reproduce Ĥ = R + x_h nᵀ to 1e-9, and exactly two pass the
    /// positive-depth test for a generic pose.
    #[test]
    fn four_solutions_two_visible() {
        let k = cam_a();
        let c =
            Case { r: exp_so3(&Vector3::new(0.2, 0.1, -0.3)), x_f: Vector3::new(0.2, -0.1, 0.3) };
        let pts_ref = plane_points_ref();
        let live = c.live_points(&pts_ref);
        let tol = HomographyTolerances::default();
        let eh = euclidean_homography(&px(&k, &live), &px(&k, &pts_ref), &k, &tol).unwrap();
        let sols = decompose(&eh.h, &Vector3::z(), &tol);
        assert_eq!(sols.len(), 4);
        for s in &sols {
            assert!((s.rotation + s.x_h * s.normal.transpose() - eh.h).norm() < 1e-9);
        }
        let visible =
            sols.iter().filter(|s| eh.m_from.iter().all(|m| s.normal.dot(m) > 0.0)).count();
        assert_eq!(visible, 2);
    }

    /// Degenerate inputs give a status: three points, three of four collinear, all
    /// collinear, a NaN, mismatched counts.
    #[test]
    fn degenerate_inputs_are_reported() {
        let tol = HomographyTolerances::default();
        let sq = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        assert_eq!(
            dlt_homography(&sq[..3], &sq[..3], &tol),
            Err(HomographyStatus::TooFewPoints { count: 3 })
        );
        let three_col = [[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [0.0, 1.0]];
        assert_eq!(dlt_homography(&three_col, &sq, &tol), Err(HomographyStatus::Degenerate));
        let line = [[0.0, 0.0], [1.0, 1.0], [2.0, 2.0], [3.0, 3.0]];
        assert_eq!(dlt_homography(&line, &line, &tol), Err(HomographyStatus::Degenerate));
        let nan = [[0.0, 0.0], [1.0, f64::NAN], [1.0, 1.0], [0.0, 1.0]];
        assert_eq!(dlt_homography(&nan, &sq, &tol), Err(HomographyStatus::NonFinite));
        assert_eq!(dlt_homography(&sq, &sq[..3], &tol), Err(HomographyStatus::CountMismatch));
        let same = [[1.0, 1.0]; 4];
        assert_eq!(dlt_homography(&same, &sq, &tol), Err(HomographyStatus::Degenerate));
    }
}
