//! `resultant-cli sweep merge`: shard files written by separate processes are merged only if
//! they hold every grid point exactly once with certified counts; otherwise exit 2 naming the
//! ids. The reference is the unsharded sweep of the same grid (every column but the timing).

use resultant_toolkit::gyrostat::SweepRecord;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

const GRID: [&str; 8] = [
    "--J",
    "1,2,3",
    "--a",
    "2/7,3/7,6/7",
    "--grid",
    "latlon",
    "--resolution",
    "45",
];

fn dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("sweep-merge-test-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run(args: &[&str]) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_resultant-cli"))
        .args(args)
        .stdin(Stdio::null())
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn sweep_to(path: &Path, extra: &[&str]) {
    let _ = std::fs::remove_file(path);
    let mut a = vec!["sweep"];
    a.extend(GRID);
    a.extend(extra);
    a.extend(["--no-progress", "-o", path.to_str().unwrap()]);
    let (code, err) = run(&a);
    assert_eq!(code, 0, "{err}");
}

/// The rows without the timing column, by id.
fn rows(path: &Path) -> Vec<SweepRecord> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let mut out: Vec<SweepRecord> = if path.extension().unwrap() == "csv" {
        lines.next();
        lines.map(|l| SweepRecord::from_csv(l).unwrap()).collect()
    } else {
        lines.map(|l| SweepRecord::from_json(l).unwrap()).collect()
    };
    for r in &mut out {
        r.micros = 0;
    }
    // `sweep` writes rows as they finish; `merge` by id
    out.sort_by_key(|r| r.id);
    out
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn merge_checks_completeness_and_names_the_ids() {
    let d = dir();
    let full = d.join("full.csv");
    sweep_to(&full, &[]);
    let reference = rows(&full);
    let n = reference.len();
    assert_eq!(n, 4 * 8);
    // three shards, one of them as JSON Lines
    let shards: Vec<PathBuf> = (0..3)
        .map(|i| {
            let p = d.join(if i == 1 {
                format!("s{i}.jsonl")
            } else {
                format!("s{i}.csv")
            });
            sweep_to(&p, &["--shard", &format!("{i}/3")]);
            p
        })
        .collect();
    let merged = d.join("merged.csv");
    let _ = std::fs::remove_file(&merged);
    // with the sweep's flags: checked against the grid
    let mut a = vec!["sweep"];
    a.extend(GRID);
    a.extend([
        "merge",
        s(&shards[0]),
        s(&shards[1]),
        s(&shards[2]),
        "-o",
        s(&merged),
    ]);
    let (code, err) = run(&a);
    assert_eq!(code, 0, "{err}");
    assert!(rows(&merged) == reference, "merged rows differ");
    // the output exists: refused without --force
    let (code, err) = run(&a);
    assert_eq!(code, 2);
    assert!(err.contains("exists"), "{err}");
    // without flags, to JSON Lines, inputs in another order
    let merged_j = d.join("merged.jsonl");
    let _ = std::fs::remove_file(&merged_j);
    let (code, err) = run(&[
        "sweep",
        "merge",
        s(&shards[2]),
        s(&shards[0]),
        s(&shards[1]),
        "-o",
        s(&merged_j),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(rows(&merged_j) == reference, "merged rows differ");

    // a missing shard: exit 2, every id of shard 1 named
    let out = d.join("bad.csv");
    let _ = std::fs::remove_file(&out);
    let mut a = vec!["sweep"];
    a.extend(GRID);
    a.extend(["merge", s(&shards[0]), s(&shards[2]), "-o", s(&out)]);
    let (code, err) = run(&a);
    assert_eq!(code, 2, "{err}");
    let missing: Vec<String> = (1..n as u64).step_by(3).map(|i| i.to_string()).collect();
    assert!(
        err.contains(&format!(
            "{} missing ids: {}",
            missing.len(),
            missing.join(", ")
        )),
        "{err}"
    );
    assert!(!out.exists());
    // trailing ids are missing only relative to the grid: --points, or the flags
    let (code, err) = run(&[
        "sweep",
        "merge",
        s(&shards[0]),
        s(&shards[1]),
        s(&shards[2]),
        "--points",
        "40",
        "-o",
        s(&out),
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("8 missing ids: 32-39"), "{err}");
    // a duplicated shard: exit 2 naming the ids and the files
    let (code, err) = run(&[
        "sweep",
        "merge",
        s(&shards[0]),
        s(&shards[1]),
        s(&shards[2]),
        s(&shards[1]),
        "-o",
        s(&out),
    ]);
    assert_eq!(code, 2);
    let first = format!("1 (in {}, {})", s(&shards[1]), s(&shards[1]));
    assert!(
        err.contains("11 duplicated ids: ") && err.contains(&first),
        "{err}"
    );
    // rows of another grid: exit 2 when the flags are given
    let mut a = vec!["sweep"];
    a.extend(GRID);
    a[GRID.len()] = "30"; // another resolution
    a.extend([
        "merge",
        s(&shards[0]),
        s(&shards[1]),
        s(&shards[2]),
        "-o",
        s(&out),
    ]);
    let (code, err) = run(&a);
    assert_eq!(code, 2);
    assert!(err.contains("not of this sweep"), "{err}");
    // a row without certified counts
    let text = std::fs::read_to_string(&shards[0]).unwrap();
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let mut rec = SweepRecord::from_csv(&lines[1]).unwrap();
    rec.certified = false;
    rec.counts = None;
    rec.error = Some("internal failure: test".into());
    lines[1] = rec.to_csv();
    let broken = d.join("s0-broken.csv");
    std::fs::write(&broken, lines.join("\n") + "\n").unwrap();
    let args = [
        "sweep",
        "merge",
        s(&broken),
        s(&shards[1]),
        s(&shards[2]),
        "-o",
        s(&out),
    ];
    let (code, err) = run(&args);
    assert_eq!(code, 2);
    // `sweep` writes rows as they finish, so the first row's id is whichever finished first
    assert!(
        err.contains(&format!("1 ids without certified counts: {}", rec.id)),
        "{err}"
    );
    let mut args = args.to_vec();
    args.push("--allow-uncertified");
    let (code, err) = run(&args);
    assert_eq!(code, 0, "{err}");
    rec.micros = 0;
    let merged_rows = rows(&out);
    let row = merged_rows
        .iter()
        .find(|r| r.id == rec.id)
        .expect("the broken row is merged");
    assert_eq!(*row, rec);
    // usage errors
    let (code, _) = run(&["sweep", "merge", "-o", s(&out)]);
    assert_eq!(code, 2);
    let (code, err) = run(&[
        "sweep",
        "merge",
        s(&d.join("nope.csv")),
        "-o",
        s(&d.join("x.csv")),
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("cannot read"), "{err}");
    let _ = std::fs::remove_dir_all(&d);
}
