"""Issue 20: a path pointed at the wrong file is refused quickly, with a message naming the
file and the limit, in bounded memory, and nothing is written.

Every case runs `uavtrack` as a child process and measures that child's peak resident
memory (os.wait4): at most bad_inputs.RSS_BOUND_MB (100 MB), within TIME_BOUND_S, while
the old behaviour was gigabytes and growing (`/dev/zero`) or a hang (a FIFO). The targets
FMU inside any FMI master is tested in tests/fmu/test_bounded_csv.py.
"""

import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests"))

from bad_inputs import RSS_BOUND_MB, run  # noqa: E402

LOG = ROOT / "logs" / "tracking-gimbaled.mcap"
TIME_BOUND_S = 10.0  # debug build, a loaded 2-core machine; typically well under 1 s
KINDS = ["dev_zero", "fifo", "sparse_5g", "endless_line", "rows_1e7"]

# What each refusal must say, besides the path.
CSV_SAYS = {
    "dev_zero": "not a regular file but a character device",
    "fifo": "not a regular file but a FIFO (named pipe)",
    "sparse_5g": "line 1 is longer than the limit of 65536 bytes",
    "endless_line": "line 1 is longer than the limit of 65536 bytes",
    "rows_1e7": "more than the limit of 1000000 lines",
}
SCENARIO_SAYS = dict(CSV_SAYS, sparse_5g="5368709120 bytes (5 GiB), more than the limit of "
                     "1048576 bytes (1 MiB)", endless_line="67108864 bytes (64 MiB), more than the "
                     "limit of 1048576 bytes (1 MiB)", rows_1e7="more than the limit of 1048576 "
                     "bytes (1 MiB)")


def refused(cmd, says, path, tmp_path):
    code, out, err, seconds, rss = run(cmd, timeout=60, cwd=tmp_path)
    print(f"{' '.join(map(str, cmd[1:]))}: exit {code}, {seconds:.2f} s, {rss:.0f} MB\n{err}")
    assert code != 0, (out, err)
    assert says in err, err
    assert str(path) in err, err
    assert seconds < TIME_BOUND_S, seconds
    assert rss < RSS_BOUND_MB, f"peak RSS {rss:.0f} MB"
    assert list(tmp_path.iterdir()) == [], "nothing may be written on refusal"
    return err


@pytest.mark.parametrize("kind", KINDS)
def test_simulate_targets_csv(uavtrack, bad, kind, tmp_path):
    path = bad[kind]
    err = refused([uavtrack, "simulate", "tracking-gimbaled", "--out", "x.mcap", "--set",
                   "targets.source=csv", "--set", f"targets.path={path}"], CSV_SAYS[kind], path,
                  tmp_path)
    assert "csv_path" in err, err
    if kind == "rows_1e7":
        assert "csv_max_rows" in err, err  # how to raise it


def test_simulate_targets_csv_limit_can_be_raised(uavtrack, bad, tmp_path):
    # A CSV of 4 lines with the limit at 3 is refused; at 4 it is read.
    csv = tmp_path.parent / "four-lines.csv"
    csv.write_text("t_s,target_id,x_m,y_m,kind\n0,1,0,0,walk\n0.1,1,0.1,0,walk\n0.2,1,0.2,0,walk\n")
    base = [uavtrack, "simulate", "tracking-gimbaled", "--out", "x.mcap", "--set", "duration_s=1",
            "--set", "targets.source=csv", "--set", f"targets.path={csv}"]
    refused(base + ["--set", "targets.csv_max_rows=3"], "more than the limit of 3 lines", csv,
            tmp_path)
    code, out, err, _, _ = run(base + ["--set", "targets.csv_max_rows=4"], cwd=tmp_path)
    assert code == 0, err
    assert (tmp_path / "x.mcap").is_file()


@pytest.mark.parametrize("kind", KINDS)
def test_simulate_scenario_file(uavtrack, bad, kind, tmp_path):
    refused([uavtrack, "simulate", bad[kind], "--out", "x.mcap"], SCENARIO_SAYS[kind], bad[kind],
            tmp_path)


@pytest.mark.parametrize("kind", KINDS)
def test_analyze_targets_csv(uavtrack, bad, kind, tmp_path):
    path = bad[kind]
    err = refused([uavtrack, "analyze", LOG, "--targets-csv", path, "--csv", "scores.csv",
                   "--plots", "plots"], CSV_SAYS[kind], path, tmp_path)
    if kind == "rows_1e7":
        assert "--targets-csv-max-rows" in err, err


@pytest.mark.parametrize("command", ["analyze", "info"])
@pytest.mark.parametrize("kind", ["dev_zero", "fifo"])
def test_logs_that_are_not_files(uavtrack, bad, command, kind, tmp_path):
    refused([uavtrack, command, bad[kind]], CSV_SAYS[kind], bad[kind], tmp_path)


@pytest.mark.parametrize("command", ["analyze", "info"])
def test_huge_log_is_not_mcap(uavtrack, bad, command, tmp_path):
    refused([uavtrack, command, bad["sparse_5g"]], "not an MCAP file", bad["sparse_5g"], tmp_path)


