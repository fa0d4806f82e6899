//! The recorder's writer holds the same heap after 300 chunks as after 6,300: nothing per
//! chunk stays in memory. Measured with a counting allocator (live bytes), not with time.
//! The same measurement on `mcap::Writer`, which keeps every chunk index until `finish`,
//! shows the growth this test exists to catch.

// A global allocator is unsafe by nature; this one only forwards to `System` and counts.
#![allow(unsafe_code)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::collections::BTreeMap;
use std::sync::atomic::{AtomicIsize, Ordering};
use uavtrack_recorder::mcap_out::FlatWriter;

struct Counting;
static LIVE: AtomicIsize = AtomicIsize::new(0);

// SAFETY: forwards to the system allocator; only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        LIVE.fetch_add(l.size() as isize, Ordering::Relaxed);
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        LIVE.fetch_sub(l.size() as isize, Ordering::Relaxed);
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(p, l) }
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, new: usize) -> *mut u8 {
        LIVE.fetch_add(new as isize - l.size() as isize, Ordering::Relaxed);
        // SAFETY: same contract as the caller's.
        unsafe { System.realloc(p, l, new) }
    }
}

#[global_allocator]
static ALLOC: Counting = Counting;

const CHUNK_BYTES: u64 = 4096;
/// Messages of ~200 bytes on 8 channels: ~20 per chunk.
fn message(i: u64) -> Vec<u8> {
    format!("{{\"i\":{i},\"x\":[{}]}}", "1.25,".repeat(36)).into_bytes()
}

fn live() -> isize {
    LIVE.load(Ordering::Relaxed)
}

#[test]
fn the_writer_does_not_grow_with_the_log_and_mcap_writer_would() {
    // uavtrack's writer.
    let mut w = FlatWriter::new(std::io::sink(), CHUNK_BYTES, 0).unwrap();
    let s = w.add_schema("S", "jsonschema", b"{}").unwrap();
    let channels: Vec<u16> = (0..8)
        .map(|c| w.add_channel(s, &format!("/t{c}"), "json", &BTreeMap::new()).unwrap())
        .collect();
    let mut i = 0u64;
    let mut write = |w: &mut FlatWriter<std::io::Sink>, n: u64| {
        for _ in 0..n {
            w.write_message(channels[(i % 8) as usize], 0, i, i, &message(i)).unwrap();
            i += 1;
        }
    };
    write(&mut w, 6_000); // ~300 chunks: warm-up (buffers at their size)
    let after_warm_up = live();
    write(&mut w, 120_000); // ~6,000 more chunks
    let after_run = live();
    let flat_growth = after_run - after_warm_up;
    w.finish().unwrap();

    // mcap::Writer on the same messages.
    let mut m = mcap::WriteOptions::new()
        .compression(Some(mcap::Compression::Zstd))
        .compression_threads(0)
        .chunk_size(Some(CHUNK_BYTES))
        .disable_seeking(true)
        .create(mcap::write::NoSeek::new(std::io::sink()))
        .unwrap();
    let s = m.add_schema("S", "jsonschema", b"{}").unwrap();
    let channels: Vec<u16> = (0..8)
        .map(|c| m.add_channel(s, &format!("/t{c}"), "json", &BTreeMap::new()).unwrap())
        .collect();
    let mut j = 0u64;
    let mut write_m = |m: &mut mcap::Writer<_>, n: u64| {
        for _ in 0..n {
            let header = mcap::records::MessageHeader {
                channel_id: channels[(j % 8) as usize],
                sequence: 0,
                log_time: j,
                publish_time: j,
            };
            m.write_to_known_channel(&header, &message(j)).unwrap();
            j += 1;
        }
    };
    write_m(&mut m, 6_000);
    let m_warm = live();
    write_m(&mut m, 120_000);
    let mcap_growth = live() - m_warm;
    m.finish().unwrap();

    eprintln!(
        "live heap growth over ~6,000 chunks: FlatWriter {flat_growth} B, mcap::Writer {mcap_growth} B"
    );
    assert!(
        mcap_growth > 500_000,
        "the measurement sees mcap::Writer's chunk indexes ({mcap_growth} B)"
    );
    assert!(flat_growth.abs() < 16 * 1024, "FlatWriter grew by {flat_growth} B");
}
