//! Replay of recorded target trajectories from CSV text.
//!
//! Format (see `fixtures/targets/README.md`): a header line naming the columns
//! `t_s,target_id,x_m,y_m,kind` (any order; other columns are ignored), then one row per
//! sample, sorted by time (nondecreasing `t_s`). `kind` is one of walk, bike, car,
//! other and must not change for an id. Blank lines are skipped. The caller reads the
//! file; this module only parses text: all of it ([`RecordedTargets::parse_csv`]) or one
//! line at a time ([`CsvParser`], so a file can be streamed without holding its text).
//! At most [`CsvParser::DEFAULT_MAX_TARGETS`] distinct ids are read (a limit of the
//! parser, [`CsvParser::with_max_targets`]); the number and length of lines are bounded by
//! whoever reads the file.
//!
//! Replay: per target, positions are interpolated linearly between consecutive
//! samples, and the velocity is that segment's (p₁ − p₀)/(t₁ − t₀). A target is valid
//! only within [first, last] sample time of its id and not inside a gap longer than
//! `max_gap_s` (default 2.5 × the median sample interval of the recording). At a
//! sample time that borders a gap the target is valid with the sample's position.

use std::collections::BTreeMap;

use super::{TargetKind, TargetSource, TargetTruth};
use crate::SettingsError;

/// Why a recording could not be parsed or a selection not be made. Lines and columns
/// are 1-based.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TargetsError {
    /// The header lacks a required column.
    #[error("line {line}: the header has no column `{column}` (need t_s,target_id,x_m,y_m,kind)")]
    MissingColumn {
        /// Line of the header.
        line: usize,
        /// The missing column's name.
        column: &'static str,
    },
    /// The header names a required column twice.
    #[error("line {line}, column {column}: duplicate header column `{name}`")]
    DuplicateColumn {
        /// Line of the header.
        line: usize,
        /// Position of the second occurrence.
        column: usize,
        /// Column name.
        name: &'static str,
    },
    /// A row is too short to hold a required column.
    #[error("line {line}, column {column} (`{name}`): missing value")]
    MissingField {
        /// Line of the row.
        line: usize,
        /// Position the value should be at.
        column: usize,
        /// Column name.
        name: &'static str,
    },
    /// A value does not parse or is out of range.
    #[error("line {line}, column {column} (`{name}`): {reason}: `{value}`")]
    BadValue {
        /// Line of the row.
        line: usize,
        /// Position of the value.
        column: usize,
        /// Column name.
        name: &'static str,
        /// The text found.
        value: String,
        /// What is wrong.
        reason: &'static str,
    },
    /// A row's time is earlier than the previous row's.
    #[error(
        "line {line}, column {column} (`t_s`): time {t_s} s is earlier than {previous_s} s \
         on the row before (rows must be sorted by time)"
    )]
    Unsorted {
        /// Line of the row.
        line: usize,
        /// Position of the `t_s` column.
        column: usize,
        /// This row's time, s.
        t_s: f64,
        /// The previous row's time, s.
        previous_s: f64,
    },
    /// A target has two samples at the same time.
    #[error(
        "line {line}, column {column} (`target_id`): target {id} already has a sample at {t_s} s"
    )]
    DuplicateSample {
        /// Line of the row.
        line: usize,
        /// Position of the `target_id` column.
        column: usize,
        /// Target id.
        id: u32,
        /// Time, s.
        t_s: f64,
    },
    /// A target's kind differs from its first row's.
    #[error("line {line}, column {column} (`kind`): target {id} changes kind from {was} to {now}")]
    KindChanged {
        /// Line of the row.
        line: usize,
        /// Position of the `kind` column.
        column: usize,
        /// Target id.
        id: u32,
        /// Kind on its first row.
        was: TargetKind,
        /// Kind on this row.
        now: TargetKind,
    },
    /// A row introduces one target id more than the parser's limit.
    #[error("line {line}: target id {id} is one more than the limit of {max} distinct target ids")]
    TooManyTargets {
        /// Line of the row.
        line: usize,
        /// The new id.
        id: u32,
        /// The limit.
        max: usize,
    },
    /// Tracks given to [`RecordedTargets::from_tracks`] are not a valid recording.
    #[error("target {id}: {reason}")]
    InvalidTrack {
        /// Target id.
        id: u32,
        /// What is wrong.
        reason: &'static str,
    },
    /// The text has a header but no data rows (or nothing at all).
    #[error("no data rows")]
    Empty,
    /// A selected id is not in the recording.
    #[error("target id {0} is not in the recording")]
    UnknownId(u32),
    /// An id was selected twice.
    #[error("target id {0} is selected twice")]
    DuplicateId(u32),
}

