"""Checks of the MCAP flight logs with tools that have never seen the project.

- the sample logs in logs/ (listed in logs/logs.txt): the Python `mcap` reader decodes every
  record; `pymcap-cli doctor` finds no error, warning or info; every JSON message validates
  against the jsonschema embedded in the file, and the foxglove.* channels also against
  Foxglove's own schemas (fixtures/foxglove-jsonschema); the Foxglove SDK's message
  classes are constructed from every foxglove.* message (strict: unknown fields, wrong types
  and enum values outside the enum fail);
- determinism, with fresh runs of `uavtrack simulate`: the same scenario and seed twice give
  byte-identical files; FMI 2.0 and FMI 3.0 FMUs give identical messages, and the files
  differ only where they name the FMI version (see test_fmi2_and_fmi3_logs_are_identical).
"""

import json
import struct
import subprocess
import sys
from functools import lru_cache
from pathlib import Path

import foxglove.messages as fox
import jsonschema
import pytest
from mcap.reader import make_reader
from mcap.stream_reader import StreamReader

ROOT = Path(__file__).resolve().parents[2]
LOGS = ROOT / "logs"
FOXGLOVE_SCHEMAS = ROOT / "fixtures" / "foxglove-jsonschema"
PYMCAP_CLI = Path(sys.executable).parent / "pymcap-cli"


def sample_logs():
    names = []
    for line in (LOGS / "logs.txt").read_text().splitlines():
        line = line.strip()
        if line and not line.startswith("#"):
            names.append(line.split()[0])
    return names


SAMPLES = sample_logs()


def read_messages(path):
    """(schema, channel, message, decoded JSON) of every message, in file order."""
    with open(path, "rb") as f:
        return [(s, c, m, json.loads(m.data)) for s, c, m in make_reader(f).iter_messages()]


def test_every_builtin_has_a_sample_log():
    assert len(SAMPLES) == 5
    for name in SAMPLES:
        size = (LOGS / name).stat().st_size
        assert size < 1_000_000, f"{name}: {size} bytes"


