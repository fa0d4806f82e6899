//! Constant-acceleration target motion on the ground plane (`docs/tracking.md` §4, paper
//! Eqs. 23–26), in closed form.
//!
//! A target holds a longitudinal acceleration a = a_lon and a lateral acceleration
//! a_lat. Heading ψ is measured from north toward east, so with v(t) = v₀ + a t
//!
//! ```text
//! ẋ = v sin ψ   (east),   ẏ = v cos ψ   (north),   ψ̇ = a_lat / v
//! ψ(t) = ψ₀ + (a_lat/a) ln(v/v₀)    (a ≠ 0),    ψ₀ + a_lat t / v₀   (a = 0)
//! ```
//!
//! **Closed form.** Write the direction as the complex number w = cos ψ + i sin ψ
//! (real part north, imaginary part east) and let τ(t) = ∫₀ᵗ dt'/v(t') be the
//! "heading time", so ψ − ψ₀ = a_lat τ and v²/v₀² = e^{2aτ}. With c = 2a + i a_lat,
//!
//! ```text
//! Δ(t) = ∫₀ᵗ v w dt' = (v² w − v₀² w₀) / c = w₀ · [ (v² − v₀²) e^{i a_lat τ} + v₀² (e^{i a_lat τ} − 1) ] / c
//! τ(t) = (t/v₀) · ln(1 + x)/x,   x = a t / v₀          (→ t/v₀ as a → 0)
//! ```
//!
//! The first form is the textbook one (dx, dy over D = |c|² = 4a² + a_lat²); the second
//! is what is evaluated: v² − v₀² = a t (v₀ + v) and e^{iδ} − 1 = (−2 sin²(δ/2), sin δ)
//! carry no cancellation, so the bracket is accurate to a few ulp *relative to itself*
//! and dividing by a small c loses nothing. One formula therefore covers the general
//! case, the circle (a = 0, radius v₀²/a_lat) and the straight accelerating line
//! (a_lat = 0); only |a| + |a_lat| < [`STRAIGHT_ACCEL_TINY_M_S2`] (where |c|² could
//! underflow) switches to the straight-line formula Δ = w₀ t (v₀ + v)/2. ln(1+x)/x is
//! evaluated by `ln_1p` except for |x| < 10⁻⁸, where the series 1 − x/2 + x²/3 is used.
//!
//! **Guards near zero speed** (`docs/tracking.md` §4.3), the same in the closed form and
//! in [`displacement_numeric`]:
//! - a negative v₀ is clamped to 0;
//! - speed never goes negative: a decelerating target stops at t_stop = −v₀/a and stays;
//! - below [`TURN_SPEED_MIN_M_S`] = 0.1 m/s the lateral acceleration is ignored (ψ̇ = 0),
//!   so |ψ̇| ≤ |a_lat| / 0.1 m/s everywhere. A decelerating target turns until its speed
//!   falls to 0.1 m/s, then runs straight to its stop with that heading frozen; a target
//!   accelerating from below 0.1 m/s runs straight until it reaches 0.1 m/s, then turns.
//!   The heading is thus always finite, also at and after a stop. The rule makes the
//!   motion continuous in all parameters except one measure-zero case: with a_lon = 0
//!   exactly, v₀ just below the floor runs straight forever while v₀ at the floor circles.
//!
//! The motion is split at these switching times into at most three pieces (turning,
//! straight, stopped); each piece is evaluated in closed form by [`MotionState::advance`].
//! Because the closed form composes exactly, advancing in K steps of Δt gives the same
//! positions as evaluating [`displacement`] at k Δt (to rounding).

/// Below this speed (m/s) the lateral acceleration is ignored and the heading is frozen;
/// it bounds the turn rate by |a_lat| / 0.1 m/s.
pub const TURN_SPEED_MIN_M_S: f64 = 0.1;

/// When |a_lon| + |a_lat| is below this (m/s²) the straight-line formula is used (the
/// general one divides by c = 2 a_lon + i a_lat, whose |c|² could underflow).
pub const STRAIGHT_ACCEL_TINY_M_S2: f64 = 1e-150;

