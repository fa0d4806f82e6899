//! The log's geometry is right: "in view" recomputed from the recorded `/tf` and
//! `/camera/calibration` alone (compose the transforms, project through K, inside
//! [0, width] × [0, height] with z > 0) equals
//! `uavtrack_models::tracking::camera::CameraModel::in_view` for random vehicle attitudes,
//! camera mounts, fields of view and ground points; the `/scene` colors and metadata say
//! the same.

mod record_support;

use record_support::{
    Camera, Gen, TrackingSample, messages, record, tracking_info, tracking_snapshot,
};
use serde_json::Value as Json;
use uavtrack_models::tracking::camera::{CameraModel, CameraMount, CameraPose};
use uavtrack_recorder::RecorderOptions;

fn v3(j: &Json) -> [f64; 3] {
    [j["x"].as_f64().unwrap(), j["y"].as_f64().unwrap(), j["z"].as_f64().unwrap()]
}

/// Rotates v by the unit quaternion q = (x, y, z, w).
fn rotate(q: &Json, v: [f64; 3]) -> [f64; 3] {
    let (x, y, z, w) = (
        q["x"].as_f64().unwrap(),
        q["y"].as_f64().unwrap(),
        q["z"].as_f64().unwrap(),
        q["w"].as_f64().unwrap(),
    );
    let n = (x * x + y * y + z * z + w * w).sqrt();
    assert!((n - 1.0).abs() < 1e-12, "unit quaternion, |q| = {n}");
    let u = [x, y, z];
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    };
    let t = cross(u, v).map(|c| 2.0 * c);
    let ut = cross(u, t);
    [v[0] + w * t[0] + ut[0], v[1] + w * t[1] + ut[1], v[2] + w * t[2] + ut[2]]
}

