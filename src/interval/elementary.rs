//! Certified enclosures of `pi`, `sin`, `cos`, `tan` and `atan`.
//!
//! # Guarantee
//! Each function returns an interval that contains the exact value of the function at every
//! point of its argument. Nothing depends on the accuracy of the platform `libm`:
//!
//! - `pi` is enclosed by `[PI, next_up(PI)]`, where `PI = 884279719003555 / 2^48` is the double
//!   nearest to pi: `PI = 3.14159265358979311...` and `next_up(PI) = 3.14159265358979356...`
//!   bracket `pi = 3.14159265358979323...` (checked in the tests against Machin's formula in exact
//!   rational arithmetic). `pi / 2` is enclosed by the halves of the same doubles (exact halving).
//! - `sin`/`cos` of a double `x` with `|x| <= 2^40`: `k = round(x / (pi/2))` is a machine integer,
//!   `r = x - k (pi/2)` is computed as `(x - p) - e - k h` where `p + e = k FRAC_PI_2` exactly (an
//!   FMA), `x - p` is exact (Sterbenz), and `h` is a proved enclosure of `pi/2 - FRAC_PI_2`; the
//!   last two steps are interval operations, so the reduction error is inside the interval, not
//!   neglected. `|r| <= pi/4 + 2^-40`. Then
//!   `sin r = sum_{j=0}^{12} (-1)^j r^{2j+1} / (2j+1)! + R` with `|R| <= |r|^27 / 27! < 1e-30`
//!   (Lagrange remainder, `|sin^(27)| <= 1`), and likewise for `cos` with `|R| <= |r|^26 / 26!`;
//!   the polynomial is evaluated by Horner's scheme in interval arithmetic on enclosures of
//!   `1/n!` rounded outward from exact rationals, so every rounding is accounted for. The quadrant `k mod 4` selects
//!   `+-sin r` or `+-cos r`. For `|x| > 2^40` the result is `[-1, 1]`.
//! - `sin`/`cos` of an interval `[a, b]`: the hull of the enclosures at `a` and `b`, joined with
//!   `+-1` for every critical point `pi/2 + k pi` (resp. `k pi`) whose enclosure meets `[a, b]`
//!   (the functions are monotone between critical points), intersected with `[-1, 1]`;
//!   `[-1, 1]` when `b - a >= 2 pi` or an endpoint is infinite.
//! - `atan` of `t` with `|t| <= 1`: for `|t| > 1/4` one half-angle step
//!   `atan t = 2 atan(t / (1 + sqrt(1 + t^2)))` in interval arithmetic brings `|u| < 0.415`; then
//!   `atan u = sum_{j=0}^{23} (-1)^j u^{2j+1} / (2j+1) + R`, `|R| <= |u|^49 / 49 < 1e-20`
//!   (alternating series with decreasing terms; the bound holds for `|u| <= 1`). For `|t| > 1`,
//!   `atan t = sign(t) pi/2 - atan(1/t)`. Intervals use monotonicity (endpoints).
//! - `tan = sin / cos` in interval arithmetic; ENTIRE when the cosine enclosure contains zero.
//!
//! Widths achieved (asserted in the tests): sin/cos below 2e-15 for `|x| <= 8`, atan within 16
//! relative ulps (about 2-9 measured).

use super::{down, up, Interval};
use crate::exact::{Integer, Rational};
use std::sync::OnceLock;

/// Number of Taylor terms for sin / cos on the reduced argument.
const TRIG_TERMS: u32 = 13;
/// Number of terms of the arctangent series after the reduction below 0.2.
const ATAN_TERMS: u32 = 24;
/// An enclosure of `pi/2 - FRAC_PI_2` (the rounding error of the double nearest to pi/2),
/// proved in the tests against Machin's formula in exact rational arithmetic.
pub(crate) const HALF_PI_ERR: Interval = Interval {
    lo: 6.123233995736765e-17,
    hi: 6.123233995736767e-17,
};
/// Largest |x| for which sin/cos reduce the argument (beyond it: [-1, 1]).
const MAX_TRIG_ARGUMENT: f64 = 1_099_511_627_776.0; // 2^40

impl Interval {
    /// An enclosure of pi: `[PI, next_up(PI)]`.
    ///
    /// ```
    /// use resultant_toolkit::interval::Interval;
    /// let p = Interval::pi();
    /// assert!(p.contains(std::f64::consts::PI) && p.width() < 1e-15);
    /// ```
    pub fn pi() -> Interval {
        Interval {
            lo: std::f64::consts::PI,
            hi: std::f64::consts::PI.next_up(),
        }
    }

