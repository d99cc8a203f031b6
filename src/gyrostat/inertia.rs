//! Inertia as engineers have it: a full symmetric tensor in the user's body axes (any order,
//! products of inertia included), reduced to the principal frame the model needs
//! (`J1 < J2 < J3`), and the answers rotated back to the user's axes.
//!
//! # Conventions
//!
//! [`InertiaTensor`] holds the *matrix* `I = [[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz, Izz]]`
//! (the entries of the tensor, as Basilisk, Orekit and STK take it). A mass-properties tool that
//! reports products of inertia `P_xy = \int x y dm` means `Ixy = -P_xy`.
//!
//! [`PrincipalAxes::rotation`] is the exact rational rotation `P` (orthogonal, `det P = +1`)
//! whose rows are the principal axes written in the user's body axes: a body vector has the
//! principal components `v_p = P v_u` and the user components `v_u = P^T v_p`, and
//! `P I P^T = diag(J1, J2, J3)` with `J1 <= J2 <= J3`.
//!
//! # Guarantee
//!
//! * Diagonal tensors (`--J` in any order): `P` is a signed permutation, exact
//!   ([`PrincipalKind::Permutation`]).
//! * Rational eigenvalues *and* rational unit eigenvectors: `P` and `J` are exact
//!   ([`PrincipalKind::Exact`]). The eigenvalues of the integer matrix `D I` (`D` the common
//!   denominator) are algebraic integers, so they are rational iff they are integers: each
//!   certified root enclosure of the characteristic polynomial is narrowed below width 1/4 and
//!   its integer candidates are checked exactly.
//! * Otherwise ([`PrincipalKind::Rounded`]): the moments are certified real algebraic numbers,
//!   given as enclosures, and rounded to short rationals; the eigenvectors are computed in
//!   floating point and turned into an *exact* rational rotation (through a rational
//!   quaternion `q`: `P = R(q)/|q|^2` is exactly orthogonal). The problem solved is then the
//!   principal problem of the tensor `P^T diag(J) P` *as rounded*, whose largest entry
//!   difference from the input, computed exactly, is
//!   [`Rounded::tensor_deviation`](PrincipalKind::Rounded).
//!
//! Rotating back ([`PrincipalAxes::rotate_solution`]) multiplies the enclosures of `alpha`,
//! `beta`, `gamma`, `k` by the exact `P^T` and encloses the quaternion of the rotated DCM
//! (Shepperd's method on intervals, `w >= 0`), so every rotated value is again a rigorous
//! enclosure, printed with certified digits. `y`, `x`, the multiplicity and the residual stay
//! those of the principal-frame problem that was solved.

use super::frame::{iquaternion, round_out, IVec3, Vec3};
use super::input::{InputError, InputOptions, Number, Problem};
use super::solution::{PrintedOrientation, Solution, SolvedOrientation};
use super::solve::{Orientation, SolveOptions};
use crate::exact::traits::{CheckedSqrt, Floor};
use crate::exact::{
    certified_significant, f64_exact, format_significant, parse_number, rational_to_f64_nearest,
    Integer, Natural, Rational, RationalInterval,
};
use crate::interval::{Dd, Interval};
use crate::poly::ZPoly;
use crate::roots::RealAlgebraic;
use thiserror::Error;

/// A 3x3 matrix of exact rationals, row-major (`m[row][column]`).
pub type Mat3 = [[Rational; 3]; 3];

/// Why an inertia tensor was refused (stable kinds, the message says how to fix it).
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[error("inertia: {message}")]
pub struct InertiaError {
    /// The kind of error.
    pub kind: InertiaErrorKind,
    /// The reason, in words.
    pub message: String,
}

/// The kind of an [`InertiaError`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InertiaErrorKind {
    /// A component is not a number, or not six components.
    Parse,
    /// The tensor is not positive definite (a leading principal minor is `<= 0`).
    NotPositiveDefinite,
    /// The largest principal moment exceeds the sum of the other two (no real body has such a
    /// tensor); refused unless the caller allows non-physical tensors.
    TriangleInequality,
}

impl InertiaErrorKind {
    /// `"parse"`, `"not_positive_definite"`, `"triangle_inequality"`.
    pub fn as_str(self) -> &'static str {
        match self {
            InertiaErrorKind::Parse => "parse",
            InertiaErrorKind::NotPositiveDefinite => "not_positive_definite",
            InertiaErrorKind::TriangleInequality => "triangle_inequality",
        }
    }
}

fn err(kind: InertiaErrorKind, message: String) -> InertiaError {
    InertiaError { kind, message }
}

