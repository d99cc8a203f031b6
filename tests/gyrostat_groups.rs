//! Branch labels of the special groups 1-4 of the paper's system (3): each label is produced
//! on instances built for it, agrees between the direct exact solver and the exact test on the
//! circle method, and never appears on generic random instances.

mod common;

use common::{circle_point, random_moments, random_problem, random_unit, same_frame};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use resultant_toolkit::exact::{parse_number, Rational, RationalInterval};
use resultant_toolkit::gyrostat::{
    Branch, InputOptions, Number, Orientation, Problem, Realises, SolveOptions,
};

fn opts() -> SolveOptions {
    SolveOptions {
        bits: 100,
        ..SolveOptions::default()
    }
}

fn r(n: i64) -> Rational {
    Rational::from(n)
}

/// `v` contains `sign e_i` exactly.
fn is_axis(v: &[RationalInterval; 3], i: usize, sign: i64) -> bool {
    (0..3).all(|k| v[k].contains(&r(if k == i { sign } else { 0 })))
}

/// The group a frame enclosure is in, if its enclosures pin the zero pattern down (for
/// checking, not for deciding: the library decides exactly).
fn group_by_containment(o: &Orientation) -> Vec<Branch> {
    let z = |v: &[RationalInterval; 3]| [0, 1, 2].map(|i| v[i].contains(&r(0)));
    let (za, zg) = (z(&o.alpha), z(&o.gamma));
    let mut out = Vec::new();
    if za[0] && za[2] {
        out.push(Branch::Group1);
    }
    if za[1] && za[2] {
        out.push(Branch::Group2);
    }
    if zg[0] && zg[1] {
        out.push(Branch::Group3);
    }
    if zg[0] && zg[2] && !za[2] {
        out.push(Branch::Group4);
    }
    out
}

/// A unit `b` with `b[slot] = s a[axis]` and the other two components an exact rotation of the
/// remaining components of `a` (so `b` is exactly unit).
fn b_for(
    a: &[Rational; 3],
    axis: usize,
    s: i64,
    slot: usize,
    rng: &mut ChaCha8Rng,
) -> [Rational; 3] {
    let rest: Vec<Rational> = (0..3)
        .filter(|&k| k != axis)
        .map(|k| a[k].clone())
        .collect();
    let (c, sn) = circle_point(rng);
    let u = &c * &rest[0] - &sn * &rest[1];
    let w = &sn * &rest[0] + &c * &rest[1];
    let ai = &a[axis] * r(s);
    match slot {
        0 => [ai, u, w],
        _ => [u, w, ai],
    }
}

/// The groups whose input condition holds exactly: group 1 `a2^2 = a_alpha^2`, group 2
/// `a1^2 = a_alpha^2`, group 3 `a3^2 = a_gamma^2`, group 4 `a2^2 = a_gamma^2`.
fn possible_groups(p: &Problem) -> Vec<Branch> {
    let sq = |x: &Rational| x * x;
    let (a, b) = (p.a(), p.b());
    let mut out = Vec::new();
    for (g, i, slot) in [
        (Branch::Group1, 1, 0),
        (Branch::Group2, 0, 0),
        (Branch::Group3, 2, 2),
        (Branch::Group4, 1, 2),
    ] {
        if sq(&a[i]) == sq(&b[slot]) {
            out.push(g);
        }
    }
    out
}

