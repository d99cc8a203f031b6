//! Certified decimal output of `f64` and double-double enclosures without rational arithmetic
//! in the common case: the same strings as [`certified_significant`] on the exact ends.
//!
//! To round a number `v > 0` to `d` significant digits is to find `e = floor(log10 v)` and the
//! integer nearest to `S = v 10^(d-1-e)` (ties to even), `10^(d-1) <= S < 10^d`. Here `S` is
//! computed as a double-double enclosure ([`Dd`]: `v` times the exact double-double `10^k`,
//! `0 <= k <= 90`, or divided by it), with its rigorous radius `rS`. Writing the computed
//! midpoint as `n + f`, `n` an integer and `|f| <= 1/2` (both found exactly from the two
//! doubles of the midpoint), every `S'` within `rS` of it rounds to `n` when
//! `|f| + rS < 1/2`: no rounding boundary (a half-integer) and no tie is within reach. The
//! exponent is right when `10^(d-1) < n < 10^d`; at `n = 10^(d-1)` or `n = 10^d` both
//! possible exponents give the same string (see [`round_enclosure`]). Anything else -- a
//! value within the enclosure's width of a tie or a boundary, more than 30 digits, a
//! magnitude beyond `10^(+-60)` of the digits' scale, a sign not certified -- falls back to
//! the exact formatter. So the result is **always** the exact formatter's, and fast when the
//! value is not within about `1e-30` relative of a rounding boundary.

use super::decimal::layout;
use super::{certified_significant, f64_exact, format_significant, Rational, RationalInterval};
use crate::interval::Dd;

/// The most digits the fast path handles (a double-double carries about 32).
const MAX_FAST_DIGITS: usize = 30;

/// `10^k` for `0 <= k <= 45` as exact double-doubles (`5^k < 2^105` splits into two
/// doubles exactly; the power of two is an exact scaling), and `10^k` for `0 <= k <= 38` as
/// integers: computed once.
struct Tables {
    dd: [(f64, f64); 46],
    int: [u128; 39],
}

static TABLES: std::sync::LazyLock<Tables> = std::sync::LazyLock::new(|| {
    let mut dd = [(0.0, 0.0); 46];
    for (k, slot) in dd.iter_mut().enumerate() {
        let n = 5u128.pow(k as u32);
        let hi = n as f64;
        let lo = (n as i128 - hi as i128) as f64; // |rest| <= 2^52: exact
        let two_k = f64::from_bits(((1023 + k) as u64) << 52);
        *slot = (hi * two_k, lo * two_k);
    }
    let mut int = [1u128; 39];
    let mut power = 1u128;
    for slot in int.iter_mut() {
        *slot = power;
        power = power.saturating_mul(10);
    }
    Tables { dd, int }
});

/// `10^k` for `0 <= k <= 45` as an exact double-double.
#[inline(always)]
fn pow10_exact(k: u32) -> Dd {
    let (hi, lo) = TABLES.dd[k as usize];
    Dd::exact_sum(hi, lo)
}

/// `v 10^k` as an enclosure (`|k| <= 90`; `None` beyond, or when a division is refused).
fn scale10(v: Dd, k: i64) -> Option<Dd> {
    let m = k.unsigned_abs();
    if m > 90 {
        return None;
    }
    let (a, b) = ((m.min(45)) as u32, (m - m.min(45)) as u32);
    if k >= 0 {
        let mut s = v * pow10_exact(a);
        if b > 0 {
            s = s * pow10_exact(b);
        }
        Some(s)
    } else {
        let mut s = v.checked_div(pow10_exact(a))?;
        if b > 0 {
            s = s.checked_div(pow10_exact(b))?;
        }
        Some(s)
    }
}

/// `x` rounded to the nearest integer, ties to even (`x` itself when `|x| >= 2^52`, where
/// every double is an integer): `(x + 2^52) - 2^52` with the sign of `x`, whose sum is
/// rounded to an integer in round to nearest even (no call to `rint`).
#[inline(always)]
fn round_even(x: f64) -> f64 {
    const TWO52: f64 = 4503599627370496.0;
    if x.abs() >= TWO52 {
        x
    } else {
        let c = TWO52.copysign(x);
        (x + c) - c
    }
}

/// Approximate powers `10^k`, `-100 <= k <= 100` (only to estimate an exponent).
static POW10: [f64; 201] = {
    let mut t = [1.0; 201];
    let mut k = 101;
    while k <= 200 {
        t[k] = t[k - 1] * 10.0;
        t[200 - k] = t[200 - k + 1] / 10.0;
        k += 1;
    }
    t
};

