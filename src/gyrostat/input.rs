//! Validated inputs of the gyrostat problem: principal moments `J`, the body-fixed unit vector
//! `a` and the orbital-frame unit vector `b = (a_alpha, a_beta, a_gamma)`.

use crate::exact::{
    f64_exact, norm_squared, normalize_unit_vector, parse_number, NumberError, Rational, UnitCheck,
    UnitClass,
};
use std::fmt;
use std::sync::OnceLock;
use thiserror::Error;

/// A number as a user supplies it.
#[derive(Debug, Clone, PartialEq)]
pub enum Number {
    /// An exact rational.
    Exact(Rational),
    /// Text: `"3/7"`, `"-2"` (exact), `"0.6"`, `"1e-9"` (decimal: exact value, but the vector
    /// it belongs to may deviate from unit length within the float tolerance).
    Text(String),
    /// A binary double, taken at its exact binary value (float tolerance applies).
    Float(f64),
}

impl From<&str> for Number {
    fn from(s: &str) -> Self {
        Number::Text(s.to_string())
    }
}
impl From<String> for Number {
    fn from(s: String) -> Self {
        Number::Text(s)
    }
}
impl From<f64> for Number {
    fn from(x: f64) -> Self {
        Number::Float(x)
    }
}
impl From<Rational> for Number {
    fn from(q: Rational) -> Self {
        Number::Exact(q)
    }
}
impl From<i64> for Number {
    fn from(n: i64) -> Self {
        Number::Exact(Rational::from(n))
    }
}

impl Number {
    /// The exact value, and whether it was written in an inexact notation (decimal point,
    /// exponent, or binary float), which admits the float tolerance on unit length.
    fn resolve(&self) -> Result<(Rational, bool), NumberError> {
        match self {
            Number::Exact(q) => Ok((q.clone(), false)),
            Number::Text(s) => {
                let q = parse_number(s)?;
                let decimal = s.contains(['.', 'e', 'E']);
                Ok((q, decimal))
            }
            Number::Float(x) => {
                f64_exact(*x)
                    .map(|q| (q, true))
                    .ok_or_else(|| NumberError::NotFinite {
                        input: x.to_string(),
                    })
            }
        }
    }
}

/// Which input an error is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Field {
    /// The principal moments `J = (J1, J2, J3)`.
    J,
    /// The body-fixed vector `a`.
    A,
    /// The orbital-frame vector `b = (a_alpha, a_beta, a_gamma)`.
    B,
}

impl Field {
    /// The field name used in messages and JSON: `"J"`, `"a"`, `"b"`.
    pub fn as_str(self) -> &'static str {
        match self {
            Field::J => "J",
            Field::A => "a",
            Field::B => "b",
        }
    }
}

impl fmt::Display for Field {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// The kind of an input error (stable names, used as JSON `"kind"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InputErrorKind {
    /// A component is not a number.
    Parse,
    /// A principal moment is zero or negative.
    NonpositiveMoment,
    /// The moments are not increasing (`J1 <= J2 <= J3` fails; the name is kept from the
    /// time equal moments were refused too).
    MomentsNotStrictlyOrdered,
    /// A direction vector is not a unit vector.
    NotUnit,
}

impl InputErrorKind {
    /// `"parse"`, `"nonpositive_moment"`, `"moments_not_strictly_ordered"`, `"not_unit"`.
    pub fn as_str(self) -> &'static str {
        match self {
            InputErrorKind::Parse => "parse",
            InputErrorKind::NonpositiveMoment => "nonpositive_moment",
            InputErrorKind::MomentsNotStrictlyOrdered => "moments_not_strictly_ordered",
            InputErrorKind::NotUnit => "not_unit",
        }
    }
}

/// Bad input: which field, which kind, and a message that says how to fix it.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[error("{field}: {message}")]
pub struct InputError {
    /// The kind of error.
    pub kind: InputErrorKind,
    /// The field it is about.
    pub field: Field,
    /// The message, in words.
    pub message: String,
}

/// Options of input validation.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct InputOptions {
    /// Replace a vector that is not exactly unit by a nearby exact rational unit vector
    /// (stereographic parametrisation, [`crate::exact::normalize_unit_vector`]).
    pub normalize: bool,
}

