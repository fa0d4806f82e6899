//! The synthetic target generator: the constant-acceleration model of `docs/tracking.md` §4
//! flown in random segments.
//!
//! Each target has speed v ≥ 0, heading ψ (from north toward east) and holds a
//! longitudinal acceleration a_lon and a lateral acceleration a_lat over a segment:
//!
//! ```text
//! ẋ = v sin ψ,   ẏ = v cos ψ,   v̇ = a_lon,   ψ̇ = a_lat / max(v, v_floor)
//! ```
//!
//! with v clamped to the kind's speed range and v_floor = 0.1 m/s (bounds the turn rate
//! of a slow target). Segment lengths are exponential with the kind's mean (rounded up
//! to whole internal steps). At each segment start a speed goal is drawn uniformly in
//! the range and a_lon = (goal − v)/duration clipped to ±a_lon_max (so speeds stay in
//! range), and a_lat is uniform in ±a_lat_max.
//!
//! Integration: the committed states are at times n·h (h = `internal_step_s`), each
//! step a midpoint rule (v and ψ at mid-step), second order. A query between steps
//! takes one partial step from the last committed state without committing it, so the
//! truth at a time depends only on the seed and that time, never on the query
//! history. Each target draws from its own ChaCha8 stream (`seed_from_u64(seed)`, stream
//! = target index), so adding targets does not change the others.

use super::{TargetKind, TargetSource, TargetTruth};
use crate::SettingsError;
use crate::error::{non_negative, positive};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Speeds below this use it for the turn rate ψ̇ = a_lat / v, m/s.
const V_FLOOR_M_S: f64 = 0.1;

/// Which kinds the generator makes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SyntheticKind {
    /// All pedestrians.
    Walk,
    /// All cyclists.
    Bike,
    /// All cars.
    Car,
    /// Cycled by index: walk, bike, car, walk, …
    Mixed,
}

impl SyntheticKind {
    /// Kind of the target with index `i`.
    #[must_use]
    pub fn kind_of(&self, i: usize) -> TargetKind {
        match self {
            Self::Walk => TargetKind::Walk,
            Self::Bike => TargetKind::Bike,
            Self::Car => TargetKind::Car,
            Self::Mixed => [TargetKind::Walk, TargetKind::Bike, TargetKind::Car][i % 3],
        }
    }
}

/// Maneuver limits of one kind of synthetic target.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KindDynamics {
    /// Lowest speed, m/s (walk 0.5, bike 3, car 5).
    pub speed_min_m_s: f64,
    /// Highest speed, m/s (walk 2, bike 8, car 15).
    pub speed_max_m_s: f64,
    /// Largest |a_lon|, m/s² (walk 0.3, bike 1.0, car 2.0).
    pub a_lon_max_m_s2: f64,
    /// Largest |a_lat| (= v ψ̇), m/s² (walk 0.3, bike 1.5, car 3.0).
    pub a_lat_max_m_s2: f64,
    /// Mean maneuver segment duration, s (walk 4, bike 5, car 6).
    pub mean_segment_s: f64,
}

impl KindDynamics {
    /// Pedestrian defaults.
    pub const WALK: Self = Self {
        speed_min_m_s: 0.5,
        speed_max_m_s: 2.0,
        a_lon_max_m_s2: 0.3,
        a_lat_max_m_s2: 0.3,
        mean_segment_s: 4.0,
    };
    /// Cyclist defaults.
    pub const BIKE: Self = Self {
        speed_min_m_s: 3.0,
        speed_max_m_s: 8.0,
        a_lon_max_m_s2: 1.0,
        a_lat_max_m_s2: 1.5,
        mean_segment_s: 5.0,
    };
    /// Car defaults.
    pub const CAR: Self = Self {
        speed_min_m_s: 5.0,
        speed_max_m_s: 15.0,
        a_lon_max_m_s2: 2.0,
        a_lat_max_m_s2: 3.0,
        mean_segment_s: 6.0,
    };

