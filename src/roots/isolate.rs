//! Isolation of all real roots: Sturm bisection and Descartes/VCA, with a common result type.

use super::descartes::vca_isolate;
use super::dyadic::{dyadic_to_rational, sign_dyadic};
use super::refine::{refine_cell, Refined};
use super::sturm::SturmSequence;
use super::RootError;
use crate::error::AlgebraError;
use crate::poly::ZPoly;
use malachite::{Integer, Rational};

/// An isolating interval of one real root of a square-free integer polynomial, with dyadic ends.
///
/// Either *exact*: the root is the dyadic rational `c / 2^k` itself (a degenerate interval
/// `[r, r]`); or a *cell*: the root is the only root of the polynomial in the open interval
/// `(c / 2^k, (c + 1) / 2^k)`, and neither end is a root, so the polynomial takes opposite
/// nonzero signs at the two ends and the closed interval isolates the root too.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct RootInterval {
    c: Integer,
    k: i64,
    exact: bool,
}

impl RootInterval {
    pub(crate) fn cell(c: Integer, k: i64) -> Self {
        RootInterval { c, k, exact: false }
    }

    pub(crate) fn exact(c: Integer, k: i64) -> Self {
        RootInterval { c, k, exact: true }
    }

    /// The cell `(lo, hi)` if `lo = c/2^k`, `hi = (c+1)/2^k` for some integers `c`, `k`.
    pub(crate) fn from_dyadic_ends(lo: &Rational, hi: &Rational) -> Option<Self> {
        use malachite::base::num::arithmetic::traits::IsPowerOf2;
        use malachite::base::num::logic::traits::SignificantBits;
        let w = hi - lo;
        let (n, d) = w.to_numerator_and_denominator();
        if n != 1u32 || !d.is_power_of_2() {
            return None;
        }
        let k = d.significant_bits() as i64 - 1;
        let c = lo * Rational::from(d);
        let c = Integer::try_from(&c).ok()?;
        Some(RootInterval::cell(c, k))
    }

    /// The cell or point for `-x`.
    pub(crate) fn mirrored(self) -> Self {
        if self.exact {
            RootInterval::exact(-self.c, self.k)
        } else {
            RootInterval::cell(-self.c - Integer::from(1), self.k)
        }
    }

    pub(crate) fn parts(&self) -> (&Integer, i64, bool) {
        (&self.c, self.k, self.exact)
    }

    /// The lower end (equal to the root for an exact root).
    pub fn lo(&self) -> Rational {
        dyadic_to_rational(&self.c, self.k)
    }

    /// The upper end (equal to the root for an exact root).
    pub fn hi(&self) -> Rational {
        if self.exact {
            self.lo()
        } else {
            dyadic_to_rational(&(&self.c + Integer::from(1)), self.k)
        }
    }

    /// `true` if the root is known exactly (`lo == hi`).
    pub fn is_exact(&self) -> bool {
        self.exact
    }

    /// The exact root, if known.
    pub fn exact_value(&self) -> Option<Rational> {
        self.exact.then(|| self.lo())
    }

    /// `-log2` of the width: the width is `2^(-k)` for a cell (`None` for an exact root).
    pub fn width_log2_neg(&self) -> Option<i64> {
        (!self.exact).then_some(self.k)
    }

    /// Refines the interval of a root of the square-free `p` until its width is at most
    /// `2^(-bits)` (an exact root is left as it is).
    ///
    /// Abbott's quadratic interval refinement (secant point rounded to a grid of `N` cells; on
    /// success `N <- N^2`, on failure a bisection and `N <- sqrt N`); every new interval is
    /// certified by exact signs at its ends, and a root hit exactly becomes an exact root.
    /// Errors with [`RootError::NotIsolating`] if `p` does not change sign on the interval.
    ///
    /// ```
    /// use resultant_toolkit::poly::ZPoly;
    /// use resultant_toolkit::exact::Rational;
    /// use resultant_toolkit::roots::{isolate_real_roots, IsolationMethod};
    /// let p = ZPoly::from_i64s(&[-2, 0, 1]);
    /// let mut roots = isolate_real_roots(&p, IsolationMethod::Descartes).unwrap();
    /// roots[1].refine(&p, 100).unwrap();
    /// let (lo, hi) = (roots[1].lo(), roots[1].hi());
    /// assert!(&hi - &lo <= Rational::from(1) >> 100u64);
    /// assert!(&lo * &lo < 2 && &hi * &hi > 2);
    /// ```
    pub fn refine(&mut self, p: &ZPoly, bits: i64) -> Result<(), RootError> {
        if self.exact || self.k >= bits {
            return Ok(());
        }
        let a = p.coeffs();
        let s_lo = sign_dyadic(a, &self.c, self.k);
        let s_hi = sign_dyadic(a, &(&self.c + Integer::from(1)), self.k);
        if s_lo == 0 || s_hi == 0 || s_lo == s_hi {
            return Err(RootError::NotIsolating {
                lo: self.lo().to_string(),
                hi: self.hi().to_string(),
                count: if s_lo == 0 || s_hi == 0 { 1 } else { 0 },
            });
        }
        match refine_cell(a, self.c.clone(), self.k, s_lo, bits) {
            Refined::Cell(c, k) => {
                self.c = c;
                self.k = k;
            }
            Refined::Exact(c, k) => {
                self.c = c;
                self.k = k;
                self.exact = true;
            }
        }
        Ok(())
    }

