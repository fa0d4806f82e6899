"""The particle prediction a Python user would write with numpy, on the problem of the
criterion benchmark `predict_10_targets_25_steps/200` (models/benches/particles.rs): ten
targets, N_p particles each, K = 25 steps of 0.2 s, every particle drawn around the
target's estimate (4 normals: a_lon, a_lat, v0, psi0), moved in closed form, and the mean
and standard deviation of the particle positions at every step.

The closed form is the one of docs/tracking.md (constant longitudinal and lateral
acceleration): v(t) = v0 + a t (clamped at the stop), psi(t) = psi0 + a_lat tau(t) with
tau = ln(1 + a t / v0) / a, and, with north + i east as a complex number,

    p(t) = e^{i psi0} [v(t)^2 e^{i a_lat tau} - v0^2] / (2 a + i a_lat).

Vectorized over all targets × particles × steps at once (arrays of 10 × N_p × 25), in
float64 and in float32. Prints one JSON object: microseconds per prediction of all ten
targets (median of repeats), for both dtypes.

    .venv/bin/python scripts/bench/bench_numpy_pf.py [--particles 200] [--repeats 200]
"""

import argparse
import json
import time

import numpy as np


def targets():
    """The ten targets of models/benches/particles.rs (estimate and sigma floors)."""
    f = np.arange(10.0)
    return {
        "v0": 1.0 + 0.4 * f,
        "psi0": 0.6 * f - 3.0,
        "a_lon": 0.05 * (f - 4.5),
        "a_lat": 0.04 * (4.5 - f),
        "sigma": (0.1, 0.05, 0.3, 0.3),  # v0, psi0, a_lon, a_lat
    }


def predict(tg, n_p, k_steps, dt, rng, dtype):
    """Mean and std (east, north) per target and step: arrays (10, K, 2) each."""
    sv, spsi, slon, slat = tg["sigma"]
    shape = (tg["v0"].size, n_p, 1)
    z = rng.standard_normal((4,) + shape[:2], dtype=dtype)
    a = (tg["a_lon"][:, None] + slon * z[0]).astype(dtype, copy=False)[..., None]
    a_lat = (tg["a_lat"][:, None] + slat * z[1]).astype(dtype, copy=False)[..., None]
    v0 = np.maximum(tg["v0"][:, None] + sv * z[2], 0.0).astype(dtype, copy=False)[..., None]
    psi0 = (tg["psi0"][:, None] + spsi * z[3]).astype(dtype, copy=False)[..., None]
    t = (dt * np.arange(1, k_steps + 1, dtype=dtype))[None, None, :]
    # Stop: a decelerating target halts at t = -v0 / a and stays.
    t_stop = np.where(a < 0, -v0 / np.where(a < 0, a, -1), np.inf)
    te = np.minimum(t, t_stop)
    v = v0 + a * te
    x = a * te / np.maximum(v0, 1e-6)
    small = np.abs(a) < 1e-9
    tau = np.where(small, te / np.maximum(v0, 1e-6),
                   np.log1p(np.maximum(x, -1 + 1e-6)) / np.where(small, 1, a))
    c = 2 * a + 1j * a_lat
    straight = np.abs(c) < 1e-9
    turn = np.exp(1j * (a_lat * tau))
    p = np.exp(1j * psi0) * np.where(straight, v0 * te, (v * v * turn - v0 * v0) / np.where(straight, 1, c))
    north, east = p.real, p.imag
    mean = np.stack([east.mean(axis=1), north.mean(axis=1)], axis=-1)
    std = np.stack([east.std(axis=1, ddof=1), north.std(axis=1, ddof=1)], axis=-1)
    return mean, std


def time_us(fn, repeats):
    fn()  # warm-up
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return float(np.median(times) * 1e6), float(np.mean(times) * 1e6)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--particles", type=int, default=200)
    ap.add_argument("--steps", type=int, default=25)
    ap.add_argument("--repeats", type=int, default=200)
    a = ap.parse_args()
    tg = targets()
    out = {}
    for name, dtype in (("f64", np.float64), ("f32", np.float32)):
        tgd = {k: (v.astype(dtype) if isinstance(v, np.ndarray) else v) for k, v in tg.items()}
        rng = np.random.default_rng(1)
        med, mean = time_us(lambda: predict(tgd, a.particles, a.steps, 0.2, rng, dtype), a.repeats)
        m, s = predict(tgd, a.particles, a.steps, 0.2, np.random.default_rng(1), dtype)
        assert np.all(np.isfinite(m)) and np.all(np.isfinite(s)), "non-finite prediction"
        out[f"numpy_pf_{name}_us"] = med
        out[f"numpy_pf_{name}_mean_us"] = mean
    out["numpy_version"] = np.__version__
    print(json.dumps(out))


if __name__ == "__main__":
    main()
