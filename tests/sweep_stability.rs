//! `sweep --stability` (issue 19): the stability columns against an independent criterion,
//! their CSV and JSON Lines round trip, rows without them byte-for-byte as before, and the
//! command end to end (resume, merge, `plot atlas --count lyapunov-some|lyapunov-at`).
//!
//! The independent criterion: `C(k_beta) = C0 + k_beta (I - beta beta^T)` grows with `k_beta`
//! on the plane orthogonal to `beta` only, so `C` is positive definite for some `k_beta` iff
//! the pitch stiffness `beta^T C beta = -3 beta . ([gamma] J - [J gamma]) (gamma x beta)` (which
//! does not depend on `k` at all) is positive (Schur complement as `k_beta -> inf`). It is
//! evaluated here in `f64` from the frame alone, far from the crate's `k_beta` ranges.

use nalgebra::{Matrix3, Vector3};
use resultant_toolkit::exact::{parse_number, rational_to_f64_nearest, Rational};
use resultant_toolkit::gyrostat::{
    csv_header, GridKind, Realises, SolveOptions, StabilityCount, SweepConfig, SweepRecord,
    SweepStability, SweepTarget, CSV_HEADER,
};
use std::path::{Path, PathBuf};
use std::process::Command;

fn q(s: &str) -> Rational {
    parse_number(s).unwrap()
}

fn f(x: &Rational) -> f64 {
    rational_to_f64_nearest(x)
}

fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v[2], v[1], v[2], 0.0, -v[0], -v[1], v[0], 0.0)
}

/// A coarse tolerance keeps the exact vectors' rationals small: the exact `k_beta` ranges
/// cost grows quickly with their size (docs/sweeps.md).
fn config(res: f64) -> SweepConfig {
    SweepConfig::new(
        SweepTarget::B,
        GridKind::LatLon,
        res,
        [q("1"), q("2"), q("3")],
        [q("2/7"), q("3/7"), q("6/7")],
    )
    .unwrap()
    .with_tolerance(1e-3)
    .unwrap()
}

/// The stability columns of every point of a coarse grid, at two `k_beta`, against the pitch
/// stiffness (for some `k_beta`) and against `f64` eigenvalues of `C` at `k_beta` (nalgebra's
/// symmetric eigen-solver, independent of the crate's minors) where they are clear of 0.
#[test]
fn stability_columns_agree_with_pitch_stiffness_and_eigenvalues() {
    let cfg = config(60.0);
    let mut checked = (0, 0);
    for id in 0..cfg.len() {
        let (_, _, _, p) = cfg.point(id).unwrap();
        for kb in ["0", "25"] {
            let kbq = q(kb);
            let st = SweepStability::evaluate(&p, &kbq);
            assert_eq!(st.k_beta, kbq);
            let (list, continuum) = p.orientations(&SolveOptions::default());
            assert!(!continuum);
            let j = Matrix3::from_diagonal(&Vector3::from(p.moments().clone().map(|x| f(&x))));
            let (mut some, mut at, mut clear_some, mut clear_at) = (0, 0, true, true);
            for o in list.iter().filter(|o| o.realises != Realises::Mirror) {
                let v = |x: &[resultant_toolkit::exact::RationalInterval; 3]| {
                    Vector3::from(x.clone().map(|c| f(&c.midpoint())))
                };
                let (beta, gamma, k0) = (v(&o.beta), v(&o.gamma), v(&o.k));
                let k = k0 + beta * f(&kbq);
                let right = skew(&gamma) * j - skew(&(j * gamma));
                let pitch = -3.0 * beta.dot(&(right * gamma.cross(&beta)));
                if pitch.abs() < 1e-8 {
                    clear_some = false;
                } else if pitch > 0.0 {
                    some += 1;
                }
                let left = skew(&beta) * j - skew(&(j * beta)) - skew(&k);
                let c = left * skew(&beta) - 3.0 * right * skew(&gamma);
                let c = (c + c.transpose()) * 0.5;
                let ev = c.symmetric_eigen().eigenvalues;
                let min = ev.iter().cloned().fold(f64::INFINITY, f64::min);
                if min.abs() < 1e-8 {
                    clear_at = false;
                } else if min > 0.0 {
                    at += 1;
                }
            }
            if clear_some {
                assert_eq!(st.some_k_beta, StabilityCount::Count(some), "point {id}");
                checked.0 += 1;
            }
            if clear_at {
                assert_eq!(
                    st.at_k_beta,
                    StabilityCount::Count(at),
                    "point {id} k_beta {kb}"
                );
                checked.1 += 1;
            }
        }
    }
    // the check must not be vacuous
    assert!(
        checked.0 >= cfg.len() && checked.1 >= cfg.len(),
        "{checked:?}"
    );
}