    /// Refines until the width is at most `2^(-bits)` times the smaller absolute value of the
    /// two ends (a relative precision of `bits` bits; the interval never contains 0).
    pub fn refine_relative(&mut self, p: &ZPoly, bits: u64) -> Result<(), RootError> {
        loop {
            if self.exact {
                return Ok(());
            }
            // smaller |end| numerator: c for c >= 0, |c + 1| for c < 0
            let m = if self.c >= 0 {
                super::dyadic::bits(&self.c)
            } else {
                super::dyadic::bits(&(&self.c + Integer::from(1)))
            };
            if m > bits {
                return Ok(());
            }
            let extra = if m == 0 {
                bits as i64 + 1
            } else {
                (bits + 1 - m) as i64
            };
            self.refine(p, self.k + extra)?;
        }
    }
}

/// Which isolation algorithm to run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IsolationMethod {
    /// Bisection driven by Sturm-sequence counts at dyadic points.
    Sturm,
    /// Descartes' rule of signs with Vincent-Collins-Akritas bisection (Taylor shifts).
    Descartes,
}

/// Isolates all distinct real roots of `p` (nonzero): disjoint [`RootInterval`]s in increasing
/// order, one per distinct real root. Dyadic roots met at a bisection point are reported exactly.
///
/// The square-free part is taken first, so multiple roots are listed once; a constant gives no
/// roots; the zero polynomial is an error. Both methods return a proof-carrying list: each cell
/// was shown to hold exactly one root (a Sturm count, or Descartes' rule with one variation).
///
/// ```
/// use resultant_toolkit::exact::ratio;
/// use resultant_toolkit::poly::ZPoly;
/// use resultant_toolkit::roots::{isolate_real_roots, IsolationMethod};
/// // (2x - 1)(x^2 - 3)
/// let p = ZPoly::from_i64s(&[-1, 2]).mul(&ZPoly::from_i64s(&[-3, 0, 1]));
/// for m in [IsolationMethod::Sturm, IsolationMethod::Descartes] {
///     let r = isolate_real_roots(&p, m).unwrap();
///     assert_eq!(r.len(), 3);
///     assert_eq!(r[1].exact_value(), Some(ratio(1, 2)));
///     assert!(r[0].hi() < ratio(-1, 1) && r[2].lo() > ratio(1, 1));
/// }
/// ```
pub fn isolate_real_roots(
    p: &ZPoly,
    method: IsolationMethod,
) -> Result<Vec<RootInterval>, RootError> {
    match p.degree() {
        None => Err(AlgebraError::ZeroPolynomial {
            context: "root isolation",
        }
        .into()),
        Some(0) => Ok(Vec::new()),
        Some(_) => {
            let s = super::squarefree::squarefree_part_fast(p);
            Ok(match method {
                IsolationMethod::Descartes => vca_isolate(&s),
                IsolationMethod::Sturm => sturm_isolate(&s),
            })
        }
    }
}

/// The number of distinct real roots of a nonzero `p` (exact), by the fastest method measured
/// here: Descartes/VCA isolation of the square-free part (`docs/performance_roots.md`).
/// Constants give 0; the zero polynomial is an error.
pub fn count_distinct_real_roots(p: &ZPoly) -> Result<usize, RootError> {
    Ok(isolate_real_roots(p, IsolationMethod::Descartes)?.len())
}

/// Sturm bisection on `(-2^e, 2^e)` for a square-free `p` of positive degree.
pub(crate) fn sturm_isolate(p: &ZPoly) -> Vec<RootInterval> {
    let seq = SturmSequence::new(p).expect("nonzero");
    let a = seq.first().coeffs().to_vec();
    let e = p.root_bound_log2().unwrap_or(0);
    let zero = Integer::from(0);
    let mut out = Vec::new();
    let z_root = sign_dyadic(&a, &zero, 0) == 0;
    if z_root {
        out.push(RootInterval::exact(zero.clone(), 0));
    }
    let v0 = seq.variations_at_dyadic(&zero, 0) as i64;
    let v_minus = seq.variations_at_dyadic(&Integer::from(-1), -e) as i64;
    let v_plus = seq.variations_at_dyadic(&Integer::from(1), -e) as i64;
    // node: cell (c, k), V at both ends, whether the upper end is a root
    let mut stack: Vec<(Integer, i64, i64, i64, bool)> = vec![
        (Integer::from(0), -e, v0, v_plus, false),
        (Integer::from(-1), -e, v_minus, v0, z_root),
    ];
    while let Some((c, k, vl, vh, hi_root)) = stack.pop() {
        let count = vl - vh - i64::from(hi_root);
        if count <= 0 {
            continue;
        }
        if count == 1 {
            out.push(RootInterval::cell(c, k));
            continue;
        }
        let mid = Integer::from(2) * &c + Integer::from(1);
        let s = sign_dyadic(&a, &mid, k + 1);
        let vm = seq.variations_at_dyadic(&mid, k + 1) as i64;
        if s == 0 {
            out.push(RootInterval::exact(mid.clone(), k + 1));
        }
        stack.push((mid.clone(), k + 1, vm, vh, hi_root));
        stack.push((mid - Integer::from(1), k + 1, vl, vm, s == 0));
    }
    out.sort_by(|x, y| x.lo().cmp(&y.lo()));
    out
}
