"""Inputs a new user may point a path at by mistake, and how to measure a child's memory.

`make(dir)` creates, in `dir`, the files of issue 20 and returns them by name:

- `dev_zero`: `/dev/zero` (an endless character device; any huge file stands for it)
- `fifo`: a FIFO nobody writes to (an open for reading would wait forever)
- `sparse_5g`: a sparse 5 GiB file of zero bytes (`truncate -s 5G`; no disk used)
- `endless_line`: 64 MiB of text without a line end
- `rows_1e7`: a valid targets CSV of 10^7 rows (~190 MB; ten times the default row limit)

`run(cmd, timeout)` runs a command and returns (returncode, stdout, stderr, seconds,
peak RSS in MB) of that child alone (`os.wait4`), killing it on timeout.
"""

import os
import signal
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

ROWS = 10_000_000
# Peak resident memory a refusal may take, MB (the bound stated in docs/inputs.md).
RSS_BOUND_MB = 100


def make(d):
    d = Path(d)
    out = {"dev_zero": Path("/dev/zero")}
    fifo = d / "fifo"
    if not fifo.exists():
        os.mkfifo(fifo)
    out["fifo"] = fifo
    sparse = d / "sparse_5g.csv"
    if not sparse.exists():
        with open(sparse, "wb") as f:
            f.truncate(5 << 30)
    out["sparse_5g"] = sparse
    endless = d / "endless_line.csv"
    if not endless.exists():
        with open(endless, "wb") as f:
            chunk = b"a" * (1 << 20)
            for _ in range(64):
                f.write(chunk)
    out["endless_line"] = endless
    rows = d / "rows_1e7.csv"
    if not rows.exists():
        tmp = rows.with_suffix(".tmp")
        with open(tmp, "w") as f:
            f.write("t_s,target_id,x_m,y_m,kind\n")
            # 5 walkers sampled every second: ids 1..5 at t = k s, rows sorted by time.
            five = "".join(f"%d,{j},{j}.5,-{j}.25,walk\n" for j in range(1, 6))
            steps = ROWS // 5
            for k0 in range(0, steps, 20_000):
                f.write("".join(five % ((k,) * 5) for k in range(k0, min(k0 + 20_000, steps))))
        tmp.rename(rows)
    out["rows_1e7"] = rows
    return out


# Runs argv[2:] as a grandchild and writes its peak RSS (KiB) to the file argv[1]. Linux
# starts a child's peak-RSS count at its parent's resident size (the forked or vforked
# address space is the child's until exec), so a child forked straight from a pytest
# process that has grown to 150 MB reports at least 150 MB; forked from this small
# interpreter it starts near its ~10 MB.
_MEASURE = """
import os, sys
pid = os.fork()
if pid == 0:
    try:
        os.execvp(sys.argv[2], sys.argv[2:])
    finally:
        os._exit(127)
_, status, ru = os.wait4(pid, 0)
with open(sys.argv[1], "w") as f:
    f.write(str(ru.ru_maxrss))
code = os.waitstatus_to_exitcode(status)
sys.exit(code if code >= 0 else 128 - code)
"""


def run(cmd, timeout=60, **kw):
    """Runs cmd; (returncode, stdout, stderr, seconds, peak RSS of that child in MB).

    The peak RSS is the command's own, measured by a small intermediate interpreter
    (_MEASURE); a child still running after `timeout` s is killed (with its measuring
    parent) and the test fails."""
    t0 = time.monotonic()
    with tempfile.TemporaryDirectory() as d:
        rss_file = Path(d) / "maxrss_kib"
        p = subprocess.Popen([sys.executable, "-c", _MEASURE, str(rss_file)]
                             + [str(c) for c in cmd], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True, start_new_session=True, **kw)
        timed_out = threading.Event()

        def kill():
            timed_out.set()
            os.killpg(p.pid, signal.SIGKILL)

        timer = threading.Timer(timeout, kill)
        timer.start()
        out, err = p.communicate()
        timer.cancel()
        seconds = time.monotonic() - t0
        assert not timed_out.is_set(), f"{cmd} still running after {timeout} s"
        rss_kib = float(rss_file.read_text())
    return p.returncode, out, err, seconds, rss_kib / 1024.0
