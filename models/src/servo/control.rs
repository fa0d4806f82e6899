//! The errors, interaction matrices and control laws of the teach-by-showing servo,
//! and the controller that owns the tracking state.
//!
//! Conventions (confirmed by the finite-difference and known-pose tests below):
//! - R̂ is the decomposed rotation with m̄* = R̂ m̄ + x_f (F to F*). The rotation error
//!   is ê_ω = u θ of R̂ᵀ (the orientation of F* seen from F), i.e. ê_ω = −log(R̂). With
//!   this sign ė_ω = −L_ω ω_c for the camera angular velocity ω_c in F, as the paper
//!   states; u θ of R̂ itself would instead give ė = +L_ωᵀ ω_c. The same convention
//!   is used for ê_ωd (from R̂_d), so ẽ_ωn = 0 when F and F_d have the same orientation.
//! - α = Z / Z* (from m* = α H m), so Ẑ_1 = α̂_1 Ẑ*_1 (not Ẑ*_1 / α̂_1).
//! - Point kinematics dm̄/dt = −v_c − ω_c × m̄ give ṁ_e = L_v v_c + L_vω ω_c with the
//!   matrices of [`l_v`] and [`l_v_omega`], third row of L_vω = (−m_e2, m_e1, 0).
//!
//! Laws: ω_c = L̂_ω⁻¹ (k_ω ẽ_ωn − dê_ωd/dt), v_c = L̂_v⁻¹ (−k_v ê_v − L̂_vω ω_c +
//! dm̂_ed/dt), giving ẽ̇_ωn = −k_ω ẽ_ωn and ė_v = −k_v ê_v under ideal tracking.

use nalgebra::{Matrix3, Vector3};

use super::camera::{Feature, Intrinsics};
use super::homography::{
    Decomposition, HomographyStatus, HomographyTolerances, estimate_and_decompose,
};
use super::rotation::{log_so3, skew};
use crate::SettingsError;
use crate::error::positive;

/// The rotation error u θ of R̂ᵀ for a decomposed rotation R̂ (F to F*).
#[must_use]
pub fn rotation_error(r_hat: &Matrix3<f64>) -> Vector3<f64> {
    log_so3(&r_hat.transpose())
}

/// L_ω(u θ) = I − (θ/2)[u]× + (1 − sinc θ / sinc²(θ/2)) [u]×², written with e = u θ
/// as I − ½[e]× + c(θ)[e]×², c = (1 − sinc θ / sinc²(θ/2)) / θ² (→ 1/12 at θ → 0).
#[must_use]
pub fn l_omega(e_w: &Vector3<f64>) -> Matrix3<f64> {
    let th = e_w.norm();
    let c = if th < 1e-3 {
        1.0 / 12.0 + th * th / 720.0
    } else {
        let sinc = |x: f64| x.sin() / x;
        (1.0 - sinc(th) / sinc(th / 2.0).powi(2)) / (th * th)
    };
    let k = skew(e_w);
    Matrix3::identity() - k * 0.5 + k * k * c
}

/// L̂_v = (1/Ẑ_1) [[−1, 0, m_e1], [0, −1, m_e2], [0, 0, −1]].
#[must_use]
#[rustfmt::skip]
pub fn l_v(m_e: &Vector3<f64>, z1_m: f64) -> Matrix3<f64> {
    Matrix3::new(
        -1.0, 0.0, m_e.x,
        0.0, -1.0, m_e.y,
        0.0, 0.0, -1.0,
    ) / z1_m
}

/// L̂_vω = [[m_e1 m_e2, −1 − m_e1², m_e2], [1 + m_e2², −m_e1 m_e2, −m_e1], [−m_e2, m_e1, 0]].
#[must_use]
#[rustfmt::skip]
pub fn l_v_omega(m_e: &Vector3<f64>) -> Matrix3<f64> {
    let (x, y) = (m_e.x, m_e.y);
    Matrix3::new(
        x * y, -1.0 - x * x, y,
        1.0 + y * y, -x * y, -x,
        -y, x, 0.0,
    )
}

