"""The exported tracking loop in an independent SSP master, Ecos (ecospy; a C++ engine that
reads SSP 1.0 itself), FMI 3.0 and 2.0:

- Ecos loads `uavtrack export-ssp tracking-gimbaled` (60 s) as it is — FMUs, connectors,
  connections and the parameter set from the .ssd — and steps it at 0.01 s;
- from Ecos's outputs alone (vehicle position, targets' true positions) every target is in
  view of the gimbaled nadir camera (60° square field of view: |x_t − x| / z ≤ tan 30° and
  the same in y, the rule of tests/fmu/test_closed_loop.py) in ≥ 95 % of the samples after
  10 s;
- Ecos's fixed-step algorithm steps every FMU from the outputs of the previous step (a
  Jacobi sweep: src/ecos/algorithm/fixed_step_algorithm.cpp steps all instances, then
  src/ecos/simulation.cpp transfers every connection): the vehicle trajectory equals, bit for
  bit, `uavtrack simulate SYS.ssp --stepping jacobi` of the same archive, and differs from
  the default Gauss–Seidel run (so the comparison can fail). Ecos accumulates its time
  (t + h in floating point) where the project's master uses n·h; the FMUs' outputs here do
  not depend on that rounding, and the equality shows it.
"""

import json
import math
import subprocess

import pytest
from mcap.reader import make_reader

ecospy = pytest.importorskip("ecospy")

H = 0.01
DURATION = 60.0
N = round(DURATION / H)
SCORE_AFTER = 10.0
TAN_HALF_FOV = math.tan(math.radians(30.0))
STATE = ["x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "vz_m_s"]


def vehicle_states(log):
    """The vehicle state of every sample of a full-rate log, from the raw JSON."""
    with open(log, "rb") as f:
        out = []
        for _, _, m in make_reader(f).iter_messages(topics=["/vehicle/state"]):
            d = json.loads(m.data)
            p, v = d["position_m"], d["velocity_m_s"]
            out.append([p["x"], p["y"], p["z"], v["x"], v["y"], v["z"]])
    return out


def run_ecos(ssp, parameter_set):
    from ecospy import EcosLib, EcosSimulation

    EcosLib.set_log_level("warn")
    sim = EcosSimulation(H, ssp_path=str(ssp))
    assert sim.init(parameter_set=parameter_set)
    n_slots = sim.get_integer("targets::count")
    states, in_view = [], []

    def sample():
        states.append([sim.get_real(f"vehicle::{v}") for v in STATE])
        x, y, z = states[-1][:3]
        ok = True
        for s in range(n_slots):
            if not sim.get_bool(f"targets::target[{s}].valid"):
                continue
            dx = sim.get_real(f"targets::target[{s}].x_m") - x
            dy = sim.get_real(f"targets::target[{s}].y_m") - y
            ok = ok and abs(dx) / z <= TAN_HALF_FOV and abs(dy) / z <= TAN_HALF_FOV
        in_view.append(ok)

    sample()
    for _ in range(N):
        sim.step(1)
        sample()
    t_end = sim.get_time()
    sim.terminate()
    sim.free()
    return states, in_view, n_slots, t_end


@pytest.mark.parametrize("fmi", ["3", "2"])
def test_ecos_runs_the_exported_loop_like_the_jacobi_master(uavtrack, tmp_path, fmi):
    ssp = tmp_path / "tg.ssp"
    subprocess.run([str(uavtrack), "export-ssp", "tracking-gimbaled", "--fmi", fmi,
                    "--set", f"duration_s={DURATION}", "--out", str(ssp)], check=True, capture_output=True)
    states, in_view, n_slots, t_end = run_ecos(ssp, "tracking-gimbaled")
    assert n_slots == 5 and len(states) == N + 1
    assert abs(t_end - DURATION) < 1e-9
    scored = in_view[round(SCORE_AFTER / H) + 1:]
    fraction = sum(scored) / len(scored)
    assert fraction >= 0.95, f"all targets in view {fraction:.3f} of the time after {SCORE_AFTER} s"

    logs = {}
    for stepping in ["jacobi", "gauss-seidel"]:
        logs[stepping] = tmp_path / f"{stepping}.mcap"
        subprocess.run([str(uavtrack), "simulate", str(ssp), "--stepping", stepping, "--full-rate",
                        "--out", str(logs[stepping])], check=True, capture_output=True)
    jacobi = vehicle_states(logs["jacobi"])
    assert len(jacobi) == N + 1
    first = next((i for i, (a, b) in enumerate(zip(states, jacobi)) if a != b), None)
    assert first is None, f"first difference at t = {first * H} s: Ecos {states[first]}, ours {jacobi[first]}"
    gauss_seidel = vehicle_states(logs["gauss-seidel"])
    assert gauss_seidel != states, "the default order must differ from Ecos's (else this test could not fail)"