    /// Checks the values; errors name `field` (the settings field holding this struct)
    /// and say which member is wrong.
    pub fn validate(&self, field: &'static str) -> Result<(), SettingsError> {
        let err = |v: f64, what: &str| Err(SettingsError::new(field, v, what.to_string()));
        let (lo, hi) = (self.speed_min_m_s, self.speed_max_m_s);
        if !(lo.is_finite() && lo >= 0.0) {
            return err(lo, "speed_min_m_s must be finite and >= 0");
        }
        if !(hi.is_finite() && hi >= lo) {
            return err(hi, "speed_max_m_s must be finite and >= speed_min_m_s");
        }
        if !(self.a_lon_max_m_s2.is_finite() && self.a_lon_max_m_s2 >= 0.0) {
            return err(self.a_lon_max_m_s2, "a_lon_max_m_s2 must be finite and >= 0");
        }
        if !(self.a_lat_max_m_s2.is_finite() && self.a_lat_max_m_s2 >= 0.0) {
            return err(self.a_lat_max_m_s2, "a_lat_max_m_s2 must be finite and >= 0");
        }
        if !(self.mean_segment_s.is_finite() && self.mean_segment_s > 0.0) {
            return err(self.mean_segment_s, "mean_segment_s must be finite and > 0");
        }
        Ok(())
    }
}

/// A "rogue" target that leaves the group: from `start_s` on, target `index` drives in
/// a straight line at constant speed, for target rejection tests.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RogueSettings {
    /// Index of the target (its slot, = its id) (no default; < count).
    pub index: usize,
    /// Time the target turns rogue, s (≥ 0).
    pub start_s: f64,
    /// Its speed from then on, m/s (≥ 0).
    pub speed_m_s: f64,
    /// Its heading from then on, from north toward east, rad.
    pub heading_rad: f64,
}

/// Settings of [`SyntheticTargets`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SyntheticSettings {
    /// Number of targets; ids are 0..count (default 5).
    pub count: usize,
    /// Kind of the targets (default [`SyntheticKind::Walk`]).
    pub kind: SyntheticKind,
    /// Diameter of the disc in which initial positions are uniform, m (default 40).
    pub spread_m: f64,
    /// Center of that disc, m (default [0, 0]).
    pub center_m: [f64; 2],
    /// Pedestrian maneuver limits (default [`KindDynamics::WALK`]).
    pub walk: KindDynamics,
    /// Cyclist maneuver limits (default [`KindDynamics::BIKE`]).
    pub bike: KindDynamics,
    /// Car maneuver limits (default [`KindDynamics::CAR`]).
    pub car: KindDynamics,
    /// Fixed integration step, s (default 0.01).
    pub internal_step_s: f64,
    /// Optional rogue target (default None).
    pub rogue: Option<RogueSettings>,
    /// Optional soft roaming limit, m (default None = unbounded): a target farther than
    /// this from `center_m` and moving outward starts a segment turning toward the
    /// center at the largest lateral acceleration, which ends once it heads inward
    /// (the excursion beyond the radius is at most about two turn radii v²/a_lat).
    pub roam_radius_m: Option<f64>,
}

impl Default for SyntheticSettings {
    fn default() -> Self {
        Self {
            count: 5,
            kind: SyntheticKind::Walk,
            spread_m: 40.0,
            center_m: [0.0, 0.0],
            walk: KindDynamics::WALK,
            bike: KindDynamics::BIKE,
            car: KindDynamics::CAR,
            internal_step_s: 0.01,
            rogue: None,
            roam_radius_m: None,
        }
    }
}

impl SyntheticSettings {
    /// Checks every field.
    pub fn validate(&self) -> Result<(), SettingsError> {
        if self.count == 0 || self.count > 100_000 {
            return Err(SettingsError::new("count", self.count, "must be in [1, 100000]"));
        }
        non_negative("spread_m", self.spread_m)?;
        if !self.center_m.iter().all(|c| c.is_finite()) {
            return Err(SettingsError::new(
                "center_m",
                format!("{:?}", self.center_m),
                "must be finite",
            ));
        }
        self.walk.validate("walk")?;
        self.bike.validate("bike")?;
        self.car.validate("car")?;
        crate::error::in_range("internal_step_s", self.internal_step_s, 1e-4, 1.0)?;
        if let Some(r) = self.rogue {
            if r.index >= self.count {
                return Err(SettingsError::new("rogue", r.index, "index must be < count"));
            }
            if !(r.start_s.is_finite() && r.start_s >= 0.0) {
                return Err(SettingsError::new(
                    "rogue",
                    r.start_s,
                    "start_s must be finite and >= 0",
                ));
            }
            if !(r.speed_m_s.is_finite() && r.speed_m_s >= 0.0) {
                return Err(SettingsError::new(
                    "rogue",
                    r.speed_m_s,
                    "speed_m_s must be finite and >= 0",
                ));
            }
            if !r.heading_rad.is_finite() {
                return Err(SettingsError::new(
                    "rogue",
                    r.heading_rad,
                    "heading_rad must be finite",
                ));
            }
        }
        if let Some(r) = self.roam_radius_m {
            positive("roam_radius_m", r)?;
        }
        Ok(())
    }

