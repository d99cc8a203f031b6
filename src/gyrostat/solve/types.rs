//! The result types of the certified pipeline: branches, pointings, orientations, the options,
//! the classification of the roots of `R`, and the counts.

use super::super::frame::IVec3;
use crate::exact::{Rational, RationalInterval};

/// Which branch of the paper's system (3) an orientation belongs to, and (for group 5) which
/// algorithm produced it.
///
/// System (3) splits the solutions of equations (1) by `alpha3 = 0` or `gamma1 = 0`
/// (`docs/theory.md`, "Special branches"): every orientation with `alpha3 = 0` or
/// `gamma1 = 0` is axis-aligned in one of four ways (groups 1-4), all others form group 5,
/// the generic branch of the resultant. An orientation in two groups (`alpha = +-e2`,
/// `gamma = +-e3`, or `alpha = +-e1`, `gamma = +-e3`) carries the lower number. Membership is
/// always decided exactly (on the exact solution in `Q(sqrt d)`, or by a gcd with the
/// polynomial whose root the orientation is), never on a float.
///
/// Serde: the names of [`Branch::as_str`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Branch {
    /// Group 5, found by the resultant pipeline (`alpha3 != 0`, `gamma1 != 0`).
    Generic,
    /// Group 5 (in no special group), found only by the circle method: the resultant branch
    /// did not apply (`a_alpha = 0`, `a_gamma = 0`, `R = 0`) or could not represent the root.
    Circle,
    /// Group 1: `alpha = +-e2` (needs `+-a2 = a_alpha`), `gamma = (gamma1, 0, gamma3)`.
    Group1,
    /// Group 2: `alpha = +-e1` (needs `+-a1 = a_alpha`), `gamma = (0, gamma2, gamma3)`.
    Group2,
    /// Group 3: `gamma = +-e3` (needs `+-a3 = a_gamma`), `alpha = (alpha1, alpha2, 0)`.
    Group3,
    /// Group 4: `gamma = +-e2` (needs `+-a2 = a_gamma`), `alpha = (alpha1, 0, alpha3)` with
    /// `alpha3 != 0`.
    Group4,
}

impl Branch {
    /// `"generic"`, `"circle"`, `"group1"`, `"group2"`, `"group3"` or `"group4"` (the names of
    /// the `solve` JSON output).
    ///
    /// ```
    /// use resultant_toolkit::gyrostat::Branch;
    /// assert_eq!(Branch::Group3.as_str(), "group3");
    /// ```
    pub fn as_str(self) -> &'static str {
        match self {
            Branch::Generic => "generic",
            Branch::Circle => "circle",
            Branch::Group1 => "group1",
            Branch::Group2 => "group2",
            Branch::Group3 => "group3",
            Branch::Group4 => "group4",
        }
    }

    /// The special group (1-4) of a frame from the exact zero pattern of its components:
    /// `alpha_zero[i]` iff `alpha_{i+1} = 0`, `gamma_zero[i]` iff `gamma_{i+1} = 0`
    /// (for a unit frame). `None` for group 5.
    ///
    /// ```
    /// use resultant_toolkit::gyrostat::Branch;
    /// // alpha = e2, gamma = e3: in groups 1 and 3, labelled by the lower one
    /// assert_eq!(Branch::special_group([true, false, true], [true, true, false]), Some(Branch::Group1));
    /// // alpha = e3, gamma = e1: group 5 (the generic branch, x = y = 0)
    /// assert_eq!(Branch::special_group([true, true, false], [false, true, true]), None);
    /// ```
    pub fn special_group(alpha_zero: [bool; 3], gamma_zero: [bool; 3]) -> Option<Branch> {
        if alpha_zero[0] && alpha_zero[2] {
            Some(Branch::Group1)
        } else if alpha_zero[1] && alpha_zero[2] {
            Some(Branch::Group2)
        } else if gamma_zero[0] && gamma_zero[1] {
            Some(Branch::Group3)
        } else if gamma_zero[0] && gamma_zero[2] && !alpha_zero[2] {
            Some(Branch::Group4)
        } else {
            None
        }
    }

    /// `true` for groups 1-4.
    pub fn is_special(self) -> bool {
        matches!(
            self,
            Branch::Group1 | Branch::Group2 | Branch::Group3 | Branch::Group4
        )
    }

    /// A one-line description (the text output of `solve`).
    pub fn describe(self) -> &'static str {
        match self {
            Branch::Generic => "generic branch, resultant pipeline",
            Branch::Circle => "generic branch, found by the circle method",
            Branch::Group1 => "group 1 of system (3): alpha = +-e2",
            Branch::Group2 => "group 2 of system (3): alpha = +-e1",
            Branch::Group3 => "group 3 of system (3): gamma = +-e3",
            Branch::Group4 => "group 4 of system (3): gamma = +-e2, alpha3 != 0",
        }
    }
}

/// Which pointing an orientation realises: `a` along `b`, along the mirror
/// `b' = (a_alpha, -a_beta, a_gamma)`, or both (when `a_beta = 0`). Serde: the names of
/// [`Realises::as_str`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Realises {
    /// `a.beta = a_beta`.
    B,
    /// `a.beta = -a_beta`.
    Mirror,
    /// `a_beta = 0`: `b` is its own mirror.
    Both,
}

