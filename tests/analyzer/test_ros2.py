"""ROS 2 (CDR) bags against outsiders.

- Every message of every rosbag2 test bag (fixtures/logs/rosbag2/) as `uavtrack dump` prints
  it equals, field by field, what the Python decoder of `mcap-ros2-support` gives (floats
  exactly; NaN and ±inf are JSON `null` in the dump and compared as such).
- A flight of the project's own log, rewritten as a ROS 2 bag (mcap storage) by `rosbags`,
  scores like the original log.
"""

import json
import math

import pytest
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory

from conftest import FIXTURES

BAGS = sorted((FIXTURES / "logs" / "rosbag2").glob("*.mcap"))
NEGATIVE = [p for p in BAGS if "wrong_rmw" in p.name]
POSITIVE = [p for p in BAGS if p not in NEGATIVE]
assert len(POSITIVE) == 5 and len(NEGATIVE) == 1, BAGS


def plain(v):
    """A decoded mcap-ros2-support value as plain JSON-like Python (bytes and arrays as lists
    of ints, NaN/inf as None, messages as dicts of their fields)."""
    if isinstance(v, (bytes, bytearray)):
        return list(v)
    if isinstance(v, float):
        return v if math.isfinite(v) else None
    if isinstance(v, (bool, int, str)) or v is None:
        return v
    if isinstance(v, (list, tuple)) or type(v).__name__ == "array":
        return [plain(x) for x in v]
    if hasattr(v, "__slots__"):
        return {k: plain(getattr(v, k)) for k in v.__slots__}
    raise TypeError(f"unexpected {type(v)}")


def compare(a, b, path, counter):
    """Asserts a == b exactly, types included (bool is not int, int is not float)."""
    if isinstance(a, dict):
        assert isinstance(b, dict) and set(a) == set(b), (path, a, b)
        for k in a:
            compare(a[k], b[k], f"{path}.{k}", counter)
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), (path, a, b)
        for i, (x, y) in enumerate(zip(a, b)):
            compare(x, y, f"{path}[{i}]", counter)
    else:
        assert type(a) is type(b) and a == b, (path, a, b)
        counter[0] += 1


def python_messages(path):
    out = []
    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        for _, channel, message, decoded in reader.iter_decoded_messages(log_time_order=True):
            out.append((message.log_time, channel.topic, plain(decoded)))
    return out


def key(m):
    return (m[0], m[1], json.dumps(m[2], sort_keys=True))


@pytest.mark.parametrize("path", POSITIVE, ids=[p.name for p in POSITIVE])
def test_dump_equals_mcap_ros2_support_field_by_field(uavtrack, path):
    p = uavtrack("dump", path)
    assert p.returncode == 0, p.stderr
    ours = [json.loads(line) for line in p.stdout.splitlines()]
    ours = [(m["log_time_ns"], m["topic"], m["message"]) for m in ours]
    theirs = python_messages(path)
    assert len(ours) == len(theirs) > 0
    # Messages of equal log time may come in either order: compare them sorted.
    fields = [0]
    for a, b in zip(sorted(ours, key=key), sorted(theirs, key=key)):
        assert a[:2] == b[:2]
        compare(a[2], b[2], f"{a[1]}@{a[0]}", fields)
    print(f"{path.name}: {len(ours)} messages, {fields[0]} fields equal")
    assert fields[0] >= len(ours) - sum(1 for m in ours if m[2] == {})


def test_info_lists_the_ros2_field_layout(uavtrack):
    path = next(p for p in POSITIVE if "cdr_test" in p.name)
    info = json.loads(uavtrack("info", "--json", path).stdout)
    ch = {c["topic"]: c for c in info["channels"]}
    basic = ch["/test_topic"]
    assert basic["decoder"] == "ros2" and basic["undecodable_reason"] is None
    fields = {f["name"]: f["type"] for f in basic["fields"]}
    assert fields["float64_value"] == "float64" and fields["uint64_value"] == "uint64"
    arrays = {f["name"]: f["type"] for f in ch["/array_topic"]["fields"]}
    assert arrays["basic_types_values[3].int32_value"] == "int32"
    assert arrays["string_values_default[3]"] == "string"
    assert "constants_values[3]" in arrays  # a message of constants only: one padding byte
    text = uavtrack("info", path).stdout
    assert "basic_types_values[3].int32_value: int32" in text


