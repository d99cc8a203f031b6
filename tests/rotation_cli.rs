//! The `rotation` subcommand end to end.

use std::process::Command;

fn cli() -> Command {
    Command::new(env!("CARGO_BIN_EXE_resultant-cli"))
}

#[test]
fn case_1_json_reports_exact_chi_n_and_t0() {
    let out = cli()
        .args([
            "rotation", "--case", "1", "--tau", "0,0.5,1", "--format", "json",
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["chi"]["exact"], "-1984211/443469");
    assert_eq!(v["N"]["exact"], "267200/34113");
    // T0 = S/(2R) = (381/250) / (2 * 198399/50000), by hand
    assert_eq!(v["T0"]["exact"], "12700/66133");
    let s = v["samples"].as_array().unwrap();
    assert_eq!(s.len(), 3);
    for key in ["tau", "G", "T", "k2", "delta", "lambda"] {
        assert!(s[1][key].is_number(), "missing {key}");
    }
    assert_eq!(s[0]["G"], 1.0);
    assert!(s[2]["G"].as_f64().unwrap() < s[1]["G"].as_f64().unwrap());
}

#[test]
fn explicit_flags_match_the_preset_and_csv_has_a_header() {
    let out = cli()
        .args([
            "rotation",
            "--A",
            "3.2,2.6,1.67",
            "--drag",
            "0.919,5.228,1.666",
            "--k2",
            "0.99",
            "--G",
            "1",
            "--delta",
            "0.785398",
            "--lambda",
            "0.785398",
            "--nu-mode",
            "averaged",
            "--tau",
            "0,0.5,1,2,5",
            "--format",
            "csv",
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("# chi = 19012723/4935411"));
    let rows: Vec<&str> = text.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(rows[0], "tau,G,T,k2,delta,lambda");
    assert_eq!(rows.len(), 6);
    let last: Vec<f64> = rows[5].split(',').map(|x| x.parse().unwrap()).collect();
    assert_eq!(last[0], 5.0);
    assert!(last[3] < 0.01, "case 2: k2 decays to 0, got {}", last[3]);
    assert_eq!(last[4], 0.785398, "averaged mode keeps delta");
}

#[test]
fn bad_input_exits_with_code_2_and_names_the_field() {
    let out = cli()
        .args(["rotation", "--case", "1", "--k2", "1.5"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("k2"));
    let out = cli()
        .args([
            "rotation", "--A", "1,2,3", "--drag", "1,1,1", "--k2", "0.5", "--G", "1", "--delta",
            "0", "--lambda", "0",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("A1 > A2 > A3"));
    let out = cli()
        .args(["rotation", "--case", "1", "--nu-mode", "fast"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn plot_writes_png_and_svg() {
    let dir = std::env::temp_dir().join(format!("rotation-cli-plot-{}", std::process::id()));
    let out = cli()
        .args(["rotation", "--case", "2", "--tau", "0,1,2"])
        .arg("--plot")
        .arg(&dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for stem in ["rotation_evolution", "rotation_hodograph"] {
        let png = std::fs::read(dir.join(format!("{stem}.png"))).unwrap();
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
        let svg = std::fs::read_to_string(dir.join(format!("{stem}.svg"))).unwrap();
        assert!(svg.contains("<svg"));
    }
    let svg = std::fs::read_to_string(dir.join("rotation_evolution.svg")).unwrap();
    assert!(svg.contains("Kinetic energy T"));
    std::fs::remove_dir_all(&dir).ok();
}
