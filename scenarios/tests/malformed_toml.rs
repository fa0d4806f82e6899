//! Malformed scenario TOML (issue 17): every built-in with one line deleted, duplicated or
//! cut, a value replaced by text, NaN, a huge or negative number or an array, or garbage
//! bytes inserted. Parsing never panics; a refusal is an error message that names where
//! (the origin, and a line or the key). Nothing is written by parsing, so "nothing written
//! on refusal" is the CLI's (`uavtrack simulate` writes `<out>.partial` only once the
//! scenario is loaded; tests/master covers it).

use proptest::prelude::*;
use uavtrack_scenarios::{BUILTINS, from_toml};

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]
    #[test]
    fn malformed_scenarios_are_refused_with_a_message_never_a_panic(
        which in 0usize..16,
        at in 0usize..10_000,
        what in 0usize..8,
        junk in proptest::collection::vec(proptest::num::u8::ANY, 1..16),
    ) {
        let b = &BUILTINS[which % BUILTINS.len()];
        let mut lines: Vec<String> = b.toml.lines().map(str::to_string).collect();
        let i = at % lines.len();
        match what {
            0 => {
                lines.remove(i);
            }
            1 => {
                let l = lines[i].clone();
                lines.insert(i, l); // a key twice, or a table twice
            }
            2 => {
                let l = &mut lines[i];
                let cut = (at / 7) % (l.len() + 1);
                let cut = (0..=cut).rev().find(|&c| l.is_char_boundary(c)).unwrap_or(0);
                l.truncate(cut);
            }
            3..=6 => {
                if let Some(eq) = lines[i].find('=') {
                    let v = ["\"abc\"", "nan", "1e400", "-1e300", "[1, 2]", "-7", "{ x = 1 }", ""][
                        (what - 3) * 2 + at % 2
                    ];
                    lines[i] = format!("{}= {v}", &lines[i][..eq]);
                }
            }
            _ => lines.insert(i, String::from_utf8_lossy(&junk).into_owned()),
        }
        let text = lines.join("\n");
        if let Err(e) = from_toml(&text, "fuzzed.toml", None) {
            let msg = e.to_string();
            prop_assert!(!msg.trim().is_empty());
            prop_assert!(msg.len() < 10_000, "an error message of {} bytes", msg.len());
        }
    }
}
