//! The input CSV (fmpy's input format), the communication grid, and the output CSV.
//!
//! # How fmpy applies inputs in Co-Simulation, and how this reference does the same
//!
//! `fmpy.simulate_fmu(input=…)` (fmpy 0.3.x, `simulation.Input`) sets the inputs once
//! per communication step, at its start t_n, and the FMU holds them over the step. The
//! value set at t_n is:
//!
//! - continuous Real/Float64 inputs: linear interpolation between the rows around t_n;
//!   where the time column repeats (t_i = t_{i+1}: an input event), the value after the
//!   event, i.e. the last row with that time; before the first row the first value,
//!   after the last row the last value;
//! - discrete inputs (Integer/Boolean, or Real with variability discrete/tunable): the
//!   value of the last row whose time is ≤ t_n (within fmpy's `isclose`, relative 1e-9).
//!
//! [`InputTable::value_at`] implements exactly that rule, so a master and this reference
//! apply the same value over each step for any input file. fmpy also inserts an extra
//! communication point at every input event (repeated time, or a change of a discrete
//! input) that is not on the regular grid; this reference refuses such files
//! ([`InputTable::check_events_on_grid`]) instead of reproducing the extra points, so
//! tests put every change on a grid point (piecewise-constant inputs, written as two
//! rows with the same time at each change).

use std::fmt::Write as _;

/// fmpy's `math.isclose(a, b)`: relative tolerance 1e-9, no absolute tolerance.
#[must_use]
pub fn isclose(a: f64, b: f64) -> bool {
    a == b || (a - b).abs() <= 1e-9 * a.abs().max(b.abs())
}

/// An input CSV: a `time` column, then one column per input variable.
#[derive(Debug, Clone, PartialEq)]
pub struct InputTable {
    names: Vec<String>,
    t: Vec<f64>,
    /// cols[j][i]: column j (after time) at row i.
    cols: Vec<Vec<f64>>,
}

impl InputTable {
    /// A table without columns (no input file).
    #[must_use]
    pub fn empty() -> Self {
        Self { names: Vec::new(), t: Vec::new(), cols: Vec::new() }
    }

    /// Parses CSV text: header `time,name,…` (names may be double-quoted), then rows of
    /// numbers (booleans as 0/1 or true/false). Times must be nondecreasing.
    pub fn parse(text: &str) -> Result<Self, String> {
        let mut lines = text.lines().filter(|l| !l.trim().is_empty());
        let header = lines.next().ok_or("input CSV: empty file")?;
        let mut names: Vec<String> =
            header.split(',').map(|s| s.trim().trim_matches('"').to_string()).collect();
        if names.first().map(String::as_str) != Some("time") {
            return Err(format!("input CSV: the first column must be `time`, not `{}`", names[0]));
        }
        names.remove(0);
        let mut t = Vec::new();
        let mut cols = vec![Vec::new(); names.len()];
        for (i, line) in lines.enumerate() {
            let cells: Vec<&str> = line.split(',').map(str::trim).collect();
            if cells.len() != names.len() + 1 {
                return Err(format!(
                    "input CSV row {}: {} cells, expected {}",
                    i + 1,
                    cells.len(),
                    names.len() + 1
                ));
            }
            let num = |s: &str| -> Result<f64, String> {
                match s {
                    "true" | "True" => Ok(1.0),
                    "false" | "False" => Ok(0.0),
                    _ => s
                        .parse::<f64>()
                        .map_err(|_| format!("input CSV row {}: `{s}` is not a number", i + 1)),
                }
            };
            let ti = num(cells[0])?;
            if t.last().is_some_and(|&prev| ti < prev) {
                return Err(format!("input CSV row {}: time {ti} goes backwards", i + 1));
            }
            t.push(ti);
            for (c, cell) in cols.iter_mut().zip(&cells[1..]) {
                c.push(num(cell)?);
            }
        }
        if t.is_empty() {
            return Err("input CSV: no rows".into());
        }
        Ok(Self { names, t, cols })
    }

