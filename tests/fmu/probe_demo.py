"""Probes of the demo FMU (fmu/demo-model) through fmpy, FMI 3.0 and FMI 2.0.

Run from the repository root:

    .venv/bin/python -m pytest tests/fmu/probe_demo.py

The session fixture `built_fmus` (conftest.py) runs `cargo xtask fmu --test-hooks`, which builds and
bundles `target/fmu/fmi{3,2}/demo.fmu` with the other FMUs.
Every misuse probe runs in its own Python process (this file run as a script), so a
crash of the FMU shows up as a failed test instead of killing pytest.
"""

import atexit
import math
import shutil
import subprocess
import sys
import tempfile
import threading
from ctypes import byref
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
FMUS = {3: ROOT / "target/fmu/fmi3/demo.fmu", 2: ROOT / "target/fmu/fmi2/demo.fmu"}

# Value references of the demo model (fmu/demo-model/src/lib.rs, mod vr).
TAU, GAIN, U, Y, DER_Y, N_SUB, Y_MIN, Y_MAX, LABEL, PANIC, STEPS, SAT, LABEL_LEN = range(1, 14)

# ------------------------------------------------------------------ a uniform wrapper


class Demo:
    """One Co-Simulation instance of the demo FMU, FMI 3.0 or 2.0, recording its log."""

    _unzipped = {}

    def __init__(self, version, name="a"):
        from fmpy import extract, read_model_description

        self.v = version
        self.log = []
        path = str(FMUS[version])
        if version not in Demo._unzipped:
            unzip = tempfile.mkdtemp(prefix=f"uavtrack-demo-fmi{version}-")
            atexit.register(shutil.rmtree, unzip, ignore_errors=True)
            Demo._unzipped[version] = (read_model_description(path), extract(path, unzipdir=unzip))
        md, unzip = Demo._unzipped[version]
        if version == 3:
            from fmpy.fmi3 import FMU3Slave

            self.fmu = FMU3Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier="demo", instanceName=name)
            self.fmu.instantiate(loggingOn=True, logMessage=self._log3)
        else:
            from fmpy.fmi2 import (
                FMU2Slave,
                calloc,
                fmi2CallbackAllocateMemoryTYPE,
                fmi2CallbackFreeMemoryTYPE,
                fmi2CallbackFunctions,
                fmi2CallbackLoggerTYPE,
                free,
            )
            from fmpy.logging import addLoggerProxy

            cb = fmi2CallbackFunctions()
            cb.logger = fmi2CallbackLoggerTYPE(self._log2)
            cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
            cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
            addLoggerProxy(byref(cb))  # formats the variadic message natively
            self._cb = cb
            self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier="demo", instanceName=name)
            self.fmu.instantiate(callbacks=cb, loggingOn=True)
        self.t = 0.0

    def _log3(self, env, status, category, message):
        self.log.append((status, message.decode()))

    def _log2(self, env, name, status, category, message):
        self.log.append((status, message.decode()))

    def last(self):
        return self.log[-1][1] if self.log else ""

    def fname(self, f3, f2):
        return f3 if self.v == 3 else f2

    # values
    def set_real(self, vr, x):
        (self.fmu.setFloat64 if self.v == 3 else self.fmu.setReal)([vr], [x])

    def get_real(self, vr):
        return (self.fmu.getFloat64 if self.v == 3 else self.fmu.getReal)([vr])[0]

    def set_int(self, vr, x):
        (self.fmu.setInt32 if self.v == 3 else self.fmu.setInteger)([vr], [x])

    def get_int(self, vr):
        return (self.fmu.getInt32 if self.v == 3 else self.fmu.getInteger)([vr])[0]

    def set_bool(self, vr, x):
        self.fmu.setBoolean([vr], [x])

    def get_bool(self, vr):
        return self.fmu.getBoolean([vr])[0]

    def set_str(self, vr, s):
        self.fmu.setString([vr], [s])

    def get_str(self, vr):
        s = self.fmu.getString([vr])[0]
        return s.decode() if isinstance(s, bytes) else s

    # life cycle
    def init(self, **reals):
        if self.v == 2:
            self.fmu.setupExperiment(startTime=0.0)
        for vr, x in reals.items():
            self.set_real(globals()[vr.upper()], x)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.t = 0.0

    def step(self, h):
        self.fmu.doStep(currentCommunicationPoint=self.t, communicationStepSize=h)
        self.t += h  # the probe's own time; the FMU checks it within 1e-9

    def get_state(self):
        return self.fmu.getFMUState() if self.v == 3 else self.fmu.getFMUstate()

    def set_state(self, s):
        (self.fmu.setFMUState if self.v == 3 else self.fmu.setFMUstate)(s)

    def serialize(self, s):
        return (self.fmu.serializeFMUState if self.v == 3 else self.fmu.serializeFMUstate)(s)

    def deserialize(self, b):
        return (self.fmu.deserializeFMUState if self.v == 3 else self.fmu.deSerializeFMUstate)(b)

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def run_profile(d, n=50, h=0.01):
    """Steps with a varying input and step size; returns the exact bit patterns of y."""
    out = []
    for k in range(n):
        d.set_real(U, math.sin(0.3 * k))
        d.step(h * (1 + (k % 3)))  # variable communication step
        out.append(d.get_real(Y).hex())
    return out


