//! The inverse problem of paper 000 for a symmetric body (two or three equal moments).
//!
//! With `J = J_o I + D e_s e_s^T` (`D = J_s - J_o != 0`), `alpha.J.gamma = D alpha_s gamma_s`
//! for orthonormal `alpha`, `gamma`, so the orientations with `a` along `b` are those on the
//! circle `C b = a` with `alpha_s = 0` or `gamma_s = 0` (docs/theory.md, "Symmetric bodies").
//! Checks, each against a computation that shares nothing with the library's circle quartic:
//! - the closed-form count `2 [a_s^2 + a_alpha^2 < 1] + 2 [a_s^2 + a_gamma^2 < 1]` (generic
//!   inputs), and hand-derived edge cases (a tangency, `beta = +-e_s`, continua);
//! - every orientation satisfies `beta x (J beta + k) = 3 gamma x J gamma` on its enclosures
//!   (interval arithmetic), and has `alpha_s = 0` or `gamma_s = 0` exactly;
//! - the direct problem (`gyrostat::direct`, another reduction) for the `k` found contains it;
//! - the near-symmetric limit: `J2 = J1 + 10^-9` (or `J2 = J3 - 10^-9`) gives the same counts
//!   and nearby frames by the triaxial pipeline;
//! - the CLI: `count --J 1,1,3` answers, a spherical body is a continuum, `resultant` refuses.
//!
//! About 10 s in release mode.

mod common;

use common::random_unit;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use resultant_toolkit::exact::{parse_number, rational_to_f64_nearest, Rational, RationalInterval};
use resultant_toolkit::gyrostat::direct::{DirectOptions, DirectProblem};
use resultant_toolkit::gyrostat::{
    Branch, InputOptions, Orientation, Problem, SolveOptions, Symmetry,
};

fn q(s: &str) -> Rational {
    parse_number(s).unwrap()
}

fn problem(j: [Rational; 3], a: [Rational; 3], b: [Rational; 3]) -> Problem {
    Problem::new(j, a, b).unwrap()
}

fn sq(x: &Rational) -> Rational {
    x * x
}

/// Solutions of `alpha_s = 0` (or `gamma_s = 0`) on the circle: `alpha_s(theta) = a_s a_alpha +
/// sqrt((1 - a_s^2)(1 - a_alpha^2)) cos(theta - theta0)`.
fn factor_count(a_s: &Rational, c: &Rational) -> usize {
    let one = Rational::from(1u32);
    match (sq(a_s) + sq(c)).cmp(&one) {
        std::cmp::Ordering::Less => 2,
        std::cmp::Ordering::Equal => 1,
        std::cmp::Ordering::Greater => 0,
    }
}

fn icross(u: &[RationalInterval; 3], v: &[RationalInterval; 3]) -> [RationalInterval; 3] {
    [
        u[1].mul(&v[2]).sub(&u[2].mul(&v[1])),
        u[2].mul(&v[0]).sub(&u[0].mul(&v[2])),
        u[0].mul(&v[1]).sub(&u[1].mul(&v[0])),
    ]
}

fn ij(j: &[Rational; 3], v: &[RationalInterval; 3]) -> [RationalInterval; 3] {
    [0, 1, 2].map(|i| v[i].scale(&j[i]))
}

/// (E) on the enclosures: `beta x (J beta + k) - 3 gamma x J gamma` contains 0.
fn equation_holds(j: &[Rational; 3], o: &Orientation) -> bool {
    let jb = ij(j, &o.beta);
    let jbk = [0, 1, 2].map(|i| jb[i].add(&o.k[i]));
    let lhs = icross(&o.beta, &jbk);
    let rhs = icross(&o.gamma, &ij(j, &o.gamma));
    (0..3).all(|i| {
        lhs[i]
            .sub(&rhs[i].scale(&Rational::from(3u32)))
            .contains_zero()
    })
}

fn mid(v: &[RationalInterval; 3]) -> [f64; 3] {
    v.clone().map(|c| rational_to_f64_nearest(&c.midpoint()))
}

fn dist(u: &[f64; 3], v: &[f64; 3]) -> f64 {
    (0..3).map(|i| (u[i] - v[i]).abs()).fold(0.0, f64::max)
}

