//! The fast refinement through the substitution `x^g -> z` (`docs/roots.md`, "Sparse
//! polynomials"): the roots of `s(x) = q(x^g)` to the requested precision with **no** exact
//! evaluation of `s`.
//!
//! For a root `zeta` of `q` isolated by the closed `[zlo, zhi]` (no other root of `q` there):
//!
//! 1. a short interval `(a, b)` around `zeta` with `zlo <= a < b <= zhi` and exact signs
//!    `q(a) q(b) < 0` (so `zeta` is in `(a, b)`): a double-double Newton approximation of `zeta`
//!    with two exact signs of the short `q` at dyadics around it, or, when those do not
//!    bracket it (ill-conditioned `q`), exact quadratic interval refinement on `q`;
//! 2. for `zeta > 0` the candidate cell `(l, u) = (c / 2^k, (c + 1) / 2^k)` of `x = zeta^(1/g)`
//!    at the caller's level `k`, from a double-double approximation of `x`;
//! 3. certified bounds of `l^g` and `u^g` by integer exponentiation with directed truncation
//!    ([`pow_bounds`]: every intermediate rounded down for the lower bound, up for the upper);
//!    the cell is accepted iff
//!    `zlo <= low(l^g)`, `up(l^g) <= a`, `b <= low(u^g)`, `up(u^g) <= zhi`.
//!
//! Proof. `t -> t^g` is increasing on `[0, inf)`. Then `l^g <= a < zeta < b <= u^g`, so
//! `x = zeta^(1/g)` lies in the open `(l, u)`; any root `y` of `s` in `[l, u]` has
//! `y^g` in `[l^g, u^g]`, a subset of `[zlo, zhi]`, so `y^g = zeta` and `y = x` (`y >= 0`).
//! So `(l, u)` holds exactly one root of the square-free `s`, a simple one, and neither end is
//! a root (`l^g < zeta < u^g`): the signs of `s` at the ends are nonzero and opposite, which is
//! what a [`RootInterval`] cell asserts. For even `g` the mirrored cell `(-u, -l)` isolates `-x`
//! (`s` is even); for odd `g` and `zeta < 0` the same argument on `-zeta` and `q(-z)` gives the
//! cell of `-|zeta|^(1/g)`.

use super::cells::Bracket;
use super::dd_poly::DdPoly;
use super::dyadic::{dyadic_to_rational, shift, sign_dyadic};
use super::root_interval::RootInterval;
use crate::exact::traits::{ExactFrom, RoundingFrom, RoundingMode, SignificantBits};
use crate::exact::{Integer, Natural, Rational};
use crate::interval::Dd;
use crate::poly::ZPoly;

/// The cells of the roots of `s(x) = q(x^g)` that come from the root of `q` isolated by the
/// bracket `z` (not an exact root), at the level `bits - floor(log2 |x|)` (relative width at
/// most `2^-bits`); empty for a negative root of `q` and even `g`. `wide` is a closed interval
/// holding `z` and no other real root of `q` (between the neighbouring brackets), used as
/// `[zlo, zhi]` of the module documentation. `None`: not decided here (the caller's exact path
/// takes over).
pub(super) fn substituted_cells(
    q: &ZPoly,
    dq: &DdPoly,
    z: &Bracket,
    wide: &(Rational, Rational),
    g: usize,
    bits: u64,
) -> Option<Vec<Bracket>> {
    if matches!(z, Bracket::Exact(_)) || bits > 400 {
        return None;
    }
    let (zlo, zhi) = wide.clone();
    let lg = usize::BITS as i64 - g.leading_zeros() as i64; // ceil-ish log2 g
    let rel = bits as i64 + 14 - lg + 1;
    let (a, b) = z_interval(q, dq, z, &zlo, &zhi, rel, g)?;
    let even = g.is_multiple_of(2);
    if b <= 0 {
        if even {
            return Some(Vec::new());
        }
        let cell = positive_cell(&(-&b), &(-&a), &(-&zhi), &(-&zlo), g, bits)?;
        return Some(vec![Bracket::Cell(cell.mirrored())]);
    }
    if a < 0 {
        return None;
    }
    let cell = positive_cell(&a, &b, &zlo, &zhi, g, bits)?;
    let mut out = Vec::with_capacity(2);
    if even {
        out.push(Bracket::Cell(cell.clone().mirrored()));
    }
    out.push(Bracket::Cell(cell));
    Some(out)
}

