//! `solve --batch FILE|-`: one JSON object per line in, one JSON line per input out, in input
//! order, streaming, optionally in parallel.

use crate::gyrostat_cmd::solve_json;
use crate::CliError;
use resultant_toolkit::exact::{parse_number, Rational};
use resultant_toolkit::gyrostat::{InputError, InputOptions, Number, Problem};
use serde_json::{json, Value};
use std::collections::BTreeMap;
use std::io::{BufRead, BufReader, Read, Write};
use std::sync::{mpsc, Arc, Condvar, Mutex};

/// Longest accepted batch line, in bytes; longer lines get an error line and are skipped
/// without being held in memory.
pub const MAX_LINE_BYTES: usize = 1 << 20;

enum Line {
    Text(String),
    TooLong(usize),
    NotUtf8,
}

/// Reads one line of at most `MAX_LINE_BYTES` bytes; `None` at end of input.
fn read_bounded_line(reader: &mut impl BufRead) -> std::io::Result<Option<Line>> {
    let mut buf = Vec::new();
    let mut total = 0usize;
    loop {
        let chunk = reader.fill_buf()?;
        if chunk.is_empty() {
            if total == 0 {
                return Ok(None);
            }
            break;
        }
        let (used, done) = match chunk.iter().position(|&c| c == b'\n') {
            Some(i) => (i + 1, true),
            None => (chunk.len(), false),
        };
        if total + used <= MAX_LINE_BYTES + 1 {
            buf.extend_from_slice(&chunk[..used]);
        }
        total += used;
        reader.consume(used);
        if done {
            break;
        }
    }
    if total > MAX_LINE_BYTES + 1 {
        return Ok(Some(Line::TooLong(total)));
    }
    while buf.last().is_some_and(|&c| c == b'\n' || c == b'\r') {
        buf.pop();
    }
    Ok(Some(
        String::from_utf8(buf)
            .map(Line::Text)
            .unwrap_or(Line::NotUtf8),
    ))
}

fn error_value(kind: &str, field: Option<&str>, message: String) -> Value {
    json!({"kind": kind, "field": field, "message": message})
}

fn number_of(v: &Value) -> Result<Number, String> {
    match v {
        Value::String(s) => Ok(Number::Text(s.clone())),
        Value::Number(n) => n
            .as_f64()
            .map(Number::Float)
            .ok_or_else(|| format!("{n} is not representable as a double")),
        other => Err(format!("expected a number or a string, got {other}")),
    }
}

fn vector_of(obj: &Value, key: &str) -> Result<[Number; 3], Value> {
    let bad = |m: String| error_value("parse", Some(key), m);
    let arr = obj
        .get(key)
        .ok_or_else(|| bad(format!("missing field \"{key}\"")))?;
    let arr = arr
        .as_array()
        .ok_or_else(|| bad(format!("\"{key}\" must be an array of three numbers")))?;
    if arr.len() != 3 {
        return Err(bad(format!(
            "\"{key}\" must have three components, it has {}",
            arr.len()
        )));
    }
    let mut out = Vec::with_capacity(3);
    for (i, v) in arr.iter().enumerate() {
        out.push(number_of(v).map_err(|m| bad(format!("component {}: {m}", i + 1)))?);
    }
    Ok(out.try_into().unwrap_or_else(|_| unreachable!()))
}

fn input_error_value(e: &InputError) -> Value {
    error_value(e.kind.as_str(), Some(e.field.as_str()), e.message.clone())
}

