//! Validation of the averaging: the full rigid body (Euler equations with gravity-gradient and
//! drag torques, attitude kinematics) against the averaged system (9) with nu averaged.
//!
//! eps = 0.01, tau up to 2 (t~ = 20000, about 15000 DOP853 steps per case): under a second in
//! the optimised test profile, so it runs in the normal suite.

use resultant_toolkit::rotation::unaveraged::{initial_state, simulate, slow_variables};
use resultant_toolkit::rotation::{evolve, EvolveOptions, Initial, Satellite};

/// Compares the full model, averaged over one orbital period (in tau: 2 pi eps) around each
/// sample time, with the averaged system. The instantaneous values oscillate: G by O(eps^2 x
/// rotation period), k^2 more (it is sensitive to G and T near the separatrix), delta and lambda
/// by O(eps / G) at the orbital frequency; the window mean removes the oscillation.
fn compare(sat: &Satellite, centers: &[f64], tol_g: f64, tol_k2: f64, tol_delta: f64) {
    let eps = 0.01;
    let init = Initial::paper();
    let half = std::f64::consts::PI * eps;
    let m = 100;
    let mut taus = Vec::new();
    for c in centers {
        for j in 0..m {
            taus.push(c - half + 2.0 * half * (j as f64 + 0.5) / m as f64);
        }
    }
    let (full, sol) = simulate(sat, &init, eps, 0.0, &taus, 1e-10).unwrap();
    let avg = evolve(sat, &init, centers, &EvolveOptions::default()).unwrap();
    for (k, a) in avg.samples.iter().enumerate() {
        let w = &full[k * m..(k + 1) * m];
        let mean = |f: fn(&resultant_toolkit::rotation::Sample) -> f64| {
            w.iter().map(f).sum::<f64>() / m as f64
        };
        let (g, k2, d) = (mean(|s| s.g), mean(|s| s.k2), mean(|s| s.delta));
        assert!(
            (g - a.g).abs() < tol_g,
            "tau {}: G full {g} vs averaged {}",
            a.tau,
            a.g
        );
        assert!(
            (k2 - a.k2).abs() < tol_k2,
            "tau {}: k2 full {k2} vs averaged {}",
            a.tau,
            a.k2
        );
        assert!(
            (d - a.delta).abs() < tol_delta,
            "tau {}: delta full {d} vs averaged {}",
            a.tau,
            a.delta
        );
    }
    // the rotation matrix stayed orthogonal (a check of the integration itself)
    let r = &sol.y.last().unwrap()[3..12];
    for i in 0..3 {
        for j in 0..3 {
            let d: f64 = (0..3).map(|k| r[3 * k + i] * r[3 * k + j]).sum();
            let want = if i == j { 1.0 } else { 0.0 };
            assert!((d - want).abs() < 1e-6);
        }
    }
}

#[test]
fn initial_state_reproduces_the_slow_variables() {
    let sat = Satellite::paper_case_1();
    let init = Initial::paper();
    let y = initial_state(&sat, &init);
    let s = slow_variables(&sat, 0.0, &y);
    assert!((s.g - init.g).abs() < 1e-14);
    assert!((s.k2 - init.k2).abs() < 1e-12);
    assert!((s.delta - init.delta).abs() < 1e-12);
    assert!((s.lambda - init.lambda).abs() < 1e-12);
}

#[test]
fn instantaneous_values_stay_close_early_on() {
    let sat = Satellite::paper_case_1();
    let init = Initial::paper();
    let (full, _) = simulate(&sat, &init, 0.01, 0.0, &[0.125, 0.25], 1e-10).unwrap();
    let avg = evolve(&sat, &init, &[0.125, 0.25], &EvolveOptions::default()).unwrap();
    for (f, a) in full.iter().zip(&avg.samples) {
        assert!((f.g - a.g).abs() < 1e-3 && (f.k2 - a.k2).abs() < 2e-3);
    }
}

/// Measured (eps = 0.01, window means): |dG| <= 5.5e-4, |dk2| <= 1.1e-3, |ddelta| <= 2.9e-3.
#[test]
fn averaging_holds_to_tau_two_both_cases() {
    let centers: Vec<f64> = (1..=8).map(|i| 0.25 * i as f64).collect();
    compare(&Satellite::paper_case_1(), &centers, 1e-3, 1.5e-3, 5e-3);
    compare(&Satellite::paper_case_2(), &centers, 1e-3, 1.5e-3, 5e-3);
}
