//! Typed errors of the algebraic core.
//!
//! Every fallible operation of the library returns one of these; none of them panics on input that
//! can reach the library from outside.

use thiserror::Error;

/// An error of the exact polynomial core.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum AlgebraError {
    /// A division by the zero number or the zero polynomial was requested.
    #[error("division by zero: {context}")]
    DivisionByZero {
        /// What was being divided.
        context: &'static str,
    },
    /// An operation needs a nonzero polynomial and got the zero polynomial.
    #[error("the zero polynomial is not allowed here: {context}")]
    ZeroPolynomial {
        /// What needed the nonzero polynomial.
        context: &'static str,
    },
    /// The formal degree given for a polynomial is below its actual degree.
    #[error("formal degree {formal} is below the actual degree {actual}")]
    FormalDegreeTooSmall {
        /// The formal degree requested.
        formal: usize,
        /// The actual degree of the polynomial.
        actual: usize,
    },
    /// An exact division did not come out exact.
    #[error("inexact division: {context}")]
    InexactDivision {
        /// What was being divided.
        context: &'static str,
    },
    /// An interval given as `[lo, hi]` has `lo > hi`.
    #[error("empty interval: the lower end {lo} exceeds the upper end {hi}")]
    EmptyInterval {
        /// Lower end as written.
        lo: String,
        /// Upper end as written.
        hi: String,
    },
    /// A polynomial is not square-free where a square-free one is required.
    #[error("the polynomial is not square-free: {context}")]
    NotSquareFree {
        /// Where a square-free polynomial was needed.
        context: &'static str,
    },
    /// A size limit protecting against runaway input was exceeded.
    #[error("limit exceeded: {what} is {value}, the limit is {limit}")]
    LimitExceeded {
        /// The quantity that is too large.
        what: &'static str,
        /// Its value.
        value: usize,
        /// The documented limit.
        limit: usize,
    },
}