/// Extended coordinates m_e = (m_x, m_y, ln(α Ẑ*_1)) of point 1.
#[must_use]
pub fn extended_coordinates(m1: &Vector3<f64>, alpha1: f64, z1_star_hat_m: f64) -> Vector3<f64> {
    Vector3::new(m1.x, m1.y, (alpha1 * z1_star_hat_m).ln())
}

/// Ã = Â⁻¹ A: how the guess `a_hat` misreads a camera with intrinsics `a` (upper
/// triangular, unit last row; the identity when the guess is exact).
#[must_use]
pub fn calibration_error(a_hat: &Intrinsics, a: &Intrinsics) -> Matrix3<f64> {
    a_hat.inverse() * a.matrix()
}

/// B of the paper's Eqs. 60–61: ê_v = B e_v with e_v the translation error of the true
/// normalized coordinates and depths, for live and teaching cameras that are the same
/// (A = A_d) read with the same guess (Â = Â_d), Ã = Â⁻¹A:
/// B = [[Ã₁₁, Ã₁₂, 0], [0, Ã₂₂, 0], [0, 0, 1]]. The offsets Ã₁₃, Ã₂₃ cancel in the
/// difference m̂₁ − m̂_d1 (both third components are 1), and ln Ẑ₁ − ln Ẑ_d1 =
/// ln α̂₁ − ln α̂_d1 = ln Z₁ − ln Z_d1 because Ĥ is similar to H (α̂ = α) and Ẑ*₁
/// cancels (`docs/servo.md` §5.3).
#[must_use]
#[rustfmt::skip]
pub fn b_matrix(a_tilde: &Matrix3<f64>) -> Matrix3<f64> {
    Matrix3::new(
        a_tilde[(0, 0)], a_tilde[(0, 1)], 0.0,
        0.0, a_tilde[(1, 1)], 0.0,
        0.0, 0.0, 1.0,
    )
}

/// Settings of the servo controller.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ServoSettings {
    /// Translation gain k_v, 1/s (default 1).
    pub k_v_per_s: f64,
    /// Rotation gain k_ω, 1/s (default 1).
    pub k_w_per_s: f64,
    /// Constant estimate Ẑ*_1 of the depth of point 1 at the reference pose, m
    /// (default 1.5).
    pub z1_star_hat_m: f64,
    /// Intrinsics guess Â of the live camera (default [`Intrinsics::default`]).
    pub a_hat: Intrinsics,
    /// Intrinsics guess Â_d of the teaching camera (default [`Intrinsics::default`]).
    pub a_d_hat: Intrinsics,
    /// Approximate normal of π in F* (estimated coordinates), for the first selection
    /// (default (0, 0, 1): the plane faces the reference camera).
    pub normal_ref: [f64; 3],
    /// Refuse features outside the image (status [`ServoStatus::FeatureOutOfImage`])
    /// (default true).
    pub require_in_image: bool,
    /// Homography tolerances (default [`HomographyTolerances::default`]).
    pub tolerances: HomographyTolerances,
    /// L̂_ω counts as singular when |det| is below this (default 1e-9).
    pub singular_det: f64,
}

impl Default for ServoSettings {
    fn default() -> Self {
        Self {
            k_v_per_s: 1.0,
            k_w_per_s: 1.0,
            z1_star_hat_m: 1.5,
            a_hat: Intrinsics::default(),
            a_d_hat: Intrinsics::default(),
            normal_ref: [0.0, 0.0, 1.0],
            require_in_image: true,
            tolerances: HomographyTolerances::default(),
            singular_det: 1e-9,
        }
    }
}

impl ServoSettings {
    /// Checks every field.
    pub fn validate(&self) -> Result<(), SettingsError> {
        positive("k_v_per_s", self.k_v_per_s)?;
        positive("k_w_per_s", self.k_w_per_s)?;
        positive("z1_star_hat_m", self.z1_star_hat_m)?;
        self.a_hat.validate()?;
        self.a_d_hat.validate()?;
        let n = Vector3::from(self.normal_ref);
        if !(n.iter().all(|v| v.is_finite()) && n.norm() > 1e-9) {
            return Err(SettingsError::new("normal_ref", n.norm(), "must be finite and non-zero"));
        }
        positive("tolerances.degenerate_rel", self.tolerances.degenerate_rel)?;
        positive("tolerances.pure_rotation", self.tolerances.pure_rotation)?;
        positive("singular_det", self.singular_det)
    }