/// `floor(log10 x)` for a positive normal `x`, or one less (the caller corrects): from the
/// binary exponent `b` (`floor(b log10 2)`, in integers) and one comparison.
#[inline(always)]
fn exponent_estimate(x: f64) -> i64 {
    let b = ((x.to_bits() >> 52) & 0x7ff) as i64 - 1023;
    let e0 = (b * 78913) >> 18; // floor(b log10 2) for |b| < 2^11
    if (-100..100).contains(&e0) && x >= POW10[(e0 + 101) as usize] {
        e0 + 1
    } else {
        e0
    }
}

/// The common rounding of every point of an enclosure (also the digits of a certified decimal
/// that [`certified_significant_dd_parts`] returns).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Rounded {
    /// The exact zero.
    Zero,
    /// `-+ m 10^(e-d+1)`, `10^(d-1) <= m < 10^d`.
    Digits { negative: bool, m: u128, e: i64 },
}

/// The rounding to `d` significant digits (`1 <= d <= 30`) that every point of `x` has, when
/// the double-double arithmetic proves it; `None` when undecided (the caller asks the exact
/// formatter).
///
/// With `S` the scaled magnitude at the trial exponent `e`, `lower = 10^(d-1)`,
/// `upper = 10^d`, and every true `S'` in `(n - 1/2, n + 1/2)`:
/// * `lower < n < upper`: `e` is the true exponent and `n` the rounding;
/// * `n = upper`: either `S' < upper` (exponent `e`, rounding `upper`, carried to
///   `lower` at `e + 1`) or `S' >= upper` (exponent `e + 1`, `S'/10` within `0.05` of
///   `lower`, rounding `lower`): `lower` at `e + 1` either way;
/// * `n = lower`: if every `S' >= lower - 0.04`, either `S' >= lower` (rounding `lower` at
///   `e`) or `S' < lower` (exponent `e - 1`, `10 S'` within `0.4` below `upper`, rounding
///   `upper`, carried to `lower` at `e`): `lower` at `e` either way; if every `S' < lower`,
///   the exponent is `e - 1`;
/// * `n < lower` or `n > upper`: the trial exponent was off by one.
fn round_enclosure(x: Dd, d: usize) -> Option<Rounded> {
    if x.hi() == 0.0 && x.lo() == 0.0 && x.radius() == Some(0.0) {
        return Some(Rounded::Zero);
    }
    let sign = x.sign()?;
    if d > MAX_FAST_DIGITS {
        return None;
    }
    let a = x.abs();
    let lower = TABLES.int[d - 1] as i128;
    let upper = lower * 10;
    let mut e = exponent_estimate(a.hi());
    for _ in 0..3 {
        let s = scale10(a, d as i64 - 1 - e)?;
        let rs = s.radius()?;
        let (sh, sl) = (s.hi(), s.lo());
        if sh.is_nan() || sh >= 1e33 {
            return None;
        }
        // n + f = sh + sl exactly up to the rounding of t (|t| < 2^52 when f1 != 0)
        let nh = round_even(sh);
        let f1 = sh - nh; // exact: 0 when |sh| >= 2^52, else |f1| <= 1/2 in sh's binade
        let t = f1 + sl; // error <= u |t| (exact when f1 = 0)
        let nl = round_even(t);
        let f = t - nl;
        let n = nh as i128 + nl as i128;
        // every S' lies within err of n + f
        let err = (rs + t.abs() * f64::EPSILON) * (1.0 + 1e-10);
        if f.is_nan() || f.abs() + err >= 0.5 - 1e-12 {
            return None;
        }
        let negative = sign < 0;
        if n < lower {
            e -= 1;
            continue;
        }
        if n > upper {
            e += 1;
            continue;
        }
        if n == upper {
            return Some(Rounded::Digits {
                negative,
                m: lower as u128,
                e: e + 1,
            });
        }
        if n == lower {
            if f - err >= -0.04 {
                return Some(Rounded::Digits {
                    negative,
                    m: lower as u128,
                    e,
                });
            }
            if f + err < 0.0 {
                e -= 1;
                continue;
            }
            return None;
        }
        return Some(Rounded::Digits {
            negative,
            m: n as u128,
            e,
        });
    }
    None
}

/// `"00" "01" ... "99"`: the two digits of each number below 100.
const PAIRS: &[u8; 200] = b"0001020304050607080910111213141516171819\
2021222324252627282930313233343536373839\
4041424344454647484950515253545556575859\
6061626364656667686970717273747576777879\
8081828384858687888990919293949596979899";

