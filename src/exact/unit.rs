//! Exact unit-vector checks and the `normalize` option.

use super::convert::{f64_exact, rational_to_f64_nearest};
use malachite::base::num::arithmetic::traits::IsPowerOf2;
use malachite::base::num::logic::traits::SignificantBits;
use malachite::rational::rational::arithmetic::traits::SimplestRationalInInterval;
use malachite::{Natural, Rational};

/// Relative tolerance on `|v|^2 - 1` for vectors given as decimals or floats.
pub const FLOAT_UNIT_TOLERANCE: f64 = 1e-12;

/// `|v|^2`, exactly.
///
/// When every component is dyadic (`n_i / 2^e_i`, the exact values of doubles), the sum is
/// formed over the common denominator `2^(2E)`, `E = max e_i`, as
/// `sum n_i^2 2^(2(E - e_i)) / 2^(2E)` with one reduction at the end, instead of three
/// rational additions with a gcd each.
pub fn norm_squared(v: &[Rational; 3]) -> Rational {
    if v.iter().all(|c| c.denominator_ref().is_power_of_2()) {
        let e = v
            .each_ref()
            .map(|c| c.denominator_ref().significant_bits() - 1);
        let top = e.iter().copied().max().expect("3 components");
        let mut num = Natural::from(0u32);
        for (c, ei) in v.iter().zip(e) {
            let n = c.numerator_ref();
            num += (n * n) << (2 * (top - ei));
        }
        // a right shift divides by 2^(2E), cancelling common factors of 2 without a gcd
        return Rational::from(num) >> (2 * top);
    }
    v.iter().map(|c| c * c).sum()
}

/// How close a vector is to the unit sphere, decided exactly.
#[derive(Debug, Clone, PartialEq)]
pub enum UnitCheck {
    /// `|v|^2 = 1` exactly.
    Exact,
    /// `|v|^2 != 1`, but `| |v|^2 - 1 | <= FLOAT_UNIT_TOLERANCE` (decided exactly).
    WithinTolerance {
        /// The exact `|v|^2`.
        norm_squared: Rational,
    },
    /// `| |v|^2 - 1 | > FLOAT_UNIT_TOLERANCE`.
    NotUnit {
        /// The exact `|v|^2`.
        norm_squared: Rational,
    },
}

impl UnitCheck {
    /// Classifies `v` exactly: `Exact` iff `|v|^2 = 1`; `WithinTolerance` iff the deviation is at
    /// most the exact rational value of [`FLOAT_UNIT_TOLERANCE`].
    ///
    /// ```
    /// use resultant_toolkit::exact::{parse_number, UnitCheck};
    /// let v = ["2/7", "3/7", "6/7"].map(|s| parse_number(s).unwrap());
    /// assert_eq!(UnitCheck::of(&v), UnitCheck::Exact);
    /// ```
    pub fn of(v: &[Rational; 3]) -> UnitCheck {
        let n2 = norm_squared(v);
        if n2 == 1u32 {
            return UnitCheck::Exact;
        }
        let tol = f64_exact(FLOAT_UNIT_TOLERANCE).expect("finite");
        let dev = &n2 - Rational::from(1u32);
        let abs_dev = if dev < 0u32 { -dev } else { dev };
        if abs_dev <= tol {
            UnitCheck::WithinTolerance { norm_squared: n2 }
        } else {
            UnitCheck::NotUnit { norm_squared: n2 }
        }
    }
}

/// The double `x != 0` as `m 2^e` with `m` odd; `None` for zero and non-finite values.
pub(crate) fn odd_decomposition(x: f64) -> Option<(u64, i64)> {
    if x == 0.0 || !x.is_finite() {
        return None;
    }
    let bits = x.to_bits();
    let biased = ((bits >> 52) & 0x7ff) as i64;
    let fraction = bits & ((1u64 << 52) - 1);
    let (m, e) = if biased == 0 {
        (fraction, -1074)
    } else {
        (fraction | (1u64 << 52), biased - 1075)
    };
    let tz = m.trailing_zeros();
    Some((m >> tz, e + i64::from(tz)))
}