fn symmetric_moments(kind: usize) -> ([Rational; 3], usize) {
    match kind {
        0 => ([q("1"), q("1"), q("3")], 2),
        1 => ([q("2"), q("7/2"), q("7/2")], 0),
        2 => ([q("3/2"), q("3/2"), q("5/4") + q("1")], 2),
        _ => ([q("1/3"), q("5"), q("5")], 0),
    }
}

#[test]
fn counts_match_the_closed_form_and_orientations_are_equilibria() {
    let mut rng = ChaCha8Rng::seed_from_u64(20);
    let mut checked = 0;
    let mut direct_checked = 0;
    let mut totals = [0usize; 5];
    for n in 0..160 {
        let (j, s) = symmetric_moments(n % 4);
        let (a, b) = (random_unit(&mut rng), random_unit(&mut rng));
        let p = problem(j.clone(), a.clone(), b.clone());
        assert_eq!(p.symmetry(), Symmetry::Axisymmetric { axis: s });
        // generic inputs only for the closed form (no tangency, beta = +-e_s impossible)
        let one = Rational::from(1u32);
        if sq(&a[s]) + sq(&b[0]) == one || sq(&a[s]) + sq(&b[2]) == one || sq(&a[s]) == sq(&b[1]) {
            continue;
        }
        let expect = factor_count(&a[s], &b[0]) + factor_count(&a[s], &b[2]);
        let c = p.counts();
        assert!(!c.continuum);
        assert_eq!(c.real_roots, None);
        assert_eq!(
            (c.orientations_b, c.orientations_mirror),
            (expect, expect),
            "{p:?}"
        );
        totals[expect] += 1;
        let k_beta = Rational::from_signeds(n as i64 % 5 - 2, 3);
        let opts = SolveOptions { k_beta, bits: 96 };
        let (list, continuum) = p.orientations(&opts);
        assert!(!continuum);
        assert_eq!(list.len(), 2 * expect);
        for o in &list {
            assert_eq!(o.branch, Branch::Circle);
            assert!(equation_holds(&j, o), "(E) fails on {o:?}");
            // alpha_s = 0 or gamma_s = 0, exactly (printed as the point 0)
            let z = RationalInterval::point(Rational::from(0u32));
            assert!(o.alpha[s] == z || o.gamma[s] == z, "{o:?}");
            assert!(o.residual < Rational::from_signeds(1, 1_000_000_000_000_000_000i64));
        }
        // the direct problem for the k found contains the orientation (a few per kind)
        if n < 24 {
            for o in list.iter().take(2) {
                let k = o.k.clone().map(|c| c.midpoint());
                // k's enclosure is a point only for exact inputs: use the midpoint of a tight
                // enclosure, whose direct solution is within its width of this orientation
                let dp = DirectProblem::from_rationals(j.clone(), k).unwrap();
                let ds = dp.solve(&DirectOptions::default()).unwrap();
                assert!(ds.continuum.is_none());
                let found = ds.equilibria.iter().any(|e| {
                    dist(&mid(&e.alpha), &mid(&o.alpha)) < 1e-12
                        && dist(&mid(&e.gamma), &mid(&o.gamma)) < 1e-12
                });
                assert!(found, "the direct problem misses {o:?}");
                direct_checked += 1;
            }
        }
        checked += 1;
    }
    assert!(checked >= 120, "only {checked} generic instances");
    assert!(direct_checked >= 20);
    // every count 0, 2, 4 occurs
    assert!(
        totals[0] > 0 && totals[2] > 0 && totals[4] > 0,
        "{totals:?}"
    );
}

