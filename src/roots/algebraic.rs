//! Real algebraic numbers: a square-free integer polynomial and an isolating interval.

use super::dyadic::dyadic_to_rational;
use super::interval::Interval;
use super::root_interval::RootInterval;
use super::sturm::count_real_roots;
use super::tarski::tarski_query;
use super::RootError;
use crate::error::AlgebraError;
use crate::exact::rational_to_f64_nearest;
use crate::exact::traits::{Abs, Floor, Pow};
use crate::exact::{Integer, Rational};
use crate::poly::{split, ZPoly};
use std::cmp::Ordering;
use std::fmt;

/// A real algebraic number `x`: the unique root of a square-free integer polynomial `P` in an
/// isolating interval with rational (dyadic) ends.
///
/// Invariants: `P` is square-free, primitive, with positive leading coefficient and degree >= 1.
/// Either the root is known exactly (a rational, stored with `P` linear or as an exact dyadic
/// point), or `x` is the only root of `P` in the open cell `(c / 2^k, (c + 1) / 2^k)`, whose
/// ends are not roots (so `P` has opposite signs there). `P` need not be irreducible: equality
/// with a number given by another polynomial is decided through their gcd.
///
/// All operations are exact: comparisons, signs and roundings are proved by sign evaluations.
///
/// ```
/// use resultant_toolkit::poly::ZPoly;
/// use resultant_toolkit::roots::RealAlgebraic;
/// let r = RealAlgebraic::real_roots(&ZPoly::from_i64s(&[-2, 0, 1])).unwrap();
/// assert_eq!(r.len(), 2);
/// assert_eq!(r[1].to_f64(), std::f64::consts::SQRT_2);
/// assert_eq!(r[1].to_decimal(20), "1.4142135623730950488");
/// // sqrt 2 as a root of x^4 - 4 (another defining polynomial) is the same number
/// let s = RealAlgebraic::real_roots(&ZPoly::from_i64s(&[-4, 0, 0, 0, 1])).unwrap();
/// assert_eq!(s[1], r[1]);
/// assert!(r[0] < s[1]);
/// ```
#[derive(Clone, Debug)]
pub struct RealAlgebraic {
    poly: ZPoly,
    root: RootInterval,
}

impl RealAlgebraic {
    /// The rational `r`, with defining polynomial `d x - n` (`r = n / d`).
    pub fn from_rational(r: &Rational) -> Self {
        let (n, d) = split(r);
        let poly = ZPoly::new(vec![-n.clone(), d.clone()]);
        let root = if d.unsigned_abs_ref().is_power_of_2() {
            let k = d.unsigned_abs_ref().significant_bits() as i64 - 1;
            RootInterval::exact(n, k)
        } else {
            // not dyadic: never an end of a dyadic cell; (floor r, floor r + 1) isolates it
            let f = r.floor();
            RootInterval::cell(f, 0)
        };
        RealAlgebraic { poly, root }
    }