/// Limbs of the fixed-width accumulator of [`UnitCheck::of_f64`] (384 bits).
const ACC_LIMBS: usize = 6;
type Acc = [u64; ACC_LIMBS];

/// `acc += q 2^shift` (the caller keeps the sum below `2^384`).
fn acc_add_shifted(acc: &mut Acc, q: u128, shift: u32) {
    let (limb, bit) = ((shift / 64) as usize, shift % 64);
    // q 2^bit spans at most three limbs
    let lo = (q << bit) as u64;
    let mid = ((q << bit) >> 64) as u64;
    let hi = if bit == 0 {
        0
    } else {
        (q >> (128 - bit)) as u64
    };
    let mut carry = 0u64;
    for (k, part) in [lo, mid, hi].into_iter().enumerate() {
        if limb + k >= ACC_LIMBS {
            debug_assert_eq!(part | carry, 0);
            return;
        }
        let (s1, c1) = acc[limb + k].overflowing_add(part);
        let (s2, c2) = s1.overflowing_add(carry);
        acc[limb + k] = s2;
        carry = u64::from(c1) + u64::from(c2);
    }
    let mut k = limb + 3;
    while carry != 0 && k < ACC_LIMBS {
        let (s, c) = acc[k].overflowing_add(carry);
        acc[k] = s;
        carry = u64::from(c);
        k += 1;
    }
}

/// The numerical order of two accumulators (most significant limb last).
fn acc_cmp(a: &Acc, b: &Acc) -> std::cmp::Ordering {
    a.iter().rev().cmp(b.iter().rev())
}

/// `|a - b|` and the ordering of `a` against `b`.
fn acc_abs_diff(a: &Acc, b: &Acc) -> (Acc, std::cmp::Ordering) {
    let ord = acc_cmp(a, b);
    let (x, y) = if ord == std::cmp::Ordering::Less {
        (b, a)
    } else {
        (a, b)
    };
    let mut out = [0u64; ACC_LIMBS];
    let mut borrow = false;
    for k in 0..ACC_LIMBS {
        let (d1, b1) = x[k].overflowing_sub(y[k]);
        let (d2, b2) = d1.overflowing_sub(u64::from(borrow));
        out[k] = d2;
        borrow = b1 || b2;
    }
    (out, ord)
}

fn acc_of(q: u128, shift: u32) -> Acc {
    let mut acc = [0u64; ACC_LIMBS];
    acc_add_shifted(&mut acc, q, shift);
    acc
}

impl UnitCheck {
    /// [`UnitCheck::of`] for a vector of doubles (the exact binary values of `v`), by exact
    /// integer arithmetic in a fixed 384-bit accumulator instead of rationals: the same answer,
    /// or `None` when the fixed width does not suffice (components whose magnitudes differ by
    /// more than about `2^138`, or whose square is beyond `2^-270 .. 2^270` of 1) or for the
    /// rare cases left to [`UnitCheck::of`] (a zero vector, `|v|^2 >= 2`, a deviation below
    /// `2^-92` that the accumulator cannot scale).
    ///
    /// Each nonzero `v_i = m_i 2^e_i` (`m_i` odd, at most 53 bits), so
    /// `|v|^2 = N 2^E` with `E = min 2 e_i` and `N = sum m_i^2 2^(2 e_i - E)`, an integer formed
    /// exactly; then `|v|^2 = 1` iff `N = 2^-E`, and `| |v|^2 - 1 | <= t 2^f` (the exact value
    /// of [`FLOAT_UNIT_TOLERANCE`], `t` odd) iff `|N - 2^-E| <= t 2^(f - E)`, compared exactly.
    /// `norm_squared` is `N 2^E` as a rational, built once from the limbs.
    ///
    /// ```
    /// use resultant_toolkit::exact::{f64_exact, UnitCheck};
    /// let v = [0.6, 0.8, 0.0];
    /// let exact = UnitCheck::of(&v.map(|x| f64_exact(x).unwrap()));
    /// assert_eq!(UnitCheck::of_f64(&v), Some(exact));
    /// assert_eq!(UnitCheck::of_f64(&[0.0, -1.0, 0.0]), Some(UnitCheck::Exact));
    /// ```
    pub fn of_f64(v: &[f64; 3]) -> Option<UnitCheck> {
        let (class, acc, k) = classify_f64(v)?;
        if class == UnitClass::Exact {
            return Some(UnitCheck::Exact);
        }
        let num = Natural::from_limbs_asc(&acc);
        let norm_squared = Rational::from(num) >> k;
        Some(if class == UnitClass::WithinTolerance {
            UnitCheck::WithinTolerance { norm_squared }
        } else {
            UnitCheck::NotUnit { norm_squared }
        })
    }

