//! End-to-end tests of `resultant-cli magnetic`.

use resultant_toolkit::magnetic::{beta, leading_order_regime, System};
use resultant_toolkit::magnetic::{classify, Criterion, PointClass};
use std::process::Command;

fn cli(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_resultant-cli"))
        .args(args)
        .output()
        .expect("run resultant-cli");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn regimes_json_has_the_documented_keys_and_library_values() {
    let (rc, out, err) = cli(&[
        "magnetic",
        "regimes",
        "--system",
        "2.3",
        "--p",
        "-10,-5,0,5,10",
        "--I",
        "10,30,45,60,80",
        "--format",
        "json",
    ]);
    assert_eq!(rc, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let rows = v.as_array().unwrap();
    assert_eq!(rows.len(), 25);
    for row in rows {
        let o = row.as_object().unwrap();
        let mut keys: Vec<&str> = o.keys().map(|k| k.as_str()).collect();
        keys.sort();
        assert_eq!(keys, ["I_deg", "beta", "delta1", "delta4", "p", "system"]);
        assert_eq!(o["system"], "2.3");
        let (p, i) = (o["p"].as_f64().unwrap(), o["I_deg"].as_f64().unwrap());
        let r = leading_order_regime(System::S23, i, p).unwrap();
        assert!(r.delta1().contains(o["delta1"].as_f64().unwrap()));
        assert!(r.delta4().contains(o["delta4"].as_f64().unwrap()));
        assert!(beta(&r).contains(o["beta"].as_f64().unwrap()));
    }
}

#[test]
fn regimes_csv_and_input_errors() {
    let (rc, out, _) = cli(&[
        "magnetic", "regimes", "--system", "2.6", "--p", "-5,5", "--I", "20,70", "--format", "csv",
    ]);
    assert_eq!(rc, 0);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "system,p,I_deg,delta1,delta4,beta");
    assert_eq!(lines.len(), 5);
    assert!(lines[1].starts_with("2.6,-5,20,"));
    // usage errors exit with 2 and say what is wrong
    let (rc, _, err) = cli(&["magnetic", "regimes", "--system", "2.9"]);
    assert_eq!(rc, 2);
    assert!(err.contains("2.9"));
    let (rc, _, err) = cli(&["magnetic", "regimes", "--I", "95"]);
    assert_eq!(rc, 2);
    assert!(err.contains("95"));
    let (rc, _, err) = cli(&["magnetic", "stability", "--sign-a-minus-c", "x"]);
    assert_eq!(rc, 2);
    assert!(err.contains("sign"));
}

#[test]
fn stability_json_ends_are_certified() {
    let (rc, out, err) = cli(&[
        "magnetic",
        "stability",
        "--system",
        "2.5",
        "--p",
        "-5",
        "--sign-a-minus-c",
        "-",
        "--step",
        "3",
        "--tol",
        "1e-6",
        "--format",
        "json",
    ]);
    assert_eq!(rc, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let row = &v.as_array().unwrap()[0];
    assert_eq!(row["eps"].as_f64().unwrap(), -0.01);
    let ivs = row["intervals"].as_array().unwrap();
    assert!(!ivs.is_empty());
    let mut checked = 0;
    for iv in ivs {
        for (end, inner_is_lo) in [(&iv["from"], false), (&iv["to"], true)] {
            if end["kind"] == "certified" {
                let (lo, hi) = (end["lo"].as_f64().unwrap(), end["hi"].as_f64().unwrap());
                assert!(hi > lo);
                if end["resolved"].as_bool().unwrap() {
                    assert!(hi - lo <= 1e-6 * 1.001);
                }
                let (inner, outer) = if inner_is_lo { (lo, hi) } else { (hi, lo) };
                let c = |i: f64| classify(System::S25, i, -5.0, -0.01, Criterion::Exact);
                assert_eq!(c(inner), PointClass::Stable);
                assert!(matches!(
                    c(outer),
                    PointClass::Unstable | PointClass::NoRegime
                ));
                checked += 1;
            }
        }
    }
    assert!(checked > 0);
}

#[test]
fn stability_points_report_linear_and_lyapunov_verdicts_including_the_polar_orbit() {
    use resultant_toolkit::magnetic::{characteristic, lyapunov, regime};
    use resultant_toolkit::magnetic::{polar_characteristic, polar_regime};
    let (rc, out, err) = cli(&[
        "magnetic",
        "stability",
        "--system",
        "2.3",
        "--p",
        "0",
        "--sign-a-minus-c",
        "-",
        "--I",
        "70,90",
        "--delta1",
        "2",
        "--delta4",
        "-0.5",
        "--format",
        "json",
    ]);
    assert_eq!(rc, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let rows = v.as_array().unwrap();
    assert_eq!(rows.len(), 2);
    // I = 70: the library's linear and Lyapunov verdicts
    let r = regime(System::S23, 70.0, 0.0, -0.01).unwrap();
    let cp = characteristic(&r).unwrap();
    assert_eq!(rows[0]["linear"], cp.verdict.label());
    assert_eq!(rows[0]["lyapunov"], lyapunov(&r).unwrap().verdict.label());
    // I = 90: the polar chart with the given delta1, delta4
    let pr = polar_regime(System::S23, 0.0, 2.0, -0.5, -0.01).unwrap();
    let pc = polar_characteristic(&pr).unwrap();
    assert_eq!(rows[1]["precision"], "polar chart");
    assert_eq!(rows[1]["linear"], pc.verdict.label());
    assert_eq!(rows[1]["delta4"].as_f64(), Some(-0.5));
    // I = 90 needs the free parameters
    let (rc, _, err) = cli(&[
        "magnetic",
        "stability",
        "--p",
        "0",
        "--sign-a-minus-c",
        "+",
        "--I",
        "90",
    ]);
    assert_eq!(rc, 2);
    assert!(err.contains("--delta1"), "{err}");
}

#[test]
fn regimes_accept_the_polar_orbit() {
    let (rc, out, err) = cli(&[
        "magnetic", "regimes", "--system", "2.5", "--p", "0,5", "--I", "90", "--delta1", "0.3",
        "--delta4", "2",
    ]);
    assert_eq!(rc, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let rows = v.as_array().unwrap();
    assert_eq!(rows[0]["delta4"].as_f64(), Some(2.0));
    assert_eq!(rows[0]["beta"].as_f64(), Some(-12.0));
    assert!(rows[1]["delta1"].is_null() && rows[1]["beta"].is_null());
}

/// `--order leading` (and its spelling `--eps 0`): the limit eps -> 0. The intervals are the
/// library's, the same for the exact criterion and (3.2) (they coincide in the limit), every
/// certified end straddles a change of the leading-order verdict, and contradictory flags are
/// refused naming them.
#[test]
fn stability_order_leading_is_the_limit_and_refuses_contradictions() {
    use resultant_toolkit::magnetic::{classify_leading_detail, SignAC};
    let run = |extra: &[&str]| {
        let mut args = vec![
            "magnetic",
            "stability",
            "--system",
            "2.5",
            "--p",
            "0",
            "--sign-a-minus-c",
            "-",
            "--step",
            "2",
            "--tol",
            "1e-6",
            "--format",
            "json",
        ];
        args.extend(extra);
        let (rc, out, err) = cli(&args);
        assert_eq!(rc, 0, "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        v.as_array().unwrap()[0].clone()
    };
    let lead = run(&["--order", "leading"]);
    assert_eq!(lead["order"], "leading");
    assert_eq!(lead["eps"].as_f64().unwrap(), 0.0);
    assert_eq!(run(&["--eps", "0"])["intervals"], lead["intervals"]);
    let paper = run(&["--order", "leading", "--criterion", "paper"]);
    assert_eq!(paper["intervals"], lead["intervals"]);
    assert_eq!(run(&[])["order"], "exact");
    let ivs = lead["intervals"].as_array().unwrap();
    assert_eq!(ivs.len(), 1, "{ivs:?}");
    for (end, stable_side_is_hi) in [(&ivs[0]["from"], true), (&ivs[0]["to"], false)] {
        assert_eq!(end["kind"], "certified");
        let (lo, hi) = (end["lo"].as_f64().unwrap(), end["hi"].as_f64().unwrap());
        let cls = |i: f64| classify_leading_detail(System::S25, i, 0.0, SignAC::Minus, false).0;
        let (inside, outside) = if stable_side_is_hi {
            (hi, lo)
        } else {
            (lo, hi)
        };
        assert_eq!(cls(inside), PointClass::Stable);
        assert_ne!(cls(outside), PointClass::Stable);
    }
    for (extra, needle) in [
        (
            &["--order", "leading", "--eps", "0.01"][..],
            "exclude each other",
        ),
        (
            &["--order", "leading", "--criterion", "lyapunov"][..],
            "lyapunov",
        ),
        (&["--order", "leading", "--I", "90"][..], "polar"),
    ] {
        let mut args = vec![
            "magnetic",
            "stability",
            "--system",
            "2.5",
            "--p",
            "0",
            "--sign-a-minus-c",
            "-",
        ];
        args.extend(extra);
        let (rc, _, err) = cli(&args);
        assert_eq!(rc, 2, "{extra:?}: {err}");
        assert!(err.contains(needle), "{extra:?}: {err}");
    }
}
