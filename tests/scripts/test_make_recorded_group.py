"""scripts/make-recorded-group.py: a group of targets from one recorded track (the
construction of docs/trade-studies.md "Recorded targets"), on made-up tracks with known
answers."""
import csv
import math
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "scripts" / "make-recorded-group.py"


def write_track(path, samples, kind="bike"):
    with open(path, "w") as f:
        f.write("t_s,target_id,x_m,y_m,kind\n")
        for t, x, y in samples:
            f.write(f"{t:.3f},1,{x:.3f},{y:.3f},{kind}\n")


def run(inp, out, *args):
    return subprocess.run([sys.executable, str(SCRIPT), str(inp), str(out), *args],
                          capture_output=True, text=True)


def members(path):
    by = {}
    for r in csv.DictReader(open(path)):
        by.setdefault(int(r["target_id"]), []).append(
            (float(r["t_s"]), float(r["x_m"]), float(r["y_m"]), r["kind"]))
    return by


def test_segments_are_shifted_turned_north_and_placed_on_the_circle(tmp_path):
    # Due east at 2 m/s for 100 s, 1 Hz, then a 10 s standstill, then due west.
    pts = [(float(t), 2.0 * t, 5.0) for t in range(101)]
    pts += [(100.0 + t, 200.0, 5.0) for t in range(1, 11)]
    pts += [(110.0 + t, 200.0 - 2.0 * t, 5.0) for t in range(1, 101)]
    inp, out = tmp_path / "in.csv", tmp_path / "out.csv"
    write_track(inp, pts)
    r = run(inp, out, "--count", "4", "--duration", "40", "--radius", "10", "--min-speed", "1")
    assert r.returncode == 0, r.stderr
    # Starts 0 and 40 (no overlap); 80..120 holds the 10 s standstill but still averages
    # 60 m / 40 s = 1.5 m/s >= --min-speed 1, so it is taken, and then 120.
    assert "starts 0, 40, 80, 120 s" in r.stdout, r.stdout
    g = members(out)
    assert sorted(g) == [0, 1, 2, 3]
    for i, rows in g.items():
        assert rows[0][0] == 0.0 and rows[-1][0] == 40.0
        assert all(k == "bike" for *_, k in rows)
        a = 2 * math.pi * i / 4
        assert math.isclose(rows[0][1], 10 * math.cos(a), abs_tol=2e-3)
        assert math.isclose(rows[0][2], 10 * math.sin(a), abs_tol=2e-3)
        dx, dy = rows[-1][1] - rows[0][1], rows[-1][2] - rows[0][2]
        assert abs(dx) < 2e-3 and dy > 0, (i, dx, dy)
    # Member 0 ran east at 2 m/s: turned north it keeps 80 m in 40 s and its speed.
    dy0 = g[0][-1][2] - g[0][0][2]
    assert math.isclose(dy0, 80.0, abs_tol=2e-3)
    steps = [math.hypot(b[1] - a[1], b[2] - a[2]) for a, b in zip(g[0], g[0][1:])]
    assert all(math.isclose(s, 2.0, abs_tol=2e-3) for s in steps)
    # Deterministic: the same bytes again.
    out2 = tmp_path / "out2.csv"
    run(inp, out2, "--count", "4", "--duration", "40", "--radius", "10", "--min-speed", "1")
    assert out.read_bytes() == out2.read_bytes()


def test_gaps_speed_tolerance_and_too_few_segments(tmp_path):
    # 1 m/s for 60 s, a 30 s gap, 3 m/s for 60 s.
    pts = [(float(t), 1.0 * t, 0.0) for t in range(61)]
    pts += [(90.0 + t, 60.0 + 3.0 * t, 0.0) for t in range(61)]
    inp = tmp_path / "in.csv"
    write_track(inp, pts, kind="walk")
    out = tmp_path / "out.csv"
    r = run(inp, out, "--count", "2", "--duration", "20", "--radius", "0", "--min-speed", "0.5")
    assert r.returncode == 0 and "starts 0, 20 s" in r.stdout, r.stdout + r.stderr
    # Speeds within 10 % of the first: the 3 m/s stretch is refused, so segments
    # 0, 20, 40 and then nothing across the gap.
    r = run(inp, out, "--count", "4", "--duration", "20", "--radius", "0", "--min-speed",
            "0.5", "--speed-tolerance", "0.1")
    assert r.returncode != 0 and "only 3 of 4 segments" in r.stderr, r.stderr
    # Without the tolerance the segment after the gap is taken, never one spanning it.
    r = run(inp, out, "--count", "4", "--duration", "20", "--radius", "0", "--min-speed", "0.5")
    assert r.returncode == 0 and "starts 0, 20, 40, 90 s" in r.stdout, r.stdout + r.stderr
    # Overlap allowed with --min-shift.
    r = run(inp, out, "--count", "3", "--duration", "20", "--radius", "0", "--min-speed",
            "0.5", "--min-shift", "5")
    assert r.returncode == 0 and "starts 0, 5, 10 s" in r.stdout, r.stdout


def test_bad_input_names_the_line(tmp_path):
    inp = tmp_path / "in.csv"
    inp.write_text("t_s,target_id,x_m,y_m,kind\n0,1,0,0,walk\nx,1,0,0,walk\n")
    r = run(inp, tmp_path / "o.csv", "--count", "1", "--duration", "1", "--radius", "0",
            "--min-speed", "0")
    assert r.returncode != 0 and "in.csv:3" in r.stderr, r.stderr
    inp.write_text("t_s,target_id,x_m,y_m,kind\n0,1,0,0,walk\n1,2,0,0,walk\n")
    r = run(inp, tmp_path / "o.csv", "--count", "1", "--duration", "1", "--radius", "0",
            "--min-speed", "0")
    assert r.returncode != 0 and "one track" in r.stderr, r.stderr
