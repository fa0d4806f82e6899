//! `fmu-reference homography`: the homography estimate and every decomposition of
//! `uavtrack_models::servo::homography`, for comparison with OpenCV
//! (`tests/fmu/test_homography_opencv.py`).
//!
//! ```text
//! fmu-reference homography [--input cases.json] [--output out.json]
//! ```
//!
//! Input (stdin by default): a JSON array of cases, each
//! `{"K": [[fx, s, cx], [0, fy, cy], [0, 0, 1]], "from": [[u, v], …], "to": [[u, v], …],
//! "prior_normal": [nx, ny, nz]}` (`prior_normal` optional, default (0, 0, 1): an
//! approximate normal of the plane in the `to` frame, used for a pure rotation and for
//! the selection). Both views are interpreted with the same K.
//!
//! Output (stdout by default): a JSON array, one object per case, either
//! `{"status": "ok", "G", "H_raw", "H", "alpha", "decompositions", "selected"}` or
//! `{"status": "<HomographyStatus as Debug>"}`:
//! - `G`: the normalized-DLT estimate with `to ∝ G from` (unit Frobenius norm, arbitrary
//!   sign), [`dlt_homography`];
//! - `H_raw`: K⁻¹ G K as is; `H`: the same scaled to middle singular value 1 and signed
//!   for positive depths ([`euclidean_homography`]); `alpha`: the depth ratios Z_i/Z*_i;
//! - `decompositions`: every solution of [`decompose`] as
//!   `{"R", "x_h", "n", "pure_rotation"}` with H = R + x_h nᵀ, m̄_to = R m̄_from + x_f,
//!   x_h = x_f / d, n the unit normal in the `from` frame;
//! - `selected`: the index of the solution [`select`] picks without a previous solution
//!   (positive depth, then normal closest to `prior_normal`), or null.
//!
//! Matrices are row-major nested arrays.

use std::io::Read as _;

use nalgebra::{Matrix3, Vector3};
use serde_json::{Value, json};
use uavtrack_models::servo::camera::Intrinsics;
use uavtrack_models::servo::homography::{
    Decomposition, HomographyTolerances, decompose, dlt_homography, euclidean_homography, select,
};

/// Usage line of the subcommand.
pub const USAGE: &str = "usage: fmu-reference homography [--input cases.json] [--output out.json]";

/// Runs the subcommand with the arguments after `homography`.
pub fn run(args: &[String]) -> Result<(), String> {
    let (mut input, mut output) = (None, None);
    let mut it = args.iter();
    while let Some(flag) = it.next() {
        let value = it.next().ok_or_else(|| format!("{flag} needs a value\n{USAGE}"));
        match flag.as_str() {
            "--input" => input = Some(value?.clone()),
            "--output" => output = Some(value?.clone()),
            other => return Err(format!("unknown option `{other}`\n{USAGE}")),
        }
    }
    let text = match &input {
        Some(path) => std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?,
        None => {
            let mut s = String::new();
            std::io::stdin().read_to_string(&mut s).map_err(|e| format!("stdin: {e}"))?;
            s
        }
    };
    let cases: Value = serde_json::from_str(&text).map_err(|e| format!("input JSON: {e}"))?;
    let cases = cases.as_array().ok_or("input JSON: expected an array of cases")?;
    let results = cases
        .iter()
        .enumerate()
        .map(|(i, c)| solve(c).map_err(|e| format!("case {i}: {e}")))
        .collect::<Result<Vec<_>, _>>()?;
    let out = serde_json::to_string(&Value::Array(results)).map_err(|e| e.to_string())?;
    match output {
        Some(path) => std::fs::write(&path, out).map_err(|e| format!("{path}: {e}")),
        None => {
            println!("{out}");
            Ok(())
        }
    }
}

