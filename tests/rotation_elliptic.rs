//! Complete elliptic integrals: tabulated values (mpmath, 40 digits), Legendre's relation, the
//! AGM twin, the k -> 1 and k -> 0 regimes.

use proptest::prelude::*;
use resultant_toolkit::rotation::elliptic::{
    carlson_rd, carlson_rf, complete_e, complete_k, complete_ke_agm, complete_ke_kc, complete_ke_m,
    e_over_k, w_over_k2, w_over_k2_series,
};
use std::f64::consts::{FRAC_PI_2, PI};

/// (m = k^2, K, E, (K - E)/(K m)) from mpmath.ellipk/ellipe at 50 digits (mpmath takes m), at
/// the exact binary value of each `m` (0.999999 is not a double: its value matters there).
const TABLE: [(f64, f64, f64, f64); 10] = [
    (0.0, 1.5707963267948966192, 1.5707963267948966192, 0.5),
    (
        1e-12,
        1.5707963267952893183,
        1.5707963267945039201,
        0.5000000000000625,
    ),
    (
        0.01,
        1.5747455615173559527,
        1.5668619420216682912,
        0.50062814516469254164,
    ),
    (
        0.1,
        1.6124413487202193982,
        1.5307576368977632025,
        0.50658408063826844752,
    ),
    (
        0.3,
        1.713889448178791062,
        1.445363064412665262,
        0.52225535715750051699,
    ),
    (
        0.5,
        1.8540746773013719184,
        1.3506438810476755025,
        0.54305341895553637463,
    ),
    (
        0.7,
        2.0753631352924691439,
        1.2416705679458227509,
        0.57387035631041079932,
    ),
    (
        0.9,
        2.5780921133481731882,
        1.1047747327040733261,
        0.63497316614524587116,
    ),
    (
        0.99,
        3.6956373629898746778,
        1.0159935450252239356,
        0.73240706849202747635,
    ),
    (
        0.999999,
        8.2940514636010622019,
        1.0000038970261721660,
        0.87943207160458843876,
    ),
];

/// (k' = sqrt(1 - k^2), K, E) from mpmath at 80 digits (m = 1 - k'^2 formed in 80 digits).
const TABLE_KC: [(f64, f64, f64); 5] = [
    (1e-3, 8.2940514636154399645, 1.0000038970261720612),
    (1e-5, 12.899219826387599453, 1.0000000006199609913),
    (
        3.1622776601683794e-8,
        18.655682558575237707,
        1.0000000000000090778,
    ),
    (1e-10, 24.412145291060347423, 1.0),
    (1e-15, 35.925070756030575801, 1.0),
];

/// Three units in the last place, relative.
const ULP3: f64 = 3.0 * f64::EPSILON;

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

#[test]
fn tabulated_values_to_a_few_ulp() {
    for &(m, k, e, w) in &TABLE {
        let (kk, ee) = complete_ke_m(m);
        // ULP3 ~ 3 ulp relative: the accuracy claimed in the module docs
        assert!(rel(kk, k) <= ULP3, "K({m}) = {kk}, want {k}");
        assert!(rel(ee, e) <= ULP3, "E({m}) = {ee}, want {e}");
        assert!(
            rel(w_over_k2(m), w) <= 6e-16,
            "W/k^2({m}) = {}, want {w}",
            w_over_k2(m)
        );
        // modulus convention: complete_k takes k = sqrt(m). Only where rounding sqrt(m) is
        // harmless: near k = 1 the input rounding alone moves K by ~ ulp(k)/(k'^2).
        if m <= 0.9 {
            assert!(rel(complete_k(m.sqrt()), k) <= 8e-16);
            assert!(rel(complete_e(m.sqrt()), e) <= 8e-16);
        }
    }
}

