//! A minimal Apache Parquet writer for [`Table`]s, written from the format specification
//! (`parquet.thrift`, `Encodings.md` of apache/parquet-format).
//!
//! Layout: `PAR1`, then per column one chunk made of one data page (v1, uncompressed:
//! the tables are a few kB), then the `FileMetaData` in the Thrift compact protocol, its
//! length (4 bytes little endian) and `PAR1`. All columns are in one row group; a table
//! without rows has no row group (the schema is still there).
//!
//! A page is: the definition levels, for a nullable (`OPTIONAL`) column only — a 4-byte
//! little-endian length, then the levels (1 = value present, 0 = null) in the RLE/bit-packed
//! hybrid with bit width 1 — then the non-null values, PLAIN: `DOUBLE` and `INT64` as 8
//! bytes little endian (a `u64` keeps its bits and is annotated unsigned), `BYTE_ARRAY` as a
//! 4-byte little-endian length and the UTF-8 bytes, `BOOLEAN` bit-packed, least significant
//! bit first. `REQUIRED` columns have no levels (maximum definition level 0); no column is
//! repeated, so there are never repetition levels. Column chunk statistics give the null
//! count only (no min/max, hence no column orders).

use super::{ColumnType, Table, TableError, Values};

/// The 4 bytes a Parquet file starts and ends with.
pub const MAGIC: &[u8; 4] = b"PAR1";

/// Thrift compact protocol type ids (field headers and list element types).
mod ct {
    pub const TRUE: u8 = 1;
    pub const FALSE: u8 = 2;
    pub const I8: u8 = 3;
    pub const I16: u8 = 4;
    pub const I32: u8 = 5;
    pub const I64: u8 = 6;
    pub const BINARY: u8 = 8;
    pub const LIST: u8 = 9;
    pub const STRUCT: u8 = 12;
}

/// `parquet.thrift` enum values used here.
mod pq {
    // Type
    pub const BOOLEAN: i32 = 0;
    pub const INT64: i32 = 2;
    pub const DOUBLE: i32 = 5;
    pub const BYTE_ARRAY: i32 = 6;
    // FieldRepetitionType
    pub const REQUIRED: i32 = 0;
    pub const OPTIONAL: i32 = 1;
    // ConvertedType
    pub const UTF8: i32 = 0;
    pub const UINT_64: i32 = 14;
    // Encoding
    pub const PLAIN: i32 = 0;
    pub const RLE: i32 = 3;
    // CompressionCodec
    pub const UNCOMPRESSED: i32 = 0;
    // PageType
    pub const DATA_PAGE: i32 = 0;
    // LogicalType union members
    pub const LOGICAL_STRING: i16 = 1;
    pub const LOGICAL_INTEGER: i16 = 10;
}

/// Writer of one Thrift compact-protocol struct (and the structs nested in it).
struct Compact {
    out: Vec<u8>,
    /// Last field id of each open struct (field ids are written as deltas).
    last: Vec<i16>,
}

fn zigzag(v: i64) -> u64 {
    ((v << 1) ^ (v >> 63)) as u64
}

fn varint(out: &mut Vec<u8>, mut v: u64) {
    while v >= 0x80 {
        out.push((v as u8 & 0x7f) | 0x80);
        v >>= 7;
    }
    out.push(v as u8);
}

impl Compact {
    fn new() -> Self {
        Self { out: Vec::new(), last: vec![0] }
    }

    /// Field header: the id as a delta 1…15 in the high nibble, else the type byte and the
    /// id as a zigzag varint.
    fn field(&mut self, id: i16, ty: u8) {
        let last = self.last.last_mut().expect("an open struct");
        let delta = id - *last;
        if (1..=15).contains(&delta) {
            self.out.push(((delta as u8) << 4) | ty);
        } else {
            self.out.push(ty);
            varint(&mut self.out, zigzag(i64::from(id)));
        }
        *last = id;
    }

    fn i8(&mut self, id: i16, v: i8) {
        self.field(id, ct::I8);
        self.out.push(v as u8);
    }

