"""The servo's homography estimate and decomposition (`uavtrack_models::servo::homography`)
against OpenCV's `findHomography` and `decomposeHomographyMat` (opencv-python-headless,
pinned in tests/requirements.txt).

Run from the repository root:

    .venv/bin/python -m pytest tests/fmu/test_homography_opencv.py -s   # -s prints numbers

Cases (numpy, seeded): a random K (f 500–1000 px, aspect ±10 %, skew ±2 px, principal
point ±40 px around (320, 240)); a plane with unit normal n in the `from` camera F
(tilted up to ~45° from the optical axis) at distance d; 4–8 generic points on it; a
random motion m̄* = R m̄ + x_f (rotation angle up to 1 rad, ‖x_f‖ up to 0.8 m) with every
point in front of both cameras (Z, Z* > 0.3 m) and F* at least 0.3 m from the plane.
NEAR_PURE of the cases have a tiny translation, ‖x_f‖ / d in [1e-9, 1e-7]. Truth:
H = R + x_h nᵀ, x_h = x_f / d, G = K H K⁻¹, pixels p = K m. The Rust side
(`fmu-reference homography`, one process for all cases) gets the pixels and K.

Convention mapping. OpenCV's `decomposeHomographyMat(H, K)` forms K⁻¹ H K scaled to
middle singular value 1 and returns (R, t, n) with K⁻¹HK ∝ R + t nᵀ for points mapped
from the first view to the second (X₂ = R X₁ + t·d, n in the first view): with our
`from` as OpenCV's first view, R ↔ R, t ↔ x_h = x_f / d, n ↔ n, no change of frame.
Its solutions come in ± pairs (R, t, n), (R, −t, −n), as ours do. It does not fix the
overall sign of H (with −H its pure-rotation branch returns R = −Ĥ, det −1), so H is
first signed for positive depths, (G p_i)_z > 0, which is what ours does
(`euclidean_homography`). When ‖ĤᵀĤ − I‖∞ < 1e-3 OpenCV treats the motion as a pure
rotation and returns one solution R = Ĥ (not re-orthonormalized), t = 0, n = 0; ours
switches to that branch only at σ₁² − σ₃² < 1e-10 and otherwise still returns four
solutions with a tiny x_h and an ill-determined n. For those cases the match is
R (1e-6) and the reconstruction R + x_h nᵀ (1e-9, which is what a tiny x_h determines).

Checks, for every case:
1. G: `cv2.findHomography(src, dst, 0)` (all points, no RANSAC: OpenCV's normalized DLT
   followed by Levenberg–Marquardt on the transfer error) against ours, up to scale and
   sign. OpenCV converts the points to float32 first (findHomography gives identical
   results for float32 and float64 input), so ours gets the same float32-rounded pixels
   for this comparison. Four points: both are exact interpolants of the same data, only
   double rounding remains: relative Frobenius difference < G_TOL_4 = 1e-9 (measured
   max 1.5e-11). Five to eight points: the two minimize different costs (algebraic vs
   transfer error) on data that float32 rounding (half an ulp, up to 3e-5 px below
   1024 px) made inconsistent, so they differ at that noise level. In pixels that is
   directly bounded: the transfer difference at the points is < TRANSFER_TOL_PX = 1e-4 px
   (measured max 1.6e-5 px). As a relative Frobenius difference it is amplified by the
   conditioning of G (entries from ~1e-3 to ~1e3, clustered points): measured median
   1.4e-8, 95th percentile 6.2e-7, max 9.0e-6, so 1e-6 is not a justified bound and the
   test uses G_TOL = 1e-4. OpenCV against the exact G (float32 loss alone): transfer
   < EXACT_TRANSFER_TOL_PX = 3e-4 px, ten half-ulps (measured max 8.8e-5 px); ours from
   the exact pixels equals the exact G to 1e-9.
2. Decomposition: `cv2.decomposeHomographyMat(G, K)` on our G from exact pixels (same
   input for both decompositions). Generic cases: the four solutions of each side are
   matched one to one, ‖R − R'‖_F, ‖x_h − t'‖, ‖n − n'‖ < DEC_TOL = 1e-6 (so certainly
   "one of OpenCV's solutions matches"; measured worst 3.2e-9). Near-pure cases:
   OpenCV's single solution has ‖R' − R‖_F < DEC_TOL for every one of ours, and
   ‖R' − (R + x_h nᵀ)‖_F < 1e-9.
3. Truth among both: some solution of ours and some of OpenCV's equal the true
   (R, x_h, n) to DEC_TOL (near-pure: R to DEC_TOL, R + x_h nᵀ = H to 1e-9); our
   `select` picks the true one, and OpenCV's `filterHomographyDecompByVisibleRefpoints`
   keeps it.
4. OpenCV's own pipeline, findHomography then decomposeHomographyMat, also contains the
   truth (generic cases), to PIPELINE_TOL = 1e-3 only: its float32 input costs that
   much (measured median 2.0e-6, max 1.7e-4).
"""

