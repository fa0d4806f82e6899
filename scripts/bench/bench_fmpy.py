"""The same co-simulation wired in Python with fmpy: the independent master of the tests
(tests/master/fmpy_master.py, fmpy's low-level FMI 3.0 API) on a resolved scenario
(`fmu-master show …`), the same FMUs, step, connections and stepping order as
`fmu-master run`, writing the same CSV. Times the run (instantiation to the last row, in
this process), then checks that its CSV equals `fmu-master`'s bit for bit (every value
of every instance at every step) when one is given.

    .venv/bin/python scripts/bench/bench_fmpy.py RESOLVED.toml --fmu-dir D --out fmpy.csv [--rust rust.csv]

Prints one JSON object: {"fmpy_s": wall seconds, "fmpy_identical": true|false|null}.
"""

import argparse
import json
import struct
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests" / "master"))
import fmpy_master  # noqa: E402


def cells(path):
    """The CSV as comparable values: the header as text, then every cell of every row as
    its float64 bits (booleans as text)."""
    with open(path) as f:
        header = f.readline()
        rows = [[x if x in ("true", "false") else struct.pack("<d", float(x))
                 for x in line.rstrip("\n").split(",")] for line in f]
    return header, rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scenario")
    ap.add_argument("--fmu-dir", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--rust", help="fmu-master's CSV of the same scenario, to compare with")
    a = ap.parse_args()
    t0 = time.perf_counter()
    fmpy_master.run(a.scenario, a.out, Path(a.fmu_dir))
    secs = time.perf_counter() - t0
    same = None
    if a.rust:
        same = cells(a.rust) == cells(a.out)
    print(json.dumps({"fmpy_s": secs, "fmpy_identical": same}))
    if same is False:
        raise SystemExit(f"{a.out} differs from {a.rust}")


if __name__ == "__main__":
    main()
