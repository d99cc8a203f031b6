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
//!
//! The answer is the serde type [`EquilibriaReport`] (with [`DirectCounts`],
//! [`EquilibriumReport`], [`ContinuumReport`]); `equilibria --bifurcations` is
//! [`BifurcationsReport`]. The raw results ([`DirectSolution`], [`super::Bifurcations`]) are
//! serialisable too, exactly (enclosures as exact strings), for other tools.

use super::{
    ContinuumFamily, DirectError, DirectOptions, DirectProblem, DirectSolution, Equilibrium,
};
use crate::exact::{decimal_of_enclosure as decimal, format_significant_fast, RationalInterval};
use crate::gyrostat::stability::VerdictKind;
use crate::gyrostat::Number;
use crate::gyrostat::{Conventions, FrameOptions};
use serde::{Deserialize, Serialize};
use serde_json::{json, Value};

/// The stability verdict of an equilibrium and its reason.
pub fn verdict(e: &Equilibrium) -> (&'static str, String) {
    (e.stability.kind.as_str(), e.stability.reason.clone())
}

/// The certified counts of an `equilibria` answer (`"counts"`): every member `null` for a
/// continuum (no count is given), else the number of equilibria and of each verdict.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct DirectCounts {
    /// The number of equilibria.
    pub equilibria: Option<usize>,
    /// Lyapunov-stable ones (`C` positive definite).
    pub lyapunov: Option<usize>,
    /// Gyroscopically stable ones.
    pub gyroscopic: Option<usize>,
    /// Unstable ones.
    pub unstable: Option<usize>,
    /// Ones whose verdict is undecided.
    pub undecided: Option<usize>,
}

impl From<&DirectSolution> for DirectCounts {
    fn from(s: &DirectSolution) -> Self {
        if s.continuum.is_some() {
            return DirectCounts {
                equilibria: None,
                lyapunov: None,
                gyroscopic: None,
                unstable: None,
                undecided: None,
            };
        }
        let mut c = [0usize; 4];
        for e in &s.equilibria {
            match e.stability.kind {
                VerdictKind::Lyapunov => c[0] += 1,
                VerdictKind::Gyroscopic => c[1] += 1,
                VerdictKind::Unstable => c[2] += 1,
                VerdictKind::Undecided => c[3] += 1,
            }
        }
        DirectCounts {
            equilibria: Some(s.equilibria.len()),
            lyapunov: Some(c[0]),
            gyroscopic: Some(c[1]),
            unstable: Some(c[2]),
            undecided: Some(c[3]),
        }
    }
}

/// The counts object (all null for a continuum): the serialisation of [`DirectCounts`].
pub fn counts_json(s: &DirectSolution) -> Value {
    serde_json::to_value(DirectCounts::from(s)).expect("counts serialise")
}

fn strings(v: &[RationalInterval], digits: usize) -> Vec<String> {
    v.iter().map(|c| decimal(c, digits)).collect()
}

/// The `"stability"` member of one equilibrium: the verdict and its reason.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct VerdictReport {
    /// `lyapunov`, `gyroscopic`, `unstable` or `undecided`.
    pub verdict: VerdictKind,
    /// Why, in one sentence.
    pub reason: String,
}

/// One equilibrium of an `equilibria` answer, every number a certified decimal string
/// ([`decimal`]).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct EquilibriumReport {
    /// Along-track axis, body frame.
    pub alpha: Vec<String>,
    /// Orbit normal, body frame.
    pub beta: Vec<String>,
    /// Radial axis, body frame.
    pub gamma: Vec<String>,
    /// The attitude quaternion of the body relative to the report's frame, in the report's
    /// order (default: VNC, scalar first).
    pub quaternion: Vec<String>,
    /// [`Equilibrium::residual`] to 3 significant digits.
    pub residual: String,
    /// The verdict.
    pub stability: VerdictReport,
    /// The DCM relative to the report's frame (`--frame` given): rows are body axes in frame
    /// coordinates.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dcm: Option<[[String; 3]; 3]>,
    /// Euler angles in degrees (`--euler`), `null` for an undecided angle.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub euler_deg: Option<[Option<String>; 3]>,
}

impl EquilibriumReport {
    /// The equilibrium `e` to `digits` significant digits, its quaternion in the paper's frame
    /// (VNC), scalar first.
    pub fn new(e: &Equilibrium, digits: usize) -> Self {
        EquilibriumReport {
            alpha: strings(&e.alpha, digits),
            beta: strings(&e.beta, digits),
            gamma: strings(&e.gamma, digits),
            quaternion: strings(&e.quaternion, digits),
            residual: format_significant_fast(&e.residual, 3),
            stability: VerdictReport {
                verdict: e.stability.kind,
                reason: e.stability.reason.clone(),
            },
            dcm: None,
            euler_deg: None,
        }
    }
}

/// One family of a continuum (`"continua"`): `{"dimension": 1, "symmetry_axis": "e3",
/// "axis_in_orbit_frame": [..]}`, `{"dimension": 1, "beta": [..]}` or `{"dimension": 3}`
/// ([`ContinuumFamily`]).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct ContinuumReport {
    /// 1 for a circle, 3 for every orientation.
    pub dimension: u8,
    /// `"e1"`, `"e2"` or `"e3"`: the symmetry axis of an axisymmetric body.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub symmetry_axis: Option<String>,
    /// That axis in orbital coordinates `(alpha_s, beta_s, gamma_s)`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub axis_in_orbit_frame: Option<Vec<String>>,
    /// The orbit normal in body coordinates (spherical body, `k != 0`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub beta: Option<Vec<String>>,
}