/// One recorded target: its samples in time order.
#[derive(Debug, Clone, PartialEq)]
struct Track {
    id: u32,
    kind: TargetKind,
    t_s: Vec<f64>,
    pos_m: Vec<[f64; 2]>,
}

impl Track {
    /// Valid duration inside [from_s, ∞): the sum of non-gap segments.
    fn presence_s(&self, from_s: f64, max_gap_s: f64) -> f64 {
        self.t_s
            .windows(2)
            .filter(|w| w[1] - w[0] <= max_gap_s)
            .map(|w| (w[1] - w[0].max(from_s)).max(0.0))
            .sum()
    }

    fn truth(&self, t_s: f64, max_gap_s: f64) -> TargetTruth {
        let invalid = TargetTruth {
            id: self.id,
            kind: self.kind,
            pos_m: [0.0; 2],
            vel_m_s: [0.0; 2],
            valid: false,
        };
        let ts = &self.t_s;
        // k = number of samples at or before t.
        let k = ts.partition_point(|&s| s <= t_s);
        if k == 0 {
            return invalid;
        }
        let i = k - 1;
        let segment_ok = |j: usize| j + 1 < ts.len() && ts[j + 1] - ts[j] <= max_gap_s;
        let segment_vel = |j: usize| {
            let dt = ts[j + 1] - ts[j];
            let (p0, p1) = (self.pos_m[j], self.pos_m[j + 1]);
            [(p1[0] - p0[0]) / dt, (p1[1] - p0[1]) / dt]
        };
        if segment_ok(i) {
            let (t0, t1) = (ts[i], ts[i + 1]);
            let f = (t_s - t0) / (t1 - t0);
            let (p0, p1) = (self.pos_m[i], self.pos_m[i + 1]);
            return TargetTruth {
                pos_m: [p0[0] + f * (p1[0] - p0[0]), p0[1] + f * (p1[1] - p0[1])],
                vel_m_s: segment_vel(i),
                valid: true,
                ..invalid
            };
        }
        if t_s == ts[i] {
            // On a sample that ends the track or borders a gap: velocity of the segment
            // before, if there is one.
            let vel_m_s = if i > 0 && segment_ok(i - 1) { segment_vel(i - 1) } else { [0.0; 2] };
            return TargetTruth { pos_m: self.pos_m[i], vel_m_s, valid: true, ..invalid };
        }
        invalid
    }
}

/// Recorded target trajectories (see the module doc). The slots are, by default, all
/// ids in increasing order; [`RecordedTargets::select_ids`] changes them.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordedTargets {
    /// Sorted by id.
    tracks: Vec<Track>,
    /// Indices into `tracks`, in slot order.
    slots: Vec<usize>,
    slot_ids: Vec<u32>,
    max_gap_s: f64,
}

const COLUMNS: [&str; 5] = ["t_s", "target_id", "x_m", "y_m", "kind"];

fn field<'a>(
    fields: &[&'a str],
    line: usize,
    pos: usize,
    name: &'static str,
) -> Result<&'a str, TargetsError> {
    fields.get(pos).copied().ok_or(TargetsError::MissingField { line, column: pos + 1, name })
}

fn parse_f64(text: &str, line: usize, pos: usize, name: &'static str) -> Result<f64, TargetsError> {
    let bad = |reason| TargetsError::BadValue {
        line,
        column: pos + 1,
        name,
        value: text.to_string(),
        reason,
    };
    let v: f64 = text.parse().map_err(|_| bad("not a number"))?;
    if v.is_finite() { Ok(v) } else { Err(bad("not a finite number")) }
}

/// Parses the CSV format of the module doc one line at a time: feed every line of the
/// file, blank ones included, to [`CsvParser::push_line`] (lines are numbered from 1 in
/// that order), then call [`CsvParser::finish`]. Memory is the parsed samples (24 bytes
/// per row) and the distinct ids, never the text.
#[derive(Debug, Clone)]
pub struct CsvParser {
    line: usize,
    /// Positions of the required columns, once the header is read.
    pos: Option<[usize; 5]>,
    tracks: Vec<Track>,
    /// id → index into `tracks`.
    index: BTreeMap<u32, usize>,
    previous_s: f64,
    max_targets: usize,
}