    /// Maneuver limits of `kind` (walk for [`TargetKind::Other`]).
    #[must_use]
    pub fn dynamics(&self, kind: TargetKind) -> KindDynamics {
        match kind {
            TargetKind::Walk | TargetKind::Other => self.walk,
            TargetKind::Bike => self.bike,
            TargetKind::Car => self.car,
        }
    }
}

/// Kinematic state of one target at a committed step.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Kinematics {
    pos_m: [f64; 2],
    speed_m_s: f64,
    heading_rad: f64,
}

/// One target of the generator.
#[derive(Debug, Clone)]
struct Agent {
    kind: TargetKind,
    dynamics: KindDynamics,
    rng: ChaCha8Rng,
    state: Kinematics,
    a_lon_m_s2: f64,
    a_lat_m_s2: f64,
    steps_left: u64,
    /// The current segment is a forced turn back toward the roaming center.
    returning: bool,
    /// Position where the rogue maneuver starts, once reached.
    rogue_origin_m: Option<[f64; 2]>,
}

impl Agent {
    fn new(settings: &SyntheticSettings, seed: u64, index: usize) -> Self {
        let kind = settings.kind.kind_of(index);
        let dynamics = settings.dynamics(kind);
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(index as u64);
        // Uniform in the disc: radius ∝ √U.
        let r = 0.5 * settings.spread_m * rng.random::<f64>().sqrt();
        let a = std::f64::consts::TAU * rng.random::<f64>();
        let pos_m = [settings.center_m[0] + r * a.cos(), settings.center_m[1] + r * a.sin()];
        let speed_m_s = uniform(&mut rng, dynamics.speed_min_m_s, dynamics.speed_max_m_s);
        let heading_rad = std::f64::consts::TAU * rng.random::<f64>();
        let mut agent = Self {
            kind,
            dynamics,
            rng,
            state: Kinematics { pos_m, speed_m_s, heading_rad },
            a_lon_m_s2: 0.0,
            a_lat_m_s2: 0.0,
            steps_left: 0,
            returning: false,
            rogue_origin_m: None,
        };
        agent.new_segment(settings.internal_step_s, None);
        agent
    }

    /// Draws a new maneuver segment; `turn_sign` forces the sign of a_lat (and its
    /// largest magnitude).
    fn new_segment(&mut self, h_s: f64, turn_sign: Option<f64>) {
        let d = self.dynamics;
        let u: f64 = self.rng.random();
        // Exponential duration (inverse CDF; 1 − u ∈ (0, 1]), at least one step.
        let duration_s = -d.mean_segment_s * (1.0 - u).ln();
        let steps = (duration_s / h_s).ceil().max(1.0);
        self.steps_left = steps.min(1e12) as u64;
        let goal = uniform(&mut self.rng, d.speed_min_m_s, d.speed_max_m_s);
        let t_s = self.steps_left as f64 * h_s;
        self.a_lon_m_s2 =
            ((goal - self.state.speed_m_s) / t_s).clamp(-d.a_lon_max_m_s2, d.a_lon_max_m_s2);
        let a_lat = uniform(&mut self.rng, -d.a_lat_max_m_s2, d.a_lat_max_m_s2);
        self.returning = turn_sign.is_some();
        self.a_lat_m_s2 = match turn_sign {
            Some(s) => s * d.a_lat_max_m_s2,
            None => a_lat,
        };
    }

    /// The state `tau_s` ≥ 0 after the committed one under the current maneuver.
    fn propagate(&self, tau_s: f64) -> Kinematics {
        let d = self.dynamics;
        let s = self.state;
        let v1 = (s.speed_m_s + self.a_lon_m_s2 * tau_s).clamp(d.speed_min_m_s, d.speed_max_m_s);
        let v_mid = 0.5 * (s.speed_m_s + v1);
        let psi_dot = self.a_lat_m_s2 / v_mid.max(V_FLOOR_M_S);
        let psi_mid = s.heading_rad + 0.5 * psi_dot * tau_s;
        let (sin, cos) = psi_mid.sin_cos();
        Kinematics {
            pos_m: [s.pos_m[0] + tau_s * v_mid * sin, s.pos_m[1] + tau_s * v_mid * cos],
            speed_m_s: v1,
            heading_rad: s.heading_rad + psi_dot * tau_s,
        }
    }

