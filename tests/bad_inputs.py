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


def run(cmd, timeout=60, **kw):
    """Runs cmd; (returncode, stdout, stderr, seconds, peak RSS of that child in MB).

    The child is reaped with os.wait4, whose rusage is the child's own (RUSAGE_CHILDREN
    would be the maximum over every child of the test process). A child still running
    after `timeout` s is killed and the test fails."""
    t0 = time.monotonic()
    p = subprocess.Popen([str(c) for c in cmd], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True, **kw)
    streams = {}

    def drain(name, f):
        streams[name] = f.read()

    readers = [threading.Thread(target=drain, args=(n, f)) for n, f in
               (("out", p.stdout), ("err", p.stderr))]
    for r in readers:
        r.start()
    timed_out = threading.Event()

    def kill():
        timed_out.set()
        os.kill(p.pid, signal.SIGKILL)

    timer = threading.Timer(timeout, kill)
    timer.start()
    _, status, ru = os.wait4(p.pid, 0)
    timer.cancel()
    p.returncode = os.waitstatus_to_exitcode(status)  # reaped: Popen must not wait again
    for r in readers:
        r.join()
    seconds = time.monotonic() - t0
    assert not timed_out.is_set(), f"{cmd} still running after {timeout} s"
    return p.returncode, streams["out"], streams["err"], seconds, ru.ru_maxrss / 1024.0
