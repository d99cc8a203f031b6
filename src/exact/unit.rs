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