/// The decimal digits of `n` into `buf[..i]`, ending at `i`, two at a time (one division by
/// 100 per pair); returns where they start. `n = 0` writes nothing unless `min_len` asks for
/// zeros: at least `min_len` digits are written (leading zeros).
pub(crate) fn push_u64_digits(
    mut n: u64,
    buf: &mut [u8; 40],
    mut i: usize,
    min_len: usize,
) -> usize {
    let end = i;
    while n >= 100 {
        let r = (n % 100) as usize;
        n /= 100;
        i -= 2;
        buf[i..i + 2].copy_from_slice(&PAIRS[2 * r..2 * r + 2]);
    }
    if n >= 10 {
        i -= 2;
        buf[i..i + 2].copy_from_slice(&PAIRS[2 * n as usize..2 * n as usize + 2]);
    } else if n > 0 || end - i < min_len.max(1) {
        i -= 1;
        buf[i] = b'0' + n as u8;
    }
    while end - i < min_len {
        i -= 1;
        buf[i] = b'0';
    }
    i
}

/// Appends `-n` (when `negative`) or `n` in decimal: the text `Display` gives an `i64`/`u64`
/// (and JSON an integer), without `fmt`. Used for exponents, counts and echoed integers.
pub fn push_integer(out: &mut String, negative: bool, n: u64) {
    let mut buf = [0u8; 40];
    let i = push_u64_digits(n, &mut buf, 40, 1);
    if negative {
        out.push('-');
    }
    out.push_str(std::str::from_utf8(&buf[i..]).expect("ASCII digits"));
}

/// The decimal digits of `m` (at most 39) into the end of `buf`, without `u128` formatting
/// (`u128` divisions only when `m >= 10^19`, then `u64` arithmetic, two digits per step);
/// returns where they start. Test: `tests::digits_of_is_to_string`.
fn digits_of(m: u128, buf: &mut [u8; 40]) -> usize {
    const TEN19: u128 = 10_000_000_000_000_000_000;
    if m < TEN19 {
        return push_u64_digits(m as u64, buf, buf.len(), 1);
    }
    let (high, low) = (m / TEN19, (m % TEN19) as u64);
    let i = push_u64_digits(low, buf, buf.len(), 19);
    if high < TEN19 {
        return push_u64_digits(high as u64, buf, i, 0);
    }
    // m >= 10^38: a third group (at most 3)
    let i = push_u64_digits((high % TEN19) as u64, buf, i, 19);
    push_u64_digits((high / TEN19) as u64, buf, i, 0)
}

/// The string of a proved rounding (the layout of [`format_significant`]).
fn to_string(r: Rounded, d: usize) -> String {
    match r {
        Rounded::Zero => "0".to_string(),
        Rounded::Digits { negative, m, e } => {
            let mut buf = [0u8; 40];
            let start = digits_of(m, &mut buf);
            // ASCII digits only
            let digits = std::str::from_utf8(&buf[start..]).unwrap_or("0");
            layout(negative, digits, e, d)
        }
    }
}

/// `x` (a double) rounded to `digits` significant digits: exactly
/// [`format_significant`]`(x, digits)`, computed without rational arithmetic unless `x` is
/// within about `1e-30` relative of a tie. `None` for a non-finite `x`.
///
/// ```
/// use resultant_toolkit::exact::format_significant_f64;
/// assert_eq!(format_significant_f64(0.125, 2).unwrap(), "0.12"); // a tie: to even
/// assert_eq!(format_significant_f64(9.9951, 3).unwrap(), "10.0");
/// assert_eq!(format_significant_f64(-1.5e-300, 2).unwrap(), "-1.5e-300");
/// ```
pub fn format_significant_f64(x: f64, digits: usize) -> Option<String> {
    let d = digits.max(1);
    if !x.is_finite() {
        return None;
    }
    match round_enclosure(Dd::exact(x), d) {
        Some(r) => Some(to_string(r, d)),
        None => Some(format_significant(&f64_exact(x)?, d)),
    }
}

/// The certified rounding of the `f64` interval `[lo, hi]` to `digits` significant digits:
/// exactly [`certified_significant`] on the exact values of `lo` and `hi` (`Some(s)` when both
/// ends round to `s`, so that every point between does), in a few dozen floating-point
/// operations per end when neither end is within about `1e-30` relative of a tie (else the
/// exact formatter decides). `None` also when an end is not finite.
///
/// ```
/// use resultant_toolkit::exact::certified_significant_f64;
/// assert_eq!(certified_significant_f64(0.3332, 0.3334, 3), Some("0.333".into()));
/// assert_eq!(certified_significant_f64(0.3334, 0.3336, 3), None);
/// ```
pub fn certified_significant_f64(lo: f64, hi: f64, digits: usize) -> Option<String> {
    let d = digits.max(1);
    if !(lo.is_finite() && hi.is_finite()) {
        return None;
    }
    // the whole interval at once (then both ends share the rounding), else end by end
    if lo <= hi {
        if let Some(a) = round_enclosure(Dd::between(Dd::exact(lo), Dd::exact(hi)), d) {
            return Some(to_string(a, d));
        }
    }
    match (
        round_enclosure(Dd::exact(lo), d),
        round_enclosure(Dd::exact(hi), d),
    ) {
        (Some(a), Some(b)) => (a == b).then(|| to_string(a, d)),
        _ => certified_significant(&f64_exact(lo)?, &f64_exact(hi)?, d),
    }
}

