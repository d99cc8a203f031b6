//! Polynomials: dense univariate over any ring ([`UPoly`], with [`ZPoly`] and [`QPoly`] for
//! `Z[x]` and `Q[x]`), sparse multivariate over `Q` with named variables, printing and parsing.

mod dense;
mod dense_z;
pub mod latex;
pub(crate) mod modular;
pub mod multi;
pub mod parse;
pub mod print;
mod ring;

pub use dense::UPoly;
pub(crate) use dense_z::{coprime_mod_test, squarefree_mod_test};
pub use dense_z::{split, QPoly, ZPoly};
pub use multi::{is_valid_variable_name, MPoly, MPolyError, Term, MAX_EXPONENT};
pub use parse::{
    parse_mpoly, parse_qpoly, parse_zpoly, PolyParseError, MAX_COEFF_DIGITS, MAX_INPUT_CHARS,
    MAX_NESTING, MAX_PARSE_DEGREE, MAX_PRODUCT_WORK, MAX_TOTAL_WORK,
};
pub use print::{latex_var_name, JsonPolyError, JsonTerm};
pub use ring::Ring;