    /// Reads and parses a file.
    pub fn read(path: &str) -> Result<Self, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
        Self::parse(&text).map_err(|e| format!("{path}: {e}"))
    }

    /// The input names (columns after `time`).
    #[must_use]
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// Index of the column `name`.
    #[must_use]
    pub fn column(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }

    /// Fails unless every column is one of `known` (a misspelt input would otherwise be
    /// ignored silently, by fmpy and by this reference alike).
    pub fn check_names(&self, known: &[String]) -> Result<(), String> {
        match self.names.iter().find(|n| !known.contains(n)) {
            Some(n) => Err(format!("input CSV: `{n}` is not an input of this FMU")),
            None => Ok(()),
        }
    }

    /// Fails if an input event (a repeated time, or a change of a discrete column) lies
    /// off the communication grid `grid` (fmpy would add a communication point there).
    pub fn check_events_on_grid(&self, discrete: &[bool], grid: &[f64]) -> Result<(), String> {
        let on_grid = |t: f64| grid.iter().any(|&g| isclose(g, t));
        for i in 1..self.t.len() {
            let repeated = self.t[i] == self.t[i - 1];
            let discrete_change =
                self.cols.iter().zip(discrete).any(|(c, &d)| d && c[i] != c[i - 1]);
            if (repeated || discrete_change) && !on_grid(self.t[i]) {
                return Err(format!(
                    "input CSV: an input event at t = {} is not a communication point",
                    self.t[i]
                ));
            }
        }
        Ok(())
    }

    /// The value of column `col` that fmpy sets at the start `time` of a communication
    /// step (see the module doc): linear interpolation (continuous) or the last row at
    /// or before `time` (discrete), the value after an event at an event time.
    #[must_use]
    pub fn value_at(&self, col: usize, time: f64, discrete: bool) -> f64 {
        let (t, v) = (&self.t, &self.cols[col]);
        let n = t.len();
        if n < 2 {
            return v[0];
        }
        // numpy.searchsorted(t, time, side="left"): first index with t[i] >= time.
        let i0 = t.partition_point(|&ti| ti < time);
        if i0 == 0 {
            return v[0];
        }
        if i0 == n {
            return v[n - 1];
        }
        if discrete {
            let mut i = i0 - 1;
            while i + 1 < n && (t[i + 1] < time || isclose(time, t[i + 1])) {
                i += 1;
            }
            return v[i];
        }
        if isclose(time, t[i0]) && i0 < n - 1 && isclose(t[i0], t[i0 + 1]) {
            let mut i = i0;
            while i < n - 1 && isclose(t[i], t[i + 1]) {
                i += 1;
            }
            return v[i];
        }
        let (a, b) = (i0 - 1, i0);
        let w0 = (t[b] - time) / (t[b] - t[a]);
        let w1 = 1.0 - w0;
        w0 * v[a] + w1 * v[b]
    }
}

/// The inputs of one FMU bound to the columns of an input table: each input's value
/// at a communication point is the table's (fmpy's rule) or, without a column, its
/// start value.
#[derive(Debug, Clone)]
pub struct BoundInputs {
    table: InputTable,
    /// Per input: its column, or None.
    cols: Vec<Option<usize>>,
    /// Per input: the start value (after `--set`).
    starts: Vec<f64>,
    /// Per input: Integer/Boolean (discrete for fmpy) rather than a continuous Real.
    discrete: Vec<bool>,
}

impl BoundInputs {
    /// Binds `names` (with their start values and kinds) to `table`'s columns; fails on
    /// a column that is no input, or an input event off the grid.
    pub fn new(
        table: &InputTable,
        names: &[String],
        starts: Vec<f64>,
        discrete: Vec<bool>,
        grid: &[f64],
    ) -> Result<Self, String> {
        table.check_names(names)?;
        let cols: Vec<Option<usize>> = names.iter().map(|n| table.column(n)).collect();
        let mut col_discrete = vec![false; table.names().len()];
        for (c, &d) in cols.iter().zip(&discrete) {
            if let Some(c) = c {
                col_discrete[*c] = d;
            }
        }
        table.check_events_on_grid(&col_discrete, grid)?;
        Ok(Self { table: table.clone(), cols, starts, discrete })
    }

    /// Every input's value over the step that starts at `t_s`.
    #[must_use]
    pub fn at(&self, t_s: f64) -> Vec<f64> {
        self.cols
            .iter()
            .zip(&self.starts)
            .zip(&self.discrete)
            .map(|((c, &start), &d)| c.map_or(start, |c| self.table.value_at(c, t_s, d)))
            .collect()
    }
}