    /// The root of `poly` in the closed interval `[lo, hi]`, which must contain exactly one
    /// distinct real root of `poly` (checked by a Sturm count). The square-free part of `poly`
    /// is stored. Errors: zero or constant polynomial, `lo > hi`, or a count other than 1
    /// ([`RootError::NotIsolating`]).
    pub fn new(poly: &ZPoly, lo: &Rational, hi: &Rational) -> Result<Self, RootError> {
        match poly.degree() {
            None => {
                return Err(AlgebraError::ZeroPolynomial {
                    context: "real algebraic number",
                }
                .into())
            }
            Some(0) => {
                return Err(RootError::ConstantPolynomial {
                    poly: poly.to_string(),
                    context: "a real algebraic number needs a root",
                })
            }
            Some(_) => {}
        }
        let count = count_real_roots(poly, &Interval::closed(lo.clone(), hi.clone())?)?;
        if count != 1 {
            return Err(RootError::NotIsolating {
                lo: lo.to_string(),
                hi: hi.to_string(),
                count,
            });
        }
        let p = super::squarefree::squarefree_part_fast(poly);
        for end in [lo, hi] {
            if p.sign_at(end) == 0 {
                return Ok(Self::from_rational(end));
            }
        }
        // root in the open (lo, hi); move to a dyadic cell
        let (mut lo, mut hi) = (lo.clone(), hi.clone());
        let s_lo = p.sign_at(&lo);
        loop {
            let w = &hi - &lo;
            // 2^-k <= w / 4
            let k = 2 - log2_floor(&w);
            let scale = Rational::from(Integer::from(1) << k.max(0) as u64)
                / Rational::from(Integer::from(1) << (-k).max(0) as u64);
            let g1 = (&lo * &scale).floor() + Integer::from(1);
            let gl = -(-(&hi * &scale)).floor() - Integer::from(1); // ceil - 1
            let mut prev: Option<Integer> = None; // previous grid point (None: lo)
            let mut g = g1.clone();
            let mut done: Option<Self> = None;
            let mut moved = false;
            while g <= gl {
                let x = dyadic_to_rational(&g, k);
                let s = p.sign_at(&x);
                if s == 0 {
                    return Ok(Self::from_rational(&x));
                }
                if s != s_lo {
                    match prev {
                        Some(pg) => {
                            done = Some(RealAlgebraic {
                                poly: p.clone(),
                                root: RootInterval::cell(pg, k),
                            })
                        }
                        None => {
                            hi = x;
                            moved = true;
                        }
                    }
                    break;
                }
                prev = Some(g.clone());
                g += Integer::from(1);
            }
            if let Some(d) = done {
                return Ok(d);
            }
            if !moved {
                // root between the last grid point and hi
                lo = dyadic_to_rational(&gl, k);
            }
        }
    }

    /// All distinct real roots of a nonzero `p`, increasing (isolation by Descartes/VCA of the
    /// square-free part). A constant gives none.
    pub fn real_roots(p: &ZPoly) -> Result<Vec<Self>, RootError> {
        match p.degree() {
            None => {
                return Err(AlgebraError::ZeroPolynomial {
                    context: "real roots",
                }
                .into())
            }
            Some(0) => return Ok(Vec::new()),
            Some(_) => {}
        }
        let s = super::squarefree::squarefree_part_fast(p);
        // cells must not end on an exact root: `to_decimal` and the refinements rely on nonzero
        // signs at both ends
        let cells = super::isolate::separate_root_ends_checked(
            &s,
            super::descartes::vca_isolate_checked(&s),
        );
        Ok(cells
            .into_iter()
            .map(|r| match r.exact_value() {
                Some(x) => Self::from_rational(&x),
                None => RealAlgebraic {
                    poly: s.clone(),
                    root: r,
                },
            })
            .collect())
    }

    /// The root of the square-free `poly` isolated by `root` (a cell whose ends have opposite
    /// nonzero signs, or an exact root); the caller has proved both.
    pub(crate) fn from_cell(poly: &ZPoly, root: RootInterval) -> Self {
        match root.exact_value() {
            Some(x) => Self::from_rational(&x),
            None => RealAlgebraic {
                poly: poly.clone(),
                root,
            },
        }
    }

    /// The defining square-free polynomial.
    pub fn polynomial(&self) -> &ZPoly {
        &self.poly
    }

    /// The current isolating interval `(lo, hi)`; `lo == hi` iff the number is known exactly.
    /// For `lo < hi` the number is in the open interval.
    pub fn interval(&self) -> (Rational, Rational) {
        (self.root.lo(), self.root.hi())
    }

    /// The number as a rational if it is rational *and known to be*: an exact point, or a
    /// linear defining polynomial.
    pub fn to_rational(&self) -> Option<Rational> {
        if let Some(x) = self.root.exact_value() {
            return Some(x);
        }
        if self.poly.degree() == Some(1) {
            let c = self.poly.coeffs();
            return Some(-Rational::from_integers(c[0].clone(), c[1].clone()));
        }
        None
    }

    /// Refines the interval to width at most `2^(-bits)` (certified, quadratic refinement).
    pub fn refine(&mut self, bits: i64) {
        // the invariant guarantees a sign change, so this cannot fail
        let _ = self.root.refine(&self.poly, bits);
    }

