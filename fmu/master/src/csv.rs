//! A [`Sink`] writing every snapshot as one CSV row: column `time` (s), then
//! `instance.variable` for every output of every instance (instances and variables in name
//! order, as in [`Snapshot::outputs`]). Reals in Rust's shortest round-trip form
//! (`{:?}`), integers in decimal, booleans `true`/`false`, strings quoted when they contain
//! `,`, `"` or a line break.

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

/// Appends one cell: the value's [`Value::to_text`] form (written in place, no
/// allocation per value), a string quoted when it needs it.
fn push_field(line: &mut String, v: &Value) {
    use std::fmt::Write as _;
    // Writing into a String cannot fail.
    let _ = match v {
        Value::Real(x) => write!(line, "{x:?}"),
        Value::Int(x) => write!(line, "{x}"),
        Value::Bool(b) => write!(line, "{b}"),
        Value::Str(s) if s.contains([',', '"', '\n', '\r']) => {
            write!(line, "\"{}\"", s.replace('"', "\"\""))
        }
        Value::Str(s) => write!(line, "{s}"),
    };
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
