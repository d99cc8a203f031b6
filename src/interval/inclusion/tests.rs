//! Unit tests of the inclusion: the constant-degree proof against the general one, planted
//! roots, tightening, starting points and the refusals.

use super::approximation::aberth;
use super::evaluation::MidRad;
use super::proof::{radii_fixed, radii_general};
use super::*;
fn exact(v: &[f64]) -> IntervalPoly {
    IntervalPoly::new(v.iter().map(|&x| Interval::point(x)).collect())
}

fn from_roots(roots: &[f64]) -> IntervalPoly {
    let mut p = exact(&[1.0]);
    for r in roots {
        p = p.mul(&exact(&[-r, 1.0]));
    }
    p
}

/// The side-by-side radii (constant degrees) against the one-point-at-a-time reference,
/// at Aberth's approximations of random polynomials with planted real roots and complex
/// pairs, some nearly coincident: the same verdict, and radii equal up to the rounding of
/// the different orders of operations.
#[test]
fn fixed_degree_radii_are_the_general_ones() {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(41);
    let (mut agreed_ok, mut agreed_err) = (0, 0);
    for _ in 0..3000 {
        let n = rng.random_range(2..=8usize);
        let mut p = exact(&[rng.random_range(0.5..4.0)]);
        let (mut k, mut last) = (0, 0.0);
        while k < n {
            let re: f64 = rng.random_range(-3.0..3.0);
            if n - k >= 2 && rng.random_bool(0.4) {
                let im: f64 = rng.random_range(0.01..2.0);
                p = p.mul(&exact(&[re * re + im * im, -2.0 * re, 1.0]));
                k += 2;
            } else {
                // now and then a root at 1e-9, 1e-13 or 0 from the previous one
                let r = if k > 0 && rng.random_bool(0.15) {
                    last + [1e-9, 1e-13, 0.0][rng.random_range(0..3)]
                } else {
                    re
                };
                last = r;
                p = p.mul(&exact(&[-r, 1.0]));
                k += 1;
            }
        }
        let mr = MidRad::of(&p);
        let lead_low = p.coeffs()[n].mig();
        let (z, converged) = aberth(&mr, None);
        if z.iter().any(|c| !c.is_finite()) {
            continue;
        }
        let failure = if converged {
            InclusionFailure::DiscsOverlap
        } else {
            InclusionFailure::NotConverged
        };
        let general = radii_general(&mr, lead_low, &z, failure);
        let fixed: Result<Vec<f64>, _> = match n {
            2 => radii_fixed::<2>(&mr, lead_low, &z, failure).map(|r| r.to_vec()),
            3 => radii_fixed::<3>(&mr, lead_low, &z, failure).map(|r| r.to_vec()),
            4 => radii_fixed::<4>(&mr, lead_low, &z, failure).map(|r| r.to_vec()),
            5 => radii_fixed::<5>(&mr, lead_low, &z, failure).map(|r| r.to_vec()),
            6 => radii_fixed::<6>(&mr, lead_low, &z, failure).map(|r| r.to_vec()),
            7 => radii_fixed::<7>(&mr, lead_low, &z, failure).map(|r| r.to_vec()),
            _ => radii_fixed::<8>(&mr, lead_low, &z, failure).map(|r| r.to_vec()),
        };
        match (general, fixed) {
            (Ok(g), Ok(f)) => {
                for (a, b) in g.iter().zip(&f) {
                    assert!((a - b).abs() <= 1e-12 * a.abs(), "radius {a} vs {b}");
                }
                agreed_ok += 1;
            }
            (Err(g), Err(f)) => {
                assert_eq!(g, f);
                agreed_err += 1;
            }
            (g, f) => panic!("verdicts differ: {g:?} vs {f:?} for {z:?}"),
        }
    }
    // both verdicts occur (the close pairs make some discs overlap)
    assert!(
        agreed_ok > 1500 && agreed_err > 100,
        "{agreed_ok} / {agreed_err}"
    );
}

