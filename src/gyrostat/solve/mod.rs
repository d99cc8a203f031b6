//! The certified pipeline: counts and every orientation, by the resultant branch (primary) and
//! the circle method (complete for exactly unit inputs; the cross-check), one file per stage:
//!
//! - `types`: the result types ([`Orientation`], [`Counts`], [`RootOfR`], ...);
//! - `counts`: [`Problem::counts_exact`] (the filter-first [`Problem::counts`] is in
//!   `gyrostat::solution`, above both paths);
//! - `resultant_pipeline`: group 5, the real roots of `R` and their reconstruction;
//! - `special`: groups 1-4, solved exactly in `Q(sqrt d)`;
//! - `circle_branch`: the circle method (exactly unit inputs);
//! - `orientations`: [`Problem::orientations`], the three branches together.
//!
//! [`Problem::counts`]: super::Problem::counts
//! [`Problem::counts_exact`]: super::Problem::counts_exact
//! [`Problem::orientations`]: super::Problem::orientations

mod circle_branch;
mod counts;
mod orientations;
mod resultant_pipeline;
mod special;
mod types;

pub(crate) use resultant_pipeline::GenericRootContext;
pub use types::{Branch, Counts, Orientation, Realises, RootKind, RootOfR, SolveOptions};

/// The point interval `[q, q]`.
fn ipoint(q: &crate::exact::Rational) -> crate::exact::RationalInterval {
    crate::exact::RationalInterval::point(q.clone())
}
