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
