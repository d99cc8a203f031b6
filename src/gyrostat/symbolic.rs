//! `F1`, `F2` and `R = Res_x(F1, F2)` with symbolic coefficients: the coefficients the paper
//! does not print.

use super::input::Problem;
use crate::exact::Rational;
use crate::poly::{parse_mpoly, MPoly, QPoly};
use crate::resultant::resultant_quadratics;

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
            Moments::J21J32 | Moments::J21 => (
                "a_gamma^2*(1 + y^2 + J21^2*x^2*y^2) - (a1 + a2*y - a3*J21*x*y)^2",
                "a_alpha^2*(1 + x^2 + J32^2*x^2*y^2) - (a3 + a2*x - a1*J32*x*y)^2",
            ),
            Moments::J123 => (
                "a_gamma^2*((J3 - J1)^2*(1 + y^2) + (J2 - J1)^2*x^2*y^2) - ((J3 - J1)*(a1 + a2*y) - a3*(J2 - J1)*x*y)^2",
                "a_alpha^2*((J3 - J1)^2*(1 + x^2) + (J3 - J2)^2*x^2*y^2) - ((J3 - J1)*(a3 + a2*x) - a1*(J3 - J2)*x*y)^2",
            ),
        };
        let mut f1 = parse_mpoly(f1).expect("valid formula");
        let mut f2 = parse_mpoly(f2).expect("valid formula");
        if moments == Moments::J21 {
            let j32 = parse_mpoly("1 - J21").expect("valid formula");
            f1 = f1.subs("J32", &j32).expect("small degrees");
            f2 = f2.subs("J32", &j32).expect("small degrees");
        }
        let r = resultant_quadratics(&f1.to_univariate("x"), &f2.to_univariate("x"));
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
