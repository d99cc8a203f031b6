//! [`RootInterval`]: the isolating interval of one real root with dyadic ends, the common
//! result type of the isolation algorithms (Sturm bisection, Descartes/VCA, the float filter)
//! and its exact refinement.

use super::dyadic::{dyadic_to_rational, sign_dyadic};
use super::refine::{refine_cell, Refined};
use super::RootError;
use crate::exact::{Integer, Rational};
use crate::poly::ZPoly;

/// An isolating interval of one real root of a square-free integer polynomial, with dyadic ends.
///
/// Either *exact*: the root is the dyadic rational `c / 2^k` itself (a degenerate interval
/// `[r, r]`); or a *cell*: the root is the only root of the polynomial in the open interval
/// `(c / 2^k, (c + 1) / 2^k)`, and neither end is a root, so the polynomial takes opposite
/// nonzero signs at the two ends and the closed interval isolates the root too.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct RootInterval {
    pub(super) c: Integer,
    pub(super) k: i64,
    pub(super) exact: bool,
}

impl RootInterval {
    pub(crate) fn cell(c: Integer, k: i64) -> Self {
        RootInterval { c, k, exact: false }
    }

    pub(crate) fn exact(c: Integer, k: i64) -> Self {
        RootInterval { c, k, exact: true }
    }

    /// The cell or point for `-x`.
    pub(crate) fn mirrored(self) -> Self {
        if self.exact {
            RootInterval::exact(-self.c, self.k)
        } else {
            RootInterval::cell(-self.c - Integer::from(1), self.k)
        }
    }

    pub(crate) fn parts(&self) -> (&Integer, i64, bool) {
        (&self.c, self.k, self.exact)
    }

    /// The lower end (equal to the root for an exact root).
    pub fn lo(&self) -> Rational {
        dyadic_to_rational(&self.c, self.k)
    }

    /// The upper end (equal to the root for an exact root).
    pub fn hi(&self) -> Rational {
        if self.exact {
            self.lo()
        } else {
            dyadic_to_rational(&(&self.c + Integer::from(1)), self.k)
        }
    }

    /// `true` if the root is known exactly (`lo == hi`).
    pub fn is_exact(&self) -> bool {
        self.exact
    }

    /// The exact root, if known.
    pub fn exact_value(&self) -> Option<Rational> {
        self.exact.then(|| self.lo())
    }

    /// `-log2` of the width: the width is `2^(-k)` for a cell (`None` for an exact root).
    pub fn width_log2_neg(&self) -> Option<i64> {
        (!self.exact).then_some(self.k)
    }

    /// Refines the interval of a root of the square-free `p` until its width is at most
    /// `2^(-bits)` (an exact root is left as it is).
    ///
    /// Abbott's quadratic interval refinement (secant point rounded to a grid of `N` cells; on
    /// success `N <- N^2`, on failure a bisection and `N <- sqrt N`); every new interval is
    /// certified by exact signs at its ends, and a root hit exactly becomes an exact root.
    /// Errors with [`RootError::NotIsolating`] if `p` does not change sign on the interval.
    ///
    /// ```
    /// use resultant_toolkit::poly::ZPoly;
    /// use resultant_toolkit::exact::Rational;
    /// use resultant_toolkit::roots::{isolate_real_roots, IsolationMethod};
    /// let p = ZPoly::from_i64s(&[-2, 0, 1]);
    /// let mut roots = isolate_real_roots(&p, IsolationMethod::Descartes).unwrap();
    /// roots[1].refine(&p, 100).unwrap();
    /// let (lo, hi) = (roots[1].lo(), roots[1].hi());
    /// assert!(&hi - &lo <= Rational::from(1) >> 100u64);
    /// assert!(&lo * &lo < 2 && &hi * &hi > 2);
    /// ```
    pub fn refine(&mut self, p: &ZPoly, bits: i64) -> Result<(), RootError> {
        if self.exact || self.k >= bits {
            return Ok(());
        }
        let a = p.coeffs();
        let s_lo = sign_dyadic(a, &self.c, self.k);
        let s_hi = sign_dyadic(a, &(&self.c + Integer::from(1)), self.k);
        if s_lo == 0 || s_hi == 0 || s_lo == s_hi {
            return Err(RootError::NotIsolating {
                lo: self.lo().to_string(),
                hi: self.hi().to_string(),
                count: if s_lo == 0 || s_hi == 0 { 1 } else { 0 },
            });
        }
        match refine_cell(a, self.c.clone(), self.k, s_lo, bits) {
            Refined::Cell(c, k) => {
                self.c = c;
                self.k = k;
            }
            Refined::Exact(c, k) => {
                self.c = c;
                self.k = k;
                self.exact = true;
            }
        }
        Ok(())
    }

    /// Refines until the width is at most `2^(-bits)` times the smaller absolute value of the
    /// two ends (a relative precision of `bits` bits; the interval never contains 0).
    pub fn refine_relative(&mut self, p: &ZPoly, bits: u64) -> Result<(), RootError> {
        loop {
            if self.exact {
                return Ok(());
            }
            // smaller |end| numerator: c for c >= 0, |c + 1| for c < 0
            let m = if self.c >= 0 {
                super::dyadic::bits(&self.c)
            } else {
                super::dyadic::bits(&(&self.c + Integer::from(1)))
            };
            if m > bits {
                return Ok(());
            }
            let extra = if m == 0 {
                bits as i64 + 1
            } else {
                (bits + 1 - m) as i64
            };
            self.refine(p, self.k + extra)?;
        }
    }
}
