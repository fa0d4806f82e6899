#!/usr/bin/env python3
"""Multi-target tracking with the uavtrack FMUs, co-simulated from Python with fmpy.

Three FMI 3.0 Co-Simulation FMUs, wired by this script (it is the master):

    targets ──measurements──▶ tracker ──roll, pitch, thrust commands──▶ multirotor
                                 ▲                                          │
                                 └──────────── vehicle state ───────────────┘

- targets: five synthetic walkers roaming within 20 m of the origin, measured at 5 Hz;
- tracker: the tracking controller (gimbaled nadir camera, 60° square field of view),
  which picks the lowest altitude keeping every target in view and flies there by MPC;
- multirotor: the vehicle, starting in hover at 20 m, in a constant wind.

Build the FMUs first (`cargo xtask fmu`), then, from the repository root:

    .venv/bin/python examples/fmpy_tracking.py
    .venv/bin/python examples/fmpy_tracking.py --duration 120 --fmu-dir target/fmu/fmi3

Every variable used here is documented in docs/fmus.md.
"""

import argparse
import math
import shutil
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi3 import FMU3Slave

STEP_S = 0.01  # communication step of all three FMUs
PRINT_EVERY_S = 10.0


class CoSimFmu:
    """One FMI 3.0 Co-Simulation instance whose variables are addressed by name."""

    def __init__(self, path, instance_name):
        self.md = read_model_description(str(path))
        self.unzip_dir = extract(str(path))
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.fmu = FMU3Slave(
            guid=self.md.guid,
            unzipDirectory=self.unzip_dir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=instance_name,
        )
        self.fmu.instantiate()
        self.steps_done = 0

    def refs(self, names):
        """Value references of the named variables (one FMI call can move them all)."""
        return [self.variables[n].valueReference for n in names]

    def initialize(self, **parameters):
        """Sets parameters by name, then runs the FMU's initialization at t = 0."""
        setters = {
            "Float64": self.fmu.setFloat64,
            "Int32": self.fmu.setInt32,
            "Boolean": self.fmu.setBoolean,
            "String": self.fmu.setString,
        }
        for name, value in parameters.items():
            setters[self.variables[name].type](self.refs([name]), [value])
        self.fmu.enterInitializationMode(startTime=0.0)
        self.fmu.exitInitializationMode()

    def step(self, h):
        """Advances from t = n·h to (n + 1)·h (time as a multiple of h, not a running sum)."""
        self.fmu.doStep(currentCommunicationPoint=self.steps_done * h, communicationStepSize=h)
        self.steps_done += 1

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.unzip_dir, ignore_errors=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fmu-dir", type=Path, default=Path("target/fmu/fmi3"),
                        help="folder with targets.fmu, tracker.fmu, multirotor.fmu")
    parser.add_argument("--duration", type=float, default=60.0, help="simulated time, s")
    parser.add_argument("--walkers", type=int, default=5, help="number of targets (1 to 16)")
    parser.add_argument("--wind", type=float, nargs=2, default=(2.0, 1.0), metavar=("EAST", "NORTH"),
                        help="constant wind on the vehicle, m/s")
    parser.add_argument("--settle", type=float, default=10.0,
                        help="samples before this time (the initial climb) are not scored, s")
    args = parser.parse_args()
    missing = [n for n in ("targets", "tracker", "multirotor") if not (args.fmu_dir / f"{n}.fmu").is_file()]
    if missing:
        parser.error(f"no {', '.join(missing)} FMU in {args.fmu_dir} (build them with `cargo xtask fmu`)")

    targets = CoSimFmu(args.fmu_dir / "targets.fmu", "targets")
    tracker = CoSimFmu(args.fmu_dir / "tracker.fmu", "tracker")
    vehicle = CoSimFmu(args.fmu_dir / "multirotor.fmu", "vehicle")

    # Parameters: everything not set here keeps the default of docs/fmus.md.
    targets.initialize(source="synthetic", kind="walk", count=args.walkers, seed=42)
    tracker.initialize(camera="gimbaled")
    vehicle.initialize(wind_x_m_s=args.wind[0], wind_y_m_s=args.wind[1], wind_z_m_s=0.0)

    # The tracker has a fixed number of target slots; slot i of the targets FMU feeds
    # slot i of the tracker.
    slots = range(sum(1 for name in tracker.variables if name.endswith("].id")))
    state_names = ["x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "vz_m_s", "roll_rad", "pitch_rad", "thrust"]
    command_names = ["roll_cmd_rad", "pitch_cmd_rad", "thrust_cmd"]
    measurement_names = [f"target[{i}].{f}" for i in slots for f in ("x_meas_m", "y_meas_m", "t_meas_s")]
    id_names = [f"target[{i}].id" for i in slots]
    measured_names = [f"target[{i}].measured" for i in slots]

    vehicle_state = vehicle.refs(state_names)
    vehicle_command = vehicle.refs(command_names)
    targets_measurement = targets.refs(measurement_names)
    targets_id = targets.refs(id_names)
    targets_measured = targets.refs(measured_names)
    targets_valid = targets.refs([f"target[{i}].valid" for i in slots])
    targets_truth = targets.refs([f"target[{i}].{f}" for i in slots for f in ("x_m", "y_m")])
    tracker_inputs = tracker.refs(state_names + measurement_names)
    tracker_id = tracker.refs(id_names)
    tracker_measured = tracker.refs(measured_names)
    tracker_command = tracker.refs(command_names)
    tracker_z_required = tracker.refs(["z_required_m"])
    tracker_count = tracker.refs(["tracked_count"])
    tracker_in_view = tracker.refs([f"target[{i}].predicted_in_view" for i in slots])
    # Half field-of-view tangents, for an independent check with the true positions.
    fov = tracker.fmu.getFloat64(tracker.refs(["fov_x_rad", "fov_y_rad"]))
    tan_half = [math.tan(a / 2.0) for a in fov]

    n_steps = round(args.duration / STEP_S)
    print_every = round(PRINT_EVERY_S / STEP_S)
    scored = predicted_all = truly_all = 0
    print(f"{'t [s]':>7} {'altitude [m]':>13} {'required [m]':>13} {'tracked':>8}")
    for k in range(n_steps + 1):
        t = k * STEP_S
        # 1. Outputs at t: vehicle state and target measurements go to the tracker.
        state = vehicle.fmu.getFloat64(vehicle_state)
        tracker.fmu.setFloat64(tracker_inputs, state + targets.fmu.getFloat64(targets_measurement))
        tracker.fmu.setInt32(tracker_id, targets.fmu.getInt32(targets_id))
        tracker.fmu.setBoolean(tracker_measured, targets.fmu.getBoolean(targets_measured))
        # 2. The tracker steps first: it runs its controller when t is a sample time
        #    (every 0.2 s) and outputs the command for [t, t + step).
        if k < n_steps:
            tracker.step(STEP_S)

        # Score and print at t: are all valid targets in view?
        valid = targets.fmu.getBoolean(targets_valid)
        in_view = tracker.fmu.getBoolean(tracker_in_view)
        truth = targets.fmu.getFloat64(targets_truth)
        x, y, z = state[:3]
        truly = [
            z > 0 and abs(truth[2 * i] - x) <= z * tan_half[0] and abs(truth[2 * i + 1] - y) <= z * tan_half[1]
            for i in slots
        ]
        if t >= args.settle:
            scored += 1
            predicted_all += all(in_view[i] for i in slots if valid[i])
            truly_all += all(truly[i] for i in slots if valid[i])
        if k % print_every == 0 or k == n_steps:
            z_required = tracker.fmu.getFloat64(tracker_z_required)[0]
            count = tracker.fmu.getInt32(tracker_count)[0]
            print(f"{t:7.1f} {z:13.2f} {z_required:13.2f} {count:8d}")
        if k == n_steps:
            break

        # 3. The command goes to the vehicle; vehicle and targets advance to t + step.
        vehicle.fmu.setFloat64(vehicle_command, tracker.fmu.getFloat64(tracker_command))
        vehicle.step(STEP_S)
        targets.step(STEP_S)

    for fmu in (targets, tracker, vehicle):
        fmu.close()
    if scored:
        print(f"all valid targets predicted in view: {predicted_all / scored:.3f} "
              f"of {scored} samples (t >= {args.settle:g} s)")
        print(f"all valid targets truly in view:     {truly_all / scored:.3f} "
              f"of {scored} samples (true positions, nadir camera geometry)")


if __name__ == "__main__":
    main()