#[test]
fn rows_round_trip_with_stability_and_are_unchanged_without() {
    let cfg = config(60.0);
    let plain = cfg.evaluate(3, |p| p.counts()).unwrap();
    assert!(plain.stability.is_none());
    let line = plain.to_csv();
    assert_eq!(line.split(',').count(), CSV_HEADER.split(',').count());
    assert_eq!(csv_header(false), CSV_HEADER);
    assert!(!plain.to_json().to_string().contains("lyapunov"));
    let with = cfg
        .evaluate_with_stability(3, |p| p.counts(), &q("-3/2"))
        .unwrap();
    let st = with.stability.clone().unwrap();
    // the same row, with three more columns appended
    let mut expected = plain.clone();
    expected.micros = with.micros;
    let csv = with.to_csv();
    assert!(csv.starts_with(&expected.to_csv()));
    assert_eq!(csv.split(',').count(), csv_header(true).split(',').count());
    assert!(csv.ends_with(&format!(
        ",-3/2,{},{}",
        st.some_k_beta.as_text(),
        st.at_k_beta.as_text()
    )));
    assert_eq!(SweepRecord::from_csv(&csv).unwrap(), with);
    assert_eq!(
        SweepRecord::from_json(&with.to_json().to_string()).unwrap(),
        with
    );
    assert_eq!(SweepRecord::from_csv(&line).unwrap(), plain);
    // undecided is written and read as such
    let mut und = with.clone();
    und.stability.as_mut().unwrap().at_k_beta = StabilityCount::Undecided;
    assert!(und.to_csv().ends_with(",undecided"));
    assert_eq!(SweepRecord::from_csv(&und.to_csv()).unwrap(), und);
    assert_eq!(
        SweepRecord::from_json(&und.to_json().to_string()).unwrap(),
        und
    );
    let bad = csv.replace(&format!(",{}", st.at_k_beta.as_text()), ",maybe");
    assert!(SweepRecord::from_csv(&bad).is_err());
}

