//! Issue 21 on the command line: `--frame`, `--quaternion`, `--euler` on `solve`,
//! `equilibria` and their batch modes; `solve --export` (JSON and CSV) and its errors; the
//! schema of the new fields.

use std::io::Write;
use std::process::{Command, Stdio};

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

fn piped(args: &[&str], input: &str) -> Vec<serde_json::Value> {
    let mut child = Command::new(env!("CARGO_BIN_EXE_resultant-cli"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(input.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success());
    String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

const CASE: [&str; 8] = [
    "--J",
    "1,2,3",
    "--a",
    "2/7,3/7,6/7",
    "--b",
    "1/9,4/9,8/9",
    "--digits",
    "12",
];

fn solve_json(extra: &[&str]) -> serde_json::Value {
    let mut args = vec!["solve", "--format", "json"];
    args.extend(CASE);
    args.extend(extra);
    let (code, out, err) = cli(&args);
    assert_eq!(code, 0, "{err}");
    serde_json::from_str(&out).unwrap()
}

fn f(v: &serde_json::Value) -> f64 {
    v.as_str().unwrap().parse().unwrap()
}

#[test]
fn frames_and_orders_on_solve() {
    let base = solve_json(&[]);
    assert_eq!(base["conventions"]["frame"], "vnc");
    assert_eq!(base["conventions"]["quaternion_order"], "wxyz");
    for o in base["orientations"].as_array().unwrap() {
        for key in ["dcm", "euler_deg", "export"] {
            assert!(o.get(key).is_none(), "no {key} by default");
        }
    }
    // an explicit --frame vnc keeps the quaternion and adds the DCM [alpha | beta | gamma]
    let vnc = solve_json(&["--frame", "vnc", "--quaternion", "xyzw"]);
    for (o, b) in vnc["orientations"]
        .as_array()
        .unwrap()
        .iter()
        .zip(base["orientations"].as_array().unwrap())
    {
        let (q, qb) = (&o["quaternion"], &b["quaternion"]);
        assert_eq!(
            [&q[0], &q[1], &q[2], &q[3]],
            [&qb[1], &qb[2], &qb[3], &qb[0]]
        );
        for i in 0..3 {
            assert_eq!(o["dcm"][i][0], b["alpha"][i]);
            assert_eq!(o["dcm"][i][1], b["beta"][i]);
            assert_eq!(o["dcm"][i][2], b["gamma"][i]);
        }
    }
    // LVLH: columns gamma, alpha, beta; the quaternion's matrix is the DCM
    let lvlh = solve_json(&["--frame", "lvlh", "--euler", "321"]);
    assert_eq!(lvlh["conventions"]["frame"], "lvlh");
    assert_eq!(lvlh["conventions"]["euler"], "321");
    for o in lvlh["orientations"].as_array().unwrap() {
        for i in 0..3 {
            assert_eq!(o["dcm"][i][0], o["gamma"][i]);
            assert_eq!(o["dcm"][i][1], o["alpha"][i]);
            assert_eq!(o["dcm"][i][2], o["beta"][i]);
        }
        let q = &o["quaternion"];
        let (w, x, y, z) = (f(&q[0]), f(&q[1]), f(&q[2]), f(&q[3]));
        let r00 = 1.0 - 2.0 * (y * y + z * z);
        let r01 = 2.0 * (x * y - w * z);
        let r12 = 2.0 * (y * z - w * x);
        assert!((r00 - f(&o["dcm"][0][0])).abs() < 1e-11);
        assert!((r01 - f(&o["dcm"][0][1])).abs() < 1e-11);
        assert!((r12 - f(&o["dcm"][1][2])).abs() < 1e-11);
        // 321: the pitch is -asin(dcm[0][2])
        let pitch = -f(&o["dcm"][0][2]).asin().to_degrees();
        assert!((pitch - f(&o["euler_deg"][1])).abs() < 1e-9);
    }
    // text output states the conventions
    let mut args = vec!["solve"];
    args.extend(CASE);
    args.extend(["--frame", "lvlh-ccsds", "--euler", "313"]);
    let (code, out, _) = cli(&args);
    assert_eq!(code, 0);
    assert!(out.contains("attitude relative to lvlh-ccsds"));
    assert!(out.contains("euler_deg  = ("));
}

#[test]
fn export_json_csv_and_the_schema() {
    let lvlh = solve_json(&["--frame", "lvlh"]);
    let e = solve_json(&["--frame", "lvlh", "--export", "--altitude-km", "500"]);
    let r = "6878.137,0,0";
    let v = "0,7.612608173,0";
    let ei = solve_json(&["--export", "--r", r, "--v", v, "--quaternion", "xyzw"]);
    let n = (398600.4418f64 / 6878.137f64.powi(3)).sqrt();
    for (k, o) in e["orientations"].as_array().unwrap().iter().enumerate() {
        let x = &o["export"];
        assert_eq!(x["frame"], "lvlh");
        assert_eq!(x["quaternion"], lvlh["orientations"][k]["quaternion"]);
        assert!((f(&x["orbit_rate_rad_s"]) - n).abs() < 1e-11 * n);
        for i in 0..3 {
            assert!((f(&x["omega_body_rad_s"][i]) - n * f(&o["beta"][i])).abs() < 1e-14);
            assert!((f(&x["rotor_momentum_Nms"][i]) - n * f(&o["k"][i])).abs() < 1e-13);
        }
        assert!(x.get("quaternion_inertial").is_none());
        // with r along x and v along y the inertial frame is LVLH itself
        let qi = &ei["orientations"][k]["export"]["quaternion_inertial"];
        let ql = &lvlh["orientations"][k]["quaternion"];
        for i in 0..4 {
            assert!((f(&qi[i]) - f(&ql[(i + 1) % 4])).abs() < 1e-11, "{qi} {ql}");
        }
    }
    // CSV: a header and one line per orientation, the same numbers
    let mut args = vec!["solve"];
    args.extend(CASE);
    args.extend([
        "--frame",
        "lvlh",
        "--export",
        "--altitude-km",
        "500",
        "--export-format",
        "csv",
    ]);
    let (code, out, err) = cli(&args);
    assert_eq!(code, 0, "{err}");
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), 1 + e["orientations"].as_array().unwrap().len());
    assert!(lines[0].starts_with("orientation,realises,frame,qw,qx,qy,qz,omega_x_rad_s"));
    let cells: Vec<&str> = lines[1].split(',').collect();
    assert_eq!(cells.len(), lines[0].split(',').count());
    assert_eq!(cells[3], e["orientations"][0]["export"]["quaternion"][0]);
    assert_eq!(
        cells[7],
        e["orientations"][0]["export"]["omega_body_rad_s"][0]
    );
    // every new field validates against the published schema
    let schema: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/docs/solve.schema.json"
        ))
        .unwrap(),
    )
    .unwrap();
    let validator = jsonschema::validator_for(&schema).unwrap();
    let euler = solve_json(&[
        "--frame",
        "tnw",
        "--euler",
        "123",
        "--export",
        "--mean-motion",
        "0.001",
    ]);
    for out in [&lvlh, &e, &ei, &euler] {
        let errors: Vec<String> = validator.iter_errors(out).map(|e| e.to_string()).collect();
        assert!(errors.is_empty(), "{errors:?}");
    }
    let mut bad = e.clone();
    bad["orientations"][0]["export"]["frame"] = serde_json::json!("LVLH");
    assert!(!validator.is_valid(&bad));
}

