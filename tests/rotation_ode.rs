//! The integrators against closed-form solutions and against each other.

use resultant_toolkit::ode::{adams, dop853, FnSystem, OdeError, OdeSystem, Tolerances};

fn tol(r: f64) -> Tolerances {
    Tolerances::new(r, r * 1e-2).unwrap()
}

/// Kepler problem, eccentricity 0.5, one revolution (period 2 pi): returns to the start.
fn kepler() -> impl OdeSystem {
    FnSystem::new(4, |_t, y: &[f64], d: &mut [f64]| {
        let r3 = (y[0] * y[0] + y[1] * y[1]).powf(1.5);
        d[0] = y[2];
        d[1] = y[3];
        d[2] = -y[0] / r3;
        d[3] = -y[1] / r3;
    })
}

fn kepler_y0() -> [f64; 4] {
    let e: f64 = 0.5;
    [1.0 - e, 0.0, 0.0, ((1.0 + e) / (1.0 - e)).sqrt()]
}

#[test]
fn dop853_closes_the_kepler_orbit() {
    let tp = 2.0 * std::f64::consts::PI;
    let sol = dop853::integrate(
        &kepler(),
        0.0,
        &kepler_y0(),
        &[tp],
        &dop853::Dop853Options::new(tol(1e-12)),
    )
    .unwrap();
    for (a, b) in sol.y[0].iter().zip(kepler_y0()) {
        assert!((a - b).abs() < 1e-9, "{a} vs {b}");
    }
}

#[test]
fn adams_pece_and_newton_close_the_kepler_orbit() {
    let tp = 2.0 * std::f64::consts::PI;
    for corr in [adams::Corrector::Pece, adams::Corrector::Newton] {
        let mut o = adams::AdamsOptions::new(tol(1e-12));
        o.corrector = corr;
        let sol = adams::integrate(&kepler(), 0.0, &kepler_y0(), &[tp], &o).unwrap();
        for (a, b) in sol.y[0].iter().zip(kepler_y0()) {
            assert!((a - b).abs() < 1e-8, "{corr:?}: {a} vs {b}");
        }
        // a variable-order method should need far fewer steps than a low-order one would
        assert!(sol.stats.accepted < 3000, "{corr:?}: {:?}", sol.stats);
    }
}

#[test]
fn adams_dense_output_matches_the_exact_solution() {
    // y' = y cos t, y = exp(sin t); many output times inside steps
    let sys = FnSystem::new(1, |t: f64, y: &[f64], d: &mut [f64]| d[0] = y[0] * t.cos());
    let ts: Vec<f64> = (0..=200).map(|i| i as f64 * 0.05).collect();
    let sol = adams::integrate(
        &sys,
        0.0,
        &[1.0],
        &ts,
        &adams::AdamsOptions::new(tol(1e-11)),
    )
    .unwrap();
    assert_eq!(sol.t, ts);
    for (t, y) in sol.t.iter().zip(&sol.y) {
        assert!((y[0] - t.sin().exp()).abs() < 2e-9, "t = {t}: {}", y[0]);
    }
}

#[test]
fn newton_corrector_handles_a_stiff_problem() {
    // Prothero-Robinson: y' = -L (y - cos t) - sin t, y(0) = 1, solution cos t; L = 1e4.
    let l = 1e4;
    let sys = FnSystem::new(1, move |t: f64, y: &[f64], d: &mut [f64]| {
        d[0] = -l * (y[0] - t.cos()) - t.sin()
    });
    let mut o = adams::AdamsOptions::new(tol(1e-8));
    o.corrector = adams::Corrector::Newton;
    o.max_order = 2; // the A-stable trapezoidal / order-2 range
    let sol = adams::integrate(&sys, 0.0, &[1.0], &[1.0, 5.0], &o).unwrap();
    assert!((sol.y[0][0] - 1f64.cos()).abs() < 1e-6);
    assert!((sol.y[1][0] - 5f64.cos()).abs() < 1e-6);
    assert!(sol.stats.lu_decomps > 0);
}

#[test]
fn methods_agree_on_a_nonlinear_system() {
    // Lotka-Volterra to t = 20
    let sys = FnSystem::new(2, |_t, y: &[f64], d: &mut [f64]| {
        d[0] = 1.5 * y[0] - y[0] * y[1];
        d[1] = -3.0 * y[1] + y[0] * y[1];
    });
    let ts = [5.0, 10.0, 20.0];
    let a = adams::integrate(
        &sys,
        0.0,
        &[1.0, 1.0],
        &ts,
        &adams::AdamsOptions::new(tol(1e-12)),
    )
    .unwrap();
    let r = dop853::integrate(
        &sys,
        0.0,
        &[1.0, 1.0],
        &ts,
        &dop853::Dop853Options::new(tol(1e-13)),
    )
    .unwrap();
    for (ya, yr) in a.y.iter().zip(&r.y) {
        for (p, q) in ya.iter().zip(yr) {
            assert!((p - q).abs() < 1e-8 * q.abs().max(1.0), "{p} vs {q}");
        }
    }
}

#[test]
fn bad_inputs_are_typed_errors() {
    let sys = FnSystem::new(1, |_t, y: &[f64], d: &mut [f64]| d[0] = y[0]);
    let o = adams::AdamsOptions::new(tol(1e-8));
    assert!(matches!(
        adams::integrate(&sys, 0.0, &[1.0, 2.0], &[1.0], &o),
        Err(OdeError::DimensionMismatch { .. })
    ));
    assert!(matches!(
        adams::integrate(&sys, 0.0, &[1.0], &[1.0, 0.5], &o),
        Err(OdeError::BadOutputTimes { index: 1, .. })
    ));
    assert!(matches!(
        adams::integrate(&sys, 0.0, &[f64::NAN], &[1.0], &o),
        Err(OdeError::NonFinite { .. })
    ));
    assert!(Tolerances::new(0.0, 0.0).is_err());
    // blow-up: y' = y^2, y(0) = 1 explodes at t = 1
    let blow = FnSystem::new(1, |_t, y: &[f64], d: &mut [f64]| d[0] = y[0] * y[0]);
    let r = dop853::integrate(
        &blow,
        0.0,
        &[1.0],
        &[2.0],
        &dop853::Dop853Options::new(tol(1e-8)),
    );
    assert!(r.is_err());
    let r = adams::integrate(&blow, 0.0, &[1.0], &[2.0], &o);
    assert!(r.is_err());
}

#[test]
fn output_at_the_initial_time_is_the_initial_state() {
    let sys = FnSystem::new(1, |_t, y: &[f64], d: &mut [f64]| d[0] = -y[0]);
    let a = adams::integrate(
        &sys,
        0.0,
        &[2.0],
        &[0.0, 0.0, 1.0],
        &adams::AdamsOptions::new(tol(1e-10)),
    )
    .unwrap();
    assert_eq!(a.y[0], vec![2.0]);
    assert_eq!(a.y[1], vec![2.0]);
    let r = dop853::integrate(
        &sys,
        0.0,
        &[2.0],
        &[0.0, 1.0],
        &dop853::Dop853Options::new(tol(1e-10)),
    )
    .unwrap();
    assert_eq!(r.y[0], vec![2.0]);
    assert!((r.y[1][0] - 2.0 * (-1.0f64).exp()).abs() < 1e-10);
}
