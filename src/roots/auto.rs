//! [`real_roots`]: the one entry point for "the real roots of `p` in `I`".

use super::cells::{exponent_gcd, snap_cell, to_cell, Bracket, Signer};
use super::dd_poly::DdPoly;
use super::filter::{isolate_exact, isolate_filtered, FilterStats};
use super::interval::{Bound, Interval};
use super::isolate::{separate_root_ends, sturm_isolate};
use super::report::{decimal_digits, decimal_value, in_interval, multiplicity, Loc};
use super::squarefree::squarefree_mod_test;
use super::substitute::newton_exact;
use super::{
    RealAlgebraic, RootError, MAX_REPORT_COEFF_DIGITS, MAX_REPORT_DEGREE, MAX_REPORT_DIGITS,
};
use crate::error::AlgebraError;
use crate::exact::traits::RoundingFrom;
use crate::exact::traits::RoundingMode;
use crate::exact::traits::SignificantBits;
use crate::exact::{Integer, Rational};
use crate::poly::{QPoly, ZPoly};

/// How [`real_roots`] isolates the roots. Every method gives the same, proved answer; they
/// differ in speed, and the exact ones are the test twins of [`Method::Auto`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Method {
    /// The float filter first (certified `f64` inclusion discs, the substitution `x^g -> z`
    /// for polynomials in `x^g`), exact Descartes/VCA on the windows it cannot decide, and
    /// the whole polynomial to exact VCA when it cannot start. The default.
    #[default]
    Auto,
    /// Exact arithmetic only, with the fastest exact isolation (currently Descartes/VCA).
    Exact,
    /// Exact Sturm-sequence bisection.
    Sturm,
    /// Exact Descartes' rule of signs with Vincent-Collins-Akritas bisection.
    Descartes,
}

/// Options of [`real_roots`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RootOptions {
    /// Significant digits of each root's decimal value (`1..=`[`MAX_REPORT_DIGITS`]); the
    /// value is correctly rounded (round half to even). Default 20.
    pub digits: usize,
    /// The isolation method. Default [`Method::Auto`].
    pub method: Method,
    /// Only count the distinct real roots in the interval (no refinement, no values; the
    /// count is exact). Default `false`.
    pub count_only: bool,
}

impl Default for RootOptions {
    fn default() -> Self {
        RootOptions {
            digits: 20,
            method: Method::Auto,
            count_only: false,
        }
    }
}

/// One distinct real root found by [`real_roots`]. Serde: the ends as exact strings, `value` as
/// [`RealAlgebraic`]'s serde form.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct RealRoot {
    /// Lower end of a closed isolating interval (no other root of the polynomial in
    /// `[lo, hi]`).
    #[serde(with = "crate::exact::serde_rational")]
    pub lo: Rational,
    /// Upper end (`lo == hi` iff the root is the rational `lo`).
    #[serde(with = "crate::exact::serde_rational")]
    pub hi: Rational,
    /// Multiplicity as a root of the input polynomial.
    pub multiplicity: usize,
    /// The root as an exact real algebraic number (refinable to any precision, comparable).
    pub value: RealAlgebraic,
    /// The root correctly rounded to `digits` significant digits
    /// ([`crate::exact::format_significant`] notation).
    pub decimal: String,
}

/// The result of [`real_roots`] (serde: every field, polynomials as coefficient strings).
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct RealRoots {
    /// The degree of the input polynomial.
    pub degree: usize,
    /// Its square-free part (primitive, positive leading coefficient; `1` for a constant).
    pub squarefree: ZPoly,
    /// The number of distinct real roots in the interval (exact).
    pub count: usize,
    /// The roots, increasing (empty in count-only mode).
    pub roots: Vec<RealRoot>,
    /// Which way [`Method::Auto`] went (all zero for the exact methods).
    pub stats: FilterStats,
}

/// A polynomial [`real_roots`] accepts: integer or rational coefficients.
pub trait RootsInput {
    /// The primitive integer polynomial with the same roots (positive leading coefficient);
    /// `None` for the zero polynomial.
    fn primitive_integer(&self) -> Option<ZPoly>;
}

