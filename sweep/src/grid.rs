//! Sweep grids: the cartesian product of scenario-key values, numbered deterministically, and
//! the slice of it one shard runs.
//!
//! A grid is a list of axes `key = [v₁, v₂, …]` given in order. Run `i` (0-based) takes, for
//! axis `a` of length `n_a`, the value with index `(i / Π_{b>a} n_b) mod n_a`: the last axis
//! varies fastest, like nested loops written in the order the axes were given. The numbering
//! depends only on the axes and their values, never on the machine or the number of shards,
//! so per-shard tables merge by `run` index into the same table a single machine would write.
//!
//! Shard `K/N` (1 ≤ K ≤ N) runs the indices `i` with `i mod N = K − 1` (round robin: runs of
//! one axis value spread over all shards, so shards take similar time when one value is
//! slower than another).

use std::fmt;

/// One axis of a grid: a scenario key and its values (as text, parsed by the scenario).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Axis {
    /// Scenario key (as accepted by `--set`).
    pub key: String,
    /// Values in the order given.
    pub values: Vec<String>,
}

/// Why a grid or shard specification is refused.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum GridError {
    /// `--grid` text without `=`.
    #[error("grid axis {0:?} is not of the form key=v1,v2,…")]
    MissingEquals(String),
    /// Empty key or no values.
    #[error("grid axis {0:?} has an empty key or no values")]
    Empty(String),
    /// A value listed twice on one axis.
    #[error("grid axis {key:?} lists the value {value:?} twice")]
    DuplicateValue {
        /// The axis key.
        key: String,
        /// The repeated value.
        value: String,
    },
    /// The same key on two axes.
    #[error("grid key {0:?} is given twice")]
    DuplicateKey(String),
    /// A range `a:b:step` that cannot be expanded.
    #[error("grid axis {key:?}: bad range {text:?} ({why})")]
    BadRange {
        /// The axis key.
        key: String,
        /// The range text.
        text: String,
        /// What is wrong.
        why: &'static str,
    },
    /// More runs than fit in memory as indices.
    #[error("the grid has more than {0} runs")]
    TooLarge(u64),
    /// `--shard` text that is not `K/N` with 1 ≤ K ≤ N.
    #[error("shard {0:?} is not of the form K/N with 1 ≤ K ≤ N")]
    BadShard(String),
}

/// Largest grid accepted (runs).
pub const MAX_RUNS: u64 = 10_000_000;

impl Axis {
    /// Parses `key=v1,v2,…`, where an item may be a numeric range `start:stop:step`
    /// (inclusive of `stop` when it lands on the step grid within 1e-9 of a step).
    ///
    /// # Errors
    /// Malformed text, empty key or values, a repeated value, a bad range.
    pub fn parse(text: &str) -> Result<Self, GridError> {
        let (key, values) =
            text.split_once('=').ok_or_else(|| GridError::MissingEquals(text.to_owned()))?;
        let key = key.trim();
        if key.is_empty() {
            return Err(GridError::Empty(text.to_owned()));
        }
        let mut out: Vec<String> = Vec::new();
        for item in values.split(',').map(str::trim).filter(|s| !s.is_empty()) {
            if item.matches(':').count() == 2 {
                out.extend(expand_range(key, item)?);
            } else {
                out.push(item.to_owned());
            }
        }
        if out.is_empty() {
            return Err(GridError::Empty(text.to_owned()));
        }
        for (i, v) in out.iter().enumerate() {
            if out[..i].contains(v) {
                return Err(GridError::DuplicateValue { key: key.to_owned(), value: v.clone() });
            }
        }
        Ok(Self { key: key.to_owned(), values: out })
    }
}

fn expand_range(key: &str, text: &str) -> Result<Vec<String>, GridError> {
    let bad = |why| GridError::BadRange { key: key.to_owned(), text: text.to_owned(), why };
    let parts: Vec<f64> = text
        .split(':')
        .map(|p| p.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| bad("start, stop and step must be numbers"))?;
    let (start, stop, step) = (parts[0], parts[1], parts[2]);
    if !(start.is_finite() && stop.is_finite() && step.is_finite()) {
        return Err(bad("start, stop and step must be finite"));
    }
    if step <= 0.0 || stop < start {
        return Err(bad("needs step > 0 and stop ≥ start"));
    }
    let n = ((stop - start) / step + 1e-9).floor();
    if n > 10_000.0 {
        return Err(bad("more than 10000 values"));
    }
    // Values as start + k·step, printed in the shortest form that round-trips.
    Ok((0..=n as u64).map(|k| format_number(start + k as f64 * step)).collect())
}

