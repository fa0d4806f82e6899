//! Output tables: one row per log, and one row per target per log, written as CSV or
//! Parquet by the project's own small code (no dataframe library). Column names are the
//! report's JSON keys with `.` replaced by `_` (`tracking_mean_retention`,
//! `servo_translation_rate_per_s`, …); missing values are null.
//!
//! A [`Table`] is a list of typed, named [`Column`]s of equal length: `f64`, `u64`, `i64`,
//! UTF-8 strings or booleans, each value optional. A column is *required* (never null) or
//! *nullable*; Parquet records that as the field's `REQUIRED`/`OPTIONAL` repetition.
//!
//! The file formats:
//!
//! - **CSV** ([`csv`]): RFC 4180, `,` separated, `\n` line ends, a header line. A null is an
//!   empty field; an empty string is `""`, so the two stay distinct. A string is quoted when
//!   it is empty or contains `,`, `"`, CR or LF (quotes doubled inside). Floats are written in
//!   the shortest form that parses back to the same `f64` (the `zmij` algorithm, the one
//!   `serde_json` uses for the JSON report): positional notation with at least one decimal
//!   (`1.0`, `0.00001`, `84.53161672861326`) for decimal exponents −5 … 15, otherwise
//!   scientific with a signed exponent (`9.99e-6`, `1e+16`); `NaN`, `inf`, `-inf`. Integers
//!   in decimal, booleans `true`/`false`. These are the bytes the previous (polars) writer
//!   produced, so older tables and new ones merge byte for byte.
//! - **Parquet** ([`parquet`]): one row group, one uncompressed v1 data page per column,
//!   PLAIN values, definition levels in the RLE/bit-packed hybrid for nullable columns,
//!   strings as `BYTE_ARRAY` annotated UTF8/STRING, `u64` as `INT64` annotated
//!   UINT_64/INTEGER(64, unsigned), the footer in the Thrift compact protocol.

pub mod csv;
pub mod parquet;

use std::path::{Path, PathBuf};

use crate::analyze::report::{Report, ServoReport, TargetReport, TrackingReport};

/// Table file format.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TableFormat {
    /// Comma-separated text with a header.
    Csv,
    /// Apache Parquet.
    Parquet,
}

/// Why a table could not be built, read or written.
#[derive(Debug, thiserror::Error)]
pub enum TableError {
    /// Writing the file failed.
    #[error("{path}: {what}")]
    Write {
        /// The file.
        path: String,
        /// What failed.
        what: String,
    },
    /// The columns do not form a table (lengths differ, a name twice, a null in a required
    /// column, no such column).
    #[error("table: {0}")]
    Build(String),
    /// A CSV text could not be read back.
    #[error("CSV line {line}: {what}")]
    Read {
        /// 1-based line of the text (the header is line 1).
        line: usize,
        /// What is wrong.
        what: String,
    },
}

/// The type of a column's values.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ColumnType {
    /// 64-bit float.
    F64,
    /// Unsigned 64-bit integer.
    U64,
    /// Signed 64-bit integer.
    I64,
    /// UTF-8 string.
    Str,
    /// Boolean.
    Bool,
}

/// A column's values, `None` = null.
#[derive(Debug, Clone, PartialEq)]
pub enum Values {
    /// 64-bit floats.
    F64(Vec<Option<f64>>),
    /// Unsigned 64-bit integers.
    U64(Vec<Option<u64>>),
    /// Signed 64-bit integers.
    I64(Vec<Option<i64>>),
    /// UTF-8 strings.
    Str(Vec<Option<String>>),
    /// Booleans.
    Bool(Vec<Option<bool>>),
}

