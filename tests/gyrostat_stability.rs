//! Stability of relative equilibria (issue 19): the exact verdicts against the classical
//! rigid-body conditions, against an independent eigenvalue computation of the first-order
//! 6x6 system, against simulation of the nonlinear equations, and the k.beta ranges against
//! sampling. `STABILITY_LONG=N` multiplies the random instances by N (see docs/stability.md).

mod common;

use common::random_problem;
use nalgebra::DMatrix;
use rand::Rng;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use resultant_toolkit::exact::{rational_to_f64_nearest, Rational, RationalInterval};
use resultant_toolkit::gyrostat::stability::{
    classify_enclosure, classify_float, matrices_enclosed, stability_json, ExactEquilibrium,
    VerdictKind,
};
use resultant_toolkit::gyrostat::{
    filtered_orientations, InputOptions, Orientation, Problem, SolveOptions,
};
use resultant_toolkit::interval::Interval;
use resultant_toolkit::ode::{dop853, FnSystem, Tolerances};

fn long() -> usize {
    std::env::var("STABILITY_LONG")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1)
}

fn q(n: i64, d: i64) -> Rational {
    Rational::from_signeds(n, d)
}

fn worked() -> Problem {
    Problem::from_numbers(
        ["1", "2", "3"].map(Into::into),
        ["2/7", "3/7", "6/7"].map(Into::into),
        ["1/9", "4/9", "8/9"].map(Into::into),
        InputOptions::default(),
    )
    .unwrap()
}

fn f(x: &Rational) -> f64 {
    rational_to_f64_nearest(x)
}

fn cross(u: &[Rational; 3], v: &[Rational; 3]) -> [Rational; 3] {
    [
        &u[1] * &v[2] - &u[2] * &v[1],
        &u[2] * &v[0] - &u[0] * &v[2],
        &u[0] * &v[1] - &u[1] * &v[0],
    ]
}

/// The exactly orthogonal Cayley rotation of the rational vector `w`, as its three columns.
fn cayley(w: [Rational; 3]) -> [[Rational; 3]; 3] {
    let one = Rational::from(1);
    let n2 = &w[0] * &w[0] + &w[1] * &w[1] + &w[2] * &w[2];
    let d = &one + &n2;
    let col = |k: usize| -> [Rational; 3] {
        std::array::from_fn(|i| {
            // R = ((1 - |w|^2) I + 2 w w^T + 2 [w]) / (1 + |w|^2)
            let mut v = Rational::from(2) * &w[i] * &w[k];
            if i == k {
                v += &one - &n2;
            }
            let skew = match (i, k) {
                (0, 1) => -w[2].clone(),
                (0, 2) => w[1].clone(),
                (1, 0) => w[2].clone(),
                (1, 2) => -w[0].clone(),
                (2, 0) => -w[1].clone(),
                (2, 1) => w[0].clone(),
                _ => Rational::from(0),
            };
            (v + Rational::from(2) * skew) / &d
        })
    };
    [col(0), col(1), col(2)]
}

fn orientations(p: &Problem) -> Vec<Orientation> {
    p.orientations(&SolveOptions::default()).0
}

fn point3(v: &[Rational; 3]) -> [RationalInterval; 3] {
    v.clone().map(RationalInterval::point)
}

