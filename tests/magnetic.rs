//! Tests of paper 001 (magnetic): geometry, force function and its derivatives, regimes,
//! characteristic polynomial, stability verdicts, resonance parameter.
//!
//! Independent checks used: finite differences (cross-check of the dual-number derivatives
//! only), the printed systems vs the conditions derived from the force function, the integral
//! (1.5) vs the equations (1.4), Faddeev-LeVerrier on the full 6x6 Jacobian vs the block formula,
//! planted-root cubics.

use proptest::prelude::*;
use resultant_toolkit::interval::scalar::Dual;
use resultant_toolkit::interval::Interval;
use resultant_toolkit::magnetic::{
    angles_of, integral, jacobian, rhs, scaled_force, scaled_force_gradient, scaled_force_hessian,
    ModelParams,
};
use resultant_toolkit::magnetic::{beta, resonance_width};
use resultant_toolkit::magnetic::{
    characteristic, coefficients_from_blocks, condition_3_2, cubic_discriminant, decide_cubic,
    paper_a, paper_coefficients, Verdict, X_IDX, Y_IDX,
};
use resultant_toolkit::magnetic::{
    derived_system, leading_order_regime, polar_regime_exists, printed_system, regime,
    regime_angles, System,
};
use resultant_toolkit::magnetic::{geometry, nu, tan_nu_printed};

fn pt(x: f64) -> Interval {
    Interval::point(x)
}

fn params_f(si: f64, d: [f64; 4], eps: f64) -> ModelParams {
    ModelParams {
        sin_i: pt(si),
        cos_i: pt((1.0 - si * si).sqrt()),
        delta: d.map(pt),
        eps: pt(eps),
        a: pt(1.0),
        omega0: pt(1.0),
    }
}

/// (2.4) needs |delta1| ~ 10^3: only eps a thousand times smaller give a physical body.
fn eps_for(sys: System, eps: f64) -> f64 {
    if sys == System::S24 {
        eps * 1e-3
    } else {
        eps
    }
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + a.abs().max(b.abs()))
}

#[test]
fn nu_atan_form_agrees_with_printed_tangent_form() {
    for k in 1..90 {
        let i = k as f64;
        let n = nu(i).unwrap();
        let t = tan_nu_printed(i).unwrap();
        assert!(n.tan().intersects(&t), "I = {i}: {} vs {}", n.tan(), t);
        // nu > I on (0, 90): rho0 > 0, and nu < 90 deg
        let g = geometry(i).unwrap();
        assert!(g.rho0.is_positive() && g.nu.hi() < std::f64::consts::FRAC_PI_2);
    }
    // hand value: nu(45) = (45 + atan 2)/2 deg
    let n45 = nu(45.0).unwrap().mid().to_degrees();
    assert!((n45 - (45.0 + 2f64.atan().to_degrees()) / 2.0).abs() < 1e-12);
    assert!(nu(0.0).is_err() && nu(90.0).is_err() && nu(f64::NAN).is_err());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Dual-number gradient and Hessian of W against central finite differences (cross-check).
    #[test]
    fn force_derivatives_match_finite_differences(
        si in 0.1f64..0.99, d1 in -3.0f64..3.0, d2 in -5.0f64..5.0, d3 in -5.0f64..5.0,
        d4 in -5.0f64..5.0, ang in prop::array::uniform5(0.2f64..2.9),
    ) {
        let p = params_f(si, [d1, d2, d3, d4], 0.01);
        let (_, g) = scaled_force_gradient(&p, &ang);
        let h = scaled_force_hessian(&p, &ang);
        let e = 1e-5;
        for i in 0..5 {
            let mut a = ang; a[i] += e;
            let mut b = ang; b[i] -= e;
            let fd = (scaled_force(&p, &a) - scaled_force(&p, &b)) / (2.0 * e);
            prop_assert!(close(g[i], fd, 1e-7), "grad {i}: {} vs {}", g[i], fd);
            let (_, ga) = scaled_force_gradient(&p, &a);
            let (_, gb) = scaled_force_gradient(&p, &b);
            for j in 0..5 {
                let fdh = (ga[j] - gb[j]) / (2.0 * e);
                prop_assert!(close(h[i][j], fdh, 1e-6), "hess {i}{j}");
                prop_assert!(close(h[i][j], h[j][i], 1e-13));
            }
        }
    }

    /// (1.5) is an integral of (1.4): its derivative along the flow vanishes.
    #[test]
    fn integral_is_conserved_by_the_equations(
        si in 0.1f64..0.99, d1 in -3.0f64..3.0, d2 in -5.0f64..5.0, d3 in -5.0f64..5.0,
        d4 in -5.0f64..5.0, eps in -0.2f64..0.2, ang in prop::array::uniform5(0.2f64..2.9),
        l in 1.5f64..2.5,
    ) {
        let p = params_f(si, [d1, d2, d3, d4], eps);
        let x = [ang[0], ang[1], l, ang[2], ang[3], ang[4]];
        let f = rhs(&p, &x);
        let xd: [Dual<f64, 6>; 6] = std::array::from_fn(|i| Dual::variable(x[i], i));
        let h = integral(&p, &xd);
        let dot: f64 = (0..6).map(|i| h.d[i] * f[i]).sum();
        let scale: f64 = (0..6).map(|i| (h.d[i] * f[i]).abs()).sum::<f64>() + 1e-300;
        prop_assert!(dot.abs() <= 1e-12 * scale.max(1e-3), "dH/dt = {dot}, scale {scale}");
    }
}

