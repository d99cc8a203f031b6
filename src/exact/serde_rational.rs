//! Serde for exact rationals: a [`Rational`] is written as its exact string (`"-3/7"`, `"5"`)
//! and read back with [`parse_number`](super::parse_number) (so `"0.6"` reads as `3/5`).
//! Use with `#[serde(with = "resultant_toolkit::exact::serde_rational")]`; the submodules
//! [`option`], [`array3`] and [`matrix3`] do the same for `Option<Rational>`, `[Rational; 3]`
//! and `[[Rational; 3]; 3]`.
//!
//! ```
//! use resultant_toolkit::exact::{ratio, Rational};
//! #[derive(serde::Serialize, serde::Deserialize, PartialEq, Debug)]
//! struct S {
//!     #[serde(with = "resultant_toolkit::exact::serde_rational")]
//!     q: Rational,
//! }
//! let s = S { q: ratio(-3, 7) };
//! let text = serde_json::to_string(&s).unwrap();
//! assert_eq!(text, r#"{"q":"-3/7"}"#);
//! assert_eq!(serde_json::from_str::<S>(&text).unwrap(), s);
//! ```

use super::parse_number;
use malachite::Rational;
use serde::{de::Error, Deserialize, Deserializer, Serializer};

/// Writes `q` as its exact string.
pub fn serialize<S: Serializer>(q: &Rational, s: S) -> Result<S::Ok, S::Error> {
    s.collect_str(q)
}

/// Reads an exact number string (integer, fraction or decimal, [`parse_number`]'s syntax).
pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Rational, D::Error> {
    let s = String::deserialize(d)?;
    parse_number(&s).map_err(D::Error::custom)
}

/// `Option<Rational>`: `null` or the exact string.
pub mod option {
    use super::*;
    /// Writes `null` or the exact string.
    pub fn serialize<S: Serializer>(q: &Option<Rational>, s: S) -> Result<S::Ok, S::Error> {
        match q {
            Some(q) => s.collect_str(q),
            None => s.serialize_none(),
        }
    }
    /// Reads `null` or an exact number string.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Option<Rational>, D::Error> {
        let s = Option::<String>::deserialize(d)?;
        s.map(|s| parse_number(&s).map_err(D::Error::custom))
            .transpose()
    }
}

/// `[Rational; 3]`: three exact strings.
pub mod array3 {
    use super::*;
    /// Writes three exact strings.
    pub fn serialize<S: Serializer>(v: &[Rational; 3], s: S) -> Result<S::Ok, S::Error> {
        use serde::Serialize;
        v.each_ref().map(|q| q.to_string()).serialize(s)
    }
    /// Reads three exact number strings.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<[Rational; 3], D::Error> {
        let v = <[String; 3]>::deserialize(d)?;
        let mut out = Vec::with_capacity(3);
        for s in &v {
            out.push(parse_number(s).map_err(D::Error::custom)?);
        }
        Ok(out.try_into().expect("3"))
    }
}

/// `[[Rational; 3]; 3]`: three rows of three exact strings.
pub mod matrix3 {
    use super::*;
    /// Writes three rows of exact strings.
    pub fn serialize<S: Serializer>(m: &[[Rational; 3]; 3], s: S) -> Result<S::Ok, S::Error> {
        use serde::Serialize;
        m.each_ref()
            .map(|r| r.each_ref().map(|q| q.to_string()))
            .serialize(s)
    }
    /// Reads three rows of exact number strings.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<[[Rational; 3]; 3], D::Error> {
        let v = <[[String; 3]; 3]>::deserialize(d)?;
        let mut rows = Vec::with_capacity(3);
        for r in &v {
            let mut out = Vec::with_capacity(3);
            for s in r {
                out.push(parse_number(s).map_err(D::Error::custom)?);
            }
            rows.push(<[Rational; 3]>::try_from(out).expect("3"));
        }
        Ok(rows.try_into().expect("3"))
    }
}
