//! The exact path's certified counts (resultant, circle method, special groups): what
//! [`Problem::counts`](super::super::Problem::counts) falls back to when the float filter
//! declines.

use super::super::circle::Circle;
use super::super::input::{Problem, Symmetry};
use super::super::roots_bridge::isolate;
use super::{Counts, Realises, SolveOptions};
use crate::exact::Rational;

impl Problem {
    /// Certified counts by exact arithmetic only (the filter off). For exactly unit inputs the
    /// orientation counts come from the circle method for `b` and for the mirror (complete in
    /// every branch); otherwise from the resultant pipeline with the sign of `a.beta` decided
    /// on enclosures.
    pub fn counts_exact(&self) -> Counts {
        if self.symmetry() != Symmetry::Triaxial {
            // equal moments: no R (`real_roots: None`); the input is exactly unit (validated)
            // and the circle method is complete (docs/theory.md, "Symmetric bodies")
            return self.circle_counts(None);
        }
        // R over Z and its isolated real roots (`system::exact_counts`)
        let exact = super::super::system::exact_counts::ExactCounts::new(self);
        let real_roots = exact.real_roots();
        if self.is_exactly_unit() {
            return self.circle_counts(real_roots);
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

impl Problem {
    /// The counts of the circle method, complete for exactly unit inputs: the orientations for
    /// `b` and for the mirror (the same circle when `a_beta = 0`), with `real_roots` as given.
    fn circle_counts(&self, real_roots: Option<usize>) -> Counts {
        let (nb, cont_b) = circle_count(self);
        let (nm, cont_m) = if self.b()[1] == 0u32 {
            (nb, cont_b)
        } else {
            circle_count(&self.mirror())
        };
        Counts {
            real_roots,
            orientations_b: nb,
            orientations_mirror: nm,
            continuum: cont_b || cont_m,
        }
    }
}