/// Below this |x| = |a t / v| the series of ln(1 + x)/x is used instead of `ln_1p`.
const LNREL_SERIES_MAX: f64 = 1e-8;

/// Initial state and constant accelerations of one target (t = 0 is "now").
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MotionParams {
    /// Initial speed v₀, m/s (a negative value is treated as 0).
    pub v0_m_s: f64,
    /// Initial heading ψ₀, rad, from north toward east.
    pub psi0_rad: f64,
    /// Longitudinal acceleration a_lon (along the velocity), m/s².
    pub a_lon_m_s2: f64,
    /// Lateral acceleration a_lat, m/s²; positive turns from north toward east (right).
    pub a_lat_m_s2: f64,
}

/// Position, speed and heading of a target moving under [`MotionParams`], advanced in
/// closed form. Invariant: `dir` = (sin ψ, cos ψ) of `heading_rad` (to rounding: the
/// direction is rotated by each heading change, not recomputed).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotionState {
    /// Position, m, (east, north); [`MotionState::start`] puts it at the origin.
    pub pos_m: [f64; 2],
    /// Speed, m/s, ≥ 0.
    pub speed_m_s: f64,
    /// Heading ψ, rad, from north toward east (not wrapped).
    pub heading_rad: f64,
    /// Unit direction of motion (sin ψ, cos ψ) = (east, north).
    pub dir: [f64; 2],
}

impl MotionState {
    /// The state at t = 0: origin, speed max(v₀, 0), heading ψ₀.
    #[must_use]
    pub fn start(p: &MotionParams) -> Self {
        let (s, c) = p.psi0_rad.sin_cos();
        Self {
            pos_m: [0.0, 0.0],
            speed_m_s: clamp_speed(p.v0_m_s),
            heading_rad: p.psi0_rad,
            dir: [s, c],
        }
    }

    /// Advances the state by `h_s` seconds under the accelerations of `p` (its v₀ and ψ₀
    /// are not used). Non-positive or NaN `h_s` leaves the state unchanged.
    pub fn advance(&mut self, p: &MotionParams, h_s: f64) {
        let a = p.a_lon_m_s2;
        let a_lat = p.a_lat_m_s2;
        let mut rem = h_s;
        // At most three pieces: turning, straight, stopped (or straight, turning).
        for _ in 0..3 {
            if rem.is_nan() || rem <= 0.0 {
                return;
            }
            let v = self.speed_m_s;
            let turning = if a < 0.0 { v > TURN_SPEED_MIN_M_S } else { v >= TURN_SPEED_MIN_M_S };
            if turning {
                // Ends early only when decelerating through the turn-speed floor.
                let t_floor = if a < 0.0 { (v - TURN_SPEED_MIN_M_S) / -a } else { f64::INFINITY };
                if t_floor < rem {
                    self.turn(a, a_lat, t_floor);
                    self.speed_m_s = TURN_SPEED_MIN_M_S;
                    rem -= t_floor;
                } else {
                    self.turn(a, a_lat, rem);
                    return;
                }
            } else if a > 0.0 {
                let t_floor = (TURN_SPEED_MIN_M_S - v) / a;
                if t_floor < rem {
                    self.straight(a, t_floor);
                    self.speed_m_s = TURN_SPEED_MIN_M_S;
                    rem -= t_floor;
                } else {
                    self.straight(a, rem);
                    return;
                }
            } else if a < 0.0 {
                let t_stop = v / -a;
                if t_stop < rem {
                    self.straight(a, t_stop);
                    self.speed_m_s = 0.0;
                } else {
                    self.straight(a, rem);
                }
                return;
            } else {
                self.straight(a, rem);
                return;
            }
        }
    }

    /// Straight piece of length `h` (speed stays ≥ 0 by the caller's choice of `h`).
    fn straight(&mut self, a: f64, h: f64) {
        let v = self.speed_m_s;
        let v1 = v + a * h;
        let dist = 0.5 * h * (v + v1);
        self.pos_m[0] += self.dir[0] * dist;
        self.pos_m[1] += self.dir[1] * dist;
        self.speed_m_s = v1.max(0.0);
    }

