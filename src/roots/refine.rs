//! Refinement of isolating cells: Abbott's quadratic interval refinement (QIR) with bisection.
//!
//! A cell `(c / 2^k, (c + 1) / 2^k)` holds exactly one root of the square-free `p`, and `p` has
//! the nonzero sign `s` at the lower end and `-s` at the upper end. A QIR step with `N = 2^t`
//! rounds the secant point `lambda = p(a) / (p(a) - p(b))` to the grid `m / N` and tests the grid
//! cell next to it: if the signs prove the root is in the cell `(a + j w, a + (j + 1) w)`
//! (`w = 2^(-k-t)`), the step succeeds and `N` is squared (quadratic convergence near a simple
//! root, Abbott 2006); otherwise one bisection step is made and `N` is reduced to `sqrt N`.
//! Correctness never depends on the secant: every new cell has opposite exact signs at its
//! ends and lies inside the old one, so it isolates the same root.

use super::dyadic::{eval_dyadic, sign_dyadic};
use malachite::base::num::arithmetic::traits::Abs;
use malachite::Integer;

/// The outcome of a refinement.
pub(crate) enum Refined {
    /// The root is in the open cell `(c / 2^k, (c + 1) / 2^k)`.
    Cell(Integer, i64),
    /// The root is exactly `c / 2^k`.
    Exact(Integer, i64),
}

/// Refines the cell `(c, k)` (sign `s_lo != 0` of `p` at its lower end, opposite sign at the
/// upper end) until `k >= target`.
pub(crate) fn refine_cell(
    a: &[Integer],
    mut c: Integer,
    mut k: i64,
    s_lo: i32,
    target: i64,
) -> Refined {
    let one = Integer::from(1);
    let mut t: u64 = 2;
    while k < target {
        let remaining = (target - k) as u64;
        let tt = t.min(remaining.max(1));
        // QIR step at N = 2^tt
        let va = eval_dyadic(a, &c, k);
        let vb = eval_dyadic(a, &(&c + &one), k);
        let den = (&va - &vb).abs();
        let n_cells = &one << tt;
        // m = round(N |va| / |va - vb|) in [0, N]
        let num = (va.abs() << (tt + 1)) + &den;
        let m = num / (&den << 1u64);
        let kk = k + tt as i64;
        let base = &c << tt;
        let mut next: Option<Integer> = None; // lower grid index of the new cell
        if m == 0 {
            let d = &base + &one;
            let s = sign_dyadic(a, &d, kk);
            if s == 0 {
                return Refined::Exact(d, kk);
            }
            if s != s_lo {
                next = Some(base.clone());
            }
        } else if m == n_cells {
            let d = &base + &n_cells - &one;
            let s = sign_dyadic(a, &d, kk);
            if s == 0 {
                return Refined::Exact(d, kk);
            }
            if s == s_lo {
                next = Some(d);
            }
        } else {
            let d = &base + &m;
            let s = sign_dyadic(a, &d, kk);
            if s == 0 {
                return Refined::Exact(d, kk);
            }
            if s == s_lo {
                // root in (d, upper end): test d + 1
                let d1 = &d + &one;
                if d1 == &base + &n_cells {
                    next = Some(d);
                } else {
                    let s1 = sign_dyadic(a, &d1, kk);
                    if s1 == 0 {
                        return Refined::Exact(d1, kk);
                    }
                    if s1 != s_lo {
                        next = Some(d);
                    }
                }
            } else {
                // root in (lower end, d): test d - 1
                let d1 = &d - &one;
                if d1 == base {
                    next = Some(d1);
                } else {
                    let s1 = sign_dyadic(a, &d1, kk);
                    if s1 == 0 {
                        return Refined::Exact(d1, kk);
                    }
                    if s1 == s_lo {
                        next = Some(d1);
                    }
                }
            }
        }
        match next {
            Some(nc) => {
                c = nc;
                k = kk;
                t = (t * 2).min(1 << 20);
            }
            None => {
                t = (t / 2).max(1);
                match bisect(a, &c, k, s_lo) {
                    Refined::Cell(nc, nk) => {
                        c = nc;
                        k = nk;
                    }
                    exact => return exact,
                }
            }
        }
    }
    Refined::Cell(c, k)
}

/// One bisection step of the cell `(c, k)`.
pub(crate) fn bisect(a: &[Integer], c: &Integer, k: i64, s_lo: i32) -> Refined {
    let mid = Integer::from(2) * c + Integer::from(1);
    let s = sign_dyadic(a, &mid, k + 1);
    if s == 0 {
        Refined::Exact(mid, k + 1)
    } else if s == s_lo {
        Refined::Cell(mid, k + 1)
    } else {
        Refined::Cell(mid - Integer::from(1), k + 1)
    }
}

/// Pure bisection down to `k >= target` (the reference twin of [`refine_cell`] in tests).
#[cfg(test)]
pub(crate) fn refine_bisection(
    a: &[Integer],
    mut c: Integer,
    mut k: i64,
    s_lo: i32,
    target: i64,
) -> Refined {
    while k < target {
        match bisect(a, &c, k, s_lo) {
            Refined::Cell(nc, nk) => {
                c = nc;
                k = nk;
            }
            exact => return exact,
        }
    }
    Refined::Cell(c, k)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::poly::ZPoly;

    fn agree(p: &ZPoly, c: i64, k: i64, target: i64) {
        let a = p.coeffs();
        let c = Integer::from(c);
        let s = sign_dyadic(a, &c, k);
        let q = refine_cell(a, c.clone(), k, s, target);
        let b = refine_bisection(a, c, k, s, target);
        match (q, b) {
            (Refined::Cell(c1, k1), Refined::Cell(c2, k2)) => {
                // both cells contain the same root: they nest after aligning levels
                assert!(k1 >= target && k2 == target);
                let shift = (k1 - k2) as u64;
                assert_eq!(&c1 >> shift, c2, "QIR cell lies inside the bisection cell");
            }
            (Refined::Exact(c1, k1), Refined::Exact(c2, k2)) => {
                assert_eq!(
                    super::super::dyadic::dyadic_to_rational(&c1, k1),
                    super::super::dyadic::dyadic_to_rational(&c2, k2)
                );
            }
            (Refined::Exact(c1, k1), Refined::Cell(c2, k2)) => {
                // QIR may land on a dyadic root below bisection's resolution only if it is in
                // the bisection cell
                let x = super::super::dyadic::dyadic_to_rational(&c1, k1);
                let lo = super::super::dyadic::dyadic_to_rational(&c2, k2);
                let hi = super::super::dyadic::dyadic_to_rational(&(c2 + Integer::from(1)), k2);
                assert!(lo <= x && x <= hi);
            }
            (Refined::Cell(..), Refined::Exact(..)) => {
                panic!("bisection found an exact root QIR missed")
            }
        }
    }

    #[test]
    fn qir_agrees_with_bisection() {
        // sqrt 2 in (1, 2): cell c = 1, k = 0
        agree(&ZPoly::from_i64s(&[-2, 0, 1]), 1, 0, 200);
        // cube root of 3 in (1, 2), 1000 bits
        agree(&ZPoly::from_i64s(&[-3, 0, 0, 1]), 1, 0, 1000);
        // a dyadic root 5/8 inside (0, 1): exact hit by both
        agree(&ZPoly::from_i64s(&[-5, 8]), 0, 0, 50);
        // root 1/3 (never dyadic) in (1/4, 1/2)
        agree(&ZPoly::from_i64s(&[-1, 3]), 1, 2, 300);
    }
}
