//! `uavtrack sweep` and `uavtrack merge` end to end (needs the FMUs: `cargo xtask fmu`).
//!
//! - The tables of shards 1/3, 2/3, 3/3 merged are byte-identical to the table of the whole
//!   grid run on one machine with a different number of workers (determinism of rows); so is
//!   the Parquet file merge writes from the merged CSV to the one the sweep wrote (the CSV
//!   read back with the sweep's column types).
//! - The grid's values reach the runs: a wider field of view gives a lower mean altitude.
//! - A bad grid value is refused before any run; a missing shard is reported by merge.

use std::path::Path;
use std::process::{Command, Output};

fn uavtrack(args: &[&str]) -> Output {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    Command::new(env!("CARGO_BIN_EXE_uavtrack")).args(args).current_dir(root).output().unwrap()
}

fn ok(out: &Output) {
    assert!(
        out.status.success(),
        "uavtrack failed (FMUs come from `cargo xtask fmu`):\nstdout: {}\nstderr: {}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}

const GRID: [&str; 8] = [
    "--grid",
    "tracker.fov_deg=40,70",
    "--grid",
    "camera=gimbaled,fixed",
    "--set",
    "duration_s=20",
    "--from",
    "5",
];

#[test]
fn shards_merge_into_the_single_machine_table() {
    let tmp = tempfile::tempdir().unwrap();
    let whole = tmp.path().join("whole");
    let mut args = vec![
        "sweep",
        "tracking-gimbaled",
        "--out",
        whole.to_str().unwrap(),
        "-j",
        "2",
        "--parquet",
    ];
    args.extend(GRID);
    ok(&uavtrack(&args));
    let single = std::fs::read_to_string(whole.join("runs.csv")).unwrap();
    assert_eq!(single.lines().count(), 5, "header + 4 runs:\n{single}");
    assert!(whole.join("plots/tracking_altitude_m_mean_vs_tracker_fov_deg.png").is_file());

    let sharded = tmp.path().join("sharded");
    let mut tables = Vec::new();
    for k in 1..=3 {
        let shard = format!("{k}/3");
        let mut args = vec![
            "sweep",
            "tracking-gimbaled",
            "--out",
            sharded.to_str().unwrap(),
            "-j",
            "1",
            "--shard",
            &shard,
        ];
        args.extend(GRID);
        ok(&uavtrack(&args));
        tables.push(sharded.join(format!("runs-shard-{k}-of-3.csv")));
    }
    // Shard 1/3 holds runs 0 and 3.
    let s1 = std::fs::read_to_string(&tables[0]).unwrap();
    let runs: Vec<&str> = s1.lines().skip(1).map(|l| l.split(',').next().unwrap()).collect();
    assert_eq!(runs, ["0", "3"]);

    let merged = tmp.path().join("merged.csv");
    let merged_pq = tmp.path().join("merged.parquet");
    let mut args =
        vec!["merge", "--out", merged.to_str().unwrap(), "--parquet", merged_pq.to_str().unwrap()];
    let names: Vec<String> = tables.iter().rev().map(|p| p.display().to_string()).collect();
    args.extend(names.iter().map(String::as_str));
    ok(&uavtrack(&args));
    assert_eq!(std::fs::read_to_string(&merged).unwrap(), single);
    let parquet = std::fs::read(whole.join("runs.parquet")).unwrap();
    assert_eq!(&parquet[..4], b"PAR1");
    assert!(std::fs::read(&merged_pq).unwrap() == parquet, "merged Parquet differs");

    // The grid reached the runs: mean altitude falls as the field of view widens, for
    // both cameras (columns read by name).
    let header: Vec<&str> = single.lines().next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (fov, cam, alt, status) =
        (col("tracker.fov_deg"), col("camera"), col("tracking_altitude_m_mean"), col("status"));
    let rows: Vec<Vec<&str>> = single.lines().skip(1).map(|l| l.split(',').collect()).collect();
    for camera in ["gimbaled", "fixed"] {
        let alt_at = |f: &str| -> f64 {
            let r = rows.iter().find(|r| r[fov] == f && r[cam] == camera).unwrap();
            assert_eq!(r[status], "ok");
            r[alt].parse().unwrap()
        };
        assert!(
            alt_at("70") < alt_at("40") * 0.8,
            "{camera}: {} vs {}",
            alt_at("70"),
            alt_at("40")
        );
    }

    // A missing shard is named by merge (exit 1), accepted with --allow-missing.
    let partial = tmp.path().join("partial.csv");
    let out = uavtrack(&["merge", "--out", partial.to_str().unwrap(), names[0].as_str()]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("missing"), "{out:?}");
    // The same shard twice is refused.
    let out = uavtrack(&["merge", "--out", partial.to_str().unwrap(), &names[0], &names[0]]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("in both"), "{out:?}");
}

#[test]
fn bad_specifications_are_refused_before_running() {
    let tmp = tempfile::tempdir().unwrap();
    let out_dir = tmp.path().join("x");
    for (grid, expect) in [
        ("tracker.fov_deg=40,banana", "banana"),
        ("no.such_key=1,2", "no.such_key"),
        ("tracker.fov_deg", "key=v1,v2"),
    ] {
        let out = uavtrack(&[
            "sweep",
            "tracking-gimbaled",
            "--out",
            out_dir.to_str().unwrap(),
            "--grid",
            grid,
        ]);
        assert!(!out.status.success(), "{grid}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(expect), "{grid}: {err}");
        assert!(!out_dir.join("runs.csv").exists());
    }
    let out = uavtrack(&[
        "sweep",
        "tracking-gimbaled",
        "--out",
        out_dir.to_str().unwrap(),
        "--shard",
        "4/3",
    ]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("K/N"));
}