    /// Refines to relative width at most `2^(-bits)` (for a nonzero number).
    pub fn refine_relative(&mut self, bits: u64) {
        if self.to_rational().is_some_and(|r| r == 0) {
            return;
        }
        let _ = self.root.refine_relative(&self.poly, bits);
    }

    fn level(&self) -> i64 {
        self.root.parts().1
    }

    /// `true` if `self < other` is proved by the current intervals.
    fn certainly_less(&self, other: &Self) -> bool {
        let (_, ah) = self.interval();
        let (bl, _) = other.interval();
        ah < bl || (ah == bl && !(self.root.is_exact() && other.root.is_exact()))
    }

    /// Exact comparison. Equal numbers with different defining polynomials are recognised
    /// through `g = gcd(P_1, P_2)`: they are equal iff `g` has a root in the intersection of the
    /// two isolating intervals (a Sturm count); otherwise both are refined until the intervals
    /// separate (which terminates because the numbers differ).
    pub fn compare(&self, other: &Self) -> Ordering {
        if let (Some(a), Some(b)) = (self.to_rational(), other.to_rational()) {
            return a.cmp(&b);
        }
        let (mut a, mut b) = (self.clone(), other.clone());
        if a.certainly_less(&b) {
            return Ordering::Less;
        }
        if b.certainly_less(&a) {
            return Ordering::Greater;
        }
        // overlapping: equality test through the gcd
        let g = a.poly.gcd(&b.poly);
        if g.degree().unwrap_or(0) >= 1 {
            let (al, ah) = a.interval();
            let (bl, bh) = b.interval();
            let lo = al.max(bl);
            let hi = ah.min(bh);
            if lo <= hi {
                let iv = Interval::closed(lo, hi).expect("lo <= hi");
                if count_real_roots(&g, &iv).unwrap_or(0) >= 1 {
                    return Ordering::Equal;
                }
            }
        }
        loop {
            let target = a.level().max(b.level()) + 8;
            a.refine(target);
            b.refine(target);
            if a.certainly_less(&b) {
                return Ordering::Less;
            }
            if b.certainly_less(&a) {
                return Ordering::Greater;
            }
        }
    }

    /// The sign (-1, 0, 1) of `q(x)`, exact: for a cell `(lo, hi)` isolating `x`, the Tarski
    /// query `TaQ(q, P; (lo, hi))` is `sign q(x)` itself (one root of `P` in the interval).
    ///
    /// ```
    /// use resultant_toolkit::poly::ZPoly;
    /// use resultant_toolkit::roots::RealAlgebraic;
    /// let r = RealAlgebraic::real_roots(&ZPoly::from_i64s(&[-2, 0, 1])).unwrap(); // +-sqrt 2
    /// assert_eq!(r[1].sign_of(&ZPoly::from_i64s(&[-4, 0, 0, 0, 1])), 0); // x^4 - 4
    /// assert_eq!(r[1].sign_of(&ZPoly::from_i64s(&[-3, 2])), -1); // 2 sqrt 2 - 3 < 0
    /// # assert_eq!(r[0].sign_of(&ZPoly::from_i64s(&[0, 1])), -1);
    /// ```
    pub fn sign_of(&self, q: &ZPoly) -> i32 {
        if let Some(r) = self.to_rational() {
            return q.sign_at(&r);
        }
        let (lo, hi) = self.interval();
        let iv = Interval::open(lo, hi).expect("lo < hi");
        tarski_query(q, &self.poly, &iv).unwrap_or(0).signum() as i32
    }