macro_rules! values_from {
    ($t:ty, $v:ident) => {
        impl From<Vec<Option<$t>>> for Values {
            fn from(v: Vec<Option<$t>>) -> Self {
                Values::$v(v)
            }
        }
        impl From<Vec<$t>> for Values {
            fn from(v: Vec<$t>) -> Self {
                Values::$v(v.into_iter().map(Some).collect())
            }
        }
    };
}
values_from!(f64, F64);
values_from!(u64, U64);
values_from!(i64, I64);
values_from!(String, Str);
values_from!(bool, Bool);

impl Values {
    /// Number of values (nulls included).
    #[must_use]
    pub fn len(&self) -> usize {
        match self {
            Values::F64(v) => v.len(),
            Values::U64(v) => v.len(),
            Values::I64(v) => v.len(),
            Values::Str(v) => v.len(),
            Values::Bool(v) => v.len(),
        }
    }

    /// Whether there are no values.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The type of the values.
    #[must_use]
    pub fn column_type(&self) -> ColumnType {
        match self {
            Values::F64(_) => ColumnType::F64,
            Values::U64(_) => ColumnType::U64,
            Values::I64(_) => ColumnType::I64,
            Values::Str(_) => ColumnType::Str,
            Values::Bool(_) => ColumnType::Bool,
        }
    }

    /// Whether value `i` is null (`false` past the end).
    #[must_use]
    pub fn is_null(&self, i: usize) -> bool {
        match self {
            Values::F64(v) => v.get(i).is_some_and(Option::is_none),
            Values::U64(v) => v.get(i).is_some_and(Option::is_none),
            Values::I64(v) => v.get(i).is_some_and(Option::is_none),
            Values::Str(v) => v.get(i).is_some_and(Option::is_none),
            Values::Bool(v) => v.get(i).is_some_and(Option::is_none),
        }
    }

    /// Number of nulls.
    #[must_use]
    pub fn null_count(&self) -> usize {
        (0..self.len()).filter(|&i| self.is_null(i)).count()
    }

    /// Value `i` as CSV text (`None` for null or past the end); strings unquoted.
    #[must_use]
    pub fn text(&self, i: usize) -> Option<String> {
        match self {
            Values::F64(v) => v.get(i).copied().flatten().map(format_f64),
            Values::U64(v) => v.get(i).copied().flatten().map(|x| x.to_string()),
            Values::I64(v) => v.get(i).copied().flatten().map(|x| x.to_string()),
            Values::Str(v) => v.get(i).cloned().flatten(),
            Values::Bool(v) => v.get(i).copied().flatten().map(|x| x.to_string()),
        }
    }

    /// Value `i` as a number (`None` for null, past the end, or a string that does not
    /// parse); booleans are 0 and 1.
    #[must_use]
    pub fn number(&self, i: usize) -> Option<f64> {
        match self {
            Values::F64(v) => v.get(i).copied().flatten(),
            Values::U64(v) => v.get(i).copied().flatten().map(|x| x as f64),
            Values::I64(v) => v.get(i).copied().flatten().map(|x| x as f64),
            Values::Str(v) => v.get(i).and_then(|x| x.as_deref()).and_then(|x| x.parse().ok()),
            Values::Bool(v) => v.get(i).copied().flatten().map(|x| f64::from(u8::from(x))),
        }
    }
}

/// A named column.
#[derive(Debug, Clone, PartialEq)]
pub struct Column {
    /// The name (the CSV header, the Parquet field name).
    pub name: String,
    /// Whether nulls are allowed (Parquet `OPTIONAL`; otherwise `REQUIRED`).
    pub nullable: bool,
    /// The values.
    pub values: Values,
}

impl Column {
    /// A nullable column.
    pub fn optional(name: impl Into<String>, values: impl Into<Values>) -> Self {
        Self { name: name.into(), nullable: true, values: values.into() }
    }

    /// A required column (no value may be null; checked by [`Table::new`]).
    pub fn required(name: impl Into<String>, values: impl Into<Values>) -> Self {
        Self { name: name.into(), nullable: false, values: values.into() }
    }
}

/// Columns of equal length with distinct names.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    columns: Vec<Column>,
    rows: usize,
}

