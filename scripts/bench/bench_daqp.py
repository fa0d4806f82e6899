"""DAQP called directly from Python on the condensed QPs of the MPC benchmark, exported by
`cargo run -p uavtrack-models --example export_qp -- QP.json` (identical H, f, A, b).

- cold: the QP of x0 from an empty working set, as a `daqp.Model` whose workspace is set
  up once (`update(f, b, sense=0)` + `solve()` per call), and `daqp.solve(...)` in one call
  (workspace set up every time, what a script calling the function writes);
- warm: the QP of the next closed-loop step x1, started from the rows active at the
  solution of x0 (`update(f1, b1, sense=active)` + `solve()`), the counterpart of the
  Rust benchmark `mpc_constrained_warm_next_step`.

Checks that DAQP's solutions agree with the Rust ones in the file (max |ΔU| printed; an
error above 1e-6 fails) and prints one JSON object: microseconds per solve (median of
repeats).

    .venv/bin/python scripts/bench/bench_daqp.py QP.json [--repeats 2000]
"""

import argparse
import json
import time
from importlib.metadata import version

import daqp
import numpy as np

AGREE = 1e-6  # max |U_daqp − U_rust| accepted (the solvers' tolerances are ~1e-9)


def load(case):
    H = np.ascontiguousarray(case["H"], dtype=np.float64)
    A = np.ascontiguousarray(case["A"], dtype=np.float64)
    return H, np.asarray(case["f"], float), A, np.asarray(case["b"], float), np.asarray(case["u"], float)


def median_us(fn, repeats):
    fn()
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return float(np.median(times) * 1e6)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("qp_json")
    ap.add_argument("--repeats", type=int, default=2000)
    a = ap.parse_args()
    doc = json.load(open(a.qp_json))
    H, f0, A, b0, u0 = load(doc["cold"])
    _, f1, _, b1, u1 = load(doc["warm"])
    m = A.shape[0]
    lower = np.full(m, -1e30)
    zeros = np.zeros(m, dtype=np.int32)

    # Cold, one call: daqp.solve sets up its workspace every time.
    x, _, flag, info = daqp.solve(H, f0, A, b0, lower, zeros)
    assert flag >= 1, f"daqp.solve exitflag {flag}"
    err_cold = float(np.max(np.abs(x - u0)))
    active = (np.abs(np.asarray(info["lam"])) > 0).astype(np.int32)

    model = daqp.Model()
    assert model.setup(H, f0, A, b0, lower, zeros)[0] >= 0

    def cold():
        model.update(f=f0, bupper=b0, sense=zeros)
        return model.solve()

    def warm():
        model.update(f=f1, bupper=b1, sense=active)
        return model.solve()

    x, _, flag, _ = cold()
    assert flag >= 1, f"cold exitflag {flag}"
    err_cold = max(err_cold, float(np.max(np.abs(x - u0))))
    x, _, flag, info = warm()
    assert flag >= 1, f"warm exitflag {flag}"
    err_warm = float(np.max(np.abs(x - u1)))
    out = {
        "daqp_cold_us": median_us(cold, a.repeats),
        "daqp_cold_oneshot_us": median_us(lambda: daqp.solve(H, f0, A, b0, lower, zeros), a.repeats),
        "daqp_warm_us": median_us(warm, a.repeats),
        "daqp_warm_iterations": int(info["iterations"]),
        "daqp_active_rows_from_x0": int(active.sum()),
        "daqp_vs_rust_max_abs_du": max(err_cold, err_warm),
        "daqp_version": version("daqp"),
    }
    if out["daqp_vs_rust_max_abs_du"] > AGREE:
        raise SystemExit(f"DAQP and uavtrack disagree: max |ΔU| = {out['daqp_vs_rust_max_abs_du']}")
    print(json.dumps(out))


if __name__ == "__main__":
    main()
