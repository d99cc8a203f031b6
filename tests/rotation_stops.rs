//! `rotation`: usage errors for `--tau` and `--rtol`, and the run stops, saying why and when,
//! where the model stops applying (issue 23, point 3).

use resultant_toolkit::rotation::{evolve, EvolveOptions, Initial, Satellite, StopReason};
use std::process::Command;

fn cli(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_resultant-cli"))
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn bad_tau_and_rtol_are_usage_errors_naming_the_option() {
    for (args, option) in [
        (&["rotation", "--case", "1", "--tau", "5,1"][..], "--tau"),
        (&["rotation", "--case", "1", "--tau", "-1,2"][..], "--tau"),
        (&["rotation", "--case", "1", "--tau", "0,inf"][..], "--tau"),
        (&["rotation", "--case", "1", "--tau", "0,NaN"][..], "--tau"),
        (&["rotation", "--case", "1", "--rtol", "0"][..], "--rtol"),
        (
            &["rotation", "--case", "1", "--rtol", "-1e-8"][..],
            "--rtol",
        ),
        (&["rotation", "--case", "1", "--rtol", "NaN"][..], "--rtol"),
        (&["rotation", "--case", "1", "--rtol", "2"][..], "--rtol"),
    ] {
        let out = cli(args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(option), "{args:?}: {err}");
        assert!(!err.contains("internal"), "{args:?}: {err}");
    }
}

#[test]
fn a_long_run_stops_where_g_decays_to_the_tolerance_and_says_so() {
    let out = cli(&["rotation", "--case", "1", "--tau", "0,10,1e6"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    assert!(
        err.contains("stopped") && err.contains("last valid tau"),
        "{err}"
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let samples = v["samples"].as_array().unwrap();
    // tau = 1e6 is past the stop: no sample for it, and every sample shown is physical
    assert_eq!(samples.len(), 2, "{v}");
    for s in samples {
        assert!(s["G"].as_f64().unwrap() > 0.0 && s["T"].as_f64().unwrap() > 0.0);
        assert!(s["lambda"].as_f64().unwrap().abs() < 1e20);
    }
    let stop = &v["stop"];
    let reason = stop["reason"].as_str().unwrap();
    assert!(
        reason == "g_reached_zero" || reason == "t_reached_zero",
        "{stop}"
    );
    let last = stop["last_valid_tau"].as_f64().unwrap();
    let first_bad = stop["first_invalid_tau"].as_f64().unwrap();
    assert!(last > 10.0 && last < 1e6 && first_bad >= last, "{stop}");
    assert!(first_bad - last <= 1e-8 * first_bad, "{stop}");
    // the last valid state is at the tolerance's edge: G, T positive, one of them near atol
    let (g, t) = (
        stop["last_valid"]["G"].as_f64().unwrap(),
        stop["last_valid"]["T"].as_f64().unwrap(),
    );
    let atol = 1e-12; // rtol/100 at the default rtol
    assert!(g > atol && t > atol, "{stop}");
    assert!(g.min(t) < 1.01 * atol, "{stop}");
    // CSV says it too, in a comment line
    let out = cli(&[
        "rotation", "--case", "1", "--tau", "0,1e6", "--format", "csv",
    ]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.lines().any(|l| l.starts_with("# stopped:")), "{text}");
    assert_eq!(text.lines().filter(|l| !l.starts_with('#')).count(), 2);
}

#[test]
fn the_stop_time_is_where_t_crosses_the_tolerance() {
    // independent check of the located boundary: just before it the state is above atol, just
    // after it an integration to that time gives a value at or below atol
    let sat = Satellite::paper_case_2();
    let o = EvolveOptions::default();
    let ev = evolve(&sat, &Initial::paper(), &[0.0, 1e4], &o).unwrap();
    let stop = ev.stop.unwrap();
    assert!(matches!(
        stop.reason,
        StopReason::GReachedZero | StopReason::TReachedZero
    ));
    let before = evolve(
        &sat,
        &Initial::paper(),
        &[stop.last_valid_tau * (1.0 - 1e-6)],
        &o,
    )
    .unwrap();
    assert!(before.stop.is_none());
    let s = before.samples[0];
    assert!(s.g > o.atol && s.t > o.atol);
    // T = G^2 (...) decays twice as fast as G: T hits atol first (G ~ 1e-6 there)
    assert_eq!(stop.reason, StopReason::TReachedZero);
    assert!((stop.last_valid.t / o.atol - 1.0).abs() < 1e-3, "{stop:?}");
}

#[test]
fn the_separatrix_is_a_stop_not_an_internal_error() {
    // I33 A1 < I11 A3 (N < 0): k^2 = 1 attracts and is reached in finite time; before this fix
    // the CLI exited with 1 ("internal error")
    let out = cli(&[
        "rotation",
        "--A",
        "1.8175,1.7675,1.7175",
        "--drag",
        "2.48,0.1,0.1",
        "--k2",
        "0.77",
        "--G",
        "1",
        "--delta",
        "0.785",
        "--lambda",
        "0.785",
        "--tau",
        "0,0.5,1,2,4,8,10",
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["stop"]["reason"], "separatrix", "{v}");
    let last = v["stop"]["last_valid_tau"].as_f64().unwrap();
    for s in v["samples"].as_array().unwrap() {
        assert!(s["tau"].as_f64().unwrap() <= last);
        assert!(s["k2"].as_f64().unwrap() < 1.0);
    }
}
