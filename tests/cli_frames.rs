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

/// `v` without its batch `"id"` (and the `"note"` of a rotated case), to compare a batch line
/// with the single-case answer.
fn without_id(mut v: serde_json::Value) -> serde_json::Value {
    let m = v.as_object_mut().unwrap();
    m.shift_remove("id");
    v
}

#[test]
fn batch_lines_apply_every_convention_as_the_single_case_does() {
    // solve --batch: --frame, --quaternion, --euler give each line what `solve` gives the case
    let flags = [
        "--frame",
        "lvlh-ccsds",
        "--quaternion",
        "xyzw",
        "--euler",
        "313",
    ];
    let single = solve_json(&flags);
    let mut args = vec!["solve", "--batch", "-", "--digits", "12"];
    args.extend(flags);
    let lines = piped(
        &args,
        "{\"id\": 7, \"J\": [\"1\", \"2\", \"3\"], \"a\": [\"2/7\", \"3/7\", \"6/7\"], \"b\": [\"1/9\", \"4/9\", \"8/9\"]}\n",
    );
    assert_eq!(lines[0]["id"], 7);
    assert_eq!(without_id(lines[0].clone()), single);
    assert_eq!(single["conventions"]["quaternion_order"], "xyzw");
    assert_eq!(single["conventions"]["euler"], "313");
    let o = &single["orientations"][0];
    assert!(o["euler_deg"].is_array() && o["dcm"].is_array());
    // equilibria --batch likewise
    let eq = [
        "--J",
        "1.1,1.5,1.9",
        "--k=0.3,-0.2,0.25",
        "--digits",
        "9",
        "--format",
        "json",
    ];
    let mut args: Vec<&str> = vec!["equilibria"];
    args.extend(eq);
    args.extend(flags);
    let (code, out, err) = cli(&args);
    assert_eq!(code, 0, "{err}");
    let single: serde_json::Value = serde_json::from_str(&out).unwrap();
    let mut args = vec!["equilibria", "--batch", "-", "--digits", "9"];
    args.extend(flags);
    let lines = piped(
        &args,
        "{\"id\": \"q\", \"J\": [1.1, 1.5, 1.9], \"k\": [0.3, -0.2, 0.25]}\n",
    );
    assert_eq!(lines[0]["id"], "q");
    assert_eq!(without_id(lines[0].clone()), single);
    let e = &single["equilibria"][0];
    assert_eq!(e["euler_deg"].as_array().unwrap().len(), 3);
    // xyzw: the scalar is last; the DCM's trace is 4 w^2 - 1
    let w = f(&e["quaternion"][3]);
    let trace = f(&e["dcm"][0][0]) + f(&e["dcm"][1][1]) + f(&e["dcm"][2][2]);
    assert!((4.0 * w * w - 1.0 - trace).abs() < 1e-7, "{e}");
}

