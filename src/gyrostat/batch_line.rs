//! One line of a `solve --batch` input: bytes -> a validated [`Problem`] or a structured error.
//!
//! This is the attack surface of batch mode, kept free of I/O policy and of solving so that it
//! can be tested and fuzzed on its own (`fuzz/fuzz_targets/batch_line.rs`). The command-line
//! tool reads its input with [`read_bounded_line`], turns each non-blank line into a
//! [`BatchCase`] with [`BatchLine::parse`], solves the case, and prints either the solution or
//! [`BatchLineError::to_json`].
//!
//! # Line format
//!
//! One JSON object per line:
//!
//! ```text
//! {"id": <any JSON value>, "J": [n, n, n], "a": [n, n, n], "b": [n, n, n], "k_beta": n}
//! ```
//!
//! where each `n` is a string read by [`parse_number`] (`"3/7"`, `"0.6"`, `"1e-9"`: exact) or a
//! JSON number (taken at its exact binary `f64` value). `"id"` is optional (`null` if absent)
//! and echoed back unchanged; `"k_beta"` is optional (`0` if absent or `null`); `"stability"`
//! is optional (`true` asks `solve --batch` for the stability analysis); other keys are
//! ignored. The vectors are then validated by [`Problem::from_numbers`].
//!
//! # Errors
//!
//! Every rejection is a [`BatchLineError`] with a kind (`parse`, `nonpositive_moment`,
//! `moments_not_strictly_ordered`, `not_unit`), the field it is about (`J`, `a`, `b`,
//! `k_beta`, or none for a line that is not a JSON object at all) and a non-empty message.
//!
//! # Limits
//!
//! | limit | value | what happens |
//! |---|---|---|
//! | line length | [`MAX_LINE_BYTES`] = 1 MiB (bytes before the `\n`) | [`BatchLine::TooLong`]: an error line, and the line is never held in memory |
//! | one number | [`MAX_NUMBER_CHARS`](crate::exact::MAX_NUMBER_CHARS) = 100,000 characters | a `parse` error naming the field |
//! | decimal exponent | [`MAX_DECIMAL_EXPONENT`](crate::exact::MAX_DECIMAL_EXPONENT) = 100,000 | a `parse` error naming the field |
//! | size of an exact value | [`MAX_BATCH_NUMBER_DIGITS`] = 100 decimal digits in each numerator and denominator | a `parse` error naming the field and the component |
//! | size of a `normalize` replacement | the same, for every component of a replaced `a` or `b` | a `not_unit` error naming the field |
//! | JSON nesting | 128 levels (serde_json's recursion limit) | a `parse` error (malformed JSON) |
//!
//! The size limit bounds the solving time of one line: the exact resultant and the certified
//! enclosures grow quickly with the size of the inputs. Measured with `solve --digits 20`
//! (debug build, two busy cores): 50-digit terms in `a` and `b` take 2 s, 100-digit terms in
//! every value 14 s, 200-digit terms in `a`, `b` with a 400-digit `J3` already 124 s, and a
//! 10,000-digit rational would tie a worker up for hours. 100 digits admit every decimal and
//! fraction with up to 100-digit terms, and the exact value of every double `x` with
//! `1e-84 <= |x| <= 1e99` (and 0); the exact value of a smaller double has a longer
//! denominator (`2^-1074` has 324 digits): write such a component as `"0"` or as a short
//! decimal string instead.
//!
//! ```
//! use resultant_toolkit::gyrostat::batch_line::{parse_batch_line, BatchField};
//! use resultant_toolkit::gyrostat::InputOptions;
//!
//! let case = parse_batch_line(
//!     r#"{"id": "w", "J": ["1", "2", "3"], "a": ["2/7", "3/7", "6/7"], "b": ["1/9", "4/9", "8/9"]}"#,
//!     InputOptions::default(),
//! ).unwrap();
//! assert_eq!(case.id, "w");
//! assert!(case.problem.is_exactly_unit());
//!
//! let err = parse_batch_line(r#"{"id": 3, "J": ["1", "2"]}"#, InputOptions::default()).unwrap_err();
//! assert_eq!(err.field, Some(BatchField::J));
//! assert_eq!(err.kind.as_str(), "parse");
//! assert_eq!(err.message, "\"J\" must have three components, it has 2");
//! ```

use super::input::{InputErrorKind, InputOptions, Number, Problem, UnitStatus};
use crate::exact::traits::Pow;
use crate::exact::{f64_exact, parse_number, Natural, Rational};
use serde_json::{json, Value};
use std::fmt;
use std::io::{self, BufRead};