/// Every orientation of `p`: labels from the direct solver agree with the exact labels of the
/// circle method, the counts agree with the circle method, and the axis-aligned vector is there.
fn check_groups(p: &Problem, want: Branch, label: &str) {
    let (list, continuum) = p.orientations(&opts());
    assert!(!continuum, "{label}");
    let (special, _) = p.special_orientations(&opts());
    let (cb, _) = p.circle_orientations(&opts());
    let (cm, _) = p.mirror().circle_orientations(&opts());
    // counts: the full answer against the circle method, for b and for the mirror
    let nb = list
        .iter()
        .filter(|o| o.realises != Realises::Mirror)
        .count();
    let nm = list.iter().filter(|o| o.realises != Realises::B).count();
    let self_mirror = p.b()[1] == 0u32;
    assert_eq!(nb, cb.len(), "{label}: b count");
    assert_eq!(
        nm,
        if self_mirror { cb.len() } else { cm.len() },
        "{label}: mirror count"
    );
    // labels only where the input condition holds
    let possible = possible_groups(p);
    for o in list.iter().chain(&cb).chain(&cm) {
        assert!(
            !o.branch.is_special() || possible.contains(&o.branch),
            "{label}"
        );
    }
    // the wanted label occurs
    assert!(
        special.iter().any(|o| o.branch == want),
        "{label}: no {} orientation",
        want.as_str()
    );
    // every special orientation has exactly one circle twin, with the same (exactly decided)
    // label and realising the same pointing
    for s in &special {
        assert!(s.branch.is_special());
        assert!(
            s.residual < parse_number("1e-25").unwrap(),
            "{label}: residual"
        );
        let twins: Vec<&Orientation> = match s.realises {
            Realises::B | Realises::Both => cb.iter().filter(|c| same_frame(s, c)).collect(),
            Realises::Mirror => cm.iter().filter(|c| same_frame(s, c)).collect(),
        };
        assert_eq!(
            twins.len(),
            1,
            "{label}: circle twin of {}",
            s.branch.as_str()
        );
        assert_eq!(twins[0].branch, s.branch, "{label}: labels agree");
        // the label is the lowest group the enclosures allow
        assert_eq!(group_by_containment(s).first(), Some(&s.branch), "{label}");
    }
    // conversely every circle orientation with a group label is a special one
    for c in cb.iter().chain(&cm) {
        if c.branch.is_special() {
            assert_eq!(
                special.iter().filter(|s| same_frame(s, c)).count(),
                1,
                "{label}: special twin of a circle {}",
                c.branch.as_str()
            );
        } else {
            assert_eq!(c.branch, Branch::Circle);
            assert!(
                group_by_containment(c).is_empty(),
                "{label}: unlabelled group member"
            );
        }
    }
    // generic-branch orientations are never in a group, and no orientation is listed twice
    for (i, o) in list.iter().enumerate() {
        if o.branch == Branch::Generic {
            assert!(group_by_containment(o).is_empty());
        }
        for q in &list[i + 1..] {
            assert!(
                !(same_frame(o, q) && o.realises == q.realises),
                "{label}: duplicate"
            );
        }
    }
}

#[test]
fn each_group_is_labelled_on_instances_built_for_it() {
    // (group, axis i of a, which component of b equals +-a_i, the fixed vector, its axis)
    let mut rng = ChaCha8Rng::seed_from_u64(31);
    let table = [
        (Branch::Group1, 1usize, 0usize), // a_alpha = +-a2: alpha = +-e2
        (Branch::Group2, 0, 0),           // a_alpha = +-a1: alpha = +-e1
        (Branch::Group3, 2, 2),           // a_gamma = +-a3: gamma = +-e3
        (Branch::Group4, 1, 2),           // a_gamma = +-a2: gamma = +-e2
    ];
    for (want, axis, slot) in table {
        let mut seen = 0;
        for case in 0..12 {
            let a = random_unit(&mut rng);
            let s = if case % 2 == 0 { 1 } else { -1 };
            let b = b_for(&a, axis, s, slot, &mut rng);
            if b.iter().any(|x| *x == 0u32) {
                continue;
            }
            let p = Problem::new(random_moments(&mut rng), a, b).unwrap();
            let label = format!("{} case {case}", want.as_str());
            check_groups(&p, want, &label);
            let (special, _) = p.special_orientations(&opts());
            for o in special.iter().filter(|o| o.branch == want) {
                let v = if slot == 0 { &o.alpha } else { &o.gamma };
                assert!(is_axis(v, axis, s), "{label}: axis-aligned vector");
                seen += 1;
            }
        }
        assert!(seen >= 12, "{}: {seen}", want.as_str());
    }
}

