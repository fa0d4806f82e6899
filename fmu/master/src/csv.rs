//! A [`Sink`] writing every snapshot as one CSV row: column `time` (s), then
//! `instance.variable` for every output of every instance (instances and variables in name
//! order, as in [`Snapshot::outputs`]). Reals in the shortest form that parses back to the
//! same `f64` (the `zmij` algorithm: positional from 10⁻⁵ to below 10¹⁶, else an exponent,
//! `1e-6`, `1e+16`; `NaN`, `inf`, `-inf` for the non-finite), integers in decimal, booleans
//! `true`/`false`, strings quoted when they contain `,`, `"` or a line break.

use std::io::Write;

use crate::sink::{RunInfo, Sink, SinkError, Snapshot, Value};

/// CSV writer sink.
#[derive(Debug)]
pub struct CsvSink<W: Write> {
    out: W,
    columns: Option<usize>,
    /// The row being written (kept between rows: no allocation per row).
    line: String,
}

impl<W: Write> CsvSink<W> {
    /// Writes to `out` (wrap files in a `BufWriter`).
    pub fn new(out: W) -> Self {
        Self { out, columns: None, line: String::new() }
    }

    /// The writer back.
    pub fn into_inner(self) -> W {
        self.out
    }
}

/// Appends one cell (written in place, no allocation per value): reals as the shortest
/// text that parses back to them, integers in decimal, booleans `true`/`false`, a string
/// quoted when it needs it.
fn push_field(line: &mut String, v: &Value) {
    match v {
        // zmij: the same shortest round-trip digits as `{x:?}`, ~3× faster (the CSV of a
        // 60 s, 10-target co-simulation is 1.6 million reals; docs/performance.md).
        Value::Real(x) => line.push_str(zmij::Buffer::new().format(*x)),
        Value::Int(x) => push_int(line, *x),
        Value::Bool(b) => line.push_str(if *b { "true" } else { "false" }),
        Value::Str(s) if s.contains([',', '"', '\n', '\r']) => {
            line.push('"');
            line.push_str(&s.replace('"', "\"\""));
            line.push('"');
        }
        Value::Str(s) => line.push_str(s),
    }
}

/// Appends `x` in decimal (what `{x}` writes, without the formatting machinery, which
/// took a tenth of a co-simulation's time for the integer columns).
fn push_int(line: &mut String, x: i64) {
    let mut digits = [0u8; 20];
    let mut n = x.unsigned_abs();
    let mut at = digits.len();
    loop {
        at -= 1;
        digits[at] = b'0' + (n % 10) as u8;
        n /= 10;
        if n == 0 {
            break;
        }
    }
    if x < 0 {
        line.push('-');
    }
    for &d in &digits[at..] {
        line.push(char::from(d));
    }
}

fn io(e: std::io::Error) -> SinkError {
    SinkError(format!("CSV: {e}"))
}

impl<W: Write> Sink for CsvSink<W> {
    fn start(&mut self, _info: &RunInfo) -> Result<(), SinkError> {
        Ok(())
    }

    fn sample(&mut self, s: &Snapshot) -> Result<(), SinkError> {
        let n: usize = s.outputs.values().map(|m| m.len()).sum();
        match self.columns {
            None => {
                let mut line = String::from("time");
                for (inst, m) in &s.outputs {
                    for var in m.keys() {
                        line.push(',');
                        line.push_str(inst);
                        line.push('.');
                        line.push_str(var);
                    }
                }
                writeln!(self.out, "{line}").map_err(io)?;
                self.columns = Some(n);
            }
            Some(c) if c != n => {
                return Err(SinkError(format!(
                    "CSV: {n} values at t = {}, header has {c}",
                    s.time_s
                )));
            }
            Some(_) => {}
        }
        let mut line = std::mem::take(&mut self.line);
        line.clear();
        push_field(&mut line, &Value::Real(s.time_s));
        for m in s.outputs.values() {
            for v in m.values() {
                line.push(',');
                push_field(&mut line, v);
            }
        }
        line.push('\n');
        let r = self.out.write_all(line.as_bytes()).map_err(io);
        self.line = line;
        r
    }

    fn finish(&mut self) -> Result<(), SinkError> {
        self.out.flush().map_err(io)
    }
}

/// A [`Sink`] keeping every snapshot in memory (tests, small runs).
#[derive(Debug, Default)]
pub struct CollectSink {
    /// The run info given to `start`.
    pub info: Option<RunInfo>,
    /// Every snapshot.
    pub snapshots: Vec<Snapshot>,
    /// Whether `finish` was called.
    pub finished: bool,
}

impl Sink for CollectSink {
    fn start(&mut self, info: &RunInfo) -> Result<(), SinkError> {
        self.info = Some(info.clone());
        Ok(())
    }

    fn sample(&mut self, s: &Snapshot) -> Result<(), SinkError> {
        self.snapshots.push(s.clone());
        Ok(())
    }

    fn finish(&mut self) -> Result<(), SinkError> {
        self.finished = true;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Integers, booleans and strings are written as their Rust text (`{x}`), strings
    /// quoted and their quotes doubled when they hold a separator.
    #[test]
    fn cells_of_integers_booleans_and_strings_are_their_text() {
        let ints =
            [0, 1, -1, 9, 10, -10, 99, 100, 12_345, i64::from(i32::MAX), i64::from(i32::MIN)];
        for x in ints.into_iter().chain([i64::MAX, i64::MIN, i64::MAX - 1, i64::MIN + 1]) {
            let mut line = String::new();
            push_field(&mut line, &Value::Int(x));
            assert_eq!(line, x.to_string());
        }
        for x in (-100_000..100_000).step_by(7) {
            let mut line = String::new();
            push_field(&mut line, &Value::Int(x));
            assert_eq!(line, x.to_string());
        }
        let cell = |v: Value| {
            let mut line = String::new();
            push_field(&mut line, &v);
            line
        };
        assert_eq!(cell(Value::Bool(true)), "true");
        assert_eq!(cell(Value::Bool(false)), "false");
        assert_eq!(cell(Value::Str("plain".into())), "plain");
        assert_eq!(cell(Value::Str("a,b".into())), "\"a,b\"");
        assert_eq!(cell(Value::Str("say \"hi\"".into())), "\"say \"\"hi\"\"\"");
    }

    /// Every real of a CSV cell parses back to the same bits (reals drawn over the whole
    /// bit space, plus the special values), so the text is a lossless record.
    #[test]
    fn reals_round_trip_bit_for_bit() {
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = || {
            // splitmix64
            state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
            let mut z = state;
            z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
            z ^ (z >> 31)
        };
        let specials =
            [0.0, -0.0, 1.0, -1.5, 1e-7, 1e16, 1e300, 5e-324, f64::MAX, f64::MIN_POSITIVE];
        let drawn: Vec<f64> = (0..200_000).map(|_| f64::from_bits(next())).collect();
        for &x in specials.iter().chain(&drawn) {
            let mut line = String::new();
            push_field(&mut line, &Value::Real(x));
            if x.is_nan() {
                assert_eq!(line, "NaN");
                continue;
            }
            let back: f64 = line.parse().unwrap_or_else(|e| panic!("{line:?}: {e}"));
            assert_eq!(back.to_bits(), x.to_bits(), "{x:?} written as {line}");
        }
        for (x, text) in [(f64::INFINITY, "inf"), (f64::NEG_INFINITY, "-inf"), (0.25, "0.25")] {
            let mut line = String::new();
            push_field(&mut line, &Value::Real(x));
            assert_eq!(line, text);
        }
    }
}
