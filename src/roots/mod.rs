//! Certified real roots of integer polynomials.
//!
//! Everything here is exact: counts are proved (Sturm's theorem, the Sturm-Habicht / signed
//! subresultant structure theorem, Descartes' rule of signs), isolating intervals have rational
//! (dyadic) ends whose signs were evaluated exactly, and every refinement step is certified by an
//! exact sign evaluation at the new ends. Nothing is computed in floating point except the
//! *choice* of a trial point in the quadratic interval refinement, which is then checked exactly.
//!
//! | concern | module item | method |
//! |---|---|---|
//! | interval semantics | [`Interval`], [`Bound`] | open / closed / unbounded ends |
//! | Sturm sequences | [`SturmSequence`], [`count_real_roots`] | primitive pseudo-remainders, `-prem` with positive multiplier |
//! | Sturm-Habicht | [`SignedSubresultants`], [`sturm_habicht_count`] | fraction-free signed subresultants, generalised permanences minus variations |
//! | Tarski queries | [`tarski_query`], [`sign_counts`], [`tarski_query_habicht`] | Sturm sequence of `(P, P'Q)`, or signed subresultants |
//! | Descartes | [`descartes_variations`], VCA inside [`isolate_real_roots`] | Vincent-Collins-Akritas bisection with Taylor shifts |
//! | isolation | [`isolate_real_roots`], [`IsolationMethod`] | Sturm bisection or VCA |
//! | refinement | [`RootInterval::refine`] | Abbott's quadratic interval refinement plus bisection |
//! | algebraic numbers | [`RealAlgebraic`] | square-free polynomial + isolating interval |
//! | **the entry point** | [`real_roots`], [`RootOptions`], [`Method`] | float filter (certified inclusion discs, `x^g -> z`) with exact fallback, or an exact method |
//! | reports | [`real_roots_report`] | roots of any `QPoly` in an interval, multiplicities, rounded values (exact VCA; the twin of [`real_roots`]) |
//!
//! The mathematics (theorems, interval semantics, proofs of the rounding guarantees) is written
//! out in `docs/roots.md`.

mod algebraic;
mod auto;
mod cells;
mod cluster;
mod dd_poly;
mod descartes;
mod dyadic;
mod filter;
mod habicht;
mod interval;
mod isolate;
mod limbs;
mod midrad;
mod refine;
mod report;
mod root_interval;
mod squarefree;
mod sturm;
mod substitute;
mod tarski;

pub use algebraic::RealAlgebraic;
pub use auto::{real_roots, Method, RealRoot, RealRoots, RootOptions, RootsInput};
pub use descartes::descartes_variations;
pub use filter::FilterStats;
pub use habicht::{
    pmv, sturm_habicht, sturm_habicht_count, tarski_query_habicht, SignedSubresultants,
};
pub use interval::{Bound, Interval};
pub(crate) use isolate::isolate_if_squarefree;
pub use isolate::{count_distinct_real_roots, isolate_real_roots, IsolationMethod};
pub(crate) use refine::{float_enclosure, FloatPoly};
pub use report::{
    real_roots_report, ReportedRoot, RootsReport, MAX_REPORT_COEFF_DIGITS, MAX_REPORT_DEGREE,
    MAX_REPORT_DIGITS,
};
pub use root_interval::RootInterval;
pub use sturm::{count_real_roots, SturmSequence};
pub use tarski::{sign_counts, tarski_query, SignCounts};

use crate::error::AlgebraError;
use thiserror::Error;

/// An error of the real-root layer.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum RootError {
    /// An error of the polynomial core (zero polynomial, empty interval, ...).
    #[error(transparent)]
    Algebra(#[from] AlgebraError),
    /// A constant polynomial was given where a polynomial of positive degree is needed.
    #[error("the polynomial {poly} is constant: {context}")]
    ConstantPolynomial {
        /// The offending polynomial, as text.
        poly: String,
        /// What needed a non-constant polynomial.
        context: &'static str,
    },
    /// An interval that should isolate exactly one root of a polynomial contains another number
    /// of roots.
    #[error("the interval [{lo}, {hi}] contains {count} distinct real roots of the polynomial, not exactly one")]
    NotIsolating {
        /// Lower end as written.
        lo: String,
        /// Upper end as written.
        hi: String,
        /// The proved number of distinct roots in the closed interval.
        count: usize,
    },
    /// An internal consistency check failed (a bug: please report the polynomial).
    #[error("internal error in the real-root layer: {what}")]
    Internal {
        /// What went wrong.
        what: &'static str,
    },
    /// A requested precision is outside the supported range.
    #[error("precision {value} is out of range: {reason}")]
    BadPrecision {
        /// The value asked for.
        value: u64,
        /// Why it is rejected.
        reason: &'static str,
    },
}

/// A diagnostic line on stderr when `ROOTS_DEBUG` is set (a development aid of the float
/// filter and its substitution path).
fn debug(what: &str) {
    if std::env::var_os("ROOTS_DEBUG").is_some() {
        eprintln!("roots filter: {what}");
    }
}