    /// The class of [`UnitCheck::of_f64`] alone (no rational `norm_squared` is built): the same
    /// exact integer arithmetic, the same `None` cases.
    pub(crate) fn class_of_f64(v: &[f64; 3]) -> Option<UnitClass> {
        classify_f64(v).map(|(class, _, _)| class)
    }
}

/// The class of a [`UnitCheck`], without its `norm_squared`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum UnitClass {
    /// [`UnitCheck::Exact`].
    Exact,
    /// [`UnitCheck::WithinTolerance`].
    WithinTolerance,
    /// [`UnitCheck::NotUnit`].
    NotUnit,
}

/// The exact classification of [`UnitCheck::of_f64`]: the class, the accumulator `N` and the
/// shift `k = -E` with `|v|^2 = N 2^-k`.
fn classify_f64(v: &[f64; 3]) -> Option<(UnitClass, Acc, u64)> {
    let mut parts = [(0u64, 0i64); 3];
    let mut n = 0;
    for &x in v {
        if !x.is_finite() {
            return None;
        }
        if let Some(p) = odd_decomposition(x) {
            parts[n] = p;
            n += 1;
        }
    }
    let parts = &parts[..n];
    let e_min = parts.iter().map(|&(_, e)| 2 * e).min()?;
    let e_max = parts.iter().map(|&(_, e)| 2 * e).max()?;
    // the squares have at most 106 bits; two bits of headroom for the sum of three
    if e_max - e_min > (64 * ACC_LIMBS as i64) - 108 {
        return None;
    }
    let mut acc = [0u64; ACC_LIMBS];
    for &(m, e) in parts {
        let q = u128::from(m) * u128::from(m);
        acc_add_shifted(&mut acc, q, (2 * e - e_min) as u32);
    }
    // |v|^2 = acc 2^e_min; 1 = 2^k 2^e_min
    let k = -e_min;
    if !(0..=(64 * ACC_LIMBS as i64) - 2).contains(&k) {
        return None;
    }
    let one = acc_of(1, k as u32);
    let (dev, ord) = acc_abs_diff(&acc, &one);
    if ord == std::cmp::Ordering::Equal {
        return Some((UnitClass::Exact, acc, k as u64));
    }
    if ord == std::cmp::Ordering::Greater
        && acc_cmp(&acc, &acc_of(1, k as u32 + 1)) != std::cmp::Ordering::Less
    {
        return None; // |v|^2 >= 2: an error path, left to the rationals
    }
    let (t, f) = odd_decomposition(FLOAT_UNIT_TOLERANCE).expect("a positive double");
    let g = f + k; // the tolerance is t 2^g in units of 2^e_min
    if g < 0 || g + 53 > (64 * ACC_LIMBS as i64) - 2 {
        return None;
    }
    let tol = acc_of(u128::from(t), g as u32);
    let within = acc_cmp(&dev, &tol) != std::cmp::Ordering::Greater;
    let class = if within {
        UnitClass::WithinTolerance
    } else {
        UnitClass::NotUnit
    };
    Some((class, acc, k as u64))
}

/// A rational unit vector close to a given direction.
#[derive(Debug, Clone, PartialEq)]
pub struct Normalized {
    /// The exact unit vector (`|v|^2 = 1` exactly).
    pub vector: [Rational; 3],
    /// `max_i |vector_i - v_i/|v||`, evaluated in `f64` (an estimate, accurate to ~1e-16).
    pub deviation: f64,
}

