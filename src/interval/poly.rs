//! Dense univariate polynomials with [`Interval`] coefficients.
//!
//! An [`IntervalPoly`] `[c_0, ..., c_n]` stands for every real polynomial `sum p_k x^k` with
//! `p_k` in `c_k`. Every operation returns an interval polynomial that contains the exact
//! result for every choice of the operands' polynomials (the inclusion property, inherited
//! coefficient by coefficient from [`Interval`]). This is how exact rational data are carried
//! into the float filter: build the coefficients' enclosures once, then compute.

use super::Interval;

/// A polynomial `c_0 + c_1 x + ... + c_n x^n` with interval coefficients (lowest degree first).
///
/// ```
/// use resultant_toolkit::interval::{Interval, IntervalPoly};
/// let p = IntervalPoly::new(vec![Interval::point(-2.0), Interval::point(0.0), Interval::point(1.0)]);
/// let v = p.eval(Interval::point(1.5)); // 1.5^2 - 2 = 0.25
/// assert!(v.contains(0.25));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct IntervalPoly {
    coeffs: Vec<Interval>,
}

impl IntervalPoly {
    /// The polynomial with these coefficients, lowest degree first. Trailing coefficients
    /// that are exactly `[0, 0]` are dropped (an interval that merely contains zero is kept:
    /// the degree is then only an upper bound).
    pub fn new(mut coeffs: Vec<Interval>) -> IntervalPoly {
        while coeffs.last().is_some_and(|c| c.lo == 0.0 && c.hi == 0.0) {
            coeffs.pop();
        }
        IntervalPoly { coeffs }
    }

    /// The zero polynomial.
    pub fn zero() -> IntervalPoly {
        IntervalPoly { coeffs: Vec::new() }
    }

    /// The coefficients, lowest degree first.
    pub fn coeffs(&self) -> &[Interval] {
        &self.coeffs
    }

    /// The coefficient of `x^k` (`[0, 0]` beyond the stored length).
    pub fn coeff(&self, k: usize) -> Interval {
        self.coeffs.get(k).copied().unwrap_or(Interval::point(0.0))
    }

    /// The formal degree (index of the last stored coefficient); `None` for zero.
    pub fn formal_degree(&self) -> Option<usize> {
        self.coeffs.len().checked_sub(1)
    }

    /// Sum.
    pub fn add(&self, other: &IntervalPoly) -> IntervalPoly {
        let n = self.coeffs.len().max(other.coeffs.len());
        IntervalPoly::new((0..n).map(|k| self.coeff(k) + other.coeff(k)).collect())
    }

    /// Difference.
    pub fn sub(&self, other: &IntervalPoly) -> IntervalPoly {
        let n = self.coeffs.len().max(other.coeffs.len());
        IntervalPoly::new((0..n).map(|k| self.coeff(k) - other.coeff(k)).collect())
    }

    /// Product (schoolbook convolution; each coefficient an enclosure of the exact sum).
    pub fn mul(&self, other: &IntervalPoly) -> IntervalPoly {
        if self.coeffs.is_empty() || other.coeffs.is_empty() {
            return IntervalPoly::zero();
        }
        let mut out = vec![Interval::point(0.0); self.coeffs.len() + other.coeffs.len() - 1];
        for (i, a) in self.coeffs.iter().enumerate() {
            for (j, b) in other.coeffs.iter().enumerate() {
                out[i + j] = out[i + j] + *a * *b;
            }
        }
        IntervalPoly::new(out)
    }

    /// The polynomial times an interval constant.
    pub fn scale(&self, c: Interval) -> IntervalPoly {
        IntervalPoly::new(self.coeffs.iter().map(|a| *a * c).collect())
    }

    /// Horner evaluation at an interval: an enclosure of `{p(x) : p in self, x in X}`.
    pub fn eval(&self, x: Interval) -> Interval {
        let mut acc = Interval::point(0.0);
        for c in self.coeffs.iter().rev() {
            acc = acc * x + *c;
        }
        acc
    }

    /// `true` iff some coefficient interval is infinite.
    pub fn has_infinite_coefficient(&self) -> bool {
        self.coeffs
            .iter()
            .any(|c| !c.lo.is_finite() || !c.hi.is_finite())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ip(v: &[f64]) -> IntervalPoly {
        IntervalPoly::new(v.iter().map(|&x| Interval::point(x)).collect())
    }

    #[test]
    fn product_encloses_the_exact_product() {
        let p = ip(&[1.0, 2.0]).mul(&ip(&[-3.0, 0.0, 1.0]));
        for (c, e) in p.coeffs().iter().zip([-3.0, -6.0, 1.0, 2.0]) {
            assert!(c.contains(e) && c.width() <= 16.0 * f64::EPSILON * e.abs());
        }
        assert_eq!(p.formal_degree(), Some(3));
    }

    #[test]
    fn enclosure_contains_the_exact_value() {
        let third = Interval::point(1.0) / Interval::point(3.0);
        let p = IntervalPoly::new(vec![third, third, third]);
        // p(3) = 1/3 + 1 + 3 = 13/3
        let v = p.eval(Interval::point(3.0));
        assert!(v.contains_rational(&crate::exact::ratio(13, 3)) && v.lo < v.hi);
        assert_eq!(
            p.sub(&p)
                .coeffs()
                .iter()
                .filter(|c| c.contains(0.0))
                .count(),
            3
        );
    }
}
