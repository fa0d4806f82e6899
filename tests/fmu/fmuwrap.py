"""A thin uniform wrapper over fmpy's low-level Co-Simulation API, FMI 3.0 and FMI 2.0.

Used by the closed loop (test_closed_loop.py) and the misuse probes (probe_fmus.py).
Everything goes through fmpy's `FMU3Slave` / `FMU2Slave`; nothing of the project's own
code is imported. Every getter and setter takes a list of value references so a master
can move many values per FMI call (fmpy's per-call overhead dominates a closed loop).
"""

import atexit
import shutil
import struct
import tempfile
import weakref
from ctypes import byref
import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

# The FMUs under test: target/fmu (built by tests/conftest.py's `fmus_built`), or the folder
# UAVTRACK_FMU_DIR names (scripts/cross-test.sh: the multi-platform archives).
FMU_DIR = Path(os.environ["UAVTRACK_FMU_DIR"]) if os.environ.get("UAVTRACK_FMU_DIR") else ROOT / "target" / "fmu"

# Status codes of both FMI versions.
OK, WARNING, DISCARD, ERROR, FATAL = range(5)


def fmu_path(name, version):
    """<FMU_DIR>/fmi<version>/<name>.fmu."""
    return FMU_DIR / f"fmi{version}" / f"{name}.fmu"


