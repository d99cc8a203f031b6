//! Paper 002: parameters, the averaged system and its physical properties.

use resultant_toolkit::exact::{parse_number, Rational};
use resultant_toolkit::rotation::averaged::{dg_dtau, dk2_dtau, dt_dtau, dt_dtau_direct, n_star};
use resultant_toolkit::rotation::elliptic::e_over_k;
use resultant_toolkit::rotation::{
    chi_n_exact, evolve, exact_parameters_from_strings, EvolveOptions, Initial, Method, NuMode,
    RotationError, Satellite, StopReason,
};

fn q(s: &str) -> Rational {
    parse_number(s).unwrap()
}

fn opts(method: Method, nu_mode: NuMode, rtol: f64) -> EvolveOptions {
    EvolveOptions {
        nu_mode,
        method,
        rtol,
        atol: (rtol * 1e-2).max(1e-16),
    }
}

#[test]
fn chi_and_n_are_exact_rationals() {
    // By hand: case 1 numerator 2*1.31*3.2*1.67 - 2.322*2.6*1.67 - 1.425*3.2*2.6 = -7.936844,
    // denominator (1.425*3.2 - 2.322*1.67)*2.6 = 1.773876; -7936844/1773876 = -1984211/443469.
    let a = [q("3.2"), q("2.6"), q("1.67")];
    let p1 = chi_n_exact(&a, &[q("2.322"), q("1.31"), q("1.425")]);
    assert_eq!(p1.chi.clone().unwrap(), q("-7.936844") / q("1.773876"));
    assert_eq!(p1.chi.as_ref().unwrap().to_string(), "-1984211/443469");
    assert_eq!(p1.n.unwrap(), q("5.344") / q("0.68226"));
    let p2 = chi_n_exact(&a, &[q("0.919"), q("5.228"), q("1.666")]);
    assert_eq!(p2.chi.as_ref().unwrap().to_string(), "19012723/4935411");
    // the printed -4.477 and 3.853 are not the values of (7) rounded to 3 decimals
    let c1 = Satellite::paper_case_1().chi().unwrap();
    let c2 = Satellite::paper_case_2().chi().unwrap();
    assert!((c1 - (-4.474294708311065)).abs() < 1e-13 && (c1 - (-4.477)).abs() > 2e-3);
    assert!((c2 - 3.852307943553232).abs() < 1e-13 && (c2 - 3.853).abs() > 5e-4);
    // degenerate: I33 A1 = I11 A3
    let d = chi_n_exact(&[q("2"), q("3/2"), q("1")], &[q("2"), q("1"), q("1")]);
    assert!(d.chi.is_none() && d.n.is_none());
}

#[test]
fn t0_from_relation_5_is_exact_and_inverts_k2() {
    let p = exact_parameters_from_strings(
        ["3.2", "2.6", "1.67"],
        ["2.322", "1.31", "1.425"],
        Some(("1", "0.99")),
    )
    .unwrap();
    // T = G^2 S / (2 R), S = 0.93 + 0.6*0.99 = 1.524, R = 3.2*0.93 + 1.67*0.6*0.99 = 3.96798
    assert_eq!(p.t0.clone().unwrap(), q("1.524") / (q("2") * q("3.96798")));
    let sat = Satellite::paper_case_1();
    let t0 = sat.t_from_k2(1.0, 0.99);
    assert!((sat.k2_from_gt(1.0, t0) - 0.99).abs() < 1e-14);
    // 2 T A2 <= G^2 <= 2 T A1 for k^2 in [0, 1]
    for &k2 in &[0.0, 0.3, 1.0] {
        let t = sat.t_from_k2(1.0, k2);
        assert!(2.0 * t * sat.a2 <= 1.0 + 1e-15 && 1.0 <= 2.0 * t * sat.a1 + 1e-15);
    }
    let e = exact_parameters_from_strings(["3.2", "x", "1"], ["1", "1", "1"], None).unwrap_err();
    assert!(matches!(e, RotationError::Number { ref field, .. } if field == "A2"));
}

