//! `F1`, `F2` and `R = Res_x(F1, F2)` with symbolic coefficients: the coefficients the paper
//! does not print.

use super::input::Problem;
use crate::exact::Rational;
use crate::poly::{parse_mpoly, MPoly, QPoly};

/// `F1`, `F2` with `J21`, `J32` symbolic, expanded term by term (no parsing):
///
/// ```text
/// F1 = a_gamma^2 (1 + y^2 + J21^2 x^2 y^2) - (a1 + a2 y - a3 J21 x y)^2
///    = a_gamma^2 + a_gamma^2 y^2 + a_gamma^2 J21^2 x^2 y^2 - a1^2 - a2^2 y^2
///      - a3^2 J21^2 x^2 y^2 - 2 a1 a2 y + 2 a1 a3 J21 x y + 2 a2 a3 J21 x y^2,
/// F2 = a_alpha^2 (1 + x^2 + J32^2 x^2 y^2) - (a3 + a2 x - a1 J32 x y)^2
///    = a_alpha^2 + a_alpha^2 x^2 + a_alpha^2 J32^2 x^2 y^2 - a3^2 - a2^2 x^2
///      - a1^2 J32^2 x^2 y^2 - 2 a2 a3 x + 2 a1 a3 J32 x y + 2 a1 a2 J32 x^2 y
/// ```
///
/// (equal to the parsed formulas, checked in the tests).
fn quadrics_j21_j32() -> (MPoly, MPoly) {
    let t = |c: i64, pw: &[(&str, u32)]| -> (Vec<(String, u32)>, Rational) {
        (
            pw.iter().map(|(v, e)| (v.to_string(), *e)).collect(),
            Rational::from(c),
        )
    };
    let f1 = MPoly::from_terms([
        t(1, &[("a_gamma", 2)]),
        t(1, &[("a_gamma", 2), ("y", 2)]),
        t(1, &[("a_gamma", 2), ("J21", 2), ("x", 2), ("y", 2)]),
        t(-1, &[("a1", 2)]),
        t(-1, &[("a2", 2), ("y", 2)]),
        t(-1, &[("a3", 2), ("J21", 2), ("x", 2), ("y", 2)]),
        t(-2, &[("a1", 1), ("a2", 1), ("y", 1)]),
        t(2, &[("a1", 1), ("a3", 1), ("J21", 1), ("x", 1), ("y", 1)]),
        t(2, &[("a2", 1), ("a3", 1), ("J21", 1), ("x", 1), ("y", 2)]),
    ])
    .expect("valid terms");
    let f2 = MPoly::from_terms([
        t(1, &[("a_alpha", 2)]),
        t(1, &[("a_alpha", 2), ("x", 2)]),
        t(1, &[("a_alpha", 2), ("J32", 2), ("x", 2), ("y", 2)]),
        t(-1, &[("a3", 2)]),
        t(-1, &[("a2", 2), ("x", 2)]),
        t(-1, &[("a1", 2), ("J32", 2), ("x", 2), ("y", 2)]),
        t(-2, &[("a2", 1), ("a3", 1), ("x", 1)]),
        t(2, &[("a1", 1), ("a3", 1), ("J32", 1), ("x", 1), ("y", 1)]),
        t(2, &[("a1", 1), ("a2", 1), ("J32", 1), ("x", 2), ("y", 1)]),
    ])
    .expect("valid terms");
    (f1, f2)
}

/// `Res_x(f1, f2)` of two quadrics in `x` by the closed form
/// `(A1 C2 - A2 C1)^2 - (A1 B2 - A2 B1)(B1 C2 - B2 C1)`, each `P Q - R S` one fused sparse
/// product ([`MPoly::mul_sub`]).
fn resultant_two_quadratics(f1: &MPoly, f2: &MPoly) -> MPoly {
    // put both over one variable list, so that the x-coefficients share it
    let both = f1.add(f2);
    let zero = both.checked_mul(&MPoly::zero()).expect("zero product");
    let (f1, f2) = (f1.add(&zero), f2.add(&zero));
    let u1 = f1.to_univariate("x");
    let u2 = f2.to_univariate("x");
    let [c1, b1, a1] = [0, 1, 2].map(|i| u1.coeff(i));
    let [c2, b2, a2] = [0, 1, 2].map(|i| u2.coeff(i));
    let ms = |p: &MPoly, q: &MPoly, r: &MPoly, s: &MPoly| {
        MPoly::mul_sub(p, q, r, s).expect("degrees far below the limit")
    };
    let ab = ms(&a1, &b2, &a2, &b1);
    let ac = ms(&a1, &c2, &a2, &c1);
    let bc = ms(&b1, &c2, &b2, &c1);
    ms(&ac, &ac, &ab, &bc)
}

/// How the moments of inertia enter the symbolic polynomials.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Moments {
    /// `J21` and `J32` as independent symbols (the paper's form); `R` has 382 terms.
    J21J32,
    /// `J21` only, with `J32 = 1 - J21` substituted; `R` has 703 terms.
    J21,
    /// `J1, J2, J3`: `F1`, `F2` are multiplied by `(J3 - J1)^2` to stay polynomial, so `R` is
    /// multiplied by `(J3 - J1)^8`.
    J123,
}

impl Moments {
    /// `"j21-j32"`, `"j21"`, `"j123"` (the CLI names).
    pub fn as_str(self) -> &'static str {
        match self {
            Moments::J21J32 => "j21-j32",
            Moments::J21 => "j21",
            Moments::J123 => "j123",
        }
    }
}