/// `(a, b)` with `zlo <= a < b <= zhi`, `q(a) q(b) < 0` (exact signs) and `b - a` at most about
/// `2^-rel |zeta|`: double-double Newton and two signs, else exact refinement on `q`.
fn z_interval(
    q: &ZPoly,
    dq: &DdPoly,
    z: &Bracket,
    zlo: &Rational,
    zhi: &Rational,
    rel: i64,
    g: usize,
) -> Option<(Rational, Rational)> {
    let centre = z.centre();
    if rel <= 400 {
        match newton_interval(q, dq, centre, zlo, zhi, rel, g) {
            Ok(r) => return Some(r),
            Err(why) => super::debug(why),
        }
    }
    // exact: a cell of q inside the bracket, refined by QIR
    let mut cell = super::cells::to_cell(q, z)?;
    if cell.width_log2_neg().is_some_and(|k| k < 4) {
        cell.refine(q, 4).ok()?;
    }
    cell.refine_relative(q, rel.max(1) as u64 + 2).ok()?;
    if cell.is_exact() {
        return None;
    }
    let (a, b) = (cell.lo(), cell.hi());
    (zlo <= &a && &b <= zhi).then_some((a, b))
}

/// `(a, b)` as in [`z_interval`] by Newton's method: double-double steps from `centre`, then
/// up to three steps with the **exact** value `q(z)` at a dyadic `z` (the double-double
/// derivative), then the dyadics `a < b` three grid steps apart around the result, accepted by
/// exact signs (the iteration only proposes; the two signs and the bracket prove).
fn newton_interval(
    q: &ZPoly,
    dq: &DdPoly,
    centre: f64,
    zlo: &Rational,
    zhi: &Rational,
    rel: i64,
    g: usize,
) -> Result<(Rational, Rational), &'static str> {
    let zn = dq.newton_stall(centre, 64).ok_or("dd newton")?;
    let zf = zn.hi();
    if !(zf.is_finite() && zf != 0.0) {
        return Err("dd newton not finite");
    }
    let ez = zf.abs().log2().floor() as i64;
    let z0 = zn.mid_rational().ok_or("dd midpoint")?;
    let (zr, hit) = newton_exact(q, dq, z0, ez, rel, 3, true).ok_or("exact newton")?;
    if hit {
        // zeta = zr exactly: any a < zr < b in the bracket will do
        if rational_gth_root(&zr, g) {
            return Err("rational root of s");
        }
        let az = if zr < 0 { -zr.clone() } else { zr.clone() };
        let d = shift(&az, -rel);
        let (a, b) = (&zr - &d, &zr + &d);
        if !(zlo <= &a && &b <= zhi) {
            return Err("bracket too narrow around an exact root of q");
        }
        return Ok((a, b));
    }
    let mut zr = zr;
    for retry in [true, false] {
        let j = rel - ez;
        let c0 = Integer::rounding_from(&shift(&zr, j), RoundingMode::Floor).0;
        let (ca, cb) = (&c0 - Integer::from(1), &c0 + Integer::from(2));
        let (a, b) = (dyadic_to_rational(&ca, j), dyadic_to_rational(&cb, j));
        if !(zlo <= &a && &b <= zhi) {
            return Err("newton left the bracket");
        }
        let (sa, sb) = (
            sign_dyadic(q.coeffs(), &ca, j),
            sign_dyadic(q.coeffs(), &cb, j),
        );
        if sa * sb < 0 {
            return Ok((a, b));
        }
        if !retry {
            break;
        }
        // the early exit misjudged (close roots of q: a large quadratic term): more exact steps
        match newton_exact(q, dq, zr.clone(), ez, rel, 4, false) {
            Some((z, false)) => zr = z,
            _ => break,
        }
    }
    Err("newton: no sign change")
}

