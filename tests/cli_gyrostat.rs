//! End-to-end tests of the gyrostat subcommands: output, JSON contract, exit codes.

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

const CASE: [&str; 6] = ["--J", "1,2,3", "--a", "2/7,3/7,6/7", "--b", "1/9,4/9,8/9"];

#[test]
fn example_prints_the_worked_example() {
    let (code, out, _) = cli(&["example"]);
    assert_eq!(code, 0);
    assert!(out.contains("3656355865600/248155780267521"));
    assert!(out.contains("orientations for b = 2, for the mirror = 2"));
    assert!(out.contains("0.50585989373915968847"));
    assert!(out.contains("-2.6664968385579100805"));
}

#[test]
fn solve_json_follows_the_contract() {
    let mut args = vec!["solve"];
    args.extend(CASE);
    args.extend(["--format", "json", "--digits", "25"]);
    let (code, out, _) = cli(&args);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["ok"], true);
    assert_eq!(v["resultant"]["degree"], 8);
    assert_eq!(v["resultant"]["factor_degrees"], serde_json::json!([4, 4]));
    assert_eq!(v["resultant"]["coeffs"][0], "3656355865600/248155780267521");
    assert_eq!(v["counts"]["real_roots"], 4);
    assert_eq!(v["counts"]["orientations_b"], 2);
    assert_eq!(v["counts"]["orientations_mirror"], 2);
    let list = v["orientations"].as_array().unwrap();
    assert_eq!(list.len(), 4);
    for o in list {
        for key in ["branch", "realises", "y", "x", "residual"] {
            assert!(o.get(key).is_some(), "{key}");
        }
        assert_eq!(o["alpha"].as_array().unwrap().len(), 3);
        assert_eq!(o["quaternion"].as_array().unwrap().len(), 4);
        let y = o["y"].as_str().unwrap();
        let digits = y.chars().filter(|c| c.is_ascii_digit()).collect::<String>();
        assert!(digits.trim_start_matches('0').len() >= 25, "{y}");
    }
}

#[test]
fn input_errors_exit_with_2_and_name_the_field() {
    let (code, _, err) = cli(&[
        "count",
        "--J",
        "2,1,3",
        "--a",
        "2/7,3/7,6/7",
        "--b",
        "1/9,4/9,8/9",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("J1 < J2 < J3"), "{err}");
    let (code, _, err) = cli(&[
        "count",
        "--J",
        "1,2,3",
        "--a",
        "1,1,0",
        "--b",
        "1/9,4/9,8/9",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("normalize") && err.contains("|a|^2"), "{err}");
    let (code, _, err) = cli(&[
        "count",
        "--J",
        "1,2,3",
        "--a",
        "six/7,3/7,6/7",
        "--b",
        "1/9,4/9,8/9",
    ]);
    assert_eq!(code, 2);
    assert!(err.starts_with("error: a:"), "{err}");
    let (code, _, err) = cli(&[
        "count",
        "--J",
        "0,2,3",
        "--a",
        "2/7,3/7,6/7",
        "--b",
        "1/9,4/9,8/9",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("not positive"), "{err}");
    let (code, _, _) = cli(&[
        "count",
        "--J",
        "1,2",
        "--a",
        "2/7,3/7,6/7",
        "--b",
        "1/9,4/9,8/9",
    ]);
    assert_eq!(code, 2);
}

#[test]
fn normalize_and_negative_components() {
    let (code, out, _) = cli(&[
        "count",
        "--J",
        "1,2,3",
        "--a",
        "1,1,0",
        "--b",
        "1/9,4/9,8/9",
        "--normalize",
    ]);
    assert_eq!(code, 0, "{out}");
    let (code, out, _) = cli(&[
        "count",
        "--J",
        "1,2,3",
        "--a",
        "-2/7,3/7,-6/7",
        "--b",
        "-1/9,4/9,8/9",
    ]);
    assert_eq!(code, 0);
    assert!(out.contains("orientations realising b"));
}
