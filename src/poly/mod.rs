//! Polynomials: dense univariate over any ring ([`UPoly`], with [`ZPoly`] and [`QPoly`] for
//! `Z[x]` and `Q[x]`), sparse multivariate over `Q` with named variables, printing and parsing.

mod dense;
mod dense_z;
mod ring;

pub use dense::UPoly;
pub use dense_z::{split, QPoly, ZPoly};
pub use ring::Ring;