#[test]
fn edge_cases_tangency_beta_on_the_axis_and_continua() {
    let j = [q("1"), q("1"), q("3")];
    let a = [q("2/7"), q("3/7"), q("6/7")];
    // beta = +e3 (a_beta = a_3): alpha_3 = gamma_3 = 0 at one orientation, shared by both
    // factors: 2 + 2 - 1 = 3, for b and (beta = -e3) for the mirror
    let p = problem(j.clone(), a.clone(), [q("2/7"), q("6/7"), q("3/7")]);
    let c = p.counts();
    assert_eq!((c.orientations_b, c.orientations_mirror), (3, 3));
    let (list, _) = p.orientations(&SolveOptions::default());
    let on_axis = list
        .iter()
        .filter(|o| (0..2).all(|i| o.beta[i].contains_zero()))
        .count();
    assert_eq!(
        on_axis, 2,
        "one beta = +-e3 orientation for b and one for the mirror"
    );
    for o in &list {
        assert!(equation_holds(&j, o));
    }
    // tangency: a_3^2 + a_alpha^2 = 1 (a double root of alpha_3(theta)), a_3^2 + a_gamma^2 > 1
    let a2 = [q("0"), q("3/5"), q("4/5")];
    let p = problem(j.clone(), a2.clone(), [q("3/5"), q("0"), q("4/5")]);
    let c = p.counts();
    assert_eq!(
        (c.orientations_b, c.orientations_mirror, c.continuum),
        (1, 1, false)
    );
    // continua: a = e3 with a_alpha = 0 (alpha_3 = 0 on the whole circle)
    let p = problem(
        j.clone(),
        [q("0"), q("0"), q("1")],
        [q("0"), q("3/5"), q("4/5")],
    );
    assert!(p.counts().continuum);
    // a_gamma = 1 with a orthogonal to the axis (gamma = a, gamma_3 = 0 throughout)
    let p = problem(
        j.clone(),
        [q("3/5"), q("4/5"), q("0")],
        [q("0"), q("0"), q("1")],
    );
    assert!(p.counts().continuum);
    // a spherical body: alpha.J.gamma = J1 alpha.gamma = 0 everywhere
    let p = problem(
        [q("2"), q("2"), q("2")],
        a.clone(),
        [q("1/9"), q("4/9"), q("8/9")],
    );
    assert_eq!(p.symmetry(), Symmetry::Spherical);
    let c = p.counts();
    assert!(c.continuum);
    assert_eq!((c.orientations_b, c.orientations_mirror), (0, 0));
    // validation: decreasing moments still refused; a symmetric body needs exactly unit input
    let e = Problem::new([q("2"), q("1"), q("1")], a.clone(), a.clone()).unwrap_err();
    assert_eq!(e.kind.as_str(), "moments_not_strictly_ordered");
    let e = Problem::from_numbers(
        ["1", "1", "3"].map(Into::into),
        ["2/7", "3/7", "6/7"].map(Into::into),
        ["0.1111111111111111", "4/9", "8/9"].map(Into::into),
        InputOptions::default(),
    )
    .unwrap_err();
    assert_eq!((e.kind.as_str(), e.field.as_str()), ("not_unit", "b"));
    let ok = Problem::from_numbers(
        ["1", "1", "3"].map(Into::into),
        ["2/7", "3/7", "6/7"].map(Into::into),
        ["0.1111111111111111", "4/9", "8/9"].map(Into::into),
        InputOptions { normalize: true },
    );
    assert!(ok.is_ok());
}

#[test]
fn near_symmetric_bodies_have_the_same_counts_and_nearby_frames() {
    let mut rng = ChaCha8Rng::seed_from_u64(2020);
    let eps = Rational::from_signeds(1, 1_000_000_000);
    let mut compared = 0;
    for n in 0..60 {
        let (j, _) = symmetric_moments(n % 4);
        let mut jt = j.clone();
        if j[0] == j[1] {
            jt[1] = &j[1] + &eps;
        } else {
            jt[1] = &j[1] - &eps;
        }
        let (a, b) = (random_unit(&mut rng), random_unit(&mut rng));
        let ps = problem(j.clone(), a.clone(), b.clone());
        let pt = problem(jt.clone(), a, b);
        assert_eq!(pt.symmetry(), Symmetry::Triaxial);
        let (cs, ct) = (ps.counts(), pt.counts());
        assert_eq!(
            (cs.orientations_b, cs.orientations_mirror),
            (ct.orientations_b, ct.orientations_mirror),
            "{ps:?}"
        );
        let opts = SolveOptions::default();
        let (ls, _) = ps.orientations(&opts);
        let (lt, _) = pt.orientations(&opts);
        for o in &ls {
            assert!(
                lt.iter().any(|t| t.realises == o.realises
                    && dist(&mid(&t.alpha), &mid(&o.alpha)) < 1e-5
                    && dist(&mid(&t.gamma), &mid(&o.gamma)) < 1e-5),
                "no nearby triaxial orientation for {o:?}"
            );
        }
        compared += 1;
    }
    assert_eq!(compared, 60);
}

