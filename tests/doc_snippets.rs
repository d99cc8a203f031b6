//! Every Rust code block of README.md and docs/*.md runs as a test (issue 23, point 5).
//!
//! rustdoc cannot run the README itself (`#[doc = include_str!]` would also run its indented
//! shell blocks as Rust), so each block is copied here into a test function, and
//! `every_rust_block_of_the_docs_is_a_test_here` fails when a block of the documents has no
//! copy here (comparing with all whitespace removed, so formatting does not matter): a changed
//! or new block must be added here, where it is compiled and run.

use std::path::Path;

/// README.md, "Library example".
fn readme_library_example() {
    use resultant_toolkit::exact::format_significant;
    use resultant_toolkit::gyrostat::{InputOptions, Problem, SolveOptions};

    // J = (1, 2, 3); a generic case, then one whose orientation lies in the paper's group 1
    // (gamma1 = 0, so y = gamma2/gamma1 does not exist and o.y is None)
    let cases = [
        (["2/7", "3/7", "6/7"], ["1/9", "4/9", "8/9"], (2, 2)),
        (["0", "3/5", "4/5"], ["3/5", "0", "4/5"], (1, 1)),
    ];
    for (a, b, expected) in cases {
        let p = match Problem::from_numbers(
            ["1", "2", "3"].map(Into::into), // J1 < J2 < J3
            a.map(Into::into),               // a, body frame, exactly unit
            b.map(Into::into),               // b = (a_alpha, a_beta, a_gamma), orbital frame
            InputOptions::default(),
        ) {
            Ok(p) => p,
            Err(e) => panic!("bad input: {e}"), // names the field and the reason
        };
        let counts = p.counts(); // proved, not estimated
        assert_eq!(
            (counts.orientations_b, counts.orientations_mirror),
            expected
        );
        let (orientations, _continuum) = p.orientations(&SolveOptions::for_digits(30));
        for o in &orientations {
            let gamma = o
                .gamma
                .each_ref()
                .map(|g| format_significant(&g.midpoint(), 12));
            match &o.y {
                Some(y) => println!(
                    "{} ({:?}): y = {}, gamma = {gamma:?}",
                    o.realises.as_str(),
                    o.branch,
                    format_significant(&y.midpoint(), 30)
                ),
                None => println!(
                    "{} ({:?}): no y, gamma = {gamma:?}",
                    o.realises.as_str(),
                    o.branch
                ),
            }
        }
    }
}

#[test]
fn readme_library_example_runs() {
    readme_library_example();
}

/// README.md, "Inertia tensors and Rust interop": the tensor, serde, FromStr.
#[test]
fn readme_inertia_and_serde() {
    use resultant_toolkit::exact::Rational;
    use resultant_toolkit::gyrostat::inertia::{InertiaTensor, PrincipalKind};
    use resultant_toolkit::gyrostat::{Counts, InputOptions, SolveRequest};
    use resultant_toolkit::poly::QPoly;

    // a product of inertia: principal moments (5 -+ sqrt 5)/2 and 4, irrational axes
    let t = InertiaTensor::parse("2,3,4,1,0,0").unwrap();
    t.check_physical(false).unwrap(); // positive definite, J3 <= J1 + J2
    let axes = t.principal().unwrap();
    assert!(matches!(axes.kind(), PrincipalKind::Rounded { .. })); // solved for the frame as rounded
    let p = axes
        .problem(
            ["2/7", "3/7", "6/7"].map(Into::into),
            ["1/9", "4/9", "8/9"].map(Into::into),
            InputOptions::default(),
        )
        .unwrap();
    let solution = axes.rotate_solution(
        &p,
        &p.solve(&SolveRequest::digits(12)),
        &Rational::from(0u32),
    );
    println!("{}", axes.note().unwrap()); // the enclosures of the moments, the rotation, the deviation

    // serde on the result types (the CLI's JSON contract is gyrostat::report, unchanged)
    let json = serde_json::to_string(&solution.counts).unwrap();
    let counts: Counts = serde_json::from_str(&json).unwrap();
    assert_eq!(counts, solution.counts);
    // polynomials parse with FromStr, the interval types print with Display
    let r: QPoly = "y^2 - 1/2".parse().unwrap();
    assert_eq!(r.degree(), Some(2));
}

