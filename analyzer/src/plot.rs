//! Plots (plotters), each as PNG and SVG: target retention timeline, altitude against the
//! required altitude, ground track with targets and camera footprints, servo error decay on
//! a log scale.
//!
//! Text is drawn with DejaVu Sans (Bitstream Vera / DejaVu license: free to use, embed and
//! redistribute), embedded in the binary by the `dejavu` crate and registered with plotters'
//! `ab_glyph` backend, so no system font is needed for PNG. SVG files name the font family
//! (`sans-serif`) and leave the glyphs to the viewer.

use std::path::{Path, PathBuf};
use std::sync::Once;

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::analyze::report::Report;
use crate::analyze::servo::ServoPlotData;
use crate::analyze::tracking::TrackingPlotData;

const FONT: &str = "sans-serif";
const SIZE: (u32, u32) = (1200, 700);

/// Why a plot could not be drawn.
#[derive(Debug, thiserror::Error)]
#[error("plot {path}: {what}")]
pub struct PlotError {
    /// The file.
    pub path: String,
    /// What failed.
    pub what: String,
}

/// Registers the embedded font with plotters (once per process); every plot of the
/// analyzer calls it, and so must any other crate drawing with plotters (the sweep plots).
pub fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The embedded font is valid; should it not be, text is simply not drawn.
        let _ = plotters::style::register_font(FONT, FontStyle::Normal, dejavu::sans::regular());
    });
}

type Res = Result<(), String>;

fn e2s<E: std::fmt::Debug>(e: E) -> String {
    format!("{e:?}")
}

fn finite_range(vals: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in vals.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    (lo <= hi).then_some(if hi - lo < 1e-9 { (lo - 0.5, hi + 0.5) } else { (lo, hi) })
}

fn pad((lo, hi): (f64, f64), f: f64) -> std::ops::Range<f64> {
    let d = (hi - lo) * f;
    (lo - d)..(hi + d)
}

fn palette(i: usize) -> RGBColor {
    let (r, g, b) = Palette99::pick(i).rgb();
    RGBColor(r, g, b)
}

fn timeline<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    p: &TrackingPlotData,
    dt: f64,
) -> Res {
    root.fill(&WHITE).map_err(e2s)?;
    let ids: Vec<i64> = p.timeline.keys().copied().collect();
    let t_range = finite_range(p.timeline.values().flatten().flat_map(|s| [s.0, s.1 + dt]))
        .unwrap_or((0.0, 1.0));
    let n = ids.len().max(1) as f64;
    let mut chart = ChartBuilder::on(root)
        .caption(title, (FONT, 24))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(t_range.0..t_range.1, -0.5..(n - 0.5))
        .map_err(e2s)?;
    let labels = ids.clone();
    chart
        .configure_mesh()
        .x_desc("time [s]")
        .y_desc("target id")
        .y_labels(ids.len().clamp(1, 40))
        .y_label_formatter(&|y| {
            let i = y.round();
            if (y - i).abs() < 0.01 && i >= 0.0 {
                labels.get(i as usize).map_or(String::new(), |id| id.to_string())
            } else {
                String::new()
            }
        })
        .label_style((FONT, 14))
        .draw()
        .map_err(e2s)?;
    let colors = [RGBColor(46, 160, 67), RGBColor(214, 39, 40), RGBColor(150, 150, 150)];
    for (row, id) in ids.iter().enumerate() {
        let y = row as f64;
        let segs = &p.timeline[id];
        chart
            .draw_series(segs.iter().map(|&(a, b, s)| {
                Rectangle::new(
                    [(a, y - 0.35), (b + dt, y + 0.35)],
                    colors[usize::from(s.min(2))].filled(),
                )
            }))
            .map_err(e2s)?;
    }
    for (i, name) in ["in view", "out of view", "rejected"].iter().enumerate() {
        let c = colors[i];
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [(t_range.0, -10.0), (t_range.0, -10.0)],
                c.filled(),
            )))
            .map_err(e2s)?
            .label(*name)
            .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 15, y + 5)], c.filled()));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .label_font((FONT, 14))
        .draw()
        .map_err(e2s)?;
    root.present().map_err(e2s)
}