class Slave:
    """One Co-Simulation instance of the FMU `name` ("multirotor", "targets", ...),
    FMI 3.0 (`version` 3) or FMI 2.0 (`version` 2), recording its log messages."""

    _unzipped = {}
    _by_env = weakref.WeakValueDictionary()  # FMI 2.0 environment pointer -> live instance
    _next_env = 0
    _logger2 = None  # the one FMI 2.0 Python logger of the process (see __init__)
    stray = []  # FMI 2.0 messages with an environment pointer of no live instance

    def __init__(self, name, version, instance="a", logging=True):
        from fmpy import extract, read_model_description

        self.name = name
        self.v = version
        self.log = []
        path = str(fmu_path(name, version))
        if path not in Slave._unzipped:
            md = read_model_description(path)
            unzip = tempfile.mkdtemp(prefix=f"uavtrack-{name}-fmi{version}-")
            atexit.register(shutil.rmtree, unzip, ignore_errors=True)
            Slave._unzipped[path] = (md, extract(path, unzipdir=unzip))
        self.md, unzip = Slave._unzipped[path]
        # name -> (value reference, type name of the variable)
        self.vars = {sv.name: (sv.valueReference, sv.type) for sv in self.md.modelVariables}
        if version == 3:
            from fmpy.fmi3 import FMU3Slave

            self.fmu = FMU3Slave(
                guid=self.md.guid, unzipDirectory=unzip, modelIdentifier=name, instanceName=instance
            )
            self.fmu.instantiate(loggingOn=logging, logMessage=self._log3)
            f = self.fmu
            self._get = {"f64": f.getFloat64, "i32": f.getInt32, "bool": f.getBoolean, "str": f.getString}
            self._set = {"f64": f.setFloat64, "i32": f.setInt32, "bool": f.setBoolean, "str": f.setString}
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

            if Slave._logger2 is None:
                Slave._logger2 = fmi2CallbackLoggerTYPE(Slave._log2)
            cb = fmi2CallbackFunctions()
            cb.logger = Slave._logger2
            cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
            cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
            # fmpy's native proxy (it formats the variadic message) keeps the Python
            # logger in one process-wide slot: the last instance's logger receives every
            # instance's messages. So all instances share one logger, created once and
            # kept for the process's life (the slot never points at a dead one), which
            # dispatches on the environment pointer the FMU passes back. `_by_env` does
            # not keep the instance alive: a freed instance is collected with all it
            # holds (memory tests run thousands of instances in one process).
            Slave._next_env += 1
            self._env = Slave._next_env
            Slave._by_env[self._env] = self
            cb.componentEnvironment = self._env
            addLoggerProxy(byref(cb))
            self._cb = cb  # keep the callbacks alive
            self.fmu = FMU2Slave(
                guid=self.md.guid, unzipDirectory=unzip, modelIdentifier=name, instanceName=instance
            )
            self.fmu.instantiate(callbacks=cb, loggingOn=logging)
            f = self.fmu
            self._get = {"f64": f.getReal, "i32": f.getInteger, "bool": f.getBoolean, "str": f.getString}
            self._set = {"f64": f.setReal, "i32": f.setInteger, "bool": f.setBoolean, "str": f.setString}
        self.t = 0.0
        self.n = 0  # communication steps done (time = n * h for a fixed h)

    def _log3(self, env, status, category, message):
        self.log.append((status, message.decode()))

    @staticmethod
    def _log2(env, name, status, category, message):
        owner = Slave._by_env.get(env)
        if owner is None:  # a wrong environment pointer: keep the message, marked
            Slave.stray.append((status, f"[unknown environment {env}] {message.decode()}"))
        else:
            owner.log.append((status, message.decode()))

    def last(self):
        """The newest log message ("" if none)."""
        return self.log[-1][1] if self.log else ""

    def fname(self, f3, f2):
        return f3 if self.v == 3 else f2

    def vr(self, name):
        return self.vars[name][0]

    # ---- values: lists of value references, one FMI call per list

    def get_f64(self, vrs):
        return self._get["f64"](vrs)

    def set_f64(self, vrs, xs):
        self._set["f64"](vrs, xs)

    def get_i32(self, vrs):
        return self._get["i32"](vrs)

    def set_i32(self, vrs, xs):
        self._set["i32"](vrs, xs)

    def get_bool(self, vrs):
        return [bool(b) for b in self._get["bool"](vrs)]

    def set_bool(self, vrs, xs):
        self._set["bool"](vrs, xs)

    def get_str(self, vrs):
        return [s.decode() if isinstance(s, bytes) else s for s in self._get["str"](vrs)]

    def set_str(self, vrs, xs):
        self._set["str"](vrs, xs)

    def set(self, **values):
        """Sets variables by name (one call per variable), typed from the modelDescription."""
        for name, x in values.items():
            self.set_named(name, x)

    def set_named(self, name, x):
        vr, ty = self.vars[name]
        kind = {"Float64": "f64", "Real": "f64", "Int32": "i32", "Integer": "i32",
                "Boolean": "bool", "String": "str"}[ty]
        self._set[kind]([vr], [x])

    def get_named(self, name):
        vr, ty = self.vars[name]
        kind = {"Float64": "f64", "Real": "f64", "Int32": "i32", "Integer": "i32",
                "Boolean": "bool", "String": "str"}[ty]
        return {"f64": self.get_f64, "i32": self.get_i32, "bool": self.get_bool,
                "str": self.get_str}[kind]([vr])[0]

    # ---- life cycle

    def enter_init(self):
        if self.v == 2:
            self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()

    def init(self, **values):
        """Sets `values` by name, then enters and leaves initialization mode."""
        self.set(**values)
        self.enter_init()
        self.fmu.exitInitializationMode()
        self.t = 0.0
        self.n = 0

    def step(self, h):
        """doStep(n·h, h): time kept as a multiple of the step, never accumulated."""
        self.fmu.doStep(currentCommunicationPoint=self.t, communicationStepSize=h)
        self.n += 1
        self.t = self.n * h

    def get_state(self):
        return self.fmu.getFMUState() if self.v == 3 else self.fmu.getFMUstate()

    def set_state(self, s):
        (self.fmu.setFMUState if self.v == 3 else self.fmu.setFMUstate)(s)

    def free_state(self, s):
        (self.fmu.freeFMUState if self.v == 3 else self.fmu.freeFMUstate)(s)

    def serialize(self, s):
        return (self.fmu.serializeFMUState if self.v == 3 else self.fmu.serializeFMUstate)(s)

    def deserialize(self, b):
        return (self.fmu.deserializeFMUState if self.v == 3 else self.fmu.deSerializeFMUstate)(b)

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def expect_error(fn, *args):
    """Calls fn(*args), which must fail with status Error (fmpy raises FMICallException)."""
    from fmpy.fmi1 import FMICallException

    with pytest.raises(FMICallException) as e:
        fn(*args)
    assert e.value.status == ERROR, e.value
    return e.value


def bits(xs):
    """Exact bit patterns of floats, for bit-identity comparisons (NaN-safe)."""
    return b"".join(struct.pack("<d", x) for x in xs)