#[test]
fn c_is_symmetric_at_equilibria_and_not_elsewhere() {
    let mut rng = ChaCha8Rng::seed_from_u64(19);
    let mut problems = vec![worked()];
    for _ in 0..4 {
        problems.push(random_problem(&mut rng));
    }
    let mut checked = 0;
    for p in &problems {
        for o in orientations(p) {
            let e = ExactEquilibrium::from_orientation(p, &o).unwrap();
            for kb in [q(0, 1), q(7, 3), q(-5, 2)] {
                assert!(e.is_symmetric(&kb), "C must be exactly symmetric");
            }
            // within the orientation's own enclosures
            let (c, g) = matrices_enclosed(p.moments(), &o.beta, &o.gamma, &o.k);
            for (r, s) in [(0, 1), (0, 2), (1, 2)] {
                assert!(c[r][s].sub(&c[s][r]).contains_zero(), "C symmetric within enclosure");
                assert!(g[r][s].add(&g[s][r]).contains_zero(), "G skew within enclosure");
            }
            // a perturbed frame (exactly orthonormal, same k) is not an equilibrium: C is not
            // symmetric there
            let [_, be, ga, k] = e.frame_enclosures(&q(0, 1), 80);
            let mid = |v: &[RationalInterval; 3]| v.clone().map(|x| x.midpoint());
            let rot = cayley([q(1, 1000), q(-2, 1000), q(3, 1000)]);
            let apply = |v: &[Rational; 3]| -> [Rational; 3] {
                std::array::from_fn(|i| {
                    &rot[0][i] * &v[0] + &rot[1][i] * &v[1] + &rot[2][i] * &v[2]
                })
            };
            let (bp, gp) = (apply(&mid(&be)), apply(&mid(&ga)));
            let (cp, _) = matrices_enclosed(p.moments(), &point3(&bp), &point3(&gp), &point3(&mid(&k)));
            let asym = [(0, 1), (0, 2), (1, 2)]
                .iter()
                .any(|&(r, s)| !cp[r][s].sub(&cp[s][r]).contains_zero());
            assert!(asym, "C must not be symmetric at a perturbed orientation");
            checked += 1;
        }
    }
    assert!(checked >= 8, "checked {checked}");
}

/// The classical verdict for the rigid body with moments (jx, jy, jz) about the roll (alpha),
/// pitch (beta) and yaw (gamma) axes: pitch stable iff jx > jz; roll-yaw with
/// k1 = (jy - jz)/jx, k3 = (jy - jx)/jz stable iff k1 k3 > 0, b = 1 + 3 k1 + k1 k3 > 0,
/// b^2 > 16 k1 k3 (distinct frequencies). Lyapunov iff jy > jx > jz (Lagrange). None on a
/// boundary.
fn classical(jx: &Rational, jy: &Rational, jz: &Rational) -> Option<VerdictKind> {
    let k1 = (jy - jz) / jx;
    let k3 = (jy - jx) / jz;
    let b = Rational::from(1) + Rational::from(3) * &k1 + &k1 * &k3;
    let c = Rational::from(4) * &k1 * &k3;
    let d = &b * &b - Rational::from(4) * &c;
    if jx == jz || c == 0 {
        return None;
    }
    if jx < jz || c < 0 || d < 0 || b <= 0 {
        return Some(VerdictKind::Unstable);
    }
    if d == 0 {
        return None; // a double roll-yaw frequency
    }
    if jy > jx && jx > jz {
        return Some(VerdictKind::Lyapunov);
    }
    // the pitch frequency coinciding with a roll-yaw one is a double root mu: a boundary
    let mu_p = Rational::from(-3) * (jx - jz) / jy;
    if &mu_p * &mu_p + &b * &mu_p + &c == 0 {
        return None;
    }
    Some(VerdictKind::Gyroscopic)
}

#[test]
fn rigid_body_axis_aligned_equilibria_follow_the_classical_conditions() {
    let e = |i: usize| -> [Rational; 3] { std::array::from_fn(|k| Rational::from(i64::from(k == i))) };
    let zero = [q(0, 1), q(0, 1), q(0, 1)];
    let (mut lagrange, mut debra_gyro, mut debra_unst, mut total) = (0, 0, 0, 0);
    for n2 in 1..=14 {
        for n3 in 1..=14 {
            // J = (1, 1 + n2^2/100, J2 + n3/8): fine near J2 = 1, where DeBra-Delp lies
            let j1 = q(1, 1);
            let j2 = q(100 + n2 * n2, 100);
            let j3 = &j2 + q(n3, 8);
            let j = [j1, j2, j3];
            for (ia, ic) in [(0, 1), (0, 2), (1, 0), (1, 2), (2, 0), (2, 1)] {
                for sa in [1i64, -1] {
                    let alpha = e(ia).map(|x| x * Rational::from(sa));
                    let gamma = e(ic);
                    let beta = cross(&gamma, &alpha);
                    let ib = 3 - ia - ic;
                    let eq = ExactEquilibrium::rational(j.clone(), alpha, beta, gamma, zero.clone());
                    let v = eq.classify(&q(0, 1));
                    total += 1;
                    match classical(&j[ia], &j[ib], &j[ic]) {
                        None => assert_eq!(v.kind, VerdictKind::Undecided, "{j:?} {ia}{ib}{ic}"),
                        Some(want) => {
                            assert_eq!(v.kind, want, "J = {j:?}, roll {ia} pitch {ib} yaw {ic}: {}", v.reason);
                            if ib == 2 && ic == 0 {
                                assert_eq!(v.kind, VerdictKind::Lyapunov);
                                lagrange += 1;
                            }
                            if ib == 0 && v.kind == VerdictKind::Gyroscopic {
                                debra_gyro += 1;
                            }
                            if ib == 0 && ia == 2 && v.kind == VerdictKind::Unstable {
                                debra_unst += 1;
                            }
                        }
                    }
                }
            }
        }
    }
    assert!(total > 2000);
    assert!(lagrange > 300 && debra_gyro > 10 && debra_unst > 10, "{lagrange} {debra_gyro} {debra_unst}");
}