/// Newton steps on `p` from `z` (magnitude about `2^ez`) with the exact value `p(z)` at a
/// dyadic on the grid `2^(ez - rel - 8)` and the double-double derivative `dp'` (`dp` is
/// `DdPoly::new(p)`), until the correction is below `2^(ez - rel - 4)` or after `steps`
/// steps. Only an approximation: callers prove with exact signs; the flag is `true` when
/// `p(z) = 0` exactly at the returned dyadic `z` (a proved rational root). `None` if something is
/// not finite.
pub(super) fn newton_exact(
    p: &ZPoly,
    dp: &DdPoly,
    z: Rational,
    ez: i64,
    rel: i64,
    steps: usize,
    fast_exit: bool,
) -> Option<(Rational, bool)> {
    let n = p.degree()? as i64;
    // `DdPoly::new` scales coefficients longer than 900 bits by `2^-dd_shift`
    let top = p
        .coeffs()
        .iter()
        .map(|c| c.unsigned_abs_ref().significant_bits() as i64)
        .max()
        .unwrap_or(0);
    let dd_shift = (top - 900).max(0);
    let mut zr = z;
    for _ in 0..steps {
        let j = rel + 8 - ez;
        let c = Integer::rounding_from(&shift(&zr, j), RoundingMode::Nearest).0;
        zr = dyadic_to_rational(&c, j);
        let v = super::dyadic::eval_dyadic(p.coeffs(), &c, j);
        if v == 0 {
            return Some((zr, true));
        }
        // p(z) = v 2^(-j n) ~ m 2^(sh - j n)
        let b = v.unsigned_abs_ref().significant_bits() as i64;
        let sh = (b - 60).max(0);
        let m = f64::rounding_from(&(&v >> (sh as u64)), RoundingMode::Nearest).0;
        let e = sh - j.max(0) * n - dd_shift;
        let zd = Dd::from_rational(&zr)?;
        let d = dp.deriv_dd(Dd::approx(zd.hi(), zd.lo())).hi();
        let r = m / d;
        if !(r.is_finite() && r != 0.0) {
            return None;
        }
        zr -= shift(&Rational::exact_from(r), e);
        // the correction is below the grid; or it is so small that, with a derivative good to
        // about 2^-45 relative, the new error is below the grid (an economy only: the callers'
        // exact signs decide)
        let lc = r.abs().log2().floor() as i64 + e;
        if lc < ez - rel - 4 || (fast_exit && lc < ez - rel + 40) {
            break;
        }
    }
    Some((zr, false))
}

/// Whether `|zeta|^(1/g)` is rational (numerator and denominator in lowest terms perfect
/// `g`-th powers); then the exact path reports the root itself.
fn rational_gth_root(zeta: &Rational, g: usize) -> bool {
    use crate::exact::traits::{FloorRoot, Pow};
    let (n, d) = (zeta.numerator_ref(), zeta.denominator_ref());
    let (rn, rd) = (n.floor_root(g as u64), d.floor_root(g as u64));
    (&rn).pow(g as u64) == *n && (&rd).pow(g as u64) == *d
}

/// The cell of `x = zeta^(1/g)` for the root `zeta > 0` in `(a, b)`, `0 <= a`, holding the only
/// root of `q` in `[zlo, zhi]`, at the level `bits - floor(log2 x)`, certified as in the module
/// documentation; `None` if the three candidate cells around the approximation fail.
fn positive_cell(
    a: &Rational,
    b: &Rational,
    zlo: &Rational,
    zhi: &Rational,
    g: usize,
    bits: u64,
) -> Option<RootInterval> {
    let zm = (a + b) / Rational::from(2);
    let x = gth_root_dd(&zm, g)?;
    let xf = x.hi();
    if !(xf.is_finite() && xf > 0.0) {
        return None;
    }
    let e = xf.log2().floor() as i64;
    let k = bits as i64 - e;
    let xr = x.mid_rational()?;
    let mut c = Integer::rounding_from(&shift(&xr, k), RoundingMode::Floor).0;
    let prec = bits + 64 + 2 * (usize::BITS - g.leading_zeros()) as u64;
    let kg = k * g as i64;
    // bounds of (c / 2^k)^g as rationals
    let bounds = |c: &Integer| -> Option<(Rational, Rational)> {
        if *c < 0 {
            return None;
        }
        let n = c.unsigned_abs_ref().clone();
        let (ml, el) = pow_bound(&n, g as u64, prec, false);
        let (mu, eu) = pow_bound(&n, g as u64, prec, true);
        // exact shifts (no gcd of a product)
        Some((
            dyadic_to_rational(&Integer::from(ml), kg - el),
            dyadic_to_rational(&Integer::from(mu), kg - eu),
        ))
    };
    let mut lower = bounds(&c)?;
    let mut upper = bounds(&(&c + Integer::from(1)))?;
    for _ in 0..3 {
        let l_ok = zlo <= &lower.0 && &lower.1 <= a;
        let u_ok = b <= &upper.0 && &upper.1 <= zhi;
        if l_ok && u_ok {
            return Some(RootInterval::cell(c, k));
        }
        if !l_ok && u_ok && lower.1 > *a {
            // x may be below l: one cell down
            c -= Integer::from(1);
            upper = lower;
            lower = bounds(&c)?;
        } else if l_ok && !u_ok && upper.0 < *b {
            c += Integer::from(1);
            lower = upper;
            upper = bounds(&(&c + Integer::from(1)))?;
        } else {
            return None;
        }
    }
    None
}