    /// An enclosure of pi/2: `[PI/2, next_up(PI)/2]` (halving is exact).
    pub fn half_pi() -> Interval {
        Interval {
            lo: std::f64::consts::FRAC_PI_2,
            hi: std::f64::consts::PI.next_up() * 0.5,
        }
    }

    /// An enclosure of `sin x` over the interval (see the module docs for the guarantee).
    ///
    /// ```
    /// use resultant_toolkit::interval::Interval;
    /// let s = Interval::point(0.5).sin();
    /// assert!(s.contains(0.479425538604203) && s.width() < 1e-15);
    /// ```
    pub fn sin(&self) -> Interval {
        trig_range(self, false)
    }

    /// An enclosure of `cos x` over the interval (see the module docs for the guarantee).
    pub fn cos(&self) -> Interval {
        trig_range(self, true)
    }

    /// Enclosures of `(sin x, cos x)`, sharing the argument reduction (cheaper than two calls
    /// for a point interval).
    pub fn sin_cos(&self) -> (Interval, Interval) {
        if self.lo == self.hi {
            sin_cos_point(self.lo)
        } else {
            (trig_range(self, false), trig_range(self, true))
        }
    }

    /// An enclosure of `tan x = sin x / cos x`; ENTIRE when the interval may contain a pole
    /// (the cosine enclosure contains zero).
    pub fn tan(&self) -> Interval {
        self.sin() / self.cos()
    }

    /// An enclosure of `atan x` over the interval (monotone: endpoints suffice).
    ///
    /// ```
    /// use resultant_toolkit::interval::Interval;
    /// let q = Interval::point(1.0).atan() * Interval::point(4.0);
    /// assert!(q.contains_interval(&Interval::pi()) || q.intersects(&Interval::pi()));
    /// ```
    pub fn atan(&self) -> Interval {
        let lo = atan_point(self.lo).lo;
        let hi = atan_point(self.hi).hi;
        Interval { lo, hi }
    }
}

/// Tight enclosures of `1/n!` for `n = 0 ..= 2 TRIG_TERMS + 1`, from exact rationals.
fn inverse_factorials() -> &'static [Interval] {
    static TABLE: OnceLock<Vec<Interval>> = OnceLock::new();
    TABLE.get_or_init(|| {
        let mut f = Integer::from(1);
        (0..=(2 * TRIG_TERMS + 1) as i64)
            .map(|n| {
                if n > 0 {
                    f *= Integer::from(n);
                }
                Interval::from_rational(&Rational::from_integers(Integer::from(1), f.clone()))
            })
            .collect()
    })
}

/// Enclosures of (sin r, cos r) for |r| <= about 0.8 by Taylor series with remainder:
/// Horner's scheme in `r^2` on the exact-rational enclosures of `1/n!`, plus
/// `[-1, 1] |r|^(2N+1)/(2N+1)!` (resp. `|r|^(2N)/(2N)!`).
fn sin_cos_reduced(r: Interval) -> (Interval, Interval) {
    let f = inverse_factorials();
    let r2 = r.sqr();
    let m = Interval::point(r.mag());
    let n = TRIG_TERMS as usize;
    let rs = up((m.powi(2 * n as i32 + 1) * f[2 * n + 1]).hi);
    let rc = up((m.powi(2 * n as i32) * f[2 * n]).hi);
    let signed = |j: usize, k: usize| if j.is_multiple_of(2) { f[k] } else { -f[k] };
    // sin r = r * sum_j (-1)^j r^(2j) / (2j+1)!
    let mut s = signed(n - 1, 2 * n - 1);
    let mut c = signed(n - 1, 2 * n - 2);
    for j in (0..n - 1).rev() {
        s = s * r2 + signed(j, 2 * j + 1);
        c = c * r2 + signed(j, 2 * j);
    }
    let s = s * r + Interval { lo: -rs, hi: rs };
    let c = c + Interval { lo: -rc, hi: rc };
    (s, c)
}