/// A random exact rational equilibrium: a Cayley frame, J1, J2 random and J3 solving
/// alpha.J.gamma = 0 (positive), k = k_alpha alpha + k_beta beta + k_gamma gamma.
fn random_rational_equilibrium(rng: &mut ChaCha8Rng) -> Option<(ExactEquilibrium, [Rational; 3], [[Rational; 3]; 3])> {
    let r = |rng: &mut ChaCha8Rng| q(rng.random_range(-12i64..=12), rng.random_range(1i64..=9));
    let frame = cayley([r(rng), r(rng), r(rng)]);
    let [alpha, beta, gamma] = frame.clone();
    let j1 = q(rng.random_range(1i64..=30), rng.random_range(1i64..=5));
    let j2 = q(rng.random_range(1i64..=30), rng.random_range(1i64..=5));
    if j1 == j2 {
        return None;
    }
    let den = &alpha[2] * &gamma[2];
    if den == 0 {
        return None;
    }
    let j3 = -(&j1 * &alpha[0] * &gamma[0] + &j2 * &alpha[1] * &gamma[1]) / den;
    if j3 <= 0 || j3 == j1 || j3 == j2 {
        return None;
    }
    let j = [j1, j2, j3];
    let jd = |u: &[Rational; 3], v: &[Rational; 3]| -> Rational { (0..3).map(|i| &j[i] * &u[i] * &v[i]).sum() };
    let ka = -jd(&alpha, &beta);
    let kg = Rational::from(-4) * jd(&gamma, &beta);
    let k: [Rational; 3] = std::array::from_fn(|i| &ka * &alpha[i] + &kg * &gamma[i]);
    Some((
        ExactEquilibrium::rational(j.clone(), alpha, beta, gamma, k),
        j,
        frame,
    ))
}

/// The independent twin: eigenvalues of the first-order system
/// d/dt (theta, theta') = [[0, I], [-J^-1 C, -J^-1 G]] (nalgebra's Schur), and the symmetric
/// eigenvalues of C. `None` when too close to a boundary to call.
fn twin_verdict(j: [f64; 3], c: [[f64; 3]; 3], g: [[f64; 3]; 3]) -> Option<(VerdictKind, f64)> {
    let mut a = DMatrix::<f64>::zeros(6, 6);
    for i in 0..3 {
        a[(i, 3 + i)] = 1.0;
        for k in 0..3 {
            a[(3 + i, k)] = -c[i][k] / j[i];
            a[(3 + i, 3 + k)] = -g[i][k] / j[i];
        }
    }
    let scale = c.iter().flatten().chain(g.iter().flatten()).fold(1.0f64, |m, x| m.max(x.abs()))
        / j.iter().fold(f64::INFINITY, |m, x| m.min(*x));
    let ev = a.complex_eigenvalues();
    let max_re = ev.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max);
    if max_re > 1e-5 * scale {
        return Some((VerdictKind::Unstable, max_re));
    }
    if max_re.abs() > 1e-9 * scale {
        return None;
    }
    // stable: distinguish by C
    let cs = DMatrix::<f64>::from_fn(3, 3, |r, s| 0.5 * (c[r][s] + c[s][r]));
    let se = cs.symmetric_eigenvalues();
    let min = se.iter().fold(f64::INFINITY, |m, x| m.min(*x));
    // a double frequency (repeated imaginary pair) is a boundary: skip near-coincidences
    let mut im: Vec<f64> = ev.iter().map(|z| z.im.abs()).collect();
    im.sort_by(f64::total_cmp);
    if im.windows(2).enumerate().any(|(i, w)| i % 2 == 1 && (w[1] - w[0]).abs() < 1e-5 * scale) {
        return None;
    }
    if min > 1e-7 * scale {
        Some((VerdictKind::Lyapunov, max_re))
    } else if min < -1e-7 * scale {
        Some((VerdictKind::Gyroscopic, max_re))
    } else {
        None
    }
}

