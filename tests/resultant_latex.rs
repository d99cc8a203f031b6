//! `resultant --format latex` is a complete, breakable LaTeX document that compiles with
//! `pdflatex` with no overfull line (issue 23, point 2).
//!
//! The compile step runs when `pdflatex` is on the PATH (`.ci/run` installs Debian's
//! `texlive-latex-base`); without it the test fails when `CI=true` and is skipped otherwise.

use std::path::{Path, PathBuf};
use std::process::Command;

fn cli(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_resultant-cli"))
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

fn have_pdflatex() -> bool {
    let found = Command::new("pdflatex")
        .arg("--version")
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false);
    if !found {
        let ci = std::env::var("CI").map(|v| v == "true").unwrap_or(false);
        assert!(
            !ci,
            "CI=true but pdflatex is missing: .ci/run must install texlive-latex-base"
        );
        eprintln!("pdflatex not found: compile check skipped (it is required when CI=true)");
    }
    found
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("resultant_latex_{}_{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Compiles `tex` in `dir` and returns the log.
fn pdflatex(dir: &Path, tex: &str) -> (bool, String) {
    std::fs::write(dir.join("doc.tex"), tex).unwrap();
    let out = Command::new("pdflatex")
        .args(["-interaction=nonstopmode", "-halt-on-error", "doc.tex"])
        .current_dir(dir)
        .output()
        .unwrap();
    let log = std::fs::read_to_string(dir.join("doc.log")).unwrap_or_default();
    (out.status.success() && dir.join("doc.pdf").exists(), log)
}

const CASES: [&[&str]; 3] = [
    &["resultant", "--symbolic", "--format", "latex"],
    &[
        "resultant",
        "--symbolic",
        "--moments",
        "j123",
        "--format",
        "latex",
    ],
    &[
        "resultant",
        "--J",
        "1.1,2.3457,3.9",
        "--a",
        "0.2,0.3,0.5",
        "--b",
        "0.3,0.4,0.6",
        "--normalize",
        "--format",
        "latex",
    ],
];

#[test]
fn the_document_is_complete_and_its_source_lines_are_short() {
    for args in CASES {
        let tex = cli(args);
        assert!(tex.contains("\\documentclass"), "{args:?}");
        assert!(tex.contains("\\begin{document}") && tex.trim_end().ends_with("\\end{document}"));
        assert_eq!(
            tex.matches("\\begin{align}").count(),
            tex.matches("\\end{align}").count()
        );
        // no `*` anywhere (so a stray multiplication sign shows): unnumbered `align` with
        // `\notag` rows rather than `align*`
        assert!(!tex.contains('*'), "{args:?}");
        // F1, F2 and c_0 .. c_8
        assert_eq!(tex.matches("\\begin{align}").count(), 11, "{args:?}");
        let longest = tex.lines().map(str::len).max().unwrap();
        assert!(longest <= 200, "{args:?}: a line of {longest} characters");
    }
}

#[test]
fn the_document_compiles_with_pdflatex_without_overfull_lines() {
    if !have_pdflatex() {
        return;
    }
    // control: the old one-line form of a coefficient does overflow, so the check can fail
    let dir = scratch("control");
    let sym = cli(CASES[0]);
    let c4 = sym
        .split("c_{4} &= ")
        .nth(1)
        .unwrap()
        .split("\\end{align}")
        .next()
        .unwrap()
        .replace(" \\notag", "")
        .replace(" \\\\\n&\\quad ", " ")
        .replace(" \\\\\n&\\qquad ", " ");
    let control = format!(
        "\\documentclass{{article}}\\usepackage{{amsmath}}\\begin{{document}}\\begin{{align*}}c_4 &= {c4}\\end{{align*}}\\end{{document}}"
    );
    let (ok, log) = pdflatex(&dir, &control);
    assert!(ok, "the control document should compile: {log}");
    assert!(log.contains("Overfull \\hbox"), "the control must overflow");
    let _ = std::fs::remove_dir_all(&dir);

    for (i, args) in CASES.iter().enumerate() {
        let dir = scratch(&format!("case{i}"));
        let tex = cli(args);
        let (ok, log) = pdflatex(&dir, &tex);
        assert!(ok, "{args:?}: pdflatex failed:\n{log}");
        assert!(
            !log.contains("Overfull \\hbox"),
            "{args:?}: a row is wider than the text:\n{log}"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }
}
