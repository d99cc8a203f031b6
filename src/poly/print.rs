//! Printing of multivariate polynomials in three deterministic formats -- plain text, LaTeX and
//! JSON -- and reading the JSON form back.
//!
//! All three list the terms in the order of [`MPoly::terms`]: decreasing graded lexicographic
//! order (higher total degree first, ties broken by the exponents of the variables taken in
//! ASCII name order, so `J21 < a1 < a_alpha < y`), and inside a monomial the variables in name
//! order. The output therefore depends only on the polynomial, never on how it was built.
//!
//! | format | example |
//! |---|---|
//! | text ([`MPoly::to_text`], `Display`) | `3/4*J21^2*a1*y^3 - x + 1/2` |
//! | LaTeX ([`MPoly::to_latex`]) | `\frac{3}{4} J_{21}^{2} a_{1} y^{3} - x + \frac{1}{2}` |
//! | JSON ([`MPoly::to_json`]) | `[{"coeff":"3/4","powers":{"J21":2,"a1":1,"y":3}}, ...]` |
//!
//! The text form is accepted by the parser ([`crate::poly::parse_mpoly`]) and gives back the
//! same polynomial; the JSON form is read back by [`MPoly::from_json`].

use super::multi::{MPoly, MPolyError};
use crate::exact::{parse_number, NumberError, Rational, MAX_NUMBER_CHARS};
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::collections::BTreeMap;
use std::fmt;
use std::fmt::Write as _;
use thiserror::Error;

/// One term of the JSON form: an exact coefficient string and the positive powers.
///
/// The coefficient is the reduced fraction `"p/q"` (`q > 1`), or `"p"` when it is an integer;
/// when reading, any number accepted by [`parse_number`] is allowed (`"p/1"`, `"0.25"`, ...).
/// `powers` maps variable names to exponents; a variable with power 0 is omitted on output and
/// ignored on input. Keys are sorted by name (a `BTreeMap`), so the output is deterministic.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JsonTerm {
    /// The coefficient, `"p"` or `"p/q"`.
    pub coeff: String,
    /// Variable name to exponent.
    pub powers: BTreeMap<String, u32>,
}

/// Why a JSON polynomial could not be read.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum JsonPolyError {
    /// The text is not JSON of the expected shape (a list of `{"coeff", "powers"}` objects).
    #[error("not a JSON list of terms {{\"coeff\": \"p/q\", \"powers\": {{..}}}}: {message}")]
    Shape {
        /// The message of the JSON reader.
        message: String,
    },
    /// A coefficient string is not an exact number.
    #[error("term {index}: bad coefficient: {source}")]
    Coefficient {
        /// 0-based index of the term in the list.
        index: usize,
        /// What was wrong with the number.
        source: NumberError,
    },
    /// A variable name or an exponent is not acceptable.
    #[error("bad term list: {source}")]
    Polynomial {
        /// What was wrong.
        source: MPolyError,
    },
}

const GREEK: [&str; 40] = [
    "alpha",
    "beta",
    "gamma",
    "delta",
    "epsilon",
    "varepsilon",
    "zeta",
    "eta",
    "theta",
    "vartheta",
    "iota",
    "kappa",
    "lambda",
    "mu",
    "nu",
    "xi",
    "pi",
    "varpi",
    "rho",
    "varrho",
    "sigma",
    "varsigma",
    "tau",
    "upsilon",
    "phi",
    "varphi",
    "chi",
    "psi",
    "omega",
    "Gamma",
    "Delta",
    "Theta",
    "Lambda",
    "Xi",
    "Pi",
    "Sigma",
    "Upsilon",
    "Phi",
    "Psi",
    "Omega",
];

fn greek(s: &str) -> Option<String> {
    if s == "omicron" {
        return Some("o".to_string());
    }
    GREEK.contains(&s).then(|| format!("\\{s}"))
}

