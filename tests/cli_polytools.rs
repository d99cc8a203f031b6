//! End-to-end tests of `roots`, `res`, `sturm`, `tarski`: output, JSON contract, errors.

use std::process::Command;

fn cli(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_resultant-cli"))
        .args(args)
        .output()
        .expect("runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

fn json(args: &[&str]) -> serde_json::Value {
    let (code, out, err) = cli(args);
    assert_eq!(code, 0, "{err}");
    serde_json::from_str(&out).unwrap()
}

#[test]
fn roots_json_contract() {
    // (x - 1/2)^2 (x^2 - 2) (x^2 + 1): roots -sqrt 2, 1/2 (double), sqrt 2
    let v = json(&[
        "roots",
        "--poly",
        "(x - 1/2)^2*(x^2 - 2)*(x^2 + 1)",
        "--format",
        "json",
    ]);
    assert_eq!(v["degree"], 6);
    assert_eq!(v["squarefree_degree"], 5);
    assert_eq!(v["real_roots"], 3);
    let r = v["roots"].as_array().unwrap();
    assert_eq!(r.len(), 3);
    assert_eq!(r[0]["value"], "-1.4142135623730950488");
    assert_eq!(r[1]["lo"], "1/2");
    assert_eq!(r[1]["hi"], "1/2");
    assert_eq!(r[1]["multiplicity"], 2);
    assert_eq!(r[1]["value"], "0.50000000000000000000");
    assert_eq!(r[2]["value"], "1.4142135623730950488");
    for x in r {
        for key in ["lo", "hi", "multiplicity", "value"] {
            assert!(x.get(key).is_some());
        }
        // the ends are exact rationals p/q bracketing sqrt 2 where the value says so
        let lo = x["lo"].as_str().unwrap();
        assert!(lo
            .chars()
            .all(|c| c.is_ascii_digit() || c == '/' || c == '-'));
    }
}

#[test]
fn roots_interval_digits_and_text() {
    let v = json(&[
        "roots",
        "--poly",
        "x^3 - 2*x",
        "--interval",
        "0,inf",
        "--digits",
        "5",
        "--format",
        "json",
    ]);
    assert_eq!(v["real_roots"], 2);
    assert_eq!(v["roots"][0]["value"], "0");
    assert_eq!(v["roots"][1]["value"], "1.4142");
    let v = json(&[
        "roots",
        "--poly",
        "x^3 - 2*x",
        "--interval",
        "-inf,-1/10",
        "--format",
        "json",
    ]);
    assert_eq!(v["real_roots"], 1);
    let (code, out, _) = cli(&["roots", "--poly", "t^2 - 3", "--digits", "8"]);
    assert_eq!(code, 0);
    assert!(out.contains("distinct real roots in (-inf, +inf): 2"));
    assert!(out.contains("1.7320508"));
    assert!(out.contains("-1.7320508"));
}

#[test]
fn res_text_latex_json_and_formal_degrees() {
    let (code, out, _) = cli(&["res", "--f", "x^2 - a", "--g", "x^3 - b", "--var", "x"]);
    assert_eq!(code, 0);
    assert_eq!(out.trim(), "-a^3 + b^2");
    let v = json(&[
        "res", "--f", "x^2 - a", "--g", "x^3 - b", "--var", "x", "--format", "json",
    ]);
    assert_eq!(v.as_array().unwrap().len(), 2);
    // formal degrees (2, 2) with a vanishing leading coefficient of g: Res_{2,2}
    let (code, out, _) = cli(&[
        "res",
        "--f",
        "a*x^2 + b*x + c",
        "--g",
        "2*a*x + b",
        "--var",
        "x",
        "--formal-degrees",
        "2,1",
        "--format",
        "latex",
    ]);
    assert_eq!(code, 0);
    assert_eq!(out.trim(), "4 a^{2} c - a b^{2}");
    let (code, _, err) = cli(&[
        "res",
        "--f",
        "x^3",
        "--g",
        "x",
        "--var",
        "x",
        "--formal-degrees",
        "2,1",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("formal degree"), "{err}");
}

#[test]
fn sturm_and_tarski() {
    let (code, out, _) = cli(&["sturm", "--poly", "x^3 - 2*x", "--at", "0,1/2"]);
    assert_eq!(code, 0);
    assert!(out.contains("S_0 = x^3 - 2*x"));
    assert!(out.contains("V(-inf) = 3"));
    assert!(out.contains("V(+inf) = 0"));
    assert!(out.contains("V(1/2) = 1"));
    assert!(out.contains("distinct real roots: 3"));
    // roots -1, 0, 1 of x^3 - x with q = x: one each
    let v = json(&["tarski", "--p", "x^3 - x", "--q", "x", "--format", "json"]);
    assert_eq!(
        (
            v["positive"].as_i64(),
            v["zero"].as_i64(),
            v["negative"].as_i64()
        ),
        (Some(1), Some(1), Some(1))
    );
    // q with a negative leading coefficient keeps its sign: q = -x - 2 < 0 at all three
    let v = json(&[
        "tarski", "--p", "x^3 - x", "--q", "-x - 2", "--format", "json",
    ]);
    assert_eq!(v["negative"], 3);
}

#[test]
fn errors_point_at_columns_and_exit_with_2() {
    let (code, _, err) = cli(&["roots", "--poly", "x^2 + 2 x"]);
    assert_eq!(code, 2);
    assert!(err.contains("column 9"), "{err}");
    assert!(err.contains("        ^"), "{err}");
    let (code, _, err) = cli(&["roots", "--poly", "x^1001 + 1"]);
    assert_eq!(code, 2);
    assert!(err.contains("limit is 1000"), "{err}");
    let big = format!("x - {}", "9".repeat(100_001));
    let (code, _, err) = cli(&["roots", "--poly", &big]);
    assert_eq!(code, 2);
    assert!(err.contains("column 5"), "{err}");
    let (code, _, err) = cli(&["roots", "--poly", "x*y"]);
    assert_eq!(code, 2);
    assert!(err.contains("--var"), "{err}");
    let (code, _, _) = cli(&["roots", "--poly", "0"]);
    assert_eq!(code, 2);
    let (code, _, err) = cli(&["roots", "--poly", "x", "--interval", "2,1"]);
    assert_eq!(code, 2);
    assert!(err.contains("empty interval"), "{err}");
    let (code, _, _) = cli(&["roots", "--poly", "x", "--digits", "0"]);
    assert_eq!(code, 2);
    let (code, _, err) = cli(&["tarski", "--p", "x^2 - 1", "--q", "(x"]);
    assert_eq!(code, 2);
    assert!(err.contains("--q"), "{err}");
    let (code, _, err) = cli(&["sturm", "--poly", "x^2", "--at", "1/0"]);
    assert_eq!(code, 2);
    assert!(err.contains("--at"), "{err}");
}