def test_the_wrong_rmw_bag_stays_named_undecodable(uavtrack):
    path = NEGATIVE[0]
    info = json.loads(uavtrack("info", "--json", path).stdout)
    for c in info["channels"]:
        assert c["decoder"] == "undecodable" and "wrong_format" in c["undecodable_reason"]
    p = uavtrack("dump", path, "--topic", "/test_topic")
    assert p.returncode == 1 and p.stdout == ""
    assert "/test_topic cannot be decoded" in p.stderr and "wrong_format" in p.stderr
    assert "panicked" not in p.stderr


def test_dump_topic_and_limit(uavtrack):
    path = next(p for p in POSITIVE if "wbag" in p.name)
    p = uavtrack("dump", path, "--topic", "AAA", "--topic", "BBB", "--limit", "5")
    assert p.returncode == 0, p.stderr
    lines = [json.loads(x) for x in p.stdout.splitlines()]
    assert len(lines) == 5 and {x["topic"] for x in lines} <= {"AAA", "BBB"}
    assert list(lines[0]) == ["log_time_ns", "topic", "message"]
    p = uavtrack("dump", path, "--topic", "/nope")
    assert p.returncode == 1 and "/nope is not in" in p.stderr


# --- a project flight rewritten as a ROS 2 bag by a third-party writer (rosbags) ----------

# The tracker status has no ROS type: a message of our own, whose field names are those of
# uavtrack.TrackerStatus (the analyzer reads an unmapped ROS 2 type by its field names).
TRACKER_STATUS_MSG = """\
std_msgs/Header header
int64[] rejected_ids
float64 z_required_m
int64 mpc_status
string mpc_status_text
int64 fallback_count
int64 rejection_events
bool saturated
"""


def original_messages(path):
    """(log_time ns, topic, JSON message) of the project log, read by the Python mcap reader."""
    with open(path, "rb") as f:
        for _, channel, message in make_reader(f).iter_messages(log_time_order=True):
            yield message.log_time, channel.topic, json.loads(message.data)


