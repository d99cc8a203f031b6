//! Every isolated orientation of a case: the resultant pipeline, the special groups, and (for
//! exactly unit inputs) the circle method's orientations that neither found.

use super::super::input::Problem;
use super::{Orientation, Realises, RootOfR, SolveOptions};
use crate::exact::RationalInterval;

impl Problem {
    /// Every isolated orientation realising `b` or its mirror: first those of the resultant
    /// pipeline (group 5, [`Branch::Generic`], by increasing `y`), then those of the special
    /// groups 1-4 ([`Problem::special_orientations`], solved exactly), then (exactly unit
    /// inputs) the circle-method orientations found by neither ([`Branch::Circle`], or a
    /// group label if the exact test on the circle puts them in one). The second value flags
    /// a continuum of equilibria.
    pub fn orientations(&self, options: &SolveOptions) -> (Vec<Orientation>, bool) {
        let (list, continuum, _) = self.orientations_and_roots(options);
        (list, continuum)
    }

    /// [`Problem::orientations`], together with the real roots of `R` as the resultant
    /// pipeline classified them ([`Problem::resultant_pipeline`]), from one pass.
    pub fn orientations_and_roots(
        &self,
        options: &SolveOptions,
    ) -> (Vec<Orientation>, bool, Vec<RootOfR>) {
        let (mut list, roots) = self.resultant_pipeline(options);
        // groups 1-4 have alpha3 = 0 or gamma1 = 0: never among the generic ones
        let (mut special, mut continuum) = self.special_orientations(options);
        list.append(&mut special);
        if self.is_exactly_unit() {
            let (cb, cont_b) = self.circle_orientations(options);
            let mirror = self.mirror();
            let (cm, cont_m) = if self.b()[1] == 0u32 {
                (Vec::new(), false)
            } else {
                mirror.circle_orientations(options)
            };
            continuum = continuum || cont_b || cont_m;
            let cm: Vec<Orientation> = cm
                .into_iter()
                .map(|mut o| {
                    o.realises = Realises::Mirror;
                    // residuals are against the original b: recompute a.beta sign independently
                    o
                })
                .collect();
            for c in cb.into_iter().chain(cm) {
                let known = list.iter().any(|g| same_orientation(g, &c));
                if !known {
                    list.push(c);
                }
            }
        }
        (list, continuum, roots)
    }
}

fn intervals_meet(a: &RationalInterval, b: &RationalInterval) -> bool {
    !(a.hi < b.lo || b.hi < a.lo)
}

fn same_orientation(g: &Orientation, c: &Orientation) -> bool {
    let compatible =
        g.realises == c.realises || g.realises == Realises::Both || c.realises == Realises::Both;
    compatible
        && (0..3).all(|i| {
            intervals_meet(&g.alpha[i], &c.alpha[i]) && intervals_meet(&g.gamma[i], &c.gamma[i])
        })
}