    fn normal(&self) -> Vector3<f64> {
        Vector3::from(self.normal_ref).normalize()
    }
}

/// Which of the two views a status refers to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum View {
    /// Live image against the reference image (Ĥ_n).
    Live,
    /// Desired image against the reference image (Ĥ_d).
    Desired,
}

/// Outcome of one controller step. Anything but `Ok` comes with a zero command.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ServoStatus {
    /// A valid command.
    Ok,
    /// The numbers of live, desired and reference features differ.
    FeatureCountMismatch,
    /// Live feature `index` is behind the camera (no pixel).
    FeatureBehindCamera {
        /// Index of the feature.
        index: usize,
    },
    /// Live feature `index` is outside the image.
    FeatureOutOfImage {
        /// Index of the feature.
        index: usize,
    },
    /// The homography of `view` failed.
    Homography {
        /// The view.
        view: View,
        /// Why.
        status: HomographyStatus,
    },
    /// L̂_ω is singular.
    SingularLw,
    /// L̂_v is singular (non-positive or non-finite Ẑ_1).
    SingularLv,
    /// A non-finite desired rate or result.
    NonFinite,
}

/// Rates of the desired signals, from the taught sequence.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DesiredRates {
    /// dê_ωd/dt, rad/s.
    pub de_wd_dt: Vector3<f64>,
    /// dm̂_ed/dt, (1/s, 1/s, 1/s).
    pub dm_ed_dt: Vector3<f64>,
}

/// Everything the controller computed in a step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ServoDiagnostics {
    /// ê_v = m̂_e − m̂_ed.
    pub e_v: Vector3<f64>,
    /// ẽ_ωn = ê_ω − ê_ωd, rad.
    pub e_wn: Vector3<f64>,
    /// ê_ω, rad.
    pub e_w: Vector3<f64>,
    /// ê_ωd, rad.
    pub e_wd: Vector3<f64>,
    /// m̂_e of the live view.
    pub m_e: Vector3<f64>,
    /// m̂_ed of the desired view.
    pub m_ed: Vector3<f64>,
    /// Ẑ_1 = α̂_1 Ẑ*_1, m.
    pub z1_hat_m: f64,
    /// Live decomposition treated as pure rotation.
    pub live_pure_rotation: bool,
}

/// Output of one controller step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ServoOutput {
    /// Linear velocity command in F, m/s (zero unless `status` is Ok).
    pub v_c_mps: Vector3<f64>,
    /// Angular velocity command in F, rad/s (zero unless `status` is Ok).
    pub w_c_radps: Vector3<f64>,
    /// Status.
    pub status: ServoStatus,
    /// Intermediate values (zeros where not reached).
    pub diagnostics: ServoDiagnostics,
}

/// The estimate of one view against the reference image.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViewSignals {
    /// Selected decomposition.
    pub decomposition: Decomposition,
    /// Rotation error u θ of R̂ᵀ, rad.
    pub e_w: Vector3<f64>,
    /// Extended coordinates of point 1.
    pub m_e: Vector3<f64>,
    /// α̂_1.
    pub alpha1: f64,
}

/// A view tracker: estimates Ĥ against the reference image and keeps the previous
/// decomposition for continuity.
#[derive(Debug, Clone, PartialEq)]
pub struct ViewTracker {
    a_hat: Intrinsics,
    reference_px: Vec<[f64; 2]>,
    previous: Option<Decomposition>,
}

impl ViewTracker {
    /// A tracker for images taken with intrinsics guess `a_hat`.
    #[must_use]
    pub fn new(a_hat: Intrinsics, reference_px: Vec<[f64; 2]>) -> Self {
        Self { a_hat, reference_px, previous: None }
    }

    /// Forgets the previous decomposition.
    pub fn reset(&mut self) {
        self.previous = None;
    }

