//! Common ROS 2 types reshaped into the JSON of the analyzer's inputs (the Foxglove and
//! `uavtrack.*` field names), so that the same deserialization serves every encoding.
//!
//! | ROS 2 type | becomes |
//! |---|---|
//! | `geometry_msgs/PoseStamped` | `PoseInFrame` (header.frame_id, pose) |
//! | `geometry_msgs/PoseWithCovarianceStamped`, `nav_msgs/Odometry` | `PoseInFrame` (pose.pose; covariance and twist dropped) |
//! | `px4_msgs/VehicleOdometry` | `PoseInFrame` in frame `ned` (position, q = w,x,y,z) |
//! | `tf2_msgs/TFMessage` | `FrameTransforms` (parent = header.frame_id) |
//! | `sensor_msgs/CameraInfo` | `CameraCalibration` (k, d, r, p as K, D, R, P) |
//! | `geometry_msgs/PoseArray` | `uavtrack.Targets`: target id = index, kind `other`, valid when the position is finite |
//!
//! Any other type is passed on as decoded: a custom message whose fields carry the
//! analyzer's names (e.g. `rejected_ids`, `saturated` of `uavtrack.TrackerStatus`) decodes as
//! that input. Stamps become `{sec, nsec}` (a negative or absent part: 0); the analyzer itself times every message by its
//! MCAP log time, as for the other encodings.

use serde_json::{Value, json};

/// The short name `pkg/Type` of `pkg/msg/Type` (or the name unchanged).
#[must_use]
pub fn short_name(schema_name: &str) -> String {
    let parts: Vec<&str> = schema_name.split('/').collect();
    match parts.as_slice() {
        [p, "msg", t] => format!("{p}/{t}"),
        _ => schema_name.to_string(),
    }
}

/// The ROS 2 types of vehicle poses this module maps (short names).
pub const POSE_TYPES: &[&str] = &[
    "geometry_msgs/PoseStamped",
    "geometry_msgs/PoseWithCovarianceStamped",
    "nav_msgs/Odometry",
    "px4_msgs/VehicleOdometry",
];
/// Transform types.
pub const TF_TYPES: &[&str] = &["tf2_msgs/TFMessage"];
/// Calibration types.
pub const CALIBRATION_TYPES: &[&str] = &["sensor_msgs/CameraInfo"];
/// Ground-truth types.
pub const TRUTH_TYPES: &[&str] = &["geometry_msgs/PoseArray"];

fn get<'v>(v: &'v Value, path: &[&str]) -> &'v Value {
    path.iter().fold(v, |v, k| v.get(k).unwrap_or(&Value::Null))
}

/// Moves the value at `path` out of `v` (`null` when absent).
fn take(v: &mut Value, path: &[&str]) -> Value {
    let mut cur = v;
    for k in path {
        match cur.get_mut(k) {
            Some(next) => cur = next,
            None => return Value::Null,
        }
    }
    cur.take()
}

/// `header.stamp` as `{sec, nsec}`; absent or negative parts are 0 (the analyzer times
/// messages by their log time, so a stamp never makes a message unreadable).
fn header_stamp(v: &mut Value) -> Value {
    let s = take(v, &["header", "stamp"]);
    let sec = get(&s, &["sec"]).as_i64().unwrap_or(0).clamp(0, i64::from(u32::MAX));
    let nsec = get(&s, &["nanosec"]).as_u64().unwrap_or(0).min(u64::from(u32::MAX));
    json!({ "sec": sec, "nsec": nsec })
}

/// `header.frame_id`, `""` when absent.
fn header_frame(v: &mut Value) -> Value {
    match take(v, &["header", "frame_id"]) {
        Value::Null => Value::String(String::new()),
        f => f,
    }
}

fn pose_in_frame(mut v: Value, pose: &[&str]) -> Value {
    json!({
        "timestamp": header_stamp(&mut v),
        "frame_id": header_frame(&mut v),
        "pose": take(&mut v, pose),
    })
}

/// `v` (a decoded message of type `schema_name`) in the shape the analyzer reads.
#[must_use]
pub fn to_analyzer_json(schema_name: &str, mut v: Value) -> Value {
    match short_name(schema_name).as_str() {
        "geometry_msgs/PoseStamped" => pose_in_frame(v, &["pose"]),
        "geometry_msgs/PoseWithCovarianceStamped" | "nav_msgs/Odometry" => {
            pose_in_frame(v, &["pose", "pose"])
        }
        "px4_msgs/VehicleOdometry" => px4_odometry(&v),
        "tf2_msgs/TFMessage" => {
            let transforms: Vec<Value> = match take(&mut v, &["transforms"]) {
                Value::Array(a) => a
                    .into_iter()
                    .map(|mut t| {
                        json!({
                            "timestamp": header_stamp(&mut t),
                            "parent_frame_id": header_frame(&mut t),
                            "child_frame_id": take(&mut t, &["child_frame_id"]),
                            "translation": take(&mut t, &["transform", "translation"]),
                            "rotation": take(&mut t, &["transform", "rotation"]),
                        })
                    })
                    .collect(),
                _ => Vec::new(),
            };
            json!({ "transforms": transforms })
        }
        "sensor_msgs/CameraInfo" => {
            // ROS 2 spells the matrices in lower case, ROS 1 in upper case.
            let mut m = |lower: &str, upper: &str| {
                let x = take(&mut v, &[lower]);
                if x.is_null() { take(&mut v, &[upper]) } else { x }
            };
            let (d, k, r, p) = (m("d", "D"), m("k", "K"), m("r", "R"), m("p", "P"));
            json!({
                "timestamp": header_stamp(&mut v),
                "frame_id": header_frame(&mut v),
                "width": take(&mut v, &["width"]),
                "height": take(&mut v, &["height"]),
                "distortion_model": take(&mut v, &["distortion_model"]),
                "D": d, "K": k, "R": r, "P": p,
            })
        }
        "geometry_msgs/PoseArray" => {
            let targets: Vec<Value> = get(&v, &["poses"])
                .as_array()
                .map(|a| {
                    a.iter()
                        .enumerate()
                        .map(|(i, p)| {
                            let c = |k: &str| get(p, &["position", k]).as_f64();
                            let (x, y, z) = (c("x"), c("y"), c("z"));
                            let valid = x.is_some() && y.is_some() && z.is_some();
                            json!({
                                "id": i, "kind": "other", "valid": valid,
                                "x_m": x.unwrap_or(0.0), "y_m": y.unwrap_or(0.0), "z_m": z.unwrap_or(0.0),
                            })
                        })
                        .collect()
                })
                .unwrap_or_default();
            json!({ "targets": targets })
        }
        _ => v,
    }
}

