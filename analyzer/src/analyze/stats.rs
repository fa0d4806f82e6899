//! Streaming statistics in bounded memory: quantiles, a least-squares line, decimated series.

/// Values kept exactly before [`Quantiles`] switches to a histogram.
pub const QUANTILE_EXACT_LIMIT: usize = 1 << 18;
/// Bins of the histogram [`Quantiles`] switches to.
pub const QUANTILE_BINS: usize = 1 << 16;

/// Quantiles of a stream: exact up to [`QUANTILE_EXACT_LIMIT`] values, then a histogram of
/// [`QUANTILE_BINS`] bins over twice the range seen so far, whose range doubles (merging
/// bins) whenever a value falls outside it; min and max stay exact. Non-finite values are
/// ignored.
#[derive(Debug, Clone, Default)]
pub struct Quantiles {
    exact: Vec<f64>,
    hist: Option<Hist>,
    n: u64,
    sum: f64,
    min: f64,
    max: f64,
}

#[derive(Debug, Clone)]
struct Hist {
    lo: f64,
    width: f64,
    counts: Vec<u64>,
}

impl Hist {
    fn hi(&self) -> f64 {
        self.lo + self.width * self.counts.len() as f64
    }

    /// Doubles the range upward (`up`) or downward, merging neighbouring bins.
    fn grow(&mut self, up: bool) {
        let n = self.counts.len();
        let merged: Vec<u64> =
            (0..n / 2).map(|i| self.counts[2 * i] + self.counts[2 * i + 1]).collect();
        self.counts.iter_mut().for_each(|c| *c = 0);
        let off = if up { 0 } else { n / 2 };
        self.counts[off..off + n / 2].copy_from_slice(&merged);
        if !up {
            self.lo -= self.width * n as f64;
        }
        self.width *= 2.0;
    }

    fn add(&mut self, v: f64) {
        // A value outside the range doubles it (at most ~2100 times for finite values).
        while v >= self.hi() && self.hi().is_finite() {
            self.grow(true);
        }
        while v < self.lo && self.lo.is_finite() {
            self.grow(false);
        }
        let i = ((v - self.lo) / self.width).floor();
        let i =
            if i.is_finite() { i.clamp(0.0, (self.counts.len() - 1) as f64) as usize } else { 0 };
        self.counts[i] += 1;
    }
}

impl Quantiles {
    /// Adds a value.
    pub fn push(&mut self, v: f64) {
        if !v.is_finite() {
            return;
        }
        if self.n == 0 {
            self.min = v;
            self.max = v;
        }
        self.n += 1;
        self.sum += v;
        self.min = self.min.min(v);
        self.max = self.max.max(v);
        if let Some(h) = &mut self.hist {
            h.add(v);
            return;
        }
        self.exact.push(v);
        if self.exact.len() >= QUANTILE_EXACT_LIMIT {
            let span = (self.max - self.min).max(1e-9);
            let lo = self.min - span / 2.0;
            let mut h = Hist {
                lo,
                width: 2.0 * span / QUANTILE_BINS as f64,
                counts: vec![0; QUANTILE_BINS],
            };
            for &x in &self.exact {
                h.add(x);
            }
            self.exact = Vec::new();
            self.hist = Some(h);
        }
    }

    /// Number of values.
    #[must_use]
    pub fn count(&self) -> u64 {
        self.n
    }

    /// Mean (`None` when empty).
    #[must_use]
    pub fn mean(&self) -> Option<f64> {
        (self.n > 0).then(|| self.sum / self.n as f64)
    }

    /// Minimum.
    #[must_use]
    pub fn min(&self) -> Option<f64> {
        (self.n > 0).then_some(self.min)
    }

    /// Maximum.
    #[must_use]
    pub fn max(&self) -> Option<f64> {
        (self.n > 0).then_some(self.max)
    }

    /// Quantile q ∈ [0, 1] (linear interpolation between order statistics while exact).
    #[must_use]
    pub fn quantile(&self, q: f64) -> Option<f64> {
        if self.n == 0 {
            return None;
        }
        let q = q.clamp(0.0, 1.0);
        if let Some(h) = &self.hist {
            let target = q * (self.n as f64 - 1.0);
            let mut seen = 0u64;
            for (i, c) in h.counts.iter().enumerate() {
                seen += c;
                if seen as f64 > target {
                    let v = h.lo + (i as f64 + 0.5) * h.width;
                    return Some(v.clamp(self.min, self.max));
                }
            }
            return Some(self.max);
        }
        let mut v = self.exact.clone();
        v.sort_by(f64::total_cmp);
        let pos = q * (v.len() - 1) as f64;
        let (i, f) = (pos.floor() as usize, pos - pos.floor());
        let a = v[i];
        let b = v[(i + 1).min(v.len() - 1)];
        Some(a + f * (b - a))
    }
}

