//! Rejection of rogue targets (`docs/tracking.md` §8; the paper's extract stops before it,
//! so this is the project's design on the paper's nomenclature).
//!
//! A rogue target is one that would drive the vehicle above the ceiling, or ruin
//! the resolution for the majority. With the tracked set S and, for each j ∈ S,
//!
//! ```text
//! r_j  = distance from j to the centroid of the other targets of S
//! Δz_j = z_req(S) − z_req(S \ {j})      how much the required altitude drops
//! σ_j  = j's predicted position spread at the end of the horizon
//! score_j = w1 · r_j / r̄ + w2 · Δz_j / z_req(S) + w3 · σ_j / σ̄
//! ```
//!
//! (r̄, σ̄ means over S), the rules are:
//!
//! 1. **Ceiling**: while z_req(S) > ceiling and |S| > 1, remove the highest-scoring
//!    target.
//! 2. **Majority** (`majority_trigger`): the set is *reachable* when its required
//!    altitude never grows faster than the vehicle may climb,
//!    z_req(S, k) ≤ max(z_vehicle, z_req(S, 1)) + ż_max (t_k − t_1) at every horizon
//!    step k. If S (|S| ≥ 3) is not reachable — some target's predicted motion would
//!    open the box faster than the camera can widen its view, so the vehicle falls
//!    behind and the others leave the image with it — and removing one target j leaves
//!    a set S \ {j} that is reachable and needs at most the ceiling (the rest, still a
//!    majority, would fit), the highest-scoring such j is removed (one per step), once S
//!    has been unreachable for `majority_hold_s` without a break.
//!
//! A rejected target is re-admitted once adding it back keeps z_req at or below
//! ceiling · (1 − margin), and (with the majority trigger on) the set reachable,
//! continuously for the hold time.
//!
//! z_req(S) is the largest unclamped required altitude over the horizon steps
//! ([`crate::tracking::reference::required_altitude`] of the expected locations at each
//! step), and r_j uses the expected locations at the end of the horizon — where a
//! target that is leaving the group is furthest from it.

use std::collections::BTreeMap;

use crate::SettingsError;
use crate::error::{in_range, non_negative};
use crate::tracking::reference::{GroundBox, required_altitude};

/// Settings of target rejection.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RejectionSettings {
    /// Whether rejection runs at all (default true). Off: every target is tracked.
    pub enabled: bool,
    /// Weight w1 of the distance-to-centroid term (default 1.0).
    pub w_distance: f64,
    /// Weight w2 of the altitude-drop term (default 1.0).
    pub w_altitude: f64,
    /// Weight w3 of the prediction-spread term (default 0.5).
    pub w_spread: f64,
    /// Re-admission margin as a fraction of the ceiling (default 0.10).
    pub readmit_margin_frac: f64,
    /// How long re-admission must keep being possible before it happens, s (default 2.0).
    pub readmit_hold_s: f64,
    /// Whether the second trigger runs: reject a target whose predicted motion would
    /// make the set unreachable while the rest would fit (default true).
    pub majority_trigger: bool,
    /// ż_max of the majority trigger: the fastest climb the set may ask for, m/s
    /// (default 4.0; the required altitude of a box grows by 1/(2 tan(fov/2)) ≈ 0.87 m
    /// per metre it widens at 60°, so 4 m/s is a target leaving the group at ~4.6 m/s).
    pub climb_rate_max_m_s: f64,
    /// How long the set must have been unreachable without a break before the majority
    /// trigger acts, s (default 1.0; keeps a noisy prediction from firing it).
    pub majority_hold_s: f64,
}

impl Default for RejectionSettings {
    fn default() -> Self {
        Self {
            enabled: true,
            w_distance: 1.0,
            w_altitude: 1.0,
            w_spread: 0.5,
            readmit_margin_frac: 0.10,
            readmit_hold_s: 2.0,
            majority_trigger: true,
            climb_rate_max_m_s: 4.0,
            majority_hold_s: 1.0,
        }
    }
}

