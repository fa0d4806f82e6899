"""Misuse and state probes of the tracking FMUs (multirotor, targets, tracker) and the
visual servo FMUs (camera in servo and teach mode, servo)
through fmpy's low-level API, FMI 3.0 and FMI 2.0.

Run from the repository root:

    .venv/bin/python -m pytest tests/fmu/probe_fmus.py

Every probe runs in its own Python process (this file run as a script:
`probe_fmus.py <probe> <version> [<scenario>]`), so a crash or an abort inside an FMU
shows up as a failed test with its exit code instead of killing pytest. A probe
asserts the status of each call (fmpy raises FMICallException on Error; `expect_error`
checks it is Error, not Fatal) and the log message, then keeps using the FMU (the
process survives and the instance recovers through reset).

State probes (get/set, serialize, serialize in one FMI version and restore in the other,
reset, two instances, threads) run on four
scenarios: the multirotor with varying commands and wind, the targets FMU synthetic
(with noise and dropouts, so its random generator is part of the state) and replaying
a CSV file (the DUT roundabout crowd of ../shared/data: skipped when that is absent),
the tracker fed a moving vehicle and five circling targets for a few seconds (so
particles, accumulator and MPC warm start are non-trivial state), the camera in servo
mode with pixel noise and in teach mode, and the servo fed moving live and desired images
(selection continuity is state).
"""

import math
import subprocess
import sys
import threading
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from fmuwrap import ROOT, Slave, expect_error  # noqa: E402

# A valid CSV for the misuse probes (committed, redistributable; one target).
CSV = ROOT / "fixtures" / "targets" / "gps_car_bus304_limerick.csv"
# The crowd replayed by the targets_csv state probes (51 targets, up to 24 at once): not
# redistributable, so in ../shared/data only; the pytest side passes its path (fixture
# `shared_data`: skipped when ../shared is absent) as the probe's last argument.
REPLAY_CSV = "targets/dut_roundabout_07_peds_cars.csv"
replay_csv = None
N_SLOTS = 16

# ------------------------------------------------------------------ scenarios


class Multirotor:
    fmu, h, warm, n = "multirotor", 0.01, 40, 60
    OUT = list(range(30, 43))  # 9 states, camera footprint x/y, gimbal roll/pitch

    @staticmethod
    def params(variant=0):
        return {"tau_roll_s": 0.2, "c_dx_s_m": 0.05} if variant == 0 else {"tau_roll_s": 0.1}

    @staticmethod
    def drive(f, k):
        f.set_f64(
            [20, 21, 22, 23, 24, 25],
            [0.2 * math.sin(0.3 * k), 0.1 * math.cos(0.2 * k), 1.0 + 0.1 * math.sin(0.1 * k),
             1.0, -0.5, 0.1 * math.sin(0.05 * k)],
        )

    @classmethod
    def out(cls, f):
        return f.get_f64(cls.OUT)


class TargetsSynthetic:
    fmu, h, warm, n = "targets", 0.05, 40, 60
    F64 = [100 + 11 * s + k for s in range(N_SLOTS) for k in (3, 4, 5, 6, 8, 9, 10)]
    I32 = [90] + [100 + 11 * s + k for s in range(N_SLOTS) for k in (0, 2)]
    BOOL = [100 + 11 * s + k for s in range(N_SLOTS) for k in (1, 7)]

    @staticmethod
    def params(variant=0):
        p = {"noise_sigma_m": 0.5, "dropout_prob": 0.2, "kind": "mixed", "count": 6}
        if variant:
            p.update(seed=3, measurement_seed=11)
        return p

    @staticmethod
    def drive(f, k):
        pass  # no inputs

    @classmethod
    def out(cls, f):
        return f.get_f64(cls.F64) + f.get_i32(cls.I32) + f.get_bool(cls.BOOL)


class TargetsCsv(TargetsSynthetic):
    @staticmethod
    def params(variant=0):
        assert replay_csv, "the replayed CSV is the probe's last argument"
        p = {"source": "csv", "csv_path": str(replay_csv), "count": 8, "noise_sigma_m": 0.3,
             "dropout_prob": 0.1}
        if variant:
            p.update(count=3, measurement_seed=5)
        return p


