//! `gyrostat::inertia`: a full inertia tensor in the user's body axes against the diagonal case
//! it comes from. The tensor is `R diag(J) R^T` for an exact rational rotation `R` (the Cayley
//! transform `(I - S)(I + S)^{-1}` of a random rational skew matrix `S`, built here, not with
//! the library's rotation code) and `a_user = R a`: the counts must be those of the diagonal
//! case, and every printed orientation, read back as numbers, must be `R` times the diagonal
//! case's (the quaternion through its DCM). The rounded case is checked against the
//! frame-invariant equilibrium equations with the tensor the library says it solved.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use resultant_toolkit::exact::{rational_to_f64_nearest, Rational};
use resultant_toolkit::gyrostat::inertia::{InertiaErrorKind, InertiaTensor, Mat3, PrincipalKind};
use resultant_toolkit::gyrostat::{Number, Problem, SolveRequest};

type M = [[Rational; 3]; 3];

fn q(n: i64, d: i64) -> Rational {
    Rational::from_signeds(n, d)
}

fn mul(a: &M, b: &M) -> M {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| &a[i][0] * &b[0][j] + &a[i][1] * &b[1][j] + &a[i][2] * &b[2][j])
    })
}

fn tr(a: &M) -> M {
    std::array::from_fn(|i| std::array::from_fn(|j| a[j][i].clone()))
}

fn det(m: &M) -> Rational {
    &m[0][0] * (&m[1][1] * &m[2][2] - &m[1][2] * &m[2][1])
        - &m[0][1] * (&m[1][0] * &m[2][2] - &m[1][2] * &m[2][0])
        + &m[0][2] * (&m[1][0] * &m[2][1] - &m[1][1] * &m[2][0])
}

fn inverse(m: &M) -> M {
    let d = det(m);
    let c = |i: usize, j: usize| {
        let r: Vec<usize> = (0..3).filter(|&k| k != i).collect();
        let s: Vec<usize> = (0..3).filter(|&k| k != j).collect();
        let minor = &m[r[0]][s[0]] * &m[r[1]][s[1]] - &m[r[0]][s[1]] * &m[r[1]][s[0]];
        if (i + j).is_multiple_of(2) {
            minor
        } else {
            -minor
        }
    };
    // inverse = adj / det, adj[i][j] = cofactor[j][i]
    std::array::from_fn(|i| std::array::from_fn(|j| c(j, i) / &d))
}

fn eye() -> M {
    std::array::from_fn(|i| std::array::from_fn(|j| Rational::from(u32::from(i == j))))
}

/// The Cayley transform of the skew matrix of `s`: an exact rational rotation.
fn cayley(s: [Rational; 3]) -> M {
    let z = Rational::from(0u32);
    let sk: M = [
        [z.clone(), -s[2].clone(), s[1].clone()],
        [s[2].clone(), z.clone(), -s[0].clone()],
        [-s[1].clone(), s[0].clone(), z],
    ];
    let i = eye();
    let minus: M = std::array::from_fn(|r| std::array::from_fn(|c| &i[r][c] - &sk[r][c]));
    let plus: M = std::array::from_fn(|r| std::array::from_fn(|c| &i[r][c] + &sk[r][c]));
    mul(&minus, &inverse(&plus))
}

fn apply(m: &M, v: &[Rational; 3]) -> [Rational; 3] {
    std::array::from_fn(|i| &m[i][0] * &v[0] + &m[i][1] * &v[1] + &m[i][2] * &v[2])
}

/// A random exactly unit rational vector (inverse stereographic projection).
fn unit(rng: &mut ChaCha8Rng) -> [Rational; 3] {
    loop {
        let (p, qq, r) = (
            rng.random_range(-9i64..=9),
            rng.random_range(-9i64..=9),
            rng.random_range(-9i64..=9),
        );
        let n = p * p + qq * qq + r * r;
        if n == 0 || p * qq * r == 0 {
            continue;
        }
        return [
            q(2 * p * r, n),
            q(2 * qq * r, n),
            q(r * r - p * p - qq * qq, n),
        ];
    }
}

