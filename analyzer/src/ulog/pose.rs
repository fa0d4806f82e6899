//! The vehicle pose of a PX4 flight: positions of `vehicle_local_position` (x, y, z: NED, m,
//! from the local origin) paired with the attitude of `vehicle_attitude` (`q`: w, x, y, z,
//! body FRD → NED), both of one instance (`multi_id`, default 0), timed by their `timestamp`
//! (µs).
//!
//! **Pairing** (the one rule of both `analyze flight.ulg` and `convert`): one pose per
//! position sample, at its time t; the attitude is interpolated to t by slerp between the
//! attitude samples just before (≤ t) and just after (> t), or taken as is when one is at t.
//! Positions before the first or after the last attitude sample get no pose (dropped). A
//! sample whose timestamp is below the previous one of its topic is dropped (each topic is
//! taken in time order). Streaming: positions wait for the attitude after them, at most
//! [`PairingQueue::MAX_WAITING`]; beyond that the oldest is dropped.

use std::collections::VecDeque;
use std::sync::Arc;

use super::format::{FlatField, Prim};
use super::{Event, Subscription};
use crate::analyze::geometry::{PoseSample, Quat};

/// Topic of the positions.
pub const POSITION_TOPIC: &str = "vehicle_local_position";
/// Topic of the attitudes.
pub const ATTITUDE_TOPIC: &str = "vehicle_attitude";

fn field(sub: &Subscription, name: &str) -> Option<(usize, Prim)> {
    sub.layout.flat().into_iter().find(|f: &FlatField| f.name == name).map(|f| (f.offset, f.prim))
}

fn read(data: &[u8], f: (usize, Prim)) -> f64 {
    data.get(f.0..).and_then(|b| f.1.f64(b)).unwrap_or(f64::NAN)
}

/// Why samples were dropped, counted.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub struct Dropped {
    /// Positions before the first attitude sample.
    pub before_attitude: u64,
    /// Positions after the last attitude sample (or with none at all).
    pub after_attitude: u64,
    /// Samples whose timestamp went back.
    pub out_of_order: u64,
    /// Positions dropped because too many waited.
    pub overflow: u64,
    /// Samples with a non-finite value.
    pub non_finite: u64,
}

/// Pairs the position and attitude samples of one instance into poses, in position order.
#[derive(Debug)]
pub struct PairingQueue {
    instance: u8,
    pos_fields: Option<(u16, [(usize, Prim); 3])>,
    att_fields: Option<(u16, [(usize, Prim); 4])>,
    waiting: VecDeque<(u64, [f64; 3])>,
    attitudes: VecDeque<(u64, Quat)>,
    last_pos_t: Option<u64>,
    /// Position samples of the instance read.
    pub positions: u64,
    /// Attitude samples of the instance read.
    pub attitude_samples: u64,
    /// Samples dropped.
    pub dropped: Dropped,
    /// A problem with the topics' formats (a missing field), first seen.
    pub problem: Option<String>,
}

impl PairingQueue {
    /// Positions waiting for their attitude, at most.
    pub const MAX_WAITING: usize = 4096;

    /// Pairs instance `instance` of both topics.
    #[must_use]
    pub fn new(instance: u8) -> Self {
        Self {
            instance,
            pos_fields: None,
            att_fields: None,
            waiting: VecDeque::new(),
            attitudes: VecDeque::new(),
            last_pos_t: None,
            positions: 0,
            attitude_samples: 0,
            dropped: Dropped::default(),
            problem: None,
        }
    }