    /// Turning piece of length `h` (speed stays ≥ [`TURN_SPEED_MIN_M_S`] throughout).
    fn turn(&mut self, a: f64, a_lat: f64, h: f64) {
        let v = self.speed_m_s;
        let v1 = v + a * h;
        if a.abs() + a_lat.abs() < STRAIGHT_ACCEL_TINY_M_S2 {
            self.straight(a, h);
            return;
        }
        let tau = h / v * lnrel(a * h / v);
        let delta = a_lat * tau;
        let (sd, cd) = delta.sin_cos();
        // cos δ − 1 without cancellation: −sin²δ/(1 + cos δ) where cos δ > 0.
        let cm1 = if cd > 0.0 { -sd * sd / (1.0 + cd) } else { cd - 1.0 };
        // m = (v1² − v²) e^{iδ} + v² (e^{iδ} − 1), complex (north, east).
        let dv2 = a * h * (v + v1);
        let vv = v * v;
        let m_re = dv2 * cd + vv * cm1;
        let m_im = dv2 * sd + vv * sd;
        // q = m / c, c = 2a + i a_lat.
        let c_re = 2.0 * a;
        let c_im = a_lat;
        let inv = 1.0 / (c_re * c_re + c_im * c_im);
        let q_re = (m_re * c_re + m_im * c_im) * inv;
        let q_im = (m_im * c_re - m_re * c_im) * inv;
        // Δ = w q, w = cos ψ + i sin ψ = (dir[1], dir[0]).
        let (w_re, w_im) = (self.dir[1], self.dir[0]);
        self.pos_m[0] += w_re * q_im + w_im * q_re;
        self.pos_m[1] += w_re * q_re - w_im * q_im;
        self.speed_m_s = v1;
        self.heading_rad += delta;
        // Rotate the direction by δ (keeps |dir| = 1 to rounding, no second sin_cos).
        let (w_re1, w_im1) = (w_re + (w_re * cm1 - w_im * sd), w_im + (w_im * cm1 + w_re * sd));
        self.dir = [w_im1, w_re1];
    }
}

/// ln(1 + x)/x, continuous through x = 0 (x > −1).
#[must_use]
fn lnrel(x: f64) -> f64 {
    if x.abs() < LNREL_SERIES_MAX { 1.0 - x * (0.5 - x / 3.0) } else { x.ln_1p() / x }
}

/// max(v, 0), keeping NaN.
fn clamp_speed(v: f64) -> f64 {
    if v < 0.0 { 0.0 } else { v }
}

/// The state at time `t_s` ≥ 0 (t ≤ 0 gives the initial state).
#[must_use]
pub fn state_at(p: &MotionParams, t_s: f64) -> MotionState {
    let mut s = MotionState::start(p);
    if t_s.is_nan() {
        s.pos_m = [f64::NAN; 2];
        s.speed_m_s = f64::NAN;
        s.heading_rad = f64::NAN;
        s.dir = [f64::NAN; 2];
    } else {
        s.advance(p, t_s);
    }
    s
}

/// Closed-form displacement (east, north), m, from t = 0 to `t_s`.
#[must_use]
pub fn displacement(p: &MotionParams, t_s: f64) -> [f64; 2] {
    state_at(p, t_s).pos_m
}

/// Velocity (east, north), m/s, at `t_s`.
#[must_use]
pub fn velocity(p: &MotionParams, t_s: f64) -> [f64; 2] {
    let s = state_at(p, t_s);
    [s.speed_m_s * s.dir[0], s.speed_m_s * s.dir[1]]
}

/// Heading ψ, rad (from north toward east, not wrapped), at `t_s`.
#[must_use]
pub fn heading(p: &MotionParams, t_s: f64) -> f64 {
    state_at(p, t_s).heading_rad
}