fn f(s: &str) -> f64 {
    s.parse().expect("a printed decimal")
}

fn fv(m: &M, v: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| {
        (0..3)
            .map(|k| rational_to_f64_nearest(&m[i][k]) * v[k])
            .sum()
    })
}

/// The DCM `v_body = C v_orbital` of a scalar-first Hamilton quaternion.
fn dcm(qv: [f64; 4]) -> [[f64; 3]; 3] {
    let [w, x, y, z] = qv;
    [
        [
            w * w + x * x - y * y - z * z,
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            w * w - x * x + y * y - z * z,
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            w * w - x * x - y * y + z * z,
        ],
    ]
}

fn close(u: [f64; 3], v: [f64; 3], tol: f64) -> bool {
    (0..3).all(|i| (u[i] - v[i]).abs() <= tol)
}

#[test]
fn tensor_input_matches_the_diagonal_case_under_random_rational_rotations() {
    let mut rng = ChaCha8Rng::seed_from_u64(21);
    let mut checked = 0;
    for _ in 0..6 {
        let mut js: Vec<i64> = Vec::new();
        while js.len() < 3 {
            let x = rng.random_range(1i64..=20);
            if !js.contains(&x) {
                js.push(x);
            }
        }
        js.sort();
        let j = [q(js[0], 1), q(js[1], 1), q(js[2], 1)];
        let s = std::array::from_fn(|_| q(rng.random_range(-7i64..=7), rng.random_range(1i64..=5)));
        let r = cayley(s);
        assert_eq!(
            mul(&r, &tr(&r)),
            eye(),
            "the Cayley transform is orthogonal"
        );
        let d: M = std::array::from_fn(|i| {
            std::array::from_fn(|k| {
                if i == k {
                    j[i].clone()
                } else {
                    Rational::from(0u32)
                }
            })
        });
        let tensor = InertiaTensor::from_matrix(&mul(&mul(&r, &d), &tr(&r)));
        let (a, b) = (unit(&mut rng), unit(&mut rng));
        let a_user = apply(&r, &a);
        let axes = tensor.principal().expect("positive definite");
        // rational eigenvalues (J) and rational unit eigenvectors (the columns of R): exact
        assert_eq!(axes.kind(), &PrincipalKind::Exact);
        assert_eq!(axes.moments(), &j);
        assert_eq!(axes.solved_tensor(), *tensor.matrix());
        let p_rot = axes
            .problem(
                a_user.clone().map(Number::Exact),
                b.clone().map(Number::Exact),
                Default::default(),
            )
            .expect("valid");
        let p_diag = Problem::new(j.clone(), a.clone(), b.clone()).expect("valid");
        let request = SolveRequest::digits(15);
        let diag = p_diag.solve(&request);
        let rot = axes.rotate_solution(&p_rot, &p_rot.solve(&request), &Rational::from(0u32));
        assert_eq!(
            diag.counts, rot.counts,
            "counts do not depend on the body axes"
        );
        assert_eq!(diag.printed.len(), rot.printed.len());
        // each rotated orientation is R times exactly one diagonal orientation
        let mut used = vec![false; diag.printed.len()];
        for o in &rot.printed {
            assert!(o.certified);
            let alpha = o.alpha.each_ref().map(|s| f(s));
            let gamma = o.gamma.each_ref().map(|s| f(s));
            let k = o.k.each_ref().map(|s| f(s));
            let found = diag.printed.iter().enumerate().position(|(i, e)| {
                !used[i]
                    && close(alpha, fv(&r, e.alpha.each_ref().map(|s| f(s))), 1e-13)
                    && close(gamma, fv(&r, e.gamma.each_ref().map(|s| f(s))), 1e-13)
                    && close(k, fv(&r, e.k.each_ref().map(|s| f(s))), 1e-11)
            });
            let i = found.expect("a matching diagonal-case orientation");
            used[i] = true;
            let e = &diag.printed[i];
            // quaternion: C_user = R C_diag, column by column
            let cu = dcm(o.quaternion.each_ref().map(|s| f(s)));
            let cd = dcm(e.quaternion.each_ref().map(|s| f(s)));
            for c in 0..3 {
                let col_u = [cu[0][c], cu[1][c], cu[2][c]];
                let col_d = fv(&r, [cd[0][c], cd[1][c], cd[2][c]]);
                assert!(close(col_u, col_d, 1e-13), "{col_u:?} vs {col_d:?}");
            }
            assert!(f(&o.quaternion[0]) >= 0.0);
            checked += 1;
        }
    }
    assert!(checked >= 6, "only {checked} orientations compared");
}