/// The communication points t_n = n · step, n = 0..=N with N · step = stop, computed as
/// fmpy computes them (`start + (n + 1) * output_interval`, start 0).
pub fn grid(step_s: f64, stop_s: f64) -> Result<Vec<f64>, String> {
    if !(step_s.is_finite() && step_s > 0.0 && stop_s.is_finite() && stop_s > 0.0) {
        return Err(format!("--step {step_s} --stop {stop_s}: both must be positive"));
    }
    let n = (stop_s / step_s).round();
    if !isclose(n * step_s, stop_s) || !(1.0..=1e8).contains(&n) {
        return Err(format!("--stop {stop_s} is not a whole number of --step {step_s}"));
    }
    Ok((0..=n as u64).map(|k| k as f64 * step_s).collect())
}

/// One output cell.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Cell {
    /// A Float64 output (written in shortest round-trip form, so it reads back exactly).
    F(f64),
    /// An Int32 output.
    I(i32),
    /// A Boolean output (0/1).
    B(bool),
}

/// The output CSV: a header and one row per communication point.
#[derive(Debug, Clone, Default)]
pub struct OutputTable {
    text: String,
    width: usize,
}

impl OutputTable {
    /// A table with the columns `time` and `names`.
    #[must_use]
    pub fn new(names: &[String]) -> Self {
        let mut text = String::from("time");
        for n in names {
            text.push(',');
            text.push_str(n);
        }
        text.push('\n');
        Self { text, width: names.len() }
    }

    /// Appends the row of time `t_s`.
    pub fn row(&mut self, t_s: f64, cells: &[Cell]) {
        assert_eq!(cells.len(), self.width, "row width");
        let _ = write!(self.text, "{t_s:e}");
        for c in cells {
            let _ = match c {
                Cell::F(x) => write!(self.text, ",{x:e}"),
                Cell::I(i) => write!(self.text, ",{i}"),
                Cell::B(b) => write!(self.text, ",{}", u8::from(*b)),
            };
        }
        self.text.push('\n');
    }

    /// The CSV text.
    #[must_use]
    pub fn into_text(self) -> String {
        self.text
    }
}

/// Parses a `--set` value as f64.
pub fn parse_f64(name: &str, v: &str) -> Result<f64, String> {
    v.parse::<f64>().map_err(|_| format!("--set {name}={v}: not a number"))
}

/// Parses a `--set` value as i32.
pub fn parse_i32(name: &str, v: &str) -> Result<i32, String> {
    v.parse::<i32>().map_err(|_| format!("--set {name}={v}: not an integer"))
}

/// Parses a `--set` value as a boolean (true/false/1/0).
pub fn parse_bool(name: &str, v: &str) -> Result<bool, String> {
    match v {
        "true" | "True" | "1" => Ok(true),
        "false" | "False" | "0" => Ok(false),
        _ => Err(format!("--set {name}={v}: not a boolean")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table() -> InputTable {
        InputTable::parse("time,\"u\",d\n0,1,0\n1,1,0\n1,3,1\n2,5,1\n").unwrap()
    }

    #[test]
    fn continuous_values_follow_fmpy() {
        let t = table();
        assert_eq!(t.value_at(0, -1.0, false), 1.0); // hold the first value
        assert_eq!(t.value_at(0, 0.5, false), 1.0);
        assert_eq!(t.value_at(0, 1.0, false), 3.0); // after the event
        assert_eq!(t.value_at(0, 1.5, false), 4.0); // linear
        assert_eq!(t.value_at(0, 9.0, false), 5.0); // hold the last value
    }

    #[test]
    fn discrete_values_follow_fmpy() {
        let t = table();
        assert_eq!(t.value_at(1, 0.999, true), 0.0);
        assert_eq!(t.value_at(1, 1.0, true), 1.0);
        assert_eq!(t.value_at(1, 1.0 + 1e-12, true), 1.0);
    }

    #[test]
    fn off_grid_events_are_refused() {
        let t = table();
        assert!(t.check_events_on_grid(&[false, true], &[0.0, 1.0, 2.0]).is_ok());
        assert!(t.check_events_on_grid(&[false, true], &[0.0, 0.5, 1.5, 2.0]).is_err());
    }

    #[test]
    fn grid_is_n_times_step() {
        let g = grid(0.1, 1.0).unwrap();
        assert_eq!(g.len(), 11);
        assert_eq!(g[3], 3.0 * 0.1);
        assert!(grid(0.3, 1.0).is_err());
    }
}
