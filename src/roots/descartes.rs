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
use super::midrad::MidRad;
use super::root_interval::RootInterval;
use crate::exact::traits::SignificantBits;
use crate::exact::Integer;
use crate::poly::ZPoly;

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
/// All arithmetic exact (the reference twin of [`vca_positive`]).
#[cfg(test)]
fn vca_positive_exact(a: &[Integer], e: i64, out: &mut Vec<(RootInterval, bool)>) {
    let mut unlimited = u64::MAX;
    vca_positive_exact_budget(a, e, out, &mut unlimited);
}

/// `vca_positive_exact` (the test twin) charging each node `2 + limbs` work units (its longest coefficient
/// in 64-bit words) to `budget`; `false`, with `out` as it was, once it is spent. Unlimited
/// for `u64::MAX`.
fn vca_positive_exact_budget(
    a: &[Integer],
    e: i64,
    out: &mut Vec<(RootInterval, bool)>,
    budget: &mut u64,
) -> bool {
    let limited = *budget != u64::MAX;
    let start = out.len();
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
        if limited {
            let limbs = q
                .iter()
                .map(|x| x.unsigned_abs_ref().significant_bits())
                .max()
                .unwrap_or(0)
                / 64;
            let cost = 2 + limbs;
            if *budget < cost {
                out.truncate(start);
                return false;
            }
            *budget -= cost;
        }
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
        let vq = sign_variations(&q);
        if vq == 0 {
            continue;
        }
        if vq == 1 {
            // exactly one positive root (simple: Descartes counts multiplicity); it is in
            // (0, 1) iff q(0) q(1) < 0 (q(0) != 0 always; q(1) = 0 means that root is 1, the
            // right end, met earlier as a bisection point)
            let q1: Integer = q.iter().sum();
            if super::dyadic::int_sign(&q1) * super::dyadic::int_sign(&q[0]) < 0 {
                // not flagged: after a root was divided out, q(0) != 0 says nothing about p
                out.push((RootInterval::cell(c, k - e), false));
            }
            continue;
        }
        match descartes01(&q) {
            0 => continue,
            1 => {
                out.push((RootInterval::cell(c, k - e), false));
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
            out.push((RootInterval::exact(&c2 + Integer::from(1), k + 1 - e), true));
            qr.remove(0);
        }
        stack.push((qr, &c2 + Integer::from(1), k + 1));
        stack.push((ql, c2, k + 1));
    }
    true
}

/// The scaled polynomial `q0(x) = 2^(max(-e, 0) n) p(2^e x)` of `(0, 2^e) -> (0, 1)`.
fn scaled_to_unit(a: &[Integer], e: i64) -> Vec<Integer> {
    let n = a.len() - 1;
    if e >= 0 {
        a.iter()
            .enumerate()
            .map(|(i, c)| c << (e as u64 * i as u64))
            .collect()
    } else {
        a.iter()
            .enumerate()
            .map(|(i, c)| c << ((-e) as u64 * (n - i) as u64))
            .collect()
    }
}

/// The exact VCA node polynomial of the cell `c` at level `k` (relative to `(0, 1)` for
/// `q0`): `2^(k n) q0((x + c) / 2^k)`, which is a positive multiple of the polynomial the
/// exact bisection carries to that node (as long as no root was divided out on the way).
fn node_polynomial(q0: &[Integer], c: &Integer, k: i64) -> Vec<Integer> {
    let n = q0.len() - 1;
    let mut q: Vec<Integer> = q0
        .iter()
        .enumerate()
        .map(|(i, x)| x << (k as u64 * (n - i) as u64))
        .collect();
    // Taylor shift by c (Horner, n(n+1)/2 multiply-adds)
    if *c != 0 {
        for i in 0..n {
            for j in (i..n).rev() {
                let t = c * &q[j + 1];
                q[j] += t;
            }
        }
    }
    q
}

/// Number of sign variations of decided signs; `None` if a sign is undecided.
fn variations_filtered(q: &[MidRad]) -> Option<usize> {
    let mut last = 0;
    let mut v = 0;
    for c in q {
        let s = c.sign()?;
        if s != 0 {
            if last != 0 && s != last {
                v += 1;
            }
            last = s;
        }
    }
    Some(v)
}