fn f64_matrices(e: &ExactEquilibrium, kb: &Rational) -> ([[f64; 3]; 3], [[f64; 3]; 3]) {
    let (c, g, _) = e.enclosures(kb, 80);
    let m = |x: &[[RationalInterval; 3]; 3]| -> [[f64; 3]; 3] {
        std::array::from_fn(|r| std::array::from_fn(|s| f(&x[r][s].midpoint())))
    };
    (m(&c), m(&g))
}

#[test]
fn verdicts_agree_with_the_first_order_system_eigenvalues() {
    let mut rng = ChaCha8Rng::seed_from_u64(1919);
    let mut compared = [0usize; 3];
    let mut tries = 0;
    while compared.iter().sum::<usize>() < 1500 * long() && tries < 20000 * long() {
        tries += 1;
        let Some((e, j, _)) = random_rational_equilibrium(&mut rng) else {
            continue;
        };
        let kb = q(rng.random_range(-60i64..=60), rng.random_range(1i64..=6));
        let v = e.classify(&kb);
        let (c, g) = f64_matrices(&e, &kb);
        let Some((want, _)) = twin_verdict(j.clone().map(|x| f(&x)), c, g) else {
            continue;
        };
        assert_ne!(v.kind, VerdictKind::Undecided, "a generic instance: {}", v.reason);
        assert_eq!(v.kind, want, "J = {j:?}, k_beta = {kb}: {}", v.reason);
        compared[match want {
            VerdictKind::Lyapunov => 0,
            VerdictKind::Gyroscopic => 1,
            _ => 2,
        }] += 1;
    }
    assert!(compared.iter().all(|&n| n >= 20), "compared {compared:?}");
    // the inverse problem's orientations too
    let mut problems = vec![worked()];
    for _ in 0..3 {
        problems.push(random_problem(&mut rng));
    }
    let mut n = 0;
    for p in &problems {
        let jf = p.moments().clone().map(|x| f(&x));
        for o in orientations(p) {
            let e = ExactEquilibrium::from_orientation(p, &o).unwrap();
            for _ in 0..15 {
                let kb = q(rng.random_range(-80i64..=80), rng.random_range(1i64..=8));
                let (c, g) = f64_matrices(&e, &kb);
                if n % 10 == 0 {
                    // the filters (f64, dyadic enclosures) against the exact field arithmetic
                    assert_eq!(e.classify(&kb), e.classify_exact(&kb));
                }
                if let Some((want, _)) = twin_verdict(jf, c, g) {
                    let v = e.classify(&kb);
                    assert_eq!(v.kind, want, "k_beta = {kb}: {}", v.reason);
                    n += 1;
                }
            }
        }
    }
    assert!(n >= 60, "{n}");
}

#[test]
fn enclosure_and_float_paths_agree_with_the_exact_path() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut agree = 0;
    for _ in 0..6 {
        let p = random_problem(&mut rng);
        let Ok(list) = filtered_orientations(&p, &q(0, 1)) else {
            continue;
        };
        let jf = p.moments().clone().map(|x| Interval::from_rational(&x));
        for fo in &list {
            // the exact orientation with the same frame
            let close = |a: &[Interval; 3], b: &[RationalInterval; 3]| {
                (0..3).all(|i| (a[i].mid() - f(&b[i].midpoint())).abs() < 1e-9)
            };
            let exact = orientations(&p)
                .into_iter()
                .find(|o| close(&fo.alpha, &o.alpha) && close(&fo.gamma, &o.gamma))
                .unwrap();
            let e = ExactEquilibrium::from_orientation(&p, &exact).unwrap();
            for kb in [-6i64, -1, 0, 2, 9] {
                let kr = q(kb, 1);
                let want = e.classify(&kr).kind;
                let k: [Interval; 3] = std::array::from_fn(|i| fo.k[i] + fo.beta[i] * Interval::point(kb as f64));
                if let Some(v) = classify_float(&jf, &fo.beta, &fo.gamma, &k) {
                    assert_eq!(v.kind, want);
                    agree += 1;
                }
                let [_, be, ga, kk] = e.frame_enclosures(&kr, 100);
                let v = classify_enclosure(p.moments(), &be, &ga, &kk);
                if v.kind != VerdictKind::Undecided {
                    assert_eq!(v.kind, want);
                }
            }
        }
    }
    assert!(agree >= 20, "{agree}");
}

