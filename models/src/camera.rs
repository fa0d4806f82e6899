//! Camera geometry: mounting, field of view, and the exact in-view test.
//!
//! (Being written: in-view test and footprint.)

/// How the camera is attached to the vehicle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CameraMount {
    /// On a gimbal that cancels roll and pitch (gimbal angles −φ, −θ): the optical axis
    /// points straight down (−K_I) whatever the attitude.
    Gimbaled,
    /// Rigidly fixed to the body, optical axis along −K_B after an optional mounting
    /// rotation (tilt) relative to the body.
    Fixed {
        /// Mounting pitch of the camera relative to the body, rad (0 = nadir in body).
        tilt_pitch_rad: f64,
        /// Mounting roll of the camera relative to the body, rad.
        tilt_roll_rad: f64,
    },
}

impl CameraMount {
    /// A fixed camera with no mounting tilt (nadir in the body frame).
    pub const FIXED_NADIR: Self = Self::Fixed { tilt_pitch_rad: 0.0, tilt_roll_rad: 0.0 };

    /// True for the gimbaled camera.
    #[must_use]
    pub fn is_gimbaled(&self) -> bool {
        matches!(self, Self::Gimbaled)
    }
}
