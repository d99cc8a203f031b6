//! Tarski queries and the sign counts of a polynomial at the real roots of another.

use super::interval::{Bound, Interval};
use super::sturm::SturmSequence;
use super::RootError;
use crate::error::AlgebraError;
use crate::exact::Rational;
use crate::poly::ZPoly;

/// The Tarski query `TaQ(Q, P; I) = #{x in I : P(x) = 0, Q(x) > 0} - #{x in I : P(x) = 0, Q(x) < 0}`
/// (distinct real roots of `P`, interval semantics of [`Interval`]). Exact.
///
/// Method: with `P~` the square-free part of `P`, the generalised Sturm sequence of
/// `(P~, P~' Q)` (divided by `G = gcd(P~, Q)`) gives the Cauchy index of `P~'Q / P~` on `(a, b)`,
/// which is the query on the open interval; the ends are then corrected exactly (at a root `c` of
/// `P~` with `Q(c) != 0`, `V(c) = V(c+)` if `Q(c) > 0` and `V(c) = V(c-)` if `Q(c) < 0`; see
/// `docs/roots.md`), and closed ends add `sign Q(a)` when `P(a) = 0`.
///
/// Errors for the zero polynomial `P`.
///
/// ```
/// use resultant_toolkit::poly::ZPoly;
/// use resultant_toolkit::roots::{tarski_query, Interval};
/// let p = ZPoly::from_i64s(&[-1, 0, 0, 1]).mul(&ZPoly::from_i64s(&[-4, 0, 1])); // roots 1, 2, -2
/// let q = ZPoly::from_i64s(&[0, 1]); // Q = x
/// assert_eq!(tarski_query(&q, &p, &Interval::real_line()).unwrap(), 1); // +1 +1 -1
/// ```
pub fn tarski_query(q: &ZPoly, p: &ZPoly, interval: &Interval) -> Result<i64, RootError> {
    let Some(pd) = p.degree() else {
        return Err(AlgebraError::ZeroPolynomial {
            context: "Tarski query",
        }
        .into());
    };
    if pd == 0 || q.is_zero() || interval.is_empty() {
        return Ok(0);
    }
    let ps = super::squarefree::squarefree_part_fast(p);
    let r = ps.derivative().mul(q);
    let seq = SturmSequence::from_pair(&ps, &r)?;
    let end_term = |x: &Rational| -> (bool, i32) { (ps.sign_at(x) == 0, q.sign_at(x)) };
    if let (Bound::Closed(a), Bound::Closed(b)) = (interval.lower(), interval.upper()) {
        if a == b {
            let (root, s) = end_term(a);
            return Ok(if root { i64::from(s) } else { 0 });
        }
    }
    let v_lo = match interval.lower() {
        Bound::Unbounded => seq.variations_at_infinity(false),
        Bound::Open(a) | Bound::Closed(a) => seq.variations_at(a),
    } as i64;
    let v_hi = match interval.upper() {
        Bound::Unbounded => seq.variations_at_infinity(true),
        Bound::Open(b) | Bound::Closed(b) => seq.variations_at(b),
    } as i64;
    let mut taq = v_lo - v_hi;
    match interval.lower() {
        Bound::Unbounded => {}
        Bound::Open(a) | Bound::Closed(a) => {
            let (root, s) = end_term(a);
            if root {
                // open-interval correction, then the closed end itself
                if s < 0 {
                    taq += 1;
                }
                if matches!(interval.lower(), Bound::Closed(_)) {
                    taq += i64::from(s);
                }
            }
        }
    }
    match interval.upper() {
        Bound::Unbounded => {}
        Bound::Open(b) | Bound::Closed(b) => {
            let (root, s) = end_term(b);
            if root {
                if s > 0 {
                    taq -= 1;
                }
                if matches!(interval.upper(), Bound::Closed(_)) {
                    taq += i64::from(s);
                }
            }
        }
    }
    Ok(taq)
}

/// The numbers of distinct real roots of `P` in an interval at which `Q` is positive, zero,
/// negative.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct SignCounts {
    /// `#{x : P(x) = 0, Q(x) > 0}`.
    pub positive: usize,
    /// `#{x : P(x) = 0, Q(x) = 0}`.
    pub zero: usize,
    /// `#{x : P(x) = 0, Q(x) < 0}`.
    pub negative: usize,
}

/// The sign counts of `Q` at the distinct real roots of `P` in `interval`, exact, from three
/// Tarski queries: with `t0 = TaQ(1, P)`, `t1 = TaQ(Q, P)`, `t2 = TaQ(Q^2, P)`,
///
/// ```text
/// [1  1  1] [c0]   [t0]
/// [0  1 -1] [c+] = [t1]      =>  c0 = t0 - t2,  c+ = (t2 + t1)/2,  c- = (t2 - t1)/2.
/// [0  1  1] [c-]   [t2]
/// ```
///
/// Errors for the zero polynomial `P`.
///
/// ```
/// use resultant_toolkit::poly::ZPoly;
/// use resultant_toolkit::roots::{sign_counts, Interval, SignCounts};
/// // roots -2, 0, 1, 3 and Q = x^2 - x = x (x - 1)
/// let p = ZPoly::from_i64s(&[2, 1]).mul(&ZPoly::from_i64s(&[0, 1]))
///     .mul(&ZPoly::from_i64s(&[-1, 1])).mul(&ZPoly::from_i64s(&[-3, 1]));
/// let q = ZPoly::from_i64s(&[0, -1, 1]);
/// let c = sign_counts(&q, &p, &Interval::real_line()).unwrap();
/// assert_eq!(c, SignCounts { positive: 2, zero: 2, negative: 0 });
/// ```
pub fn sign_counts(q: &ZPoly, p: &ZPoly, interval: &Interval) -> Result<SignCounts, RootError> {
    let t0 = tarski_query(&ZPoly::from_i64s(&[1]), p, interval)?;
    let t1 = tarski_query(q, p, interval)?;
    let t2 = tarski_query(&q.mul(q), p, interval)?;
    let zero = t0 - t2;
    let pos2 = t2 + t1;
    let neg2 = t2 - t1;
    debug_assert!(zero >= 0 && pos2 >= 0 && neg2 >= 0 && pos2 % 2 == 0 && neg2 % 2 == 0);
    Ok(SignCounts {
        positive: (pos2 / 2).max(0) as usize,
        zero: zero.max(0) as usize,
        negative: (neg2 / 2).max(0) as usize,
    })
}
