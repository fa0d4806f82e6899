"""Session fixtures shared by every test folder: what the tests need is built once per run.

- `fmus_built`: `cargo xtask fmu --test-hooks` (debug) once per run (with pytest-xdist:
  once for all workers, under a file lock): the FMUs with their test-only
  variables (`test_panic_in_do_step`); returns `target/fmu` (with `fmi3/` and `fmi2/`,
  one `<id>.fmu` each).
- `binaries`: `cargo build --locked --workspace --bins --tests` (debug) once; returns
  {"uavtrack": path, "fmu-master": path} as reported by cargo (so CARGO_TARGET_DIR is
  honoured). `--tests` is there for the feature resolution, not for the test binaries: it
  makes cargo resolve the dependencies' features as `cargo nextest run --workspace` does
  (dev-dependencies included), so after the Rust tests of scripts/test.sh this build
  compiles nothing, where `--bin uavtrack` alone resolved them differently and rebuilt
  some 50 crates (132 s from a clean target on 2 cores).

The folders' own conftest.py files turn these into the fixtures their tests use
(`built_fmus`, `fmu_master`, `uavtrack`), so a full `pytest tests` run compiles each thing
once instead of once per folder.

Test data (`fixtures/README.md`): files that may be redistributed are committed in
`fixtures/` (ROOT / "fixtures" / ...). The recordings whose terms do not allow it are in
`../shared/data` beside the checkout only, and a test reaches them through the
`shared_data` fixture below, the one place that decides what happens when that folder is
absent: the test is skipped with a one-line reason, or fails under
UAVTRACK_REQUIRE_SHARED=1 (CI). Every skipped test, whatever the reason, is also appended
to the file named by UAVTRACK_SKIP_LOG when that is set (scripts/test.sh lists them).
"""

import fcntl
import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
FIXTURES = ROOT / "fixtures"
SHARED_DATA = ROOT.parent / "shared" / "data"


@pytest.fixture(scope="session")
def shared_data():
    """A function (path relative to ../shared/data) -> Path of that file. When
    ../shared/data is absent it skips the calling test with the reason, or fails it when
    UAVTRACK_REQUIRE_SHARED=1; a file missing from a present folder is a failure."""

    def get(rel):
        if not SHARED_DATA.is_dir():
            reason = f"needs ../shared/data (not present beside the checkout): {rel}"
            if os.environ.get("UAVTRACK_REQUIRE_SHARED") == "1":
                pytest.fail(f"UAVTRACK_REQUIRE_SHARED=1, and this test {reason} "
                            f"(looked for {SHARED_DATA})", pytrace=False)
            pytest.skip(reason)
        path = SHARED_DATA / rel
        assert path.is_file(), f"{path} missing although {SHARED_DATA} is present"
        return path

    return get


def pytest_runtest_logreport(report):
    """Appends `<test id>: <reason>` of every skipped test to $UAVTRACK_SKIP_LOG."""
    log = os.environ.get("UAVTRACK_SKIP_LOG")
    if os.environ.get("PYTEST_XDIST_WORKER"):
        return  # under pytest-xdist the controller receives every report and logs it once
    if not (log and report.skipped) or hasattr(report, "wasxfail"):
        return
    reason = report.longrepr[2] if isinstance(report.longrepr, tuple) else str(report.longrepr)
    reason = reason.removeprefix("Skipped: ")
    with open(log, "a") as f:
        f.write(f"{report.nodeid}: {reason}\n")


def target_dir():
    """The cargo target directory (CARGO_TARGET_DIR, else ROOT/target)."""
    return Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))


@pytest.fixture(scope="session")
def fmus_built():
    """Builds every FMU with its test hooks (`cargo xtask fmu --test-hooks`) once; returns
    the folder `target/fmu`. With UAVTRACK_FMU_DIR set, builds nothing and returns that
    folder (scripts/cross-test.sh runs the probes on multi-platform archives)."""
    if os.environ.get("UAVTRACK_FMU_DIR"):
        return Path(os.environ["UAVTRACK_FMU_DIR"])
    build = ["cargo", "xtask", "fmu", "--test-hooks"]
    run_id = os.environ.get("PYTEST_XDIST_TESTRUNUID")
    if run_id is None:
        subprocess.run(build, cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
        return target_dir() / "fmu"
    # Under pytest-xdist (scripts/test.sh runs `-n auto`) every worker gets this fixture,
    # and `cargo xtask fmu` rewrites the archives in place: the first worker of the run
    # builds, under a lock, the others wait and then read what it built.
    target_dir().mkdir(parents=True, exist_ok=True)
    with open(target_dir() / "pytest-fmu-build.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        done = target_dir() / "pytest-fmu-build.done"
        if not (done.is_file() and done.read_text() == run_id):
            subprocess.run(build, cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
            done.write_text(run_id)
    return target_dir() / "fmu"


@pytest.fixture(scope="session")
def binaries():
    """Builds `uavtrack` and `fmu-master` (debug) once; returns their paths by name."""
    names = ("uavtrack", "fmu-master")
    cmd = ["cargo", "build", "--quiet", "--locked", "--message-format=json",
           "--workspace", "--bins", "--tests"]
    out = subprocess.run(cmd, cwd=ROOT, check=True, stdout=subprocess.PIPE, text=True).stdout
    exes = {}
    for line in out.splitlines():
        msg = json.loads(line)
        if msg.get("reason") == "compiler-artifact" and msg.get("executable"):
            if msg["target"]["kind"] == ["bin"] and not msg["profile"]["test"] \
                    and msg["target"]["name"] in names:
                exes[msg["target"]["name"]] = Path(msg["executable"])
    missing = [n for n in names if n not in exes]
    assert not missing, f"cargo did not report the executables {missing}"
    return exes
