//! `roots --batch FILE|-`: one JSON object per line in, one JSON line out per non-blank input
//! line, in input order, streaming in blocks, optionally in parallel (`--jobs N`).
//!
//! Input fields: `"poly"` (string, required), `"id"` (any JSON value, copied), `"var"` (string),
//! `"interval"` (`[lo, hi]` of strings or numbers as on the command line, closed, `"-inf"` /
//! `"inf"` allowed, or `null` for the whole line), `"digits"` (integer `1..=10000`; default the
//! command line's `--digits`). Output: `{"id": ..., <the fields of roots --format json>}`, or
//! `{"id": ..., "line": N, "ok": false, "error": {"kind", "field", "message"}}` naming the field.

use super::{parse_bound, pick_var, roots_json, VarError};
use crate::CliError;
use rayon::prelude::*;
use resultant_toolkit::gyrostat::{read_bounded_line, BatchLine, MAX_LINE_BYTES};
use resultant_toolkit::poly::parse_mpoly;
use resultant_toolkit::roots::{real_roots, Bound, Interval, RootError, RootOptions};
use serde_json::{json, Value};
use std::io::{BufRead, BufReader, Read, Write};

/// Lines handed to the workers at a time (per job).
const BLOCK_PER_JOB: usize = 16;

/// An error line's `"error"` object.
fn error_line(id: &Value, line_no: usize, kind: &str, field: Option<&str>, msg: String) -> Value {
    json!({"id": id, "line": line_no, "ok": false,
           "error": {"kind": kind, "field": field, "message": msg}})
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
fn solve(line_no: usize, line: &BatchLine, defaults: &RootOptions) -> Value {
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
        Ok(r) => {
            let mut out = serde_json::Map::new();
            out.insert("id".into(), id);
            if let Value::Object(fields) = roots_json(&r, &var, opts.count_only) {
                out.extend(fields);
            }
            Value::Object(out)
        }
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
        let results: Vec<Value> = if jobs > 1 {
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