fn altitude<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    p: &TrackingPlotData,
) -> Res {
    root.fill(&WHITE).map_err(e2s)?;
    let pts = p.altitude.as_ref().map_or(&[][..], |a| &a.points[..]);
    let t_range = finite_range(pts.iter().map(|x| x.0)).unwrap_or((0.0, 1.0));
    let z_range = finite_range(pts.iter().flat_map(|x| [x.1, x.2, x.3.unwrap_or(f64::NAN), 0.0]))
        .unwrap_or((0.0, 1.0));
    let mut chart = ChartBuilder::on(root)
        .caption(title, (FONT, 24))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(t_range.0..t_range.1, pad(z_range, 0.05))
        .map_err(e2s)?;
    chart
        .configure_mesh()
        .x_desc("time [s]")
        .y_desc("altitude [m]")
        .label_style((FONT, 14))
        .draw()
        .map_err(e2s)?;
    let blue = RGBColor(31, 119, 180);
    chart
        .draw_series(LineSeries::new(pts.iter().map(|x| (x.0, x.1)), blue.stroke_width(2)))
        .map_err(e2s)?
        .label("altitude")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], blue.stroke_width(2)));
    let orange = RGBColor(255, 127, 14);
    chart
        .draw_series(LineSeries::new(
            pts.iter().filter(|x| x.2.is_finite()).map(|x| (x.0, x.2)),
            orange.stroke_width(2),
        ))
        .map_err(e2s)?
        .label("geometric minimum (recomputed)")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], orange.stroke_width(2)));
    if pts.iter().any(|x| x.3.is_some()) {
        let green = RGBColor(44, 160, 44);
        chart
            .draw_series(LineSeries::new(
                pts.iter().filter_map(|x| x.3.map(|z| (x.0, z))),
                green.stroke_width(1),
            ))
            .map_err(e2s)?
            .label("tracker's required altitude")
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], green.stroke_width(1))
            });
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .label_font((FONT, 14))
        .draw()
        .map_err(e2s)?;
    root.present().map_err(e2s)
}

fn ground_track<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    p: &TrackingPlotData,
) -> Res {
    root.fill(&WHITE).map_err(e2s)?;
    let track = p.track.as_ref().map_or(&[][..], |a| &a.points[..]);
    let fps = p.footprints.as_ref().map_or(&[][..], |a| &a.points[..]);
    let xs = track
        .iter()
        .map(|x| x.0)
        .chain(p.target_tracks.values().flat_map(|d| d.points.iter().map(|x| x.0)))
        .chain(fps.iter().flatten().map(|c| c[0]));
    let ys = track
        .iter()
        .map(|x| x.1)
        .chain(p.target_tracks.values().flat_map(|d| d.points.iter().map(|x| x.1)))
        .chain(fps.iter().flatten().map(|c| c[1]));
    let (x0, x1) = finite_range(xs).unwrap_or((-1.0, 1.0));
    let (y0, y1) = finite_range(ys).unwrap_or((-1.0, 1.0));
    // Equal scale on both axes.
    let aspect = f64::from(SIZE.0 - 100) / f64::from(SIZE.1 - 100);
    let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
    let half_h = ((y1 - y0) / 2.0).max((x1 - x0) / 2.0 / aspect) * 1.08;
    let half_w = half_h * aspect;
    let mut chart = ChartBuilder::on(root)
        .caption(title, (FONT, 24))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d((cx - half_w)..(cx + half_w), (cy - half_h)..(cy + half_h))
        .map_err(e2s)?;
    chart
        .configure_mesh()
        .x_desc("east [m]")
        .y_desc("north [m]")
        .label_style((FONT, 14))
        .draw()
        .map_err(e2s)?;
    let grey = RGBColor(120, 120, 120);
    for (i, fp) in fps.iter().enumerate() {
        let mut pts: Vec<(f64, f64)> = fp.iter().map(|c| (c[0], c[1])).collect();
        pts.push(pts[0]);
        let s = chart
            .draw_series(std::iter::once(PathElement::new(pts, grey.stroke_width(1))))
            .map_err(e2s)?;
        if i == 0 {
            s.label("camera footprint")
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], grey));
        }
    }
    for (i, (id, d)) in p.target_tracks.iter().enumerate() {
        let c = palette(i + 1);
        chart
            .draw_series(LineSeries::new(d.points.iter().copied(), c.stroke_width(1)))
            .map_err(e2s)?;
        if let Some(&last) = d.points.last() {
            chart.draw_series(std::iter::once(Circle::new(last, 4, c.filled()))).map_err(e2s)?;
            chart
                .draw_series(std::iter::once(Text::new(format!("{id}"), last, (FONT, 12))))
                .map_err(e2s)?;
        }
    }
    let black = RGBColor(0, 0, 0);
    chart
        .draw_series(LineSeries::new(track.iter().copied(), black.stroke_width(2)))
        .map_err(e2s)?
        .label("vehicle")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], black.stroke_width(2)));
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .label_font((FONT, 14))
        .draw()
        .map_err(e2s)?;
    root.present().map_err(e2s)
}