/// How a validated vector relates to the unit sphere.
#[derive(Debug, Clone, PartialEq)]
pub enum UnitStatus {
    /// `|v|^2 = 1` exactly as given.
    Exact,
    /// Given in decimal/float notation with `0 < | |v|^2 - 1 | <= 1e-12`; used as given.
    Approximate {
        /// The exact `|v|^2` of the value used.
        norm_squared: Rational,
    },
    /// Replaced by an exact unit vector on request (`normalize`).
    Normalized {
        /// `max_i |v_i - u_i|` between the given direction and the replacement.
        deviation: f64,
    },
}

/// Which principal moments of a [`Problem`] are equal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Symmetry {
    /// `J1 < J2 < J3`: paper 000's setting (resultant pipeline, special groups, circle method).
    Triaxial,
    /// Exactly two equal moments; `axis` (0-based) is the body axis of the distinct moment
    /// (`2` for `J1 = J2 < J3`, `0` for `J1 < J2 = J3`). Solved by the circle method alone.
    Axisymmetric {
        /// The symmetry axis `e_s` (0-based index).
        axis: usize,
    },
    /// `J1 = J2 = J3`: `alpha.J.gamma = 0` holds on the whole circle, a continuum.
    Spherical,
}

/// The validated problem: exact rationals with `0 < J1 <= J2 <= J3` and (nearly) unit `a`, `b`
/// (exactly unit when two moments are equal).
///
/// When `J`, `a` and `b` were all given as doubles ([`Number::Float`]) and are valid as given,
/// the problem keeps the doubles and builds their exact rational values (and the exact
/// `|v|^2` of an [`UnitStatus::Approximate`] vector) only on first use: the float filter reads
/// the doubles themselves, so an instance it certifies never builds a rational. The values are
/// the same either way (a double's rational is its exact binary value).
#[derive(Debug, Clone)]
pub struct Problem {
    j: Components,
    a: Components,
    b: Components,
    a_status: Status,
    b_status: Status,
}

/// Three exact components, or three doubles whose exact values are built on first use.
#[derive(Debug, Clone)]
struct Components {
    /// The doubles, when the components were given as doubles.
    floats: Option<[f64; 3]>,
    /// The exact values (always set when `floats` is `None`).
    exact: OnceLock<[Rational; 3]>,
}

impl Components {
    fn of_rationals(v: [Rational; 3]) -> Components {
        Components {
            floats: None,
            exact: OnceLock::from(v),
        }
    }
    fn of_floats(v: [f64; 3]) -> Components {
        Components {
            floats: Some(v),
            exact: OnceLock::new(),
        }
    }
    fn get(&self) -> &[Rational; 3] {
        self.exact.get_or_init(|| {
            let f = self.floats.expect("components without values");
            f.map(|x| f64_exact(x).expect("a validated double is finite"))
        })
    }
}

/// How a vector relates to the unit sphere: its kind at once, the [`UnitStatus`] (with the
/// exact `|v|^2` of an approximate vector given as doubles) on first use.
#[derive(Debug, Clone)]
struct Status {
    /// `UnitStatus::Approximate`.
    approximate: bool,
    /// `UnitStatus::Normalized`.
    normalized: bool,
    /// The status (set at once unless `approximate` for a vector given as doubles).
    status: OnceLock<UnitStatus>,
}

impl Status {
    fn of(status: UnitStatus) -> Status {
        Status {
            approximate: matches!(status, UnitStatus::Approximate { .. }),
            normalized: matches!(status, UnitStatus::Normalized { .. }),
            status: OnceLock::from(status),
        }
    }
    fn approximate_later() -> Status {
        Status {
            approximate: true,
            normalized: false,
            status: OnceLock::new(),
        }
    }
    fn get(&self, v: &Components) -> &UnitStatus {
        self.status.get_or_init(|| UnitStatus::Approximate {
            norm_squared: norm_squared(v.get()),
        })
    }
}

/// Equal when the exact values and statuses are equal (however they were given).
impl PartialEq for Problem {
    fn eq(&self, other: &Problem) -> bool {
        self.moments() == other.moments()
            && self.a() == other.a()
            && self.b() == other.b()
            && self.a_status() == other.a_status()
            && self.b_status() == other.b_status()
    }
}

fn resolve3(field: Field, v: &[Number; 3]) -> Result<([Rational; 3], bool), InputError> {
    let mut out: Vec<Rational> = Vec::with_capacity(3);
    let mut inexact = false;
    for (i, c) in v.iter().enumerate() {
        let (q, dec) = c.resolve().map_err(|e| InputError {
            kind: InputErrorKind::Parse,
            field,
            message: format!("component {} : {e}", i + 1).replace(" :", ":"),
        })?;
        inexact |= dec;
        out.push(q);
    }
    Ok((out.try_into().expect("3 components"), inexact))
}

