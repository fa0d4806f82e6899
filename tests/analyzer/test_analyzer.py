"""The analyzer against logs written by other tools: the Foxglove Python SDK, the Python
`mcap` writer, ROS 2 rosbag2 test bags and a real PX4 flight converted by the Foxglove SDK.
Expected values are computed here independently (numpy, the Python mcap reader)."""

import csv
import json
import math
from pathlib import Path

import numpy as np
import pytest
from mcap.reader import make_reader
from mcap_protobuf.decoder import DecoderFactory

import scenario as sc
from conftest import FIXTURES, write_with

# MCAP files written by other tools (rosbag2 test bags, the Foxglove SDK), in fixtures/logs/.
LOGS = sorted((FIXTURES / "logs").glob("*/*.mcap"))
assert LOGS, "no MCAP file in fixtures/logs"  # an empty list would skip the tests below


def analyze_json(uavtrack, *args):
    p = uavtrack("analyze", "--json", *args)
    assert "panicked" not in p.stderr, p.stderr
    return p, (json.loads(p.stdout) if p.stdout.strip() else None)


def check_tracking(report, expected):
    t = report["tracking"]
    got = {x["id"]: x for x in t["targets"]}
    assert set(got) == set(expected["targets"])
    for i, (ret, rej) in expected["targets"].items():
        assert got[i]["retention"] == pytest.approx(ret, abs=1e-12), i
        assert got[i]["rejected_fraction"] == pytest.approx(rej, abs=1e-12), i
    assert t["all_in_view_fraction"] == pytest.approx(expected["all_in_view_fraction"], abs=1e-12)
    # The scenario is not trivial: one target leaves the view for a while.
    assert min(r for r, _ in expected["targets"].values()) < 0.95
    for key in ("mean_retention", "min_retention", "altitude_ratio_mean"):
        assert t[key] is not None
    assert t["altitude_m"]["mean"] == pytest.approx(30.0)


def test_foxglove_sdk_log_is_analyzed_correctly(uavtrack, tmp_path):
    log = tmp_path / "sdk.mcap"
    write_with("write_foxglove_sdk_log.py", log)
    # The SDK wrote protobuf for its well-known types: the analyzer must decode them dynamically.
    with open(log, "rb") as f:
        encodings = {c.topic: c.message_encoding for c in make_reader(f).get_summary().channels.values()}
    assert encodings["/vehicle/pose"] == "protobuf" and encodings["/targets/truth"] == "json"
    p, r = analyze_json(uavtrack, log, "--grace", "0")
    assert p.returncode == 0, p.stderr
    check_tracking(r, sc.expected_tracking(grace_s=0.0))
    assert r["servo"] is None
    # With the default 2 s grace the independent computation still agrees.
    p, r = analyze_json(uavtrack, log)
    check_tracking(r, sc.expected_tracking(grace_s=2.0))


def test_python_mcap_log_is_analyzed_correctly(uavtrack, tmp_path):
    log = tmp_path / "py.mcap"
    write_with("write_mcap_log.py", log)
    p, r = analyze_json(uavtrack, log, "--grace", "0", "--tracking", "--servo")
    assert p.returncode == 0, p.stderr
    check_tracking(r, sc.expected_tracking(grace_s=0.0))
    s = r["servo"]
    assert s["translation"]["rate_per_s"] == pytest.approx(sc.K_V, rel=0.01)
    assert s["rotation"]["rate_per_s"] == pytest.approx(sc.K_W, rel=0.01)
    assert s["translation"]["gain_per_s"] == sc.K_V
    assert s["rotation"]["gain_per_s"] == sc.K_W
    assert s["pixel_rms_final_px"] == pytest.approx(30.0 * math.exp(-sc.K_V * 20.0), rel=1e-9)
    assert s["converged"] is True
    c = r["tracking"]["controller"]
    assert c["steps"] == sc.STEPS + 1 and c["saturated_fraction"] == pytest.approx(21 / 201)
    # The contract keys of docs/analyzer.md are all there.
    for path in [
        "tracking.all_in_view_fraction", "tracking.mean_retention", "tracking.min_retention",
        "tracking.altitude_m.mean", "tracking.altitude_ratio_mean",
        "servo.translation.rate_per_s", "servo.translation.gain_per_s",
        "servo.rotation.rate_per_s", "servo.rotation.gain_per_s",
        "servo.pixel_rms_final_px", "servo.converged",
    ]:
        node = r
        for k in path.split("."):
            node = node[k]
    for t in r["tracking"]["targets"]:
        assert {"id", "kind", "retention", "rejected_fraction", "exits", "longest_gap_s"} <= set(t)
    # Tables: one row per log, one per target.
    out = tmp_path / "runs.csv"
    p = uavtrack("analyze", log, log, "--grace", "0", "--csv", out)
    assert p.returncode == 0, p.stderr
    rows = list(csv.DictReader(open(out)))
    assert len(rows) == 2
    assert float(rows[0]["tracking_mean_retention"]) == pytest.approx(r["tracking"]["mean_retention"])
    trows = list(csv.DictReader(open(tmp_path / "runs_targets.csv")))
    assert len(trows) == 6
    p = uavtrack("analyze", log, "--parquet", tmp_path / "runs.parquet", "--plots", tmp_path / "plots")
    assert p.returncode == 0, p.stderr
    assert (tmp_path / "runs.parquet").read_bytes()[:4] == b"PAR1"
    for name in ("retention", "altitude", "ground_track", "servo_decay"):
        for ext in ("png", "svg"):
            f = tmp_path / "plots" / f"py_{name}.{ext}"
            assert f.stat().st_size > 1000, f


