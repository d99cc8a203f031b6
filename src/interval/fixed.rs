//! Certified multiprecision fixed-point interval arithmetic, [`Fixed<PREC>`] with `PREC`
//! fractional bits (a const parameter, `64 <= PREC <= 1024`), for the high-precision
//! re-evaluation of points that double-precision enclosures leave undecided. The magnetic
//! model's high-precision path uses [`Fx`] = `Fixed<256>` (`src/magnetic/precise.rs`).
//!
//! A `Fixed<PREC>` is a pair of integers `lo <= hi` standing for the real interval
//! `[lo 2^-PREC, hi 2^-PREC]`. Addition and subtraction are exact; products and quotients are
//! rounded outward (floor for `lo`, ceiling for `hi`). `pi` (Machin's formula), `sin`, `cos`
//! (Taylor series after reduction by `2 pi`) and `atan` (three half-angle reductions, then the
//! series) are computed at `WORK = PREC + 64` bits with an explicit, generous bound on the
//! accumulated rounding and truncation error, and rounded outward to `PREC` bits; `sin`/`cos`
//! of a non-degenerate interval add its radius (both are 1-Lipschitz). Division by an interval
//! that contains zero gives an *invalid* value, whose sign is never decided and which
//! propagates through every later operation: the type never returns a wrong enclosure.
//!
//! **The error bounds at every precision** (units of `2^-WORK`, `WORK <= 1088`):
//! * `pi`: every stored term of `atan(1/n) = sum (-1)^k / ((2k+1) n^(2k+1))` is
//!   `floor(floor(2^WORK / n^(2k+1)) / (2k+1))`, within 2 units, and the omitted tail is below
//!   one unit; `16 atan(1/5)` has at most `WORK / 4.6 + 1` terms and `4 atan(1/239)` at most
//!   `WORK / 15.8 + 1`, so the error is at most `48 (WORK / 4.6 + 2) + 12 (WORK / 15.8 + 2)`:
//!   below [`PI_ERR_576`] `= 2^13` for `WORK <= 576` (the value used since the 256-bit type)
//!   and below `2^14` up to `WORK = 1088`;
//! * `sin`, `cos` (`|x| <= 3.5`): at most 400 terms, each within a few units (the ratio of
//!   consecutive terms is below `16 / 6` and then below 1), far below `SIN_ERR = 2^24`;
//! * `atan`: three reductions (each halves the angle and adds a few units), at most 400 series
//!   terms of ratio below `0.01`, times 8, plus `pi / 2`: far below `ATAN_ERR = 2^18`.
//!
//! ```
//! use resultant_toolkit::interval::fixed::{Fixed, Fx};
//! use resultant_toolkit::interval::scalar::Scalar;
//! let pi = Fx::pi();
//! assert!(pi.value_interval().contains(std::f64::consts::PI) && pi.width_log2() < -250.0);
//! // sin^2 + cos^2 = 1 to 240 bits
//! let x = Fx::cst(1.234);
//! let (s, c) = x.sin_cos();
//! let one = s.sq() + c.sq() - Fx::cst(1.0);
//! assert!(one.contains_zero() && one.width_log2() < -240.0);
//! // the same at 512 bits
//! let (s, c) = Fixed::<512>::cst(1.234).sin_cos();
//! let one = s.sq() + c.sq() - Fixed::<512>::cst(1.0);
//! assert!(one.contains_zero() && one.width_log2() < -490.0);
//! ```

use super::scalar::{Lift, Scalar};
use super::Interval;
use crate::exact::traits::RoundingFrom;
use crate::exact::traits::RoundingMode;
use crate::exact::traits::{Abs, DivRound, FloorSqrt, ShrRound};
use crate::exact::{rational_to_f64_ceil, rational_to_f64_floor};
use crate::exact::{Integer, Rational};
use std::ops::{Add, Div, Mul, Neg, Sub};
use std::sync::{Mutex, OnceLock};