class Tracker:
    fmu, h, warm, n = "tracker", 0.1, 30, 30  # 3 s warm-up (15 controller runs), 3 s more
    VEH = list(range(200, 209))
    SLOT_VR = [300 + 5 * s + k for s in range(5) for k in (2, 3, 4)]
    OUT_F64 = list(range(600, 609))
    OUT_I32 = list(range(620, 626))
    OUT_BOOL = list(range(700, 700 + 3 * N_SLOTS))

    @staticmethod
    def params(variant=0):
        return {"n_particles": 50, "seed": 3} if variant == 0 else {"n_particles": 50, "seed": 4}

    @staticmethod
    def initial(f):
        f.set_i32([300 + 5 * s for s in range(5)], [10 + s for s in range(5)])
        f.set_bool([301 + 5 * s for s in range(5)], [True] * 5)

    @classmethod
    def drive(cls, f, k):
        t = k * cls.h
        tm = math.floor(t / 0.2 + 1e-9) * 0.2  # newest 5 Hz measurement time
        xyt = []
        for i in range(5):
            a = 0.15 * tm + 1.3 * i
            xyt += [12.0 * math.cos(a) + 0.5 * tm, 12.0 * math.sin(a), tm]
        veh = [0.4 * t, 0.2 * math.sin(t), 30.0 + math.sin(0.5 * t), 0.4, 0.2 * math.cos(t),
               0.5 * math.cos(0.5 * t), 0.02 * math.sin(t), -0.03, 1.0]
        f.set_f64(cls.VEH + cls.SLOT_VR, veh + xyt)

    @classmethod
    def out(cls, f):
        return f.get_f64(cls.OUT_F64) + f.get_i32(cls.OUT_I32) + f.get_bool(cls.OUT_BOOL)


class CameraServo:
    """The camera FMU in servo mode with pixel noise (its generator is part of the state)."""

    fmu, h, warm, n = "camera", 0.01, 40, 40
    F64 = list(range(200, 232)) + list(range(260, 276)) + list(range(280, 287))
    BOOL = list(range(240, 248)) + list(range(250, 258))

    @staticmethod
    def params(variant=0):
        return {"noise_std_px": 0.5, "seed": 7} if variant == 0 else {"noise_std_px": 0.3, "seed": 9}

    @staticmethod
    def drive(f, k):
        f.set_f64(list(range(100, 106)), [0.1 * math.sin(0.1 * k), -0.05, 0.02 * math.cos(0.2 * k),
                                          0.1, -0.2 * math.sin(0.05 * k), 0.05])

    @classmethod
    def out(cls, f):
        return f.get_f64(cls.F64) + f.get_bool(cls.BOOL)


class CameraTeach(CameraServo):
    """The camera FMU in teach mode: a noisy taught sequence, played back."""

    @staticmethod
    def params(variant=0):
        if variant == 0:
            return {"mode": "teach", "teach_duration_s": 1.0, "teach_start_rot_z_rad": 0.2,
                    "noise_std_px": 0.2}
        return {"mode": "teach", "teach_duration_s": 0.6, "teach_start_offset_x_m": 0.1}

    @staticmethod
    def drive(f, k):
        pass  # teach mode ignores v_c, w_c


def similarity(px, a, s, du, dv):
    """Pixels `px` turned by `a` and scaled by `s` about the image centre, then shifted:
    the image of an in-plane camera rotation and a depth change (a valid homography)."""
    c, sn = math.cos(a), math.sin(a)
    out = []
    for u, v in px:
        x, y = u - 320.0, v - 240.0
        out.append((320.0 + s * (c * x - sn * y) + du, 240.0 + s * (sn * x + c * y) + dv))
    return out


