//! The single-precision kernel of [`super::ParticlePrecision::F32`].
//!
//! Same draws (f64, in the order of the module doc), same start of each particle (f64,
//! then rounded once to f32), same step-to-step closed form as the f64 kernel, but the
//! carried state (speed, heading, direction, position) and the per-step coefficients
//! are f32, in blocks of 8 lanes (4 lanes per SSE2 register instead of 2), with Taylor
//! polynomials cut where f32 needs them:
//!
//! - atanh(s)/s = Σ s²ⁿ/(2n+1), n = 0…4, |s| ≤ 0.2: truncation ≤ 0.04⁵/11 < 1e-8 relative;
//! - sin δ = δ Σ (−1)ⁿ δ²ⁿ/(2n+1)!, n = 0…3, |δ| ≤ 0.5: truncation ≤ 0.5⁸/9! < 1.1e-8
//!   relative;
//! - cos δ − 1 = δ² Σ (−1)ⁿ δ²⁽ⁿ⁻¹⁾/(2n)!, n = 1…4: truncation ≤ 0.5⁸/10! < 2e-9 relative;
//!
//! all below the f32 rounding unit (6e-8). The shifted sums d = particle − nominal
//! (the nominal computed in f64 and rounded) are accumulated in f32 per lane and
//! reduced in f64. A lane outside the polynomial range takes the f64 general closed
//! form for that step (from its f32 state), as does a lane whose accelerations are
//! too small for f32 (|a_lon| + |a_lat| < 1e-6 m/s²: 1/c would lose range).
//!
//! The result differs from the f64 kernel by rounding only; the bound is stated and
//! tested in `docs/tracking.md` §6 and `tests.rs` (`f32_kernel_agrees_with_f64`).

use super::{Block, LANES, S_MAX, general_step};
use crate::tracking::target_motion::TURN_SPEED_MIN_M_S;

/// Largest |δ| (heading change per step, rad) of the f32 polynomial path (half-angle
/// polynomials, so twice the f64 kernel's range for the same truncation).
pub(super) const DELTA_MAX_F32: f64 = 1.0;

/// Below this |a_lon| + |a_lat| (m/s²) a lane takes the f64 general step.
const ACCEL_MIN_F32_M_S2: f64 = 1e-6;

/// A block of `LANES` f32 values with element-wise arithmetic.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct G(pub(super) [f32; LANES]);

impl G {
    pub(super) const ZERO: Self = Self([0.0; LANES]);
    /// Sum of the lanes, in f64.
    #[inline(always)]
    pub(super) fn sum64(self) -> f64 {
        self.0.iter().map(|&v| f64::from(v)).sum()
    }
}

macro_rules! g_binop {
    ($tr:ident, $f:ident, $op:tt) => {
        impl std::ops::$tr for G {
            type Output = G;
            #[inline(always)]
            fn $f(self, o: G) -> G {
                let mut r = self;
                for l in 0..LANES {
                    r.0[l] = self.0[l] $op o.0[l];
                }
                r
            }
        }
        impl std::ops::$tr<f32> for G {
            type Output = G;
            #[inline(always)]
            fn $f(self, o: f32) -> G {
                let mut r = self;
                for l in 0..LANES {
                    r.0[l] = self.0[l] $op o;
                }
                r
            }
        }
    };
}
g_binop!(Add, add, +);
g_binop!(Sub, sub, -);
g_binop!(Mul, mul, *);

/// Per-lane f32 sums of d = (particle displacement − nominal) at one step.
#[derive(Debug, Clone, Copy)]
pub(super) struct Sums32 {
    pub(super) x: G,
    pub(super) y: G,
    pub(super) xx: G,
    pub(super) xy: G,
    pub(super) yy: G,
}

impl Sums32 {
    pub(super) const ZERO: Self =
        Self { x: G::ZERO, y: G::ZERO, xx: G::ZERO, xy: G::ZERO, yy: G::ZERO };
}

/// The f32 state of one block.
#[derive(Debug, Clone, Copy)]
struct Block32 {
    a_lat: G,
    adt: G,
    inv_c_re: G,
    inv_c_im: G,
    general: [bool; LANES],
    /// The lane has stopped for good (v = 0, a_lon ≤ 0).
    stopped: [bool; LANES],
    v: G,
    psi: G,
    w_re: G,
    w_im: G,
    x: G,
    y: G,
}

/// Per-step coefficients (see the f64 kernel's `StepCoef`).
#[derive(Debug, Clone, Copy)]
pub(super) struct StepCoef32 {
    v1: G,
    sn: G,
    cm: G,
    delta: G,
    q_re: G,
    q_im: G,
    ok: [bool; LANES],
    /// Every lane of `ok` is true.
    all_ok: bool,
}