#[test]
fn a_diagonal_tensor_in_any_order_is_a_signed_permutation() {
    let t = InertiaTensor::from_components([q(3, 1), q(1, 1), q(2, 1), q(0, 1), q(0, 1), q(0, 1)]);
    let axes = t.principal().unwrap();
    assert_eq!(axes.kind(), &PrincipalKind::Permutation);
    assert_eq!(axes.moments(), &[q(1, 1), q(2, 1), q(3, 1)]);
    let p = axes.rotation();
    assert_eq!(det(p), q(1, 1));
    assert_eq!(mul(p, &tr(p)), eye());
    assert_eq!(mul(&mul(p, t.matrix()), &tr(p)), {
        let m: Mat3 = std::array::from_fn(|i| {
            std::array::from_fn(|k| {
                if i == k {
                    axes.moments()[i].clone()
                } else {
                    q(0, 1)
                }
            })
        });
        m
    });
    assert!(axes.note().is_some());
    let sorted = InertiaTensor::diagonal([q(1, 1), q(2, 1), q(3, 1)])
        .principal()
        .unwrap();
    assert!(sorted.is_identity() && sorted.note().is_none());
}

#[test]
fn irrational_axes_are_rounded_to_an_exact_rotation_and_say_how_far() {
    // eigenvalues (5 -+ sqrt 5)/2 and 5
    let t = InertiaTensor::from_components([q(2, 1), q(3, 1), q(5, 1), q(1, 1), q(0, 1), q(0, 1)]);
    t.check_physical(false).unwrap();
    let axes = t.principal().unwrap();
    let p = axes.rotation();
    assert_eq!(mul(p, &tr(p)), eye(), "exactly orthogonal");
    assert_eq!(det(p), q(1, 1));
    let PrincipalKind::Rounded {
        moment_enclosures,
        tensor_deviation,
    } = axes.kind().clone()
    else {
        panic!("irrational eigenvalues must be rounded")
    };
    let s5 = 5f64.sqrt();
    for (e, truth) in moment_enclosures
        .iter()
        .zip([(5.0 - s5) / 2.0, (5.0 + s5) / 2.0, 5.0])
    {
        assert!(e.width() < q(1, 1 << 40));
        let (lo, hi) = (
            rational_to_f64_nearest(&e.lo),
            rational_to_f64_nearest(&e.hi),
        );
        assert!(
            lo <= truth + 1e-15 && truth - 1e-15 <= hi,
            "{truth} outside [{lo}, {hi}]"
        );
    }
    // each true moment lies in its enclosure exactly: lambda^2 - 5 lambda + 5 changes sign
    for e in &moment_enclosures[..2] {
        let g = |x: &Rational| x * x - Rational::from(5u32) * x + Rational::from(5u32);
        assert!(g(&e.lo) * g(&e.hi) <= 0u32);
    }
    // the deviation is that of the tensor solved, recomputed here
    let solved = axes.solved_tensor();
    let dev = (0..9)
        .map(|n| {
            let d = &solved[n / 3][n % 3] - &t.matrix()[n / 3][n % 3];
            if d < 0u32 {
                -d
            } else {
                d
            }
        })
        .max()
        .unwrap();
    assert_eq!(dev, tensor_deviation);
    assert!(tensor_deviation < q(1, 1_000_000_000_000));
    assert!(axes.note().unwrap().contains("as rounded"));

    // the solution in the user's axes satisfies the frame-invariant equations with the solved
    // tensor: alpha.T.gamma = 0, a.alpha = a_alpha, a.gamma = a_gamma, k.alpha = -alpha.T.beta,
    // k.gamma = -4 gamma.T.beta
    let a = [q(2, 7), q(3, 7), q(6, 7)];
    let b = [q(1, 9), q(4, 9), q(8, 9)];
    let pp = axes
        .problem(
            a.clone().map(Number::Exact),
            b.clone().map(Number::Exact),
            Default::default(),
        )
        .unwrap();
    let sol = axes.rotate_solution(&pp, &pp.solve(&SolveRequest::digits(16)), &q(0, 1));
    assert!(!sol.printed.is_empty());
    let tf: [[f64; 3]; 3] =
        std::array::from_fn(|i| std::array::from_fn(|k| rational_to_f64_nearest(&solved[i][k])));
    let dotf = |u: [f64; 3], v: [f64; 3]| u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    let tv = |v: [f64; 3]| -> [f64; 3] { std::array::from_fn(|i| dotf(tf[i], v)) };
    let af = a.each_ref().map(rational_to_f64_nearest);
    for o in &sol.printed {
        let al = o.alpha.each_ref().map(|s| f(s));
        let be = o.beta.each_ref().map(|s| f(s));
        let ga = o.gamma.each_ref().map(|s| f(s));
        let k = o.k.each_ref().map(|s| f(s));
        assert!(dotf(al, tv(ga)).abs() < 1e-13);
        assert!((dotf(af, al) - 1.0 / 9.0).abs() < 1e-14);
        assert!((dotf(af, ga) - 8.0 / 9.0).abs() < 1e-14);
        assert!((dotf(k, al) + dotf(al, tv(be))).abs() < 1e-12);
        assert!((dotf(k, ga) + 4.0 * dotf(ga, tv(be))).abs() < 1e-12);
    }
}

