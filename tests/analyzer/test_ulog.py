"""PX4 ULog: `uavtrack info`, `analyze` and `convert` of the two real flights of
fixtures/logs/px4/ against pyulog (an independent reader) and numpy."""

import hashlib
import json
import math

import jsonschema
import numpy as np
import pytest
from mcap.reader import make_reader
from pyulog import ULog

from conftest import FIXTURES
from test_analyzer import FOV_DEG, px4_expected, slerp

PX4_DIR = FIXTURES / "logs" / "px4"
ULOGS = [PX4_DIR / "sample_px4_events.ulg", PX4_DIR / "sample_log_small.ulg"]
FOXGLOVE_SCHEMAS = FIXTURES / "foxglove-jsonschema"


def info_json(uavtrack, path):
    p = uavtrack("info", "--json", path)
    assert p.returncode == 0 and "panicked" not in p.stderr, p.stderr
    return json.loads(p.stdout)


@pytest.mark.parametrize("path", ULOGS, ids=lambda p: p.name)
def test_info_equals_pyulog(uavtrack, path):
    info = info_json(uavtrack, path)
    u = ULog(str(path))
    assert info["format"] == "ulog" and info["read_error"] is None
    assert info["header_timestamp_us"] == u.start_timestamp
    # Topics with data: (name, multi_id) → count and fields (padding left out on both sides).
    got = {(t["name"], t["multi_id"]): t for t in info["topics"] if t["message_count"] > 0}
    want = {(d.name, d.multi_id): d for d in u.data_list}
    assert sorted(got) == sorted(want)
    for key, d in want.items():
        t = got[key]
        assert t["message_count"] == len(d.data["timestamp"]), key
        fields = [
            (f.field_name, f.type_str)
            for f in d.field_data
            if not f.field_name.split(".")[-1].startswith("_padding")
        ]
        assert [(f["name"], f["type"]) for f in t["fields"]] == fields, key
    # Parameters: names and values (floats are float32 values read as doubles by both).
    assert info["parameter_count"] == len(u.initial_parameters)
    assert info["parameters"].keys() == u.initial_parameters.keys()
    for k, v in u.initial_parameters.items():
        assert info["parameters"][k] == v, k
    assert [(c["name"], c["value"], c["timestamp_us"]) for c in info["changed_parameters"]] == [
        (k, v, t) for t, k, v in u.changed_parameters
    ]
    # Info key/values (strings and numbers).
    for k, v in u.msg_info_dict.items():
        if isinstance(v, (str, int, float)):
            assert info["info"][k] == v, k
    assert info["multi_info"].keys() == u.msg_info_multiple_dict.keys()
    # Logged text, dropouts.
    tagged = sum(len(v) for v in u.logged_messages_tagged.values())
    assert info["logged_message_count"] == len(u.logged_messages) + tagged
    assert info["tagged_logged_message_count"] == tagged
    assert [m["text"] for m in info["logged_messages"] if m["tag"] is None] == [
        m.message for m in u.logged_messages
    ]
    assert info["dropout_count"] == len(u.dropouts)
    assert info["dropout_total_ms"] == sum(d.duration for d in u.dropouts)
    # The text form names the same numbers.
    p = uavtrack("info", path)
    assert p.returncode == 0 and "vehicle_local_position" in p.stdout and "dropouts:" in p.stdout


def log_start_ns(u):
    """The log start of the analyzer's rule, from pyulog: the earliest data or logged-text
    timestamp, a time before the header timestamp counting as the header timestamp."""
    times = [max(int(d.data["timestamp"].min()), u.start_timestamp) for d in u.data_list]
    times += [max(m.timestamp, u.start_timestamp) for m in u.logged_messages]
    for v in u.logged_messages_tagged.values():
        times += [max(m.timestamp, u.start_timestamp) for m in v]
    return min(times) * 1000