    fn i16(&mut self, id: i16, v: i16) {
        self.field(id, ct::I16);
        varint(&mut self.out, zigzag(i64::from(v)));
    }

    fn i32(&mut self, id: i16, v: i32) {
        self.field(id, ct::I32);
        varint(&mut self.out, zigzag(i64::from(v)));
    }

    fn i64(&mut self, id: i16, v: i64) {
        self.field(id, ct::I64);
        varint(&mut self.out, zigzag(v));
    }

    fn bool(&mut self, id: i16, v: bool) {
        self.field(id, if v { ct::TRUE } else { ct::FALSE });
    }

    fn binary(&mut self, id: i16, v: &[u8]) {
        self.field(id, ct::BINARY);
        self.raw_binary(v);
    }

    fn raw_binary(&mut self, v: &[u8]) {
        varint(&mut self.out, v.len() as u64);
        self.out.extend_from_slice(v);
    }

    /// Opens a struct-valued field; close it with [`Compact::end`].
    fn begin(&mut self, id: i16) {
        self.field(id, ct::STRUCT);
        self.last.push(0);
    }

    /// Opens a struct that is a list element (no field header).
    fn begin_element(&mut self) {
        self.last.push(0);
    }

    /// Closes a struct: the stop byte.
    fn end(&mut self) {
        self.out.push(0);
        self.last.pop();
    }

    /// A list-valued field's header: the size in the high nibble when below 15.
    fn list(&mut self, id: i16, element: u8, len: usize) {
        self.field(id, ct::LIST);
        if len < 15 {
            self.out.push(((len as u8) << 4) | element);
        } else {
            self.out.push(0xf0 | element);
            varint(&mut self.out, len as u64);
        }
    }

    fn i32_element(&mut self, v: i32) {
        varint(&mut self.out, zigzag(i64::from(v)));
    }

    /// Closes the outermost struct and returns its bytes.
    fn finish(mut self) -> Vec<u8> {
        self.end();
        self.out
    }
}

/// Levels of bit width 1 in the RLE/bit-packed hybrid (without the length prefix).
///
/// A run of 8 or more equal levels is an RLE run (`varint(len << 1)`, then the level in one
/// byte); everything else goes into bit-packed runs (`varint(groups << 1 | 1)`, then 8
/// levels per byte, first level in the least significant bit). A bit-packed run holds whole
/// groups of 8, so it may extend into the start of a long run; only the last group of the
/// page is padded with zeros.
fn hybrid_levels(levels: &[bool]) -> Vec<u8> {
    let n = levels.len();
    let run_at = |i: usize| levels[i..].iter().take_while(|&&l| l == levels[i]).count();
    let mut out = Vec::new();
    let mut i = 0;
    while i < n {
        let run = run_at(i);
        if run >= 8 {
            varint(&mut out, (run as u64) << 1);
            out.push(u8::from(levels[i]));
            i += run;
            continue;
        }
        let start = i;
        loop {
            i += 8;
            if i >= n || run_at(i) >= 8 {
                break;
            }
        }
        let end = i.min(n);
        let groups = (end - start).div_ceil(8);
        varint(&mut out, ((groups as u64) << 1) | 1);
        for g in levels[start..end].chunks(8) {
            out.push(g.iter().enumerate().fold(0u8, |b, (k, &l)| b | (u8::from(l) << k)));
        }
        i = end;
    }
    out
}

/// Booleans bit-packed, first value in the least significant bit (PLAIN for `BOOLEAN`).
fn packed_bools(v: impl Iterator<Item = bool>) -> Vec<u8> {
    let v: Vec<bool> = v.collect();
    v.chunks(8)
        .map(|g| g.iter().enumerate().fold(0u8, |b, (k, &x)| b | (u8::from(x) << k)))
        .collect()
}

/// The physical type of a column.
fn physical(ty: ColumnType) -> i32 {
    match ty {
        ColumnType::F64 => pq::DOUBLE,
        ColumnType::U64 | ColumnType::I64 => pq::INT64,
        ColumnType::Str => pq::BYTE_ARRAY,
        ColumnType::Bool => pq::BOOLEAN,
    }
}

