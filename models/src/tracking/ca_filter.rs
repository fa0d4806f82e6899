//! The constant-acceleration Kalman filter of the accumulator (`docs/tracking.md` §5.2):
//! position, velocity and acceleration of one target on each ground axis, from noisy
//! position measurements at any times (irregular sampling; a dropout is simply a longer
//! gap between updates).
//!
//! Model, per axis (east and north independent, the same matrices for both):
//!
//! ```text
//! state x = [p, v, a],   ȧ = w (white jerk of power spectral density q, m²/s⁵)
//! F(Δt) = [[1, Δt, Δt²/2], [0, 1, Δt], [0, 0, 1]]
//! Q(Δt) = q [[Δt⁵/20, Δt⁴/8, Δt³/6], [Δt⁴/8, Δt³/3, Δt²/2], [Δt³/6, Δt²/2, Δt]]
//! z = p + n,   n ~ N(0, r²)      (r = the measurement noise σ, m)
//! ```
//!
//! Predict x ← F x, P ← F P Fᵀ + Q; update with the innovation ν = z − x₀ and
//! S = P₀₀ + r²: K = P[·, 0] / S, x ← x + K ν, P ← P − K P[0, ·] (symmetrized).
//! The covariance depends only on the sample times, never on the measured values, so
//! one P serves both axes. The first measurement initializes x = [z, 0, 0],
//! P = diag(r², σ_v,init², σ_a,init²).
//!
//! State: plain fields (the time of the last update, two 3-vectors, one symmetric
//! 3×3 matrix, an update count), so it copies and serializes as it is.

/// A 3×3 matrix, row-major.
pub type Mat3 = [[f64; 3]; 3];

/// The filter's state (everything it remembers).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CaFilter {
    /// Time of the last update, s.
    pub t_s: f64,
    /// [p, v, a] along east (m, m/s, m/s²).
    pub east: [f64; 3],
    /// [p, v, a] along north.
    pub north: [f64; 3],
    /// Covariance of either axis' state (the same for both).
    pub p: Mat3,
    /// Number of measurements taken in.
    pub updates: u32,
}

/// F(Δt).
#[must_use]
pub fn transition(dt: f64) -> Mat3 {
    [[1.0, dt, 0.5 * dt * dt], [0.0, 1.0, dt], [0.0, 0.0, 1.0]]
}

/// Q(Δt) for jerk power spectral density `q`.
#[must_use]
pub fn process_noise(q: f64, dt: f64) -> Mat3 {
    let (d2, d3) = (dt * dt, dt * dt * dt);
    let (d4, d5) = (d3 * dt, d3 * d2);
    [
        [q * d5 / 20.0, q * d4 / 8.0, q * d3 / 6.0],
        [q * d4 / 8.0, q * d3 / 3.0, q * d2 / 2.0],
        [q * d3 / 6.0, q * d2 / 2.0, q * dt],
    ]
}

fn mul_vec(f: &Mat3, x: &[f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| f[i][0] * x[0] + f[i][1] * x[1] + f[i][2] * x[2])
}

/// F P Fᵀ + Q.
fn propagate(p: &Mat3, f: &Mat3, q: &Mat3) -> Mat3 {
    let fp: Mat3 =
        std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| f[i][k] * p[k][j]).sum()));
    std::array::from_fn(|i| {
        std::array::from_fn(|j| (0..3).map(|k| fp[i][k] * f[j][k]).sum::<f64>() + q[i][j])
    })
}

impl CaFilter {
    /// A filter started by its first measurement `z` at `t_s`.
    #[must_use]
    pub fn start(t_s: f64, z: [f64; 2], r_m: f64, sigma_v_m_s: f64, sigma_a_m_s2: f64) -> Self {
        let mut p = [[0.0; 3]; 3];
        p[0][0] = r_m * r_m;
        p[1][1] = sigma_v_m_s * sigma_v_m_s;
        p[2][2] = sigma_a_m_s2 * sigma_a_m_s2;
        Self { t_s, east: [z[0], 0.0, 0.0], north: [z[1], 0.0, 0.0], p, updates: 1 }
    }

    /// State and covariance predicted to `t_s` (`t_s` before the last update: as at it).
    #[must_use]
    pub fn predicted(&self, q: f64, t_s: f64) -> ([f64; 3], [f64; 3], Mat3) {
        let dt = (t_s - self.t_s).max(0.0); // NaN → 0
        if dt == 0.0 {
            return (self.east, self.north, self.p);
        }
        let f = transition(dt);
        (
            mul_vec(&f, &self.east),
            mul_vec(&f, &self.north),
            propagate(&self.p, &f, &process_noise(q, dt)),
        )
    }

    /// Takes in the measurement `z` at `t_s` (later than the last update; the caller
    /// checks), with jerk PSD `q` and measurement noise σ `r_m` (> 0).
    pub fn update(&mut self, q: f64, r_m: f64, t_s: f64, z: [f64; 2]) {
        let (mut e, mut n, mut p) = self.predicted(q, t_s);
        let s = p[0][0] + r_m * r_m;
        if !(s.is_finite() && s > 0.0) {
            return;
        }
        let k = [p[0][0] / s, p[1][0] / s, p[2][0] / s];
        let (ne, nn) = (z[0] - e[0], z[1] - n[0]);
        for i in 0..3 {
            e[i] += k[i] * ne;
            n[i] += k[i] * nn;
        }
        let row0 = p[0];
        for i in 0..3 {
            for j in 0..3 {
                p[i][j] -= k[i] * row0[j];
            }
        }
        for i in 0..3 {
            for j in 0..i {
                let m = 0.5 * (p[i][j] + p[j][i]);
                p[i][j] = m;
                p[j][i] = m;
            }
        }
        if e.iter().chain(&n).chain(p.iter().flatten()).all(|v| v.is_finite()) {
            *self = Self { t_s, east: e, north: n, p, updates: self.updates.saturating_add(1) };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn process_noise_is_the_integral_of_the_jerk() {
        // Q(Δt) = ∫₀^Δt F(s) G q Gᵀ F(s)ᵀ ds with G = [0, 0, 1]ᵀ: check by a midpoint
        // sum of 20 000 pieces (tolerance 1e-9 relative).
        let (q, dt) = (0.7, 0.35);
        let n = 20_000;
        let mut sum = [[0.0; 3]; 3];
        for k in 0..n {
            let s = (k as f64 + 0.5) * dt / n as f64;
            let g = [0.5 * s * s, s, 1.0];
            for i in 0..3 {
                for j in 0..3 {
                    sum[i][j] += q * g[i] * g[j] * dt / n as f64;
                }
            }
        }
        let exact = process_noise(q, dt);
        for i in 0..3 {
            for j in 0..3 {
                assert!((sum[i][j] - exact[i][j]).abs() <= 1e-8 * exact[i][j].abs(), "{i}{j}");
            }
        }
    }

    #[test]
    fn transition_composes() {
        // F(a) F(b) = F(a + b) (to rounding).
        let (a, b) = (transition(0.3), transition(0.45));
        let ab: Mat3 = std::array::from_fn(|i| {
            std::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum())
        });
        let c = transition(0.75);
        for i in 0..3 {
            for j in 0..3 {
                assert!((ab[i][j] - c[i][j]).abs() <= 1e-15);
            }
        }
    }
}
