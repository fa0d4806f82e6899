//! The sample logs in `logs/` are current: each is regenerated with `uavtrack simulate` (the
//! arguments of `logs/logs.txt`) into a temporary directory and must be byte-identical.
//! Needs the FMUs (`cargo xtask fmu`); after an intended change run `scripts/make-logs.sh`.

use std::path::Path;
use std::process::Command;

#[test]
fn sample_logs_are_current() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let list = std::fs::read_to_string(root.join("logs/logs.txt")).expect("logs/logs.txt");
    let tmp = tempfile::tempdir().unwrap();
    let mut checked = 0;
    let mut stale = Vec::new();
    for line in list.lines().map(str::trim).filter(|l| !l.is_empty() && !l.starts_with('#')) {
        let words: Vec<&str> = line.split_whitespace().collect();
        let (file, scenario, args) = (words[0], words[1], &words[2..]);
        let out = tmp.path().join(file);
        let run = Command::new(env!("CARGO_BIN_EXE_uavtrack"))
            .arg("simulate")
            .arg(scenario)
            .arg("--out")
            .arg(&out)
            .args(args)
            .current_dir(&root)
            .output()
            .unwrap();
        assert!(
            run.status.success(),
            "uavtrack simulate {scenario} failed (the FMUs come from `cargo xtask fmu`):\n{}",
            String::from_utf8_lossy(&run.stderr)
        );
        let fresh = std::fs::read(&out).unwrap();
        let committed = std::fs::read(root.join("logs").join(file))
            .unwrap_or_else(|e| panic!("logs/{file}: {e}; run scripts/make-logs.sh"));
        if fresh != committed {
            stale.push(file.to_string());
        }
        checked += 1;
    }
    assert!(checked >= 5, "every built-in has a sample log");
    assert!(stale.is_empty(), "stale sample logs {stale:?}: run scripts/make-logs.sh and commit");
}
