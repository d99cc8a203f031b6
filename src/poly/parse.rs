//! Parsing polynomials typed by a user (or printed by [`MPoly::to_text`]).
//!
//! # Syntax
//!
//! ```text
//! sum     := product (('+' | '-') product)*
//! product := unary (('*' | '/') unary)*
//! unary   := ('+' | '-')* power
//! power   := atom ('^' exponent)?
//! atom    := number | identifier | '(' sum ')'
//! ```
//!
//! - numbers: integers `12`, decimals `0.25` (exact: 1/4), scientific `1e-9` (exact), read by
//!   [`parse_number`]; a fraction is written with the division operator, `3/7`;
//! - identifiers `[A-Za-z_][A-Za-z0-9_]*` are variables (any names);
//! - `exponent` is a non-negative integer literal; `-x^2` is `-(x^2)`, `2/3^2` is `2/9`;
//!   `x^2^3` must be parenthesised;
//! - `/` divides by a nonzero *constant* (an expression without variables);
//! - juxtaposition is **not** multiplication: `2x` and `x y` are errors (write `2*x`);
//! - spaces and tabs anywhere between tokens.
//!
//! Every error is a [`PolyParseError`] with the 1-based column (in characters) and what was
//! expected there.
//!
//! # Limits
//!
//! Checked *before* the work is done, so that `(x+1)^100000` or `(a+b+c+d+e)^900` fail at once:
//!
//! | limit | value |
//! |---|---|
//! | degree in each variable, of every intermediate result | [`MAX_PARSE_DEGREE`] = 1000 |
//! | size of a coefficient (numerator or denominator) | [`MAX_COEFF_DIGITS`] = 10^5 decimal digits |
//! | term products in one multiplication | [`MAX_PRODUCT_WORK`] = 10^7 |
//! | term products in one parse, all multiplications together | [`MAX_TOTAL_WORK`] = 5 * 10^7 |
//! | input length | [`MAX_INPUT_CHARS`] = 10^7 characters |
//! | nesting of parentheses | [`MAX_NESTING`] = 256 |

use super::dense_z::{QPoly, ZPoly};
use super::multi::{is_valid_variable_name, MPoly, MPolyError};
use crate::exact::traits::Pow;
use crate::exact::traits::SignificantBits;
use crate::exact::{parse_number, Integer, NumberError, Rational};
use std::str::FromStr;
use thiserror::Error;

/// Largest degree in any one variable of a parsed polynomial (and of every intermediate result).
pub const MAX_PARSE_DEGREE: u32 = 1000;
/// Largest number of decimal digits of a numerator or denominator of a parsed coefficient.
pub const MAX_COEFF_DIGITS: u64 = 100_000;
/// [`MAX_COEFF_DIGITS`] in bits: `ceil(10^5 log2 10)`.
const MAX_COEFF_BITS: u64 = 332_193;
/// Largest number of term-by-term products one multiplication in a parse may need.
pub const MAX_PRODUCT_WORK: u64 = 10_000_000;
/// Largest number of term-by-term products all multiplications of one parse may need together.
pub const MAX_TOTAL_WORK: u64 = 50_000_000;
/// Longest accepted input, in characters.
pub const MAX_INPUT_CHARS: usize = 10_000_000;
/// Deepest accepted nesting of parentheses.
pub const MAX_NESTING: usize = 256;