impl RejectionSettings {
    /// Checks every field.
    pub fn validate(&self) -> Result<(), SettingsError> {
        non_negative("w_distance", self.w_distance)?;
        non_negative("w_altitude", self.w_altitude)?;
        non_negative("w_spread", self.w_spread)?;
        in_range("readmit_margin_frac", self.readmit_margin_frac, 0.0, 0.9)?;
        non_negative("readmit_hold_s", self.readmit_hold_s)?;
        in_range("climb_rate_max_m_s", self.climb_rate_max_m_s, 1e-3, 1000.0)?;
        non_negative("majority_hold_s", self.majority_hold_s)
    }
}

/// What rejection needs to know about one target.
#[derive(Debug, Clone, Copy)]
pub struct Candidate<'a> {
    /// Target id.
    pub id: u32,
    /// Expected ground position at each horizon step, m (all candidates the same length ≥ 1).
    pub mean_m: &'a [[f64; 2]],
    /// Predicted position spread at the end of the horizon, m.
    pub spread_end_m: f64,
}

/// A change of the tracked set.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RejectionEvent {
    /// Target `id` was removed from the tracked set.
    Rejected {
        /// Target id.
        id: u32,
        /// Time, s.
        t_s: f64,
        /// Its rejection score.
        score: f64,
        /// Required altitude of the set before removal, m.
        z_required_m: f64,
    },
    /// Target `id` was taken back into the tracked set.
    Readmitted {
        /// Target id.
        id: u32,
        /// Time, s.
        t_s: f64,
    },
}

/// Geometry used to compute required altitudes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Geometry {
    /// Buffer added around the target box, m.
    pub buffer_m: f64,
    /// Full field-of-view angle along x, rad.
    pub fov_x_rad: f64,
    /// Full field-of-view angle along y, rad.
    pub fov_y_rad: f64,
    /// Ceiling, m.
    pub z_ceiling_m: f64,
    /// Altitude of the vehicle now, m (majority trigger).
    pub z_vehicle_m: f64,
    /// Time between horizon steps, s (majority trigger).
    pub step_s: f64,
}