/// The doubles of a vector given as three [`Number::Float`]s (the case that
/// [`UnitCheck::of_f64`] classifies without rationals), else `None`.
fn all_floats(v: &[Number; 3]) -> Option<[f64; 3]> {
    match v {
        [Number::Float(x), Number::Float(y), Number::Float(z)] => Some([*x, *y, *z]),
        _ => None,
    }
}

fn check_unit(
    field: Field,
    v: [Rational; 3],
    floats: Option<[f64; 3]>,
    inexact: bool,
    opts: InputOptions,
) -> Result<([Rational; 3], UnitStatus), InputError> {
    let name = match field {
        Field::A => "a",
        _ => "b",
    };
    // doubles: the same classification by integer arithmetic on their bits (v holds their
    // exact values), the rationals only when the fixed width does not suffice
    let check = floats
        .and_then(|f| UnitCheck::of_f64(&f))
        .unwrap_or_else(|| UnitCheck::of(&v));
    match check {
        UnitCheck::Exact => Ok((v, UnitStatus::Exact)),
        UnitCheck::WithinTolerance { norm_squared } if inexact && !opts.normalize => {
            Ok((v, UnitStatus::Approximate { norm_squared }))
        }
        UnitCheck::WithinTolerance { norm_squared } | UnitCheck::NotUnit { norm_squared } => {
            if opts.normalize {
                let n = normalize_unit_vector(&v).ok_or(InputError {
                    kind: InputErrorKind::NotUnit,
                    field,
                    message: format!("{name} is the zero vector and cannot be normalized"),
                })?;
                return Ok((
                    n.vector,
                    UnitStatus::Normalized {
                        deviation: n.deviation,
                    },
                ));
            }
            let n2 = crate::exact::format_significant(&norm_squared, 17);
            let rule = if inexact {
                "decimal or float components may deviate from |v|^2 = 1 by at most 1e-12"
            } else {
                "exact components (integers, fractions) must give |v|^2 = 1 exactly"
            };
            Err(InputError {
                kind: InputErrorKind::NotUnit,
                field,
                message: format!(
                    "{name} is not a unit vector: |{name}|^2 = {n2} (exactly {}); {rule}; use the normalize option (--normalize) to replace it by a nearby exact unit vector",
                    short(&norm_squared)
                ),
            })
        }
    }
}

fn short(q: &Rational) -> String {
    let s = q.to_string();
    if s.len() > 60 {
        format!("{}...", &s[..60])
    } else {
        s
    }
}