/// Why a string is not an acceptable polynomial. Every variant with a `column` gives the
/// 1-based position (in characters) of the offending token.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum PolyParseError {
    /// The token at `column` is not what the grammar allows there.
    #[error("column {column}: expected {expected}, found {found}")]
    Syntax {
        /// 1-based column.
        column: usize,
        /// What was expected.
        expected: String,
        /// What was found.
        found: String,
    },
    /// A number token is not a valid exact number (or is too long).
    #[error("column {column}: bad number: {source}")]
    Number {
        /// 1-based column of the number.
        column: usize,
        /// The number parser's error.
        source: NumberError,
    },
    /// An intermediate result would have a degree above [`MAX_PARSE_DEGREE`] in a variable.
    #[error("column {column}: the degree in {var} would be {degree}, the limit is {limit}")]
    DegreeTooLarge {
        /// 1-based column of the operator.
        column: usize,
        /// The variable.
        var: String,
        /// The degree it would have.
        degree: u64,
        /// [`MAX_PARSE_DEGREE`].
        limit: u32,
    },
    /// A coefficient would have more than [`MAX_COEFF_DIGITS`] digits.
    #[error(
        "column {column}: a coefficient would have about {digits} digits, the limit is {limit}"
    )]
    CoefficientTooLarge {
        /// 1-based column of the operator or number.
        column: usize,
        /// Its estimated number of decimal digits.
        digits: u64,
        /// [`MAX_COEFF_DIGITS`].
        limit: u64,
    },
    /// A multiplication (or all of them together) would need too many term products.
    #[error("column {column}: the expansion needs {work} term products, the limit is {limit}")]
    TooMuchWork {
        /// 1-based column of the operator.
        column: usize,
        /// Term products needed.
        work: u64,
        /// [`MAX_PRODUCT_WORK`] or [`MAX_TOTAL_WORK`].
        limit: u64,
    },
    /// The input is longer than [`MAX_INPUT_CHARS`].
    #[error("input too long: {len} characters, the limit is {limit}")]
    InputTooLong {
        /// Its length.
        len: usize,
        /// [`MAX_INPUT_CHARS`].
        limit: usize,
    },
    /// Parentheses nested deeper than [`MAX_NESTING`].
    #[error("column {column}: parentheses nested deeper than {limit}")]
    NestingTooDeep {
        /// 1-based column of the opening parenthesis.
        column: usize,
        /// [`MAX_NESTING`].
        limit: usize,
    },
    /// Division by zero.
    #[error("column {column}: division by zero")]
    DivisionByZero {
        /// 1-based column of the `/`.
        column: usize,
    },
    /// Division by an expression that contains a variable.
    #[error("column {column}: only division by a nonzero constant is supported, the divisor contains {var}")]
    NonConstantDivisor {
        /// 1-based column of the `/`.
        column: usize,
        /// A variable of the divisor.
        var: String,
    },
    /// A univariate polynomial was asked for and another variable occurs.
    #[error("the polynomial contains the variable {found}; only {expected} is allowed here")]
    UnexpectedVariable {
        /// The variable that is not allowed.
        found: String,
        /// The requested variable.
        expected: String,
    },
    /// The requested variable name is not an identifier.
    #[error("invalid variable name {name:?}: expected an identifier [A-Za-z_][A-Za-z0-9_]*")]
    InvalidVariable {
        /// The name as given.
        name: String,
    },
    /// A polynomial over Z was asked for and a coefficient is not an integer.
    #[error("the coefficient {coeff} of {var}^{degree} is not an integer")]
    NonIntegerCoefficient {
        /// The coefficient, `p/q`.
        coeff: String,
        /// The variable.
        var: String,
        /// The power whose coefficient it is.
        degree: usize,
    },
}

