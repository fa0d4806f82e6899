//! Output tables (polars): one row per log, and one row per target per log, written as CSV
//! or Parquet. Column names are the report's JSON keys with `.` replaced by `_`
//! (`tracking_mean_retention`, `servo_translation_rate_per_s`, …); missing values are null.

use std::path::Path;

use polars::prelude::{Column, CsvWriter, DataFrame, NamedFrom, ParquetWriter, SerWriter, Series};

use crate::analyze::report::Report;

/// Table file format.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TableFormat {
    /// Comma-separated text with a header.
    Csv,
    /// Apache Parquet.
    Parquet,
}

/// Why a table could not be written.
#[derive(Debug, thiserror::Error)]
pub enum TableError {
    /// Building or writing the frame failed.
    #[error("{path}: {what}")]
    Write {
        /// The file.
        path: String,
        /// What failed.
        what: String,
    },
}

fn col_f(name: &str, v: Vec<Option<f64>>) -> Column {
    Series::new(name.into(), v).into()
}

fn col_u(name: &str, v: Vec<Option<u64>>) -> Column {
    Series::new(name.into(), v).into()
}

fn col_s(name: &str, v: Vec<String>) -> Column {
    Series::new(name.into(), v).into()
}

/// One row per log.
///
/// # Errors
/// Polars could not build the frame.
pub fn runs_frame(reports: &[Report]) -> polars::error::PolarsResult<DataFrame> {
    let t = |f: &dyn Fn(&crate::analyze::report::TrackingReport) -> Option<f64>| {
        reports.iter().map(|r| r.tracking.as_ref().and_then(f)).collect::<Vec<_>>()
    };
    let s = |f: &dyn Fn(&crate::analyze::report::ServoReport) -> Option<f64>| {
        reports.iter().map(|r| r.servo.as_ref().and_then(f)).collect::<Vec<_>>()
    };
    let cols = vec![
        col_s("file", reports.iter().map(|r| r.file.clone()).collect()),
        col_u(
            "tracking_samples",
            reports.iter().map(|r| r.tracking.as_ref().map(|x| x.samples)).collect(),
        ),
        col_f("tracking_all_in_view_fraction", t(&|x| x.all_in_view_fraction)),
        col_f("tracking_all_in_view_fraction_all_valid", t(&|x| x.all_in_view_fraction_all_valid)),
        col_f("tracking_mean_retention", t(&|x| x.mean_retention)),
        col_f("tracking_min_retention", t(&|x| x.min_retention)),
        col_f("tracking_mean_retention_tracked", t(&|x| x.mean_retention_tracked)),
        col_f("tracking_altitude_m_mean", t(&|x| x.altitude_m.mean)),
        col_f("tracking_altitude_m_p95", t(&|x| x.altitude_m.p95)),
        col_f("tracking_altitude_m_max", t(&|x| x.altitude_m.max)),
        col_f("tracking_geometric_min_altitude_m_mean", t(&|x| x.geometric_min_altitude_m.mean)),
        col_f("tracking_altitude_ratio_mean", t(&|x| x.altitude_ratio_mean)),
        col_f("tracking_altitude_ratio_of_means", t(&|x| x.altitude_ratio_of_means)),
        col_f("tracking_eccentricity_p95", t(&|x| x.eccentricity.p95)),
        col_u(
            "servo_samples",
            reports.iter().map(|r| r.servo.as_ref().map(|x| x.samples)).collect(),
        ),
        col_f("servo_translation_rate_per_s", s(&|x| x.translation.rate_per_s)),
        col_f("servo_translation_gain_per_s", s(&|x| x.translation.gain_per_s)),
        col_f("servo_translation_r_squared", s(&|x| x.translation.r_squared)),
        col_f("servo_translation_settling_time_5pct_s", s(&|x| x.translation.settling_time_5pct_s)),
        col_f("servo_rotation_rate_per_s", s(&|x| x.rotation.rate_per_s)),
        col_f("servo_rotation_gain_per_s", s(&|x| x.rotation.gain_per_s)),
        col_f("servo_rotation_r_squared", s(&|x| x.rotation.r_squared)),
        col_f("servo_rotation_settling_time_5pct_s", s(&|x| x.rotation.settling_time_5pct_s)),
        col_f("servo_pixel_rms_final_px", s(&|x| x.pixel_rms_final_px)),
        col_f("servo_final_position_error_m", s(&|x| x.final_position_error_m)),
        col_f("servo_final_rotation_error_rad", s(&|x| x.final_rotation_error_rad)),
        col_u(
            "servo_converged",
            reports.iter().map(|r| r.servo.as_ref().map(|x| u64::from(x.converged))).collect(),
        ),
        col_s("missing", reports.iter().map(|r| r.missing.join("; ")).collect()),
        col_s(
            "read_error",
            reports.iter().map(|r| r.read_error.clone().unwrap_or_default()).collect(),
        ),
    ];
    DataFrame::new(reports.len(), cols)
}