fn servo_decay<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    p: &ServoPlotData,
) -> Res {
    root.fill(&WHITE).map_err(e2s)?;
    let (top, bottom) = root.split_vertically(SIZE.1 * 62 / 100);
    let pts = &p.norms.points;
    let t_range = finite_range(pts.iter().map(|x| x.0).chain(p.pixels.points.iter().map(|x| x.0)))
        .unwrap_or((0.0, 1.0));
    let pos = pts.iter().flat_map(|x| [x.1, x.2]).filter(|v| *v > 0.0 && v.is_finite());
    let (lo, hi) = finite_range(pos).unwrap_or((1e-3, 1.0));
    let (lo, hi) = (lo.max(hi * 1e-12) * 0.5, hi * 2.0);
    let mut chart = ChartBuilder::on(&top)
        .caption(title, (FONT, 24))
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(t_range.0..t_range.1, (lo..hi).log_scale())
        .map_err(e2s)?;
    chart
        .configure_mesh()
        .x_desc("time [s]")
        .y_desc("error norm (log)")
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .label_style((FONT, 14))
        .draw()
        .map_err(e2s)?;
    let series = [
        ("‖ê_v‖ (translation)", RGBColor(31, 119, 180), 0),
        ("‖ẽ_ω‖ (rotation, rad)", RGBColor(214, 39, 40), 1),
    ];
    for (name, c, k) in series {
        let sel = move |x: &(f64, f64, f64)| if k == 0 { x.1 } else { x.2 };
        chart
            .draw_series(LineSeries::new(
                pts.iter().filter(|x| sel(x) > 0.0).map(|x| (x.0, sel(x))),
                c.stroke_width(2),
            ))
            .map_err(e2s)?
            .label(name)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
        if let Some((rate, a)) = p.fits[k] {
            let line: Vec<(f64, f64)> = (0..=100)
                .map(|i| t_range.0 + (t_range.1 - t_range.0) * f64::from(i) / 100.0)
                .map(|t| (t, (a - rate * t).exp()))
                .filter(|(_, y)| *y >= lo && *y <= hi)
                .collect();
            chart
                .draw_series(DashedLineSeries::new(line, 6, 4, c.stroke_width(1)))
                .map_err(e2s)?
                .label(format!("fit: rate {rate:.4} 1/s"))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c));
        }
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .label_font((FONT, 14))
        .draw()
        .map_err(e2s)?;
    let px = &p.pixels.points;
    let pr = finite_range(px.iter().map(|x| x.1).chain([0.0])).unwrap_or((0.0, 1.0));
    let mut c2 = ChartBuilder::on(&bottom)
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(t_range.0..t_range.1, pad(pr, 0.05))
        .map_err(e2s)?;
    c2.configure_mesh()
        .x_desc("time [s]")
        .y_desc("pixel RMS [px]")
        .label_style((FONT, 14))
        .draw()
        .map_err(e2s)?;
    c2.draw_series(LineSeries::new(px.iter().copied(), RGBColor(44, 160, 44).stroke_width(2)))
        .map_err(e2s)?;
    root.present().map_err(e2s)
}

