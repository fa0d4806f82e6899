"""The table of docs/performance.md from target/bench/bench.json (scripts/bench.sh):
uavtrack's figure, the Python baseline on the same problem, their ratio, and the goal of
issue 16 with whether this run met it. Standard library only.

Usage: python3 scripts/bench/table.py [target/bench/bench.json]
"""

import json
import sys


def us(x):
    return f"{x:,.1f} µs" if x < 1000 else f"{x / 1000:,.3f} ms"


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else "target/bench/bench.json"
    r = json.load(open(path))
    if r.get("mode") == "smoke":
        raise SystemExit(f"{path}: a --smoke run; its figures are not worth a table")

    def ratio(base, ours):
        return f"{base / ours:.1f}×"

    # (figure, baseline text, uavtrack text, ratio, goal text, met)
    rows = [
        ("particle prediction, 10 targets × 200 particles × 25 steps, mean and covariance (f64)",
         f"numpy f64 {us(r['numpy_pf_f64_us'])}", us(r["pf_10x200_us"]),
         ratio(r["numpy_pf_f64_us"], r["pf_10x200_us"]), "≤ 200 µs", r["pf_10x200_us"] <= 200),
        ("the same, f32 kernel (opt-in)",
         f"numpy f32 {us(r['numpy_pf_f32_us'])}", us(r["pf_10x200_f32_us"]),
         ratio(r["numpy_pf_f32_us"], r["pf_10x200_f32_us"]), "≤ 200 µs",
         r["pf_10x200_f32_us"] <= 200),
        ("tracker step, 10 × 200, K = 25, constrained (f64)", "—",
         us(r["tracker_step_10x200_us"]), "", "≤ 300 µs", r["tracker_step_10x200_us"] <= 300),
        ("the same, f32 kernel", "—", us(r["tracker_step_f32_10x200_us"]), "", "≤ 300 µs",
         r["tracker_step_f32_10x200_us"] <= 300),
        ("MPC step, constrained, warm (the next closed-loop step)",
         f"DAQP warm {us(r['daqp_warm_us'])}", us(r["mpc_warm_us"]),
         ratio(r["daqp_warm_us"], r["mpc_warm_us"]), "≤ 10 µs", r["mpc_warm_us"] <= 10),
        ("MPC step, constrained, cold (the known-answer case)",
         f"DAQP cold {us(r['daqp_cold_us'])} (one call with set-up {us(r['daqp_cold_oneshot_us'])})",
         us(r["mpc_cold_us"]), ratio(r["daqp_cold_us"], r["mpc_cold_us"]), "—", None),
        ("MPC step, unconstrained", "—", us(r["mpc_unconstrained_us"]), "", "—", None),
        ("60 s tracking run, 10 targets, through the release FMUs",
         f"fmpy master {r['fmpy_60s_10targets_s']:.2f} s", f"fmu-master {r['cosim_60s_10targets_s']:.2f} s",
         ratio(r["fmpy_60s_10targets_s"], r["cosim_60s_10targets_s"]), "≥ 10× fmpy",
         r["fmpy_60s_10targets_s"] / r["cosim_60s_10targets_s"] >= 10),
        ("300 s tracking run, 10 targets, `uavtrack simulate` (MCAP written)", "—",
         f"{r['simulate_300s_10targets_s']:.2f} s = {r['simulate_300s_10targets_rtf']:.0f}× real time",
         "", "≥ 500× real time", r["simulate_300s_10targets_rtf"] >= 500),
        ("analyzer throughput (1 GB generated log)", "—", f"{r['analyze_mb_per_s']:.0f} MB/s", "",
         "—", None),
    ]
    print("| figure | Python users would pick instead | uavtrack | ratio | goal | met |")
    print("|---|---|---|---|---|---|")
    for fig, base, ours, rat, goal, met in rows:
        mark = "—" if met is None else ("yes" if met else "**no**")
        print(f"| {fig} | {base} | {ours} | {rat} | {goal} | {mark} |")
    print()
    print(f"fmpy's and fmu-master's CSVs of every output at every step: "
          f"{'bit-identical' if r.get('fmpy_identical') else 'DIFFERENT'}; DAQP's plans against "
          f"uavtrack's: max |Δu| {r['daqp_vs_rust_max_abs_du']:.1e}. "
          f"numpy {r.get('numpy_version')}, DAQP {r.get('daqp_version')}.")


if __name__ == "__main__":
    main()
