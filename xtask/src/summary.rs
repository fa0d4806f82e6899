//! The demo's closing summary: the headline numbers of the `uavtrack analyze --json`
//! reports in plain words — what each one means and whether it is good.
//!
//! The thresholds are the project's acceptance levels (README, `docs/trade-studies.md`):
//! all targets in view at once ≥ 95 % of the time is good for a gimbaled camera, ≥ 85 % for
//! a body-fixed one (its footprint swings with every attitude change of the vehicle).

use std::fmt::Write as _;

use serde_json::Value;

/// The reports as a list (`analyze --json` prints one object for one log, else an array).
fn reports(v: &Value) -> Vec<&Value> {
    match v {
        Value::Array(a) => a.iter().collect(),
        other => vec![other],
    }
}

fn num(v: &Value, path: &[&str]) -> Option<f64> {
    path.iter().try_fold(v, |v, k| v.get(k)).and_then(Value::as_f64)
}

fn name(r: &Value) -> String {
    let file = r.get("file").and_then(Value::as_str).unwrap_or("?");
    std::path::Path::new(file)
        .file_stem()
        .map_or_else(|| file.to_owned(), |s| s.to_string_lossy().into_owned())
}

fn pct(x: f64) -> String {
    format!("{:.1} %", 100.0 * x)
}

/// Plain-words summary of the `what` ("tracking" or "servo") reports.
#[must_use]
pub fn explain(what: &str, json: &Value) -> String {
    let mut s = String::new();
    for r in reports(json) {
        if what == "tracking" {
            tracking(&mut s, r);
        } else {
            servo(&mut s, r);
        }
    }
    s
}

fn tracking(s: &mut String, r: &Value) {
    let n = name(r);
    let Some(t) = r.get("tracking").filter(|t| !t.is_null()) else {
        let _ = writeln!(s, "\n{n}: no tracking score (see the messages above).");
        return;
    };
    let fixed = n.contains("fixed");
    let good = if fixed { 0.85 } else { 0.95 };
    let _ = writeln!(s, "\n{n} ({} camera):", if fixed { "body-fixed" } else { "gimbaled" });
    if let Some(a) = num(t, &["all_in_view_fraction"]) {
        let verdict = if a >= good {
            format!("good (the project's bar for this camera is {})", pct(good))
        } else {
            format!("below the project's bar of {} for this camera", pct(good))
        };
        let _ = writeln!(
            s,
            "  - every tracked target was inside the image at the same time {} of the scored time \
             (from t = 10 s): {verdict}.",
            pct(a)
        );
    }
    if let (Some(mean), Some(min)) = (num(t, &["mean_retention"]), num(t, &["min_retention"])) {
        let count = t.get("targets").and_then(Value::as_array).map_or(0, Vec::len);
        let _ = writeln!(
            s,
            "  - each of the {count} targets was in view {} of its time on average, the worst one {} \
             (retention, recomputed from ground truth, not from the tracker's own flags).",
            pct(mean),
            pct(min)
        );
    }
    if let (Some(alt), Some(geo), Some(ratio)) = (
        num(t, &["altitude_m", "mean"]),
        num(t, &["geometric_min_altitude_m", "mean"]),
        num(t, &["altitude_ratio_of_means"]),
    ) {
        let _ = writeln!(
            s,
            "  - it flew at {alt:.1} m on average; {geo:.1} m is the lowest altitude at which a camera \
             straight above the targets would just contain them right now. The ratio {ratio:.2} is \
             above 1 by design: the tracker keeps a buffer around where each target may be 5 s \
             ahead. {}",
            if ratio <= 2.5 {
                "Close to 1 means low and sharp; this is efficient."
            } else {
                "Well above 2 means it flies much higher than the targets need."
            }
        );
    }
    if let Some(c) = t.get("controller").filter(|c| !c.is_null()) {
        let steps = num(c, &["steps"]).unwrap_or(0.0);
        let fallbacks = num(c, &["fallbacks"]).unwrap_or(0.0);
        let _ = writeln!(
            s,
            "  - the constrained MPC planned {steps:.0} times with {fallbacks:.0} fallbacks{}.",
            if fallbacks == 0.0 {
                " (every plan was solved within the attitude, thrust and rate limits)"
            } else {
                " (a fallback flies a safe plan when the QP is not solved)"
            }
        );
    }
}

