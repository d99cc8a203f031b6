//! Paper 001's remaining errata (issue 23, points 8 and 9): the corrected (0.2) against the
//! dipole (0.1) and its average (0.3); `delta1 = 0` at the pole is degenerate, not unstable.

use resultant_toolkit::magnetic::{polar_characteristic, polar_regime};
use resultant_toolkit::magnetic::{System, Verdict};

/// The dipole field (0.1), `H r^3 / mu_e = k - 3 (k . e_r) e_r`, in `X1 Y1 Z1`, with
/// `k = (sin delta sin sigma, cos delta, sin delta cos sigma)` (the constant parts of (0.2))
/// and `e_r = (cos I sin u, sin I sin u, cos u)` (`Z1` to the ascending node, `Y1` the Earth's
/// axis).
fn dipole(delta: f64, sigma: f64, i: f64, u: f64) -> [f64; 3] {
    let k = [
        delta.sin() * sigma.sin(),
        delta.cos(),
        delta.sin() * sigma.cos(),
    ];
    let e = [i.cos() * u.sin(), i.sin() * u.sin(), u.cos()];
    let ke = k[0] * e[0] + k[1] * e[1] + k[2] * e[2];
    [
        k[0] - 3.0 * ke * e[0],
        k[1] - 3.0 * ke * e[1],
        k[2] - 3.0 * ke * e[2],
    ]
}

/// (0.2) as printed (all three components).
fn printed_0_2(d: f64, s: f64, i: f64, u: f64) -> [f64; 3] {
    let (sd, cd, ss, cs) = (d.sin(), d.cos(), s.sin(), s.cos());
    let (si, ci, su) = (i.sin(), i.cos(), u.sin());
    let (s2u, s2i, cu) = ((2.0 * u).sin(), (2.0 * i).sin(), u.cos());
    [
        sd * ss
            - 1.5 * (cd * su * su * s2i + sd * cs * ci * s2u + 2.0 * ci * ci * su * su * sd * ss),
        cd - 1.5 * (cd * su * su * si * si + si * s2u * sd * cd + su * su * s2i * sd * ss),
        sd * cs - 1.5 * (cd * si * s2u + 2.0 * cu * cu * sd * cs + s2u * ci * sd * ss),
    ]
}

/// (0.2) with `H_Y1` corrected (docs/errata.md, paper 001, entry 16):
/// `cos d - 3/2 (2 cos d sin^2 u sin^2 I + sin I sin 2u sin d cos s + sin^2 u sin 2I sin d sin s)`.
fn corrected_0_2(d: f64, s: f64, i: f64, u: f64) -> [f64; 3] {
    let mut h = printed_0_2(d, s, i, u);
    let (sd, cd, ss, cs) = (d.sin(), d.cos(), s.sin(), s.cos());
    let (si, su, s2u, s2i) = (i.sin(), u.sin(), (2.0 * u).sin(), (2.0 * i).sin());
    h[1] = cd - 1.5 * (2.0 * cd * su * su * si * si + si * s2u * sd * cs + su * su * s2i * sd * ss);
    h
}

/// (0.3): the average over sigma.
fn averaged_0_3(d: f64, i: f64, u: f64) -> [f64; 3] {
    let (cd, su) = (d.cos(), u.sin());
    [
        -1.5 * cd * (2.0 * i).sin() * su * su,
        cd * (1.0 - 3.0 * i.sin().powi(2) * su * su),
        -1.5 * cd * i.sin() * (2.0 * u).sin(),
    ]
}

fn grid(n: usize, lo: f64, hi: f64) -> impl Iterator<Item = f64> {
    (0..n).map(move |k| lo + (hi - lo) * (k as f64 + 0.37) / n as f64)
}

