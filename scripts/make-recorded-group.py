#!/usr/bin/env python3
"""A group of targets built from one recorded GPS track (docs/trade-studies.md, "Recorded
groups"). Standard library only; deterministic (no randomness: the same inputs give the same
bytes).

Usage: scripts/make-recorded-group.py IN.csv OUT.csv --count N --duration S --radius R \
           --min-speed V [--max-gap G] [--step T] [--min-shift M] [--speed-tolerance F]

IN is a `t_s,target_id,x_m,y_m,kind` CSV holding one track (the recorded GPS walk, bike and
car tracks of ../shared/data/targets and fixtures/targets). OUT holds N members, ids 0..N-1:

1. Segments: candidate start times t0 = first sample + k * T (T = --step, default 1 s), taken
   in order; a segment [t0, t0 + S] is accepted when it lies inside the recording, no gap
   between its samples (its ends included) exceeds G (--max-gap, default 2 s: the replay marks a target absent
   in a gap longer than 2.5 median sample intervals), its mean speed (path length / S) is at
   least V (--min-speed: no standstill stretches), and it starts at least M (--min-shift,
   default S: no overlap, every member a different stretch of the recording) after the
   previously accepted one, and, with --speed-tolerance F, its net speed (|end - start| / S)
   is within a fraction F of the first accepted segment's (riders or drivers keeping
   together travel at about one speed; without it the fast and slow stretches of one
   recording scatter over hundreds of metres in a minute). The first N accepted are the members; fewer than N is an error.
   With M < S members share part of the recording, time-shifted by at least M: at any
   instant they are at different points of it.
2. Time shift: member i's samples inside its segment (plus the segment's end points,
   linearly interpolated) are shifted to start at t = 0.
3. Rotation: each segment is turned about its start point so its net displacement (end -
   start) points north (+y), so the members travel the same way, as a group does; a rotation
   keeps every speed, acceleration and turn rate of the recording.
4. Placement: member i's start is moved to the slot R (cos a_i, sin a_i), a_i = 2 pi i / N,
   on a circle of radius R (--radius) about the origin (the vehicle starts above it).

Members then spread or close as their recorded speeds and turns differ. Rows are written
sorted by time then id, with 3 decimals, like the recordings.
"""
import argparse
import csv
import math
import sys


def read_track(path):
    rows = []
    with open(path, newline="") as f:
        for line, r in enumerate(csv.DictReader(f), start=2):
            try:
                rows.append((float(r["t_s"]), float(r["x_m"]), float(r["y_m"]), r["kind"]))
            except (KeyError, ValueError) as e:
                sys.exit(f"{path}:{line}: not a t_s,target_id,x_m,y_m,kind row ({e})")
    ids = set()
    with open(path, newline="") as f:
        ids = {r["target_id"] for r in csv.DictReader(f)}
    if len(ids) != 1:
        sys.exit(f"{path}: expected one track, found target ids {sorted(ids)}")
    rows.sort(key=lambda r: r[0])
    return rows


def interp(rows, t):
    """Position at t by linear interpolation (rows sorted, t inside)."""
    lo, hi = 0, len(rows) - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if rows[mid][0] <= t:
            lo = mid
        else:
            hi = mid
    (t0, x0, y0, _), (t1, x1, y1, _) = rows[lo], rows[hi]
    u = 0.0 if t1 == t0 else (t - t0) / (t1 - t0)
    return x0 + u * (x1 - x0), y0 + u * (y1 - y0)


def segment(rows, t0, s):
    """Samples of [t0, t0 + s], end points interpolated, as (t - t0, x, y)."""
    pts = [(0.0, *interp(rows, t0))]
    pts += [(t - t0, x, y) for t, x, y, _ in rows if t0 < t < t0 + s]
    pts.append((s, *interp(rows, t0 + s)))
    return pts