#[test]
fn planted_real_roots_are_enclosed_and_tight() {
    let roots = [-3.0, -0.5, 0.25, 1.0, 2.0, 7.0, 11.0, 100.0];
    let inc = certify_roots(&from_roots(&roots)).unwrap();
    assert_eq!(inc.real_count(), 8);
    for (iv, r) in inc.real.iter().zip(roots) {
        assert!(iv.contains(r), "{iv} misses {r}");
        assert!(iv.width() <= 1e-10 * r.abs().max(1.0), "{iv} too wide");
    }
}

#[test]
fn disc_width_isolates_and_tightening_narrows_inside_it() {
    let roots = [-3.0, -0.5, 0.25, 1.0, 2.0, 7.0, 11.0, 100.0];
    let p = from_roots(&roots);
    let mid: Vec<f64> = p.coeffs().iter().map(|c| c.mid()).collect();
    // a coefficient box a little wider than the exact one: roots stay simple
    let rad: Vec<f64> = mid.iter().map(|m| m.abs() * 1e-14).collect();
    let mut discs = certify_roots_midrad_with(&mid, &rad, RealRootWidth::Disc).unwrap();
    let tight = certify_roots_midrad_with(&mid, &rad, RealRootWidth::Tight).unwrap();
    assert_eq!(discs.real_count(), 8);
    assert_eq!(tight.real_count(), 8);
    let before = discs.real.clone();
    for w in before.windows(2) {
        assert!(w[0].hi < w[1].lo, "discs {} and {} overlap", w[0], w[1]);
    }
    tighten_real_roots(&mid, &rad, &mut discs);
    let mut narrowed = 0;
    for (((d, t), after), r) in before.iter().zip(&tight.real).zip(&discs.real).zip(roots) {
        assert!(d.contains(r) && t.contains(r) && after.contains(r), "{r}");
        assert!(d.lo <= t.lo && t.hi <= d.hi, "{t} not inside {d}");
        assert!(
            d.lo <= after.lo && after.hi <= d.hi,
            "{after} not inside {d}"
        );
        narrowed += usize::from(after.width() < d.width());
    }
    assert!(narrowed >= 6, "only {narrowed} of 8 narrowed");
    // intervals that are not finite are kept (and do not stall the loop)
    let mut odd = RootInclusion {
        real: vec![
            Interval::ENTIRE,
            Interval {
                lo: f64::NAN,
                hi: 1.0,
            },
            Interval::point(2.0),
        ],
        non_real: Vec::new(),
    };
    tighten_real_roots(&mid, &rad, &mut odd);
    assert_eq!(odd.real[0], Interval::ENTIRE);
    assert!(odd.real[1].lo.is_nan() && odd.real[1].hi == 1.0);
    assert_eq!(odd.real[2], Interval::point(2.0));
}

#[test]
fn starting_points_change_the_work_not_the_answer() {
    // (x - 1)(x + 2)(x - 3.5)(x - 0.25)(x^2 + 1)(x^2 - 2x + 5): 4 real roots, 2 pairs
    let p = from_roots(&[1.0, -2.0, 3.5, 0.25])
        .mul(&exact(&[1.0, 0.0, 1.0]))
        .mul(&exact(&[5.0, -2.0, 1.0]));
    let mid: Vec<f64> = p.coeffs().iter().map(|c| c.mid()).collect();
    let rad = vec![1e-14; mid.len()];
    let default = certify_roots_midrad_with(&mid, &rad, RealRootWidth::Tight).unwrap();
    let near = [
        (1.01, 0.0),
        (-2.01, 0.0),
        (3.49, 0.0),
        (0.26, 0.0),
        (0.01, 1.01),
        (0.01, -1.01),
        (1.01, 2.01),
        (1.01, -2.01),
    ];
    // good points, all points at one place (the iteration cannot start: a restart),
    // points far off, two points on one root: the same certified roots every time
    let bad = [(7.0, 0.0); 8];
    let far: Vec<(f64, f64)> = (0..8).map(|k| (1e6 * (k as f64 + 1.0), 1e5)).collect();
    // two points exactly on the root 1 and none near -2: both stop at once (their values
    // vanish), the iteration ends, and the proof fails at the points it reached (a restart)
    let mut twice = near;
    twice[0] = (1.0, 0.0);
    twice[1] = (1.0, 0.0);
    for starts in [&near[..], &bad[..], &far[..], &twice[..]] {
        let got = certify_roots_midrad_from(&mid, &rad, RealRootWidth::Tight, starts).unwrap();
        assert_eq!(got.real_count(), 4);
        assert_eq!(got.non_real.len(), 4);
        for (g, d) in got.real.iter().zip(&default.real) {
            assert!(g.lo <= d.hi && d.lo <= g.hi, "{g:?} and {d:?} are apart");
        }
        for (root, iv) in [-2.0, 0.25, 1.0, 3.5].iter().zip(&got.real) {
            assert!(iv.contains(*root));
        }
    }
}

