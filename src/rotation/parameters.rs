//! The satellite, the parameters `chi`, `N` of equation (7) (exact for rational inputs), and the
//! relation (5) between `k^2`, `G` and `T`.

use super::RotationError;
use crate::exact::{parse_number, Rational};

/// A dynamically asymmetric rigid satellite: principal moments of inertia `a1 > a2 > a3 > 0`
/// (the paper's `A_1, A_2, A_3`) and the drag matrix `drag[i][j] = I_{ij}` of the resisting
/// torque `L^r = -I omega` in the body frame, all in the paper's dimensionless units
/// (`A~_i = A_i Omega_0 / G_0`, `eps^2 I~_{ij} = I_{ij} / G_0`).
///
/// Only the diagonal `I_11, I_22, I_33` enters the averaged equations (the off-diagonal terms
/// average out); the unaveraged model ([`super::unaveraged`]) uses the whole matrix.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Satellite {
    /// Largest moment of inertia `A_1`.
    pub a1: f64,
    /// Middle moment of inertia `A_2`.
    pub a2: f64,
    /// Smallest moment of inertia `A_3`.
    pub a3: f64,
    /// Drag matrix `I_{ij}` (body frame).
    pub drag: [[f64; 3]; 3],
}

impl Satellite {
    /// A satellite with a diagonal drag matrix `diag(i11, i22, i33)`, validated.
    ///
    /// ```
    /// use resultant_toolkit::rotation::Satellite;
    /// let s = Satellite::with_diagonal_drag([3.2, 2.6, 1.67], [2.322, 1.31, 1.425]).unwrap();
    /// assert!((s.chi().unwrap() + 4.474294708311065).abs() < 1e-12);
    /// assert!(Satellite::with_diagonal_drag([2.6, 3.2, 1.67], [1.0, 1.0, 1.0]).is_err());
    /// ```
    pub fn with_diagonal_drag(a: [f64; 3], diag: [f64; 3]) -> Result<Self, RotationError> {
        let mut drag = [[0.0; 3]; 3];
        for i in 0..3 {
            drag[i][i] = diag[i];
        }
        let s = Satellite {
            a1: a[0],
            a2: a[1],
            a3: a[2],
            drag,
        };
        s.validate()?;
        Ok(s)
    }

    /// The paper's first case: `A = (3.2, 2.6, 1.67)`, `I = diag(2.322, 1.31, 1.425)` (`chi < -3`).
    pub fn paper_case_1() -> Self {
        Self::with_diagonal_drag([3.2, 2.6, 1.67], [2.322, 1.31, 1.425]).expect("valid preset")
    }

    /// The paper's second case: `A = (3.2, 2.6, 1.67)`, `I = diag(0.919, 5.228, 1.666)` (`chi > 0`).
    pub fn paper_case_2() -> Self {
        Self::with_diagonal_drag([3.2, 2.6, 1.67], [0.919, 5.228, 1.666]).expect("valid preset")
    }

    /// Checks `a1 > a2 > a3 > 0` (all finite), and that the drag matrix is finite with
    /// non-negative diagonal, not all zero.
    ///
    /// The monotone decrease of `G` and `T` proved in the paper needs `I_ii > 0` for at least
    /// one `i` (it holds for any non-negative diagonal that is not zero).
    pub fn validate(&self) -> Result<(), RotationError> {
        let a = [self.a1, self.a2, self.a3];
        if a.iter().any(|v| !v.is_finite()) {
            return Err(RotationError::Inertia {
                reason: "moments of inertia must be finite".into(),
            });
        }
        if !(self.a1 > self.a2 && self.a2 > self.a3 && self.a3 > 0.0) {
            return Err(RotationError::Inertia {
                reason: format!(
                    "need A1 > A2 > A3 > 0 (dynamically asymmetric, ordered), got ({}, {}, {})",
                    self.a1, self.a2, self.a3
                ),
            });
        }
        if self.drag.iter().flatten().any(|v| !v.is_finite()) {
            return Err(RotationError::Drag {
                reason: "drag coefficients must be finite".into(),
            });
        }
        let d = self.diag();
        if d.iter().any(|&v| v < 0.0) {
            return Err(RotationError::Drag {
                reason: format!("diagonal drag coefficients must be >= 0, got {d:?}"),
            });
        }
        if d.iter().all(|&v| v == 0.0) {
            return Err(RotationError::Drag {
                reason: "diagonal drag coefficients are all zero".into(),
            });
        }
        Ok(())
    }

