//! Automatic topic choices for ROS 2 bags: when a mapped topic is left at its default and the
//! file has no such channel, but exactly one channel of a ROS 2 type that carries that
//! quantity ([`super::convert`]), that channel is used and the report's warnings say so.
//! A topic given on the command line (anything but the default) is never replaced; with two
//! or more candidates nothing is chosen and the warning lists them.

use std::path::Path;

use super::convert::{self, CALIBRATION_TYPES, POSE_TYPES, TF_TYPES, TRUTH_TYPES};
use crate::analyze::AnalyzeOptions;
use crate::mapping::Mapping;
use crate::read::{ChannelInfo, LogFile};

/// `m` with the automatic choices among `channels`, and one note per choice (or per
/// ambiguity).
#[must_use]
pub fn choose_topics(channels: &[ChannelInfo], m: &Mapping) -> (Mapping, Vec<String>) {
    let default = Mapping::default();
    let mut out = m.clone();
    let mut notes = Vec::new();
    let has = |t: &str| channels.iter().any(|c| c.topic == t);
    let mut pick = |what: &str,
                    option: &str,
                    current: &str,
                    default: &str,
                    types: &[&str],
                    taken: &[String]| {
        if current != default || has(current) {
            return None;
        }
        let found: Vec<&ChannelInfo> = channels
            .iter()
            .filter(|c| {
                c.message_encoding == "cdr"
                    && types.contains(&convert::short_name(&c.schema_name).as_str())
                    && !taken.contains(&c.topic)
            })
            .collect();
        match found.as_slice() {
            [] => None,
            [c] => {
                notes.push(format!(
                    "{what}: {current} is not in the file; using {} ({}), the one channel of such a type (choose another with {option})",
                    c.topic, c.schema_name
                ));
                Some(c.topic.clone())
            }
            many => {
                let names: Vec<String> =
                    many.iter().map(|c| format!("{} ({})", c.topic, c.schema_name)).collect();
                notes.push(format!(
                    "{what}: {current} is not in the file and several channels could be it: {}; choose one with {option}",
                    names.join(", ")
                ));
                None
            }
        }
    };
    let taken = vec![m.tf_static_topic.clone()];
    if let Some(t) =
        pick("pose", "--pose-topic", &m.pose_topic, &default.pose_topic, POSE_TYPES, &taken)
    {
        out.pose_topic = t;
    }
    if let Some(t) =
        pick("transforms", "--tf-topic", &m.tf_topic, &default.tf_topic, TF_TYPES, &taken)
    {
        out.tf_topic = t;
    }
    if let Some(t) = pick(
        "calibration",
        "--calibration-topic",
        &m.calibration_topic,
        &default.calibration_topic,
        CALIBRATION_TYPES,
        &taken,
    ) {
        out.calibration_topic = t;
    }
    if m.targets_csv.is_none()
        && let Some(t) = pick(
            "truth",
            "--truth-topic",
            &m.truth_topic,
            &default.truth_topic,
            TRUTH_TYPES,
            &taken,
        )
    {
        out.truth_topic = t;
    }
    (out, notes)
}

/// The options with the automatic choices for the file at `path` (`None`: nothing chosen),
/// and the notes. Reads the summary only; a file without one (or that is not MCAP) gets no
/// choice (the analysis then reports what it cannot open).
#[must_use]
pub fn resolve(path: &Path, opts: &AnalyzeOptions) -> (Option<AnalyzeOptions>, Vec<String>) {
    let Some(channels) = LogFile::open(path).ok().and_then(|l| l.summary_channels()) else {
        return (None, Vec::new());
    };
    let channels: Vec<ChannelInfo> = channels.into_values().collect();
    let (m, notes) = choose_topics(&channels, &opts.mapping);
    if m == opts.mapping {
        return (None, notes);
    }
    (Some(AnalyzeOptions { mapping: m, ..opts.clone() }), notes)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ch(topic: &str, schema: &str) -> ChannelInfo {
        ChannelInfo {
            id: 0,
            topic: topic.into(),
            message_encoding: "cdr".into(),
            schema_name: schema.into(),
            schema_encoding: "ros2msg".into(),
            schema_data: std::sync::Arc::from(&[][..]),
            metadata: std::collections::BTreeMap::new(),
        }
    }

    #[test]
    fn one_candidate_is_chosen_two_are_named_an_option_is_kept() {
        let chans = [
            ch("/mavros/pose", "geometry_msgs/msg/PoseStamped"),
            ch("/cam/info", "sensor_msgs/msg/CameraInfo"),
            ch("/cam2/info", "sensor_msgs/msg/CameraInfo"),
            ch("/tf_static", "tf2_msgs/msg/TFMessage"),
            ch("/truth", "geometry_msgs/msg/PoseArray"),
        ];
        let (m, notes) = choose_topics(&chans, &Mapping::default());
        assert_eq!(m.pose_topic, "/mavros/pose");
        assert_eq!(m.truth_topic, "/truth");
        assert_eq!(m.calibration_topic, Mapping::default().calibration_topic);
        assert_eq!(m.tf_topic, "/tf", "/tf_static is read as static transforms already");
        assert_eq!(notes.len(), 3, "{notes:?}");
        assert!(notes.iter().any(|n| n.contains("/cam/info") && n.contains("/cam2/info")));
        let given = Mapping { pose_topic: "/other".into(), ..Mapping::default() };
        assert_eq!(choose_topics(&chans, &given).0.pose_topic, "/other");
    }
}