#[test]
fn corrected_0_2_is_the_dipole_and_averages_over_sigma_to_0_3() {
    use std::f64::consts::PI;
    let mut printed_dev = 0.0f64;
    for d in grid(5, 0.0, PI) {
        for i in grid(7, 0.0, PI) {
            for u in grid(9, 0.0, 2.0 * PI) {
                // the average over sigma: (0.2) is of degree 1 in (cos sigma, sin sigma), so
                // an equally spaced rule with 8 points is exact
                let mut avg = [0.0; 3];
                let mut avg_printed = [0.0; 3];
                for m in 0..8 {
                    let s = 2.0 * PI * m as f64 / 8.0 + 0.1;
                    let c = corrected_0_2(d, s, i, u);
                    let h = dipole(d, s, i, u);
                    let p = printed_0_2(d, s, i, u);
                    for j in 0..3 {
                        assert!((c[j] - h[j]).abs() < 1e-13, "component {j}");
                        avg[j] += c[j] / 8.0;
                        avg_printed[j] += p[j] / 8.0;
                        printed_dev = printed_dev.max((p[j] - h[j]).abs());
                    }
                    // only H_Y1 is misprinted
                    assert!((p[0] - h[0]).abs() < 1e-13 && (p[2] - h[2]).abs() < 1e-13);
                }
                let want = averaged_0_3(d, i, u);
                for j in 0..3 {
                    assert!((avg[j] - want[j]).abs() < 1e-13, "average of component {j}");
                }
                let _ = avg_printed;
            }
        }
    }
    // the printed H_Y1 is far from the dipole (docs/errata.md quotes the maximum, 1.84)
    assert!(printed_dev > 1.5, "printed deviation {printed_dev}");
}

#[test]
fn printed_0_2_averaged_over_sigma_contradicts_0_3() {
    // at delta = 11 deg 34' (the paper's), I = 60 deg, u = 50 deg
    let (d, i, u) = (
        (11.0 + 34.0 / 60.0f64).to_radians(),
        60f64.to_radians(),
        50f64.to_radians(),
    );
    let avg: f64 = (0..8)
        .map(|m| printed_0_2(d, std::f64::consts::PI * m as f64 / 4.0, i, u)[1] / 8.0)
        .sum();
    let want = averaged_0_3(d, i, u)[1];
    assert!((avg - want).abs() > 0.1, "{avg} vs {want}");
}

#[test]
fn polar_delta1_zero_is_a_double_zero_eigenvalue_not_instability() {
    // delta1 = 0 (A = B), delta2 = delta3 = 0 (polar regimes): phi is cyclic, so the
    // characteristic polynomial has lambda^2 as a factor (A3 = 0) and the linear verdict must
    // not be "stable"; it may be "unstable" only through A1 < 0 or A2 < 0 with the others
    // positive... and is "undecided" whenever A1, A2 are certified positive
    let mut degenerate = 0;
    for sys in [System::S23, System::S25, System::S26] {
        for eps in [0.01, -0.01] {
            for d4 in [-2.0, -0.5, 0.5, 2.0] {
                let r = polar_regime(sys, 0.0, 0.0, d4, eps).unwrap();
                let c = polar_characteristic(&r).unwrap();
                // A3 encloses 0, tightly (it is exactly 0), while delta1 = 0.5 keeps it away
                assert!(
                    c.a[2].contains_zero(),
                    "{sys:?} {eps} {d4}: A3 = {:?}",
                    c.a[2]
                );
                let scale = c.a[0].mag().max(c.a[1].mag()).max(1.0);
                assert!(c.a[2].mag() < 1e-9 * scale.powi(3));
                let away =
                    polar_characteristic(&polar_regime(sys, 0.0, 0.5, d4, eps).unwrap()).unwrap();
                assert!(!away.a[2].contains_zero());
                assert_ne!(c.verdict, Verdict::Stable);
                if c.a[0].is_positive() && c.a[1].is_positive() {
                    assert!(
                        matches!(c.verdict, Verdict::Undecided(_)),
                        "{sys:?} {eps} {d4}: {:?}",
                        c.verdict
                    );
                    degenerate += 1;
                }
            }
        }
    }
    // half of the 24 cells (docs/magnetic.md section 7: "degenerate at 0")
    assert_eq!(degenerate, 12);
}
