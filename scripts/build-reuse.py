#!/usr/bin/env python3
"""Which cargo builds of the test suite cannot reuse the Rust tests' artifacts.

cargo resolves the dependencies' features once per invocation, from the packages and
targets it was asked for: `cargo build --bin uavtrack` and `cargo nextest run --workspace`
(dev-dependencies included) can give a dependency different features, and then it and
everything above it is compiled twice (docs/build.md, "CI"). This script asks cargo for the
unit graph of each build that scripts/test.sh and the Python tests run and prints, for
each, the library units whose features or settings the Rust tests' build (`cargo test
--workspace --no-run`) does not have: each of them is compiled again, and with it every
crate of that build that depends on it.

    python3 scripts/build-reuse.py

A diagnostic, not a test: `--unit-graph` is an unstable cargo option, reached on a stable
toolchain through RUSTC_BOOTSTRAP=1, for this read-only query only (nothing is built).
"""

import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FMUS = "multirotor targets tracker demo camera servo wind".split()

# (name, cargo arguments): the builds of scripts/test.sh, tests/conftest.py and the scripts
# the tests run, besides the Rust tests themselves.
BUILDS = [
    ("cargo xtask fmu (the FMU crates)",
     ["build", "--lib", "--bins"] + [a for f in FMUS for a in ("-p", f"uavtrack-fmu-{f}")]),
    ("fmu-check (scripts/test.sh, tests/check)",
     ["build", "-p", "uavtrack-fmu-check", "--bin", "fmu-check"]),
    ("xtask", ["build", "-p", "xtask"]),
    ("tests/conftest.py binaries, bench.sh --smoke", ["build", "--workspace", "--bins", "--tests"]),
    ("bench.sh --smoke: example", ["build", "--example", "export_qp"]),
    ("bench.sh --smoke: benches",
     ["bench", "--no-run", "--profile", "dev", "--bench", "particles", "--bench", "tracker",
      "--bench", "mpc"]),
    ("fmu-reference (tests/fmu)", ["build", "-p", "uavtrack-fmu-reference"]),
]


def lib_units(args):
    env = {**os.environ, "RUSTC_BOOTSTRAP": "1"}
    p = subprocess.run(["cargo", *args, "--locked", "-Z", "unstable-options", "--unit-graph"],
                       cwd=ROOT, env=env, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"cargo {' '.join(args)}: {p.stderr.strip()[-2000:]}")
    units = set()
    for u in json.loads(p.stdout)["units"]:
        kinds = u["target"]["kind"]
        if u["mode"] == "build" and ("lib" in kinds or "rlib" in kinds or "proc-macro" in kinds
                                     or "cdylib" in kinds):
            # The profile's settings, not its name: cargo shares a unit between the dev and
            # test profiles when their settings agree.
            profile = {k: v for k, v in u["profile"].items() if k != "name"}
            units.add((u["pkg_id"].split("#")[-1], ",".join(sorted(u["features"])),
                       json.dumps(profile, sort_keys=True), u.get("platform") or ""))
    return units


def main():
    base = lib_units(["test", "--workspace", "--no-run"])
    for name, args in BUILDS:
        extra = sorted({u[0] for u in lib_units(args) - base})
        print(f"{name}: {len(extra)} library units resolved otherwise than in the Rust tests' build"
              + (": " + ", ".join(extra) if extra else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