@pytest.mark.parametrize("name", SAMPLES)
def test_mcap_reader_decodes_every_record(name):
    path = LOGS / name
    with open(path, "rb") as f:
        kinds = {}
        # Every record, chunks decompressed (CRCs of chunks, data and summary checked).
        for record in StreamReader(f, validate_crcs=True).records:
            kinds[type(record).__name__] = kinds.get(type(record).__name__, 0) + 1
    with open(path, "rb") as f:
        chunks = sum(type(r).__name__ == "Chunk" for r in StreamReader(f, emit_chunks=True).records)
    assert chunks > 0
    for kind in ["Header", "Schema", "Channel", "Message", "MessageIndex", "Metadata",
                 "Attachment", "DataEnd", "Statistics", "ChunkIndex", "AttachmentIndex",
                 "MetadataIndex", "SummaryOffset", "Footer"]:
        assert kinds.get(kind, 0) > 0, f"{name}: no {kind} record ({kinds})"
    with open(path, "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        header = reader.get_header()
        assert header.library.startswith("uavtrack-recorder ")
        stats = summary.statistics
        messages = list(reader.iter_messages(log_time_order=False))
        assert len(messages) == stats.message_count > 0
        assert all(m.log_time == m.publish_time for _, _, m in messages)
        times = [m.log_time for _, _, m in messages]
        assert times == sorted(times)
        assert stats.message_start_time == 0
        for chunk in summary.chunk_indexes:
            assert chunk.compression == "zstd"
        for _, channel, _ in messages:
            assert channel.message_encoding == "json"
        for schema in summary.schemas.values():
            assert schema.encoding == "jsonschema"
        metadata = {m.name: m.metadata for m in reader.iter_metadata()}
        run = metadata["uavtrack.run"]
        for key in ["scenario_name", "scenario_kind", "seed", "software_version", "fmi_version",
                    "start_time_s", "stop_time_s", "step_s", "fmus"]:
            assert key in run, key
        assert run["scenario_name"] == name.removesuffix(".mcap")
        for instance in run["fmus"].split(","):
            fmu = metadata[f"uavtrack.fmu.{instance}"]
            assert fmu["fmi_version"] == "3.0" and fmu["instantiation_token"]
            assert any(k.startswith("param.") for k in fmu)
        assert metadata["uavtrack.run.end"]["nonfinite_values"] == "0"
        attachments = list(reader.iter_attachments())
        assert [a.name for a in attachments] == ["scenario.toml"]
        assert attachments[0].media_type == "application/toml"
        assert f'name = "{run["scenario_name"]}"' in attachments[0].data.decode()


@pytest.mark.parametrize("name", SAMPLES)
def test_pymcap_cli_doctor_finds_no_problem(name):
    run = subprocess.run(
        [str(PYMCAP_CLI), "doctor", "--strict-message-order", "--format", "jsonl",
         str(LOGS / name)],
        capture_output=True, text=True,
    )
    assert run.returncode == 0, run.stdout + run.stderr
    lines = [json.loads(line) for line in run.stdout.splitlines() if line.strip()]
    summary = [x for x in lines if x.get("type") == "summary"]
    assert len(summary) == 1, run.stdout
    s = summary[0]
    assert s["complete"] and s["errors"] == 0 and s["warnings"] == 0 and s["info"] == 0, s
    assert [x for x in lines if x.get("type") != "summary"] == []


@pytest.mark.parametrize("name", SAMPLES)
def test_messages_validate_against_embedded_schemas(name):
    validators = {}
    for schema, _, _, msg in read_messages(LOGS / name):
        if schema.id not in validators:
            text = json.loads(schema.data)
            cls = jsonschema.validators.validator_for(text)
            cls.check_schema(text)
            validators[schema.id] = cls(text)
        validators[schema.id].validate(msg)
    assert validators


@lru_cache(maxsize=None)
def foxglove_schema(schema_name):
    return json.loads((FOXGLOVE_SCHEMAS / (schema_name.removeprefix("foxglove.") + ".json"))
                      .read_text())


@lru_cache(maxsize=None)
def foxglove_validator(schema_name):
    schema = foxglove_schema(schema_name)
    cls = jsonschema.validators.validator_for(schema)
    cls.check_schema(schema)
    return cls(schema)


@pytest.mark.parametrize("name", SAMPLES)
def test_foxglove_channels_validate_against_foxglove_schemas(name):
    seen = set()
    for schema, _, _, msg in read_messages(LOGS / name):
        if schema.name.startswith("foxglove."):
            foxglove_validator(schema.name).validate(msg)
            seen.add(schema.name)
    assert "foxglove.FrameTransforms" in seen and "foxglove.CameraCalibration" in seen


def sdk_object(node, value, parent=""):
    """Builds the Foxglove SDK object for `value`, guided by Foxglove's JSON schema node."""
    if "oneOf" in node:  # an enum: the SDK member with that value
        enum_name = node["title"].removeprefix("foxglove.")
        cls = getattr(fox, enum_name, None) or getattr(fox, parent + enum_name)
        members = [getattr(cls, a) for a in dir(cls) if not a.startswith("_")]
        match = [m for m in members if isinstance(m, cls) and int(m) == value]
        assert len(match) == 1, f"{enum_name} = {value}"
        return match[0]
    kind = node.get("type")
    if kind == "object":
        title = node["title"]
        cls_name = {"time": "Timestamp", "duration": "Duration"}.get(title, title.removeprefix("foxglove."))
        cls = getattr(fox, cls_name)
        props = node["properties"]
        unknown = set(value) - set(props)
        assert not unknown, f"{cls_name}: fields {unknown} are not in the Foxglove schema"
        return cls(**{k: sdk_object(props[k], v, cls_name) for k, v in value.items()})
    if kind == "array":
        return [sdk_object(node["items"], v, parent) for v in value]
    return value


@pytest.mark.parametrize("name", SAMPLES)
def test_foxglove_sdk_types_decode_the_foxglove_messages(name):
    counts = {}
    for schema, _, _, msg in read_messages(LOGS / name):
        if not schema.name.startswith("foxglove."):
            continue
        obj = sdk_object(foxglove_schema(schema.name), msg)
        assert type(obj).__name__ == schema.name.removeprefix("foxglove.")
        assert obj.encode()  # the SDK serializes it (protobuf)
        counts[schema.name] = counts.get(schema.name, 0) + 1
    assert sum(counts.values()) > 100, counts


def test_sdk_objects_keep_the_values():
    """The builder above maps fields one to one (spot check on a PoseInFrame)."""
    _, _, _, msg = next(x for x in read_messages(LOGS / "tracking-gimbaled.mcap")
                        if x[0].name == "foxglove.PoseInFrame")
    obj = sdk_object(foxglove_schema("foxglove.PoseInFrame"), msg)
    pose = msg["pose"]
    by_hand = fox.PoseInFrame(
        timestamp=fox.Timestamp(**msg["timestamp"]),
        frame_id=msg["frame_id"],
        pose=fox.Pose(position=fox.Vector3(**pose["position"]),
                      orientation=fox.Quaternion(**pose["orientation"])),
    )
    data = obj.encode()
    assert data == by_hand.encode()
    assert b"world" in data and struct.pack("<d", pose["position"]["z"]) in data


@pytest.mark.parametrize("scenario", ["tracking-rogue", "servo-uncalibrated"])
def test_same_seed_twice_is_byte_identical(uavtrack, tmp_path, scenario):
    a = uavtrack(scenario, tmp_path / "a.mcap", "--set", "duration_s=5", "--set", "seed=7")
    b = uavtrack(scenario, tmp_path / "b.mcap", "--set", "duration_s=5", "--set", "seed=7")
    assert a.read_bytes() == b.read_bytes()
    c = uavtrack(scenario, tmp_path / "c.mcap", "--set", "duration_s=5", "--set", "seed=8")
    assert c.read_bytes() != a.read_bytes(), "the seed reaches the log (metadata at least)"


def file_contents(path):
    with open(path, "rb") as f:
        reader = make_reader(f)
        messages = [(c.topic, m.log_time, m.sequence, m.data) for _, c, m in reader.iter_messages()]
        metadata = {m.name: dict(m.metadata) for m in reader.iter_metadata()}
        attachments = {a.name: a.data.decode() for a in reader.iter_attachments()}
        schemas = sorted((s.name, s.data) for s in reader.get_summary().schemas.values())
    return messages, metadata, attachments, schemas


@pytest.mark.parametrize("scenario", ["tracking-fixed", "servo-uncalibrated"])
def test_fmi2_and_fmi3_logs_are_identical(uavtrack, tmp_path, scenario):
    """Every message is byte-identical. What differs, exactly: the metadata values
    `fmi_version` (uavtrack.run and every uavtrack.fmu.<instance>: 2.0 vs 3.0), and in the
    attached scenario the line `fmi_version = 2` vs `fmi_version = 3`. The FMUs' instantiation
    tokens (the FMI 2.0 guid is the FMI 3.0 instantiationToken) and the archive file names are
    the same."""
    v3 = file_contents(uavtrack(scenario, tmp_path / "v3.mcap", "--fmi", "3", "--set", "duration_s=5"))
    v2 = file_contents(uavtrack(scenario, tmp_path / "v2.mcap", "--fmi", "2", "--set", "duration_s=5"))
    assert v2[0] == v3[0], "messages differ between FMI 2.0 and 3.0"
    assert len(v3[0]) > 100
    assert v2[3] == v3[3]
    (m2, m3) = (v2[1], v3[1])
    assert m2.keys() == m3.keys()
    for name in m3:
        diff = {k for k in m3[name] if m2[name].get(k) != m3[name][k]} | (m2[name].keys() - m3[name].keys())
        expected = {"fmi_version"} if name == "uavtrack.run" or name.startswith("uavtrack.fmu.") else set()
        assert diff == expected, (name, diff)
        if expected:
            assert (m2[name]["fmi_version"], m3[name]["fmi_version"]) == ("2.0", "3.0")
    s2, s3 = v2[2]["scenario.toml"].splitlines(), v3[2]["scenario.toml"].splitlines()
    assert [(a, b) for a, b in zip(s2, s3) if a != b] == [("fmi_version = 2", "fmi_version = 3")]
    assert len(s2) == len(s3)


def test_the_schema_checks_can_fail():
    """The validators above are not vacuous: a wrong type fails both kinds of schema."""
    msgs = read_messages(LOGS / "tracking-gimbaled.mcap")
    schema, _, _, status = next(x for x in msgs if x[0].name == "uavtrack.TrackerStatus")
    embedded = json.loads(schema.data)
    jsonschema.validate(status, embedded)
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate({**status, "band": "three"}, embedded)
    _, _, _, pose = next(x for x in msgs if x[0].name == "foxglove.PoseInFrame")
    bad = json.loads(json.dumps(pose))
    bad["pose"]["position"]["x"] = "east"
    with pytest.raises(jsonschema.ValidationError):
        foxglove_validator("foxglove.PoseInFrame").validate(bad)
    with pytest.raises(TypeError):
        sdk_object(foxglove_schema("foxglove.PoseInFrame"), bad)