impl Default for CsvParser {
    fn default() -> Self {
        Self::new()
    }
}

impl CsvParser {
    /// Most distinct target ids read by default (100,000, about 25 MB of bookkeeping; a
    /// recording holds far fewer, and the FMU replays 16).
    pub const DEFAULT_MAX_TARGETS: usize = 100_000;

    /// A parser expecting the header, with the default limit on ids.
    #[must_use]
    pub fn new() -> Self {
        Self::with_max_targets(Self::DEFAULT_MAX_TARGETS)
    }

    /// A parser reading at most `max_targets` distinct ids.
    #[must_use]
    pub fn with_max_targets(max_targets: usize) -> Self {
        Self {
            line: 0,
            pos: None,
            tracks: Vec::new(),
            index: BTreeMap::new(),
            previous_s: f64::NEG_INFINITY,
            max_targets,
        }
    }

    /// Number of the line last pushed (1-based; 0 before the first).
    #[must_use]
    pub fn line_number(&self) -> usize {
        self.line
    }

    /// Parses the next line (without its line end; surrounding white space is ignored).
    ///
    /// # Errors
    /// A bad header or row, naming the line and column; after an error the parser should
    /// be dropped.
    pub fn push_line(&mut self, line: &str) -> Result<(), TargetsError> {
        self.line += 1;
        let row = line.trim();
        if row.is_empty() {
            return Ok(());
        }
        let line = self.line;
        let Some(pos) = self.pos else {
            self.pos = Some(header_positions(row, line)?);
            return Ok(());
        };
        let fields: Vec<&str> = row.split(',').map(str::trim).collect();
        let t_s = parse_f64(field(&fields, line, pos[0], COLUMNS[0])?, line, pos[0], COLUMNS[0])?;
        let id_text = field(&fields, line, pos[1], COLUMNS[1])?;
        let id: u32 = id_text.parse().map_err(|_| TargetsError::BadValue {
            line,
            column: pos[1] + 1,
            name: COLUMNS[1],
            value: id_text.to_string(),
            reason: "not an unsigned 32-bit integer",
        })?;
        let x = parse_f64(field(&fields, line, pos[2], COLUMNS[2])?, line, pos[2], COLUMNS[2])?;
        let y = parse_f64(field(&fields, line, pos[3], COLUMNS[3])?, line, pos[3], COLUMNS[3])?;
        let kind_text = field(&fields, line, pos[4], COLUMNS[4])?;
        let kind: TargetKind = kind_text.parse().map_err(|_| TargetsError::BadValue {
            line,
            column: pos[4] + 1,
            name: COLUMNS[4],
            value: kind_text.to_string(),
            reason: "unknown kind (expected walk, bike, car or other)",
        })?;
        if t_s < self.previous_s {
            return Err(TargetsError::Unsorted {
                line,
                column: pos[0] + 1,
                t_s,
                previous_s: self.previous_s,
            });
        }
        self.previous_s = t_s;
        let k = match self.index.get(&id) {
            Some(&k) => k,
            None => {
                if self.tracks.len() >= self.max_targets {
                    return Err(TargetsError::TooManyTargets { line, id, max: self.max_targets });
                }
                self.index.insert(id, self.tracks.len());
                self.tracks.push(Track { id, kind, t_s: Vec::new(), pos_m: Vec::new() });
                self.tracks.len() - 1
            }
        };
        let track = &mut self.tracks[k];
        if track.kind != kind {
            return Err(TargetsError::KindChanged {
                line,
                column: pos[4] + 1,
                id,
                was: track.kind,
                now: kind,
            });
        }
        if track.t_s.last() == Some(&t_s) {
            return Err(TargetsError::DuplicateSample { line, column: pos[1] + 1, id, t_s });
        }
        track.t_s.push(t_s);
        track.pos_m.push([x, y]);
        Ok(())
    }

    /// The recording parsed so far: every id selected, in increasing order.
    ///
    /// # Errors
    /// [`TargetsError::Empty`] without a header or data rows.
    pub fn finish(self) -> Result<RecordedTargets, TargetsError> {
        if self.tracks.is_empty() {
            return Err(TargetsError::Empty);
        }
        Ok(RecordedTargets::from_sorted(self.tracks))
    }
}