#[test]
fn rational_eigenvalues_with_irrational_axes_keep_exact_moments() {
    // eigenvalues 1, 3, 5; eigenvectors (1, -1, 0)/sqrt 2, (1, 1, 0)/sqrt 2, e3
    let t = InertiaTensor::from_components([q(2, 1), q(2, 1), q(5, 1), q(1, 1), q(0, 1), q(0, 1)]);
    let axes = t.principal().unwrap();
    assert_eq!(axes.moments(), &[q(1, 1), q(3, 1), q(5, 1)]);
    let PrincipalKind::Rounded {
        moment_enclosures, ..
    } = axes.kind()
    else {
        panic!("sqrt 2 axes cannot be exact")
    };
    assert!(moment_enclosures.iter().all(|e| e.lo == e.hi));
}

#[test]
fn repeated_moments_pass_through_to_the_model() {
    // eigenvalues 1, 3, 3 (a symmetric body): the moments are exact, the model decides
    let t = InertiaTensor::from_components([q(2, 1), q(2, 1), q(3, 1), q(1, 1), q(0, 1), q(0, 1)]);
    let axes = t.principal().unwrap();
    assert_eq!(axes.moments(), &[q(1, 1), q(3, 1), q(3, 1)]);
    let p = axes.rotation();
    assert_eq!(mul(p, &tr(p)), eye());
    // the rotated a stays exactly unit (an exact rational rotation), so the symmetric body is
    // solved (by the circle method), with the distinct moment on the first principal axis
    let problem = axes
        .problem(
            ["2/7", "3/7", "6/7"].map(Into::into),
            ["1/9", "4/9", "8/9"].map(Into::into),
            Default::default(),
        )
        .unwrap();
    assert_eq!(
        problem.symmetry(),
        resultant_toolkit::gyrostat::Symmetry::Axisymmetric { axis: 0 }
    );
}

