//! Exact numbers: the integer and rational types of the whole crate, parsing of user-supplied
//! numbers, and exact unit-vector checks.
//!
//! The big-number types are [malachite]'s `Integer`, `Natural` and `Rational` (LGPL-3.0). They are
//! re-exported from here and nowhere else, so a swap of the big-number backend touches this module
//! only.

mod convert;
mod decimal;
mod decimal_fast;
mod parse;
pub(crate) mod qsqrt;
mod rational_interval;
pub mod serde_rational;
mod unit;

pub use convert::{
    dyadic_to_f64, f64_exact, rational_to_f64_bracket, rational_to_f64_ceil, rational_to_f64_floor,
    rational_to_f64_nearest,
};
pub(crate) use decimal::layout;
pub use decimal::{certified_significant, format_significant};
pub use decimal_fast::{
    certified_significant_dd, certified_significant_f64, certified_significant_fast,
    decimal_of_enclosure, format_significant_f64, format_significant_fast, push_integer,
};
pub(crate) use decimal_fast::{certified_significant_dd_parts, Rounded};
pub use malachite::{Integer, Natural, Rational};

/// The big-number backend's arithmetic, conversion and rounding traits that the rest of the
/// crate uses on [`Integer`], [`Natural`] and [`Rational`] (re-exported from malachite here
/// and nowhere else; `tests/exact_backend_boundary.rs` checks that no other module names
/// malachite). Import them as `crate::exact::traits::Name`.
pub mod traits {
    pub use malachite::base::num::arithmetic::traits::{
        Abs, AddMulAssign, Ceiling, CeilingRoot, CheckedSqrt, DivExact, DivRound, DivisibleBy,
        ExtendedGcd, Floor, FloorRoot, FloorSqrt, Gcd, IsPowerOf2, Lcm, Mod, Pow, RoundToMultiple,
        ShrRound, Sign, SubMulAssign, UnsignedAbs,
    };
    pub use malachite::base::num::comparison::traits::OrdAbs;
    pub use malachite::base::num::conversion::traits::{ExactFrom, RoundingFrom};
    pub use malachite::base::num::logic::traits::SignificantBits;
    pub use malachite::base::rounding_modes::RoundingMode;
    pub use malachite::rational::rational::arithmetic::traits::SimplestRationalInInterval;
}
pub use parse::{parse_number, NumberError, MAX_DECIMAL_EXPONENT, MAX_NUMBER_CHARS};
pub use rational_interval::RationalInterval;
pub(crate) use unit::odd_decomposition;
pub(crate) use unit::UnitClass;
pub use unit::{norm_squared, normalize_unit_vector, Normalized, UnitCheck, FLOAT_UNIT_TOLERANCE};

#[cfg(feature = "num")]
pub mod num_interop;

/// Exact `n / d` from machine integers. Panics only if `d == 0` (a programming error, never
/// reachable from user input).
///
/// ```
/// use resultant_toolkit::exact::ratio;
/// assert_eq!(ratio(6, 8).to_string(), "3/4");
/// ```
pub fn ratio(n: i64, d: i64) -> Rational {
    assert!(d != 0, "ratio: zero denominator");
    Rational::from_integers(Integer::from(n), Integer::from(d))
}