def bracket_gap(rows, t):
    """Length of the interval between recorded fixes that holds t."""
    before = max((r[0] for r in rows if r[0] <= t), default=t)
    after = min((r[0] for r in rows if r[0] >= t), default=t)
    return after - before


def acceptable(rows, pts, t0, s, max_gap, min_speed):
    # No gap inside, and neither end interpolated across a gap of the recording.
    if any(b[0] - a[0] > max_gap for a, b in zip(pts, pts[1:])):
        return False
    if bracket_gap(rows, t0) > max_gap or bracket_gap(rows, t0 + s) > max_gap:
        return False
    path = sum(math.hypot(b[1] - a[1], b[2] - a[2]) for a, b in zip(pts, pts[1:]))
    return path / s >= min_speed and (pts[-1][1], pts[-1][2]) != (pts[0][1], pts[0][2])


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("input")
    p.add_argument("output")
    p.add_argument("--count", type=int, required=True)
    p.add_argument("--duration", type=float, required=True)
    p.add_argument("--radius", type=float, required=True)
    p.add_argument("--min-speed", type=float, required=True)
    p.add_argument("--max-gap", type=float, default=2.0)
    p.add_argument("--step", type=float, default=1.0)
    p.add_argument("--min-shift", type=float, default=None)
    p.add_argument("--speed-tolerance", type=float, default=None)
    a = p.parse_args()
    if not (1 <= a.count <= 16 and a.duration > 0 and a.radius >= 0 and a.step > 0):
        sys.exit("need 1 <= --count <= 16, --duration > 0, --radius >= 0, --step > 0")
    shift = a.duration if a.min_shift is None else a.min_shift
    if shift <= 0:
        sys.exit("need --min-shift > 0")
    rows = read_track(a.input)
    kind = rows[0][3]
    first, last = rows[0][0], rows[-1][0]
    members, starts = [], []
    k = 0
    while len(members) < a.count:
        t0 = first + k * a.step
        k += 1
        if t0 + a.duration > last:
            sys.exit(
                f"{a.input}: only {len(members)} of {a.count} segments of {a.duration} s "
                f"(gaps <= {a.max_gap} s, mean speed >= {a.min_speed} m/s, starts >= {shift} s apart)"
            )
        if starts and t0 < starts[-1] + shift:
            continue
        pts = segment(rows, t0, a.duration)
        net = math.hypot(pts[-1][1] - pts[0][1], pts[-1][2] - pts[0][2]) / a.duration
        if a.speed_tolerance is not None and members:
            if abs(net - net_first) > a.speed_tolerance * net_first:
                continue
        if acceptable(rows, pts, t0, a.duration, a.max_gap, a.min_speed):
            if not members:
                net_first = net
            members.append(pts)
            starts.append(t0)
    out = []
    for i, pts in enumerate(members):
        _, xs, ys = pts[0]
        dx, dy = pts[-1][1] - xs, pts[-1][2] - ys
        # Rotate by phi so (dx, dy) points north: phi = heading of north minus heading of d.
        phi = math.pi / 2 - math.atan2(dy, dx)
        c, s_ = math.cos(phi), math.sin(phi)
        ang = 2 * math.pi * i / a.count
        sx, sy = a.radius * math.cos(ang), a.radius * math.sin(ang)
        for t, x, y in pts:
            u, v = x - xs, y - ys
            out.append((t, i, sx + c * u - s_ * v, sy + s_ * u + c * v))
    out.sort(key=lambda r: (r[0], r[1]))
    with open(a.output, "w", newline="") as f:
        f.write("t_s,target_id,x_m,y_m,kind\n")
        for t, i, x, y in out:
            f.write(f"{t:.3f},{i},{x:.3f},{y:.3f},{kind}\n")
    src = ", ".join(f"{t:.0f}" for t in starts)
    print(f"{a.output}: {a.count} members of {a.duration:g} s from {a.input} (starts {src} s)")


if __name__ == "__main__":
    main()