impl RootsInput for ZPoly {
    fn primitive_integer(&self) -> Option<ZPoly> {
        self.degree().map(|_| self.primitive_part())
    }
}

impl RootsInput for QPoly {
    fn primitive_integer(&self) -> Option<ZPoly> {
        self.degree().map(|_| self.to_primitive_zpoly())
    }
}

/// Every distinct real root of `p` in `interval` ([`Interval`] semantics: open, closed or
/// unbounded ends), increasing, each with a closed isolating interval, its multiplicity, its
/// value as a [`RealAlgebraic`] and its decimal value correctly rounded to
/// `options.digits` significant digits; or, with `options.count_only`, only their number.
///
/// Guarantee (every method): the count is exact; each `[lo, hi]` holds exactly that root of
/// `p` and no other; `lo == hi` only for a rational root proved by `p(lo) = 0`; membership in
/// the interval is decided by exact signs at its ends. [`Method::Auto`] proves with certified
/// `f64` inclusion discs where they separate the roots, and with exact arithmetic everywhere
/// else (`docs/roots.md`, "The float filter for general polynomials"); the refinement to the
/// requested digits is guided by double-double Newton steps and certified by exact signs at the
/// ends of the final interval.
///
/// Steps: `p` scaled to its primitive integer polynomial `P`; the modular test proves `P`
/// square-free, or Yun's decomposition `P = s_1 s_2^2 ... s_k^k` gives the multiplicities; the
/// square-free part is isolated by the method; the roots in the interval are refined.
///
/// **Complexity.** The exact Descartes/VCA fallback is polynomial in the degree and the
/// coefficient size; the float filter costs `O(n^2)` `f64` operations per Aberth sweep for
/// degree `n` plus exact sign evaluations at the window ends (`docs/performance_roots.md`).
///
/// # Errors
///
/// The zero polynomial; degree above [`MAX_REPORT_DEGREE`]; a coefficient of `P` longer
/// than [`MAX_REPORT_COEFF_DIGITS`] digits; `digits` outside `1..=`[`MAX_REPORT_DIGITS`]
/// ([`RootError::BadPrecision`]). A constant has no roots. No panics on any input.
///
/// # Examples
///
/// ```
/// use resultant_toolkit::poly::parse_qpoly;
/// use resultant_toolkit::roots::{real_roots, Interval, Method, RootOptions};
/// // (x - 1/2)^2 (x^2 - 2): roots -sqrt 2, 1/2 (double), sqrt 2
/// let p = parse_qpoly("(x - 1/2)^2*(x^2 - 2)", "x").unwrap();
/// let r = real_roots(&p, &Interval::real_line(), &RootOptions::default()).unwrap();
/// assert_eq!(r.count, 3);
/// assert_eq!(r.roots[2].decimal, "1.4142135623730950488");
/// assert_eq!(r.roots[1].multiplicity, 2);
/// // count only, exact Sturm bisection, on [0, +inf)
/// let opts = RootOptions { method: Method::Sturm, count_only: true, ..RootOptions::default() };
/// let half_line = Interval::new(
///     resultant_toolkit::roots::Bound::Closed(0.into()),
///     resultant_toolkit::roots::Bound::Unbounded,
/// ).unwrap();
/// assert_eq!(real_roots(&p, &half_line, &opts).unwrap().count, 2);
/// ```
pub fn real_roots<P: RootsInput + ?Sized>(
    p: &P,
    interval: &Interval,
    options: &RootOptions,
) -> Result<RealRoots, RootError> {
    let digits = options.digits;
    if digits == 0 || digits > MAX_REPORT_DIGITS {
        return Err(RootError::BadPrecision {
            value: digits as u64,
            reason: "the number of significant digits must be between 1 and 10000",
        });
    }
    let Some(z) = p.primitive_integer() else {
        return Err(AlgebraError::ZeroPolynomial {
            context: "real roots",
        }
        .into());
    };
    let degree = z.degree().unwrap_or(0);
    if degree > MAX_REPORT_DEGREE {
        return Err(AlgebraError::LimitExceeded {
            what: "the degree of the polynomial",
            value: degree,
            limit: MAX_REPORT_DEGREE,
        }
        .into());
    }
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
    let mut stats = FilterStats::default();
    if degree == 0 {
        return Ok(RealRoots {
            degree,
            squarefree: ZPoly::constant(Integer::from(1)),
            count: 0,
            roots: Vec::new(),
            stats,
        });
    }
    let parts = if squarefree_test(&z) {
        vec![z.clone()]
    } else {
        z.squarefree_decomposition()
    };
    let s = if parts.len() == 1 {
        parts[0].clone()
    } else {
        parts
            .iter()
            .fold(ZPoly::constant(Integer::from(1)), |acc, f| acc.mul(f))
            .primitive_part()
    };
    let brackets: Vec<Bracket> = match options.method {
        Method::Auto => {
            let bits = (!options.count_only)
                .then(|| (digits as f64 * std::f64::consts::LOG2_10).ceil() as u64 + 12);
            isolate_filtered(&s, &mut stats, bits)
        }
        Method::Exact | Method::Descartes => isolate_exact(&s),
        Method::Sturm => separate_root_ends(&s, sturm_isolate(&s))
            .into_iter()
            .map(Bracket::Cell)
            .collect(),
    };
    let signer = Signer::new(&s);
    let mut inside: Vec<Bracket> = Vec::with_capacity(brackets.len());
    for b in brackets {
        match membership(&b, interval) {
            Some(true) => inside.push(b),
            Some(false) => {}
            None => {
                // straddles an end: decide on a cell with exact signs
                let cell = to_cell(&s, &b).ok_or_else(|| internal("no cell in a bracket"))?;
                let mut loc = Loc::from_interval(cell);
                if in_interval(&s, &mut loc, interval) {
                    inside.push(match loc {
                        Loc::Cell(c) => Bracket::Cell(c),
                        Loc::Exact(x) => Bracket::Exact(x),
                    });
                }
            }
        }
    }
    let count = inside.len();
    if options.count_only {
        return Ok(RealRoots {
            degree,
            squarefree: s,
            count,
            roots: Vec::new(),
            stats,
        });
    }
    let bits = (digits as f64 * std::f64::consts::LOG2_10).ceil() as i64 + 12;
    let dd = (options.method == Method::Auto
        && inside
            .iter()
            .any(|b| matches!(b, Bracket::Rat { .. } | Bracket::Isolated { .. })))
    .then(|| DdPoly::new(s.coeffs()));
    let mut roots = Vec::with_capacity(count);
    for b in inside {
        let cell = match (&b, &dd) {
            (Bracket::Exact(x), _) => {
                roots.push(RealRoot {
                    lo: x.clone(),
                    hi: x.clone(),
                    multiplicity: multiplicity(&parts, &Loc::Exact(x.clone())),
                    value: RealAlgebraic::from_rational(x),
                    decimal: crate::exact::format_significant_fast(x, digits),
                });
                continue;
            }
            (Bracket::Cell(c), _) => c.clone(),
            (_, Some(dd)) => {
                let (lo, hi) = b.ends();
                let x0 = b.centre();
                // the level: `bits` below the root's magnitude, and fine enough for a cell to
                // fit inside the bracket
                let level = |x: f64| -> i64 {
                    let e = if x == 0.0 {
                        0
                    } else {
                        x.abs().log2().floor() as i64
                    };
                    let w = &hi - &lo;
                    let wl = if w == 0 {
                        0
                    } else {
                        w.denominator_ref().significant_bits() as i64
                            - w.numerator_ref().significant_bits() as i64
                    };
                    (bits - e).max(wl + 3)
                };
                let narrow = x0 != 0.0 && {
                    let w = f64::rounding_from(&(&hi - &lo), RoundingMode::Up).0;
                    w <= x0.abs() * (-(bits as f64)).exp2()
                };
                let snapped = if narrow {
                    // already as narrow as asked (the substitution refines through q): its
                    // midpoint is the approximation
                    let mid = (&lo + &hi) / Rational::from(2);
                    snap_cell(&signer, &lo, &hi, &mid, level(x0))
                } else {
                    dd.newton_stall_converged(x0, 32).and_then(|(x, last)| {
                        let xr = x.mid_rational()?;
                        let snap =
                            |x: &Rational, xf: f64| snap_cell(&signer, &lo, &hi, x, level(xf));
                        // the last double-double correction (about the error, at a stall the
                        // evaluation noise) well below the cell: snap at once
                        let fine = last <= (-(bits as f64) - 4.0).exp2();
                        if fine {
                            if let Some(c) = snap(&xr, x.hi()) {
                                return Some(c);
                            }
                        }
                        // stalled above the cell's width (ill-conditioned roots, W_20 +
                        // 2^-23 x^19), or the snap failed: Newton steps with the exact value of
                        // `s` at a dyadic propose a better point; the exact signs of
                        // `snap_cell` still decide
                        let xh = x.hi();
                        let e = if xh.is_finite() && xh != 0.0 {
                            Some(xh.abs().log2().floor() as i64)
                        } else {
                            None
                        };
                        if let Some((xe, _)) =
                            e.and_then(|e| newton_exact(&s, dd, xr.clone(), e, bits, 3, true))
                        {
                            let xf = f64::rounding_from(&xe, RoundingMode::Nearest).0;
                            if let Some(c) = snap(&xe, xf) {
                                return Some(c);
                            }
                        }
                        if fine {
                            None
                        } else {
                            snap(&xr, x.hi())
                        }
                    })
                };
                match snapped {
                    Some(c) => c,
                    None => to_cell(&s, &b).ok_or_else(|| internal("no cell in a bracket"))?,
                }
            }
            (_, None) => to_cell(&s, &b).ok_or_else(|| internal("no cell in a bracket"))?,
        };
        let mut loc = Loc::from_interval(cell);
        let decimal = decimal_value(&s, &mut loc, digits);
        let (lo, hi) = loc.ends();
        let multiplicity = multiplicity(&parts, &loc);
        let value = match &loc {
            Loc::Exact(x) => RealAlgebraic::from_rational(x),
            Loc::Cell(c) => RealAlgebraic::from_cell(&s, c.clone()),
        };
        roots.push(RealRoot {
            lo,
            hi,
            multiplicity,
            value,
            decimal,
        });
    }
    Ok(RealRoots {
        degree,
        squarefree: s,
        count,
        roots,
        stats,
    })
}