/// Integrates the nonlinear equations from a perturbation of size `eps` of the angular
/// velocity; returns the largest deviation of alpha and gamma over `periods` orbits.
fn nonlinear_deviation(j: [f64; 3], k: [f64; 3], frame: [[f64; 3]; 3], eps: f64, periods: usize) -> f64 {
    let c = |u: &[f64], v: &[f64]| -> [f64; 3] {
        [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    };
    let sys = FnSystem::new(12, move |_t, y: &[f64], dy: &mut [f64]| {
        let (w, al, be, ga) = (&y[0..3], &y[3..6], &y[6..9], &y[9..12]);
        let h: Vec<f64> = (0..3).map(|i| j[i] * w[i] + k[i]).collect();
        let jg: Vec<f64> = (0..3).map(|i| j[i] * ga[i]).collect();
        let gyro = c(w, &h);
        let grav = c(ga, &jg);
        let rel: Vec<f64> = (0..3).map(|i| w[i] - be[i]).collect();
        let (da, db, dg) = (c(al, &rel), c(be, &rel), c(ga, &rel));
        for i in 0..3 {
            dy[i] = (-gyro[i] + 3.0 * grav[i]) / j[i];
            dy[3 + i] = da[i];
            dy[6 + i] = db[i];
            dy[9 + i] = dg[i];
        }
    });
    let [al, be, ga] = frame;
    let mut y0 = vec![be[0] + eps, be[1] - 0.7 * eps, be[2] + 0.4 * eps];
    y0.extend_from_slice(&al);
    y0.extend_from_slice(&be);
    y0.extend_from_slice(&ga);
    let ts: Vec<f64> = (1..=periods).map(|n| n as f64 * 2.0 * std::f64::consts::PI).collect();
    let tol = Tolerances::new(1e-11, 1e-13).unwrap();
    let Ok(sol) = dop853::integrate(&sys, 0.0, &y0, &ts, &dop853::Dop853Options::new(tol)) else {
        return f64::INFINITY;
    };
    let mut worst: f64 = 0.0;
    for y in &sol.y {
        for i in 0..3 {
            worst = worst.max((y[3 + i] - al[i]).abs()).max((y[9 + i] - ga[i]).abs());
        }
    }
    worst
}

#[test]
fn simulation_is_bounded_when_stable_and_grows_when_unstable() {
    let mut rng = ChaCha8Rng::seed_from_u64(4242);
    let mut seen = [0usize; 3];
    let want = 12 * long();
    let mut tries = 0;
    while (seen[0] < want || seen[1] < want || seen[2] < want) && tries < 4000 * long() {
        tries += 1;
        let Some((e, j, frame)) = random_rational_equilibrium(&mut rng) else {
            continue;
        };
        let kb = q(rng.random_range(-40i64..=40), rng.random_range(1i64..=4));
        let v = e.classify(&kb);
        let slot = match v.kind {
            VerdictKind::Lyapunov => 0,
            VerdictKind::Gyroscopic => 1,
            VerdictKind::Unstable => 2,
            VerdictKind::Undecided => continue,
        };
        if seen[slot] >= want {
            continue;
        }
        let jf = j.clone().map(|x| f(&x));
        let (c, g) = f64_matrices(&e, &kb);
        let Some((_, max_re)) = twin_verdict(jf, c, g) else {
            continue;
        };
        // an unstable equilibrium must grow visibly within 100 orbits: Re lambda > 0.02
        if slot == 2 && max_re < 0.02 {
            continue;
        }
        let [_, be, _, k] = e.frame_enclosures(&kb, 64);
        let _ = be;
        let kf = k.map(|x| f(&x.midpoint()));
        let ff = frame.clone().map(|v| v.map(|x| f(&x)));
        let dev = nonlinear_deviation(jf, kf, ff, 1e-5, 100);
        if slot == 2 {
            assert!(dev > 1e-2, "unstable ({}) but deviation {dev:e}", v.reason);
        } else {
            assert!(dev < 1e-3, "{} but deviation {dev:e}", v.kind.as_str());
        }
        seen[slot] += 1;
    }
    assert!(seen.iter().all(|&n| n >= want / 2), "{seen:?}");
}

#[test]
fn ranges_hold_under_sampling_and_straddle_their_ends() {
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let mut problems = vec![worked()];
    for _ in 0..2 * long() {
        problems.push(random_problem(&mut rng));
    }
    let mut ends_checked = 0;
    let mut kinds_seen = std::collections::HashSet::new();
    for p in &problems {
        for o in orientations(p) {
            let e = ExactEquilibrium::from_orientation(p, &o).unwrap();
            let ranges = e.k_beta_ranges();
            assert!(!ranges.pieces.is_empty());
            for w in ranges.pieces.windows(2) {
                assert!(w[0].hi.is_some() && w[1].lo.is_some());
                assert_eq!(w[0].hi.as_ref().unwrap().value, w[1].lo.as_ref().unwrap().value);
            }
            for piece in &ranges.pieces {
                kinds_seen.insert(piece.kind);
                // random points inside
                let lo = piece.lo.as_ref().map(|x| { let mut v = x.value.clone(); v.refine(60); v.interval().1 });
                let hi = piece.hi.as_ref().map(|x| { let mut v = x.value.clone(); v.refine(60); v.interval().0 });
                for _ in 0..3 {
                    let u = q(rng.random_range(1i64..=999), 1000);
                    let s = match (&lo, &hi) {
                        (Some(a), Some(b)) if a < b => a + (b - a) * &u,
                        (Some(_), Some(_)) => continue,
                        (Some(a), None) => a + Rational::from(20) * &u,
                        (None, Some(b)) => b - Rational::from(20) * &u,
                        (None, None) => Rational::from(40) * (&u - q(1, 2)),
                    };
                    assert_eq!(e.classify(&s).kind, piece.kind, "k_beta = {s}");
                }
            }
            // points within 1e-9 of each end straddle it
            for (i, w) in ranges.pieces.windows(2).enumerate() {
                let mut end = w[0].hi.as_ref().unwrap().value.clone();
                end.refine(50);
                let (l, h) = end.interval();
                let eps = q(1, 1_000_000_000);
                // only if no other end is within 1e-9
                let near = |x: &Rational| -> bool {
                    ranges.pieces.iter().enumerate().any(|(k, pc)| {
                        k != i && pc.hi.as_ref().is_some_and(|o| {
                            let (a, b) = o.value.interval();
                            (&a - x) < Rational::from(0) + &eps * Rational::from(2) && (x - &b) < &eps * Rational::from(2)
                        })
                    })
                };
                let (left, right) = (&l - &eps, &h + &eps);
                if near(&left) || near(&right) {
                    continue;
                }
                assert_eq!(e.classify(&left).kind, w[0].kind, "left of an end");
                assert_eq!(e.classify(&right).kind, w[1].kind, "right of an end");
                ends_checked += 1;
            }
        }
    }
    assert!(ends_checked >= 4, "{ends_checked}");
    assert!(kinds_seen.contains(&VerdictKind::Unstable));
}

#[test]
fn worked_example_json_has_the_contract_shape() {
    let p = worked();
    let list = orientations(&p);
    assert_eq!(list.len(), 4);
    for o in &list {
        let v = stability_json(&p, o, &q(0, 1), 12).unwrap();
        eprintln!("{}", serde_json::to_string(&v).unwrap());
        let obj = v.as_object().unwrap();
        for key in ["k_beta", "verdict", "reason", "C_eigenvalues", "mu", "k_beta_ranges"] {
            assert!(obj.contains_key(key), "{key}");
        }
        assert_eq!(v["C_eigenvalues"].as_array().unwrap().len(), 3);
        assert_eq!(v["mu"].as_array().unwrap().len(), 3);
        let r = v["k_beta_ranges"].as_object().unwrap();
        let total: usize = ["lyapunov", "gyroscopic", "unstable"].iter().map(|k| r[*k].as_array().unwrap().len()).sum();
        assert!(total >= 1);
        // the verdict at k_beta = 0 is the one of the range containing 0
        let e = ExactEquilibrium::from_orientation(&p, o).unwrap();
        assert_eq!(v["verdict"], e.classify(&q(0, 1)).kind.as_str());
    }
}
