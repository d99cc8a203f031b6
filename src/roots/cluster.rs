//! Small windows of the float filter decided without Descartes/VCA (`docs/roots.md`, "Windows
//! of one or two roots").
//!
//! A window `[lo, hi]` of the filter covers disc components holding `K` roots of the
//! square-free `s` (real or not), and every real root of `s` in `[lo, hi]` is one of them
//! ([`super::filter`], step 3). With nonzero exact signs at the ends, the number of real roots
//! in `(lo, hi)` has the parity of the sign change (all roots are simple). So:
//!
//! * `K = 1`: a sign change means exactly one real root, isolated by `[lo, hi]`; no sign change
//!   means none.
//! * `K = 2`, or `K = 3` without a sign change: a sign change means exactly one real root
//!   (`K = 2`). Without one, there are zero or two (`K = 3`: even, at most three);
//!   a point `c` in `(lo, hi)` with `s(c)` of the opposite sign proves two, one in `(lo, c)` and
//!   one in `(c, hi)`, each then isolated by its closed half. The point is a critical point of
//!   `s` (between two real roots `s'` vanishes), approximated by Newton's method on `s'` with
//!   exact values of `s'` at dyadics ([`super::substitute::newton_exact`]) at increasing
//!   precision; it only proposes, the exact sign of `s(c)` proves. When no such point is found
//!   (a conjugate pair, or not resolved by 2000 bits) the window goes to Descartes/VCA.
//! * `K = 3` with a sign change: one or three real roots; two points `c1 < c2` with alternating
//!   exact signs prove three ([`split_three`]: the two critical points around the inflection
//!   point).

use super::cells::{sign_at_rational, snap_cell, Bracket, Signer};
use super::dd_poly::DdPoly;
use super::dyadic::{dyadic_to_rational, eval_dyadic, pow2};
use super::root_interval::RootInterval;
use super::substitute::newton_exact;
use crate::exact::traits::{ExactFrom, RoundingFrom, RoundingMode, SignificantBits};
use crate::exact::{Integer, Rational};
use crate::poly::ZPoly;

/// The roots of `s` in the window `[lo, hi]` covering `k <= 3` roots, as above; `None`: not
/// decided here.
///
/// With `refine_bits`, each of two roots split by a critical point `c` is also refined
/// ([`cell_by_newton`]): Newton's method with exact values of `s` and `s'`, started from the
/// quadratic model `c +- sqrt(-2 s(c) / s''(c))`, and the cell of the caller's level around the
/// result accepted by exact signs at its ends inside the proved half (else the half is returned
/// and the caller refines).
pub(super) fn split_small_window(
    s: &ZPoly,
    lo: f64,
    hi: f64,
    k: usize,
    refine_bits: Option<u64>,
) -> Option<Vec<Bracket>> {
    if !(lo.is_finite() && hi.is_finite() && lo < hi) || k == 0 || k > 3 {
        return None;
    }
    let (ql, qh) = (Rational::exact_from(lo), Rational::exact_from(hi));
    let (sl, sh) = (sign_at_rational(s, &ql), sign_at_rational(s, &qh));
    if sl == 0 || sh == 0 {
        return None;
    }
    if sl != sh {
        if k == 3 {
            return split_three(s, &ql, &qh, sl, 0.5 * (lo + hi), refine_bits);
        }
        return Some(vec![Bracket::Rat { lo: ql, hi: qh }]);
    }
    // equal signs: an even number of real roots, at most k (two for k = 3)
    if k == 1 {
        return Some(Vec::new());
    }
    let d = s.derivative();
    let dd = DdPoly::new(d.coeffs());
    let start = dd.newton(0.5 * (lo + hi), 8)?;
    let xf = start.hi();
    if !(xf.is_finite() && lo < xf && xf < hi) {
        return None;
    }
    let ex = if xf == 0.0 {
        ((hi - lo).abs().log2().floor() as i64).min(0)
    } else {
        xf.abs().log2().floor() as i64
    };
    let mut c = start.mid_rational()?;
    let mut rel = 100i64;
    while rel <= 2000 {
        c = newton_exact(&d, &dd, c, ex, rel, 4, false)?.0;
        if !(ql < c && c < qh) {
            return None;
        }
        match sign_at_rational(s, &c) {
            0 => return None,
            sc if sc != sl => {
                let mut out = vec![
                    Bracket::Rat {
                        lo: ql,
                        hi: c.clone(),
                    },
                    Bracket::Rat {
                        lo: c.clone(),
                        hi: qh,
                    },
                ];
                if let Some(bits) = refine_bits {
                    let t = quadratic_offset(s, &c);
                    for (i, b) in out.iter_mut().enumerate() {
                        let (bl, bh) = b.ends();
                        let start = match &t {
                            Some(t) if i == 0 => &c - t,
                            Some(t) => &c + t,
                            None => (&bl + &bh) / Rational::from(2),
                        };
                        if let Some(cell) = cell_by_newton(s, &d, &bl, &bh, start, bits) {
                            *b = Bracket::Cell(cell);
                        }
                    }
                }
                return Some(out);
            }
            _ => rel *= 2,
        }
    }
    None
}

