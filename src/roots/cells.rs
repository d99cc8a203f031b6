//! Isolated real roots as the float filter hands them on: [`Bracket`]s (a dyadic cell, a
//! rational interval proved to hold exactly one root, or the exact root), exact signs at dyadic
//! points ([`Signer`], through `q` when `s(x) = q(x^g)`), and the search for a dyadic cell inside
//! a bracket. Shared by `filter`, `substitute` and `cluster`.

use super::dyadic::{dyadic_to_rational, pow2, shift, sign_dyadic};
use super::root_interval::RootInterval;
use crate::exact::traits::{IsPowerOf2, RoundingFrom, RoundingMode, SignificantBits};
use crate::exact::{Integer, Rational};
use crate::poly::ZPoly;

/// One isolated real root of the square-free `s`.
#[derive(Clone, Debug)]
pub(crate) enum Bracket {
    /// A dyadic cell whose ends have opposite nonzero exact signs, or an exact root.
    Cell(RootInterval),
    /// The only root of `s` in the closed `[lo, hi]` (rational ends): the real extent of a
    /// proved inclusion disc, or from the substitution `x^g -> z` (then the end signs are
    /// opposite and nonzero).
    Rat { lo: Rational, hi: Rational },
    /// The rational root itself (proved by a zero sign).
    Exact(Rational),
    /// A dyadic cell of the exact isolation (ends with opposite nonzero exact signs: the only
    /// root of `s` in the closed cell) that the caller refines by the float-guided snap, with
    /// an `f64` starting point for Newton's method (an `f64` Aberth approximation in the cell,
    /// or its midpoint). Only a hint: the snap proves by exact signs, and the cell itself is
    /// the fallback.
    Isolated { cell: RootInterval, start: f64 },
}

impl Bracket {
    /// The ends as rationals.
    pub(crate) fn ends(&self) -> (Rational, Rational) {
        match self {
            Bracket::Cell(c) => (c.lo(), c.hi()),
            Bracket::Rat { lo, hi } => (lo.clone(), hi.clone()),
            Bracket::Exact(x) => (x.clone(), x.clone()),
            Bracket::Isolated { cell, .. } => (cell.lo(), cell.hi()),
        }
    }

    /// A rough `f64` position (the midpoint, or the start of an isolated cell): a starting
    /// point for Newton.
    pub(crate) fn centre(&self) -> f64 {
        if let Bracket::Isolated { start, .. } = self {
            return *start;
        }
        let (lo, hi) = self.ends();
        f64::rounding_from(&((lo + hi) / Rational::from(2)), RoundingMode::Nearest).0
    }
}

/// The largest `g` dividing every exponent with a nonzero coefficient (`1` if none; `0` for
/// a constant).
pub(crate) fn exponent_gcd(a: &[Integer]) -> usize {
    let mut g = 0usize;
    for (i, c) in a.iter().enumerate() {
        if *c != 0 {
            let (mut x, mut y) = (g, i);
            while y != 0 {
                (x, y) = (y, x % y);
            }
            g = x;
        }
    }
    g
}

/// `t^g` exactly.
pub(crate) fn pow_rational(t: &Rational, g: usize) -> Rational {
    use crate::exact::traits::Pow;
    t.pow(g as u64)
}

/// `floor(log2 |t|)` roughly (within one), `0` for zero.
pub(crate) fn log2_approx(t: &Rational) -> i64 {
    if *t == 0 {
        return 0;
    }
    let (n, d) = (t.numerator_ref(), t.denominator_ref());
    n.significant_bits() as i64 - d.significant_bits() as i64
}

/// Exact signs of a square-free `s` at dyadic points; for `s(x) = q(x^g)` through `q` at
/// `x^g` (one power and a short evaluation instead of `deg s` big multiplications).
pub(crate) struct Signer<'a> {
    s: &'a ZPoly,
    sparse: Option<(ZPoly, usize)>,
}