/// Enclosures of (sin x, cos x) at a double x.
fn sin_cos_point(x: f64) -> (Interval, Interval) {
    let unit = Interval { lo: -1.0, hi: 1.0 };
    if !x.is_finite() || x.abs() > MAX_TRIG_ARGUMENT {
        return (unit, unit);
    }
    let k = (x / std::f64::consts::FRAC_PI_2).round();
    // Cody-Waite style: k * (FRAC_PI_2 + HALF_PI_ERR) with p + e = k * FRAC_PI_2 exactly (FMA),
    // x - p exact by Sterbenz's lemma (|x - p| <= pi/4 + tiny and |p| >= pi/2 when k != 0).
    let p = k * std::f64::consts::FRAC_PI_2;
    let e = k.mul_add(std::f64::consts::FRAC_PI_2, -p);
    let r = Interval::point(x - p) - Interval::point(e) - Interval::point(k) * HALF_PI_ERR;
    let (s, c) = sin_cos_reduced(r);
    let q = (k as i64).rem_euclid(4);
    let (sx, cx) = match q {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    };
    (clamp_unit(sx), clamp_unit(cx))
}

fn clamp_unit(x: Interval) -> Interval {
    Interval {
        lo: x.lo.max(-1.0),
        hi: x.hi.min(1.0),
    }
}

/// The range enclosure of sin (cos_wanted = false) or cos over an interval.
fn trig_range(x: &Interval, cos_wanted: bool) -> Interval {
    let unit = Interval { lo: -1.0, hi: 1.0 };
    if !x.lo.is_finite() || !x.hi.is_finite() || x.hi - x.lo >= 2.0 * std::f64::consts::PI {
        return unit;
    }
    let pick = |v: f64| {
        let (s, c) = sin_cos_point(v);
        if cos_wanted {
            c
        } else {
            s
        }
    };
    let mut out = pick(x.lo);
    if x.hi > x.lo {
        out = out.hull(&pick(x.hi));
        // Critical points: sin at pi/2 + k pi (value (-1)^k), cos at k pi (value (-1)^k).
        let offset = if cos_wanted { 0.0 } else { 1.0 };
        let pi = std::f64::consts::PI;
        let k0 = ((x.lo - offset * std::f64::consts::FRAC_PI_2) / pi).floor() as i64 - 1;
        let k1 = ((x.hi - offset * std::f64::consts::FRAC_PI_2) / pi).ceil() as i64 + 1;
        for k in k0..=k1 {
            let crit = Interval::half_pi() * Interval::point(offset)
                + Interval::pi() * Interval::point(k as f64);
            if crit.intersects(x) {
                let v = if k.rem_euclid(2) == 0 { 1.0 } else { -1.0 };
                out = out.hull(&Interval::point(v));
            }
        }
    }
    clamp_unit(out)
}

/// atan of an interval inside [-1, 1] (range enclosure, valid for any such interval).
/// For `|t| <= 1/4` the series is summed directly; otherwise one half-angle step
/// `atan t = 2 atan(t / (1 + sqrt(1 + t^2)))` brings the argument to `|u| <= tan(pi/8) < 0.415`.
fn atan_unit(t: Interval) -> Interval {
    let one = Interval::point(1.0);
    let (u, factor) = if t.mag() <= 0.25 {
        (t, 1.0)
    } else {
        let s = (one + t.sqr()).sqrt().unwrap_or(Interval::ENTIRE);
        (t / (one + s), 2.0)
    };
    let u2 = u.sqr();
    let mut terms = [Interval::point(0.0); ATAN_TERMS as usize];
    let mut power = u; // u^(2j+1)
    for (j, slot) in terms.iter_mut().enumerate() {
        if j > 0 {
            power = power * u2;
        }
        let t = power / Interval::point((2 * j + 1) as f64);
        *slot = if j % 2 == 1 { -t } else { t };
    }
    let n = 2 * ATAN_TERMS + 1;
    let rem = up((Interval::point(u.mag()).powi(n as i32) / Interval::point(n as f64)).hi);
    let mut sum = Interval { lo: -rem, hi: rem };
    for t in terms.iter().rev() {
        sum = sum + *t;
    }
    sum * Interval::point(factor)
}

/// An enclosure of atan at a double (infinite arguments give +-pi/2).
fn atan_point(x: f64) -> Interval {
    if x.is_nan() {
        return Interval {
            lo: down(-std::f64::consts::FRAC_PI_2),
            hi: up(std::f64::consts::FRAC_PI_2),
        };
    }
    if x == f64::INFINITY {
        return Interval::half_pi();
    }
    if x == f64::NEG_INFINITY {
        return -Interval::half_pi();
    }
    if x.abs() <= 1.0 {
        return atan_unit(Interval::point(x));
    }
    let inv = Interval::point(1.0) / Interval::point(x);
    let inv = Interval {
        lo: inv.lo.max(-1.0),
        hi: inv.hi.min(1.0),
    };
    if x > 0.0 {
        Interval::half_pi() - atan_unit(inv)
    } else {
        -Interval::half_pi() - atan_unit(inv)
    }
}