/// `x` as `(c, k)` with `x = c / 2^k` when it is dyadic.
fn dyadic_parts(x: &Rational) -> Option<(Integer, i64)> {
    use crate::exact::traits::IsPowerOf2;
    let d = x.denominator_ref();
    if !d.is_power_of_2() {
        return None;
    }
    let k = d.significant_bits() as i64 - 1;
    let n = Integer::from(x.numerator_ref().clone());
    Some((if *x < 0 { -n } else { n }, k))
}

/// `p(x)` for a dyadic `x` as `(m, e)` with `p(x) ~ m 2^e` (`m` an `f64` from the top 60 bits of
/// the exact value; `m = 0` iff `p(x) = 0`).
fn value(p: &ZPoly, x: &Rational) -> Option<(f64, i64)> {
    let (c, k) = dyadic_parts(x)?;
    let v = eval_dyadic(p.coeffs(), &c, k);
    let n = p.degree()? as i64;
    let b = v.unsigned_abs_ref().significant_bits() as i64;
    let sh = (b - 60).max(0);
    let m = f64::rounding_from(&(&v >> (sh as u64)), RoundingMode::Nearest).0;
    Some((m, sh - k.max(0) * n))
}

/// `sqrt(-2 s(c) / s''(c))`, the half-distance of the two roots of the quadratic model of `s`
/// at the critical point `c` (an approximation).
fn quadratic_offset(s: &ZPoly, c: &Rational) -> Option<Rational> {
    let (m1, e1) = value(s, c)?;
    let (m2, e2) = value(&s.derivative().derivative(), c)?;
    if m2 == 0.0 {
        return None;
    }
    let mut r = -2.0 * m1 / m2;
    let mut e = e1 - e2;
    if e.rem_euclid(2) == 1 {
        r *= 2.0;
        e -= 1;
    }
    if !(r.is_finite() && r > 0.0) {
        return None;
    }
    Some(Rational::exact_from(r.sqrt()) * pow2(e / 2))
}

/// A cell of level `max(bits - floor(log2 |x|), w + 4)` (`2^-w` about the distance of the
/// start from the nearer end of `[lo, hi]`)
/// around the root of `s` isolated by the closed `[lo, hi]`, from Newton's method with exact
/// values of `s` and `s' = d` at dyadics (at most 16 steps); accepted by [`snap_cell`] (exact
/// signs at its ends, inside `[lo, hi]`). `None`: not found.
fn cell_by_newton(
    s: &ZPoly,
    d: &ZPoly,
    lo: &Rational,
    hi: &Rational,
    start: Rational,
    bits: u64,
) -> Option<RootInterval> {
    let xf = f64::rounding_from(&start, RoundingMode::Nearest).0;
    if !xf.is_finite() {
        return None;
    }
    let e = if xf == 0.0 {
        0
    } else {
        xf.abs().log2().floor() as i64
    };
    // fine enough for a cell around the root to fit in [lo, hi]: from the start's distance to
    // the nearer end (the root is about as far from the critical point as the start)
    let dl = &start - lo;
    let dh = hi - &start;
    if dl <= 0 || dh <= 0 {
        return None;
    }
    let w = if dl < dh { dl } else { dh };
    let wl =
        w.denominator_ref().significant_bits() as i64 - w.numerator_ref().significant_bits() as i64;
    let k = (bits as i64 - e).max(wl + 4);
    let x = newton_point(s, d, start, k + 8, k + 4, 16)?;
    snap_cell(&Signer::new(s), lo, hi, &x, k)
}