#[test]
fn near_k_equal_one_through_the_complementary_modulus() {
    for &(kc, k, e) in &TABLE_KC {
        let (kk, ee) = complete_ke_kc(kc);
        assert!(rel(kk, k) <= ULP3, "K(kc={kc}) = {kk}, want {k}");
        assert!(rel(ee, e) <= ULP3, "E(kc={kc}) = {ee}, want {e}");
    }
    // m = 1 - 1e-15 as a double: 1 - m is exact (Sterbenz), so K keeps relative accuracy.
    let m: f64 = 1.0 - 1e-15;
    let kc = (1.0 - m).sqrt();
    let (k1, _) = complete_ke_m(m);
    let (k2, _) = complete_ke_kc(kc);
    assert!(rel(k1, k2) <= 4e-16);
    // asymptotics K = ln(4/k') for tiny k'
    let (k, e) = complete_ke_kc(1e-100);
    assert!(rel(k, (4.0f64).ln() + 100.0 * 10f64.ln()) <= 4e-16);
    assert_eq!(e, 1.0);
    assert_eq!(complete_ke_m(1.0), (f64::INFINITY, 1.0));
}

#[test]
fn legendre_relation_holds() {
    // E K' + E' K - K K' = pi/2, with K' = K(k'), E' = E(k').
    for i in 1..200 {
        let m = i as f64 / 200.0;
        let (k, e) = complete_ke_m(m);
        let (kp, ep) = complete_ke_m(1.0 - m);
        let lhs = e * kp + ep * k - k * kp;
        assert!(
            (lhs - FRAC_PI_2).abs() <= 8.0 * f64::EPSILON * k * kp,
            "m = {m}: {lhs}"
        );
    }
    // and very close to 1 through k'
    for &kc in &[1e-4, 1e-8, 1e-12] {
        let (k, e) = complete_ke_kc(kc);
        let (kp, ep) = complete_ke_kc((1.0 - kc * kc).sqrt());
        let lhs = e * kp + ep * k - k * kp;
        assert!((lhs - FRAC_PI_2).abs() <= 8.0 * f64::EPSILON * k * kp);
    }
}

#[test]
fn carlson_special_values() {
    assert!(rel(carlson_rf(0.0, 1.0, 2.0), 1.3110287771460599052) <= 4e-16); // DLMF/Carlson test value
    assert!(rel(carlson_rd(0.0, 2.0, 1.0), 1.7972103521033883112) <= 4e-16);
    assert!(rel(carlson_rf(1.0, 1.0, 1.0), 1.0) <= 2e-16);
    assert!(rel(carlson_rd(1.0, 1.0, 1.0), 1.0) <= 2e-16);
    assert!(rel(carlson_rd(0.0, 1.0, 1.0), 0.75 * PI) <= 2e-16);
}

#[test]
fn series_branch_near_zero() {
    // W/k^2 = 1/2 + m/16 + m^2/32 + 0.0200 m^3 + ... (mpmath Taylor expansion of (K - E)/(K m))
    for &m in &[1e-10, 1e-6, 1e-4] {
        let approx = 0.5 + m / 16.0 + m * m / 32.0 + 0.02001953125 * m * m * m;
        assert!((w_over_k2(m) - approx).abs() <= 2e-16 + 0.02 * m.powi(4));
        assert!((w_over_k2_series(m) - approx).abs() <= 2e-16 + 0.02 * m.powi(4));
    }
    assert_eq!(e_over_k(0.0), 1.0);
    assert!((e_over_k(1e-9) - (1.0 - 0.5e-9)).abs() < 1e-17);
}

proptest! {
    #[test]
    fn carlson_and_agm_agree(m in 0.0f64..0.999) {
        let (k1, e1) = complete_ke_m(m);
        let (k2, e2) = complete_ke_agm(m, 1.0 - m);
        // each within ~3 ulp of the truth
        prop_assert!(rel(k1, k2) <= 2.0 * ULP3);
        prop_assert!(rel(e1, e2) <= 4e-15);
    }

    #[test]
    fn w_over_k2_is_consistent_with_k_and_e(m in 0.02f64..0.999) {
        let (k, e) = complete_ke_m(m);
        let w = w_over_k2(m);
        prop_assert!(rel(w, (k - e) / (k * m)) <= 1e-13);
        // (1 - k^2) K <= E <= K, i.e. 0 <= W <= k^2
        prop_assert!((1.0 - m) * k <= e * (1.0 + 1e-15) && e <= k);
    }
}
