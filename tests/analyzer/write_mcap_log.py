"""Writes a log with the Python `mcap` writer (not the project's recorder): every message
JSON-encoded with a minimal jsonschema, the same tracking scenario as the Foxglove SDK
script, plus servo errors with known exponentials and servo features.
Usage: write_mcap_log.py OUT.mcap"""

import json
import sys

from mcap.writer import CompressionType, Writer

import scenario as sc


def main(out):
    with open(out, "wb") as f:
        w = Writer(f, compression=CompressionType.LZ4, chunk_size=64 * 1024)
        w.start(profile="", library="test-python-mcap")
        ch = {}
        for topic, schema in [
            ("/vehicle/pose", "foxglove.PoseInFrame"),
            ("/tf", "foxglove.FrameTransforms"),
            ("/camera/calibration", "foxglove.CameraCalibration"),
            ("/targets/truth", "uavtrack.Targets"),
            ("/tracker/status", "uavtrack.TrackerStatus"),
            ("/servo/state", "uavtrack.ServoState"),
            ("/servo/features", "uavtrack.ServoFeatures"),
        ]:
            sid = w.register_schema(
                name=schema,
                encoding="jsonschema",
                data=json.dumps({"title": schema, "type": "object"}).encode(),
            )
            ch[topic] = w.register_channel(topic=topic, message_encoding="json", schema_id=sid)

        def put(topic, ns, msg):
            w.add_message(ch[topic], log_time=ns, data=json.dumps(msg).encode(), publish_time=ns)

        w.add_metadata("uavtrack.run", {"scenario_name": "python-mcap-test", "seed": "0"})
        for k in range(sc.STEPS + 1):
            ns = k * sc.DT_NS
            t = ns * 1e-9
            stamp = {"sec": ns // 10**9, "nsec": ns % 10**9}
            p, q = sc.vehicle(t)
            qd = {"x": q[0], "y": q[1], "z": q[2], "w": q[3]}
            pd = {"x": p[0], "y": p[1], "z": p[2]}
            put("/vehicle/pose", ns, {"timestamp": stamp, "frame_id": "world", "pose": {"position": pd, "orientation": qd}})
            m = sc.MOUNT_Q
            put(
                "/tf",
                ns,
                {
                    "transforms": [
                        {"timestamp": stamp, "parent_frame_id": "world", "child_frame_id": "vehicle", "translation": pd, "rotation": qd},
                        {
                            "timestamp": stamp,
                            "parent_frame_id": "vehicle",
                            "child_frame_id": "camera",
                            "translation": {"x": 0, "y": 0, "z": 0},
                            "rotation": {"x": m[0], "y": m[1], "z": m[2], "w": m[3]},
                        },
                    ]
                },
            )
            if k == 0:
                put(
                    "/camera/calibration",
                    ns,
                    {"width": sc.WIDTH, "height": sc.HEIGHT, "K": [sc.FX, 0, sc.CX, 0, sc.FY, sc.CY, 0, 0, 1]},
                )
            targets = []
            for slot, (i, kind) in enumerate(sc.TARGETS):
                pos = sc.target(i, t)
                targets.append(
                    {"slot": slot, "id": i, "kind": kind, "valid": pos is not None,
                     "x_m": pos[0] if pos else 0.0, "y_m": pos[1] if pos else 0.0, "z_m": 0.0,
                     "vx_m_s": 0.0, "vy_m_s": 0.0}
                )
            put("/targets/truth", ns, {"timestamp": stamp, "frame_id": "world", "targets": targets})
            rejected = [3] if t >= sc.REJECT_FROM_S - 1e-9 else []
            put(
                "/tracker/status",
                ns,
                {"timestamp": stamp, "rejected_ids": rejected, "tracked_ids": [1, 2], "z_required_m": 25.0,
                 "reference_m": {"x": 0, "y": 0, "z": 0}, "band": 0, "predicted_in_view_ids": [],
                 "mpc_status": 0, "mpc_status_text": "ok", "active_constraints": 0, "fallback_count": 0,
                 "rejection_events": 1 if rejected else 0, "wind_estimate_m_s": {"x": 0, "y": 0, "z": 0},
                 "roll_cmd_rad": 0, "pitch_cmd_rad": 0, "thrust_cmd": 1, "saturated": k % 10 == 0},
            )
            ev, ew = sc.servo_errors(t)
            put(
                "/servo/state",
                ns,
                {"timestamp": stamp, "e_v": {"x": ev, "y": 0, "z": 0}, "e_v_norm": ev,
                 "e_wn_rad": {"x": 0, "y": ew, "z": 0}, "e_wn_norm_rad": ew,
                 "v_c_m_s": {"x": 0, "y": 0, "z": 0}, "w_c_rad_s": {"x": 0, "y": 0, "z": 0},
                 "k_v": sc.K_V, "k_w": sc.K_W, "z1_hat_m": 1.0, "status": 0, "status_text": "ok",
                 "homography_status": 0, "live_h_condition": 1.0, "desired_h_condition": 1.0,
                 "live_solutions": 2, "live_valid_solutions": 1, "desired_solutions": 2,
                 "desired_valid_solutions": 1, "live_pure_rotation": False},
            )
            d = 30.0 * ev / sc.E_V0
            put(
                "/servo/features",
                ns,
                {"timestamp": stamp, "features": [
                    {"index": j, "u_px": 100.0 * (j + 1) + d, "v_px": 50.0, "desired_u_px": 100.0 * (j + 1),
                     "desired_v_px": 50.0, "reference_u_px": 0, "reference_v_px": 0, "in_front": True, "in_image": True}
                    for j in range(4)
                ]},
            )
        w.finish()


if __name__ == "__main__":
    main(sys.argv[1])