/// A symmetric inertia tensor in the user's body axes, exact.
///
/// ```
/// use resultant_toolkit::gyrostat::inertia::InertiaTensor;
/// let t = InertiaTensor::from_numbers(["3", "1", "2", "0", "0", "0"].map(Into::into)).unwrap();
/// let axes = t.principal().unwrap();
/// assert_eq!(axes.moments().each_ref().map(|m| m.to_string()), ["1", "2", "3"]);
/// assert!(axes.kind().is_exact());
/// ```
///
/// Serde: `{"matrix": [[..], [..], [..]]}`, exact strings; reading takes the upper triangle.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(from = "TensorRepr")]
pub struct InertiaTensor {
    #[serde(rename = "matrix")]
    #[serde(with = "crate::exact::serde_rational::matrix3")]
    m: Mat3,
}

#[derive(serde::Deserialize)]
struct TensorRepr {
    #[serde(with = "crate::exact::serde_rational::matrix3")]
    matrix: Mat3,
}

impl From<TensorRepr> for InertiaTensor {
    fn from(r: TensorRepr) -> Self {
        InertiaTensor::from_matrix(&r.matrix)
    }
}

fn resolve(n: &Number) -> Result<Rational, String> {
    match n {
        Number::Exact(q) => Ok(q.clone()),
        Number::Text(s) => parse_number(s.trim()).map_err(|e| e.to_string()),
        Number::Float(x) => f64_exact(*x).ok_or_else(|| format!("{x} is not finite")),
    }
}

fn det3(m: &Mat3) -> Rational {
    &m[0][0] * (&m[1][1] * &m[2][2] - &m[1][2] * &m[2][1])
        - &m[0][1] * (&m[1][0] * &m[2][2] - &m[1][2] * &m[2][0])
        + &m[0][2] * (&m[1][0] * &m[2][1] - &m[1][1] * &m[2][0])
}

fn minor2(m: &Mat3, i: usize, j: usize) -> Rational {
    &m[i][i] * &m[j][j] - &m[i][j] * &m[j][i]
}

fn short(q: &Rational) -> String {
    let s = q.to_string();
    if s.len() <= 40 {
        s
    } else {
        format_significant(q, 12)
    }
}

impl InertiaTensor {
    /// The tensor with entries `[Ixx, Iyy, Izz, Ixy, Ixz, Iyz]` (the order of `--inertia`).
    pub fn from_components(c: [Rational; 6]) -> Self {
        let [xx, yy, zz, xy, xz, yz] = c;
        InertiaTensor {
            m: [
                [xx, xy.clone(), xz.clone()],
                [xy, yy, yz.clone()],
                [xz, yz, zz],
            ],
        }
    }

    /// [`from_components`](Self::from_components) from user numbers (`"3/7"`, `"0.6"`, floats
    /// taken exactly). Errors name the component.
    pub fn from_numbers(c: [Number; 6]) -> Result<Self, InertiaError> {
        const NAMES: [&str; 6] = ["Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz"];
        let mut out = Vec::with_capacity(6);
        for (i, n) in c.iter().enumerate() {
            out.push(
                resolve(n)
                    .map_err(|e| err(InertiaErrorKind::Parse, format!("{}: {e}", NAMES[i])))?,
            );
        }
        Ok(Self::from_components(out.try_into().expect("6 components")))
    }

    /// Parses `"Ixx,Iyy,Izz,Ixy,Ixz,Iyz"` (six comma-separated numbers).
    pub fn parse(text: &str) -> Result<Self, InertiaError> {
        let parts: Vec<&str> = text.split(',').collect();
        if parts.len() != 6 {
            return Err(err(
                InertiaErrorKind::Parse,
                format!(
                    "needs six comma-separated numbers Ixx,Iyy,Izz,Ixy,Ixz,Iyz, got {} in \"{text}\"",
                    parts.len()
                ),
            ));
        }
        let c: [Number; 6] = std::array::from_fn(|i| Number::Text(parts[i].trim().to_string()));
        Self::from_numbers(c)
    }

    /// The diagonal tensor `diag(j)` (principal moments in any order).
    pub fn diagonal(j: [Rational; 3]) -> Self {
        let z = || Rational::from(0u32);
        let [a, b, c] = j;
        InertiaTensor {
            m: [[a, z(), z()], [z(), b, z()], [z(), z(), c]],
        }
    }

    /// The symmetric matrix `m` (only its upper triangle is read).
    pub fn from_matrix(m: &Mat3) -> Self {
        Self::from_components([
            m[0][0].clone(),
            m[1][1].clone(),
            m[2][2].clone(),
            m[0][1].clone(),
            m[0][2].clone(),
            m[1][2].clone(),
        ])
    }

    /// The matrix.
    pub fn matrix(&self) -> &Mat3 {
        &self.m
    }

    /// `true` iff every product of inertia is zero.
    pub fn is_diagonal(&self) -> bool {
        self.m[0][1] == 0u32 && self.m[0][2] == 0u32 && self.m[1][2] == 0u32
    }

