#!/usr/bin/env python3
"""Homography visual servoing with the uavtrack FMUs, co-simulated from Python with fmpy.

Teach by showing (Mehta & Dixon): a teach camera records the desired images, and the
servo drives a live camera so that its image converges to them. Three FMI 3.0
Co-Simulation instances (two of camera.fmu, one of servo.fmu), wired by this script:

    teach camera (mode teach) ──desired pixels p_d, rates, reference p*──▶ servo
    servo ──linear and angular velocity v_c, w_c──▶ live camera (mode servo)
    live camera ──live pixels p, visibility flags──▶ servo

The servo's inputs carry the camera outputs' names one to one (feature[i].u_px of the
live camera → feature[i].u_px of the servo; feature[i].* of the teach camera →
desired[i].*). The script prints the translation error ‖ê_v‖ and the rotation error
‖ẽ_ωn‖, which decay exponentially at the gains k_v and k_w with exact calibration.

Build the FMUs first (`cargo xtask fmu`), then, from the repository root:

    .venv/bin/python examples/fmpy_servo.py
    .venv/bin/python examples/fmpy_servo.py --uncalibrated --duration 15

Every variable used here is documented in docs/fmus.md.
"""

import argparse
import math
import shutil
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi3 import FMU3Slave

STEP_S = 0.01  # communication step of all three instances
PRINT_EVERY_S = 1.0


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


def intrinsics(prefix, fx, fy, cx, cy):
    """Camera intrinsics as parameters: focal lengths and principal point, px."""
    return {f"{prefix}fx_px": fx, f"{prefix}fy_px": fy, f"{prefix}cx_px": cx, f"{prefix}cy_px": cy}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fmu-dir", type=Path, default=Path("target/fmu/fmi3"),
                        help="folder with camera.fmu and servo.fmu")
    parser.add_argument("--duration", type=float, default=10.0, help="simulated time, s")
    parser.add_argument("--k-v", type=float, default=1.0, help="translation gain, 1/s")
    parser.add_argument("--k-w", type=float, default=1.0, help="rotation gain, 1/s")
    parser.add_argument("--uncalibrated", action="store_true",
                        help="teach and live cameras differ, and the servo's guesses of both "
                             "are off by 20 %% in focal length and 10 px in principal point")
    args = parser.parse_args()
    missing = [n for n in ("camera", "servo") if not (args.fmu_dir / f"{n}.fmu").is_file()]
    if missing:
        parser.error(f"no {', '.join(missing)} FMU in {args.fmu_dir} (build them with `cargo xtask fmu`)")

    teach_camera = CoSimFmu(args.fmu_dir / "camera.fmu", "teach")
    live_camera = CoSimFmu(args.fmu_dir / "camera.fmu", "live")
    servo = CoSimFmu(args.fmu_dir / "servo.fmu", "servo")

    # Parameters: everything not set here keeps the default of docs/fmus.md. The teach
    # camera sits at the reference pose F*; the live camera starts off it (its default
    # initial offset and rotation).
    teach, live, guesses = {}, {}, {}
    if args.uncalibrated:
        teach = intrinsics("", 700.0, 720.0, 310.0, 250.0)  # A_d, true
        live = intrinsics("", 820.0, 790.0, 325.0, 238.0)  # A, true
        guesses = {**intrinsics("a_d_hat_", 700.0 * 0.8, 720.0 * 0.8, 300.0, 260.0),
                   **intrinsics("a_hat_", 820.0 * 1.2, 790.0 * 1.2, 335.0, 228.0)}
    teach_camera.initialize(mode="teach", **teach)
    live_camera.initialize(mode="servo", **live)
    servo.initialize(k_v=args.k_v, k_w=args.k_w, **guesses)

    slots = range(sum(1 for name in servo.variables if name.startswith("feature[") and name.endswith("].u_px")))
    pixel = ("u_px", "v_px")
    pixel_and_rate = ("u_px", "v_px", "du_px_s", "dv_px_s")
    flags = ("in_front", "in_image")
    # teach camera → servo: its images are the servo's desired and reference images.
    teach_out = teach_camera.refs([f"{a}[{i}].{f}" for a, fs in (("feature", pixel_and_rate), ("reference", pixel))
                                   for i in slots for f in fs])
    servo_teach_in = servo.refs([f"{a}[{i}].{f}" for a, fs in (("desired", pixel_and_rate), ("reference", pixel))
                                 for i in slots for f in fs])
    # live camera → servo: same names on both sides.
    live_pixels = [f"feature[{i}].{f}" for i in slots for f in pixel]
    live_flags = [f"feature[{i}].{f}" for i in slots for f in flags]
    live_out, live_flags_out = live_camera.refs(live_pixels), live_camera.refs(live_flags)
    servo_live_in, servo_flags_in = servo.refs(live_pixels), servo.refs(live_flags)
    # servo → live camera: the velocity command, same names on both sides.
    twist = [f"v_c_{a}_m_s" for a in "xyz"] + [f"w_c_{a}_rad_s" for a in "xyz"]
    servo_twist, camera_twist = servo.refs(twist), live_camera.refs(twist)
    servo_errors = servo.refs(["e_v_norm", "e_wn_norm_rad"])
    servo_status = servo.refs(["status"])

    n_steps = round(args.duration / STEP_S)
    print_every = round(PRINT_EVERY_S / STEP_S)
    first = last = None
    print(f"{'t [s]':>7} {'|e_v|':>11} {'|e_wn| [rad]':>13} {'status':>7}")
    for k in range(n_steps + 1):
        t = k * STEP_S
        # 1. Both cameras' outputs at t go to the servo.
        servo.fmu.setFloat64(servo_teach_in, teach_camera.fmu.getFloat64(teach_out))
        servo.fmu.setFloat64(servo_live_in, live_camera.fmu.getFloat64(live_out))
        servo.fmu.setBoolean(servo_flags_in, live_camera.fmu.getBoolean(live_flags_out))
        # 2. The servo steps: its outputs are the command for [t, t + step) and the
        #    errors at t.
        servo.step(STEP_S)
        e_v, e_wn = servo.fmu.getFloat64(servo_errors)
        status = servo.fmu.getInt32(servo_status)[0]
        if k == 0:
            first = (e_v, e_wn)
        last = (e_v, e_wn)
        if k % print_every == 0 or k == n_steps:
            print(f"{t:7.2f} {e_v:11.3e} {e_wn:13.3e} {status:7d}")
        if k == n_steps:
            break
        # 3. The command goes to the live camera; both cameras advance to t + step.
        live_camera.fmu.setFloat64(camera_twist, servo.fmu.getFloat64(servo_twist))
        live_camera.step(STEP_S)
        teach_camera.step(STEP_S)

    for fmu in (teach_camera, live_camera, servo):
        fmu.close()
    if args.duration > 0:
        for name, e0, e1, gain in (("|e_v| ", first[0], last[0], args.k_v),
                                   ("|e_wn|", first[1], last[1], args.k_w)):
            rate = math.log(e0 / e1) / args.duration if e0 > 0 and e1 > 0 else float("nan")
            print(f"{name} decayed from {e0:.3e} to {e1:.3e}: mean rate {rate:.3f} /s (gain {gain:g} /s)")


if __name__ == "__main__":
    main()