fn servo(s: &mut String, r: &Value) {
    let n = name(r);
    let Some(v) = r.get("servo").filter(|v| !v.is_null()) else {
        let _ = writeln!(s, "\n{n}: no servo score (see the messages above).");
        return;
    };
    let _ = writeln!(s, "\n{n}:");
    for (key, label) in [("translation", "translation"), ("rotation", "rotation")] {
        let rate = num(v, &[key, "rate_per_s"]);
        let gain = num(v, &[key, "gain_per_s"]);
        let (i, f) = (num(v, &[key, "initial_norm"]), num(v, &[key, "final_norm"]));
        if let (Some(rate), Some(gain)) = (rate, gain) {
            let left = match (i, f) {
                (Some(i), Some(f)) if i > 0.0 && f / i < 1e-3 => {
                    format!(", down to {:.1e} of its start", f / i)
                }
                (Some(i), Some(f)) if i > 0.0 => format!(", down to {} of its start", pct(f / i)),
                _ => String::new(),
            };
            let settle = num(v, &[key, "settling_time_5pct_s"])
                .map_or_else(String::new, |t| format!("; within 5 % after {t:.1} s"));
            let _ = writeln!(
                s,
                "  - the {label} error decayed exponentially at {rate:.2} /s against the gain \
                 {gain:.2} /s (ratio {:.2}){left}{settle}.",
                rate / gain
            );
        }
    }
    let applied = v.get("pixel_criterion_applied").and_then(Value::as_bool).unwrap_or(false);
    if let Some(px) = num(v, &["pixel_rms_final_px"]) {
        if applied {
            let _ = writeln!(
                s,
                "  - the image features end {px:.2} px (RMS) from the taught image: the same camera \
                 taught and flies, so this should be near 0 (≤ 2 px counts as converged)."
            );
        } else {
            let _ = writeln!(
                s,
                "  - the image features end {px:.1} px (RMS) from the taught image, and that is \
                 expected: the live camera is not the camera that taught the images (different \
                 focal lengths and principal point), and the servo knows both only to 20 % and \
                 10 px. The camera-independent law drives errors normalized by each camera's own \
                 intrinsics to zero, so the live camera converges to a pose from which it sees the \
                 target at other pixels than the teaching camera did. Pixel distance is therefore \
                 not the criterion here; the decays above are. With calibration errors the rates \
                 differ from the gains (docs/servo-calibration.md)."
            );
        }
    }
    if let (Some(d), Some(a)) =
        (num(v, &["final_position_error_m"]), num(v, &["final_rotation_error_rad"]))
    {
        let _ = writeln!(
            s,
            "  - the camera stopped {:.1} mm and {:.2}° from the taught pose (measured from the \
             logged poses){}.",
            1000.0 * d,
            a.to_degrees(),
            if applied {
                ""
            } else {
                ": the residual an uncalibrated camera-independent servo leaves"
            }
        );
    }
    let converged = v.get("converged").and_then(Value::as_bool).unwrap_or(false);
    let _ = writeln!(
        s,
        "  - verdict: {}",
        if converged {
            "converged (both errors ≤ 5 % of their start at the end)."
        } else {
            "NOT converged (an error stayed above 5 % of its start)."
        }
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn servo_pixel_error_is_explained_when_the_cameras_differ() {
        let r = serde_json::json!({"file": "/x/servo-uncalibrated.mcap", "servo": {
            "translation": {"rate_per_s": 0.7, "gain_per_s": 1.0, "initial_norm": 1.0,
                            "final_norm": 0.01, "settling_time_5pct_s": 4.0},
            "rotation": {"rate_per_s": 0.7, "gain_per_s": 1.0},
            "pixel_rms_final_px": 40.0, "pixel_criterion_applied": false,
            "final_position_error_m": 0.05, "final_rotation_error_rad": 0.01,
            "converged": true}});
        let s = explain("servo", &r);
        assert!(s.contains("servo-uncalibrated:"), "{s}");
        assert!(s.contains("ratio 0.70"), "{s}");
        assert!(s.contains("1.0 % of its start"), "{s}");
        assert!(s.contains("40.0 px (RMS) from the taught image, and that is expected"), "{s}");
        assert!(s.contains("verdict: converged"), "{s}");
    }

    #[test]
    fn tracking_verdict_uses_the_camera_bar() {
        let one = |n: &str, a: f64| {
            serde_json::json!({"file": n, "tracking": {"all_in_view_fraction": a,
                "mean_retention": 0.99, "min_retention": 0.97, "targets": [{}, {}],
                "altitude_m": {"mean": 40.0}, "geometric_min_altitude_m": {"mean": 25.0},
                "altitude_ratio_of_means": 1.6,
                "controller": {"steps": 550, "fallbacks": 0}}})
        };
        let s = explain(
            "tracking",
            &serde_json::json!([
                one("a/tracking-fixed.mcap", 0.9),
                one("a/tracking-gimbaled.mcap", 0.9)
            ]),
        );
        let fixed = s.find("tracking-fixed").unwrap();
        let gimbaled = s.find("tracking-gimbaled").unwrap();
        assert!(
            s[fixed..gimbaled].contains("90.0 % of the scored time (from t = 10 s): good"),
            "{s}"
        );
        assert!(s[gimbaled..].contains("below the project's bar of 95.0 %"), "{s}");
        assert!(s.contains("each of the 2 targets"), "{s}");
        assert!(s.contains("550 times with 0 fallbacks"), "{s}");
    }
}