/// The modular square-free test of `z`, on `q` when `z(x) = q(x^g)`, `g > 1`, `z(0) != 0`: the
/// roots of `z` are the `g`-th roots of those of `q`, none zero, and `x -> x^g` has a nonzero
/// derivative away from 0, so a root of `q` of multiplicity `m` gives `g` roots of `z` of
/// multiplicity `m`: `z` is square-free iff `q` is. `true` only when proved.
fn squarefree_test(z: &ZPoly) -> bool {
    let a = z.coeffs();
    if a.len() > 3 && a[0] != 0 {
        let g = exponent_gcd(a);
        if g > 1 {
            return squarefree_mod_test(&ZPoly::new(a.iter().step_by(g).cloned().collect()));
        }
    }
    squarefree_mod_test(z)
}

fn internal(what: &'static str) -> RootError {
    RootError::Internal { what }
}

/// Whether the closed `[lo, hi]` of a bracket lies inside (`Some(true)`), outside
/// (`Some(false)`) the interval, or straddles an end (`None`); exact comparisons.
fn membership(b: &Bracket, interval: &Interval) -> Option<bool> {
    let (lo, hi) = b.ends();
    let above_lower = |x: &Rational| match interval.lower() {
        Bound::Unbounded => true,
        Bound::Open(a) => x > a,
        Bound::Closed(a) => x >= a,
    };
    let below_upper = |x: &Rational| match interval.upper() {
        Bound::Unbounded => true,
        Bound::Open(a) => x < a,
        Bound::Closed(a) => x <= a,
    };
    if above_lower(&lo) && below_upper(&hi) {
        return Some(true);
    }
    if !below_upper(&lo) || !above_lower(&hi) {
        return Some(false);
    }
    None
}
