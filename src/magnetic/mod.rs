//! Paper 001 (Ogarkova & Khentov, 1979): magneto-gravitational stabilisation of a triaxial,
//! nearly spherical satellite on a circular orbit, with certified answers.
//!
//! | concern | module | guarantee |
//! |---|---|---|
//! | averaged dipole field (0.3), cone angle `nu(I)`, `rho0`, `theta0` | [`geometry`](mod@geometry) | enclosure |
//! | averaged force function (1.2)-(1.3), equations (1.4), integral (1.5), Jacobian | [`force`] | enclosure; exact derivatives by dual numbers ([`scalar`]) |
//! | regimes: linear systems (2.3)-(2.6), the exact regime at `eps != 0`, `L0` (2.1), polar orbit | [`regimes`] | enclosure; roots certified by sign change |
//! | characteristic polynomial (3.1), stability verdict, condition (3.2) | [`stability`] | "stable" / "unstable" / "undecided", certified |
//! | the limit `eps -> 0` of the cubic: the paper's own order, where (3.2) and the exact criterion coincide | [`leading`] | certified verdict for all small `|eps|` of a sign |
//! | the same at 256 bits for points double precision leaves undecided | [`precise`], [`crate::interval::fixed`] | enclosure |
//! | Lyapunov stability by the integral (1.5) (the bundle (3.3)), Sylvester's criterion | [`lyapunov`](fn@lyapunov) | certified definiteness |
//! | polar orbit `I = 90`: the chart `(rho1, Sigma1)` of (2.7)-(2.8), regimes, stability | [`polar`] | enclosure; certified verdicts |
//! | stability intervals in `I`, the paper's printed intervals | [`intervals`] | ends certified, pinned to `tol` |
//! | resonance parameter `beta`, resonance-zone width | [`resonance`] | enclosure |
//! | figures: `delta1(I)`, `delta4(I)`, `beta(I)`, stability intervals | [`plot`] | float renderings of enclosures |
//!
//! Units and normalisation: `A = 1`, `omega0 = 1`, `eps = (A - C)/A` signed (its sign is the sign
//! of `A - C`), `B = A (1 - delta1 eps)`, `C = A (1 - eps)`. The averaged equations are the
//! paper's; the regimes at leading order in `eps` are the paper's linear systems, and for
//! `eps != 0` the exact equilibria of those averaged equations. See `docs/magnetic.md` for the
//! derivations and the comparison with the paper.
//!
//! ```
//! use resultant_toolkit::magnetic::{characteristic, regime, System, Verdict};
//! let r = regime(System::S23, 50.0, 0.0, -0.01).unwrap();   // A < C, eps = -0.01
//! let cp = characteristic(&r).unwrap();
//! assert!(matches!(cp.verdict, Verdict::Stable | Verdict::Unstable(_) | Verdict::Undecided(_)));
//! ```

pub mod bigfix;
pub mod force;
pub mod geometry;
pub mod intervals;
pub mod leading;
pub mod lyapunov;
#[cfg(feature = "plot")]
pub mod plot;
pub mod polar;
pub mod precise;
pub mod regimes;
pub mod resonance;
/// The number types of the model (moved to [`crate::interval::scalar`]; this path is kept).
pub use crate::interval::scalar;
pub mod stability;

pub use force::{integral, jacobian, rhs, scaled_force, ModelParams};
pub use geometry::{geometry, nu, nu_deg, Geometry};
pub use intervals::{
    classify, classify_detail, stability_intervals, Criterion, End, IntervalOptions, PointClass,
    SignAC, StabilityInterval, PAPER_INTERVALS,
};
pub use leading::{
    classify_leading_detail, leading_characteristic, stability_intervals_leading, LeadingCharPoly,
};
pub use lyapunov::{lyapunov, sylvester, Definiteness, LyapunovReport, LyapunovVerdict};
pub use precise::{precise_characteristic, PreciseCharPoly};
pub use regimes::{leading_order_regime, polar_regime_exists, regime, Regime, System};
pub use resonance::{beta, resonance_width};
pub use stability::{characteristic, condition_3_2, decide_cubic, CharPoly, Verdict};

use thiserror::Error;

/// Errors of the magnetic module; each names the offending input and the reason.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum MagneticError {
    /// The inclination is outside the domain of the non-polar regimes.
    #[error("inclination I = {value} degrees: {reason}")]
    Inclination {
        /// The value given.
        value: f64,
        /// Why it is rejected.
        reason: &'static str,
    },
    /// A parameter is out of range.
    #[error("parameter {name} = {value}: {reason}")]
    Parameter {
        /// The parameter's name.
        name: &'static str,
        /// The value given.
        value: f64,
        /// Why it is rejected.
        reason: &'static str,
    },
    /// An unknown system name.
    #[error("unknown system {value:?}: expected 2.3, 2.4, 2.5 or 2.6")]
    UnknownSystem {
        /// The name given.
        value: String,
    },
    /// No regime exists (or none could be certified) for these parameters.
    #[error("no regime: {reason}")]
    NoRegime {
        /// Why.
        reason: &'static str,
    },
    /// A quantity needed a sign that the enclosures could not decide.
    #[error("undecided at this precision: {what}")]
    Undecided {
        /// The quantity.
        what: &'static str,
    },
    /// The Jacobian's diagonal blocks should vanish at a regime and do not (an internal check).
    #[error("Jacobian entry ({row}, {col}) = {value} should vanish at a regime")]
    Structure {
        /// Row (state index).
        row: usize,
        /// Column (state index).
        col: usize,
        /// Its midpoint.
        value: f64,
    },
}