impl Table {
    /// Checks and assembles the columns.
    ///
    /// # Errors
    /// Columns of different lengths, a name twice, a null in a required column.
    pub fn new(columns: Vec<Column>) -> Result<Self, TableError> {
        let rows = columns.first().map_or(0, |c| c.values.len());
        for (i, c) in columns.iter().enumerate() {
            if c.values.len() != rows {
                return Err(TableError::Build(format!(
                    "column {} has {} values, {} has {rows}",
                    c.name,
                    c.values.len(),
                    columns[0].name
                )));
            }
            if columns[..i].iter().any(|d| d.name == c.name) {
                return Err(TableError::Build(format!("column {} twice", c.name)));
            }
            if let Some(r) = (0..rows).find(|&r| !c.nullable && c.values.is_null(r)) {
                return Err(TableError::Build(format!(
                    "null in row {r} of the required column {}",
                    c.name
                )));
            }
        }
        Ok(Self { columns, rows })
    }

    /// Number of rows.
    #[must_use]
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// The columns, in order.
    #[must_use]
    pub fn columns(&self) -> &[Column] {
        &self.columns
    }

    /// The columns, in order, by value.
    #[must_use]
    pub fn into_columns(self) -> Vec<Column> {
        self.columns
    }

    /// The column names, in order.
    #[must_use]
    pub fn names(&self) -> Vec<&str> {
        self.columns.iter().map(|c| c.name.as_str()).collect()
    }

    /// The column called `name`.
    #[must_use]
    pub fn column(&self, name: &str) -> Option<&Column> {
        self.columns.iter().find(|c| c.name == name)
    }

    /// Renames a column.
    ///
    /// # Errors
    /// No column `from`, or a column `to` exists already.
    pub fn rename(&mut self, from: &str, to: &str) -> Result<(), TableError> {
        if from != to && self.column(to).is_some() {
            return Err(TableError::Build(format!("column {to} exists already")));
        }
        let c = self
            .columns
            .iter_mut()
            .find(|c| c.name == from)
            .ok_or_else(|| TableError::Build(format!("no column {from}")))?;
        to.clone_into(&mut c.name);
        Ok(())
    }

    /// A column's values as text, as in the CSV (`None` = null); `None` without that column.
    #[must_use]
    pub fn strings(&self, name: &str) -> Option<Vec<Option<String>>> {
        let c = self.column(name)?;
        Some((0..self.rows).map(|i| c.values.text(i)).collect())
    }

    /// A column's values as numbers, non-finite ones as `None`; `None` without that column.
    #[must_use]
    pub fn numbers(&self, name: &str) -> Option<Vec<Option<f64>>> {
        let c = self.column(name)?;
        Some((0..self.rows).map(|i| c.values.number(i).filter(|x| x.is_finite())).collect())
    }
}

/// A float as written in the CSV: the shortest text that parses back to the same value
/// (module docs).
#[must_use]
pub fn format_f64(x: f64) -> String {
    zmij::Buffer::new().format(x).to_owned()
}

