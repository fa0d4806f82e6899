"""The tables of `uavtrack analyze` and `uavtrack sweep`/`merge`: the Parquet files, read by
pyarrow (a reader that has never seen the project's own writer), hold exactly what the CSV
of the same run holds — column names and order, types, nulls, values. The CSV is read with
the small RFC 4180 tokenizer below (the standard `csv` module cannot tell an unquoted empty
field, a null, from `""`, an empty string)."""

import math

import pyarrow as pa
import pyarrow.parquet as pq

from conftest import ROOT

LOGS = sorted((ROOT / "logs").glob("*.mcap"))

# Types by column name (everything else: float64); grid keys and the sweep's own string
# columns are listed by the tests.
UINT = {"tracking_samples", "servo_samples", "servo_converged", "samples", "exits", "run", "grid_runs"}
STRINGS = {"file", "log", "kind", "missing", "read_error", "scenario", "status"}
REQUIRED = STRINGS | {"id", "samples", "exits", "run", "grid_runs", "retention", "rejected_fraction",
                      "longest_gap_s", "first_t_s", "last_t_s"}


def csv_records(path):
    """RFC 4180 records of a file written by uavtrack: each field a str, or None for an
    unquoted empty field (a null)."""
    text = path.read_text(encoding="utf-8")
    assert text.endswith("\n"), path
    records, row, buf, quoted, in_quotes, i = [], [], [], False, False, 0
    while i < len(text):
        c = text[i]
        if in_quotes:
            if c == '"' and text[i + 1 : i + 2] == '"':
                buf.append('"')
                i += 1
            elif c == '"':
                in_quotes = False
            else:
                buf.append(c)
        elif c == '"':
            assert not buf, f"{path}: a quote inside an unquoted field"
            in_quotes = quoted = True
        elif c in ",\n":
            row.append("".join(buf) if buf or quoted else None)
            buf, quoted = [], False
            if c == "\n":
                records.append(row)
                row = []
        else:
            buf.append(c)
        i += 1
    assert not in_quotes and not row
    return records


def expected_type(name, grid_keys=()):
    if name in UINT:
        return pa.uint64()
    if name == "id":
        return pa.int64()
    if name in STRINGS or name in grid_keys:
        return pa.string()
    return pa.float64()


def same_value(cell, value, ty):
    """A CSV cell against the value pyarrow read."""
    if cell is None or value is None:
        return cell is None and value is None
    if ty == pa.float64():
        x = float(cell)
        return (math.isnan(x) and math.isnan(value)) or (x == value and math.copysign(1, x) == math.copysign(1, value))
    if ty in (pa.uint64(), pa.int64()):
        return int(cell) == value
    if ty == pa.bool_():
        return cell == {True: "true", False: "false"}[value]
    return cell == value


def compare(csv_path, parquet_path, grid_keys=()):
    """Every column of the Parquet file equals the CSV's; returns the pyarrow table."""
    records = csv_records(csv_path)
    header, rows = records[0], records[1:]
    f = pq.ParquetFile(parquet_path)
    table = f.read()
    assert table.column_names == header
    assert table.num_rows == len(rows)
    assert f.metadata.num_row_groups == (1 if rows else 0)
    for j, name in enumerate(header):
        field = table.schema.field(name)
        assert field.type == expected_type(name, grid_keys), (name, field.type)
        cells = [r[j] for r in rows]
        if name in REQUIRED or name in grid_keys:
            assert not field.nullable, name
        else:
            assert field.nullable, name
        values = table.column(name).to_pylist()
        bad = [(i, c, v) for i, (c, v) in enumerate(zip(cells, values)) if not same_value(c, v, field.type)]
        assert not bad, f"{parquet_path.name} column {name}: (row, csv, parquet) {bad[:5]}"
        if rows:
            col = f.metadata.row_group(0).column(j)
            assert col.compression == "UNCOMPRESSED"
            assert col.statistics.null_count == sum(c is None for c in cells), name
    return table


def test_analyze_parquet_equals_csv(uavtrack, tmp_path):
    # Every sample log (tracking and servo: null scores on both sides), plus a file that is
    # not MCAP (a row of nulls with the error, which holds a comma and quotes when quoted).
    bad = tmp_path / 'not, "an" mcap.mcap'
    bad.write_bytes(b"garbage" * 10)
    logs = [*LOGS, bad]
    assert len(LOGS) == 5
    csv_path, pq_path = tmp_path / "runs.csv", tmp_path / "runs.parquet"
    for flag, out in (("--csv", csv_path), ("--parquet", pq_path)):
        p = uavtrack("analyze", *logs, flag, out)
        assert p.returncode == 1, p.stderr  # the bad file
        assert "panicked" not in p.stderr, p.stderr
    runs = compare(csv_path, pq_path)
    assert runs.num_rows == 6
    assert runs.column("file").to_pylist()[-1] == str(bad)
    assert runs.column("read_error").to_pylist()[-1] != ""
    assert runs.column("tracking_mean_retention").null_count == 3  # 2 servo logs, the bad file
    assert runs.column("servo_samples").null_count == 4
    targets = compare(tmp_path / "runs_targets.csv", tmp_path / "runs_targets.parquet")
    assert targets.num_rows == 15  # 5 targets in each of the 3 tracking logs
    assert targets.column("retention_tracked").null_count < targets.num_rows


def test_a_table_without_rows_keeps_its_schema(uavtrack, tmp_path):
    servo = [p for p in LOGS if p.name.startswith("servo")]
    for flag, ext in (("--csv", "csv"), ("--parquet", "parquet")):
        p = uavtrack("analyze", *servo, flag, tmp_path / f"s.{ext}")
        assert p.returncode == 0, p.stderr
    compare(tmp_path / "s.csv", tmp_path / "s.parquet")
    t = compare(tmp_path / "s_targets.csv", tmp_path / "s_targets.parquet")
    assert t.num_rows == 0 and t.column_names[:3] == ["file", "id", "kind"]


def test_sweep_and_merge_parquet_equal_their_csv(uavtrack, fmus_built, tmp_path):
    grid = ["--grid", "tracker.fov_deg=40,70", "--grid", "seed=1,2", "--set", "duration_s=15",
            "--from", "5", "--fmu-dir", fmus_built, "--no-plots", "--parquet"]
    keys = ("tracker.fov_deg", "seed")
    whole = tmp_path / "whole"
    p = uavtrack("sweep", "tracking-gimbaled", "--out", whole, *grid)
    assert p.returncode == 0, p.stderr
    t = compare(whole / "runs.csv", whole / "runs.parquet", keys)
    assert t.num_rows == 4 and t.column("status").to_pylist() == ["ok"] * 4
    assert t.column_names[:6] == ["run", "grid_runs", "scenario", *keys, "status"]
    shards = tmp_path / "shards"
    for k in (1, 2):
        p = uavtrack("sweep", "tracking-gimbaled", "--out", shards, "--shard", f"{k}/2", "-j", "1", *grid)
        assert p.returncode == 0, p.stderr
        compare(shards / f"runs-shard-{k}-of-2.csv", shards / f"runs-shard-{k}-of-2.parquet", keys)
    merged, merged_pq = tmp_path / "merged.csv", tmp_path / "merged.parquet"
    p = uavtrack("merge", shards / "runs-shard-2-of-2.csv", shards / "runs-shard-1-of-2.csv",
                 "--out", merged, "--parquet", merged_pq)
    assert p.returncode == 0, p.stderr
    assert merged.read_bytes() == (whole / "runs.csv").read_bytes()
    m = compare(merged, merged_pq, keys)
    assert m.equals(t) and m.schema.equals(t.schema)