def write_ros2_bag(src, out, topics, big_endian_topics=(), static_mount=False,
                   pose_type="geometry_msgs/msg/PoseStamped"):
    """Rewrites the tracking log `src` as a rosbag2 bag (mcap storage) in folder `out`:
    /vehicle/pose → PoseStamped, /tf → TFMessage, /camera/calibration → CameraInfo,
    /targets/truth → PoseArray (pose i = target id i; NaN position when it is not valid),
    /tracker/status → uavtrack_msgs/msg/TrackerStatus. `topics` renames them; the topics of
    `big_endian_topics` are written CDR_BE. With `static_mount` the vehicle→camera
    transforms (which must then be constant) go once to /tf_static. `pose_type`: the vehicle
    pose as PoseStamped, PoseWithCovarianceStamped or Odometry. Returns the .mcap file."""
    import numpy as np
    from rosbags.rosbag2 import StoragePlugin, Writer
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    ts = get_typestore(Stores.ROS2_HUMBLE)
    ts.register(get_types_from_msg(TRACKER_STATUS_MSG, "uavtrack_msgs/msg/TrackerStatus"))
    T = ts.types
    Time, Header = T["builtin_interfaces/msg/Time"], T["std_msgs/msg/Header"]
    Point, Quat = T["geometry_msgs/msg/Point"], T["geometry_msgs/msg/Quaternion"]
    Pose, Vec3 = T["geometry_msgs/msg/Pose"], T["geometry_msgs/msg/Vector3"]

    def header(m, frame):
        st = m.get("timestamp", {"sec": 0, "nsec": 0})
        return Header(stamp=Time(sec=st["sec"], nanosec=st["nsec"]), frame_id=frame)

    def pose(p):
        q, x = p["orientation"], p["position"]
        return Pose(position=Point(x=x["x"], y=x["y"], z=x["z"]),
                    orientation=Quat(x=q["x"], y=q["y"], z=q["z"], w=q["w"]))

    def convert(topic, m):
        if topic == "/vehicle/pose":
            h, p = header(m, m["frame_id"]), pose(m["pose"])
            cov = T["geometry_msgs/msg/PoseWithCovariance"](
                pose=p, covariance=np.arange(36, dtype=np.float64))
            if pose_type == "geometry_msgs/msg/PoseStamped":
                return pose_type, T[pose_type](header=h, pose=p)
            if pose_type == "geometry_msgs/msg/PoseWithCovarianceStamped":
                return pose_type, T[pose_type](header=h, pose=cov)
            twist = T["geometry_msgs/msg/TwistWithCovariance"](
                twist=T["geometry_msgs/msg/Twist"](linear=Vec3(x=1.0, y=2.0, z=3.0),
                                                   angular=Vec3(x=0.0, y=0.0, z=0.5)),
                covariance=np.zeros(36, dtype=np.float64))
            return pose_type, T[pose_type](header=h, child_frame_id="vehicle", pose=cov,
                                           twist=twist)
        if topic == "/tf":
            tfs = []
            for x in m["transforms"]:
                tr, r = x["translation"], x["rotation"]
                tfs.append(T["geometry_msgs/msg/TransformStamped"](
                    header=header(x, x["parent_frame_id"]), child_frame_id=x["child_frame_id"],
                    transform=T["geometry_msgs/msg/Transform"](
                        translation=Vec3(x=tr["x"], y=tr["y"], z=tr["z"]),
                        rotation=Quat(x=r["x"], y=r["y"], z=r["z"], w=r["w"]))))
            return "tf2_msgs/msg/TFMessage", T["tf2_msgs/msg/TFMessage"](transforms=tfs)
        if topic == "/camera/calibration":
            f64 = lambda k: np.array(m[k], dtype=np.float64)  # noqa: E731
            return "sensor_msgs/msg/CameraInfo", T["sensor_msgs/msg/CameraInfo"](
                header=header(m, m["frame_id"]), height=m["height"], width=m["width"],
                distortion_model=m["distortion_model"], d=f64("D"), k=f64("K"), r=f64("R"),
                p=f64("P"), binning_x=0, binning_y=0,
                roi=T["sensor_msgs/msg/RegionOfInterest"](
                    x_offset=0, y_offset=0, height=0, width=0, do_rectify=False))
        if topic == "/targets/truth":
            by_id = {t["id"]: t for t in m["targets"] if t["id"] >= 0}
            n = max(by_id, default=-1) + 1
            poses = []
            for i in range(n):
                t = by_id.get(i)
                ok = t is not None and t["valid"]
                x, y, z = (t["x_m"], t["y_m"], t["z_m"]) if ok else (math.nan,) * 3
                poses.append(Pose(position=Point(x=x, y=y, z=z),
                                  orientation=Quat(x=0.0, y=0.0, z=0.0, w=1.0)))
            return "geometry_msgs/msg/PoseArray", T["geometry_msgs/msg/PoseArray"](
                header=header(m, m.get("frame_id", "world")), poses=poses)
        if topic == "/tracker/status":
            return "uavtrack_msgs/msg/TrackerStatus", T["uavtrack_msgs/msg/TrackerStatus"](
                header=header(m, ""), rejected_ids=np.array(m["rejected_ids"], dtype=np.int64),
                z_required_m=m["z_required_m"], mpc_status=m["mpc_status"],
                mpc_status_text=m["mpc_status_text"], fallback_count=m["fallback_count"],
                rejection_events=m["rejection_events"], saturated=m["saturated"])
        return None, None

    conns = {}
    mounts = []
    with Writer(out, version=9, storage_plugin=StoragePlugin.MCAP) as w:
        for t_ns, topic, m in original_messages(src):
            if static_mount and topic == "/tf":
                mount = [x for x in m["transforms"] if x["parent_frame_id"] == "vehicle"]
                m = {"transforms": [x for x in m["transforms"] if x not in mount]}
                key = [(x["translation"], x["rotation"]) for x in mount]
                assert not mounts or key == mounts[0], "the camera mount is not constant"
                if not mounts:
                    mounts.append(key)
                    msgtype, msg = convert("/tf", {"transforms": mount})
                    c = w.add_connection("/tf_static", msgtype, typestore=ts)
                    w.write(c, t_ns, bytes(ts.serialize_cdr(msg, msgtype)))
            msgtype, msg = convert(topic, m)
            if msg is None:
                continue
            name = topics.get(topic, topic)
            if name not in conns:
                conns[name] = w.add_connection(name, msgtype, typestore=ts)
            data = ts.serialize_cdr(msg, msgtype, little_endian=name not in big_endian_topics)
            w.write(conns[name], t_ns, bytes(data))
    (bag,) = out.glob("*.mcap")
    return bag


ROOT_LOGS = FIXTURES.parent / "logs"
# Fields of the report that name the file or how it was read, not the flight.
NOT_SCORES = {"file", "size_bytes", "indexed", "warnings"}