/// In-place Taylor shift by 1 on enclosures.
fn taylor_shift_one_filtered(a: &mut [MidRad]) {
    let n = a.len();
    for i in 0..n.saturating_sub(1) {
        for j in (i..n - 1).rev() {
            a[j] = a[j].add(a[j + 1]);
        }
    }
}

/// [`descartes01`] on enclosures: the same answer, or `None` if a sign it needs is undecided;
/// with the answer 1, also whether `q(1) != 0` was decided (`q(1)` is the constant term of the
/// shifted polynomial).
fn descartes01_filtered(q: &[MidRad]) -> Option<(usize, bool)> {
    let mut t: Vec<MidRad> = q.iter().rev().copied().collect();
    let n = t.len();
    let mut last = 0;
    let mut v = 0;
    for i in 0..n {
        if i + 1 < n {
            for j in (i..n - 1).rev() {
                t[j] = t[j].add(t[j + 1]);
            }
        }
        let s = t[i].sign()?;
        if s != 0 {
            if last != 0 && s != last {
                v += 1;
                if v >= 2 {
                    return Some((2, false));
                }
            }
            last = s;
        }
    }
    Some((v, t[0].sign() != Some(0)))
}

/// What one VCA node decides.
enum Step<P> {
    /// No root in the cell.
    Empty,
    /// Exactly one root in the open cell; `true` if both ends are proved not to be roots.
    One(bool),
    /// Bisect: the polynomials of the left and right halves.
    Split(P, P),
}

/// One VCA step on enclosures; `None` if a sign it needs is undecided. The decisions are those
/// of the exact step (every decided sign is exact), except that a possible root at the
/// bisection point is never decided here.
fn step_filtered(q: &[MidRad]) -> Option<Step<Vec<MidRad>>> {
    let vq = variations_filtered(q)?;
    if vq == 0 {
        return Some(Step::Empty);
    }
    if vq == 1 {
        let mut q1 = MidRad::ZERO;
        for c in q {
            q1 = q1.add(*c);
        }
        let s1 = q1.sign()?;
        let s0 = q[0].sign()?;
        return Some(if s1 * s0 < 0 {
            Step::One(true)
        } else {
            Step::Empty
        });
    }
    match descartes01_filtered(q)? {
        (0, _) => return Some(Step::Empty),
        (1, ends) => return Some(Step::One(ends && q[0].sign() != Some(0))),
        _ => {}
    }
    let nq = q.len() - 1;
    let mut ql: Vec<MidRad> = q
        .iter()
        .enumerate()
        .map(|(i, x)| x.shl((nq - i) as i64))
        .collect();
    super::midrad::renormalize(&mut ql);
    let mut qr = ql.clone();
    taylor_shift_one_filtered(&mut qr);
    // a root at the bisection point must be seen exactly
    if qr[0].sign()? == 0 {
        return None;
    }
    super::midrad::renormalize(&mut qr);
    Some(Step::Split(ql, qr))
}

/// Marker: the exact step met a root at a bisection point (then the filtered run is abandoned
/// and the exact VCA runs from the start, so that the divided-out root is handled exactly as
/// in [`vca_positive_exact_budget`]).
struct BisectionRoot;

