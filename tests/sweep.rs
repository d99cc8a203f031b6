//! Sweeps: grid properties (point counts, equal area, tiling, exact vectors, shards) and the
//! `sweep` / `plot atlas` commands end to end (CSV and JSON Lines read back, resume after
//! `kill -9`, a torn last line, refusal of a foreign file).

use resultant_toolkit::exact::{norm_squared, parse_number, rational_to_f64_nearest, Rational};
use resultant_toolkit::gyrostat::{
    exact_direction, Grid, GridKind, Problem, Shard, SweepConfig, SweepRecord, SweepTarget,
    CSV_HEADER,
};
use std::collections::{BTreeMap, HashSet};
use std::f64::consts::PI;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn q(s: &str) -> Rational {
    parse_number(s).unwrap()
}

#[test]
fn latlon_grid_has_rows_times_columns_cell_centres() {
    for (res, rows, cols) in [(30.0, 6u64, 12u64), (45.0, 4, 8), (7.0, 26, 52)] {
        let g = Grid::new(GridKind::LatLon, res).unwrap();
        assert_eq!(g.len(), rows * cols);
        for i in 0..g.len() {
            let c = g.cell(i).unwrap();
            assert!((c.lat - 0.5 * (c.lat_lo + c.lat_hi)).abs() < 1e-12);
            assert!((c.lon - 0.5 * (c.lon_lo + c.lon_hi)).abs() < 1e-12);
            assert!(c.lat.abs() < 90.0);
        }
        assert!(g.cell(g.len()).is_none());
    }
    assert!(Grid::new(GridKind::LatLon, 0.0).is_err());
    assert!(Grid::new(GridKind::LatLon, f64::NAN).is_err());
    assert!(Grid::new(GridKind::EqualArea, 200.0).is_err());
    assert!(Grid::new(GridKind::EqualArea, 0.001).is_err());
}

#[test]
fn equal_area_cells_have_equal_area_and_tile_the_sphere() {
    for res in [45.0, 10.0, 3.0] {
        let g = Grid::new(GridKind::EqualArea, res).unwrap();
        let n = g.len() as f64;
        // about 4 pi / (res in radians)^2 cells (cells nearly square)
        let expect = 4.0 * PI / res.to_radians().powi(2);
        assert!((n / expect - 1.0).abs() < 0.1, "{res}: {n} vs {expect}");
        let target = 4.0 * PI / n;
        let mut total = 0.0;
        let mut prev_hi: f64 = -90.0;
        let mut band_lon_end: f64 = 180.0;
        for i in 0..g.len() {
            let c = g.cell(i).unwrap();
            // independent area: numerical integration of cos(lat) over the cell
            let steps = 400;
            let h = (c.lat_hi - c.lat_lo).to_radians() / steps as f64;
            let simpson: f64 = (0..=steps)
                .map(|k| {
                    let w = if k == 0 || k == steps {
                        1.0
                    } else if k % 2 == 1 {
                        4.0
                    } else {
                        2.0
                    };
                    w * (c.lat_lo.to_radians() + k as f64 * h).cos()
                })
                .sum::<f64>()
                * h
                / 3.0;
            let area = simpson * (c.lon_hi - c.lon_lo).to_radians();
            assert!(
                (area / target - 1.0).abs() < 1e-6,
                "res {res} cell {i}: {area} vs {target}"
            );
            total += area;
            // tiling: a new band starts where the previous one ended, longitudes are contiguous
            if (c.lon_lo + 180.0).abs() < 1e-9 {
                assert!((band_lon_end - 180.0).abs() < 1e-9);
                assert!((c.lat_lo - prev_hi).abs() < 1e-9);
                prev_hi = c.lat_hi;
            } else {
                assert!((c.lon_lo - band_lon_end).abs() < 1e-9);
            }
            band_lon_end = c.lon_hi;
            assert!(c.lat_lo < c.lat && c.lat < c.lat_hi);
        }
        assert!((prev_hi - 90.0).abs() < 1e-9);
        assert!((total - 4.0 * PI).abs() < 1e-6);
    }
}

#[test]
fn grid_vectors_are_exactly_unit_and_close_to_nominal() {
    let cfg = SweepConfig::new(
        SweepTarget::B,
        GridKind::EqualArea,
        20.0,
        [q("1"), q("2"), q("3")],
        [q("2/7"), q("3/7"), q("6/7")],
    )
    .unwrap()
    .with_tolerance(1e-6)
    .unwrap();
    for id in 0..cfg.len() {
        let (cell, _, exact, p) = cfg.point(id).unwrap();
        assert_eq!(norm_squared(&exact.vector), 1u32);
        assert_eq!(p.b(), &exact.vector);
        let nominal = cell.direction();
        let dev = (0..3)
            .map(|i| (rational_to_f64_nearest(&exact.vector[i]) - nominal[i]).abs())
            .fold(0.0, f64::max);
        assert!((dev - exact.deviation).abs() < 1e-15);
        // stereographic parameters within 1e-6: the map has Lipschitz constant <= 2 sqrt 2
        assert!(dev <= 2.0 * 2f64.sqrt() * 1e-6 + 1e-15, "{dev}");
    }
    // tolerance 0: within a few ulps
    let d = exact_direction([0.1, 0.2, -0.97], 0.0).unwrap();
    assert_eq!(norm_squared(&d.vector), 1u32);
    assert!(d.deviation < 1e-15);
    assert!(exact_direction([0.0; 3], 1e-9).is_none());
    assert!(exact_direction([1.0, 0.0, 0.0], -1.0).is_none());
}

