"""Issue 20 inside the FMU: the targets FMU pointed at a wrong `csv_path` (`/dev/zero`, a
FIFO nobody writes to, a sparse 5 GiB file, one endless line, 10^7 rows) through fmpy, a
real FMI master, FMI 3.0 and 2.0.

Each case runs in its own Python process (this file as a script, like probe_fmus.py): the
host must survive, `fmi3ExitInitializationMode` / `fmi2ExitInitializationMode` must return
Error with a logged message naming the file and the limit, the instance must then work
after a reset with a good CSV, and the host's memory may grow by at most
bad_inputs.RSS_BOUND_MB (100 MB) over what it held before the call (the child reports its
resident memory before the call; the parent reads the child's peak with os.wait4).
"""

import resource
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from fmuwrap import ROOT, Slave, expect_error  # noqa: E402

import bad_inputs  # noqa: E402

# A good CSV to reset to: a redistributable recording in the repository (fixtures/targets/).
GOOD = ROOT / "fixtures" / "targets" / "gps_car_bus304_limerick.csv"
TIME_BOUND_S = 15.0  # the child's whole life: Python, fmpy, the FMU, the refusal

SAYS = {
    "dev_zero": "not a regular file but a character device",
    "fifo": "not a regular file but a FIFO (named pipe)",
    "sparse_5g": "line 1 is longer than the limit of 65536 bytes",
    "endless_line": "line 1 is longer than the limit of 65536 bytes",
    "rows_1e7": "more than the limit of 1000000 lines",
}


def rss_mb():
    """Current resident memory of this process, MB."""
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * resource.getpagesize() / 2**20


def child(version, path, says, max_rows=None):
    g = Slave("targets", version)
    g.set(source="csv", csv_path=path)
    if max_rows is not None:
        g.set(csv_max_rows=max_rows)
    g.enter_init()
    print(f"RSS_BEFORE {rss_mb():.1f}")
    expect_error(g.fmu.exitInitializationMode)
    msg = g.last()
    assert "initialization failed" in msg, msg
    assert says in msg, msg
    assert path in msg, msg
    print(f"MESSAGE {msg}")
    # The host lives on and the instance is usable again.
    g.fmu.reset()
    g.init(source="csv", csv_path=str(GOOD), count=1)
    g.step(0.2)
    assert g.get_named("valid_count") > 0
    g.free()


def spawn(*args):
    code, out, err, seconds, peak = bad_inputs.run([sys.executable, __file__, *args], timeout=120)
    assert code == 0, f"exit {code}\nstdout:\n{out}\nstderr:\n{err}"
    assert "CHILD OK" in out, out
    before = float(next(l.split()[1] for l in out.splitlines() if l.startswith("RSS_BEFORE")))
    msg = next(l for l in out.splitlines() if l.startswith("MESSAGE"))
    print(f"{args}: {seconds:.2f} s, peak {peak:.0f} MB (before the call {before:.0f} MB)\n{msg}")
    assert peak - before < bad_inputs.RSS_BOUND_MB, (peak, before)
    assert seconds < TIME_BOUND_S, seconds


@pytest.fixture(scope="session")
def bad(tmp_path_factory, built_fmus):
    assert GOOD.is_file(), GOOD
    return bad_inputs.make(tmp_path_factory.mktemp("bad-inputs"))


@pytest.mark.parametrize("version", [3, 2])
@pytest.mark.parametrize("kind", list(SAYS))
def test_wrong_csv_path_is_an_error_status(bad, kind, version):
    spawn(str(version), str(bad[kind]), SAYS[kind])


@pytest.mark.parametrize("version", [3, 2])
def test_row_limit_is_the_parameter_csv_max_rows(bad, version, tmp_path):
    csv = tmp_path / "four.csv"
    csv.write_text("t_s,target_id,x_m,y_m,kind\n0,1,0,0,walk\n0.1,1,0.1,0,walk\n0.2,1,0.2,0,walk\n")
    spawn(str(version), str(csv), "more than the limit of 3 lines; raise it with the parameter "
          "csv_max_rows", "3")


if __name__ == "__main__":
    child(int(sys.argv[1]), sys.argv[2], sys.argv[3], *map(int, sys.argv[4:]))
    print("CHILD OK")