/// Longest accepted batch line, in bytes, not counting the terminating `\n`.
pub const MAX_LINE_BYTES: usize = 1 << 20;

/// Most decimal digits of the numerator and of the denominator of any exact input value of a
/// batch line (each component of `J`, `a`, `b`, and `k_beta`), after reduction to lowest
/// terms. See the [module documentation](self) for the reason and the value.
pub const MAX_BATCH_NUMBER_DIGITS: u64 = 100;

/// One physical line of a batch input, as read by [`read_bounded_line`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum BatchLine {
    /// A line within the limit, valid UTF-8, without its trailing `\n` and `\r` characters.
    Text(String),
    /// A line longer than the limit; its bytes were skipped, not stored.
    TooLong {
        /// Its length in bytes, without the terminating `\n`.
        bytes: usize,
        /// The limit it exceeds.
        limit: usize,
    },
    /// A line within the limit that is not valid UTF-8.
    NotUtf8,
}

impl BatchLine {
    /// `true` for a line of whitespace only (batch mode skips it and writes no output line).
    pub fn is_blank(&self) -> bool {
        matches!(self, BatchLine::Text(t) if t.trim().is_empty())
    }

    /// Parses and validates the line: [`parse_batch_line`] for text, a `parse` error with no
    /// field for an overlong or non-UTF-8 line.
    pub fn parse(&self, options: InputOptions) -> Result<BatchCase, BatchLineError> {
        match self {
            BatchLine::Text(t) => parse_batch_line(t, options),
            BatchLine::TooLong { bytes, limit } => Err(BatchLineError::line(format!(
                "line of {bytes} bytes exceeds the limit of {limit} bytes"
            ))),
            BatchLine::NotUtf8 => Err(BatchLineError::line("line is not valid UTF-8".into())),
        }
    }
}

/// Reads one line (up to and including `\n`, or to the end of the input) holding at most
/// `max_bytes` bytes of it in memory; `Ok(None)` at the end of the input.
///
/// A line longer than `max_bytes` (not counting the `\n`) is consumed in chunks and dropped:
/// memory stays `O(max_bytes + buffer capacity)` whatever the input, and the reader is
/// positioned at the start of the next line. Trailing `\r` characters are removed from
/// [`BatchLine::Text`] (so `\r\n` line ends work).
///
/// ```
/// use resultant_toolkit::gyrostat::batch_line::{read_bounded_line, BatchLine};
/// let mut input = std::io::Cursor::new(b"ok\r\n0123456789\n\xff\nlast".to_vec());
/// let mut lines = Vec::new();
/// while let Some(l) = read_bounded_line(&mut input, 4).unwrap() {
///     lines.push(l);
/// }
/// assert_eq!(lines, vec![
///     BatchLine::Text("ok".into()),
///     BatchLine::TooLong { bytes: 10, limit: 4 },
///     BatchLine::NotUtf8,
///     BatchLine::Text("last".into()),
/// ]);
/// ```
pub fn read_bounded_line<R: BufRead + ?Sized>(
    reader: &mut R,
    max_bytes: usize,
) -> io::Result<Option<BatchLine>> {
    let mut buf: Vec<u8> = Vec::new();
    let mut len = 0usize;
    let mut any = false;
    loop {
        let chunk = match reader.fill_buf() {
            Ok(c) => c,
            Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(e),
        };
        if chunk.is_empty() {
            if !any {
                return Ok(None);
            }
            break;
        }
        any = true;
        let (content, used, done) = match chunk.iter().position(|&c| c == b'\n') {
            Some(i) => (i, i + 1, true),
            None => (chunk.len(), chunk.len(), false),
        };
        if len.saturating_add(content) <= max_bytes {
            buf.extend_from_slice(&chunk[..content]);
        } else if !buf.is_empty() {
            buf = Vec::new();
        }
        len = len.saturating_add(content);
        reader.consume(used);
        if done {
            break;
        }
    }
    if len > max_bytes {
        return Ok(Some(BatchLine::TooLong {
            bytes: len,
            limit: max_bytes,
        }));
    }
    while buf.last() == Some(&b'\r') {
        buf.pop();
    }
    Ok(Some(
        String::from_utf8(buf)
            .map(BatchLine::Text)
            .unwrap_or(BatchLine::NotUtf8),
    ))
}