impl PolyParseError {
    /// The 1-based column of the error, if it has one.
    pub fn column(&self) -> Option<usize> {
        use PolyParseError::*;
        match self {
            Syntax { column, .. }
            | Number { column, .. }
            | DegreeTooLarge { column, .. }
            | CoefficientTooLarge { column, .. }
            | TooMuchWork { column, .. }
            | NestingTooDeep { column, .. }
            | DivisionByZero { column }
            | NonConstantDivisor { column, .. } => Some(*column),
            _ => None,
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Num(String),
    Ident(String),
    Plus,
    Minus,
    Star,
    Slash,
    Caret,
    LParen,
    RParen,
    End,
}

impl Tok {
    fn describe(&self) -> String {
        match self {
            Tok::Num(s) => format!("the number {}", shorten(s)),
            Tok::Ident(s) => format!("the variable {}", shorten(s)),
            Tok::Plus => "'+'".into(),
            Tok::Minus => "'-'".into(),
            Tok::Star => "'*'".into(),
            Tok::Slash => "'/'".into(),
            Tok::Caret => "'^'".into(),
            Tok::LParen => "'('".into(),
            Tok::RParen => "')'".into(),
            Tok::End => "the end of the input".into(),
        }
    }
}

fn shorten(s: &str) -> String {
    if s.chars().count() <= 30 {
        s.to_string()
    } else {
        format!("{}...", s.chars().take(30).collect::<String>())
    }
}

fn lex(input: &str) -> Result<Vec<(Tok, usize)>, PolyParseError> {
    let chars: Vec<char> = input.chars().collect();
    let mut toks = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let col = i + 1;
        if c == ' ' || c == '\t' || c == '\n' || c == '\r' {
            i += 1;
            continue;
        }
        let single = match c {
            '+' => Some(Tok::Plus),
            '-' => Some(Tok::Minus),
            '*' => Some(Tok::Star),
            '/' => Some(Tok::Slash),
            '^' => Some(Tok::Caret),
            '(' => Some(Tok::LParen),
            ')' => Some(Tok::RParen),
            _ => None,
        };
        if let Some(t) = single {
            toks.push((t, col));
            i += 1;
            continue;
        }
        if c.is_ascii_digit() || (c == '.' && chars.get(i + 1).is_some_and(|d| d.is_ascii_digit()))
        {
            let start = i;
            while i < chars.len() && chars[i].is_ascii_digit() {
                i += 1;
            }
            if i < chars.len() && chars[i] == '.' {
                i += 1;
                while i < chars.len() && chars[i].is_ascii_digit() {
                    i += 1;
                }
            }
            // An exponent only when digits follow (`2e3`, `1e-9`); otherwise `e` starts an
            // identifier and the parser reports the juxtaposition.
            if i < chars.len() && (chars[i] == 'e' || chars[i] == 'E') {
                let mut j = i + 1;
                if j < chars.len() && (chars[j] == '+' || chars[j] == '-') {
                    j += 1;
                }
                if j < chars.len() && chars[j].is_ascii_digit() {
                    i = j;
                    while i < chars.len() && chars[i].is_ascii_digit() {
                        i += 1;
                    }
                }
            }
            toks.push((Tok::Num(chars[start..i].iter().collect()), col));
            continue;
        }
        if c.is_ascii_alphabetic() || c == '_' {
            let start = i;
            while i < chars.len() && (chars[i].is_ascii_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            toks.push((Tok::Ident(chars[start..i].iter().collect()), col));
            continue;
        }
        return Err(PolyParseError::Syntax {
            column: col,
            expected: "a number, a variable, an operator (+ - * / ^) or a parenthesis".into(),
            found: format!("the character {c:?}"),
        });
    }
    toks.push((Tok::End, chars.len() + 1));
    Ok(toks)
}

struct Parser {
    toks: Vec<(Tok, usize)>,
    pos: usize,
    depth: usize,
    work: u64,
}

const OPERAND: &str = "a number, a variable, '(' or a sign";

fn digits_of_bits(bits: u64) -> u64 {
    // log10(2) = 0.30103; in u128, since `bits` may be a saturated u64::MAX estimate
    (u128::from(bits) * 30103 / 100000) as u64 + 1
}

impl Parser {
    fn peek(&self) -> &Tok {
        &self.toks[self.pos].0
    }
    fn col(&self) -> usize {
        self.toks[self.pos].1
    }
    fn bump(&mut self) -> (Tok, usize) {
        let t = self.toks[self.pos].clone();
        if self.pos + 1 < self.toks.len() {
            self.pos += 1;
        }
        t
    }
    fn syntax(&self, expected: &str) -> PolyParseError {
        PolyParseError::Syntax {
            column: self.col(),
            expected: expected.to_string(),
            found: self.peek().describe(),
        }
    }

    fn check_coeffs(p: &MPoly, column: usize) -> Result<(), PolyParseError> {
        let bits = p.max_coeff_bits();
        if bits > MAX_COEFF_BITS {
            return Err(PolyParseError::CoefficientTooLarge {
                column,
                digits: digits_of_bits(bits),
                limit: MAX_COEFF_DIGITS,
            });
        }
        Ok(())
    }

    fn check_degrees(
        a: &MPoly,
        b: &MPoly,
        times_b: u64,
        column: usize,
    ) -> Result<(), PolyParseError> {
        // deg_v(a) + times_b * deg_v(b) for every variable v of either operand.
        for v in a.vars().iter().chain(b.vars()) {
            let d = a.degree_in(v).unwrap_or(0) as u64
                + times_b.saturating_mul(b.degree_in(v).unwrap_or(0) as u64);
            if d > MAX_PARSE_DEGREE as u64 {
                return Err(PolyParseError::DegreeTooLarge {
                    column,
                    var: v.clone(),
                    degree: d,
                    limit: MAX_PARSE_DEGREE,
                });
            }
        }
        Ok(())
    }

    fn mul(&mut self, a: &MPoly, b: &MPoly, column: usize) -> Result<MPoly, PolyParseError> {
        Self::check_degrees(a, b, 1, column)?;
        let work = (a.term_count() as u64) * (b.term_count() as u64);
        if work > MAX_PRODUCT_WORK {
            return Err(PolyParseError::TooMuchWork {
                column,
                work,
                limit: MAX_PRODUCT_WORK,
            });
        }
        self.work += work;
        if self.work > MAX_TOTAL_WORK {
            return Err(PolyParseError::TooMuchWork {
                column,
                work: self.work,
                limit: MAX_TOTAL_WORK,
            });
        }
        let bits = a.max_coeff_bits() + b.max_coeff_bits();
        if bits > MAX_COEFF_BITS + 64 {
            return Err(PolyParseError::CoefficientTooLarge {
                column,
                digits: digits_of_bits(bits),
                limit: MAX_COEFF_DIGITS,
            });
        }
        let p = a.checked_mul(b).map_err(|e| internal_overflow(e, column))?;
        Self::check_coeffs(&p, column)?;
        Ok(p)
    }

    fn pow(&mut self, base: &MPoly, e: u64, column: usize) -> Result<MPoly, PolyParseError> {
        if e == 0 {
            return Ok(MPoly::one());
        }
        if e == 1 || base.is_zero() {
            return Ok(base.clone());
        }
        Self::check_degrees(&MPoly::zero(), base, e, column)?;
        // The leading coefficient of base^e is lc^e: its size is known before computing.
        if let Some(t) = base.leading_term() {
            let c = t.coeff();
            let nb = c.numerator_ref().significant_bits().saturating_sub(1);
            let db = c.denominator_ref().significant_bits().saturating_sub(1);
            let bits = nb.max(db).saturating_mul(e);
            if bits > MAX_COEFF_BITS {
                return Err(PolyParseError::CoefficientTooLarge {
                    column,
                    digits: digits_of_bits(bits),
                    limit: MAX_COEFF_DIGITS,
                });
            }
        }
        if let Some(c) = base.constant_value() {
            // A constant: e may be large when c = +-1 or the size check above passed.
            let v: Rational = Pow::pow(&c, e);
            let p = MPoly::constant(v);
            Self::check_coeffs(&p, column)?;
            return Ok(p);
        }
        if base.term_count() == 2 {
            if let Some(p) = self.binomial_power(base, e) {
                return Ok(p);
            }
        }
        self.squared_power(base, e, column)
    }

    /// `base^e` (`e >= 1`) by repeated squaring with every multiplication checked.
    fn squared_power(
        &mut self,
        base: &MPoly,
        e: u64,
        column: usize,
    ) -> Result<MPoly, PolyParseError> {
        let mut acc: Option<MPoly> = None;
        let mut b = base.clone();
        let mut k = e;
        loop {
            if k & 1 == 1 {
                acc = Some(match acc {
                    None => b.clone(),
                    Some(a) => self.mul(&a, &b, column)?,
                });
            }
            k >>= 1;
            if k == 0 {
                break;
            }
            b = self.mul(&b.clone(), &b, column)?;
        }
        Ok(acc.expect("e >= 1"))
    }

    /// `base^e` for a two-term `base` by the binomial theorem, with exactly the work the
    /// repeated squaring of [`Parser::pow`] would have charged; `None` (nothing charged) if any
    /// of that squaring's checks could fire, so that the caller's squaring reproduces its error.
    ///
    /// The squaring multiplies powers `base^i * base^j`; for two terms `base^i` has exactly
    /// `i + 1` terms (distinct monomials, nonzero coefficients), so each product's work
    /// `(i + 1)(j + 1)` is known exactly. Its coefficients `C(i, s) c1^s c2^(i-s)` have
    /// numerators and denominators of at most `i (1 + b)` bits (`b` = `base`'s
    /// `max_coeff_bits`, `C(i, s) < 2^i`), so when these bounds pass the size checks the actual
    /// sizes do. The degree checks of the products are implied by the one `pow` already made on
    /// `e * deg(base)`.
    fn binomial_power(&mut self, base: &MPoly, e: u64) -> Option<MPoly> {
        let per = base.max_coeff_bits().checked_add(1)?;
        let bound = |i: u64| i.checked_mul(per);
        let mut work = self.work;
        let mut step = |i: u64, j: u64| -> Option<()> {
            let w = (i + 1).checked_mul(j + 1)?;
            if w > MAX_PRODUCT_WORK {
                return None;
            }
            work = work.checked_add(w)?;
            if work > MAX_TOTAL_WORK
                || bound(i)?.checked_add(bound(j)?)? > MAX_COEFF_BITS + 64
                || bound(i + j)? > MAX_COEFF_BITS
            {
                return None;
            }
            Some(())
        };
        // The exponents of the operands of the squaring below, in its order.
        let (mut acc, mut b, mut k) = (0u64, 1u64, e);
        loop {
            if k & 1 == 1 {
                if acc > 0 {
                    step(acc, b)?;
                }
                acc += b;
            }
            k >>= 1;
            if k == 0 {
                break;
            }
            step(b, b)?;
            b *= 2;
        }
        let p = base.binomial_power(e)?;
        self.work = work;
        Some(p)
    }

    fn sum(&mut self) -> Result<MPoly, PolyParseError> {
        let start_col = self.col();
        let mut parts = vec![self.product()?];
        loop {
            let neg = match self.peek() {
                Tok::Plus => false,
                Tok::Minus => true,
                _ => break,
            };
            self.bump();
            let p = self.product()?;
            parts.push(if neg { p.neg() } else { p });
        }
        let s = MPoly::sum(&parts);
        Self::check_coeffs(&s, start_col)?;
        Ok(s)
    }

    fn product(&mut self) -> Result<MPoly, PolyParseError> {
        let mut acc = self.unary()?;
        while matches!(self.peek(), Tok::Star | Tok::Slash) {
            let (op, col) = self.bump();
            let rhs = self.unary()?;
            if op == Tok::Star {
                acc = self.mul(&acc, &rhs, col)?;
            } else {
                let Some(c) = rhs.constant_value() else {
                    let var = rhs.occurring_vars()[0].to_string();
                    return Err(PolyParseError::NonConstantDivisor { column: col, var });
                };
                if c == 0u32 {
                    return Err(PolyParseError::DivisionByZero { column: col });
                }
                acc = acc.div_scalar(&c).expect("nonzero divisor");
                Self::check_coeffs(&acc, col)?;
            }
        }
        Ok(acc)
    }

    fn unary(&mut self) -> Result<MPoly, PolyParseError> {
        let mut neg = false;
        loop {
            match self.peek() {
                Tok::Minus => neg = !neg,
                Tok::Plus => {}
                _ => break,
            }
            self.bump();
        }
        let p = self.power()?;
        Ok(if neg { p.neg() } else { p })
    }

    fn power(&mut self) -> Result<MPoly, PolyParseError> {
        let base = self.atom()?;
        if *self.peek() != Tok::Caret {
            return self.after_operand(base);
        }
        let (_, caret_col) = self.bump();
        let e = match self.peek().clone() {
            Tok::Num(s) if s.chars().all(|c| c.is_ascii_digit()) => {
                self.bump();
                let t = s.trim_start_matches('0');
                if t.len() > 19 {
                    u64::MAX
                } else if t.is_empty() {
                    0
                } else {
                    t.parse::<u64>().unwrap_or(u64::MAX)
                }
            }
            _ => return Err(self.syntax("a non-negative integer exponent")),
        };
        let p = self.pow(&base, e, caret_col)?;
        if *self.peek() == Tok::Caret {
            return Err(self.syntax(
                "an operator other than '^' (write (x^a)^b: repeated powers need parentheses)",
            ));
        }
        self.after_operand(p)
    }

    /// After a complete operand only an operator, ')' or the end may follow.
    fn after_operand(&self, p: MPoly) -> Result<MPoly, PolyParseError> {
        match self.peek() {
            Tok::Num(_) | Tok::Ident(_) | Tok::LParen => Err(self.syntax(
                "an operator (+ - * / ^), ')' or the end of the input \
                 (juxtaposition is not multiplication: write '*')",
            )),
            _ => Ok(p),
        }
    }

    fn atom(&mut self) -> Result<MPoly, PolyParseError> {
        let col = self.col();
        match self.peek().clone() {
            Tok::Num(s) => {
                self.bump();
                let v = parse_number(&s).map_err(|source| PolyParseError::Number {
                    column: col,
                    source: shift_number_error(source, col),
                })?;
                let p = MPoly::constant(v);
                Self::check_coeffs(&p, col)?;
                Ok(p)
            }
            Tok::Ident(s) => {
                self.bump();
                MPoly::var(&s).map_err(|e| internal_overflow(e, col))
            }
            Tok::LParen => {
                self.bump();
                self.depth += 1;
                if self.depth > MAX_NESTING {
                    return Err(PolyParseError::NestingTooDeep {
                        column: col,
                        limit: MAX_NESTING,
                    });
                }
                let p = self.sum()?;
                if *self.peek() != Tok::RParen {
                    return Err(self.syntax(&format!(
                        "')' to close the '(' at column {col}, or an operator"
                    )));
                }
                self.bump();
                self.depth -= 1;
                Ok(p)
            }
            _ => Err(self.syntax(OPERAND)),
        }
    }
}

/// Column numbers inside a number's own error are relative to the number; make them absolute.
fn shift_number_error(e: NumberError, col: usize) -> NumberError {
    match e {
        NumberError::Invalid {
            input,
            column,
            reason,
        } => NumberError::Invalid {
            input,
            column: column + col - 1,
            reason,
        },
        other => other,
    }
}

/// Arithmetic errors that the parser's own limits make unreachable, reported as syntax errors
/// rather than panics should they ever occur.
fn internal_overflow(e: MPolyError, column: usize) -> PolyParseError {
    PolyParseError::Syntax {
        column,
        expected: "an expression within the representation limits".into(),
        found: e.to_string(),
    }
}

/// Parses a polynomial in any variables. See the [module documentation](self) for the syntax
/// and the limits.
///
/// Guarantee: the result is the exact value of the expression (decimals are exact).
///
/// ```
/// use resultant_toolkit::poly::{parse_mpoly, PolyParseError};
/// let f = parse_mpoly("(x + 1/2)^2 - 0.25").unwrap();
/// assert_eq!(f.to_string(), "x^2 + x");
/// let err = parse_mpoly("2 x").unwrap_err();
/// assert_eq!(err.column(), Some(3));
/// assert!(matches!(parse_mpoly("(x+1)^100000"), Err(PolyParseError::DegreeTooLarge { .. })));
/// ```
pub fn parse_mpoly(input: &str) -> Result<MPoly, PolyParseError> {
    if input.len() > MAX_INPUT_CHARS {
        let len = input.chars().count();
        if len > MAX_INPUT_CHARS {
            return Err(PolyParseError::InputTooLong {
                len,
                limit: MAX_INPUT_CHARS,
            });
        }
    }
    let toks = lex(input)?;
    let mut p = Parser {
        toks,
        pos: 0,
        depth: 0,
        work: 0,
    };
    let r = p.sum()?;
    match p.peek() {
        Tok::End => Ok(r),
        Tok::RParen => Err(p.syntax("an operator or the end of the input (unmatched ')')")),
        _ => Err(p.syntax("an operator or the end of the input")),
    }
}

impl FromStr for MPoly {
    type Err = PolyParseError;
    /// [`parse_mpoly`].
    fn from_str(s: &str) -> Result<MPoly, PolyParseError> {
        parse_mpoly(s)
    }
}

/// The variable of a univariate input: its only variable, `x` for a constant; parses through
/// [`parse_mpoly`] (the one parser) and reports a second variable as
/// [`PolyParseError::UnexpectedVariable`].
fn univariate(input: &str) -> Result<(MPoly, String), PolyParseError> {
    let p = parse_mpoly(input)?;
    let var = p.vars().first().cloned().unwrap_or_else(|| "x".to_string());
    Ok((p, var))
}

impl FromStr for QPoly {
    type Err = PolyParseError;
    /// A univariate polynomial over `Q` in whatever single variable it uses
    /// ([`parse_qpoly`] with that variable).
    ///
    /// ```
    /// use resultant_toolkit::poly::QPoly;
    /// use resultant_toolkit::exact::ratio;
    /// let p: QPoly = "t^2 - 1/2*t".parse().unwrap();
    /// assert_eq!(p, QPoly::new(vec![ratio(0, 1), ratio(-1, 2), ratio(1, 1)]));
    /// assert!("x*y".parse::<QPoly>().is_err());
    /// ```
    fn from_str(s: &str) -> Result<QPoly, PolyParseError> {
        let (p, var) = univariate(s)?;
        p.to_qpoly(&var).map_err(|e| match e {
            MPolyError::UnexpectedVariable { found, expected } => {
                PolyParseError::UnexpectedVariable { found, expected }
            }
            other => internal_overflow(other, 1),
        })
    }
}

impl FromStr for ZPoly {
    type Err = PolyParseError;
    /// A univariate polynomial over `Z` in whatever single variable it uses
    /// ([`parse_zpoly`] with that variable).
    ///
    /// ```
    /// use resultant_toolkit::poly::ZPoly;
    /// assert_eq!("x^2 - 2".parse::<ZPoly>().unwrap(), ZPoly::from_i64s(&[-2, 0, 1]));
    /// assert!("x/2".parse::<ZPoly>().is_err());
    /// ```
    fn from_str(s: &str) -> Result<ZPoly, PolyParseError> {
        let (_, var) = univariate(s)?;
        parse_zpoly(s, &var)
    }
}

/// Parses a univariate polynomial over `Q` in the variable `var` (same syntax and limits as
/// [`parse_mpoly`]); [`PolyParseError::UnexpectedVariable`] if another variable occurs.
///
/// ```
/// use resultant_toolkit::poly::{parse_qpoly, QPoly};
/// use resultant_toolkit::exact::ratio;
/// let p = parse_qpoly("x^2 - 1/2*x", "x").unwrap();
/// assert_eq!(p, QPoly::new(vec![ratio(0, 1), ratio(-1, 2), ratio(1, 1)]));
/// assert!(parse_qpoly("x*y", "x").is_err());
/// ```
pub fn parse_qpoly(input: &str, var: &str) -> Result<QPoly, PolyParseError> {
    if !is_valid_variable_name(var) {
        return Err(PolyParseError::InvalidVariable {
            name: var.to_string(),
        });
    }
    let p = parse_mpoly(input)?;
    p.to_qpoly(var).map_err(|e| match e {
        MPolyError::UnexpectedVariable { found, expected } => {
            PolyParseError::UnexpectedVariable { found, expected }
        }
        other => internal_overflow(other, 1),
    })
}

/// Parses a univariate polynomial over `Z` in the variable `var`;
/// [`PolyParseError::NonIntegerCoefficient`] if a coefficient is not an integer (the input
/// may still use fractions and decimals that cancel, e.g. `2*(x/2 + 0.5)`).
///
/// ```
/// use resultant_toolkit::poly::{parse_zpoly, ZPoly};
/// assert_eq!(parse_zpoly("x^8 - 3*x^5 + 7", "x").unwrap().degree(), Some(8));
/// assert_eq!(parse_zpoly("2*(x/2 + 0.5)", "x").unwrap(), ZPoly::from_i64s(&[1, 1]));
/// assert!(parse_zpoly("x/2", "x").is_err());
/// ```
pub fn parse_zpoly(input: &str, var: &str) -> Result<ZPoly, PolyParseError> {
    let q = parse_qpoly(input, var)?;
    let mut c = Vec::with_capacity(q.coeffs().len());
    for (k, x) in q.coeffs().iter().enumerate() {
        match Integer::try_from(x) {
            Ok(i) => c.push(i),
            Err(_) => {
                return Err(PolyParseError::NonIntegerCoefficient {
                    coeff: x.to_string(),
                    var: var.to_string(),
                    degree: k,
                })
            }
        }
    }
    Ok(ZPoly::new(c))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fresh(work: u64) -> Parser {
        Parser {
            toks: vec![(Tok::End, 1)],
            pos: 0,
            depth: 0,
            work,
        }
    }

    /// The binomial theorem gives the polynomial and charges the work that repeated squaring
    /// gives and charges, or declines exactly when a squaring step would be refused.
    #[test]
    fn binomial_power_is_the_squared_power() {
        let bases = [
            "x - 1",
            "x + 1",
            "100*x - 1",
            "2/3*x^2 - 5/7",
            "x^3*y - 3*z^2",
            "-x + y",
            "123456789012345678901234567890*x^5 + 1/99",
            "x^250 - 2",
        ];
        let mut direct = 0;
        for b in bases {
            let base = parse_mpoly(b).unwrap();
            for e in [2u64, 3, 4, 7, 8, 31, 64, 100, 200, 333, 1000] {
                if Parser::check_degrees(&MPoly::zero(), &base, e, 1).is_err() {
                    continue;
                }
                for start in [0u64, MAX_TOTAL_WORK - 300_000, MAX_TOTAL_WORK - 500] {
                    let mut fast = fresh(start);
                    let got = fast.binomial_power(&base, e);
                    let mut slow = fresh(start);
                    let want = slow.squared_power(&base, e, 1);
                    match (got, want) {
                        (Some(g), Ok(w)) => {
                            assert_eq!(g, w, "({b})^{e}");
                            assert_eq!(g.to_string(), w.to_string(), "({b})^{e}");
                            assert_eq!(fast.work, slow.work, "({b})^{e}");
                            direct += 1;
                        }
                        // Declined: nothing charged, the squaring decides (here it failed).
                        (None, Err(_)) => assert_eq!(fast.work, start),
                        // Declined on a bound that the actual sizes passed: allowed.
                        (None, Ok(_)) => assert_eq!(fast.work, start),
                        (Some(_), Err(err)) => panic!("({b})^{e}: squaring fails with {err}"),
                    }
                }
            }
        }
        assert!(
            direct > 100,
            "{direct} powers taken by the binomial theorem"
        );
        // Beyond the total work the squaring is refused, and so is the binomial path.
        let base = parse_mpoly("x - 1").unwrap();
        let mut slow = fresh(MAX_TOTAL_WORK - 10);
        assert!(slow.squared_power(&base, 200, 1).is_err());
        assert!(fresh(MAX_TOTAL_WORK - 10)
            .binomial_power(&base, 200)
            .is_none());
        assert_eq!(
            parse_mpoly("(x - 1)^200").unwrap(),
            MPoly::var("x")
                .unwrap()
                .sub(&MPoly::one())
                .pow(200)
                .unwrap()
        );
    }

    #[test]
    fn lexer_columns_count_characters() {
        // 'é' is two bytes but one column.
        let e = parse_mpoly("é").unwrap_err();
        assert_eq!(e.column(), Some(1));
        let e = parse_mpoly("x + é").unwrap_err();
        assert_eq!(e.column(), Some(5));
    }

    #[test]
    fn scientific_and_identifier_e() {
        assert_eq!(parse_mpoly("2e3").unwrap(), MPoly::from_i64(2000));
        assert_eq!(parse_mpoly("2*e").unwrap().to_string(), "2*e");
        assert!(parse_mpoly("2e").is_err());
    }
}