/// The certified rounding of a double-double enclosure to `digits` significant digits:
/// exactly [`certified_significant`]`(m - r, m + r, digits)` for its exact ends (`m = hi + lo`,
/// `r` its radius), so the string holds for every point of the enclosure. Each end is
/// enclosed in double-double (`m -+ r`, width about `1e-32` relative) and rounded by
/// [`round_enclosure`]; when either is undecided (within that width of a tie, more than 30
/// digits) the exact formatter decides on the exact ends. `None` when the ends round
/// differently or the enclosure claims nothing.
///
/// ```
/// use resultant_toolkit::exact::certified_significant_dd;
/// use resultant_toolkit::interval::Dd;
/// let third = Dd::exact(1.0).checked_div(Dd::exact(3.0)).unwrap();
/// assert_eq!(certified_significant_dd(&third, 25).unwrap(), "0.3333333333333333333333333");
/// ```
pub fn certified_significant_dd(x: &Dd, digits: usize) -> Option<String> {
    certified_significant_dd_parts(x, digits).map(|(s, _)| s)
}

/// [`certified_significant_dd`], with the rounding's digits when the double-double arithmetic
/// proved it (`None` in the second place when the exact formatter decided): the string is the
/// layout of those digits, so a caller can take the printed value from them without reading
/// the string back.
pub(crate) fn certified_significant_dd_parts(
    x: &Dd,
    digits: usize,
) -> Option<(String, Option<Rounded>)> {
    let d = digits.max(1);
    let r = x.radius()?;
    // the whole enclosure at once (then both ends share the rounding), else end by end
    if let Some(a) = round_enclosure(*x, d) {
        return Some((to_string(a, d), Some(a)));
    }
    let m = Dd::exact_sum(x.hi(), x.lo());
    let (a, b) = if r == 0.0 {
        (None, None)
    } else {
        let dr = Dd::exact(r);
        (round_enclosure(m - dr, d), round_enclosure(m + dr, d))
    };
    match (a, b) {
        (Some(a), Some(b)) => (a == b).then(|| (to_string(a, d), Some(a))),
        _ => {
            let (lo, hi): (Rational, Rational) = x.bounds_rational()?;
            certified_significant(&lo, &hi, d).map(|s| (s, None))
        }
    }
}

/// `2^n` as a double, for `-1022 <= n <= 1023` (exact).
#[inline(always)]
fn pow2(n: i64) -> f64 {
    debug_assert!((-1022..=1023).contains(&n));
    f64::from_bits(((1023 + n) as u64) << 52)
}

/// A double-double enclosure of the exact rational `q`, in integer arithmetic only (no gcd,
/// no rational operation): `|q| 2^e = N + f` with `N` an integer and `0 <= f < 1` (`N` the
/// numerator and `f = 0` when the denominator is `2^e`; else `N = floor(num 2^e / den)` with
/// `e` chosen so that `N` has about 107 bits), then `N = T 2^r + rest` with `T < 2^106`,
/// `0 <= rest < 2^r`. So `|q| - T 2^(r-e)` lies in `[0, (2^r + 1) 2^-e) ⊂ [0, 2^(r+1-e)]`,
/// and the ball of centre `T 2^(r-e)` (two doubles: `T` split at bit 53, each part scaled by
/// an exact power of two, normalised by an exact two-sum) and radius `2^(r+1-e)` (0 when
/// nothing was cut off) contains `q`. `None` when a scaling would leave the normal range
/// (magnitudes beyond about `2^(+-850)`: the caller uses the exact formatter).
fn enclose_rational(q: &Rational) -> Option<Dd> {
    use crate::exact::traits::SignificantBits;
    use malachite::base::num::arithmetic::traits::IsPowerOf2;
    use malachite::Natural;
    if *q == 0u32 {
        return Some(Dd::ZERO);
    }
    let negative = *q < 0u32;
    let (num, den) = (q.numerator_ref(), q.denominator_ref());
    let db = den.significant_bits() as i64;
    let owned: Natural;
    let (big, e, inexact): (&Natural, i64, bool) = if den.is_power_of_2() {
        (num, db - 1, false)
    } else {
        let nb = num.significant_bits() as i64;
        let e = 107 + db - nb;
        owned = if e >= 0 {
            (num << (e as u64)) / den
        } else {
            num / (den << ((-e) as u64))
        };
        (&owned, e, true)
    };
    let b = big.significant_bits() as i64;
    let r = (b - 106).max(0);
    if !(-900..=850).contains(&(r - e)) {
        return None;
    }
    let limbs_of = |n: &Natural| -> u128 {
        let l = n.as_limbs_asc();
        l.first().map_or(0, |&x| x as u128) | l.get(1).map_or(0, |&x| (x as u128) << 64)
    };
    let t: u128 = if r > 0 {
        limbs_of(&(big >> (r as u64)))
    } else {
        limbs_of(big)
    };
    let a = (t >> 53) as f64; // < 2^53: exact
    let c = (t & ((1u128 << 53) - 1)) as f64; // < 2^53: exact
    let (hi, lo) = crate::interval::dd_two_sum(a * pow2(53 + r - e), c * pow2(r - e));
    let rad = if r > 0 || inexact {
        pow2(r + 1 - e)
    } else {
        0.0
    };
    let x = Dd::with_radius(hi, lo, rad);
    Some(if negative { -x } else { x })
}