/// The LaTeX rendering of a variable name.
///
/// Rules: the name is split at underscores into a head and subscript parts; trailing digits of
/// the head become the first subscript part; Greek letter names (`alpha`, ..., `omega`,
/// `Gamma`, ..., `Omega`) become the Greek letter, in the head and in subscripts; a head of
/// several letters that is not Greek is set as `\mathit{..}`; subscript parts are joined by
/// commas. A name with an empty part (leading, trailing or doubled underscore) is set whole as
/// `\mathit{..}` with escaped underscores. The result never contains `*` and its braces are
/// balanced.
///
/// ```
/// use resultant_toolkit::poly::latex_var_name;
/// assert_eq!(latex_var_name("a_alpha"), "a_{\\alpha}");
/// assert_eq!(latex_var_name("gamma21"), "\\gamma_{21}");
/// assert_eq!(latex_var_name("J21"), "J_{21}");
/// assert_eq!(latex_var_name("a1"), "a_{1}");
/// assert_eq!(latex_var_name("y"), "y");
/// assert_eq!(latex_var_name("omega_0"), "\\omega_{0}");
/// assert_eq!(latex_var_name("J_max"), "J_{max}");
/// ```
pub fn latex_var_name(name: &str) -> String {
    let parts: Vec<&str> = name.split('_').collect();
    if parts.iter().any(|p| p.is_empty()) {
        return format!("\\mathit{{{}}}", name.replace('_', "\\_"));
    }
    let head = parts[0];
    let letters = head.trim_end_matches(|c: char| c.is_ascii_digit());
    let digits = &head[letters.len()..];
    let mut subs: Vec<String> = Vec::new();
    if !digits.is_empty() {
        subs.push(digits.to_string());
    }
    for p in &parts[1..] {
        subs.push(greek(p).unwrap_or_else(|| p.to_string()));
    }
    let base = if let Some(g) = greek(letters) {
        g
    } else if letters.chars().count() == 1 {
        letters.to_string()
    } else {
        format!("\\mathit{{{letters}}}")
    };
    if subs.is_empty() {
        base
    } else {
        format!("{base}_{{{}}}", subs.join(","))
    }
}

impl MPoly {
    /// The plain-text form: terms joined by ` + ` / ` - `, each `c*v1^e1*v2*...` with the
    /// coefficient omitted when it is `1` (and only `-` written for `-1`), exponent 1 omitted,
    /// fractions as `p/q`; `0` for the zero polynomial. See the [module documentation](self)
    /// for the order. The parser reads this form back exactly.
    ///
    /// ```
    /// use resultant_toolkit::poly::MPoly;
    /// let f: MPoly = "y^3*a1*J21^2*3/4 - 1 + x".parse().unwrap();
    /// assert_eq!(f.to_text(), "3/4*J21^2*a1*y^3 + x - 1");
    /// ```
    pub fn to_text(&self) -> String {
        if self.is_zero() {
            return "0".to_string();
        }
        let mut out = String::new();
        for (n, t) in self.terms().enumerate() {
            let c = t.coeff();
            let neg = *c < 0u32;
            if n == 0 {
                if neg {
                    out.push('-');
                }
            } else {
                out.push_str(if neg { " - " } else { " + " });
            }
            let abs = if neg { -c } else { c.clone() };
            let mono: Vec<String> = t
                .powers()
                .map(|(v, e)| {
                    if e == 1 {
                        v.to_string()
                    } else {
                        format!("{v}^{e}")
                    }
                })
                .collect();
            if mono.is_empty() {
                let _ = write!(out, "{abs}");
            } else {
                if abs != 1u32 {
                    let _ = write!(out, "{abs}*");
                }
                out.push_str(&mono.join("*"));
            }
        }
        out
    }

    /// The LaTeX form (math mode, without delimiters): `\frac{3}{4} J_{21}^{2} a_{1} y^{3} -
    /// \frac{1}{2} x + 7`. Factors are separated by spaces (no `*`), fractions are `\frac{p}{q}`
    /// with the sign in front (`-\frac{p}{q}` for a negative leading coefficient), coefficients
    /// `1` are omitted, every exponent is braced, and variable names are rendered by
    /// [`latex_var_name`]. Braces are balanced. `0` for the zero polynomial.
    ///
    /// ```
    /// use resultant_toolkit::poly::MPoly;
    /// let f: MPoly = "-3/4*J21^2*a1*y^3 + a_alpha^2 - gamma21".parse().unwrap();
    /// assert_eq!(
    ///     f.to_latex(),
    ///     "-\\frac{3}{4} J_{21}^{2} a_{1} y^{3} + a_{\\alpha}^{2} - \\gamma_{21}"
    /// );
    /// ```
    pub fn to_latex(&self) -> String {
        if self.is_zero() {
            return "0".to_string();
        }
        let mut out = String::new();
        for (n, t) in self.terms().enumerate() {
            let c = t.coeff();
            let neg = *c < 0u32;
            if n == 0 {
                if neg {
                    out.push('-');
                }
            } else {
                out.push_str(if neg { " - " } else { " + " });
            }
            let num = c.numerator_ref();
            let den = c.denominator_ref();
            let coeff = if *den == 1u32 {
                num.to_string()
            } else {
                format!("\\frac{{{num}}}{{{den}}}")
            };
            let mono: Vec<String> = t
                .powers()
                .map(|(v, e)| {
                    let base = latex_var_name(v);
                    if e == 1 {
                        base
                    } else {
                        format!("{base}^{{{e}}}")
                    }
                })
                .collect();
            if mono.is_empty() {
                out.push_str(&coeff);
            } else {
                if !(*num == 1u32 && *den == 1u32) {
                    out.push_str(&coeff);
                    out.push(' ');
                }
                out.push_str(&mono.join(" "));
            }
        }
        out
    }