impl Problem {
    /// Validates `J`, `a`, `b` given as user numbers.
    ///
    /// Errors (each names the field): a component that does not parse; a nonpositive moment;
    /// moments not increasing (the axes must be numbered so that `J1 <= J2 <= J3`); a
    /// vector that is not unit (exactly for integer/fraction input, within `1e-12` on `|v|^2`
    /// for decimal/float input; exactly when two moments are equal, a symmetric body, see
    /// [`Symmetry`]), unless `options.normalize` asks to replace it.
    ///
    /// ```
    /// use resultant_toolkit::gyrostat::{Problem, InputOptions};
    /// let p = Problem::from_numbers(
    ///     ["1", "2", "3"].map(Into::into),
    ///     ["2/7", "3/7", "6/7"].map(Into::into),
    ///     ["1/9", "4/9", "8/9"].map(Into::into),
    ///     InputOptions::default(),
    /// ).unwrap();
    /// assert!(p.is_exactly_unit());
    /// let err = Problem::from_numbers(
    ///     ["2", "1", "3"].map(Into::into),
    ///     ["2/7", "3/7", "6/7"].map(Into::into),
    ///     ["1/9", "4/9", "8/9"].map(Into::into),
    ///     InputOptions::default(),
    /// ).unwrap_err();
    /// assert_eq!(err.kind.as_str(), "moments_not_strictly_ordered");
    /// ```
    pub fn from_numbers(
        j: [Number; 3],
        a: [Number; 3],
        b: [Number; 3],
        options: InputOptions,
    ) -> Result<Problem, InputError> {
        if let (Some(jf), Some(af), Some(bf)) = (all_floats(&j), all_floats(&a), all_floats(&b)) {
            if let Some(p) = Problem::of_valid_floats(jf, af, bf, options) {
                return Ok(p);
            }
        }
        let (j, _) = resolve3(Field::J, &j)?;
        for (i, m) in j.iter().enumerate() {
            if *m <= 0u32 {
                return Err(InputError {
                    kind: InputErrorKind::NonpositiveMoment,
                    field: Field::J,
                    message: format!(
                        "moment J{} = {} is not positive; principal moments of inertia are > 0",
                        i + 1,
                        short(m)
                    ),
                });
            }
        }
        if !(j[0] <= j[1] && j[1] <= j[2]) {
            return Err(InputError {
                kind: InputErrorKind::MomentsNotStrictlyOrdered,
                field: Field::J,
                message: format!(
                    "moments ({}, {}, {}) are not increasing; number the body axes so that J1 <= J2 <= J3 (and permute a accordingly)",
                    short(&j[0]),
                    short(&j[1]),
                    short(&j[2])
                ),
            });
        }
        let (a_floats, b_floats) = (all_floats(&a), all_floats(&b));
        let (a, a_inexact) = resolve3(Field::A, &a)?;
        let (b, b_inexact) = resolve3(Field::B, &b)?;
        let (a, a_status) = check_unit(Field::A, a, a_floats, a_inexact, options)?;
        let (b, b_status) = check_unit(Field::B, b, b_floats, b_inexact, options)?;
        // a symmetric body is solved by the circle method alone (docs/theory.md, "Symmetric
        // bodies"), which needs exactly unit a and b
        if j[0] == j[1] || j[1] == j[2] {
            for (field, st) in [(Field::A, &a_status), (Field::B, &b_status)] {
                if let UnitStatus::Approximate { norm_squared } = st {
                    return Err(InputError {
                        kind: InputErrorKind::NotUnit,
                        field,
                        message: format!(
                            "{field} is not exactly a unit vector (|{field}|^2 = {}); a symmetric body (equal moments) is solved only for exactly unit a and b; use the normalize option (--normalize) to replace it by a nearby exact unit vector",
                            crate::exact::format_significant(norm_squared, 17)
                        ),
                    });
                }
            }
        }
        Ok(Problem {
            j: Components::of_rationals(j),
            a: Components::of_rationals(a),
            b: Components::of_rationals(b),
            a_status: Status::of(a_status),
            b_status: Status::of(b_status),
        })
    }

    /// [`Problem::from_numbers`] for inputs given as doubles that are valid as given, without
    /// building a rational: finite, `0 < J1 <= J2 <= J3` (the order of doubles is the order of
    /// their exact values), `a`, `b` classified exactly by [`UnitCheck::of_f64`]'s integer
    /// arithmetic as exactly unit, or within the float tolerance when `options.normalize` is
    /// off, and exactly unit when two moments are equal. `None` for anything else (every
    /// error, every replacement, every case `of_f64` leaves to the rationals): the general
    /// path then gives the same answer or error as before. On success the problem equals the
    /// general path's: the same exact values, the same statuses.
    fn of_valid_floats(
        j: [f64; 3],
        a: [f64; 3],
        b: [f64; 3],
        options: InputOptions,
    ) -> Option<Problem> {
        if !j.iter().chain(&a).chain(&b).all(|x| x.is_finite()) {
            return None;
        }
        if !(j[0] > 0.0 && j[1] > 0.0 && j[2] > 0.0 && j[0] <= j[1] && j[1] <= j[2]) {
            return None;
        }
        let approximate = |v: &[f64; 3]| match UnitCheck::class_of_f64(v)? {
            UnitClass::Exact => Some(false),
            UnitClass::WithinTolerance if !options.normalize => Some(true),
            _ => None,
        };
        let (a_approx, b_approx) = (approximate(&a)?, approximate(&b)?);
        if (j[0] == j[1] || j[1] == j[2]) && (a_approx || b_approx) {
            return None;
        }
        let status = |approx: bool| {
            if approx {
                Status::approximate_later()
            } else {
                Status::of(UnitStatus::Exact)
            }
        };
        Some(Problem {
            j: Components::of_floats(j),
            a: Components::of_floats(a),
            b: Components::of_floats(b),
            a_status: status(a_approx),
            b_status: status(b_approx),
        })
    }

    /// Validates exact rational inputs (no float tolerance applies).
    pub fn new(
        j: [Rational; 3],
        a: [Rational; 3],
        b: [Rational; 3],
    ) -> Result<Problem, InputError> {
        Self::from_numbers(
            j.map(Number::Exact),
            a.map(Number::Exact),
            b.map(Number::Exact),
            InputOptions::default(),
        )
    }