#[test]
fn papers_t_equation_equals_the_direct_average() {
    for sat in [Satellite::paper_case_1(), Satellite::paper_case_2()] {
        for i in 0..=50 {
            let k2 = i as f64 / 50.0;
            let a = dt_dtau(&sat, 0.2, k2);
            let b = dt_dtau_direct(&sat, 0.2, k2);
            assert!((a - b).abs() <= 1e-14 * b.abs(), "k2 = {k2}: {a} vs {b}");
        }
    }
}

#[test]
fn k2_equation_8_follows_from_5_and_6() {
    // d k^2/dtau by the chain rule through (5) with dG/dtau, dT/dtau of (6), vs (8)
    for sat in [Satellite::paper_case_1(), Satellite::paper_case_2()] {
        for &k2 in &[0.05, 0.3, 0.6, 0.9, 0.99] {
            let g = 0.8;
            let t = sat.t_from_k2(g, k2);
            let (a1, a2, a3) = (sat.a1, sat.a2, sat.a3);
            let den = (a1 - a2) * (g * g - 2.0 * t * a3);
            let num = (a2 - a3) * (2.0 * t * a1 - g * g);
            let dk_dg = (a2 - a3) * (-2.0 * g) / den - num * (a1 - a2) * 2.0 * g / (den * den);
            let dk_dt = (a2 - a3) * 2.0 * a1 / den + num * (a1 - a2) * 2.0 * a3 / (den * den);
            let chain = dk_dg * dg_dtau(&sat, g, k2) + dk_dt * dt_dtau(&sat, t, k2);
            let direct = dk2_dtau(&sat, k2);
            assert!(
                (chain - direct).abs() <= 1e-12 * direct.abs().max(1e-3),
                "k2 = {k2}: {chain} vs {direct}"
            );
        }
    }
}

#[test]
fn linear_rate_near_k2_zero() {
    for sat in [Satellite::paper_case_1(), Satellite::paper_case_2()] {
        let (chi, n) = (sat.chi().unwrap(), sat.n().unwrap());
        let rate = -(3.0 + chi) / (2.0 * n);
        for &k2 in &[1e-6, 1e-9, 1e-12] {
            let r = dk2_dtau(&sat, k2) / k2;
            assert!(
                (r - rate).abs() <= 2e-5 * rate.abs() + 10.0 * k2,
                "{r} vs {rate}"
            );
        }
        assert_eq!(dk2_dtau(&sat, 0.0), 0.0);
    }
}

#[test]
fn g_and_t_decrease_strictly_and_k2_stays_in_range() {
    let taus: Vec<f64> = (0..=50).map(|i| i as f64 * 0.2).collect();
    for sat in [Satellite::paper_case_1(), Satellite::paper_case_2()] {
        // T decays by orders of magnitude: a tiny atol keeps the control relative
        let o = EvolveOptions {
            rtol: 1e-11,
            atol: 1e-18,
            ..EvolveOptions::default()
        };
        let ev = evolve(&sat, &Initial::paper(), &taus, &o).unwrap();
        for w in ev.samples.windows(2) {
            assert!(w[1].g < w[0].g, "G not decreasing at {}", w[1].tau);
            assert!(w[1].t < w[0].t, "T not decreasing at {}", w[1].tau);
        }
        for s in &ev.samples {
            assert!((0.0..=1.0).contains(&s.k2), "k2 = {}", s.k2);
            // T integrated on its own agrees with T from (5) through G and k^2
            let t5 = sat.t_from_k2(s.g, s.k2);
            assert!(
                (s.t - t5).abs() <= 1e-8 * t5,
                "tau {}: T {} vs (5) {}",
                s.tau,
                s.t,
                t5
            );
            assert!(dg_dtau(&sat, s.g, s.k2) < 0.0 && dt_dtau(&sat, s.t, s.k2) < 0.0);
        }
    }
}

