//! Field-of-view retention, accumulated one truth sample at a time.
//!
//! Rules (also in `docs/analyzer.md`):
//! - A target is *scored* at a truth sample when it is valid, the sample is at or after
//!   `from_s`, and it has been valid continuously for at least `grace_s` (the clock restarts
//!   whenever it becomes valid again).
//! - *In view*: camera-frame z > 0 and the projection through K inside the image shrunk by
//!   `margin_px` on every side. Recomputed here from the poses; the tracker's flags are never
//!   read.
//! - *Tracked*: scored and not in the latest `rejected_ids` of the tracker status at or
//!   before the sample (every scored target is tracked when there is no status).
//! - Fractions are fractions of samples (uniform sampling assumed). A gap lasts from its
//!   first out-of-view sample to the next in-view sample; a gap still open when the target
//!   stops being scored ends one sampling interval after its last sample.
//! - Geometric minimum altitude: the height above the targets' mean height at which a nadir
//!   camera (image axes along east and south), centered over the axis-aligned bounding box of
//!   the tracked targets, would just contain the box: max(w_east / span_x, w_north / span_y)
//!   with span = (image size − 2·margin) / focal length; floored at `altitude_floor_m`.

use std::collections::{BTreeMap, BTreeSet};

use super::geometry::{Pinhole, Rigid, V3, mul_v};
use super::report::{ControllerReport, Spread, TargetReport, TrackingReport};
use super::stats::{Decimated, Quantiles};

/// One target at one truth sample (world ENU).
#[derive(Debug, Clone, PartialEq)]
pub struct TruthTarget {
    /// Id.
    pub id: i64,
    /// Kind.
    pub kind: String,
    /// Present at this time.
    pub valid: bool,
    /// Position, m.
    pub pos_m: V3,
}

/// Scoring options of the tracking part.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackingOptions {
    /// Score from this time on, s since the log start.
    pub from_s: f64,
    /// Acquisition grace, s.
    pub grace_s: f64,
    /// Image margin, px.
    pub margin_px: f64,
    /// Floor of the geometric minimum altitude, m.
    pub altitude_floor_m: f64,
}

/// Plot data of the tracking part (kept only when asked for; bounded).
#[derive(Debug, Clone, Default)]
pub struct TrackingPlotData {
    /// Per target: (start s, end s, state) with state 0 = in view, 1 = out, 2 = rejected.
    pub timeline: BTreeMap<i64, Vec<(f64, f64, u8)>>,
    /// (t s, altitude m, geometric minimum m, tracker's required altitude m).
    pub altitude: Option<Decimated<AltitudePoint>>,
    /// Vehicle ground track (east, north), m.
    pub track: Option<Decimated<(f64, f64)>>,
    /// Target ground tracks.
    pub target_tracks: BTreeMap<i64, Decimated<(f64, f64)>>,
    /// Camera footprints on the ground (4 corners, east/north), a few along the run.
    pub footprints: Option<Decimated<[[f64; 2]; 4]>>,
}

/// One altitude plot point: (t s, altitude m, geometric minimum m, tracker's required m).
pub type AltitudePoint = (f64, f64, f64, Option<f64>);

/// Targets whose ground tracks are kept for the plot (the first ones seen).
const PLOTTED_TRACKS_MAX: usize = 200;

/// Total timeline segments kept for the plot.
const TIMELINE_SEGMENTS_MAX: usize = 100_000;

#[derive(Debug, Default, Clone)]
struct TargetAcc {
    kind: String,
    samples: u64,
    in_view: u64,
    rejected: u64,
    tracked: u64,
    tracked_in_view: u64,
    exits: u64,
    prev_in: Option<bool>,
    gap_start: Option<f64>,
    longest_gap_s: f64,
    last_t: f64,
    last_dt: f64,
    first_t: Option<f64>,
}

impl TargetAcc {
    fn close_gap(&mut self) {
        if let Some(g) = self.gap_start.take() {
            self.longest_gap_s = self.longest_gap_s.max(self.last_t + self.last_dt - g);
        }
        self.prev_in = None;
    }
}