/// Definition levels (if nullable) and PLAIN values of one column: the page body.
fn page_body(values: &Values, nullable: bool) -> Vec<u8> {
    let mut body = Vec::new();
    if nullable {
        let present: Vec<bool> = (0..values.len()).map(|i| !values.is_null(i)).collect();
        let levels = hybrid_levels(&present);
        body.extend_from_slice(&(levels.len() as u32).to_le_bytes());
        body.extend_from_slice(&levels);
    }
    match values {
        Values::F64(v) => v.iter().flatten().for_each(|x| body.extend_from_slice(&x.to_le_bytes())),
        Values::U64(v) => v.iter().flatten().for_each(|x| body.extend_from_slice(&x.to_le_bytes())),
        Values::I64(v) => v.iter().flatten().for_each(|x| body.extend_from_slice(&x.to_le_bytes())),
        Values::Str(v) => {
            for s in v.iter().flatten() {
                body.extend_from_slice(&(s.len() as u32).to_le_bytes());
                body.extend_from_slice(s.as_bytes());
            }
        }
        Values::Bool(v) => body.extend(packed_bools(v.iter().flatten().copied())),
    }
    body
}

fn page_header(rows: i32, body_len: i32) -> Vec<u8> {
    let mut h = Compact::new();
    h.i32(1, pq::DATA_PAGE);
    h.i32(2, body_len); // uncompressed_page_size
    h.i32(3, body_len); // compressed_page_size (no compression)
    h.begin(5); // data_page_header
    h.i32(1, rows); // num_values, nulls included
    h.i32(2, pq::PLAIN);
    h.i32(3, pq::RLE); // definition levels
    h.i32(4, pq::RLE); // repetition levels (none are written)
    h.end();
    h.finish()
}

/// Where a column chunk was written.
struct Chunk {
    offset: i64,
    size: i64,
}

fn too_large(what: &str) -> TableError {
    TableError::Build(format!("{what} too large for a Parquet data page"))
}

/// The table as the bytes of a Parquet file.
///
/// # Errors
/// A column too large for one data page (more than 2 GiB).
pub fn to_parquet(table: &Table) -> Result<Vec<u8>, TableError> {
    let rows = i32::try_from(table.rows()).map_err(|_| too_large("table"))?;
    let mut file = MAGIC.to_vec();
    let mut chunks = Vec::new();
    if rows > 0 {
        for c in table.columns() {
            let body = page_body(&c.values, c.nullable);
            let len = i32::try_from(body.len()).map_err(|_| too_large(&c.name))?;
            let header = page_header(rows, len);
            let offset = file.len() as i64;
            file.extend_from_slice(&header);
            file.extend_from_slice(&body);
            chunks.push(Chunk { offset, size: file.len() as i64 - offset });
        }
    }

    let mut m = Compact::new();
    m.i32(1, 1); // version
    m.list(2, ct::STRUCT, table.columns().len() + 1); // schema, depth first: the root first
    m.begin_element();
    m.binary(4, b"schema");
    m.i32(5, table.columns().len() as i32); // num_children
    m.end();
    for c in table.columns() {
        let ty = c.values.column_type();
        m.begin_element();
        m.i32(1, physical(ty));
        m.i32(3, if c.nullable { pq::OPTIONAL } else { pq::REQUIRED });
        m.binary(4, c.name.as_bytes());
        match ty {
            ColumnType::Str => {
                m.i32(6, pq::UTF8);
                m.begin(10);
                m.begin(pq::LOGICAL_STRING);
                m.end();
                m.end();
            }
            ColumnType::U64 => {
                m.i32(6, pq::UINT_64);
                m.begin(10);
                m.begin(pq::LOGICAL_INTEGER);
                m.i8(1, 64); // bitWidth
                m.bool(2, false); // isSigned
                m.end();
                m.end();
            }
            ColumnType::F64 | ColumnType::I64 | ColumnType::Bool => {}
        }
        m.end();
    }
    m.i64(3, i64::from(rows));
    m.list(4, ct::STRUCT, usize::from(rows > 0)); // row_groups
    if rows > 0 {
        let total: i64 = chunks.iter().map(|c| c.size).sum();
        m.begin_element();
        m.list(1, ct::STRUCT, chunks.len()); // columns
        for (c, chunk) in table.columns().iter().zip(&chunks) {
            m.begin_element(); // ColumnChunk
            m.i64(2, 0); // file_offset: no ColumnMetaData outside the footer
            m.begin(3); // meta_data
            m.i32(1, physical(c.values.column_type()));
            let encodings: &[i32] = if c.nullable { &[pq::PLAIN, pq::RLE] } else { &[pq::PLAIN] };
            m.list(2, ct::I32, encodings.len());
            encodings.iter().for_each(|e| m.i32_element(*e));
            m.list(3, ct::BINARY, 1); // path_in_schema
            m.raw_binary(c.name.as_bytes());
            m.i32(4, pq::UNCOMPRESSED);
            m.i64(5, i64::from(rows)); // num_values
            m.i64(6, chunk.size); // total_uncompressed_size (page header included)
            m.i64(7, chunk.size); // total_compressed_size
            m.i64(9, chunk.offset); // data_page_offset
            m.begin(12); // statistics
            m.i64(3, c.values.null_count() as i64);
            m.end();
            m.end();
            m.end();
        }
        m.i64(2, total); // total_byte_size
        m.i64(3, i64::from(rows));
        m.i64(5, chunks[0].offset); // file_offset of the first page
        m.i64(6, total); // total_compressed_size
        m.i16(7, 0); // ordinal
        m.end();
    }
    m.binary(6, format!("uavtrack version {}", env!("CARGO_PKG_VERSION")).as_bytes());
    let footer = m.finish();
    file.extend_from_slice(&footer);
    file.extend_from_slice(&(footer.len() as u32).to_le_bytes());
    file.extend_from_slice(MAGIC);
    Ok(file)
}

