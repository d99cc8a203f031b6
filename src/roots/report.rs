//! Certified real roots of any rational polynomial: distinct roots in an interval, each with an
//! isolating interval, its multiplicity and its value correctly rounded to a number of
//! significant digits. The library face of `resultant-cli roots`.

use super::dyadic::sign_dyadic;
use super::interval::{Bound, Interval};
use super::isolate::{isolate_real_roots, IsolationMethod};
use super::root_interval::RootInterval;
use super::squarefree::squarefree_mod_test;
use super::RootError;
use crate::error::AlgebraError;
use crate::exact::traits::SignificantBits;
use crate::exact::traits::SimplestRationalInInterval;
use crate::exact::{certified_significant_fast, format_significant_fast};
use crate::exact::{Integer, Rational};
use crate::poly::{QPoly, ZPoly, MAX_COEFF_DIGITS, MAX_PARSE_DEGREE};
use std::cmp::Ordering;

/// Largest degree accepted by [`real_roots_report`] (the parser's limit [`MAX_PARSE_DEGREE`]).
pub const MAX_REPORT_DEGREE: usize = MAX_PARSE_DEGREE as usize;
/// Largest number of decimal digits of a coefficient of the primitive integer polynomial
/// accepted by [`real_roots_report`] (the parser's limit [`MAX_COEFF_DIGITS`]).
pub const MAX_REPORT_COEFF_DIGITS: usize = MAX_COEFF_DIGITS as usize;
/// Largest number of significant digits [`real_roots_report`] prints.
pub const MAX_REPORT_DIGITS: usize = 10_000;

/// One distinct real root in a [`RootsReport`].
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct ReportedRoot {
    /// Lower end of the isolating interval.
    #[serde(with = "crate::exact::serde_rational")]
    pub lo: Rational,
    /// Upper end (`lo == hi` iff the root is the rational `lo`, proved by `P(lo) = 0`).
    #[serde(with = "crate::exact::serde_rational")]
    pub hi: Rational,
    /// The multiplicity of the root as a root of the input polynomial.
    pub multiplicity: usize,
    /// The root correctly rounded to the requested number of significant digits
    /// ([`crate::exact::format_significant`] notation: round half to even, `d.ddde-31` outside `[1e-5, 10^digits)`).
    pub value: String,
}

/// The real roots of a polynomial in an interval, as computed by [`real_roots_report`].
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct RootsReport {
    /// The degree of the input polynomial.
    pub degree: usize,
    /// Its square-free part: primitive, positive leading coefficient (`1` for a constant).
    pub squarefree: ZPoly,
    /// The distinct real roots in the interval, increasing.
    pub roots: Vec<ReportedRoot>,
}

impl RootsReport {
    /// The degree of the square-free part (the number of distinct complex roots).
    pub fn squarefree_degree(&self) -> usize {
        self.squarefree.degree().unwrap_or(0)
    }

    /// The number of distinct real roots in the interval (exact).
    pub fn real_roots(&self) -> usize {
        self.roots.len()
    }
}

/// Where a root is: a dyadic cell isolating it (no end is a root), or the exact rational.
pub(super) enum Loc {
    Cell(RootInterval),
    Exact(Rational),
}

impl Loc {
    pub(super) fn from_interval(r: RootInterval) -> Loc {
        match r.exact_value() {
            Some(x) => Loc::Exact(x),
            None => Loc::Cell(r),
        }
    }

    pub(super) fn ends(&self) -> (Rational, Rational) {
        match self {
            Loc::Cell(c) => (c.lo(), c.hi()),
            Loc::Exact(x) => (x.clone(), x.clone()),
        }
    }
}

/// Refines a cell one level (halving at least), turning it exact if the root is met.
fn refine_more(s: &ZPoly, loc: &mut Loc, bits: i64) {
    if let Loc::Cell(c) = loc {
        // cannot fail: the cell's ends have opposite nonzero signs (`isolate_real_roots`)
        let target = c.width_log2_neg().unwrap_or(0).max(bits);
        let _ = c.refine(s, target);
        if c.is_exact() {
            *loc = Loc::from_interval(c.clone());
        }
    }
}

