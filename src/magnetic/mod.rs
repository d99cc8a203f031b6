//! Paper 001 (Ogarkova & Khentov, 1979): magneto-gravitational stabilisation of a triaxial,
//! nearly spherical satellite on a circular orbit, with certified answers.
//!
//! | concern | file (items re-exported here) | guarantee |
//! |---|---|---|
//! | averaged dipole field (0.3), cone angle `nu(I)`, `rho0`, `theta0` | `geometry.rs` | enclosure |
//! | averaged force function (1.2)-(1.3), equations (1.4), integral (1.5), Jacobian | `force.rs` | enclosure; exact derivatives by dual numbers ([`crate::interval::scalar`]) |
//! | regimes: linear systems (2.3)-(2.6), the exact regime at `eps != 0`, `L0` (2.1), polar orbit | `regimes.rs` | enclosure; roots certified by sign change |
//! | characteristic polynomial (3.1), stability verdict, condition (3.2) | `stability.rs` | "stable" / "unstable" / "undecided", certified |
//! | the limit `eps -> 0` of the cubic: the paper's own order, where (3.2) and the exact criterion coincide | `leading.rs` | certified verdict for all small `|eps|` of a sign |
//! | the same at 256 bits for points double precision leaves undecided | `precise.rs`, [`crate::interval::fixed`] | enclosure |
//! | Lyapunov stability by the integral (1.5) (the bundle (3.3)), Sylvester's criterion | `lyapunov.rs` | certified definiteness |
//! | polar orbit `I = 90`: the chart `(rho1, Sigma1)` of (2.7)-(2.8), regimes, stability | `polar.rs` | enclosure; certified verdicts |
//! | stability intervals in `I`, the paper's printed intervals | `intervals.rs` | ends certified, pinned to `tol` |
//! | resonance parameter `beta`, resonance-zone width | `resonance.rs` | enclosure |
//! | figures: `delta1(I)`, `delta4(I)`, `beta(I)`, stability intervals | `plot::magnetic` (feature `plot`) | float renderings of enclosures |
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

mod force;
mod geometry;
mod intervals;
mod leading;
mod lyapunov;
mod polar;
mod precise;
mod regimes;
mod resonance;
mod stability;

pub use force::{
    angles_of, force, force_gradient, integral, integral_hessian, integral_kinetic_part, jacobian,
    rhs, rhs_from_gradient, scaled_force, scaled_force_gradient, scaled_force_hessian, ModelParams,
    ANGLE_NAMES, STATE_NAMES,
};
pub use geometry::{averaged_field, deg_to_rad, geometry, nu, nu_deg, tan_nu_printed, Geometry};
pub use intervals::{
    classify, classify_detail, deg_min, stability_intervals, Criterion, End, IntervalOptions,
    PaperIntervals, PointClass, SignAC, StabilityInterval, PAPER_INTERVALS,
};
pub use leading::{
    classify_leading_detail, leading_characteristic, leading_coefficients,
    stability_intervals_leading, LeadingCharPoly,
};
pub use lyapunov::{
    lyapunov, lyapunov_from_hessian, sylvester, Definiteness, LyapunovReport, LyapunovVerdict,
    ORDER,
};
pub use polar::{
    faddeev_leverrier, geometric_force, geometric_parts, polar_characteristic, polar_integral,
    polar_jacobian, polar_lyapunov, polar_regime, polar_rhs, printed_polar_parts, Chart,
    PolarCharPoly, PolarRegime,
};
pub use precise::{precise_characteristic, PreciseCharPoly};
pub use regimes::{
    derived_conditions, derived_system, l0, leading_order_regime, model_params,
    polar_regime_exists, printed_system, regime, regime_angles, LinearEquation, Regime, System,
    MAX_EPS, NONPHYSICAL,
};
pub use resonance::{beta, resonance_width};
pub use stability::{
    characteristic, coefficients_from_blocks, condition_3_2, condition_3_2_with,
    cubic_discriminant, decide_cubic, decide_cubic_with, paper_a, paper_coefficients, CharPoly,
    Verdict, X_IDX, Y_IDX,
};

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