import json
import subprocess
from pathlib import Path

import cv2
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
N_CASES = 200
NEAR_PURE = 20  # the last NEAR_PURE cases have ‖x_f‖ / d in [1e-9, 1e-7]
G_TOL_4 = 1e-9
G_TOL = 1e-4
TRANSFER_TOL_PX = 1e-4
EXACT_TRANSFER_TOL_PX = 3e-4
DEC_TOL = 1e-6
RECON_TOL = 1e-9
PIPELINE_TOL = 1e-3


def rotation(w):
    """exp([w]×) by Rodrigues' formula."""
    th = np.linalg.norm(w)
    if th == 0.0:
        return np.eye(3)
    k = w / th
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(th) * kx + (1 - np.cos(th)) * kx @ kx


def random_unit(rng):
    v = rng.normal(size=3)
    return v / np.linalg.norm(v)


def min_triangle_area(q):
    """Smallest area of a triangle of 2-D points q (n × 2)."""
    n = len(q)
    best = np.inf
    for i in range(n):
        for j in range(i + 1, n):
            for k in range(j + 1, n):
                a, b = q[j] - q[i], q[k] - q[i]
                best = min(best, abs(a[0] * b[1] - a[1] * b[0]) / 2)
    return best


def make_case(rng, near_pure):
    """One random case with points in front of both cameras (rejection sampling)."""
    while True:
        f = rng.uniform(500, 1000)
        k = np.array(
            [
                [f, rng.uniform(-2, 2), 320 + rng.uniform(-40, 40)],
                [0, f * rng.uniform(0.9, 1.1), 240 + rng.uniform(-40, 40)],
                [0, 0, 1],
            ]
        )
        n = np.array([0, 0, 1]) + 0.5 * rng.uniform(-1, 1, 3) * [1, 1, 0]
        n /= np.linalg.norm(n)
        center = np.array([*rng.uniform(-0.3, 0.3, 2), rng.uniform(1.0, 3.0)])
        d = n @ center
        e1 = np.cross(n, random_unit(rng))
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(n, e1)
        count = int(rng.integers(4, 9))
        ab = rng.uniform(-0.6, 0.6, (count, 2))
        pts = center + ab[:, :1] * e1 + ab[:, 1:] * e2  # on the plane: n·m̄ = d
        r = rotation(random_unit(rng) * rng.uniform(0, 1.0))
        if near_pure:
            x_f = random_unit(rng) * d * 10 ** rng.uniform(-9, -7)
        else:
            x_f = random_unit(rng) * rng.uniform(0.05, 0.8)
        pts_to = pts @ r.T + x_f
        # The plane in F*: (R n)·m̄* = d + (R n)·x_f, its distance from F*.
        d_to = d + (r @ n) @ x_f
        if pts[:, 2].min() < 0.3 or pts_to[:, 2].min() < 0.3 or d_to < 0.3:
            continue
        m, m_to = pts / pts[:, 2:], pts_to / pts_to[:, 2:]
        if np.abs(m[:, :2]).max() > 1.2 or np.abs(m_to[:, :2]).max() > 1.2:
            continue
        if min_triangle_area(ab) < 0.01:
            continue
        return {
            "K": k,
            "src": (m @ k.T)[:, :2],
            "dst": (m_to @ k.T)[:, :2],
            "R": r,
            "x_h": x_f / d,
            "n": n,
            "near_pure": near_pure,
            # An approximate normal in F* for the selection: the true R n, ~0.1 rad off.
            "prior_normal": rotation(0.1 * random_unit(rng)) @ r @ n,
        }


def rust_homography(cases):
    """`fmu-reference homography` on all cases in one process."""
    payload = [
        {
            "K": c["K"].tolist(),
            "from": c["src"].tolist(),
            "to": c["dst"].tolist(),
            "prior_normal": c["prior_normal"].tolist(),
        }
        for c in cases
    ]
    cmd = ["cargo", "run", "-q", "--locked", "-p", "uavtrack-fmu-reference", "--", "homography"]
    r = subprocess.run(
        cmd, cwd=ROOT, input=json.dumps(payload), capture_output=True, text=True, timeout=600
    )
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert len(out) == len(cases)
    return out