    /// Signals of the view with pixels `px` (the reference image is interpreted with the
    /// same `a_hat`, as in Ĥ = Â⁻¹ G Â).
    pub fn update(
        &mut self,
        px: &[[f64; 2]],
        settings: &ServoSettings,
    ) -> Result<ViewSignals, HomographyStatus> {
        let (eh, d) = estimate_and_decompose(
            px,
            &self.reference_px,
            &self.a_hat,
            &settings.normal(),
            self.previous.as_ref(),
            &settings.tolerances,
        )?;
        self.previous = Some(d);
        let alpha1 = eh.alpha[0];
        Ok(ViewSignals {
            decomposition: d,
            e_w: rotation_error(&d.rotation),
            m_e: extended_coordinates(&eh.m_from[0], alpha1, settings.z1_star_hat_m),
            alpha1,
        })
    }
}

/// The servo controller: owns the live and desired view trackers.
#[derive(Debug, Clone, PartialEq)]
pub struct ServoController {
    settings: ServoSettings,
    live: ViewTracker,
    desired: ViewTracker,
    n_features: usize,
}

impl ServoController {
    /// A controller for the reference image `reference_px` (p*, the last taught frame).
    pub fn new(
        settings: ServoSettings,
        reference_px: Vec<[f64; 2]>,
    ) -> Result<Self, SettingsError> {
        settings.validate()?;
        if reference_px.len() < 4 {
            return Err(SettingsError::new(
                "reference_px",
                reference_px.len(),
                "needs >= 4 points",
            ));
        }
        let n_features = reference_px.len();
        Ok(Self {
            live: ViewTracker::new(settings.a_hat, reference_px.clone()),
            desired: ViewTracker::new(settings.a_d_hat, reference_px),
            settings,
            n_features,
        })
    }

    /// The settings.
    #[must_use]
    pub fn settings(&self) -> &ServoSettings {
        &self.settings
    }

    /// One control step at time `t_s` (unused by the law itself, kept for logging
    /// symmetry) from the live features, the desired pixels p_d(t) and the desired
    /// rates. Never returns NaN: any failure gives a status and a zero command.
    pub fn step(
        &mut self,
        _t_s: f64,
        live: &[Feature],
        desired_px: &[[f64; 2]],
        rates: &DesiredRates,
    ) -> ServoOutput {
        let mut diag = ServoDiagnostics::default();
        match self.step_inner(live, desired_px, rates, &mut diag) {
            Ok((v, w)) => {
                ServoOutput { v_c_mps: v, w_c_radps: w, status: ServoStatus::Ok, diagnostics: diag }
            }
            Err(status) => {
                // A failed view must not anchor the continuity test later.
                if matches!(status, ServoStatus::Homography { view: View::Live, .. }) {
                    self.live.reset();
                }
                ServoOutput {
                    v_c_mps: Vector3::zeros(),
                    w_c_radps: Vector3::zeros(),
                    status,
                    diagnostics: diag,
                }
            }
        }
    }

    fn step_inner(
        &mut self,
        live: &[Feature],
        desired_px: &[[f64; 2]],
        rates: &DesiredRates,
        diag: &mut ServoDiagnostics,
    ) -> Result<(Vector3<f64>, Vector3<f64>), ServoStatus> {
        if live.len() != self.n_features || desired_px.len() != self.n_features {
            return Err(ServoStatus::FeatureCountMismatch);
        }
        let mut px = Vec::with_capacity(live.len());
        for (index, f) in live.iter().enumerate() {
            let p = f.pixel_px.ok_or(ServoStatus::FeatureBehindCamera { index })?;
            if self.settings.require_in_image && !f.in_image {
                return Err(ServoStatus::FeatureOutOfImage { index });
            }
            px.push(p);
        }
        if !(rates.de_wd_dt.iter().chain(rates.dm_ed_dt.iter()).all(|v| v.is_finite())) {
            return Err(ServoStatus::NonFinite);
        }
        let s = self.settings;
        let lv = self
            .live
            .update(&px, &s)
            .map_err(|status| ServoStatus::Homography { view: View::Live, status })?;
        let dv = self
            .desired
            .update(desired_px, &s)
            .map_err(|status| ServoStatus::Homography { view: View::Desired, status })?;
        diag.e_w = lv.e_w;
        diag.e_wd = dv.e_w;
        diag.e_wn = lv.e_w - dv.e_w;
        diag.m_e = lv.m_e;
        diag.m_ed = dv.m_e;
        diag.e_v = lv.m_e - dv.m_e;
        diag.z1_hat_m = lv.alpha1 * s.z1_star_hat_m;
        diag.live_pure_rotation = lv.decomposition.pure_rotation;

        let lw = l_omega(&lv.e_w);
        let det = lw.determinant().abs();
        if det.is_nan() || det <= s.singular_det {
            return Err(ServoStatus::SingularLw);
        }
        let lw_inv = lw.try_inverse().ok_or(ServoStatus::SingularLw)?;
        let w = lw_inv * (diag.e_wn * s.k_w_per_s - rates.de_wd_dt);
        let z1 = diag.z1_hat_m;
        if !(z1.is_finite() && z1 > 0.0) {
            return Err(ServoStatus::SingularLv);
        }
        let lv_inv = l_v(&lv.m_e, z1).try_inverse().ok_or(ServoStatus::SingularLv)?;
        let v = lv_inv * (-diag.e_v * s.k_v_per_s - l_v_omega(&lv.m_e) * w + rates.dm_ed_dt);
        if !(v.iter().chain(w.iter()).all(|x| x.is_finite())) {
            return Err(ServoStatus::NonFinite);
        }
        Ok((v, w))
    }
}