impl ContinuumReport {
    /// The family `f` to `digits` significant digits.
    pub fn new(f: &ContinuumFamily, digits: usize) -> Self {
        let empty = ContinuumReport {
            dimension: 1,
            symmetry_axis: None,
            axis_in_orbit_frame: None,
            beta: None,
        };
        match f {
            ContinuumFamily::AxisCircle {
                axis,
                axis_in_orbit_frame,
            } => ContinuumReport {
                symmetry_axis: Some(format!("e{}", axis + 1)),
                axis_in_orbit_frame: Some(strings(axis_in_orbit_frame, digits)),
                ..empty
            },
            ContinuumFamily::NormalCircle { beta } => ContinuumReport {
                beta: Some(strings(beta, digits)),
                ..empty
            },
            ContinuumFamily::Everything => ContinuumReport {
                dimension: 3,
                ..empty
            },
        }
    }
}

/// The answer of `equilibria --format json` (and of one `equilibria --batch` line), the
/// contract of the module documentation: serialised, it is that JSON exactly (write only:
/// [`Conventions`] holds fixed texts).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EquilibriaReport {
    /// The batch line's id (batch mode only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub id: Option<Value>,
    /// Always `true` (failures are `{"ok": false, "error": ..}` objects).
    pub ok: bool,
    /// The certified counts.
    pub counts: DirectCounts,
    /// `true` if the equilibria are not isolated.
    pub continuum: bool,
    /// Every equilibrium (empty for a continuum).
    pub equilibria: Vec<EquilibriumReport>,
    /// Why the equilibria form a continuum (continuum only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub continuum_reason: Option<String>,
    /// The families of the continuum (continuum only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub continua: Option<Vec<ContinuumReport>>,
    /// The conventions of the attitude numbers.
    pub conventions: Conventions,
    /// What was sorted or rotated (a batch line with `"inertia"`: the answers are in the
    /// user's body axes); absent otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
}

impl EquilibriaReport {
    /// The answer for `s` to `digits` significant digits with the attitudes relative to
    /// `options` ([`super::direct_attitudes`]); with the default options the
    /// quaternion is the paper's (VNC, scalar first) and no DCM or Euler angles are given.
    pub fn new(s: &DirectSolution, digits: usize, options: &FrameOptions) -> Self {
        let mut equilibria: Vec<EquilibriumReport> = s
            .equilibria
            .iter()
            .map(|e| EquilibriumReport::new(e, digits))
            .collect();
        if *options != FrameOptions::default() {
            let attitudes = super::direct_attitudes(s, options, digits);
            for (e, a) in equilibria.iter_mut().zip(attitudes) {
                e.quaternion = a.quaternion.to_vec();
                e.dcm = a.dcm;
                e.euler_deg = a.euler_deg;
            }
        }
        EquilibriaReport {
            id: None,
            ok: true,
            counts: DirectCounts::from(s),
            continuum: s.continuum.is_some(),
            equilibria,
            continuum_reason: s.continuum.clone(),
            continua: s.continuum.is_some().then(|| {
                s.continua
                    .iter()
                    .map(|f| ContinuumReport::new(f, digits))
                    .collect()
            }),
            conventions: Conventions::new(options),
            note: None,
        }
    }
}

/// The JSON answer for one solved case, every number a certified decimal string, in the
/// default conventions: the serialisation of [`EquilibriaReport::new`].
pub fn solution_json(s: &DirectSolution, digits: usize) -> Value {
    serde_json::to_value(EquilibriaReport::new(s, digits, &FrameOptions::default()))
        .expect("the report serialises")
}

/// The families of a continuum (`"continua"`, present only with `"continuum": true`): each
/// `{"dimension": 1, "symmetry_axis": "e3", "axis_in_orbit_frame": [alpha_s, beta_s, gamma_s]}`
/// (axisymmetric body, `k` on the axis), `{"dimension": 1, "beta": [..]}` (spherical body,
/// `beta = +-k/|k|`) or `{"dimension": 3}` (spherical body, `k = 0`): the serialisation of
/// [`ContinuumReport`]s.
pub fn continua_json(s: &DirectSolution, digits: usize) -> Value {
    let list: Vec<ContinuumReport> = s
        .continua
        .iter()
        .map(|f| ContinuumReport::new(f, digits))
        .collect();
    serde_json::to_value(list).expect("families serialise")
}

/// One interval of a ray `k = kappa u` in `equilibria --bifurcations --format json`.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct RayIntervalReport {
    /// Lower end (`"0"` for the first interval), certified decimal.
    pub kappa_lo: String,
    /// Upper end (`kappa_max` for the last interval).
    pub kappa_hi: String,
    /// The exact number of equilibria on the open interval.
    pub equilibria: usize,
    /// Lyapunov-stable ones, `null` if undecided.
    pub lyapunov: Option<usize>,
}

/// The answer of `equilibria --bifurcations --format json`:
/// `{"ok": true, "direction": [..], "bifurcations": [..], "intervals": [..]}`.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct BifurcationsReport {
    /// Always `true`.
    pub ok: bool,
    /// The direction `u` of the ray, in the body axes the user gave.
    pub direction: Vec<String>,
    /// The bifurcation values of `kappa`, increasing, certified decimals.
    pub bifurcations: Vec<String>,
    /// The intervals between them with their counts.
    pub intervals: Vec<RayIntervalReport>,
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
