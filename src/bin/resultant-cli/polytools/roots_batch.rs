//! `roots --batch FILE|-`: one JSON object per line in, one JSON line out per non-blank input
//! line, in input order, streaming in blocks, optionally in parallel (`--jobs N`).
//!
//! Input fields: `"poly"` (string, required), `"id"` (any JSON value, copied), `"var"` (string),
//! `"interval"` (`[lo, hi]` of strings or numbers as on the command line, closed, `"-inf"` /
//! `"inf"` allowed, or `null` for the whole line), `"digits"` (integer `1..=10000`; default the
//! command line's `--digits`). Output: `{"id": ..., <the fields of roots --format json>}`, or
//! `{"id": ..., "line": N, "ok": false, "error": {"kind", "field", "message"}}` naming the field.

use super::{parse_bound, pick_var, VarError};
use crate::CliError;
use rayon::prelude::*;
use resultant_toolkit::gyrostat::{read_bounded_line, BatchLine, MAX_LINE_BYTES};
use resultant_toolkit::poly::parse_mpoly;
use resultant_toolkit::roots::{real_roots, Bound, Interval, RealRoots, RootError, RootOptions};
use serde_json::{json, Value};
use std::io::{BufRead, BufReader, Read, Write};

/// Lines handed to the workers at a time (per job).
const BLOCK_PER_JOB: usize = 16;

/// An error line (`"error"` object).
fn error_line(id: &Value, line_no: usize, kind: &str, field: Option<&str>, msg: String) -> String {
    json!({"id": id, "line": line_no, "ok": false,
           "error": {"kind": kind, "field": field, "message": msg}})
    .to_string()
}

/// `s` as a JSON string: copied between quotes when it needs no escape (serde_json escapes
/// exactly `"`, `\` and the control characters below `0x20`), else serde_json's escaping.
fn json_str(out: &mut String, s: &str) {
    let needs_escape = s.bytes().fold(false, |any, b| {
        any | (b < 0x20) | (b == b'"') | (b == b'\\')
    });
    if needs_escape {
        out.push_str(&Value::String(s.to_owned()).to_string());
    } else {
        out.push('"');
        out.push_str(s);
        out.push('"');
    }
}

/// `n` in decimal, as JSON writes an unsigned integer.
fn json_usize(out: &mut String, n: usize) {
    resultant_toolkit::exact::push_integer(out, false, n as u64);
}

/// The output line of a solved input line, written directly: byte for byte the compact
/// serde_json form of `{"id": id}` followed by the fields of [`super::roots_json`] in its order
/// (`degree`, `squarefree_degree`, `real_roots`, `roots` unless counting, `squarefree`), without
/// building a `Value` tree.
fn roots_line(id: &Value, r: &RealRoots, var: &str, count_only: bool) -> String {
    let mut out = String::with_capacity(160 + 120 * r.roots.len());
    out.push_str("{\"id\":");
    out.push_str(&id.to_string());
    out.push_str(",\"degree\":");
    json_usize(&mut out, r.degree);
    out.push_str(",\"squarefree_degree\":");
    json_usize(&mut out, r.squarefree.degree().unwrap_or(0));
    out.push_str(",\"real_roots\":");
    json_usize(&mut out, r.count);
    if !count_only {
        out.push_str(",\"roots\":[");
        for (i, x) in r.roots.iter().enumerate() {
            if i > 0 {
                out.push(',');
            }
            out.push_str("{\"lo\":");
            json_str(&mut out, &x.lo.to_string());
            out.push_str(",\"hi\":");
            json_str(&mut out, &x.hi.to_string());
            out.push_str(",\"multiplicity\":");
            json_usize(&mut out, x.multiplicity);
            out.push_str(",\"value\":");
            json_str(&mut out, &x.decimal);
            out.push('}');
        }
        out.push(']');
    }
    out.push_str(",\"squarefree\":");
    json_str(&mut out, &r.squarefree.to_text(var));
    out.push('}');
    out
}

/// One interval end from JSON (a string as on the command line, or a number).
fn end_of(v: &Value, lower: bool) -> Result<Bound, String> {
    let text = match v {
        Value::String(s) => s.clone(),
        Value::Number(n) => n.to_string(),
        _ => return Err("each end must be a string or a number".into()),
    };
    parse_bound(&text, lower)
}