def monotone(ts, *cols):
    """Samples whose timestamp is not below the previous kept one, with finite values."""
    keep, last = [], None
    for i, t in enumerate(ts):
        if last is not None and t < last:
            continue
        if not all(math.isfinite(float(c[i])) for c in cols):
            continue
        keep.append(i)
        last = t
    return keep


def ulog_poses(u):
    """Independent pose pairing: each vehicle_local_position sample with the vehicle_attitude
    slerped to its time (dropped outside the attitude span). (ns, NED position, q x,y,z,w)."""
    lp = u.get_dataset("vehicle_local_position", 0).data
    at = u.get_dataset("vehicle_attitude", 0).data
    qa = [at[f"q[{i}]"] for i in range(4)]
    ai = monotone(at["timestamp"], *qa)
    att_t = np.array([int(at["timestamp"][i]) for i in ai])
    att_q = []
    for i in ai:
        q = np.array([float(qa[1][i]), float(qa[2][i]), float(qa[3][i]), float(qa[0][i])])
        att_q.append(q / np.linalg.norm(q))
    out = []
    for i in monotone(lp["timestamp"], lp["x"], lp["y"], lp["z"]):
        t = int(lp["timestamp"][i])
        j = int(np.searchsorted(att_t, t, side="right"))
        if j == 0:
            continue
        if att_t[j - 1] == t:
            q = att_q[j - 1]
        elif j == len(att_t):
            continue
        else:
            q = slerp(att_q[j - 1], att_q[j], (t - att_t[j - 1]) / (att_t[j] - att_t[j - 1]))
        pos = (float(lp["x"][i]), float(lp["y"][i]), float(lp["z"][i]))
        out.append((max(t, u.start_timestamp) * 1000, pos, tuple(float(v) for v in q)))
    return out


def targets_for(poses, start_ns, tmp_path):
    """Ground targets around the flight's mean horizontal position (east/north), spaced by the
    flight's altitude range so that some are in view part of the time only, at 5 Hz."""
    pos = np.array([p[1] for p in poses])
    east, north = float(pos[:, 1].mean()), float(pos[:, 0].mean())
    height = max(1.0, float(-(pos[:, 2].min())) + 1.0)
    span_s = (poses[-1][0] - start_ns) * 1e-9
    rows = []
    offsets = [(0.0, 0.0), (0.3, 0.1), (-0.2, 0.45), (0.75, -0.6)]
    for k in range(int(span_s / 0.2) + 1):
        t = k * 0.2
        for tid, (dx, dy) in enumerate(offsets, start=1):
            rows.append((t, tid, east + dx * height, north + dy * height))
        rows.append((t, 9, east + height * (-1.5 + 3.0 * t / span_s), north + 0.15 * height))
    path = tmp_path / "targets.csv"
    with open(path, "w") as f:
        f.write("t_s,target_id,x_m,y_m,kind\n")
        for t, tid, x, y in rows:
            f.write(f"{t!r},{tid},{x!r},{y!r},walk\n")
    return rows, path


def retention(uavtrack, log, targets, *extra):
    p = uavtrack(
        "analyze", "--json", log, "--targets-csv", targets, "--camera-fov-deg", f"{FOV_DEG[0]},{FOV_DEG[1]}",
        "--camera-mount", "body", "--grace", "0", *extra,
    )
    assert p.returncode == 0 and "panicked" not in p.stderr, p.stderr
    r = json.loads(p.stdout)
    return r, {t["id"]: t["retention"] for t in r["tracking"]["targets"]}