#[test]
fn printed_systems_are_the_conditions_derived_from_the_force_function() {
    for sys in System::ALL {
        // type 1: both printed equations equal the derived ones; type 2: the second has the
        // opposite overall sign (an equation = 0 may be negated).
        let s2 = if sys.regime_type() == 1 { 1.0 } else { -1.0 };
        for k in 1..18 {
            let g = geometry(5.0 * k as f64 - 1.5).unwrap();
            let pr = printed_system(sys, &g);
            let de = derived_system(sys, &g);
            for (e, s) in [(0usize, 1.0), (1, s2)] {
                for c in 0..4 {
                    let d = pr[e][c] - de[e][c].scale(s);
                    assert!(
                        d.mag() < 1e-12,
                        "{sys} eq {e} coef {c}: {} vs {}",
                        pr[e][c],
                        de[e][c]
                    );
                }
            }
        }
    }
    // (2.5): as printed, its first equation has no delta1 term ("delta4" twice); the derived
    // delta1 coefficient is not zero, so the first "delta4" must be delta1.
    let g = geometry(40.0).unwrap();
    assert!(derived_system(System::S25, &g)[0][0].mag() > 0.1);
}

#[test]
fn leading_order_regimes_solve_the_derived_conditions() {
    for sys in System::ALL {
        for p in [-10.0, -5.0, 0.0, 5.0, 10.0] {
            for i in [10.0, 30.0, 45.0, 60.0, 80.0] {
                let r = leading_order_regime(sys, i, p).unwrap();
                let g = r.geometry;
                let de = derived_system(sys, &g);
                for eq in &de {
                    let v = eq[0] * r.delta1() + eq[1] * r.delta4() + eq[2] * pt(p) + eq[3];
                    let size = 1.0 + r.delta1().mag() + r.delta4().mag() + p.abs();
                    assert!(
                        v.contains_zero() && v.mag() < 1e-12 * size * size,
                        "{sys} p={p} I={i}: {v}"
                    );
                }
                // the regime angles are critical in Sigma, kappa, phi (symmetry)
                let (_, grad) = scaled_force_gradient(&r.params(), &regime_angles(sys, &g));
                let size = 1.0 + r.delta1().mag() + r.delta4().mag() + p.abs();
                for k in [1usize, 3, 4] {
                    assert!(
                        grad[k].contains_zero() && grad[k].mag() < 1e-12 * size,
                        "{}",
                        grad[k]
                    );
                }
            }
        }
    }
}