#[test]
fn non_physical_tensors_are_refused_with_the_reason() {
    let e = InertiaTensor::parse("1,2,3,0,5,0")
        .unwrap()
        .check_physical(true)
        .unwrap_err();
    assert_eq!(e.kind, InertiaErrorKind::NotPositiveDefinite);
    let t = InertiaTensor::parse("1,1,5,0,0,0").unwrap();
    assert_eq!(
        t.check_physical(false).unwrap_err().kind,
        InertiaErrorKind::TriangleInequality
    );
    t.check_physical(true).unwrap();
    // J3 = J1 + J2 is the physical limit (a flat plate)
    InertiaTensor::parse("1,2,3,0,0,0")
        .unwrap()
        .check_physical(false)
        .unwrap();
    // the same with products of inertia: eigenvalues 1, 3, 5 violate it (5 > 4)
    let rotated = InertiaTensor::parse("2,2,5,1,0,0").unwrap();
    assert_eq!(
        rotated.check_physical(false).unwrap_err().kind,
        InertiaErrorKind::TriangleInequality
    );
    assert_eq!(
        InertiaTensor::parse("1,2,3").unwrap_err().kind,
        InertiaErrorKind::Parse
    );
    let bad = InertiaTensor::parse("1,2,x,0,0,0").unwrap_err();
    assert!(bad.message.contains("Izz"), "{}", bad.message);
}