/// `q` rounded to `digits` significant digits: exactly [`format_significant`]`(q, digits)`,
/// computed from a double-double enclosure of `q` ([`enclose_rational`], radius about
/// `2^-105 |q|`) by [`round_enclosure`], which proves that every point of the enclosure has
/// this rounding; the exact formatter decides when it cannot (within about `1e-30` relative
/// of a tie, more than 30 digits, huge or tiny magnitudes).
///
/// ```
/// use resultant_toolkit::exact::{format_significant, format_significant_fast, ratio};
/// for (n, d, k) in [(1, 3, 5), (-2, 3, 3), (1234567, 1, 3), (5, 2, 1), (1, 8, 2)] {
///     assert_eq!(format_significant_fast(&ratio(n, d), k), format_significant(&ratio(n, d), k));
/// }
/// assert_eq!(format_significant_fast(&ratio(1, 8), 2), "0.12"); // a tie: to even
/// ```
pub fn format_significant_fast(q: &Rational, digits: usize) -> String {
    let d = digits.max(1);
    if d <= MAX_FAST_DIGITS {
        if let Some(r) = enclose_rational(q).and_then(|x| round_enclosure(x, d)) {
            return to_string(r, d);
        }
    }
    format_significant(q, d)
}

/// The certified rounding of the rational interval between `lo` and `hi` to `digits`
/// significant digits: exactly [`certified_significant`]`(lo, hi, digits)` (`Some(s)` when
/// both ends round to `s`, so that every point between does). First the hull of the two
/// double-double enclosures of the ends (the segment between their centres widened by the
/// larger radius) is rounded at once; else each end is rounded by [`format_significant_fast`]
/// (its proof or the exact formatter) and the strings compared.
///
/// ```
/// use resultant_toolkit::exact::{certified_significant, certified_significant_fast, ratio};
/// let (a, b) = (ratio(3332, 10000), ratio(3334, 10000));
/// assert_eq!(certified_significant_fast(&a, &b, 3), Some("0.333".into()));
/// assert_eq!(certified_significant_fast(&a, &b, 4), certified_significant(&a, &b, 4));
/// ```
pub fn certified_significant_fast(lo: &Rational, hi: &Rational, digits: usize) -> Option<String> {
    let d = digits.max(1);
    if d > MAX_FAST_DIGITS {
        return certified_significant(lo, hi, d);
    }
    let (a, b) = (enclose_rational(lo), enclose_rational(hi));
    // the hull holds both ends in either order, so its rounding is theirs
    if let (Some(a), Some(b)) = (a, b) {
        let c = Dd::between(a, b);
        if let (Some(rc), Some(ra), Some(rb)) = (c.radius(), a.radius(), b.radius()) {
            // rounded up: fl(s) >= s (1 - u), times (1 + 4 eps) > s, plus the smallest
            // double against underflow
            let rad = (rc + ra.max(rb)) * (1.0 + 4.0 * f64::EPSILON) + f64::from_bits(1);
            if let Some(r) = round_enclosure(Dd::with_radius(c.hi(), c.lo(), rad), d) {
                return Some(to_string(r, d));
            }
        }
    }
    let end = |x: Option<Dd>, q: &Rational| -> String {
        match x.and_then(|x| round_enclosure(x, d)) {
            Some(r) => to_string(r, d),
            None => format_significant(q, d),
        }
    };
    let (s, t) = (end(a, lo), end(b, hi));
    (s == t).then_some(s)
}