    /// Commits one internal step.
    fn step(&mut self, settings: &SyntheticSettings) {
        let h = settings.internal_step_s;
        if self.steps_left == 0 {
            self.new_segment(h, None);
        }
        if let Some(radius) = settings.roam_radius_m {
            let c = settings.center_m;
            let r = [self.state.pos_m[0] - c[0], self.state.pos_m[1] - c[1]];
            let (sin, cos) = self.state.heading_rad.sin_cos();
            let outward = r[0] * sin + r[1] * cos > 0.0;
            if outward && r[0].hypot(r[1]) > radius {
                // ψ grows clockwise seen from above (north → east). The direction
                // d = (sin ψ, cos ψ) must turn toward −r: clockwise (ψ̇ > 0) when
                // (d × −r)_z < 0, i.e. when sin ψ · r_y − cos ψ · r_x > 0.
                let needed = if sin * r[1] - cos * r[0] >= 0.0 { 1.0 } else { -1.0 };
                if !self.returning {
                    self.new_segment(h, Some(needed));
                }
            } else if self.returning && !outward {
                // Heading back in: resume random maneuvers.
                self.new_segment(h, None);
            }
        }
        self.state = self.propagate(h);
        self.state.heading_rad = self.state.heading_rad.rem_euclid(std::f64::consts::TAU);
        self.steps_left -= 1;
    }

    fn truth(&self, id: u32, k: &Kinematics) -> TargetTruth {
        let (sin, cos) = k.heading_rad.sin_cos();
        TargetTruth {
            id,
            kind: self.kind,
            pos_m: k.pos_m,
            vel_m_s: [k.speed_m_s * sin, k.speed_m_s * cos],
            valid: true,
        }
    }
}

fn uniform<R: Rng>(rng: &mut R, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * rng.random::<f64>()
}

/// Seeded synthetic targets (see the module doc). All targets are valid at all times
/// t ≥ 0; times before 0 give the initial state, non-finite times invalid entries.
#[derive(Debug, Clone)]
pub struct SyntheticTargets {
    settings: SyntheticSettings,
    seed: u64,
    ids: Vec<u32>,
    agents: Vec<Agent>,
    /// Number of committed internal steps (all non-rogue agents are at this step).
    step: u64,
}

impl SyntheticTargets {
    /// A generator for `settings` with randomness from `seed`.
    pub fn new(settings: SyntheticSettings, seed: u64) -> Result<Self, SettingsError> {
        settings.validate()?;
        let agents = (0..settings.count).map(|i| Agent::new(&settings, seed, i)).collect();
        let ids = (0..settings.count as u32).collect();
        Ok(Self { settings, seed, ids, agents, step: 0 })
    }

    /// The settings in use.
    #[must_use]
    pub fn settings(&self) -> &SyntheticSettings {
        &self.settings
    }

    /// The seed in use.
    #[must_use]
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// Splits a time into (committed steps n, remainder τ) with t = n·h + τ; times within
    /// 1e-9 relative of a step time snap to it so the split never depends on rounding
    /// of the caller's time grid.
    fn split(&self, t_s: f64) -> (u64, f64) {
        let h = self.settings.internal_step_s;
        let x = t_s.max(0.0) / h;
        let r = x.round();
        if (x - r).abs() <= 1e-9 * r.max(1.0) {
            (r as u64, 0.0)
        } else {
            let n = x.floor();
            (n as u64, (t_s - n * h).max(0.0))
        }
    }

    /// Commits steps of every non-rogue agent (and of rogues before their start) up to
    /// step `n`, restarting from the seed if `n` is behind.
    fn advance_to(&mut self, n: u64) {
        if n < self.step {
            *self = Self::new(self.settings, self.seed).expect("settings were validated");
        }
        while self.step < n {
            for agent in &mut self.agents {
                if agent.rogue_origin_m.is_none() {
                    agent.step(&self.settings);
                }
            }
            self.step += 1;
        }
    }
}

impl TargetSource for SyntheticTargets {
    fn ids(&self) -> &[u32] {
        &self.ids
    }