@pytest.mark.parametrize("path", ULOGS, ids=lambda p: p.name)
def test_ulog_score_equals_converted_mcap_and_numpy(uavtrack, tmp_path, path):
    u = ULog(str(path))
    start = log_start_ns(u)
    poses = ulog_poses(u)
    rows, targets = targets_for(poses, start, tmp_path)
    expected = px4_expected(rows, start, poses)
    # Not a degenerate case: some targets are seen part of the time only.
    assert any(0.05 < v < 0.95 for v in expected.values()), expected

    r_ulog, got_ulog = retention(uavtrack, path, targets)
    assert r_ulog["log_start_ns"] == start
    assert r_ulog["tracking"]["sources"]["frame_convention"] == "ned"
    mcap = tmp_path / "flight.mcap"
    p = uavtrack("convert", path, "--out", mcap)
    assert p.returncode == 0, p.stderr
    r_mcap, got_mcap = retention(uavtrack, mcap, targets, "--pose-topic", "/px4/pose", "--frame-convention", "ned")
    assert r_mcap["log_start_ns"] == start
    assert got_ulog.keys() == got_mcap.keys() == expected.keys()
    for tid, v in expected.items():
        assert got_ulog[tid] == pytest.approx(v, abs=1e-12), tid
        assert got_mcap[tid] == pytest.approx(v, abs=1e-12), tid
    for key in ("all_in_view_fraction", "mean_retention", "samples"):
        assert r_ulog["tracking"][key] == pytest.approx(r_mcap["tracking"][key], abs=1e-12), key
    for key in ("mean", "max", "min"):
        a, b = r_ulog["tracking"]["altitude_m"][key], r_mcap["tracking"]["altitude_m"][key]
        assert a == pytest.approx(b, abs=1e-12), key
    # The /tf pose alone (no --pose-topic) scores the same.
    _, got_tf = retention(uavtrack, mcap, targets, "--frame-convention", "ned")
    assert got_tf == pytest.approx(got_mcap, abs=1e-12)


def flatten(v, prefix=""):
    """(pyulog-style name, value) pairs of a converted JSON message."""
    if isinstance(v, dict):
        for k, x in v.items():
            yield from flatten(x, f"{prefix}.{k}" if prefix else k)
    elif isinstance(v, list):
        for i, x in enumerate(v):
            yield from flatten(x, f"{prefix}[{i}]")
    else:
        yield prefix, v


def foxglove_schema(name):
    with open(FOXGLOVE_SCHEMAS / f"{name}.json") as f:
        return json.load(f)


