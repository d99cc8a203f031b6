//! Validation of the averaging: the full rigid body (Euler equations with gravity-gradient and
//! drag torques, attitude kinematics) against the averaged system (9) with nu averaged.
//!
//! The fast test runs to tau = 0.25 (t~ = 2500 for eps = 0.01). The full check to tau = 2 is
//! `#[ignore]`d (about 10 s in the optimised test profile):
//!
//!     cargo test --release --test rotation_unaveraged -- --ignored

use resultant_toolkit::rotation::unaveraged::{initial_state, simulate, slow_variables};
use resultant_toolkit::rotation::{evolve, EvolveOptions, Initial, Satellite};

fn compare(sat: &Satellite, taus: &[f64], tol_g: f64, tol_k2: f64) {
    let eps = 0.01;
    let init = Initial::paper();
    let (full, sol) = simulate(sat, &init, eps, 0.0, taus, 1e-10).unwrap();
    let avg = evolve(sat, &init, taus, &EvolveOptions::default()).unwrap();
    for (f, a) in full.iter().zip(&avg.samples) {
        assert!(
            (f.g - a.g).abs() < tol_g,
            "tau {}: G full {} vs averaged {}",
            f.tau,
            f.g,
            a.g
        );
        assert!(
            (f.k2 - a.k2).abs() < tol_k2,
            "tau {}: k2 full {} vs averaged {}",
            f.tau,
            f.k2,
            a.k2
        );
        assert!(
            (f.delta - a.delta).abs() < 0.05,
            "tau {}: delta full {} vs averaged {}",
            f.tau,
            f.delta,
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
fn averaging_holds_to_tau_quarter() {
    compare(&Satellite::paper_case_1(), &[0.125, 0.25], 1e-3, 2e-3);
}

#[test]
#[ignore = "about 10 s; run with --ignored"]
fn averaging_holds_to_tau_two_both_cases() {
    let taus: Vec<f64> = (1..=8).map(|i| 0.25 * i as f64).collect();
    compare(&Satellite::paper_case_1(), &taus, 1e-3, 2e-3);
    compare(&Satellite::paper_case_2(), &taus, 1e-3, 2e-3);
}
