//! The direct problem (`gyrostat::direct`): every relative equilibrium for given `J` and `k`.
//!
//! Checks: the classical rigid body (k = 0: 24 axis-aligned equilibria), the two reference
//! instances of `PROBLEM.md` section 5, the special classes (k along an axis, in a principal
//! plane, symmetric bodies), the structure of the solution set (even count between 8 and 24,
//! (alpha, gamma) and (-alpha, -gamma) together, the equation holds on every enclosure), the
//! independent twin (Newton on SO(3) from many starts on the original equation, in f64), the
//! inverse problem of paper 000, and the physics (the DOP853 integrator stays at rest).
//!
//! More twin instances: `DIRECT_TWIN=500 cargo test --release --test gyrostat_direct -- --ignored`.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use resultant_toolkit::exact::{rational_to_f64_nearest, Rational, RationalInterval};
use resultant_toolkit::gyrostat::direct::{
    DirectOptions, DirectProblem, DirectSolution, Equilibrium, EquilibriumBranch,
};
use resultant_toolkit::gyrostat::{gyrostatic_moment, InputOptions, Problem, SolveOptions};
use resultant_toolkit::ode::{dop853, FnSystem, Tolerances};

fn q(s: &str) -> Rational {
    resultant_toolkit::exact::parse_number(s).unwrap()
}

fn solve(j: [&str; 3], k: [&str; 3]) -> DirectSolution {
    DirectProblem::new(j.map(Into::into), k.map(Into::into))
        .unwrap()
        .solve(&DirectOptions::default())
        .unwrap()
}

fn mid(v: &[RationalInterval; 3]) -> [f64; 3] {
    [0, 1, 2].map(|i| rational_to_f64_nearest(&v[i].midpoint()))
}

fn cross(u: &[f64; 3], v: &[f64; 3]) -> [f64; 3] {
    [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ]
}

fn dist(u: &[f64; 3], v: &[f64; 3]) -> f64 {
    (0..3).map(|i| (u[i] - v[i]).abs()).fold(0.0, f64::max)
}

/// The structural checks every solution must pass.
fn check_structure(s: &DirectSolution) {
    let eqs = &s.equilibria;
    for e in eqs {
        // the classifier of gyrostat::stability and this module's own Sylvester test agree
        use resultant_toolkit::gyrostat::direct::LyapunovTest;
        use resultant_toolkit::gyrostat::stability::VerdictKind;
        match e.lyapunov {
            LyapunovTest::PositiveDefinite => assert_eq!(e.stability.kind, VerdictKind::Lyapunov),
            LyapunovTest::NegativeDeterminant => {
                assert_eq!(e.stability.kind, VerdictKind::Unstable)
            }
            LyapunovTest::TwoNegative => assert_ne!(e.stability.kind, VerdictKind::Lyapunov),
            LyapunovTest::Undecided => {}
        }
        for c in &e.equation_enclosure {
            assert!(
                c.contains_zero(),
                "the equation fails on an enclosure: {c:?}"
            );
        }
        // orthonormal, right-handed: the enclosures of alpha x beta and gamma overlap
        let (a, b, g) = (mid(&e.alpha), mid(&e.beta), mid(&e.gamma));
        assert!(dist(&cross(&a, &b), &g) < 1e-12);
        assert!(e.residual < Rational::from_signeds(1i64, 1i64 << 40));
        // the quaternion rotates orbital e_y to beta
        let qv = e
            .quaternion
            .clone()
            .map(|c| rational_to_f64_nearest(&c.midpoint()));
        let (w, x, y, z) = (qv[0], qv[1], qv[2], qv[3]);
        let col_b = [
            2.0 * (x * y - w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z + w * x),
        ];
        assert!(dist(&col_b, &b) < 1e-12, "quaternion {qv:?} vs beta {b:?}");
        // the partner (-alpha, beta, -gamma) is in the list
        let na = a.map(|c| -c);
        let ng = g.map(|c| -c);
        assert!(
            eqs.iter()
                .any(|f| dist(&mid(&f.alpha), &na) < 1e-12 && dist(&mid(&f.gamma), &ng) < 1e-12),
            "the partner of an equilibrium is missing"
        );
    }
    // distinct
    for (i, e) in eqs.iter().enumerate() {
        for f in &eqs[..i] {
            assert!(
                dist(&mid(&e.alpha), &mid(&f.alpha)) > 1e-9
                    || dist(&mid(&e.gamma), &mid(&f.gamma)) > 1e-9,
                "an equilibrium is listed twice"
            );
        }
    }
}