fn cli(args: &[&str]) -> (bool, String, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_resultant-cli"))
        .args(args)
        .output()
        .expect("runs");
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn cli_unsorted_j_and_inertia_are_the_sorted_case_in_the_users_axes() {
    let base = [
        "--a",
        "2/7",
        "--b",
        "1/9,4/9,8/9",
        "--digits",
        "14",
        "--format",
        "json",
    ];
    let run = |j: [&str; 2], a: &str| -> serde_json::Value {
        let mut args = vec!["solve", j[0], j[1]];
        args.extend(base.iter().copied());
        args[4] = a;
        let (ok, out, err) = cli(&args);
        assert!(ok, "{err}");
        serde_json::from_str(&out).unwrap()
    };
    let sorted = run(["--J", "1,2,3"], "2/7,3/7,6/7");
    // user axes (x, y, z) = principal (z, x, y): J = (3, 1, 2), a = (6/7, 2/7, 3/7)
    let unsorted = run(["--J", "3,1,2"], "6/7,2/7,3/7");
    let tensor = run(["--inertia", "3,1,2,0,0,0"], "6/7,2/7,3/7");
    assert!(sorted.get("note").is_none());
    assert!(unsorted["note"].as_str().unwrap().contains("sorted"));
    assert_eq!(unsorted["orientations"], tensor["orientations"]);
    assert_eq!(sorted["counts"], unsorted["counts"]);
    let so = sorted["orientations"].as_array().unwrap();
    let uo = unsorted["orientations"].as_array().unwrap();
    assert_eq!(so.len(), uo.len());
    for (s, u) in so.iter().zip(uo) {
        for key in ["alpha", "beta", "gamma", "k"] {
            // v_user = (v3, v1, v2): exact permutation of the certified strings
            for (ui, si) in [(0, 2), (1, 0), (2, 1)] {
                assert_eq!(u[key][ui], s[key][si], "{key}");
            }
        }
        // the quaternion: C_user = P^T C_principal with P^T e1 = e2, P^T e2 = e3, P^T e3 = e1
        let qf = |v: &serde_json::Value| -> [f64; 4] {
            std::array::from_fn(|i| f(v["quaternion"][i].as_str().unwrap()))
        };
        let (cu, cs) = (dcm(qf(u)), dcm(qf(s)));
        for c in 0..3 {
            assert!(close(
                [cu[0][c], cu[1][c], cu[2][c]],
                [cs[2][c], cs[0][c], cs[1][c]],
                1e-13
            ));
        }
    }
    let (ok, _, err) = cli(&[
        "count",
        "--inertia",
        "1,2,5,0,0,0",
        "--a",
        "2/7,3/7,6/7",
        "--b",
        "1/9,4/9,8/9",
    ]);
    assert!(!ok && err.contains("J3 > J1 + J2"), "{err}");
    let (ok, out, err) = cli(&[
        "count",
        "--inertia",
        "1,2,5,0,0,0",
        "--allow-nonphysical",
        "--a",
        "2/7,3/7,6/7",
        "--b",
        "1/9,4/9,8/9",
    ]);
    assert!(ok && out.contains("orientations realising b"), "{err}");
}

#[test]
fn cli_equilibria_with_unsorted_moments_rotates_k_in_and_the_frames_back() {
    let run = |j: &str, k: &str| -> serde_json::Value {
        let (ok, out, err) = cli(&[
            "equilibria",
            "--J",
            j,
            "--k",
            k,
            "--digits",
            "10",
            "--format",
            "json",
        ]);
        assert!(ok, "{err}");
        serde_json::from_str(&out).unwrap()
    };
    // user axes (x, y, z) = principal (z, x, y), as above: k_user = (k3, k1, k2)
    let sorted = run("1,2,3", "1/2,1/3,1/5");
    let unsorted = run("3,1,2", "1/5,1/2,1/3");
    assert_eq!(sorted["counts"], unsorted["counts"]);
    let s = sorted["equilibria"].as_array().unwrap();
    let u = unsorted["equilibria"].as_array().unwrap();
    assert_eq!(s.len(), u.len());
    // the same set of frames, each permuted: match by alpha and gamma
    let perm = |v: &serde_json::Value| -> Vec<String> {
        [2, 0, 1]
            .iter()
            .map(|&i| v[i].as_str().unwrap().to_string())
            .collect()
    };
    for e in u {
        let found = s.iter().any(|t| {
            ["alpha", "beta", "gamma"].iter().all(|key| {
                let ue: Vec<String> = (0..3)
                    .map(|i| e[key][i].as_str().unwrap().to_string())
                    .collect();
                ue == perm(&t[*key])
            }) && t["stability"]["verdict"] == e["stability"]["verdict"]
        });
        assert!(found, "{e}");
    }
}

/// The midpoint of an enclosure as a double.
fn mid(x: &resultant_toolkit::exact::RationalInterval) -> f64 {
    rational_to_f64_nearest(&x.midpoint())
}

#[test]
fn direct_problem_with_a_tensor_matches_the_diagonal_case_under_random_rational_rotations() {
    use resultant_toolkit::gyrostat::direct::{DirectOptions, DirectProblem};
    let mut rng = ChaCha8Rng::seed_from_u64(2121);
    let mut checked = 0;
    for _ in 0..3 {
        let mut js: Vec<i64> = Vec::new();
        while js.len() < 3 {
            let x = rng.random_range(5i64..=15);
            if !js.contains(&x) {
                js.push(x);
            }
        }
        js.sort();
        let j = [q(js[0], 4), q(js[1], 4), q(js[2], 4)];
        let k = std::array::from_fn(|_| q(rng.random_range(-6i64..=6), 10));
        let s = std::array::from_fn(|_| q(rng.random_range(-7i64..=7), rng.random_range(1i64..=5)));
        let r = cayley(s);
        let d: M = std::array::from_fn(|i| {
            std::array::from_fn(|c| {
                if i == c {
                    j[i].clone()
                } else {
                    Rational::from(0u32)
                }
            })
        });
        let tensor = InertiaTensor::from_matrix(&mul(&mul(&r, &d), &tr(&r)));
        let k_user = apply(&r, &k);
        let axes = tensor.principal().expect("positive definite");
        assert_eq!(axes.kind(), &PrincipalKind::Exact);
        assert_eq!(axes.moments(), &j);
        let options = DirectOptions::for_digits(15);
        let diag = DirectProblem::from_rationals(j.clone(), k.clone())
            .unwrap()
            .solve(&options)
            .unwrap();
        let principal = DirectProblem::from_rationals(j.clone(), axes.to_principal(&k_user))
            .unwrap()
            .solve(&options)
            .unwrap();
        let user = axes
            .rotate_direct_solution(&principal, 100)
            .expect("the quaternion is enclosed");
        assert_eq!(
            user.count(),
            diag.count(),
            "counts do not depend on the axes"
        );
        let mut used = vec![false; diag.equilibria.len()];
        for e in &user.equilibria {
            let alpha = e.alpha.each_ref().map(mid);
            let gamma = e.gamma.each_ref().map(mid);
            let i = diag
                .equilibria
                .iter()
                .enumerate()
                .position(|(i, d)| {
                    !used[i]
                        && close(alpha, fv(&r, d.alpha.each_ref().map(mid)), 1e-12)
                        && close(gamma, fv(&r, d.gamma.each_ref().map(mid)), 1e-12)
                })
                .expect("R times a diagonal-case equilibrium");
            used[i] = true;
            assert_eq!(e.stability.kind, diag.equilibria[i].stability.kind);
            // the quaternion: C_user = R C_diag, column by column
            let cu = dcm(e.quaternion.each_ref().map(mid));
            let cd = dcm(diag.equilibria[i].quaternion.each_ref().map(mid));
            for c in 0..3 {
                let col_u = [cu[0][c], cu[1][c], cu[2][c]];
                let col_d = fv(&r, [cd[0][c], cd[1][c], cd[2][c]]);
                assert!(close(col_u, col_d, 1e-12), "{col_u:?} vs {col_d:?}");
            }
            checked += 1;
        }
    }
    assert!(checked >= 24, "only {checked} equilibria compared");
}

#[test]
fn a_batch_line_with_inertia_is_the_principal_problem_and_its_rotation() {
    use resultant_toolkit::gyrostat::InputOptions;
    use resultant_toolkit::gyrostat::{parse_batch_line, BatchField};
    let case = parse_batch_line(
        r#"{"id": 9, "inertia": ["2", "2", "3", "1/2", "0", "0"], "a": ["2/7", "3/7", "6/7"], "b": ["1/9", "4/9", "8/9"], "k_beta": "1/3"}"#,
        InputOptions::default(),
    )
    .unwrap();
    let tensor = InertiaTensor::parse("2,2,3,1/2,0,0").unwrap();
    let axes = tensor.principal().unwrap();
    let p = axes
        .problem(
            ["2/7", "3/7", "6/7"].map(Into::into),
            ["1/9", "4/9", "8/9"].map(Into::into),
            InputOptions::default(),
        )
        .unwrap();
    assert_eq!(case.problem, p);
    assert_eq!(case.axes.as_ref(), Some(&axes));
    assert_eq!(case.k_beta, q(1, 3));
    // a line with "J" has no rotation; both keys, or a bad tensor, name the field "inertia"
    let plain = parse_batch_line(
        r#"{"J": [1, 2, 3], "a": [1, 0, 0], "b": [0, 0, 1]}"#,
        InputOptions::default(),
    )
    .unwrap();
    assert!(plain.axes.is_none());
    for bad in [
        r#"{"J": [1, 2, 3], "inertia": [1, 2, 3, 0, 0, 0], "a": [1, 0, 0], "b": [0, 0, 1]}"#,
        r#"{"inertia": [1, 2, 3, 0, 0], "a": [1, 0, 0], "b": [0, 0, 1]}"#,
        r#"{"inertia": [1, 2, "x", 0, 0, 0], "a": [1, 0, 0], "b": [0, 0, 1]}"#,
        r#"{"inertia": [1, 1, 3, 0, 0, 0], "a": [1, 0, 0], "b": [0, 0, 1]}"#,
        r#"{"inertia": [1, 2, 3, 5, 0, 0], "a": [1, 0, 0], "b": [0, 0, 1]}"#,
    ] {
        let e = parse_batch_line(bad, InputOptions::default()).unwrap_err();
        assert_eq!(e.field, Some(BatchField::Inertia), "{bad}: {e}");
    }
    // the triangle inequality can be waived on the line
    let ok = parse_batch_line(
        r#"{"inertia": [1, 1, 3, 0, 0, 0], "a": [1, 0, 0], "b": [0, 0, 1], "allow_nonphysical": true}"#,
        InputOptions::default(),
    )
    .unwrap();
    assert_eq!(ok.problem.moments(), &[q(1, 1), q(1, 1), q(3, 1)]);
    // a bad "a" on an inertia line is reported for "a"
    let e = parse_batch_line(
        r#"{"inertia": [1, 2, 3, 0, 0, 0], "a": [1, 1, 0], "b": [0, 0, 1]}"#,
        InputOptions::default(),
    )
    .unwrap_err();
    assert_eq!(e.field, Some(BatchField::A));
}