impl StepCoef32 {
    pub(super) const ZERO: Self = Self {
        v1: G::ZERO,
        sn: G::ZERO,
        cm: G::ZERO,
        delta: G::ZERO,
        q_re: G::ZERO,
        q_im: G::ZERO,
        ok: [false; LANES],
        all_ok: false,
    };
}

/// (sin δ, cos δ − 1), |δ| ≤ 0.5, f32 (truncations in the module doc).
#[inline(always)]
pub(super) fn sin_cosm1_poly32(d: f32) -> (f32, f32) {
    let d2 = d * d;
    let s = ((d2 * (-1.0 / 5040.0) + 1.0 / 120.0) * d2 + -1.0 / 6.0) * d2 + 1.0;
    let c = ((d2 * (1.0 / 40_320.0) + -1.0 / 720.0) * d2 + 1.0 / 24.0) * d2 + -0.5;
    (d * s, d2 * c)
}

/// (sin δ, cos δ − 1), |δ| ≤ 1, f32: the polynomials at h = δ/2, then sin δ = 2 sin h
/// cos h and cos δ − 1 = −2 sin² h.
#[inline(always)]
pub(super) fn sin_cosm1_wide32(d: f32) -> (f32, f32) {
    let (sh, cmh) = sin_cosm1_poly32(d * 0.5);
    let two_sh = sh * 2.0;
    (two_sh + two_sh * cmh, -(two_sh * sh))
}

/// atanh(s)/s for s² = `s2`, |s| ≤ 0.2, f32.
#[inline(always)]
pub(super) fn atanh_over_s32(s2: f32) -> f32 {
    (((s2 * (1.0 / 9.0) + 1.0 / 7.0) * s2 + 1.0 / 5.0) * s2 + 1.0 / 3.0) * s2 + 1.0
}

avx2_dispatch! {
    /// Propagates the f64-initialized block `b` over the K steps of `refs` (the nominal
    /// displacements, rounded to f32) and adds the shifted sums into `sums`. `weight` is 1
    /// for real lanes, 0 for padding. In the AVX2 build when the CPU has it
    /// (`super::avx2`, same bits), else in the baseline build.
    pub(super) fn propagate = propagate_body(
        b: &mut Block,
        refs: &[[f32; 2]],
        sums: &mut [Sums32],
        coefs: &mut [StepCoef32],
        weight: G,
        dt: f64,
    );
}

#[inline(always)]
fn propagate_body(
    b: &mut Block,
    refs: &[[f32; 2]],
    sums: &mut [Sums32],
    coefs: &mut [StepCoef32],
    weight: G,
    dt: f64,
) {
    let mut s = Block32 {
        a_lat: G(b.a_lat.map(|v| v as f32)),
        adt: G(b.adt.map(|v| v as f32)),
        inv_c_re: G(b.inv_c_re.map(|v| v as f32)),
        inv_c_im: G(b.inv_c_im.map(|v| v as f32)),
        general: std::array::from_fn(|l| {
            b.general[l]
                || b.a[l].abs() + b.a_lat[l].abs() < ACCEL_MIN_F32_M_S2
                || !(b.inv_c_re[l] as f32).is_finite()
                || !(b.inv_c_im[l] as f32).is_finite()
        }),
        stopped: [false; LANES],
        v: G(b.v.map(|v| v as f32)),
        psi: G(b.psi.map(|v| v as f32)),
        w_re: G(b.w_re.map(|v| v as f32)),
        w_im: G(b.w_im.map(|v| v as f32)),
        x: G::ZERO,
        y: G::ZERO,
    };
    coefs_of(&s, dt as f32, coefs);
    let (mut on_seq, mut all_on_seq) = ([true; LANES], true);
    for ((r, acc), c) in refs.iter().zip(sums.iter_mut()).zip(coefs.iter()) {
        advance(&mut s, b, c, &mut on_seq, &mut all_on_seq, dt);
        let dx = (s.x - r[0]) * weight;
        let dy = (s.y - r[1]) * weight;
        acc.x = acc.x + dx;
        acc.y = acc.y + dy;
        acc.xx = acc.xx + dx * dx;
        acc.xy = acc.xy + dx * dy;
        acc.yy = acc.yy + dy * dy;
    }
}