/// README.md, "Inertia tensors and Rust interop": the `num` feature
/// (`cargo test --test doc_snippets --features num`).
#[cfg(feature = "num")]
#[test]
fn readme_num_interop() {
    use num_bigint::BigInt;
    use resultant_toolkit::exact::num_interop::{FromNum, ToNum};
    use resultant_toolkit::exact::{Integer, Rational};

    let z: Integer = "-123456789012345678901234567890".parse().unwrap();
    let b: BigInt = z.to_num();
    assert_eq!(Integer::from_num(&b), z);
    let q = Rational::from_signeds(-22, 7);
    assert_eq!(Rational::from_num(&q.to_num()), q);
}

/// README.md, "Inertia tensors and Rust interop": the `nalgebra` feature
/// (`cargo test --test doc_snippets --features nalgebra`).
#[cfg(feature = "nalgebra")]
#[test]
fn readme_nalgebra_interop() {
    use nalgebra::Vector3;
    use resultant_toolkit::gyrostat::{InputOptions, Problem, SolveRequest};
    use resultant_toolkit::nalgebra_interop::Attitude;

    let p = Problem::from_numbers(
        ["1", "2", "3"].map(Into::into),
        ["2/7", "3/7", "6/7"].map(Into::into),
        ["1/9", "4/9", "8/9"].map(Into::into),
        InputOptions::default(),
    )
    .unwrap();
    let solution = p.solve(&SolveRequest::digits(15));
    let o = &solution.orientations[0];
    let q = o.unit_quaternion(); // orbital -> body
    assert!((q * Vector3::x() - o.alpha_vector()).norm() < 1e-12); // the along-track axis
    assert!((o.rotation().matrix() - o.dcm()).norm() < 1e-12);
}

fn squeeze(s: &str) -> String {
    s.chars().filter(|c| !c.is_whitespace()).collect()
}

/// The contents of the fenced blocks tagged `rust` (`rust`, `rust,no_run`, ...) of `text`.
fn rust_blocks(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur: Option<String> = None;
    for line in text.lines() {
        let t = line.trim_start();
        match &mut cur {
            None => {
                if let Some(tag) = t.strip_prefix("```") {
                    let lang = tag.split(',').next().unwrap_or("").trim();
                    if lang == "rust" {
                        cur = Some(String::new());
                    } else if !tag.trim().is_empty() || t == "```" {
                        // a block in another language: skip to its end
                        cur = Some("\u{0}skip".to_string());
                    }
                }
            }
            Some(body) => {
                if t.starts_with("```") {
                    if !body.starts_with("\u{0}skip") {
                        out.push(std::mem::take(body));
                    }
                    cur = None;
                } else {
                    body.push_str(line);
                    body.push('\n');
                }
            }
        }
    }
    out
}

#[test]
fn every_rust_block_of_the_docs_is_a_test_here() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let here = squeeze(include_str!("doc_snippets.rs"));
    let mut files = vec![root.join("README.md")];
    for e in std::fs::read_dir(root.join("docs")).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "md") {
            files.push(p);
        }
    }
    let mut found = 0;
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        for block in rust_blocks(&text) {
            found += 1;
            assert!(
                here.contains(&squeeze(&block)),
                "{}: this Rust block is not run by tests/doc_snippets.rs; copy it into a test \
                 function there:\n{block}",
                f.display()
            );
        }
    }
    // the README's library example at least
    assert!(found >= 1);
}

#[test]
fn the_block_scanner_finds_rust_blocks_only() {
    let md = "text\n```rust\nlet a = 1;\n```\n```sh\nls\n```\n```\nplain\n```\n```rust,no_run\nlet b = 2;\n```\n";
    assert_eq!(rust_blocks(md), vec!["let a = 1;\n", "let b = 2;\n"]);
}