/// The input a batch error is about (the JSON `"field"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BatchField {
    /// `"J"`, the principal moments.
    J,
    /// `"a"`, the body-fixed vector.
    A,
    /// `"b"`, the orbital-frame vector.
    B,
    /// `"k_beta"`, the free component of the gyrostatic moment.
    KBeta,
    /// `"stability"`, whether to analyse stability (`true`, `false` or `null`).
    Stability,
}

impl BatchField {
    /// The JSON key: `"J"`, `"a"`, `"b"`, `"k_beta"`, `"stability"`.
    pub fn as_str(self) -> &'static str {
        match self {
            BatchField::J => "J",
            BatchField::A => "a",
            BatchField::B => "b",
            BatchField::KBeta => "k_beta",
            BatchField::Stability => "stability",
        }
    }
}

impl From<super::input::Field> for BatchField {
    fn from(f: super::input::Field) -> Self {
        match f {
            super::input::Field::J => BatchField::J,
            super::input::Field::A => BatchField::A,
            super::input::Field::B => BatchField::B,
        }
    }
}

impl fmt::Display for BatchField {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Why a batch line was rejected.
#[derive(Debug, Clone, PartialEq)]
pub struct BatchLineError {
    /// The line's `"id"`: `null` if absent or if the line is not a JSON object.
    pub id: Value,
    /// The kind of error (its [`InputErrorKind::as_str`] is the JSON `"kind"`).
    pub kind: InputErrorKind,
    /// The input it is about; `None` when the line as a whole is unusable (not JSON, not an
    /// object, too long, not UTF-8).
    pub field: Option<BatchField>,
    /// What is wrong and how to fix it (never empty).
    pub message: String,
}

impl BatchLineError {
    fn line(message: String) -> Self {
        BatchLineError {
            id: Value::Null,
            kind: InputErrorKind::Parse,
            field: None,
            message,
        }
    }

    /// The `"error"` object: `{"kind": ..., "field": ... | null, "message": ...}`.
    pub fn error_json(&self) -> Value {
        json!({
            "kind": self.kind.as_str(),
            "field": self.field.map(BatchField::as_str),
            "message": self.message,
        })
    }

    /// The whole output line for input line `line_no` (1-based, counting blank lines):
    /// `{"id": ..., "line": N, "ok": false, "error": {...}}`, keys in this order.
    pub fn to_json(&self, line_no: usize) -> Value {
        json!({"id": self.id, "line": line_no, "ok": false, "error": self.error_json()})
    }
}

impl fmt::Display for BatchLineError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.field {
            Some(field) => write!(f, "{field}: {}", self.message),
            None => f.write_str(&self.message),
        }
    }
}

impl std::error::Error for BatchLineError {}