#[test]
fn exact_regimes_make_every_right_hand_side_vanish() {
    for sys in System::ALL {
        for p in [-10.0, 0.0, 5.0] {
            for i in [20.0, 50.0, 75.0] {
                // (2.4) needs |delta1| ~ 10^3: only tiny eps give a physical body
                let epss = if sys == System::S24 {
                    [1e-5, -1e-5, 1e-6]
                } else {
                    [0.01, -0.01, 0.001]
                };
                for eps in epss {
                    let r = regime(sys, i, p, eps).unwrap();
                    let size = 1.0 + r.delta1().mag() + r.delta4().mag();
                    let f = rhs(&r.params(), &r.state);
                    for (k, fk) in f.iter().enumerate() {
                        assert!(
                            fk.contains_zero(),
                            "{sys} p={p} I={i} eps={eps}: rhs[{k}] = {fk}"
                        );
                        assert!(
                            fk.mag() < 1e-10 * size,
                            "{sys} p={p} I={i} eps={eps}: wide rhs[{k}] = {fk}"
                        );
                    }
                    assert!(
                        r.delta1().width() < 1e-7 * size,
                        "{sys} p={p} I={i} eps={eps}: {}",
                        r.delta1()
                    );
                    // L0 from (2.1) close to 2 omega0 A
                    assert!((r.l0().mid() - 2.0).abs() < 4.0 * eps.abs() * size);
                }
            }
        }
    }
}

#[test]
fn exact_regime_tends_to_the_leading_order_regime() {
    for sys in System::ALL {
        let lead = leading_order_regime(sys, 50.0, 5.0).unwrap();
        let mut last = f64::INFINITY;
        for eps in [1e-2, 1e-3, 1e-4].map(|e| eps_for(sys, e)) {
            let r = regime(sys, 50.0, 5.0, eps).unwrap();
            let d = (r.delta1().mid() - lead.delta1().mid()).abs()
                + (r.delta4().mid() - lead.delta4().mid()).abs();
            let size = 1.0 + lead.delta1().mag() + lead.delta4().mag();
            assert!(d < 10.0 * size * size * eps, "{sys} eps {eps}: shift {d}");
            assert!(d < last);
            last = d;
        }
    }
}

#[test]
fn jacobian_has_the_reversible_block_structure_and_paper_entries() {
    for sys in System::ALL {
        let r = regime(sys, 55.0, -5.0, eps_for(sys, -0.01)).unwrap();
        let j = jacobian(&r.params(), &r.state);
        for blk in [X_IDX, Y_IDX] {
            for &a in &blk {
                for &b in &blk {
                    assert!(
                        j[a][b].contains_zero() && j[a][b].mag() < 1e-9,
                        "{sys} J[{a}][{b}]"
                    );
                }
            }
        }
        // the paper's a_i from their printed definitions are the entries of M and N
        let a = paper_a(&r);
        let m_idx = [[1, 2, 3], [6, 7, 8], [15, 16, 17]];
        let n_idx = [[4, 5, 0], [9, 10, 11], [12, 13, 14]];
        for rr in 0..3 {
            for cc in 0..3 {
                let jm = j[X_IDX[rr]][Y_IDX[cc]];
                let am = a[m_idx[rr][cc] - 1];
                assert!(
                    jm.intersects(&am),
                    "{sys} M[{rr}][{cc}]: {jm} vs a{}={am}",
                    m_idx[rr][cc]
                );
                let jn = j[Y_IDX[rr]][X_IDX[cc]];
                if n_idx[rr][cc] == 0 {
                    assert!(jn.contains_zero());
                } else {
                    let an = a[n_idx[rr][cc] - 1];
                    assert!(jn.intersects(&an), "{sys} N[{rr}][{cc}]");
                }
            }
        }
    }
}

#[test]
fn jacobian_matches_finite_differences_of_the_equations() {
    let r = regime(System::S23, 40.0, 5.0, 0.02).unwrap();
    let p = r.params();
    let x0: [f64; 6] = r.state.map(|v| v.mid());
    let j = jacobian(&p, &x0);
    let e = 1e-6;
    for c in 0..6 {
        let mut a = x0;
        a[c] += e;
        let mut b = x0;
        b[c] -= e;
        let (fa, fb) = (rhs(&p, &a), rhs(&p, &b));
        for rr in 0..6 {
            let fd = (fa[rr] - fb[rr]) / (2.0 * e);
            assert!(
                (j[rr][c] - fd).abs() < 1e-7,
                "J[{rr}][{c}] = {} vs {fd}",
                j[rr][c]
            );
        }
    }
}