    /// The diagonal `(I_11, I_22, I_33)`.
    pub fn diag(&self) -> [f64; 3] {
        [self.drag[0][0], self.drag[1][1], self.drag[2][2]]
    }

    /// The two coefficients of the `k^2` equation in a division-free form:
    /// `c = 1/N = (I33 A1 - I11 A3)/(A1 A3)` and
    /// `c chi = (2 I22 A1 A3 - I11 A2 A3 - I33 A1 A2)/(A1 A2 A3)`, so that
    /// `dk^2/dtau = (c - c chi)(1 - k^2) - [(c - c chi) + (c + c chi) k^2] E/K`.
    /// This form stays finite when `I33 A1 = I11 A3` (where `chi` and `N` are infinite).
    pub fn k2_coefficients(&self) -> (f64, f64) {
        let [i1, i2, i3] = self.diag();
        let (a1, a2, a3) = (self.a1, self.a2, self.a3);
        let c = (i3 * a1 - i1 * a3) / (a1 * a3);
        let cchi = (2.0 * i2 * a1 * a3 - i1 * a2 * a3 - i3 * a1 * a2) / (a1 * a2 * a3);
        (c, cchi)
    }

    /// `chi` of (7), `(2 I22 A1 A3 - I11 A2 A3 - I33 A1 A2) / ((I33 A1 - I11 A3) A2)`, in `f64`;
    /// `None` when the denominator vanishes. For the exact value use [`chi_n_exact`].
    pub fn chi(&self) -> Option<f64> {
        let [i1, i2, i3] = self.diag();
        let den = (i3 * self.a1 - i1 * self.a3) * self.a2;
        if den == 0.0 {
            return None;
        }
        Some((2.0 * i2 * self.a1 * self.a3 - i1 * self.a2 * self.a3 - i3 * self.a1 * self.a2) / den)
    }

    /// `N = A1 A3 / (I33 A1 - I11 A3)` of (7) (the time scale of the `k^2` evolution, in units of
    /// slow time `tau`); `None` when the denominator vanishes.
    pub fn n(&self) -> Option<f64> {
        let [i1, _, i3] = self.diag();
        let den = i3 * self.a1 - i1 * self.a3;
        if den == 0.0 {
            return None;
        }
        Some(self.a1 * self.a3 / den)
    }

    /// `R(k) = A1 (A2 - A3) + A3 (A1 - A2) k^2` of (6).
    pub fn r_of(&self, k2: f64) -> f64 {
        self.a1 * (self.a2 - self.a3) + self.a3 * (self.a1 - self.a2) * k2
    }

    /// `S(k) = A2 - A3 + (A1 - A2) k^2` of (6).
    pub fn s_of(&self, k2: f64) -> f64 {
        self.a2 - self.a3 + (self.a1 - self.a2) * k2
    }

    /// `k^2` from `G` and `T` by (5):
    /// `k^2 = (A2 - A3)(2 T A1 - G^2) / ((A1 - A2)(G^2 - 2 T A3))`.
    ///
    /// It lies in `[0, 1]` exactly when `2 T A2 <= G^2 <= 2 T A1` (motions about the `A1` axis).
    pub fn k2_from_gt(&self, g: f64, t: f64) -> f64 {
        let g2 = g * g;
        (self.a2 - self.a3) * (2.0 * t * self.a1 - g2)
            / ((self.a1 - self.a2) * (g2 - 2.0 * t * self.a3))
    }

    /// `T` from `G` and `k^2`, solving (5): `T = G^2 S(k) / (2 R(k))`.
    ///
    /// ```
    /// use resultant_toolkit::rotation::Satellite;
    /// let s = Satellite::paper_case_1();
    /// let t = s.t_from_k2(1.0, 0.99);
    /// assert!((s.k2_from_gt(1.0, t) - 0.99).abs() < 1e-14);
    /// ```
    pub fn t_from_k2(&self, g: f64, k2: f64) -> f64 {
        g * g * self.s_of(k2) / (2.0 * self.r_of(k2))
    }
}