#[test]
fn bad_export_and_frame_options_are_usage_errors() {
    let cases: [(&[&str], &str); 9] = [
        (&["--export"], "--export: needs the orbit"),
        (
            &["--export", "--mean-motion", "1e-3", "--altitude-km", "400"],
            "only one",
        ),
        (&["--export", "--altitude-km", "-6378.137"], "--altitude-km"),
        (
            &["--export", "--mean-motion", "-1"],
            "--mean-motion: must be positive",
        ),
        (&["--export", "--r", "7000,0,0"], "--r needs --v"),
        (
            &["--export", "--r", "7000,0,0", "--v", "0,8.5,0"],
            "not circular",
        ),
        (&["--altitude-km", "400"], "--altitude-km needs --export"),
        (
            &["--frame", "LVLH"],
            "expected one of vnc, rsw, qsw, lvlh, lvlh-ccsds, tnw, ntw",
        ),
        (&["--euler", "312"], "expected one of 321, 313, 123"),
    ];
    for (extra, message) in cases {
        let mut args = vec!["solve"];
        args.extend(CASE);
        args.extend(extra);
        let (code, out, err) = cli(&args);
        assert_eq!(code, 2, "{extra:?}: {out}");
        assert!(err.contains(message), "{extra:?}: {err}");
    }
    let (code, _, err) = cli(&[
        "solve",
        "--batch",
        "-",
        "--export",
        "--mean-motion",
        "1e-3",
        "--export-format",
        "csv",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("single case"), "{err}");
}

#[test]
fn batch_modes_and_equilibria_take_the_frame() {
    let input = "{\"id\": 1, \"J\": [\"1\", \"2\", \"3\"], \"a\": [\"2/7\", \"3/7\", \"6/7\"], \"b\": [\"1/9\", \"4/9\", \"8/9\"]}\n";
    let lines = piped(
        &[
            "solve",
            "--batch",
            "-",
            "--digits",
            "10",
            "--frame",
            "rsw",
            "--export",
            "--mean-motion",
            "0.001",
        ],
        input,
    );
    assert_eq!(lines[0]["conventions"]["frame"], "rsw");
    assert_eq!(lines[0]["orientations"][0]["export"]["frame"], "rsw");
    assert!(lines[0]["orientations"][0]["dcm"].is_array());
    // equilibria: the quaternion relative to LVLH-CCSDS is that of its DCM = C diag(1, -1, -1)
    let (code, out, err) = cli(&[
        "equilibria",
        "--J",
        "1.1,1.5,1.9",
        "--k=0.3,-0.2,0.25",
        "--digits",
        "10",
        "--format",
        "json",
        "--frame",
        "lvlh-ccsds",
        "--euler",
        "321",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["conventions"]["frame"], "lvlh-ccsds");
    let eqs = v["equilibria"].as_array().unwrap();
    assert_eq!(eqs.len(), 16);
    for e in eqs {
        for i in 0..3 {
            assert_eq!(e["dcm"][i][0], e["alpha"][i]);
            assert!((f(&e["dcm"][i][1]) + f(&e["beta"][i])).abs() == 0.0);
            assert!((f(&e["dcm"][i][2]) + f(&e["gamma"][i])).abs() == 0.0);
        }
        let q = &e["quaternion"];
        let (w, x, y, z) = (f(&q[0]), f(&q[1]), f(&q[2]), f(&q[3]));
        assert!(((1.0 - 2.0 * (x * x + y * y)) - f(&e["dcm"][2][2])).abs() < 1e-8);
        assert!((2.0 * (x * z + w * y) - f(&e["dcm"][0][2])).abs() < 1e-8);
        assert_eq!(e["euler_deg"].as_array().unwrap().len(), 3);
    }
    let lines = piped(
        &[
            "equilibria",
            "--batch",
            "-",
            "--digits",
            "8",
            "--frame",
            "tnw",
        ],
        "{\"id\": \"x\", \"J\": [1.1, 1.5, 1.9], \"k\": [0.3, -0.2, 0.25]}\n",
    );
    assert_eq!(lines[0]["conventions"]["frame"], "tnw");
    assert!(lines[0]["equilibria"][0]["dcm"].is_array());
    // without the flags, equilibria's answer only gains the default conventions
    let (_, plain, _) = cli(&[
        "equilibria",
        "--J",
        "1.1,1.5,1.9",
        "--k=0.3,-0.2,0.25",
        "--digits",
        "10",
        "--format",
        "json",
    ]);
    let p: serde_json::Value = serde_json::from_str(&plain).unwrap();
    assert_eq!(p["conventions"]["frame"], "vnc");
    assert!(p["equilibria"][0].get("dcm").is_none());
}