/// The tracking accumulator.
#[derive(Debug)]
pub struct TrackingAcc {
    opts: TrackingOptions,
    valid_since: BTreeMap<i64, f64>,
    targets: BTreeMap<i64, TargetAcc>,
    samples: u64,
    all_tracked_in: u64,
    samples_with_tracked: u64,
    all_valid_in: u64,
    altitude: Quantiles,
    geo: Quantiles,
    ratio: Quantiles,
    ecc: Quantiles,
    first_t: Option<f64>,
    last_t: f64,
    /// Truth samples that could not be scored.
    pub unscored: u64,
    plot: Option<TrackingPlotData>,
    segments: usize,
}

/// Everything known at one truth sample.
#[derive(Debug)]
pub struct Sample<'a> {
    /// Time, s since the log start.
    pub t_s: f64,
    /// Vehicle pose (world ENU from body FLU).
    pub world_from_body: Rigid,
    /// Camera pose (world ENU from camera optical).
    pub world_from_camera: Rigid,
    /// Intrinsics.
    pub camera: Pinhole,
    /// Targets.
    pub targets: &'a [TruthTarget],
    /// Rejected ids from the tracker status (latest at or before t).
    pub rejected: &'a BTreeSet<i64>,
    /// The tracker's required altitude at that time, m.
    pub z_required_m: Option<f64>,
}

impl TrackingAcc {
    /// A new accumulator (`plots`: keep plot data).
    #[must_use]
    pub fn new(opts: TrackingOptions, plots: bool) -> Self {
        Self {
            opts,
            valid_since: BTreeMap::new(),
            targets: BTreeMap::new(),
            samples: 0,
            all_tracked_in: 0,
            samples_with_tracked: 0,
            all_valid_in: 0,
            altitude: Quantiles::default(),
            geo: Quantiles::default(),
            ratio: Quantiles::default(),
            ecc: Quantiles::default(),
            first_t: None,
            last_t: 0.0,
            unscored: 0,
            plot: plots.then(|| TrackingPlotData {
                altitude: Some(Decimated::new(2000)),
                track: Some(Decimated::new(2000)),
                footprints: Some(Decimated::new(4)),
                ..TrackingPlotData::default()
            }),
            segments: 0,
        }
    }