/// The position of the root against the rational `x` (exact), and afterwards the cell does not
/// contain `x` in its closed interval unless the root is `x`.
///
/// For a cell `(lo, hi)` with `lo < x < hi`: `P(x) = 0` means the root is `x`; otherwise the
/// root is below `x` iff `P(lo)` and `P(x)` have opposite signs (one simple root in the cell).
fn locate(s: &ZPoly, loc: &mut Loc, x: &Rational) -> Ordering {
    let ord = match loc {
        Loc::Exact(r) => return (*r).cmp(x),
        Loc::Cell(c) => {
            let (lo, hi) = (c.lo(), c.hi());
            if hi <= *x {
                return Ordering::Less;
            }
            if lo >= *x {
                return Ordering::Greater;
            }
            let sx = s.sign_at(x);
            if sx == 0 {
                *loc = Loc::Exact(x.clone());
                return Ordering::Equal;
            }
            if s.sign_at(&lo) != sx {
                Ordering::Less
            } else {
                Ordering::Greater
            }
        }
    };
    // shrink until the cell lies on the proved side of x (terminates: the root is not x)
    loop {
        let (lo, hi) = loc.ends();
        if (ord == Ordering::Less && hi <= *x) || (ord == Ordering::Greater && lo >= *x) {
            return ord;
        }
        let bits = match loc {
            Loc::Cell(c) => c.width_log2_neg().unwrap_or(0) + 4,
            Loc::Exact(_) => return ord,
        };
        refine_more(s, loc, bits);
    }
}

/// `true` if the root is in the interval (exact).
pub(super) fn in_interval(s: &ZPoly, loc: &mut Loc, interval: &Interval) -> bool {
    let lower_ok = match interval.lower() {
        Bound::Unbounded => true,
        Bound::Open(a) => locate(s, loc, a) == Ordering::Greater,
        Bound::Closed(a) => locate(s, loc, a) != Ordering::Less,
    };
    if !lower_ok {
        return false;
    }
    match interval.upper() {
        Bound::Unbounded => true,
        Bound::Open(b) => locate(s, loc, b) == Ordering::Less,
        Bound::Closed(b) => locate(s, loc, b) != Ordering::Greater,
    }
}

/// The root correctly rounded to `digits` significant digits.
///
/// Rounding to `n` significant digits is monotone, so if both ends of an interval containing
/// the root round to the same string, so does the root ([`crate::exact::certified_significant`]). The cell is
/// refined (first to about `3.33 n + 8` relative bits) until that happens. It must happen unless
/// the root is a rounding boundary itself, which is then a rational `u/v`: once the width of the
/// interval is below `1/v^2`, `u/v` is the only rational with denominator at most `v` in it, so it
/// is the simplest rational of the interval; that candidate is tried exactly (`P(c) = 0`) at
/// every step, and a root found so is rounded exactly.
pub(super) fn decimal_value(s: &ZPoly, loc: &mut Loc, digits: usize) -> String {
    let bits0 = (digits as f64 * std::f64::consts::LOG2_10).ceil() as u64 + 8;
    if let Loc::Cell(c) = loc {
        let _ = c.refine_relative(s, bits0);
        if c.is_exact() {
            *loc = Loc::from_interval(c.clone());
        }
    }
    loop {
        let (lo, hi) = match loc {
            Loc::Exact(x) => return format_significant_fast(x, digits),
            Loc::Cell(c) => (c.lo(), c.hi()),
        };
        // the double-double hull of the ends, the exact formatter near a tie: exactly
        // `certified_significant`'s answer
        if let Some(v) = certified_significant_fast(&lo, &hi, digits) {
            return v;
        }
        let cand = Rational::simplest_rational_in_closed_interval(&lo, &hi);
        if s.sign_at(&cand) == 0 {
            *loc = Loc::Exact(cand);
            continue;
        }
        let bits = match loc {
            Loc::Cell(c) => 2 * c.width_log2_neg().unwrap_or(0).max(8),
            Loc::Exact(_) => continue,
        };
        refine_more(s, loc, bits);
    }
}

/// The multiplicity of the root at `loc`: the index `i + 1` of the square-free factor `parts[i]`
/// (pairwise coprime, `P = prod parts[i]^(i+1)` up to a constant) that vanishes there. On an
/// isolating cell of the square-free part exactly one factor has a root, and it changes sign
/// there (its root is simple); at an exact root exactly one factor vanishes.
pub(super) fn multiplicity(parts: &[ZPoly], loc: &Loc) -> usize {
    if parts.len() == 1 {
        return 1;
    }
    for (i, f) in parts.iter().enumerate() {
        if f.degree().unwrap_or(0) == 0 {
            continue;
        }
        let hit = match loc {
            Loc::Exact(x) => f.sign_at(x) == 0,
            Loc::Cell(c) => {
                let (cc, k, _) = c.parts();
                let a = f.coeffs();
                sign_dyadic(a, cc, k) != sign_dyadic(a, &(cc + Integer::from(1)), k)
            }
        };
        if hit {
            return i + 1;
        }
    }
    // unreachable for a correct decomposition; never report a wrong multiplicity silently
    0
}