    /// The nearest `f64` to `x` (ties to even), correctly rounded; +-infinity beyond the range.
    ///
    /// Proof: rounding to nearest is monotone, so if both ends of an interval containing `x`
    /// round to the same double `d`, so does `x`. The interval is refined (first quadratically
    /// to 64 relative bits, then by splitting exactly at the midpoint `m` of two consecutive
    /// doubles, deciding the side by the exact sign `P(m)`) until that happens; if `P(m) = 0`
    /// then `x = m` and the tie rule applies to `m` itself.
    pub fn to_f64(&self) -> f64 {
        if let Some(r) = self.to_rational() {
            return rational_to_f64_nearest(&r);
        }
        let mut a = self.clone();
        a.refine_relative(64);
        let (mut lo, mut hi) = a.interval();
        let p = &a.poly;
        let s_lo = p.sign_at(&lo);
        loop {
            let dl = rational_to_f64_nearest(&lo);
            let dh = rational_to_f64_nearest(&hi);
            if dl == dh {
                return dl;
            }
            let split_at = if dl.is_finite() && dl.next_up() == dh && dh.is_finite() {
                let m = (Rational::try_from(dl).unwrap() + Rational::try_from(dh).unwrap()) >> 1u64;
                if lo < m && m < hi {
                    m
                } else {
                    (&lo + &hi) >> 1u64
                }
            } else {
                (&lo + &hi) >> 1u64
            };
            let s = p.sign_at(&split_at);
            if s == 0 {
                return rational_to_f64_nearest(&split_at);
            }
            if s == s_lo {
                lo = split_at;
            } else {
                hi = split_at;
            }
        }
    }

    /// The decimal expansion of `x` correctly rounded to `digits` significant digits (round half
    /// to even, which only matters for a rational `x` exactly halfway). Positional notation for
    /// decimal exponents in `[-5, 21)`, else `d.ddd...e<exp>`. `digits = 0` is treated as 1.
    ///
    /// Proof as for [`RealAlgebraic::to_f64`]: rounding to `n` significant digits is monotone,
    /// and the interval is split exactly at the rounding boundary `(M + 1/2) 10^e` between two
    /// consecutive `n`-digit values until both ends round alike.
    pub fn to_decimal(&self, digits: usize) -> String {
        let n = digits.max(1);
        if let Some(r) = self.to_rational() {
            if r == 0 {
                return "0".to_string();
            }
            let neg = r < 0;
            let (m, e) = round_sig(&r.abs(), n);
            return format_decimal(neg, &m, e, n);
        }
        let mut a = self.clone();
        a.refine_relative((n as f64 * 3.33).ceil() as u64 + 8);
        let (lo, hi) = a.interval();
        let neg = hi <= 0;
        // work with |x| on (l, h), the polynomial sign evaluated at the signed point
        let (mut l, mut h) = if neg { (-hi, -lo) } else { (lo, hi) };
        let p = &a.poly;
        let sign_abs = |x: &Rational| if neg { p.sign_at(&-x) } else { p.sign_at(x) };
        let s_l = sign_abs(&l);
        loop {
            let (ml, el) = round_sig(&l, n);
            let (mh, eh) = round_sig(&h, n);
            if ml == mh && el == eh {
                return format_decimal(neg, &ml, el, n);
            }
            let b = (Rational::from(ml.clone()) + Rational::from_signeds(1, 2)) * pow10(el);
            let split_at = if l < b && b < h { b } else { (&l + &h) >> 1u64 };
            let s = sign_abs(&split_at);
            if s == 0 {
                let (m, e) = round_sig(&split_at, n);
                return format_decimal(neg, &m, e, n);
            }
            if s == s_l {
                l = split_at;
            } else {
                h = split_at;
            }
        }
    }
}

/// `floor(log2 w)` for a positive rational.
fn log2_floor(w: &Rational) -> i64 {
    let (n, d) = w.to_numerator_and_denominator();
    let mut e = n.significant_bits() as i64 - d.significant_bits() as i64;
    // 2^e <= w < 2^(e+2); adjust
    let two = |e: i64| {
        if e >= 0 {
            Rational::from(Integer::from(1) << e as u64)
        } else {
            Rational::from(1) >> ((-e) as u64)
        }
    };
    while two(e) > *w {
        e -= 1;
    }
    while two(e + 1) <= *w {
        e += 1;
    }
    e
}

use crate::exact::traits::IsPowerOf2;
use crate::exact::traits::SignificantBits;

/// `10^e` as a rational.
fn pow10(e: i64) -> Rational {
    let t = Rational::from(Integer::from(10).pow(e.unsigned_abs()));
    if e >= 0 {
        t
    } else {
        Rational::from(1) / t
    }
}

