//! The certified counts: the float filter first, the exact path (resultant, circle method,
//! special groups) whenever it declines.

use super::super::circle::Circle;
use super::super::input::{Problem, Symmetry};
use super::super::roots_bridge::isolate;
use super::{Counts, Realises, SolveOptions};
use crate::exact::Rational;

impl Problem {
    /// Certified counts (see [`Counts`]): the float filter
    /// ([`filtered_counts`](super::super::filtered_counts)) first, the exact path
    /// ([`Problem::counts_exact`]) whenever the filter declines. Both are proofs and give the
    /// same answer; the filter only changes the speed.
    ///
    /// Cost: a few microseconds when the filter answers (`cargo bench --bench filter`; about
    /// 5 us per line of `count --batch` on `float53` inputs, parsing included); the exact path
    /// (resultant, square-free part, exact root isolation, signs at the roots) is tens to
    /// hundreds of microseconds for short rationals. Errors and panics: none for a validated
    /// [`Problem`].
    ///
    /// # Examples
    ///
    /// ```
    /// use resultant_toolkit::gyrostat::{InputOptions, Problem};
    /// let p = Problem::from_numbers(["1", "2", "3"].map(Into::into), ["2/7", "3/7", "6/7"].map(Into::into),
    ///     ["1/9", "4/9", "8/9"].map(Into::into), InputOptions::default()).unwrap();
    /// let c = p.counts();
    /// assert_eq!((c.real_roots, c.orientations_b, c.orientations_mirror), (Some(4), 2, 2));
    /// assert_eq!(c, p.counts_exact());
    /// ```
    pub fn counts(&self) -> Counts {
        self.counts_traced().0
    }

    /// [`Problem::counts`], together with the reason the float filter declined (`None` when
    /// the filter answered, `Some(reason)` when the exact path did).
    pub fn counts_traced(&self) -> (Counts, Option<super::super::FilterFailure>) {
        match super::super::filtered_counts(self) {
            Ok(c) => (c, None),
            Err(why) => (self.counts_exact(), Some(why)),
        }
    }

    /// Certified counts by exact arithmetic only (the filter off). For exactly unit inputs the
    /// orientation counts come from the circle method for `b` and for the mirror (complete in
    /// every branch); otherwise from the resultant pipeline with the sign of `a.beta` decided
    /// on enclosures.
    pub fn counts_exact(&self) -> Counts {
        if self.symmetry() != Symmetry::Triaxial {
            // equal moments: no R (`real_roots: None`); the input is exactly unit (validated)
            // and the circle method is complete (docs/theory.md, "Symmetric bodies")
            let (nb, cont_b) = circle_count(self);
            let (nm, cont_m) = if self.b()[1] == 0u32 {
                (nb, cont_b)
            } else {
                circle_count(&self.mirror())
            };
            return Counts {
                real_roots: None,
                orientations_b: nb,
                orientations_mirror: nm,
                continuum: cont_b || cont_m,
            };
        }
        // R over Z and its isolated real roots (`system::exact_counts`)
        let exact = super::super::system::exact_counts::ExactCounts::new(self);
        let real_roots = exact.real_roots();
        if self.is_exactly_unit() {
            let (nb, cont_b) = circle_count(self);
            let (nm, cont_m) = if self.b()[1] == 0u32 {
                (nb, cont_b)
            } else {
                circle_count(&self.mirror())
            };
            return Counts {
                real_roots,
                orientations_b: nb,
                orientations_mirror: nm,
                continuum: cont_b || cont_m,
            };
        }
        // not exactly unit: the sign of a.beta at every root of R decides the pointing; the
        // shortcut decides it without reconstructing orientations, else the full pipeline;
        // the special groups 1-4 (alpha3 = 0 or gamma1 = 0) are solved directly
        let opts = SolveOptions {
            k_beta: Rational::from(0u32),
            bits: 64,
        };
        let (mut nb, mut nm) = exact.generic_orientation_counts(self).unwrap_or_else(|| {
            let list = self.generic_orientations(&opts);
            (
                list.iter()
                    .filter(|o| o.realises != Realises::Mirror)
                    .count(),
                list.iter().filter(|o| o.realises != Realises::B).count(),
            )
        });
        for o in self.special_orientations(&opts).0 {
            nb += usize::from(o.realises != Realises::Mirror);
            nm += usize::from(o.realises != Realises::B);
        }
        Counts {
            real_roots,
            orientations_b: nb,
            orientations_mirror: nm,
            continuum: false,
        }
    }
}

/// The number of orientations on the circle of `problem` (real roots of the quartic on the
/// projective line), and whether the circle is a continuum.
fn circle_count(problem: &Problem) -> (usize, bool) {
    let Ok(circle) = Circle::new(problem) else {
        return (0, false);
    };
    if circle.is_continuum() {
        return (0, true);
    }
    let g = circle.quartic().to_primitive_zpoly();
    let finite = if g.degree().unwrap_or(0) > 0 {
        isolate(&g.squarefree_part()).len()
    } else {
        0
    };
    (finite + usize::from(circle.infinity_is_root()), false)
}