/// Newton's method on `p` with exact values of `p` and `dp = p'` at dyadics of the grid `2^-j`,
/// from `start`, until the correction is below `2^-stop` (or `p` vanishes at a grid point), at
/// most `steps` steps. An approximation only (the callers prove with exact signs).
///
/// The iterate is kept as an integer dyadic `N / 2^J` (no rational normalisation): each step
/// rounds it to the nearest grid point `c / 2^j` (ties to even, as rounding the rational), takes
/// `p(c / 2^j) / p'(c / 2^j)` as `r 2^ec` from the top bits of the exact homogenised values
/// ([`value_at`]) and subtracts it exactly; the returned rational is the same iterate as the
/// rational recurrence `x <- round(x) - r 2^ec`.
fn newton_point(
    p: &ZPoly,
    dp: &ZPoly,
    start: Rational,
    j: i64,
    stop: i64,
    steps: usize,
) -> Option<Rational> {
    use crate::exact::traits::ShrRound;
    // the iterate N / 2^J
    let mut cur: Option<(Integer, i64)> = None;
    let mut start = Some(start);
    for _ in 0..steps {
        let c = match (cur.take(), start.take()) {
            (Some((nn, jj)), _) => {
                if jj > j {
                    (&nn).shr_round((jj - j) as u64, RoundingMode::Nearest).0
                } else {
                    nn << ((j - jj) as u64)
                }
            }
            (None, Some(x)) => Integer::rounding_from(&(&x * pow2(j)), RoundingMode::Nearest).0,
            (None, None) => return None,
        };
        let (m1, e1) = value_at(p, &c, j)?;
        if m1 == 0.0 {
            cur = Some((c, j));
            break;
        }
        let (m2, e2) = value_at(dp, &c, j)?;
        let r = m1 / m2;
        if !(r.is_finite() && r != 0.0) {
            return None;
        }
        let ec = e1 - e2;
        // r 2^ec = mr 2^(er + ec) exactly (r a normal or subnormal double)
        let (mr, er) = f64_parts(r);
        let t = er + ec;
        let jj = j.max(-t);
        let mut nn = c << ((jj - j) as u64);
        nn -= Integer::from(mr) << ((t + jj) as u64);
        cur = Some((nn, jj));
        if (r.abs().log2().floor() as i64) + ec < -stop {
            break;
        }
    }
    match (cur, start) {
        (Some((nn, jj)), _) => Some(dyadic_to_rational(&nn, jj)),
        (None, x) => x,
    }
}

/// `x = m 2^e` exactly for a finite nonzero double (`m` an integer of at most 53 bits).
fn f64_parts(x: f64) -> (i64, i64) {
    let bits = x.to_bits();
    let exp = ((bits >> 52) & 0x7ff) as i64;
    let frac = (bits & ((1u64 << 52) - 1)) as i64;
    let (m, e) = if exp == 0 {
        (frac, -1074)
    } else {
        (frac | (1i64 << 52), exp - 1075)
    };
    (if x < 0.0 { -m } else { m }, e)
}

/// [`value`] at the dyadic `c / 2^j` given by its integer parts (not necessarily reduced; the
/// same `m 2^e` up to a power of two moved between `m` and `e`).
fn value_at(p: &ZPoly, c: &Integer, j: i64) -> Option<(f64, i64)> {
    let v = eval_dyadic(p.coeffs(), c, j);
    let n = p.degree()? as i64;
    let b = v.unsigned_abs_ref().significant_bits() as i64;
    let sh = (b - 60).max(0);
    let m = f64::rounding_from(&(&v >> (sh as u64)), RoundingMode::Nearest).0;
    Some((m, sh - j.max(0) * n))
}

