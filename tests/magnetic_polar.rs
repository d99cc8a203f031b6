//! Tests of the polar orbit (`I = 90`): the geometric derivation of the force function (checked
//! against the paper's (1.2)-(1.3) in the orbit chart, then compared with the printed
//! (2.7)-(2.8) in the polar chart), the polar regimes, and their stability as the limit
//! `I -> 90` of the non-polar results (eigenvalues do not depend on the chart).

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use resultant_toolkit::interval::scalar::Dual;
use resultant_toolkit::interval::Interval;
use resultant_toolkit::magnetic::{
    characteristic, lyapunov, regime, LyapunovVerdict, System, Verdict,
};
use resultant_toolkit::magnetic::{
    geometric_force, geometric_parts, polar_characteristic, polar_integral, polar_jacobian,
    polar_lyapunov, polar_regime, polar_rhs, printed_polar_parts, Chart,
};
use resultant_toolkit::magnetic::{scaled_force, ModelParams};

fn params(si: f64, ci: f64, d: [f64; 4], eps: f64) -> ModelParams {
    ModelParams {
        sin_i: Interval::point(si),
        cos_i: Interval::point(ci),
        delta: d.map(Interval::point),
        eps: Interval::point(eps),
        a: Interval::point(1.0),
        omega0: Interval::point(1.0),
    }
}

fn grad5(f: &dyn Fn(&[Dual<f64, 5>; 5]) -> Dual<f64, 5>, ang: &[f64; 5]) -> [f64; 5] {
    let x: [Dual<f64, 5>; 5] = std::array::from_fn(|i| Dual::variable(ang[i], i));
    f(&x).d
}

#[test]
fn geometric_force_reproduces_the_papers_orbit_chart_formula() {
    // an independent derivation of (1.2)-(1.3) (with the corrected (A-C) term)
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    for _ in 0..200 {
        let i: f64 = rng.random_range(0.1..1.5);
        let d: [f64; 4] = std::array::from_fn(|_| rng.random_range(-3.0..3.0));
        let ang: [f64; 5] = std::array::from_fn(|_| rng.random_range(-3.0..3.0));
        let p = params(i.sin(), i.cos(), d, 0.01);
        let w_paper = scaled_force(&p, &ang);
        let w_geo = geometric_force(&p, &ang, Chart::Orbit);
        assert!(
            (w_paper - w_geo).abs() < 1e-12 * (1.0 + w_paper.abs()),
            "I={i} d={d:?} ang={ang:?}: paper {w_paper} vs geometric {w_geo}"
        );
    }
}