def rel_diff(a, b):
    """Scale- and sign-free relative difference of two homographies."""
    a, b = a / np.linalg.norm(a), b / np.linalg.norm(b)
    return min(np.linalg.norm(a - b), np.linalg.norm(a + b))


def signed_for_positive_depth(g, src):
    """±g with (g p_i)_z > 0 at every point (both signs present: a bad case)."""
    z = (np.c_[src, np.ones(len(src))] @ g.T)[:, 2]
    assert np.all(z > 0) or np.all(z < 0), z
    return g if z[0] > 0 else -g


def ours(res):
    return [
        (np.array(s["R"]), np.array(s["x_h"]), np.array(s["n"])) for s in res["decompositions"]
    ]


def opencv_decomposition(g, k):
    _, rs, ts, ns = cv2.decomposeHomographyMat(g, k)
    return [(r, t.ravel(), n.ravel()) for r, t, n in zip(rs, ts, ns)]


def sol_diff(a, b):
    """max of ‖R − R'‖_F, ‖x_h − t'‖, ‖n − n'‖."""
    return max(np.linalg.norm(x - y) for x, y in zip(a, b))


def recon(s):
    return s[0] + np.outer(s[1], s[2])


@pytest.fixture(scope="module")
def data():
    rng = np.random.default_rng(20150604)
    cases = [make_case(rng, i >= N_CASES - NEAR_PURE) for i in range(N_CASES)]
    rounded = [
        {**c, "src": c["src"].astype(np.float32).astype(np.float64),
         "dst": c["dst"].astype(np.float32).astype(np.float64)}
        for c in cases
    ]
    res = rust_homography(cases + rounded)
    return cases, rounded, res[:N_CASES], res[N_CASES:]


def test_all_cases_ok(data):
    cases, _, res, res_rounded = data
    assert all(r["status"] == "ok" for r in res + res_rounded)
    counts = np.bincount([len(c["src"]) for c in cases])
    print(f"\n{N_CASES} cases ({NEAR_PURE} near pure rotation); points per case: "
          + ", ".join(f"{n}: {c}" for n, c in enumerate(counts) if c))


def transfer_diff_px(g1, g2, src):
    """max over the points of ‖π(g1 p) − π(g2 p)‖∞, px."""
    p = np.c_[src, np.ones(len(src))]
    a, b = p @ g1.T, p @ g2.T
    return np.abs(a[:, :2] / a[:, 2:] - b[:, :2] / b[:, 2:]).max()


def test_g_matches_opencv(data):
    cases, rounded, res, res_rounded = data
    rel = {4: [], 5: []}
    transfer, rel_exact, transfer_exact = [], [], []
    for c, cr, r, rr in zip(cases, rounded, res, res_rounded):
        g_cv, _ = cv2.findHomography(cr["src"], cr["dst"], 0)
        assert g_cv is not None
        g = np.array(rr["G"])
        # Same float32-rounded points for both sides.
        rel[4 if len(c["src"]) == 4 else 5].append(rel_diff(g, g_cv))
        transfer.append(transfer_diff_px(g, g_cv, cr["src"]))
        # Ours from exact pixels is the truth to 1e-9; OpenCV's loses to float32.
        g_true = c["K"] @ (c["R"] + np.outer(c["x_h"], c["n"])) @ np.linalg.inv(c["K"])
        assert rel_diff(np.array(r["G"]), g_true) < 1e-9
        rel_exact.append(rel_diff(g_cv, g_true))
        transfer_exact.append(transfer_diff_px(g_cv, g_true, c["src"]))

    def q(v):
        return f"median {np.median(v):.1e}, 95 % {np.quantile(v, 0.95):.1e}, max {max(v):.1e}"

    print(f"\nG, ours vs OpenCV on the same float32 pixels, relative: 4 points {q(rel[4])}; "
          f"5–8 points {q(rel[5])}; transfer difference at the points {q(transfer)} px")
    print(f"OpenCV vs exact G: relative {q(rel_exact)}; transfer {q(transfer_exact)} px")
    assert max(rel[4]) < G_TOL_4
    assert max(rel[5]) < G_TOL
    assert max(transfer) < TRANSFER_TOL_PX and max(transfer_exact) < EXACT_TRANSFER_TOL_PX


