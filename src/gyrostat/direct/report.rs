//! The JSON form of the direct problem's answers (`resultant-cli equilibria --format json`,
//! its batch lines, and the Python package's `gyrostat.equilibria`): one home for the contract
//!
//! ```text
//! {"ok": true, "counts": {"equilibria", "lyapunov", "gyroscopic", "unstable", "undecided"},
//!  "continuum": false, "equilibria": [{"alpha", "beta", "gamma", "quaternion", "residual",
//!  "stability": {"verdict", "reason"}}, ...]}
//! ```
//!
//! and of its failures (`{"ok": false, "error": {"kind": "input" | "undecided", ..}}`).

use super::{DirectError, DirectOptions, DirectProblem, DirectSolution, Equilibrium};
use crate::exact::{certified_significant, format_significant, RationalInterval};
use crate::gyrostat::Number;
use serde_json::{json, Value};

/// A certified decimal string of an enclosure; an enclosure of a value too close to 0 to show
/// `digits` digits prints as `0` with its bound: `"0 (|x| <= 1.2e-40)"`.
pub fn decimal(v: &RationalInterval, digits: usize) -> String {
    if v.lo == v.hi {
        return format_significant(&v.lo, digits);
    }
    if let Some(s) = certified_significant(&v.lo, &v.hi, digits) {
        return s;
    }
    if v.contains_zero() {
        let m = if -v.lo.clone() > v.hi {
            -v.lo.clone()
        } else {
            v.hi.clone()
        };
        return format!("0 (|x| <= {})", format_significant(&m, 2));
    }
    // not certified to `digits` digits: as many as are
    for d in (1..digits).rev() {
        if let Some(s) = certified_significant(&v.lo, &v.hi, d) {
            return s;
        }
    }
    format!(
        "[{}, {}]",
        format_significant(&v.lo, 3),
        format_significant(&v.hi, 3)
    )
}

/// The stability verdict of an equilibrium and its reason.
pub fn verdict(e: &Equilibrium) -> (&'static str, String) {
    (e.stability.kind.as_str(), e.stability.reason.clone())
}

/// The counts object (all null for a continuum).
pub fn counts_json(s: &DirectSolution) -> Value {
    if s.continuum.is_some() {
        return json!({"equilibria": null, "lyapunov": null, "gyroscopic": null, "unstable": null, "undecided": null});
    }
    let mut c = [0usize; 4];
    for e in &s.equilibria {
        match verdict(e).0 {
            "lyapunov" => c[0] += 1,
            "gyroscopic" => c[1] += 1,
            "unstable" => c[2] += 1,
            _ => c[3] += 1,
        }
    }
    json!({"equilibria": s.equilibria.len(), "lyapunov": c[0], "gyroscopic": c[1], "unstable": c[2], "undecided": c[3]})
}

fn vec_json(v: &[RationalInterval], digits: usize) -> Value {
    Value::Array(
        v.iter()
            .map(|c| Value::String(decimal(c, digits)))
            .collect(),
    )
}

/// The JSON answer for one solved case, every number a certified decimal string.
pub fn solution_json(s: &DirectSolution, digits: usize) -> Value {
    let eqs: Vec<Value> = s
        .equilibria
        .iter()
        .map(|e| {
            let (v, r) = verdict(e);
            json!({
                "alpha": vec_json(&e.alpha, digits),
                "beta": vec_json(&e.beta, digits),
                "gamma": vec_json(&e.gamma, digits),
                "quaternion": vec_json(&e.quaternion, digits),
                "residual": format_significant(&e.residual, 3),
                "stability": {"verdict": v, "reason": r},
            })
        })
        .collect();
    let mut out = json!({
        "ok": true,
        "counts": counts_json(s),
        "continuum": s.continuum.is_some(),
        "equilibria": eqs,
    });
    if let Some(reason) = &s.continuum {
        out["continuum_reason"] = Value::String(reason.clone());
        out["continua"] = continua_json(s, digits);
    }
    out["conventions"] = serde_json::to_value(crate::gyrostat::frames::Conventions::default())
        .expect("conventions serialise");
    out
}

/// The families of a continuum (`"continua"`, present only with `"continuum": true`): each
/// `{"dimension": 1, "symmetry_axis": "e3", "axis_in_orbit_frame": [alpha_s, beta_s, gamma_s]}`
/// (axisymmetric body, `k` on the axis), `{"dimension": 1, "beta": [..]}` (spherical body,
/// `beta = +-k/|k|`) or `{"dimension": 3}` (spherical body, `k = 0`).
pub fn continua_json(s: &DirectSolution, digits: usize) -> Value {
    use super::ContinuumFamily as F;
    Value::Array(
        s.continua
            .iter()
            .map(|f| match f {
                F::AxisCircle {
                    axis,
                    axis_in_orbit_frame,
                } => json!({"dimension": 1, "symmetry_axis": format!("e{}", axis + 1),
                            "axis_in_orbit_frame": vec_json(axis_in_orbit_frame, digits)}),
                F::NormalCircle { beta } => json!({"dimension": 1, "beta": vec_json(beta, digits)}),
                F::Everything => json!({"dimension": 3}),
            })
            .collect(),
    )
}

/// Solves one case given as user numbers, or the failure object (`"kind": "input"` naming the
/// field, or `"undecided"` with the reason).
pub fn solve_case(
    j: [Number; 3],
    k: [Number; 3],
    options: &DirectOptions,
) -> Result<DirectSolution, Value> {
    let p = DirectProblem::new(j, k).map_err(
        |e| json!({"ok": false, "error": {"kind": "input", "field": e.field, "message": e.reason}}),
    )?;
    p.solve(options).map_err(|e| match e {
        DirectError::Undecided { reason } => {
            json!({"ok": false, "error": {"kind": "undecided", "message": reason}})
        }
    })
}

/// `resultant-cli equilibria --format json` for one case: [`solution_json`] or the failure
/// object of [`solve_case`].
pub fn equilibria_json(j: [Number; 3], k: [Number; 3], digits: usize) -> Value {
    match solve_case(j, k, &DirectOptions::for_digits(digits)) {
        Ok(s) => solution_json(&s, digits),
        Err(v) => v,
    }
}