/// Characteristic polynomial of a 6x6 matrix by Faddeev-LeVerrier (f64): coefficients c[k] of
/// lambda^(6-k).
fn faddeev_leverrier(a: &[[f64; 6]; 6]) -> [f64; 7] {
    let mut c = [0.0; 7];
    c[0] = 1.0;
    let mut m = [[0.0; 6]; 6];
    for k in 1..=6 {
        // M_k = A M_{k-1} + c_{k-1} I ; c_k = -tr(A M_k)/k
        let mut nm = [[0.0; 6]; 6];
        for i in 0..6 {
            for jj in 0..6 {
                nm[i][jj] = (0..6).map(|t| a[i][t] * m[t][jj]).sum::<f64>();
            }
            nm[i][i] += c[k - 1];
        }
        m = nm;
        let tr: f64 = (0..6)
            .map(|i| (0..6).map(|t| a[i][t] * m[t][i]).sum::<f64>())
            .sum();
        c[k] = -tr / k as f64;
    }
    c
}

#[test]
fn block_coefficients_agree_with_the_full_characteristic_polynomial() {
    for sys in System::ALL {
        let eps = if sys == System::S24 { 1e-5 } else { 0.01 };
        let r = regime(sys, 35.0, 10.0, eps).unwrap();
        let cp = characteristic(&r).unwrap();
        let j = jacobian(&r.params(), &r.state.map(|v| v.mid()));
        let c = faddeev_leverrier(&j);
        let norm = j.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
        // odd coefficients vanish (relative to the size of their terms), even ones are A_i
        for k in [1usize, 3, 5] {
            assert!(
                c[k].abs() < 1e-12 * norm.powi(k as i32),
                "{sys}: c{k} = {}",
                c[k]
            );
        }
        for (k, ai) in [(2usize, 0usize), (4, 1), (6, 2)] {
            assert!(
                close(c[k], cp.a[ai].mid(), 1e-6),
                "{sys}: lambda^{} coefficient {} vs A{} = {}",
                6 - k,
                c[k],
                ai + 1,
                cp.a[ai]
            );
        }
    }
}

#[test]
fn printed_coefficients_are_the_leading_order_and_a3_needs_the_correction() {
    // algebraic identity: the corrected printed A_i are the terms linear in a11 of the
    // coefficients with a9 = a10 = a14 = 0 (all of A3; the leading order in eps)
    let mut seed = 12345u64;
    let mut rnd = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    for _ in 0..50 {
        let a: [Interval; 17] = std::array::from_fn(|_| pt(rnd()));
        let z = pt(0.0);
        let m = [
            [a[0], a[1], a[2]],
            [a[5], a[6], a[7]],
            [a[14], a[15], a[16]],
        ];
        let n = [[a[3], a[4], z], [z, z, a[10]], [a[11], a[12], z]];
        let exact = coefficients_from_blocks(&m, &n);
        // the part of each coefficient that is free of a11 (a11 ~ 1/A is the only O(1) entry)
        let n0 = [[a[3], a[4], z], [z, z, z], [a[11], a[12], z]];
        let free = coefficients_from_blocks(&m, &n0);
        let printed = paper_coefficients(&a, true);
        let misprinted = paper_coefficients(&a, false);
        for k in 0..3 {
            assert!(
                (exact[k] - free[k] - printed[k]).mag() < 1e-12,
                "A{}",
                k + 1
            );
        }
        assert!(free[2].mag() < 1e-15);
        assert!((exact[2] - misprinted[2]).mag() > 1e-6);
    }
    // at a regime: the full coefficients agree with the printed ones to relative O(eps)
    for sys in System::ALL {
        let scale = if sys == System::S24 { 1e-3 } else { 1.0 };
        for eps in [1e-3 * scale, -1e-4 * scale] {
            let r = regime(sys, 50.0, -5.0, eps).unwrap();
            // the expansion parameter is eps times the size of the deltas
            let size = eps.abs() * (1.0 + r.delta1().mag() + r.delta4().mag());
            let cp = characteristic(&r).unwrap();
            let a = paper_a(&r);
            let pc = paper_coefficients(&a, true);
            let bad = paper_coefficients(&a, false);
            for (k, (full, printed)) in cp.a.iter().zip(pc.iter()).enumerate() {
                let rel = ((*full - *printed).mag()) / full.mag();
                assert!(
                    rel < 50.0 * size,
                    "{sys} eps {eps} A{}: rel {rel} size {size}",
                    k + 1
                );
            }
            let rel_bad = (cp.a[2] - bad[2]).mag() / cp.a[2].mag();
            assert!(
                rel_bad > 0.1,
                "{sys}: misprinted A3 should be far off, rel {rel_bad}"
            );
        }
    }
}