#[test]
fn rigid_body_has_the_24_axis_aligned_equilibria() {
    let s = solve(["1", "2", "3"], ["0", "0", "0"]);
    assert_eq!(s.count(), Some(24));
    check_structure(&s);
    // beta and gamma along principal axes, distinct axes, all 6 x 4 combinations
    let mut seen = std::collections::BTreeSet::new();
    for e in &s.equilibria {
        assert_eq!(e.branch, EquilibriumBranch::Eigenvector);
        let axis = |v: [f64; 3]| -> (usize, i32) {
            let i = (0..3)
                .find(|&i| (v[i].abs() - 1.0).abs() < 1e-15)
                .expect("an axis");
            (i, v[i].signum() as i32)
        };
        let (bi, bs) = axis(mid(&e.beta));
        let (gi, gs) = axis(mid(&e.gamma));
        assert_ne!(bi, gi);
        seen.insert((bi, bs, gi, gs));
    }
    assert_eq!(seen.len(), 24);
}

#[test]
fn reference_instances_of_problem_md() {
    let s = solve(["1.1", "1.5", "1.9"], ["0.3", "-0.2", "0.25"]);
    assert_eq!(s.count(), Some(16));
    check_structure(&s);
    let s = solve(["1.144", "1.512", "1.950"], ["-1.618", "1.124", "0.554"]);
    assert_eq!(s.count(), Some(8));
    check_structure(&s);
}

#[test]
fn special_classes_are_finite_and_consistent() {
    // k along a principal axis, in a principal plane, with one zero component
    for k in [
        ["0", "0", "1/3"],
        ["0", "1/3", "0"],
        ["5/7", "0", "0"],
        ["1/3", "-1/2", "0"],
        ["0", "1/4", "-1/5"],
        ["1/5", "0", "2/3"],
    ] {
        let s = solve(["1", "3/2", "2"], k);
        let n = s.count().expect("finite");
        assert!(n.is_multiple_of(2) && n <= 24, "{k:?}: {n}");
        check_structure(&s);
        assert_eq!(
            n,
            twin_count(&[1.0, 1.5, 2.0], &k.map(|c| rational_to_f64_nearest(&q(c)))),
            "{k:?}"
        );
    }
    // an axisymmetric body with k along the axis: circles of equilibria
    let s = solve(["1", "1", "2"], ["0", "0", "1/2"]);
    assert!(s.continuum.is_some() && s.count().is_none());
    let s = solve(["1", "2", "2"], ["0", "0", "0"]);
    assert!(s.continuum.is_some());
    let s = solve(["2", "2", "2"], ["1", "0", "0"]);
    assert!(s.continuum.is_some());
    // an axisymmetric body with a generic k: finitely many
    for (j, k) in [
        (["1", "1", "2"], ["1/3", "-1/4", "1/5"]),
        (["1", "2", "2"], ["1/3", "1/4", "-1/5"]),
        (["1", "1", "2"], ["1/3", "1/4", "0"]),
    ] {
        let s = solve(j, k);
        let n = s.count().expect("finite");
        check_structure(&s);
        let jf = j.map(|c| rational_to_f64_nearest(&q(c)));
        assert_eq!(
            n,
            twin_count(&jf, &k.map(|c| rational_to_f64_nearest(&q(c)))),
            "{j:?} {k:?}"
        );
    }
}

// ---------------------------------------------------------------------------------------------
// The twin: Newton on SO(3) for F(R) = beta x (J beta + k) - 3 gamma x J gamma, in f64, from
// many random starts; distinct converged frames are counted.

type Frame = [[f64; 3]; 3]; // alpha, beta, gamma