/// A certified decimal string of the enclosure `v`: its common rounding to `digits`
/// significant digits ([`certified_significant_fast`]); when `v` contains 0 and does not
/// decide them, `0` with its bound (`"0 (|x| <= 1.2e-40)"`); else the most digits the
/// enclosure certifies, down to 1, and failing that the interval itself (`"[lo, hi]"` at 3
/// digits). Every string holds for every point of `v`.
///
/// ```
/// use resultant_toolkit::exact::{decimal_of_enclosure, Rational, RationalInterval};
/// let third = RationalInterval::point(Rational::from(1u32) / Rational::from(3u32));
/// assert_eq!(decimal_of_enclosure(&third, 4), "0.3333");
/// let tiny = RationalInterval::new(Rational::from(-1) / Rational::from(1000u32), Rational::from(1u32) / Rational::from(1000u32));
/// assert_eq!(decimal_of_enclosure(&tiny, 6), "0 (|x| <= 0.0010)");
/// ```
pub fn decimal_of_enclosure(v: &RationalInterval, digits: usize) -> String {
    // the fast formatters return exactly the exact ones' strings (double-double enclosures
    // of the ends, with the exact formatter deciding near a tie)
    if v.lo == v.hi {
        return format_significant_fast(&v.lo, digits);
    }
    if let Some(s) = certified_significant_fast(&v.lo, &v.hi, digits) {
        return s;
    }
    if v.contains_zero() {
        let m = if -v.lo.clone() > v.hi {
            -v.lo.clone()
        } else {
            v.hi.clone()
        };
        return format!("0 (|x| <= {})", format_significant_fast(&m, 2));
    }
    // not certified to `digits` digits: as many as are
    for d in (1..digits).rev() {
        if let Some(s) = certified_significant_fast(&v.lo, &v.hi, d) {
            return s;
        }
    }
    format!(
        "[{}, {}]",
        format_significant_fast(&v.lo, 3),
        format_significant_fast(&v.hi, 3)
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::ratio;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn exact_f64(x: f64, d: usize) -> String {
        format_significant(&f64_exact(x).unwrap(), d)
    }

    /// Doubles of every kind: random magnitudes `1e-300 .. 1e300`, near powers of ten, decimal
    /// ties (`k / 2^j` with few bits), 9.995-like carries, integers.
    fn hostile_f64(rng: &mut ChaCha8Rng) -> f64 {
        let s = if rng.random_bool(0.5) { -1.0 } else { 1.0 };
        s * match rng.random_range(0..7) {
            0 => rng.random_range(0.0..1.0) * 10f64.powi(rng.random_range(-300..300)),
            1 => 10f64.powi(rng.random_range(-40..40)),
            2 => {
                let p = 10f64.powi(rng.random_range(-20..20));
                let x: f64 = p * (1.0 - 10f64.powi(-rng.random_range(1..17)));
                x
            }
            3 => rng.random_range(1i64..100_000) as f64 / 2f64.powi(rng.random_range(0..20)),
            4 => 9.995 * 10f64.powi(rng.random_range(-8..8)),
            5 => rng.random_range(-1e6..1e6f64).round(),
            _ => rng.random_range(0.5..2.0),
        }
    }

    /// [`digits_of`] writes `m.to_string()`: every length from 1 to 39 digits, powers of ten
    /// and their neighbours, random values below and above `10^19`, `u128::MAX`.
    #[test]
    fn push_integer_is_display() {
        let mut values = vec![
            0u64,
            1,
            9,
            10,
            99,
            100,
            101,
            999,
            1000,
            u64::MAX,
            u64::MAX - 1,
        ];
        values.extend((0..64).map(|k| 1u64 << k));
        values.extend((1..20).map(|k| 10u64.pow(k) - 1));
        values.extend((1..20).map(|k| 10u64.pow(k)));
        for n in values {
            for negative in [false, true] {
                let mut out = String::from("x");
                push_integer(&mut out, negative, n);
                let want = if negative {
                    format!("x-{n}")
                } else {
                    format!("x{n}")
                };
                assert_eq!(out, want);
            }
        }
    }

    #[test]
    fn digits_of_is_to_string() {
        let mut rng = ChaCha8Rng::seed_from_u64(45);
        let mut ms: Vec<u128> = vec![0, 1, 9, 10, 11, 99, 100, 101, u64::MAX as u128];
        let mut p: u128 = 1;
        for _ in 0..39 {
            ms.extend([
                p - 1,
                p,
                p + 1,
                2 * p,
                p.saturating_mul(9).saturating_add(p - 1),
            ]);
            p = p.saturating_mul(10);
        }
        for _ in 0..20000 {
            let bits = rng.random_range(1..=128u32);
            let m: u128 = rng.random::<u128>() >> (128 - bits);
            ms.push(m);
        }
        ms.push(u128::MAX);
        for m in ms {
            let mut buf = [0u8; 40];
            let start = digits_of(m, &mut buf);
            assert_eq!(
                std::str::from_utf8(&buf[start..]).unwrap(),
                m.to_string(),
                "{m}"
            );
        }
    }

    #[test]
    fn f64_rounding_is_the_exact_formatters() {
        let mut rng = ChaCha8Rng::seed_from_u64(71);
        for _ in 0..20_000 {
            let x = hostile_f64(&mut rng);
            let d = rng.random_range(1..=32);
            assert_eq!(
                format_significant_f64(x, d).unwrap(),
                exact_f64(x, d),
                "{x:e} at {d}"
            );
        }
        for (x, d, s) in [
            (0.125, 2, "0.12"),
            (0.375, 2, "0.38"),
            (2.5, 1, "2"),
            (-2.5, 1, "-2"),
            (9.995, 3, "9.99"), // 9.995 is below the tie as a double
            (9.9951, 3, "10.0"),
            (999.5, 3, "1.00e3"),
            (0.0, 5, "0"),
            (-0.0, 5, "0"),
            (1e-5, 2, "0.000010"),
            (1e-6, 2, "1.0e-6"),
            (1.0, 3, "1.00"),
            (f64::MAX, 4, "1.798e308"),
            (f64::from_bits(1), 3, "4.94e-324"),
        ] {
            assert_eq!(format_significant_f64(x, d).unwrap(), s);
            assert_eq!(exact_f64(x, d), s);
        }
        assert!(format_significant_f64(f64::NAN, 3).is_none());
    }

    #[test]
    fn certified_f64_intervals_agree_with_the_exact_formatter() {
        let mut rng = ChaCha8Rng::seed_from_u64(72);
        let mut some = 0;
        for i in 0..20_000 {
            let x = hostile_f64(&mut rng);
            let w = x.abs() * 10f64.powi(-rng.random_range(1..20)) * rng.random_range(0.0..1.0);
            let (lo, hi) = if i % 5 == 0 { (x, x) } else { (x - w, x + w) };
            let d = rng.random_range(1..=28);
            let want = certified_significant(&f64_exact(lo).unwrap(), &f64_exact(hi).unwrap(), d);
            let got = certified_significant_f64(lo, hi, d);
            assert_eq!(got, want, "[{lo:e}, {hi:e}] at {d}");
            some += usize::from(got.is_some());
        }
        assert!(some > 5_000 && some < 20_000, "{some}");
        // intervals across zero, and ties at an end
        assert_eq!(certified_significant_f64(-1e-3, 1e-3, 2), None);
        assert_eq!(certified_significant_f64(0.0, 0.0, 2), Some("0".into()));
        assert_eq!(certified_significant_f64(0.125, 0.12501, 2), None);
        assert_eq!(
            certified_significant_f64(0.1249, 0.125, 2),
            Some("0.12".into())
        );
    }

    #[test]
    fn dd_enclosures_agree_with_the_exact_formatter() {
        let mut rng = ChaCha8Rng::seed_from_u64(73);
        let mut some = 0;
        for i in 0..20_000 {
            let x = hostile_f64(&mut rng);
            // a trailing part: random, none, or one that makes the sum a decimal tie
            let lo = match i % 4 {
                0 => 0.0,
                1 => x * 1e-17 * rng.random_range(-1.0..1.0),
                2 => x * f64::EPSILON * 0.5,
                _ => x * 1e-25 * rng.random_range(-1.0..1.0),
            };
            // two_sum through an exact dd addition: hi + lo = x + lo exactly
            let sum = Dd::exact(x) + Dd::exact(lo);
            let (hi, lo) = (sum.hi(), sum.lo());
            let r = match i % 3 {
                0 => 0.0,
                1 => x.abs() * 10f64.powi(-rng.random_range(5..33)),
                _ => x.abs() * 1e-32,
            };
            let dd = Dd::with_radius(hi, lo, r);
            let d = rng.random_range(1..=32);
            let (a, b) = dd.bounds_rational().unwrap();
            let want = certified_significant(&a, &b, d);
            let got = certified_significant_dd(&dd, d);
            assert_eq!(got, want, "{dd:?} at {d}");
            some += usize::from(got.is_some());
        }
        assert!(some > 5_000, "{some}");
        // 1/3 and 2/3 to 28 digits, a dd that is exactly a tie at 20 digits
        let third = Dd::exact(1.0).checked_div(Dd::exact(3.0)).unwrap();
        let (a, b) = third.bounds_rational().unwrap();
        assert_eq!(
            certified_significant_dd(&third, 28),
            certified_significant(&a, &b, 28)
        );
        assert!(certified_significant_dd(&third, 28).is_some());
        let tie = Dd::exact_sum(1.0, 2f64.powi(-60)); // 1 + 2^-60: many digits, exactly
        let exact = ratio(1, 1) + crate::exact::f64_exact(2f64.powi(-60)).unwrap();
        for d in 1..=32 {
            assert_eq!(
                certified_significant_dd(&tie, d).unwrap(),
                format_significant(&exact, d)
            );
        }
    }

    /// Rationals of every kind: dyadic (short and long mantissas), non-dyadic with small and
    /// huge denominators, decimal ties, near powers of ten, tiny and huge magnitudes.
    fn hostile_rational(rng: &mut ChaCha8Rng) -> Rational {
        use crate::exact::Integer;
        use malachite::base::num::arithmetic::traits::Pow;
        let big = |rng: &mut ChaCha8Rng, limbs: usize| -> Integer {
            let mut n = Integer::from(0u32);
            for _ in 0..limbs {
                n = (n << 64u64) + Integer::from(rng.random::<u64>());
            }
            n + Integer::from(1u32)
        };
        let s = if rng.random_bool(0.5) { -1 } else { 1 };
        let q = match rng.random_range(0..7) {
            0 => {
                let l = rng.random_range(1..4);
                Rational::from(big(rng, l)) >> rng.random_range(0u64..300)
            }
            1 => ratio(
                rng.random_range(1..1_000_000),
                rng.random_range(1..1_000_000),
            ),
            2 => {
                let (a, b) = (rng.random_range(1..4), rng.random_range(1..4));
                Rational::from_integers(big(rng, a), big(rng, b))
            }
            3 => {
                ratio(rng.random_range(1..100_000), 1)
                    / Rational::from(10u32).pow(rng.random_range(0u64..12))
                    / Rational::from(2u32)
            }
            4 => {
                let p = Rational::from(10u32).pow(rng.random_range(0u64..20));
                p.clone() - p / Rational::from(10u32).pow(rng.random_range(15u64..40))
            }
            5 => Rational::from(big(rng, 1)) >> rng.random_range(800u64..1200),
            _ => Rational::from(big(rng, 1)) << rng.random_range(0u64..1100),
        };
        if s < 0 {
            -q
        } else {
            q
        }
    }

    #[test]
    fn rational_fast_paths_are_the_exact_formatters() {
        use malachite::base::num::arithmetic::traits::Pow;
        let mut rng = ChaCha8Rng::seed_from_u64(74);
        let mut some = 0;
        for i in 0..20_000 {
            let q = hostile_rational(&mut rng);
            let d = rng.random_range(1..=34);
            assert_eq!(
                format_significant_fast(&q, d),
                format_significant(&q, d),
                "{q} at {d}"
            );
            // an interval around q: a point, relative widths 1e-40 .. 1e-3, or ending at a tie
            let w = match i % 4 {
                0 => Rational::from(0u32),
                1 => {
                    q.clone() * ratio(1, 10) / Rational::from(10u32).pow(rng.random_range(0u64..40))
                }
                2 => ratio(1, 1) >> rng.random_range(0u64..200),
                _ => q.clone() / Rational::from(10u32).pow(rng.random_range(5u64..25)),
            };
            let w = if w < 0u32 { -w } else { w };
            let (lo, hi) = (&q - &w, &q + &w);
            let got = certified_significant_fast(&lo, &hi, d);
            assert_eq!(
                got,
                certified_significant(&lo, &hi, d),
                "[{lo}, {hi}] at {d}"
            );
            some += usize::from(got.is_some());
        }
        assert!(some > 3_000, "{some}");
        // ties and carries exactly
        for (n, den, d, s) in [
            (1, 8, 2, "0.12"),
            (3, 8, 2, "0.38"),
            (5, 2, 1, "2"),
            (-5, 2, 1, "-2"),
            (9995, 1000, 3, "10.0"),
            (19_999_999, 2_000_000, 3, "10.0"),
            (1, 100_000, 2, "0.000010"),
            (0, 1, 4, "0"),
        ] {
            assert_eq!(format_significant_fast(&ratio(n, den), d), s);
        }
        assert_eq!(
            certified_significant_fast(&ratio(1, 8), &ratio(12501, 100000), 2),
            None
        );
        assert_eq!(
            certified_significant_fast(&ratio(1249, 10000), &ratio(1, 8), 2),
            Some("0.12".into())
        );
    }
}