/// One row per log.
///
/// # Errors
/// Never for well-formed reports (the columns are built with equal lengths).
pub fn runs_table(reports: &[Report]) -> Result<Table, TableError> {
    let t = |f: &dyn Fn(&TrackingReport) -> Option<f64>| -> Vec<Option<f64>> {
        reports.iter().map(|r| r.tracking.as_ref().and_then(f)).collect()
    };
    let s = |f: &dyn Fn(&ServoReport) -> Option<f64>| -> Vec<Option<f64>> {
        reports.iter().map(|r| r.servo.as_ref().and_then(f)).collect()
    };
    let f = Column::optional;
    let tracking_samples: Vec<Option<u64>> =
        reports.iter().map(|r| r.tracking.as_ref().map(|x| x.samples)).collect();
    let servo_samples: Vec<Option<u64>> =
        reports.iter().map(|r| r.servo.as_ref().map(|x| x.samples)).collect();
    let converged: Vec<Option<u64>> =
        reports.iter().map(|r| r.servo.as_ref().map(|x| u64::from(x.converged))).collect();
    Table::new(vec![
        Column::required("file", reports.iter().map(|r| r.file.clone()).collect::<Vec<_>>()),
        Column::optional("tracking_samples", tracking_samples),
        f("tracking_all_in_view_fraction", t(&|x| x.all_in_view_fraction)),
        f("tracking_all_in_view_fraction_all_valid", t(&|x| x.all_in_view_fraction_all_valid)),
        f("tracking_mean_retention", t(&|x| x.mean_retention)),
        f("tracking_min_retention", t(&|x| x.min_retention)),
        f("tracking_mean_retention_tracked", t(&|x| x.mean_retention_tracked)),
        f("tracking_altitude_m_mean", t(&|x| x.altitude_m.mean)),
        f("tracking_altitude_m_p95", t(&|x| x.altitude_m.p95)),
        f("tracking_altitude_m_max", t(&|x| x.altitude_m.max)),
        f("tracking_geometric_min_altitude_m_mean", t(&|x| x.geometric_min_altitude_m.mean)),
        f("tracking_altitude_ratio_mean", t(&|x| x.altitude_ratio_mean)),
        f("tracking_altitude_ratio_of_means", t(&|x| x.altitude_ratio_of_means)),
        f("tracking_eccentricity_p95", t(&|x| x.eccentricity.p95)),
        Column::optional("servo_samples", servo_samples),
        f("servo_translation_rate_per_s", s(&|x| x.translation.rate_per_s)),
        f("servo_translation_gain_per_s", s(&|x| x.translation.gain_per_s)),
        f("servo_translation_r_squared", s(&|x| x.translation.r_squared)),
        f("servo_translation_settling_time_5pct_s", s(&|x| x.translation.settling_time_5pct_s)),
        f("servo_rotation_rate_per_s", s(&|x| x.rotation.rate_per_s)),
        f("servo_rotation_gain_per_s", s(&|x| x.rotation.gain_per_s)),
        f("servo_rotation_r_squared", s(&|x| x.rotation.r_squared)),
        f("servo_rotation_settling_time_5pct_s", s(&|x| x.rotation.settling_time_5pct_s)),
        f("servo_pixel_rms_final_px", s(&|x| x.pixel_rms_final_px)),
        f("servo_final_position_error_m", s(&|x| x.final_position_error_m)),
        f("servo_final_rotation_error_rad", s(&|x| x.final_rotation_error_rad)),
        Column::optional("servo_converged", converged),
        Column::required(
            "missing",
            reports.iter().map(|r| r.missing.join("; ")).collect::<Vec<_>>(),
        ),
        Column::required(
            "read_error",
            reports.iter().map(|r| r.read_error.clone().unwrap_or_default()).collect::<Vec<_>>(),
        ),
    ])
}

/// One row per target per log.
///
/// # Errors
/// Never for well-formed reports (the columns are built with equal lengths).
pub fn targets_table(reports: &[Report]) -> Result<Table, TableError> {
    let rows: Vec<(&str, &TargetReport)> = reports
        .iter()
        .flat_map(|r| {
            r.tracking.iter().flat_map(move |t| t.targets.iter().map(move |x| (r.file.as_str(), x)))
        })
        .collect();
    let f =
        |g: &dyn Fn(&TargetReport) -> f64| -> Vec<f64> { rows.iter().map(|r| g(r.1)).collect() };
    let u =
        |g: &dyn Fn(&TargetReport) -> u64| -> Vec<u64> { rows.iter().map(|r| g(r.1)).collect() };
    Table::new(vec![
        Column::required("file", rows.iter().map(|r| r.0.to_owned()).collect::<Vec<_>>()),
        Column::required("id", rows.iter().map(|r| r.1.id).collect::<Vec<i64>>()),
        Column::required("kind", rows.iter().map(|r| r.1.kind.clone()).collect::<Vec<_>>()),
        Column::required("samples", u(&|x| x.samples)),
        Column::required("retention", f(&|x| x.retention)),
        Column::optional(
            "retention_tracked",
            rows.iter().map(|r| r.1.retention_tracked).collect::<Vec<_>>(),
        ),
        Column::required("rejected_fraction", f(&|x| x.rejected_fraction)),
        Column::required("exits", u(&|x| x.exits)),
        Column::required("longest_gap_s", f(&|x| x.longest_gap_s)),
        Column::required("first_t_s", f(&|x| x.first_t_s)),
        Column::required("last_t_s", f(&|x| x.last_t_s)),
    ])
}

