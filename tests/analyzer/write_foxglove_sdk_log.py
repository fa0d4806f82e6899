"""Writes a tracking log with the Foxglove Python SDK (not the project's recorder):
protobuf-encoded foxglove.PoseInFrame, foxglove.FrameTransforms and
foxglove.CameraCalibration from the SDK's own channels, and JSON channels (the SDK's
generic Channel with a JSON schema) for the project's uavtrack.Targets and
uavtrack.TrackerStatus. Usage: write_foxglove_sdk_log.py OUT.mcap"""

import sys

import foxglove
from foxglove.channels import (
    CameraCalibrationChannel,
    FrameTransformsChannel,
    PoseInFrameChannel,
)
from foxglove.messages import (
    CameraCalibration,
    FrameTransform,
    FrameTransforms,
    Pose,
    PoseInFrame,
    Quaternion,
    Timestamp,
    Vector3,
)

import scenario as sc

TARGETS_SCHEMA = {
    "title": "uavtrack.Targets",
    "type": "object",
    "properties": {
        "timestamp": {"type": "object"},
        "frame_id": {"type": "string"},
        "targets": {"type": "array", "items": {"type": "object"}},
    },
}
STATUS_SCHEMA = {
    "title": "uavtrack.TrackerStatus",
    "type": "object",
    "properties": {"rejected_ids": {"type": "array", "items": {"type": "integer"}}},
}


def ts(ns):
    return Timestamp(sec=ns // 1_000_000_000, nsec=ns % 1_000_000_000)


def quat(q):
    return Quaternion(x=q[0], y=q[1], z=q[2], w=q[3])


def main(out):
    with foxglove.open_mcap(out, allow_overwrite=True):
        pose_ch = PoseInFrameChannel("/vehicle/pose")
        tf_ch = FrameTransformsChannel("/tf")
        cal_ch = CameraCalibrationChannel("/camera/calibration")
        truth_ch = foxglove.Channel("/targets/truth", schema=TARGETS_SCHEMA)
        status_ch = foxglove.Channel("/tracker/status", schema=STATUS_SCHEMA)
        for k in range(sc.STEPS + 1):
            ns = k * sc.DT_NS
            t = ns * 1e-9
            p, q = sc.vehicle(t)
            pose = Pose(position=Vector3(x=p[0], y=p[1], z=p[2]), orientation=quat(q))
            pose_ch.log(PoseInFrame(timestamp=ts(ns), frame_id="world", pose=pose), log_time=ns)
            tf_ch.log(
                FrameTransforms(
                    transforms=[
                        FrameTransform(
                            timestamp=ts(ns),
                            parent_frame_id="world",
                            child_frame_id="vehicle",
                            translation=Vector3(x=p[0], y=p[1], z=p[2]),
                            rotation=quat(q),
                        ),
                        FrameTransform(
                            timestamp=ts(ns),
                            parent_frame_id="vehicle",
                            child_frame_id="camera",
                            translation=Vector3(x=0.0, y=0.0, z=-0.1),
                            rotation=quat(sc.MOUNT_Q),
                        ),
                    ]
                ),
                log_time=ns,
            )
            if k == 0:
                cal_ch.log(
                    CameraCalibration(
                        timestamp=ts(ns),
                        frame_id="camera",
                        width=sc.WIDTH,
                        height=sc.HEIGHT,
                        distortion_model="plumb_bob",
                        D=[0.0] * 5,
                        K=[sc.FX, 0.0, sc.CX, 0.0, sc.FY, sc.CY, 0.0, 0.0, 1.0],
                        R=[1.0, 0, 0, 0, 1.0, 0, 0, 0, 1.0],
                        P=[sc.FX, 0.0, sc.CX, 0.0, 0.0, sc.FY, sc.CY, 0.0, 0.0, 0.0, 1.0, 0.0],
                    ),
                    log_time=ns,
                )
            targets = []
            for slot, (i, kind) in enumerate(sc.TARGETS):
                pos = sc.target(i, t)
                targets.append(
                    {
                        "slot": slot,
                        "id": i,
                        "kind": kind,
                        "valid": pos is not None,
                        "x_m": pos[0] if pos else 0.0,
                        "y_m": pos[1] if pos else 0.0,
                        "z_m": pos[2] if pos else 0.0,
                        "vx_m_s": 0.0,
                        "vy_m_s": 0.0,
                    }
                )
            truth_ch.log(
                {"timestamp": {"sec": ns // 10**9, "nsec": ns % 10**9}, "frame_id": "world", "targets": targets},
                log_time=ns,
            )
            rejected = [3] if t >= sc.REJECT_FROM_S - 1e-9 else []
            status_ch.log({"rejected_ids": rejected, "tracked_ids": [1, 2]}, log_time=ns)


if __name__ == "__main__":
    main(sys.argv[1])
