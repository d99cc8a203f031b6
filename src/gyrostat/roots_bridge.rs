//! The narrow interface through which the gyrostat pipeline uses certified real roots
//! ([`crate::roots`]): isolation of the real roots of a square-free integer polynomial and
//! refinement of an isolating interval.

use crate::exact::traits::SimplestRationalInInterval;
use crate::exact::Rational;
use crate::poly::ZPoly;
use crate::roots::{isolate_real_roots, IsolationMethod, RootError, RootInterval};

/// An isolating interval `[lo, hi]` of a real root of a square-free polynomial: exactly one root
/// lies in it, and if `lo == hi` the root is that rational.
#[derive(Debug, Clone, PartialEq)]
pub struct IsolatedRoot {
    /// Lower end.
    pub lo: Rational,
    /// Upper end.
    pub hi: Rational,
    cell: Option<RootInterval>,
}

impl IsolatedRoot {
    /// `[lo, hi]` (`lo <= hi`) as an isolating interval the caller has proved (for example the
    /// float filter's certified enclosure of a simple root); [`try_refine`] refines it by
    /// bisection with exact signs, which relies on that proof and on a sign change of `p`
    /// between the ends (the caller checks it).
    pub fn proved(lo: Rational, hi: Rational) -> Self {
        IsolatedRoot { lo, hi, cell: None }
    }

    fn from_cell(cell: RootInterval) -> Self {
        IsolatedRoot {
            lo: cell.lo(),
            hi: cell.hi(),
            cell: Some(cell),
        }
    }
}

/// Isolates all real roots of a square-free `p` (degree >= 1), in increasing order
/// (Descartes / VCA, [`isolate_real_roots`]; its cells never end on a root, so the closed
/// intervals isolate too).
pub fn isolate(p: &ZPoly) -> Vec<IsolatedRoot> {
    if p.degree().unwrap_or(0) == 0 {
        return Vec::new();
    }
    isolate_real_roots(p, IsolationMethod::Descartes)
        .expect("a nonzero polynomial")
        .into_iter()
        .map(IsolatedRoot::from_cell)
        .collect()
}

/// Refines an isolating interval of a root of the square-free `p` until `hi - lo <= 2^-bits`
/// (Abbott's QIR with exact sign checks, [`RootInterval::refine`]); a rational root (the
/// simplest rational of the final interval, tried exactly) is returned as a point.
///
/// # Errors
///
/// [`RootError::NotIsolating`] when `p` does not change sign on the root's cell (the
/// precondition, `root` isolating a root of the square-free `p`, fails); the unrefined
/// interval is never passed off as refined.
pub fn try_refine(p: &ZPoly, root: &IsolatedRoot, bits: u64) -> Result<IsolatedRoot, RootError> {
    let Some(mut cell) = root.cell.clone() else {
        return Ok(bisect(p, root, bits));
    };
    cell.refine(p, bits as i64)?;
    let out = IsolatedRoot::from_cell(cell);
    if out.lo == out.hi {
        return Ok(out);
    }
    let c = Rational::simplest_rational_in_closed_interval(&out.lo, &out.hi);
    if p.sign_at(&c) == 0 {
        return Ok(IsolatedRoot {
            lo: c.clone(),
            hi: c,
            cell: None,
        });
    }
    Ok(out)
}

/// Bisection with exact signs, for an interval that is not a dyadic cell.
fn bisect(p: &ZPoly, root: &IsolatedRoot, bits: u64) -> IsolatedRoot {
    let (mut lo, mut hi) = (root.lo.clone(), root.hi.clone());
    if lo == hi {
        return root.clone();
    }
    let width = Rational::from(1u32) / Rational::from(crate::exact::Natural::from(1u32) << bits);
    let s_hi = p.sign_at(&hi);
    while &hi - &lo > width {
        let mid = (&lo + &hi) / Rational::from(2u32);
        let s = p.sign_at(&mid);
        if s == 0 {
            return IsolatedRoot {
                lo: mid.clone(),
                hi: mid,
                cell: None,
            };
        }
        if s == s_hi {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    IsolatedRoot { lo, hi, cell: None }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::roots::{count_real_roots, Interval};

    #[test]
    fn closed_intervals_isolate_even_next_to_exact_roots() {
        // x^3 - x: the exact root 0 is an end of both neighbouring cells of the raw isolation
        for p in [
            ZPoly::from_i64s(&[0, -1, 0, 1]),
            ZPoly::from_i64s(&[0, -1, 0, 4]),
            ZPoly::from_i64s(&[0, 2, -3, 1]),
        ] {
            let roots = isolate(&p);
            assert_eq!(roots.len(), 3);
            for r in &roots {
                let closed = Interval::closed(r.lo.clone(), r.hi.clone()).unwrap();
                assert_eq!(
                    count_real_roots(&p, &closed).unwrap(),
                    1,
                    "{p}: [{}, {}]",
                    r.lo,
                    r.hi
                );
                let fine = try_refine(&p, r, 60).unwrap();
                assert!(
                    &fine.hi - &fine.lo
                        <= Rational::from(1u32)
                            / Rational::from(crate::exact::Natural::from(1u32) << 60u64)
                );
                assert_eq!(
                    count_real_roots(
                        &p,
                        &Interval::closed(fine.lo.clone(), fine.hi.clone()).unwrap()
                    )
                    .unwrap(),
                    1
                );
            }
        }
    }
}
