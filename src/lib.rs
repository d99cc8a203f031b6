//! # resultant-toolkit
//!
//! Certified symbolic-numeric algebra for satellite attitude dynamics.
//!
//! The crate is layered as a pipeline; each layer only uses the ones above it:
//!
//! | module | what it holds | guarantee |
//! |---|---|---|
//! | [`exact`] | exact integers and rationals, parsing of user numbers, unit vectors | exact |
//! | [`interval`] | `f64` intervals with outward rounding, elementary functions | enclosure |
//! | [`poly`] | dense univariate and sparse multivariate polynomials, printing and parsing | exact |
//! | [`resultant`] | Sylvester/Bareiss resultants, subresultant PRS | exact |
//! | [`roots`] | Sturm and Sturm-Habicht sequences, Tarski queries, Descartes/VCA isolation, real algebraic numbers | exact counts, isolating intervals |
//! | [`ode`] | Runge-Kutta and Adams-Moulton integrators | float, error-controlled |
//! | [`plot`] | PNG/SVG figures | - |
//! | [`gyrostat`] | paper 000: uniaxial equilibria of a gyrostat on a circular orbit | certified counts, orientations with residuals |
//! | [`magnetic`] | paper 001: magneto-gravitational stabilisation regimes and their stability | certified or "undecided" |
//! | [`rotation`] | paper 002: averaged fast rotation with drag | float, error-controlled |
#![warn(missing_docs)]

pub mod error;
pub mod exact;
pub mod gyrostat;
pub mod interval;
pub mod magnetic;
#[cfg(feature = "nalgebra")]
pub mod nalgebra_interop;
pub mod ode;
#[cfg(feature = "plot")]
pub mod plot;
pub mod poly;
pub mod resultant;
pub mod roots;
pub mod rotation;