/// Shortest text of a number: integers without a fraction, others rounded to 12 significant
/// digits (so `0.1 + 2·0.1` reads `0.3`, not `0.30000000000000004`).
fn format_number(v: f64) -> String {
    let r: f64 = format!("{v:.12e}").parse().unwrap_or(v);
    if r.fract() == 0.0 && r.abs() < 1e15 { format!("{}", r as i64) } else { format!("{r}") }
}

/// A full grid: the axes in order.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Grid {
    /// Axes, outermost first.
    pub axes: Vec<Axis>,
}

/// One run of a grid: its index and the key/value pairs to apply.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GridPoint {
    /// Run index in the full grid (0-based).
    pub run: u64,
    /// `(key, value)` per axis, in axis order.
    pub settings: Vec<(String, String)>,
}

impl fmt::Display for GridPoint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let parts: Vec<String> = self.settings.iter().map(|(k, v)| format!("{k}={v}")).collect();
        write!(f, "run {} [{}]", self.run, parts.join(" "))
    }
}

impl Grid {
    /// A grid from axes.
    ///
    /// # Errors
    /// A key on two axes, or more than [`MAX_RUNS`] runs.
    pub fn new(axes: Vec<Axis>) -> Result<Self, GridError> {
        for (i, a) in axes.iter().enumerate() {
            if axes[..i].iter().any(|b| b.key == a.key) {
                return Err(GridError::DuplicateKey(a.key.clone()));
            }
        }
        let grid = Self { axes };
        grid.checked_len()?;
        Ok(grid)
    }

    fn checked_len(&self) -> Result<u64, GridError> {
        self.axes.iter().try_fold(1u64, |acc, a| {
            acc.checked_mul(a.values.len() as u64)
                .filter(|n| *n <= MAX_RUNS)
                .ok_or(GridError::TooLarge(MAX_RUNS))
        })
    }

    /// Number of runs (1 for a grid without axes: the base scenario alone).
    #[must_use]
    pub fn len(&self) -> u64 {
        self.checked_len().unwrap_or(0)
    }

    /// Whether the grid has no runs (never, once constructed; kept for clippy's sake).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The run with index `run` (`None` past the end).
    #[must_use]
    pub fn point(&self, run: u64) -> Option<GridPoint> {
        if run >= self.len() {
            return None;
        }
        let mut rest = run;
        let mut settings = vec![(String::new(), String::new()); self.axes.len()];
        for (a, axis) in self.axes.iter().enumerate().rev() {
            let n = axis.values.len() as u64;
            settings[a] = (axis.key.clone(), axis.values[(rest % n) as usize].clone());
            rest /= n;
        }
        Some(GridPoint { run, settings })
    }

    /// The runs of one shard, in index order.
    pub fn shard(&self, shard: Shard) -> impl Iterator<Item = GridPoint> + '_ {
        (u64::from(shard.index - 1)..self.len())
            .step_by(shard.count as usize)
            .filter_map(|i| self.point(i))
    }
}

/// A slice of a grid: shard `index` of `count` (1-based, as Slurm's array task ids usually are).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// K, 1 ≤ K ≤ N.
    pub index: u32,
    /// N ≥ 1.
    pub count: u32,
}

impl Shard {
    /// The whole grid.
    pub const ALL: Self = Self { index: 1, count: 1 };

