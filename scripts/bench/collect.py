"""Writes target/bench/bench.json for scripts/bench.sh: the criterion estimates of the
benchmarks named below (target/criterion/<id>/new/estimates.json, mean in ns → µs), the
timings measured by the script, the Python baselines' JSON objects, ratios, and the machine.

The keys listed in KEYS are the contract (docs/performance.md, tests/bench): every one is
present in every mode; `mode` says whether the figures are worth reading ("smoke" is not).
"""

import argparse
import json
import os
import platform
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

# bench.json key -> criterion benchmark id (models/benches/*.rs).
CRITERION = {
    "pf_10x200_us": "predict_10_targets_25_steps/200",
    "tracker_step_10x200_us": "tracker_step/10_targets/200",
    "mpc_warm_us": "mpc_constrained_warm_next_step",
    "mpc_cold_us": "mpc_constrained_cold_json_case",
    "mpc_unconstrained_us": "mpc_unconstrained",
    # The opt-in f32 particle kernel (TrackerSettings::particle_precision = f32).
    "pf_10x200_f32_us": "predict_10_targets_25_steps_f32/200",
    "tracker_step_f32_10x200_us": "tracker_step_f32/10_targets/200",
}

KEYS = [
    *CRITERION,
    "cosim_60s_10targets_s", "fmpy_60s_10targets_s", "simulate_300s_10targets_rtf",
    "analyze_mb_per_s", "numpy_pf_f64_us", "numpy_pf_f32_us", "daqp_warm_us", "daqp_cold_us",
    "machine",
]


def criterion_us(bench_id):
    """Mean and median of one benchmark, µs."""
    crit = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target")) / "criterion"
    path = crit / bench_id / "new" / "estimates.json"
    if not path.is_file():
        raise SystemExit(f"{path}: missing (did the benchmark `{bench_id}` run?)")
    est = json.loads(path.read_text())
    return est["mean"]["point_estimate"] / 1e3, est["median"]["point_estimate"] / 1e3


def machine():
    model = "unknown"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    rustc = subprocess.run(["rustc", "-V"], capture_output=True, text=True).stdout.strip()
    return {
        "cpu": model,
        "cores": os.cpu_count(),
        "rustc": rustc,
        "python": platform.python_version(),
        "os": f"{platform.system()} {platform.release()}",
        "load_avg_1min_at_end": os.getloadavg()[0],
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mode", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--cosim-s", type=float, required=True)
    ap.add_argument("--simulate-s", type=float, required=True)
    ap.add_argument("--simulate-duration", type=float, required=True)
    ap.add_argument("--analyze-mb-s", type=float, required=True)
    ap.add_argument("--parts", nargs="*", default=[])
    a = ap.parse_args()
    r = {"mode": a.mode}
    for key, bench_id in CRITERION.items():
        mean, median = criterion_us(bench_id)
        r[key] = mean
        r[key.removesuffix("_us") + "_median_us"] = median
    for p in a.parts:
        r.update(json.loads(Path(p).read_text()))
    r["cosim_60s_10targets_s"] = a.cosim_s
    r["fmpy_60s_10targets_s"] = r.pop("fmpy_s")
    r["simulate_300s_10targets_s"] = a.simulate_s
    r["simulate_300s_10targets_rtf"] = a.simulate_duration / a.simulate_s
    r["analyze_mb_per_s"] = a.analyze_mb_s
    r["ratios"] = {
        "cosim_vs_fmpy": r["fmpy_60s_10targets_s"] / r["cosim_60s_10targets_s"],
        "pf_vs_numpy_f64": r["numpy_pf_f64_us"] / r["pf_10x200_us"],
        "pf_vs_numpy_f32": r["numpy_pf_f32_us"] / r["pf_10x200_us"],
        "pf_f32_vs_numpy_f32": r["numpy_pf_f32_us"] / r["pf_10x200_f32_us"],
        "mpc_warm_vs_daqp_warm": r["daqp_warm_us"] / r["mpc_warm_us"],
        "mpc_cold_vs_daqp_cold": r["daqp_cold_us"] / r["mpc_cold_us"],
    }
    r["machine"] = machine()
    missing = [k for k in KEYS if k not in r]
    if missing:
        raise SystemExit(f"bench.json would lack {missing}")
    Path(a.out).write_text(json.dumps(r, indent=2) + "\n")
    print(f"== {a.out}")
    print(json.dumps(r, indent=2))


if __name__ == "__main__":
    main()
