//! Small windows of the float filter decided without Descartes/VCA (`docs/roots.md`, "Windows
//! of one or two roots").
//!
//! A window `[lo, hi]` of the filter covers disc components holding `K` roots of the
//! square-free `s` (real or not), and every real root of `s` in `[lo, hi]` is one of them
//! ([`super::filter`], step 3). With nonzero exact signs at the ends, the number of real roots
//! in `(lo, hi)` has the parity of the sign change (all roots are simple). So:
//!
//! * `K = 1`: a sign change means exactly one real root, isolated by `[lo, hi]`; no sign change
//!   means none.
//! * `K = 2`: a sign change means exactly one real root. Without one, there are zero or two;
//!   a point `c` in `(lo, hi)` with `s(c)` of the opposite sign proves two, one in `(lo, c)` and
//!   one in `(c, hi)`, each then isolated by its closed half. The point is a critical point of
//!   `s` (between two real roots `s'` vanishes), approximated by Newton's method on `s'` with
//!   exact values of `s'` at dyadics ([`super::substitute::newton_exact`]) at increasing
//!   precision; it only proposes, the exact sign of `s(c)` proves. When no such point is found
//!   (a conjugate pair, or not resolved by 2000 bits) the window goes to Descartes/VCA.

use super::filter::{Bracket, DdPoly};
use super::substitute::newton_exact;
use crate::exact::traits::ExactFrom;
use crate::exact::Rational;
use crate::poly::ZPoly;

/// The roots of `s` in the window `[lo, hi]` covering `k <= 2` roots, as above; `None`: not
/// decided here.
pub(super) fn split_small_window(s: &ZPoly, lo: f64, hi: f64, k: usize) -> Option<Vec<Bracket>> {
    if !(lo.is_finite() && hi.is_finite() && lo < hi) || k == 0 || k > 2 {
        return None;
    }
    let (ql, qh) = (Rational::exact_from(lo), Rational::exact_from(hi));
    let (sl, sh) = (s.sign_at(&ql), s.sign_at(&qh));
    if sl == 0 || sh == 0 {
        return None;
    }
    if sl != sh {
        return Some(vec![Bracket::Rat { lo: ql, hi: qh }]);
    }
    if k == 1 {
        return Some(Vec::new());
    }
    let d = s.derivative();
    let dd = DdPoly::new(d.coeffs());
    let start = dd.newton(0.5 * (lo + hi), 8)?;
    let xf = start.hi();
    if !(xf.is_finite() && lo < xf && xf < hi) {
        return None;
    }
    let ex = if xf == 0.0 {
        ((hi - lo).abs().log2().floor() as i64).min(0)
    } else {
        xf.abs().log2().floor() as i64
    };
    let mut c = start.mid_rational()?;
    let mut rel = 100i64;
    while rel <= 2000 {
        c = newton_exact(&d, &dd, c, ex, rel, 4)?;
        if !(ql < c && c < qh) {
            return None;
        }
        match s.sign_at(&c) {
            0 => return None,
            sc if sc != sl => {
                return Some(vec![
                    Bracket::Rat {
                        lo: ql,
                        hi: c.clone(),
                    },
                    Bracket::Rat { lo: c, hi: qh },
                ]);
            }
            _ => rel *= 2,
        }
    }
    None
}
