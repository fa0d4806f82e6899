//! Ground targets for simulation: truth sources and the measurement model
//! (`docs/tracking.md` §12).
//!
//! A [`TargetSource`] gives the ground truth of a fixed set of targets ("slots", one
//! per id) at any time; a target that is absent at that time is reported with
//! `valid = false`. Two sources exist:
//!
//! - [`SyntheticTargets`]: the constant-acceleration target model of `docs/tracking.md` §4
//!   flown piecewise with random maneuvers, seeded, integrated at a fixed internal step
//!   so the truth depends only on the seed and the query time;
//! - [`GroupTargets`]: a group (convoy, bunch of cyclists) whose members keep slots in
//!   a formation that maneuvers like one synthetic target;
//! - [`RecordedTargets`]: replay of a recorded `t_s,target_id,x_m,y_m,kind` CSV text
//!   (the caller reads the file; this crate does no I/O), linearly interpolated.
//!
//! The [`MeasurementModel`] turns truth into the position measurements the controller
//! gets: at its own rate, with optional Gaussian noise and dropouts, randomness from an
//! injected generator.
//!
//! Positions are on the ground plane z = 0 in I (x east, y north), m; headings ψ are
//! measured from north (y) toward east (x), so the velocity is v (sin ψ, cos ψ).

mod group;
mod measurement;
mod recorded;
mod synthetic;

pub use group::{GroupSettings, GroupTargets};
pub use measurement::{Measurement, MeasurementModel, MeasurementSettings};
pub use recorded::{CsvParser, OwnedTrack, RecordedTargets, TargetsError, TrackSamples};
pub use synthetic::{
    KindDynamics, RogueSettings, SyntheticKind, SyntheticSettings, SyntheticTargets,
};

/// What a target is: sets its dynamics in the synthetic generator and is carried
/// through from recorded data.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum TargetKind {
    /// A pedestrian.
    Walk,
    /// A cyclist.
    Bike,
    /// A road vehicle.
    Car,
    /// Anything else.
    Other,
}

impl TargetKind {
    /// Every kind, in declaration order.
    pub const ALL: [Self; 4] = [Self::Walk, Self::Bike, Self::Car, Self::Other];

    /// The lowercase name used in files: "walk", "bike", "car", "other".
    #[must_use]
    pub fn as_str(&self) -> &'static str {
        match self {
            Self::Walk => "walk",
            Self::Bike => "bike",
            Self::Car => "car",
            Self::Other => "other",
        }
    }
}

impl std::fmt::Display for TargetKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A target kind name that is none of "walk", "bike", "car", "other".
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown target kind `{0}` (expected walk, bike, car or other)")]
pub struct UnknownKindError(pub String);

impl std::str::FromStr for TargetKind {
    type Err = UnknownKindError;

    /// Parses the exact lowercase names of [`TargetKind::as_str`].
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Self::ALL.into_iter().find(|k| k.as_str() == s).ok_or_else(|| UnknownKindError(s.into()))
    }
}

/// Ground truth of one target at one time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TargetTruth {
    /// Target id (stable over the run).
    pub id: u32,
    /// Kind of target.
    pub kind: TargetKind,
    /// Position on the ground, m (zero when `valid` is false).
    pub pos_m: [f64; 2],
    /// Velocity on the ground, m/s (zero when `valid` is false).
    pub vel_m_s: [f64; 2],
    /// False when the target is absent at this time (not yet appeared, gone, or in a
    /// gap of the recording).
    pub valid: bool,
}

/// A source of target ground truth with a fixed set of slots, one per id.
pub trait TargetSource {
    /// Ids of the slots, in the order of [`TargetSource::truth_at`]'s output.
    fn ids(&self) -> &[u32];

    /// Clears `out` and fills it with one entry per slot (in the order of
    /// [`TargetSource::ids`]) at time `t_s`. Meant to be called with nondecreasing
    /// times; sources still answer earlier times correctly (possibly more slowly).
    fn truth_at(&mut self, t_s: f64, out: &mut Vec<TargetTruth>);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kind_names_round_trip() {
        for k in TargetKind::ALL {
            assert_eq!(k.as_str().parse::<TargetKind>(), Ok(k));
            assert_eq!(k.to_string(), k.as_str());
        }
        let e = "Truck".parse::<TargetKind>().unwrap_err();
        assert_eq!(e, UnknownKindError("Truck".into()));
        assert!(e.to_string().contains("`Truck`"));
        assert!("Walk".parse::<TargetKind>().is_err());
    }
}