def scores_equal(a, b, path="", worst=None):
    """Every number of the two reports equal to 1e-9 (absolute), the rest exactly; returns
    how many numbers were compared (`worst[0]`: the largest difference)."""
    worst = [0.0] if worst is None else worst
    if isinstance(a, dict):
        assert set(a) == set(b), (path, set(a) ^ set(b))
        return sum(scores_equal(a[k], b[k], f"{path}.{k}", worst) for k in a)
    if isinstance(a, list):
        assert len(a) == len(b), path
        return sum(
            scores_equal(x, y, f"{path}[{i}]", worst) for i, (x, y) in enumerate(zip(a, b))
        )
    if isinstance(a, float) or isinstance(b, float):
        assert a == pytest.approx(b, abs=1e-9, rel=0), (path, a, b)
        worst[0] = max(worst[0], abs(a - b))
        return 1
    assert a == b, (path, a, b)
    return 1 if isinstance(a, int) and not isinstance(a, bool) else 0


@pytest.mark.parametrize("log,pose_type", [
    ("tracking-rogue", "geometry_msgs/msg/PoseStamped"),
    ("tracking-fixed", "geometry_msgs/msg/PoseStamped"),
    ("tracking-gimbaled", "geometry_msgs/msg/PoseWithCovarianceStamped"),
    ("tracking-gimbaled", "nav_msgs/msg/Odometry"),
])
def test_a_flight_rewritten_by_rosbags_scores_like_the_original(uavtrack, tmp_path, log,
                                                                pose_type):
    src = ROOT_LOGS / f"{log}.mcap"
    bag = write_ros2_bag(src, tmp_path / "bag", {}, big_endian_topics={"/camera/calibration"},
                         pose_type=pose_type)
    info = json.loads(uavtrack("info", "--json", bag).stdout)
    assert info["profile"] == "ros2"
    assert {c["decoder"] for c in info["channels"]} == {"ros2"}, info["channels"]
    p_orig = uavtrack("analyze", "--json", src)
    p_bag = uavtrack("analyze", "--json", bag)
    assert p_orig.returncode == 0 and p_bag.returncode == 0, (p_orig.stderr, p_bag.stderr)
    orig, ros = json.loads(p_orig.stdout), json.loads(p_bag.stdout)
    assert ros["tracking"]["samples"] > 0 and ros["read_error"] is None
    # What cannot survive: the target kind (a PoseArray has none: `other`).
    for r in (orig, ros):
        for t in r["tracking"]["targets"]:
            t.pop("kind")
    assert not any("could not be decoded" in w for w in ros["warnings"]), ros["warnings"]
    worst = [0.0]
    n = scores_equal({k: v for k, v in orig.items() if k not in NOT_SCORES},
                     {k: v for k, v in ros.items() if k not in NOT_SCORES}, worst=worst)
    t = ros["tracking"]
    print(f"{log} ({pose_type}): {n} numbers equal (largest difference {worst[0]:g}); all in view "
          f"{t['all_in_view_fraction']}, min retention {t['min_retention']}, "
          f"rejection events {t['controller']['rejection_events']}")
    assert n > 50 and t["controller"]["steps"] > 0


def test_ros_topic_names_are_found_automatically_and_tf_static_is_read(uavtrack, tmp_path):
    """The same flight with ROS-style topic names (none of the analyzer's defaults but /tf)
    and the fixed camera mount in /tf_static: the one channel of each type is used (and the
    warnings say so), the scores are unchanged."""
    src = ROOT_LOGS / "tracking-fixed.mcap"
    names = {"/vehicle/pose": "/mavros/local_position/pose",
             "/camera/calibration": "/camera/camera_info", "/targets/truth": "/targets/poses"}
    bag = write_ros2_bag(src, tmp_path / "bag", names, static_mount=True)
    orig = json.loads(uavtrack("analyze", "--json", src).stdout)
    p = uavtrack("analyze", "--json", bag)
    assert p.returncode == 0, p.stderr
    ros = json.loads(p.stdout)
    for new in names.values():
        assert any(f"using {new}" in w for w in ros["warnings"]), ros["warnings"]
    src_ros = ros["tracking"].pop("sources")
    orig["tracking"].pop("sources")
    assert src_ros["pose"] == "/mavros/local_position/pose"
    assert src_ros["truth"] == "/targets/poses"
    for r in (orig, ros):
        for t in r["tracking"]["targets"]:
            t.pop("kind")
    # /tf_static holds one message instead of one vehicle→camera per /tf message.
    skip = NOT_SCORES | {"messages_read"}
    n = scores_equal({k: v for k, v in orig.items() if k not in skip},
                     {k: v for k, v in ros.items() if k not in skip})
    assert n > 50
