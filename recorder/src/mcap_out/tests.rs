//! The flat writer against the `mcap` crate's reader: every record readable, CRCs right,
//! the summary's indexes pointing where they say.

use super::FlatWriter;
use std::collections::BTreeMap;
use std::io::Cursor;

/// Writes a small log: two schemas, three channels, metadata before and after, one
/// attachment, `n` messages on the channels in turn with `chunk` bytes per chunk.
fn sample_log(n: u64, chunk: u64) -> Vec<u8> {
    let mut w = FlatWriter::new(Cursor::new(Vec::new()), chunk, 0).unwrap();
    w.write_metadata("run", &BTreeMap::from([("seed".into(), "7".into())])).unwrap();
    w.attach(0, 0, "scenario.toml", "application/toml", b"duration_s = 1\n").unwrap();
    let s1 = w.add_schema("A", "jsonschema", br#"{"type":"object"}"#).unwrap();
    let s2 = w.add_schema("B", "jsonschema", br#"{"type":"array"}"#).unwrap();
    let meta = BTreeMap::from([("k".to_string(), "v".to_string())]);
    let c0 = w.add_channel(s1, "/a", "json", &BTreeMap::new()).unwrap();
    let c1 = w.add_channel(s2, "/b", "json", &meta).unwrap();
    let c2 = w.add_channel(s1, "/c", "json", &BTreeMap::new()).unwrap();
    assert_eq!((s1, s2, c0, c1, c2), (1, 2, 0, 1, 2));
    for i in 0..n {
        let ch = [c0, c1, c2][(i % 3) as usize];
        let data = format!("{{\"i\":{i},\"pad\":\"{}\"}}", "x".repeat((i % 17) as usize));
        w.write_message(ch, (i / 3) as u32, i * 1000, i * 1000, data.as_bytes()).unwrap();
    }
    w.write_metadata("end", &BTreeMap::from([("samples".into(), n.to_string())])).unwrap();
    w.finish().unwrap().into_inner()
}

#[test]
fn every_message_reads_back_in_order_with_its_channel_and_schema() {
    let bytes = sample_log(1000, 2048);
    let messages: Vec<_> = mcap::MessageStream::new(&bytes).unwrap().map(Result::unwrap).collect();
    assert_eq!(messages.len(), 1000);
    for (i, m) in messages.iter().enumerate() {
        let i = i as u64;
        assert_eq!(m.log_time, i * 1000);
        assert_eq!(m.publish_time, i * 1000);
        assert_eq!(m.sequence, (i / 3) as u32);
        assert_eq!(m.channel.topic, ["/a", "/b", "/c"][(i % 3) as usize]);
        let schema = m.channel.schema.as_ref().unwrap();
        assert_eq!(schema.name, ["A", "B", "A"][(i % 3) as usize]);
        let text = std::str::from_utf8(&m.data).unwrap();
        assert!(text.starts_with(&format!("{{\"i\":{i},")), "{text}");
    }
    assert_eq!(messages[1].channel.metadata.get("k").map(String::as_str), Some("v"));
}

#[test]
fn the_summary_counts_and_indexes_what_the_data_section_holds() {
    let bytes = sample_log(1000, 2048);
    let summary = mcap::Summary::read(&bytes).unwrap().expect("a summary");
    let stats = summary.stats.as_ref().unwrap();
    assert_eq!(stats.message_count, 1000);
    assert_eq!((stats.schema_count, stats.channel_count), (2, 3));
    assert_eq!((stats.attachment_count, stats.metadata_count), (1, 2));
    assert_eq!((stats.message_start_time, stats.message_end_time), (0, 999_000));
    assert_eq!(stats.channel_message_counts, BTreeMap::from([(0, 334), (1, 333), (2, 333)]));
    assert!(summary.chunk_indexes.len() > 10, "{} chunks", summary.chunk_indexes.len());
    assert_eq!(stats.chunk_count as usize, summary.chunk_indexes.len());
    assert_eq!(summary.attachment_indexes.len(), 1);
    assert_eq!(summary.metadata_indexes.len(), 2);
    // Chunk indexes: contiguous times; each message index found where the index says, and
    // every message reached through it (the indexed read a viewer does to seek).
    let mut seen = 0;
    let mut last_end = None;
    for ci in &summary.chunk_indexes {
        assert_eq!(ci.compression, "zstd");
        assert!(ci.message_start_time <= ci.message_end_time);
        if let Some(end) = last_end {
            assert!(ci.message_start_time > end);
        }
        last_end = Some(ci.message_end_time);
        let indexes = summary.read_message_indexes(&bytes, ci).unwrap();
        assert_eq!(indexes.len(), ci.message_index_offsets.len());
        for entries in indexes.values() {
            for e in entries {
                let m = summary.seek_message(&bytes, ci, e).unwrap();
                assert_eq!(m.log_time, e.log_time);
                seen += 1;
            }
        }
    }
    assert_eq!(seen, 1000);
    let a = mcap::read::attachment(&bytes, &summary.attachment_indexes[0]).unwrap();
    assert_eq!((a.name.as_str(), &a.data[..]), ("scenario.toml", &b"duration_s = 1\n"[..]));
    let m = mcap::read::metadata(&bytes, &summary.metadata_indexes[1]).unwrap();
    assert_eq!(m.name, "end");
}

/// The data-section CRC (DataEnd) and the summary CRC (Footer), recomputed here.
#[test]
fn the_crcs_cover_what_the_specification_says() {
    let bytes = sample_log(300, 1024);
    let n = bytes.len();
    assert_eq!(&bytes[..8], super::MAGIC);
    assert_eq!(&bytes[n - 8..], super::MAGIC);
    let footer = n - 8 - 29;
    assert_eq!(bytes[footer], 0x02);
    let u64_at = |i: usize| u64::from_le_bytes(bytes[i..i + 8].try_into().unwrap());
    let summary_start = u64_at(footer + 9) as usize;
    let summary_crc = u32::from_le_bytes(bytes[footer + 25..footer + 29].try_into().unwrap());
    assert_eq!(summary_crc, crc32fast::hash(&bytes[summary_start..footer + 25]));
    let data_end = summary_start - 13;
    assert_eq!(bytes[data_end], 0x0F);
    let data_crc = u32::from_le_bytes(bytes[data_end + 9..data_end + 13].try_into().unwrap());
    assert_eq!(data_crc, crc32fast::hash(&bytes[..data_end]));
    // The reader's own CRC checks (chunks) pass too.
    assert_eq!(mcap::MessageStream::new(&bytes).unwrap().count(), 300);
}

#[test]
fn the_same_input_gives_the_same_bytes_and_chunks_follow_the_size() {
    assert_eq!(sample_log(500, 1500), sample_log(500, 1500));
    let few = mcap::Summary::read(&sample_log(500, 1 << 20)).unwrap().unwrap();
    assert_eq!(few.chunk_indexes.len(), 1);
    let many = mcap::Summary::read(&sample_log(500, 512)).unwrap().unwrap();
    assert!(many.chunk_indexes.len() > 20);
    for ci in &many.chunk_indexes {
        assert!(ci.uncompressed_size >= 512 || ci == many.chunk_indexes.last().unwrap());
        assert!(ci.uncompressed_size < 512 + 100);
    }
}

#[test]
fn an_empty_log_is_still_a_valid_file() {
    let mut w = FlatWriter::new(Cursor::new(Vec::new()), 1024, 0).unwrap();
    let s = w.add_schema("A", "jsonschema", b"{}").unwrap();
    w.add_channel(s, "/a", "json", &BTreeMap::new()).unwrap();
    let bytes = w.finish().unwrap().into_inner();
    assert_eq!(mcap::MessageStream::new(&bytes).unwrap().count(), 0);
    let summary = mcap::Summary::read(&bytes).unwrap().unwrap();
    assert_eq!(summary.stats.unwrap().message_count, 0);
    assert!(summary.chunk_indexes.is_empty());
    assert_eq!(summary.channels.len(), 1);
}

#[test]
fn misuse_is_an_error_not_a_panic() {
    let mut w = FlatWriter::new(Cursor::new(Vec::new()), 1024, 0).unwrap();
    assert!(w.write_message(0, 0, 0, 0, b"{}").is_err(), "no such channel");
    assert!(w.add_channel(5, "/a", "json", &BTreeMap::new()).is_err(), "no such schema");
    assert!(FlatWriter::new(Cursor::new(Vec::new()), 1024, u32::MAX).is_err());
}