/// A validated batch case, ready to solve.
#[derive(Debug, Clone, PartialEq)]
pub struct BatchCase {
    /// The line's `"id"`, unchanged (`null` if absent).
    pub id: Value,
    /// The validated problem.
    pub problem: Problem,
    /// The exact value of `"k_beta"` (`0` if absent or `null`).
    pub k_beta: Rational,
    /// `"stability": true` asks for the stability analysis of this line (`solve --batch`).
    pub stability: bool,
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

fn vector_of(obj: &Value, field: BatchField) -> Result<[Number; 3], (BatchField, String)> {
    let key = field.as_str();
    let bad = |m: String| (field, m);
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
    let c = |i: usize| number_of(&arr[i]).map_err(|m| bad(format!("component {}: {m}", i + 1)));
    Ok([c(0)?, c(1)?, c(2)?])
}

fn k_beta_of(v: Option<&Value>) -> Result<Rational, String> {
    match v {
        None | Some(Value::Null) => Ok(Rational::from(0u32)),
        Some(v) => number_of(v).and_then(|n| match n {
            Number::Text(s) => parse_number(&s).map_err(|e| e.to_string()),
            Number::Float(x) => f64_exact(x).ok_or_else(|| "not finite".to_string()),
            Number::Exact(q) => Ok(q),
        }),
    }
}

/// `Some(digits)` if `n` has more than [`MAX_BATCH_NUMBER_DIGITS`] decimal digits.
fn too_many_digits(n: &Natural) -> Option<usize> {
    // 2^BITS_WITHIN < 10^MAX_BATCH_NUMBER_DIGITS: anything with at most that many bits is within
    const BITS_WITHIN: u64 = MAX_BATCH_NUMBER_DIGITS * 3321928 / 1000000;
    use crate::exact::traits::SignificantBits;
    if n.significant_bits() <= BITS_WITHIN {
        return None;
    }
    let bound = Natural::from(10u32).pow(MAX_BATCH_NUMBER_DIGITS);
    (n >= &bound).then(|| n.to_string().len())
}

/// Checks the size of one exact value against [`MAX_BATCH_NUMBER_DIGITS`].
fn check_size(q: &Rational) -> Result<(), String> {
    for (part, n) in [
        ("numerator", q.numerator_ref()),
        ("denominator", q.denominator_ref()),
    ] {
        if let Some(d) = too_many_digits(n) {
            return Err(format!(
                "the exact value has a {d}-digit {part}; inputs accept at most \
                 {MAX_BATCH_NUMBER_DIGITS} digits in each numerator and denominator (the solving \
                 time grows quickly with the size of the numbers)"
            ));
        }
    }
    Ok(())
}

/// The size check of every component of a vector against [`MAX_BATCH_NUMBER_DIGITS`], before
/// validation (a component that does not parse is left to [`Problem::from_numbers`], which
/// reports it). Batch lines and the single-case commands of `resultant-cli` apply it; the
/// message names the component (`component 2: the exact value has a 150-digit numerator;
/// ...`).
///
/// ```
/// use resultant_toolkit::gyrostat::{batch_line::check_number_sizes, Number};
/// let ok = ["1", "2/3", "0.5"].map(|s| Number::Text(s.into()));
/// assert!(check_number_sizes(&ok).is_ok());
/// let big = ["1", &"9".repeat(150), "2"].map(|s| Number::Text(s.to_string()));
/// assert!(check_number_sizes(&big).unwrap_err().starts_with("component 2: the exact value has a 150-digit numerator"));
/// ```
pub fn check_number_sizes(v: &[Number; 3]) -> Result<(), String> {
    for (i, c) in v.iter().enumerate() {
        let q = match c {
            Number::Text(s) => parse_number(s).ok(),
            Number::Float(x) => f64_exact(*x),
            Number::Exact(q) => Some(q.clone()),
        };
        if let Some(q) = q {
            check_size(&q).map_err(|m| format!("component {}: {m}", i + 1))?;
        }
    }
    Ok(())
}

/// Parses one batch line (without its `\n`) and validates it. See the
/// [module documentation](self) for the format.
///
/// Checks in this order, reporting the first failure: the line is JSON; it is an object;
/// `J`, `a`, `b` are arrays of three numbers or strings; `k_beta` is a number; no value
/// exceeds [`MAX_BATCH_NUMBER_DIGITS`]; then [`Problem::from_numbers`] (each component
/// parses, moments positive and strictly increasing, `a` and `b` unit) with `options`; and,
/// for a vector replaced by `normalize`, no component of the replacement exceeds
/// [`MAX_BATCH_NUMBER_DIGITS`] either (a `not_unit` error).
///
/// Guarantee: on success every number is the exact value of its notation, and the problem
/// satisfies every check of [`Problem::from_numbers`]. Never panics, whatever the text.
pub fn parse_batch_line(text: &str, options: InputOptions) -> Result<BatchCase, BatchLineError> {
    let obj: Value = match serde_json::from_str(text) {
        Ok(v @ Value::Object(_)) => v,
        Ok(_) => {
            return Err(BatchLineError::line(
                "a batch line must be a JSON object".into(),
            ))
        }
        Err(e) => return Err(BatchLineError::line(format!("malformed JSON: {e}"))),
    };
    let id = obj.get("id").cloned().unwrap_or(Value::Null);
    let fail = |kind: InputErrorKind, field: BatchField, message: String| BatchLineError {
        id: id.clone(),
        kind,
        field: Some(field),
        message,
    };
    let parse_fail =
        |(field, message): (BatchField, String)| fail(InputErrorKind::Parse, field, message);
    let j = vector_of(&obj, BatchField::J).map_err(parse_fail)?;
    let a = vector_of(&obj, BatchField::A).map_err(parse_fail)?;
    let b = vector_of(&obj, BatchField::B).map_err(parse_fail)?;
    let k_beta = k_beta_of(obj.get("k_beta"))
        .and_then(|q| check_size(&q).map(|()| q))
        .map_err(|m| fail(InputErrorKind::Parse, BatchField::KBeta, m))?;
    let stability = match obj.get("stability") {
        None | Some(Value::Null) => false,
        Some(Value::Bool(b)) => *b,
        Some(other) => {
            return Err(fail(
                InputErrorKind::Parse,
                BatchField::Stability,
                format!("\"stability\" must be true, false or null, got {other}"),
            ))
        }
    };
    for (field, v) in [
        (BatchField::J, &j),
        (BatchField::A, &a),
        (BatchField::B, &b),
    ] {
        check_number_sizes(v).map_err(|m| fail(InputErrorKind::Parse, field, m))?;
    }
    let problem = Problem::from_numbers(j, a, b, options)
        .map_err(|e| fail(e.kind, e.field.into(), e.message))?;
    // `normalize` can replace a vector by one with much longer terms (a tiny component turns
    // into a rational with a long denominator): the limit holds for the values solved too.
    for (field, v, st) in [
        (BatchField::A, problem.a(), problem.a_status()),
        (BatchField::B, problem.b(), problem.b_status()),
    ] {
        if matches!(st, UnitStatus::Normalized { .. }) {
            for (i, q) in v.iter().enumerate() {
                check_size(q).map_err(|m| {
                    let m = m.replacen("the exact value", "its exact unit replacement", 1);
                    fail(
                        InputErrorKind::NotUnit,
                        field,
                        format!(
                            "{field} is not a unit vector and normalizing it gives long terms: \
                             component {}: {m}; write tiny components as 0 or give {field} \
                             with fewer digits",
                            i + 1
                        ),
                    )
                })?;
            }
        }
    }
    Ok(BatchCase {
        id,
        problem,
        k_beta,
        stability,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Cursor;

    fn read_all(bytes: &[u8], limit: usize) -> Vec<BatchLine> {
        let mut r = Cursor::new(bytes.to_vec());
        let mut out = Vec::new();
        while let Some(l) = read_bounded_line(&mut r, limit).unwrap() {
            out.push(l);
        }
        out
    }

    #[test]
    fn reader_limit_counts_bytes_before_the_newline() {
        // exactly at the limit: kept, with or without a final newline
        assert_eq!(read_all(b"abcd\n", 4), vec![BatchLine::Text("abcd".into())]);
        assert_eq!(read_all(b"abcd", 4), vec![BatchLine::Text("abcd".into())]);
        // one byte over: refused, with or without a final newline
        let over = BatchLine::TooLong { bytes: 5, limit: 4 };
        assert_eq!(read_all(b"abcde\n", 4), vec![over.clone()]);
        assert_eq!(read_all(b"abcde", 4), vec![over]);
        // empty lines are lines; no line after the final newline
        assert_eq!(
            read_all(b"\n\n", 4),
            vec![
                BatchLine::Text(String::new()),
                BatchLine::Text(String::new())
            ]
        );
        assert!(read_all(b"", 4).is_empty());
    }

    #[test]
    fn reader_splits_across_small_buffers() {
        // a BufReader with a 3-byte buffer forces lines to span many fill_buf calls
        let data = b"0123456789\nab\n".to_vec();
        let mut r = io::BufReader::with_capacity(3, Cursor::new(data));
        let a = read_bounded_line(&mut r, 4).unwrap().unwrap();
        let b = read_bounded_line(&mut r, 4).unwrap().unwrap();
        assert_eq!(
            a,
            BatchLine::TooLong {
                bytes: 10,
                limit: 4
            }
        );
        assert_eq!(b, BatchLine::Text("ab".into()));
        assert!(read_bounded_line(&mut r, 4).unwrap().is_none());
    }

    #[test]
    fn errors_name_kind_and_field() {
        let opts = InputOptions::default();
        let e = parse_batch_line("[1]", opts).unwrap_err();
        assert_eq!((e.field, e.id.clone()), (None, Value::Null));
        let e = parse_batch_line(
            r#"{"id": [1], "J": [1,2,3], "a": ["1","0","0"], "b": ["1","0","0"], "k_beta": true}"#,
            opts,
        )
        .unwrap_err();
        assert_eq!(e.field, Some(BatchField::KBeta));
        assert_eq!(e.id, json!([1]));
        assert_eq!(
            e.to_json(4).to_string(),
            r#"{"id":[1],"line":4,"ok":false,"error":{"kind":"parse","field":"k_beta","message":"expected a number or a string, got true"}}"#
        );
        let e = parse_batch_line(
            r#"{"J": [1,2,3], "a": ["1","1","0"], "b": ["1","0","0"]}"#,
            opts,
        )
        .unwrap_err();
        assert_eq!(e.kind, InputErrorKind::NotUnit);
        assert_eq!(e.field, Some(BatchField::A));
    }
}