    /// Checks that the tensor is positive definite (Sylvester: the leading principal minors
    /// are `> 0`, exactly) and, unless `allow_nonphysical`, that the largest principal moment
    /// is at most the sum of the other two: `J3 <= J1 + J2` iff `(tr I / 2) Id - I` is positive
    /// semidefinite (every principal minor `>= 0`), decided exactly without the eigenvalues.
    pub fn check_physical(&self, allow_nonphysical: bool) -> Result<(), InertiaError> {
        let m = &self.m;
        let minors = [m[0][0].clone(), minor2(m, 0, 1), det3(m)];
        if let Some(i) = minors.iter().position(|d| *d <= 0u32) {
            return Err(err(
                InertiaErrorKind::NotPositiveDefinite,
                format!(
                    "the tensor is not positive definite (its leading {}x{} minor is {}); a body's inertia tensor has positive principal moments",
                    i + 1,
                    i + 1,
                    short(&minors[i])
                ),
            ));
        }
        if allow_nonphysical {
            return Ok(());
        }
        let half_trace = (&m[0][0] + &m[1][1] + &m[2][2]) / Rational::from(2u32);
        let s: Mat3 = std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                let d = if i == j {
                    half_trace.clone()
                } else {
                    Rational::from(0u32)
                };
                d - &m[i][j]
            })
        });
        let psd = (0..3).all(|i| s[i][i] >= 0u32)
            && [(0, 1), (0, 2), (1, 2)]
                .iter()
                .all(|&(i, j)| minor2(&s, i, j) >= 0u32)
            && det3(&s) >= 0u32;
        if !psd {
            return Err(err(
                InertiaErrorKind::TriangleInequality,
                "the largest principal moment exceeds the sum of the other two (J3 > J1 + J2), which no rigid body has; allow non-physical tensors (--allow-nonphysical) to solve it anyway".into(),
            ));
        }
        Ok(())
    }

    /// The principal moments (ascending) and the exact rotation to the principal axes (see the
    /// [module documentation](self) for when they are exact and when rounded). Errors if the
    /// tensor is not positive definite.
    pub fn principal(&self) -> Result<PrincipalAxes, InertiaError> {
        self.check_physical(true)?;
        if self.is_diagonal() {
            return Ok(diagonal_axes(&self.m));
        }
        Ok(general_axes(&self.m))
    }
}

/// How exact a [`PrincipalAxes`] is (serde, write only: `"permutation"`, `"exact"` or
/// `{"rounded": {..}}`).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
#[allow(clippy::large_enum_variant)] // one per tensor, built once
pub enum PrincipalKind {
    /// A diagonal tensor: the rotation is a signed permutation (the identity when the moments
    /// are already ascending), everything exact.
    Permutation,
    /// Rational eigenvalues and rational unit eigenvectors: everything exact.
    Exact,
    /// Irrational eigenvalues or eigenvectors: the moments and the rotation are rounded to
    /// rationals; the problem is solved for the tensor `P^T diag(J) P`.
    Rounded {
        /// Certified enclosures of the true principal moments (ascending), or points where they
        /// are rational.
        moment_enclosures: [RationalInterval; 3],
        /// `max |(P^T diag(J) P - I)_ij|`, exactly: how far the tensor solved is from the input.
        #[serde(with = "crate::exact::serde_rational")]
        tensor_deviation: Rational,
    },
}

impl PrincipalKind {
    /// `true` unless rounded.
    pub fn is_exact(&self) -> bool {
        !matches!(self, PrincipalKind::Rounded { .. })
    }
}

/// Principal moments `J1 <= J2 <= J3` and the exact rotation `P` from the user's body axes to
/// the principal axes (`v_p = P v_u`, rows of `P` = principal axes in user coordinates).
///
/// Serde (write only): `{"moments": [..], "rotation": [[..]..], "kind": ..}`, exact strings.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct PrincipalAxes {
    #[serde(with = "crate::exact::serde_rational::array3")]
    moments: [Rational; 3],
    #[serde(with = "crate::exact::serde_rational::matrix3")]
    rotation: Mat3,
    kind: PrincipalKind,
}

fn mat_vec(m: &Mat3, v: &Vec3) -> Vec3 {
    std::array::from_fn(|i| &m[i][0] * &v[0] + &m[i][1] * &v[1] + &m[i][2] * &v[2])
}

fn transpose(m: &Mat3) -> Mat3 {
    std::array::from_fn(|i| std::array::from_fn(|j| m[j][i].clone()))
}

fn mat_mul(a: &Mat3, b: &Mat3) -> Mat3 {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| &a[i][0] * &b[0][j] + &a[i][1] * &b[1][j] + &a[i][2] * &b[2][j])
    })
}

fn identity() -> Mat3 {
    std::array::from_fn(|i| std::array::from_fn(|j| Rational::from(u32::from(i == j))))
}

fn cross(u: &Vec3, v: &Vec3) -> Vec3 {
    [
        &u[1] * &v[2] - &u[2] * &v[1],
        &u[2] * &v[0] - &u[0] * &v[2],
        &u[0] * &v[1] - &u[1] * &v[0],
    ]
}