fn header_positions(header: &str, line: usize) -> Result<[usize; 5], TargetsError> {
    let names: Vec<&str> = header.split(',').map(str::trim).collect();
    let mut pos = [0usize; 5];
    for (c, &col) in COLUMNS.iter().enumerate() {
        let mut found = names.iter().enumerate().filter(|(_, n)| **n == col).map(|(i, _)| i);
        pos[c] = found.next().ok_or(TargetsError::MissingColumn { line, column: col })?;
        if let Some(again) = found.next() {
            return Err(TargetsError::DuplicateColumn { line, column: again + 1, name: col });
        }
    }
    Ok(pos)
}

/// One target's recording by value for [`RecordedTargets::from_tracks`]: id, kind, sample
/// times (s) and positions (m, world x east / y north).
pub type OwnedTrack = (u32, TargetKind, Vec<f64>, Vec<[f64; 2]>);

/// The samples of one recorded target, as [`RecordedTargets::tracks`] gives them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackSamples<'a> {
    /// Target id.
    pub id: u32,
    /// Its kind.
    pub kind: TargetKind,
    /// Sample times, s, strictly increasing.
    pub t_s: &'a [f64],
    /// Positions (east, north), m, one per sample time.
    pub pos_m: &'a [[f64; 2]],
}

impl RecordedTargets {
    /// Parses CSV text in the format of the module doc (a [`CsvParser`] over its lines,
    /// with the default limit on ids). Errors name the line and column.
    pub fn parse_csv(text: &str) -> Result<Self, TargetsError> {
        let mut p = CsvParser::new();
        for line in text.lines() {
            p.push_line(line)?;
        }
        p.finish()
    }

    /// A recording of parsed tracks (any order of ids), every id selected, the default
    /// max gap.
    fn from_sorted(mut tracks: Vec<Track>) -> Self {
        tracks.sort_by_key(|t| t.id);
        let mut intervals: Vec<f64> =
            tracks.iter().flat_map(|t| t.t_s.windows(2).map(|w| w[1] - w[0])).collect();
        intervals.sort_by(f64::total_cmp);
        let max_gap_s = match intervals.len() {
            0 => 0.0,
            n if n % 2 == 1 => 2.5 * intervals[n / 2],
            n => 2.5 * 0.5 * (intervals[n / 2 - 1] + intervals[n / 2]),
        };
        let slots = (0..tracks.len()).collect();
        let slot_ids = tracks.iter().map(|t| t.id).collect();
        Self { tracks, slots, slot_ids, max_gap_s }
    }