/// Least-squares line y = a + b·t, accumulated with centered (Welford) updates.
#[derive(Debug, Clone, Copy, Default)]
pub struct LineFit {
    n: u64,
    mean_t: f64,
    mean_y: f64,
    stt: f64,
    syy: f64,
    sty: f64,
    /// First and last t.
    pub span: Option<(f64, f64)>,
}

impl LineFit {
    /// Adds a point.
    pub fn push(&mut self, t: f64, y: f64) {
        self.n += 1;
        let n = self.n as f64;
        let dt = t - self.mean_t;
        let dy = y - self.mean_y;
        self.mean_t += dt / n;
        self.mean_y += dy / n;
        self.stt += dt * (t - self.mean_t);
        self.syy += dy * (y - self.mean_y);
        self.sty += dt * (y - self.mean_y);
        self.span = Some(self.span.map_or((t, t), |(a, _)| (a, t)));
    }

    /// Points.
    #[must_use]
    pub fn count(&self) -> u64 {
        self.n
    }

    /// Slope, intercept and R² (`None` with fewer than 3 points or no spread in t).
    #[must_use]
    pub fn fit(&self) -> Option<(f64, f64, f64)> {
        if self.n < 3 || self.stt <= 0.0 {
            return None;
        }
        let b = self.sty / self.stt;
        let a = self.mean_y - b * self.mean_t;
        let r2 = if self.syy > 0.0 {
            (self.sty * self.sty / (self.stt * self.syy)).min(1.0)
        } else {
            1.0
        };
        Some((b, a, r2))
    }
}

/// A series decimated to at most `2·cap` points: every point is kept until the buffer is
/// full, then every second point is dropped and the stride doubles.
#[derive(Debug, Clone)]
pub struct Decimated<T> {
    cap: usize,
    stride: u64,
    seen: u64,
    /// The kept points.
    pub points: Vec<T>,
}

impl<T> Decimated<T> {
    /// Empty, keeping about `cap`..`2·cap` points.
    #[must_use]
    pub fn new(cap: usize) -> Self {
        Self { cap: cap.max(1), stride: 1, seen: 0, points: Vec::new() }
    }

    /// Offers a point.
    pub fn push(&mut self, p: T) {
        if self.seen % self.stride == 0 {
            self.points.push(p);
            if self.points.len() >= 2 * self.cap {
                let mut i = 0;
                self.points.retain(|_| {
                    i += 1;
                    i % 2 == 1
                });
                self.stride *= 2;
            }
        }
        self.seen += 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_quantiles_interpolate_order_statistics() {
        let mut q = Quantiles::default();
        for v in [3.0, 1.0, 2.0, 4.0, 5.0] {
            q.push(v);
        }
        assert_eq!(q.quantile(0.5), Some(3.0));
        assert_eq!(q.quantile(0.95), Some(4.8));
        assert_eq!(q.mean(), Some(3.0));
    }

    #[test]
    fn histogram_quantiles_stay_within_a_bin() {
        let mut q = Quantiles::default();
        let n = QUANTILE_EXACT_LIMIT * 2;
        for i in 0..n {
            q.push(i as f64 / n as f64);
        }
        let p95 = q.quantile(0.95).unwrap();
        assert!((p95 - 0.95).abs() < 1e-3, "{p95}");
    }

    #[test]
    fn line_fit_recovers_an_exact_line() {
        let mut f = LineFit::default();
        for i in 0..10 {
            let t = f64::from(i) * 0.1;
            f.push(t, 2.0 - 3.0 * t);
        }
        let (b, a, r2) = f.fit().unwrap();
        assert!((b + 3.0).abs() < 1e-12 && (a - 2.0).abs() < 1e-12 && (r2 - 1.0).abs() < 1e-12);
    }

    #[test]
    fn decimation_bounds_the_points_and_keeps_the_first() {
        let mut d = Decimated::new(10);
        for i in 0..10_000 {
            d.push(i);
        }
        assert!(d.points.len() < 20);
        assert_eq!(d.points[0], 0);
    }
}
