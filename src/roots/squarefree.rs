//! A fast certified square-freeness test modulo a prime, in front of the exact square-free part.
//!
//! If a prime `m` does not divide `lc(P)` and `gcd(P mod m, P' mod m) = 1` in `F_m[x]`, then
//! `gcd(P, P') = 1` over `Z`: a common factor `G` over `Z` has `lc(G) | lc(P)`, so `G mod m` keeps
//! its degree and divides both reductions. The converse can fail (unlucky primes), and then the
//! exact gcd is computed; so the answer is always exact.

use crate::poly::ZPoly;
use malachite::base::num::arithmetic::traits::Mod;
use malachite::base::num::conversion::traits::ExactFrom;
use malachite::Integer;

const M: u64 = (1 << 61) - 1;

fn mulm(a: u64, b: u64) -> u64 {
    ((a as u128 * b as u128) % M as u128) as u64
}

fn powm(mut a: u64, mut e: u64) -> u64 {
    let mut r = 1;
    while e > 0 {
        if e & 1 == 1 {
            r = mulm(r, a);
        }
        a = mulm(a, a);
        e >>= 1;
    }
    r
}

fn reduce(p: &ZPoly) -> Vec<u64> {
    let m = Integer::from(M);
    let mut v: Vec<u64> = p
        .coeffs()
        .iter()
        .map(|c| u64::exact_from(&c.mod_op(&m)))
        .collect();
    while v.last() == Some(&0) {
        v.pop();
    }
    v
}

/// Degree of `gcd(a, b)` in `F_M[x]` (`None` if both are zero).
fn gcd_degree(mut a: Vec<u64>, mut b: Vec<u64>) -> Option<usize> {
    if a.len() < b.len() {
        std::mem::swap(&mut a, &mut b);
    }
    while !b.is_empty() {
        // a <- a mod b
        let inv = powm(*b.last().unwrap(), M - 2);
        while a.len() >= b.len() {
            let t = mulm(*a.last().unwrap(), inv);
            let off = a.len() - b.len();
            for (j, bj) in b.iter().enumerate() {
                let s = mulm(t, *bj);
                a[off + j] = (a[off + j] + M - s) % M;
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

/// `true` if `p` is proved square-free by the modular test (a `false` proves nothing).
pub(crate) fn squarefree_mod_test(p: &ZPoly) -> bool {
    let Some(n) = p.degree() else {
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

/// The square-free part of a nonzero `p` (primitive, positive leading coefficient), skipping
/// the exact gcd when the modular test proves `p` square-free.
pub(crate) fn squarefree_part_fast(p: &ZPoly) -> ZPoly {
    if p.degree().unwrap_or(0) > 0 && squarefree_mod_test(p) {
        p.primitive_part()
    } else {
        p.squarefree_part()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn modular_test_agrees_with_exact_gcd() {
        let cases = [
            (ZPoly::from_i64s(&[-2, 0, 1]), true),
            (ZPoly::from_i64s(&[1, 2, 1]), false),
            (
                ZPoly::from_i64s(&[-1, 1])
                    .pow(2)
                    .mul(&ZPoly::from_i64s(&[3, 0, 1])),
                false,
            ),
            (ZPoly::from_i64s(&[7]), true),
            (ZPoly::from_i64s(&[5, -3, 0, 11, 2]), true),
        ];
        for (p, sf) in cases {
            assert_eq!(p.is_squarefree(), sf);
            // the modular test may only answer `true` for square-free inputs
            assert!(!squarefree_mod_test(&p) || sf);
            assert_eq!(squarefree_part_fast(&p), p.squarefree_part());
        }
    }
}