    fn truth_at(&mut self, t_s: f64, out: &mut Vec<TargetTruth>) {
        out.clear();
        if !t_s.is_finite() {
            out.extend(self.agents.iter().zip(&self.ids).map(|(a, &id)| TargetTruth {
                id,
                kind: a.kind,
                pos_m: [0.0; 2],
                vel_m_s: [0.0; 2],
                valid: false,
            }));
            return;
        }
        let rogue = self.settings.rogue;
        // A rogue whose start has come: bring it to its start time and freeze it.
        if let Some(r) = rogue {
            if t_s >= r.start_s && self.agents[r.index].rogue_origin_m.is_none() {
                let (n0, tau0) = self.split(r.start_s);
                if n0 < self.step {
                    // Its start lies in the past of the committed steps: restart.
                    *self = Self::new(self.settings, self.seed).expect("settings were validated");
                }
                self.advance_to(n0);
                let agent = &mut self.agents[r.index];
                agent.rogue_origin_m = Some(agent.propagate(tau0).pos_m);
            }
        }
        let (n, tau) = self.split(t_s);
        self.advance_to(n);
        for (i, (agent, &id)) in self.agents.iter().zip(&self.ids).enumerate() {
            match (rogue, agent.rogue_origin_m) {
                (Some(r), Some(origin)) if r.index == i && t_s >= r.start_s => {
                    let (sin, cos) = r.heading_rad.sin_cos();
                    let dt = t_s - r.start_s;
                    let k = Kinematics {
                        pos_m: [
                            origin[0] + r.speed_m_s * dt * sin,
                            origin[1] + r.speed_m_s * dt * cos,
                        ],
                        speed_m_s: r.speed_m_s,
                        heading_rad: r.heading_rad,
                    };
                    out.push(agent.truth(id, &k));
                }
                _ => out.push(agent.truth(id, &agent.propagate(tau))),
            }
        }
    }
}

/// The state of the generator: the committed step count and per agent its generator
/// position, kinematics, current maneuver segment and rogue origin. Kinds, dynamics,
/// ids and seeds come from the settings: restore into a generator built with the same
/// settings and seed.
impl crate::state::SaveState for SyntheticTargets {
    fn save_state(&self, w: &mut crate::state::StateWriter) {
        w.u64(self.step);
        w.len(self.agents.len());
        for a in &self.agents {
            w.rng(&a.rng);
            let s = &a.state;
            w.f64s(&[
                s.pos_m[0],
                s.pos_m[1],
                s.speed_m_s,
                s.heading_rad,
                a.a_lon_m_s2,
                a.a_lat_m_s2,
            ]);
            w.u64(a.steps_left);
            w.bool(a.returning);
            w.bool(a.rogue_origin_m.is_some());
            w.f64s(&a.rogue_origin_m.unwrap_or_default());
        }
    }