class Servo:
    """The servo FMU fed a moving live image and a moving desired image with its rates
    (the selection continuity of both views is part of the state)."""

    fmu, h, warm, n = "servo", 0.01, 40, 40
    REF = [(213.33, 160.0), (453.33, 133.33), (426.67, 357.33), (202.67, 336.0)]  # default scene at F*
    F64 = list(range(300, 323))
    I32 = list(range(330, 337))

    @staticmethod
    def params(variant=0):
        return {"k_v": 0.8, "k_w": 1.3} if variant == 0 else {"k_v": 0.5, "z1_star_hat_m": 2.0}

    @classmethod
    def drive(cls, f, k):
        t = k * cls.h
        live = similarity(cls.REF, 0.2 - 0.1 * t, 1.0 - 0.05 * math.cos(t), 5.0 * math.sin(t), 3.0)
        a, s = 0.1 * math.sin(t), 1.0 + 0.02 * t
        des = similarity(cls.REF, a, s, 0.0, 0.0)
        eps = 1e-6  # pixel rates by a central difference of the same motion
        p = similarity(cls.REF, 0.1 * math.sin(t + eps), 1.0 + 0.02 * (t + eps), 0.0, 0.0)
        m = similarity(cls.REF, 0.1 * math.sin(t - eps), 1.0 + 0.02 * (t - eps), 0.0, 0.0)
        vrs, xs = [], []
        for i in range(4):
            vrs += [100 + 4 * i, 101 + 4 * i, 140 + 4 * i, 141 + 4 * i, 142 + 4 * i, 143 + 4 * i,
                    180 + 2 * i, 181 + 2 * i]
            xs += [*live[i], *des[i], (p[i][0] - m[i][0]) / (2 * eps), (p[i][1] - m[i][1]) / (2 * eps),
                   *cls.REF[i]]
        f.set_f64(vrs, xs)

    @classmethod
    def out(cls, f):
        return f.get_f64(cls.F64) + f.get_i32(cls.I32) + f.get_bool([340])


SCENARIOS = {"multirotor": Multirotor, "targets_synthetic": TargetsSynthetic,
             "targets_csv": TargetsCsv, "tracker": Tracker, "camera_servo": CameraServo,
             "camera_teach": CameraTeach, "servo": Servo}


def make(sc, v, name="a", variant=0, init=True):
    f = Slave(sc.fmu, v, name)
    f.set(**sc.params(variant))
    if hasattr(sc, "initial"):
        sc.initial(f)
    if init:
        f.init()
    return f


def run(sc, f, n):
    """n communication steps with the scenario's inputs; the outputs after each, as exact
    bit patterns (repr of floats round-trips exactly)."""
    out = []
    for _ in range(n):
        sc.drive(f, f.n)
        f.step(sc.h)
        out.append(repr(sc.out(f)))
    return out


def reference(sc, v, variant=0):
    f = make(sc, v, "ref", variant)
    r = run(sc, f, sc.warm + sc.n)
    f.free()
    return r


# ------------------------------------------------------------------ state probes


def probe_get_set_state(v, scenario):
    sc = SCENARIOS[scenario]
    ref = reference(sc, v)
    d = make(sc, v)
    assert run(sc, d, sc.warm) == ref[: sc.warm]
    s = d.get_state()
    n0 = d.n
    a = run(sc, d, sc.n)
    d.set_state(s)
    d.n, d.t = n0, n0 * sc.h
    b = run(sc, d, sc.n)
    assert a == ref[sc.warm :], "continuation after getFMUState differs"
    assert b == ref[sc.warm :], "continuation after setFMUState differs"
    assert len(set(b)) > 1  # the outputs move
    d.free_state(s)
    d.free()