/// Fractional bits of [`Fx`], the 256-bit instance.
pub const FX_PREC: u64 = 256;
/// Guard bits of the elementary functions (`WORK = PREC + GUARD`).
const GUARD: u64 = 64;
/// The largest supported `PREC`.
pub const MAX_PREC: u64 = 1024;
/// The smallest supported `PREC`.
pub const MIN_PREC: u64 = 64;
/// Error bound (units of `2^-WORK`) of the series for `sin`, `cos` with `|x| <= 4`.
const SIN_ERR: u64 = 1 << 24;
/// Error bound (units of `2^-WORK`) of `pi` by Machin's formula for `WORK <= 576`.
pub const PI_ERR_576: u64 = 1 << 13;
/// Error bound (units of `2^-WORK`) of `pi` by Machin's formula for `WORK <= 1088`.
const PI_ERR_1088: u64 = 1 << 14;
/// Error bound (units of `2^-WORK`) of `atan` (reductions, series, `pi/2`).
const ATAN_ERR: u64 = 1 << 18;

/// The error bound of [`pi_work`] at `work` bits (module documentation).
fn pi_err(work: u64) -> u64 {
    if work <= 576 {
        PI_ERR_576
    } else {
        PI_ERR_1088
    }
}

/// The 256-bit instance (the magnetic model's high-precision path).
pub type Fx = Fixed<FX_PREC>;

/// A certified real interval with fixed-point ends at `2^-PREC` (see the module docs);
/// `MIN_PREC <= PREC <= MAX_PREC` (checked at compile time).
#[derive(Clone, Debug, PartialEq)]
pub struct Fixed<const PREC: u64> {
    lo: Integer,
    hi: Integer,
    valid: bool,
}

fn shr_floor(x: &Integer, k: u64) -> Integer {
    x.shr_round(k, RoundingMode::Floor).0
}

fn shr_ceil(x: &Integer, k: u64) -> Integer {
    x.shr_round(k, RoundingMode::Ceiling).0
}

fn pow2(k: u64) -> Integer {
    Integer::from(1) << k
}

/// `x` (a WORK-scaled approximation with error at most `err` units) as an outward-rounded
/// enclosure.
fn from_work<const PREC: u64>(x: &Integer, err: &Integer) -> Fixed<PREC> {
    Fixed {
        lo: shr_floor(&(x - err), GUARD),
        hi: shr_ceil(&(x + err), GUARD),
        valid: true,
    }
}

/// `pi` at `work` bits (error <= `pi_err(work)` units): `16 atan(1/5) - 4 atan(1/239)`,
/// computed once per precision.
fn pi_work(work: u64) -> &'static Integer {
    static PI: OnceLock<Mutex<Vec<(u64, &'static Integer)>>> = OnceLock::new();
    let cache = PI.get_or_init(|| Mutex::new(Vec::new()));
    let mut cache = cache.lock().unwrap_or_else(|e| e.into_inner());
    if let Some((_, p)) = cache.iter().find(|(w, _)| *w == work) {
        return p;
    }
    let p: &'static Integer = Box::leak(Box::new({
        // atan(1/n) = sum (-1)^k / ((2k+1) n^(2k+1)); each stored term errs by < 3 units
        let atan_inv = |n: u64| -> Integer {
            let n = Integer::from(n);
            let n2 = &n * &n;
            let mut p = pow2(work) / &n;
            let mut sum = p.clone();
            let mut k = 0u64;
            loop {
                p /= &n2;
                k += 1;
                let t = &p / Integer::from(2 * k + 1);
                if t == 0 {
                    break;
                }
                if k % 2 == 1 {
                    sum -= t;
                } else {
                    sum += t;
                }
            }
            sum
        };
        Integer::from(16) * atan_inv(5) - Integer::from(4) * atan_inv(239)
    }));
    cache.push((work, p));
    p
}

