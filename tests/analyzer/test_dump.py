"""`uavtrack dump` prints every float of a JSON channel exactly as the log holds it: the
dumped values equal Python's own parse of the raw message bytes bit for bit (Python's float
parsing is correctly rounded; serde_json's default fast path is not, and was 1 ulp off on
some values before the `float_roundtrip` feature was enabled)."""

import json
import math
import struct

from mcap.reader import make_reader

from conftest import ROOT

LOG = ROOT / "logs" / "tracking-rogue.mcap"


def floats(value, path, out):
    if isinstance(value, float):
        out.append((path, value))
    elif isinstance(value, dict):
        for k, v in value.items():
            floats(v, f"{path}.{k}", out)
    elif isinstance(value, list):
        for i, v in enumerate(value):
            floats(v, f"{path}[{i}]", out)
    return out


def bits(x):
    return struct.pack("<d", x)


def test_dumped_json_floats_are_bit_identical_to_the_log(uavtrack):
    with open(LOG, "rb") as f:
        reader = make_reader(f)
        json_topics = {c.topic for c in reader.get_summary().channels.values()
                       if c.message_encoding == "json"}
        f.seek(0)
        raw = [(m.log_time, c.topic, json.loads(m.data))
               for _, c, m in make_reader(f).iter_messages(log_time_order=True)
               if c.topic in json_topics]
    assert json_topics and raw
    args = ["dump", LOG]
    for t in sorted(json_topics):
        args += ["--topic", t]
    p = uavtrack(*args)
    assert p.returncode == 0, p.stderr
    ours = [json.loads(line) for line in p.stdout.splitlines()]
    assert len(ours) == len(raw)
    key = lambda m: (m[0], m[1], json.dumps(m[2], sort_keys=True))  # noqa: E731
    ours = sorted(((m["log_time_ns"], m["topic"], m["message"]) for m in ours), key=key)
    raw = sorted(raw, key=key)
    n = 0
    for a, b in zip(ours, raw):
        assert a[:2] == b[:2]
        # dump prints object keys sorted, the log in the writer's order: compare by path
        fa, fb = sorted(floats(a[2], a[1], [])), sorted(floats(b[2], b[1], []))
        assert [p for p, _ in fa] == [p for p, _ in fb]
        for (path, x), (_, y) in zip(fa, fb):
            assert bits(x) == bits(y) or (math.isnan(x) and math.isnan(y)), \
                f"{path} at {a[0]} ns: dumped {x!r}, log holds {y!r}"
            n += 1
    print(f"{len(ours)} messages, {n} floats bit-identical")
    assert n > 1000


# Values whose nearest double the fast float parser misses by one ulp (found by the SSP
# round-trip work: a vehicle coordinate of a full-rate run), and ordinary ones.
HARD = [1.8716737476488974, 9007199254740992.0, 0.30000000000000004, 2.2250738585072014e-308,
        5e-324, 1.7976931348623157e308, 0.1, -0.0]


def test_hard_to_parse_floats_survive_dump(uavtrack, tmp_path):
    from mcap.writer import Writer

    path = tmp_path / "hard.mcap"
    with open(path, "wb") as f:
        w = Writer(f)
        w.start()
        schema = w.register_schema("hard", "jsonschema", b'{"type":"object"}')
        ch = w.register_channel("/hard", "json", schema)
        for i, x in enumerate(HARD):
            w.add_message(ch, log_time=i, publish_time=i, data=json.dumps({"x": x}).encode())
        w.finish()
    p = uavtrack("dump", path, "--topic", "/hard")
    assert p.returncode == 0, p.stderr
    got = [json.loads(line)["message"]["x"] for line in p.stdout.splitlines()]
    assert [bits(x) for x in got] == [bits(x) for x in HARD], (got, HARD)
