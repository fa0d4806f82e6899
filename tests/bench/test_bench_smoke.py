"""`scripts/bench.sh --smoke`: the benchmark harness runs end to end at tiny sizes (dev
profile, the FMUs the tests built) and writes target/bench/bench.json with every key of its
contract (scripts/bench/collect.py KEYS, docs/performance.md). No figure is judged: timings
are measured by the script on demand, never asserted by a test.

    .venv/bin/python -m pytest tests/bench
"""

import json
import math
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts" / "bench"))
import collect  # noqa: E402


def test_smoke_run_writes_every_key(fmu_dir):
    target = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    out = target / "bench" / "bench.json"
    out.unlink(missing_ok=True)
    r = subprocess.run(["bash", "scripts/bench.sh", "--smoke"], cwd=ROOT, capture_output=True,
                       text=True, env={**os.environ, "FMU_DIR": str(fmu_dir)})
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    bench = json.loads(out.read_text())
    assert bench["mode"] == "smoke"
    missing = [k for k in collect.KEYS if k not in bench]
    assert not missing, missing
    for k in collect.KEYS:
        if k != "machine":
            assert isinstance(bench[k], float) and math.isfinite(bench[k]) and bench[k] > 0, (k, bench[k])
    assert {"cpu", "cores", "rustc"} <= set(bench["machine"])
    # The two masters ran the same FMUs to the same CSV, DAQP agreed with the Rust MPC.
    assert bench["fmpy_identical"] is True
    assert bench["daqp_vs_rust_max_abs_du"] <= 1e-6