    fn restore_state(
        &mut self,
        r: &mut crate::state::StateReader<'_>,
    ) -> Result<(), crate::state::StateError> {
        let step = r.u64("synthetic targets step")?;
        r.len_eq("synthetic targets agents", self.agents.len())?;
        let mut agents = self.agents.clone();
        for a in &mut agents {
            r.rng("synthetic target rng", &mut a.rng)?;
            let mut v = [0.0; 6];
            r.finite_into("synthetic target kinematics", &mut v)?;
            a.state = Kinematics { pos_m: [v[0], v[1]], speed_m_s: v[2], heading_rad: v[3] };
            (a.a_lon_m_s2, a.a_lat_m_s2) = (v[4], v[5]);
            a.steps_left = r.u64("synthetic target segment")?;
            a.returning = r.bool("synthetic target returning")?;
            let rogue = r.bool("synthetic target rogue")?;
            let mut o = [0.0; 2];
            r.finite_into("synthetic target rogue origin", &mut o)?;
            a.rogue_origin_m = rogue.then_some(o);
        }
        (self.step, self.agents) = (step, agents);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(settings: SyntheticSettings, seed: u64, times: &[f64]) -> Vec<Vec<TargetTruth>> {
        let mut g = SyntheticTargets::new(settings, seed).unwrap();
        let mut out = Vec::new();
        times
            .iter()
            .map(|&t| {
                g.truth_at(t, &mut out);
                out.clone()
            })
            .collect()
    }

    #[test]
    fn same_seed_same_truth_whatever_the_query_times() {
        // Exact equality: the truth at t depends only on (settings, seed, t).
        let s = SyntheticSettings { count: 6, kind: SyntheticKind::Mixed, ..Default::default() };
        let probes = [10.0, 20.5, 33.333, 60.0];
        // a: dense queries every 0.05 s with the probes interleaved.
        let mut g = SyntheticTargets::new(s, 7).unwrap();
        let mut out = Vec::new();
        let mut a = Vec::new();
        let mut next = 0;
        for k in 0..=1200 {
            let t = k as f64 * 0.05;
            while next < probes.len() && probes[next] <= t {
                g.truth_at(probes[next], &mut out);
                a.push(out.clone());
                next += 1;
            }
            g.truth_at(t, &mut out);
        }
        // b: only the probes; c: the probes backwards (restarts from the seed).
        let b = run(s, 7, &probes);
        let mut rev = probes;
        rev.reverse();
        let mut c = run(s, 7, &rev);
        c.reverse();
        assert_eq!(a, b);
        assert_eq!(a, c);
        assert_eq!(g.ids(), &[0, 1, 2, 3, 4, 5]);
        let kinds: Vec<TargetKind> = a[0].iter().map(|t| t.kind).collect();
        use TargetKind::{Bike, Car, Walk};
        assert_eq!(kinds, [Walk, Bike, Car, Walk, Bike, Car]);
        // Another seed gives other trajectories.
        let d = run(s, 8, &probes);
        assert!(a[0].iter().zip(&d[0]).all(|(x, y)| x.pos_m != y.pos_m));
    }

    #[test]
    fn initial_positions_lie_in_the_disc() {
        let s = SyntheticSettings { count: 200, center_m: [50.0, -20.0], ..Default::default() };
        let t0 = &run(s, 1, &[0.0])[0];
        let mut max_r: f64 = 0.0;
        for t in t0 {
            assert!(t.valid);
            max_r = max_r.max((t.pos_m[0] - 50.0).hypot(t.pos_m[1] + 20.0));
        }
        // Inside the 40 m disc, and 200 uniform points reach its outer part.
        assert!(max_r <= 20.0 && max_r > 18.0, "max radius {max_r}");
    }

    #[test]
    fn speeds_and_accelerations_stay_within_each_kinds_limits() {
        for (kind, d) in [
            (SyntheticKind::Walk, KindDynamics::WALK),
            (SyntheticKind::Bike, KindDynamics::BIKE),
            (SyntheticKind::Car, KindDynamics::CAR),
        ] {
            let s = SyntheticSettings { count: 8, kind, ..Default::default() };
            let h = s.internal_step_s;
            let mut g = SyntheticTargets::new(s, 42).unwrap();
            let (mut prev, mut out) = (Vec::new(), Vec::new());
            g.truth_at(0.0, &mut prev);
            let (mut v_lo, mut v_hi, mut lon_max, mut lat_max) = (f64::MAX, 0.0f64, 0.0f64, 0.0f64);
            for n in 1..=20_000 {
                g.truth_at(n as f64 * h, &mut out);
                for (a, b) in prev.iter().zip(&out) {
                    let speed = b.vel_m_s[0].hypot(b.vel_m_s[1]);
                    // Speed range, tolerance 1e-12 m/s.
                    assert!(speed >= d.speed_min_m_s - 1e-12 && speed <= d.speed_max_m_s + 1e-12);
                    v_lo = v_lo.min(speed);
                    v_hi = v_hi.max(speed);
                    // Finite-difference acceleration split along / across the bisector
                    // of the two headings: per step the along part is (v1 − v0) cos(Δψ/2)
                    // ≤ a_lon h and the across part (v0 + v1) sin(Δψ/2) ≤ a_lat h (the
                    // midpoint rule turns by Δψ = a_lat h / v̄). Relative slack 1e-9.
                    let dv = [b.vel_m_s[0] - a.vel_m_s[0], b.vel_m_s[1] - a.vel_m_s[1]];
                    let sa = a.vel_m_s[0].hypot(a.vel_m_s[1]);
                    let m = [
                        a.vel_m_s[0] / sa + b.vel_m_s[0] / speed,
                        a.vel_m_s[1] / sa + b.vel_m_s[1] / speed,
                    ];
                    let mn = m[0].hypot(m[1]);
                    let lon = (dv[0] * m[0] + dv[1] * m[1]) / mn / h;
                    let lat = (dv[0] * m[1] - dv[1] * m[0]) / mn / h;
                    assert!(
                        lon.abs() <= d.a_lon_max_m_s2 * (1.0 + 1e-9) + 1e-9,
                        "{kind:?} a_lon {lon}"
                    );
                    assert!(
                        lat.abs() <= d.a_lat_max_m_s2 * (1.0 + 1e-9) + 1e-9,
                        "{kind:?} a_lat {lat}"
                    );
                    lon_max = lon_max.max(lon.abs());
                    lat_max = lat_max.max(lat.abs());
                    // Position consistent with velocity: |Δp − h v̄| tiny (1e-6 m).
                    let dp = [b.pos_m[0] - a.pos_m[0], b.pos_m[1] - a.pos_m[1]];
                    let vm =
                        [0.5 * (a.vel_m_s[0] + b.vel_m_s[0]), 0.5 * (a.vel_m_s[1] + b.vel_m_s[1])];
                    assert!((dp[0] - h * vm[0]).hypot(dp[1] - h * vm[1]) < 1e-6);
                }
                std::mem::swap(&mut prev, &mut out);
            }
            // The maneuvers are exercised: most of the speed range and of the lateral
            // acceleration bound are used over 200 s × 8 targets.
            let range = d.speed_max_m_s - d.speed_min_m_s;
            assert!(v_hi - v_lo > 0.7 * range, "{kind:?} speeds {v_lo}..{v_hi}");
            assert!(lat_max > 0.8 * d.a_lat_max_m_s2, "{kind:?} a_lat max {lat_max}");
            assert!(lon_max > 0.1 * d.a_lon_max_m_s2, "{kind:?} a_lon max {lon_max}");
        }
    }

    #[test]
    fn one_segment_matches_the_closed_form_of_section_3() {
        // Constant a_lon = 0.2, a_lat = 0.3 from v0 = 1, ψ0 = 0.4 over 5 s:
        // ψ(t) = ψ0 + (a_lat/a_lon) ln(v(t)/v0), v = v0 + a_lon t, and the position is the
        // integral of v (sin ψ, cos ψ), here by composite Simpson with 20 000 intervals
        // (error ≪ 1e-9 m). The midpoint scheme at h = 0.01 s is second order: global
        // error ~ h² · T · (ψ̇², ψ̈ terms) ≈ 1e-5 m; tolerance 1e-4 m.
        let d = KindDynamics { speed_min_m_s: 0.0, speed_max_m_s: 50.0, ..KindDynamics::WALK };
        let s = SyntheticSettings { count: 1, walk: d, ..Default::default() };
        let mut agent = Agent::new(&s, 3, 0);
        agent.state = Kinematics { pos_m: [0.0, 0.0], speed_m_s: 1.0, heading_rad: 0.4 };
        agent.a_lon_m_s2 = 0.2;
        agent.a_lat_m_s2 = 0.3;
        agent.steps_left = 10_000;
        for _ in 0..500 {
            agent.step(&s);
        }
        let (v0, psi0, al, at) = (1.0f64, 0.4f64, 0.2f64, 0.3f64);
        let vel = |t: f64| {
            let v = v0 + al * t;
            let psi = psi0 + at / al * (v / v0).ln();
            [v * psi.sin(), v * psi.cos()]
        };
        let n = 20_000;
        let hh = 5.0 / n as f64;
        let mut p = [0.0; 2];
        for i in 0..=n {
            let w = if i == 0 || i == n {
                1.0
            } else if i % 2 == 1 {
                4.0
            } else {
                2.0
            };
            let v = vel(i as f64 * hh);
            p[0] += w * v[0] * hh / 3.0;
            p[1] += w * v[1] * hh / 3.0;
        }
        let got = agent.state.pos_m;
        assert!((got[0] - p[0]).hypot(got[1] - p[1]) < 1e-4, "{got:?} vs {p:?}");
        // Speed is exact (linear): 1 + 0.2 · 5 = 2 to 1e-12; heading exact to 1e-9.
        assert!((agent.state.speed_m_s - 2.0).abs() < 1e-12);
        let psi_end = (psi0 + at / al * 2f64.ln()).rem_euclid(std::f64::consts::TAU);
        assert!((agent.state.heading_rad - psi_end).abs() < 1e-6);
    }

    #[test]
    fn the_rogue_drives_away_at_its_speed() {
        let base = SyntheticSettings { count: 5, ..Default::default() };
        let rogue = RogueSettings { index: 2, start_s: 10.0, speed_m_s: 6.0, heading_rad: 1.0 };
        let s = SyntheticSettings { rogue: Some(rogue), ..base };
        let times = [0.0, 5.0, 10.0, 12.5, 20.0, 30.0];
        let with = run(s, 11, &times);
        let without = run(base, 11, &times);
        // Before the start the rogue is the ordinary target, at the start it is at the
        // ordinary target's position; the others are never affected (exact equality).
        assert_eq!(with[2][2].pos_m, without[2][2].pos_m);
        for (k, &t) in times.iter().enumerate() {
            for i in 0..5 {
                if i != 2 || t < 10.0 {
                    assert_eq!(with[k][i], without[k][i], "t {t} target {i}");
                }
            }
        }
        // From the start: p(t) = p(10) + 6 (t − 10)(sin 1, cos 1), tolerance 1e-9 m.
        let p10 = with[2][2].pos_m;
        let (sin, cos) = 1f64.sin_cos();
        for k in 3..times.len() {
            let dt = times[k] - 10.0;
            let p = with[k][2].pos_m;
            assert!((p[0] - p10[0] - 6.0 * dt * sin).abs() < 1e-9);
            assert!((p[1] - p10[1] - 6.0 * dt * cos).abs() < 1e-9);
            assert_eq!(with[k][2].vel_m_s, [6.0 * sin, 6.0 * cos]);
        }
        // Its distance to the centroid of the others grows (walkers move ≤ 2 m/s).
        let dist = |k: usize| {
            let others: Vec<[f64; 2]> = [0, 1, 3, 4].iter().map(|&i| with[k][i].pos_m).collect();
            let c = [
                others.iter().map(|p| p[0]).sum::<f64>() / 4.0,
                others.iter().map(|p| p[1]).sum::<f64>() / 4.0,
            ];
            (with[k][2].pos_m[0] - c[0]).hypot(with[k][2].pos_m[1] - c[1])
        };
        assert!(dist(5) > dist(4) && dist(4) > dist(3));
        assert!(dist(5) - dist(3) > (6.0 - 2.0) * 17.5);
        // Querying past the start first, then before it, still gives the same answers.
        let back = run(s, 11, &[30.0, 5.0, 12.5]);
        assert_eq!(back[0], with[5]);
        assert_eq!(back[1], with[1]);
        assert_eq!(back[2], with[3]);
    }

    #[test]
    fn roaming_radius_keeps_targets_near_the_center() {
        // Cars (≤ 15 m/s, a_lat ≤ 3 m/s²: turn radius ≤ 75 m) with a 30 m roaming radius
        // stay within 30 + 2 · 75 + 20 = 200 m over 300 s; without it they leave.
        let base = SyntheticSettings { count: 6, kind: SyntheticKind::Car, ..Default::default() };
        let bounded = SyntheticSettings { roam_radius_m: Some(30.0), ..base };
        let times: Vec<f64> = (0..=300).map(f64::from).collect();
        let far = |s: SyntheticSettings| {
            run(s, 5, &times)
                .iter()
                .flatten()
                .map(|t| t.pos_m[0].hypot(t.pos_m[1]))
                .fold(0.0f64, f64::max)
        };
        let (b, u) = (far(bounded), far(base));
        assert!(b < 200.0, "bounded max distance {b}");
        assert!(u > 200.0, "unbounded max distance {u}");
    }

    #[test]
    fn non_finite_times_give_invalid_slots_and_validate_names_fields() {
        let mut g = SyntheticTargets::new(SyntheticSettings::default(), 0).unwrap();
        let mut out = Vec::new();
        g.truth_at(f64::NAN, &mut out);
        assert_eq!(out.len(), 5);
        assert!(out.iter().all(|t| !t.valid));
        let bad = |s: SyntheticSettings| SyntheticTargets::new(s, 0).unwrap_err().field;
        let d = SyntheticSettings::default();
        assert_eq!(bad(SyntheticSettings { count: 0, ..d }), "count");
        assert_eq!(bad(SyntheticSettings { spread_m: -1.0, ..d }), "spread_m");
        assert_eq!(bad(SyntheticSettings { internal_step_s: 0.0, ..d }), "internal_step_s");
        let w = KindDynamics { speed_max_m_s: 0.1, ..KindDynamics::WALK };
        assert_eq!(bad(SyntheticSettings { walk: w, ..d }), "walk");
        let c = KindDynamics { mean_segment_s: 0.0, ..KindDynamics::CAR };
        assert_eq!(bad(SyntheticSettings { car: c, ..d }), "car");
        let r = RogueSettings { index: 5, start_s: 0.0, speed_m_s: 1.0, heading_rad: 0.0 };
        assert_eq!(bad(SyntheticSettings { rogue: Some(r), ..d }), "rogue");
        assert_eq!(bad(SyntheticSettings { roam_radius_m: Some(0.0), ..d }), "roam_radius_m");
    }
}