    /// The principal moments `(J1, J2, J3)`.
    pub fn moments(&self) -> &[Rational; 3] {
        self.j.get()
    }
    /// The body-fixed vector `a`.
    pub fn a(&self) -> &[Rational; 3] {
        self.a.get()
    }
    /// The orbital-frame vector `b = (a_alpha, a_beta, a_gamma)`.
    pub fn b(&self) -> &[Rational; 3] {
        self.b.get()
    }
    /// `J`, `a`, `b` as the doubles they were given as, when all nine were given as doubles
    /// (their exact values are [`Problem::moments`], [`Problem::a`], [`Problem::b`]).
    pub(crate) fn float_inputs(&self) -> Option<[[f64; 3]; 3]> {
        Some([self.j.floats?, self.a.floats?, self.b.floats?])
    }
    /// The sign (-1, 0, 1) of `b_i` (0-based), without building a rational when `b` was given
    /// as doubles.
    pub(crate) fn b_sign(&self, i: usize) -> i8 {
        match self.b.floats {
            Some(f) => i8::from(f[i] > 0.0) - i8::from(f[i] < 0.0),
            None => {
                let q = &self.b()[i];
                i8::from(*q > 0u32) - i8::from(*q < 0u32)
            }
        }
    }
    /// How `a` relates to the unit sphere.
    pub fn a_status(&self) -> &UnitStatus {
        self.a_status.get(&self.a)
    }
    /// How `b` relates to the unit sphere.
    pub fn b_status(&self) -> &UnitStatus {
        self.b_status.get(&self.b)
    }
    /// Whether `a` and `b` were replaced by exact unit vectors (`UnitStatus::Normalized`),
    /// without building a status.
    pub(crate) fn normalized(&self) -> [bool; 2] {
        [self.a_status.normalized, self.b_status.normalized]
    }
    /// `true` iff `|a|^2 = |b|^2 = 1` exactly (then `R` splits into two quartics).
    pub fn is_exactly_unit(&self) -> bool {
        !self.a_status.approximate && !self.b_status.approximate
    }
    /// The symmetry of the body: which moments are equal.
    pub fn symmetry(&self) -> Symmetry {
        let (e01, e12) = match self.j.floats {
            // doubles are equal iff their exact values are
            Some(j) => (j[0] == j[1], j[1] == j[2]),
            None => {
                let j = self.moments();
                (j[0] == j[1], j[1] == j[2])
            }
        };
        match (e01, e12) {
            (false, false) => Symmetry::Triaxial,
            (true, false) => Symmetry::Axisymmetric { axis: 2 },
            (false, true) => Symmetry::Axisymmetric { axis: 0 },
            (true, true) => Symmetry::Spherical,
        }
    }
    /// `J21 = (J2 - J1)/(J3 - J1)` (for a spherical body, where it is `0/0`: 0).
    pub fn j21(&self) -> Rational {
        let j = self.moments();
        if j[0] == j[2] {
            return Rational::from(0u32);
        }
        (&j[1] - &j[0]) / (&j[2] - &j[0])
    }
    /// `J32 = (J3 - J2)/(J3 - J1)` (`= 1 - J21`; for a spherical body: 1).
    pub fn j32(&self) -> Rational {
        let j = self.moments();
        if j[0] == j[2] {
            return Rational::from(1u32);
        }
        (&j[2] - &j[1]) / (&j[2] - &j[0])
    }
    /// The same problem with `a` replaced by `a` (of the same exact `|a|^2`, e.g. `a` rotated
    /// exactly): the unit status of the old `a` is kept.
    pub(crate) fn with_a(mut self, a: [Rational; 3]) -> Problem {
        let status = self.a_status().clone();
        self.a = Components::of_rationals(a);
        self.a_status = Status::of(status);
        self
    }
    /// The mirror problem, with `b' = (a_alpha, -a_beta, a_gamma)`.
    pub fn mirror(&self) -> Problem {
        let mut m = self.clone();
        m.b = match self.b.floats {
            Some([x, y, z]) => Components::of_floats([x, -y, z]),
            None => {
                let mut v = self.b().clone();
                v[1] = -v[1].clone();
                Components::of_rationals(v)
            }
        };
        // |b'|^2 = |b|^2: the status stays (an unbuilt one is built from b' alike)
        m
    }
}
