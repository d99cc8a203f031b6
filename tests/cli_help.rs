//! Issue 23: every option of every subcommand states its effect and its default in `--help`.
//!
//! The test walks the command tree of `resultant-cli --help` (subcommands of subcommands too),
//! and for each option that takes a value requires a description and a stated default: clap's
//! `[default: ..]`, or the words "default", "required" or "no default" in the text. A flag (an
//! option without a value) is off by default and needs only a description.

use std::process::Command;

fn help(path: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_resultant-cli"))
        .args(path)
        .arg("--help")
        .output()
        .expect("run resultant-cli");
    assert!(out.status.success(), "{path:?} --help failed");
    String::from_utf8(out.stdout).unwrap()
}

/// The names under `Commands:` (without `help`).
fn subcommands(text: &str) -> Vec<String> {
    let mut names = Vec::new();
    let mut inside = false;
    for line in text.lines() {
        if line.starts_with("Commands:") {
            inside = true;
            continue;
        }
        if inside {
            if !line.starts_with("  ") {
                break;
            }
            let name = line.split_whitespace().next().unwrap_or("");
            if !name.is_empty()
                && name != "help"
                && line.starts_with("  ")
                && !line.starts_with("   ")
            {
                names.push(name.to_string());
            }
        }
    }
    names
}

/// `(first line, whole text)` of each option in the long help.
fn options(text: &str) -> Vec<(String, String)> {
    let mut opts: Vec<(String, String)> = Vec::new();
    let mut inside = false;
    for line in text.lines() {
        if line.starts_with("Options:") {
            inside = true;
            continue;
        }
        if !inside {
            continue;
        }
        let t = line.trim_start();
        let indent = line.len() - t.len();
        if (2..=6).contains(&indent) && t.starts_with('-') {
            opts.push((t.to_string(), String::new()));
        } else if let Some(last) = opts.last_mut() {
            last.1.push_str(t);
            last.1.push(' ');
        }
    }
    opts
}

#[test]
fn every_option_states_its_effect_and_default() {
    let mut todo: Vec<Vec<String>> = vec![vec![]];
    let mut missing = Vec::new();
    let mut checked = 0;
    while let Some(path) = todo.pop() {
        let p: Vec<&str> = path.iter().map(String::as_str).collect();
        let text = help(&p);
        for sub in subcommands(&text) {
            let mut q = path.clone();
            q.push(sub);
            todo.push(q);
        }
        for (first, body) in options(&text) {
            if first.starts_with("-h, --help") || first.starts_with("-V, --version") {
                continue;
            }
            checked += 1;
            let all = format!("{first} {body}").to_lowercase();
            if body.trim().is_empty() && first.split("  ").nth(1).is_none() {
                missing.push(format!("{p:?} {first}: no description"));
            }
            let takes_value = first.split("  ").next().unwrap_or("").contains('<');
            if takes_value && !(all.contains("default") || all.contains("required")) {
                missing.push(format!("{p:?} {first}: no default stated"));
            }
        }
    }
    assert!(
        checked > 100,
        "only {checked} options found: the help parser is broken"
    );
    assert!(missing.is_empty(), "{}", missing.join("\n"));
}