#[test]
fn printed_polar_formula_against_the_derivation() {
    // (2.7)-(2.8) at I = 90: J3 bracket as printed; J1 with the factor cos(phi) restored in its
    // second term; J2 is the J1 bracket at phi + pi/2 (as F2 is F1 at phi + pi/2 in (1.2)), not
    // the printed one.
    let p = params(1.0, 0.0, [0.0; 4], 0.01);
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let mut j2_off: f64 = 0.0;
    let mut gab_grad_off: f64 = 0.0;
    let mut gac_grad_off: f64 = 0.0;
    for _ in 0..100 {
        let ang: [f64; 5] = std::array::from_fn(|_| rng.random_range(-3.0..3.0));
        let g = geometric_parts(&p, &ang, Chart::Polar);
        let pr = printed_polar_parts(&ang);
        let [r1, s1, _t, k, f] = ang;
        assert!((g[2] - pr[2]).abs() < 1e-12, "J3: {} vs {}", g[2], pr[2]);
        let fix = 0.75 * (f.cos() - 1.0) * r1.cos() * k.sin() * s1.cos();
        assert!(
            (g[0] - (pr[0] + fix)).abs() < 1e-12,
            "J1: {} vs {}",
            g[0],
            pr[0]
        );
        let mut a2 = ang;
        a2[4] += std::f64::consts::FRAC_PI_2;
        let g_shift = geometric_parts(&p, &a2, Chart::Polar);
        assert!((g[1] - g_shift[0]).abs() < 1e-12);
        j2_off = j2_off.max((g[1] - pr[1]).abs());
        // (A-B) brace: the term 2 cos(Sigma1) sin(phi) sin(kappa) lacks the factor cos(2 rho1);
        // with it the printed brace equals the derived one exactly (no constant offset)
        let t = _t;
        let fix_ab =
            t.sin() * f.cos() * 2.0 * s1.cos() * f.sin() * k.sin() * ((2.0 * r1).cos() - 1.0);
        assert!(
            (g[3] - (pr[3] + fix_ab)).abs() < 1e-12,
            "G_AB: {} vs {}",
            g[3],
            pr[3]
        );
        assert!((g[4] - pr[4]).abs() < 1e-12, "G_AC: {} vs {}", g[4], pr[4]);
        // the gravity brackets: compare gradients (constants do not matter)
        let fg = |k: usize| {
            move |x: &[Dual<f64, 5>; 5]| {
                geometric_parts(&params(1.0, 0.0, [0.0; 4], 0.01), x, Chart::Polar)[k].clone()
            }
        };
        let fp = |k: usize| move |x: &[Dual<f64, 5>; 5]| printed_polar_parts(x)[k].clone();
        for (kk, off) in [(3usize, &mut gab_grad_off), (4, &mut gac_grad_off)] {
            let a = grad5(&fg(kk), &ang);
            let b = grad5(&fp(kk), &ang);
            for m in 0..5 {
                *off = off.max((a[m] - b[m]).abs());
            }
        }
    }
    eprintln!("printed J2 off by up to {j2_off}; G_AB gradient off by {gab_grad_off}; G_AC gradient off by {gac_grad_off}");
    assert!(j2_off > 0.1, "the printed J2 bracket is garbled");
    assert!(
        gab_grad_off > 0.1,
        "the printed (A-B) brace differs before the correction"
    );
    assert!(gac_grad_off < 1e-12);
}

#[test]
fn polar_regimes_are_equilibria_iff_delta2_and_delta3_vanish() {
    for sys in [System::S23, System::S25, System::S26] {
        for (d1, d4) in [(0.5, -2.0), (-1.5, 3.0), (0.0, 0.0)] {
            for eps in [0.01, -0.01] {
                let r = polar_regime(sys, 0.0, d1, d4, eps).unwrap();
                let f = polar_rhs(&r.params(), &r.state);
                for (k, fk) in f.iter().enumerate() {
                    assert!(
                        fk.contains_zero() && fk.mag() < 1e-12,
                        "{sys}: rhs[{k}] = {fk}"
                    );
                }
                // with delta3 != 0 (phi0 = 0) or delta2 != 0 (phi0 = pi/2) it is no equilibrium
                let mut prm = r.params();
                if sys.phi_n_pi() {
                    prm.delta[2] = Interval::point(1.0);
                } else {
                    prm.delta[1] = Interval::point(1.0);
                }
                let f = polar_rhs(&prm, &r.state);
                assert!(f.iter().any(|fk| !fk.contains_zero()), "{sys}");
            }
        }
        assert!(polar_regime(sys, 1.0, 0.0, 0.0, 0.01).is_err());
    }
}

#[test]
fn polar_jacobian_matches_finite_differences() {
    let r = polar_regime(System::S23, 0.0, 0.7, -1.2, 0.02).unwrap();
    let p = r.params();
    let x0: [f64; 6] = r.state.map(|v| v.mid());
    let j = polar_jacobian(&p, &x0);
    let e = 1e-6;
    for c in 0..6 {
        let mut a = x0;
        a[c] += e;
        let mut b = x0;
        b[c] -= e;
        let (fa, fb) = (polar_rhs(&p, &a), polar_rhs(&p, &b));
        for rr in 0..6 {
            let fd = (fa[rr] - fb[rr]) / (2.0 * e);
            assert!(
                (j[rr][c] - fd).abs() < 1e-7,
                "J[{rr}][{c}] {} vs {fd}",
                j[rr][c]
            );
        }
    }
}

