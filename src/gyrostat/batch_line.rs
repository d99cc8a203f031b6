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
//! Instead of `"J"` a line may give `"inertia": [Ixx, Iyy, Izz, Ixy, Ixz, Iyz]`, the full
//! inertia tensor in the user's body axes (with `"allow_nonphysical": true` to accept
//! `J3 > J1 + J2`): the problem is then the principal one ([`PrincipalAxes::problem`], `a`
//! rotated in) and [`BatchCase::axes`] holds the rotation to turn the answers back. Such a line
//! is read by the general reader only (the fast reader declines unknown keys).
//!
//! # Errors
//!
//! Every rejection is a [`BatchLineError`] with a kind (`parse`, `nonpositive_moment`,
//! `moments_not_strictly_ordered`, `not_unit`), the field it is about (`J`, `a`, `b`,
//! `k_beta`, `stability`, `inertia`, or none for a line that is not a JSON object at all) and a
//! non-empty message.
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
//! use resultant_toolkit::gyrostat::{parse_batch_line, BatchField};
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

use super::inertia::{InertiaErrorKind, InertiaTensor, PrincipalAxes};
use super::input::{InputErrorKind, InputOptions, Number, Problem};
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
/// use resultant_toolkit::gyrostat::{read_bounded_line, BatchLine};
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
        let (content, used, done) = match find_newline(chunk) {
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

/// The index of the first `\n` in `bytes`, eight bytes at a time: with `x` a word of `bytes`
/// xor `0x0a` in every byte, `(x - 0x01..01) & !x & 0x80..80` has its lowest set bit in the
/// first zero byte of `x` (the borrow can mark bytes above it, never below).
fn find_newline(bytes: &[u8]) -> Option<usize> {
    const LO: u64 = 0x0101_0101_0101_0101;
    const HI: u64 = 0x8080_8080_8080_8080;
    let mut words = bytes.chunks_exact(8);
    let mut base = 0;
    for w in &mut words {
        let x = u64::from_le_bytes(w.try_into().expect("8 bytes")) ^ (LO * u64::from(b'\n'));
        let found = x.wrapping_sub(LO) & !x & HI;
        if found != 0 {
            return Some(base + (found.trailing_zeros() / 8) as usize);
        }
        base += 8;
    }
    words
        .remainder()
        .iter()
        .position(|&c| c == b'\n')
        .map(|i| base + i)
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
    /// `"inertia"`, the full inertia tensor `[Ixx, Iyy, Izz, Ixy, Ixz, Iyz]` (instead of `"J"`),
    /// or its companion `"allow_nonphysical"`.
    Inertia,
}

impl BatchField {
    /// The JSON key: `"J"`, `"a"`, `"b"`, `"k_beta"`, `"stability"`, `"inertia"`.
    pub fn as_str(self) -> &'static str {
        match self {
            BatchField::Inertia => "inertia",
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
    /// For a line with `"inertia"` (a full tensor, or moments out of order): the rotation from
    /// the user's body axes to the principal axes `problem` is stated in (`None`: the axes are
    /// the user's). The answers are rotated back with it
    /// ([`PrincipalAxes::rotate_solution`]).
    pub axes: Option<PrincipalAxes>,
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

/// The exact value of `"k_beta"` (`0` when absent or `null`) within the size limit.
fn k_beta_of(v: Option<&Number>) -> Result<Rational, String> {
    let q = match v {
        None => Rational::from(0u32),
        Some(Number::Text(s)) => parse_number(s).map_err(|e| e.to_string())?,
        Some(Number::Float(x)) => f64_exact(*x).ok_or_else(|| "not finite".to_string())?,
        Some(Number::Exact(q)) => q.clone(),
    };
    check_size(&q).map_err(|e| e.to_string())?;
    Ok(q)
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

/// `true` when the exact value of the double `x` has at most `BITS_WITHIN` (332) significant
/// bits in its numerator and in its denominator, so that [`check_size`] accepts it; `false`
/// when that needs the exact check (a long denominator, or not finite). Read off the bits of
/// `x = m 2^e` (`m` odd) without building the rational.
fn double_within_size(x: f64) -> bool {
    const BITS_WITHIN: i64 = (MAX_BATCH_NUMBER_DIGITS * 3321928 / 1000000) as i64;
    if x == 0.0 {
        return true;
    }
    let Some((m, e)) = crate::exact::odd_decomposition(x) else {
        return false; // not finite
    };
    let m_bits = 64 - i64::from(m.leading_zeros());
    if e >= 0 {
        // an integer m 2^e with denominator 1
        m_bits + e <= BITS_WITHIN
    } else {
        // m / 2^-e in lowest terms (m odd): 2^-e has 1 - e significant bits
        1 - e <= BITS_WITHIN
    }
}

/// A number over the size limit: which part of its exact value has how many decimal digits
/// (more than [`MAX_BATCH_NUMBER_DIGITS`]). `Display`: `the exact value has a 150-digit
/// numerator; inputs accept at most ...`, preceded by `component i: ` when [`component`] is
/// set.
///
/// [`component`]: NumberSizeError::component
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct NumberSizeError {
    /// The component of the vector (1-based), when the number is one.
    pub component: Option<usize>,
    /// `"numerator"` or `"denominator"`.
    pub part: &'static str,
    /// Its decimal digits (more than [`MAX_BATCH_NUMBER_DIGITS`]).
    pub digits: usize,
}

impl NumberSizeError {
    /// The message without the component prefix.
    fn detail(&self) -> String {
        format!(
            "the exact value has a {}-digit {}; inputs accept at most \
             {MAX_BATCH_NUMBER_DIGITS} digits in each numerator and denominator (the solving \
             time grows quickly with the size of the numbers)",
            self.digits, self.part
        )
    }
}

impl std::fmt::Display for NumberSizeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.component {
            Some(i) => write!(f, "component {i}: {}", self.detail()),
            None => f.write_str(&self.detail()),
        }
    }
}

impl std::error::Error for NumberSizeError {}

/// Checks the size of one exact value against [`MAX_BATCH_NUMBER_DIGITS`].
fn check_size(q: &Rational) -> Result<(), NumberSizeError> {
    for (part, n) in [
        ("numerator", q.numerator_ref()),
        ("denominator", q.denominator_ref()),
    ] {
        if let Some(digits) = too_many_digits(n) {
            return Err(NumberSizeError {
                component: None,
                part,
                digits,
            });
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
/// use resultant_toolkit::gyrostat::{check_number_sizes, Number};
/// let ok = ["1", "2/3", "0.5"].map(|s| Number::Text(s.into()));
/// assert!(check_number_sizes(&ok).is_ok());
/// let big = ["1", &"9".repeat(150), "2"].map(|s| Number::Text(s.to_string()));
/// let err = check_number_sizes(&big).unwrap_err();
/// assert_eq!((err.component, err.part, err.digits), (Some(2), "numerator", 150));
/// assert!(err.to_string().starts_with("component 2: the exact value has a 150-digit numerator"));
/// ```
pub fn check_number_sizes(v: &[Number; 3]) -> Result<(), NumberSizeError> {
    for (i, c) in v.iter().enumerate() {
        let q = match c {
            Number::Text(s) => parse_number(s).ok(),
            Number::Float(x) if double_within_size(*x) => continue,
            Number::Float(x) => f64_exact(*x),
            Number::Exact(q) => Some(q.clone()),
        };
        if let Some(q) = q {
            check_size(&q).map_err(|e| NumberSizeError {
                component: Some(i + 1),
                ..e
            })?;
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
    let raw = match fast::parse(text) {
        Some(raw) => raw,
        None => {
            let obj = json_object_of(text)?;
            if obj.get("inertia").is_some_and(|v| !v.is_null()) {
                return inertia_line(&obj, options);
            }
            raw_line_from(&obj)?
        }
    };
    validate(raw, options)
}

/// A line with `"inertia": [Ixx, Iyy, Izz, Ixy, Ixz, Iyz]` instead of `"J"` (the general
/// reader only): the tensor's principal axes ([`InertiaTensor::principal`]), the problem in
/// them ([`PrincipalAxes::problem`]: `a` rotated in, `b` unchanged) and the rotation back
/// ([`BatchCase::axes`]). `"allow_nonphysical": true` accepts a tensor with
/// `J3 > J1 + J2`. Errors name the field `inertia` (or `a`, `b`, `k_beta`, `stability`), with
/// the kinds of the other lines: `parse`, and `nonpositive_moment` for a tensor that is not
/// positive definite.
fn inertia_line(obj: &Value, options: InputOptions) -> Result<BatchCase, BatchLineError> {
    let id = obj.get("id").cloned().unwrap_or(Value::Null);
    let fail = |kind: InputErrorKind, field: BatchField, message: String| BatchLineError {
        id: id.clone(),
        kind,
        field: Some(field),
        message,
    };
    let parse = |m: String| fail(InputErrorKind::Parse, BatchField::Inertia, m);
    if obj.get("J").is_some_and(|v| !v.is_null()) {
        return Err(parse(
            "give \"J\" (principal moments) or \"inertia\" (the full tensor), not both".into(),
        ));
    }
    let arr = obj["inertia"].as_array().ok_or_else(|| {
        parse("\"inertia\" must be an array of six numbers [Ixx, Iyy, Izz, Ixy, Ixz, Iyz]".into())
    })?;
    if arr.len() != 6 {
        return Err(parse(format!(
            "\"inertia\" must have six components [Ixx, Iyy, Izz, Ixy, Ixz, Iyz], it has {}",
            arr.len()
        )));
    }
    let mut c = Vec::with_capacity(6);
    for (i, v) in arr.iter().enumerate() {
        c.push(number_of(v).map_err(|m| parse(format!("component {}: {m}", i + 1)))?);
    }
    for (half, three) in c.chunks(3).enumerate() {
        let three: [Number; 3] = std::array::from_fn(|i| three[i].clone());
        check_number_sizes(&three).map_err(|e| {
            // renumber the component to the tensor's
            parse(
                NumberSizeError {
                    component: e.component.map(|n| n + 3 * half),
                    ..e
                }
                .to_string(),
            )
        })?;
    }
    let allow = match obj.get("allow_nonphysical") {
        None | Some(Value::Null) => false,
        Some(Value::Bool(b)) => *b,
        Some(other) => {
            return Err(parse(format!(
                "\"allow_nonphysical\" must be true, false or null, got {other}"
            )))
        }
    };
    let inertia_fail = |e: super::inertia::InertiaError| {
        let kind = match e.kind {
            InertiaErrorKind::NotPositiveDefinite => InputErrorKind::NonpositiveMoment,
            InertiaErrorKind::Parse | InertiaErrorKind::TriangleInequality => InputErrorKind::Parse,
        };
        let message = if e.kind == InertiaErrorKind::TriangleInequality {
            e.message.replace(
                "(--allow-nonphysical)",
                "(\"allow_nonphysical\": true on the line)",
            )
        } else {
            e.message
        };
        fail(kind, BatchField::Inertia, message)
    };
    let tensor =
        InertiaTensor::from_numbers(c.try_into().expect("6 components")).map_err(inertia_fail)?;
    tensor.check_physical(allow).map_err(inertia_fail)?;
    let axes = tensor.principal().map_err(inertia_fail)?;
    // the rest of the line as any other line ("J" replaced by the principal moments)
    let mut rest = obj.clone();
    rest["J"] = Value::Array(
        axes.moments()
            .iter()
            .map(|m| Value::String(m.to_string()))
            .collect(),
    );
    let raw = raw_line_from(&rest)?;
    for (field, v) in [(BatchField::A, &raw.a), (BatchField::B, &raw.b)] {
        check_number_sizes(v).map_err(|e| fail(InputErrorKind::Parse, field, e.to_string()))?;
    }
    let problem = axes
        .problem(raw.a, raw.b, options)
        .map_err(|e| fail(e.kind, e.field.into(), e.message))?;
    check_replacements(&problem, &id)?;
    Ok(BatchCase {
        id,
        problem,
        k_beta: raw.k_beta,
        stability: raw.stability,
        axes: (!axes.is_identity()).then_some(axes),
    })
}

/// A batch line's JSON content, before validation: what [`fast::parse`] (the common shape)
/// and [`raw_line_of`] (any JSON) both produce. Everything after it is one code path.
#[derive(Debug, Clone, PartialEq)]
struct RawLine {
    id: Value,
    j: [Number; 3],
    a: [Number; 3],
    b: [Number; 3],
    /// The exact value of `"k_beta"`, its size checked.
    k_beta: Rational,
    stability: bool,
}

/// The general reader of a batch line: any JSON through [`serde_json::Value`], with every
/// structural error of the line (the checks of [`parse_batch_line`] up to `"stability"`,
/// `k_beta`'s value and size included: they come before `"stability"`).
#[cfg_attr(not(test), allow(dead_code))]
fn raw_line_of(text: &str) -> Result<RawLine, BatchLineError> {
    raw_line_from(&json_object_of(text)?)
}

/// The line as a JSON object, or the error of a line that is not one.
fn json_object_of(text: &str) -> Result<Value, BatchLineError> {
    match serde_json::from_str(text) {
        Ok(v @ Value::Object(_)) => Ok(v),
        Ok(_) => Err(BatchLineError::line(
            "a batch line must be a JSON object".into(),
        )),
        Err(e) => Err(BatchLineError::line(format!("malformed JSON: {e}"))),
    }
}

/// [`raw_line_of`] of a line already read as a JSON object.
fn raw_line_from(obj: &Value) -> Result<RawLine, BatchLineError> {
    let id = obj.get("id").cloned().unwrap_or(Value::Null);
    let fail = |field: BatchField, message: String| BatchLineError {
        id: id.clone(),
        kind: InputErrorKind::Parse,
        field: Some(field),
        message,
    };
    let parse_fail = |(field, message): (BatchField, String)| fail(field, message);
    let j = vector_of(obj, BatchField::J).map_err(parse_fail)?;
    let a = vector_of(obj, BatchField::A).map_err(parse_fail)?;
    let b = vector_of(obj, BatchField::B).map_err(parse_fail)?;
    let k_beta = match obj.get("k_beta") {
        None | Some(Value::Null) => None,
        Some(v) => Some(number_of(v).map_err(|m| fail(BatchField::KBeta, m))?),
    };
    let k_beta = k_beta_of(k_beta.as_ref()).map_err(|m| fail(BatchField::KBeta, m))?;
    let stability = match obj.get("stability") {
        None | Some(Value::Null) => false,
        Some(Value::Bool(b)) => *b,
        Some(other) => {
            return Err(fail(
                BatchField::Stability,
                format!("\"stability\" must be true, false or null, got {other}"),
            ))
        }
    };
    Ok(RawLine {
        id,
        j,
        a,
        b,
        k_beta,
        stability,
    })
}

/// The checks of [`parse_batch_line`] after the line's structure and `k_beta`: the sizes of
/// `J`, `a`, `b`, [`Problem::from_numbers`], and the size of a `normalize`
/// replacement.
fn validate(raw: RawLine, options: InputOptions) -> Result<BatchCase, BatchLineError> {
    let RawLine {
        id,
        j,
        a,
        b,
        k_beta,
        stability,
    } = raw;
    let fail = |kind: InputErrorKind, field: BatchField, message: String| BatchLineError {
        id: id.clone(),
        kind,
        field: Some(field),
        message,
    };
    for (field, v) in [
        (BatchField::J, &j),
        (BatchField::A, &a),
        (BatchField::B, &b),
    ] {
        check_number_sizes(v).map_err(|e| fail(InputErrorKind::Parse, field, e.to_string()))?;
    }
    let problem = Problem::from_numbers(j, a, b, options)
        .map_err(|e| fail(e.kind, e.field.into(), e.message))?;
    check_replacements(&problem, &id)?;
    Ok(BatchCase {
        id,
        problem,
        k_beta,
        stability,
        axes: None,
    })
}

/// `normalize` can replace a vector by one with much longer terms (a tiny component turns into
/// a rational with a long denominator): the size limit holds for the values solved too (a
/// `not_unit` error naming the vector).
fn check_replacements(problem: &Problem, id: &Value) -> Result<(), BatchLineError> {
    let normalized = problem.normalized();
    for (field, normalized) in [
        (BatchField::A, normalized[0]),
        (BatchField::B, normalized[1]),
    ] {
        if normalized {
            let v = match field {
                BatchField::A => problem.a(),
                _ => problem.b(),
            };
            for (i, q) in v.iter().enumerate() {
                check_size(q).map_err(|e| {
                    let m =
                        e.to_string()
                            .replacen("the exact value", "its exact unit replacement", 1);
                    BatchLineError {
                        id: id.clone(),
                        kind: InputErrorKind::NotUnit,
                        field: Some(field),
                        message: format!(
                            "{field} is not a unit vector and normalizing it gives long terms: \
                             component {}: {m}; write tiny components as 0 or give {field} \
                             with fewer digits",
                            i + 1
                        ),
                    }
                })?;
            }
        }
    }
    Ok(())
}

/// The fast reader of the common shape of a batch line: one pass over the bytes, no
/// [`Value`] tree, numbers parsed by the standard library's correctly rounded `f64` parser.
///
/// It accepts a subset of JSON and answers `None` for anything else, which then goes to the
/// general reader ([`raw_line_of`]): so a line it accepts has the [`RawLine`] the general
/// reader gives, and every error comes from the general reader (the same messages). The subset:
/// an object with the keys `"id"`, `"J"`, `"a"`, `"b"`, `"k_beta"`, `"stability"` at most once
/// each (any other key, a repeated key or an escape in a key: `None`), JSON whitespace between
/// tokens; `"J"`, `"a"`, `"b"` arrays of exactly three numbers or strings; `"id"` `null`, a string
/// or an integer of at most 18 digits; `"k_beta"` `null`, a number or a string; `"stability"`
/// `true`, `false` or `null`. A string with a backslash or a control character, a number
/// longer than [`MAX_FAST_NUMBER`] characters or whose value is infinite, subnormal or an
/// underflow to zero: `None`.
///
/// Why the values agree: a JSON string without escapes is its bytes; serde_json (with
/// `float_roundtrip`) reads a number to the nearest double, or to a `u64`/`i64` whose
/// conversion `as f64` rounds to nearest too, and `str::parse::<f64>` rounds the same text to
/// nearest: the same double (`tests::fast_numbers_are_serde_json_numbers` checks it on random
/// and on hard texts). The id is echoed through the same [`Value`] (`"x"` and `5`, `-5`
/// serialise back to the bytes read).
mod fast {
    use super::{Number, RawLine};
    use serde_json::Value;

    /// Longest number text the fast reader parses (longer ones go to serde_json).
    pub(super) const MAX_FAST_NUMBER: usize = 40;

    pub(super) struct Cursor<'a> {
        text: &'a str,
        s: &'a [u8],
        i: usize,
    }

    impl<'a> Cursor<'a> {
        pub(super) fn new(text: &'a str) -> Self {
            Cursor {
                text,
                s: text.as_bytes(),
                i: 0,
            }
        }
        /// `true` when only whitespace is left.
        pub(super) fn at_end(&mut self) -> bool {
            self.ws();
            self.i == self.s.len()
        }
        fn ws(&mut self) {
            while let Some(b' ' | b'\t' | b'\n' | b'\r') = self.s.get(self.i) {
                self.i += 1;
            }
        }
        fn peek(&self) -> Option<u8> {
            self.s.get(self.i).copied()
        }
        fn eat(&mut self, c: u8) -> Option<()> {
            self.ws();
            (self.peek() == Some(c)).then(|| self.i += 1)
        }
        fn literal(&mut self, word: &[u8]) -> Option<()> {
            self.s[self.i..]
                .starts_with(word)
                .then(|| self.i += word.len())
        }
        /// The digits from the cursor on; their number.
        fn digits(&mut self) -> usize {
            let from = self.i;
            while self.s.get(self.i).is_some_and(u8::is_ascii_digit) {
                self.i += 1;
            }
            self.i - from
        }
        /// A string without escapes or control characters, the cursor after its closing quote.
        fn string(&mut self) -> Option<&'a str> {
            self.ws();
            if self.peek() != Some(b'"') {
                return None;
            }
            let start = self.i + 1;
            let mut end = start;
            loop {
                match *self.s.get(end)? {
                    b'"' => break,
                    b'\\' | 0..=0x1f => return None,
                    _ => end += 1,
                }
            }
            self.i = end + 1;
            // the quotes are ASCII, so both ends are character boundaries
            self.text.get(start..end)
        }
        /// A JSON number (the grammar `-?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?`); returns
        /// its text and whether it is an integer (no fraction, no exponent).
        fn number(&mut self) -> Option<(&'a str, bool)> {
            self.ws();
            let start = self.i;
            if self.peek() == Some(b'-') {
                self.i += 1;
            }
            match self.peek() {
                Some(b'0') => self.i += 1,
                Some(b'1'..=b'9') => {
                    self.digits();
                }
                _ => return None,
            }
            let mut integer = true;
            if self.peek() == Some(b'.') {
                self.i += 1;
                integer = false;
                if self.digits() == 0 {
                    return None;
                }
            }
            if let Some(b'e' | b'E') = self.peek() {
                self.i += 1;
                integer = false;
                if let Some(b'+' | b'-') = self.peek() {
                    self.i += 1;
                }
                if self.digits() == 0 {
                    return None;
                }
            }
            if self.i - start > MAX_FAST_NUMBER {
                return None;
            }
            // ASCII only between start and i: character boundaries
            Some((self.text.get(start..self.i)?, integer))
        }
        /// A number as serde_json's `as_f64` gives it, or `None` (see the module comment).
        /// The common texts (at most 19 significant digits, a moderate exponent) are read in one
        /// pass by [`decimal_f64`]; the rest go through the grammar check and `str::parse`.
        pub(super) fn float(&mut self) -> Option<f64> {
            self.ws();
            if let Some((x, end)) = decimal_f64(self.s, self.i) {
                self.i = end;
                return Some(x);
            }
            let (text, _) = self.number()?;
            let x: f64 = text.parse().ok()?;
            if x.is_normal() {
                return Some(x);
            }
            // zero only when the text is zero (not an underflow)
            let nonzero_digit = text
                .bytes()
                .take_while(|&c| c != b'e' && c != b'E')
                .any(|c| matches!(c, b'1'..=b'9'));
            (x == 0.0 && !nonzero_digit).then_some(x)
        }
        /// A number or a string, as [`super::number_of`] reads it.
        fn component(&mut self) -> Option<Number> {
            self.ws();
            if self.peek() == Some(b'"') {
                return self.string().map(|s| Number::Text(s.to_string()));
            }
            self.float().map(Number::Float)
        }
        fn vector(&mut self) -> Option<[Number; 3]> {
            self.eat(b'[')?;
            let x = self.component()?;
            self.eat(b',')?;
            let y = self.component()?;
            self.eat(b',')?;
            let z = self.component()?;
            self.eat(b']')?;
            Some([x, y, z])
        }
        fn null(&mut self) -> bool {
            self.ws();
            self.literal(b"null").is_some()
        }
        fn id(&mut self) -> Option<Value> {
            self.ws();
            match self.peek()? {
                b'"' => self.string().map(|s| Value::String(s.to_string())),
                b'n' => self.null().then_some(Value::Null),
                _ => {
                    let (text, integer) = self.number()?;
                    let digits = text.trim_start_matches('-');
                    // "-0" is the double -0.0 for serde_json: left to it
                    if !integer || digits.len() > 18 || text == "-0" {
                        return None;
                    }
                    if text.starts_with('-') {
                        text.parse::<i64>().ok().map(Value::from)
                    } else {
                        text.parse::<u64>().ok().map(Value::from)
                    }
                }
            }
        }
    }

    /// `10^k` for `k <= 38` (`10^38 < 2^128`).
    const POW10: [u128; 39] = {
        let mut t = [1u128; 39];
        let mut k = 1;
        while k < 39 {
            t[k] = t[k - 1] * 10;
            k += 1;
        }
        t
    };

    /// The value of eight ASCII digits read as a little-endian word (the first digit in the
    /// lowest byte), or `None` when a byte is not a digit. A byte is a digit iff its high nibble
    /// is 3 and adding 6 keeps it 3 (no carry out of the low nibble, i.e. low nibble <= 9);
    /// then the digits are combined pairwise (`10 d_i + d_(i+1)` in each 16-bit lane), the
    /// pairs into fours (`100 p + p'`) and the fours into the value (`10^4 f + f'`), each step
    /// one multiply whose partial products do not overlap. Test:
    /// `tests::eight_digits_are_the_bytewise_value`.
    pub(super) fn eight_digits(v: u64) -> Option<u64> {
        const HIGH: u64 = 0xF0F0_F0F0_F0F0_F0F0;
        if (v & HIGH) | (((v.wrapping_add(0x0606_0606_0606_0606)) & HIGH) >> 4)
            != 0x3333_3333_3333_3333
        {
            return None;
        }
        let v = v - 0x3030_3030_3030_3030;
        let v = (v * 10) + (v >> 8);
        let v = ((v & 0x0000_00FF_0000_00FF).wrapping_mul(100 + (1_000_000 << 32))
            + ((v >> 16) & 0x0000_00FF_0000_00FF).wrapping_mul(1 + (10_000 << 32)))
            >> 32;
        Some(v)
    }

    /// The JSON number at `s[i..]` (the grammar of [`Cursor::number`], at most
    /// [`MAX_FAST_NUMBER`] characters) as the double nearest its exact value (ties to even),
    /// and the index after it; `None` (the caller then takes the general route) for a text
    /// outside the grammar, a longer one, a zero, more than 19 significant digits, or an
    /// exponent outside what is handled exactly below.
    ///
    /// The value is `w 10^q` with `w < 10^19 < 2^64` the significant digits. For `q >= 0`,
    /// `w 10^q` is an integer below `2^128` (else `None`) and `as f64` rounds it to nearest.
    /// For `-27 <= q < 0`, `w 10^q = (w 2^t / 5^-q) 2^(-t+q)`: with `w 2^t` in `[2^126, 2^127)`
    /// and `5^-q < 2^63`, the integer quotient `Q` has at least 64 bits, so its last bit lies
    /// below the rounding bit of 53 and `Q | (remainder != 0)` rounds (by `as f64`, to nearest)
    /// exactly as the real quotient does: a tie needs the bits below the rounding bit to be
    /// zero, which the sticky bit rules out unless the division was exact. The scaling by the
    /// power of two is exact: the result is at least `2^63 2^-153`, a normal double. So the
    /// double is the correctly rounded value, the one `str::parse` (and serde_json with
    /// `float_roundtrip`) gives; `tests::fused_decimals_are_str_parse` checks it.
    pub(super) fn decimal_f64(s: &[u8], mut i: usize) -> Option<(f64, usize)> {
        let start = i;
        let negative = s.get(i) == Some(&b'-');
        if negative {
            i += 1;
        }
        let mut w: u64 = 0;
        let mut significant = 0u32;
        match s.get(i) {
            Some(b'0') => i += 1,
            Some(b'1'..=b'9') => {
                while let Some(&c @ b'0'..=b'9') = s.get(i) {
                    significant += 1;
                    if significant > 19 {
                        return None;
                    }
                    w = w * 10 + u64::from(c - b'0');
                    i += 1;
                }
            }
            _ => return None,
        }
        let mut q: i32 = 0;
        if s.get(i) == Some(&b'.') {
            i += 1;
            let from = i;
            // eight digits at a time once past the leading zeros (the long fractions of the
            // printed doubles), then digit by digit
            while w != 0 && significant + 8 <= 19 {
                let Some(eight) = s.get(i..i + 8) else {
                    break;
                };
                let v = u64::from_le_bytes(eight.try_into().expect("eight bytes"));
                let Some(d) = eight_digits(v) else {
                    break;
                };
                w = w * 100_000_000 + d;
                significant += 8;
                q -= 8;
                i += 8;
            }
            while let Some(&c @ b'0'..=b'9') = s.get(i) {
                if w != 0 || c != b'0' {
                    significant += 1;
                    if significant > 19 {
                        return None;
                    }
                    w = w * 10 + u64::from(c - b'0');
                }
                q -= 1;
                i += 1;
            }
            if i == from {
                return None;
            }
        }
        if let Some(b'e' | b'E') = s.get(i) {
            i += 1;
            let minus = match s.get(i) {
                Some(b'-') => {
                    i += 1;
                    true
                }
                Some(b'+') => {
                    i += 1;
                    false
                }
                _ => false,
            };
            let from = i;
            let mut e: i32 = 0;
            while let Some(&c @ b'0'..=b'9') = s.get(i) {
                // saturates far outside the exponents handled here
                e = (e * 10 + i32::from(c - b'0')).min(100_000);
                i += 1;
            }
            if i == from {
                return None;
            }
            q += if minus { -e } else { e };
        }
        if i - start > MAX_FAST_NUMBER || w == 0 {
            return None;
        }
        let x = if q >= 0 {
            let p = *POW10.get(usize::try_from(q).ok()?)?;
            u128::from(w).checked_mul(p)? as f64
        } else {
            let k = q.unsigned_abs();
            if k > 27 {
                return None;
            }
            let five = POW10[k as usize] >> k; // 5^k < 2^63
            let t = 127 - (64 - w.leading_zeros());
            let n = u128::from(w) << t;
            let quotient = n / five;
            let sticky = u128::from(quotient * five != n);
            let y = (quotient | sticky) as f64;
            // 2^-(t + k), t + k <= 153: a normal power of two
            y * f64::from_bits(u64::from(1023 - (t + k)) << 52)
        };
        Some((if negative { -x } else { x }, i))
    }

    /// The common shape of a batch line, or `None` (the general reader decides).
    pub(super) fn parse(text: &str) -> Option<RawLine> {
        let mut c = Cursor::new(text);
        let (mut id, mut j, mut a, mut b, mut k_beta, mut stability) =
            (None, None, None, None, None, None);
        c.eat(b'{')?;
        c.ws();
        if c.peek() != Some(b'}') {
            loop {
                let key = c.string()?;
                c.eat(b':')?;
                let fresh = match key {
                    "id" => id.replace(c.id()?).is_none(),
                    "J" => j.replace(c.vector()?).is_none(),
                    "a" => a.replace(c.vector()?).is_none(),
                    "b" => b.replace(c.vector()?).is_none(),
                    "k_beta" => {
                        c.ws();
                        let v = if c.null() { None } else { Some(c.component()?) };
                        k_beta.replace(v).is_none()
                    }
                    "stability" => {
                        c.ws();
                        let v = if c.literal(b"true").is_some() {
                            true
                        } else if c.literal(b"false").is_some() || c.null() {
                            false
                        } else {
                            return None;
                        };
                        stability.replace(v).is_none()
                    }
                    _ => return None,
                };
                if !fresh {
                    return None;
                }
                c.ws();
                match c.peek()? {
                    b',' => c.i += 1,
                    b'}' => break,
                    _ => return None,
                }
            }
        }
        c.eat(b'}')?;
        if !c.at_end() {
            return None;
        }
        let k_beta = super::k_beta_of(k_beta.flatten().as_ref()).ok()?;
        Some(RawLine {
            id: id.unwrap_or(Value::Null),
            j: j?,
            a: a?,
            b: b?,
            k_beta,
            stability: stability.unwrap_or(false),
        })
    }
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

    /// The fast reader's doubles are serde_json's: random texts (short and long mantissas,
    /// wide exponents, integers past `u64` and `i64`) and hard ones (halfway cases, the
    /// smallest normal, subnormals, overflow), compared bit for bit whenever the fast reader
    /// answers; it declines exactly the texts it documents.
    #[test]
    fn fast_numbers_are_serde_json_numbers() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(41);
        let mut texts: Vec<String> = [
            "0",
            "-0",
            "0.0",
            "-0.0",
            "1",
            "-1",
            "0.1",
            "0.5",
            "1e23",
            "1E23",
            "1e+23",
            "1e-5",
            "9007199254740993",
            "-9007199254740993",
            "18446744073709551615",
            "18446744073709551616",
            "-9223372036854775808",
            "-9223372036854775809",
            "2.2250738585072014e-308",
            "2.2250738585072011e-308",
            "4.9e-324",
            "1e-400",
            "1.7976931348623157e308",
            "1.7976931348623159e308",
            "1e400",
            "0e0",
            "0.000e-999",
            "0.1000000000000000055511151231257827021181583404541015625",
            "8.98846567431158e307",
            "2.4703282292062328e-324",
            "123456789012345678901234567890",
            "1.00000000000000011102230246251565404236316680908203125",
        ]
        .iter()
        .map(|t| t.to_string())
        .collect();
        for _ in 0..20000 {
            let digits: String = (0..rng.random_range(1..26))
                .map(|_| char::from(b'0' + rng.random_range(0..10u8)))
                .collect();
            let int = digits.trim_start_matches('0');
            let int = if int.is_empty() { "0" } else { int };
            let mut t = String::new();
            if rng.random_bool(0.5) {
                t.push('-');
            }
            t.push_str(int);
            if rng.random_bool(0.7) {
                let frac: String = (0..rng.random_range(1..22))
                    .map(|_| char::from(b'0' + rng.random_range(0..10u8)))
                    .collect();
                t.push('.');
                t.push_str(&frac);
            }
            if rng.random_bool(0.5) {
                t.push_str(&format!("e{}", rng.random_range(-330..330)));
            }
            texts.push(t);
        }
        let mut answered = 0;
        for t in &texts {
            let serde: Result<Value, _> = serde_json::from_str(&format!("[{t}]"));
            let mut c = fast::Cursor::new(t);
            let fast = c.float().filter(|_| c.at_end());
            if let Some(x) = fast {
                let y = serde.as_ref().ok().and_then(|v| v[0].as_f64());
                assert_eq!(Some(x.to_bits()), y.map(f64::to_bits), "{t}");
                answered += 1;
            } else if let Ok(v) = &serde {
                // declined: a long text, a subnormal or an underflow
                let y = v[0].as_f64().unwrap();
                assert!(
                    t.len() > fast::MAX_FAST_NUMBER || !y.is_normal(),
                    "{t} declined"
                );
            }
        }
        assert!(answered > 15000, "{answered}");
    }

    /// [`fast::eight_digits`] is the value of eight digits read one by one, and refuses every
    /// word with a byte that is not a digit (each byte value in each position).
    #[test]
    fn eight_digits_are_the_bytewise_value() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(44);
        for _ in 0..20000 {
            let mut b = [0u8; 8];
            for c in &mut b {
                *c = b'0' + rng.random_range(0..10u8);
            }
            let want = b
                .iter()
                .fold(0u64, |acc, &c| acc * 10 + u64::from(c - b'0'));
            assert_eq!(
                fast::eight_digits(u64::from_le_bytes(b)),
                Some(want),
                "{b:?}"
            );
            let at = rng.random_range(0..8);
            for bad in (0..=255u8).filter(|c| !c.is_ascii_digit()) {
                let mut bb = b;
                bb[at] = bad;
                assert_eq!(fast::eight_digits(u64::from_le_bytes(bb)), None, "{bb:?}");
            }
        }
        assert_eq!(
            fast::eight_digits(u64::from_le_bytes(*b"12345678")),
            Some(12345678)
        );
        assert_eq!(
            fast::eight_digits(u64::from_le_bytes(*b"99999999")),
            Some(99999999)
        );
    }

    /// The one-pass decimal reader ([`fast::decimal_f64`]) gives `str::parse`'s double bit for
    /// bit, and its end index is the grammar's: the 17-digit texts of random doubles (as the
    /// batch files print them, and near powers of ten), random digit strings of up to 19
    /// significant digits with exponents across its range, and the texts nearest the
    /// midpoints of neighbouring doubles (cut to 17-19 digits, and one unit above); it answers
    /// on most of them.
    #[test]
    fn fused_decimals_are_str_parse() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(43);
        let mut texts: Vec<String> = Vec::new();
        for _ in 0..30000 {
            let x = f64::from_bits(rng.random::<u64>() >> 2) * 1e-150;
            let x = if rng.random_bool(0.5) { -x } else { x };
            if x.is_normal() {
                texts.push(format!("{x:.16e}"));
            }
            let y: f64 = rng.random_range(-10.0..10.0);
            texts.push(format!("{y:.16e}"));
            texts.push(format!("{y:e}"));
            texts.push(format!("{y}"));
        }
        for _ in 0..30000 {
            let n = rng.random_range(1..20);
            let digits: String = (0..n)
                .map(|_| char::from(b'0' + rng.random_range(0..10u8)))
                .collect();
            let int = digits.trim_start_matches('0');
            let int = if int.is_empty() { "0" } else { int };
            let mut t = String::new();
            if rng.random_bool(0.3) {
                t.push('-');
            }
            t.push_str(int);
            if rng.random_bool(0.6) {
                let frac: String = (0..rng.random_range(1..(21 - n).max(2)))
                    .map(|_| char::from(b'0' + rng.random_range(0..10u8)))
                    .collect();
                t.push('.');
                t.push_str(&frac);
            }
            if rng.random_bool(0.7) {
                let e = rng.random_range(-40..40);
                t.push_str(&format!(
                    "{}{e}",
                    if rng.random_bool(0.5) { "e" } else { "E" }
                ));
            }
            texts.push(t);
        }
        // halfway cases: (2m + 1) 2^(e-1), the midpoint of m 2^e and (m + 1) 2^e, written with
        // its significant digits cut to 17-19 (just below the midpoint unless exact) and with
        // the last kept digit raised by one (just above): the texts where rounding is hardest
        for _ in 0..20000 {
            let m: u128 = rng.random_range((1u128 << 52)..(1u128 << 53));
            let e: i32 = rng.random_range(-40..12);
            // the midpoint is digits 10^-k exactly
            let (digits, k) = if e >= 1 {
                ((2 * m + 1) << (e - 1), 0)
            } else {
                let k = (1 - e) as u32;
                ((2 * m + 1) * 5u128.pow(k), k as i32)
            };
            let digits = digits.to_string();
            for keep in 17..=19usize.min(digits.len()) {
                let cut = &digits[..keep];
                let up = (cut.parse::<u128>().unwrap() + 1).to_string();
                // value = 0.d1 d2 ... 10^(len - k)
                let exp = digits.len() as i32 - k - 1;
                for d in [cut.to_string(), up] {
                    texts.push(format!(
                        "{}.{}e{}",
                        &d[..1],
                        &d[1..],
                        exp + (d.len() - keep) as i32
                    ));
                }
            }
        }
        let mut answered = 0;
        for t in &texts {
            if let Some((x, end)) = fast::decimal_f64(t.as_bytes(), 0) {
                assert_eq!(end, t.len(), "{t}");
                let y: f64 = t.parse().unwrap();
                assert_eq!(x.to_bits(), y.to_bits(), "{t}");
                answered += 1;
            }
            // inside a line, the end is where the number's text stops
            let framed = format!("{t},");
            if let Some((_, end)) = fast::decimal_f64(framed.as_bytes(), 0) {
                assert_eq!(end, t.len(), "{t}");
            }
        }
        assert!(answered > 100_000, "{answered} of {}", texts.len());
    }

    /// The lines of the fuzz corpus (`fuzz/corpus/batch_line`) and variations of the common
    /// shape (key order, whitespace, id, `k_beta` and `stability` forms, repeated and unknown
    /// keys, broken syntax): whenever the fast reader accepts a line, its [`RawLine`] is the
    /// general reader's; and [`parse_batch_line`] gives what the general reader and the
    /// validation give (the same case, or the same error), with and without `normalize`.
    #[test]
    fn fast_and_general_readers_agree() {
        let mut lines: Vec<String> = Vec::new();
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/fuzz/corpus/batch_line");
        for entry in std::fs::read_dir(dir).into_iter().flatten().flatten() {
            let data = std::fs::read(entry.path()).unwrap();
            let mut r = Cursor::new(data);
            while let Some(BatchLine::Text(t)) = read_bounded_line(&mut r, MAX_LINE_BYTES).unwrap()
            {
                lines.push(t);
            }
        }
        let ids = [
            "",
            r#""id": 0, "#,
            r#""id": 17, "#,
            r#""id": -5, "#,
            r#""id": -0, "#,
            r#""id": "w", "#,
            r#""id": "\u00e9", "#,
            r#""id": "é ☃", "#,
            r#""id": null, "#,
            r#""id": 1.5, "#,
            r#""id": 1e3, "#,
            r#""id": [1, 2], "#,
            r#""id": true, "#,
            r#""id": 123456789012345678901, "#,
            r#""id": "a\"b", "#,
        ];
        let vectors = [
            r#""J": [1.2947790695358889e0, 6.5462815599399686e0, 7.7125633111201211e0], "a": [1.9291214751052019e-1, -4.4979742101735287e-1, 8.7204769559297468e-1], "b": [4.5152137716146118e-1, -4.3718507813324115e-1, -7.7781595086745892e-1]"#,
            r#""J": ["1", "2", "3"], "a": ["2/7", "3/7", "6/7"], "b": ["1/9", "4/9", "8/9"]"#,
            r#""b":[0.6,0.8,0],"a":[0,0.6,0.8],"J":[1,2,3]"#,
            r#""J": [1, 2, 3], "a": [0.6, 0.8, 0.0], "b": ["1/9", "4/9", "8/9"]"#,
            r#""J": [2, 1, 3], "a": [0.6, 0.8, 0.0], "b": ["1/9", "4/9", "8/9"]"#,
            r#""J": [1, 2, 3], "a": [1, 1, 0], "b": ["1/9", "4/9", "8/9"]"#,
            r#""J": [1, 2, 3], "a": [0.6, 0.8, 1e-7], "b": [1e-90, 0.8, 0.6]"#,
            r#""J": [1, 2, 3], "a": [0.6, 0.8, 1e-400], "b": [0, 0.8, 0.6]"#,
            r#""J": [1, 2, 3], "a": [0.6, 0.8, 1e400], "b": [0, 0.8, 0.6]"#,
            r#""J": [1, 2, 3], "a": [0.6, 0.8, 01], "b": [0, 0.8, 0.6]"#,
            r#""J": [1, 2, 3], "a": [0.6, 0.8], "b": [0, 0.8, 0.6]"#,
            r#""J": [1, 2, 3], "a": [0.6, 0.8, 0, 0], "b": [0, 0.8, 0.6]"#,
            r#""J": [1, 2, 3], "a": [0.6, 0.8, null], "b": [0, 0.8, 0.6]"#,
            r#""J": [1, 2, "x"], "a": [0.6, 0.8, 0], "b": [0, 0.8, 0.6]"#,
            r#""J": [1, 2, 3], "a": ["0.6", "0.8", "0"], "b": [0, "0.8", 0.6], "J": [1, 2, 4]"#,
            r#""J": [1, 2, 3], "a": [0.6, 0.8, 0], "b": [0, 0.8, 0.6], "other": {"x": [1]}"#,
            r#""J": [1, 2, 3], "a": [0.6, 0.8, 0], "b": [0, 0.8, 0.6],"#,
            r#""J": [1, 2, 3], "a": [0.6, 0.8, 0]"#,
            r#""J": [1, 2, 3], "a": [0.6, 0.8, 0], "b": [0, 0.8, 0.6]} x"#,
            "\"J\"\t:\r\n[ 1 ,2 , 3 ] , \"a\" : [0.6,0.8,0], \"b\":[ 0 , 0.8 , 0.6 ] ",
        ];
        let tails = [
            "",
            r#", "k_beta": 0.5"#,
            r#", "k_beta": "1/3""#,
            r#", "k_beta": null"#,
            r#", "k_beta": true"#,
            r#", "k_beta": "x""#,
            r#", "k_beta": 1e-300"#,
            r#", "stability": true"#,
            r#", "stability": false"#,
            r#", "stability": null"#,
            r#", "stability": 1"#,
            r#", "k_beta": "x", "stability": 1"#,
            r#", "stability": true, "k_beta": -2"#,
        ];
        for id in ids {
            for v in vectors {
                for tail in tails {
                    lines.push(format!("{{{id}{v}{tail}}}"));
                }
            }
        }
        lines.extend(["", " ", "{}", "[]", "{", "null", "{\"J\"}"].map(String::from));
        let mut fast_lines = 0;
        for line in &lines {
            let general = raw_line_of(line);
            if let Some(raw) = fast::parse(line) {
                fast_lines += 1;
                assert_eq!(Ok(&raw), general.as_ref(), "{line}");
            }
            for normalize in [false, true] {
                let opts = InputOptions { normalize };
                let twin = general.clone().and_then(|raw| validate(raw, opts));
                assert_eq!(parse_batch_line(line, opts), twin, "{line}");
            }
        }
        assert!(fast_lines > 500, "{fast_lines} of {} lines", lines.len());
    }

    /// The word-at-a-time search against the byte-by-byte one, on random bytes rich in `\n`,
    /// `\x0b`, `\t` and high bytes (the neighbours the borrow could confuse).
    #[test]
    fn newline_search_is_the_bytewise_search() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        for _ in 0..20000 {
            let len = rng.random_range(0..40);
            let mut bytes = Vec::with_capacity(len);
            for _ in 0..len {
                let c = [b'\n', 0x0b, 0x09, 0x8a, 0xff, 0x00, b'a'][rng.random_range(0..7)];
                bytes.push(if rng.random_bool(0.8) { c.max(0x0b) } else { c });
            }
            assert_eq!(
                find_newline(&bytes),
                bytes.iter().position(|&c| c == b'\n'),
                "{bytes:?}"
            );
        }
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