@pytest.mark.parametrize("kind", ["dev_zero", "fifo", "sparse_5g"])
def test_merge_tables(uavtrack, bad, kind, tmp_path):
    says = dict(CSV_SAYS, sparse_5g="more than the limit of 268435456 bytes (256 MiB)")[kind]
    refused([uavtrack, "merge", bad[kind], "--out", "runs.csv"], says, bad[kind], tmp_path)


def test_fmu_master_scenario_file(binaries, bad, tmp_path):
    for kind in ("dev_zero", "fifo", "sparse_5g"):
        refused([binaries["fmu-master"], "run", bad[kind], "--csv", "out.csv"],
                SCENARIO_SAYS[kind], bad[kind], tmp_path)


def zip_bomb(fmus_dir, out, lie):
    """The real targets FMU plus `resources/zeros.bin`: 1.1 GiB of zeros (about 5 MB
    deflated at level 1, the fastest to write) when `lie` is false; with `lie`, 64 MiB of zeros whose central-directory
    entry claims 1 kB (an archive that lies about its sizes)."""
    import zipfile
    with zipfile.ZipFile(fmus_dir / "fmi3" / "targets.fmu") as src, \
            zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED, compresslevel=1) as dst:
        for info in src.infolist():
            dst.writestr(info, src.read(info))
        mib = bytes(1 << 20)
        with dst.open("resources/zeros.bin", "w", force_zip64=not lie) as f:
            for _ in range(64 if lie else 1126):
                f.write(mib)
    if lie:
        data = bytearray(out.read_bytes())
        name = b"resources/zeros.bin"
        central = data.rfind(b"PK\x01\x02")
        assert data[central + 46:central + 46 + len(name)] == name
        data[central + 24:central + 28] = (1000).to_bytes(4, "little")
        local = data.rfind(b"PK\x03\x04", 0, central)
        assert data[local + 30:local + 30 + len(name)] == name
        data[local + 22:local + 26] = (1000).to_bytes(4, "little")
        out.write_bytes(bytes(data))


def bomb_scenario(fmus_built, tmp_path_factory, lie):
    """The gimbaled scenario with the targets FMU replaced by a bomb, both outside the run
    directory (nothing may be written there)."""
    d = tmp_path_factory.mktemp("zip-bomb")
    bomb = d / "bomb.fmu"
    zip_bomb(Path(fmus_built), bomb, lie)
    scenario = (ROOT / "scenarios/builtin/tracking-gimbaled.toml").read_text()
    assert scenario.count('fmu = "targets"') == 1
    (d / "bomb.toml").write_text(scenario.replace('fmu = "targets"', f'fmu = "{bomb}"'))
    return bomb, d / "bomb.toml"


def test_simulate_zip_bomb_fmu(uavtrack, fmus_built, tmp_path_factory, tmp_path):
    bomb, scenario = bomb_scenario(fmus_built, tmp_path_factory, lie=False)
    err = refused([uavtrack, "simulate", scenario, "--out", "x.mcap"], "the entries declare",
                  bomb, tmp_path)
    assert "more than the limit of 1073741824 bytes extracted" in err, err


def test_simulate_lying_zip_bomb_fmu(uavtrack, fmus_built, tmp_path_factory, tmp_path):
    # An entry whose declared size (1 kB) hides 64 MiB: the zip reader inflates at most the
    # declared size, so the archive is harmless — it loads, in bounded time and memory.
    _, scenario = bomb_scenario(fmus_built, tmp_path_factory, lie=True)
    code, _, err, seconds, rss = run([uavtrack, "simulate", scenario, "--out", "x.mcap",
                                      "--set", "duration_s=1"], timeout=60, cwd=tmp_path)
    print(f"lying bomb: exit {code}, {seconds:.2f} s, {rss:.0f} MB")
    assert code == 0, err
    assert seconds < TIME_BOUND_S and rss < RSS_BOUND_MB, (seconds, rss)


@pytest.mark.parametrize("kind", ["dev_zero", "fifo"])
def test_convert_of_what_is_not_a_file(uavtrack, bad, kind, tmp_path):
    refused([uavtrack, "convert", bad[kind], "--out", tmp_path / "out.mcap"], CSV_SAYS[kind], bad[kind], tmp_path)


@pytest.fixture(scope="module")
def sparse_ulog(tmp_path_factory):
    """A sparse 5 GiB file that starts with a ULog header, then zero bytes (no disk used)."""
    p = tmp_path_factory.mktemp("ulog") / "sparse_5g.ulg"
    with open(p, "wb") as f:
        f.write(b"ULog\x01\x12\x35\x01" + (1000).to_bytes(8, "little"))
        f.truncate(5 << 30)
    return p


@pytest.mark.parametrize("command", ["analyze", "info", "convert"])
def test_huge_zeroed_ulog_is_refused_at_its_first_message(uavtrack, sparse_ulog, command, tmp_path):
    cmd = [uavtrack, command, sparse_ulog] + (["--out", tmp_path / "out.mcap"] if command == "convert" else [])
    refused(cmd, "ULog: at byte 16: message type 0", sparse_ulog, tmp_path)
