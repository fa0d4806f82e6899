"""Compares two `fmu-master --csv` snapshot tables of the same run made on two platforms.

    python3 scripts/cross/compare_csv.py REFERENCE.csv OTHER.csv [--tol-rel R] [--tol-abs A]

Prints one line: `identical` when the files are byte-identical (every value the same to the
last bit: the tables print the shortest round-trip form of each f64), otherwise the number
of differing values, the largest absolute and relative differences with the column and
time (column `time`, s) where they occur, the first time any value differs, and whether
the discrete columns (those whose reference values are all integers: flags, ids, kinds,
counts) are equal. Exit code 0 when identical, or when the discrete columns are equal and
every other value agrees within |a - b| <= A + R * max(|a|, |b|); 1 otherwise (also on a
different header or row count, or a NaN on one side only). Only the standard library: runs
with any python3.
"""

import argparse
import csv
import math
import sys


def rows(path):
    with open(path, newline="") as f:
        r = csv.reader(f)
        return next(r), list(r)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("reference")
    p.add_argument("other")
    p.add_argument("--tol-rel", type=float, default=0.0)
    p.add_argument("--tol-abs", type=float, default=0.0)
    a = p.parse_args()
    with open(a.reference, "rb") as f1, open(a.other, "rb") as f2:
        if f1.read() == f2.read():
            print("identical")
            return 0
    h1, r1 = rows(a.reference)
    h2, r2 = rows(a.other)
    if h1 != h2 or len(r1) != len(r2):
        print(f"different tables: {len(h1)} vs {len(h2)} columns, {len(r1)} vs {len(r2)} rows")
        return 1
    t_col = h1.index("time") if "time" in h1 else 0

    def integral(u):
        try:
            f = float(u)
        except ValueError:
            return False
        return math.isfinite(f) and f == int(f)

    discrete = [all(integral(row[j]) for row in r1) for j in range(len(h1))]
    n_discrete_diff = 0
    n_diff, worst_abs, worst_rel, first_t, ok = 0, (0.0, "", ""), (0.0, "", ""), None, True
    for x, y in zip(r1, r2):
        for j, (name, u, v) in enumerate(zip(h1, x, y)):
            if u == v:
                continue
            if discrete[j]:
                n_discrete_diff += 1
                ok = False
            try:
                fu, fv = float(u), float(v)
            except ValueError:
                print(f"text differs in column {name} at t = {x[t_col]}: {u!r} vs {v!r}")
                return 1
            n_diff += 1
            if first_t is None:
                first_t = x[t_col]
            if math.isnan(fu) and math.isnan(fv):
                n_diff -= 1
                continue
            if math.isnan(fu) or math.isnan(fv):
                ok = False
                continue
            d = abs(fu - fv)
            rel = d / max(abs(fu), abs(fv))
            if d > worst_abs[0]:
                worst_abs = (d, name, x[t_col])
            if rel > worst_rel[0]:
                worst_rel = (rel, name, x[t_col])
            if d > a.tol_abs + a.tol_rel * max(abs(fu), abs(fv)):
                ok = False
    total = len(r1) * len(h1)
    print(
        f"{n_diff} of {total} values differ (first at t = {first_t} s); "
        f"max |diff| {worst_abs[0]:.3g} ({worst_abs[1]} at t = {worst_abs[2]} s), "
        f"max relative {worst_rel[0]:.3g} ({worst_rel[1]} at t = {worst_rel[2]} s); "
        f"{sum(discrete)} discrete columns: {n_discrete_diff} values differ"
        + ("" if ok else f"; OUTSIDE the tolerance abs {a.tol_abs:g} + rel {a.tol_rel:g}")
    )
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