fn rotate_inverse(q: &Json, v: [f64; 3]) -> [f64; 3] {
    let mut c = q.clone();
    for k in ["x", "y", "z"] {
        c[k] = Json::from(-q[k].as_f64().unwrap());
    }
    rotate(&c, v)
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// "In view" from the log alone.
fn in_view_from_log(tf: &Json, cal: &Json, p_world: [f64; 3]) -> bool {
    let transforms = tf["transforms"].as_array().unwrap();
    let find = |parent: &str, child: &str| {
        transforms
            .iter()
            .find(|t| t["parent_frame_id"] == parent && t["child_frame_id"] == child)
            .unwrap_or_else(|| panic!("{parent}->{child} in /tf"))
    };
    let wv = find("world", "vehicle");
    let vc = find("vehicle", "camera");
    assert_eq!(cal["frame_id"], "camera");
    let p_vehicle = rotate_inverse(&wv["rotation"], sub(p_world, v3(&wv["translation"])));
    let p_cam = rotate_inverse(&vc["rotation"], sub(p_vehicle, v3(&vc["translation"])));
    let k: Vec<f64> = cal["K"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    let (w, h) = (cal["width"].as_f64().unwrap(), cal["height"].as_f64().unwrap());
    if p_cam[2] <= 0.0 {
        return false;
    }
    let u = (k[0] * p_cam[0] + k[1] * p_cam[1] + k[2] * p_cam[2]) / p_cam[2];
    let v = (k[3] * p_cam[0] + k[4] * p_cam[1] + k[5] * p_cam[2]) / p_cam[2];
    (0.0..=w).contains(&u) && (0.0..=h).contains(&v)
}

#[test]
fn in_view_from_tf_and_k_equals_the_models_in_view() {
    let mut g = Gen(20260515);
    let (mut inside, mut outside, mut checked_scene) = (0usize, 0usize, 0usize);
    for case in 0..60 {
        let fixed = case % 2 == 1;
        let camera = Camera {
            fixed,
            tilt_pitch_rad: if fixed { g.uniform(-0.8, 0.8) } else { 0.0 },
            tilt_roll_rad: if fixed { g.uniform(-0.8, 0.8) } else { 0.0 },
            fov_x_rad: g.uniform(0.3, 2.2),
            fov_y_rad: g.uniform(0.3, 2.2),
        };
        let model = CameraModel {
            mount: if fixed {
                CameraMount::Fixed {
                    tilt_pitch_rad: camera.tilt_pitch_rad,
                    tilt_roll_rad: camera.tilt_roll_rad,
                }
            } else {
                CameraMount::Gimbaled
            },
            fov_x_rad: camera.fov_x_rad,
            fov_y_rad: camera.fov_y_rad,
        };
        let samples: Vec<TrackingSample> = (0..6)
            .map(|k| {
                let pos = [g.uniform(-50.0, 50.0), g.uniform(-50.0, 50.0), g.uniform(3.0, 80.0)];
                let spread = 1.5 * pos[2];
                TrackingSample {
                    time_s: 0.01 * k as f64,
                    pos_m: pos,
                    roll_rad: g.uniform(-0.7, 0.7),
                    pitch_rad: g.uniform(-0.7, 0.7),
                    targets: (0..16)
                        .map(|i| {
                            (
                                pos[0] + g.uniform(-spread, spread),
                                pos[1] + g.uniform(-spread, spread),
                                i % 5 != 4,
                                i % 7 == 3,
                            )
                        })
                        .collect(),
                }
            })
            .collect();
        let snaps: Vec<_> = samples.iter().map(tracking_snapshot).collect();
        let options = RecorderOptions::full_rate();
        let log = messages(&record(&tracking_info(&camera), &snaps, options));
        let cal = log.iter().find(|m| m.0 == "/camera/calibration").unwrap().2.clone();
        for s in &samples {
            let t_ns = (s.time_s * 1e9).round() as u64;
            let at = |topic: &str| {
                &log.iter()
                    .find(|m| m.0 == topic && m.1 == t_ns)
                    .unwrap_or_else(|| panic!("{topic}"))
                    .2
            };
            let (tf, scene) = (at("/tf"), at("/scene"));
            let pose = CameraPose { pos_m: s.pos_m, roll_rad: s.roll_rad, pitch_rad: s.pitch_rad };
            for (i, &(x, y, valid, rejected)) in s.targets.iter().enumerate() {
                let p = [x, y, 0.0];
                let expected = model.in_view(&pose, p);
                assert_eq!(
                    in_view_from_log(tf, &cal, p),
                    expected,
                    "case {case} t {} slot {i}",
                    s.time_s
                );
                if expected {
                    inside += 1;
                } else {
                    outside += 1;
                }
                let id = format!("target/{}", 100 + i);
                let entity =
                    scene["entities"].as_array().unwrap().iter().find(|e| e["id"] == id.as_str());
                assert_eq!(entity.is_some(), valid, "only valid targets are drawn");
                if let Some(e) = entity {
                    let meta = |k: &str| {
                        e["metadata"].as_array().unwrap().iter().find(|kv| kv["key"] == k).unwrap()
                            ["value"]
                            .clone()
                    };
                    assert_eq!(meta("in_view"), expected.to_string());
                    assert_eq!(meta("rejected"), rejected.to_string());
                    let g = e["spheres"][0]["color"]["g"].as_f64().unwrap();
                    let r = e["spheres"][0]["color"]["r"].as_f64().unwrap();
                    let color = match (rejected, expected) {
                        (true, _) => "rejected",
                        (false, true) => "in",
                        (false, false) => "out",
                    };
                    let seen = match (r, g) {
                        (r, g) if r > 0.95 && g > 0.5 => "rejected",
                        (_, g) if g > 0.7 => "in",
                        _ => "out",
                    };
                    assert_eq!(seen, color);
                    checked_scene += 1;
                }
            }
        }
    }
    assert!(inside > 200 && outside > 200, "both outcomes exercised: {inside} in, {outside} out");
    assert!(checked_scene > 1000);
}

#[test]
fn footprint_corners_project_to_the_image_corners() {
    let mut g = Gen(7);
    for case in 0..40 {
        let fixed = case % 2 == 0;
        let camera = Camera {
            fixed,
            tilt_pitch_rad: if fixed { g.uniform(-0.3, 0.3) } else { 0.0 },
            tilt_roll_rad: if fixed { g.uniform(-0.3, 0.3) } else { 0.0 },
            fov_x_rad: g.uniform(0.3, 1.5),
            fov_y_rad: g.uniform(0.3, 1.5),
        };
        let s = TrackingSample {
            time_s: 0.0,
            pos_m: [g.uniform(-10.0, 10.0), g.uniform(-10.0, 10.0), g.uniform(5.0, 50.0)],
            roll_rad: g.uniform(-0.3, 0.3),
            pitch_rad: g.uniform(-0.3, 0.3),
            targets: vec![(0.0, 0.0, true, false)],
        };
        let log = messages(&record(
            &tracking_info(&camera),
            &[tracking_snapshot(&s)],
            RecorderOptions::default(),
        ));
        let at = |topic: &str| &log.iter().find(|m| m.0 == topic).unwrap().2;
        let (tf, cal, scene) = (at("/tf"), at("/camera/calibration"), at("/scene"));
        let fp =
            scene["entities"].as_array().unwrap().iter().find(|e| e["id"] == "footprint").unwrap();
        let pts = fp["lines"][0]["points"].as_array().unwrap();
        assert_eq!(pts.len(), 4);
        assert_eq!(fp["lines"][0]["type"], 1, "line loop");
        let (w, h) = (cal["width"].as_f64().unwrap(), cal["height"].as_f64().unwrap());
        let k: Vec<f64> =
            cal["K"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
        let transforms = tf["transforms"].as_array().unwrap();
        for (p, corner) in pts.iter().zip([[0.0, 0.0], [w, 0.0], [w, h], [0.0, h]]) {
            let p = v3(p);
            assert!(p[2].abs() < 1e-12);
            let pv = rotate_inverse(
                &transforms[0]["rotation"],
                sub(p, v3(&transforms[0]["translation"])),
            );
            let pc = rotate_inverse(&transforms[1]["rotation"], pv);
            let u = k[0] * pc[0] / pc[2] + k[2];
            let v = k[4] * pc[1] / pc[2] + k[5];
            assert!(
                (u - corner[0]).abs() < 1e-6 && (v - corner[1]).abs() < 1e-6,
                "case {case}: ({u}, {v}) vs {corner:?}"
            );
        }
    }
}