def expect_error(fn, *args):
    from fmpy.fmi1 import FMICallException

    with pytest.raises(FMICallException) as e:
        fn(*args)
    assert e.value.status == 3, e.value  # Error


# ------------------------------------------------------------------ probes (child processes)


def probe_nan_inf_input(v):
    d = Demo(v)
    d.init()
    d.set_real(U, 1.5)
    for bad in [math.nan, math.inf, -math.inf]:
        expect_error(d.set_real, U, bad)
        assert '"u"' in d.last() and ("NaN" in d.last() or "inf" in d.last()), d.last()
        assert d.get_real(U) == 1.5  # the previous value stays
        d.fmu.reset()  # the instance is in the Error state; reset recovers it
        d.init()
        d.set_real(U, 1.5)
    d.step(0.1)
    d.free()


def probe_out_of_range_parameter(v):
    d = Demo(v)
    expect_error(d.set_real, TAU, 1000.0)
    assert '"tau"' in d.last() and "1000.0" in d.last() and "max" in d.last(), d.last()
    assert d.get_real(TAU) == 0.5
    d.fmu.reset()
    expect_error(d.set_int, N_SUB, 0)
    assert '"n_substeps"' in d.last(), d.last()
    d.fmu.reset()
    expect_error(d.set_str, LABEL, "")  # refused by the model itself
    assert "label must not be empty" in d.last(), d.last()
    d.fmu.freeInstance()


def probe_inconsistent_parameters(v):
    d = Demo(v)
    if v == 2:
        d.fmu.setupExperiment(startTime=0.0)
    d.set_real(Y_MIN, 5.0)
    d.set_real(Y_MAX, 1.0)
    d.fmu.enterInitializationMode()
    expect_error(d.fmu.exitInitializationMode)
    assert "y_min = 5 must be below y_max = 1" in d.last(), d.last()
    expect_error(d.step, 0.1)  # not running
    d.fmu.freeInstance()


def probe_calls_out_of_order(v):
    d = Demo(v)
    expect_error(d.step, 0.1)
    assert d.last().endswith(f"illegal call sequence: {d.fname('fmi3DoStep', 'fmi2DoStep')} in state Instantiated"), d.last()
    d.fmu.reset()
    expect_error(d.fmu.exitInitializationMode)
    assert "illegal call sequence" in d.last()
    d.fmu.reset()
    d.init()
    expect_error(d.fmu.enterInitializationMode)
    assert "in state StepMode" in d.last(), d.last()
    d.fmu.reset()
    d.init()
    expect_error(d.set_real, TAU, 1.0)  # fixed parameter after initialization
    assert '"tau"' in d.last() and "cannot be set" in d.last(), d.last()
    d.fmu.reset()
    d.init()
    expect_error(d.set_real, Y, 1.0)  # an output
    d.fmu.reset()
    d.init()
    d.step(0.1)
    expect_error(d.fmu.doStep, 0.5, 0.1)  # communication point mismatch
    assert "does not match" in d.last(), d.last()
    d.fmu.freeInstance()


def probe_wrong_value_reference(v):
    d = Demo(v)
    d.init()
    expect_error(d.get_real, 999)
    assert "unknown value reference 999" in d.last(), d.last()
    d.fmu.reset()
    expect_error(d.get_int, TAU)  # a Float64 read as Int32
    assert "of type Float64, not Int32" in d.last(), d.last()
    d.fmu.reset()
    expect_error(d.set_bool, 999, True)
    if v == 3:
        d.fmu.reset()
        expect_error(d.fmu.getFloat32, [TAU])  # a type this FMU has no variables of
        assert "not Float32" in d.last(), d.last()
    d.fmu.freeInstance()


def probe_forced_panic(v):
    d = Demo(v)
    d.init()
    d.step(0.1)
    d.set_bool(PANIC, True)  # tunable: settable in step mode
    expect_error(d.step, 0.1)
    assert "panic: test_panic_in_do_step is set" in d.last(), d.last()
    expect_error(d.step, 0.1)  # the instance stays in the Error state
    assert "in state Error" in d.last(), d.last()
    d.fmu.reset()
    d.init()
    d.step(0.1)
    assert d.get_int(STEPS) == 1
    d.free()


def probe_get_set_state(v):
    d = Demo(v)
    d.init(tau=0.2)
    run_profile(d, 10)
    s = d.get_state()
    t0 = d.t
    a = run_profile(d, 40)
    d.set_state(s)
    d.t = t0
    b = run_profile(d, 40)
    assert a == b  # bit-identical continuation
    (d.fmu.freeFMUState if v == 3 else d.fmu.freeFMUstate)(s)
    d.free()