#[test]
fn polar_stability_is_the_limit_of_the_non_polar_results() {
    // the eigenvalues do not depend on the chart and vary continuously with I: the A_i of the
    // non-polar regime at I = 90 - h tend to those of the polar regime with the same delta1,
    // delta4 (the error is O(h)), and the verdicts agree where both are decided.
    let mut compared = 0;
    for sys in [System::S23, System::S25, System::S26] {
        for eps in [0.01, -0.01] {
            let mut errs = Vec::new();
            for h in [0.2, 0.02] {
                let Ok(r) = regime(sys, 90.0 - h, 0.0, eps) else {
                    continue;
                };
                let cp = characteristic(&r).unwrap();
                let pr = polar_regime(sys, 0.0, r.delta1().mid(), r.delta4().mid(), eps).unwrap();
                let pc = polar_characteristic(&pr).unwrap();
                let rel = (0..3)
                    .map(|k| (cp.a[k].mid() - pc.a[k].mid()).abs() / pc.a[k].mag().max(1e-300))
                    .fold(0.0f64, f64::max);
                errs.push(rel);
                let decided = |v: &Verdict| !matches!(v, Verdict::Undecided(_));
                if decided(&cp.verdict) && decided(&pc.verdict) && h < 0.1 {
                    assert_eq!(cp.verdict.label(), pc.verdict.label(), "{sys} eps={eps}");
                    compared += 1;
                }
            }
            assert_eq!(errs.len(), 2, "{sys} eps={eps}");
            assert!(errs[1] < 0.05, "{sys} eps={eps}: {errs:?}");
            assert!(errs[1] < errs[0] / 3.0, "{sys} eps={eps}: {errs:?}");
        }
    }
    assert!(compared >= 3);
}

#[test]
fn polar_lyapunov_verdict_is_the_limit_and_consistent_with_the_linear_one() {
    // the regime is a critical point of the polar-chart integral (1.5)
    let r = polar_regime(System::S25, 0.0, 2.0, -0.5, 0.01).unwrap();
    let xd: [Dual<Interval, 6>; 6] = std::array::from_fn(|i| Dual::variable(r.state[i], i));
    for (k, g) in polar_integral(&r.params(), &xd).d.iter().enumerate() {
        assert!(g.contains_zero() && g.mag() < 1e-12, "dH/dx{k} = {g}");
    }
    // definiteness of the Hessian at a critical point does not depend on the chart: near the
    // pole the non-polar verdict equals the polar one with the same delta1, delta4
    let mut compared = 0;
    for sys in [System::S23, System::S25, System::S26] {
        for eps in [0.01, -0.01] {
            let Ok(r) = regime(sys, 89.98, 0.0, eps) else {
                continue;
            };
            let near = lyapunov(&r).unwrap().verdict;
            let pr = polar_regime(sys, 0.0, r.delta1().mid(), r.delta4().mid(), eps).unwrap();
            let at = polar_lyapunov(&pr).verdict;
            if !matches!(near, LyapunovVerdict::Undecided(_))
                && !matches!(at, LyapunovVerdict::Undecided(_))
            {
                assert_eq!(near.label(), at.label(), "{sys} eps={eps}");
                compared += 1;
            }
        }
        // a definite integral forbids a certified linear instability
        for d1 in [-2.0, 0.5, 2.0] {
            for d4 in [-2.0, 0.5] {
                for eps in [0.01, -0.01] {
                    let pr = polar_regime(sys, 0.0, d1, d4, eps).unwrap();
                    if matches!(polar_lyapunov(&pr).verdict, LyapunovVerdict::Stable(_)) {
                        let pc = polar_characteristic(&pr).unwrap();
                        assert!(
                            !matches!(pc.verdict, Verdict::Unstable(_)),
                            "{sys} {d1} {d4}"
                        );
                    }
                }
            }
        }
    }
    assert!(compared >= 3, "{compared}");
}
