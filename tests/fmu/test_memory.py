"""Memory of many FMU instances in one process, through fmpy (issue 19).

A cycle is what the issue measured: instantiate, initialize, 20 steps of 0.01 s,
terminate, free. fmpy's `freeInstance` also unloads the shared library, so every cycle
loads it again: anything an FMU keeps beyond its instances (a table built once in a
static, a cache) is lost at every cycle. The tracker leaked 38 kB per cycle that way, the
targets 33 kB, the camera and the servo 24 kB.

Each FMU and FMI version runs in its own process (this file run as a script:
`test_memory.py <fmu> <version> <warm-up> <cycles>`), so the RSS is that of the cycles
alone. After `WARM` cycles (Python's and fmpy's own one-time allocations) the peak RSS
may grow by at most `LIMIT_B` per cycle on average over the next `CYCLES` cycles. The
Python objects of a freed instance are collected at once (`gc.collect()` after each
cycle, cheap after `gc.freeze()` of the warm heap): fmpy's objects are reference cycles
that Python's collector would otherwise free only now and then, which shows up as RSS
growth that is not the FMU's.

A leak of 24 kB per cycle gives 7 MB over 300 cycles against a limit of 300 kB; a
flat FMU grows by 0 to 200 kB, in one step or two of the C heap (hence 300 cycles: a
single step of 256 kB stays below the limit). About 20 s of CPU for the twelve
processes, two at a time. The allocator-level test of the same property (every byte
freed by `freeInstance`, on every life cycle) is each FMU crate's Rust test
`free_instance_frees_everything`.
"""

import gc
import json
import resource
import subprocess
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent

FMUS = ["multirotor", "targets", "tracker", "camera", "servo", "demo"]
WARM = 30
CYCLES = 300
LIMIT_B = 1024
H, STEPS = 0.01, 20


def peak_rss_kb():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss  # KiB on Linux


def cycles(name, version, warm, n):
    """Runs warm + n cycles; returns the peak RSS (KiB) after the warm-up and at the end."""
    sys.path.insert(0, str(HERE))
    from fmuwrap import Slave

    def cycle():
        s = Slave(name, version, logging=False)
        s.init()
        for _ in range(STEPS):
            s.step(H)
        s.free()
        del s
        gc.collect()

    cycle()
    gc.freeze()  # the warm heap is not scanned again: a collection per cycle stays cheap
    for _ in range(warm - 1):
        cycle()
    after_warm = peak_rss_kb()
    for _ in range(n):
        cycle()
    return {"warm": warm, "cycles": n, "peak_after_warm_kb": after_warm, "peak_end_kb": peak_rss_kb()}


@pytest.mark.parametrize("name", FMUS)
def test_rss_is_flat_over_many_instances(built_fmus, name):
    # Both FMI versions at once, each in its own process.
    procs = {
        v: subprocess.Popen(
            [sys.executable, __file__, name, str(v), str(WARM), str(CYCLES)],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        )
        for v in (3, 2)
    }
    for v, p in procs.items():
        out, err = p.communicate(timeout=300)
        assert p.returncode == 0, f"fmi{v}: {err[-3000:]}"
        m = json.loads(out.strip().splitlines()[-1])
        growth_b = (m["peak_end_kb"] - m["peak_after_warm_kb"]) * 1024
        per_cycle = growth_b / m["cycles"]
        assert per_cycle <= LIMIT_B, (
            f"{name} FMI {v}.0: peak RSS {m['peak_after_warm_kb']} -> {m['peak_end_kb']} KiB over "
            f"{m['cycles']} cycles after {m['warm']}: {per_cycle:.0f} B per cycle > {LIMIT_B}"
        )


if __name__ == "__main__":
    fmu, version, warm, n = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
    print(json.dumps(cycles(fmu, version, warm, n)))