fn residual(j: &[f64; 3], k: &[f64; 3], f: &Frame) -> [f64; 3] {
    let (b, g) = (f[1], f[2]);
    let jb = [j[0] * b[0] + k[0], j[1] * b[1] + k[1], j[2] * b[2] + k[2]];
    let jg = [j[0] * g[0], j[1] * g[1], j[2] * g[2]];
    let l = cross(&b, &jb);
    let r = cross(&g, &jg);
    [l[0] - 3.0 * r[0], l[1] - 3.0 * r[1], l[2] - 3.0 * r[2]]
}

fn rotate(f: &Frame, th: &[f64; 3]) -> Frame {
    // v -> exp([th]) v (Rodrigues), then re-orthonormalise
    let n = (th[0] * th[0] + th[1] * th[1] + th[2] * th[2]).sqrt();
    let rot = |v: &[f64; 3]| -> [f64; 3] {
        if n < 1e-300 {
            return *v;
        }
        let u = [th[0] / n, th[1] / n, th[2] / n];
        let (c, s) = (n.cos(), n.sin());
        let uv = cross(&u, v);
        let d = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
        [0, 1, 2].map(|i| v[i] * c + uv[i] * s + u[i] * d * (1.0 - c))
    };
    let a = rot(&f[0]);
    let b = rot(&f[1]);
    let na = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    let a = a.map(|x| x / na);
    let d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let b = [b[0] - d * a[0], b[1] - d * a[1], b[2] - d * a[2]];
    let nb = (b[0] * b[0] + b[1] * b[1] + b[2] * b[2]).sqrt();
    let b = b.map(|x| x / nb);
    [a, b, cross(&a, &b)]
}