fn dot(u: &Vec3, v: &Vec3) -> Rational {
    &u[0] * &v[0] + &u[1] * &v[1] + &u[2] * &v[2]
}

/// Rows `rows` (in ascending-moment order), made right-handed by negating the third.
fn right_handed(mut rows: [Vec3; 3]) -> Mat3 {
    if det3(&rows) < 0u32 {
        rows[2] = rows[2].clone().map(|x| -x);
    }
    rows
}

fn diagonal_axes(m: &Mat3) -> PrincipalAxes {
    let mut order = [0usize, 1, 2];
    order.sort_by(|&i, &j| m[i][i].cmp(&m[j][j])); // stable: equal moments keep their order
    let rows: [Vec3; 3] = order.map(|k| std::array::from_fn(|c| Rational::from(u32::from(c == k))));
    PrincipalAxes {
        moments: order.map(|k| m[k][k].clone()),
        rotation: right_handed(rows),
        kind: PrincipalKind::Permutation,
    }
}

/// The exact square root of a nonnegative rational, if it is a rational square.
fn rational_sqrt(q: &Rational) -> Option<Rational> {
    let (n, d) = q.to_numerator_and_denominator();
    let rn: Natural = CheckedSqrt::checked_sqrt(&n)?;
    let rd: Natural = CheckedSqrt::checked_sqrt(&d)?;
    Some(Rational::from(rn) / Rational::from(rd))
}

/// A nonzero vector of the null space of the rank-2 symmetric matrix `s` (the largest of the
/// three cross products of its rows), or `None` if `s` has rank below 2.
fn null_vector(s: &Mat3) -> Option<Vec3> {
    [(0, 1), (0, 2), (1, 2)]
        .iter()
        .map(|&(i, j)| cross(&s[i], &s[j]))
        .filter(|v| dot(v, v) > 0u32)
        .max_by(|u, v| dot(u, u).cmp(&dot(v, v)))
}

/// A rational vector orthogonal to `u` (nonzero `u`).
fn perpendicular(u: &Vec3) -> Vec3 {
    (0..3)
        .map(|k| {
            cross(
                u,
                &std::array::from_fn(|c| Rational::from(u32::from(c == k))),
            )
        })
        .max_by(|a, b| dot(a, a).cmp(&dot(b, b)))
        .expect("3 candidates")
}

fn shifted(m: &Mat3, lambda: &Rational) -> Mat3 {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            if i == j {
                &m[i][j] - lambda
            } else {
                m[i][j].clone()
            }
        })
    })
}

