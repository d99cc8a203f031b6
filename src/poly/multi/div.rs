//! Exact division of [`MPoly`] (the heap algorithm of Monagan and Pearce over `Z`).

use super::kernel::MonoKey;
use super::mul::integer_coeffs;
use super::{field, kernel, mono_div_into, MPoly, MPolyError, MAX_EXPONENT};
use crate::exact::traits::{DivExact, Gcd};
use crate::exact::{Integer, Natural, Rational};

impl MPoly {
    /// Exact division: `Some(q)` with `self = q * d` if `d` divides `self` in `Q[vars]`, else
    /// `None` (also for `d = 0`).
    ///
    /// Algorithm: the heap division of Monagan and Pearce under the graded lexicographic order,
    /// stopped as soon as the leading monomial of the running remainder is not divisible by the
    /// leading monomial of `d` or a quotient term would exceed the degree bound
    /// `deg_v self - deg_v d` in some variable (both prove non-divisibility, because `Q[vars]`
    /// is an integral domain and the remainder of division by one polynomial is unique).
    /// The division runs over `Z` on the denominator-cleared dividend and the primitive part of
    /// `d`; by Gauss's lemma every coefficient of an exact quotient is then an integer, so a
    /// quotient coefficient that `lc(d)` does not divide also proves non-divisibility.
    ///
    /// ```
    /// use resultant_toolkit::poly::MPoly;
    /// let f: MPoly = "x^2 - y^2".parse().unwrap();
    /// let g: MPoly = "x + y".parse().unwrap();
    /// assert_eq!(f.checked_div_exact(&g).unwrap().to_string(), "x - y");
    /// assert!(f.checked_div_exact(&"x + 2*y".parse().unwrap()).is_none());
    /// ```
    pub fn checked_div_exact(&self, d: &MPoly) -> Option<MPoly> {
        if d.is_zero() {
            return None;
        }
        if self.is_zero() {
            return Some(self.clone());
        }
        if d.is_constant() {
            if d.coeffs[0] == 1u32 {
                return Some(self.clone());
            }
            return self.div_scalar(&d.coeffs[0]).ok();
        }
        let (f, g) = MPoly::unify(self, d);
        let (f, g) = (f.as_ref(), g.as_ref());
        let df = f.partial_degrees();
        let dg = g.partial_degrees();
        let mut max_q = Vec::with_capacity(df.len());
        for (x, y) in df.iter().zip(&dg) {
            if y > x {
                return None;
            }
            max_q.push(x - y);
        }
        if field(g.mono(0), 0) > field(f.mono(0), 0) {
            return None;
        }
        // The smallest terms must divide too (cheap necessary condition).
        let mut scratch = vec![0u64; f.w];
        let no_bound = vec![MAX_EXPONENT; max_q.len()];
        if !mono_div_into(
            f.mono(f.len() - 1),
            g.mono(g.len() - 1),
            &mut scratch,
            &no_bound,
        ) {
            return None;
        }
        // Over Z with a primitive divisor (Gauss's lemma: an exact quotient is then integral):
        // f = fi / df, g = gp * cont / dg, so f / g = (fi / gp) * dg / (df * cont).
        let w = f.w;
        let (fi, df) = integer_coeffs(&f.coeffs);
        let (mut gp, dg) = integer_coeffs(&g.coeffs);
        let mut cont = Natural::from(0u32);
        for c in &gp {
            cont = cont.gcd(c.unsigned_abs_ref());
            if cont == 1u32 {
                break;
            }
        }
        if cont != 1u32 {
            let ci = Integer::from(cont.clone());
            for c in gp.iter_mut() {
                *c = DivExact::div_exact(&*c, &ci);
            }
        }
        let small = |v: &[Integer]| -> Option<Vec<i64>> {
            v.iter().map(|c| i64::try_from(c).ok()).collect()
        };
        let mut outcome = kernel::DivOutcome::Overflow;
        if let (Some(fs), Some(gs)) = (small(&fi), small(&gp)) {
            outcome = match with_key!(w, div_small::<_>(w, &f.exps, &fs, &g.exps, &gs, &max_q)) {
                kernel::DivOutcome::Quotient(e, c) => {
                    kernel::DivOutcome::Quotient(e, c.into_iter().map(Integer::from).collect())
                }
                kernel::DivOutcome::NotDivisible => kernel::DivOutcome::NotDivisible,
                kernel::DivOutcome::Overflow => kernel::DivOutcome::Overflow,
            };
        }
        if matches!(outcome, kernel::DivOutcome::Overflow) {
            outcome = with_key!(w, div_big::<_>(w, &f.exps, &fi, &g.exps, &gp, &max_q));
        }
        let (exps, qi) = match outcome {
            kernel::DivOutcome::Quotient(e, c) => (e, c),
            _ => return None,
        };
        let scale = Rational::from_naturals(dg, df * cont);
        let coeffs: Vec<Rational> = if scale == 1u32 {
            qi.into_iter().map(Rational::from).collect()
        } else {
            qi.into_iter().map(|c| Rational::from(c) * &scale).collect()
        };
        Some(MPoly {
            vars: f.vars.clone(),
            w,
            exps,
            coeffs,
        })
    }

    /// Exact division as a `Result`: [`MPolyError::DivisionByZero`] for `d = 0`,
    /// [`MPolyError::NotDivisible`] when `d` does not divide `self`.
    pub fn div_exact(&self, d: &MPoly) -> Result<MPoly, MPolyError> {
        if d.is_zero() {
            return Err(MPolyError::DivisionByZero {
                context: "MPoly::div_exact",
            });
        }
        self.checked_div_exact(d).ok_or(MPolyError::NotDivisible)
    }
}

fn div_small<K: MonoKey>(
    w: usize,
    fe: &[u64],
    fc: &[i64],
    ge: &[u64],
    gc: &[i64],
    max_q: &[u32],
) -> kernel::DivOutcome<i64> {
    kernel::div_terms::<K, i128>(w, fe, fc, ge, gc, max_q)
}

fn div_big<K: MonoKey>(
    w: usize,
    fe: &[u64],
    fc: &[Integer],
    ge: &[u64],
    gc: &[Integer],
    max_q: &[u32],
) -> kernel::DivOutcome<Integer> {
    kernel::div_terms::<K, Integer>(w, fe, fc, ge, gc, max_q)
}
