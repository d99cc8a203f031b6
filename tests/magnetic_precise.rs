//! Tests of the 256-bit re-evaluation (stability-interval ends pinned to 1e-8 degrees) and of
//! the Lyapunov verdict by the integral (1.5) (Sylvester's criterion).
//!
//! Independent checks: f64 libm values and identities for the fixed-point elementary functions;
//! the double-precision path where it decides (the two precisions must agree); finite
//! differences of (1.5) for its Hessian; Jacobi eigenvalues for Sylvester's criterion, on planted
//! matrices and at regimes; random sampling of the quadratic form; the linear verdict (a
//! definite integral forces spectral stability).

#![allow(clippy::needless_range_loop)] // index-style linear algebra reads as the formulas

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use resultant_toolkit::interval::fixed::Fx;
use resultant_toolkit::interval::scalar::{Dual, Scalar};
use resultant_toolkit::interval::Interval;
use resultant_toolkit::magnetic::{
    characteristic, lyapunov, precise_characteristic, regime, sylvester, Definiteness,
    LyapunovVerdict, System, Verdict,
};
use resultant_toolkit::magnetic::{
    classify, stability_intervals, Criterion, End, IntervalOptions, PointClass,
};
use resultant_toolkit::magnetic::{integral, integral_hessian};

#[test]
fn fixed_point_elementary_functions_are_tight_enclosures() {
    let pi = Fx::pi();
    assert!(pi.value_interval().contains(std::f64::consts::PI));
    assert!(pi.width_log2() < -250.0);
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for _ in 0..40 {
        let x: f64 = rng.random_range(-15.0..15.0);
        let (s, c) = Fx::cst(x).sin_cos();
        // f64 libm is within a few ulps; the enclosure must be within that of it
        assert!((s.value_interval().mid() - x.sin()).abs() < 1e-15);
        assert!((c.value_interval().mid() - x.cos()).abs() < 1e-15);
        let one = s.sq() + c.sq() - Fx::cst(1.0);
        assert!(one.contains_zero() && one.width_log2() < -240.0, "{x}");
        // atan(tan y) = y for |y| < pi/2
        let y = Fx::cst(x / 10.0);
        let (sy, cy) = y.sin_cos();
        let back = (sy / cy).atan() - y;
        assert!(back.contains_zero() && back.width_log2() < -240.0, "{x}");
    }
    // atan(1) = pi/4, atan of a large argument is near pi/2
    let d = Fx::cst(1.0).atan() * Fx::cst(4.0) - Fx::pi();
    assert!(d.contains_zero() && d.width_log2() < -240.0);
    let big = Fx::cst(1e6).atan();
    assert!((big.value_interval().mid() - 1e6f64.atan()).abs() < 1e-15);
    // division by an interval containing zero is invalid and never has a sign
    let bad = Fx::cst(1.0) / (Fx::cst(1.0) - Fx::cst(1.0));
    assert!(!bad.is_valid() && bad.sign().is_none());
    assert!((bad * Fx::cst(0.0)).sign().is_none());
}

#[test]
fn precise_and_double_paths_agree_where_both_decide() {
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let mut compared = 0;
    for sys in [System::S23, System::S25, System::S26] {
        for _ in 0..3 {
            let i: f64 = rng.random_range(5.0..85.0);
            let p = [-10.0, -5.0, 0.0, 5.0, 10.0][rng.random_range(0..5)];
            let eps = if rng.random_bool(0.5) { 0.01 } else { -0.01 };
            let Ok(r) = regime(sys, i, p, eps) else {
                continue;
            };
            let cp = characteristic(&r).unwrap();
            let pc = precise_characteristic(sys, i, p, eps).unwrap();
            for k in 0..3 {
                assert!(
                    cp.a[k].intersects(&pc.a[k]),
                    "{sys} I={i} p={p}: A{}",
                    k + 1
                );
                // the 256-bit enclosure is far tighter
                assert!(pc.a[k].width() <= cp.a[k].width());
            }
            assert!(pc.delta1.intersects(&r.delta1()));
            assert!(
                pc.delta1_width_log2 < -150.0,
                "delta1 width 2^{}",
                pc.delta1_width_log2
            );
            if !matches!(cp.verdict, Verdict::Undecided(_)) {
                assert_eq!(cp.verdict.label(), pc.verdict.label(), "{sys} I={i} p={p}");
                compared += 1;
            }
        }
    }
    assert!(compared >= 5);
}

