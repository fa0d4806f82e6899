//! Fuzz-style robustness of the ROS 2 path: every message of the rosbag2 test bags
//! (`fixtures/logs/rosbag2/`) truncated, byte-flipped and given huge counts, each decoded
//! (as defined and reshaped for the analysis); the schemas byte-flipped and parsed; the bag
//! files truncated and flipped and read through `dump`, `info` and `analyze`. Nothing may
//! panic, and every error must be printable and, for CDR, name its byte offset.
//! Deterministic: a fixed xorshift sequence.

use std::path::PathBuf;
use std::sync::Arc;

use uavtrack_analyzer::analyze::{AnalyzeOptions, analyze_file};
use uavtrack_analyzer::decode::Decoder;
use uavtrack_analyzer::read::{ChannelInfo, LogFile};
use uavtrack_analyzer::ros2::Schema;

/// xorshift64*: a fixed, dependency-free sequence (the cases are the same on every run).
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

fn bags() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(uavtrack_fixtures::dir().join("logs/rosbag2"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "mcap"))
        .filter(|p| !p.to_string_lossy().contains("wrong_rmw"))
        .collect();
    v.sort();
    assert_eq!(v.len(), 5, "{v:?}");
    v
}

fn readable(s: &str) -> bool {
    !s.trim().is_empty() && s.chars().all(|c| !c.is_control() || c == '\n' || c == '\t')
}

/// Every (channel, message) of the bags, as read.
fn messages() -> Vec<(Arc<ChannelInfo>, Vec<u8>)> {
    let mut out = Vec::new();
    for b in bags() {
        let log = LogFile::open(&b).unwrap();
        let mut s = log.messages(None).unwrap();
        while let Some(m) = s.next_message() {
            let m = m.unwrap();
            out.push((Arc::clone(m.channel), m.data.to_vec()));
        }
    }
    out
}

fn mutate(rng: &mut Rng, data: &[u8]) -> (Vec<u8>, String) {
    let mut d = data.to_vec();
    match rng.below(4) {
        0 => {
            let n = rng.below(d.len());
            d.truncate(n);
            (d, format!("truncated to {n}"))
        }
        1 => {
            let k = 1 + rng.below(4);
            for _ in 0..k {
                let i = rng.below(d.len());
                if let Some(b) = d.get_mut(i) {
                    *b ^= 1 << rng.below(8);
                }
            }
            (d, format!("{k} bit flips"))
        }
        2 => {
            // A huge count (or length) at an aligned word after the header.
            let words = d.len().saturating_sub(4) / 4;
            let i = 4 + 4 * rng.below(words);
            if let Some(w) = d.get_mut(i..i + 4) {
                w.copy_from_slice(&[0xFF, 0xFF, 0xFF, 0x7F - (rng.below(2) as u8)]);
            }
            (d, format!("huge word at {i}"))
        }
        _ => {
            // The other byte order, or an unsupported encapsulation.
            if d.len() > 1 {
                d[1] = rng.below(12) as u8;
            }
            (d, "encapsulation changed".into())
        }
    }
}

#[test]
fn mutated_messages_never_panic_and_errors_name_the_offset() {
    let msgs = messages();
    assert!(msgs.len() > 1000, "{}", msgs.len());
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let (mut ok, mut failed) = (0u32, 0u32);
    let decoders: Vec<Decoder> = msgs.iter().map(|(c, _)| Decoder::for_channel(c)).collect();
    for case in 0..4000 {
        let k = rng.below(msgs.len());
        let (ch, data) = &msgs[k];
        let (bad, what) = mutate(&mut rng, data);
        let label = format!("case {case}: {} message, {what}", ch.topic);
        let dec = &decoders[k];
        let r = std::panic::catch_unwind(|| {
            (
                dec.decode_value(&ch.topic, &bad).map(|_| ()),
                dec.decode::<serde_json::Value>(&ch.topic, &bad).map(|_| ()),
            )
        })
        .unwrap_or_else(|_| panic!("{label}: panicked"));
        for e in [r.0.err(), r.1.err()].into_iter().flatten() {
            let text = e.to_string();
            assert!(readable(&text), "{label}: unreadable {text:?}");
            assert!(text.contains("CDR: at byte "), "{label}: {text}");
            failed += 1;
        }
        ok += 1;
    }
    eprintln!(
        "{} messages; 4000 mutated, {failed} of their 8000 decodes failed, every error printable",
        msgs.len()
    );
    assert!(ok == 4000 && failed > 1000, "{failed} errors");
}

#[test]
fn mutated_schemas_never_panic_and_errors_name_the_line() {
    let msgs = messages();
    let mut rng = Rng(42);
    let mut errors = 0;
    for case in 0..2000 {
        let (ch, _) = &msgs[rng.below(msgs.len())];
        let mut text = ch.schema_data.to_vec();
        for _ in 0..1 + rng.below(3) {
            let i = rng.below(text.len());
            if let Some(b) = text.get_mut(i) {
                let alphabet = b"abz09 =#[]<>/\n\"'";
                *b = alphabet[rng.below(alphabet.len())];
            }
        }
        let text = String::from_utf8_lossy(&text);
        let r = std::panic::catch_unwind(|| Schema::parse_ros2msg(&ch.schema_name, &text))
            .unwrap_or_else(|_| panic!("case {case}: schema parse panicked"));
        if let Err(e) = r {
            let t = e.to_string();
            assert!(readable(&t) && t.contains(", line "), "case {case}: {t}");
            errors += 1;
        }
    }
    eprintln!("2000 mutated schemas, {errors} errors, each naming its line");
    assert!(errors > 100, "{errors}");
}

#[test]
fn mutated_bag_files_never_panic() {
    let dir = tempfile::tempdir().unwrap();
    let mut rng = Rng(7);
    for (b, bag) in bags().iter().enumerate() {
        let bytes = std::fs::read(bag).unwrap();
        for case in 0..60 {
            let mut d = bytes.clone();
            if case % 2 == 0 {
                d.truncate(rng.below(d.len()));
            } else {
                for _ in 0..1 + rng.below(8) {
                    let i = rng.below(d.len());
                    d[i] ^= 1 << rng.below(8);
                }
            }
            let p = dir.path().join(format!("{b}_{case}.mcap"));
            std::fs::write(&p, &d).unwrap();
            let label = format!("{} case {case}", bag.display());
            std::panic::catch_unwind(|| {
                if let Ok(it) = uavtrack_analyzer::dump::messages(&p, None) {
                    for item in it {
                        if let Err(e) = item {
                            assert!(readable(&e.to_string()), "{label}: {e}");
                        }
                    }
                }
                let _ = uavtrack_analyzer::info::file_info(&p, false);
                let _ = analyze_file(&p, &AnalyzeOptions::default());
            })
            .unwrap_or_else(|_| panic!("{label}: panicked"));
        }
    }
}
