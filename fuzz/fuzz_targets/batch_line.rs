//! Fuzz target: the batch-line path of `resultant-cli solve --batch`, on arbitrary bytes.
//!
//! The bytes are a whole batch input. They are read with `read_bounded_line` twice, with the
//! real limit (`MAX_LINE_BYTES`) and with a small one (so that the overlong path is exercised),
//! and every non-blank line goes through `BatchLine::parse`, exactly as the CLI does.
//!
//! Invariants (each can fail):
//! - the reader agrees with a reference split on `\n`: same number of lines; a line over the
//!   limit is `TooLong` with its exact length; others are the text without trailing `\r`s, or
//!   `NotUtf8` exactly when the bytes are not UTF-8;
//! - an error has a non-empty message; its kind and field are among the documented ones; a
//!   line-level error (no field) is `parse` with a null id; a `nonpositive_moment` or
//!   `moments_not_strictly_ordered` error is about `J`, a `not_unit` error about `a` or `b`;
//!   the error line serialises to `{"id", "line", "ok": false, "error": {"kind", "field",
//!   "message"}}` in that key order;
//! - an accepted case satisfies the validation it claims: `0 < J1 <= J2 <= J3`, `a` and `b`
//!   exactly unit when so reported, within 1e-12 on `|v|^2` when approximate; its id is the
//!   line's `"id"`; and the same case written back with exact `"p/q"` strings parses to the
//!   same problem.
#![no_main]

use libfuzzer_sys::fuzz_target;
use resultant_toolkit::exact::{f64_exact, norm_squared, Rational, FLOAT_UNIT_TOLERANCE};
use resultant_toolkit::gyrostat::batch_line::{
    parse_batch_line, read_bounded_line, BatchField, BatchLine, MAX_LINE_BYTES,
};
use resultant_toolkit::gyrostat::{InputErrorKind, InputOptions, UnitStatus};
use serde_json::{json, Value};
use std::io::Cursor;

const SMALL_LIMIT: usize = 64;

fn reference_lines(data: &[u8], limit: usize) -> Vec<BatchLine> {
    let mut segments: Vec<&[u8]> = data.split(|&b| b == b'\n').collect();
    if data.is_empty() || data.ends_with(b"\n") {
        segments.pop();
    }
    segments
        .into_iter()
        .map(|seg| {
            if seg.len() > limit {
                BatchLine::TooLong {
                    bytes: seg.len(),
                    limit,
                }
            } else {
                let mut end = seg.len();
                while end > 0 && seg[end - 1] == b'\r' {
                    end -= 1;
                }
                match std::str::from_utf8(&seg[..end]) {
                    Ok(t) => BatchLine::Text(t.to_string()),
                    Err(_) => BatchLine::NotUtf8,
                }
            }
        })
        .collect()
}

fn read_lines(data: &[u8], limit: usize) -> Vec<BatchLine> {
    // a small buffer makes lines span several fill_buf calls
    let mut reader = std::io::BufReader::with_capacity(7, Cursor::new(data));
    let mut out = Vec::new();
    while let Some(l) = read_bounded_line(&mut reader, limit).expect("reading memory") {
        out.push(l);
    }
    out
}

/// The documented float tolerance on `|v|^2`, as the exact value of the double `1e-12`.
fn tolerance() -> Rational {
    f64_exact(FLOAT_UNIT_TOLERANCE).expect("finite")
}

fn check_line(line: &BatchLine, options: InputOptions) {
    match line.parse(options) {
        Err(e) => {
            assert!(!e.message.is_empty());
            assert!(!e.to_string().is_empty());
            match e.field {
                None => {
                    assert_eq!(e.kind, InputErrorKind::Parse);
                    assert_eq!(e.id, Value::Null);
                }
                Some(f) => match e.kind {
                    InputErrorKind::NonpositiveMoment => {
                        // a tensor that is not positive definite ("inertia" lines)
                        assert!(matches!(f, BatchField::J | BatchField::Inertia))
                    }
                    InputErrorKind::MomentsNotStrictlyOrdered => assert_eq!(f, BatchField::J),
                    InputErrorKind::NotUnit => {
                        assert!(matches!(f, BatchField::A | BatchField::B))
                    }
                    InputErrorKind::Parse => {}
                },
            }
            if !matches!(line, BatchLine::Text(_)) {
                assert!(e.field.is_none());
            }
            let out = e.to_json(17).to_string();
            let v: Value = serde_json::from_str(&out).expect("error line is JSON");
            let keys: Vec<&String> = v.as_object().unwrap().keys().collect();
            assert_eq!(keys, ["id", "line", "ok", "error"]);
            let ekeys: Vec<&String> = v["error"].as_object().unwrap().keys().collect();
            assert_eq!(ekeys, ["kind", "field", "message"]);
            assert_eq!(v["ok"], false);
            assert_eq!(v["line"], 17);
            assert!(matches!(
                v["error"]["kind"].as_str(),
                Some("parse" | "nonpositive_moment" | "moments_not_strictly_ordered" | "not_unit")
            ));
            assert!(matches!(
                v["error"]["field"].as_str(),
                None | Some("J" | "a" | "b" | "k_beta")
            ));
        }
        Ok(case) => {
            let BatchLine::Text(text) = line else {
                panic!("only text lines can be accepted")
            };
            let obj: Value = serde_json::from_str(text).expect("an accepted line is JSON");
            assert_eq!(case.id, obj.get("id").cloned().unwrap_or(Value::Null));
            let p = &case.problem;
            let [j1, j2, j3] = p.moments();
            assert!(*j1 > 0u32 && j1 <= j2 && j2 <= j3);
            for (v, st) in [(p.a(), p.a_status()), (p.b(), p.b_status())] {
                let n2 = norm_squared(v);
                match st {
                    UnitStatus::Exact | UnitStatus::Normalized { .. } => {
                        assert_eq!(n2, Rational::from(1u32))
                    }
                    UnitStatus::Approximate { norm_squared } => {
                        assert_eq!(&n2, norm_squared);
                        assert!(!options.normalize);
                        let dev = if n2 > 1u32 {
                            &n2 - Rational::from(1u32)
                        } else {
                            Rational::from(1u32) - &n2
                        };
                        assert!(dev > 0u32 && dev <= tolerance());
                    }
                }
            }
            if p.is_exactly_unit() {
                let s3 = |v: &[Rational; 3]| v.iter().map(|q| q.to_string()).collect::<Vec<_>>();
                let exact = json!({
                    "id": case.id,
                    "J": s3(p.moments()),
                    "a": s3(p.a()),
                    "b": s3(p.b()),
                    "k_beta": case.k_beta.to_string(),
                })
                .to_string();
                let again = parse_batch_line(&exact, InputOptions::default())
                    .unwrap_or_else(|e| panic!("exact rewrite {exact} rejected: {e}"));
                assert_eq!(again.problem.moments(), p.moments());
                assert_eq!(again.problem.a(), p.a());
                assert_eq!(again.problem.b(), p.b());
                assert_eq!(again.k_beta, case.k_beta);
                assert_eq!(again.id, case.id);
            }
        }
    }
}

fuzz_target!(|data: &[u8]| {
    for limit in [MAX_LINE_BYTES, SMALL_LIMIT] {
        let lines = read_lines(data, limit);
        assert_eq!(lines, reference_lines(data, limit));
        for line in &lines {
            if line.is_blank() {
                continue;
            }
            // normalisation only matters for a line that parses: try it there alone
            check_line(line, InputOptions::default());
            if limit == MAX_LINE_BYTES {
                check_line(line, InputOptions { normalize: true });
            }
        }
    }
});