#[test]
fn shards_partition_the_grid() {
    let len = 1234u64;
    for n in 1..=7u64 {
        let mut seen = HashSet::new();
        for i in 0..n {
            let s = Shard::parse(&format!("{i}/{n}")).unwrap();
            for id in s.ids(len) {
                assert!(s.contains(id));
                assert!(seen.insert(id), "id {id} in two shards");
            }
        }
        assert_eq!(seen.len() as u64, len);
    }
    for bad in ["3", "3/3", "-1/3", "1/0", "a/b"] {
        assert!(Shard::parse(bad).is_err(), "{bad}");
    }
}

#[test]
fn j2_range_is_exact_and_strictly_inside() {
    let cfg = SweepConfig::new(
        SweepTarget::A,
        GridKind::LatLon,
        90.0,
        [q("1"), q("2"), q("5")],
        [q("1/9"), q("4/9"), q("8/9")],
    )
    .unwrap();
    let cfg = cfg.with_j2_steps(Some(3)).unwrap();
    assert_eq!(cfg.len(), 3 * cfg.grid().len());
    assert_eq!(cfg.j2(0), q("2"));
    assert_eq!(cfg.j2(1), q("3"));
    assert_eq!(cfg.j2(2), q("4"));
    let (_, step, exact, p) = cfg.point(cfg.grid().len() + 1).unwrap();
    assert_eq!(step, 1);
    assert_eq!(p.moments()[1], q("3"));
    assert_eq!(p.a(), &exact.vector);
    assert!(cfg.with_j2_steps(Some(0)).is_err());
}

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_resultant-cli"))
}

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("sweep-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    let _ = std::fs::remove_file(&p);
    p
}

const CASE: [&str; 4] = ["--J", "1,2,3", "--a", "2/7,3/7,6/7"];

