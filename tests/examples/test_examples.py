"""The user-facing scripts of examples/ run, and what they print makes sense.

Run from the repository root:

    .venv/bin/python -m pytest tests/examples -s

Each example runs as a subprocess with the Python running pytest (the venv's, when
started as above), for a short simulated time; its printed table and summary lines are
parsed and checked against what the closed loops must do: the tracker keeps all walkers
in view and flies near its required altitude; the servo's errors decay exponentially at
the gains.
"""

import math
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
NUMBER = r"[-+]?\d+(?:\.\d*)?(?:[eE][-+]?\d+)?"


def run_example(script, *args):
    """Runs examples/<script> with `args`; returns its stdout (fails on a non-zero exit)."""
    r = subprocess.run(
        [sys.executable, str(ROOT / "examples" / script), *map(str, args)],
        cwd=ROOT, capture_output=True, text=True, timeout=600,
    )
    assert r.returncode == 0, r.stderr
    print(r.stdout)
    return r.stdout


def table(out, columns):
    """The rows of numbers with `columns` fields (the printed table), as lists of floats."""
    rows = []
    for line in out.splitlines():
        fields = line.split()
        if len(fields) == columns and all(re.fullmatch(NUMBER, f) for f in fields):
            rows.append([float(f) for f in fields])
    return rows


def test_tracking_example(built_fmus):
    out = run_example("fmpy_tracking.py", "--fmu-dir", built_fmus, "--duration", 20, "--settle", 10)
    rows = table(out, 4)  # t, altitude, required altitude, tracked count
    assert [r[0] for r in rows] == [0.0, 10.0, 20.0]
    assert rows[0][1] == 20.0  # the multirotor's default initial hover altitude
    for t, z, z_required, tracked in rows:
        assert 9.0 <= z <= 120.0  # within the tracker's z_min (10 m) and ceiling (120 m)
        assert z_required > 0.0
        assert tracked == 5  # five walkers, none rejected
    # Five walkers spread over 40 m do not fit the camera at 20 m: the vehicle climbs, and
    # after the climb it flies close to the required altitude.
    assert rows[0][2] > 20.0 and rows[1][1] > 25.0
    t, z, z_required, _ = rows[-1]
    assert abs(z - z_required) < 0.2 * z_required, rows[-1]
    fractions = {
        kind: (float(f), int(n))
        for kind, f, n in re.findall(rf"all valid targets (\w+) in view: +({NUMBER}) of (\d+) samples", out)
    }
    assert set(fractions) == {"predicted", "truly"}, out
    for kind, (f, n) in fractions.items():
        assert n == 1001  # t = 10.00 … 20.00 s in 0.01 s steps
        assert f >= 0.95, (kind, f)


def servo_run(built_fmus, *args):
    out = run_example("fmpy_servo.py", "--fmu-dir", built_fmus, *args)
    rows = table(out, 4)  # t, |e_v|, |e_wn|, status
    rates = {
        name: (float(e0), float(e1), float(rate), float(gain))
        for name, e0, e1, rate, gain in re.findall(
            rf"\|(e_v|e_wn)\| *decayed from ({NUMBER}) to ({NUMBER}): mean rate ({NUMBER}) /s "
            rf"\(gain ({NUMBER}) /s\)", out)
    }
    assert set(rates) == {"e_v", "e_wn"}, out
    return rows, rates


def test_servo_example_exact_calibration(built_fmus):
    rows, rates = servo_run(built_fmus, "--duration", 5, "--k-v", 0.8, "--k-w", 1.5)
    assert [r[0] for r in rows] == [0.0, 1.0, 2.0, 3.0, 4.0, 5.0]
    assert all(r[3] == 0 for r in rows)  # status ok throughout
    for column in (1, 2):
        errors = [r[column] for r in rows]
        assert errors[0] > 1e-2  # it starts off the reference pose
        assert all(b < a for a, b in zip(errors, errors[1:])), errors  # strictly decaying
    # Exact calibration: exponential decay at the gains (the discrete loop: within 3 %).
    for name, gain in (("e_v", 0.8), ("e_wn", 1.5)):
        e0, e1, rate, printed_gain = rates[name]
        assert printed_gain == gain
        assert rate == pytest.approx(math.log(e0 / e1) / 5.0, rel=1e-3)
        assert rate == pytest.approx(gain, rel=0.03), (name, rate)


def test_servo_example_uncalibrated(built_fmus):
    rows, rates = servo_run(built_fmus, "--duration", 8, "--uncalibrated")
    assert all(r[3] == 0 for r in rows)
    # Converges without knowing the cameras, more slowly than the gains (rate ≈ 0.7 k).
    for name in ("e_v", "e_wn"):
        e0, e1, rate, gain = rates[name]
        assert e1 < 1e-2 * e0, (name, e0, e1)
        assert 0.3 * gain < rate < 1.5 * gain, (name, rate)


def test_readme_excerpt(built_fmus):
    """The Python excerpt of the README's "Using the FMUs from fmpy" section runs as shown."""
    readme = (ROOT / "README.md").read_text()
    section = readme.split("## Using the FMUs from fmpy", 1)[1]
    code = section.split("```python\n", 1)[1].split("```", 1)[0]
    assert 10 <= len(code.splitlines()) <= 20
    r = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    m = re.fullmatch(rf"after 5 s: x ({NUMBER}) m, y ({NUMBER}) m, z ({NUMBER}) m\n", r.stdout)
    assert m, r.stdout
    x, y, z = map(float, m.groups())
    # Banked 0.1 rad at hover thrust from hover at 20 m: it slides sideways (several
    # metres in 5 s) and sinks a little (the vertical thrust component is cos 0.1 < 1).
    assert abs(x) < 0.1 and abs(y) > 2.0 and 19.0 < z < 20.0, (x, y, z)