/// `chi` and `N` of (7) and `T(0)` of (5) as exact rationals.
#[derive(Debug, Clone, PartialEq)]
pub struct ExactParameters {
    /// `chi`, or `None` if `I33 A1 = I11 A3`.
    pub chi: Option<Rational>,
    /// `N`, or `None` if `I33 A1 = I11 A3`.
    pub n: Option<Rational>,
    /// `T(0) = G(0)^2 S(k(0)) / (2 R(k(0)))`, when `G(0)` and `k^2(0)` were given.
    pub t0: Option<Rational>,
}

/// `chi` and `N` of (7) in exact rational arithmetic from `A = (A1, A2, A3)` and the drag
/// diagonal `(I11, I22, I33)`. Exact.
///
/// ```
/// use resultant_toolkit::exact::parse_number;
/// use resultant_toolkit::rotation::chi_n_exact;
/// let q = |s: &str| parse_number(s).unwrap();
/// let p = chi_n_exact(&[q("3.2"), q("2.6"), q("1.67")], &[q("2.322"), q("1.31"), q("1.425")]);
/// assert_eq!(p.chi.unwrap().to_string(), "-1984211/443469");
/// ```
pub fn chi_n_exact(a: &[Rational; 3], diag: &[Rational; 3]) -> ExactParameters {
    let [a1, a2, a3] = a;
    let [i1, i2, i3] = diag;
    let two = Rational::from(2u32);
    let den_n = i3 * a1 - i1 * a3;
    if den_n == 0u32 {
        return ExactParameters {
            chi: None,
            n: None,
            t0: None,
        };
    }
    let num = &two * i2 * a1 * a3 - i1 * a2 * a3 - i3 * a1 * a2;
    let chi = num / (&den_n * a2);
    let n = a1 * a3 / den_n;
    ExactParameters {
        chi: Some(chi),
        n: Some(n),
        t0: None,
    }
}

/// `T = G^2 S(k) / (2 R(k))` from (5) in exact arithmetic; `None` if `R(k) = 0`.
pub fn t_from_k2_exact(a: &[Rational; 3], g: &Rational, k2: &Rational) -> Option<Rational> {
    let [a1, a2, a3] = a;
    let r = a1 * (a2 - a3) + a3 * (a1 - a2) * k2;
    if r == 0u32 {
        return None;
    }
    let s = a2 - a3 + (a1 - a2) * k2;
    Some(g * g * s / (Rational::from(2u32) * r))
}

/// Parses the inputs as exact numbers (`"3.2"`, `"16/5"`, `"1e-3"`) and computes
/// [`ExactParameters`], with `T(0)` from `g0` and `k2_0` if given.
///
/// Errors name the field: [`RotationError::Number`].
///
/// ```
/// use resultant_toolkit::rotation::exact_parameters_from_strings;
/// let p = exact_parameters_from_strings(
///     ["3.2", "2.6", "1.67"], ["0.919", "5.228", "1.666"], Some(("1", "0.99"))).unwrap();
/// assert_eq!(p.chi.unwrap().to_string(), "19012723/4935411");
/// ```
pub fn exact_parameters_from_strings(
    a: [&str; 3],
    diag: [&str; 3],
    g0_k2: Option<(&str, &str)>,
) -> Result<ExactParameters, RotationError> {
    let names_a = ["A1", "A2", "A3"];
    let names_i = ["I11", "I22", "I33"];
    let parse = |field: &str, s: &str| {
        parse_number(s).map_err(|source| RotationError::Number {
            field: field.to_string(),
            source,
        })
    };
    let av = [
        parse(names_a[0], a[0])?,
        parse(names_a[1], a[1])?,
        parse(names_a[2], a[2])?,
    ];
    let iv = [
        parse(names_i[0], diag[0])?,
        parse(names_i[1], diag[1])?,
        parse(names_i[2], diag[2])?,
    ];
    let mut p = chi_n_exact(&av, &iv);
    if let Some((g, k2)) = g0_k2 {
        let g = parse("G", g)?;
        let k2 = parse("k2", k2)?;
        p.t0 = t_from_k2_exact(&av, &g, &k2);
    }
    Ok(p)
}
