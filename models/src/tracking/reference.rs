//! The minimum-altitude reference generator (`docs/tracking.md` §7, paper Sec. II.D).
//!
//! For each step k of the horizon, given the expected locations of the tracked
//! targets, the desired vehicle position is the center of their bounding box at the
//! lowest altitude whose square field of view (full angle α) still covers the box:
//!
//! ```text
//! half-size s_k = max(width, height)/2 + b        (b: buffer, m)
//! z̃_k          = s_k / tan(α/2), clamped to [z_min, z_ceiling]
//! ```
//!
//! Gimbaled camera: y_R = [x̃, ỹ, z̃, 0, 0] (level attitude; the gimbal keeps the
//! camera nadir). Fixed camera: y_R = [x̃, ỹ, z̃, 0, 0, x̃, ỹ] — the footprint center
//! should also sit over the box center. Flat ground, yaw zero, skew neglected.
//!
//! A rectangular field of view is handled by taking the more restrictive axis per
//! box dimension: z̃ = max(w/2 + b)/tan(α_x/2), (h/2 + b)/tan(α_y/2)); for a square
//! field of view this is the formula above.

use crate::SettingsError;
use crate::error::{non_negative, positive};
use crate::frames::nadir_altitude_m;

/// Settings of the reference generator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReferenceSettings {
    /// Buffer b added to the half-size of the target box, m (default 4.0: covers the
    /// walkers' prediction error and the vehicle's tracking lag in the closed-loop
    /// tests; the paper's b = 0 puts targets exactly on the edge of the image).
    pub buffer_m: f64,
    /// Lowest altitude the reference may ask for, m (default 10).
    pub z_min_m: f64,
    /// Ceiling: highest altitude the reference may ask for, m (default 120).
    pub z_ceiling_m: f64,
}

impl Default for ReferenceSettings {
    fn default() -> Self {
        Self { buffer_m: 4.0, z_min_m: 10.0, z_ceiling_m: 120.0 }
    }
}

impl ReferenceSettings {
    /// Checks every field and that z_min < z_ceiling.
    pub fn validate(&self) -> Result<(), SettingsError> {
        non_negative("buffer_m", self.buffer_m)?;
        positive("z_min_m", self.z_min_m)?;
        positive("z_ceiling_m", self.z_ceiling_m)?;
        if self.z_ceiling_m <= self.z_min_m {
            return Err(SettingsError::new(
                "z_ceiling_m",
                self.z_ceiling_m,
                format!("must be above z_min_m = {}", self.z_min_m),
            ));
        }
        Ok(())
    }
}

/// The desired position for one horizon step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReferencePoint {
    /// Desired position east, north (the box center), m.
    pub center_m: [f64; 2],
    /// Desired altitude after clamping to [z_min, z_ceiling], m.
    pub z_m: f64,
    /// Altitude needed to see the whole box with its buffer, before clamping, m.
    pub z_required_m: f64,
}

/// Axis-aligned bounding box of ground points, m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GroundBox {
    /// Lower corner (min x, min y).
    pub min_m: [f64; 2],
    /// Upper corner (max x, max y).
    pub max_m: [f64; 2],
}

impl GroundBox {
    /// The bounding box of `points`, or `None` when there are none.
    #[must_use]
    pub fn of(points: impl IntoIterator<Item = [f64; 2]>) -> Option<Self> {
        let mut it = points.into_iter();
        let first = it.next()?;
        let mut b = Self { min_m: first, max_m: first };
        for p in it {
            for i in 0..2 {
                b.min_m[i] = b.min_m[i].min(p[i]);
                b.max_m[i] = b.max_m[i].max(p[i]);
            }
        }
        Some(b)
    }

    /// Center of the box.
    #[must_use]
    pub fn center_m(&self) -> [f64; 2] {
        [(self.min_m[0] + self.max_m[0]) / 2.0, (self.min_m[1] + self.max_m[1]) / 2.0]
    }

    /// Width (x extent) and height (y extent).
    #[must_use]
    pub fn size_m(&self) -> [f64; 2] {
        [self.max_m[0] - self.min_m[0], self.max_m[1] - self.min_m[1]]
    }
}

/// Altitude at which a nadir camera centered over `bbox` with full field-of-view
/// angles (`fov_x_rad`, `fov_y_rad`) sees the box grown by `buffer_m` on every side.
#[must_use]
pub fn required_altitude(bbox: &GroundBox, buffer_m: f64, fov_x_rad: f64, fov_y_rad: f64) -> f64 {
    let [w, h] = bbox.size_m();
    let zx = nadir_altitude_m(w / 2.0 + buffer_m, fov_x_rad);
    let zy = nadir_altitude_m(h / 2.0 + buffer_m, fov_y_rad);
    zx.max(zy)
}

/// The reference point for one step from the expected target locations, or `None`
/// when there are no targets.
#[must_use]
pub fn reference_point(
    settings: &ReferenceSettings,
    fov_x_rad: f64,
    fov_y_rad: f64,
    points: impl IntoIterator<Item = [f64; 2]>,
) -> Option<ReferencePoint> {
    let bbox = GroundBox::of(points)?;
    let z_required_m = required_altitude(&bbox, settings.buffer_m, fov_x_rad, fov_y_rad);
    Some(ReferencePoint {
        center_m: bbox.center_m(),
        z_m: z_required_m.clamp(settings.z_min_m, settings.z_ceiling_m),
        z_required_m,
    })
}