    /// Parses `K/N`.
    ///
    /// # Errors
    /// Not two integers, or not 1 ≤ K ≤ N.
    pub fn parse(text: &str) -> Result<Self, GridError> {
        let bad = || GridError::BadShard(text.to_owned());
        let (k, n) = text.split_once('/').ok_or_else(bad)?;
        let index: u32 = k.trim().parse().map_err(|_| bad())?;
        let count: u32 = n.trim().parse().map_err(|_| bad())?;
        if index == 0 || count == 0 || index > count {
            return Err(bad());
        }
        Ok(Self { index, count })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn grid(axes: &[&str]) -> Grid {
        Grid::new(axes.iter().map(|a| Axis::parse(a).unwrap()).collect()).unwrap()
    }

    #[test]
    fn last_axis_varies_fastest() {
        let g = grid(&["camera=gimbaled,fixed", "tracker.fov_deg=40,60,80"]);
        assert_eq!(g.len(), 6);
        let p: Vec<String> = (0..6)
            .map(|i| {
                g.point(i)
                    .unwrap()
                    .settings
                    .iter()
                    .map(|s| s.1.clone())
                    .collect::<Vec<_>>()
                    .join("/")
            })
            .collect();
        assert_eq!(
            p,
            ["gimbaled/40", "gimbaled/60", "gimbaled/80", "fixed/40", "fixed/60", "fixed/80"]
        );
        assert!(g.point(6).is_none());
    }

    #[test]
    fn ranges_expand_inclusively_and_print_short() {
        let a = Axis::parse("tracker.buffer_m=0:2:0.5").unwrap();
        assert_eq!(a.values, ["0", "0.5", "1", "1.5", "2"]);
        let a = Axis::parse("x=0.1:0.3:0.1").unwrap();
        assert_eq!(a.values, ["0.1", "0.2", "0.3"]);
        let a = Axis::parse("x=1:10:4, 20").unwrap();
        assert_eq!(a.values, ["1", "5", "9", "20"]);
    }

    #[test]
    fn bad_specifications_are_refused_with_the_reason() {
        assert!(matches!(Axis::parse("novalue"), Err(GridError::MissingEquals(_))));
        assert!(matches!(Axis::parse("k="), Err(GridError::Empty(_))));
        assert!(matches!(Axis::parse("=1,2"), Err(GridError::Empty(_))));
        assert!(matches!(Axis::parse("k=1,1"), Err(GridError::DuplicateValue { .. })));
        assert!(matches!(Axis::parse("k=2:1:1"), Err(GridError::BadRange { .. })));
        assert!(matches!(Axis::parse("k=0:1:0"), Err(GridError::BadRange { .. })));
        assert!(matches!(Axis::parse("k=a:1:1"), Err(GridError::BadRange { .. })));
        let a = Axis::parse("k=1,2").unwrap();
        assert!(matches!(Grid::new(vec![a.clone(), a]), Err(GridError::DuplicateKey(_))));
        for s in ["0/3", "4/3", "1", "a/b", "1/0", "-1/2"] {
            assert!(Shard::parse(s).is_err(), "{s}");
        }
        assert_eq!(Shard::parse(" 2/5 ").unwrap(), Shard { index: 2, count: 5 });
        let huge: Vec<Axis> =
            (0..8).map(|i| Axis::parse(&format!("k{i}=0:9:1")).unwrap()).collect();
        assert!(matches!(Grid::new(huge), Err(GridError::TooLarge(_))));
    }

    #[test]
    fn empty_grid_is_the_base_scenario() {
        let g = Grid::default();
        assert_eq!(g.len(), 1);
        assert_eq!(g.point(0).unwrap().settings, vec![]);
    }

    proptest! {
        /// Shards partition the grid: every run in exactly one shard, in index order, and the
        /// points are the same as the unsharded grid's.
        #[test]
        fn shards_partition_the_grid(sizes in proptest::collection::vec(1usize..5, 0..4),
                                     n in 1u32..9) {
            let axes: Vec<Axis> = sizes.iter().enumerate().map(|(a, &len)| Axis {
                key: format!("k{a}"),
                values: (0..len).map(|v| v.to_string()).collect(),
            }).collect();
            let g = Grid::new(axes).unwrap();
            let mut seen = vec![0u32; g.len() as usize];
            for k in 1..=n {
                let mut last = None;
                for p in g.shard(Shard { index: k, count: n }) {
                    prop_assert_eq!(p.run % u64::from(n), u64::from(k - 1));
                    prop_assert!(last.is_none_or(|l| l < p.run));
                    last = Some(p.run);
                    let again = g.point(p.run);
                    prop_assert_eq!(Some(&p), again.as_ref());
                    seen[p.run as usize] += 1;
                }
            }
            prop_assert!(seen.iter().all(|&c| c == 1));
            // Every combination appears once.
            let mut combos: Vec<Vec<String>> = (0..g.len())
                .map(|i| g.point(i).unwrap().settings.into_iter().map(|s| s.1).collect())
                .collect();
            combos.sort();
            combos.dedup();
            prop_assert_eq!(combos.len() as u64, g.len());
        }
    }
}
