#!/usr/bin/env python3
"""Issue 20's table redone: every way a new user can point uavtrack at the wrong file,
with exit code, seconds, peak RSS of the child (os.wait4) and the first line of the error.

Usage: scripts/bad-inputs-table.py [TARGET_DIR]  (default: target; needs `cargo build
--bin uavtrack` and `cargo xtask fmu` done). Prints a Markdown table; writes nothing but
the bad inputs in a temporary directory, removed at the end."""

import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from bad_inputs import make, run  # noqa: E402

target = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "target"
uavtrack = target / "debug" / "uavtrack"
log = ROOT / "logs" / "tracking-gimbaled.mcap"

with tempfile.TemporaryDirectory() as d:
    bad = make(d)
    work = Path(d) / "run"
    work.mkdir()
    print("| command | input | exit | s | peak RSS MB | written | message |")
    print("|---|---|---|---|---|---|---|")
    for kind, path in bad.items():
        cases = [
            ("simulate --set targets.path=", ["simulate", "tracking-gimbaled", "--out", "x.mcap",
                                              "--set", "targets.source=csv", "--set",
                                              f"targets.path={path}"]),
            ("simulate FILE", ["simulate", path, "--out", "x.mcap"]),
            ("analyze LOG --targets-csv", ["analyze", log, "--targets-csv", path]),
            ("analyze FILE", ["analyze", path]),
            ("info FILE", ["info", path]),
        ]
        for name, args in cases:
            code, out, err, s, rss = run([uavtrack, *args], timeout=120, cwd=work)
            written = len(list(work.iterdir()))
            for f in work.iterdir():
                f.unlink()
            lines = [l.strip() for l in err.splitlines() if l.strip()]
            # The FMU's own message (inside the master's error) names the file and limit.
            msg = next((l for l in lines if "csv_path" in l), lines[0] if lines else "")
            msg = msg.replace(d, "$TMP")
            print(f"| {name} | {kind} | {code} | {s:.2f} | {rss:.0f} | {written} | "
                  f"{msg[:150]} |")
