//! Malformed SSP archives, generated (issue 17): the exported `tracking-gimbaled` system
//! with its `SystemStructure.ssd` changed — a line deleted, doubled or cut, an attribute
//! value replaced by text, NaN, a huge or negative number or nothing, garbage bytes
//! inserted, an element nested thousands deep — or the archive's bytes cut or flipped.
//! `open` never panics; a refusal names the file (and, for the .ssd, the element or line);
//! a mutation the format tolerates opens as a system. Needs `cargo xtask fmu --test-hooks`.

use std::path::PathBuf;
use std::sync::OnceLock;

use proptest::prelude::*;
use uavtrack_master::SimOptions;
use uavtrack_ssp::{ReadOptions, SSD_NAME, export, open};

mod common;
// Stored: re-deflating the FMUs for every case would dominate the test's time.
use common::{CompressionMethod::Stored, entries, zip_of};

fn exported() -> &'static Vec<u8> {
    static GOOD: OnceLock<Vec<u8>> = OnceLock::new();
    GOOD.get_or_init(|| {
        let dir = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../target/fmu"));
        assert!(dir.join("fmi3/tracker.fmu").is_file(), "run `cargo xtask fmu --test-hooks` first");
        let opts = SimOptions { fmu_dir: Some(dir), software_version: Some("test".to_owned()) };
        let mut s = uavtrack_scenarios::load("tracking-gimbaled").unwrap();
        s.apply_sets(&["duration_s=1"]).unwrap();
        export(&s, &opts, "test").unwrap()
    })
}

/// The .ssd text with one mutation `what` at position `at`.
fn mutate_ssd(text: &str, what: usize, at: usize, junk: &[u8]) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let i = at % lines.len();
    match what {
        0 => {
            lines.remove(i);
        }
        1 => {
            let l = lines[i].clone();
            lines.insert(i, l);
        }
        2 => {
            let l = &mut lines[i];
            let cut = (at / 7) % (l.len() + 1);
            let cut = (0..=cut).rev().find(|&c| l.is_char_boundary(c)).unwrap_or(0);
            l.truncate(cut);
        }
        3..=5 => {
            // The k-th attribute value of the file replaced.
            let quotes: Vec<usize> = text.match_indices("=\"").map(|(p, _)| p + 2).collect();
            let start = quotes[at % quotes.len()];
            let end = start + text[start..].find('"').unwrap();
            let v = ["abc", "nan", "1e400", "-1e300", "", "-7"][(what - 3) * 2 + at % 2];
            return format!("{}{v}{}", &text[..start], &text[end..]);
        }
        6 => {
            // An element nested deep inside the system.
            let depth = 500 + at % 5000;
            let deep =
                format!("{}{}", "<ssd:Elements>".repeat(depth), "</ssd:Elements>".repeat(depth));
            lines.insert(i, deep);
        }
        _ => lines.insert(i, String::from_utf8_lossy(junk).into_owned()),
    }
    lines.join("\n")
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]
    #[test]
    fn malformed_ssp_archives_are_refused_by_name_never_with_a_panic(
        what in 0usize..10,
        at in 0usize..100_000,
        junk in proptest::collection::vec(proptest::num::u8::ANY, 1..24),
    ) {
        let good = exported();
        let (bytes, in_ssd) = match what {
            0..=7 => {
                let mut e = entries(good);
                prop_assert_eq!(&e[0].0, SSD_NAME);
                let text = String::from_utf8(e[0].1.clone()).unwrap();
                e[0].1 = mutate_ssd(&text, what, at, &junk).into_bytes();
                (zip_of(&e, Stored), true)
            }
            8 => (good[..at % good.len()].to_vec(), false),
            _ => {
                let mut b = good.clone();
                let i = at % b.len();
                b[i] ^= junk[0] | 1;
                (b, false)
            }
        };
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("system.ssp");
        std::fs::write(&path, &bytes).unwrap();
        match std::panic::catch_unwind(|| open(&path, &ReadOptions::default())) {
            Err(_) => prop_assert!(false, "open panicked (mutation {what} at {at})"),
            Ok(Ok(_)) => {}
            Ok(Err(e)) => {
                let msg = e.to_string();
                prop_assert!(!msg.trim().is_empty());
                prop_assert!(msg.len() < 10_000, "an error message of {} bytes", msg.len());
                if in_ssd {
                    prop_assert!(
                        msg.contains(SSD_NAME) || msg.contains("line"),
                        "the error does not say where: {msg}"
                    );
                } else {
                    prop_assert!(msg.contains("system.ssp") || msg.contains("resources/"), "{msg}");
                }
            }
        }
        // Nothing is left behind beside the archive.
        let left: Vec<_> = std::fs::read_dir(dir.path()).unwrap().map(|e| e.unwrap().file_name()).collect();
        prop_assert_eq!(left.len(), 1, "{:?}", left);
    }
}
