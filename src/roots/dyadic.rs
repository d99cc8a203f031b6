//! Dyadic numbers `c / 2^k` on plain integers, and exact polynomial evaluation at them.
//!
//! Isolation and refinement only ever evaluate at dyadic points, so they never build a
//! `Rational` (no gcd normalisation): the sign of `p(c / 2^k)` is the sign of the integer
//! `2^(k n) p(c / 2^k)` (for `k >= 0`, `n = deg p`), computed by a homogenised Horner scheme.

use crate::exact::traits::Sign;
use crate::exact::traits::SignificantBits;
use crate::exact::{Integer, Rational};
use std::cmp::Ordering;

/// `2^(k n) p(c / 2^k)` for `k >= 0`, and `p(c 2^(-k))` for `k < 0`, with `n = deg p`
/// (coefficients lowest degree first). Exact; same sign as `p(c / 2^k)`.
pub(crate) fn eval_dyadic(a: &[Integer], c: &Integer, k: i64) -> Integer {
    let n = a.len();
    if n == 0 {
        return Integer::from(0);
    }
    let mut acc = a[n - 1].clone();
    if k <= 0 {
        let x = c << ((-k) as u64);
        for ai in a[..n - 1].iter().rev() {
            acc *= &x;
            acc += ai;
        }
    } else {
        let k = k as u64;
        if let Some(v) = super::limbs::eval_dyadic_limbs(a, c, k) {
            return v;
        }
        for (j, ai) in a[..n - 1].iter().rev().enumerate() {
            acc *= c;
            if *ai != 0 {
                acc += ai << (k * (j as u64 + 1));
            }
        }
    }
    acc
}

/// The sign (-1, 0, 1) of `p(c / 2^k)`.
pub(crate) fn sign_dyadic(a: &[Integer], c: &Integer, k: i64) -> i32 {
    ord_sign(eval_dyadic(a, c, k).sign())
}

/// `Ordering` to -1 / 0 / 1.
pub(crate) fn ord_sign(o: Ordering) -> i32 {
    match o {
        Ordering::Less => -1,
        Ordering::Equal => 0,
        Ordering::Greater => 1,
    }
}

/// The sign of an integer.
pub(crate) fn int_sign(x: &Integer) -> i32 {
    ord_sign(x.sign())
}

/// The exact rational `c / 2^k`.
pub(crate) fn dyadic_to_rational(c: &Integer, k: i64) -> Rational {
    if k >= 0 {
        Rational::from(c.clone()) >> (k as u64)
    } else {
        Rational::from(c << ((-k) as u64))
    }
}

/// Number of sign changes in a sequence of signs, zeros skipped.
pub(crate) fn variations(signs: impl IntoIterator<Item = i32>) -> usize {
    let mut last = 0;
    let mut v = 0;
    for s in signs {
        if s != 0 {
            if last != 0 && s != last {
                v += 1;
            }
            last = s;
        }
    }
    v
}

/// Bit length of `|x|` (0 for 0).
pub(crate) fn bits(x: &Integer) -> u64 {
    x.unsigned_abs_ref().significant_bits()
}

/// The largest `t` with `2^t` dividing every coefficient (`None` if all are zero).
pub(crate) fn common_twos(a: &[Integer]) -> Option<u64> {
    a.iter()
        .filter(|c| **c != 0)
        .map(|c| c.unsigned_abs_ref().trailing_zeros().unwrap_or(0))
        .min()
}

/// `q 2^j` exactly, by a shift (the same rational as `q * pow2(j)`, without the gcd of a
/// product).
pub(crate) fn shift(q: &Rational, j: i64) -> Rational {
    if j >= 0 {
        q.clone() << (j as u64)
    } else {
        q.clone() >> ((-j) as u64)
    }
}

/// `2^j` as a rational.
pub(crate) fn pow2(j: i64) -> Rational {
    if j >= 0 {
        Rational::from(Integer::from(1) << (j as u64))
    } else {
        Rational::from(1) >> ((-j) as u64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::poly::ZPoly;

    #[test]
    fn dyadic_evaluation_matches_rational_evaluation() {
        let p = ZPoly::from_i64s(&[-7, 3, 0, -2, 5]);
        for (c, k) in [(3i64, 2i64), (-5, 3), (7, 0), (3, -2), (-1, -4), (0, 5)] {
            let x = dyadic_to_rational(&Integer::from(c), k);
            assert_eq!(
                sign_dyadic(p.coeffs(), &Integer::from(c), k),
                p.sign_at(&x),
                "at {c}/2^{k}"
            );
            if k >= 0 {
                let v = eval_dyadic(p.coeffs(), &Integer::from(c), k);
                let scale = Rational::from(Integer::from(1) << (4 * k as u64));
                assert_eq!(Rational::from(v), p.eval_rational(&x) * scale);
            }
        }
        assert_eq!(variations([1, 0, -1, -1, 0, 0, 1, 1, -1]), 3);
    }
}
