//! Targets moving as a group: a convoy of cars, a bunch of cyclists, a walking party.
//!
//! Independent synthetic targets of the faster kinds scatter over hundreds of metres
//! within a minute, which tests target rejection more than tracking. A group keeps
//! its members together while the group as a whole maneuvers like one target of its
//! kind: one leader follows the synthetic maneuver model of [`SyntheticTargets`], and
//! member i sits at a fixed offset in the leader's along/across-track frame, so the
//! formation turns with the leader. Each member also wanders slowly about its slot
//! (a sinusoid of seeded amplitude ≤ `wander_m`, period 20–40 s).

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::{SyntheticKind, SyntheticSettings, SyntheticTargets, TargetSource, TargetTruth};
use crate::SettingsError;
use crate::error::non_negative;

/// Settings of a [`GroupTargets`] source.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GroupSettings {
    /// The leader's maneuver model; `count` is the number of members and `spread_m`
    /// the diameter of the disc the slots are drawn in (defaults of
    /// [`SyntheticSettings`]).
    pub leader: SyntheticSettings,
    /// Largest wander of a member about its slot, m (default 3).
    pub wander_m: f64,
}

impl Default for GroupSettings {
    fn default() -> Self {
        Self { leader: SyntheticSettings::default(), wander_m: 3.0 }
    }
}

impl GroupSettings {
    /// A group of `count` targets of `kind` within a disc of `spread_m`.
    #[must_use]
    pub fn of(kind: SyntheticKind, count: usize, spread_m: f64) -> Self {
        let leader = SyntheticSettings { kind, count, spread_m, ..SyntheticSettings::default() };
        Self { leader, ..Self::default() }
    }

    /// Checks every field.
    pub fn validate(&self) -> Result<(), SettingsError> {
        self.leader.validate()?;
        non_negative("wander_m", self.wander_m)
    }
}

#[derive(Debug, Clone, Copy)]
struct Member {
    /// Slot in the leader frame: (along track, across track to the right), m.
    slot_m: [f64; 2],
    /// Wander amplitude (along, across), m; angular frequency rad/s; phase rad.
    wander_m: [f64; 2],
    omega_rad_s: f64,
    phase_rad: f64,
}

/// A seeded group of targets (see the module doc). Ids are 0..count; the kind of every
/// member is the leader's (for [`SyntheticKind::Mixed`], a walker).
#[derive(Debug, Clone)]
pub struct GroupTargets {
    leader: SyntheticTargets,
    members: Vec<Member>,
    ids: Vec<u32>,
    leader_truth: Vec<TargetTruth>,
    heading_rad: f64,
}

impl GroupTargets {
    /// A group for `settings` with randomness from `seed`.
    pub fn new(settings: GroupSettings, seed: u64) -> Result<Self, SettingsError> {
        settings.validate()?;
        let count = settings.leader.count;
        let leader_settings =
            SyntheticSettings { count: 1, spread_m: 0.0, rogue: None, ..settings.leader };
        let leader = SyntheticTargets::new(leader_settings, seed)?;
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(u64::MAX);
        let radius = settings.leader.spread_m / 2.0;
        let members = (0..count)
            .map(|_| {
                // Uniform in the disc: r = R √u.
                let r = radius * rng.random::<f64>().sqrt();
                let a = std::f64::consts::TAU * rng.random::<f64>();
                let amp = settings.wander_m;
                Member {
                    slot_m: [r * a.cos(), r * a.sin()],
                    wander_m: [amp * rng.random::<f64>(), amp * rng.random::<f64>()],
                    omega_rad_s: std::f64::consts::TAU / (20.0 + 20.0 * rng.random::<f64>()),
                    phase_rad: std::f64::consts::TAU * rng.random::<f64>(),
                }
            })
            .collect();
        Ok(Self {
            leader,
            members,
            ids: (0..count as u32).collect(),
            leader_truth: Vec::with_capacity(1),
            heading_rad: 0.0,
        })
    }
}

impl TargetSource for GroupTargets {
    fn ids(&self) -> &[u32] {
        &self.ids
    }

