//! Descartes' rule of signs and the Vincent-Collins-Akritas (VCA) bisection.
//!
//! **Descartes' rule.** The number of positive roots of `f` (with multiplicity) is at most the
//! number `var(f)` of sign variations of its coefficients, and has the same parity.
//! **Test on (0, 1).** The roots of `q` in `(0, 1)` correspond to the positive roots of
//! `T(q) = (x + 1)^n q(1 / (x + 1))` (reverse the coefficients, Taylor shift by 1), so
//! `var(T(q)) = 0` proves that `q` has no root in `(0, 1)` and `var(T(q)) = 1` proves exactly one.
//! **Vincent's theorem (Collins-Akritas, Alesina-Galuzzi).** For square-free `q`, after enough
//! bisections every subinterval gives 0 or 1, so VCA terminates.
//!
//! Bisection of `(0, 1)` at `1/2` is done on integer polynomials only:
//! `q_l(x) = 2^n q(x / 2)` (coefficient `i` shifted left by `n - i` bits) carries `(0, 1/2)`
//! to `(0, 1)`, and `q_r(x) = q_l(x + 1)` carries `(1/2, 1)`. A root exactly at the bisection
//! point is the constant term `q_r(0) = 0`: it is reported exactly and divided out.

use super::dyadic::{common_twos, variations};
use super::isolate::RootInterval;
use crate::poly::ZPoly;
use malachite::Integer;

/// The number of sign variations in the coefficient sequence of `p` (zeros skipped): by
/// Descartes' rule an upper bound, of the same parity, for the number of positive roots counted
/// with multiplicity.
///
/// ```
/// use resultant_toolkit::poly::ZPoly;
/// use resultant_toolkit::roots::descartes_variations;
/// // (x - 1)(x - 2)(x + 3) = x^3 - 7x + 6: signs + 0 - + -> 2 variations, 2 positive roots
/// assert_eq!(descartes_variations(&ZPoly::from_i64s(&[6, -7, 0, 1])), 2);
/// ```
pub fn descartes_variations(p: &ZPoly) -> usize {
    sign_variations(p.coeffs())
}

pub(crate) fn sign_variations(a: &[Integer]) -> usize {
    variations(a.iter().map(super::dyadic::int_sign))
}

/// In-place Taylor shift by 1: `a(x) <- a(x + 1)` (`n(n+1)/2` additions).
pub(crate) fn taylor_shift_one(a: &mut [Integer]) {
    let n = a.len();
    if n < 2 {
        return;
    }
    for i in 0..n - 1 {
        for j in (i..n - 1).rev() {
            let (l, r) = a.split_at_mut(j + 1);
            l[j] += &r[0];
        }
    }
}

/// The number of sign variations of `(x + 1)^n q(1 / (x + 1))`, capped at 2: the Taylor shift
/// finalises coefficient `i` after pass `i`, so the count stops as soon as two variations are
/// seen among the finished coefficients (returns 2 then).
fn descartes01(q: &[Integer]) -> usize {
    let mut t: Vec<Integer> = q.iter().rev().cloned().collect();
    let n = t.len();
    let mut last = 0;
    let mut v = 0;
    for i in 0..n {
        if i + 1 < n {
            for j in (i..n - 1).rev() {
                let (l, r) = t.split_at_mut(j + 1);
                l[j] += &r[0];
            }
        }
        let s = super::dyadic::int_sign(&t[i]);
        if s != 0 {
            if last != 0 && s != last {
                v += 1;
                if v >= 2 {
                    return 2;
                }
            }
            last = s;
        }
    }
    v
}

/// VCA isolation of the roots of a square-free `a` (with `a(0) != 0`) in `(0, 2^e)`, where
/// every positive root is below `2^e`. Cells and exact roots are in positive coordinates.
fn vca_positive(a: &[Integer], e: i64, out: &mut Vec<RootInterval>) {
    let n = a.len() - 1;
    // q(x) = p(2^e x), integer-scaled
    let q0: Vec<Integer> = if e >= 0 {
        a.iter()
            .enumerate()
            .map(|(i, c)| c << (e as u64 * i as u64))
            .collect()
    } else {
        a.iter()
            .enumerate()
            .map(|(i, c)| c << ((-e) as u64 * (n - i) as u64))
            .collect()
    };
    // node: polynomial q, cell index c at level k (relative to (0, 2^e))
    let mut stack: Vec<(Vec<Integer>, Integer, i64)> = vec![(q0, Integer::from(0), 0)];
    while let Some((mut q, c, k)) = stack.pop() {
        if let Some(t) = common_twos(&q) {
            if t > 0 {
                for x in q.iter_mut() {
                    *x >>= t;
                }
            }
        }
        if q.len() < 2 {
            continue;
        }
        // all positive roots of q are > 0; if q has no variation it has no positive root
        if sign_variations(&q) == 0 {
            continue;
        }
        match descartes01(&q) {
            0 => continue,
            1 => {
                out.push(RootInterval::cell(c, k - e));
                continue;
            }
            _ => {}
        }
        let nq = q.len() - 1;
        let ql: Vec<Integer> = q
            .iter()
            .enumerate()
            .map(|(i, x)| x << ((nq - i) as u64))
            .collect();
        let mut qr = ql.clone();
        taylor_shift_one(&mut qr);
        let c2 = Integer::from(2) * &c;
        if qr[0] == 0 {
            out.push(RootInterval::exact(&c2 + Integer::from(1), k + 1 - e));
            qr.remove(0);
        }
        stack.push((qr, &c2 + Integer::from(1), k + 1));
        stack.push((ql, c2, k + 1));
    }
}

/// All real roots of a square-free polynomial of positive degree, by VCA on the positive and
/// negative half-lines (0 tested exactly), sorted increasingly.
pub(crate) fn vca_isolate(p: &ZPoly) -> Vec<RootInterval> {
    let mut out = Vec::new();
    let mut a = p.coeffs().to_vec();
    if a[0] == 0 {
        out.push(RootInterval::exact(Integer::from(0), 0));
        a.remove(0);
    }
    if a.len() < 2 {
        return out;
    }
    let e = ZPoly::new(a.clone()).root_bound_log2().unwrap_or(0);
    vca_positive(&a, e, &mut out);
    let neg: Vec<Integer> = a
        .iter()
        .enumerate()
        .map(|(i, c)| if i % 2 == 1 { -c } else { c.clone() })
        .collect();
    let mut negs = Vec::new();
    vca_positive(&neg, e, &mut negs);
    out.extend(negs.into_iter().map(|r| r.mirrored()));
    out.sort_by(|x, y| x.lo().cmp(&y.lo()));
    out
}