#[test]
fn cubic_verdicts_and_the_counter_examples_to_3_2() {
    let c = |a: f64, b: f64, d: f64| (pt(a), pt(b), pt(d));
    // (6, 11, 6) = (mu+1)(mu+2)(mu+3): stable, (3.2) fails (121 < 144)
    let (a1, a2, a3) = c(6.0, 11.0, 6.0);
    assert_eq!(decide_cubic(a1, a2, a3), Verdict::Stable);
    assert_eq!(condition_3_2(a1, a2, a3), Some(false));
    // (1, 1, 0.2): (3.2) holds (1 > 0.8) but the discriminant is -1.28 < 0: unstable
    let (a1, a2, a3) = (pt(1.0), pt(1.0), Interval::ratio(1, 5));
    assert!(matches!(decide_cubic(a1, a2, a3), Verdict::Unstable(_)));
    assert_eq!(condition_3_2(a1, a2, a3), Some(true));
    let d = cubic_discriminant(a1, a2, a3);
    assert!(d.contains(-1.28) || (d.mid() + 1.28).abs() < 1e-12);
    // a double root (mu+1)^2 (mu+2): the boundary, undecided
    let (a1, a2, a3) = c(4.0, 5.0, 2.0);
    assert!(matches!(decide_cubic(a1, a2, a3), Verdict::Undecided(_)));
    // a positive root (mu-1)(mu+2)(mu+3) = mu^3 + 4 mu^2 + mu - 6
    let (a1, a2, a3) = c(4.0, 1.0, -6.0);
    assert!(matches!(decide_cubic(a1, a2, a3), Verdict::Unstable(_)));
    // mu = 0 root: mu (mu+1)(mu+2): undecided (lambda = 0 double)
    let (a1, a2, a3) = c(3.0, 2.0, 0.0);
    assert!(matches!(decide_cubic(a1, a2, a3), Verdict::Undecided(_)));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// Planted roots: the verdict matches the roots we planted (never a wrong certified answer).
    #[test]
    fn cubic_verdict_matches_planted_roots(
        r in prop::array::uniform3(-5.0f64..5.0), complex in any::<bool>(), im in 0.01f64..3.0,
    ) {
        // roots r0, r1, r2 (real) or r0, r1 +- i im
        let (a1, a2, a3, stable) = if complex {
            let (x, y) = (r[1], im);
            let s = 2.0 * x; let q = x * x + y * y;
            (-(r[0] + s), r[0] * s + q, -(r[0] * q), false)
        } else {
            let (x, y, z) = (r[0], r[1], r[2]);
            let distinct = (x - y).abs() > 1e-6 && (y - z).abs() > 1e-6 && (x - z).abs() > 1e-6;
            prop_assume!(distinct);
            (-(x + y + z), x * y + y * z + x * z, -(x * y * z), x < 0.0 && y < 0.0 && z < 0.0)
        };
        // widen the float coefficients slightly: the planted cubic lies inside the enclosures
        let w = |v: f64| Interval::new(v - 1e-12 * (1.0 + v.abs()), v + 1e-12 * (1.0 + v.abs())).unwrap();
        match decide_cubic(w(a1), w(a2), w(a3)) {
            Verdict::Stable => prop_assert!(stable),
            Verdict::Unstable(_) => prop_assert!(!stable),
            Verdict::Undecided(_) => {}
        }
    }
}