/// The symbolic system: `F1`, `F2` in `Q[params][x, y]` and `R` in `Q[params][y]`.
#[derive(Debug, Clone)]
pub struct SymbolicSystem {
    /// How the moments appear.
    pub moments: Moments,
    /// `F1` (the condition `|gamma| = 1`).
    pub f1: MPoly,
    /// `F2` (the condition `|alpha| = 1`).
    pub f2: MPoly,
    /// `R(y) = Res_x(F1, F2)` with formal degrees (2, 2).
    pub r: MPoly,
}

impl SymbolicSystem {
    /// Builds `F1`, `F2` and `R` symbolically (exact; the resultant by the closed form for two
    /// quadratics, cross-checked in the tests against Bareiss elimination over `Q[params]`).
    ///
    /// ```
    /// use resultant_toolkit::gyrostat::{Moments, SymbolicSystem};
    /// let s = SymbolicSystem::new(Moments::J21J32);
    /// assert_eq!(s.r.term_count(), 382);
    /// let per_power: Vec<usize> = s.r_by_powers_of_y().iter().map(|c| c.term_count()).collect();
    /// assert_eq!(per_power, vec![9, 16, 52, 60, 108, 60, 52, 16, 9]);
    /// ```
    pub fn new(moments: Moments) -> SymbolicSystem {
        let (f1, f2) = match moments {
            Moments::J21J32 => quadrics_j21_j32(),
            Moments::J21 => {
                let (f1, f2) = quadrics_j21_j32();
                let j32 = parse_mpoly("1 - J21").expect("valid formula");
                (
                    f1.subs("J32", &j32).expect("small degrees"),
                    f2.subs("J32", &j32).expect("small degrees"),
                )
            }
            Moments::J123 => (
                parse_mpoly("a_gamma^2*((J3 - J1)^2*(1 + y^2) + (J2 - J1)^2*x^2*y^2) - ((J3 - J1)*(a1 + a2*y) - a3*(J2 - J1)*x*y)^2").expect("valid formula"),
                parse_mpoly("a_alpha^2*((J3 - J1)^2*(1 + x^2) + (J3 - J2)^2*x^2*y^2) - ((J3 - J1)*(a3 + a2*x) - a1*(J3 - J2)*x*y)^2").expect("valid formula"),
            ),
        };
        let r = resultant_two_quadratics(&f1, &f2);
        SymbolicSystem {
            moments,
            f1: f1.trimmed(),
            f2: f2.trimmed(),
            r: r.trimmed(),
        }
    }

    /// The coefficients of `R` by powers of `y`, `y^0` first (always 9 entries; zero
    /// polynomials where a power is absent).
    pub fn r_by_powers_of_y(&self) -> Vec<MPoly> {
        let u = self.r.to_univariate("y");
        (0..=8).map(|i| u.coeff(i)).collect()
    }

    /// The values of the parameters of `p`, named as in these polynomials.
    pub fn parameters(&self, p: &Problem) -> Vec<(&'static str, Rational)> {
        let [a1, a2, a3] = p.a().clone();
        let [aa, _, ag] = p.b().clone();
        let mut v = vec![
            ("a1", a1),
            ("a2", a2),
            ("a3", a3),
            ("a_alpha", aa),
            ("a_gamma", ag),
        ];
        match self.moments {
            Moments::J21J32 => {
                v.push(("J21", p.j21()));
                v.push(("J32", p.j32()));
            }
            Moments::J21 => v.push(("J21", p.j21())),
            Moments::J123 => {
                let j = p.moments().clone();
                v.push(("J1", j[0].clone()));
                v.push(("J2", j[1].clone()));
                v.push(("J3", j[2].clone()));
            }
        }
        v
    }

    /// `R` instantiated at the numbers of `p`, as a polynomial in `y`. For [`Moments::J123`]
    /// this is `(J3 - J1)^8` times the numeric resultant of [`Problem::resultant`].
    pub fn instantiate(&self, p: &Problem) -> QPoly {
        let vals = self.parameters(p);
        let refs: Vec<(&str, Rational)> = vals.iter().map(|(n, q)| (*n, q.clone())).collect();
        let r = self.r.eval_partial(&refs);
        r.to_qpoly("y").expect("only y is left")
    }

    /// `F1` and `F2` instantiated at the numbers of `p`, as polynomials in `x` and `y`.
    pub fn instantiate_system(&self, p: &Problem) -> (MPoly, MPoly) {
        let vals = self.parameters(p);
        let refs: Vec<(&str, Rational)> = vals.iter().map(|(n, q)| (*n, q.clone())).collect();
        (
            self.f1.eval_partial(&refs).trimmed(),
            self.f2.eval_partial(&refs).trimmed(),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::resultant::resultant_quadratics;

    #[test]
    fn direct_quadrics_and_fused_resultant_equal_the_previous_construction() {
        let (f1, f2) = quadrics_j21_j32();
        let p1 = parse_mpoly("a_gamma^2*(1 + y^2 + J21^2*x^2*y^2) - (a1 + a2*y - a3*J21*x*y)^2")
            .unwrap();
        let p2 = parse_mpoly("a_alpha^2*(1 + x^2 + J32^2*x^2*y^2) - (a3 + a2*x - a1*J32*x*y)^2")
            .unwrap();
        assert_eq!(f1.trimmed(), p1.trimmed());
        assert_eq!(f2.trimmed(), p2.trimmed());
        for m in [Moments::J21J32, Moments::J21, Moments::J123] {
            let s = SymbolicSystem::new(m);
            let old = resultant_quadratics(&s.f1.to_univariate("x"), &s.f2.to_univariate("x"));
            assert_eq!(s.r, old.trimmed(), "{m:?}");
        }
    }
}