/// The per-step coefficients of the block for its current speeds. Written as one
/// loop over the lanes of straight-line scalar code, which the loop vectorizer turns
/// into packed f32 instructions.
#[inline(always)]
fn coefs_of(b: &Block32, dt: f32, coefs: &mut [StepCoef32]) {
    let mut v = b.v.0;
    for c in coefs {
        let mut bad = [0i32; LANES];
        for l in 0..LANES {
            let adt = b.adt.0[l];
            let v0 = v[l];
            let v1 = v0 + adt;
            let sum = v0 + v1;
            let r = 1.0 / sum;
            let s = adt * r;
            let tau = r * (2.0 * dt) * atanh_over_s32(s * s);
            let delta = b.a_lat.0[l] * tau;
            let (sn, cm) = sin_cosm1_wide32(delta);
            let v1v1 = v1 * v1;
            let m_re = adt * sum + v1v1 * cm;
            let m_im = v1v1 * sn;
            let (icr, ici) = (b.inv_c_re.0[l], b.inv_c_im.0[l]);
            c.v1.0[l] = v1;
            c.sn.0[l] = sn;
            c.cm.0[l] = cm;
            c.delta.0[l] = delta;
            c.q_re.0[l] = m_re * icr - m_im * ici;
            c.q_im.0[l] = m_re * ici + m_im * icr;
            // Lane masks as integers (0 or −1) so that the comparisons vectorize.
            let m = |ok: bool| if ok { 0 } else { -1 };
            bad[l] = m(v0.min(v1) >= TURN_SPEED_MIN_M_S as f32)
                | m(s.abs() <= S_MAX as f32)
                | m(delta.abs() <= DELTA_MAX_F32 as f32)
                | m(!b.general[l]);
            v[l] = v1;
        }
        c.all_ok = bad.iter().fold(0, |a, &x| a | x) == 0;
        c.ok = bad.map(|x| x == 0);
    }
}

/// One step of every lane (see the f64 kernel's `advance_block`); a lane off the
/// polynomial path takes the f64 general step from its f32 state (`b64` holds its
/// accelerations).
#[inline(always)]
fn advance(
    b: &mut Block32,
    b64: &mut Block,
    c: &StepCoef32,
    on_seq: &mut [bool; LANES],
    all_on_seq: &mut bool,
    dt: f64,
) {
    let (wr, wi) = (b.w_re, b.w_im);
    let ny = b.y + (wr * c.q_re - wi * c.q_im);
    let nx = b.x + (wr * c.q_im + wi * c.q_re);
    let nwr = wr + (wr * c.cm - wi * c.sn);
    let nwi = wi + (wi * c.cm + wr * c.sn);
    let npsi = b.psi + c.delta;
    if c.all_ok && *all_on_seq {
        b.x = nx;
        b.y = ny;
        b.v = c.v1;
        b.psi = npsi;
        b.w_re = nwr;
        b.w_im = nwi;
        return;
    }
    // Mixed block: the polynomial lanes by a branch-free select (vectorizes), stopped
    // lanes unchanged, the others by the general closed form.
    let mut fast = [false; LANES];
    let mut rest = false;
    for l in 0..LANES {
        fast[l] = c.ok[l] & on_seq[l];
        rest |= !fast[l] & !b.stopped[l];
    }
    for l in 0..LANES {
        let f = fast[l];
        b.x.0[l] = if f { nx.0[l] } else { b.x.0[l] };
        b.y.0[l] = if f { ny.0[l] } else { b.y.0[l] };
        b.v.0[l] = if f { c.v1.0[l] } else { b.v.0[l] };
        b.psi.0[l] = if f { npsi.0[l] } else { b.psi.0[l] };
        b.w_re.0[l] = if f { nwr.0[l] } else { b.w_re.0[l] };
        b.w_im.0[l] = if f { nwi.0[l] } else { b.w_im.0[l] };
    }
    if !rest {
        return;
    }
    for l in 0..LANES {
        if fast[l] || b.stopped[l] {
            continue;
        }
        if b.v.0[l] == 0.0 && b64.a[l] <= 0.0 {
            // Stopped: stays put for good.
            b.stopped[l] = true;
            on_seq[l] = false;
        } else {
            general_lane(b, b64, l, dt);
            // Back on the sequence when the step followed v + aΔt (no guard switched):
            // the f64 speed rounds to within a few ulp of the f32 sequence value.
            let (v, v1) = (b.v.0[l], c.v1.0[l]);
            on_seq[l] = (v - v1).abs() <= 4.0 * f32::EPSILON * v1.abs();
            if on_seq[l] {
                b.v.0[l] = v1;
            }
        }
    }
    *all_on_seq = on_seq.iter().all(|&o| o);
}

/// The f64 general closed form for lane `l`, from and back to its f32 state.
#[cold]
#[inline(never)]
fn general_lane(b: &mut Block32, b64: &mut Block, l: usize, dt: f64) {
    b64.x[l] = f64::from(b.x.0[l]);
    b64.y[l] = f64::from(b.y.0[l]);
    b64.v[l] = f64::from(b.v.0[l]);
    b64.psi[l] = f64::from(b.psi.0[l]);
    b64.w_re[l] = f64::from(b.w_re.0[l]);
    b64.w_im[l] = f64::from(b.w_im.0[l]);
    general_step(b64, l, dt);
    b.x.0[l] = b64.x[l] as f32;
    b.y.0[l] = b64.y[l] as f32;
    b.v.0[l] = b64.v[l] as f32;
    b.psi.0[l] = b64.psi[l] as f32;
    b.w_re.0[l] = b64.w_re[l] as f32;
    b.w_im.0[l] = b64.w_im[l] as f32;
}