/// Solves one batch line; always returns the output object.
pub fn solve_line(line_no: usize, text: &str, digits: usize, normalize: bool) -> Value {
    let obj: Value = match serde_json::from_str(text) {
        Ok(v @ Value::Object(_)) => v,
        Ok(_) => {
            return json!({"id": null, "line": line_no, "ok": false,
                          "error": error_value("parse", None, "a batch line must be a JSON object".into())})
        }
        Err(e) => {
            return json!({"id": null, "line": line_no, "ok": false,
                          "error": error_value("parse", None, format!("malformed JSON: {e}"))})
        }
    };
    let id = obj.get("id").cloned().unwrap_or(Value::Null);
    let fail = |err: Value| json!({"id": id.clone(), "line": line_no, "ok": false, "error": err});
    let (j, a, b) = match (
        vector_of(&obj, "J"),
        vector_of(&obj, "a"),
        vector_of(&obj, "b"),
    ) {
        (Ok(j), Ok(a), Ok(b)) => (j, a, b),
        (Err(e), _, _) | (_, Err(e), _) | (_, _, Err(e)) => return fail(e),
    };
    let k_beta = match obj.get("k_beta") {
        None | Some(Value::Null) => Rational::from(0u32),
        Some(v) => {
            let parsed = number_of(v).and_then(|n| match n {
                Number::Text(s) => parse_number(&s).map_err(|e| e.to_string()),
                Number::Float(x) => {
                    resultant_toolkit::exact::f64_exact(x).ok_or_else(|| "not finite".to_string())
                }
                Number::Exact(q) => Ok(q),
            });
            match parsed {
                Ok(q) => q,
                Err(m) => return fail(error_value("parse", Some("k_beta"), m)),
            }
        }
    };
    match Problem::from_numbers(j, a, b, InputOptions { normalize }) {
        Err(e) => fail(input_error_value(&e)),
        Ok(p) => {
            let mut v = solve_json(&p, digits, &k_beta);
            let mut ordered = serde_json::Map::new();
            ordered.insert("id".into(), id);
            if let Value::Object(m) = &mut v {
                for (k, val) in std::mem::take(m) {
                    ordered.insert(k, val);
                }
            }
            Value::Object(ordered)
        }
    }
}

/// Runs a batch from `input` to `output`, with `jobs` worker threads, writing each result as
/// soon as it and all before it are known.
pub fn run_batch(
    input: Box<dyn Read + Send>,
    output: &mut dyn Write,
    jobs: usize,
    digits: usize,
    normalize: bool,
) -> Result<(), CliError> {
    let jobs = jobs.max(1);
    let window = 4 * jobs;
    let mut reader = BufReader::new(input);
    let (work_tx, work_rx) = mpsc::sync_channel::<(usize, usize, Line)>(window);
    let work_rx = Arc::new(Mutex::new(work_rx));
    let (done_tx, done_rx) = mpsc::channel::<(usize, Value)>();
    let written = Arc::new((Mutex::new(0usize), Condvar::new()));
    std::thread::scope(|scope| -> Result<(), CliError> {
        for _ in 0..jobs {
            let rx = Arc::clone(&work_rx);
            let tx = done_tx.clone();
            scope.spawn(move || loop {
                let next = rx.lock().map(|r| r.recv());
                let Ok(Ok((idx, line_no, line))) = next else { break };
                let value = match line {
                    Line::Text(t) => solve_line(line_no, &t, digits, normalize),
                    Line::TooLong(n) => json!({"id": null, "line": line_no, "ok": false,
                        "error": error_value("parse", None, format!("line of {n} bytes exceeds the limit of {MAX_LINE_BYTES} bytes"))}),
                    Line::NotUtf8 => json!({"id": null, "line": line_no, "ok": false,
                        "error": error_value("parse", None, "line is not valid UTF-8".into())}),
                };
                if tx.send((idx, value)).is_err() {
                    break;
                }
            });
        }
        drop(done_tx);
        let written_r = Arc::clone(&written);
        let reader_thread = scope.spawn(move || -> std::io::Result<()> {
            // idx counts the non-blank lines (the output sequence), line_no the physical lines
            let mut idx = 0usize;
            let mut line_no = 0usize;
            while let Some(line) = read_bounded_line(&mut reader)? {
                line_no += 1;
                if matches!(&line, Line::Text(t) if t.trim().is_empty()) {
                    continue;
                }
                // bound the number of lines in flight: wait until the writer catches up
                let (lock, cv) = &*written_r;
                let mut w = lock.lock().expect("no poisoning");
                while idx >= *w + window {
                    w = cv.wait(w).expect("no poisoning");
                }
                drop(w);
                if work_tx.send((idx, line_no, line)).is_err() {
                    break;
                }
                idx += 1;
            }
            Ok(())
        });
        let mut pending: BTreeMap<usize, Value> = BTreeMap::new();
        let mut next = 0usize;
        for (idx, value) in done_rx {
            pending.insert(idx, value);
            while let Some(v) = pending.remove(&next) {
                writeln!(output, "{v}")
                    .map_err(|e| CliError::Internal(format!("writing output: {e}")))?;
                output
                    .flush()
                    .map_err(|e| CliError::Internal(format!("writing output: {e}")))?;
                next += 1;
                let (lock, cv) = &*written;
                *lock.lock().expect("no poisoning") = next;
                cv.notify_all();
            }
        }
        reader_thread
            .join()
            .map_err(|_| CliError::Internal("the reader thread panicked".into()))?
            .map_err(|e| CliError::Usage(format!("reading the batch input: {e}")))?;
        Ok(())
    })
}