def test_convert_output_opens_validates_and_is_deterministic(uavtrack, tmp_path):
    src = ULOGS[0]
    a, b = tmp_path / "a.mcap", tmp_path / "b.mcap"
    for out in (a, b):
        p = uavtrack("convert", src, "--out", out)
        assert p.returncode == 0, p.stderr
        assert not out.with_name(out.name + ".partial").exists()
    assert hashlib.sha256(a.read_bytes()).digest() == hashlib.sha256(b.read_bytes()).digest()

    u = ULog(str(src))
    validators = {
        "foxglove.PoseInFrame": jsonschema.Draft202012Validator(foxglove_schema("PoseInFrame")),
        "foxglove.FrameTransforms": jsonschema.Draft202012Validator(foxglove_schema("FrameTransforms")),
        "foxglove.Log": jsonschema.Draft202012Validator(foxglove_schema("Log")),
    }
    counts, checked = {}, {}
    with open(a, "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        metadata = {m.name: dict(m.metadata) for m in reader.iter_metadata()}
        for schema, channel, message in reader.iter_messages():
            msg = json.loads(message.data)
            counts[channel.topic] = counts.get(channel.topic, 0) + 1
            if schema.name in validators:
                validators[schema.name].validate(msg)
            elif checked.get(channel.topic, 0) < 3:
                # Each topic's own schema (derived from the ULog format) validates its messages.
                jsonschema.Draft202012Validator(json.loads(schema.data)).validate(msg)
                checked[channel.topic] = checked.get(channel.topic, 0) + 1
                assert message.log_time == max(msg["timestamp"], u.start_timestamp) * 1000
    assert {c.message_encoding for c in summary.channels.values()} == {"json"}
    # Values: the first message of every topic instance, flattened as pyulog names its fields,
    # equals pyulog's first sample (char arrays are strings in the JSON and are left out).
    firsts = {}
    with open(a, "rb") as f:
        for _, channel, message in make_reader(f).iter_messages():
            if channel.topic.startswith("/ulog/") and channel.topic not in firsts:
                firsts[channel.topic] = json.loads(message.data)
    compared = 0
    for d in u.data_list:
        flat = dict(flatten(firsts[f"/ulog/{d.name}/{d.multi_id}"]))
        for field in d.field_data:
            name = field.field_name
            if name.split(".")[-1].startswith("_padding") or field.type_str == "char":
                continue
            want = d.data[name][0]
            got = flat[name]
            if field.type_str in ("float", "double"):
                assert (got is None and not np.isfinite(want)) or got == float(want), (d.name, name)
            else:
                assert got == int(want), (d.name, name)
            compared += 1
    assert compared > 1000, compared
    for d in u.data_list:
        assert counts[f"/ulog/{d.name}/{d.multi_id}"] == len(d.data["timestamp"]), d.name
    assert counts["/px4/log"] == len(u.logged_messages)
    assert counts["/px4/pose"] == counts["/tf"] == len(ulog_poses(u))
    assert metadata["ulog_parameters"].keys() == u.initial_parameters.keys()
    assert metadata["ulog_info"]["ver_sw"] == u.msg_info_dict["ver_sw"]


def test_convert_refuses_what_is_not_ulog_and_writes_nothing(uavtrack, tmp_path):
    bad = tmp_path / "not.ulg"
    bad.write_bytes(b"ULog\x01\x12\x35\x01" + b"\x00" * 8 + b"\x28\x00B" + b"\xff" * 40)
    for src in (PX4_DIR / "px4_events_foxglove_sdk.mcap", bad, tmp_path / "missing.ulg"):
        out = tmp_path / "out.mcap"
        p = uavtrack("convert", src, "--out", out)
        assert p.returncode != 0 and "panicked" not in p.stderr, p.stderr
        assert "Error" in p.stderr or "error" in p.stderr
        assert not out.exists() and not out.with_name(out.name + ".partial").exists()
    # An unknown incompatible flag is named.
    p = uavtrack("info", bad)
    assert p.returncode == 1 and "incompatible flag" in p.stderr, p.stderr


def test_truncated_ulog_is_read_up_to_the_damage(uavtrack, tmp_path):
    data = ULOGS[0].read_bytes()
    cut = tmp_path / "cut.ulg"
    cut.write_bytes(data[: len(data) * 2 // 3 + 1])
    info = info_json(uavtrack, cut)
    assert info["read_error"] and "at byte" in info["read_error"], info["read_error"]
    assert 0 < info["message_count"] < info_json(uavtrack, ULOGS[0])["message_count"]


def test_analyze_ulog_names_what_is_missing(uavtrack, tmp_path):
    src = ULOGS[0]
    p = uavtrack("analyze", "--json", src)
    assert p.returncode == 1 and "panicked" not in p.stderr, p.stderr
    r = json.loads(p.stdout)
    assert r["tracking"] is None and any("--targets-csv" in m for m in r["missing"]), r["missing"]
    assert "vehicle_local_position" in p.stderr  # the summary of what the file contains
    # Another instance of the pose topics: the file has none, and says so.
    targets = tmp_path / "t.csv"
    targets.write_text("t_s,target_id,x_m,y_m,kind\n0,1,0,0,car\n1,1,0,0,car\n")
    p = uavtrack(
        "analyze", "--json", src, "--targets-csv", targets, "--camera-fov-deg", "70,50", "--camera-mount", "body",
        "--ulog-instance", "1",
    )
    assert p.returncode == 1, p.stderr
    r = json.loads(p.stdout)
    assert any("instance 1" in m and "--ulog-instance" in m for m in r["missing"]), r["missing"]