/// `(sin x, cos x)` at WORK bits for `|x| <= 4` (WORK-scaled), each within SIN_ERR units.
fn sin_cos_work(x: &Integer, work: u64) -> (Integer, Integer) {
    let one = pow2(work);
    let x2 = shr_floor(&(x * x), work);
    // sin: x - x^3/3! + ...
    let mut t = x.clone();
    let mut s = x.clone();
    let mut n = 1u64;
    let mut sign = -1i32;
    while t != 0 && n < 400 {
        t = shr_floor(&(&t * &x2), work) / Integer::from((n + 1) * (n + 2));
        n += 2;
        if sign < 0 {
            s -= &t;
        } else {
            s += &t;
        }
        sign = -sign;
    }
    // cos: 1 - x^2/2! + ...
    let mut t = one.clone();
    let mut c = one;
    let mut n = 0u64;
    let mut sign = -1i32;
    while t != 0 && n < 400 {
        t = shr_floor(&(&t * &x2), work) / Integer::from((n + 1) * (n + 2));
        n += 2;
        if sign < 0 {
            c -= &t;
        } else {
            c += &t;
        }
        sign = -sign;
    }
    (s, c)
}

/// `atan x` at work bits for a work-scaled `x`, within ATAN_ERR units.
fn atan_work(x: &Integer, work: u64) -> Integer {
    let one = pow2(work);
    let neg = *x < 0;
    let mut y: Integer = if neg { -x.clone() } else { x.clone() };
    let inv = y > one;
    if inv {
        y = (pow2(2 * work)) / &y;
    }
    // atan y = 2 atan(y / (1 + sqrt(1 + y^2))), three times: |y| <= tan(pi/32) < 0.1
    for _ in 0..3 {
        let y2 = shr_floor(&(&y * &y), work);
        let s = ((&one + y2) << work).floor_sqrt();
        y = (&y << work) / (&one + s);
    }
    let y2 = shr_floor(&(&y * &y), work);
    let mut p = y.clone();
    let mut sum = y;
    let mut k = 0u64;
    loop {
        p = shr_floor(&(&p * &y2), work);
        k += 1;
        let t = &p / Integer::from(2 * k + 1);
        if t == 0 || k > 400 {
            break;
        }
        if k % 2 == 1 {
            sum -= t;
        } else {
            sum += t;
        }
    }
    let mut a = sum << 3u64;
    if inv {
        a = (pi_work(work) >> 1u64) - a;
    }
    if neg {
        -a
    } else {
        a
    }
}

impl<const PREC: u64> Fixed<PREC> {
    /// `PREC + GUARD`; evaluating it checks `MIN_PREC <= PREC <= MAX_PREC` at compile time.
    const WORK: u64 = {
        assert!(
            PREC >= MIN_PREC && PREC <= MAX_PREC,
            "Fixed<PREC>: 64 <= PREC <= 1024"
        );
        PREC + GUARD
    };

    fn invalid() -> Self {
        Self {
            lo: Integer::from(0),
            hi: Integer::from(0),
            valid: false,
        }
    }

    /// An enclosure of `pi`.
    pub fn pi() -> Self {
        from_work(pi_work(Self::WORK), &Integer::from(pi_err(Self::WORK)))
    }

    /// Whether the value is a valid enclosure (no division by an interval containing zero).
    pub fn is_valid(&self) -> bool {
        self.valid
    }

    /// The certified sign: `Some(1)`, `Some(-1)`, `Some(0)` (exactly zero), `None` if undecided.
    pub fn sign(&self) -> Option<i8> {
        if !self.valid {
            None
        } else if self.lo > 0 {
            Some(1)
        } else if self.hi < 0 {
            Some(-1)
        } else if self.lo == 0 && self.hi == 0 {
            Some(0)
        } else {
            None
        }
    }

    /// Certified `> 0`.
    pub fn is_positive(&self) -> bool {
        self.sign() == Some(1)
    }

    /// Whether `0` may lie in the enclosure (always true for an invalid value).
    pub fn contains_zero(&self) -> bool {
        !self.valid || (self.lo <= 0 && self.hi >= 0)
    }

    /// `log2` of the width (`-inf` for a point, `+inf` if invalid), as an `f64`.
    pub fn width_log2(&self) -> f64 {
        if !self.valid {
            return f64::INFINITY;
        }
        let w = &self.hi - &self.lo;
        if w == 0 {
            return f64::NEG_INFINITY;
        }
        let wf = f64::rounding_from(&w, RoundingMode::Nearest).0;
        wf.log2() - PREC as f64
    }