#[cfg(test)]
mod tests {
    use std::collections::BTreeMap;

    use super::*;
    use crate::table::Column;

    /// A Thrift compact-protocol value, as read back by the test reader below.
    #[derive(Debug, Clone, PartialEq)]
    enum T {
        Bool(bool),
        Int(i64),
        Bin(Vec<u8>),
        List(Vec<T>),
        Struct(BTreeMap<i16, T>),
    }

    impl T {
        fn get(&self, id: i16) -> Option<&T> {
            match self {
                T::Struct(m) => m.get(&id),
                _ => None,
            }
        }
        fn int(&self, id: i16) -> i64 {
            match self.get(id) {
                Some(T::Int(v)) => *v,
                other => panic!("field {id}: {other:?}"),
            }
        }
        fn list(&self, id: i16) -> &[T] {
            match self.get(id) {
                Some(T::List(v)) => v,
                other => panic!("field {id}: {other:?}"),
            }
        }
        fn bin(&self, id: i16) -> &[u8] {
            match self.get(id) {
                Some(T::Bin(v)) => v,
                other => panic!("field {id}: {other:?}"),
            }
        }
    }

    /// A minimal reader of what [`to_parquet`] writes, independent of the writer's code.
    struct Reader<'a> {
        b: &'a [u8],
        p: usize,
    }

    impl Reader<'_> {
        fn byte(&mut self) -> u8 {
            self.p += 1;
            self.b[self.p - 1]
        }
        fn uvarint(&mut self) -> u64 {
            let (mut v, mut shift) = (0u64, 0);
            loop {
                let b = self.byte();
                v |= u64::from(b & 0x7f) << shift;
                shift += 7;
                if b < 0x80 {
                    return v;
                }
            }
        }
        fn svarint(&mut self) -> i64 {
            let u = self.uvarint();
            (u >> 1) as i64 ^ -((u & 1) as i64)
        }
        fn eight(&mut self) -> [u8; 8] {
            self.take(8).try_into().unwrap()
        }
        fn take(&mut self, n: usize) -> &[u8] {
            self.p += n;
            &self.b[self.p - n..self.p]
        }
        fn value(&mut self, ty: u8) -> T {
            match ty {
                1 => T::Bool(true),
                2 => T::Bool(false),
                3 => T::Int(i64::from(self.byte() as i8)),
                4..=6 => T::Int(self.svarint()),
                8 => {
                    let n = self.uvarint() as usize;
                    T::Bin(self.take(n).to_vec())
                }
                9 => {
                    let h = self.byte();
                    let n = match h >> 4 {
                        15 => self.uvarint() as usize,
                        n => usize::from(n),
                    };
                    T::List((0..n).map(|_| self.value(h & 0x0f)).collect())
                }
                12 => self.strukt(),
                _ => panic!("unexpected compact type {ty} at {}", self.p),
            }
        }
        fn strukt(&mut self) -> T {
            let (mut m, mut last) = (BTreeMap::new(), 0i16);
            loop {
                let h = self.byte();
                if h == 0 {
                    return T::Struct(m);
                }
                let id = match h >> 4 {
                    0 => self.svarint() as i16,
                    d => last + i16::from(d),
                };
                last = id;
                let v = self.value(h & 0x0f);
                m.insert(id, v);
            }
        }
        /// `n` levels of bit width 1 in the hybrid encoding.
        fn levels(&mut self, n: usize) -> Vec<bool> {
            let mut out = Vec::new();
            while out.len() < n {
                let h = self.uvarint();
                if h & 1 == 0 {
                    let v = self.byte() == 1;
                    out.extend(std::iter::repeat_n(v, (h >> 1) as usize));
                } else {
                    for _ in 0..(h >> 1) {
                        let b = self.byte();
                        out.extend((0..8).map(|k| b >> k & 1 == 1));
                    }
                }
            }
            out.truncate(n);
            out
        }
    }

    /// Reads a file written by [`to_parquet`] back into a table.
    fn read(file: &[u8]) -> Table {
        assert_eq!(&file[..4], MAGIC);
        assert_eq!(&file[file.len() - 4..], MAGIC);
        let len = u32::from_le_bytes(file[file.len() - 8..file.len() - 4].try_into().unwrap());
        let start = file.len() - 8 - len as usize;
        let mut r = Reader { b: &file[..file.len() - 8], p: start };
        let meta = r.strukt();
        assert_eq!(r.p, file.len() - 8, "the footer length is exact");
        assert_eq!(meta.int(1), 1);
        let rows = meta.int(3) as usize;
        let schema = meta.list(2);
        assert_eq!(schema[0].int(5) as usize, schema.len() - 1);
        let chunks: &[T] = match meta.list(4) {
            [] => &[],
            [g] => {
                assert_eq!(g.int(3) as usize, rows);
                g.list(1)
            }
            _ => panic!("one row group at most"),
        };
        let mut columns = Vec::new();
        for (i, el) in schema[1..].iter().enumerate() {
            let name = String::from_utf8(el.bin(4).to_vec()).unwrap();
            let nullable = el.int(3) == 1;
            let ty = match (el.int(1), el.get(6)) {
                (5, None) => ColumnType::F64,
                (2, Some(T::Int(14))) => ColumnType::U64,
                (2, None) => ColumnType::I64,
                (6, Some(T::Int(0))) => ColumnType::Str,
                (0, None) => ColumnType::Bool,
                other => panic!("{name}: {other:?}"),
            };
            let mut present = vec![true; rows];
            let mut body = Reader { b: &[], p: 0 };
            if let Some(chunk) = chunks.get(i) {
                let meta = chunk.get(3).unwrap();
                assert_eq!(meta.list(3), [T::Bin(name.clone().into_bytes())]);
                assert_eq!(meta.int(5) as usize, rows);
                let offset = meta.int(9) as usize;
                let mut p = Reader { b: file, p: offset };
                let header = p.strukt();
                let size = header.int(3) as usize;
                assert_eq!(p.p + size - offset, meta.int(7) as usize, "chunk size");
                assert_eq!(header.get(5).unwrap().int(1) as usize, rows);
                body = Reader { b: &file[p.p..p.p + size], p: 0 };
                if nullable {
                    let n = u32::from_le_bytes(body.take(4).try_into().unwrap()) as usize;
                    let at = body.p;
                    present = body.levels(rows);
                    assert_eq!(body.p, at + n, "level length");
                }
                assert_eq!(
                    meta.get(12).unwrap().int(3) as usize,
                    present.iter().filter(|p| !**p).count()
                );
            }
            let values = match ty {
                ColumnType::F64 => Values::F64(
                    present.iter().map(|&p| p.then(|| f64::from_le_bytes(body.eight()))).collect(),
                ),
                ColumnType::U64 => Values::U64(
                    present.iter().map(|&p| p.then(|| u64::from_le_bytes(body.eight()))).collect(),
                ),
                ColumnType::I64 => Values::I64(
                    present.iter().map(|&p| p.then(|| i64::from_le_bytes(body.eight()))).collect(),
                ),
                ColumnType::Str => Values::Str(
                    present
                        .iter()
                        .map(|&p| {
                            p.then(|| {
                                let n = u32::from_le_bytes(body.take(4).try_into().unwrap());
                                String::from_utf8(body.take(n as usize).to_vec()).unwrap()
                            })
                        })
                        .collect(),
                ),
                ColumnType::Bool => {
                    let n = present.iter().filter(|p| **p).count();
                    let bytes = body.take(n.div_ceil(8)).to_vec();
                    let mut k = 0;
                    Values::Bool(
                        present
                            .iter()
                            .map(|&p| {
                                p.then(|| {
                                    k += 1;
                                    bytes[(k - 1) / 8] >> ((k - 1) % 8) & 1 == 1
                                })
                            })
                            .collect(),
                    )
                }
            };
            assert_eq!(body.p, body.b.len(), "{name}: the page is consumed exactly");
            columns.push(Column { name, nullable, values });
        }
        Table::new(columns).unwrap()
    }

    #[test]
    fn known_answer_layout_of_a_tiny_file() {
        let t = Table::new(vec![Column::required("x", vec![1i64, 2])]).unwrap();
        let file = to_parquet(&t).unwrap();
        let created_by = format!("uavtrack version {}", env!("CARGO_PKG_VERSION"));
        // Derived by hand from parquet.thrift and the compact protocol.
        let mut expect: Vec<u8> = b"PAR1".to_vec();
        // PageHeader: type DATA_PAGE, sizes 16, 16, data_page_header {2 values, PLAIN, RLE, RLE}.
        expect.extend([0x15, 0x00, 0x15, 0x20, 0x15, 0x20, 0x2c, 0x15, 0x04, 0x15, 0x00]);
        expect.extend([0x15, 0x06, 0x15, 0x06, 0x00, 0x00]);
        expect.extend(1i64.to_le_bytes());
        expect.extend(2i64.to_le_bytes());
        let footer_at = expect.len();
        // FileMetaData: version 1; schema [root "schema" with 1 child, x INT64 REQUIRED].
        expect.extend([0x15, 0x02, 0x19, 0x2c, 0x48, 0x06]);
        expect.extend(b"schema");
        expect.extend([0x15, 0x02, 0x00, 0x15, 0x04, 0x25, 0x00, 0x18, 0x01, b'x', 0x00]);
        // num_rows 2; one row group with one column chunk (file_offset 0, meta_data {INT64,
        // [PLAIN], ["x"], UNCOMPRESSED, 2 values, 33 bytes, 33 bytes, page at 4,
        // statistics {null_count 0}}), total_byte_size 33, 2 rows, at 4, 33 bytes, ordinal 0.
        expect.extend([0x16, 0x04, 0x19, 0x1c, 0x19, 0x1c, 0x26, 0x00, 0x1c, 0x15, 0x04]);
        expect.extend([0x19, 0x15, 0x00, 0x19, 0x18, 0x01, b'x', 0x15, 0x00, 0x16, 0x04]);
        expect.extend([0x16, 0x42, 0x16, 0x42, 0x26, 0x08, 0x3c, 0x36, 0x00, 0x00, 0x00, 0x00]);
        expect.extend([0x16, 0x42, 0x16, 0x04, 0x26, 0x08, 0x16, 0x42, 0x14, 0x00, 0x00]);
        // created_by, stop.
        expect.extend([0x28, created_by.len() as u8]);
        expect.extend(created_by.as_bytes());
        expect.push(0x00);
        let footer_len = (expect.len() - footer_at) as u32;
        expect.extend(footer_len.to_le_bytes());
        expect.extend(b"PAR1");
        assert_eq!(file, expect);
        assert_eq!(read(&file), t);
    }

    #[test]
    fn levels_use_rle_and_bit_packed_runs() {
        let l = |s: &str| s.bytes().map(|b| b == b'1').collect::<Vec<bool>>();
        assert_eq!(hybrid_levels(&l("")), [] as [u8; 0]);
        assert_eq!(hybrid_levels(&l("1111111111")), [0x14, 0x01]); // RLE: 10 ones
        assert_eq!(hybrid_levels(&l("101")), [0x03, 0b101]); // one bit-packed group, padded
        // 9 nulls then 2 present: RLE 9 zeros, then a padded group.
        assert_eq!(hybrid_levels(&l("00000000011")), [0x12, 0x00, 0x03, 0b11]);
        // 2 present then 12 nulls: one bit-packed group reaches into the nulls (whole groups
        // of 8), the 6 left are a group too (a run shorter than 8).
        assert_eq!(hybrid_levels(&l("11000000000000")), [0x05, 0b11, 0x00]);
        // 3 present then 20 nulls: the group ends at 8, then RLE for the 15 nulls left.
        assert_eq!(hybrid_levels(&l("11100000000000000000000")), [0x03, 0b111, 0x1e, 0x00]);
    }

    fn all_types(rows: usize) -> Table {
        let opt = |i: usize| i % 7 != 3 && !(10..25).contains(&i);
        Table::new(vec![
            Column::required("run", (0..rows as u64).collect::<Vec<_>>()),
            Column::optional(
                "x",
                (0..rows).map(|i| opt(i).then(|| i as f64 / 3.0 - 5.0)).collect::<Vec<_>>(),
            ),
            Column::optional(
                "u",
                (0..rows).map(|i| opt(i + 1).then_some(u64::MAX - i as u64)).collect::<Vec<_>>(),
            ),
            Column::optional(
                "i",
                (0..rows).map(|i| opt(i + 2).then_some(i as i64 - 20)).collect::<Vec<_>>(),
            ),
            Column::optional(
                "s",
                (0..rows)
                    .map(|i| {
                        opt(i + 3)
                            .then(|| if i % 5 == 0 { String::new() } else { format!("é{i},\"") })
                    })
                    .collect::<Vec<_>>(),
            ),
            Column::required("name", (0..rows).map(|i| format!("r{i}")).collect::<Vec<_>>()),
            Column::optional(
                "b",
                (0..rows).map(|i| opt(i + 4).then_some(i % 3 == 0)).collect::<Vec<_>>(),
            ),
            Column::required("flag", (0..rows).map(|i| i % 2 == 1).collect::<Vec<_>>()),
            Column::optional("none", vec![None::<f64>; rows]),
        ])
        .unwrap()
    }

    #[test]
    fn every_type_round_trips() {
        for rows in [0, 1, 7, 8, 9, 40, 100] {
            let t = all_types(rows);
            let file = to_parquet(&t).unwrap();
            assert_eq!(read(&file), t, "{rows} rows");
        }
        // More than 14 columns: the long list header.
        let many: Vec<Column> = (0..20)
            .map(|i| Column::optional(format!("c{i}"), vec![Some(i as f64), None]))
            .collect();
        let t = Table::new(many).unwrap();
        assert_eq!(read(&to_parquet(&t).unwrap()), t);
    }

    #[test]
    fn the_report_tables_round_trip() {
        let r = crate::analyze::report::Report::empty("a.mcap".into(), Some("bad".into()));
        let t = crate::table::runs_table(&[r.clone(), r]).unwrap();
        assert_eq!(read(&to_parquet(&t).unwrap()), t);
    }
}