fn sweep(extra: &[&str]) -> (i32, String) {
    let out = bin()
        .arg("sweep")
        .args(CASE)
        .args(extra)
        .stdin(Stdio::null())
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn read(path: &Path) -> Vec<SweepRecord> {
    let text = std::fs::read_to_string(path).unwrap();
    assert!(text.is_empty() || text.ends_with('\n'), "torn file");
    let mut lines = text.lines();
    let csv = path.extension().unwrap() == "csv";
    if csv {
        assert_eq!(lines.next(), Some(CSV_HEADER));
    }
    lines
        .map(|l| {
            if csv {
                SweepRecord::from_csv(l).unwrap()
            } else {
                SweepRecord::from_json(l).unwrap()
            }
        })
        .collect()
}

/// id -> (vector, counts), asserting that no id occurs twice.
fn by_id(rows: &[SweepRecord]) -> BTreeMap<u64, String> {
    let mut m = BTreeMap::new();
    for r in rows {
        let key = format!("{:?} {:?} {:?} {}", r.cell, r.vector, r.counts, r.certified);
        assert!(m.insert(r.id, key).is_none(), "duplicate id {}", r.id);
    }
    m
}

#[test]
fn cli_sweep_csv_and_jsonl_agree_with_direct_counts() {
    let csv = tmp("tiny.csv");
    let jsonl = tmp("tiny.jsonl");
    let args = ["--grid", "latlon", "--resolution", "45", "--threads", "2"];
    let (code, err) = sweep(&[&args[..], &["-o", csv.to_str().unwrap()]].concat());
    assert_eq!(code, 0, "{err}");
    let (code, err) = sweep(&[&args[..], &["-o", jsonl.to_str().unwrap()]].concat());
    assert_eq!(code, 0, "{err}");
    let a = read(&csv);
    let b = read(&jsonl);
    assert_eq!(a.len(), 32);
    assert_eq!(by_id(&a), by_id(&b));
    let ids: HashSet<u64> = a.iter().map(|r| r.id).collect();
    assert_eq!(ids, (0..32).collect());
    for r in &a {
        // the row's counts are the counts of the exact problem it names
        let p = Problem::new(
            [q("1"), q("2"), q("3")],
            [q("2/7"), q("3/7"), q("6/7")],
            r.vector.clone(),
        )
        .unwrap();
        assert_eq!(r.counts.as_ref(), Some(&p.counts()));
        assert!(r.certified);
        // b and its mirror have the same grid structure: the mirror count at (lat, lon) is the
        // b count at (lat, -lon), and the latlon grid is symmetric under lon -> -lon
        let twin = a
            .iter()
            .find(|s| {
                (s.cell.lat - r.cell.lat).abs() < 1e-9 && (s.cell.lon + r.cell.lon).abs() < 1e-9
            })
            .expect("mirror cell");
        let (c, t) = (r.counts.as_ref().unwrap(), twin.counts.as_ref().unwrap());
        assert_eq!(c.orientations_mirror, t.orientations_b);
    }
    // an existing output without --resume is refused (exit 2), and so is a bad shard
    let (code, err) = sweep(&[&args[..], &["-o", csv.to_str().unwrap()]].concat());
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--resume"));
    let (code, _) = sweep(&["--shard", "4/4"]);
    assert_eq!(code, 2);
    // the atlas of it, both projections, PNG and SVG
    for (proj, out) in [("equirectangular", "atlas.png"), ("mollweide", "atlas.svg")] {
        let img = tmp(out);
        let o = bin()
            .args([
                "plot",
                "atlas",
                csv.to_str().unwrap(),
                img.to_str().unwrap(),
                "--projection",
                proj,
            ])
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        assert!(std::fs::metadata(&img).unwrap().len() > 1000);
    }
    let o = bin()
        .args([
            "plot",
            "atlas",
            jsonl.to_str().unwrap(),
            tmp("x.gif").to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn shards_union_is_the_whole_sweep() {
    let whole = tmp("whole.jsonl");
    let args = [
        "--grid",
        "equal-area",
        "--resolution",
        "45",
        "--threads",
        "1",
    ];
    assert_eq!(
        sweep(&[&args[..], &["-o", whole.to_str().unwrap()]].concat()).0,
        0
    );
    let mut union = Vec::new();
    for i in 0..3 {
        let part = tmp(&format!("part{i}.jsonl"));
        let shard = format!("{i}/3");
        let (code, err) = sweep(
            &[
                &args[..],
                &["-o", part.to_str().unwrap(), "--shard", &shard],
            ]
            .concat(),
        );
        assert_eq!(code, 0, "{err}");
        let rows = read(&part);
        assert!(rows.iter().all(|r| r.id % 3 == i));
        union.extend(rows);
    }
    assert_eq!(by_id(&union), by_id(&read(&whole)));
}

#[test]
fn resume_after_kill_9_and_after_a_torn_line() {
    let args = [
        "--grid",
        "equal-area",
        "--resolution",
        "8",
        "--threads",
        "1",
    ];
    let full = tmp("full.csv");
    let (code, err) = sweep(&[&args[..], &["-o", full.to_str().unwrap()]].concat());
    assert_eq!(code, 0, "{err}");
    let reference = by_id(&read(&full));
    let n = reference.len();
    assert!(n > 200, "{n}");

    // kill -9 after some rows, then resume
    let killed = tmp("killed.csv");
    let mut child = bin()
        .arg("sweep")
        .args(CASE)
        .args(args)
        .args(["-o", killed.to_str().unwrap()])
        .stdin(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let t0 = Instant::now();
    loop {
        let lines = std::fs::read_to_string(&killed)
            .map(|t| t.lines().count())
            .unwrap_or(0);
        if lines > 20 || t0.elapsed() > Duration::from_secs(60) {
            break;
        }
        std::thread::sleep(Duration::from_millis(2));
    }
    child.kill().unwrap(); // SIGKILL on Unix
    child.wait().unwrap();
    let partial = std::fs::read_to_string(&killed).unwrap();
    let complete_rows = partial.matches('\n').count().saturating_sub(1);
    assert!(
        complete_rows < n,
        "the sweep finished before the kill; use a finer grid"
    );
    let (code, err) = sweep(&[&args[..], &["-o", killed.to_str().unwrap(), "--resume"]].concat());
    assert_eq!(code, 0, "{err}");
    assert_eq!(by_id(&read(&killed)), reference);

    // a torn last line (half a row, no newline) is cut and rewritten
    let text = std::fs::read_to_string(&full).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let torn = tmp("torn.csv");
    let mut prefix = lines[..40].join("\n");
    prefix.push('\n');
    prefix.push_str(&lines[40][..lines[40].len() / 2]);
    std::fs::write(&torn, prefix).unwrap();
    let (code, err) = sweep(&[&args[..], &["-o", torn.to_str().unwrap(), "--resume"]].concat());
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains(&format!("{} points evaluated, 39 already present", n - 39)),
        "{err}"
    );
    assert_eq!(by_id(&read(&torn)), reference);

    // resuming with a different sweep is refused and leaves the file alone
    let before = std::fs::read(&torn).unwrap();
    let (code, err) = sweep(&[
        "--grid",
        "latlon",
        "--resolution",
        "8",
        "-o",
        torn.to_str().unwrap(),
        "--resume",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("different sweep"), "{err}");
    assert_eq!(std::fs::read(&torn).unwrap(), before);
}