    fn truth_at(&mut self, t_s: f64, out: &mut Vec<TargetTruth>) {
        self.leader.truth_at(t_s, &mut self.leader_truth);
        let lead = self.leader_truth[0];
        let [vx, vy] = lead.vel_m_s;
        if vx.hypot(vy) > 0.1 {
            // Heading from north toward east; kept while the leader is (nearly) stopped.
            self.heading_rad = vx.atan2(vy);
        }
        let (s, c) = self.heading_rad.sin_cos();
        // Along-track unit (sin ψ, cos ψ), right of track (cos ψ, −sin ψ).
        out.clear();
        for (m, &id) in self.members.iter().zip(&self.ids) {
            let w = (m.omega_rad_s * t_s + m.phase_rad).sin();
            let dw = m.omega_rad_s * (m.omega_rad_s * t_s + m.phase_rad).cos();
            let along = m.slot_m[0] + m.wander_m[0] * w;
            let across = m.slot_m[1] + m.wander_m[1] * w;
            let pos_m =
                [lead.pos_m[0] + along * s + across * c, lead.pos_m[1] + along * c - across * s];
            // Velocity: the leader's plus the wander rate (the formation's rotation rate
            // is neglected, it is small for the kinds' lateral accelerations).
            let vel_m_s = [
                vx + dw * (m.wander_m[0] * s + m.wander_m[1] * c),
                vy + dw * (m.wander_m[0] * c - m.wander_m[1] * s),
            ];
            out.push(TargetTruth { id, kind: lead.kind, pos_m, vel_m_s, valid: lead.valid });
        }
    }
}

/// The state of the group: its leader's and the heading it last moved along (members
/// and ids come from the settings and seed).
impl crate::state::SaveState for GroupTargets {
    fn save_state(&self, w: &mut crate::state::StateWriter) {
        self.leader.save_state(w);
        w.f64(self.heading_rad);
    }

    fn restore_state(
        &mut self,
        r: &mut crate::state::StateReader<'_>,
    ) -> Result<(), crate::state::StateError> {
        let mut leader = self.leader.clone();
        leader.restore_state(r)?;
        let heading_rad = r.finite("group heading")?;
        (self.leader, self.heading_rad) = (leader, heading_rad);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn members_stay_in_formation_and_follow_the_leader() {
        for kind in [SyntheticKind::Walk, SyntheticKind::Bike, SyntheticKind::Car] {
            let s = GroupSettings::of(kind, 6, 30.0);
            let mut g = GroupTargets::new(s, 9).unwrap();
            let mut out = Vec::new();
            let mut first_center = None;
            for k in 0..=1200 {
                let t = f64::from(k) * 0.1;
                g.truth_at(t, &mut out);
                assert_eq!(out.len(), 6);
                let cx = out.iter().map(|o| o.pos_m[0]).sum::<f64>() / 6.0;
                let cy = out.iter().map(|o| o.pos_m[1]).sum::<f64>() / 6.0;
                first_center.get_or_insert([cx, cy]);
                // Members are within spread/2 + wander of the leader, so pairwise
                // within spread + 2 wander (+ 1e-9 m).
                for a in &out {
                    for b in &out {
                        let d = (a.pos_m[0] - b.pos_m[0]).hypot(a.pos_m[1] - b.pos_m[1]);
                        assert!(d <= 30.0 + 2.0 * 3.0 * 2f64.sqrt() + 1e-9, "{kind:?} t {t}: {d}");
                    }
                }
            }
            // The group travels: after 120 s it is far from where it started (≥ 30 m
            // even for walkers at ≥ 0.5 m/s on a wandering course).
            let c0 = first_center.unwrap();
            let cx = out.iter().map(|o| o.pos_m[0]).sum::<f64>() / 6.0;
            let cy = out.iter().map(|o| o.pos_m[1]).sum::<f64>() / 6.0;
            assert!((cx - c0[0]).hypot(cy - c0[1]) > 10.0, "{kind:?} did not move");
        }
    }

    #[test]
    fn same_seed_same_group() {
        let s = GroupSettings::of(SyntheticKind::Bike, 4, 20.0);
        let (mut a, mut b) = (GroupTargets::new(s, 3).unwrap(), GroupTargets::new(s, 3).unwrap());
        let (mut oa, mut ob) = (Vec::new(), Vec::new());
        for k in 0..500 {
            let t = f64::from(k) * 0.05;
            a.truth_at(t, &mut oa);
            b.truth_at(t, &mut ob);
            assert_eq!(oa, ob);
        }
        let mut c = GroupTargets::new(s, 4).unwrap();
        c.truth_at(24.95, &mut ob);
        assert_ne!(oa, ob);
    }
}