/// The nearest `n`-significant-digit value `M 10^e` (`10^(n-1) <= M < 10^n`) to `x > 0`,
/// ties to even `M`.
fn round_sig(x: &Rational, n: usize) -> (Integer, i64) {
    // E = floor(log10 x): estimate, then correct exactly
    let approx = rational_to_f64_nearest(x);
    let mut big_e = if approx.is_finite() && approx > 0.0 {
        approx.log10().floor() as i64
    } else {
        // outside f64 range: via log2
        (log2_floor(x) as f64 * std::f64::consts::LOG10_2).floor() as i64
    };
    while pow10(big_e) > *x {
        big_e -= 1;
    }
    while pow10(big_e + 1) <= *x {
        big_e += 1;
    }
    let e = big_e - n as i64 + 1;
    let scaled = x / pow10(e);
    let f = (&scaled).floor();
    let frac = &scaled - Rational::from(f.clone());
    let half = Rational::from_signeds(1, 2);
    let m = match frac.cmp(&half) {
        Ordering::Less => f,
        Ordering::Greater => f + Integer::from(1),
        Ordering::Equal => {
            if (&f % Integer::from(2)) == 0 {
                f
            } else {
                f + Integer::from(1)
            }
        }
    };
    if m == Integer::from(10).pow(n as u64) {
        (Integer::from(10).pow(n as u64 - 1), e + 1)
    } else {
        (m, e)
    }
}

fn format_decimal(neg: bool, m: &Integer, e: i64, n: usize) -> String {
    let s = m.to_string();
    debug_assert_eq!(s.len(), n);
    let big_e = e + n as i64 - 1;
    let body = if (-5..21).contains(&big_e) {
        if big_e >= 0 {
            let ip = (big_e + 1) as usize;
            if ip >= n {
                format!("{}{}", s, "0".repeat(ip - n))
            } else {
                format!("{}.{}", &s[..ip], &s[ip..])
            }
        } else {
            format!("0.{}{}", "0".repeat((-big_e - 1) as usize), s)
        }
    } else if n == 1 {
        format!("{s}e{big_e}")
    } else {
        format!("{}.{}e{}", &s[..1], &s[1..], big_e)
    };
    if neg {
        format!("-{body}")
    } else {
        body
    }
}

impl PartialEq for RealAlgebraic {
    fn eq(&self, other: &Self) -> bool {
        self.compare(other) == Ordering::Equal
    }
}

impl Eq for RealAlgebraic {}

impl PartialOrd for RealAlgebraic {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for RealAlgebraic {
    fn cmp(&self, other: &Self) -> Ordering {
        self.compare(other)
    }
}

impl fmt::Display for RealAlgebraic {
    /// `root of P in (lo, hi)` or the exact rational.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.to_rational() {
            Some(r) => write!(f, "{r}"),
            None => {
                let (lo, hi) = self.interval();
                write!(f, "root of {} in ({lo}, {hi})", self.poly)
            }
        }
    }
}

/// Serde: `{"polynomial": [coefficients, lowest first], "lo": "p/q", "hi": "p/q"}`, the
/// defining square-free polynomial and the current isolating interval. Reading checks, by a
/// Sturm count, that `[lo, hi]` isolates exactly one root ([`RealAlgebraic::new`]).
impl serde::Serialize for RealAlgebraic {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let (lo, hi) = self.interval();
        let mut st = s.serialize_struct("RealAlgebraic", 3)?;
        st.serialize_field("polynomial", &self.poly)?;
        st.serialize_field("lo", &lo.to_string())?;
        st.serialize_field("hi", &hi.to_string())?;
        st.end()
    }
}

impl<'de> serde::Deserialize<'de> for RealAlgebraic {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        use serde::de::Error;
        #[derive(serde::Deserialize)]
        struct Repr {
            polynomial: ZPoly,
            #[serde(with = "crate::exact::serde_rational")]
            lo: Rational,
            #[serde(with = "crate::exact::serde_rational")]
            hi: Rational,
        }
        let r = Repr::deserialize(d)?;
        RealAlgebraic::new(&r.polynomial, &r.lo, &r.hi).map_err(D::Error::custom)
    }
}
