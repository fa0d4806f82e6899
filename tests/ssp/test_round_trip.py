"""Round trip: `export-ssp` → `simulate SYS.ssp` gives the log of simulating the scenario
directly, record for record, except the one attachment that names the source
(`scenario.toml` there, `SystemStructure.ssd` here) and the offsets, CRC and index entries
that depend on its length: every chunk (the compressed messages), message index, schema,
channel, metadata record and the statistics are byte-identical. Also with `--set` on both
sides, FMI 2.0, and Jacobi stepping.
"""

import subprocess
import zipfile

import pytest
from mcap.records import (Attachment, AttachmentIndex, ChunkIndex, DataEnd, Footer, MetadataIndex,
                          SummaryOffset)
from mcap.stream_reader import StreamReader

LENGTH_DEPENDENT = (Attachment, AttachmentIndex, ChunkIndex, MetadataIndex, SummaryOffset, Footer, DataEnd)


def records(path):
    with open(path, "rb") as f:
        return list(StreamReader(f, emit_chunks=True).records)


@pytest.mark.parametrize("args", [
    ["--set", "duration_s=5"],
    ["--set", "duration_s=3", "--set", "tracker.buffer_m=6", "--set", "tracker.mpc_weight_scale=2", "--fmi", "2"],
    ["--set", "duration_s=3", "--set", "stepping=jacobi", "--set", "targets.count=3"],
])
def test_ssp_run_equals_the_direct_run(uavtrack, tmp_path, args):
    ssp, direct, via = tmp_path / "s.ssp", tmp_path / "direct.mcap", tmp_path / "via.mcap"
    subprocess.run([str(uavtrack), "export-ssp", "tracking-gimbaled", *args, "--out", str(ssp)], check=True,
                   capture_output=True)
    subprocess.run([str(uavtrack), "simulate", "tracking-gimbaled", *args, "--out", str(direct)], check=True,
                   capture_output=True)
    subprocess.run([str(uavtrack), "simulate", str(ssp), "--out", str(via)], check=True, capture_output=True)
    a, b = records(direct), records(via)
    att_a = [r for r in a if isinstance(r, Attachment)]
    att_b = [r for r in b if isinstance(r, Attachment)]
    assert [r.name for r in att_a] == ["scenario.toml"]
    assert [(r.name, r.media_type) for r in att_b] == [("SystemStructure.ssd", "application/x-ssp-definition")]
    with zipfile.ZipFile(ssp) as z:
        assert att_b[0].data == z.read("SystemStructure.ssd")
    # The same records in the same order, apart from the attachment and what depends on its length.
    kinds = lambda rs: [type(r).__name__ for r in rs]  # noqa: E731
    assert kinds(a) == kinds(b)
    rest_a = [r for r in a if not isinstance(r, LENGTH_DEPENDENT)]
    rest_b = [r for r in b if not isinstance(r, LENGTH_DEPENDENT)]
    assert len(rest_a) > 10
    for x, y in zip(rest_a, rest_b):
        assert x == y, f"{type(x).__name__} differs"
    # Chunk indexes differ only by the shift of the chunks' offsets.
    shift = len(att_b[0].data) - len(att_a[0].data) + len(att_b[0].name) - len(att_a[0].name) \
        + len(att_b[0].media_type) - len(att_a[0].media_type)
    for x, y in zip([r for r in a if isinstance(r, ChunkIndex)], [r for r in b if isinstance(r, ChunkIndex)]):
        assert y.chunk_start_offset - x.chunk_start_offset == shift
        assert (x.message_start_time, x.message_end_time, x.chunk_length, x.compressed_size) == \
            (y.message_start_time, y.message_end_time, y.chunk_length, y.compressed_size)


def test_set_and_sweep_on_an_ssp(uavtrack, tmp_path):
    """`--set` on an SSP's parameters is the same override as on the scenario; a sweep runs
    over an SSP and reports the grid values it set."""
    ssp, direct, via = tmp_path / "s.ssp", tmp_path / "direct.mcap", tmp_path / "via.mcap"
    subprocess.run([str(uavtrack), "export-ssp", "tracking-gimbaled", "--set", "duration_s=2", "--out", str(ssp)],
                   check=True, capture_output=True)
    sets = ["--set", "tracker.buffer_m=6", "--set", "targets.count=3"]
    subprocess.run([str(uavtrack), "simulate", "tracking-gimbaled", "--set", "duration_s=2", *sets, "--out",
                    str(direct)], check=True, capture_output=True)
    subprocess.run([str(uavtrack), "simulate", str(ssp), *sets, "--out", str(via)], check=True, capture_output=True)
    a = [r for r in records(direct) if not isinstance(r, LENGTH_DEPENDENT)]
    b = [r for r in records(via) if not isinstance(r, LENGTH_DEPENDENT)]
    assert a == b
    out = tmp_path / "sweep"
    subprocess.run([str(uavtrack), "sweep", str(ssp), "--grid", "tracker.buffer_m=2,6", "--from", "0", "--out",
                    str(out)], check=True, capture_output=True)
    rows = (out / "runs.csv").read_text().splitlines()
    assert len(rows) == 3 and all(",ok," in r for r in rows[1:]), rows
    r = subprocess.run([str(uavtrack), "simulate", str(ssp), "--fmi", "2", "--out", str(via)], capture_output=True,
                       text=True)
    assert r.returncode != 0 and "the FMUs in the archive are FMI 3.0" in r.stderr, r.stderr