#[test]
fn stability_ends_are_pinned_to_the_tolerance() {
    // (2.3), p = -10, A > C: in double precision the upper end of the first interval (~18.73
    // degrees) was an undecided zone 1e-8 .. 1e-7 wide; with the 256-bit fallback every end is
    // a bracket of width <= 1e-8 degrees with a certified stable inner and certified unstable
    // outer end.
    let opt = IntervalOptions {
        step_deg: 2.0,
        tol_deg: 1e-8,
        criterion: Criterion::Exact,
    };
    let ivs = stability_intervals(System::S23, -10.0, 0.01, &opt);
    assert!(!ivs.is_empty());
    let mut ends = 0;
    for iv in &ivs {
        for (end, inner_is_lo) in [(iv.from, false), (iv.to, true)] {
            if let End::Certified {
                lo,
                hi,
                resolved,
                reason,
            } = end
            {
                if lo < 2.0 {
                    continue; // the degenerate zone I -> 0 (delta4 -> infinity)
                }
                assert!(resolved, "[{lo}, {hi}] unresolved: {reason:?}");
                assert!(hi - lo <= 1e-8 * 1.000001);
                let (inner, outer) = if inner_is_lo { (lo, hi) } else { (hi, lo) };
                let c = |i: f64| classify(System::S23, i, -10.0, 0.01, Criterion::Exact);
                assert_eq!(c(inner), PointClass::Stable);
                assert!(matches!(
                    c(outer),
                    PointClass::Unstable | PointClass::NoRegime
                ));
                ends += 1;
            }
        }
    }
    assert!(ends >= 2, "{ivs:?}");
}

/// Eigenvalues of a symmetric matrix by cyclic Jacobi rotations (f64), an independent check
/// of Sylvester's criterion.
fn jacobi_eigenvalues(a: &[Vec<f64>]) -> Vec<f64> {
    let n = a.len();
    let mut m: Vec<Vec<f64>> = a.to_vec();
    for _ in 0..100 {
        let off: f64 = (0..n)
            .flat_map(|i| (0..n).filter(move |&j| j != i).map(move |j| (i, j)))
            .map(|(i, j)| m[i][j] * m[i][j])
            .sum();
        let diag: f64 = (0..n).map(|i| m[i][i] * m[i][i]).sum();
        if off <= 1e-32 * diag {
            break;
        }
        for p in 0..n {
            for q in p + 1..n {
                if m[p][q] == 0.0 {
                    continue;
                }
                let theta = (m[q][q] - m[p][p]) / (2.0 * m[p][q]);
                let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let t = if theta == 0.0 { 1.0 } else { t };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for k in 0..n {
                    let (mkp, mkq) = (m[k][p], m[k][q]);
                    m[k][p] = c * mkp - s * mkq;
                    m[k][q] = s * mkp + c * mkq;
                }
                for k in 0..n {
                    let (mpk, mqk) = (m[p][k], m[q][k]);
                    m[p][k] = c * mpk - s * mqk;
                    m[q][k] = s * mpk + c * mqk;
                }
            }
        }
    }
    (0..n).map(|i| m[i][i]).collect()
}

#[test]
fn sylvester_matches_planted_signatures_and_sampling() {
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let mut seen = [0usize; 3];
    for _ in 0..300 {
        let n = rng.random_range(2..=6usize);
        // Q D Q^T with a random orthogonal Q (Gram-Schmidt) and planted eigenvalues D
        let mut q: Vec<Vec<f64>> = (0..n)
            .map(|_| (0..n).map(|_| rng.random_range(-1.0..1.0)).collect())
            .collect();
        for i in 0..n {
            for j in 0..i {
                let d: f64 = (0..n).map(|k| q[i][k] * q[j][k]).sum();
                for k in 0..n {
                    q[i][k] -= d * q[j][k];
                }
            }
            let nn: f64 = q[i].iter().map(|v| v * v).sum::<f64>().sqrt();
            q[i].iter_mut().for_each(|v| *v /= nn);
        }
        let kind = rng.random_range(0..3);
        let d: Vec<f64> = (0..n)
            .map(|k| {
                let v = rng.random_range(0.1..3.0);
                match kind {
                    0 => v,
                    1 => -v,
                    _ => {
                        if k == 0 {
                            v
                        } else if k == 1 {
                            -v
                        } else if rng.random_bool(0.5) {
                            v
                        } else {
                            -v
                        }
                    }
                }
            })
            .collect();
        let a: Vec<Vec<f64>> = (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| (0..n).map(|k| q[k][i] * d[k] * q[k][j]).sum())
                    .collect()
            })
            .collect();
        let ai: Vec<Vec<Interval>> = a
            .iter()
            .map(|r| {
                r.iter()
                    .map(|&v| Interval::new(v - 1e-13, v + 1e-13).unwrap())
                    .collect()
            })
            .collect();
        let (def, _) = sylvester(&ai);
        let eig = jacobi_eigenvalues(&a);
        match def {
            Definiteness::Positive => {
                assert_eq!(kind, 0);
                assert!(eig.iter().all(|&e| e > 0.0));
                for _ in 0..200 {
                    let v: Vec<f64> = (0..n).map(|_| rng.random_range(-1.0..1.0)).collect();
                    let qf: f64 = (0..n)
                        .map(|i| (0..n).map(|j| v[i] * a[i][j] * v[j]).sum::<f64>())
                        .sum();
                    assert!(qf > 0.0);
                }
                seen[0] += 1;
            }
            Definiteness::Negative => {
                assert_eq!(kind, 1);
                assert!(eig.iter().all(|&e| e < 0.0));
                seen[1] += 1;
            }
            Definiteness::Indefinite => {
                assert_eq!(kind, 2);
                assert!(eig.iter().any(|&e| e > 0.0) && eig.iter().any(|&e| e < 0.0));
                seen[2] += 1;
            }
            Definiteness::Undecided { .. } => {}
        }
    }
    assert!(seen.iter().all(|&s| s > 30), "{seen:?}");
}