fn general_axes(m: &Mat3) -> PrincipalAxes {
    // the integer matrix D m and its monic characteristic polynomial
    let mut d = Natural::from(1u32);
    for row in m {
        for x in row {
            let den = x.to_denominator();
            d = crate::exact::traits::Lcm::lcm(d, den);
        }
    }
    let dq = Rational::from(d);
    let mi: Mat3 = std::array::from_fn(|i| std::array::from_fn(|j| &m[i][j] * &dq));
    let tr = &mi[0][0] + &mi[1][1] + &mi[2][2];
    let c2 = minor2(&mi, 0, 1) + minor2(&mi, 0, 2) + minor2(&mi, 1, 2);
    let det = det3(&mi);
    let int = |q: &Rational| Integer::try_from(q).expect("an integer");
    // x^3 - tr x^2 + c2 x - det
    let charpoly = ZPoly::new(vec![-int(&det), int(&c2), -int(&tr), Integer::from(1)]);
    let mut roots = RealAlgebraic::real_roots(&charpoly).expect("a cubic has real roots");
    // each root: exact integer if it is one (algebraic integers are rational iff integers)
    let exact: Vec<Option<Rational>> = roots
        .iter_mut()
        .map(|r| {
            if let Some(q) = r.to_rational() {
                return Some(q);
            }
            r.refine(3);
            let (lo, hi) = r.interval();
            let f = Rational::from((&lo).floor());
            [f.clone(), f + Rational::from(1u32)]
                .into_iter()
                .find(|c| *c >= lo && *c <= hi && charpoly.sign_at(c) == 0)
        })
        .collect();
    // eigenvalues of m with multiplicity, ascending, and their enclosures
    let mut values: Vec<(Rational, RationalInterval)> = Vec::new();
    let distinct = roots.len();
    for (r, e) in roots.iter_mut().zip(&exact) {
        let (val, enc) = match e {
            Some(q) => (q / &dq, RationalInterval::point(q / &dq)),
            None => {
                r.refine_relative(80);
                let (lo, hi) = r.interval();
                let enc = RationalInterval::new(&lo / &dq, &hi / &dq);
                (round_moment(&enc.midpoint()), enc)
            }
        };
        values.push((val, enc));
    }
    if distinct < 3 {
        // a repeated eigenvalue (rational: a root of gcd(p, p')); the double one is the root
        // of the square-free part where p' vanishes too. Not a triple root: m is not diagonal.
        let deriv = ZPoly::new(vec![
            int(&c2),
            -int(&(Rational::from(2u32) * &tr)),
            Integer::from(3),
        ]);
        let double = exact
            .iter()
            .position(|e| e.as_ref().is_some_and(|q| deriv.sign_at(q) == 0))
            .expect("a double root is rational");
        let v = values[double].clone();
        values.insert(double, v);
    }
    let moments: [Rational; 3] = std::array::from_fn(|i| values[i].0.clone());
    let all_rational = exact.iter().all(Option::is_some);
    // orthogonal (not yet unit) rational eigenvectors when every eigenvalue is rational
    let rational_vectors: Option<[Vec3; 3]> = all_rational.then(|| {
        if distinct == 3 {
            std::array::from_fn(|i| {
                null_vector(&shifted(m, &moments[i])).expect("a simple eigenvalue has rank 2")
            })
        } else {
            let simple = (0..3)
                .find(|&i| (0..3).filter(|&k| moments[k] == moments[i]).count() == 1)
                .expect("one simple eigenvalue");
            let u = null_vector(&shifted(m, &moments[simple])).expect("rank 2");
            let w1 = perpendicular(&u);
            let w2 = cross(&u, &w1);
            let mut others = [w1, w2].into_iter();
            std::array::from_fn(|i| {
                if i == simple {
                    u.clone()
                } else {
                    others.next().expect("2")
                }
            })
        }
    });
    if let Some(vs) = &rational_vectors {
        let units: Option<Vec<Vec3>> = vs
            .iter()
            .map(|v| {
                let n = rational_sqrt(&dot(v, v))?;
                Some(v.clone().map(|x| x / &n))
            })
            .collect();
        if let Some(units) = units {
            let rows: [Vec3; 3] = units.try_into().expect("3 rows");
            return PrincipalAxes {
                moments,
                rotation: right_handed(rows),
                kind: PrincipalKind::Exact,
            };
        }
    }
    // float eigenvectors: from the rational ones, or null vectors at the rounded moments
    let fvec = |v: &Vec3| v.clone().map(|x| rational_to_f64_nearest(&x));
    let approx: [[f64; 3]; 3] = match &rational_vectors {
        Some(vs) => std::array::from_fn(|i| fvec(&vs[i])),
        None => std::array::from_fn(|i| {
            let s = shifted(m, &moments[i]);
            let sf: [[f64; 3]; 3] = std::array::from_fn(|r| fvec(&s[r]));
            [(0, 1), (0, 2), (1, 2)]
                .iter()
                .map(|&(a, b)| fcross(&sf[a], &sf[b]))
                .max_by(|u, v| fdot(u, u).total_cmp(&fdot(v, v)))
                .expect("3")
        }),
    };
    let rotation = rational_rotation_near(&approx);
    let solved = mat_mul(&mat_mul(&transpose(&rotation), &diag(&moments)), &rotation);
    let mut deviation = Rational::from(0u32);
    for i in 0..3 {
        for j in 0..3 {
            let e = &solved[i][j] - &m[i][j];
            let e = if e < 0u32 { -e } else { e };
            if e > deviation {
                deviation = e;
            }
        }
    }
    PrincipalAxes {
        moments,
        rotation,
        kind: PrincipalKind::Rounded {
            moment_enclosures: std::array::from_fn(|i| values[i].1.clone()),
            tensor_deviation: deviation,
        },
    }
}

/// A moment rounded to a short rational: 50 significant bits.
fn round_moment(x: &Rational) -> Rational {
    let f = rational_to_f64_nearest(x);
    let (m, e) = frexp(f);
    let scale = (1u64 << 50) as f64;
    f64_exact((m * scale).round() / scale * 2f64.powi(e)).unwrap_or_else(|| x.clone())
}

fn frexp(x: f64) -> (f64, i32) {
    if x == 0.0 {
        return (0.0, 0);
    }
    let e = x.abs().log2().floor() as i32 + 1;
    (x / 2f64.powi(e), e)
}

fn diag(j: &[Rational; 3]) -> Mat3 {
    std::array::from_fn(|i| {
        std::array::from_fn(|k| {
            if i == k {
                j[i].clone()
            } else {
                Rational::from(0u32)
            }
        })
    })
}

fn fcross(u: &[f64; 3], v: &[f64; 3]) -> [f64; 3] {
    [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ]
}

fn fdot(u: &[f64; 3], v: &[f64; 3]) -> f64 {
    u[0] * v[0] + u[1] * v[1] + u[2] * v[2]
}