/// Writes every plot the data allows into `dir` as `<prefix>_<plot>.png` and `.svg`; returns
/// the files written.
///
/// # Errors
/// The directory or a file cannot be written.
pub fn write_plots(
    dir: &Path,
    prefix: &str,
    report: &Report,
    tracking: Option<&TrackingPlotData>,
    servo: Option<&ServoPlotData>,
) -> Result<Vec<PathBuf>, PlotError> {
    register_font();
    std::fs::create_dir_all(dir)
        .map_err(|e| PlotError { path: dir.display().to_string(), what: e.to_string() })?;
    let mut written = Vec::new();
    let mut emit = |name: &str,
                    f: &dyn Fn(&DrawingArea<BitMapBackend<'_>, Shift>) -> Res,
                    g: &dyn Fn(&DrawingArea<SVGBackend<'_>, Shift>) -> Res|
     -> Result<(), PlotError> {
        let png = dir.join(format!("{prefix}_{name}.png"));
        let svg = dir.join(format!("{prefix}_{name}.svg"));
        let perr = |p: &Path, what: String| PlotError { path: p.display().to_string(), what };
        {
            let root = BitMapBackend::new(&png, SIZE).into_drawing_area();
            f(&root).map_err(|w| perr(&png, w))?;
        }
        {
            let root = SVGBackend::new(&svg, SIZE).into_drawing_area();
            g(&root).map_err(|w| perr(&svg, w))?;
        }
        written.push(png);
        written.push(svg);
        Ok(())
    };
    if let (Some(p), Some(t)) = (tracking, &report.tracking) {
        let dt = match (t.duration_s, t.samples) {
            (Some(d), n) if n > 1 => d / (n - 1) as f64,
            _ => 0.0,
        };
        if !p.timeline.is_empty() {
            let title = format!(
                "target retention — mean {:.3}, all in view {:.3}",
                t.mean_retention.unwrap_or(f64::NAN),
                t.all_in_view_fraction.unwrap_or(f64::NAN)
            );
            emit("retention", &|r| timeline(r, &title, p, dt), &|r| timeline(r, &title, p, dt))?;
        }
        let title = format!(
            "altitude vs required — ratio {:.3}",
            t.altitude_ratio_mean.unwrap_or(f64::NAN)
        );
        emit("altitude", &|r| altitude(r, &title, p), &|r| altitude(r, &title, p))?;
        let title = "ground track, targets and camera footprints";
        emit("ground_track", &|r| ground_track(r, title, p), &|r| ground_track(r, title, p))?;
    }
    if let (Some(p), Some(s)) = (servo, &report.servo) {
        let title = format!(
            "servo error decay — rates {:.4} / {:.4} 1/s (gains {} / {})",
            s.translation.rate_per_s.unwrap_or(f64::NAN),
            s.rotation.rate_per_s.unwrap_or(f64::NAN),
            s.translation.gain_per_s.map_or("-".into(), |g| format!("{g}")),
            s.rotation.gain_per_s.map_or("-".into(), |g| format!("{g}")),
        );
        emit("servo_decay", &|r| servo_decay(r, &title, p), &|r| servo_decay(r, &title, p))?;
    }
    Ok(written)
}