#[test]
fn orientations_in_two_groups_carry_the_lower_label() {
    // a_alpha = s a_i and a_gamma = s1 a_j (Statement 2): alpha = s e_i, gamma = s1 e_j
    let mut rng = ChaCha8Rng::seed_from_u64(32);
    let expected = |i: usize, j: usize| match (i, j) {
        (1, 2) => Branch::Group1, // also group 3
        (1, 0) => Branch::Group1,
        (0, 2) => Branch::Group2, // also group 3
        (0, 1) => Branch::Group2, // gamma = e2 but alpha3 = 0: not group 4
        (2, 1) => Branch::Group4, // alpha = e3, gamma = e2
        (2, 0) => unreachable!(),
        _ => unreachable!(),
    };
    for (i, j) in [(1, 2), (1, 0), (0, 2), (0, 1), (2, 1)] {
        for (s, s1) in [(1i64, 1i64), (-1, 1), (1, -1)] {
            let a = random_unit(&mut rng);
            let k = 3 - i - j;
            let b = [&a[i] * r(s), a[k].clone(), &a[j] * r(s1)];
            let p = Problem::new(random_moments(&mut rng), a, b).unwrap();
            let want = expected(i, j);
            let label = format!("alpha = {s} e{}, gamma = {s1} e{}", i + 1, j + 1);
            check_groups(&p, want, &label);
            let (special, _) = p.special_orientations(&opts());
            let hit: Vec<_> = special
                .iter()
                .filter(|o| is_axis(&o.alpha, i, s) && is_axis(&o.gamma, j, s1))
                .collect();
            assert_eq!(hit.len(), 1, "{label}");
            assert_eq!(hit[0].branch, want, "{label}");
        }
    }
}

#[test]
fn alpha_along_e3_or_gamma_along_e1_is_group_5() {
    // +-a3 = a_alpha or +-a1 = a_gamma (Statement 1 through the other variables): the
    // axis-aligned orientation has alpha3 != 0 and gamma1 != 0, the generic branch finds it
    // (x* = 0, resp. y* = 0) and no special label is given
    let mut rng = ChaCha8Rng::seed_from_u64(33);
    let mut tested = 0;
    for (axis, slot) in [(2usize, 0usize), (0, 2)] {
        for case in 0..8 {
            let a = random_unit(&mut rng);
            let s = if case % 2 == 0 { 1 } else { -1 };
            let b = b_for(&a, axis, s, slot, &mut rng);
            if b.iter().any(|x| *x == 0u32) {
                continue;
            }
            let p = Problem::new(random_moments(&mut rng), a, b).unwrap();
            if !possible_groups(&p).is_empty() {
                continue; // the rotation happened to produce another coincidence
            }
            tested += 1;
            let (special, _) = p.special_orientations(&opts());
            assert!(special.is_empty(), "axis {axis}, case {case}");
            let (list, _) = p.orientations(&opts());
            let hit: Vec<_> = list
                .iter()
                .filter(|o| {
                    let v = if slot == 0 { &o.alpha } else { &o.gamma };
                    is_axis(v, axis, s) && o.realises != Realises::Mirror
                })
                .collect();
            assert!(!hit.is_empty(), "axis {axis}, case {case}");
            assert!(hit.iter().all(|o| o.branch == Branch::Generic));
        }
    }
    assert!(tested >= 10, "{tested}");
}

#[test]
fn no_group_label_on_generic_random_instances() {
    let mut rng = ChaCha8Rng::seed_from_u64(34);
    for case in 0..150 {
        let p = random_problem(&mut rng);
        let (special, cont) = p.special_orientations(&opts());
        assert!(special.is_empty() && !cont, "case {case}");
        let (list, _) = p.orientations(&opts());
        assert!(
            list.iter().all(|o| o.branch == Branch::Generic),
            "case {case}"
        );
        let (cb, _) = p.circle_orientations(&opts());
        assert!(cb.iter().all(|o| o.branch == Branch::Circle), "case {case}");
    }
}