#[test]
fn beta_is_the_kappa_harmonic_of_the_force_function() {
    for sys in System::ALL {
        for p in [-10.0, 5.0] {
            let r = leading_order_regime(sys, 48.0, p).unwrap();
            let b = beta(&r).mid();
            let prm = r.params();
            let ang0 = regime_angles(sys, &r.geometry).map(|v| v.mid());
            for k in 0..8 {
                let mut ang = ang0;
                ang[3] = 0.7 * k as f64;
                let (_, g) = scaled_force_gradient(&prm, &ang);
                // W_kappa = (beta/2) cos kappa along kappa
                assert!(
                    (g[3] - 0.5 * b * ang[3].cos()).abs() < 1e-12 * (1.0 + b.abs()),
                    "{sys} p={p}: W_kappa {} vs beta/2 cos = {}",
                    g[3],
                    0.5 * b * ang[3].cos()
                );
            }
            if sys.phi_n_pi() && p != 0.0 {
                // the printed formula has delta2 (= 0 here) in place of delta3: it would differ
                let g = r.geometry;
                let printed = (1.0 + g.rho0.mid().cos())
                    * (2.0
                        * g.rho0.mid().sin()
                        * (r.delta1().mid() - 1.0)
                        * (2.0 * g.nu.mid()).sin()
                        + 3.0 * (0.0 - r.delta4().mid() * g.nu.mid().sin()) * g.sin_i.mid());
                assert!((printed - b).abs() > 1e-3);
            }
        }
    }
    // width: omega0 A sqrt(3 |C - A| |beta| / A)
    let w = resonance_width(pt(2.0), -0.01);
    assert!(w.contains((0.06f64).sqrt()) || (w.mid() - 0.06f64.sqrt()).abs() < 1e-15);
}

#[test]
fn polar_orbit_regimes_need_delta2_and_delta3_zero() {
    // At I = 90 deg: nu = 90 deg, rho0 = 0, theta0 = 90 deg. With delta2 = delta3 = 0 the
    // force function is critical at the regime for any delta1, delta4 (in all directions of the
    // vector L: rho at every Sigma, and theta, kappa, phi); with delta3 != 0 it is not.
    for sys in System::ALL {
        assert!(polar_regime_exists(sys, 0.0).is_ok());
        assert!(polar_regime_exists(sys, 1.0).is_err());
        for (d1, d4) in [(0.3, -2.0), (-1.5, 4.0)] {
            for &(d2, d3, ok) in &[(0.0, 0.0, true), (0.0, 1.0, false), (1.0, 0.0, false)] {
                let prm = ModelParams {
                    sin_i: pt(1.0),
                    cos_i: pt(0.0),
                    delta: [pt(d1), pt(d2), pt(d3), pt(d4)],
                    eps: pt(0.01),
                    a: pt(1.0),
                    omega0: pt(1.0),
                };
                let kappa0 = if sys.regime_type() == 1 {
                    3.0 * std::f64::consts::FRAC_PI_2
                } else {
                    std::f64::consts::FRAC_PI_2
                };
                let phi0 = if sys.phi_n_pi() {
                    0.0
                } else {
                    std::f64::consts::FRAC_PI_2
                };
                let mut worst: f64 = 0.0;
                for s in 0..6 {
                    // at rho = 0 only kappa + Sigma matters; move Sigma and kappa oppositely
                    let sig = 3.0 * std::f64::consts::FRAC_PI_2 + 0.4 * s as f64;
                    let ka = kappa0 - 0.4 * s as f64;
                    let ang = [0.0, sig, std::f64::consts::FRAC_PI_2, ka, phi0];
                    let (_, g) = scaled_force_gradient(&prm, &ang);
                    if s == 0 {
                        worst = worst.max(g[2].abs()).max(g[3].abs()).max(g[4].abs());
                    }
                    worst = worst.max(g[0].abs());
                }
                if ok {
                    assert!(worst < 1e-12, "{sys} d=({d1},{d2},{d3},{d4}): {worst}");
                } else if (sys.phi_n_pi() && d3 != 0.0) || (!sys.phi_n_pi() && d2 != 0.0) {
                    assert!(
                        worst > 1e-3,
                        "{sys} d=({d1},{d2},{d3},{d4}) should not be critical"
                    );
                }
            }
        }
    }
    // the f64 model value at the polar regime is finite
    let prm = params_f(1.0, [0.1, 0.0, 0.0, 1.0], 0.01);
    assert!(scaled_force(&prm, &[0.0, 4.7, 1.57, 4.7, 0.0]).is_finite());
    let _ = angles_of(&[0.0f64; 6]);
}