fn solve3(m: &[[f64; 3]; 3], r: &[f64; 3]) -> Option<[f64; 3]> {
    let det = |m: &[[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det(m);
    if d.abs() < 1e-300 {
        return None;
    }
    Some([0, 1, 2].map(|c| {
        let mut mc = *m;
        for i in 0..3 {
            mc[i][c] = r[i];
        }
        det(&mc) / d
    }))
}

fn twin(j: &[f64; 3], k: &[f64; 3], starts: usize, seed: u64) -> Vec<Frame> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut found: Vec<Frame> = Vec::new();
    let nrm = |v: &[f64; 3]| v.iter().map(|x| x.abs()).fold(0.0, f64::max);
    for _ in 0..starts {
        let mut qv: [f64; 4] = [0.0; 4];
        for c in qv.iter_mut() {
            *c = rng.random::<f64>() * 2.0 - 1.0;
        }
        let n = qv.iter().map(|x| x * x).sum::<f64>().sqrt();
        let [w, x, y, z] = qv.map(|c| c / n);
        let mut f: Frame = [
            [
                1.0 - 2.0 * (y * y + z * z),
                2.0 * (x * y + w * z),
                2.0 * (x * z - w * y),
            ],
            [
                2.0 * (x * y - w * z),
                1.0 - 2.0 * (x * x + z * z),
                2.0 * (y * z + w * x),
            ],
            [
                2.0 * (x * z + w * y),
                2.0 * (y * z - w * x),
                1.0 - 2.0 * (x * x + y * y),
            ],
        ];
        let mut ok = false;
        for _ in 0..60 {
            let r = residual(j, k, &f);
            if nrm(&r) < 1e-13 {
                ok = true;
                break;
            }
            let h = 1e-7;
            let mut jac = [[0.0; 3]; 3];
            for c in 0..3 {
                let mut th = [0.0; 3];
                th[c] = h;
                let rp = residual(j, k, &rotate(&f, &th));
                th[c] = -h;
                let rm = residual(j, k, &rotate(&f, &th));
                for i in 0..3 {
                    jac[i][c] = (rp[i] - rm[i]) / (2.0 * h);
                }
            }
            let Some(d) = solve3(&jac, &r.map(|x| -x)) else {
                break;
            };
            // damped step
            let s = nrm(&d);
            let d = if s > 0.5 { d.map(|x| x * 0.5 / s) } else { d };
            f = rotate(&f, &d);
        }
        if ok
            && !found
                .iter()
                .any(|g| dist(&g[0], &f[0]) < 1e-4 && dist(&g[2], &f[2]) < 1e-4)
        {
            found.push(f);
        }
    }
    found
}

fn twin_count(j: &[f64; 3], k: &[f64; 3]) -> usize {
    twin(j, k, 1500, 7).len()
}

fn random_rational(rng: &mut ChaCha8Rng, lo: i64, hi: i64, den: i64) -> Rational {
    Rational::from_signeds(rng.random_range(lo * den..=hi * den), den)
}

fn random_instance(rng: &mut ChaCha8Rng) -> (DirectProblem, [f64; 3], [f64; 3]) {
    loop {
        let mut j: Vec<Rational> = (0..3)
            .map(|_| Rational::from_signeds(rng.random_range(5..=30), 10))
            .collect();
        j.sort();
        if j[0] == j[1] || j[1] == j[2] {
            continue;
        }
        let scale = rng.random_range(1..=3);
        let k: Vec<Rational> = (0..3)
            .map(|_| random_rational(rng, -scale, scale, 8))
            .collect();
        let jf = [0, 1, 2].map(|i| rational_to_f64_nearest(&j[i]));
        let kf = [0, 1, 2].map(|i| rational_to_f64_nearest(&k[i]));
        let p = DirectProblem::from_rationals(
            [j[0].clone(), j[1].clone(), j[2].clone()],
            [k[0].clone(), k[1].clone(), k[2].clone()],
        )
        .unwrap();
        return (p, jf, kf);
    }
}

fn compare_with_twin(p: &DirectProblem, jf: &[f64; 3], kf: &[f64; 3], starts: usize) {
    let s = p.solve(&DirectOptions::default()).unwrap();
    check_structure(&s);
    let n = s.count().unwrap();
    let generic = p.k().iter().all(|c| *c != 0u32);
    if generic {
        assert!(
            n.is_multiple_of(2) && (8..=24).contains(&n),
            "count {n} for {p:?}"
        );
    }
    let t = twin(jf, kf, starts, 11);
    // every certified equilibrium is found by the twin and conversely
    for e in &s.equilibria {
        let (a, g) = (mid(&e.alpha), mid(&e.gamma));
        assert!(
            t.iter()
                .any(|f| dist(&f[0], &a) < 1e-6 && dist(&f[2], &g) < 1e-6),
            "the twin missed an equilibrium of {p:?}"
        );
    }
    assert_eq!(n, t.len(), "certified {n}, twin {} for {p:?}", t.len());
}

#[test]
fn twin_agrees_on_random_instances() {
    let mut rng = ChaCha8Rng::seed_from_u64(2026);
    for _ in 0..12 {
        let (p, jf, kf) = random_instance(&mut rng);
        compare_with_twin(&p, &jf, &kf, 1500);
    }
}

#[test]
#[ignore = "long: DIRECT_TWIN=N instances (default 200)"]
fn twin_agrees_on_many_random_instances() {
    let n: usize = std::env::var("DIRECT_TWIN")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(200);
    let mut rng = ChaCha8Rng::seed_from_u64(77);
    for _ in 0..n {
        let (p, jf, kf) = random_instance(&mut rng);
        compare_with_twin(&p, &jf, &kf, 3000);
    }
}

// ---------------------------------------------------------------------------------------------
// The inverse problem: an exact rational frame, its moment k (paper 000, k.beta chosen), the
// inverse problem for a body vector a and its orbital image b, and the direct problem for k.

fn rational_frame(qv: [i64; 4]) -> [[Rational; 3]; 3] {
    let [w, x, y, z] = qv.map(Rational::from);
    let n = &w * &w + &x * &x + &y * &y + &z * &z;
    let two = Rational::from(2);
    let one = Rational::from(1);
    let c = |v: Rational| v / &n;
    // columns of the rotation matrix (orbital -> body): alpha, beta, gamma
    let alpha = [
        &one - c(&two * (&y * &y + &z * &z)),
        c(&two * (&x * &y + &w * &z)),
        c(&two * (&x * &z - &w * &y)),
    ];
    let beta = [
        c(&two * (&x * &y - &w * &z)),
        &one - c(&two * (&x * &x + &z * &z)),
        c(&two * (&y * &z + &w * &x)),
    ];
    let gamma = [
        c(&two * (&x * &z + &w * &y)),
        c(&two * (&y * &z - &w * &x)),
        &one - c(&two * (&x * &x + &y * &y)),
    ];
    [alpha, beta, gamma]
}

/// Planted equilibria: a rational frame, its body axes permuted (and one negated, to stay a
/// rotation) so that `J_i = q_i - min q + 1` with `q = p x (1, 1, 1)`, `p_i = alpha_i gamma_i`,
/// is increasing; then `alpha.J.gamma = J.p = 0` (as `p.(1,1,1) = alpha.gamma = 0`).
fn planted() -> Vec<([Rational; 3], [[Rational; 3]; 3])> {
    let mut out = Vec::new();
    for qv in [
        [3, 1, -2, 1],
        [1, 2, 2, -1],
        [5, -1, 2, 3],
        [2, 3, -1, 1],
        [4, 1, 1, -2],
    ] {
        let frame = rational_frame(qv);
        let p: Vec<Rational> = (0..3).map(|i| &frame[0][i] * &frame[2][i]).collect();
        let qq = [&p[1] - &p[2], &p[2] - &p[0], &p[0] - &p[1]];
        let mut perm = [0usize, 1, 2];
        perm.sort_by(|&x, &y| qq[x].cmp(&qq[y]));
        if qq[perm[0]] == qq[perm[1]] || qq[perm[1]] == qq[perm[2]] {
            continue;
        }
        let odd = [[0, 2, 1], [1, 0, 2], [2, 1, 0]].contains(&perm);
        let f = frame.clone().map(|v| {
            let mut w = [0, 1, 2].map(|m| v[perm[m]].clone());
            if odd {
                w[0] = -w[0].clone();
            }
            w
        });
        let j = [0, 1, 2].map(|m| &qq[perm[m]] - &qq[perm[0]] + Rational::from(1));
        assert_eq!(
            &j[0] * &f[0][0] * &f[2][0] + &j[1] * &f[0][1] * &f[2][1] + &j[2] * &f[0][2] * &f[2][2],
            0u32
        );
        out.push((j, f));
    }
    out
}

#[test]
fn inverse_problem_solutions_are_found_by_the_direct_problem() {
    let a = [q("2/7"), q("3/7"), q("6/7")];
    let cases = planted();
    assert!(cases.len() >= 3, "only {} planted frames", cases.len());
    for ((j, [al, be, ga]), kb) in cases
        .into_iter()
        .zip(["1/3", "0", "-2/5", "1", "0", "1/7", "-1"])
    {
        let k = gyrostatic_moment(&j, &al, &be, &ga, &q(kb));
        let dot =
            |u: &[Rational; 3], v: &[Rational; 3]| &u[0] * &v[0] + &u[1] * &v[1] + &u[2] * &v[2];
        let b = [dot(&a, &al), dot(&a, &be), dot(&a, &ga)];
        // the inverse problem finds this frame among its orientations for b
        let inv = Problem::from_numbers(
            j.clone().map(Into::into),
            a.clone().map(Into::into),
            b.clone().map(Into::into),
            InputOptions::default(),
        )
        .unwrap();
        let opts = SolveOptions {
            k_beta: q(kb),
            ..SolveOptions::default()
        };
        let (list, _) = inv.orientations(&opts);
        let alf = al.clone().map(|c| rational_to_f64_nearest(&c));
        let gaf = ga.clone().map(|c| rational_to_f64_nearest(&c));
        let kf = k.clone().map(|c| rational_to_f64_nearest(&c));
        assert!(
            list.iter().any(|o| dist(&mid(&o.alpha), &alf) < 1e-12
                && dist(&mid(&o.gamma), &gaf) < 1e-12
                && dist(&mid(&o.k), &kf) < 1e-12),
            "the inverse problem misses the planted frame"
        );
        // the direct problem for its k finds it too
        let p = DirectProblem::from_rationals(j.clone(), k).unwrap();
        let s = p.solve(&DirectOptions::default()).unwrap();
        check_structure(&s);
        assert!(
            s.equilibria.iter().any(|e| {
                (0..3).all(|i| e.alpha[i].contains(&al[i]) && e.gamma[i].contains(&ga[i]))
            }),
            "the direct problem misses the planted frame"
        );
    }
}

// ---------------------------------------------------------------------------------------------
// Physics: integrating the rigid-gyrostat equations from each equilibrium keeps it at rest.

fn drift(j: [f64; 3], k: [f64; 3], e: &Equilibrium, kick: f64) -> f64 {
    let (alpha, beta, gamma) = (mid(&e.alpha), mid(&e.beta), mid(&e.gamma));
    let sys = FnSystem::new(12, move |_t, y: &[f64], dy: &mut [f64]| {
        let w = [y[0], y[1], y[2]];
        let (al, be, ga) = ([y[3], y[4], y[5]], [y[6], y[7], y[8]], [y[9], y[10], y[11]]);
        let jw = [j[0] * w[0] + k[0], j[1] * w[1] + k[1], j[2] * w[2] + k[2]];
        let jg = [j[0] * ga[0], j[1] * ga[1], j[2] * ga[2]];
        let gyro = cross(&w, &jw);
        let grav = cross(&ga, &jg);
        let rel = [w[0] - be[0], w[1] - be[1], w[2] - be[2]];
        let (da, db, dg) = (cross(&al, &rel), cross(&be, &w), cross(&ga, &rel));
        for i in 0..3 {
            dy[i] = (-gyro[i] + 3.0 * grav[i]) / j[i];
            dy[3 + i] = da[i];
            dy[6 + i] = db[i];
            dy[9 + i] = dg[i];
        }
    });
    let mut y0 = vec![beta[0] + kick, beta[1], beta[2]];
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

#[test]
fn integrator_started_at_each_equilibrium_stays_at_rest() {
    for (j, k) in [
        (["1.1", "1.5", "1.9"], ["0.3", "-0.2", "0.25"]),
        (["1", "3/2", "2"], ["1/3", "-1/2", "0"]),
    ] {
        let s = solve(j, k);
        let jf = j.map(|c| rational_to_f64_nearest(&q(c)));
        let kf = k.map(|c| rational_to_f64_nearest(&q(c)));
        for e in &s.equilibria {
            let growth = drift(jf, kf, e, 1e-10) / 1e-10;
            let at_rest = drift(jf, kf, e, 0.0);
            assert!(
                at_rest < 1e-9f64.max(1e-14 * growth),
                "drift {at_rest:e} (growth {growth:e})"
            );
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The CLI.

fn cli(args: &[&str], stdin: Option<&str>) -> (i32, String, String) {
    use std::io::Write;
    use std::process::{Command, Stdio};
    let mut c = Command::new(env!("CARGO_BIN_EXE_resultant-cli"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    if let Some(s) = stdin {
        c.stdin.take().unwrap().write_all(s.as_bytes()).unwrap();
    } else {
        drop(c.stdin.take());
    }
    let o = c.wait_with_output().unwrap();
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

#[test]
fn cli_equilibria_json_batch_and_errors() {
    let (code, out, _) = cli(
        &[
            "equilibria",
            "--J",
            "1.1,1.5,1.9",
            "--k",
            "0.3,-0.2,0.25",
            "--format",
            "json",
            "--digits",
            "12",
        ],
        None,
    );
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["ok"], true);
    assert_eq!(v["counts"]["equilibria"], 16);
    assert_eq!(v["continuum"], false);
    let eqs = v["equilibria"].as_array().unwrap();
    assert_eq!(eqs.len(), 16);
    let c = &v["counts"];
    let total: u64 = ["lyapunov", "gyroscopic", "unstable", "undecided"]
        .iter()
        .map(|k| c[k].as_u64().unwrap())
        .sum();
    assert_eq!(total, 16);
    assert_eq!(c["lyapunov"], 2, "PROBLEM.md: 2 Lyapunov-stable");
    assert_eq!(c["unstable"], 14, "PROBLEM.md: 14 unstable");
    for e in eqs {
        for f in ["alpha", "beta", "gamma"] {
            assert_eq!(e[f].as_array().unwrap().len(), 3);
        }
        assert_eq!(e["quaternion"].as_array().unwrap().len(), 4);
        assert!(
            e["residual"].is_string()
                && e["stability"]["verdict"].is_string()
                && e["stability"]["reason"].is_string()
        );
    }
    // k = 0: 24, 4 Lyapunov-stable
    let (code, out, _) = cli(
        &[
            "equilibria",
            "--J",
            "1,2,3",
            "--k",
            "0,0,0",
            "--format",
            "json",
        ],
        None,
    );
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["counts"]["equilibria"], 24);
    assert_eq!(v["counts"]["lyapunov"], 4);
    // batch: one line per input line, in order, errors naming the field
    let input = r#"{"id": "a", "J": [1.1, 1.5, 1.9], "k": ["0.3", "-0.2", "0.25"]}
{"id": 2, "J": [1, 2], "k": [0, 0, 0]}
{"id": 3, "J": "1,2,3", "k": [0, "x", 0]}
{"id": 4, "J": [3, 2, 1], "k": [0, 0, 0]}
"#;
    let (code, out, _) = cli(&["equilibria", "--batch", "-"], Some(input));
    assert_eq!(code, 0);
    let lines: Vec<serde_json::Value> = out
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 4);
    assert_eq!(lines[0]["id"], "a");
    assert_eq!(lines[0]["counts"]["equilibria"], 16);
    assert_eq!(lines[1]["ok"], false);
    assert_eq!(lines[1]["error"]["field"], "J");
    assert_eq!(lines[2]["error"]["field"], "k");
    assert_eq!(lines[3]["error"]["field"], "J");
    // usage errors exit 2
    let (code, _, err) = cli(&["equilibria", "--J", "1,2,3", "--k", "1,2"], None);
    assert_eq!(code, 2, "{err}");
    let (code, _, err) = cli(&["equilibria", "--J", "0,2,3", "--k", "1,2,3"], None);
    assert_eq!(code, 2);
    assert!(err.contains("J"));
}

#[test]
fn cli_bifurcations_along_a_ray() {
    let (code, out, err) = cli(
        &[
            "equilibria",
            "--J",
            "1,3/2,2",
            "--k-direction",
            "1,2,3",
            "--bifurcations",
            "--kappa-max",
            "3",
            "--format",
            "json",
        ],
        None,
    );
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["ok"], true);
    let iv = v["intervals"].as_array().unwrap();
    let b = v["bifurcations"].as_array().unwrap();
    assert_eq!(iv.len(), b.len() + 1);
    assert_eq!(iv[0]["kappa_lo"], "0");
    // near kappa = 0 the 24 equilibria of the rigid body persist (all simple), 4 stable
    assert_eq!(iv[0]["equilibria"], 24);
    assert_eq!(iv[0]["lyapunov"], 4);
    for w in iv.windows(2) {
        assert_eq!(w[0]["kappa_hi"], w[1]["kappa_lo"]);
        assert!(w[0]["equilibria"] != w[1]["equilibria"] || w[0]["lyapunov"] != w[1]["lyapunov"]);
    }
    // the counts on each interval agree with a direct solve at an interior point
    for (i, w) in iv.iter().enumerate() {
        let lo: f64 = w["kappa_lo"].as_str().unwrap().parse().unwrap();
        let hi: f64 = w["kappa_hi"].as_str().unwrap().parse().unwrap();
        let m = Rational::try_from_float_simplest(0.5 * (lo + hi)).unwrap();
        let k = [1, 2, 3].map(|c| &m * Rational::from(c));
        let s = DirectProblem::from_rationals([q("1"), q("3/2"), q("2")], k)
            .unwrap()
            .solve(&DirectOptions::default())
            .unwrap();
        assert_eq!(
            s.count().unwrap() as u64,
            w["equilibria"].as_u64().unwrap(),
            "interval {i}"
        );
    }
}