#[test]
fn groups_for_inputs_that_are_not_exactly_unit() {
    // decimals within 1e-12 of unit length: d = n - c^2 is then not a perfect square, the
    // group-1 solutions are irrational, decided exactly in Q(sqrt d)
    let num = |s: &str| Number::Text(s.to_string());
    let p = Problem::from_numbers(
        ["1", "2", "3"].map(num),
        ["0.2857142857143", "0.4285714285714", "0.8571428571429"].map(num),
        ["0.4285714285714", "0.2", "0.8810939397205"].map(num),
        InputOptions::default(),
    )
    .unwrap();
    assert!(!p.is_exactly_unit());
    let (special, cont) = p.special_orientations(&opts());
    assert!(!cont);
    assert_eq!(special.len(), 2);
    for o in &special {
        assert_eq!(o.branch, Branch::Group1);
        assert!(is_axis(&o.alpha, 1, 1));
        // the equations hold at the given (non-unit) values: residual of the approximation only
        assert!(o.residual < parse_number("1e-25").unwrap());
        // y = gamma2/gamma1 = 0: the spurious double root of R at 0 (a2^2 = a_alpha^2)
        let y = o.y.as_ref().unwrap();
        assert!(y.contains(&r(0)));
        assert_eq!(o.multiplicity, 2);
    }
    // counts include them (the resultant pipeline alone would miss them)
    let c = p.counts();
    let (list, _) = p.orientations(&opts());
    assert_eq!(
        c.orientations_b + c.orientations_mirror,
        list.len(),
        "{list:?}"
    );
    assert!(list.iter().any(|o| o.branch == Branch::Group1));
}

#[test]
fn cli_solve_prints_the_group_labels_and_validates_against_the_schema() {
    let schema: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/docs/solve.schema.json"
        ))
        .unwrap(),
    )
    .unwrap();
    let validator = jsonschema::validator_for(&schema).unwrap();
    // (b making a group occur for a = (2/7, 3/7, 6/7), the expected label)
    for (b, want) in [
        ("3/7,6/7,2/7", "group1"),  // a_alpha = a2
        ("2/7,6/7,3/7", "group2"),  // a_alpha = a1 (and a_gamma = a2, alpha = e1: group 2)
        ("3/7,2/7,6/7", "group3"),  // a_gamma = a3
        ("-6/7,2/7,3/7", "group4"), // a_gamma = a2 (alpha = e3 has alpha3 != 0)
    ] {
        let run = |format: &str| {
            let out = std::process::Command::new(env!("CARGO_BIN_EXE_resultant-cli"))
                .args(["solve", "--J", "1,2,3", "--a", "2/7,3/7,6/7", "--b", b])
                .args(["--digits", "12", "--format", format])
                .output()
                .unwrap();
            assert!(out.status.success(), "{b}");
            String::from_utf8(out.stdout).unwrap()
        };
        let v: serde_json::Value = serde_json::from_str(&run("json")).unwrap();
        assert!(validator.is_valid(&v), "{v}");
        let labels: Vec<&str> = v["orientations"]
            .as_array()
            .unwrap()
            .iter()
            .map(|o| o["branch"].as_str().unwrap())
            .collect();
        assert!(labels.contains(&want), "{b}: {labels:?}");
        // the counts agree with the listed orientations
        let nb = v["orientations"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|o| o["realises"] != "mirror")
            .count();
        assert_eq!(v["counts"]["orientations_b"], nb, "{b}");
        let text = run("text");
        assert!(
            text.contains(&format!("({want} branch, realises")),
            "{text}"
        );
        assert!(text.contains("of system (3)"), "{text}");
    }
}

#[test]
fn coincidence_found_by_the_10000_instance_cross_check() {
    // a random instance of tests/gyrostat_cross_check.rs (case 5226): b is a permutation of
    // a, with a_alpha = a2 (group 1) and a_gamma = a1; the generic pipeline alone finds
    // (3, 2) orientations, the circle method (4, 4)
    let q = |s: &str| parse_number(s).unwrap();
    let p = Problem::new(
        ["15", "20", "35"].map(q),
        ["-24/89", "-81/89", "28/89"].map(q),
        ["-81/89", "28/89", "-24/89"].map(q),
    )
    .unwrap();
    check_groups(&p, Branch::Group1, "case 5226");
    let c = p.counts();
    assert_eq!((c.orientations_b, c.orientations_mirror), (4, 4));
}