    /// The JSON terms (see [`JsonTerm`]), in the printing order; empty for zero.
    pub fn to_json_terms(&self) -> Vec<JsonTerm> {
        self.terms()
            .map(|t| JsonTerm {
                coeff: t.coeff().to_string(),
                powers: t.powers().map(|(v, e)| (v.to_string(), e)).collect(),
            })
            .collect()
    }

    /// The JSON form as a `serde_json::Value` (a list of terms).
    pub fn to_json_value(&self) -> serde_json::Value {
        serde_json::to_value(self.to_json_terms()).expect("terms serialise")
    }

    /// The JSON form as compact text:
    /// `[{"coeff":"3/4","powers":{"J21":2,"a1":1}},{"coeff":"-1","powers":{}}]`.
    ///
    /// ```
    /// use resultant_toolkit::poly::MPoly;
    /// let f: MPoly = "3/4*J21*a1^2 - 1".parse().unwrap();
    /// let s = f.to_json();
    /// assert_eq!(s, r#"[{"coeff":"3/4","powers":{"J21":1,"a1":2}},{"coeff":"-1","powers":{}}]"#);
    /// assert_eq!(MPoly::from_json(&s).unwrap(), f);
    /// ```
    pub fn to_json(&self) -> String {
        serde_json::to_string(&self.to_json_terms()).expect("terms serialise")
    }

    /// The polynomial of a list of JSON terms (like terms are added).
    pub fn from_json_terms(terms: &[JsonTerm]) -> Result<MPoly, JsonPolyError> {
        let mut raw = Vec::with_capacity(terms.len());
        for (index, t) in terms.iter().enumerate() {
            let c: Rational = parse_coeff(&t.coeff)
                .map_err(|source| JsonPolyError::Coefficient { index, source })?;
            raw.push((t.powers.iter().map(|(v, e)| (v.clone(), *e)).collect(), c));
        }
        MPoly::from_terms(raw).map_err(|source| JsonPolyError::Polynomial { source })
    }

    /// Reads the JSON form produced by [`MPoly::to_json`].
    pub fn from_json(s: &str) -> Result<MPoly, JsonPolyError> {
        let terms: Vec<JsonTerm> = serde_json::from_str(s).map_err(|e| JsonPolyError::Shape {
            message: e.to_string(),
        })?;
        MPoly::from_json_terms(&terms)
    }

    /// Reads the JSON form from a `serde_json::Value`.
    pub fn from_json_value(v: &serde_json::Value) -> Result<MPoly, JsonPolyError> {
        let terms: Vec<JsonTerm> =
            Vec::<JsonTerm>::deserialize(v).map_err(|e| JsonPolyError::Shape {
                message: e.to_string(),
            })?;
        MPoly::from_json_terms(&terms)
    }
}

/// A JSON coefficient: [`parse_number`], except that a fraction `p/q` longer than
/// [`MAX_NUMBER_CHARS`] is read part by part (each part within the limit), so that every
/// coefficient [`MPoly::to_json`] writes (up to 10^5 digits in the numerator *and* in the
/// denominator) reads back.
fn parse_coeff(s: &str) -> Result<Rational, NumberError> {
    let t = s.trim();
    if t.len() > MAX_NUMBER_CHARS {
        if let Some((n, d)) = t.split_once('/') {
            let digits = |x: &str| !x.is_empty() && x.bytes().all(|b| b.is_ascii_digit());
            if digits(n.strip_prefix(['-', '+']).unwrap_or(n)) && digits(d) {
                let (n, d) = (parse_number(n)?, parse_number(d)?);
                if d == 0u32 {
                    return Err(NumberError::ZeroDenominator {
                        input: format!("{}...", &t[..40]),
                    });
                }
                return Ok(n / d);
            }
        }
    }
    parse_number(s)
}

impl fmt::Display for MPoly {
    /// The plain-text form, see [`MPoly::to_text`].
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.to_text())
    }
}

/// Serialises as the JSON list of terms of [`MPoly::to_json_terms`].
impl Serialize for MPoly {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.to_json_terms().serialize(s)
    }
}

/// Deserialises from the JSON list of terms of [`MPoly::to_json_terms`].
impl<'de> Deserialize<'de> for MPoly {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let terms = Vec::<JsonTerm>::deserialize(d)?;
        MPoly::from_json_terms(&terms).map_err(serde::de::Error::custom)
    }
}
