//! Certified counts of the real roots of `R` in regions of `y`: a user interval, and the
//! corrected region of the paper's condition (4).
//!
//! Condition (4) asks that the quadratic `F1(., y) = A1 x^2 + B1 x + C1` have real roots `x`:
//! its discriminant
//!
//! ```text
//! D(y) = B1^2 - 4 A1 C1 = 4 J21^2 a_gamma^2 y^2 (c y^2 + 2 a1 a2 y + a1^2 + a3^2 - a_gamma^2),
//! c = a2^2 + a3^2 - a_gamma^2          (the second form for exactly unit a)
//! ```
//!
//! must be `>= 0`. The paper prints `D` without the factor 4 and with `/a_gamma^2` in place of
//! `a_gamma^2`, and in the case `a_gamma^2 > a2^2 + a3^2` an empty interval (its `c < 0` swaps
//! the ends; it should read `(gamma21)_2 <= y <= (gamma21)_1`), see docs/errata.md. Here the
//! region is `{y : D(y) >= 0}` with `D` computed exactly from `F1` (so it is also right for
//! inputs that are not exactly unit), and the count is a sign count of `D` at the roots of the
//! square-free part of `R` by Tarski queries -- exact, no root is approximated.

use super::input::Problem;
use super::system::ReducedSystem;
use crate::poly::{QPoly, ZPoly};
use crate::roots::{count_real_roots, sign_counts, Interval};

impl Problem {
    /// `D(y) = disc_x F1 = B1^2 - 4 A1 C1`, exactly: condition (4) of the paper, corrected, is
    /// `D(y) >= 0` (see the module documentation of `gyrostat::regions` in docs/theory.md).
    ///
    /// ```
    /// use resultant_toolkit::gyrostat::{Problem, InputOptions};
    /// let p = Problem::from_numbers(["1", "2", "3"].map(Into::into), ["2/7", "3/7", "6/7"].map(Into::into),
    ///     ["1/9", "4/9", "8/9"].map(Into::into), InputOptions::default()).unwrap();
    /// assert_eq!(p.condition4_discriminant().degree(), Some(4));
    /// ```
    pub fn condition4_discriminant(&self) -> QPoly {
        let sys = self.system();
        let [c1, b1, a1] = ReducedSystem::coefficients(&sys.f1);
        b1.mul(&b1)
            .sub(&a1.mul(&c1).scale(&crate::exact::Rational::from(4u32)))
    }

    /// The square-free part of `R` over `Z`, or `None` when the resultant branch does not
    /// apply (a symmetric body, `a_alpha = 0`, `a_gamma = 0`, or `R = 0` identically).
    fn squarefree_resultant(&self) -> Option<ZPoly> {
        // the conditions of `resultant_branch_applies`, with R computed once
        if self.symmetry() != super::input::Symmetry::Triaxial
            || self.b()[0] == 0u32
            || self.b()[2] == 0u32
        {
            return None;
        }
        let r = self.resultant();
        (!r.is_zero()).then(|| r.to_primitive_zpoly().squarefree_part())
    }

    /// The number of distinct real roots of `R` in `interval` (open, closed or half-open ends
    /// as given; [`Interval::closed`] for `LO <= y <= HI`), exactly, by a Sturm sequence;
    /// `None` when the resultant branch does not apply.
    ///
    /// ```
    /// use resultant_toolkit::gyrostat::{Problem, InputOptions};
    /// use resultant_toolkit::roots::Interval;
    /// use resultant_toolkit::exact::ratio;
    /// let p = Problem::from_numbers(["1", "2", "3"].map(Into::into), ["2/7", "3/7", "6/7"].map(Into::into),
    ///     ["1/9", "4/9", "8/9"].map(Into::into), InputOptions::default()).unwrap();
    /// assert_eq!(p.real_roots_in(&Interval::real_line()), Some(4));
    /// let neg = Interval::new(resultant_toolkit::roots::Bound::Unbounded,
    ///     resultant_toolkit::roots::Bound::Open(ratio(0, 1))).unwrap();
    /// let pos = Interval::new(resultant_toolkit::roots::Bound::Closed(ratio(0, 1)),
    ///     resultant_toolkit::roots::Bound::Unbounded).unwrap();
    /// assert_eq!(p.real_roots_in(&neg).unwrap() + p.real_roots_in(&pos).unwrap(), 4);
    /// ```
    pub fn real_roots_in(&self, interval: &Interval) -> Option<usize> {
        let r = self.squarefree_resultant()?;
        count_real_roots(&r, interval).ok()
    }

    /// The number of distinct real roots `y*` of `R` inside the corrected region of condition
    /// (4), `D(y*) >= 0` ([`Problem::condition4_discriminant`]), exactly (Tarski queries);
    /// `None` when the resultant branch does not apply. For a square-free `R` every real root
    /// lies in the region; roots outside it are real roots of `R` whose common `x*` is non-real
    /// (F1, F2 proportional there).
    pub fn real_roots_in_condition4(&self) -> Option<usize> {
        let r = self.squarefree_resultant()?;
        if r.degree().unwrap_or(0) == 0 {
            return Some(0);
        }
        let d = self.condition4_discriminant();
        if d.is_zero() {
            // D = 0 identically: every y satisfies D >= 0
            return count_real_roots(&r, &Interval::real_line()).ok();
        }
        // a positive multiple of D over Z (same signs everywhere)
        let (dz, _) = d.to_zpoly_with_denominator();
        let c = sign_counts(&dz, &r, &Interval::real_line()).ok()?;
        Some(c.positive + c.zero)
    }
}