/// Solves one line; always returns the output object.
fn solve(line_no: usize, line: &BatchLine, defaults: &RootOptions) -> String {
    let text = match line {
        BatchLine::Text(t) => t,
        BatchLine::TooLong { bytes, limit } => {
            return error_line(
                &Value::Null,
                line_no,
                "parse",
                None,
                format!("line of {bytes} bytes exceeds the limit of {limit} bytes"),
            )
        }
        BatchLine::NotUtf8 => {
            return error_line(
                &Value::Null,
                line_no,
                "parse",
                None,
                "line is not valid UTF-8".into(),
            )
        }
    };
    let v: Value = match serde_json::from_str(text) {
        Ok(v) => v,
        Err(e) => {
            return error_line(
                &Value::Null,
                line_no,
                "parse",
                None,
                format!("not JSON: {e}"),
            )
        }
    };
    let Value::Object(obj) = v else {
        return error_line(
            &Value::Null,
            line_no,
            "parse",
            None,
            "expected a JSON object".into(),
        );
    };
    let id = obj.get("id").cloned().unwrap_or(Value::Null);
    let bad = |field: &str, msg: String| error_line(&id, line_no, "input", Some(field), msg);
    for k in obj.keys() {
        if !["id", "poly", "var", "interval", "digits"].contains(&k.as_str()) {
            return bad(
                k,
                "unknown field (expected id, poly, var, interval, digits)".into(),
            );
        }
    }
    let Some(Value::String(poly)) = obj.get("poly") else {
        return bad(
            "poly",
            "required, a string such as \"x^3 - 2*x + 1\"".into(),
        );
    };
    let var = match obj.get("var") {
        None | Some(Value::Null) => None,
        Some(Value::String(s)) => Some(s.clone()),
        Some(_) => return bad("var", "must be a string".into()),
    };
    let mut opts = defaults.clone();
    match obj.get("digits") {
        None | Some(Value::Null) => {}
        Some(d) => match d.as_u64() {
            Some(n) if (1..=10_000).contains(&n) => opts.digits = n as usize,
            _ => return bad("digits", "must be an integer between 1 and 10000".into()),
        },
    }
    let interval = match obj.get("interval") {
        None | Some(Value::Null) => Interval::real_line(),
        Some(Value::Array(a)) if a.len() == 2 => {
            let lo = match end_of(&a[0], true) {
                Ok(b) => b,
                Err(m) => return bad("interval", m),
            };
            let hi = match end_of(&a[1], false) {
                Ok(b) => b,
                Err(m) => return bad("interval", m),
            };
            match Interval::new(lo, hi) {
                Ok(i) => i,
                Err(e) => return bad("interval", e.to_string()),
            }
        }
        Some(_) => {
            return bad(
                "interval",
                "must be [lo, hi] (strings or numbers, \"-inf\"/\"inf\" allowed) or null".into(),
            )
        }
    };
    let m = match parse_mpoly(poly) {
        Ok(m) => m,
        Err(e) => return bad("poly", e.to_string()),
    };
    let var = match pick_var(&var, &[&m]) {
        Ok(v) => v,
        Err(e @ VarError::InvalidName(_)) => return bad("var", e.reason()),
        Err(e @ VarError::Ambiguous(_)) => return bad("poly", e.reason()),
    };
    let p = match m.to_qpoly(&var) {
        Ok(p) => p,
        Err(e) => return bad("poly", e.to_string()),
    };
    match real_roots(&p, &interval, &opts) {
        Ok(r) => roots_line(&id, &r, &var, opts.count_only),
        Err(e @ RootError::Internal { .. }) => {
            error_line(&id, line_no, "internal", None, e.to_string())
        }
        Err(e @ RootError::BadPrecision { .. }) => bad("digits", e.to_string()),
        Err(e) => bad("poly", e.to_string()),
    }
}

/// Runs the batch from `path` (`-` for stdin) to stdout.
pub fn run(path: &str, defaults: &RootOptions, jobs: usize) -> Result<(), CliError> {
    let input: Box<dyn Read + Send> = if path == "-" {
        Box::new(std::io::stdin())
    } else {
        Box::new(
            std::fs::File::open(path)
                .map_err(|e| CliError::Usage(format!("--batch {path}: {e}")))?,
        )
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.max(1))
        .build()
        .map_err(|e| CliError::Internal(format!("thread pool: {e}")))?;
    let mut reader = BufReader::with_capacity(1 << 16, input);
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    let block = BLOCK_PER_JOB * jobs.max(1);
    let mut line_no = 0usize;
    loop {
        let mut lines: Vec<(usize, BatchLine)> = Vec::with_capacity(block);
        let mut eof = false;
        while lines.len() < block {
            match read_line(&mut reader)? {
                None => {
                    eof = true;
                    break;
                }
                Some(l) => {
                    line_no += 1;
                    if !l.is_blank() {
                        lines.push((line_no, l));
                    }
                }
            }
        }
        let results: Vec<String> = if jobs > 1 {
            pool.install(|| {
                lines
                    .par_iter()
                    .map(|(n, l)| solve(*n, l, defaults))
                    .collect()
            })
        } else {
            lines.iter().map(|(n, l)| solve(*n, l, defaults)).collect()
        };
        for r in results {
            writeln!(out, "{r}").map_err(|e| CliError::Internal(format!("write: {e}")))?;
        }
        out.flush()
            .map_err(|e| CliError::Internal(format!("write: {e}")))?;
        if eof {
            return Ok(());
        }
    }
}

fn read_line<R: BufRead>(r: &mut R) -> Result<Option<BatchLine>, CliError> {
    read_bounded_line(r, MAX_LINE_BYTES).map_err(|e| CliError::Usage(format!("--batch: {e}")))
}