def test_decomposition_matches_opencv(data):
    cases, _, res, _ = data
    worst_generic = worst_pure_r = worst_pure_recon = worst_truth = 0.0
    for c, r in zip(cases, res):
        mine = ours(r)
        g = signed_for_positive_depth(np.array(r["G"]), c["src"])
        cv = opencv_decomposition(g, c["K"])
        truth = (c["R"], c["x_h"], c["n"])
        if not c["near_pure"]:
            assert len(mine) == 4 and len(cv) == 4, (len(mine), len(cv))
            # One-to-one: each of ours has exactly one OpenCV solution within DEC_TOL.
            d = np.array([[sol_diff(a, b) for b in cv] for a in mine])
            assert sorted(np.argmin(d, axis=1)) == [0, 1, 2, 3], d
            worst_generic = max(worst_generic, d.min(axis=1).max())
            assert d.min(axis=1).max() < DEC_TOL, d
            t_mine = min(sol_diff(a, truth) for a in mine)
            t_cv = min(sol_diff(b, truth) for b in cv)
            worst_truth = max(worst_truth, t_mine, t_cv)
            assert t_mine < DEC_TOL and t_cv < DEC_TOL, (t_mine, t_cv)
            sel = mine[r["selected"]]
            assert sol_diff(sel, truth) < DEC_TOL
            # OpenCV's visibility filter (normalized coordinates) keeps the true solution.
            kinv = np.linalg.inv(c["K"])
            def rectified(px):
                m = np.c_[px, np.ones(len(px))] @ kinv.T
                return m[:, None, :2].astype(np.float32)

            before, after = rectified(c["src"]), rectified(c["dst"])
            keep = cv2.filterHomographyDecompByVisibleRefpoints(
                [s[0] for s in cv], [s[2].reshape(3, 1) for s in cv], before, after
            )
            kept = [cv[i] for i in np.asarray(keep).ravel()]
            assert min(sol_diff(b, truth) for b in kept) < DEC_TOL
        else:
            # OpenCV's pure-rotation branch: one solution, R' = Ĥ, t' = n' = 0.
            assert len(cv) == 1, len(cv)
            (r_cv, t_cv, n_cv) = cv[0]
            assert np.all(t_cv == 0) and np.all(n_cv == 0)
            e_r = max(np.linalg.norm(a[0] - r_cv) for a in mine)
            e_recon = min(np.linalg.norm(recon(a) - r_cv) for a in mine)
            worst_pure_r, worst_pure_recon = max(worst_pure_r, e_r), max(worst_pure_recon, e_recon)
            assert e_r < DEC_TOL and e_recon < RECON_TOL, (e_r, e_recon)
            h_true = recon(truth)
            assert np.linalg.norm(r_cv - c["R"]) < DEC_TOL
            assert min(np.linalg.norm(a[0] - c["R"]) for a in mine) < DEC_TOL
            assert min(np.linalg.norm(recon(a) - h_true) for a in mine) < RECON_TOL
    print(f"\ndecomposition vs OpenCV: generic, worst matched solution {worst_generic:.2e}; "
          f"truth among both {worst_truth:.2e}; near pure rotation: ‖R − R'‖ "
          f"{worst_pure_r:.2e}, ‖R + x_h nᵀ − R'‖ {worst_pure_recon:.2e}")


def test_opencv_pipeline_recovers_truth(data):
    cases, _, _, _ = data
    worst = []
    for c in cases:
        if c["near_pure"]:
            continue
        g_cv, _ = cv2.findHomography(c["src"], c["dst"], 0)
        cv = opencv_decomposition(signed_for_positive_depth(g_cv, c["src"]), c["K"])
        worst.append(min(sol_diff(b, (c["R"], c["x_h"], c["n"])) for b in cv))
    print(f"\nOpenCV findHomography + decomposeHomographyMat vs truth: median "
          f"{np.median(worst):.1e}, max {max(worst):.1e}")
    assert max(worst) < PIPELINE_TOL


def test_comparison_can_fail(data):
    """A perturbed solution (R rotated by 1e-5 rad) is not matched: the tolerance bites."""
    cases, _, res, _ = data
    c, r = cases[0], res[0]
    g = signed_for_positive_depth(np.array(r["G"]), c["src"])
    cv = opencv_decomposition(g, c["K"])
    bent = [(rotation(np.array([1e-5, 0, 0])) @ a[0], a[1], a[2]) for a in ours(r)]
    assert min(sol_diff(a, b) for a in bent for b in cv) > DEC_TOL
