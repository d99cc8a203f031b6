//! Certified coprimality tests modulo the Mersenne prime `M = 2^61 - 1`, used as shortcuts in
//! front of the exact gcd computations over `Z`.
//!
//! **Lemma.** Let `a, b` in `Z[x]`, `deg a >= 1`, and `M` a prime not dividing `lc(a)`. If
//! `gcd(a mod M, b mod M) = 1` in `F_M[x]`, then `a` and `b` have no common factor of positive
//! degree over `Q`. *Proof.* A common factor `G` over `Q` may be taken primitive in `Z[x]`
//! (Gauss); `G | a` in `Z[x]` gives `lc(G) | lc(a)`, so `M` does not divide `lc(G)` and
//! `G mod M` has degree `deg G >= 1` and divides both reductions. The converse can fail
//! (unlucky primes); then the callers compute the exact gcd, so every answer is exact.

use crate::exact::Integer;

/// The prime `2^61 - 1`.
pub(crate) const M: u64 = (1 << 61) - 1;

/// `x mod M` for `x < 2^122` (Mersenne reduction: `2^61 = 1 mod M`).
#[inline]
fn red128(x: u128) -> u64 {
    let lo = (x as u64) & M;
    let hi = (x >> 61) as u64; // < 2^61 + small
    let mut r = lo + (hi & M) + (hi >> 61);
    while r >= M {
        r -= M;
    }
    r
}

#[inline]
fn mulm(a: u64, b: u64) -> u64 {
    red128(a as u128 * b as u128)
}

#[inline]
fn subm(a: u64, b: u64) -> u64 {
    if a >= b {
        a - b
    } else {
        a + M - b
    }
}

/// `|c| mod M` from the limbs (`2^64 = 8 mod M`), with the sign applied.
fn reduce_integer(c: &Integer) -> u64 {
    let mut r: u64 = 0;
    for limb in c.unsigned_abs_ref().limbs().rev() {
        r = red128(((r as u128) << 64) | limb as u128);
    }
    if *c < 0 && r != 0 {
        M - r
    } else {
        r
    }
}

/// The coefficients `p mod M` in `[0, M)` of the coefficients `p` (lowest degree first),
/// trailing zeros removed.
pub(crate) fn reduce(p: &[Integer]) -> Vec<u64> {
    let mut v: Vec<u64> = p.iter().map(reduce_integer).collect();
    while v.last() == Some(&0) {
        v.pop();
    }
    v
}

/// Degree of `gcd(a, b)` in `F_M[x]` (`None` if both are zero). Euclid's algorithm with
/// inverse-free reduction steps `a <- lc(b) a - lc(a) x^d b`, which have the same remainders up
/// to nonzero constant factors (`F_M` is a field), hence the same gcd degree.
pub(crate) fn gcd_degree(mut a: Vec<u64>, mut b: Vec<u64>) -> Option<usize> {
    if a.len() < b.len() {
        std::mem::swap(&mut a, &mut b);
    }
    while !b.is_empty() {
        // a <- a mod b, up to a constant factor
        let lb = *b.last().expect("nonempty");
        while a.len() >= b.len() {
            let la = *a.last().expect("nonempty");
            let off = a.len() - b.len();
            for x in a[..off].iter_mut() {
                *x = mulm(*x, lb);
            }
            for (j, bj) in b.iter().enumerate() {
                a[off + j] = subm(mulm(a[off + j], lb), mulm(la, *bj));
            }
            while a.last() == Some(&0) {
                a.pop();
            }
            if a.is_empty() {
                break;
            }
        }
        std::mem::swap(&mut a, &mut b);
    }
    a.len().checked_sub(1)
}

/// `true` if the polynomials with coefficients `a` (degree >= 1) and `b` (lowest degree first,
/// no trailing zero, as `ZPoly::coeffs`) are proved coprime over `Q` by the lemma of this
/// module (a `false` proves nothing). `ZPoly` calls it through
/// `dense_z::coprime_mod_test`.
pub(crate) fn coprime_mod(a: &[Integer], b: &[Integer]) -> bool {
    let Some(n) = a.len().checked_sub(1) else {
        return false;
    };
    if n == 0 || b.is_empty() {
        return false;
    }
    let ra = reduce(a);
    if ra.len() != n + 1 {
        return false; // M divides lc(a)
    }
    gcd_degree(ra, reduce(b)) == Some(0)
}

/// `true` if the polynomial with coefficients `p` (lowest degree first, no trailing zero) is
/// proved square-free (`gcd(p, p') = 1` over `Q`) by the modular test; a `false` proves
/// nothing. Constants count as square-free. `ZPoly` calls it through
/// `dense_z::squarefree_mod_test`.
pub(crate) fn squarefree_mod(p: &[Integer]) -> bool {
    let Some(n) = p.len().checked_sub(1) else {
        return false;
    };
    if n == 0 {
        return true;
    }
    let a = reduce(p);
    if a.len() != n + 1 {
        return false; // the prime divides the leading coefficient
    }
    let da: Vec<u64> = a
        .iter()
        .enumerate()
        .skip(1)
        .map(|(i, c)| mulm(*c, i as u64 % M))
        .collect();
    gcd_degree(a, da) == Some(0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::poly::dense_z::{coprime_mod_test, squarefree_mod_test};
    use crate::poly::ZPoly;

    #[test]
    fn modular_tests_never_claim_a_false_coprimality() {
        // common factor (x - 1): never "coprime"
        let f = ZPoly::from_i64s(&[-1, 1]).mul(&ZPoly::from_i64s(&[3, 0, 1]));
        let g = ZPoly::from_i64s(&[-1, 1]).mul(&ZPoly::from_i64s(&[5, 7]));
        assert!(!coprime_mod_test(&f, &g));
        assert!(coprime_mod_test(&f, &ZPoly::from_i64s(&[5, 7])));
        // M divides the leading coefficient: no claim
        let big = ZPoly::new(vec![Integer::from(1), Integer::from(M)]);
        assert!(!coprime_mod_test(&big, &ZPoly::from_i64s(&[2, 1])));
        // a factor visible only modulo M: (x + M) and (x) are coprime over Q, equal mod M
        let a = ZPoly::new(vec![Integer::from(M), Integer::from(1)]);
        assert!(!coprime_mod_test(&a, &ZPoly::from_i64s(&[0, 1])));
        assert!(a.gcd(&ZPoly::from_i64s(&[0, 1])).degree() == Some(0));
        assert!(squarefree_mod_test(&ZPoly::from_i64s(&[-2, 0, 1])));
        // the limb reduction against the definition
        use crate::exact::traits::Mod;
        for c in [
            Integer::from(0),
            Integer::from(-1),
            Integer::from(M),
            -(Integer::from(3) << 200u64) + Integer::from(17),
            (Integer::from(1) << 64u64) * Integer::from(M - 1),
        ] {
            let want = u64::try_from(&c.clone().mod_op(Integer::from(M))).unwrap();
            assert_eq!(reduce_integer(&c), want, "{c}");
        }
        assert!(!squarefree_mod_test(&ZPoly::from_i64s(&[1, 2, 1])));
    }
}
