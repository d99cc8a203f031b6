//! The narrow interface through which the gyrostat pipeline uses certified real roots:
//! isolation of the real roots of a square-free integer polynomial and refinement of an
//! isolating interval. (Temporary local Sturm implementation; to be routed to
//! `crate::roots`.)

use crate::exact::Rational;
use crate::poly::ZPoly;
use malachite::rational::rational::arithmetic::traits::SimplestRationalInInterval;

/// An isolating interval `[lo, hi]` of a real root of a square-free polynomial: exactly one root
/// lies in it, and if `lo == hi` the root is that rational.
#[derive(Debug, Clone, PartialEq)]
pub struct IsolatedRoot {
    /// Lower end.
    pub lo: Rational,
    /// Upper end.
    pub hi: Rational,
}

fn sturm_chain(p: &ZPoly) -> Vec<ZPoly> {
    let mut chain = vec![p.clone(), p.derivative()];
    loop {
        let n = chain.len();
        if chain[n - 1].is_zero() {
            chain.pop();
            break;
        }
        // -prem with the positive multiplier lc^(..) when lc > 0; use sign-corrected prem
        let (a, b) = (&chain[n - 2], &chain[n - 1]);
        let r = a.pseudo_rem(b).expect("nonzero");
        let lc = b.leading_coeff();
        let delta = a.degree().unwrap() - b.degree().unwrap() + 1;
        let mult_negative = lc < 0 && delta % 2 == 1;
        let r = if mult_negative { r } else { r.neg() };
        if r.is_zero() {
            break;
        }
        chain.push(r.primitive_part().scale(&if r.leading_coeff() < 0 {
            malachite::Integer::from(-1)
        } else {
            malachite::Integer::from(1)
        }));
    }
    chain
}

fn variations(chain: &[ZPoly], x: Option<&Rational>, positive_inf: bool) -> usize {
    let signs: Vec<i32> = chain
        .iter()
        .map(|p| match x {
            Some(x) => p.sign_at(x),
            None => p.sign_at_infinity(positive_inf),
        })
        .filter(|&s| s != 0)
        .collect();
    signs.windows(2).filter(|w| w[0] != w[1]).count()
}

/// Isolates all real roots of a square-free `p` (degree >= 1), in increasing order.
pub fn isolate(p: &ZPoly) -> Vec<IsolatedRoot> {
    let chain = sturm_chain(p);
    let e = p.root_bound_log2().unwrap_or(0);
    let bound = if e >= 0 {
        Rational::from(malachite::Integer::from(1) << (e as u64))
    } else {
        Rational::from(1u32)
    };
    let mut out = Vec::new();
    let mut stack = vec![(-bound.clone(), bound)];
    while let Some((lo, hi)) = stack.pop() {
        // roots in (lo, hi]
        let n = variations(&chain, Some(&lo), false) - variations(&chain, Some(&hi), false);
        if n == 0 {
            continue;
        }
        if n == 1 {
            out.push(IsolatedRoot { lo, hi });
            continue;
        }
        let mid = (&lo + &hi) / Rational::from(2u32);
        stack.push((lo, mid.clone()));
        stack.push((mid, hi));
    }
    // exact rational roots at right ends: keep as closed intervals; sort
    out.sort_by(|a, b| a.lo.cmp(&b.lo));
    out
}

/// Refines an isolating interval of a root of the square-free `p` until `hi - lo <= width`
/// (bisection with exact sign tests).
pub fn refine(p: &ZPoly, root: &IsolatedRoot, width: &Rational) -> IsolatedRoot {
    let (mut lo, mut hi) = (root.lo.clone(), root.hi.clone());
    if p.sign_at(&hi) == 0 {
        return IsolatedRoot { lo: hi.clone(), hi };
    }
    let s_hi = p.sign_at(&hi);
    while &(&hi - &lo) > width {
        let mid = (&lo + &hi) / Rational::from(2u32);
        let s = p.sign_at(&mid);
        if s == 0 {
            return IsolatedRoot {
                lo: mid.clone(),
                hi: mid,
            };
        }
        if s == s_hi {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    // a rational root is found exactly: the simplest rational of the interval is tried
    let c = Rational::simplest_rational_in_closed_interval(&lo, &hi);
    if p.sign_at(&c) == 0 {
        return IsolatedRoot {
            lo: c.clone(),
            hi: c,
        };
    }
    IsolatedRoot { lo, hi }
}