#[test]
fn integral_hessian_matches_finite_differences_and_the_regime_is_critical() {
    let r = regime(System::S23, 50.0, -5.0, 0.01).unwrap();
    let prm = r.params();
    let x0: [f64; 6] = r.state.map(|v| v.mid());
    let h = integral_hessian(&prm, &x0);
    let e = 1e-4;
    let grad = |x: &[f64; 6]| -> [f64; 6] {
        let xd: [Dual<f64, 6>; 6] = std::array::from_fn(|i| Dual::variable(x[i], i));
        integral(&prm, &xd).d
    };
    for c in 0..6 {
        let mut a = x0;
        a[c] += e;
        let mut b = x0;
        b[c] -= e;
        let (ga, gb) = (grad(&a), grad(&b));
        for rr in 0..6 {
            let fd = (ga[rr] - gb[rr]) / (2.0 * e);
            assert!(
                (h[rr][c] - fd).abs() < 1e-7,
                "H[{rr}][{c}] {} vs {fd}",
                h[rr][c]
            );
        }
    }
    // dH = 0 at the regime: it is a critical point of the integral (1.5)
    let xd: [Dual<Interval, 6>; 6] = std::array::from_fn(|i| Dual::variable(r.state[i], i));
    let g = integral(&prm, &xd).d;
    for (k, gk) in g.iter().enumerate() {
        assert!(gk.contains_zero() && gk.mag() < 1e-10, "dH/dx{k} = {gk}");
    }
}

#[test]
fn lyapunov_verdict_is_consistent_with_eigenvalues_and_the_linear_verdict() {
    let mut stable = 0;
    let mut not_decided = 0;
    for sys in [System::S23, System::S25, System::S26] {
        for eps in [0.01, -0.01] {
            for p in [-10.0, 0.0, 5.0] {
                for k in 1..12 {
                    let i = 7.5 * k as f64;
                    let Ok(r) = regime(sys, i, p, eps) else {
                        continue;
                    };
                    let rep = lyapunov(&r).unwrap();
                    let hm: Vec<Vec<f64>> = rep
                        .hessian
                        .iter()
                        .map(|row| row.iter().map(|v| v.mid()).collect())
                        .collect();
                    let eig = jacobi_eigenvalues(&hm);
                    match rep.verdict {
                        LyapunovVerdict::Stable(_) => {
                            assert!(
                                eig.iter().all(|&e| e > 0.0) || eig.iter().all(|&e| e < 0.0),
                                "{sys} I={i}: {eig:?}"
                            );
                            // a definite integral forces imaginary eigenvalues: never unstable
                            let cp = characteristic(&r).unwrap();
                            assert!(!matches!(cp.verdict, Verdict::Unstable(_)), "{sys} I={i}");
                            stable += 1;
                        }
                        LyapunovVerdict::NotDecided(_) => {
                            assert!(
                                eig.iter().any(|&e| e > 0.0) && eig.iter().any(|&e| e < 0.0),
                                "{sys} I={i}: {eig:?}"
                            );
                            not_decided += 1;
                        }
                        LyapunovVerdict::Undecided(_) => {}
                    }
                }
            }
        }
    }
    assert!(not_decided > 0);
    eprintln!("Lyapunov-stable points: {stable}, not decided: {not_decided}");
}