    /// Scores one truth sample.
    pub fn add(&mut self, s: &Sample<'_>) {
        let t = s.t_s;
        for tt in s.targets {
            if tt.valid {
                self.valid_since.entry(tt.id).or_insert(t);
            } else {
                self.valid_since.remove(&tt.id);
            }
        }
        // Targets that stopped being scored close their gaps.
        let scored_now: BTreeSet<i64> = s
            .targets
            .iter()
            .filter(|tt| tt.valid && self.is_past_grace(tt.id, t))
            .map(|tt| tt.id)
            .collect();
        for (id, acc) in &mut self.targets {
            if acc.prev_in.is_some() && !scored_now.contains(id) {
                acc.close_gap();
            }
        }
        if t < self.opts.from_s - 1e-9 {
            return;
        }
        let plot_on = self.plot.is_some();
        if let Some(p) = &mut self.plot {
            let b = s.world_from_body.t;
            if let Some(tr) = &mut p.track {
                tr.push((b[0], b[1]));
            }
            if let Some(fp) = footprint(&s.world_from_camera, &s.camera)
                && let Some(f) = &mut p.footprints
            {
                f.push(fp);
            }
            for tt in s.targets.iter().filter(|tt| tt.valid) {
                let room = p.target_tracks.len() < PLOTTED_TRACKS_MAX;
                if let Some(d) = p.target_tracks.get_mut(&tt.id) {
                    d.push((tt.pos_m[0], tt.pos_m[1]));
                } else if room {
                    let mut d = Decimated::new(500);
                    d.push((tt.pos_m[0], tt.pos_m[1]));
                    p.target_tracks.insert(tt.id, d);
                }
            }
        }
        if scored_now.is_empty() {
            return;
        }
        let (mut all_tracked, mut all_valid, mut any_tracked) = (true, true, false);
        let mut ecc_max: Option<f64> = None;
        let mut bbox: Option<[f64; 4]> = None;
        let mut ground_z = 0.0;
        let mut n_tracked = 0.0;
        for tt in s.targets.iter().filter(|tt| scored_now.contains(&tt.id)) {
            let p_cam = s.world_from_camera.inverse_apply(&tt.pos_m);
            let inside = s.camera.in_view(&p_cam, self.opts.margin_px);
            let rejected = s.rejected.contains(&tt.id);
            let acc = self.targets.entry(tt.id).or_default();
            if acc.kind.is_empty() {
                acc.kind.clone_from(&tt.kind);
            }
            let contiguous = acc.prev_in.is_some();
            acc.samples += 1;
            acc.in_view += u64::from(inside);
            acc.rejected += u64::from(rejected);
            if !rejected {
                acc.tracked += 1;
                acc.tracked_in_view += u64::from(inside);
            }
            if acc.prev_in == Some(true) && !inside {
                acc.exits += 1;
            }
            if acc.prev_in.is_some() {
                acc.last_dt = t - acc.last_t;
            }
            if inside {
                if let Some(g) = acc.gap_start.take() {
                    acc.longest_gap_s = acc.longest_gap_s.max(t - g);
                }
            } else if acc.gap_start.is_none() {
                acc.gap_start = Some(t);
            }
            acc.prev_in = Some(inside);
            acc.last_t = t;
            acc.first_t.get_or_insert(t);
            all_valid &= inside;
            if !rejected {
                any_tracked = true;
                all_tracked &= inside;
                if let Some([u, v]) = s.camera.project(&p_cam) {
                    let e = ((u - s.camera.width / 2.0).abs() / (s.camera.width / 2.0))
                        .max((v - s.camera.height / 2.0).abs() / (s.camera.height / 2.0));
                    ecc_max = Some(ecc_max.map_or(e, |m| m.max(e)));
                }
                let [x, y, z] = tt.pos_m;
                bbox = Some(bbox.map_or([x, x, y, y], |b| {
                    [b[0].min(x), b[1].max(x), b[2].min(y), b[3].max(y)]
                }));
                ground_z += z;
                n_tracked += 1.0;
            }
            if plot_on && self.segments < TIMELINE_SEGMENTS_MAX {
                let state = if rejected { 2 } else { u8::from(!inside) };
                if let Some(p) = self.plot.as_mut() {
                    let line = p.timeline.entry(tt.id).or_default();
                    match line.last_mut() {
                        Some(last) if contiguous && last.2 == state => last.1 = t,
                        _ => {
                            line.push((t, t, state));
                            self.segments += 1;
                        }
                    }
                }
            }
        }
        self.samples += 1;
        self.first_t.get_or_insert(t);
        self.last_t = t;
        self.all_valid_in += u64::from(all_valid);
        if any_tracked {
            self.samples_with_tracked += 1;
            self.all_tracked_in += u64::from(all_tracked);
        }
        let alt = s.world_from_body.t[2];
        self.altitude.push(alt);
        if let Some(e) = ecc_max {
            self.ecc.push(e);
        }
        let mut geo_now = None;
        if let Some([x0, x1, y0, y1]) = bbox {
            let [sx, sy] = s.camera.tan_fov_spans(self.opts.margin_px);
            let h = if sx > 0.0 && sy > 0.0 {
                ((x1 - x0) / sx).max((y1 - y0) / sy)
            } else {
                f64::INFINITY
            };
            let geo = (ground_z / n_tracked + h).max(self.opts.altitude_floor_m);
            if geo.is_finite() && geo > 0.0 {
                self.geo.push(geo);
                self.ratio.push(alt / geo);
                geo_now = Some(geo);
            }
        }
        if let Some(p) = &mut self.plot
            && let Some(a) = &mut p.altitude
        {
            a.push((t, alt, geo_now.unwrap_or(f64::NAN), s.z_required_m));
        }
    }

    fn is_past_grace(&self, id: i64, t: f64) -> bool {
        self.valid_since.get(&id).is_some_and(|s0| t - s0 >= self.opts.grace_s - 1e-9)
    }