impl<'a> Signer<'a> {
    /// The signer of `s`, through the substitution when every exponent shares a factor.
    pub(crate) fn new(s: &'a ZPoly) -> Signer<'a> {
        let a = s.coeffs();
        let g = exponent_gcd(a);
        let sparse =
            (g > 1 && a.len() > 2).then(|| (ZPoly::new(a.iter().step_by(g).cloned().collect()), g));
        Signer { s, sparse }
    }

    /// The sign of `s(c / 2^k)`.
    pub(crate) fn sign(&self, c: &Integer, k: i64) -> i32 {
        match &self.sparse {
            None => sign_dyadic(self.s.coeffs(), c, k),
            Some((q, g)) => {
                use crate::exact::traits::Pow;
                sign_dyadic(q.coeffs(), &c.pow(*g as u64), k * *g as i64)
            }
        }
    }

    /// The sign of `s(x)` at a rational.
    pub(crate) fn sign_rat(&self, x: &Rational) -> i32 {
        match &self.sparse {
            None => sign_at_rational(self.s, x),
            Some((q, g)) => q.sign_at(&pow_rational(x, *g)),
        }
    }
}

/// The exact sign of `s(x)`: through [`sign_dyadic`] when `x` is dyadic (the float filter's
/// points and ends all are), else [`ZPoly::sign_at`].
pub(crate) fn sign_at_rational(s: &ZPoly, x: &Rational) -> i32 {
    let d = x.denominator_ref();
    if d.is_power_of_2() {
        let k = d.significant_bits() as i64 - 1;
        let n = Integer::from(x.numerator_ref().clone());
        return sign_dyadic(s.coeffs(), &if *x < 0 { -n } else { n }, k);
    }
    s.sign_at(x)
}

/// A dyadic cell for a bracket (already one, or found by exact signs inside it).
pub(crate) fn to_cell(s: &ZPoly, b: &Bracket) -> Option<RootInterval> {
    match b {
        Bracket::Cell(c) | Bracket::Isolated { cell: c, .. } => Some(c.clone()),
        Bracket::Exact(_) => None,
        _ => {
            let (lo, hi) = b.ends();
            cell_inside(&Signer::new(s), &lo, &hi)
        }
    }
}

/// An aligned dyadic cell (or an exact root) inside the closed `[lo, hi]`, which holds exactly
/// one root of the square-free `s`: grid points of a level with at least four points in the
/// interval are tested by exact signs from the left; the first sign change (or the upper end)
/// narrows the interval, until a sign change between two grid points is found.
pub(crate) fn cell_inside(s: &Signer, lo: &Rational, hi: &Rational) -> Option<RootInterval> {
    let (mut lo, mut hi) = (lo.clone(), hi.clone());
    let s_lo = s.sign_rat(&lo);
    if s_lo == 0 {
        return Some(exact_cell(&lo));
    }
    if s.sign_rat(&hi) == 0 {
        return Some(exact_cell(&hi));
    }
    for _ in 0..200 {
        let w = &hi - &lo;
        let k = 2 - log2_approx(&w) + 1;
        let g1 = Integer::rounding_from(&(&lo * pow2(k)), RoundingMode::Floor).0 + Integer::from(1);
        let gl =
            Integer::rounding_from(&(&hi * pow2(k)), RoundingMode::Ceiling).0 - Integer::from(1);
        let mut g = g1;
        let mut prev: Option<Integer> = None;
        let mut moved = false;
        while g <= gl {
            let sg = s.sign(&g, k);
            if sg == 0 {
                return Some(RootInterval::exact(g, k));
            }
            if sg != s_lo {
                match prev {
                    Some(p) => return Some(RootInterval::cell(p, k)),
                    None => {
                        hi = dyadic_to_rational(&g, k);
                        moved = true;
                    }
                }
                break;
            }
            prev = Some(g.clone());
            g += Integer::from(1);
        }
        if !moved {
            if let Some(p) = prev {
                lo = dyadic_to_rational(&p, k);
            }
        }
    }
    None
}

/// The exact root `x` as a [`RootInterval`] when dyadic; otherwise `None` is never returned:
/// a non-dyadic rational root is isolated by the cell `(floor(x 2^k), +1) / 2^k` at a level
/// where it is the only root (the caller refines).
pub(crate) fn exact_cell(x: &Rational) -> RootInterval {
    let d = x.denominator_ref();
    if d.is_power_of_2() {
        let k = d.significant_bits() as i64 - 1;
        let n = Integer::from(x.numerator_ref().clone());
        RootInterval::exact(if *x < 0 { -n } else { n }, k)
    } else {
        // a rational root is never the end of a dyadic cell; callers only meet dyadic ends
        let f = Integer::rounding_from(x, RoundingMode::Floor).0;
        RootInterval::cell(f, 0)
    }
}

/// A cell of level `k` (width `2^-k`) holding the root of the square-free `s` isolated by the
/// closed `[lo, hi]`, guided by the approximation `x`: the grid cell around `x` and up to two
/// neighbours towards the root are tried; a cell is accepted only if it lies in `[lo, hi]` and
/// the exact signs of `s` at its ends are opposite and nonzero (then it holds a root, which is
/// the root since `[lo, hi]` holds only one); a grid point where `s` vanishes is the root.
/// `None`: not found (the caller refines exactly).
pub(crate) fn snap_cell(
    s: &Signer,
    lo: &Rational,
    hi: &Rational,
    x: &Rational,
    k: i64,
) -> Option<RootInterval> {
    let mut c = Integer::rounding_from(&shift(x, k), RoundingMode::Floor).0;
    let one = Integer::from(1);
    let mut s_c = s.sign(&c, k);
    // the sign at `lo`, computed once when first needed
    let mut s_lo_cell: Option<i32> = None;
    for _ in 0..3 {
        let d = &c + &one;
        if dyadic_to_rational(&c, k) < *lo || dyadic_to_rational(&d, k) > *hi {
            return None;
        }
        if s_c == 0 {
            return Some(RootInterval::exact(c, k));
        }
        let s_d = s.sign(&d, k);
        if s_d == 0 {
            return Some(RootInterval::exact(d, k));
        }
        if s_c != s_d {
            return Some(RootInterval::cell(c, k));
        }
        // same signs: the root is on the side where the sign differs from the lower end's;
        // the sign at lo is not known for float brackets, so compare with the slope guess
        let s_lo = *s_lo_cell.get_or_insert_with(|| s.sign_rat(lo));
        if s_lo == 0 {
            return None;
        }
        if s_c == s_lo {
            // root above d
            c = d;
            s_c = s_d;
        } else {
            c -= &one;
            s_c = s.sign(&c, k);
        }
    }
    None
}