/// The exact rational rotation `R(q)/|q|^2` of a rational quaternion `q = (w, x, y, z)`:
/// the matrix of `v -> q v q^{-1}` (Hamilton). Exactly orthogonal with determinant 1 for every
/// nonzero `q`.
pub fn rotation_of_quaternion(q: &[Rational; 4]) -> Mat3 {
    let [w, x, y, z] = q;
    let n = w * w + x * x + y * y + z * z;
    let two = Rational::from(2u32);
    let m = [
        [
            w * w + x * x - y * y - z * z,
            &two * (x * y - w * z),
            &two * (x * z + w * y),
        ],
        [
            &two * (x * y + w * z),
            w * w - x * x + y * y - z * z,
            &two * (y * z - w * x),
        ],
        [
            &two * (x * z - w * y),
            &two * (y * z + w * x),
            w * w - x * x - y * y + z * z,
        ],
    ];
    m.map(|row| row.map(|e| e / &n))
}

/// An exact rational rotation next to the rows `v` (nearly orthogonal float vectors): the rows
/// are orthonormalised in `f64` (Gram-Schmidt, the third the cross product), the quaternion of
/// that matrix (Shepperd) is rounded to the grid `2^-48`, and [`rotation_of_quaternion`] makes
/// it exactly orthogonal.
fn rational_rotation_near(v: &[[f64; 3]; 3]) -> Mat3 {
    let unit = |u: [f64; 3]| {
        let n = fdot(&u, &u).sqrt();
        u.map(|x| x / n)
    };
    let r0 = unit(v[0]);
    let p = fdot(&v[1], &r0);
    let r1 = unit([
        v[1][0] - p * r0[0],
        v[1][1] - p * r0[1],
        v[1][2] - p * r0[2],
    ]);
    let r2 = fcross(&r0, &r1);
    let r = [r0, r1, r2];
    // Shepperd on R (the rotation v -> R v)
    let tr = r[0][0] + r[1][1] + r[2][2];
    let sq = [
        1.0 + tr,
        1.0 + r[0][0] - r[1][1] - r[2][2],
        1.0 - r[0][0] + r[1][1] - r[2][2],
        1.0 - r[0][0] - r[1][1] + r[2][2],
    ];
    let best = (0..4).max_by(|&a, &b| sq[a].total_cmp(&sq[b])).expect("4");
    let two_q = sq[best].max(0.0).sqrt();
    let four_q = 2.0 * two_q;
    let pair = |a: usize, b: usize| -> f64 {
        match (a.min(b), a.max(b)) {
            (0, 1) => r[2][1] - r[1][2],
            (0, 2) => r[0][2] - r[2][0],
            (0, 3) => r[1][0] - r[0][1],
            (1, 2) => r[0][1] + r[1][0],
            (1, 3) => r[0][2] + r[2][0],
            _ => r[1][2] + r[2][1],
        }
    };
    let q: [f64; 4] = std::array::from_fn(|i| {
        if i == best {
            two_q / 2.0
        } else {
            pair(best, i) / four_q
        }
    });
    let grid = (1u64 << 48) as f64;
    let qr = q.map(|c| f64_exact((c * grid).round() / grid).expect("finite"));
    rotation_of_quaternion(&qr)
}

impl PrincipalAxes {
    /// The principal moments, ascending.
    pub fn moments(&self) -> &[Rational; 3] {
        &self.moments
    }

    /// The exact rotation `P` (rows: the principal axes in the user's body axes).
    pub fn rotation(&self) -> &Mat3 {
        &self.rotation
    }

    /// Exact, a permutation, or rounded.
    pub fn kind(&self) -> &PrincipalKind {
        &self.kind
    }

    /// `true` iff `P` is the identity (the input was already diagonal and ascending): then
    /// nothing is rotated and no note is needed.
    pub fn is_identity(&self) -> bool {
        self.rotation == identity()
    }

    /// `P v`: user body components to principal components.
    pub fn to_principal(&self, v: &Vec3) -> Vec3 {
        mat_vec(&self.rotation, v)
    }

    /// `P^T v`: principal components to user body components.
    pub fn to_user(&self, v: &Vec3) -> Vec3 {
        mat_vec(&transpose(&self.rotation), v)
    }

    /// `P^T v` on enclosures (exact interval arithmetic, then rounded outward to `2^-prec`).
    pub fn to_user_interval(&self, v: &IVec3, prec: u64) -> IVec3 {
        std::array::from_fn(|i| {
            let t = |k: usize| v[k].scale(&self.rotation[k][i]);
            round_out(&t(0).add(&t(1)).add(&t(2)), prec)
        })
    }

    /// The tensor the principal problem stands for, `P^T diag(J) P` (equal to the input unless
    /// [`PrincipalKind::Rounded`]).
    pub fn solved_tensor(&self) -> Mat3 {
        mat_mul(
            &mat_mul(&transpose(&self.rotation), &diag(&self.moments)),
            &self.rotation,
        )
    }