/// Interior root of the right-hand side of (8) by bisection (an independent computation).
fn interior_equilibrium(chi: f64) -> f64 {
    let f = |k2: f64| (1.0 - chi) * (1.0 - k2) - ((1.0 - chi) + (1.0 + chi) * k2) * e_over_k(k2);
    let (mut lo, mut hi) = (1e-6, 1.0 - 1e-9);
    assert!(f(lo) * f(hi) < 0.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(lo) * f(mid) <= 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    0.5 * (lo + hi)
}

#[test]
fn attractor_for_chi_below_minus_three_and_decay_otherwise() {
    let o = opts(Method::AdamsNewton, NuMode::Averaged, 1e-10);
    // case 1 (chi = -4.474 < -3): interior attractor, reached from both sides
    let sat = Satellite::paper_case_1();
    let kstar = interior_equilibrium(sat.chi().unwrap());
    assert!(kstar > 0.05 && kstar < 0.95, "k* = {kstar}");
    for k0 in [0.99, 0.01] {
        let init = Initial {
            k2: k0,
            ..Initial::paper()
        };
        // G ~ 1e-70 by tau = 250: an absolute tolerance far below it keeps G resolved (past
        // tau ~ 350 lambda' ~ 1/G ~ 1e100 collapses the step size, and the run stops there)
        let o = EvolveOptions { atol: 1e-300, ..o };
        let ev = evolve(&sat, &init, &[250.0], &o).unwrap();
        assert!(ev.stop.is_none(), "{:?}", ev.stop);
        assert!(
            (ev.samples[0].k2 - kstar).abs() < 1e-6,
            "from {k0}: {} vs {kstar}",
            ev.samples[0].k2
        );
    }
    // case 2 (chi > -3): k^2 -> 0, at the linear rate at the end (relative control on k^2)
    let sat = Satellite::paper_case_2();
    let o = EvolveOptions { atol: 1e-22, ..o };
    let ev = evolve(&sat, &Initial::paper(), &[10.0, 11.0], &o).unwrap();
    let (k10, k11) = (ev.samples[0].k2, ev.samples[1].k2);
    assert!(k10 < 1e-6);
    let rate = -(3.0 + sat.chi().unwrap()) / (2.0 * sat.n().unwrap());
    assert!(((k11 / k10).ln() - rate).abs() < 1e-4 * rate.abs());
}

#[test]
fn separatrix_repels() {
    for sat in [Satellite::paper_case_1(), Satellite::paper_case_2()] {
        // k^2 = 1 is an equilibrium; below it dk^2/dtau < 0
        assert_eq!(dk2_dtau(&sat, 1.0), 0.0);
        for &d in &[1e-3, 1e-8, 1e-14] {
            assert!(dk2_dtau(&sat, 1.0 - d) < 0.0);
        }
        let init = Initial {
            k2: 1.0 - 1e-12,
            ..Initial::paper()
        };
        let ev = evolve(&sat, &init, &[0.5, 1.0], &EvolveOptions::default()).unwrap();
        assert!(ev.samples[0].k2 < 1.0 - 1e-4 && ev.samples[1].k2 < ev.samples[0].k2);
    }
}

#[test]
fn implicit_adams_agrees_with_dop853_to_1e10() {
    let taus = [0.0, 0.5, 1.0, 2.0, 5.0];
    for sat in [Satellite::paper_case_1(), Satellite::paper_case_2()] {
        // The tolerances are local (per step). In the frozen mode the angle rates grow like 1/G
        // (G falls to ~0.05-0.1 by tau = 5) and Adams takes thousands of steps: measured global
        // errors of the angles there are ~1e3 rtol (case 2: 1.9e-9 at 1e-12, 1.5e-10 at 1e-13,
        // 1.5e-11 at 1e-14, against DOP853 results that agree among themselves to 5e-12), so
        // the frozen mode is cross-checked at rtol 1e-14.
        for (mode, rtol) in [
            (NuMode::Averaged, 1e-12),
            (NuMode::Frozen { nu0: 0.3 }, 1e-14),
        ] {
            let a = evolve(
                &sat,
                &Initial::paper(),
                &taus,
                &opts(Method::AdamsNewton, mode, rtol),
            )
            .unwrap();
            let p = evolve(
                &sat,
                &Initial::paper(),
                &taus,
                &opts(Method::AdamsPece, mode, rtol),
            )
            .unwrap();
            let r = evolve(
                &sat,
                &Initial::paper(),
                &taus,
                &opts(Method::Dop853, mode, 1e-14),
            )
            .unwrap();
            for ((x, y), z) in a.samples.iter().zip(&r.samples).zip(&p.samples) {
                for (u, v, w) in [
                    (x.g, y.g, z.g),
                    (x.t, y.t, z.t),
                    (x.k2, y.k2, z.k2),
                    (x.delta, y.delta, z.delta),
                    (x.lambda, y.lambda, z.lambda),
                ] {
                    let scale = v.abs().max(1.0);
                    assert!(
                        (u - v).abs() <= 1e-10 * scale,
                        "{mode:?} tau {}: adams {u} vs dop853 {v}",
                        x.tau
                    );
                    assert!(
                        (w - v).abs() <= 1e-10 * scale,
                        "{mode:?} tau {}: pece {w} vs dop853 {v}",
                        x.tau
                    );
                }
            }
        }
    }
}

#[test]
fn nu_modes_behave_as_stated() {
    let sat = Satellite::paper_case_1();
    let taus = [0.0, 1.0, 2.0];
    let av = evolve(
        &sat,
        &Initial::paper(),
        &taus,
        &opts(Method::AdamsNewton, NuMode::Averaged, 1e-11),
    )
    .unwrap();
    // averaged: delta constant, lambda' = 3 N* cos(delta) / (4 G)
    for s in &av.samples {
        assert_eq!(s.delta, Initial::paper().delta);
    }
    let s0 = av.samples[0];
    let lam_rate = 0.75 * n_star(&sat, s0.g, s0.t, s0.k2) * s0.delta.cos() / s0.g;
    let short = evolve(
        &sat,
        &Initial::paper(),
        &[1e-4],
        &opts(Method::Dop853, NuMode::Averaged, 1e-12),
    )
    .unwrap();
    assert!(
        ((short.samples[0].lambda - s0.lambda) / 1e-4 - lam_rate).abs() < 1e-3 * lam_rate.abs()
    );
    // frozen: delta moves
    let fr = evolve(
        &sat,
        &Initial::paper(),
        &taus,
        &opts(Method::AdamsNewton, NuMode::Frozen { nu0: 0.0 }, 1e-11),
    )
    .unwrap();
    assert!((fr.samples[2].delta - s0.delta).abs() > 1e-2);
    // G, T, k^2 do not depend on the nu mode
    for (a, b) in av.samples.iter().zip(&fr.samples) {
        assert!((a.g - b.g).abs() < 1e-10 && (a.k2 - b.k2).abs() < 1e-10);
    }
    // fast: for small eps the solution stays within O(eps) of the averaged one
    let eps = 1e-3;
    let fa = evolve(
        &sat,
        &Initial::paper(),
        &taus,
        &opts(Method::Dop853, NuMode::Fast { eps, nu0: 0.0 }, 1e-10),
    )
    .unwrap();
    for (a, b) in av.samples.iter().zip(&fa.samples) {
        assert!(
            (a.delta - b.delta).abs() < 5.0 * eps,
            "delta {} vs {}",
            a.delta,
            b.delta
        );
        assert!(
            (a.lambda - b.lambda).abs() < 5.0 * eps,
            "lambda {} vs {}",
            a.lambda,
            b.lambda
        );
    }
}

#[test]
fn invalid_inputs_are_rejected_with_the_field_named() {
    let sat = Satellite::paper_case_1();
    let o = EvolveOptions::default();
    let bad_k2 = Initial {
        k2: 1.5,
        ..Initial::paper()
    };
    assert!(matches!(
        evolve(&sat, &bad_k2, &[1.0], &o),
        Err(RotationError::Initial { field: "k2", .. })
    ));
    let bad_g = Initial {
        g: 0.0,
        ..Initial::paper()
    };
    assert!(matches!(
        evolve(&sat, &bad_g, &[1.0], &o),
        Err(RotationError::Initial { field: "G", .. })
    ));
    let fast = EvolveOptions {
        nu_mode: NuMode::Fast {
            eps: -1.0,
            nu0: 0.0,
        },
        ..o
    };
    assert!(matches!(
        evolve(&sat, &Initial::paper(), &[1.0], &fast),
        Err(RotationError::Initial { field: "eps", .. })
    ));
    assert!(matches!(
        Satellite::with_diagonal_drag([3.0, 3.0, 1.0], [1.0, 1.0, 1.0]),
        Err(RotationError::Inertia { .. })
    ));
    assert!(matches!(
        Satellite::with_diagonal_drag([3.0, 2.0, 1.0], [-1.0, 1.0, 1.0]),
        Err(RotationError::Drag { .. })
    ));
    assert!(matches!(
        evolve(&sat, &Initial::paper(), &[1.0, 0.5], &o),
        Err(RotationError::Ode(_))
    ));
}

mod random_satellites {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(24))]

        /// For any ordered body with positive diagonal drag: G and T fall strictly, k^2 stays
        /// in [0, 1], T stays on (5), and the sign of dk^2/dtau near 0 is that of -(3 + chi)/N.
        #[test]
        fn physical_invariants(a3 in 0.5f64..2.0, d1 in 0.05f64..2.0, d2 in 0.05f64..2.0,
                               i1 in 0.1f64..3.0, i2 in 0.1f64..3.0, i3 in 0.1f64..3.0,
                               k2 in 0.0f64..1.0, delta in 0.1f64..3.0) {
            let sat = Satellite::with_diagonal_drag([a3 + d1 + d2, a3 + d1, a3], [i1, i2, i3]).unwrap();
            let init = Initial { g: 1.0, k2, delta, lambda: 0.3 };
            let o = EvolveOptions { rtol: 1e-10, atol: 1e-16, ..EvolveOptions::default() };
            let ev = match evolve(&sat, &init, &[0.0, 0.25, 0.5, 0.75, 1.0], &o) {
                Ok(ev) => ev,
                Err(e) => return Err(TestCaseError::fail(e.to_string())),
            };
            if let Some(stop) = &ev.stop {
                // only possible when N < 0: k^2 = 1 then attracts
                prop_assert_eq!(stop.reason, StopReason::Separatrix);
                prop_assert!(sat.k2_coefficients().0 < 0.0);
                prop_assert!(dk2_dtau(&sat, 1.0 - 1e-9) > 0.0);
                return Ok(());
            }
            for w in ev.samples.windows(2) {
                prop_assert!(w[1].g < w[0].g && w[1].t < w[0].t);
            }
            for s in &ev.samples {
                prop_assert!((0.0..=1.0).contains(&s.k2));
                let t5 = sat.t_from_k2(s.g, s.k2);
                prop_assert!((s.t - t5).abs() <= 1e-7 * t5);
            }
            if let (Some(chi), Some(n)) = (sat.chi(), sat.n()) {
                let lin = -(3.0 + chi) / (2.0 * n);
                if lin.abs() > 1e-6 {
                    prop_assert_eq!(dk2_dtau(&sat, 1e-8).signum(), lin.signum());
                }
            }
        }
    }
}

#[test]
fn separatrix_is_reached_when_n_is_negative() {
    // I33 A1 < I11 A3 (N < 0): k^2 = 1 attracts and is reached in finite time.
    let sat = Satellite::with_diagonal_drag([1.8175, 1.7675, 1.7175], [2.48, 0.1, 0.1]).unwrap();
    assert!(sat.n().unwrap() < 0.0);
    assert!(dk2_dtau(&sat, 1.0 - 1e-9) > 0.0);
    let init = Initial {
        k2: 0.77,
        ..Initial::paper()
    };
    let taus: Vec<f64> = (0..=40).map(|i| 0.25 * i as f64).collect();
    let ev = evolve(&sat, &init, &taus, &EvolveOptions::default()).unwrap();
    let stop = ev.stop.expect("the separatrix is reached");
    assert_eq!(stop.reason, StopReason::Separatrix);
    assert!(stop.last_valid_tau > 0.0 && stop.last_valid.k2 < 1.0);
    // the samples end before the stop, and every one is below the separatrix
    assert!(ev.samples.len() < taus.len());
    assert!(ev
        .samples
        .iter()
        .all(|s| s.k2 < 1.0 && s.tau <= stop.last_valid_tau));
}