impl Realises {
    /// `"b"`, `"mirror"`, `"both"`.
    pub fn as_str(self) -> &'static str {
        match self {
            Realises::B => "b",
            Realises::Mirror => "mirror",
            Realises::Both => "both",
        }
    }
}

/// One relative equilibrium, with rigorous enclosures of every quantity.
///
/// Guarantee: the true equilibrium lies in the enclosures (`alpha`, `beta`, `gamma`, `k`,
/// `quaternion`, and `y`, `x` where given); `residual` is the exact maximum residual of the
/// eight equations at the rational representative point used for it (a short rational inside
/// the root enclosure, next to its midpoint). Intermediate enclosures are rounded outward to a
/// dyadic grid 32 bits finer than the root enclosure, which keeps them rigorous and their ends
/// short.
///
/// Serde: every enclosure as `{"lo", "hi"}` exact strings ([`RationalInterval`]), the enums by
/// name, the residual as an exact string.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Orientation {
    /// Its group in the paper's system (3) (`Group1`..`Group4`, decided exactly) or, for
    /// group 5, the algorithm that found it (`Generic`: the resultant pipeline; `Circle`:
    /// only the circle method).
    pub branch: Branch,
    /// `b`, the mirror, or both.
    pub realises: Realises,
    /// `y = gamma2/gamma1` (the paper's `gamma21`), if `gamma1 != 0`.
    pub y: Option<RationalInterval>,
    /// `x = alpha2/alpha3`, if `alpha3 != 0`.
    pub x: Option<RationalInterval>,
    /// Multiplicity of `y` as a root of `R` (0 if `y` is not a root of `R`, e.g. `gamma1 = 0`).
    pub multiplicity: usize,
    /// `alpha` (along-track axis) in body coordinates.
    pub alpha: IVec3,
    /// `beta = gamma x alpha` (orbit normal) in body coordinates.
    pub beta: IVec3,
    /// `gamma` (local vertical) in body coordinates.
    pub gamma: IVec3,
    /// The gyrostatic moment divided by `omega`, with the requested `k.beta`.
    pub k: IVec3,
    /// Unit quaternion `(w, x, y, z)`, scalar first, of the rotation orbital -> body.
    pub quaternion: [RationalInterval; 4],
    /// Maximum residual of the eight equations at the representative point (exact).
    #[serde(with = "crate::exact::serde_rational")]
    pub residual: Rational,
}

/// Options of [`Problem::orientations`].
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SolveOptions {
    /// The free component `k.beta` of the gyrostatic moment (default 0).
    #[serde(with = "crate::exact::serde_rational")]
    pub k_beta: Rational,
    /// Bits of the root enclosures (absolute width `2^-bits`); the default, 200 bits, gives
    /// about 60 correct digits for well-conditioned roots.
    pub bits: u64,
}

impl Default for SolveOptions {
    fn default() -> Self {
        SolveOptions {
            k_beta: Rational::from(0u32),
            bits: 200,
        }
    }
}

impl SolveOptions {
    /// Options that make every value certifiable to `digits` significant digits in
    /// well-conditioned cases (`bits = 3.33 digits + 64`).
    pub fn for_digits(digits: usize) -> Self {
        SolveOptions {
            k_beta: Rational::from(0u32),
            bits: (digits as f64 * std::f64::consts::LOG2_10).ceil() as u64 + 64,
        }
    }
}

/// What a real root of `R` is. Serde (write only): `{"orientations": n}`,
/// `{"spurious": "reason"}` or `{"undecided": "reason"}`.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum RootKind {
    /// It yields this many orientations (1, or 2 where `F1`, `F2` are proportional).
    Orientations(usize),
    /// It yields no orientation, for the stated reason.
    Spurious(&'static str),
    /// Its orientations were not reconstructed (the refinement budget ran out, or an exact
    /// check of the refinement failed), for the stated reason: the list of orientations is
    /// missing what this root yields, and the reports say so. Not observed on any input so
    /// far; it exists so that such a failure is reported, never hidden.
    Undecided(&'static str),
}

/// A real root of `R` and its exact classification.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub struct RootOfR {
    /// An isolating interval of the root (refined, rational ends).
    pub y: RationalInterval,
    /// Its multiplicity as a root of `R`.
    pub multiplicity: usize,
    /// What it yields.
    pub kind: RootKind,
}

/// Certified counts. Serde: the four fields by name.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Counts {
    /// Distinct real roots of `R`; `None` if `R` vanishes identically or the resultant branch
    /// does not apply (`a_alpha = 0` or `a_gamma = 0`).
    pub real_roots: Option<usize>,
    /// Orientations realising `b`, in all branches together.
    pub orientations_b: usize,
    /// Orientations realising the mirror `b'`.
    pub orientations_mirror: usize,
    /// `true` if some circle of equilibria is a continuum (then the orientation counts count
    /// only the isolated ones).
    pub continuum: bool,
}
