//! A fast certified square-freeness test modulo a prime, in front of the exact square-free part.
//!
//! If a prime `m` does not divide `lc(P)` and `gcd(P mod m, P' mod m) = 1` in `F_m[x]`, then
//! `gcd(P, P') = 1` over `Z`: a common factor `G` over `Z` has `lc(G) | lc(P)`, so `G mod m` keeps
//! its degree and divides both reductions. The converse can fail (unlucky primes), and then the
//! exact gcd is computed; so the answer is always exact. The test itself lives in
//! `poly::modular`.

pub(crate) use crate::poly::squarefree_mod_test;
use crate::poly::ZPoly;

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