/// Three roots in a window with opposite end signs `sl`, `-sl` (so one or three real roots
/// there, at most three): two points `c1 < c2` with `s(c1) = -sl`, `s(c2) = sl` prove three,
/// isolated by `[lo, c1]`, `[c1, c2]`, `[c2, hi]`. The points are the critical points of `s`
/// around its inflection point `m` (a root of the second derivative, by Newton with exact
/// values), from the quadratic model of `s'` at `m` and Newton on `s'` with exact values; at
/// 100, 200, ..., 1600 bits. `None`: not found (the window goes to VCA).
fn split_three(
    s: &ZPoly,
    ql: &Rational,
    qh: &Rational,
    sl: i32,
    centre: f64,
    refine_bits: Option<u64>,
) -> Option<Vec<Bracket>> {
    let d1 = s.derivative();
    let d2 = d1.derivative();
    let d3 = d2.derivative();
    let dd2 = DdPoly::new(d2.coeffs());
    let start = dd2.newton_stall(centre, 64)?;
    let mf = start.hi();
    if !mf.is_finite() {
        return None;
    }
    let em = if mf == 0.0 {
        0
    } else {
        mf.abs().log2().floor() as i64
    };
    let mut m = start.mid_rational()?;
    if !(*ql < m && m < *qh) {
        return None;
    }
    let mut rel = 100i64;
    while rel <= 1600 {
        let (j, stop) = (rel + 8 - em, rel + 4 - em);
        m = newton_point(&d2, &d3, m, j, stop, 8)?;
        // the model s' ~ s'(m) + s'''(m) (x - m)^2 / 2 at the inflection point
        // (undefined while m is not yet precise: then the next precision)
        let Some(t) = quadratic_offset(&d1, &m) else {
            rel *= 2;
            continue;
        };
        let c1 = newton_point(&d1, &d2, &m - &t, j, stop, 8)?;
        let c2 = newton_point(&d1, &d2, &m + &t, j, stop, 8)?;
        if *ql < c1
            && c1 < c2
            && c2 < *qh
            && sign_at_rational(s, &c1) == -sl
            && sign_at_rational(s, &c2) == sl
        {
            let mut out = vec![
                Bracket::Rat {
                    lo: ql.clone(),
                    hi: c1.clone(),
                },
                Bracket::Rat {
                    lo: c1.clone(),
                    hi: c2.clone(),
                },
                Bracket::Rat {
                    lo: c2.clone(),
                    hi: qh.clone(),
                },
            ];
            if let Some(bits) = refine_bits {
                let starts = [
                    quadratic_offset(s, &c1).map(|t| &c1 - t),
                    Some(m.clone()),
                    quadratic_offset(s, &c2).map(|t| &c2 + t),
                ];
                for (b, st) in out.iter_mut().zip(starts) {
                    let (bl, bh) = b.ends();
                    let st = st.unwrap_or_else(|| (&bl + &bh) / Rational::from(2));
                    if let Some(cell) = cell_by_newton(s, &d1, &bl, &bh, st, bits) {
                        *b = Bracket::Cell(cell);
                    }
                }
            }
            return Some(out);
        }
        rel *= 2;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::traits::Pow;

    /// The rational recurrence `newton_point` implements on integer dyadics.
    fn newton_rational(
        p: &ZPoly,
        dp: &ZPoly,
        start: Rational,
        j: i64,
        stop: i64,
        steps: usize,
    ) -> Option<Rational> {
        let mut x = start;
        for _ in 0..steps {
            let c = Integer::rounding_from(&(&x * pow2(j)), RoundingMode::Nearest).0;
            x = dyadic_to_rational(&c, j);
            let (m1, e1) = value(p, &x)?;
            if m1 == 0.0 {
                break;
            }
            let (m2, e2) = value(dp, &x)?;
            let r = m1 / m2;
            if !(r.is_finite() && r != 0.0) {
                return None;
            }
            let ec = e1 - e2;
            x -= Rational::exact_from(r) * pow2(ec);
            if (r.abs().log2().floor() as i64) + ec < -stop {
                break;
            }
        }
        Some(x)
    }

    #[test]
    fn dyadic_newton_is_the_rational_newton() {
        // (x - 1)(x - 1 - 10^-40)(x - 1 + 10^-40)(x^2 - 3) and its derivatives, a cubic with a
        // rational root, a quadratic with irrational roots; grids from 2^2 to 2^400, starts
        // near and far from the roots and exactly on one
        let t = Integer::from(10).pow(40u64);
        let cl = ZPoly::new(vec![-Integer::from(1), Integer::from(1)])
            .mul(&ZPoly::new(vec![-(&t + Integer::from(1)), t.clone()]))
            .mul(&ZPoly::new(vec![-(&t - Integer::from(1)), t.clone()]))
            .mul(&ZPoly::from_i64s(&[-3, 0, 1]));
        let polys = [
            cl.clone(),
            cl.derivative(),
            cl.derivative().derivative(),
            ZPoly::from_i64s(&[-6, 11, -6, 1]),
            ZPoly::from_i64s(&[-2, 0, 1]),
            ZPoly::from_i64s(&[5, -3, 0, 0, 7]),
        ];
        let starts = [
            Rational::from(1),
            Rational::from(3) / Rational::from(2),
            Rational::from(-7) / Rational::from(5),
            Rational::from(1) + Rational::from(1) / Rational::from(t.clone()),
            Rational::from(2) / Rational::from(3),
            Rational::from(100),
            Rational::from(-1) / Rational::from(1024),
        ];
        for p in &polys {
            let d = p.derivative();
            for st in &starts {
                for j in [2i64, 20, 60, 108, 216, 400] {
                    for steps in [0usize, 1, 4, 8, 16] {
                        let stop = j - 4;
                        assert_eq!(
                            newton_point(p, &d, st.clone(), j, stop, steps),
                            newton_rational(p, &d, st.clone(), j, stop, steps),
                            "{p} from {st}, grid 2^-{j}, {steps} steps"
                        );
                    }
                }
            }
        }
    }
}