/// Decimal digits of `|x|` (an upper estimate within one).
pub(super) fn decimal_digits(x: &Integer) -> usize {
    (x.unsigned_abs_ref().significant_bits() as f64 * std::f64::consts::LOG10_2).ceil() as usize
}

/// All distinct real roots of a nonzero rational polynomial `p` in `interval` (semantics of
/// [`Interval`]), increasing, each with an isolating interval, its multiplicity and its value
/// correctly rounded to `digits` significant digits.
///
/// Method and guarantees (all exact):
/// - `p` is scaled to the primitive integer polynomial `P` with the same roots;
/// - multiplicities: if the modular test proves `P` square-free every multiplicity is 1,
///   otherwise Yun's square-free decomposition `P = s_1 s_2^2 ... s_k^k`;
/// - the distinct roots are isolated by Descartes/VCA on the square-free part
///   ([`isolate_real_roots`]); the closed intervals reported are isolating (no end is a root of
///   `P`, or `lo == hi` is the root itself);
/// - membership in `interval` is decided by exact signs at its ends, and a root equal to an
///   end is reported exactly;
/// - the value is certified as in `decimal_value`: both ends of an enclosure round alike.
///
/// Errors: the zero polynomial; degree above [`MAX_REPORT_DEGREE`]; a coefficient of `P`
/// longer than [`MAX_REPORT_COEFF_DIGITS`] digits; `digits` outside `1..=`[`MAX_REPORT_DIGITS`].
/// A constant has no roots.
///
/// ```
/// use resultant_toolkit::exact::ratio;
/// use resultant_toolkit::poly::parse_qpoly;
/// use resultant_toolkit::roots::{real_roots_report, Interval};
/// // (x - 1/2)^2 (x^2 - 2): roots -sqrt 2, 1/2 (double), sqrt 2
/// let p = parse_qpoly("(x - 1/2)^2*(x^2 - 2)", "x").unwrap();
/// let r = real_roots_report(&p, &Interval::real_line(), 10).unwrap();
/// assert_eq!((r.degree, r.squarefree_degree(), r.real_roots()), (4, 3, 3));
/// assert_eq!(r.roots[0].value, "-1.414213562");
/// assert_eq!((r.roots[1].lo.clone(), r.roots[1].multiplicity), (ratio(1, 2), 2));
/// assert_eq!(r.roots[1].value, "0.5000000000");
/// // only the roots in [0, 1]
/// let r = real_roots_report(&p, &Interval::closed(ratio(0, 1), ratio(1, 1)).unwrap(), 5).unwrap();
/// assert_eq!(r.real_roots(), 1);
/// ```
pub fn real_roots_report(
    p: &QPoly,
    interval: &Interval,
    digits: usize,
) -> Result<RootsReport, RootError> {
    if digits == 0 || digits > MAX_REPORT_DIGITS {
        return Err(RootError::BadPrecision {
            value: digits as u64,
            reason: "the number of significant digits must be between 1 and 10000",
        });
    }
    let Some(degree) = p.degree() else {
        return Err(AlgebraError::ZeroPolynomial {
            context: "real roots",
        }
        .into());
    };
    if degree > MAX_REPORT_DEGREE {
        return Err(AlgebraError::LimitExceeded {
            what: "the degree of the polynomial",
            value: degree,
            limit: MAX_REPORT_DEGREE,
        }
        .into());
    }
    let z = p.to_primitive_zpoly();
    if let Some(d) = z.coeffs().iter().map(decimal_digits).max() {
        if d > MAX_REPORT_COEFF_DIGITS {
            return Err(AlgebraError::LimitExceeded {
                what: "the number of decimal digits of a coefficient of the integer polynomial",
                value: d,
                limit: MAX_REPORT_COEFF_DIGITS,
            }
            .into());
        }
    }
    if degree == 0 {
        return Ok(RootsReport {
            degree,
            squarefree: ZPoly::constant(Integer::from(1)),
            roots: Vec::new(),
        });
    }
    let parts = if squarefree_mod_test(&z) {
        vec![z.clone()]
    } else {
        z.squarefree_decomposition()
    };
    let squarefree = if parts.len() == 1 {
        parts[0].clone()
    } else {
        parts
            .iter()
            .fold(ZPoly::constant(Integer::from(1)), |acc, f| acc.mul(f))
            .primitive_part()
    };
    let mut roots = Vec::new();
    for cell in isolate_real_roots(&squarefree, IsolationMethod::Descartes)? {
        let mut loc = Loc::from_interval(cell);
        if !in_interval(&squarefree, &mut loc, interval) {
            continue;
        }
        let value = decimal_value(&squarefree, &mut loc, digits);
        let (lo, hi) = loc.ends();
        roots.push(ReportedRoot {
            lo,
            hi,
            multiplicity: multiplicity(&parts, &loc),
            value,
        });
    }
    Ok(RootsReport {
        degree,
        squarefree,
        roots,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::ratio;
    use crate::roots::count_real_roots;

    fn q(c: &[i64]) -> QPoly {
        ZPoly::from_i64s(c).to_qpoly()
    }

    #[test]
    fn interval_ends_that_are_roots_or_cut_cells() {
        // (x^2 - 2)(3x - 1)(x + 5): roots -5, -sqrt 2, 1/3, sqrt 2
        let p = q(&[-2, 0, 1]).mul(&q(&[-1, 3])).mul(&q(&[5, 1]));
        let third = ratio(1, 3);
        let closed = Interval::closed(third.clone(), ratio(3, 2)).unwrap();
        let r = real_roots_report(&p, &closed, 8).unwrap();
        assert_eq!(r.real_roots(), 2);
        assert_eq!(
            (r.roots[0].lo.clone(), r.roots[0].hi.clone()),
            (third.clone(), third.clone())
        );
        assert_eq!(r.roots[0].value, "0.33333333");
        assert_eq!(r.roots[1].value, "1.4142136");
        let open = Interval::open(third.clone(), ratio(7, 5)).unwrap(); // 1.4 < sqrt 2
        assert_eq!(real_roots_report(&p, &open, 8).unwrap().real_roots(), 0);
        let cut = Interval::new(Bound::Unbounded, Bound::Closed(ratio(-141, 100))).unwrap();
        let r = real_roots_report(&p, &cut, 3).unwrap();
        assert_eq!(r.real_roots(), 2);
        for x in &r.roots {
            assert!(x.hi <= ratio(-141, 100));
        }
        // every reported closed interval isolates exactly one root of P
        let z = p.to_primitive_zpoly();
        for x in &real_roots_report(&p, &Interval::real_line(), 30)
            .unwrap()
            .roots
        {
            let iv = Interval::closed(x.lo.clone(), x.hi.clone()).unwrap();
            assert_eq!(count_real_roots(&z, &iv).unwrap(), 1);
        }
    }

    #[test]
    fn a_root_on_a_rounding_boundary_is_found_exactly() {
        // 200 x - 31: root 0.155, halfway between 0.15 and 0.16 (ties to even: 0.16);
        // times x^2 - 3 so the root is not alone and is found through a cell
        let p = q(&[-31, 200]).mul(&q(&[-3, 0, 1]));
        let r = real_roots_report(&p, &Interval::real_line(), 2).unwrap();
        assert_eq!(r.roots[1].value, "0.16");
        assert_eq!(r.roots[1].lo, ratio(31, 200));
        let p = q(&[-33, 200]).mul(&q(&[-3, 0, 1])); // 0.165 -> 0.16
        let r = real_roots_report(&p, &Interval::real_line(), 2).unwrap();
        assert_eq!(r.roots[1].value, "0.16");
    }

    #[test]
    fn multiplicities_and_errors() {
        // (x - 1)^3 (x + 2)^2 (x^2 + 1)
        let p = q(&[-1, 1])
            .pow(3)
            .mul(&q(&[2, 1]).pow(2))
            .mul(&q(&[1, 0, 1]));
        let r = real_roots_report(&p, &Interval::real_line(), 5).unwrap();
        assert_eq!((r.degree, r.squarefree_degree()), (7, 4));
        let m: Vec<usize> = r.roots.iter().map(|x| x.multiplicity).collect();
        assert_eq!(m, vec![2, 3]);
        assert!(real_roots_report(&QPoly::zero(), &Interval::real_line(), 5).is_err());
        assert!(real_roots_report(&p, &Interval::real_line(), 0).is_err());
        let big = QPoly::monomial(Rational::from(1), 1001);
        assert!(matches!(
            real_roots_report(&big, &Interval::real_line(), 5),
            Err(RootError::Algebra(AlgebraError::LimitExceeded { .. }))
        ));
        let c = real_roots_report(&q(&[7]), &Interval::real_line(), 5).unwrap();
        assert_eq!((c.degree, c.real_roots()), (0, 0));
    }
}
