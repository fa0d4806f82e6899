"""Plots of the cost sweep of `scripts/bench.sh --sweep` (target/bench/sweep.csv): wall
time of a 60 s `uavtrack simulate` against the number of targets, of particles and the
horizon, the others at the defaults (10 targets, 200 particles, K = 25). Writes one SVG
per axis into OUT_DIR (docs/performance/ for the docs). Standard library only: the SVG is
written by hand, deterministic for the same CSV.

Usage: python3 scripts/bench/plot_sweep.py target/bench/sweep.csv docs/performance
"""

import csv
import sys
from pathlib import Path

W, H = 420, 300
LEFT, RIGHT, TOP, BOTTOM = 60, 20, 30, 50
DEFAULTS = {"targets": 10, "n_particles": 200, "horizon_steps": 25}
LABELS = {
    "targets": "targets",
    "n_particles": "particles per target",
    "horizon_steps": "horizon K (steps of 0.2 s)",
}


def nice_max(v):
    for m in (0.5, 1, 2, 2.5, 5):
        for e in (0.1, 1, 10, 100):
            if m * e >= v:
                return m * e
    return v


def svg(axis, pts):
    xs = [p[0] for p in pts]
    x0, x1 = 0, max(xs) * 1.05
    y1 = nice_max(max(p[1] for p in pts) * 1.1)
    pw, ph = W - LEFT - RIGHT, H - TOP - BOTTOM

    def px(x):
        return LEFT + (x - x0) / (x1 - x0) * pw

    def py(y):
        return TOP + ph - y / y1 * ph

    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" '
           f'font-family="sans-serif" font-size="11">',
           f'<rect width="{W}" height="{H}" fill="white"/>',
           f'<text x="{W / 2}" y="16" text-anchor="middle" font-size="12">'
           f'60 s simulated, wall time vs {LABELS[axis]}</text>',
           f'<line x1="{LEFT}" y1="{TOP + ph}" x2="{LEFT + pw}" y2="{TOP + ph}" stroke="black"/>',
           f'<line x1="{LEFT}" y1="{TOP}" x2="{LEFT}" y2="{TOP + ph}" stroke="black"/>']
    for i in range(6):
        y = y1 * i / 5
        out.append(f'<line x1="{LEFT - 4}" y1="{py(y):.1f}" x2="{LEFT + pw}" y2="{py(y):.1f}" '
                   f'stroke="#ddd"/>')
        out.append(f'<text x="{LEFT - 6}" y="{py(y) + 4:.1f}" text-anchor="end">{y:g}</text>')
    for x in xs:
        out.append(f'<text x="{px(x):.1f}" y="{TOP + ph + 16}" text-anchor="middle">{x:g}</text>')
    out.append(f'<text x="{LEFT + pw / 2}" y="{H - 12}" text-anchor="middle">{LABELS[axis]}</text>')
    out.append(f'<text x="14" y="{TOP + ph / 2}" text-anchor="middle" '
               f'transform="rotate(-90 14 {TOP + ph / 2})">wall time (s)</text>')
    path = " ".join(f"{'M' if i == 0 else 'L'}{px(x):.1f},{py(y):.1f}" for i, (x, y) in enumerate(pts))
    out.append(f'<path d="{path}" fill="none" stroke="#1f77b4" stroke-width="2"/>')
    for x, y in pts:
        out.append(f'<circle cx="{px(x):.1f}" cy="{py(y):.1f}" r="3" fill="#1f77b4"/>')
    out.append("</svg>")
    return "\n".join(out) + "\n"


def main():
    src, out_dir = Path(sys.argv[1]), Path(sys.argv[2])
    rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(src))]
    out_dir.mkdir(parents=True, exist_ok=True)
    for axis in DEFAULTS:
        others = [k for k in DEFAULTS if k != axis]
        pts = sorted({(r[axis], r["wall_s"]) for r in rows
                      if all(r[k] == DEFAULTS[k] for k in others)})
        if len(pts) < 2:
            raise SystemExit(f"{src}: fewer than two points along {axis}")
        (out_dir / f"sweep-{axis}.svg").write_text(svg(axis, pts))
        print(f"{out_dir / f'sweep-{axis}.svg'}: {len(pts)} points")


if __name__ == "__main__":
    main()