#[test]
fn inertia_on_a_batch_line_is_the_single_case_with_inertia() {
    // solve --batch: "inertia" instead of "J" gives what `solve --inertia` gives
    let (code, out, err) = cli(&[
        "solve",
        "--inertia",
        "2,2,3,1/2,0,0",
        "--a",
        "2/7,3/7,6/7",
        "--b",
        "1/9,4/9,8/9",
        "--digits",
        "10",
        "--resultant",
        "none",
        "--frame",
        "rsw",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{err}");
    let single: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(single["note"].as_str().unwrap().contains("principal"));
    let input = concat!(
        "{\"id\": 1, \"inertia\": [\"2\", \"2\", \"3\", \"1/2\", \"0\", \"0\"], \"a\": [\"2/7\", \"3/7\", \"6/7\"], \"b\": [\"1/9\", \"4/9\", \"8/9\"]}\n",
        "{\"id\": 2, \"inertia\": [1, 1, 3, 0, 0, 0], \"a\": [1, 0, 0], \"b\": [0, 0, 1]}\n",
        "{\"id\": 3, \"inertia\": [1, 1, 3, 0, 0, 0], \"a\": [1, 0, 0], \"b\": [0, 0, 1], \"allow_nonphysical\": true}\n",
        "{\"id\": 4, \"inertia\": [1, 2, 3, 0, 0], \"a\": [1, 0, 0], \"b\": [0, 0, 1]}\n",
        "{\"id\": 5, \"J\": [1, 2, 3], \"inertia\": [1, 2, 3, 0, 0, 0], \"a\": [1, 0, 0], \"b\": [0, 0, 1]}\n",
        "{\"id\": 6, \"inertia\": [1, 2, 3, 5, 0, 0], \"a\": [1, 0, 0], \"b\": [0, 0, 1]}\n",
    );
    let lines = piped(
        &[
            "solve",
            "--batch",
            "-",
            "--digits",
            "10",
            "--resultant",
            "none",
            "--frame",
            "rsw",
        ],
        input,
    );
    assert_eq!(lines.len(), 6);
    assert_eq!(without_id(lines[0].clone()), single);
    let field = |l: &serde_json::Value| {
        (
            l["ok"].clone(),
            l["error"]["kind"].clone(),
            l["error"]["field"].clone(),
        )
    };
    let refused = (
        serde_json::json!(false),
        serde_json::json!("parse"),
        serde_json::json!("inertia"),
    );
    assert_eq!(field(&lines[1]), refused.clone());
    assert!(lines[1]["error"]["message"]
        .as_str()
        .unwrap()
        .contains("\"allow_nonphysical\": true"));
    assert_eq!(lines[2]["ok"], true, "{}", lines[2]);
    assert_eq!(lines[2]["input"]["J"], serde_json::json!(["1", "1", "3"]));
    assert_eq!(field(&lines[3]), refused.clone());
    assert_eq!(field(&lines[4]), refused);
    // not positive definite (det < 0): the kind of a nonpositive moment
    assert_eq!(lines[5]["error"]["kind"], "nonpositive_moment");
    assert_eq!(lines[5]["error"]["field"], "inertia");

    // equilibria --batch: the same against `equilibria --inertia`
    let (code, out, err) = cli(&[
        "equilibria",
        "--inertia",
        "2,2,3,1/2,0,0",
        "--k=0.3,-0.2,0.25",
        "--digits",
        "9",
        "--format",
        "json",
        "--euler",
        "321",
    ]);
    assert_eq!(code, 0, "{err}");
    let single: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(err.contains("note:"), "{err}");
    let lines = piped(
        &["equilibria", "--batch", "-", "--digits", "9", "--euler", "321"],
        concat!(
            "{\"id\": 1, \"inertia\": [\"2\", \"2\", \"3\", \"1/2\", \"0\", \"0\"], \"k\": [0.3, -0.2, 0.25]}\n",
            "{\"id\": 2, \"inertia\": \"3,1,2,0,0,0\", \"k\": [0.25, 0.3, -0.2]}\n",
            "{\"id\": 3, \"J\": [1, 2, 3], \"inertia\": [1, 2, 3, 0, 0, 0], \"k\": [0, 0, 0]}\n",
            "{\"id\": 4, \"inertia\": [1, 1, 3, 0, 0, 0], \"k\": [0, 0, 0]}\n",
        ),
    );
    let mut first = without_id(lines[0].clone());
    assert!(first["note"].as_str().unwrap().contains("principal"));
    first.as_object_mut().unwrap().shift_remove("note");
    assert_eq!(first, single);
    // a permuted diagonal tensor: the sorted case with k permuted, the frames permuted back
    let (_, sorted, _) = cli(&[
        "equilibria",
        "--J",
        "1,2,3",
        "--k=0.3,-0.2,0.25",
        "--digits",
        "9",
        "--format",
        "json",
    ]);
    let sorted: serde_json::Value = serde_json::from_str(&sorted).unwrap();
    assert_eq!(lines[1]["counts"], sorted["counts"]);
    assert_eq!(lines[2]["error"]["field"], "inertia");
    assert_eq!(lines[3]["error"]["field"], "inertia");
    assert!(lines[3]["error"]["message"]
        .as_str()
        .unwrap()
        .contains("J3 > J1 + J2"));
}

#[test]
fn bifurcations_in_the_users_axes_are_those_of_the_principal_problem() {
    let ray = |args: &[&str]| -> (serde_json::Value, String) {
        let mut all = vec![
            "equilibria",
            "--bifurcations",
            "--digits",
            "10",
            "--format",
            "json",
            "--kappa-max",
            "8",
        ];
        all.extend(args);
        let (code, out, err) = cli(&all);
        assert_eq!(code, 0, "{err}");
        (serde_json::from_str(&out).unwrap(), err)
    };
    let (plain, _) = ray(&["--J", "1.1,1.5,1.9", "--k-direction", "1,2,0"]);
    assert!(!plain["bifurcations"].as_array().unwrap().is_empty());
    // the same body with its axes permuted (x <-> y, z): k-direction permuted alike
    let (perm, note) = ray(&["--J", "1.5,1.1,1.9", "--k-direction", "2,1,0"]);
    assert!(note.contains("rotated into the principal axes"), "{note}");
    assert_eq!(perm["bifurcations"], plain["bifurcations"]);
    assert_eq!(perm["intervals"], plain["intervals"]);
    assert_eq!(
        perm["direction"],
        serde_json::json!(["2.000000000", "1.000000000", "0"])
    );
    // a full tensor: the user's axes turned by R = [[3/5, -4/5, 0], [4/5, 3/5, 0], [0, 0, 1]]
    // (v_user = R^T v_principal): T = R^T diag(1.1, 1.5, 1.9) R has Ixx = 1.356, Iyy = 1.244,
    // Ixy = 0.192, and the direction (1, 2, 0) is R^T (1, 2, 0) = (2.2, 0.4, 0) in the user's axes
    let (tensor, _) = ray(&[
        "--inertia",
        "1.356,1.244,1.9,0.192,0,0",
        "--k-direction=2.2,0.4,0",
    ]);
    assert_eq!(tensor["bifurcations"], plain["bifurcations"]);
    assert_eq!(tensor["intervals"], plain["intervals"]);
}

#[test]
fn stability_says_it_prints_no_attitude() {
    let (code, out, _) = cli(&["stability", "--help"]);
    assert_eq!(code, 0);
    assert!(out.contains("no attitude"), "{out}");
    // and refuses --frame rather than ignoring it
    let (code, _, err) = cli(&[
        "stability",
        "--J",
        "1,2,3",
        "--a",
        "2/7,3/7,6/7",
        "--b",
        "1/9,4/9,8/9",
        "--frame",
        "lvlh",
    ]);
    assert_eq!(code, 2, "{err}");
}