/// One exact VCA step on the node polynomial `q` (the same decisions as the loop of
/// [`vca_positive_exact_budget`]).
fn step_exact(mut q: Vec<Integer>) -> Result<Step<Vec<Integer>>, BisectionRoot> {
    if let Some(t) = common_twos(&q) {
        if t > 0 {
            for x in q.iter_mut() {
                *x >>= t;
            }
        }
    }
    let vq = sign_variations(&q);
    if vq == 0 {
        return Ok(Step::Empty);
    }
    if vq == 1 {
        let q1: Integer = q.iter().sum();
        let one = super::dyadic::int_sign(&q1) * super::dyadic::int_sign(&q[0]) < 0;
        return Ok(if one { Step::One(true) } else { Step::Empty });
    }
    match descartes01(&q) {
        0 => return Ok(Step::Empty),
        1 => return Ok(Step::One(false)),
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
    if qr[0] == 0 {
        return Err(BisectionRoot);
    }
    Ok(Step::Split(ql, qr))
}

/// VCA isolation on `(0, 2^e)` as in [`vca_positive_exact_budget`], with every sign first computed
/// on `f64` midpoint-radius enclosures ([`super::midrad`]); a node whose signs are not all
/// decided is recomputed exactly from `a` ([`node_polynomial`]) and stepped exactly, its
/// children continuing on fresh enclosures. Every decision is the exact one, so the cells are
/// those of the exact algorithm (checked in the tests). A root met at a bisection point sends
/// the whole computation to [`vca_positive_exact_budget`].
fn vca_positive(a: &[Integer], e: i64, out: &mut Vec<(RootInterval, bool)>) {
    let mut unlimited = u64::MAX;
    vca_positive_budget(a, e, out, &mut unlimited);
}

/// [`vca_positive`] charging its work to `budget` (units of about `n^2` machine operations:
/// a node on `f64` enclosures costs 2, a node recomputed exactly `2 + limbs` with `limbs` the
/// longest coefficient of the scaled polynomial in 64-bit words plus the level); `false`, with
/// `out` as it was, once the budget is spent. A root at a bisection point restarts on the exact
/// twin when the budget is unlimited, and ends a limited run (`false`). An unlimited budget
/// (`u64::MAX`) is [`vca_positive`].
fn vca_positive_budget(
    a: &[Integer],
    e: i64,
    out: &mut Vec<(RootInterval, bool)>,
    budget: &mut u64,
) -> bool {
    let q0 = scaled_to_unit(a, e);
    let start = out.len();
    let limited = *budget != u64::MAX;
    let limbs0 = q0
        .iter()
        .map(|c| c.unsigned_abs_ref().significant_bits())
        .max()
        .unwrap_or(0)
        / 64;
    let n = q0.len() as u64;
    let mut stack: Vec<(Vec<MidRad>, Integer, i64)> =
        vec![(super::midrad::poly_from_integers(&q0), Integer::from(0), 0)];
    while let Some((q, c, k)) = stack.pop() {
        if limited {
            let cost = 2;
            if *budget < cost {
                out.truncate(start);
                return false;
            }
            *budget -= cost;
        }
        let step = match step_filtered(&q) {
            Some(s) => s,
            None => {
                if limited {
                    let cost = 2 + limbs0 + (k.max(0) as u64 * n) / 64;
                    if *budget < cost {
                        out.truncate(start);
                        return false;
                    }
                    *budget -= cost;
                }
                match step_exact(node_polynomial(&q0, &c, k)) {
                    Ok(Step::Empty) => Step::Empty,
                    Ok(Step::One(ends)) => Step::One(ends),
                    Ok(Step::Split(l, r)) => Step::Split(
                        super::midrad::poly_from_integers(&l),
                        super::midrad::poly_from_integers(&r),
                    ),
                    Err(BisectionRoot) => {
                        out.truncate(start);
                        // a limited run (the race) stops: the exact restart costs more
                        // than the float tiers it competes with
                        return !limited && vca_positive_exact_budget(a, e, out, budget);
                    }
                }
            }
        };
        match step {
            Step::Empty => {}
            Step::One(ends) => out.push((RootInterval::cell(c, k - e), ends)),
            Step::Split(ql, qr) => {
                let c2 = Integer::from(2) * &c;
                stack.push((qr, &c2 + Integer::from(1), k + 1));
                stack.push((ql, c2, k + 1));
            }
        }
    }
    true
}

/// [`vca_isolate_checked`] within `budget` work units (`n^2` machine operations each, see
/// [`vca_positive_budget`]) for both half-lines together: the same cells and flags when it
/// finishes, `None` when the budget is spent first (the float filter's bounded race, issue 18).
pub(crate) fn vca_isolate_budget(p: &ZPoly, budget: u64) -> Option<Vec<(RootInterval, bool)>> {
    let mut left = budget.min(u64::MAX - 1);
    let mut failed = false;
    let out = vca_isolate_with_budget(p, &mut |a, e, out| {
        if !failed && !vca_positive_budget(a, e, out, &mut left) {
            failed = true;
        }
    });
    if std::env::var_os("ROOTS_DEBUG").is_some() {
        eprintln!(
            "roots filter: exact race, {} of {budget} units{}",
            budget.min(u64::MAX - 1) - left,
            if failed { ", spent" } else { "" }
        );
    }
    (!failed).then_some(out)
}

/// VCA isolation of the roots of the square-free `a` (coefficients lowest degree first) in the
/// open window `(c / 2^k, (c + 1) / 2^k)`, whose two ends the caller has proved not to be
/// roots: the window is mapped onto `(0, 1)` by the exact node polynomial
/// `2^(k n) a((x + c) / 2^k)` (for `k < 0` first `a(2^(-k) y)`), isolated there by the filtered
/// VCA, and the cells mapped back exactly (`(c 2^l + d) / 2^(l + k)` for the cell `d / 2^l`).
/// The flags are those of [`vca_isolate_checked`]. Used by the general float filter for the
/// windows it cannot decide in `f64` (`roots::filter`).
pub(crate) fn vca_window(a: &[Integer], c: &Integer, k: i64) -> Vec<(RootInterval, bool)> {
    let (q0, kk) = if k >= 0 {
        (a.to_vec(), k)
    } else {
        (scaled_to_unit(a, -k), 0)
    };
    let q = node_polynomial(&q0, c, kk);
    let mut out = Vec::new();
    vca_positive(&q, 0, &mut out);
    out.into_iter()
        .map(|(r, f)| {
            let (d, l, exact) = r.parts();
            let num = (c << (l.max(0) as u64)) + d;
            let cell = if exact {
                RootInterval::exact(num, l + k)
            } else {
                RootInterval::cell(num, l + k)
            };
            (cell, f)
        })
        .collect()
}

/// All real roots of a square-free polynomial of positive degree, by VCA on the positive and
/// negative half-lines (0 tested exactly), sorted increasingly.
#[cfg(test)]
pub(crate) fn vca_isolate(p: &ZPoly) -> Vec<RootInterval> {
    vca_isolate_checked(p).into_iter().map(|x| x.0).collect()
}

/// [`vca_isolate`], each cell with a flag: `true` if neither end of the cell is a root (proved
/// on the way; `false` means not checked).
pub(crate) fn vca_isolate_checked(p: &ZPoly) -> Vec<(RootInterval, bool)> {
    vca_isolate_with(p, vca_positive)
}

/// [`vca_isolate`] with exact arithmetic only (the reference twin of the filtered version).
#[cfg(test)]
pub(crate) fn vca_isolate_exact(p: &ZPoly) -> Vec<RootInterval> {
    vca_isolate_with(p, vca_positive_exact)
        .into_iter()
        .map(|x| x.0)
        .collect()
}

/// Cells with their flags, as the half-line isolations push them.
type Cells = Vec<(RootInterval, bool)>;

type HalfLine = fn(&[Integer], i64, &mut Cells);

fn vca_isolate_with(p: &ZPoly, vca_positive: HalfLine) -> Vec<(RootInterval, bool)> {
    vca_isolate_with_budget(p, &mut |a, e, out| vca_positive(a, e, out))
}

fn vca_isolate_with_budget(
    p: &ZPoly,
    vca_positive: &mut dyn FnMut(&[Integer], i64, &mut Cells),
) -> Vec<(RootInterval, bool)> {
    let mut out = Vec::new();
    let mut a = p.coeffs().to_vec();
    if a[0] == 0 {
        out.push((RootInterval::exact(Integer::from(0), 0), true));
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
    out.extend(negs.into_iter().map(|(r, f)| (r.mirrored(), f)));
    if p.coeffs()[0] == 0 {
        // 0 was divided out: the flags speak of p / x, whose cells may end at the root 0
        for x in out.iter_mut() {
            x.1 = false;
        }
    }
    out.sort_by_key(|x| x.0.lo());
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn int(bits: u32, seed: &[u32]) -> Integer {
        let mut x = Integer::from(1);
        for (i, s) in seed.iter().enumerate() {
            if (i as u32) * 32 >= bits {
                break;
            }
            let take = (bits - i as u32 * 32).min(32);
            x = (x << take as u64) + Integer::from(s >> (32 - take));
        }
        x
    }

    fn check(p: &ZPoly) {
        let s = p.squarefree_part();
        if s.degree().unwrap_or(0) == 0 {
            return;
        }
        assert_eq!(vca_isolate(&s), vca_isolate_exact(&s), "for {s}");
        // the budgeted run: the same cells and flags when it finishes; with a large budget it
        // stops only at a root on a bisection point (then an exact root is among the cells);
        // nothing when it cannot start (one unit is less than the first node costs)
        let full = vca_isolate_checked(&s);
        match vca_isolate_budget(&s, 1 << 40) {
            Some(budgeted) => assert_eq!(
                budgeted.iter().map(|x| (&x.0, x.1)).collect::<Vec<_>>(),
                full.iter().map(|x| (&x.0, x.1)).collect::<Vec<_>>(),
                "budgeted run for {s}"
            ),
            None => assert!(
                full.iter().any(|x| x.0.is_exact()),
                "a large budget stopped without a root on a bisection point for {s}"
            ),
        }
        if s.coeffs()[0] != 0 && s.degree() > Some(1) {
            assert!(vca_isolate_budget(&s, 1).is_none(), "one unit for {s}");
        }
    }

    #[test]
    fn filtered_vca_equals_exact_vca_on_hard_cases() {
        let lin = |a: i64, b: i64| ZPoly::from_i64s(&[a, b]);
        // Mignotte x^12 - 2 (100 x - 1)^2: two roots ~1e-24 apart (forces exact fallbacks)
        let mig = ZPoly::monomial(Integer::from(1), 12)
            .sub(&ZPoly::from_i64s(&[-1, 100]).pow(2).scale(&Integer::from(2)));
        check(&mig);
        // dyadic roots at bisection points (the exact restart), next to irrational ones
        check(
            &lin(-1, 2)
                .mul(&lin(-3, 4))
                .mul(&ZPoly::from_i64s(&[-2, 0, 1])),
        );
        check(&lin(0, 1).mul(&lin(1, 1)).mul(&lin(-5, 8)));
        // Wilkinson-like: roots 1..12
        let mut w = ZPoly::from_i64s(&[1]);
        for r in 1..=12 {
            w = w.mul(&lin(-r, 1));
        }
        check(&w);
        // two roots 2^-80 apart: (2^80 x - 2^80 - 1)(x - 1)(x^2 - 3)
        let t = Integer::from(1) << 80u64;
        let close = ZPoly::new(vec![-(&t + Integer::from(1)), t.clone()])
            .mul(&lin(-1, 1))
            .mul(&ZPoly::from_i64s(&[-3, 0, 1]));
        check(&close);
        // coefficient sizes far apart (dynamic range beyond f64 in one polynomial)
        let huge = Integer::from(1) << 3000u64;
        let wide = ZPoly::new(vec![Integer::from(-3), Integer::from(0), huge.clone()])
            .mul(&ZPoly::new(vec![-huge, Integer::from(0), Integer::from(1)]));
        check(&wide);
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(48))]
        /// Random products of linear and quadratic factors with big coefficients (130- to
        /// 2000-bit products), and near-degenerate ones with two roots `2^-d` apart: the
        /// filtered VCA returns exactly the cells of the exact VCA.
        #[test]
        fn filtered_vca_equals_exact_vca(
            words in proptest::collection::vec(any::<u32>(), 40..41),
            signs in proptest::collection::vec(any::<bool>(), 12..13),
            bits in 4u32..400,
            gap in 1u32..120,
            near in any::<bool>(),
        ) {
            let mut p = ZPoly::from_i64s(&[1]);
            let mut w = words.chunks(13);
            let mut sg = signs.iter();
            let mut next = |b: u32| {
                let x = int(b, w.next().unwrap_or(&[7]));
                if *sg.next().unwrap_or(&false) { -x } else { x }
            };
            for _ in 0..2 {
                p = p.mul(&ZPoly::new(vec![next(bits), next(bits)]));
            }
            let (a, b, c) = (next(bits), next(bits), next(bits));
            p = p.mul(&ZPoly::new(vec![c, b, a]));
            if near {
                // (x - r)(x - r - 2^-gap) scaled: roots r = u / 2^16 + 1/3 style, close pair
                let u = next(16);
                let d = Integer::from(3) << (gap as u64);
                // 3 2^gap x - (3 u 2^gap + 2^gap) and 3 2^gap x - (3 u 2^gap + 2^gap + 3)
                let r0 = Integer::from(3) * &u * (Integer::from(1) << gap as u64)
                    + (Integer::from(1) << gap as u64);
                p = p
                    .mul(&ZPoly::new(vec![-r0.clone(), d.clone()]))
                    .mul(&ZPoly::new(vec![-(r0 + Integer::from(3)), d]));
            }
            check(&p);
        }
    }
}