def probe_serialize_state(v):
    d = Demo(v)
    d.set_str(LABEL, "before")  # a fixed parameter: before initialization
    d.init(tau=0.2)
    run_profile(d, 10)
    blob = d.serialize(d.get_state())
    t0 = d.t
    a = run_profile(d, 40)
    d.set_state(d.deserialize(blob))
    d.t = t0
    b = run_profile(d, 40)
    assert a == b
    # A second instance continues from the same bytes identically.
    e = Demo(v, "b")
    e.init()
    e.set_state(e.deserialize(blob))
    e.t = t0
    assert e.get_str(LABEL) == "before"
    assert run_profile(e, 40) == a
    # Garbage and corrupted bytes are refused with Error, not a crash.
    expect_error(e.deserialize, b"garbage bytes")
    e.fmu.reset()
    bad = bytearray(blob)
    bad[len(bad) // 2] ^= 0xFF
    expect_error(e.deserialize, bytes(bad))
    assert "checksum" in e.last(), e.last()
    d.free()
    e.fmu.freeInstance()


def probe_reset_rerun(v):
    d = Demo(v)
    d.init(tau=0.3)
    a = run_profile(d, 30)
    d.fmu.reset()
    assert d.get_real(Y) == 0.0 and d.get_real(TAU) == 0.5  # start values again
    d.init(tau=0.3)
    assert run_profile(d, 30) == a
    d.free()


def probe_two_instances(v):
    ref = Demo(v, "ref")
    ref.init(tau=0.2, gain=2.0)
    ra = run_profile(ref, 30)
    ref.free()
    a, b = Demo(v, "a"), Demo(v, "b")
    a.init(tau=0.2, gain=2.0)
    b.init(tau=0.7, gain=-1.0)
    ya, yb = [], []
    for k in range(30):  # interleaved stepping
        for d, ys in ((a, ya), (b, yb)):
            d.set_real(U, math.sin(0.3 * k))
            d.step(0.01 * (1 + (k % 3)))
            ys.append(d.get_real(Y).hex())
    assert ya == ra and ya != yb
    a.fmu.reset()
    a.set_str(LABEL, "x")
    assert a.get_str(LABEL) == "x" and b.get_str(LABEL) == "demo"
    a.init()
    a.free()
    b.free()


def probe_threads(v):
    ref = Demo(v, "ref")
    ref.init(tau=0.2)
    expected = run_profile(ref, 500)
    ref.free()
    results, errors = {}, []

    def work(name):
        try:
            d = Demo(v, name)
            d.init(tau=0.2)
            results[name] = run_profile(d, 500)
            d.free()
        except Exception as e:  # reported below
            errors.append(repr(e))

    ts = [threading.Thread(target=work, args=(f"t{i}",)) for i in range(2)]
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    assert not errors, errors
    assert results["t0"] == expected and results["t1"] == expected


def probe_strings(v):
    d = Demo(v)
    d.set_str(LABEL, "hällo wörld")
    p1 = d.get_str(LABEL)
    d.init()
    assert d.get_str(LABEL) == "hällo wörld" == p1
    assert d.get_int(LABEL_LEN) == len("hällo wörld".encode())
    d.free()


# ------------------------------------------------------------------ pytest side

PROBES = [name[len("probe_"):] for name in list(globals()) if name.startswith("probe_")]


@pytest.fixture(scope="session")
def fmus(built_fmus):
    return FMUS


@pytest.mark.parametrize("version", [3, 2])
@pytest.mark.parametrize("probe", PROBES)
def test_probe(fmus, probe, version):
    r = subprocess.run(
        [sys.executable, __file__, probe, str(version)], capture_output=True, text=True, timeout=120
    )
    assert r.returncode == 0, f"exit {r.returncode}\nstdout:\n{r.stdout}\nstderr:\n{r.stderr}"
    assert "PROBE OK" in r.stdout


@pytest.mark.parametrize("version", [3, 2])
def test_validate(fmus, version):
    from fmpy.validation import validate_fmu

    assert validate_fmu(str(fmus[version])) == []


@pytest.mark.parametrize("version", [3, 2])
@pytest.mark.parametrize("interface", ["CoSimulation", "ModelExchange"])
def test_simulate(fmus, version, interface):
    from fmpy import simulate_fmu

    r = simulate_fmu(str(fmus[version]), fmi_type=interface, start_values={"u": 2.0, "tau": 0.2})
    y_end = r["y"][-1]
    exact = 2.0 * (1.0 - math.exp(-2.0 / 0.2))
    # RK4 (4 sub-steps of 2.5 ms) in CS: error ~1e-10; fmpy's CVode in ME: rtol 1e-4 order.
    tol = 1e-8 if interface == "CoSimulation" else 1e-4
    assert abs(y_end - exact) < tol, (y_end, exact)


if __name__ == "__main__":
    globals()["probe_" + sys.argv[1]](int(sys.argv[2]))
    print("PROBE OK")
