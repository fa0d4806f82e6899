#!/usr/bin/env python3
"""Markdown summary of a `uavtrack sweep` table: mean (min–max) over the seeds of each
combination of the other grid keys. Standard library only.

Usage: scripts/summarize-sweep.py docs/trade-studies/fov/runs.csv [column ...]
"""
import csv
import statistics
import sys
from collections import OrderedDict

DEFAULT = [
    "tracking_all_in_view_fraction",
    "tracking_mean_retention",
    "tracking_min_retention",
    "tracking_altitude_m_mean",
    "tracking_altitude_ratio_mean",
]
SHORT = {
    "tracking_all_in_view_fraction": "all in view",
    "tracking_mean_retention": "mean retention",
    "tracking_min_retention": "min retention",
    "tracking_altitude_m_mean": "mean altitude (m)",
    "tracking_altitude_ratio_mean": "altitude / minimum",
    "tracking_eccentricity_p95": "eccentricity p95",
}


def main() -> None:
    path, cols = sys.argv[1], sys.argv[2:] or DEFAULT
    rows = list(csv.DictReader(open(path, newline="")))
    header = list(rows[0].keys())
    keys = header[header.index("scenario") + 1 : header.index("status")]
    group_keys = [k for k in keys if not (k == "seed" or k.endswith("seed"))]
    groups = OrderedDict()
    failed = 0
    for r in rows:
        if r["status"] != "ok":
            failed += 1
            continue
        groups.setdefault(tuple(r[k] for k in group_keys), []).append(r)
    print("| " + " | ".join(group_keys + [SHORT.get(c, c) for c in cols]) + " |")
    print("|" + "---|" * (len(group_keys) + len(cols)))
    for g, rs in groups.items():
        cells = list(g)
        for c in cols:
            v = [float(r[c]) for r in rs if r.get(c) not in (None, "")]
            if not v:
                cells.append("–")
            elif len(v) == 1 or max(v) == min(v):
                cells.append(f"{statistics.mean(v):.3f}")
            else:
                cells.append(f"{statistics.mean(v):.3f} ({min(v):.3f}–{max(v):.3f})")
        print("| " + " | ".join(cells) + " |")
    n = len(rows)
    seeds = len({r.get("seed") for r in rows}) if "seed" in keys else 1
    print(f"\n{n} runs ({failed} failed), {seeds} seeds per cell; mean (min–max) over seeds.")


if __name__ == "__main__":
    main()