/// `zeta^(1/g)` for `zeta > 0` in double-double: the `f64` power, then three Newton steps on
/// `t^g - zeta` with `t^g` by double-double squaring (claims nothing; certified by the caller).
fn gth_root_dd(zeta: &Rational, g: usize) -> Option<Dd> {
    let z = Dd::from_rational(zeta)?;
    let z = Dd::approx(z.hi(), z.lo());
    if !(z.hi() > 0.0 && z.hi().is_normal()) {
        return None;
    }
    let mut t = Dd::approx(z.hi().powf(1.0 / g as f64), 0.0);
    for _ in 0..3 {
        let tg = dd_pow(t, g);
        if !(tg.hi().is_finite() && tg.hi() > 0.0) {
            return None;
        }
        let f = tg.approx_add(Dd::approx(-z.hi(), -z.lo()));
        // t - (t^g - zeta) / (g t^(g-1)) = t - (f / t^g) t / g
        let corr = f.hi() / tg.hi() * t.hi() / g as f64;
        if !corr.is_finite() {
            return None;
        }
        t = t.approx_add(Dd::approx(-corr, 0.0));
    }
    Some(t)
}

/// `t^g` in double-double (approximate).
fn dd_pow(t: Dd, g: usize) -> Dd {
    let mut r = Dd::approx(1.0, 0.0);
    let mut b = t;
    let mut n = g;
    loop {
        if n & 1 == 1 {
            r = r.approx_mul(b);
        }
        n >>= 1;
        if n == 0 {
            return r;
        }
        b = b.approx_mul(b);
    }
}

/// `(m, e)` with `m 2^e <= n^g` (`up == false`) or `>= n^g` (`up`), `m` of at most `prec + 1`
/// bits: exponentiation by squaring on truncated mantissas, every truncation rounded the same
/// way. Correct since all factors are non-negative and multiplication is monotone on them.
pub(super) fn pow_bound(n: &Natural, g: u64, prec: u64, up: bool) -> (Natural, i64) {
    let trunc = |m: Natural, e: i64| -> (Natural, i64) {
        let b = m.significant_bits();
        if b <= prec {
            return (m, e);
        }
        let sh = b - prec;
        let mut t = m >> sh;
        if up {
            t += Natural::from(1u32);
        }
        (t, e + sh as i64)
    };
    let (mut rm, mut re) = (Natural::from(1u32), 0i64);
    let (mut bm, mut be) = trunc(n.clone(), 0);
    let mut k = g;
    loop {
        if k & 1 == 1 {
            (rm, re) = trunc(&rm * &bm, re + be);
        }
        k >>= 1;
        if k == 0 {
            return (rm, re);
        }
        (bm, be) = trunc(&bm * &bm, 2 * be);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::traits::Pow;
    use crate::roots::dyadic::pow2;

    #[test]
    fn pow_bounds_enclose_the_exact_power() {
        for (n, g, prec) in [
            (3u64, 250u64, 40u64),
            (12345, 7, 20),
            (2, 64, 8),
            (999, 3, 200),
        ] {
            let nn = Natural::from(n);
            let exact = (&nn).pow(g);
            let (ml, el) = pow_bound(&nn, g, prec, false);
            let (mu, eu) = pow_bound(&nn, g, prec, true);
            let lo = Rational::from(ml) * pow2(el);
            let hi = Rational::from(mu) * pow2(eu);
            let ex = Rational::from(exact);
            assert!(lo <= ex && ex <= hi, "n={n} g={g}");
            // and tight: relative width below 2^(8 - prec)
            let w = (&hi - &lo) / &ex;
            assert!(w <= pow2(8 - prec as i64), "n={n} g={g} not tight");
        }
    }
}