    fn subscribe(&mut self, sub: &Arc<Subscription>) {
        if sub.multi_id != self.instance {
            return;
        }
        let missing = |what: &str| {
            format!("ULog topic {} (instance {}) has no field `{what}`", sub.name, sub.multi_id)
        };
        if sub.name == POSITION_TOPIC {
            match (field(sub, "x"), field(sub, "y"), field(sub, "z"), sub.timestamp_offset) {
                (Some(x), Some(y), Some(z), Some(_)) => {
                    self.pos_fields = Some((sub.msg_id, [x, y, z]))
                }
                _ => {
                    self.problem.get_or_insert_with(|| missing("x, y, z or timestamp"));
                }
            }
        } else if sub.name == ATTITUDE_TOPIC {
            let q: Vec<_> = (0..4).filter_map(|i| field(sub, &format!("q[{i}]"))).collect();
            match (q.as_slice(), sub.timestamp_offset) {
                (&[w, x, y, z], Some(_)) => self.att_fields = Some((sub.msg_id, [w, x, y, z])),
                _ => {
                    self.problem.get_or_insert_with(|| missing("q[0..4] or timestamp"));
                }
            }
        }
    }

    /// One event of the reader; poses that became complete are appended to `out` as
    /// (time µs, pose in NED/FRD).
    pub fn accept(&mut self, e: &Event<'_>, out: &mut Vec<(u64, PoseSample)>) {
        match e {
            Event::Subscribed(sub) => self.subscribe(sub),
            Event::Unsubscribed(id) => {
                if self.pos_fields.is_some_and(|p| p.0 == *id) {
                    self.pos_fields = None;
                }
                if self.att_fields.is_some_and(|p| p.0 == *id) {
                    self.att_fields = None;
                }
            }
            Event::Data { sub, timestamp_us: Some(t), data } => {
                if let Some((id, f)) = self.pos_fields
                    && id == sub.msg_id
                {
                    self.positions += 1;
                    let p = f.map(|f| read(data, f));
                    if self.last_pos_t.is_some_and(|l| *t < l) {
                        self.dropped.out_of_order += 1;
                    } else if p.iter().any(|v| !v.is_finite()) {
                        self.dropped.non_finite += 1;
                    } else {
                        self.last_pos_t = Some(*t);
                        self.waiting.push_back((*t, p));
                        if self.waiting.len() > Self::MAX_WAITING {
                            self.waiting.pop_front();
                            self.dropped.overflow += 1;
                        }
                    }
                } else if let Some((id, f)) = self.att_fields
                    && id == sub.msg_id
                {
                    self.attitude_samples += 1;
                    let [w, x, y, z] = f.map(|f| read(data, f));
                    if self.attitudes.back().is_some_and(|b| *t < b.0) {
                        self.dropped.out_of_order += 1;
                    } else if [w, x, y, z].iter().any(|v| !v.is_finite()) {
                        self.dropped.non_finite += 1;
                    } else {
                        self.attitudes.push_back((*t, Quat { w, x, y, z }.normalized()));
                    }
                }
                self.resolve(out);
            }
            _ => {}
        }
    }

    fn resolve(&mut self, out: &mut Vec<(u64, PoseSample)>) {
        while let Some(&(t, p)) = self.waiting.front() {
            let Some(last) = self.attitudes.back() else { break };
            if last.0 < t {
                break;
            }
            self.waiting.pop_front();
            let i = self.attitudes.partition_point(|a| a.0 <= t);
            if i == 0 {
                self.dropped.before_attitude += 1;
                continue;
            }
            let a = self.attitudes[i - 1];
            let q = if a.0 == t {
                a.1
            } else {
                let b = self.attitudes[i];
                a.1.slerp(&b.1, (t - a.0) as f64 / (b.0 - a.0) as f64)
            };
            out.push((t, PoseSample { p, q }));
        }
        // Keep the last attitude at or before the oldest position still to come.
        let lo = self.waiting.front().map(|w| w.0).or(self.last_pos_t);
        if let Some(lo) = lo {
            while self.attitudes.len() >= 2 && self.attitudes[1].0 <= lo {
                self.attitudes.pop_front();
            }
        }
    }

    /// The end of the file: the positions still waiting have no attitude after them.
    pub fn finish(&mut self) {
        self.dropped.after_attitude += self.waiting.len() as u64;
        self.waiting.clear();
    }
}