    /// The principal-frame problem of a body vector `a` given in the user's axes: `a` is
    /// validated as [`Problem::from_numbers`] does (unit check, float tolerance,
    /// `--normalize`), then rotated exactly (`|P a| = |a|`, so its unit status carries over).
    /// `b` is in the orbital frame and is not rotated.
    pub fn problem(
        &self,
        a: [Number; 3],
        b: [Number; 3],
        options: InputOptions,
    ) -> Result<Problem, InputError> {
        let mut p = Problem::from_numbers(self.moments.clone().map(Number::Exact), a, b, options)?;
        p.a = self.to_principal(&p.a);
        Ok(p)
    }

    /// One line for the user: what was sorted, rotated or rounded, and in which axes the
    /// answers are. `None` for the identity.
    pub fn note(&self) -> Option<String> {
        if self.is_identity() {
            return None;
        }
        let j = self.moments.each_ref().map(short);
        let rows: Vec<String> = self
            .rotation
            .iter()
            .map(|r| format!("({}, {}, {})", short(&r[0]), short(&r[1]), short(&r[2])))
            .collect();
        let head = match &self.kind {
            PrincipalKind::Permutation => format!(
                "the principal moments were sorted to J = ({}, {}, {}); principal axes (rows, in your body axes): {}",
                j[0], j[1], j[2], rows.join(", ")
            ),
            PrincipalKind::Exact => format!(
                "the inertia tensor was diagonalised exactly: J = ({}, {}, {}); principal axes (rows, in your body axes): {}",
                j[0], j[1], j[2], rows.join(", ")
            ),
            PrincipalKind::Rounded { moment_enclosures, tensor_deviation } => {
                let enc: Vec<String> = moment_enclosures
                    .iter()
                    .map(|e| format!("[{}, {}]", format_significant(&e.lo, 20), format_significant(&e.hi, 20)))
                    .collect();
                format!(
                    "the principal axes of the inertia tensor are irrational: the true moments are certified in {}; the problem is solved for the principal frame as rounded to rationals, J = ({}, {}, {}), axes (rows, in your body axes): {}, the exact principal frame of a tensor within {} (largest entry difference) of the input",
                    enc.join(", "), j[0], j[1], j[2], rows.join(", "), format_significant(tensor_deviation, 3)
                )
            }
        };
        Some(format!(
            "{head}; a, k and the stability matrices were solved in the principal axes (the input echo shows them there); alpha, beta, gamma, k and the quaternion are given in your body axes; y, x and the residual are of the principal-frame problem"
        ))
    }

    /// An orientation of the principal problem, rotated to the user's body axes: `alpha`,
    /// `beta`, `gamma`, `k` by `P^T` (exact interval arithmetic), the quaternion enclosed from
    /// the rotated DCM. `None` if the quaternion's enclosure cannot be made at these widths.
    pub fn rotate_orientation(&self, o: &Orientation, bits: u64) -> Option<Orientation> {
        let prec = bits + 32;
        let alpha = self.to_user_interval(&o.alpha, prec);
        let beta = self.to_user_interval(&o.beta, prec);
        let gamma = self.to_user_interval(&o.gamma, prec);
        let k = self.to_user_interval(&o.k, prec);
        let quaternion = iquaternion(&alpha, &beta, &gamma, prec)?;
        Some(Orientation {
            alpha,
            beta,
            gamma,
            k,
            quaternion: quaternion.map(|q| round_out(&q, prec)),
            ..o.clone()
        })
    }

    /// A [`Solution`] of the principal problem `p` rotated to the user's body axes: every
    /// orientation becomes the rational enclosure of [`rotate_orientation`](Self::rotate_orientation)
    /// (an exact-path [`SolvedOrientation::Exact`]) and is printed again with certified digits;
    /// when some value cannot be certified, the exact path's enclosures are refined (doubling
    /// the bits, up to three times) as [`Problem::solve`] does. The counts, proof, continuum flag
    /// and spurious roots are unchanged (they do not depend on the body axes).
    pub fn rotate_solution(&self, p: &Problem, solution: &Solution, k_beta: &Rational) -> Solution {
        if self.is_identity() {
            return solution.clone();
        }
        let digits = solution.digits;
        let bits = SolveOptions::for_digits(digits).bits;
        let first: Vec<Option<Orientation>> = solution
            .orientations
            .iter()
            .map(|o| self.rotate_orientation(&as_rational(o), bits))
            .collect();
        let mut attempt = first;
        let mut options = SolveOptions::for_digits(digits);
        options.k_beta = k_beta.clone();
        for round in 0..=3 {
            let printed: Option<Vec<PrintedOrientation>> = attempt
                .iter()
                .zip(&solution.printed)
                .map(|(o, principal)| o.as_ref().map(|o| print_rotated(o, principal, digits)))
                .collect();
            let done = printed
                .as_ref()
                .is_some_and(|v| v.iter().all(|o| o.certified));
            if done || round == 3 {
                if let Some(printed) = printed {
                    return Solution {
                        orientations: attempt
                            .into_iter()
                            .map(|o| SolvedOrientation::Exact(o.expect("checked")))
                            .collect(),
                        printed,
                        ..solution.clone()
                    };
                }
            }
            options.bits *= 2;
            let (list, _) = p.orientations(&options);
            if list.len() != solution.orientations.len() {
                break;
            }
            attempt = list
                .iter()
                .map(|o| self.rotate_orientation(o, options.bits))
                .collect();
        }
        // the enclosures never allowed a quaternion: print the midpoints, uncertified
        let printed = solution
            .printed
            .iter()
            .map(|o| PrintedOrientation {
                certified: false,
                ..o.clone()
            })
            .collect();
        Solution {
            printed,
            ..solution.clone()
        }
    }
}