    /// The midpoint as a point interval (rounded down to the grid).
    pub fn midpoint(&self) -> Self {
        let m = shr_floor(&(&self.lo + &self.hi), 1);
        Self {
            lo: m.clone(),
            hi: m,
            valid: self.valid,
        }
    }

    /// The lower end as a point interval.
    pub fn lower_point(&self) -> Self {
        Self {
            lo: self.lo.clone(),
            hi: self.lo.clone(),
            valid: self.valid,
        }
    }

    /// The upper end as a point interval.
    pub fn upper_point(&self) -> Self {
        Self {
            lo: self.hi.clone(),
            hi: self.hi.clone(),
            valid: self.valid,
        }
    }

    /// `log2` of the magnitude `max(|lo|, |hi|)` (`-inf` for zero, `+inf` if invalid).
    pub fn mag_log2(&self) -> f64 {
        if !self.valid {
            return f64::INFINITY;
        }
        let m = self.lo.clone().abs().max(self.hi.clone().abs());
        if m == 0 {
            return f64::NEG_INFINITY;
        }
        f64::rounding_from(&m, RoundingMode::Nearest).0.log2() - PREC as f64
    }

    /// The interval from the lower end of `self` to the upper end of `other`.
    pub fn span(&self, other: &Self) -> Self {
        Self {
            lo: self.lo.clone().min(other.lo.clone()),
            hi: self.hi.clone().max(other.hi.clone()),
            valid: self.valid && other.valid,
        }
    }

    /// `self` widened by `2^-k` on both sides.
    pub fn widen(&self, k: u64) -> Self {
        let h = if k >= PREC {
            Integer::from(1)
        } else {
            pow2(PREC - k)
        };
        Self {
            lo: &self.lo - &h,
            hi: &self.hi + &h,
            valid: self.valid,
        }
    }

    /// Certified `self <= other` (every point of `self` is at most every point of `other`).
    pub fn certainly_le(&self, other: &Self) -> bool {
        self.valid && other.valid && self.hi <= other.lo
    }

    /// The arctangent (monotone: ends computed separately, rounded outward).
    pub fn atan(&self) -> Self {
        if !self.valid {
            return Self::invalid();
        }
        let err = Integer::from(ATAN_ERR + pi_err(Self::WORK));
        let lo = atan_work(&(&self.lo << GUARD), Self::WORK);
        let hi = atan_work(&(&self.hi << GUARD), Self::WORK);
        Self {
            lo: shr_floor(&(lo - &err), GUARD),
            hi: shr_ceil(&(hi + &err), GUARD),
            valid: true,
        }
    }

    fn from_f64_end(x: f64, up: bool) -> Option<Integer> {
        let _checked = Self::WORK;
        let q = Rational::try_from(x).ok()?;
        let rm = if up {
            RoundingMode::Ceiling
        } else {
            RoundingMode::Floor
        };
        Some(Integer::rounding_from(&(q << PREC), rm).0)
    }

    fn to_f64_end(x: &Integer, up: bool) -> f64 {
        let q = Rational::from(x.clone()) >> PREC;
        if up {
            rational_to_f64_ceil(&q)
        } else {
            rational_to_f64_floor(&q)
        }
    }
}

impl<const PREC: u64> Add for Fixed<PREC> {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Self {
            lo: self.lo + o.lo,
            hi: self.hi + o.hi,
            valid: self.valid && o.valid,
        }
    }
}

impl<const PREC: u64> Sub for Fixed<PREC> {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Self {
            lo: self.lo - o.hi,
            hi: self.hi - o.lo,
            valid: self.valid && o.valid,
        }
    }
}

impl<const PREC: u64> Neg for Fixed<PREC> {
    type Output = Self;
    fn neg(self) -> Self {
        Self {
            lo: -self.hi,
            hi: -self.lo,
            valid: self.valid,
        }
    }
}