/// The state of a view tracker: the previous decomposition (selection continuity).
/// Intrinsics and the reference image come from the constructor.
impl crate::state::SaveState for ViewTracker {
    fn save_state(&self, w: &mut crate::state::StateWriter) {
        w.bool(self.previous.is_some());
        if let Some(d) = &self.previous {
            w.f64s(d.rotation.as_slice());
            w.f64s(d.x_h.as_slice());
            w.f64s(d.normal.as_slice());
            w.bool(d.pure_rotation);
        }
    }

    fn restore_state(
        &mut self,
        r: &mut crate::state::StateReader<'_>,
    ) -> Result<(), crate::state::StateError> {
        self.previous = if r.bool("view tracker previous")? {
            let mut rotation = Matrix3::zeros();
            let mut x_h = Vector3::zeros();
            let mut normal = Vector3::zeros();
            r.finite_into("view tracker rotation", rotation.as_mut_slice())?;
            r.finite_into("view tracker x_h", x_h.as_mut_slice())?;
            r.finite_into("view tracker normal", normal.as_mut_slice())?;
            let pure_rotation = r.bool("view tracker pure rotation")?;
            Some(super::homography::Decomposition { rotation, x_h, normal, pure_rotation })
        } else {
            None
        };
        Ok(())
    }
}

/// The state of the controller: its live and desired view trackers'.
impl crate::state::SaveState for ServoController {
    fn save_state(&self, w: &mut crate::state::StateWriter) {
        self.live.save_state(w);
        self.desired.save_state(w);
    }

