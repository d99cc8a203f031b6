//! A polynomial prepared for double-double Newton steps ([`DdPoly`]): the approximations the
//! filter and the substitution path polish before their exact checks.

use crate::exact::traits::{RoundingFrom, RoundingMode, SignificantBits};
use crate::exact::Integer;
use crate::interval::Dd;

/// A polynomial prepared for double-double Newton steps: coefficients `a_k 2^-sh` as
/// double-doubles.
pub(crate) struct DdPoly {
    c: Vec<Dd>,
    c1: Vec<f64>,
}

impl DdPoly {
    /// `p(x)` by Horner's scheme in (unchecked) double-double arithmetic: an approximation for
    /// the Newton steps, never a bound.
    fn eval_approx(&self, x: Dd) -> Dd {
        let n = self.c.len() - 1;
        let mut p = self.c[n];
        for k in (0..n).rev() {
            p = p.approx_mul(x).approx_add(self.c[k]);
        }
        p
    }

    pub(crate) fn new(a: &[Integer]) -> DdPoly {
        let bits = a
            .iter()
            .map(|c| c.unsigned_abs_ref().significant_bits() as i64)
            .max()
            .unwrap_or(0);
        let sh = (bits - 900).max(0) as u64;
        let c: Vec<Dd> = a
            .iter()
            .map(|x| {
                let t: Integer = x >> sh;
                let hi = f64::rounding_from(&t, RoundingMode::Nearest).0;
                let rest = if hi.is_finite() {
                    t - Integer::rounding_from(hi, RoundingMode::Exact).0
                } else {
                    Integer::from(0)
                };
                Dd::approx(hi, f64::rounding_from(&rest, RoundingMode::Nearest).0)
            })
            .collect();
        let c1 = c
            .iter()
            .enumerate()
            .skip(1)
            .map(|(k, x)| k as f64 * x.hi())
            .collect();
        DdPoly { c, c1 }
    }

    /// The coefficients scaled by `2^-bits` of the largest (so that it is about 1), for the
    /// Aberth polish.
    pub(crate) fn new_scaled(a: &[Integer]) -> DdPoly {
        let bits = a
            .iter()
            .map(|c| c.unsigned_abs_ref().significant_bits() as i64)
            .max()
            .unwrap_or(0);
        let mut d = DdPoly::new(a);
        let sh = (bits - 900).max(0);
        let f = super::midrad::ldexp(1.0, sh - bits);
        for c in d.c.iter_mut() {
            *c = c.approx_scale(f);
        }
        for c in d.c1.iter_mut() {
            *c *= f;
        }
        d
    }

    /// `p(x + i y)` in double-double complex Horner.
    pub(crate) fn eval_complex(&self, x: Dd, y: Dd) -> (Dd, Dd) {
        let n = self.c.len() - 1;
        let (mut r, mut i) = (self.c[n], Dd::approx(0.0, 0.0));
        let my = Dd::approx(-y.hi(), -y.lo());
        for k in (0..n).rev() {
            let nr = r.approx_mul(x).approx_add(i.approx_mul(my));
            let ni = r.approx_mul(y).approx_add(i.approx_mul(x));
            r = nr.approx_add(self.c[k]);
            i = ni;
        }
        (r, i)
    }

    /// `p'(x + i y)` in double-double complex Horner (the leading doubles returned).
    pub(crate) fn deriv_complex_dd(&self, x: Dd, y: Dd) -> (f64, f64) {
        let n = self.c.len() - 1;
        let (mut r, mut i) = (Dd::approx(0.0, 0.0), Dd::approx(0.0, 0.0));
        let my = Dd::approx(-y.hi(), -y.lo());
        for k in (1..=n).rev() {
            let nr = r.approx_mul(x).approx_add(i.approx_mul(my));
            let ni = r.approx_mul(y).approx_add(i.approx_mul(x));
            r = nr.approx_add(self.c[k].approx_scale(k as f64));
            i = ni;
        }
        (r.hi(), i.hi())
    }

    /// `p'(x)` in double-double Horner (approximate).
    pub(crate) fn deriv_dd(&self, x: Dd) -> Dd {
        let n = self.c.len() - 1;
        let mut r = Dd::approx(0.0, 0.0);
        for k in (1..=n).rev() {
            r = r.approx_mul(x).approx_add(self.c[k].approx_scale(k as f64));
        }
        r
    }

    /// Newton from `x0` with `p` and `p'` in double-double, up to `max` steps, stopping at
    /// convergence (`|corr| <= 10^-30 |x|`) or when the correction stalls at the evaluation
    /// noise (below `10^-8 |x|` and above `3/4` of the previous one: halving is the linear
    /// convergence towards a close pair, not a stall); `None` if something is not finite.
    /// An approximation only.
    pub(crate) fn newton_stall(&self, x0: f64, max: usize) -> Option<Dd> {
        self.newton_stall_converged(x0, max).map(|(x, _)| x)
    }

    /// [`DdPoly::newton_stall`], with the size of its last correction relative to `|x|` (at
    /// most `10^-30` when it converged; at a stall about the evaluation noise, a rough
    /// estimate of the error).
    pub(crate) fn newton_stall_converged(&self, x0: f64, max: usize) -> Option<(Dd, f64)> {
        let mut x = Dd::approx(x0, 0.0);
        let mut last = f64::INFINITY;
        for _ in 0..max {
            let p = self.eval_approx(x);
            let corr = newton_correction(p, self.deriv_dd(x).hi())?;
            x = x.approx_add(Dd::approx(-corr, 0.0));
            let c = corr.abs();
            if c <= 1e-30 * x.hi().abs() || (c <= 1e-8 * x.hi().abs() && c > 0.75 * last) {
                // (at x = 0 only with c = 0: an exact zero of the evaluation)
                return Some((x, if c == 0.0 { 0.0 } else { c / x.hi().abs() }));
            }
            last = c;
        }
        Some((x, f64::INFINITY))
    }

    /// Newton from `x0` (a few steps: `p` in double-double, `p'` in `f64`); `None` if
    /// something is not finite.
    pub(crate) fn newton(&self, x0: f64, steps: usize) -> Option<Dd> {
        let mut x = Dd::approx(x0, 0.0);
        for _ in 0..steps {
            let p = self.eval_approx(x);
            let mut dp = 0.0;
            for k in (0..self.c1.len()).rev() {
                dp = dp * x.hi() + self.c1[k];
            }
            let corr = newton_correction(p, dp)?;
            x = x.approx_add(Dd::approx(-corr, 0.0));
            if corr.abs() <= 1e-33 * x.hi().abs() {
                break;
            }
        }
        Some(x)
    }
}

/// The Newton correction `p / p'` from a double-double value and an `f64` derivative; `None`
/// when something is not finite or `p' = 0`.
fn newton_correction(p: Dd, dp: f64) -> Option<f64> {
    if !(p.hi().is_finite() && dp.is_finite()) || dp == 0.0 {
        return None;
    }
    let corr = p.hi() / dp;
    corr.is_finite().then_some(corr)
}