fn cli(args: &[&str]) -> (i32, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_resultant-cli"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned() + &String::from_utf8_lossy(&out.stderr),
    )
}

#[test]
fn cli_counts_and_solves_symmetric_bodies() {
    let case = [
        "--a",
        "2/7,3/7,6/7",
        "--b",
        "1/9,4/9,8/9",
        "--format",
        "json",
    ];
    let run = |j: &str, cmd: &str| {
        let mut args = vec![cmd, "--J", j];
        args.extend_from_slice(&case);
        let (code, out) = cli(&args);
        assert_eq!(code, 0, "{out}");
        serde_json::from_str::<serde_json::Value>(out.trim()).unwrap()
    };
    let c = run("1,1,3", "count");
    assert_eq!(c["real_roots"], serde_json::Value::Null);
    assert_eq!(c["continuum"], false);
    assert_eq!(c["path"], "exact");
    let a = [q("2/7"), q("3/7"), q("6/7")];
    let b = [q("1/9"), q("4/9"), q("8/9")];
    let expect = factor_count(&a[2], &b[0]) + factor_count(&a[2], &b[2]);
    assert_eq!(c["orientations_b"], expect);
    let s = run("1,1,3", "solve");
    assert_eq!(s["orientations"].as_array().unwrap().len(), 2 * expect);
    assert!(s["note"].as_str().unwrap().contains("symmetric body"));
    let sph = run("2,2,2", "count");
    assert_eq!(sph["continuum"], true);
    let (code, out) = cli(&[
        "resultant",
        "--J",
        "1,3,3",
        "--a",
        "2/7,3/7,6/7",
        "--b",
        "1/9,4/9,8/9",
    ]);
    assert_eq!(code, 2, "{out}");
    assert!(out.contains("J: two moments are equal"), "{out}");
}

// ---------------------------------------------------------------------------------------------
// The direct problem: continua of a symmetric body, enumerated (docs/direct.md).

fn cross3(u: &[f64; 3], v: &[f64; 3]) -> [f64; 3] {
    [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ]
}

/// The frames `(alpha, beta, gamma)` (body coordinates) whose body axis `e_s` has orbital
/// coordinates `u`, at angle `phi` about it.
fn frame_with_axis(s: usize, u: [f64; 3], phi: f64) -> [[f64; 3]; 3] {
    let n = |v: [f64; 3]| {
        let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        v.map(|c| c / l)
    };
    let u = n(u);
    let helper = if u[0].abs() < 0.9 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let p = n(cross3(&u, &helper));
    let r = cross3(&u, &p);
    let v1 = [0, 1, 2].map(|i| phi.cos() * p[i] + phi.sin() * r[i]);
    let v2 = cross3(&u, &v1);
    let mut v = [[0.0; 3]; 3];
    v[s] = u;
    v[(s + 1) % 3] = v1;
    v[(s + 2) % 3] = v2;
    // alpha_i = v_i[0], beta_i = v_i[1], gamma_i = v_i[2]
    [0, 1, 2].map(|row| [v[0][row], v[1][row], v[2][row]])
}

fn residual_e(j: &[f64; 3], k: &[f64; 3], f: &[[f64; 3]; 3]) -> f64 {
    let [_, b, g] = f;
    let jbk = [0, 1, 2].map(|i| j[i] * b[i] + k[i]);
    let jg = [0, 1, 2].map(|i| j[i] * g[i]);
    let l = cross3(b, &jbk);
    let r = cross3(g, &jg);
    (0..3)
        .map(|i| (l[i] - 3.0 * r[i]).abs())
        .fold(0.0, f64::max)
}

