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
    // issue 21: moments in any order are sorted (the body axes permuted), with a note
    assert_eq!(code, 0, "{err}");
    let (code, _, err) = cli(&[
        "count",
        "--J",
        "0,1,3",
        "--a",
        "2/7,3/7,6/7",
        "--b",
        "1/9,4/9,8/9",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("J1 = 0 is not positive"), "{err}");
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

fn run_batch(input: &str, extra: &[&str]) -> (i32, Vec<serde_json::Value>) {
    let mut args = vec!["solve", "--batch", "-", "--digits", "8"];
    args.extend(extra);
    run_piped(&args, input)
}

const BATCH: &str = r#"{"id": "worked", "J": ["1", "2", "3"], "a": ["2/7", "3/7", "6/7"], "b": ["1/9", "4/9", "8/9"]}

{"id": "bad-order", "J": ["2", "1", "3"], "a": ["2/7", "3/7", "6/7"], "b": ["1/9", "4/9", "8/9"]}
{"id": 7, "J": [1, 2, 3], "a": [0.6, 0.8, 0.0], "b": ["1/9", "4/9", "8/9"], "k_beta": "1/2"}
{not json
{"id": "notunit", "J": ["1", "2", "3"], "a": ["1", "1", "0"], "b": ["1/9", "4/9", "8/9"]}
{"id": "unparsable", "J": ["1", "2", "3"], "a": ["six/7", "3/7", "6/7"], "b": ["1/9", "4/9", "8/9"]}
{"id": "missing", "J": ["1", "2", "3"], "a": ["2/7", "3/7", "6/7"]}
"#;

#[test]
fn batch_keeps_order_and_goes_on_after_bad_lines() {
    for jobs in ["1", "3"] {
        let (code, lines) = run_batch(BATCH, &["--jobs", jobs]);
        assert_eq!(code, 0);
        assert_eq!(lines.len(), 7, "one output line per non-blank input line");
        let ids: Vec<serde_json::Value> = lines.iter().map(|l| l["id"].clone()).collect();
        assert_eq!(
            ids,
            vec![
                serde_json::json!("worked"),
                serde_json::json!("bad-order"),
                serde_json::json!(7),
                serde_json::Value::Null,
                serde_json::json!("notunit"),
                serde_json::json!("unparsable"),
                serde_json::json!("missing")
            ]
        );
        assert_eq!(lines[0]["ok"], true);
        assert_eq!(lines[0]["counts"]["orientations_b"], 2);
        assert_eq!(lines[1]["error"]["kind"], "moments_not_strictly_ordered");
        assert_eq!(lines[1]["error"]["field"], "J");
        assert_eq!(lines[2]["ok"], true);
        assert!(lines[2]["note"]
            .as_str()
            .unwrap()
            .contains("not exactly unit"));
        assert_eq!(lines[3]["line"], 5);
        assert_eq!(lines[3]["ok"], false);
        assert_eq!(lines[4]["error"]["kind"], "not_unit");
        assert_eq!(lines[5]["error"]["kind"], "parse");
        assert_eq!(lines[5]["error"]["field"], "a");
        assert_eq!(lines[6]["error"]["field"], "b");
        // the first key of every line is the id
        let first = serde_json::to_string(&lines[0]).unwrap();
        assert!(first.starts_with("{\"id\":"), "{}", &first[..20]);
    }
}

#[test]
fn batch_rejects_overlong_lines_without_stopping() {
    let long = format!("{{\"id\": \"{}\"}}\n", "x".repeat(2 << 20));
    let input = format!("{long}{}", BATCH.lines().next().unwrap());
    let (code, lines) = run_batch(&input, &[]);
    assert_eq!(code, 0);
    assert_eq!(lines.len(), 2);
    assert!(lines[0]["error"]["message"]
        .as_str()
        .unwrap()
        .contains("exceeds the limit"));
    assert_eq!(lines[1]["ok"], true);
}

#[test]
fn symbolic_resultant_json_text_and_latex() {
    let (code, out, _) = cli(&["resultant", "--symbolic", "--format", "json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["moments"], "j21-j32");
    let r = v["R"].as_array().unwrap();
    assert_eq!(r.len(), 9);
    let counts: Vec<usize> = r.iter().map(|c| c.as_array().unwrap().len()).collect();
    assert_eq!(counts, vec![9, 16, 52, 60, 108, 60, 52, 16, 9]);
    // a term: {"coeff": "p/q", "powers": {...}} with no zero powers
    for t in r[4].as_array().unwrap() {
        assert!(t["coeff"].is_string());
        assert!(t["powers"]
            .as_object()
            .unwrap()
            .values()
            .all(|e| e.as_u64().unwrap() > 0));
    }

    let (code, latex, _) = cli(&[
        "resultant",
        "--symbolic",
        "--format",
        "latex",
        "--moments",
        "j21",
    ]);
    assert_eq!(code, 0);
    assert!(!latex.contains('*'), "no raw * in LaTeX");
    let mut depth = 0i64;
    for ch in latex.chars() {
        match ch {
            '{' => depth += 1,
            '}' => depth -= 1,
            _ => {}
        }
        assert!(depth >= 0);
    }
    assert_eq!(depth, 0, "balanced braces");
    assert!(latex.contains("a_{\\alpha}") && latex.contains("J_{21}"));

    // round trip: the printed symbolic coefficients, parsed back and instantiated at the worked
    // example, equal the numeric resultant printed by the numeric command
    let (_, text, _) = cli(&["resultant", "--symbolic"]);
    let mut numeric_args = vec!["resultant"];
    numeric_args.extend(CASE);
    numeric_args.extend(["--format", "json"]);
    let (_, num, _) = cli(&numeric_args);
    let num: serde_json::Value = serde_json::from_str(&num).unwrap();
    let q = |s: &str| resultant_toolkit::exact::parse_number(s).unwrap();
    let values = [
        ("J21", q("1/2")),
        ("J32", q("1/2")),
        ("a1", q("2/7")),
        ("a2", q("3/7")),
        ("a3", q("6/7")),
        ("a_alpha", q("1/9")),
        ("a_gamma", q("8/9")),
    ];
    for line in text.lines().filter(|l| l.starts_with("c_")) {
        let (lhs, rhs) = line.split_once(" = ").unwrap();
        let k: usize = lhs[2..].parse().unwrap();
        let c = resultant_toolkit::poly::parse_mpoly(rhs).unwrap();
        let value = c.eval(&values).unwrap();
        let expected = q(num["R"][k][0]["coeff"].as_str().unwrap_or("0"));
        assert_eq!(value, expected, "coefficient of y^{k}");
    }
}

#[test]
fn solve_output_validates_against_the_published_schema() {
    let schema: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/docs/solve.schema.json"
        ))
        .unwrap(),
    )
    .unwrap();
    let validator = jsonschema::validator_for(&schema).unwrap();
    let mut outputs: Vec<serde_json::Value> = Vec::new();
    for case in [
        CASE.to_vec(),
        vec!["--J", "1,2,3", "--a", "2/7,3/7,6/7", "--b", "0,3/5,4/5"],
        vec!["--J", "1,2,3", "--a", "3/5,4/5,0", "--b", "1/9,4/9,8/9"],
        vec![
            "--J",
            "1,2,3",
            "--a",
            "2/7,3/7,6/7",
            "--b",
            "1/9,0,80/90",
            "--normalize",
        ],
    ] {
        let mut args = vec!["solve", "--format", "json"];
        args.extend(case);
        let (code, out, err) = cli(&args);
        assert_eq!(code, 0, "{err}");
        outputs.push(serde_json::from_str(&out).unwrap());
    }
    let (_, lines) = run_batch(BATCH, &["--jobs", "2"]);
    outputs.extend(lines);
    for v in &outputs {
        let errors: Vec<String> = validator
            .iter_errors(v)
            .map(|e| format!("{e} at {}", e.instance_path))
            .collect();
        assert!(errors.is_empty(), "{errors:?}\n{v}");
    }
    // and the schema rejects a wrong output
    let mut bad = outputs[0].clone();
    bad["counts"]["orientations_b"] = serde_json::json!("two");
    assert!(!validator.is_valid(&bad));
}

#[test]
fn count_with_intervals_condition_4_and_both_paths() {
    let case = ["--J", "1,2,3", "--a", "2/7,3/7,6/7", "--b", "1/9,4/9,8/9"];
    let mut args = vec!["count"];
    args.extend(case);
    args.extend([
        "--interval",
        "-inf,0",
        "--interval",
        "0,inf",
        "--format",
        "json",
    ]);
    let (code, out, _) = cli(&args);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let split: u64 = v["intervals"]
        .as_array()
        .unwrap()
        .iter()
        .map(|i| i["real_roots"].as_u64().unwrap())
        .sum();
    // no root of R is exactly 0 here (R(0) != 0), so the two halves partition the roots
    assert_eq!(split, 4);
    assert_eq!(v["real_roots_in_condition4"], 4);
    assert_eq!(v["path"], "filter");
    // the filter off: same counts, exact path
    args.push("--no-filter");
    let (code, out2, _) = cli(&args);
    assert_eq!(code, 0);
    let w: serde_json::Value = serde_json::from_str(&out2).unwrap();
    assert_eq!(w["path"], "exact");
    for key in [
        "real_roots",
        "orientations_b",
        "orientations_mirror",
        "intervals",
    ] {
        assert_eq!(v[key], w[key], "{key}");
    }
    // text output names the proof
    let mut text = vec!["count"];
    text.extend(case);
    let (_, t, _) = cli(&text);
    assert!(t.contains("proved by: float filter"), "{t}");
    // a bad interval is a usage error naming the flag
    let mut bad = vec!["count"];
    bad.extend(case);
    bad.extend(["--interval", "2,1"]);
    let (code, _, err) = cli(&bad);
    assert_eq!(code, 2);
    assert!(err.contains("--interval") && err.contains("empty"), "{err}");
}

/// Runs `args` with `input` on standard input; the exit code and the stdout lines as JSON.
fn run_piped(args: &[&str], input: &str) -> (i32, Vec<serde_json::Value>) {
    use std::io::Write;
    let mut child = Command::new(env!("CARGO_BIN_EXE_resultant-cli"))
        .args(args)
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(input.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    let lines = String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    (out.status.code().unwrap_or(-1), lines)
}

/// `count --batch`: the input of `solve --batch`, one line out per non-blank line in order,
/// the same error lines, counts equal to `solve`'s, and the same bytes with two threads.
#[test]
fn count_batch_matches_solve_batch_and_keeps_order() {
    let (code, counts) = run_piped(&["count", "--batch", "-"], BATCH);
    assert_eq!(code, 0);
    let (_, solved) = run_batch(BATCH, &[]);
    assert_eq!(counts.len(), solved.len());
    assert_eq!(counts.len(), 7);
    for (c, s) in counts.iter().zip(&solved) {
        assert_eq!(c["id"], s["id"]);
        assert_eq!(c["ok"], s["ok"]);
        if c["ok"] == true {
            assert_eq!(c["counts"], s["counts"]);
            assert!(c["proved_by"] == "filter" || c["proved_by"] == "exact");
            assert_eq!(c["continuum"], false);
        } else {
            assert_eq!(c["error"], s["error"]);
            assert_eq!(c["line"], s["line"]);
        }
    }
    assert_eq!(counts[0]["proved_by"], "filter");
    assert_eq!(counts[0]["counts"]["orientations_b"], 2);
    let many: String = (0..300)
        .map(|i| format!("{{\"id\": {i}, \"J\": [1, 2, {}], \"a\": [\"2/7\", \"3/7\", \"6/7\"], \"b\": [\"1/9\", \"4/9\", \"8/9\"]}}\n", 3 + i))
        .collect();
    let (_, one) = run_piped(&["count", "--batch", "-", "--jobs", "1"], &many);
    let (_, two) = run_piped(&["count", "--batch", "-", "--jobs", "2"], &many);
    assert_eq!(one.len(), 300);
    assert_eq!(one, two);
    for (i, v) in one.iter().enumerate() {
        assert_eq!(v["id"], i);
    }
}

/// `--resultant summary` omits the coefficients, `none` prints null, `exact` is the default,
/// and nothing else changes.
#[test]
fn resultant_detail_levels() {
    let mut base = vec!["solve"];
    base.extend(CASE);
    base.extend(["--format", "json", "--digits", "10"]);
    let run = |extra: &[&str]| -> serde_json::Value {
        let mut args = base.clone();
        args.extend(extra);
        let (code, out, _) = cli(&args);
        assert_eq!(code, 0);
        serde_json::from_str(&out).unwrap()
    };
    let exact = run(&[]);
    assert_eq!(exact, run(&["--resultant", "exact"]));
    let summary = run(&["--resultant", "summary"]);
    let none = run(&["--resultant", "none"]);
    assert_eq!(
        exact["resultant"]["coeffs"][0],
        "3656355865600/248155780267521"
    );
    assert!(summary["resultant"].get("coeffs").is_none());
    for key in ["degree", "squarefree_degree", "factor_degrees"] {
        assert_eq!(summary["resultant"][key], exact["resultant"][key], "{key}");
    }
    assert!(none["resultant"].is_null());
    for key in ["counts", "orientations", "input"] {
        assert_eq!(summary[key], exact[key]);
        assert_eq!(none[key], exact[key]);
    }
    // batch lines take the flag too
    let (_, lines) = run_batch(BATCH.lines().next().unwrap(), &["--resultant", "none"]);
    assert!(lines[0]["resultant"].is_null());
    assert_eq!(lines[0]["counts"], exact["counts"]);
}

/// `count` and `solve` refuse `--format latex` (exit 2) instead of printing text under that
/// name; `example --format json` is the worked example's solve object.
#[test]
fn formats_do_what_they_say() {
    for cmd in ["count", "solve"] {
        let mut args = vec![cmd];
        args.extend(CASE);
        args.extend(["--format", "latex"]);
        let (code, out, err) = cli(&args);
        assert_eq!(code, 2, "{cmd}: {out}");
        assert!(err.contains("latex"), "{cmd}: {err}");
    }
    let (code, out, _) = cli(&["example", "--format", "json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["input"]["a"], serde_json::json!(["2/7", "3/7", "6/7"]));
    assert_eq!(v["counts"]["orientations_b"], 2);
    assert_eq!(v["orientations"][0]["y"], "0.50585989373915968847");
}

/// JSON answers echo their inputs exactly, and `--normalize` shows the vector it used, in
/// text and JSON, for `count` and `solve`.
#[test]
fn inputs_are_echoed_and_normalize_shows_the_vector_used() {
    let case = [
        "--J",
        "1,2,3",
        "--a",
        "0.6,0.8,0.001",
        "--b",
        "1/9,4/9,8/9",
        "--normalize",
    ];
    let mut solve = vec!["solve"];
    solve.extend(case);
    let (code, text, _) = cli(&solve);
    assert_eq!(code, 0);
    let used = text
        .lines()
        .find(|l| l.starts_with("a used = ("))
        .unwrap_or_else(|| panic!("no vector shown: {text}"));
    assert!(used.contains("deviation"), "{used}");
    solve.extend(["--format", "json"]);
    let (_, json_out, _) = cli(&solve);
    let v: serde_json::Value = serde_json::from_str(&json_out).unwrap();
    let a: Vec<String> = v["input"]["a"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c.as_str().unwrap().to_string())
        .collect();
    // the echoed vector is exactly unit and is the one the text shows
    let q: Vec<resultant_toolkit::exact::Rational> = a
        .iter()
        .map(|c| resultant_toolkit::exact::parse_number(c).unwrap())
        .collect();
    assert_eq!(&q[0] * &q[0] + &q[1] * &q[1] + &q[2] * &q[2], 1u32);
    assert!(
        used.contains(&format!("({}, {}, {})", a[0], a[1], a[2])),
        "{used}"
    );
    assert_eq!(v["input"]["b"], serde_json::json!(["1/9", "4/9", "8/9"]));
    assert_eq!(v["input"]["k_beta"], "0");
    let mut count = vec!["count"];
    count.extend(case);
    let (_, text, _) = cli(&count);
    assert!(text.contains(used), "{text}");
    count.extend(["--format", "json"]);
    let (_, json_out, _) = cli(&count);
    let c: serde_json::Value = serde_json::from_str(&json_out).unwrap();
    assert_eq!(c["input"]["a"], v["input"]["a"]);
    assert!(c["note"].as_str().unwrap().contains("a used = ("));
}

/// `solve --stability` adds, to each orientation, the object of `resultant-cli stability` for
/// it; a batch line asks with `"stability": true`, and a non-boolean value is an error naming
/// the field.
#[test]
fn solve_stability_is_the_stability_commands_object() {
    let mut args = vec!["solve"];
    args.extend(CASE);
    args.extend([
        "--format",
        "json",
        "--digits",
        "8",
        "--resultant",
        "none",
        "--stability",
    ]);
    let (code, out, _) = cli(&args);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let mut st = vec!["stability"];
    st.extend(CASE);
    st.extend(["--format", "json", "--digits", "8"]);
    let (code, out, _) = cli(&st);
    assert_eq!(code, 0);
    let s: serde_json::Value = serde_json::from_str(&out).unwrap();
    let solved = v["orientations"].as_array().unwrap();
    let analysed = s["orientations"].as_array().unwrap();
    assert_eq!(solved.len(), 4);
    assert_eq!(solved.len(), analysed.len());
    for (o, a) in solved.iter().zip(analysed) {
        assert_eq!(o["stability"], a["stability"]);
        assert!(["lyapunov", "gyroscopic", "unstable", "undecided"]
            .contains(&o["stability"]["verdict"].as_str().unwrap()));
    }
    let line = r#"{"id": 1, "J": ["1", "2", "3"], "a": ["2/7", "3/7", "6/7"], "b": ["1/9", "4/9", "8/9"], "stability": true}
{"id": 2, "J": ["1", "2", "3"], "a": ["2/7", "3/7", "6/7"], "b": ["1/9", "4/9", "8/9"]}
{"id": 3, "J": ["1", "2", "3"], "a": ["2/7", "3/7", "6/7"], "b": ["1/9", "4/9", "8/9"], "stability": "yes"}
"#;
    let (_, lines) = run_piped(
        &[
            "solve",
            "--batch",
            "-",
            "--digits",
            "8",
            "--resultant",
            "none",
        ],
        line,
    );
    assert_eq!(
        lines[0]["orientations"][0]["stability"],
        solved[0]["stability"]
    );
    assert!(lines[1]["orientations"][0].get("stability").is_none());
    assert_eq!(lines[2]["error"]["field"], "stability");
}
