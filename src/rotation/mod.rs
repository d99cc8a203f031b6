//! Paper 002 (A. L. Rachinskaya, "Fast rotation of a satellite in a resisting medium on a
//! circular orbit"): the averaged evolution of a fast-spinning, dynamically asymmetric satellite
//! (`A1 > A2 > A3`) under gravity-gradient and drag torques.
//!
//! * [`elliptic`]: complete elliptic integrals `K(k)`, `E(k)` (modulus convention, Carlson and
//!   AGM twins) and `W(k)/k^2`.
//! * [`parameters`]: the [`Satellite`], `chi` and `N` of (7) (exact rationals for rational
//!   inputs: [`chi_n_exact`]), and (5) between `k^2`, `G`, `T`.
//! * [`averaged`]: the averaged system (9) in slow time `tau` with three [`NuMode`]s, integrated
//!   by [`evolve`] (implicit Adams-Moulton with Newton corrector by default).
//! * [`unaveraged`]: the full rigid body, to validate the averaging.
//!
//! Guarantees: `chi`, `N`, `T(0)` are exact when computed from rationals; the trajectories are
//! floats with local error control (see [`crate::ode`]). See `docs/rotation.md` for the
//! derivations, the checks and the paper's misprints.
//!
//! ```
//! use resultant_toolkit::rotation::{evolve, EvolveOptions, Initial, Satellite};
//! let sat = Satellite::paper_case_1();
//! let ev = evolve(&sat, &Initial::paper(), &[0.0, 0.5, 1.0, 2.0, 5.0], &EvolveOptions::default())
//!     .unwrap();
//! // G and T decrease strictly
//! for w in ev.samples.windows(2) {
//!     assert!(w[1].g < w[0].g && w[1].t < w[0].t);
//! }
//! ```

pub mod averaged;
pub mod elliptic;
pub mod parameters;
pub mod unaveraged;

pub use averaged::{
    evolve, Evolution, EvolveOptions, Initial, Method, ModelStop, NuMode, Sample, StopReason,
};
pub use parameters::{
    chi_n_exact, exact_parameters_from_strings, t_from_k2_exact, ExactParameters, Satellite,
};

use crate::exact::NumberError;
use crate::ode::OdeError;
use thiserror::Error;

/// Why a rotation computation was refused or failed.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum RotationError {
    /// The moments of inertia are not `A1 > A2 > A3 > 0`.
    #[error("moments of inertia: {reason}")]
    Inertia {
        /// What is wrong.
        reason: String,
    },
    /// The drag matrix is not acceptable.
    #[error("drag matrix: {reason}")]
    Drag {
        /// What is wrong.
        reason: String,
    },
    /// An initial value or mode parameter is out of range.
    #[error("{field}: {reason}")]
    Initial {
        /// The field name (`G`, `k2`, `delta`, `lambda`, `eps`, `nu0`).
        field: &'static str,
        /// What is wrong.
        reason: String,
    },
    /// A number string could not be parsed.
    #[error("{field}: {source}")]
    Number {
        /// The field name.
        field: String,
        /// The parse error.
        source: NumberError,
    },
    /// The integrator failed.
    #[error("integration failed: {0}")]
    Ode(#[from] OdeError),
}