/// Writes the stacked output reference for one step into `out` (5 values gimbaled,
/// 7 fixed; `out.len()` decides): [x̃, ỹ, z̃, 0, 0(, x̃, ỹ)].
pub fn write_output_reference(p: &ReferencePoint, out: &mut [f64]) {
    out[0] = p.center_m[0];
    out[1] = p.center_m[1];
    out[2] = p.z_m;
    out[3] = 0.0;
    out[4] = 0.0;
    if out.len() >= 7 {
        out[5] = p.center_m[0];
        out[6] = p.center_m[1];
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frames::nadir_half_extent_m;
    use approx::assert_relative_eq;
    use proptest::prelude::*;

    const FOV: f64 = std::f64::consts::FRAC_PI_3; // 60°

    #[test]
    fn hand_cases_are_exact() {
        let s = ReferenceSettings { buffer_m: 0.0, z_min_m: 10.0, z_ceiling_m: 120.0 };
        // Two targets 40 m apart on x: half-size 20 m, tan 30° = 1/√3 → z = 20√3.
        let p = reference_point(&s, FOV, FOV, [[-10.0, 5.0], [30.0, 5.0]]).unwrap();
        assert_eq!(p.center_m, [10.0, 5.0]);
        assert_relative_eq!(p.z_m, 20.0 * 3f64.sqrt(), max_relative = 1e-15);
        // A 90° field of view: z equals the half-size; the larger extent (y) wins.
        let p = reference_point(&s, FRAC_PI_2, FRAC_PI_2, [[0.0, 0.0], [10.0, 30.0]]).unwrap();
        assert_relative_eq!(p.z_m, 15.0, max_relative = 1e-15);
        assert_eq!(p.center_m, [5.0, 15.0]);
        // Buffer adds b / tan(α/2).
        let sb = ReferenceSettings { buffer_m: 5.0, ..s };
        let p = reference_point(&sb, FRAC_PI_2, FRAC_PI_2, [[0.0, 0.0], [10.0, 30.0]]).unwrap();
        assert_relative_eq!(p.z_m, 20.0, max_relative = 1e-15);
        // One target: z_min; far apart: ceiling, with the unclamped value kept.
        let p = reference_point(&s, FOV, FOV, [[3.0, 4.0]]).unwrap();
        assert_eq!((p.z_m, p.z_required_m, p.center_m), (10.0, 0.0, [3.0, 4.0]));
        let p = reference_point(&s, FOV, FOV, [[0.0, 0.0], [400.0, 0.0]]).unwrap();
        assert_eq!(p.z_m, 120.0);
        assert_relative_eq!(p.z_required_m, 200.0 * 3f64.sqrt(), max_relative = 1e-15);
        assert!(reference_point(&s, FOV, FOV, std::iter::empty()).is_none());
    }

    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn output_reference_layout() {
        let p = ReferencePoint { center_m: [1.0, 2.0], z_m: 30.0, z_required_m: 30.0 };
        let mut g = [9.0; 5];
        write_output_reference(&p, &mut g);
        assert_eq!(g, [1.0, 2.0, 30.0, 0.0, 0.0]);
        let mut f = [9.0; 7];
        write_output_reference(&p, &mut f);
        assert_eq!(f, [1.0, 2.0, 30.0, 0.0, 0.0, 1.0, 2.0]);
    }

    #[test]
    fn validate_names_the_field() {
        let s = ReferenceSettings { z_ceiling_m: 5.0, ..ReferenceSettings::default() };
        assert_eq!(s.validate().unwrap_err().field, "z_ceiling_m");
        let s = ReferenceSettings { buffer_m: -1.0, ..ReferenceSettings::default() };
        assert_eq!(s.validate().unwrap_err().field, "buffer_m");
    }

    proptest! {
        /// Every target lies inside the square footprint of a nadir camera at the
        /// unclamped required altitude over the box center (tolerance 1e-9 m).
        #[test]
        fn targets_fit_in_the_footprint(
            pts in prop::collection::vec((-200.0f64..200.0, -200.0f64..200.0), 1..20),
            fov in 0.2f64..2.5,
            buffer in 0.0f64..10.0,
        ) {
            let s = ReferenceSettings { buffer_m: buffer, z_min_m: 1e-3, z_ceiling_m: 1e9 };
            let p = reference_point(&s, fov, fov, pts.iter().map(|&(x, y)| [x, y])).unwrap();
            let half = nadir_half_extent_m(p.z_required_m, fov);
            let mut touching = false;
            for &(x, y) in &pts {
                let d = (x - p.center_m[0]).abs().max((y - p.center_m[1]).abs());
                prop_assert!(d + buffer <= half + 1e-9);
                touching |= (d + buffer - half).abs() < 1e-9;
            }
            // Minimal: some target is exactly on the buffered edge.
            prop_assert!(touching);
        }
    }
}
