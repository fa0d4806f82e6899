"""A tracking and a servo scenario defined as functions of time, shared by the log writers
(write_foxglove_sdk_log.py, write_mcap_log.py) and by the independent expected-value
computation in test_analyzer.py. Frames: world x east, y north, z up; camera optical frame
(+x right, +y down, +z forward). Times: log time = k * DT_NS nanoseconds, k = 0..STEPS."""

import math

import numpy as np

DT_NS = 100_000_000  # 0.1 s
STEPS = 200  # 20 s
WIDTH, HEIGHT = 640, 480
FX = FY = 400.0
CX, CY = 320.0, 240.0
# Vehicle → camera: looking down the body -z axis, image right = body x (rotation by pi about x).
MOUNT_Q = (1.0, 0.0, 0.0, 0.0)  # x, y, z, w
TARGETS = [(1, "walk"), (2, "bike"), (3, "car")]
REJECT_FROM_S = 12.0  # target 3 is rejected by the "tracker" from this time on


def vehicle(t):
    """Position (m) and attitude quaternion (x, y, z, w) at t (s): flying east at 2 m/s at
    30 m with a slow roll oscillation of 5 degrees."""
    roll = math.radians(5.0) * math.sin(0.5 * t)
    return (2.0 * t, 0.0, 30.0), (math.sin(roll / 2), 0.0, 0.0, math.cos(roll / 2))


def target(i, t):
    """Position of target i at t, or None when not present."""
    if i == 1:
        return (2.0 * t + 3.0 * math.sin(0.3 * t), 5.0, 0.0)  # follows the vehicle
    if i == 2:
        return (10.0, -8.0 + 0.5 * t, 0.0)  # fixed east: left behind after a while
    if i == 3:
        return (2.0 * t + 30.0 - 2.5 * t, 0.0, 0.0) if t >= 3.0 else None  # appears at 3 s
    raise ValueError(i)


def quat_matrix(q):
    x, y, z, w = q
    n = math.sqrt(x * x + y * y + z * z + w * w)
    x, y, z, w = x / n, y / n, z / n, w / n
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def in_view(p_world, cam_pos, r_world_cam, fx, fy, cx, cy, width, height, margin=0.0):
    """The in-view rule: camera-frame z > 0 and the pixel inside the image shrunk by margin."""
    pc = r_world_cam.T @ (np.asarray(p_world, float) - np.asarray(cam_pos, float))
    if not pc[2] > 0:
        return False
    u = fx * pc[0] / pc[2] + cx
    v = fy * pc[1] / pc[2] + cy
    return margin <= u <= width - margin and margin <= v <= height - margin


def expected_tracking(grace_s=0.0):
    """Per-target retention, rejected fraction and the all-in-view fraction of the scenario,
    computed directly from the functions above (no log involved)."""
    r_mount = quat_matrix(MOUNT_Q)
    stats = {i: [0, 0, 0] for i, _ in TARGETS}  # samples, in view, rejected
    since = {}
    all_in = n_tracked_samples = 0
    for k in range(STEPS + 1):
        t = k * DT_NS * 1e-9
        p, q = vehicle(t)
        r_wc = quat_matrix(q) @ r_mount
        all_ok, any_tracked = True, False
        for i, _ in TARGETS:
            pos = target(i, t)
            if pos is None:
                since.pop(i, None)
                continue
            since.setdefault(i, t)
            if t - since[i] < grace_s - 1e-9:
                continue
            inside = in_view(pos, p, r_wc, FX, FY, CX, CY, WIDTH, HEIGHT)
            rejected = i == 3 and t >= REJECT_FROM_S - 1e-9
            s = stats[i]
            s[0] += 1
            s[1] += inside
            s[2] += rejected
            if not rejected:
                any_tracked = True
                all_ok &= inside
        if any_tracked:
            n_tracked_samples += 1
            all_in += all_ok
    return {
        "targets": {i: (s[1] / s[0], s[2] / s[0]) for i, s in stats.items() if s[0]},
        "all_in_view_fraction": all_in / n_tracked_samples,
    }


# Servo: known exponentials.
K_V, K_W = 0.6, 1.5
E_V0, E_W0 = 0.9, 0.4


def servo_errors(t):
    return E_V0 * math.exp(-K_V * t), E_W0 * math.exp(-K_W * t)