/// The largest unclamped required altitude over the horizon for the candidates with
/// `member[i]` set; 0 when the set is empty.
#[must_use]
pub fn set_required_altitude(geom: &Geometry, cands: &[Candidate<'_>], member: &[bool]) -> f64 {
    let steps = cands.first().map_or(0, |c| c.mean_m.len());
    let mut z: f64 = 0.0;
    for k in 0..steps {
        let pts = cands.iter().zip(member).filter(|(_, m)| **m).map(|(c, _)| c.mean_m[k]);
        if let Some(b) = GroundBox::of(pts) {
            z = z.max(required_altitude(&b, geom.buffer_m, geom.fov_x_rad, geom.fov_y_rad));
        }
    }
    z
}

/// The unclamped required altitude of the members at horizon step `k`; 0 when empty.
fn required_at(geom: &Geometry, cands: &[Candidate<'_>], member: &[bool], k: usize) -> f64 {
    let pts = cands.iter().zip(member).filter(|(_, m)| **m).map(|(c, _)| c.mean_m[k]);
    GroundBox::of(pts)
        .map_or(0.0, |b| required_altitude(&b, geom.buffer_m, geom.fov_x_rad, geom.fov_y_rad))
}

/// Whether the members' required altitude never grows faster than `climb_m_s` over the
/// horizon, from max(vehicle altitude, the first step's requirement) (rule 2 of the
/// module doc). An empty set is reachable.
#[must_use]
pub fn set_reachable(
    geom: &Geometry,
    cands: &[Candidate<'_>],
    member: &[bool],
    climb_m_s: f64,
) -> bool {
    let steps = cands.first().map_or(0, |c| c.mean_m.len());
    if steps == 0 {
        return true;
    }
    let base = geom.z_vehicle_m.max(required_at(geom, cands, member, 0));
    (1..steps).all(|k| {
        required_at(geom, cands, member, k) <= base + climb_m_s * geom.step_s * k as f64 + 1e-9
    })
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct Rejected {
    /// Since when re-admission has been possible without a break, s.
    ok_since_s: Option<f64>,
}

/// The rejection state machine (which targets are rejected, and the hysteresis timers).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Rejector {
    rejected: BTreeMap<u32, Rejected>,
    /// Since when the tracked set has been unreachable without a break, s (majority
    /// trigger).
    unreachable_since_s: Option<f64>,
}

impl Rejector {
    /// A rejector with nothing rejected.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// Whether target `id` is currently rejected.
    #[must_use]
    pub fn is_rejected(&self, id: u32) -> bool {
        self.rejected.contains_key(&id)
    }

    /// Ids currently rejected, increasing.
    pub fn rejected_ids(&self) -> impl Iterator<Item = u32> + '_ {
        self.rejected.keys().copied()
    }

    /// Forgets everything.
    pub fn clear(&mut self) {
        self.rejected.clear();
        self.unreachable_since_s = None;
    }

    /// Updates the tracked set at time `t_s` and writes one flag per candidate into
    /// `tracked` (true = tracked). Targets absent from `cands` are forgotten. Events are
    /// appended to `events`.
    pub fn update(
        &mut self,
        settings: &RejectionSettings,
        geom: &Geometry,
        t_s: f64,
        cands: &[Candidate<'_>],
        tracked: &mut Vec<bool>,
        events: &mut Vec<RejectionEvent>,
    ) {
        tracked.clear();
        if !settings.enabled {
            self.rejected.clear();
            tracked.resize(cands.len(), true);
            return;
        }
        self.rejected.retain(|id, _| cands.iter().any(|c| c.id == *id));
        tracked.extend(cands.iter().map(|c| !self.rejected.contains_key(&c.id)));

        // Re-admission with hysteresis, one target at a time in candidate order.
        let readmit_below = geom.z_ceiling_m * (1.0 - settings.readmit_margin_frac);
        for i in 0..cands.len() {
            if tracked[i] {
                continue;
            }
            tracked[i] = true;
            let ok = set_required_altitude(geom, cands, tracked) <= readmit_below
                && (!settings.majority_trigger
                    || set_reachable(geom, cands, tracked, settings.climb_rate_max_m_s));
            let entry = self.rejected.get_mut(&cands[i].id).expect("untracked means rejected");
            let since = if ok { *entry.ok_since_s.get_or_insert(t_s) } else { f64::INFINITY };
            if !ok {
                entry.ok_since_s = None;
            }
            // A small slack keeps a hold of exactly n control periods at n periods.
            if ok && t_s - since >= settings.readmit_hold_s - 1e-9 {
                self.rejected.remove(&cands[i].id);
                events.push(RejectionEvent::Readmitted { id: cands[i].id, t_s });
            } else {
                tracked[i] = false;
            }
        }

        // Rejection: remove the highest score while the set needs more than the ceiling.
        loop {
            let n = tracked.iter().filter(|m| **m).count();
            let z_set = set_required_altitude(geom, cands, tracked);
            if n <= 1 || z_set <= geom.z_ceiling_m {
                break;
            }
            let (worst, score) = Self::scores(settings, geom, cands, tracked, z_set)
                .into_iter()
                .fold((usize::MAX, f64::NEG_INFINITY), |b, x| if x.1 > b.1 { x } else { b });
            tracked[worst] = false;
            self.rejected.insert(cands[worst].id, Rejected { ok_since_s: None });
            events.push(RejectionEvent::Rejected {
                id: cands[worst].id,
                t_s,
                score,
                z_required_m: z_set,
            });
        }

        // Majority: one target whose removal makes an unreachable set reachable.
        let climb = settings.climb_rate_max_m_s;
        let n = tracked.iter().filter(|m| **m).count();
        let unreachable =
            settings.majority_trigger && n >= 3 && !set_reachable(geom, cands, tracked, climb);
        if !unreachable {
            self.unreachable_since_s = None;
        }
        let since = *self.unreachable_since_s.get_or_insert(t_s);
        if unreachable && t_s - since >= settings.majority_hold_s - 1e-9 {
            let z_set = set_required_altitude(geom, cands, tracked);
            let mut without = tracked.clone();
            let mut best = (usize::MAX, f64::NEG_INFINITY);
            for (i, score) in Self::scores(settings, geom, cands, tracked, z_set) {
                without[i] = false;
                let fits = set_required_altitude(geom, cands, &without) <= geom.z_ceiling_m
                    && set_reachable(geom, cands, &without, climb);
                without[i] = true;
                if fits && score > best.1 {
                    best = (i, score);
                }
            }
            if best.0 != usize::MAX {
                self.unreachable_since_s = None;
                tracked[best.0] = false;
                self.rejected.insert(cands[best.0].id, Rejected { ok_since_s: None });
                events.push(RejectionEvent::Rejected {
                    id: cands[best.0].id,
                    t_s,
                    score: best.1,
                    z_required_m: z_set,
                });
            }
        }
    }

    /// (index, score) of every tracked candidate, in candidate order (the highest
    /// score wins; ties: the first).
    fn scores(
        settings: &RejectionSettings,
        geom: &Geometry,
        cands: &[Candidate<'_>],
        tracked: &[bool],
        z_set: f64,
    ) -> Vec<(usize, f64)> {
        let members: Vec<usize> = (0..cands.len()).filter(|&i| tracked[i]).collect();
        let n = members.len() as f64;
        let end = |i: usize| *cands[i].mean_m.last().expect("horizon has at least one step");
        let sum = members.iter().fold([0.0, 0.0], |s, &i| [s[0] + end(i)[0], s[1] + end(i)[1]]);
        let mut r = Vec::with_capacity(members.len());
        let mut dz = Vec::with_capacity(members.len());
        let mut without = tracked.to_vec();
        for &i in &members {
            let p = end(i);
            let c = [(sum[0] - p[0]) / (n - 1.0), (sum[1] - p[1]) / (n - 1.0)];
            r.push(((p[0] - c[0]).powi(2) + (p[1] - c[1]).powi(2)).sqrt());
            without[i] = false;
            dz.push(z_set - set_required_altitude(geom, cands, &without));
            without[i] = true;
        }
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
        let ratio = |x: f64, m: f64| if m > 0.0 { x / m } else { 0.0 };
        let r_bar = mean(&r);
        let s_bar = mean(&members.iter().map(|&i| cands[i].spread_end_m).collect::<Vec<_>>());
        members
            .iter()
            .enumerate()
            .map(|(k, &i)| {
                let score = settings.w_distance * ratio(r[k], r_bar)
                    + settings.w_altitude * ratio(dz[k], z_set)
                    + settings.w_spread * ratio(cands[i].spread_end_m, s_bar);
                (i, score)
            })
            .collect()
    }
}

/// The state of the rejector: the rejected ids with their re-admission timers, and the
/// majority trigger's timer.
impl crate::state::SaveState for Rejector {
    fn save_state(&self, w: &mut crate::state::StateWriter) {
        w.len(self.rejected.len());
        for (id, r) in &self.rejected {
            w.u32(*id);
            w.bool(r.ok_since_s.is_some());
            w.f64(r.ok_since_s.unwrap_or(0.0));
        }
        w.bool(self.unreachable_since_s.is_some());
        w.f64(self.unreachable_since_s.unwrap_or(0.0));
    }

    fn restore_state(
        &mut self,
        r: &mut crate::state::StateReader<'_>,
    ) -> Result<(), crate::state::StateError> {
        const WHAT: &str = "rejector";
        let n = r.len(WHAT, 13)?;
        let mut rejected = BTreeMap::new();
        for _ in 0..n {
            let id = r.u32(WHAT)?;
            let has = r.bool(WHAT)?;
            let since = r.f64(WHAT)?;
            if has && since.is_nan() {
                return Err(crate::state::StateError::new(WHAT, "re-admission time is NaN"));
            }
            if rejected.insert(id, Rejected { ok_since_s: has.then_some(since) }).is_some() {
                return Err(crate::state::StateError::new(WHAT, format!("target {id} twice")));
            }
        }
        let has = r.bool(WHAT)?;
        let since = r.f64(WHAT)?;
        if has && since.is_nan() {
            return Err(crate::state::StateError::new(WHAT, "majority-trigger time is NaN"));
        }
        self.rejected = rejected;
        self.unreachable_since_s = has.then_some(since);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const FOV: f64 = std::f64::consts::FRAC_PI_3;

    fn geom() -> Geometry {
        Geometry {
            buffer_m: 0.0,
            fov_x_rad: FOV,
            fov_y_rad: FOV,
            z_ceiling_m: 100.0,
            z_vehicle_m: 0.0,
            step_s: 0.2,
        }
    }

    /// Five targets clustered near the origin and one at `x_rogue` (all static).
    fn scene(x_rogue: f64) -> Vec<Vec<[f64; 2]>> {
        let mut v: Vec<Vec<[f64; 2]>> =
            [[0.0, 0.0], [10.0, 5.0], [-8.0, 3.0], [4.0, -9.0], [2.0, 8.0]]
                .iter()
                .map(|p| vec![*p; 3])
                .collect();
        v.push(vec![[x_rogue, 0.0]; 3]);
        v
    }

    fn cands(means: &[Vec<[f64; 2]>]) -> Vec<Candidate<'_>> {
        means
            .iter()
            .enumerate()
            .map(|(i, m)| Candidate { id: 10 + i as u32, mean_m: m, spread_end_m: 1.0 })
            .collect()
    }

    #[test]
    fn drops_the_rogue_and_readmits_it_with_hysteresis() {
        let s = RejectionSettings::default();
        let g = geom();
        let mut rej = Rejector::new();
        let (mut tracked, mut ev) = (Vec::new(), Vec::new());

        // Rogue 300 m away: required altitude ≈ 154/tan 30° ≫ 100 → rejected.
        let far = scene(300.0);
        rej.update(&s, &g, 0.0, &cands(&far), &mut tracked, &mut ev);
        assert_eq!(tracked, [true, true, true, true, true, false]);
        assert!(matches!(ev[..], [RejectionEvent::Rejected { id: 15, .. }]));
        assert!(set_required_altitude(&g, &cands(&far), &tracked) <= 100.0);

        // Back at 80 m: with it the set needs (80 + 8)/2 · √3 ≈ 76 m ≤ 90 m: re-admission
        // becomes possible but only after the 2 s hold.
        let near = scene(80.0);
        ev.clear();
        for k in 0..10 {
            let t = 0.2 * f64::from(k + 1);
            rej.update(&s, &g, t, &cands(&near), &mut tracked, &mut ev);
            assert!(!tracked[5], "re-admitted too early at {t}");
        }
        rej.update(&s, &g, 2.2, &cands(&near), &mut tracked, &mut ev);
        assert!(tracked[5]);
        assert!(matches!(ev[..], [RejectionEvent::Readmitted { id: 15, .. }]));

        // Between ceiling·0.9 and the ceiling (needs ≈ 97 m): stays tracked if tracked,
        // but a rejected target is not re-admitted there (the hysteresis band).
        let band = scene(104.0);
        let z = set_required_altitude(&g, &cands(&band), &[true; 6]);
        assert!(z > 90.0 && z < 100.0, "{z}");
        ev.clear();
        rej.update(&s, &g, 2.4, &cands(&band), &mut tracked, &mut ev);
        assert!(tracked[5] && ev.is_empty());
        rej.update(&s, &g, 2.6, &cands(&far), &mut tracked, &mut ev);
        assert!(!tracked[5]);
        for k in 0..20 {
            rej.update(&s, &g, 2.8 + 0.2 * f64::from(k), &cands(&band), &mut tracked, &mut ev);
            assert!(!tracked[5]);
        }
    }

    #[test]
    fn an_interruption_restarts_the_hold() {
        let s = RejectionSettings::default();
        let g = geom();
        let mut rej = Rejector::new();
        let (mut tracked, mut ev) = (Vec::new(), Vec::new());
        let (far, near) = (scene(300.0), scene(80.0));
        rej.update(&s, &g, 0.0, &cands(&far), &mut tracked, &mut ev);
        for k in 1..=8 {
            rej.update(&s, &g, 0.2 * f64::from(k), &cands(&near), &mut tracked, &mut ev);
        }
        rej.update(&s, &g, 1.8, &cands(&far), &mut tracked, &mut ev);
        for k in 0..10 {
            rej.update(&s, &g, 2.0 + 0.2 * f64::from(k), &cands(&near), &mut tracked, &mut ev);
            assert!(!tracked[5], "hold not restarted (k = {k})");
        }
        rej.update(&s, &g, 4.0, &cands(&near), &mut tracked, &mut ev);
        assert!(tracked[5]);
    }

    #[test]
    fn never_fewer_than_one_and_off_means_all() {
        let g = Geometry { z_ceiling_m: 1.0, ..geom() };
        let mut rej = Rejector::new();
        let (mut tracked, mut ev) = (Vec::new(), Vec::new());
        let sc = scene(300.0);
        rej.update(&RejectionSettings::default(), &g, 0.0, &cands(&sc), &mut tracked, &mut ev);
        assert_eq!(tracked.iter().filter(|t| **t).count(), 1);
        assert_eq!(ev.len(), 5);
        let off = RejectionSettings { enabled: false, ..RejectionSettings::default() };
        rej.update(&off, &g, 0.2, &cands(&sc), &mut tracked, &mut ev);
        assert_eq!(tracked, [true; 6]);
    }

    /// Five static targets near the origin plus `movers` (start, velocity m/s) over a
    /// 25-step horizon of 0.2 s (mean_m[k] at t = 0.2 (k + 1)).
    fn moving_scene(movers: &[([f64; 2], [f64; 2])]) -> Vec<Vec<[f64; 2]>> {
        let mut v: Vec<Vec<[f64; 2]>> =
            [[0.0, 0.0], [10.0, 5.0], [-8.0, 3.0], [4.0, -9.0], [2.0, 8.0]]
                .iter()
                .map(|p| vec![*p; 25])
                .collect();
        for (p0, vel) in movers {
            v.push(
                (0..25)
                    .map(|k| {
                        let t = 0.2 * (k + 1) as f64;
                        [p0[0] + vel[0] * t, p0[1] + vel[1] * t]
                    })
                    .collect(),
            );
        }
        v
    }

    #[test]
    fn the_majority_trigger_rejects_a_target_leaving_too_fast() {
        // A car leaving the group at 12 m/s: the box widens at ~12 m/s, the required
        // altitude (< ceiling all horizon: ≤ (8 + 12·5 + 12)/2 · √3 ≈ 69 m) grows at
        // ≈ 6√3 ≈ 10 m/s > ż_max = 4 m/s, and without it the static rest is reachable.
        let s = RejectionSettings::default();
        let g = Geometry { z_vehicle_m: 20.0, ..geom() };
        let sc = moving_scene(&[([12.0, 0.0], [12.0, 0.0])]);
        let c = cands(&sc);
        let all = [true; 6];
        assert!(set_required_altitude(&g, &c, &all) < g.z_ceiling_m);
        assert!(!set_reachable(&g, &c, &all, s.climb_rate_max_m_s));
        let mut rej = Rejector::new();
        let (mut tracked, mut ev) = (Vec::new(), Vec::new());
        // Not before the set has been unreachable for the hold (1 s = 5 steps).
        for k in 0..5 {
            rej.update(&s, &g, 0.2 * f64::from(k), &c, &mut tracked, &mut ev);
            assert!(tracked.iter().all(|t| *t) && ev.is_empty(), "fired early at step {k}");
        }
        rej.update(&s, &g, 1.0, &c, &mut tracked, &mut ev);
        assert_eq!(tracked, [true, true, true, true, true, false]);
        assert!(matches!(ev[..], [RejectionEvent::Rejected { id: 15, .. }]), "{ev:?}");
        // Stays rejected while it keeps running away (re-admission needs reachability).
        for k in 6..=20 {
            rej.update(&s, &g, 0.2 * f64::from(k), &c, &mut tracked, &mut ev);
            assert!(!tracked[5]);
        }
        // It stops near the group: re-admitted after the hold.
        let stopped = moving_scene(&[([14.0, 0.0], [0.0, 0.0])]);
        ev.clear();
        for k in 0..=10 {
            rej.update(&s, &g, 4.2 + 0.2 * f64::from(k), &cands(&stopped), &mut tracked, &mut ev);
        }
        assert!(tracked[5], "{ev:?}");
        assert!(matches!(ev[..], [RejectionEvent::Readmitted { id: 15, .. }]));
    }

    #[test]
    fn the_majority_trigger_holds_fire_when_it_must() {
        let s = RejectionSettings::default();
        let g = Geometry { z_vehicle_m: 20.0, ..geom() };
        // Each case held for 3 s (past the 1 s hold).
        let run = |s: &RejectionSettings, sc: &[Vec<[f64; 2]>]| {
            let mut rej = Rejector::new();
            let (mut tracked, mut ev) = (Vec::new(), Vec::new());
            for k in 0..=15 {
                rej.update(s, &g, 0.2 * f64::from(k), &cands(sc), &mut tracked, &mut ev);
            }
            (tracked, ev)
        };
        // A walker leaving at 2 m/s: the altitude grows at ≈ √3 m/s < 4 m/s.
        let (t, ev) = run(&s, &moving_scene(&[([12.0, 0.0], [2.0, 0.0])]));
        assert!(t.iter().all(|x| *x) && ev.is_empty(), "{ev:?}");
        // Two cars leaving in opposite directions: removing one alone does not make the
        // rest reachable, so the rule (one target, the rest fit) does not apply.
        // (7 m/s each: the box needs ≤ 82 m < the ceiling, growing at ≈ 12 m/s with
        // both and ≈ 6 m/s with either.)
        let two = moving_scene(&[([12.0, 0.0], [7.0, 0.0]), ([-12.0, 0.0], [-7.0, 0.0])]);
        assert!(set_required_altitude(&g, &cands(&two), &[true; 7]) < g.z_ceiling_m);
        let (t, ev) = run(&s, &two);
        assert!(t.iter().all(|x| *x) && ev.is_empty(), "{ev:?}");
        // The vehicle already high enough for the whole horizon: reachable.
        let fast = moving_scene(&[([12.0, 0.0], [12.0, 0.0])]);
        let high = Geometry { z_vehicle_m: 90.0, ..g };
        let mut rej = Rejector::new();
        let (mut tracked, mut ev) = (Vec::new(), Vec::new());
        for k in 0..=15 {
            rej.update(&s, &high, 0.2 * f64::from(k), &cands(&fast), &mut tracked, &mut ev);
        }
        assert!(tracked.iter().all(|x| *x) && ev.is_empty(), "{ev:?}");
        // An interrupted condition restarts the hold: fast, slow, fast … every 0.8 s.
        let slow = moving_scene(&[([12.0, 0.0], [2.0, 0.0])]);
        let mut rej = Rejector::new();
        let (mut tracked, mut ev) = (Vec::new(), Vec::new());
        for k in 0..=30 {
            let sc = if k % 5 == 4 { &slow } else { &fast };
            rej.update(&s, &g, 0.2 * f64::from(k), &cands(sc), &mut tracked, &mut ev);
        }
        assert!(ev.is_empty(), "{ev:?}");
        // Only two targets: one of them is no majority.
        let pair: Vec<Vec<[f64; 2]>> = vec![
            vec![[0.0, 0.0]; 25],
            (0..25).map(|k| [12.0 * 0.2 * (k + 1) as f64, 0.0]).collect(),
        ];
        let (t, ev) = run(&s, &pair);
        assert_eq!(t, [true, true]);
        assert!(ev.is_empty());
        // The trigger off: the fast car stays.
        let off = RejectionSettings { majority_trigger: false, ..s };
        let (t, ev) = run(&off, &fast);
        assert!(t.iter().all(|x| *x) && ev.is_empty());
    }

    #[test]
    fn the_spread_term_breaks_symmetry() {
        // Two targets symmetric about the group: only the spread differs.
        let means: Vec<Vec<[f64; 2]>> =
            vec![vec![[0.0, 0.0]], vec![[1.0, 0.0]], vec![[-150.0, 0.0]], vec![[151.0, 0.0]]];
        let mut c = cands(&means);
        c[3].spread_end_m = 5.0;
        let mut rej = Rejector::new();
        let (mut tracked, mut ev) = (Vec::new(), Vec::new());
        rej.update(&RejectionSettings::default(), &geom(), 0.0, &c, &mut tracked, &mut ev);
        assert!(!tracked[3]);
    }
}