    /// The report (and plot data), with the controller part computed elsewhere.
    #[must_use]
    pub fn finish(
        mut self,
        controller: Option<ControllerReport>,
        sources: BTreeMap<String, String>,
    ) -> (TrackingReport, Option<TrackingPlotData>) {
        for acc in self.targets.values_mut() {
            acc.close_gap();
        }
        let targets: Vec<TargetReport> = self
            .targets
            .iter()
            .filter(|(_, a)| a.samples > 0)
            .map(|(id, a)| TargetReport {
                id: *id,
                kind: a.kind.clone(),
                samples: a.samples,
                retention: a.in_view as f64 / a.samples as f64,
                retention_tracked: (a.tracked > 0)
                    .then(|| a.tracked_in_view as f64 / a.tracked as f64),
                rejected_fraction: a.rejected as f64 / a.samples as f64,
                exits: a.exits,
                longest_gap_s: a.longest_gap_s,
                first_t_s: a.first_t.unwrap_or(0.0),
                last_t_s: a.last_t,
            })
            .collect();
        let frac = |a: u64, b: u64| (b > 0).then(|| a as f64 / b as f64);
        let rets: Vec<f64> = targets.iter().map(|t| t.retention).collect();
        let tracked: Vec<f64> = targets.iter().filter_map(|t| t.retention_tracked).collect();
        let mean = |v: &[f64]| (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64);
        let spread = |q: &Quantiles| Spread {
            mean: q.mean(),
            p95: q.quantile(0.95),
            max: q.max(),
            min: q.min(),
        };
        let report = TrackingReport {
            samples: self.samples,
            duration_s: self.first_t.map(|f| self.last_t - f),
            from_s: self.opts.from_s,
            grace_s: self.opts.grace_s,
            margin_px: self.opts.margin_px,
            all_in_view_fraction: frac(self.all_tracked_in, self.samples_with_tracked),
            all_in_view_fraction_all_valid: frac(self.all_valid_in, self.samples),
            mean_retention: mean(&rets),
            min_retention: rets.iter().copied().reduce(f64::min),
            mean_retention_tracked: mean(&tracked),
            altitude_m: spread(&self.altitude),
            geometric_min_altitude_m: spread(&self.geo),
            altitude_floor_m: self.opts.altitude_floor_m,
            altitude_ratio_mean: self.ratio.mean(),
            altitude_ratio_of_means: match (self.altitude.mean(), self.geo.mean()) {
                (Some(a), Some(g)) if g > 0.0 => Some(a / g),
                _ => None,
            },
            eccentricity: spread(&self.ecc),
            controller,
            targets,
            sources,
            unscored_samples: self.unscored,
        };
        (report, self.plot)
    }
}

/// The camera footprint on the ground plane z = 0 (east, north of the 4 image corners), when
/// every corner ray hits the ground.
#[must_use]
pub fn footprint(world_from_camera: &Rigid, cam: &Pinhole) -> Option<[[f64; 2]; 4]> {
    let corners = [(0.0, 0.0), (cam.width, 0.0), (cam.width, cam.height), (0.0, cam.height)];
    let c = world_from_camera.t;
    let mut out = [[0.0; 2]; 4];
    for (k, (u, v)) in corners.into_iter().enumerate() {
        let d = mul_v(&world_from_camera.r, &cam.ray(u, v));
        if d[2] >= -1e-9 {
            return None;
        }
        let s = -c[2] / d[2];
        if s < 0.0 {
            return None;
        }
        out[k] = [c[0] + s * d[0], c[1] + s * d[1]];
    }
    Some(out)
}

/// Controller health accumulated from tracker status messages.
#[derive(Debug, Default)]
pub struct ControllerAcc {
    steps: u64,
    ok: u64,
    fallbacks: i64,
    rejection_events: i64,
    saturated: u64,
    counts: BTreeMap<String, u64>,
    intervals: Quantiles,
    last_t: Option<f64>,
}

impl ControllerAcc {
    /// Adds one status message at t (s).
    pub fn add(&mut self, t_s: f64, st: &super::input::TrackerStatusIn) {
        self.steps += 1;
        let text = if st.mpc_status_text.is_empty() {
            st.mpc_status.to_string()
        } else {
            st.mpc_status_text.clone()
        };
        if !text.to_ascii_lowercase().contains("fallback") {
            self.ok += 1;
        }
        *self.counts.entry(text).or_default() += 1;
        self.fallbacks = self.fallbacks.max(st.fallback_count);
        self.rejection_events = self.rejection_events.max(st.rejection_events);
        self.saturated += u64::from(st.saturated);
        if let Some(l) = self.last_t
            && t_s > l
        {
            self.intervals.push(t_s - l);
        }
        self.last_t = Some(t_s);
    }

    /// The report (`None` without any status message).
    #[must_use]
    pub fn finish(&self) -> Option<ControllerReport> {
        (self.steps > 0).then(|| ControllerReport {
            steps: self.steps,
            solver_ok_steps: self.ok,
            fallbacks: self.fallbacks,
            rejection_events: self.rejection_events,
            saturated_fraction: Some(self.saturated as f64 / self.steps as f64),
            saturation_time_s: self.intervals.quantile(0.5).map(|dt| dt * self.saturated as f64),
            mpc_status_counts: self.counts.clone(),
        })
    }
}
