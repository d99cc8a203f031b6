//! The reduced system of the generic branch: `F1`, `F2` and `R(y) = Res_x(F1, F2)` for given
//! numbers (exact rationals).
//!
//! With `x = alpha2/alpha3`, `y = gamma2/gamma1` (the paper's `gamma21`) and
//! `J21 = (J2-J1)/(J3-J1)`, `J32 = (J3-J2)/(J3-J1)`:
//!
//! ```text
//! F1 = a_gamma^2 (1 + y^2 + (J21 x y)^2) - (a1 + a2 y - a3 J21 x y)^2      (|gamma| = 1)
//! F2 = a_alpha^2 (1 + x^2 + (J32 x y)^2) - (a3 + a2 x - a1 J32 x y)^2      (|alpha| = 1)
//! ```
//!
//! Both are quadratics in `x` with coefficients in `Q[y]`; `R` is their resultant with formal
//! degrees (2, 2), of degree at most 8 in `y`.

use super::input::Problem;
use crate::exact::Rational;
use crate::poly::{QPoly, UPoly, ZPoly};
use crate::resultant::{first_subresultant_quadratics, resultant_quadratics};

/// A polynomial in `x` whose coefficients are polynomials in `y`.
pub type XYPoly = UPoly<QPoly>;

fn q(v: &[Rational]) -> QPoly {
    QPoly::new(v.to_vec())
}

/// The generic-branch system of a problem, instantiated exactly.
#[derive(Debug, Clone)]
pub struct ReducedSystem {
    /// `F1` as a quadratic in `x` over `Q[y]` (the condition `|gamma| = 1`).
    pub f1: XYPoly,
    /// `F2` as a quadratic in `x` over `Q[y]` (the condition `|alpha| = 1`).
    pub f2: XYPoly,
}

impl ReducedSystem {
    /// Builds `F1` and `F2` for a validated problem.
    ///
    /// Coefficients in `x` (each a polynomial in `y`):
    /// `F1 = J21^2 (a_gamma^2 - a3^2) y^2 x^2 + 2 a3 J21 y (a1 + a2 y) x + a_gamma^2 (1 + y^2) - (a1 + a2 y)^2`,
    /// `F2 = (a_alpha^2 (1 + J32^2 y^2) - (a2 - a1 J32 y)^2) x^2 - 2 a3 (a2 - a1 J32 y) x + a_alpha^2 - a3^2`.
    pub fn new(p: &Problem) -> ReducedSystem {
        let [a1, a2, a3] = p.a().clone();
        let [aa, _, ag] = p.b().clone();
        let (j21, j32) = (p.j21(), p.j32());
        let zero = Rational::from(0u32);
        let two = Rational::from(2u32);
        let ag2 = &ag * &ag;
        let aa2 = &aa * &aa;
        // F1 coefficients
        let f1_x2 = q(&[zero.clone(), zero.clone(), &j21 * &j21 * (&ag2 - &a3 * &a3)]);
        let f1_x1 = q(&[
            zero.clone(),
            &two * &a3 * &j21 * &a1,
            &two * &a3 * &j21 * &a2,
        ]);
        let f1_x0 = q(&[&ag2 - &a1 * &a1, -(&two * &a1 * &a2), &ag2 - &a2 * &a2]);
        // F2 coefficients: u = a2 - a1 J32 y
        let f2_x2 = q(&[
            &aa2 - &a2 * &a2,
            &two * &a1 * &a2 * &j32,
            (&aa2 - &a1 * &a1) * &j32 * &j32,
        ]);
        let f2_x1 = q(&[-(&two * &a3 * &a2), &two * &a3 * &a1 * &j32]);
        let f2_x0 = q(&[&aa2 - &a3 * &a3]);
        ReducedSystem {
            f1: UPoly::new(vec![f1_x0, f1_x1, f1_x2]),
            f2: UPoly::new(vec![f2_x0, f2_x1, f2_x2]),
        }
    }

    /// The coefficient `[C, B, A]` of `F = A x^2 + B x + C` (formal degree 2; zero
    /// polynomials where a coefficient vanishes).
    pub fn coefficients(f: &XYPoly) -> [QPoly; 3] {
        [f.coeff(0), f.coeff(1), f.coeff(2)]
    }

    /// `R(y) = Res_x(F1, F2)` with formal degrees (2, 2): `(A1 C2 - A2 C1)^2 - (A1 B2 - A2 B1)(B1 C2 - B2 C1)`.
    pub fn resultant(&self) -> QPoly {
        resultant_quadratics(&self.f1, &self.f2)
    }

    /// The first subresultant `S_1 = s11(y) x + s10(y)` with `s11 = A1 B2 - A2 B1`,
    /// `s10 = A1 C2 - A2 C1`; at a root `y*` of `R` with `s11(y*) != 0` the common root is
    /// `x* = -s10(y*)/s11(y*)`.
    pub fn first_subresultant(&self) -> (QPoly, QPoly) {
        first_subresultant_quadratics(&self.f1, &self.f2)
    }

    /// `F1(x, y)` and `F2(x, y)` at rationals.
    pub fn eval(&self, x: &Rational, y: &Rational) -> (Rational, Rational) {
        let ev = |f: &XYPoly| f.map(|c| c.eval(y)).eval(x);
        (ev(&self.f1), ev(&self.f2))
    }
}

/// `R` as the primitive integer polynomial with positive leading coefficient (same roots).
pub fn primitive_resultant(r: &QPoly) -> ZPoly {
    r.to_primitive_zpoly()
}
