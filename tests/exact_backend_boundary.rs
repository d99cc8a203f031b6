//! The big-number backend (malachite) is named only inside `src/exact`, which re-exports the
//! number types and the traits every other module needs (`exact::{Integer, Natural,
//! Rational}`, `exact::traits`), so swapping the backend touches `src/exact` alone (the
//! README's claim). This test scans the source tree and fails on any code line outside
//! `src/exact` that names `malachite::` (comments and prose may mention the crate).

use std::fs;
use std::path::{Path, PathBuf};

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in fs::read_dir(dir).expect("readable source directory") {
        let path = entry.expect("directory entry").path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

#[test]
fn malachite_is_named_only_inside_exact() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let exact = src.join("exact");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    assert!(files.len() > 50, "the scan found the source tree");
    let mut offenders = Vec::new();
    for f in files.iter().filter(|f| !f.starts_with(&exact)) {
        let text = fs::read_to_string(f).expect("utf-8 source");
        for (i, line) in text.lines().enumerate() {
            let code = line.trim_start();
            // plain comments are prose; doc comments hold doctests, which are code
            if code.starts_with("//") && !code.starts_with("///") && !code.starts_with("//!") {
                continue;
            }
            if code.contains("malachite::") {
                offenders.push(format!("{}:{}: {}", f.display(), i + 1, code));
            }
        }
    }
    assert!(
        offenders.is_empty(),
        "malachite named outside src/exact (use crate::exact / exact::traits):\n{}",
        offenders.join("\n")
    );
}