/// `px4_msgs/VehicleOdometry`: `position` (NED, m) and `q` (w, x, y, z; FRD body to NED),
/// `timestamp` in µs; older definitions with `x`, `y`, `z` fields are read too.
fn px4_odometry(v: &Value) -> Value {
    let arr = |k: &str, i: usize| get(v, &[k]).get(i).cloned().unwrap_or(Value::Null);
    let (px, py, pz) = if get(v, &["position"]).is_array() {
        (arr("position", 0), arr("position", 1), arr("position", 2))
    } else {
        (get(v, &["x"]).clone(), get(v, &["y"]).clone(), get(v, &["z"]).clone())
    };
    let us = get(v, &["timestamp"]).as_u64().unwrap_or(0);
    json!({
        "timestamp": { "sec": us / 1_000_000, "nsec": (us % 1_000_000) * 1000 },
        "frame_id": "ned",
        "pose": {
            "position": { "x": px, "y": py, "z": pz },
            "orientation": { "w": arr("q", 0), "x": arr("q", 1), "y": arr("q", 2), "z": arr("q", 3) },
        },
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::format::{CameraCalibration, FrameTransforms, PoseInFrame};

    #[test]
    fn common_types_become_the_analyzer_inputs() {
        let p = json!({"header": {"stamp": {"sec": -3, "nanosec": 5}},
            "pose": {"position": {"x": 1.0, "y": 2.0, "z": 3.0},
                     "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}}});
        let f: PoseInFrame =
            serde_json::from_value(to_analyzer_json("geometry_msgs/msg/PoseStamped", p)).unwrap();
        assert_eq!((f.frame_id.as_str(), f.timestamp.sec), ("", 0), "a negative stamp is 0");
        let p = json!({"header": {"stamp": {"sec": 3, "nanosec": 5}, "frame_id": "map"},
            "pose": {"position": {"x": 1.0, "y": 2.0, "z": 3.0},
                     "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}}});
        let f: PoseInFrame =
            serde_json::from_value(to_analyzer_json("geometry_msgs/msg/PoseStamped", p)).unwrap();
        assert_eq!((f.frame_id.as_str(), f.pose.position.z, f.timestamp.nsec), ("map", 3.0, 5));
        let o = json!({"timestamp": 1_500_000u64, "position": [1.0, 2.0, -3.0], "q": [1.0, 0.0, 0.0, 0.0]});
        let f: PoseInFrame =
            serde_json::from_value(to_analyzer_json("px4_msgs/msg/VehicleOdometry", o)).unwrap();
        assert_eq!(
            (f.frame_id.as_str(), f.pose.position.z, f.pose.orientation.w),
            ("ned", -3.0, 1.0)
        );
        assert_eq!((f.timestamp.sec, f.timestamp.nsec), (1, 500_000_000));
        let tf = json!({"transforms": [{"header": {"stamp": {"sec": 0, "nanosec": 0}, "frame_id": "vehicle"},
            "child_frame_id": "camera", "transform": {"translation": {"x": 0.0, "y": 0.0, "z": -0.1},
            "rotation": {"x": 1.0, "y": 0.0, "z": 0.0, "w": 0.0}}}]});
        let t: FrameTransforms =
            serde_json::from_value(to_analyzer_json("tf2_msgs/msg/TFMessage", tf)).unwrap();
        assert_eq!(t.transforms[0].parent_frame_id, "vehicle");
        let ci = json!({"header": {"stamp": {"sec": 0, "nanosec": 0}, "frame_id": "camera"},
            "width": 640, "height": 480, "distortion_model": "plumb_bob", "d": [0.1, 0.0, 0.0, 0.0, 0.0],
            "k": [500.0, 0.0, 320.0, 0.0, 500.0, 240.0, 0.0, 0.0, 1.0], "r": [], "p": []});
        let c: CameraCalibration =
            serde_json::from_value(to_analyzer_json("sensor_msgs/msg/CameraInfo", ci)).unwrap();
        assert_eq!((c.width, c.K[2], c.D[0]), (640, 320.0, 0.1));
        let pa = json!({"header": {}, "poses": [{"position": {"x": 1.0, "y": 2.0, "z": 0.0}},
            {"position": {"x": null, "y": 2.0, "z": 0.0}}]});
        let t = to_analyzer_json("geometry_msgs/msg/PoseArray", pa);
        assert_eq!(t["targets"][1]["id"], 1);
        assert_eq!(t["targets"][1]["valid"], false);
        assert_eq!(t["targets"][0]["x_m"], 1.0);
    }
}