impl PrincipalAxes {
    /// A direct-problem solution of the principal problem (`J` = [`moments`](Self::moments),
    /// `k_p = P k`) rotated to the user's body axes: `alpha`, `beta`, `gamma`, the DCM and the
    /// equation's enclosure by `P^T` (exact interval arithmetic), the quaternion enclosed from
    /// the rotated DCM (kept from the principal frame if that enclosure cannot be made, which
    /// the caller sees as `None`). The count, residual and stability verdicts do not depend on
    /// the body axes and are kept.
    pub fn rotate_direct_solution(
        &self,
        s: &super::direct::DirectSolution,
        bits: u64,
    ) -> Option<super::direct::DirectSolution> {
        if self.is_identity() {
            return Some(s.clone());
        }
        let prec = bits + 32;
        let mut out = s.clone();
        for e in &mut out.equilibria {
            e.alpha = self.to_user_interval(&e.alpha, prec);
            e.beta = self.to_user_interval(&e.beta, prec);
            e.gamma = self.to_user_interval(&e.gamma, prec);
            e.equation_enclosure = self.to_user_interval(&e.equation_enclosure, prec);
            e.dcm = std::array::from_fn(|i| {
                [e.alpha[i].clone(), e.beta[i].clone(), e.gamma[i].clone()]
            });
            e.quaternion =
                iquaternion(&e.alpha, &e.beta, &e.gamma, prec)?.map(|q| round_out(&q, prec));
        }
        Some(out)
    }
}

/// Any solved orientation as the exact path's rational enclosures (an `f64` or double-double
/// enclosure is a rational interval exactly).
fn as_rational(o: &SolvedOrientation) -> Orientation {
    fn fl(i: &Interval) -> RationalInterval {
        RationalInterval::new(
            f64_exact(i.lo).expect("finite"),
            f64_exact(i.hi).expect("finite"),
        )
    }
    fn dd(x: &Dd) -> RationalInterval {
        let c = f64_exact(x.hi()).expect("finite") + f64_exact(x.lo()).expect("finite");
        let r = f64_exact(x.radius().unwrap_or(f64::MAX)).expect("finite");
        RationalInterval::new(&c - &r, &c + &r)
    }
    let zero = Rational::from(0u32);
    match o {
        SolvedOrientation::Exact(o) => o.clone(),
        SolvedOrientation::Float(f) => Orientation {
            branch: o.branch(),
            realises: f.realises,
            y: Some(fl(&f.y)),
            x: Some(fl(&f.x)),
            multiplicity: 1,
            alpha: f.alpha.each_ref().map(fl),
            beta: f.beta.each_ref().map(fl),
            gamma: f.gamma.each_ref().map(fl),
            k: f.k.each_ref().map(fl),
            quaternion: f.quaternion.each_ref().map(fl),
            residual: zero,
        },
        SolvedOrientation::Precise(f) => Orientation {
            branch: o.branch(),
            realises: f.realises,
            y: Some(dd(&f.y)),
            x: Some(dd(&f.x)),
            multiplicity: 1,
            alpha: f.alpha.each_ref().map(dd),
            beta: f.beta.each_ref().map(dd),
            gamma: f.gamma.each_ref().map(dd),
            k: f.k.each_ref().map(dd),
            quaternion: f.quaternion.each_ref().map(dd),
            residual: zero,
        },
    }
}

/// The rotated enclosures printed; `y`, `x`, the multiplicity and the residual are the
/// principal problem's.
fn print_rotated(
    o: &Orientation,
    principal: &PrintedOrientation,
    digits: usize,
) -> PrintedOrientation {
    let mut certified = principal.certified;
    let mut show = |iv: &RationalInterval| -> String {
        certified_significant(&iv.lo, &iv.hi, digits).unwrap_or_else(|| {
            certified = false;
            format_significant(&iv.midpoint(), digits)
        })
    };
    let alpha = o.alpha.each_ref().map(&mut show);
    let beta = o.beta.each_ref().map(&mut show);
    let gamma = o.gamma.each_ref().map(&mut show);
    let k = o.k.each_ref().map(&mut show);
    let quaternion = o.quaternion.each_ref().map(&mut show);
    PrintedOrientation {
        alpha,
        beta,
        gamma,
        k,
        quaternion,
        certified,
        ..principal.clone()
    }
}