impl<const PREC: u64> Mul for Fixed<PREC> {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        if !(self.valid && o.valid) {
            return Self::invalid();
        }
        let p = [
            &self.lo * &o.lo,
            &self.lo * &o.hi,
            &self.hi * &o.lo,
            &self.hi * &o.hi,
        ];
        let mut mn = &p[0];
        let mut mx = &p[0];
        for q in &p[1..] {
            if q < mn {
                mn = q;
            }
            if q > mx {
                mx = q;
            }
        }
        Self {
            lo: shr_floor(mn, PREC),
            hi: shr_ceil(mx, PREC),
            valid: true,
        }
    }
}

impl<const PREC: u64> Div for Fixed<PREC> {
    type Output = Self;
    fn div(self, o: Self) -> Self {
        if !(self.valid && o.valid) || (o.lo <= 0 && o.hi >= 0) {
            return Self::invalid();
        }
        // 1/[a, b] = [1/b, 1/a] when 0 is not in [a, b]
        let num = pow2(2 * PREC);
        let rlo = (&num).div_round(&o.hi, RoundingMode::Floor).0;
        let rhi = num.div_round(&o.lo, RoundingMode::Ceiling).0;
        self * Self {
            lo: rlo,
            hi: rhi,
            valid: true,
        }
    }
}

impl<const PREC: u64> Scalar for Fixed<PREC> {
    fn cst(c: f64) -> Self {
        match (Self::from_f64_end(c, false), Self::from_f64_end(c, true)) {
            (Some(lo), Some(hi)) => Self {
                lo,
                hi,
                valid: true,
            },
            _ => Self::invalid(),
        }
    }
    fn ratio(n: i64, d: i64) -> Self {
        Self::cst(n as f64) / Self::cst(d as f64)
    }
    fn sin(&self) -> Self {
        self.sin_cos().0
    }
    fn cos(&self) -> Self {
        self.sin_cos().1
    }
    fn sin_cos(&self) -> (Self, Self) {
        if !self.valid {
            return (Self::invalid(), Self::invalid());
        }
        // midpoint m and radius r (PREC units); reduce m by k 2pi
        let m = shr_floor(&(&self.lo + &self.hi), 1);
        let r = &self.hi - &m + Integer::from(1);
        let mf = Self::to_f64_end(&m, false);
        if !mf.is_finite() || mf.abs() > 1e6 {
            return (Self::invalid(), Self::invalid());
        }
        let k = (mf / std::f64::consts::TAU).round() as i64;
        let mw = (&m << GUARD) - Integer::from(2 * k) * pi_work(Self::WORK);
        let red_err = Integer::from(2 * k.unsigned_abs() * pi_err(Self::WORK) + 1);
        let mwf = Self::to_f64_end(&shr_floor(&mw, GUARD), false);
        if mwf.abs() > 3.5 {
            return (Self::invalid(), Self::invalid());
        }
        let (s, c) = sin_cos_work(&mw, Self::WORK);
        let err = Integer::from(SIN_ERR) + red_err + (&r << GUARD);
        let one = pow2(PREC);
        let clamp = |mut v: Self| {
            if v.lo < -one.clone() {
                v.lo = -one.clone();
            }
            if v.hi > one {
                v.hi = one.clone();
            }
            v
        };
        (clamp(from_work(&s, &err)), clamp(from_work(&c, &err)))
    }
    fn value_interval(&self) -> Interval {
        if !self.valid {
            return Interval {
                lo: f64::NEG_INFINITY,
                hi: f64::INFINITY,
            };
        }
        Interval {
            lo: Self::to_f64_end(&self.lo, false),
            hi: Self::to_f64_end(&self.hi, true),
        }
    }
    fn from_interval(x: Interval) -> Self {
        match (
            Self::from_f64_end(x.lo, false),
            Self::from_f64_end(x.hi, true),
        ) {
            (Some(lo), Some(hi)) => Self {
                lo,
                hi,
                valid: true,
            },
            _ => Self::invalid(),
        }
    }
}

impl<const PREC: u64> Lift<Fixed<PREC>> for Fixed<PREC> {
    fn lift(t: &Self) -> Self {
        t.clone()
    }
}
