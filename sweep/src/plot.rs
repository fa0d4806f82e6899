//! Plots of a sweep table: each score against the first grid key, one line per combination
//! of the other keys; a key named `seed` (or ending in `seed`) is averaged over, with the
//! min–max range drawn as a bar. PNG (embedded font) and SVG, like the analyzer's plots.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use plotters::prelude::*;

use uavtrack_analyzer::table::Table;

/// The scores plotted when the table has them: (column, axis label).
pub const METRICS: &[(&str, &str)] = &[
    ("tracking_all_in_view_fraction", "all targets in view (fraction of time)"),
    ("tracking_mean_retention", "mean per-target retention"),
    ("tracking_min_retention", "minimum per-target retention"),
    ("tracking_altitude_m_mean", "mean altitude (m)"),
    ("tracking_altitude_ratio_mean", "altitude / geometric minimum altitude"),
    ("servo_translation_rate_per_s", "translation error rate (1/s)"),
    ("servo_rotation_rate_per_s", "rotation error rate (1/s)"),
    ("servo_pixel_rms_final_px", "final pixel RMS (px)"),
];

/// The grid keys of a sweep table: the columns between `scenario` and `status`.
#[must_use]
pub fn grid_keys(table: &Table) -> Vec<String> {
    let names: Vec<&str> = table.names();
    let (Some(a), Some(b)) =
        (names.iter().position(|n| *n == "scenario"), names.iter().position(|n| *n == "status"))
    else {
        return Vec::new();
    };
    names[a + 1..b].iter().map(|&n| n.to_owned()).collect()
}

fn is_seed(key: &str) -> bool {
    key == "seed" || key.ends_with("seed")
}

/// One plotted line: x label → (mean, min, max) over the averaged runs.
type Line = BTreeMap<usize, (f64, f64, f64, usize)>;

/// Writes `<metric>_vs_<key>.{png,svg}` into `dir` for every metric with data; returns the
/// files written.
///
/// # Errors
/// The folder or a file cannot be written.
pub fn write_sweep_plots(table: &Table, dir: &Path) -> Result<Vec<PathBuf>, String> {
    uavtrack_analyzer::plot::register_font();
    let keys = grid_keys(table);
    let Some(x_key) = keys.iter().find(|k| !is_seed(k)).cloned() else {
        return Ok(Vec::new());
    };
    let others: Vec<&String> = keys.iter().filter(|k| **k != x_key && !is_seed(k)).collect();
    let x_text = table.strings(&x_key).ok_or("no x column")?;
    // x positions in first-appearance order (the grid order); numeric when every value is.
    let mut labels: Vec<String> = Vec::new();
    for v in x_text.iter().flatten() {
        if !labels.contains(v) {
            labels.push(v.clone());
        }
    }
    let numeric: Option<Vec<f64>> = labels.iter().map(|l| l.parse::<f64>().ok()).collect();
    let other_text: Vec<Vec<Option<String>>> =
        others.iter().filter_map(|k| table.strings(k)).collect();
    let status = table.strings("status").unwrap_or_default();
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let mut written = Vec::new();
    for (metric, label) in METRICS {
        let Some(y) = table.numbers(metric) else { continue };
        let mut lines: BTreeMap<String, Line> = BTreeMap::new();
        for (i, yv) in y.iter().enumerate() {
            let (Some(yv), Some(Some(xv))) = (yv, x_text.get(i)) else { continue };
            if status.get(i).and_then(|s| s.as_deref()).is_some_and(|s| s != "ok") {
                continue;
            }
            let xi = labels.iter().position(|l| l == xv).unwrap_or(0);
            let series: Vec<String> = others
                .iter()
                .zip(&other_text)
                .map(|(k, col)| format!("{k}={}", col[i].clone().unwrap_or_default()))
                .collect();
            let e = lines.entry(series.join(" ")).or_default().entry(xi).or_insert((
                0.0,
                f64::INFINITY,
                f64::NEG_INFINITY,
                0,
            ));
            e.0 += yv;
            e.1 = e.1.min(*yv);
            e.2 = e.2.max(*yv);
            e.3 += 1;
        }
        if lines.is_empty() {
            continue;
        }
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for l in lines.values() {
            for (_, (_, mn, mx, _)) in l.iter() {
                lo = lo.min(*mn);
                hi = hi.max(*mx);
            }
        }
        if hi - lo < 1e-9 {
            lo -= 0.5;
            hi += 0.5;
        }
        let pad = 0.08 * (hi - lo);
        let (x_lo, x_hi) = match &numeric {
            Some(n) => {
                let (a, b) = n
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(*v), b.max(*v)));
                let d = if b > a { 0.05 * (b - a) } else { 0.5 };
                (a - d, b + d)
            }
            None => (-0.5, labels.len() as f64 - 0.5),
        };
        let chart = Chart {
            title: format!("{label} vs {x_key}"),
            x_key: &x_key,
            y_label: label,
            metric,
            x_range: (x_lo, x_hi),
            y_range: (lo - pad, hi + pad),
            labels: &labels,
            numeric: numeric.as_deref(),
            lines: &lines,
        };
        for ext in ["png", "svg"] {
            let path = dir.join(format!("{metric}_vs_{}.{ext}", x_key.replace('.', "_")));
            if ext == "png" {
                chart.draw(BitMapBackend::new(&path, (1000, 600)).into_drawing_area())?;
            } else {
                chart.draw(SVGBackend::new(&path, (1000, 600)).into_drawing_area())?;
            }
            written.push(path);
        }
    }
    Ok(written)
}