/// Writes a table: all or nothing. The bytes go to a hidden `.<name>.partial` beside `path`
/// that is then renamed over it, so a process killed while writing (a cancelled Slurm
/// shard, a full disk) leaves either the previous file or the complete new one, never a
/// truncated table that a later `uavtrack merge` would have to recognise.
///
/// # Errors
/// The file cannot be created or written (or is too large for one Parquet page).
pub fn write_table(table: &Table, path: &Path, format: TableFormat) -> Result<(), TableError> {
    let err = |what: String| TableError::Write { path: path.display().to_string(), what };
    let bytes = match format {
        TableFormat::Csv => csv::to_csv(table).into_bytes(),
        TableFormat::Parquet => parquet::to_parquet(table).map_err(|e| err(e.to_string()))?,
    };
    let name = path.file_name().ok_or_else(|| err("the path names no file".into()))?;
    let mut partial_name = std::ffi::OsString::from(".");
    partial_name.push(name);
    partial_name.push(".partial");
    let partial = path.with_file_name(partial_name);
    let written = std::fs::write(&partial, bytes).and_then(|()| std::fs::rename(&partial, path));
    written.map_err(|e| {
        let _ = std::fs::remove_file(&partial);
        err(e.to_string())
    })
}

/// Writes the per-run table to `path` and the per-target table beside it
/// (`<stem>_targets.<ext>`); returns the second path.
///
/// # Errors
/// See [`write_table`].
pub fn write_tables(
    reports: &[Report],
    path: &Path,
    format: TableFormat,
) -> Result<PathBuf, TableError> {
    write_table(&runs_table(reports)?, path, format)?;
    let stem = path.file_stem().map_or_else(|| "runs".into(), |s| s.to_string_lossy().into_owned());
    let ext = match format {
        TableFormat::Csv => "csv",
        TableFormat::Parquet => "parquet",
    };
    let tpath = path.with_file_name(format!("{stem}_targets.{ext}"));
    write_table(&targets_table(reports)?, &tpath, format)?;
    Ok(tpath)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floats_are_shortest_round_trip_text() {
        for (x, text) in [
            (1.0, "1.0"),
            (0.0, "0.0"),
            (-0.0, "-0.0"),
            (0.1, "0.1"),
            (84.53161672861326, "84.53161672861326"),
            (1e-5, "0.00001"),
            (1.234e-5, "0.00001234"),
            (9.99e-6, "9.99e-6"),
            (1e15, "1000000000000000.0"),
            (1e16, "1e+16"),
            (f64::MAX, "1.7976931348623157e+308"),
            (5e-324, "5e-324"),
            (f64::NAN, "NaN"),
            (f64::INFINITY, "inf"),
            (f64::NEG_INFINITY, "-inf"),
        ] {
            assert_eq!(format_f64(x), text);
            let back: f64 = text.parse().unwrap();
            assert!(back.to_bits() == x.to_bits() || (x.is_nan() && back.is_nan()), "{text}");
        }
    }

    #[test]
    fn tables_are_checked() {
        let a = Column::required("a", vec![1u64, 2]);
        let b = Column::optional("b", vec![Some(1.5), None]);
        let t = Table::new(vec![a.clone(), b.clone()]).unwrap();
        assert_eq!((t.rows(), t.names()), (2, vec!["a", "b"]));
        assert_eq!(t.strings("b").unwrap(), [Some("1.5".to_owned()), None]);
        assert_eq!(t.numbers("a").unwrap(), [Some(1.0), Some(2.0)]);
        let short = Column::optional("c", vec![Some(1i64)]);
        assert!(Table::new(vec![a.clone(), short]).is_err());
        assert!(Table::new(vec![a.clone(), a.clone()]).is_err());
        let null_in_required = Column::required("c", vec![Some(true), None]);
        assert!(Table::new(vec![a, null_in_required]).is_err());
        let mut t = t;
        t.rename("b", "c").unwrap();
        assert!(
            t.column("c").is_some() && t.rename("c", "a").is_err() && t.rename("x", "y").is_err()
        );
    }

    #[test]
    fn a_table_is_written_whole_or_not_at_all() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("runs.csv");
        let t = |v: Vec<u64>| Table::new(vec![Column::required("a", v)]).unwrap();
        write_table(&t(vec![1, 2]), &path, TableFormat::Csv).unwrap();
        write_table(&t(vec![3]), &path, TableFormat::Csv).unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), csv::to_csv(&t(vec![3])));
        // Nothing but the table is left in the directory.
        let names: Vec<_> =
            std::fs::read_dir(dir.path()).unwrap().map(|e| e.unwrap().file_name()).collect();
        assert_eq!(names, ["runs.csv"]);
        // A write that cannot finish (here: the target is a directory, so the rename fails)
        // reports the path and leaves no partial file behind.
        let blocked = dir.path().join("sub");
        std::fs::create_dir_all(blocked.join("x")).unwrap();
        let e = write_table(&t(vec![4]), &blocked, TableFormat::Csv).unwrap_err().to_string();
        assert!(e.contains("sub"), "{e}");
        assert!(!dir.path().join(".sub.partial").exists());
        assert!(blocked.join("x").is_dir());
    }

    #[test]
    fn column_names_and_order_of_the_report_tables() {
        let runs = runs_table(&[]).unwrap();
        let names = runs.names().join(",");
        assert_eq!(
            names,
            "file,tracking_samples,tracking_all_in_view_fraction,\
             tracking_all_in_view_fraction_all_valid,tracking_mean_retention,\
             tracking_min_retention,tracking_mean_retention_tracked,tracking_altitude_m_mean,\
             tracking_altitude_m_p95,tracking_altitude_m_max,\
             tracking_geometric_min_altitude_m_mean,tracking_altitude_ratio_mean,\
             tracking_altitude_ratio_of_means,tracking_eccentricity_p95,servo_samples,\
             servo_translation_rate_per_s,servo_translation_gain_per_s,\
             servo_translation_r_squared,servo_translation_settling_time_5pct_s,\
             servo_rotation_rate_per_s,servo_rotation_gain_per_s,servo_rotation_r_squared,\
             servo_rotation_settling_time_5pct_s,servo_pixel_rms_final_px,\
             servo_final_position_error_m,servo_final_rotation_error_rad,servo_converged,\
             missing,read_error"
        );
        let targets = targets_table(&[]).unwrap();
        assert_eq!(
            targets.names().join(","),
            "file,id,kind,samples,retention,retention_tracked,rejected_fraction,exits,\
             longest_gap_s,first_t_s,last_t_s"
        );
        // A log that could not be read: every score null, the error in two columns.
        let r = Report::empty("x.mcap".into(), Some("bad, \"file\"".into()));
        let csv = csv::to_csv(&runs_table(&[r]).unwrap());
        let row = csv.lines().nth(1).unwrap();
        assert_eq!(
            row,
            format!("x.mcap{},\"bad, \"\"file\"\"\",\"bad, \"\"file\"\"\"", ",".repeat(26))
        );
    }
}