#[test]
#[should_panic(expected = "one starting point per root")]
fn starting_points_must_match_the_degree() {
    let _ = certify_roots_midrad_from(
        &[-2.0, 0.0, 1.0],
        &[0.0; 3],
        RealRootWidth::Disc,
        &[(1.0, 0.0)],
    );
}

#[test]
fn complex_pairs_are_classified() {
    // (x^2 + 1)(x^2 - 2x + 5)(x - 3)
    let p = exact(&[1.0, 0.0, 1.0])
        .mul(&exact(&[5.0, -2.0, 1.0]))
        .mul(&exact(&[-3.0, 1.0]));
    let inc = certify_roots(&p).unwrap();
    assert_eq!(inc.real_count(), 1);
    assert!(inc.real[0].contains(3.0));
    assert_eq!(inc.non_real.len(), 4);
}

#[test]
fn double_root_is_not_certified() {
    let p = from_roots(&[1.0, 1.0, 2.0]);
    assert!(certify_roots(&p).is_err());
}

#[test]
fn leading_coefficient_containing_zero_is_refused() {
    let p = IntervalPoly::new(vec![
        Interval::point(1.0),
        Interval::new(-1e-300, 1e-300).unwrap(),
    ]);
    assert_eq!(
        certify_roots(&p),
        Err(InclusionFailure::LeadingCoefficientMayVanish)
    );
}

#[test]
fn wide_coefficients_give_wide_but_valid_enclosures() {
    // x^2 - 2 with the constant known only to [-2 - 1e-9, -2 + 1e-9]
    let p = IntervalPoly::new(vec![
        Interval::new(-2.0 - 1e-9, -2.0 + 1e-9).unwrap(),
        Interval::point(0.0),
        Interval::point(1.0),
    ]);
    let inc = certify_roots(&p).unwrap();
    assert_eq!(inc.real_count(), 2);
    let s = 2f64.sqrt();
    assert!(inc.real[1].contains(s) && inc.real[0].contains(-s));
    // every polynomial of the box has its root inside: the ends of the box
    assert!(inc.real[1].contains((2.0f64 + 1e-9).sqrt() - 1e-16));
    assert!(inc.real[1].width() >= 1e-10);
}

#[test]
fn degrees_above_the_constant_kernels_use_the_general_ones() {
    // degree 10 (> 8): the run-time-degree Aberth and certification kernels
    let roots = [-4.0, -2.5, -1.0, 0.5, 1.5, 3.0];
    let p = from_roots(&roots)
        .mul(&exact(&[1.0, 0.0, 1.0]))
        .mul(&exact(&[13.0, -4.0, 1.0]));
    assert_eq!(p.formal_degree(), Some(10));
    let inc = certify_roots(&p).unwrap();
    assert_eq!(inc.real_count(), 6);
    assert_eq!(inc.non_real.len(), 4);
    for (iv, r) in inc.real.iter().zip(roots) {
        assert!(iv.contains(r) && iv.width() <= 1e-10, "{iv} vs {r}");
    }
    let m: Vec<f64> = p.coeffs().iter().map(|c| c.mid()).collect();
    let z = approximate_roots(&m);
    assert_eq!(z.len(), 10);
    assert!(roots.iter().all(|r| z
        .iter()
        .any(|&(re, im)| (re - r).abs() < 1e-9 && im.abs() < 1e-9)));
}

#[test]
fn roots_of_very_different_sizes() {
    let roots = [1e-6, 1e-3, 1.0, 1e3, 1e6];
    let inc = certify_roots(&from_roots(&roots)).unwrap();
    assert_eq!(inc.real_count(), 5);
    for (iv, r) in inc.real.iter().zip(roots) {
        assert!(iv.contains(r));
    }
}