#[test]
fn direct_problem_enumerates_the_continua_of_a_symmetric_body() {
    use resultant_toolkit::gyrostat::direct::ContinuumFamily;
    // (J, k_s, expected families): D = J_s - J_o; 2 + 2 [|k_s| < |D|] + 2 [|k_s| < 4 |D|]
    let cases: [([&str; 3], usize, &str, usize); 6] = [
        (["1", "1", "3"], 2, "0", 6),
        (["1", "1", "3"], 2, "1", 6),
        (["1", "1", "3"], 2, "-5", 4),
        (["1", "1", "3"], 2, "9", 2),
        (["1", "5/2", "5/2"], 0, "2/3", 6),
        (["1", "5/2", "5/2"], 0, "-4", 4),
    ];
    for (j, s, ks, expect) in cases {
        let mut k = ["0", "0", "0"];
        k[s] = ks;
        let sol = DirectProblem::new(j.map(Into::into), k.map(Into::into))
            .unwrap()
            .solve(&DirectOptions::default())
            .unwrap();
        assert!(sol.continuum.is_some() && sol.equilibria.is_empty());
        assert_eq!(sol.continua.len(), expect, "{j:?} {k:?}");
        let jf = j.map(|c| rational_to_f64_nearest(&q(c)));
        let kf = k.map(|c| rational_to_f64_nearest(&q(c)));
        let mut us = Vec::new();
        for f in &sol.continua {
            let ContinuumFamily::AxisCircle {
                axis,
                axis_in_orbit_frame,
            } = f
            else {
                panic!("{f:?}")
            };
            assert_eq!(*axis, s);
            let u = mid(axis_in_orbit_frame);
            // every frame of the circle is an equilibrium
            for phi in [0.0, 0.7, 2.1, 4.0] {
                let fr = frame_with_axis(s, u, phi);
                assert!(residual_e(&jf, &kf, &fr) < 1e-12, "{u:?} {phi}");
            }
            us.push(u);
        }
        // completeness: k tilted off the axis breaks the circles into isolated equilibria,
        // each near a family; every family with beta_s != +-1 keeps at least two (the
        // perturbation -eps beta_p is a sinusoid on the circle)
        let mut kt = k.map(q);
        kt[(s + 1) % 3] = Rational::from_signeds(1, 1000);
        let pert = DirectProblem::from_rationals(j.map(q), kt)
            .unwrap()
            .solve(&DirectOptions::default())
            .unwrap();
        assert!(pert.continuum.is_none());
        let mut near = vec![0usize; us.len()];
        for e in &pert.equilibria {
            let u = [mid(&e.alpha)[s], mid(&e.beta)[s], mid(&e.gamma)[s]];
            let best = (0..us.len())
                .min_by(|&x, &y| dist(&us[x], &u).total_cmp(&dist(&us[y], &u)))
                .unwrap();
            assert!(
                dist(&us[best], &u) < 0.05,
                "{u:?} is near no family of {us:?}"
            );
            near[best] += 1;
        }
        for (u, n) in us.iter().zip(&near) {
            if u[1].abs() < 0.999 {
                assert!(*n >= 2, "family {u:?} has {n} perturbed equilibria");
            }
        }
    }
    // spherical body: beta = +-k/|k|, or every orientation for k = 0
    let sol = DirectProblem::new(
        ["2", "2", "2"].map(Into::into),
        ["3", "0", "4"].map(Into::into),
    )
    .unwrap()
    .solve(&DirectOptions::default())
    .unwrap();
    assert_eq!(sol.continua.len(), 2);
    for f in &sol.continua {
        let ContinuumFamily::NormalCircle { beta } = f else {
            panic!("{f:?}")
        };
        let b = mid(beta);
        assert!((b[0].abs() - 0.6).abs() < 1e-15 && (b[2].abs() - 0.8).abs() < 1e-15);
    }
    let sol = DirectProblem::new(
        ["2", "2", "2"].map(Into::into),
        ["0", "0", "0"].map(Into::into),
    )
    .unwrap()
    .solve(&DirectOptions::default())
    .unwrap();
    assert_eq!(sol.continua, vec![ContinuumFamily::Everything]);
    // the CLI prints them
    let (code, out) = cli(&[
        "equilibria",
        "--J",
        "1,1,3",
        "--k",
        "0,0,1",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{out}");
    let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    assert_eq!(v["continuum"], true);
    assert_eq!(v["continua"].as_array().unwrap().len(), 6);
    assert_eq!(v["continua"][0]["symmetry_axis"], "e3");
}