    /// Every target of the recording with its samples, in increasing id order
    /// (independent of the selection), e.g. to serialize it.
    pub fn tracks(&self) -> impl ExactSizeIterator<Item = TrackSamples<'_>> {
        self.tracks.iter().map(|t| TrackSamples {
            id: t.id,
            kind: t.kind,
            t_s: &t.t_s,
            pos_m: &t.pos_m,
        })
    }

    /// Rebuilds a recording from tracks `(id, kind, times, positions)` as
    /// [`RecordedTargets::tracks`] gives them: the same recording as the one parsed, every
    /// id selected, the default max gap.
    ///
    /// # Errors
    /// No tracks ([`TargetsError::Empty`]); ids not strictly increasing, a track without
    /// samples, times and positions of different lengths, times not finite or not strictly
    /// increasing, positions not finite ([`TargetsError::InvalidTrack`]).
    pub fn from_tracks(tracks: Vec<OwnedTrack>) -> Result<Self, TargetsError> {
        if tracks.is_empty() {
            return Err(TargetsError::Empty);
        }
        let mut out = Vec::with_capacity(tracks.len());
        let mut previous: Option<u32> = None;
        for (id, kind, t_s, pos_m) in tracks {
            let bad = |reason| Err(TargetsError::InvalidTrack { id, reason });
            if previous.is_some_and(|p| p >= id) {
                return bad("ids are not strictly increasing");
            }
            previous = Some(id);
            if t_s.is_empty() {
                return bad("no samples");
            }
            if t_s.len() != pos_m.len() {
                return bad("different numbers of times and positions");
            }
            if !t_s.iter().all(|t| t.is_finite()) || !t_s.windows(2).all(|w| w[0] < w[1]) {
                return bad("sample times are not finite and strictly increasing");
            }
            if !pos_m.iter().flatten().all(|v| v.is_finite()) {
                return bad("a position is not finite");
            }
            out.push(Track { id, kind, t_s, pos_m });
        }
        Ok(Self::from_sorted(out))
    }

    /// Every id in the recording, increasing.
    #[must_use]
    pub fn all_ids(&self) -> Vec<u32> {
        self.tracks.iter().map(|t| t.id).collect()
    }

    /// Number of samples of `id`, if it is in the recording.
    #[must_use]
    pub fn sample_count(&self, id: u32) -> Option<usize> {
        self.track(id).map(|t| t.t_s.len())
    }

    /// Kind of `id`, if it is in the recording.
    #[must_use]
    pub fn kind(&self, id: u32) -> Option<TargetKind> {
        self.track(id).map(|t| t.kind)
    }

    fn track_index(&self, id: u32) -> Option<usize> {
        self.tracks.binary_search_by_key(&id, |t| t.id).ok()
    }

    fn track(&self, id: u32) -> Option<&Track> {
        self.track_index(id).map(|i| &self.tracks[i])
    }

    /// Restricts the slots to `ids`, in that order. Unknown or repeated ids are an
    /// error (and leave the selection unchanged).
    pub fn select_ids(&mut self, ids: &[u32]) -> Result<(), TargetsError> {
        let mut slots = Vec::with_capacity(ids.len());
        for (k, &id) in ids.iter().enumerate() {
            if ids[..k].contains(&id) {
                return Err(TargetsError::DuplicateId(id));
            }
            slots.push(self.track_index(id).ok_or(TargetsError::UnknownId(id))?);
        }
        self.slots = slots;
        self.slot_ids = ids.to_vec();
        Ok(())
    }

    /// Selects every id again (increasing).
    pub fn select_all(&mut self) {
        self.slots = (0..self.tracks.len()).collect();
        self.slot_ids = self.all_ids();
    }

    /// (first, last) sample time over the selected targets, s; None when none is
    /// selected.
    #[must_use]
    pub fn time_span(&self) -> Option<(f64, f64)> {
        let first = self.slots.iter().map(|&i| self.tracks[i].t_s[0]).reduce(f64::min)?;
        let last = self
            .slots
            .iter()
            .filter_map(|&i| self.tracks[i].t_s.last().copied())
            .reduce(f64::max)?;
        Some((first, last))
    }

    /// Longest gap between samples that is still interpolated, s.
    #[must_use]
    pub fn max_gap_s(&self) -> f64 {
        self.max_gap_s
    }

    /// Sets the longest interpolated gap, s (finite, ≥ 0).
    pub fn set_max_gap_s(&mut self, max_gap_s: f64) -> Result<(), SettingsError> {
        crate::error::non_negative("max_gap_s", max_gap_s)?;
        self.max_gap_s = max_gap_s;
        Ok(())
    }

    /// Time `id` is valid from `from_s` on, s (0 for an unknown id).
    #[must_use]
    pub fn presence_s(&self, id: u32, from_s: f64) -> f64 {
        self.track(id).map_or(0.0, |t| t.presence_s(from_s, self.max_gap_s))
    }

    /// Up to `max` ids of the whole recording (not only the selection) with the
    /// longest valid presence from `from_s` on (ties: smaller id first), ids with no
    /// presence left out; returned in increasing id order. Deterministic; meant for
    /// picking a manageable target set, e.g. `select_ids(&rec.auto_subset(8, 0.0))`.
    #[must_use]
    pub fn auto_subset(&self, max: usize, from_s: f64) -> Vec<u32> {
        let mut ranked: Vec<(f64, u32)> = self
            .tracks
            .iter()
            .map(|t| (t.presence_s(from_s, self.max_gap_s), t.id))
            .filter(|(p, _)| *p > 0.0)
            .collect();
        ranked.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
        let mut ids: Vec<u32> = ranked.into_iter().take(max).map(|(_, id)| id).collect();
        ids.sort_unstable();
        ids
    }
}

impl TargetSource for RecordedTargets {
    fn ids(&self) -> &[u32] {
        &self.slot_ids
    }

    fn truth_at(&mut self, t_s: f64, out: &mut Vec<TargetTruth>) {
        out.clear();
        out.extend(self.slots.iter().map(|&i| self.tracks[i].truth(t_s, self.max_gap_s)));
    }
}

#[cfg(test)]
mod tests;