/// Speed, m/s, at `t_s`: max(v₀, 0) + a_lon t, clamped at 0.
#[must_use]
pub fn speed(p: &MotionParams, t_s: f64) -> f64 {
    clamp_speed(clamp_speed(p.v0_m_s) + p.a_lon_m_s2 * t_s.max(0.0))
}

/// Displacement (east, north), m, at `t_s` by classical RK4 on (x, y, v, ψ) with
/// `steps` steps in total: for tests of the closed form.
///
/// The right-hand side is ẋ = v sin ψ, ẏ = v cos ψ, v̇ = a_lon, ψ̇ = a_lat / v, with
/// the same guards as the closed form (ψ̇ = 0 below [`TURN_SPEED_MIN_M_S`], a stop at
/// zero speed). The integration is split at the switching times of those guards so
/// that each piece has a smooth right-hand side; the steps are shared among the pieces
/// in proportion to their length (at least one each).
#[must_use]
pub fn displacement_numeric(p: &MotionParams, t_s: f64, steps: usize) -> [f64; 2] {
    let a = p.a_lon_m_s2;
    let a_lat = p.a_lat_m_s2;
    let v0 = clamp_speed(p.v0_m_s);
    let t = t_s.max(0.0);
    let vm = TURN_SPEED_MIN_M_S;
    // Pieces (duration, turning?) in order; the rest of [0, t] after them is stopped.
    let mut pieces: [(f64, bool); 2] = [(0.0, false); 2];
    if a < 0.0 {
        if v0 > vm {
            let t1 = ((v0 - vm) / -a).min(t);
            pieces[0] = (t1, true);
            pieces[1] = ((vm / -a).min(t - t1), false);
        } else {
            pieces[0] = ((v0 / -a).min(t), false);
        }
    } else if v0 >= vm {
        pieces[0] = (t, true);
    } else if a > 0.0 {
        let t1 = ((vm - v0) / a).min(t);
        pieces[0] = (t1, false);
        pieces[1] = (t - t1, true);
    } else {
        pieces[0] = (t, false);
    }
    let mut y = [0.0, 0.0, v0, p.psi0_rad];
    for &(dur, turning) in &pieces {
        if dur.is_nan() || dur <= 0.0 {
            continue;
        }
        let n = ((steps as f64 * dur / t).round() as usize).max(1);
        let h = dur / n as f64;
        let f = |s: &[f64; 4]| -> [f64; 4] {
            let (sp, cp) = s[3].sin_cos();
            let psi_dot = if turning { a_lat / s[2] } else { 0.0 };
            [s[2] * sp, s[2] * cp, a, psi_dot]
        };
        for _ in 0..n {
            let k1 = f(&y);
            let k2 = f(&add(&y, &k1, 0.5 * h));
            let k3 = f(&add(&y, &k2, 0.5 * h));
            let k4 = f(&add(&y, &k3, h));
            for j in 0..4 {
                y[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
            }
        }
    }
    [y[0], y[1]]
}

fn add(y: &[f64; 4], k: &[f64; 4], h: f64) -> [f64; 4] {
    [y[0] + h * k[0], y[1] + h * k[1], y[2] + h * k[2], y[3] + h * k[3]]
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn mp(v0: f64, psi0: f64, a: f64, a_lat: f64) -> MotionParams {
        MotionParams { v0_m_s: v0, psi0_rad: psi0, a_lon_m_s2: a, a_lat_m_s2: a_lat }
    }

    fn dist(p: [f64; 2], q: [f64; 2]) -> f64 {
        (p[0] - q[0]).hypot(p[1] - q[1])
    }

    /// The textbook form (dx, dy) = [v²(2a sinψ − a_lat cosψ) − v₀²(…)]/D, valid while
    /// the speed stays above the turn floor; written independently of the module.
    fn textbook(p: &MotionParams, t: f64) -> [f64; 2] {
        let (a, l, v0, p0) = (p.a_lon_m_s2, p.a_lat_m_s2, p.v0_m_s, p.psi0_rad);
        let v = v0 + a * t;
        let psi = if a == 0.0 { p0 + l * t / v0 } else { p0 + l / a * (v / v0).ln() };
        let d = 4.0 * a * a + l * l;
        let dx = (v * v * (2.0 * a * psi.sin() - l * psi.cos())
            - v0 * v0 * (2.0 * a * p0.sin() - l * p0.cos()))
            / d;
        let dy = (v * v * (2.0 * a * psi.cos() + l * psi.sin())
            - v0 * v0 * (2.0 * a * p0.cos() + l * p0.sin()))
            / d;
        [dx, dy]
    }

    const CASES: [(f64, f64, f64, f64); 12] = [
        (1.4, 0.3, 0.3, 0.5),    // general, accelerating and turning
        (1.4, -2.0, 0.0, 0.5),   // circle, |a_lon| ≤ ε branch
        (1.4, 1.0, 1e-12, -0.7), // |a_lon| ≤ ε branch, tiny nonzero a
        (1.4, 0.3, -0.5, 0.4),   // decelerates to a stop at 2.8 s, turning until 0.1 m/s
        (3.0, 2.5, -0.2, 1.0),   // decelerating but never stops within 5 s
        (1.4, 0.3, 0.4, 0.0),    // straight, accelerating
        (1.4, 0.3, 0.0, 0.0),    // straight, constant speed
        (0.0, 0.7, 0.5, 0.8),    // starts at rest: straight until 0.1 m/s, then turns
        (0.05, 0.7, -0.5, 0.8),  // below the floor, stops at 0.1 s
        (-0.3, 0.2, 0.2, -0.3),  // negative v0 clamped to 0
        (10.0, -3.0, 2.0, -3.0), // fast car
        (0.3, 0.0, -0.05, 2.0),  // slow, strongly turning, slowing through the floor
    ];

    #[test]
    fn closed_form_matches_rk4() {
        // Tolerance 1e-8 m: RK4 with 20 000 steps over 5 s has a global error far below.
        for &(v0, psi0, a, l) in &CASES {
            let p = mp(v0, psi0, a, l);
            for &t in &[0.7, 2.8, 5.0] {
                let c = displacement(&p, t);
                let n = displacement_numeric(&p, t, 20_000);
                assert!(dist(c, n) <= 1e-8, "{p:?} t={t}: closed {c:?} rk4 {n:?}");
            }
        }
    }

    #[test]
    fn closed_form_matches_textbook_formula() {
        // Tolerance 1e-10 m (textbook form loses a few digits to cancellation, ~1e-14 here).
        for &(v0, psi0, a, l) in
            &[(1.4, 0.3, 0.3, 0.5), (1.4, -2.0, 0.0, 0.5), (3.0, 2.5, -0.2, 1.0)]
        {
            let p = mp(v0, psi0, a, l);
            for &t in &[0.5, 2.0, 5.0] {
                let c = displacement(&p, t);
                let b = textbook(&p, t);
                assert!(dist(c, b) <= 1e-10, "{p:?} t={t}: {c:?} vs {b:?}");
            }
        }
    }

    #[test]
    fn straight_and_circle_known_answers() {
        // Tolerance 1e-12 m against elementary formulas.
        let p = mp(1.4, 0.3, 0.4, 0.0);
        let s = 1.4 * 5.0 + 0.5 * 0.4 * 25.0;
        let d = displacement(&p, 5.0);
        assert!(dist(d, [s * 0.3f64.sin(), s * 0.3f64.cos()]) <= 1e-12);
        // Circle of radius R = v0²/a_lat; start heading north, turning right (east):
        // centre at (R, 0), position after angle θ is (R − R cos θ, R sin θ).
        let p = mp(2.0, 0.0, 0.0, 0.5);
        let r = 4.0 / 0.5;
        let th: f64 = 0.5 * 3.0 / 2.0;
        let d = displacement(&p, 3.0);
        assert!(dist(d, [r - r * th.cos(), r * th.sin()]) <= 1e-12, "{d:?}");
    }

    #[test]
    fn stop_is_final_and_finite() {
        // Decelerates to a stop at t = 2.8 s; afterwards the position is frozen (exactly)
        // and speed and heading are finite.
        let p = mp(1.4, 0.3, -0.5, 0.4);
        let at_stop = displacement(&p, 2.8);
        for &t in &[2.8000001, 3.0, 5.0, 100.0] {
            assert_eq!(displacement(&p, t), at_stop);
            assert_eq!(speed(&p, t), 0.0);
            assert!(heading(&p, t).is_finite());
            assert_eq!(velocity(&p, t), [0.0, 0.0]);
        }
        // Straight run after the turn floor: distance from 0.1 m/s to rest is 0.01 m.
        let before = displacement(&p, 2.6); // speed 0.1 m/s here
        assert!((dist(at_stop, before) - 0.01).abs() <= 1e-12);
    }

    #[test]
    fn negative_v0_is_zero_v0() {
        // Exact equality: the clamp happens before any arithmetic.
        let p = mp(-0.3, 0.2, 0.2, -0.3);
        let q = mp(0.0, 0.2, 0.2, -0.3);
        assert_eq!(displacement(&p, 4.0), displacement(&q, 4.0));
        assert_eq!(speed(&p, 0.0), 0.0);
    }

    #[test]
    fn continuous_across_lnrel_threshold() {
        // x = a t / v crosses 1e-8 at a = 1e-8 v / t; positions just below and above
        // must agree to 1e-13 m (their a differ by 2e-17, d position/da ~ t² = 25 m).
        let (v0, t) = (1.4, 5.0);
        let a_th = LNREL_SERIES_MAX * v0 / t;
        for &sign in &[1.0, -1.0] {
            let lo = mp(v0, 0.4, sign * a_th * (1.0 - 1e-9), 0.6);
            let hi = mp(v0, 0.4, sign * a_th * (1.0 + 1e-9), 0.6);
            assert!(dist(displacement(&lo, t), displacement(&hi, t)) <= 1e-13);
            assert!((heading(&lo, t) - heading(&hi, t)).abs() <= 1e-15);
            // and both agree with a = 0 to first order: |dΔ/da| a_th ≈ 25 · 3e-9.
            let zero = mp(v0, 0.4, 0.0, 0.6);
            assert!(dist(displacement(&lo, t), displacement(&zero, t)) <= 1e-7);
        }
    }

    #[test]
    fn continuous_across_straight_threshold() {
        // Both accelerations just below / above 1e-150: the straight-line formula and the
        // general one agree (effect of the accelerations themselves is ~1e-149 m).
        let lo = mp(1.4, 0.4, 0.4e-150, 0.4e-150);
        let hi = mp(1.4, 0.4, 0.6e-150, 0.6e-150);
        let d_lo = displacement(&lo, 5.0);
        let d_hi = displacement(&hi, 5.0);
        assert!(dist(d_lo, d_hi) <= 1e-14, "{d_lo:?} {d_hi:?}");
        assert!(dist(d_lo, [7.0 * 0.4f64.sin(), 7.0 * 0.4f64.cos()]) <= 1e-14);
        // Small but normal accelerations: general formula ≈ straight + O(a) (1e-9 here).
        let small = mp(1.4, 0.4, 1e-11, 1e-10);
        assert!(dist(displacement(&small, 5.0), d_lo) <= 1e-8);
    }

    #[test]
    fn continuous_across_turn_speed_floor() {
        // v0 just below / above 0.1 m/s: the turn starts (or ends) an instant earlier or
        // later. The derivative w.r.t. v0 is steep for small |a| (ψ̇ · distance / |a| ≈
        // 8 · 0.5 / 1e-3 = 4000 m per m/s), so Δv0 = 2e-15 and tolerance 1e-10 m.
        for &a in &[0.5, -0.01, 1e-3, -1e-3] {
            let lo = mp(TURN_SPEED_MIN_M_S - 1e-15, 0.4, a, 0.8);
            let hi = mp(TURN_SPEED_MIN_M_S + 1e-15, 0.4, a, 0.8);
            let (dl, dh) = (displacement(&lo, 5.0), displacement(&hi, 5.0));
            assert!(dist(dl, dh) <= 1e-10, "a={a}: {dl:?} {dh:?}");
        }
    }

    #[test]
    fn constant_speed_at_the_floor_is_the_one_jump() {
        // The documented discontinuity: with a_lon = 0 exactly, a target just below the
        // floor never turns (exact straight line), one at or above it circles forever.
        let below = mp(TURN_SPEED_MIN_M_S - 1e-12, 0.4, 0.0, 0.8);
        let d = displacement(&below, 5.0);
        let s = 5.0 * (TURN_SPEED_MIN_M_S - 1e-12);
        assert!(dist(d, [s * 0.4f64.sin(), s * 0.4f64.cos()]) <= 1e-15);
        let at = mp(TURN_SPEED_MIN_M_S, 0.4, 0.0, 0.8);
        assert!((heading(&at, 5.0) - (0.4 + 0.8 * 5.0 / TURN_SPEED_MIN_M_S)).abs() <= 1e-12);
    }

    #[test]
    fn stepping_composes_with_closed_form() {
        // 25 steps of 0.2 s equal the one-shot closed form at each step to 1e-12 m.
        for &(v0, psi0, a, l) in &CASES {
            let p = mp(v0, psi0, a, l);
            let mut s = MotionState::start(&p);
            for k in 1..=25 {
                s.advance(&p, 0.2);
                let d = displacement(&p, 0.2 * k as f64);
                assert!(dist(s.pos_m, d) <= 1e-12, "{p:?} k={k}");
                assert!((s.speed_m_s - speed(&p, 0.2 * k as f64)).abs() <= 1e-12);
            }
        }
    }

    #[test]
    fn velocity_is_derivative_of_displacement() {
        // Central difference with h = 1e-5 s: truncation ~h² |d³x/dt³| < 1e-8, rounding
        // ~1e-16/1e-5; tolerance 1e-7 m/s. Times avoid the guard switching instants.
        for &(v0, psi0, a, l) in &CASES {
            let p = mp(v0, psi0, a, l);
            for &t in &[0.77, 3.33] {
                let h = 1e-5;
                let (dp, dm) = (displacement(&p, t + h), displacement(&p, t - h));
                let fd = [(dp[0] - dm[0]) / (2.0 * h), (dp[1] - dm[1]) / (2.0 * h)];
                let v = velocity(&p, t);
                assert!(dist(fd, v) <= 1e-7, "{p:?} t={t}: fd {fd:?} v {v:?}");
                let sp = speed(&p, t);
                assert!((v[0].hypot(v[1]) - sp).abs() <= 1e-12);
            }
        }
    }

    #[test]
    fn heading_formula_branches() {
        // Tolerance 1e-12 rad against the two formulas of `docs/tracking.md` §4.1 (no guard).
        let p = mp(1.4, 0.3, 0.3, 0.5);
        let expect = 0.3 + 0.5 / 0.3 * ((1.4 + 0.3 * 4.0) / 1.4f64).ln();
        assert!((heading(&p, 4.0) - expect).abs() <= 1e-12);
        let p = mp(1.4, 0.3, 0.0, 0.5);
        assert!((heading(&p, 4.0) - (0.3 + 0.5 * 4.0 / 1.4)).abs() <= 1e-12);
    }

    proptest! {
        #[test]
        fn closed_form_matches_rk4_random(
            v0 in -0.5f64..15.0,
            psi0 in -3.2f64..3.2,
            a in -2.0f64..2.0,
            l in -1.5f64..1.5,
            t in 0.0f64..5.0,
        ) {
            // Tolerance 1e-8 m with 20 000 RK4 steps (turn rates up to 15 rad/s).
            let p = mp(v0, psi0, a, l);
            let c = displacement(&p, t);
            let n = displacement_numeric(&p, t, 20_000);
            prop_assert!(dist(c, n) <= 1e-8, "{:?} t={}: {:?} vs {:?}", p, t, c, n);
        }
    }
}
