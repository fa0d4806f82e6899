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
}

impl<W: Write> CsvSink<W> {
    /// Writes to `out` (wrap files in a `BufWriter`).
    pub fn new(out: W) -> Self {
        Self { out, columns: None }
    }

    /// The writer back.
    pub fn into_inner(self) -> W {
        self.out
    }
}

fn field(v: &Value) -> String {
    match v {
        Value::Str(s) if s.contains([',', '"', '\n', '\r']) => {
            format!("\"{}\"", s.replace('"', "\"\""))
        }
        v => v.to_text(),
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
        let mut line = format!("{:?}", s.time_s);
        for m in s.outputs.values() {
            for v in m.values() {
                line.push(',');
                line.push_str(&field(v));
            }
        }
        writeln!(self.out, "{line}").map_err(io)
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
