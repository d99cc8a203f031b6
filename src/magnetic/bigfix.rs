//! The 256-bit certified interval type of the high-precision path: moved to the number layer
//! as [`crate::interval::fixed`] (precision as a const parameter); this path is kept for
//! compatibility.
//!
//! ```
//! use resultant_toolkit::magnetic::bigfix::{Fx, PREC};
//! assert_eq!(PREC, 256);
//! assert!(Fx::pi().width_log2() < -250.0);
//! ```

pub use crate::interval::fixed::{Fixed, Fx, FX_PREC as PREC};