    fn restore_state(
        &mut self,
        r: &mut crate::state::StateReader<'_>,
    ) -> Result<(), crate::state::StateError> {
        let (mut live, mut desired) = (self.live.clone(), self.desired.clone());
        live.restore_state(r)?;
        desired.restore_state(r)?;
        (self.live, self.desired) = (live, desired);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::servo::rotation::exp_so3;
    use proptest::prelude::*;

    /// Body pose relative to F*: orientation R_sF (columns = F axes in F*) and origin
    /// p_s; a fixed point m̄* in F* is m̄ = R_sFᵀ (m̄* − p_s) in F. The decomposed
    /// rotation (F to F*) is R = R_sF.
    fn advance(
        r: &Matrix3<f64>,
        p: &Vector3<f64>,
        v: &Vector3<f64>,
        w: &Vector3<f64>,
        h: f64,
    ) -> (Matrix3<f64>, Vector3<f64>) {
        (r * exp_so3(&(w * h)), p + r * (v * h))
    }

    fn vec3(s: f64) -> impl Strategy<Value = Vector3<f64>> {
        (-s..s, -s..s, -s..s).prop_map(|(a, b, c)| Vector3::new(a, b, c))
    }

    proptest! {
        /// dê_ω/dt = −L_ω ω (every row) for ê_ω = log(Rᵀ): central difference with
        /// h = 1e-6 s, tolerance 1e-7 (rad/s) per component; angles up to 2.5 rad.
        #[test]
        fn l_omega_matches_finite_differences(phi in vec3(1.4), w in vec3(1.0)) {
            let r = exp_so3(&phi);
            let h = 1e-6;
            let p = Vector3::zeros();
            let v = Vector3::zeros();
            let (rp, _) = advance(&r, &p, &v, &w, h);
            let (rm, _) = advance(&r, &p, &v, &w, -h);
            let fd = (rotation_error(&rp) - rotation_error(&rm)) / (2.0 * h);
            let model = -l_omega(&rotation_error(&r)) * w;
            for i in 0..3 {
                prop_assert!((fd[i] - model[i]).abs() < 1e-7, "row {i}: fd {fd} model {model}");
            }
        }

        /// dm_e/dt = L_v v + L_vω ω (every row) for a fixed point with true depth:
        /// central difference h = 1e-6 s, tolerance 1e-7 per component.
        #[test]
        fn l_v_and_l_vw_match_point_kinematics(
            pt in vec3(0.5), v in vec3(1.0), w in vec3(1.0), phi in vec3(0.5)
        ) {
            let pt_ref = Vector3::new(pt.x, pt.y, 1.5 + pt.z);
            let r = exp_so3(&phi);
            let p = Vector3::new(0.1, -0.05, 0.2);
            let me = |r: &Matrix3<f64>, p: &Vector3<f64>| {
                let m = r.transpose() * (pt_ref - p);
                Vector3::new(m.x / m.z, m.y / m.z, m.z.ln())
            };
            let h = 1e-6;
            let (rp, pp) = advance(&r, &p, &v, &w, h);
            let (rm, pm) = advance(&r, &p, &v, &w, -h);
            // The step uses R exp(ω h) and p + R v h: the same to first order as the
            // exact twist, and the central difference cancels the second-order terms.
            let fd = (me(&rp, &pp) - me(&rm, &pm)) / (2.0 * h);
            let m0 = me(&r, &p);
            let z = m0.z.exp();
            let model = l_v(&m0, z) * v + l_v_omega(&m0) * w;
            for i in 0..3 {
                prop_assert!((fd[i] - model[i]).abs() < 1e-7, "row {i}: fd {fd} model {model}");
            }
        }
    }

    /// Known pose: F rotated by +0.2 rad about its own y axis relative to F*
    /// (R = R_sF = exp(0.2 e_y)): ê_ω = −0.2 e_y to 1e-12, and the law with k_ω = 1
    /// commands ω = L_ω⁻¹ ẽ, whose y component is −0.2 (turning back), to 1e-12.
    #[test]
    fn known_pose_sign() {
        let r = exp_so3(&Vector3::new(0.0, 0.2, 0.0));
        let e = rotation_error(&r);
        assert!((e - Vector3::new(0.0, -0.2, 0.0)).norm() < 1e-12);
        let w = l_omega(&e).try_inverse().unwrap() * e;
        assert!((w.y + 0.2).abs() < 1e-12, "{w}");
        // L_ω e = e (u is the eigenvector of [u]×): exact to 1e-15.
        assert!((l_omega(&e) * e - e).norm() < 1e-15);
    }

    /// Known depth convention: a camera 0.5 m farther from the plane than F* (pure
    /// translation along the optical axis, Z* = 1.5): α̂_1 = Z/Z* = 2/1.5 to 1e-9 and
    /// Ẑ_1 = α̂_1 Ẑ*_1 = 2 m to 1e-9.
    #[test]
    fn known_pose_depth() {
        let k = Intrinsics::default();
        let pts_ref = [
            Vector3::new(-0.2, -0.15, 1.5),
            Vector3::new(0.25, -0.2, 1.5),
            Vector3::new(0.2, 0.22, 1.5),
            Vector3::new(-0.22, 0.18, 1.5),
        ];
        let refpx: Vec<[f64; 2]> = pts_ref.iter().map(|p| k.pixel(&(p / p.z))).collect();
        let live: Vec<[f64; 2]> = pts_ref
            .iter()
            .map(|p| {
                let q = p + Vector3::new(0.0, 0.0, 0.5);
                k.pixel(&(q / q.z))
            })
            .collect();
        let s = ServoSettings::default();
        let mut t = ViewTracker::new(k, refpx);
        let sig = t.update(&live, &s).unwrap();
        assert!((sig.alpha1 - 2.0 / 1.5).abs() < 1e-9);
        assert!((sig.m_e.z.exp() - 2.0).abs() < 1e-9);
    }

    /// ê_v (from pixels only) and e_v (from the true poses) for a live and a desired
    /// pose (rotation vector, position) relative to F*, camera `a` for teaching and
    /// live alike, read with the guess `a_hat`, depth estimate Ẑ*₁ = `z1_hat`.
    fn e_v_pair(
        a: &Intrinsics,
        a_hat: &Intrinsics,
        z1_hat: f64,
        live: (Vector3<f64>, Vector3<f64>),
        desired: (Vector3<f64>, Vector3<f64>),
    ) -> (Vector3<f64>, Vector3<f64>) {
        let pts_ref = [
            Vector3::new(-0.2, -0.15, 1.5),
            Vector3::new(0.25, -0.2, 1.5),
            Vector3::new(0.2, 0.22, 1.5),
            Vector3::new(-0.22, 0.18, 1.5),
        ];
        // A point m̄* of F* seen from a pose (R, p) relative to F*: m̄ = Rᵀ (m̄* − p).
        let view = |(phi, p): (Vector3<f64>, Vector3<f64>)| -> Vec<Vector3<f64>> {
            let r = exp_so3(&phi);
            pts_ref.iter().map(|q| r.transpose() * (q - p)).collect()
        };
        let px = |pts: &[Vector3<f64>]| -> Vec<[f64; 2]> {
            pts.iter().map(|q| a.pixel(&(q / q.z))).collect()
        };
        let (live_pts, des_pts) = (view(live), view(desired));
        let features: Vec<Feature> = px(&live_pts)
            .into_iter()
            .map(|p| Feature { pixel_px: Some(p), in_image: true })
            .collect();
        let s = ServoSettings {
            a_hat: *a_hat,
            a_d_hat: *a_hat,
            z1_star_hat_m: z1_hat,
            ..Default::default()
        };
        let mut c = ServoController::new(s, px(&pts_ref)).unwrap();
        let out = c.step(0.0, &features, &px(&des_pts), &DesiredRates::default());
        assert_eq!(out.status, ServoStatus::Ok);
        let (l1, d1) = (live_pts[0], des_pts[0]);
        let e = Vector3::new(
            l1.x / l1.z - d1.x / d1.z,
            l1.y / l1.z - d1.y / d1.z,
            l1.z.ln() - d1.z.ln(),
        );
        (out.diagnostics.e_v, e)
    }

    /// The B relation of the paper's Eqs. 60–62 from images of known poses, with a
    /// camera A ≠ Â (focal lengths +2.5 % and −2.5 %, skew 2 px, principal point off by
    /// (10, −5) px) for teaching and live alike.
    /// - Live and desired poses translated from F* (no rotation): ê_v = B e_v in all
    ///   three rows to 1e-9, for every depth estimate Ẑ*₁ (0.5×, 1×, 2× the true 1.5 m),
    ///   and e_v = B⁻¹ ê_v (Eq. 62 at t = 0).
    /// - Poses rotated too (0.15 rad and 0.07 rad from F*): rows 1–2 exact to 1e-9; the
    ///   third row is off by ln(c_live / c_desired), c the scale error of Ĥ's
    ///   normalization (its middle singular value is 1 for H = R + x nᵀ but not for the
    ///   similar Ĥ = Ã H Ã⁻¹ unless R = I); measured 7.8e-3, asserted below 0.02 and
    ///   above 1e-4 (the departure is real), and 0 to 1e-9 with Â = A.
    #[test]
    fn b_relates_the_estimated_and_true_translation_errors() {
        let a = Intrinsics { fx_px: 820.0, fy_px: 780.0, skew_px: 2.0, cx_px: 330.0, cy_px: 235.0 };
        let a_hat = Intrinsics::default();
        let b = b_matrix(&calibration_error(&a_hat, &a));
        assert!((b - Matrix3::identity()).norm() > 0.02, "the test needs a calibration error");
        let z = Vector3::zeros();
        let live_t = (z, Vector3::new(0.12, -0.07, -0.3));
        let des_t = (z, Vector3::new(-0.05, 0.06, 0.2));
        for rho in [0.5, 1.0, 2.0] {
            let (e_hat, e) = e_v_pair(&a, &a_hat, 1.5 * rho, live_t, des_t);
            assert!((e_hat - b * e).norm() <= 1e-9, "ρ {rho}: ê_v {e_hat} vs B e_v {}", b * e);
            assert!((b.try_inverse().unwrap() * e_hat - e).norm() <= 1e-9);
            assert!((e_hat - e).norm() > 1e-4, "B = I would not do");
        }
        let live_r = (Vector3::new(0.05, -0.08, 0.12), live_t.1);
        let des_r = (Vector3::new(-0.03, 0.04, -0.05), des_t.1);
        let (e_hat, e) = e_v_pair(&a, &a_hat, 1.5, live_r, des_r);
        let d = e_hat - b * e;
        eprintln!("rotated poses: ê_v − B e_v = {d:?}");
        assert!(d.x.abs() <= 1e-9 && d.y.abs() <= 1e-9, "{d}");
        assert!(d.z.abs() < 0.02 && d.z.abs() > 1e-4, "{d}");
        let (e_hat, e) = e_v_pair(&a, &a, 1.5, live_r, des_r);
        assert!((e_hat - e).norm() <= 1e-9);
    }

    /// Degenerate inputs give a status and exactly zero commands, never NaN.
    #[test]
    fn degenerate_inputs_give_zero_command() {
        let k = Intrinsics::default();
        let refpx = vec![[200.0, 150.0], [450.0, 160.0], [430.0, 350.0], [210.0, 330.0]];
        let mut c = ServoController::new(ServoSettings::default(), refpx.clone()).unwrap();
        let good: Vec<Feature> =
            refpx.iter().map(|p| Feature { pixel_px: Some(*p), in_image: true }).collect();
        let rates = DesiredRates::default();
        let out = c.step(0.0, &good, &refpx, &rates);
        assert_eq!(out.status, ServoStatus::Ok);
        assert_eq!(out.v_c_mps.norm() + out.w_c_radps.norm(), 0.0);

        let mut behind = good.clone();
        behind[2].pixel_px = None;
        let mut outside = good.clone();
        outside[1].in_image = false;
        let collinear: Vec<Feature> =
            [[100.0, 100.0], [200.0, 200.0], [300.0, 300.0], [400.0, 100.0]]
                .iter()
                .map(|p| Feature { pixel_px: Some(*p), in_image: true })
                .collect();
        let nan_rates = DesiredRates { de_wd_dt: Vector3::new(f64::NAN, 0.0, 0.0), ..rates };
        let cases = [
            (c.step(0.0, &behind, &refpx, &rates), ServoStatus::FeatureBehindCamera { index: 2 }),
            (c.step(0.0, &outside, &refpx, &rates), ServoStatus::FeatureOutOfImage { index: 1 }),
            (
                c.step(0.0, &collinear, &refpx, &rates),
                ServoStatus::Homography { view: View::Live, status: HomographyStatus::Degenerate },
            ),
            (c.step(0.0, &good, &refpx[..3], &rates), ServoStatus::FeatureCountMismatch),
            (c.step(0.0, &good, &refpx, &nan_rates), ServoStatus::NonFinite),
        ];
        for (out, want) in cases {
            assert_eq!(out.status, want);
            assert_eq!(out.v_c_mps, Vector3::zeros());
            assert_eq!(out.w_c_radps, Vector3::zeros());
        }
        let _ = k;
    }

    /// Settings validation names the field.
    #[test]
    fn settings_validate() {
        assert!(ServoSettings::default().validate().is_ok());
        let bad = ServoSettings { k_v_per_s: 0.0, ..ServoSettings::default() };
        assert_eq!(bad.validate().unwrap_err().field, "k_v_per_s");
        let bad = ServoSettings { normal_ref: [0.0; 3], ..ServoSettings::default() };
        assert_eq!(bad.validate().unwrap_err().field, "normal_ref");
    }
}