def probe_serialize_state(v, scenario):
    sc = SCENARIOS[scenario]
    ref = reference(sc, v)
    d = make(sc, v)
    run(sc, d, sc.warm)
    s = d.get_state()
    blob = d.serialize(s)
    d.free_state(s)
    n0 = d.n
    a = run(sc, d, sc.n)
    d.set_state(d.deserialize(blob))
    d.n, d.t = n0, n0 * sc.h
    assert run(sc, d, sc.n) == a == ref[sc.warm :]
    # A fresh second instance with other parameters continues from the bytes identically.
    e = make(sc, v, "b", variant=1)
    e.set_state(e.deserialize(blob))
    e.n, e.t = n0, n0 * sc.h
    assert run(sc, e, sc.n) == ref[sc.warm :]
    # A never-initialized instance too.
    g = make(sc, v, "c", variant=1, init=False)
    g.set_state(g.deserialize(blob))
    g.n, g.t = n0, n0 * sc.h
    assert run(sc, g, sc.n) == ref[sc.warm :]
    # Garbage, corrupted and truncated bytes are refused with Error, not a crash.
    expect_error(e.deserialize, b"garbage bytes")
    e.fmu.reset()
    bad = bytearray(blob)
    bad[len(bad) // 2] ^= 0xFF
    expect_error(e.deserialize, bytes(bad))
    assert "checksum" in e.last(), e.last()
    e.fmu.reset()
    expect_error(e.deserialize, blob[:-9])
    assert "checksum" in e.last() or "truncated" in e.last(), e.last()
    e.fmu.reset()
    # A state of another model is refused.
    other = Slave("demo" if sc.fmu != "demo" else "multirotor", v, "other")
    other.init()
    expect_error(other.deserialize, blob)
    assert "another model" in other.last(), other.last()
    other.fmu.freeInstance()
    d.free()
    e.fmu.freeInstance()
    g.fmu.freeInstance()


def probe_cross_version_state(v, scenario):
    """A state serialized through FMI `v` and deserialized by a fresh instance of the
    other FMI version (its own archive and binary) continues bit-identically."""
    sc = SCENARIOS[scenario]
    ref = reference(sc, v)
    d = make(sc, v)
    run(sc, d, sc.warm)
    s = d.get_state()
    blob = d.serialize(s)
    d.free_state(s)
    n0 = d.n
    d.free()
    e = make(sc, 5 - v, "other-version", variant=1)
    e.set_state(e.deserialize(blob))
    e.n, e.t = n0, n0 * sc.h
    assert run(sc, e, sc.n) == ref[sc.warm :], f"FMI {v} state in FMI {5 - v} differs"
    e.free()


def probe_reset_rerun(v, scenario):
    sc = SCENARIOS[scenario]
    d = make(sc, v)
    a = run(sc, d, sc.warm + sc.n)
    d.fmu.reset()
    # Start values again: the scenario's parameters are back to the modelDescription's.
    for name, x in sc.params().items():
        start = next(sv.start for sv in d.md.modelVariables if sv.name == name)
        got = d.get_named(name)
        assert str(got) == str(start) or (isinstance(got, float) and got == float(start)), (name, got, start)
        assert got != x, name
    d.set(**sc.params())
    if hasattr(sc, "initial"):
        sc.initial(d)
    d.init()
    assert run(sc, d, sc.warm + sc.n) == a
    d.free()


def probe_two_instances(v, scenario):
    sc = SCENARIOS[scenario]
    ra = reference(sc, v, 0)
    rb = reference(sc, v, 1)
    a, b = make(sc, v, "a", 0), make(sc, v, "b", 1)
    ya, yb = [], []
    for _ in range(sc.warm + sc.n):  # interleaved stepping
        ya += run(sc, a, 1)
        yb += run(sc, b, 1)
    assert ya == ra and yb == rb and ya != yb
    a.free()
    b.free()


def probe_threads(v, scenario):
    sc = SCENARIOS[scenario]
    expected = [reference(sc, v, 0), reference(sc, v, 1)]
    results, errors = {}, []

    def work(i):
        try:
            for rep in range(3):
                d = make(sc, v, f"t{i}", variant=i)
                results[i, rep] = run(sc, d, sc.warm + sc.n)
                d.free()
        except Exception as e:  # reported below
            errors.append(repr(e))

    ts = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    assert not errors, errors
    for (i, rep), r in results.items():
        assert r == expected[i], (i, rep)
    assert len(results) == 6


STATE_PROBES = [
    "get_set_state", "serialize_state", "cross_version_state", "reset_rerun", "two_instances", "threads",
]

# ------------------------------------------------------------------ misuse probes


def probe_nan_inf_input(v):
    # Multirotor roll command.
    d = Slave("multirotor", v)
    d.init()
    d.set_f64([20], [0.1])
    d.step(0.01)
    for bad in [math.nan, math.inf, -math.inf]:
        expect_error(d.set_f64, [20], [bad])
        assert '"roll_cmd_rad"' in d.last() and "not finite" in d.last(), d.last()
        assert d.get_f64([20]) == [0.1]  # the previous value stays
        expect_error(d.step, 0.01)  # the instance is in the Error state
        assert "in state Error" in d.last(), d.last()
        d.fmu.reset()  # reset recovers it
        d.init()
        d.set_f64([20], [0.1])
    d.step(0.01)
    assert all(math.isfinite(x) for x in d.get_f64(list(range(30, 39))))
    d.free()
    # Tracker vehicle inputs (and a target slot's measured position), one at a time,
    # also inside a batch of good values: the whole call is refused.
    t = Slave("tracker", v)
    t.init()
    t.step(0.2)
    names = ["x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "vz_m_s", "roll_rad", "pitch_rad", "thrust",
             "target[3].x_meas_m"]
    for name in names:
        vr = t.vr(name)
        for bad in [math.nan, math.inf, -math.inf]:
            before = t.get_f64([vr])
            expect_error(t.set_f64, [vr], [bad])
            assert f'"{name}"' in t.last() and "not finite" in t.last(), t.last()
            assert t.get_f64([vr]) == before
            t.fmu.reset()
            t.init()
    batch = list(range(200, 209))
    expect_error(t.set_f64, batch, [0, 0, 20, 0, 0, 0, 0, math.nan, 1])
    assert '"pitch_rad"' in t.last(), t.last()
    t.fmu.reset()
    t.init()
    t.step(0.2)
    assert t.get_f64([602]) == [1.0]  # hover thrust with no targets
    t.free()
    # Servo live, desired and reference pixels.
    sv = Slave("servo", v)
    sv.init()
    for name in ["feature[0].u_px", "desired[2].du_px_s", "reference[3].v_px"]:
        vr = sv.vr(name)
        for bad in [math.nan, math.inf, -math.inf]:
            before = sv.get_f64([vr])
            expect_error(sv.set_f64, [vr], [bad])
            assert f'"{name}"' in sv.last() and "not finite" in sv.last(), sv.last()
            assert sv.get_f64([vr]) == before
            sv.fmu.reset()
            sv.init()
    Servo.drive(sv, 0)
    sv.step(0.01)
    assert sv.get_i32([330]) == [0]
    assert all(math.isfinite(x) for x in sv.get_f64(list(range(300, 323))))
    sv.free()


def probe_out_of_range_parameter(v):
    d = Slave("multirotor", v)
    expect_error(d.set_named, "tau_roll_s", 1e6)
    assert '"tau_roll_s"' in d.last() and "above max" in d.last(), d.last()
    d.fmu.reset()
    assert d.get_named("tau_roll_s") == 0.15  # unchanged (start value)
    expect_error(d.set_named, "mass_kg", -1.0)
    assert '"mass_kg"' in d.last() and "below min" in d.last(), d.last()
    d.fmu.reset()
    d.init()
    expect_error(d.set_f64, [20], [2.0])  # an input above its max (pi/2)
    assert '"roll_cmd_rad"' in d.last() and "above max" in d.last(), d.last()
    d.fmu.reset()
    d.init()
    d.step(0.01)
    d.free()

    t = Slave("tracker", v)
    expect_error(t.set_named, "n_particles", 0)
    assert '"n_particles"' in t.last() and "below min" in t.last(), t.last()
    t.fmu.reset()
    expect_error(t.set_named, "control_period_s", 0.0)
    assert '"control_period_s"' in t.last(), t.last()
    t.fmu.reset()
    expect_error(t.set_named, "camera", "sideways")  # refused by the model itself
    assert "camera" in t.last() and "sideways" in t.last(), t.last()
    t.fmu.reset()
    assert t.get_named("camera") == "gimbaled"
    t.init()
    t.free()

    g = Slave("targets", v)
    expect_error(g.set_named, "count", N_SLOTS + 1)
    assert '"count"' in g.last() and "above max" in g.last(), g.last()
    g.fmu.reset()
    expect_error(g.set_named, "dropout_prob", 1.5)
    assert '"dropout_prob"' in g.last(), g.last()
    g.fmu.reset()
    g.init()
    g.free()


def failed_init(f, **params):
    f.set(**params)
    f.enter_init()
    expect_error(f.fmu.exitInitializationMode)
    msg = f.last()
    assert "initialization failed" in msg, msg
    expect_error(f.step, 0.01)  # not running
    f.fmu.reset()
    return msg


def probe_inconsistent_parameters(v):
    d = Slave("multirotor", v)
    msg = failed_init(d, thrust_min=1.0, thrust_max=1.0)
    assert "thrust_min" in msg and "thrust_max" in msg, msg
    msg = failed_init(d, thrust_min=0.99, thrust_max=1.0)
    assert "thrust_max" in msg, msg
    d.init()  # the defaults initialize after the reset
    d.step(0.01)
    d.free()

    t = Slave("tracker", v)
    msg = failed_init(t, z_min_m=10.0, z_ceiling_m=5.0)
    assert "z_ceiling_m" in msg and "z_min_m" in msg, msg
    msg = failed_init(t, thrust_min=1.0, thrust_max=1.0)  # of its planning model
    assert "thrust_min" in msg and "thrust_max" in msg, msg
    t.init()
    t.step(0.2)
    t.free()

    g = Slave("targets", v)
    missing = CSV.parent / "no_such_file.csv"
    msg = failed_init(g, source="csv", csv_path=str(missing))
    assert str(missing) in msg, msg
    msg = failed_init(g, source="csv", csv_path="")
    assert "csv_path" in msg, msg
    msg = failed_init(g, rogue_index=5, count=5)
    assert "rogue_index" in msg, msg
    msg = failed_init(g, source="csv", csv_path=str(CSV), target_ids="1,x")
    assert "target_ids" in msg, msg
    g.init(source="csv", csv_path=str(CSV))
    assert g.get_named("csv_path") == str(CSV)  # the string parameter reads back
    g.step(0.2)
    g.free()


FIXED_PARAMS = {"multirotor": ("tau_roll_s", 0.2), "tracker": ("n_particles", 10),
                "targets": ("csv_path", "x.csv")}
AN_OUTPUT = {"multirotor": ("z_m", 5.0), "tracker": ("thrust_cmd", 1.0),
             "targets": ("target[0].x_m", 1.0)}


def probe_calls_out_of_order(v):
    for name in ("multirotor", "targets", "tracker"):
        d = Slave(name, v)
        expect_error(d.step, 0.01)
        want = f"illegal call sequence: {d.fname('fmi3DoStep', 'fmi2DoStep')} in state Instantiated"
        assert d.last().endswith(want), d.last()
        d.fmu.reset()
        expect_error(d.fmu.exitInitializationMode)
        assert "illegal call sequence" in d.last(), d.last()
        d.fmu.reset()
        d.init()
        expect_error(d.fmu.enterInitializationMode)
        assert "in state StepMode" in d.last(), d.last()
        d.fmu.reset()
        d.init()
        p, x = FIXED_PARAMS[name]
        expect_error(d.set_named, p, x)  # a fixed parameter after initialization
        assert f'"{p}"' in d.last() and "cannot be set" in d.last(), d.last()
        d.fmu.reset()
        d.init()
        o, x = AN_OUTPUT[name]
        expect_error(d.set_named, o, x)  # an output in step mode
        assert f'"{o}"' in d.last() and "cannot be set" in d.last(), d.last()
        d.fmu.reset()
        d.init()
        d.step(0.01)
        expect_error(d.fmu.doStep, 0.5, 0.01)  # communication point mismatch
        assert "does not match" in d.last(), d.last()
        d.fmu.reset()
        d.init()
        d.step(0.01)
        d.fmu.terminate()
        expect_error(d.step, 0.01)  # after terminate
        assert "in state Terminated" in d.last(), d.last()
        d.fmu.reset()
        d.init()
        d.step(0.01)
        d.free()


def probe_wrong_value_reference(v):
    for name, f64_vr, i32_vr in (("multirotor", 30, None), ("targets", 103, 100), ("tracker", 600, 620)):
        d = Slave(name, v)
        d.init()
        expect_error(d.get_f64, [999])
        assert "unknown value reference 999" in d.last(), d.last()
        d.fmu.reset()
        d.init()
        expect_error(d.get_f64, [f64_vr, 12345, f64_vr])  # a bad one inside a batch
        assert "unknown value reference 12345" in d.last(), d.last()
        d.fmu.reset()
        d.init()
        expect_error(d.set_f64, [4242], [1.0])
        d.fmu.reset()
        d.init()
        expect_error(d.get_i32, [f64_vr])  # a Float64 read as Int32
        assert "of type Float64, not Int32" in d.last(), d.last()
        d.fmu.reset()
        d.init()
        if i32_vr is not None:
            expect_error(d.get_f64, [i32_vr])  # an Int32 read as Float64
            assert "of type Int32, not Float64" in d.last(), d.last()
            d.fmu.reset()
            d.init()
        expect_error(d.set_bool, [999], [True])
        d.fmu.reset()
        d.init()
        expect_error(d.get_str, [999])
        d.fmu.reset()
        if v == 3:
            d.init()
            expect_error(d.fmu.getFloat32, [f64_vr])  # a type these FMUs have no variables of
            assert "not Float32" in d.last() or "no Float32" in d.last(), d.last()
            d.fmu.reset()
        d.init()
        d.step(0.01)
        d.free()


def probe_forced_panic(v):
    t = Slave("tracker", v)
    other = Slave("multirotor", v, "bystander")
    other.init()
    t.set_named("test_panic_in_do_step", True)  # fixed: before initialization
    t.init()
    expect_error(t.step, 0.2)
    assert "panic" in t.last() and "test_panic_in_do_step is set" in t.last(), t.last()
    expect_error(t.step, 0.2)  # the instance stays in the Error state
    assert "in state Error" in t.last(), t.last()
    expect_error(t.get_state)  # no snapshot of an instance in the Error state
    t.fmu.reset()
    assert t.get_named("test_panic_in_do_step") is False
    t.init()
    t.step(0.2)
    assert t.get_f64([602]) == [1.0]
    other.step(0.01)  # other instances are unaffected
    assert other.get_f64([32]) == [20.0]
    # Each message reached its own instance's logger (FMI 2.0: through the environment
    # pointer the FMU passes back, see fmuwrap.Slave).
    assert other.log == [], other.log
    assert not Slave.stray, Slave.stray
    t.free()
    other.free()


MISUSE_PROBES = ["nan_inf_input", "out_of_range_parameter", "inconsistent_parameters",
                 "calls_out_of_order", "wrong_value_reference", "forced_panic"]

# ------------------------------------------------------------------ pytest side


def spawn(*args):
    r = subprocess.run([sys.executable, __file__, *map(str, args)], capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, f"exit {r.returncode}\nstdout:\n{r.stdout}\nstderr:\n{r.stderr}"
    assert "PROBE OK" in r.stdout


@pytest.fixture(scope="session")
def fmus(built_fmus):
    assert CSV.is_file(), CSV
    return built_fmus


@pytest.mark.parametrize("version", [3, 2])
@pytest.mark.parametrize("probe", MISUSE_PROBES)
def test_misuse(fmus, probe, version):
    spawn(probe, version)


@pytest.mark.parametrize("version", [3, 2])
@pytest.mark.parametrize("scenario", list(SCENARIOS))
@pytest.mark.parametrize("probe", STATE_PROBES)
def test_state(fmus, shared_data, probe, scenario, version):
    if scenario == "targets_csv":
        spawn(probe, version, scenario, shared_data(REPLAY_CSV))
    else:
        spawn(probe, version, scenario)


if __name__ == "__main__":
    probe, version, *rest = sys.argv[1:]
    if rest[:1] == ["targets_csv"]:
        rest, replay_csv = rest[:1], rest[1]
    globals()["probe_" + probe](int(version), *rest)
    print("PROBE OK")