fn numbers(v: &Value, what: &str) -> Result<Vec<f64>, String> {
    v.as_array()
        .ok_or_else(|| format!("`{what}`: expected an array"))?
        .iter()
        .map(|x| x.as_f64().ok_or_else(|| format!("`{what}`: expected numbers")))
        .collect()
}

fn points(case: &Value, key: &str) -> Result<Vec<[f64; 2]>, String> {
    case.get(key)
        .ok_or_else(|| format!("missing `{key}`"))?
        .as_array()
        .ok_or_else(|| format!("`{key}`: expected an array of [u, v]"))?
        .iter()
        .map(|p| match numbers(p, key)?.as_slice() {
            [u, v] => Ok([*u, *v]),
            _ => Err(format!("`{key}`: each point is [u, v]")),
        })
        .collect()
}

/// K as [`Intrinsics`]; refuses a K that is not upper triangular with a unit last row.
fn intrinsics(case: &Value) -> Result<Intrinsics, String> {
    let rows = case.get("K").and_then(Value::as_array).ok_or("missing `K` (3 × 3 rows)")?;
    let k: Vec<Vec<f64>> = rows.iter().map(|r| numbers(r, "K")).collect::<Result<_, _>>()?;
    if k.len() != 3 || k.iter().any(|r| r.len() != 3) {
        return Err("`K` must be 3 × 3".into());
    }
    if k[1][0] != 0.0 || k[2] != [0.0, 0.0, 1.0] {
        return Err("`K` must be [[fx, s, cx], [0, fy, cy], [0, 0, 1]]".into());
    }
    let a = Intrinsics {
        fx_px: k[0][0],
        skew_px: k[0][1],
        cx_px: k[0][2],
        fy_px: k[1][1],
        cy_px: k[1][2],
    };
    a.validate().map_err(|e| format!("`K`: {e}"))?;
    Ok(a)
}

fn mat(m: &Matrix3<f64>) -> Value {
    json!([
        [m[(0, 0)], m[(0, 1)], m[(0, 2)]],
        [m[(1, 0)], m[(1, 1)], m[(1, 2)]],
        [m[(2, 0)], m[(2, 1)], m[(2, 2)]]
    ])
}

fn vec3(v: &Vector3<f64>) -> Value {
    json!([v.x, v.y, v.z])
}

fn solve(case: &Value) -> Result<Value, String> {
    let k = intrinsics(case)?;
    let (from, to) = (points(case, "from")?, points(case, "to")?);
    let prior = match case.get("prior_normal") {
        None | Some(Value::Null) => Vector3::z(),
        Some(v) => match numbers(v, "prior_normal")?.as_slice() {
            [x, y, z] => Vector3::new(*x, *y, *z),
            _ => return Err("`prior_normal` is [nx, ny, nz]".into()),
        },
    };
    let tol = HomographyTolerances::default();
    let status = |s| Ok(json!({ "status": format!("{s:?}") }));
    let g = match dlt_homography(&from, &to, &tol) {
        Ok(g) => g,
        Err(s) => return status(s),
    };
    let eh = match euclidean_homography(&from, &to, &k, &tol) {
        Ok(eh) => eh,
        Err(s) => return status(s),
    };
    let sols: Vec<Decomposition> = decompose(&eh.h, &prior, &tol);
    let selected =
        select(&sols, &eh.m_from, &prior, None).and_then(|s| sols.iter().position(|c| *c == s));
    let decompositions: Vec<Value> = sols
        .iter()
        .map(|s| {
            json!({
                "R": mat(&s.rotation),
                "x_h": vec3(&s.x_h),
                "n": vec3(&s.normal),
                "pure_rotation": s.pure_rotation,
            })
        })
        .collect();
    Ok(json!({
        "status": "ok",
        "G": mat(&g),
        "H_raw": mat(&(k.inverse() * g * k.matrix())),
        "H": mat(&eh.h),
        "alpha": eh.alpha,
        "decompositions": decompositions,
        "selected": selected,
    }))
}
