//! Reading an [`MPoly`]: its terms, degrees, coefficients and sizes.

use super::{field, set_field, MPoly, Term, MAX_EXPONENT};
use crate::exact::Rational;
use std::cmp::Ordering;

impl MPoly {
    #[inline]
    pub(super) fn mono(&self, i: usize) -> &[u64] {
        &self.exps[i * self.w..(i + 1) * self.w]
    }

    /// The number of terms.
    pub fn term_count(&self) -> usize {
        self.coeffs.len()
    }

    pub(super) fn len(&self) -> usize {
        self.coeffs.len()
    }

    /// `true` for the zero polynomial.
    pub fn is_zero(&self) -> bool {
        self.coeffs.is_empty()
    }

    /// `true` if the polynomial is a constant (including zero).
    pub fn is_constant(&self) -> bool {
        self.len() == 0 || (self.len() == 1 && field(self.mono(0), 0) == 0)
    }

    /// The value of a constant polynomial (`Some(0)` for zero), `None` otherwise.
    pub fn constant_value(&self) -> Option<Rational> {
        if self.is_zero() {
            Some(Rational::from(0u32))
        } else if self.is_constant() {
            Some(self.coeffs[0].clone())
        } else {
            None
        }
    }

    /// The terms in decreasing graded lexicographic order (the printing order).
    pub fn terms(&self) -> impl ExactSizeIterator<Item = Term<'_>> + '_ {
        (0..self.len()).map(move |idx| Term { poly: self, idx })
    }

    /// The leading term under the graded lexicographic order; `None` for zero.
    pub fn leading_term(&self) -> Option<Term<'_>> {
        (!self.is_zero()).then_some(Term { poly: self, idx: 0 })
    }

    /// The total degree (largest sum of exponents of a term); `None` for the zero polynomial.
    pub fn total_degree(&self) -> Option<u32> {
        // Terms are sorted by total degree first.
        (!self.is_zero()).then(|| field(self.mono(0), 0))
    }

    /// The degree in `var` (0 if `var` does not occur); `None` for the zero polynomial.
    pub fn degree_in(&self, var: &str) -> Option<u32> {
        if self.is_zero() {
            return None;
        }
        Some(match self.var_index(var) {
            Some(i) => (0..self.len())
                .map(|t| field(self.mono(t), i + 1))
                .max()
                .unwrap_or(0),
            None => 0,
        })
    }

    /// The degree in each variable of [`MPoly::vars`], in that order (all 0 for zero).
    pub(super) fn partial_degrees(&self) -> Vec<u32> {
        let n = self.vars.len();
        let mut d = vec![0u32; n];
        for t in 0..self.len() {
            let m = self.mono(t);
            for (i, di) in d.iter_mut().enumerate() {
                *di = (*di).max(field(m, i + 1));
            }
        }
        d
    }

    /// The coefficient of the monomial `prod v^e` (zero if absent).
    pub fn coeff_of(&self, powers: &[(&str, u32)]) -> Rational {
        let mut mono = vec![0u64; self.w];
        let mut total = 0u64;
        for &(v, e) in powers {
            if e == 0 {
                continue;
            }
            match self.var_index(v) {
                Some(i) if e <= MAX_EXPONENT => set_field(&mut mono, i + 1, e),
                _ => return Rational::from(0u32),
            }
            total += e as u64;
        }
        if total > MAX_EXPONENT as u64 {
            return Rational::from(0u32);
        }
        set_field(&mut mono, 0, total as u32);
        match self.find(&mono) {
            Some(t) => self.coeffs[t].clone(),
            None => Rational::from(0u32),
        }
    }

    pub(super) fn find(&self, mono: &[u64]) -> Option<usize> {
        let (mut lo, mut hi) = (0usize, self.len());
        while lo < hi {
            let mid = (lo + hi) / 2;
            match self.mono(mid).cmp(mono) {
                Ordering::Equal => return Some(mid),
                Ordering::Greater => lo = mid + 1,
                Ordering::Less => hi = mid,
            }
        }
        None
    }

    /// The largest number of significant bits of a numerator or denominator of a coefficient
    /// (0 for the zero polynomial): a size measure used by the parser's limits.
    pub fn max_coeff_bits(&self) -> u64 {
        use crate::exact::traits::SignificantBits;
        self.coeffs
            .iter()
            .map(|c| {
                c.numerator_ref()
                    .significant_bits()
                    .max(c.denominator_ref().significant_bits())
            })
            .max()
            .unwrap_or(0)
    }
}
