//! Physics check: a reconstructed equilibrium, integrated with the full rigid-gyrostat equations
//! for one orbit, stays at rest in the orbital frame; a perturbed gyrostatic moment drifts.
//!
//! Equations (body frame, orbital rate omega = 1, so one orbit is t = 2 pi):
//! - Euler: `J dW/dt = -W x (J W + k) + 3 gamma x J gamma` (rotor momentum `omega k` constant in
//!   the body; gravity-gradient torque `3 omega^2 gamma x J gamma`);
//! - Poisson: `d alpha/dt = alpha x (W - beta)`, `d beta/dt = beta x W`,
//!   `d gamma/dt = gamma x (W - beta)` (the orbital frame turns at `omega beta`).
//!
//! At a relative equilibrium `W = beta` and `alpha, beta, gamma` are constant.

mod common;

use common::random_problem;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use resultant_toolkit::exact::rational_to_f64_nearest;
use resultant_toolkit::gyrostat::{InputOptions, Problem, SolveOptions};
use resultant_toolkit::ode::{dop853, FnSystem, Tolerances};

fn cross(u: &[f64], v: &[f64]) -> [f64; 3] {
    [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ]
}

/// Integrates one orbit from rest at (alpha, beta, gamma) with moment k; returns the largest
/// deviation of alpha, beta, gamma from their initial values and of W from beta.
fn drift_after_one_orbit(
    j: [f64; 3],
    k: [f64; 3],
    alpha: [f64; 3],
    beta: [f64; 3],
    gamma: [f64; 3],
    kick: f64,
) -> f64 {
    let sys = FnSystem::new(12, move |_t, y: &[f64], dy: &mut [f64]| {
        let (w, al, be, ga) = (&y[0..3], &y[3..6], &y[6..9], &y[9..12]);
        let jw: Vec<f64> = (0..3).map(|i| j[i] * w[i] + k[i]).collect();
        let jg: Vec<f64> = (0..3).map(|i| j[i] * ga[i]).collect();
        let gyro = cross(w, &jw);
        let grav = cross(ga, &jg);
        let rel: Vec<f64> = (0..3).map(|i| w[i] - be[i]).collect();
        let da = cross(al, &rel);
        let db = cross(be, w);
        let dg = cross(ga, &rel);
        for i in 0..3 {
            dy[i] = (-gyro[i] + 3.0 * grav[i]) / j[i];
            dy[3 + i] = da[i];
            dy[6 + i] = db[i];
            dy[9 + i] = dg[i];
        }
    });
    let mut y0 = Vec::with_capacity(12);
    y0.extend_from_slice(&[beta[0] + kick, beta[1], beta[2]]);
    y0.extend_from_slice(&alpha);
    y0.extend_from_slice(&beta);
    y0.extend_from_slice(&gamma);
    let tol = Tolerances::new(1e-13, 1e-15).unwrap();
    let t_end = 2.0 * std::f64::consts::PI;

    let sol =
        dop853::integrate(&sys, 0.0, &y0, &[t_end], &dop853::Dop853Options::new(tol)).unwrap();
    let y = &sol.y[0];
    let mut worst: f64 = 0.0;
    for i in 0..3 {
        worst = worst.max((y[i] - beta[i]).abs());
        worst = worst.max((y[3 + i] - alpha[i]).abs());
        worst = worst.max((y[6 + i] - beta[i]).abs());
        worst = worst.max((y[9 + i] - gamma[i]).abs());
    }
    worst
}

/// Returns (equilibria checked, how many of them had a mild growth factor, where the 1e-9
/// bound applies directly).
fn check(p: &Problem) -> (usize, usize) {
    let mut mild = 0;
    let j = p.moments().clone().map(|q| rational_to_f64_nearest(&q));
    let (list, _) = p.orientations(&SolveOptions::for_digits(20));
    for o in &list {
        let f = |v: &[resultant_toolkit::exact::RationalInterval; 3]| {
            [0, 1, 2].map(|i| rational_to_f64_nearest(&v[i].midpoint()))
        };
        let (alpha, beta, gamma, k) = (f(&o.alpha), f(&o.beta), f(&o.gamma), f(&o.k));
        // the exact equilibrium is rounded to doubles (error ~1e-16); on an unstable equilibrium
        // that error grows by the one-orbit growth factor G of small perturbations, measured by
        // kicking the angular velocity by 1e-10
        let growth = drift_after_one_orbit(j, k, alpha, beta, gamma, 1e-10) / 1e-10;
        let at_rest = drift_after_one_orbit(j, k, alpha, beta, gamma, 0.0);
        let allowed = 1e-9f64.max(1e-14 * growth);
        assert!(
            at_rest < allowed,
            "equilibrium drifted by {at_rest:e} (growth factor {growth:e})"
        );
        let perturbed = [k[0] * (1.0 + 1e-3), k[1], k[2]];
        let moved = drift_after_one_orbit(j, perturbed, alpha, beta, gamma, 0.0);
        assert!(
            moved > 1e-6 && moved > 1e3 * at_rest,
            "a perturbed moment must make the body move (drift {moved:e})"
        );
        if growth < 1e4 {
            mild += 1;
        }
    }
    (list.len(), mild)
}

#[test]
fn reconstructed_equilibria_stay_at_rest_for_one_orbit() {
    let worked = Problem::from_numbers(
        ["1", "2", "3"].map(Into::into),
        ["2/7", "3/7", "6/7"].map(Into::into),
        ["1/9", "4/9", "8/9"].map(Into::into),
        InputOptions::default(),
    )
    .unwrap();
    let (mut checked, mut mild) = check(&worked);
    let mut rng = ChaCha8Rng::seed_from_u64(99);
    for _ in 0..5 {
        let (c, m) = check(&random_problem(&mut rng));
        checked += c;
        mild += m;
    }
    assert!(
        checked >= 10 && mild >= checked / 2,
        "checked {checked} equilibria, {mild} with a mild growth factor"
    );
}