/// One row per target per log.
///
/// # Errors
/// Polars could not build the frame.
pub fn targets_frame(reports: &[Report]) -> polars::error::PolarsResult<DataFrame> {
    let rows: Vec<(&str, &crate::analyze::report::TargetReport)> = reports
        .iter()
        .flat_map(|r| {
            r.tracking.iter().flat_map(move |t| t.targets.iter().map(move |x| (r.file.as_str(), x)))
        })
        .collect();
    let cols = vec![
        col_s("file", rows.iter().map(|r| r.0.to_string()).collect()),
        Series::new("id".into(), rows.iter().map(|r| r.1.id).collect::<Vec<i64>>()).into(),
        col_s("kind", rows.iter().map(|r| r.1.kind.clone()).collect()),
        col_u("samples", rows.iter().map(|r| Some(r.1.samples)).collect()),
        col_f("retention", rows.iter().map(|r| Some(r.1.retention)).collect()),
        col_f("retention_tracked", rows.iter().map(|r| r.1.retention_tracked).collect()),
        col_f("rejected_fraction", rows.iter().map(|r| Some(r.1.rejected_fraction)).collect()),
        col_u("exits", rows.iter().map(|r| Some(r.1.exits)).collect()),
        col_f("longest_gap_s", rows.iter().map(|r| Some(r.1.longest_gap_s)).collect()),
        col_f("first_t_s", rows.iter().map(|r| Some(r.1.first_t_s)).collect()),
        col_f("last_t_s", rows.iter().map(|r| Some(r.1.last_t_s)).collect()),
    ];
    DataFrame::new(rows.len(), cols)
}

/// Writes a frame.
///
/// # Errors
/// The file cannot be created or written.
pub fn write_frame(df: &mut DataFrame, path: &Path, format: TableFormat) -> Result<(), TableError> {
    let err = |what: String| TableError::Write { path: path.display().to_string(), what };
    let file = std::fs::File::create(path).map_err(|e| err(e.to_string()))?;
    match format {
        TableFormat::Csv => CsvWriter::new(file).finish(df).map_err(|e| err(e.to_string())),
        TableFormat::Parquet => {
            ParquetWriter::new(file).finish(df).map(|_| ()).map_err(|e| err(e.to_string()))
        }
    }
}

/// Writes the per-run table to `path` and the per-target table beside it
/// (`<stem>_targets.<ext>`); returns the second path.
///
/// # Errors
/// See [`write_frame`].
pub fn write_tables(
    reports: &[Report],
    path: &Path,
    format: TableFormat,
) -> Result<std::path::PathBuf, TableError> {
    let err = |what: String| TableError::Write { path: path.display().to_string(), what };
    let mut runs = runs_frame(reports).map_err(|e| err(e.to_string()))?;
    write_frame(&mut runs, path, format)?;
    let stem = path.file_stem().map_or_else(|| "runs".into(), |s| s.to_string_lossy().into_owned());
    let ext = match format {
        TableFormat::Csv => "csv",
        TableFormat::Parquet => "parquet",
    };
    let tpath = path.with_file_name(format!("{stem}_targets.{ext}"));
    let mut targets = targets_frame(reports).map_err(|e| err(e.to_string()))?;
    write_frame(&mut targets, &tpath, format)?;
    Ok(tpath)
}
