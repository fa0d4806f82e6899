//! `servo-loop`: the visual servo closed loop `uavtrack_models::servo::sim::run`, the
//! reference for the loop of the `camera` and `servo` FMUs wired by fmpy
//! (`tests/fmu/test_servo_loop.py`).
//!
//! `--set` keys, prefixed by the FMU instance they configure in the fmpy loop:
//! `live.<p>` and `teach.<p>` for the camera parameters `fx_px fy_px skew_px cx_px cy_px`
//! (of the live camera A / teaching camera A_d), `live.initial_{rot,offset}_{x,y,z}_*`,
//! `live.teach_*` / `teach.teach_*` (the teach script; both instances must agree),
//! `servo.<p>` for `k_v k_w z1_star_hat_m a_hat_* a_d_hat_*`. `--step` is the control
//! period, `--stop` the duration. Output per tick: `e_v_norm`, `e_wn_norm_rad`,
//! `v_c_norm`, `w_c_norm`, `rot_err_rad`, `pos_err_m`, `ok`.

use uavtrack_models::servo::camera::Intrinsics;
use uavtrack_models::servo::control::ServoStatus;
use uavtrack_models::servo::sim::{ClosedLoopSettings, Scene, run as sim_run};

use crate::Case;
use crate::io::{Cell, OutputTable, parse_f64};

fn intrinsics_field<'a>(k: &'a mut Intrinsics, name: &str) -> Option<&'a mut f64> {
    Some(match name {
        "fx_px" => &mut k.fx_px,
        "fy_px" => &mut k.fy_px,
        "skew_px" => &mut k.skew_px,
        "cx_px" => &mut k.cx_px,
        "cy_px" => &mut k.cy_px,
        _ => return None,
    })
}

fn axis(c: &str) -> Option<usize> {
    ["x", "y", "z"].iter().position(|a| *a == c)
}

/// The settings field named by a `--set` key.
fn field<'a>(s: &'a mut ClosedLoopSettings, key: &str) -> Option<&'a mut f64> {
    let (who, name) = key.split_once('.')?;
    if let Some(rest) = name.strip_prefix("teach_") {
        if who == "servo" {
            return None;
        }
        let t = &mut s.teach;
        return Some(match rest {
            "duration_s" => &mut t.duration_s,
            "frame_dt_s" => &mut t.frame_dt_s,
            _ => {
                // e.g. start_rot_x_rad, wiggle_offset_y_m
                let parts: Vec<&str> = rest.split('_').collect();
                let [kind, what, a, _unit] = parts.as_slice() else { return None };
                let i = axis(a)?;
                match (*kind, *what) {
                    ("start", "rot") => &mut t.start_rot_rad[i],
                    ("start", "offset") => &mut t.start_offset_m[i],
                    ("wiggle", "rot") => &mut t.wiggle_rot_rad[i],
                    ("wiggle", "offset") => &mut t.wiggle_offset_m[i],
                    _ => return None,
                }
            }
        });
    }
    match who {
        "live" => {
            if let Some(rest) = name.strip_prefix("initial_") {
                let parts: Vec<&str> = rest.split('_').collect();
                let [what, a, _unit] = parts.as_slice() else { return None };
                let i = axis(a)?;
                return match *what {
                    "rot" => Some(&mut s.initial_rot_rad[i]),
                    "offset" => Some(&mut s.initial_offset_m[i]),
                    _ => None,
                };
            }
            intrinsics_field(&mut s.live_camera.intrinsics, name)
        }
        "teach" => intrinsics_field(&mut s.teach_camera.intrinsics, name),
        "servo" => match name {
            "k_v" => Some(&mut s.servo.k_v_per_s),
            "k_w" => Some(&mut s.servo.k_w_per_s),
            "z1_star_hat_m" => Some(&mut s.servo.z1_star_hat_m),
            n => {
                if let Some(p) = n.strip_prefix("a_d_hat_") {
                    intrinsics_field(&mut s.servo.a_d_hat, p)
                } else if let Some(p) = n.strip_prefix("a_hat_") {
                    intrinsics_field(&mut s.servo.a_hat, p)
                } else {
                    None
                }
            }
        },
        _ => None,
    }
}

/// Runs the loop; the CSV text.
pub fn run(case: &Case) -> Result<String, String> {
    let g = &case.grid;
    let (dt, stop) = match g.as_slice() {
        [_, second, .., last] => (*second, *last),
        _ => return Err("servo-loop needs at least two communication points".into()),
    };
    let mut s = ClosedLoopSettings { dt_s: dt, duration_s: stop, ..ClosedLoopSettings::default() };
    for (k, v) in &case.sets {
        let x = parse_f64(k, v)?;
        *field(&mut s, k).ok_or_else(|| format!("servo-loop: unknown --set key `{k}`"))? = x;
    }
    let r = sim_run(&s, &Scene::default()).map_err(|e| e.to_string())?;
    let names: Vec<String> =
        ["e_v_norm", "e_wn_norm_rad", "v_c_norm", "w_c_norm", "rot_err_rad", "pos_err_m", "ok"]
            .iter()
            .map(|s| (*s).to_string())
            .collect();
    let mut out = OutputTable::new(&names);
    for x in &r.records {
        out.row(
            x.t_s,
            &[
                Cell::F(x.e_v_norm),
                Cell::F(x.e_wn_norm),
                Cell::F(x.v_c_norm_mps),
                Cell::F(x.w_c_norm_radps),
                Cell::F(x.rot_err_rad),
                Cell::F(x.pos_err_m),
                Cell::B(x.status == ServoStatus::Ok),
            ],
        );
    }
    Ok(out.into_text())
}