fn dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("sweep_stability_{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run(args: &[&str]) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_resultant-cli"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

const CASE: [&str; 12] = [
    "sweep",
    "--J",
    "1,2,3",
    "--a",
    "2/7,3/7,6/7",
    "--grid",
    "latlon",
    "--resolution",
    "60",
    "--tolerance",
    "1e-3",
    "--no-progress",
];

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn cli_sweep_stability_resumes_merges_and_plots() {
    let d = dir();
    let full = d.join("full.csv");
    let _ = std::fs::remove_file(&full);
    let mut args = CASE.to_vec();
    args.extend(["--stability", "--k-beta", "40", "-o", s(&full)]);
    let (code, err) = run(&args);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&full).unwrap();
    assert_eq!(text.lines().next().unwrap(), csv_header(true));
    let rows: Vec<SweepRecord> = text
        .lines()
        .skip(1)
        .map(|l| SweepRecord::from_csv(l).unwrap())
        .collect();
    assert_eq!(rows.len(), 18);
    let cfg = config(60.0);
    for r in rows.iter().filter(|r| r.id % 4 == 1) {
        let (_, _, _, p) = cfg.point(r.id).unwrap();
        let mut st = SweepStability::evaluate(&p, &q("40"));
        st.k_beta = q("40");
        assert_eq!(r.stability.as_ref(), Some(&st), "row {}", r.id);
    }
    // without --stability the rows are the plain ones
    let plain = d.join("plain.csv");
    let _ = std::fs::remove_file(&plain);
    let mut args = CASE.to_vec();
    args.extend(["-o", s(&plain)]);
    assert_eq!(run(&args).0, 0);
    let ptext = std::fs::read_to_string(&plain).unwrap();
    assert_eq!(ptext.lines().next().unwrap(), CSV_HEADER);
    // resuming a stability file without --stability (or at another k.beta) is refused
    let mut args = CASE.to_vec();
    args.extend(["--resume", "-o", s(&full)]);
    let (code, err) = run(&args);
    assert_ne!(code, 0);
    assert!(err.contains("--stability"), "{err}");
    let mut args = CASE.to_vec();
    args.extend(["--stability", "--k-beta", "1", "--resume", "-o", s(&full)]);
    let (code, err) = run(&args);
    assert_ne!(code, 0);
    assert!(err.contains("k_beta"), "{err}");
    let (code, err) = run(&[
        "sweep",
        "--k-beta",
        "1",
        "--J",
        "1,2,3",
        "--a",
        "2/7,3/7,6/7",
    ]);
    assert_ne!(code, 0);
    assert!(err.contains("--k-beta needs --stability"), "{err}");
    // shards with a torn last line, resumed, then merged: the same rows as the full run
    let mut parts = Vec::new();
    for i in 0..2 {
        let part = d.join(format!("part{i}.jsonl"));
        let _ = std::fs::remove_file(&part);
        let shard = format!("{i}/2");
        let mut args = CASE.to_vec();
        args.extend([
            "--stability",
            "--k-beta",
            "40",
            "--shard",
            &shard,
            "-o",
            s(&part),
        ]);
        assert_eq!(run(&args).0, 0);
        let t = std::fs::read_to_string(&part).unwrap();
        let cut = t.trim_end().rfind('\n').unwrap() + 10;
        std::fs::write(&part, &t[..cut]).unwrap();
        args.push("--resume");
        let (code, err) = run(&args);
        assert_eq!(code, 0, "{err}");
        parts.push(part);
    }
    let merged = d.join("merged.csv");
    let _ = std::fs::remove_file(&merged);
    let mut args = CASE[..5].to_vec();
    args.extend([
        "--grid",
        "latlon",
        "--resolution",
        "60",
        "--tolerance",
        "1e-3",
        "--stability",
        "--k-beta",
        "40",
    ]);
    args.extend(["merge", s(&parts[0]), s(&parts[1]), "-o", s(&merged)]);
    let (code, err) = run(&args);
    assert_eq!(code, 0, "{err}");
    let strip = |t: &str| -> Vec<SweepRecord> {
        let mut v: Vec<SweepRecord> = t
            .lines()
            .skip(1)
            .map(|l| {
                let mut r = SweepRecord::from_csv(l).unwrap();
                r.micros = 0;
                r
            })
            .collect();
        v.sort_by_key(|r| r.id);
        v
    };
    let mtext = std::fs::read_to_string(&merged).unwrap();
    assert_eq!(mtext.lines().next().unwrap(), csv_header(true));
    assert_eq!(strip(&mtext), strip(&text));
    // merging stability rows with plain rows is refused
    let mixed = d.join("mixed.csv");
    let (code, err) = run(&["sweep", "merge", s(&full), s(&plain), "-o", s(&mixed)]);
    assert_ne!(code, 0);
    assert!(err.contains("stability"), "{err}");
    // the atlas of either column, and a clear error on a file without the columns
    for col in ["lyapunov-some", "lyapunov-at"] {
        let png = d.join(format!("{col}.png"));
        let (code, err) = run(&["plot", "atlas", s(&full), s(&png), "--count", col]);
        assert_eq!(code, 0, "{err}");
        assert!(std::fs::metadata(&png).unwrap().len() > 1000);
    }
    let (code, err) = run(&[
        "plot",
        "atlas",
        s(&plain),
        s(&d.join("x.png")),
        "--count",
        "lyapunov-some",
    ]);
    assert_ne!(code, 0);
    assert!(err.contains("--stability"), "{err}");
}