/// Replaces a nonzero vector `v` by a nearby *exact* rational unit vector, through the
/// stereographic parametrisation.
///
/// With the pole `-s e_k` opposite the largest component `v_k` (sign `s`), the projection
/// `(p, q) = (v_i, v_j) / (|v| + |v_k|)` is rounded to the simplest rationals within `2^-52 |p|`
/// (resp. `|q|`), and mapped back by
/// `u_i = 2p/(1+p^2+q^2)`, `u_j = 2q/(1+p^2+q^2)`, `u_k = s (1-p^2-q^2)/(1+p^2+q^2)`,
/// which satisfies `|u|^2 = 1` identically. Returns `None` for the zero vector.
///
/// ```
/// use resultant_toolkit::exact::{normalize_unit_vector, norm_squared, parse_number};
/// let v = ["0.6", "0.8", "1e-13"].map(|s| parse_number(s).unwrap());
/// let n = normalize_unit_vector(&v).unwrap();
/// assert_eq!(norm_squared(&n.vector), 1u32);
/// assert!(n.deviation < 1e-12);
/// ```
pub fn normalize_unit_vector(v: &[Rational; 3]) -> Option<Normalized> {
    let f: [f64; 3] = [0, 1, 2].map(|i| rational_to_f64_nearest(&v[i]));
    let norm = (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt();
    if norm == 0.0 || !norm.is_finite() {
        return None;
    }
    let k = (0..3)
        .max_by(|&a, &b| f[a].abs().total_cmp(&f[b].abs()))
        .expect("3 axes");
    let (i, j) = ((k + 1) % 3, (k + 2) % 3);
    let sign_k = if f[k] < 0.0 { -1i32 } else { 1 };
    let denom = norm + f[k].abs();
    let simplest = |x: f64| -> Rational {
        let width = (x.abs() * f64::EPSILON).max(f64::MIN_POSITIVE);
        let lo = f64_exact(x - width).expect("finite");
        let hi = f64_exact(x + width).expect("finite");
        Rational::simplest_rational_in_closed_interval(&lo, &hi)
    };
    let p = simplest(f[i] / denom);
    let q = simplest(f[j] / denom);
    let s2 = &p * &p + &q * &q;
    let one = Rational::from(1u32);
    let d = &one + &s2;
    let two = Rational::from(2u32);
    let mut u: [Rational; 3] = [
        Rational::from(0u32),
        Rational::from(0u32),
        Rational::from(0u32),
    ];
    u[i] = &two * &p / &d;
    u[j] = &two * &q / &d;
    let uk = (&one - &s2) / &d;
    u[k] = if sign_k < 0 { -uk } else { uk };
    let deviation = (0..3)
        .map(|m| (rational_to_f64_nearest(&u[m]) - f[m] / norm).abs())
        .fold(0.0, f64::max);
    Some(Normalized {
        vector: u,
        deviation,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dyadic_norm_squared_matches_the_rational_sum() {
        let mut x = 0.3141f64;
        for k in 0..500 {
            x = (x * 7.13 + 0.271).fract();
            let v = [x, -x * 0.5 + 0.1, (k as f64) * 1e-3 - 0.25]
                .map(|c| f64_exact(c * 2f64.powi((k % 40) - 20)).unwrap());
            let direct: Rational = v.iter().map(|c| c * c).sum();
            assert_eq!(norm_squared(&v), direct);
        }
        let mixed = [
            Rational::from_signeds(1, 3),
            Rational::from(2u32),
            Rational::from_signeds(-5, 8),
        ];
        let direct: Rational = mixed.iter().map(|c| c * c).sum();
        assert_eq!(norm_squared(&mixed), direct);
    }
    /// The twin check: on doubles, [`UnitCheck::of_f64`] answers as [`UnitCheck::of`] on their
    /// exact rationals whenever it answers. Covers: near-unit vectors inside and outside the
    /// tolerance, the tolerance's edge walked ulp by ulp, exact `+-e_i`, zero components, tiny
    /// and subnormal components (the fixed width declines), `|v|^2 >= 2` and the zero vector.
    #[test]
    fn float_unit_check_is_the_rational_check() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(29);
        let twin = |v: [f64; 3]| -> bool {
            let exact = UnitCheck::of(&v.map(|x| f64_exact(x).unwrap()));
            match UnitCheck::of_f64(&v) {
                Some(fast) => {
                    assert_eq!(fast, exact, "{v:?}");
                    true
                }
                None => false,
            }
        };
        let (mut answered, mut within, mut outside) = (0, 0, 0);
        for _ in 0..4000 {
            let v: [f64; 3] = [0, 1, 2].map(|_| rng.random_range(-1.0..1.0));
            let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            // deviations from ~1e-16 to ~1e-9 around the 1e-12 tolerance
            let scale = 1.0 + rng.random_range(-1.0..1.0) * 10f64.powi(rng.random_range(-16..-9));
            let u = v.map(|x| x / n * scale);
            answered += usize::from(twin(u));
            match UnitCheck::of_f64(&u) {
                Some(UnitCheck::WithinTolerance { .. }) => within += 1,
                Some(UnitCheck::NotUnit { .. }) => outside += 1,
                _ => {}
            }
        }
        assert_eq!(
            answered, 4000,
            "the fixed width covers every ordinary vector"
        );
        assert!(
            within > 500 && outside > 500,
            "{within} within, {outside} outside"
        );
        // the edge of the tolerance, ulp by ulp: |v|^2 - 1 crosses +-1e-12 exactly
        for target in [1.0 + 1e-12, 1.0 - 1e-12] {
            let (x, y) = (0.48f64, -0.36f64);
            let mut z = (target - x * x - y * y).sqrt();
            for _ in 0..8 {
                z = z.next_down();
            }
            let mut seen = std::collections::BTreeSet::new();
            for _ in 0..16 {
                assert!(twin([x, y, z]));
                seen.insert(matches!(
                    UnitCheck::of_f64(&[x, y, z]),
                    Some(UnitCheck::NotUnit { .. })
                ));
                z = z.next_up();
            }
            assert_eq!(seen.len(), 2, "the walk crosses the edge of the tolerance");
        }
        for v in [
            [1.0, 0.0, 0.0],
            [0.0, -1.0, 0.0],
            [0.0, 0.0, 1.0],
            [0.6, 0.8, 0.0],
            [0.6, 0.8, 1e-7],
            [0.6, 0.8, 1e-30],
            [1e-200, 1.0, 0.0],
            [5e-324, 1.0, 0.0],
            [1.0, 1.0, 0.0],
            [3.0, 4.0, 12.0],
            [0.5, 0.5, 0.5],
            [0.0, 0.0, 0.0],
            [1e300, 0.0, 0.0],
        ] {
            twin(v);
        }
        assert!(twin([0.0, 0.0, -1.0]) && twin([0.6, 0.8, 1e-7]) && twin([0.6, 0.8, 0.0]));
        assert!(UnitCheck::of_f64(&[f64::NAN, 0.0, 0.0]).is_none());
        assert!(UnitCheck::of_f64(&[f64::INFINITY, 0.0, 0.0]).is_none());
    }

    use crate::exact::parse_number;

    fn vec3(s: [&str; 3]) -> [Rational; 3] {
        s.map(|x| parse_number(x).unwrap())
    }

    #[test]
    fn classification() {
        assert_eq!(
            UnitCheck::of(&vec3(["1/9", "4/9", "8/9"])),
            UnitCheck::Exact
        );
        assert!(matches!(
            UnitCheck::of(&vec3(["0.6", "0.8", "1e-7"])),
            UnitCheck::WithinTolerance { .. }
        ));
        assert!(matches!(
            UnitCheck::of(&vec3(["1", "1", "0"])),
            UnitCheck::NotUnit { .. }
        ));
    }

    #[test]
    fn normalize_is_exact_and_close_in_every_octant() {
        for v in [
            ["1", "2", "3"],
            ["-1", "2", "-3"],
            ["0", "0", "-5"],
            ["0.577", "-0.577", "0.5773"],
            ["1e-20", "1", "0"],
        ] {
            let v = vec3(v);
            let n = normalize_unit_vector(&v).unwrap();
            assert_eq!(norm_squared(&n.vector), 1u32);
            assert!(n.deviation < 1e-14, "deviation {}", n.deviation);
        }
        assert!(normalize_unit_vector(&vec3(["0", "0", "0"])).is_none());
    }
}
