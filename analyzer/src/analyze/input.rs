//! What the analyzer reads of the project's own schemas (`uavtrack.*`), leniently: only the
//! fields it uses, each defaulted when absent, so logs written by other tools with a subset
//! of the fields still decode. The full types are in [`crate::format`]; field names are the
//! same, so a message of the full type always decodes here.

use serde::Deserialize;

fn yes() -> bool {
    true
}

/// One target of `uavtrack.Targets` (`valid` defaults to true, `kind` to `other`).
#[derive(Debug, Clone, Deserialize)]
pub struct TargetIn {
    /// Target id (negative: empty slot).
    #[serde(default)]
    pub id: i64,
    /// Kind.
    #[serde(default = "other")]
    pub kind: String,
    /// Present.
    #[serde(default = "yes")]
    pub valid: bool,
    /// East, m.
    #[serde(default)]
    pub x_m: f64,
    /// North, m.
    #[serde(default)]
    pub y_m: f64,
    /// Up, m.
    #[serde(default)]
    pub z_m: f64,
}

fn other() -> String {
    "other".into()
}

/// `uavtrack.Targets`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(default)]
pub struct TargetsIn {
    /// Targets.
    pub targets: Vec<TargetIn>,
}

/// `uavtrack.TrackerStatus` (the fields the analyzer uses).
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(default)]
pub struct TrackerStatusIn {
    /// Rejected ids.
    pub rejected_ids: Vec<i64>,
    /// Required altitude, m.
    pub z_required_m: Option<f64>,
    /// MPC status code.
    pub mpc_status: i64,
    /// MPC status text.
    pub mpc_status_text: String,
    /// Cumulative fallbacks.
    pub fallback_count: i64,
    /// Cumulative rejection events.
    pub rejection_events: i64,
    /// Command saturated.
    pub saturated: bool,
}

/// `uavtrack.ServoState` (the fields the analyzer uses).
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(default)]
pub struct ServoStateIn {
    /// ‖ê_v‖.
    pub e_v_norm: Option<f64>,
    /// ‖ẽ_ωn‖, rad.
    pub e_wn_norm_rad: Option<f64>,
    /// ê_v (its norm is used when `e_v_norm` is absent).
    pub e_v: Option<crate::format::Vector3>,
    /// ẽ_ωn (its norm is used when `e_wn_norm_rad` is absent).
    pub e_wn_rad: Option<crate::format::Vector3>,
    /// k_v, 1/s.
    pub k_v: f64,
    /// k_ω, 1/s.
    pub k_w: f64,
    /// Servo status (`None` when not logged); negative: no command computed yet.
    pub status: Option<i64>,
}

fn norm(v: &crate::format::Vector3) -> f64 {
    (v.x * v.x + v.y * v.y + v.z * v.z).sqrt()
}

impl ServoStateIn {
    /// ‖ê_v‖ (from the norm field, else from the vector).
    #[must_use]
    pub fn e_v(&self) -> f64 {
        self.e_v_norm.or(self.e_v.as_ref().map(norm)).unwrap_or(f64::NAN)
    }
    /// ‖ẽ_ωn‖.
    #[must_use]
    pub fn e_w(&self) -> f64 {
        self.e_wn_norm_rad.or(self.e_wn_rad.as_ref().map(norm)).unwrap_or(f64::NAN)
    }
}

/// One feature of `uavtrack.ServoFeatures`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(default)]
pub struct FeatureIn {
    /// Current u, px.
    pub u_px: f64,
    /// Current v, px.
    pub v_px: f64,
    /// Desired u, px.
    pub desired_u_px: f64,
    /// Desired v, px.
    pub desired_v_px: f64,
}

/// `uavtrack.ServoFeatures`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(default)]
pub struct ServoFeaturesIn {
    /// Features.
    pub features: Vec<FeatureIn>,
}

/// `uavtrack.ServoCalibration` (gains, and the true intrinsics when logged).
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(default)]
pub struct ServoCalibrationIn {
    /// k_v, 1/s.
    pub k_v: f64,
    /// k_ω, 1/s.
    pub k_w: f64,
    /// True live intrinsics A.
    pub a_true: Option<crate::format::Intrinsics>,
    /// True teaching intrinsics A_d.
    pub a_d_true: Option<crate::format::Intrinsics>,
}

impl ServoCalibrationIn {
    /// Whether the live and teaching cameras are known to differ (A ≠ A_d); `None` when the
    /// log does not say.
    #[must_use]
    pub fn cameras_differ(&self) -> Option<bool> {
        Some(self.a_true? != self.a_d_true?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn full_project_messages_decode_into_the_lenient_types() {
        let full = crate::format::TrackerStatus {
            rejected_ids: vec![4],
            saturated: true,
            ..Default::default()
        };
        let s: TrackerStatusIn =
            serde_json::from_str(&serde_json::to_string(&full).unwrap()).unwrap();
        assert_eq!(s.rejected_ids, vec![4]);
        assert!(s.saturated);
        let full = crate::format::ServoState { e_v_norm: 0.5, k_w: 2.0, ..Default::default() };
        let s: ServoStateIn = serde_json::from_str(&serde_json::to_string(&full).unwrap()).unwrap();
        assert_eq!((s.e_v(), s.k_w), (0.5, 2.0));
        let t: TargetsIn = serde_json::from_str(r#"{"targets":[{"id":3,"x_m":1}]}"#).unwrap();
        assert!(t.targets[0].valid && t.targets[0].kind == "other");
    }
}