struct Chart<'a> {
    title: String,
    x_key: &'a str,
    y_label: &'a str,
    metric: &'a str,
    x_range: (f64, f64),
    y_range: (f64, f64),
    labels: &'a [String],
    numeric: Option<&'a [f64]>,
    lines: &'a BTreeMap<String, Line>,
}

impl Chart<'_> {
    fn x(&self, xi: usize) -> f64 {
        self.numeric.map_or(xi as f64, |n| n[xi])
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: DrawingArea<DB, plotters::coord::Shift>,
    ) -> Result<(), String> {
        let e = |x: &dyn std::fmt::Debug| format!("{x:?}");
        root.fill(&WHITE).map_err(|x| e(&x))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(&self.title, ("sans-serif", 24))
            .margin(16)
            .x_label_area_size(48)
            .y_label_area_size(70)
            .build_cartesian_2d(self.x_range.0..self.x_range.1, self.y_range.0..self.y_range.1)
            .map_err(|x| e(&x))?;
        let labels = self.labels;
        let numeric = self.numeric.is_some();
        chart
            .configure_mesh()
            .x_desc(self.x_key)
            .y_desc(self.y_label)
            .label_style(("sans-serif", 16))
            .x_labels(if numeric { 10 } else { labels.len().max(1) })
            .x_label_formatter(&move |v: &f64| {
                if numeric {
                    format!("{v}")
                } else {
                    let i = v.round();
                    if (v - i).abs() < 1e-6 && i >= 0.0 {
                        labels.get(i as usize).cloned().unwrap_or_default()
                    } else {
                        String::new()
                    }
                }
            })
            .draw()
            .map_err(|x| e(&x))?;
        for (n, (name, line)) in self.lines.iter().enumerate() {
            let color = Palette99::pick(n).to_rgba();
            let pts: Vec<(f64, f64)> =
                line.iter().map(|(xi, (s, _, _, c))| (self.x(*xi), s / *c as f64)).collect();
            let legend = if name.is_empty() { self.metric.to_owned() } else { name.clone() };
            chart
                .draw_series(LineSeries::new(pts.clone(), color.stroke_width(2)))
                .map_err(|x| e(&x))?
                .label(legend)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                });
            chart
                .draw_series(pts.iter().map(|p| Circle::new(*p, 4, color.filled())))
                .map_err(|x| e(&x))?;
            for (xi, (_, mn, mx, c)) in line {
                if *c > 1 {
                    chart
                        .draw_series(std::iter::once(PathElement::new(
                            vec![(self.x(*xi), *mn), (self.x(*xi), *mx)],
                            color.stroke_width(1),
                        )))
                        .map_err(|x| e(&x))?;
                }
            }
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 15))
            .draw()
            .map_err(|x| e(&x))?;
        root.present().map_err(|x| e(&x))
    }
}