def python_counts(path):
    """Channels and message counts as the Python mcap reader sees them (counting messages)."""
    with open(path, "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        counts = {}
        for schema, channel, message in reader.iter_messages():
            counts[channel.id] = counts.get(channel.id, 0) + 1
        chans = {
            c.id: (c.topic, c.message_encoding, summary.schemas[c.schema_id].name if c.schema_id else "")
            for c in summary.channels.values()
        }
        meta = len(summary.metadata_indexes)
        att = len(summary.attachment_indexes)
    return chans, counts, meta, att


@pytest.mark.parametrize("path", LOGS, ids=[p.name for p in LOGS])
@pytest.mark.parametrize("scan", [False, True], ids=["summary", "scan"])
def test_info_of_every_foreign_log_matches_the_python_reader(uavtrack, path, scan):
    chans, counts, meta, att = python_counts(path)
    p = uavtrack("info", "--json", path, *(["--scan"] if scan else []))
    assert p.returncode == 0, p.stderr
    info = json.loads(p.stdout)
    got = {c["id"]: c for c in info["channels"]}
    assert set(got) == set(chans)
    for cid, (topic, enc, schema) in chans.items():
        c = got[cid]
        assert (c["topic"], c["message_encoding"], c["schema_name"]) == (topic, enc, schema)
        assert c["message_count"] == counts.get(cid, 0), topic
        if enc == "cdr":  # ROS 2: decoded (tests/analyzer/test_ros2.py)
            assert c["decoder"] == "ros2" and c["fields"] is not None, c
        if enc == "wrong_format":
            assert c["decoder"] == "undecodable" and c["undecodable_reason"]
    assert info["message_count"] == sum(counts.values())
    assert len(info["metadata"]) == meta and len(info["attachments"]) == att
    assert info["source"] == ("scan" if scan else "summary")
    # The readable form lists every topic.
    text = uavtrack("info", path).stdout
    for topic, _, _ in chans.values():
        assert topic in text


@pytest.mark.parametrize("path", LOGS, ids=[p.name for p in LOGS])
def test_analyze_names_what_is_missing_without_panicking(uavtrack, path):
    p = uavtrack("analyze", path)
    assert "panicked" not in p.stderr and "RUST_BACKTRACE" not in p.stderr, p.stderr
    assert p.returncode == 1, (p.stdout, p.stderr)
    assert "what the file contains" in p.stderr
    p = uavtrack("analyze", "--tracking", "--json", path)
    assert p.returncode == 1
    r = json.loads(p.stdout)
    assert r["tracking"] is None and r["missing"], r
    assert any("/targets/truth" in m for m in r["missing"]), r["missing"]


PX4 = FIXTURES / "logs" / "px4" / "px4_events_foxglove_sdk.mcap"
FOV_DEG = (70.0, 50.0)


def px4_poses():
    """(log_time ns, position NED, quaternion x,y,z,w) of /px4/pose, decoded from protobuf."""
    out = []
    with open(PX4, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        start = reader.get_summary().statistics.message_start_time
        for _, ch, msg, dec in reader.iter_decoded_messages(topics=["/px4/pose"]):
            p, q = dec.pose.position, dec.pose.orientation
            out.append((msg.log_time, (p.x, p.y, p.z), (q.x, q.y, q.z, q.w)))
    return start, out


def slerp(qa, qb, s):
    qa, qb = np.array(qa, float), np.array(qb, float)
    qa /= np.linalg.norm(qa)
    qb /= np.linalg.norm(qb)
    d = float(qa @ qb)
    if d < 0:
        qb, d = -qb, -d
    if d > 0.9995:
        q = (1 - s) * qa + s * qb
    else:
        th = math.acos(min(1.0, d))
        q = (math.sin((1 - s) * th) * qa + math.sin(s * th) * qb) / math.sin(th)
    return q / np.linalg.norm(q)


def px4_expected(targets_rows, start, poses):
    """Independent retention: NED pose → ENU world, camera fixed to the body looking down
    (optical x = body forward, y = body right, z = body down in FRD), pinhole of the given
    fields of view on a 1000 px wide image."""
    h, v = (math.radians(a) for a in FOV_DEG)
    width = 1000.0
    fx = width / 2 / math.tan(h / 2)
    height = round(width * math.tan(v / 2) / math.tan(h / 2))
    fy = height / 2 / math.tan(v / 2)
    enu_from_ned = np.array([[0, 1, 0], [1, 0, 0], [0, 0, -1]], float)
    times = np.array([p[0] for p in poses])
    stats = {}
    for t_s, tid, x, y in targets_rows:
        tn = start + round(t_s * 1e9)
        i = int(np.searchsorted(times, tn, side="right"))
        if i == 0 or (i == len(times) and times[-1] != tn):
            continue
        a = poses[i - 1]
        if a[0] == tn:
            pos, q = np.array(a[1]), np.array(a[2])
        else:
            b = poses[i]
            s = (tn - a[0]) / (b[0] - a[0])
            pos = np.array(a[1]) + s * (np.array(b[1]) - np.array(a[1]))
            q = slerp(a[2], b[2], s)
        r_ned_frd = sc.quat_matrix(tuple(q))
        r_world_cam = enu_from_ned @ r_ned_frd  # camera axes = FRD axes
        cam = enu_from_ned @ pos
        inside = sc.in_view((x, y, 0.0), cam, r_world_cam, fx, fy, width / 2, height / 2, width, height)
        s_ = stats.setdefault(tid, [0, 0])
        s_[0] += 1
        s_[1] += inside
    return {tid: s[1] / s[0] for tid, s in stats.items()}


@pytest.mark.parametrize("pose_topic", ["/px4/pose", "/px4/pose_json"])
def test_px4_flight_retention_equals_an_independent_computation(uavtrack, tmp_path, pose_topic):
    start, poses = px4_poses()
    # Ground targets near the flight path (the vehicle climbs to ~2 m above its take-off point):
    # a few static ones around the take-off point and one walking through, sampled at 5 Hz.
    rows = []
    for k in range(0, 156):
        t = k * 0.2
        for tid, (x, y) in enumerate([(0.0, 0.0), (0.6, 0.2), (-0.4, 0.9), (1.5, -1.2)], start=1):
            rows.append((t, tid, x, y))
        rows.append((t, 9, -3.0 + 0.2 * t, 0.3))
    path = tmp_path / "targets.csv"
    with open(path, "w") as f:
        f.write("t_s,target_id,x_m,y_m,kind\n")
        for t, tid, x, y in rows:
            f.write(f"{t!r},{tid},{x!r},{y!r},{'walk'}\n")
    p, r = analyze_json(
        uavtrack, PX4, "--pose-topic", pose_topic, "--frame-convention", "ned", "--targets-csv", path,
        "--camera-fov-deg", f"{FOV_DEG[0]},{FOV_DEG[1]}", "--camera-mount", "body", "--grace", "0",
    )
    assert p.returncode == 0, p.stderr
    expected = px4_expected(rows, start, poses)
    got = {t["id"]: t["retention"] for t in r["tracking"]["targets"]}
    assert got.keys() == expected.keys()
    for tid, ret in expected.items():
        assert got[tid] == pytest.approx(ret, abs=1e-12), tid
    # Not a degenerate case: some targets are seen part of the time only.
    assert any(0.05 < v < 0.95 for v in expected.values()), expected
    assert r["tracking"]["sources"]["frame_convention"] == "ned"
