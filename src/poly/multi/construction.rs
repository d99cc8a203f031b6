//! Constructing an [`MPoly`]: zero, one, constants, variables, monomials, from a term list.

use super::{check_name, set_field, words_for, MPoly, MPolyError, MAX_EXPONENT};
use crate::exact::Rational;
use std::sync::Arc;

impl MPoly {
    pub(super) fn empty_with(vars: Arc<[String]>) -> MPoly {
        let w = words_for(vars.len());
        MPoly {
            vars,
            w,
            exps: Vec::new(),
            coeffs: Vec::new(),
        }
    }

    /// The zero polynomial (no variables).
    pub fn zero() -> MPoly {
        MPoly::empty_with(Arc::from(Vec::<String>::new()))
    }

    /// The constant polynomial `1`.
    pub fn one() -> MPoly {
        MPoly::constant(Rational::from(1u32))
    }

    /// The constant polynomial `c`.
    pub fn constant(c: Rational) -> MPoly {
        let mut p = MPoly::zero();
        if c != 0u32 {
            p.exps.push(0);
            p.coeffs.push(c);
        }
        p
    }

    /// The constant polynomial `n`.
    pub fn from_i64(n: i64) -> MPoly {
        MPoly::constant(Rational::from(n))
    }

    /// The polynomial `name` (a single variable). Errors if `name` is not an identifier
    /// `[A-Za-z_][A-Za-z0-9_]*`.
    ///
    /// ```
    /// use resultant_toolkit::poly::MPoly;
    /// assert_eq!(MPoly::var("a_alpha").unwrap().to_string(), "a_alpha");
    /// assert!(MPoly::var("2x").is_err());
    /// ```
    pub fn var(name: &str) -> Result<MPoly, MPolyError> {
        MPoly::monomial(Rational::from(1u32), &[(name, 1)])
    }

    /// The term `c * prod v^e` for the given `(variable, exponent)` pairs (zero exponents are
    /// allowed and ignored; a variable may appear once).
    ///
    /// ```
    /// use resultant_toolkit::poly::MPoly;
    /// use resultant_toolkit::exact::ratio;
    /// let t = MPoly::monomial(ratio(3, 4), &[("y", 3), ("J21", 2), ("a1", 1)]).unwrap();
    /// assert_eq!(t.to_string(), "3/4*J21^2*a1*y^3");
    /// ```
    pub fn monomial(c: Rational, powers: &[(&str, u32)]) -> Result<MPoly, MPolyError> {
        let mut names: Vec<String> = Vec::with_capacity(powers.len());
        for (v, _) in powers {
            check_name(v)?;
            if names.iter().any(|n| n == v) {
                return Err(MPolyError::DuplicateVariable {
                    name: v.to_string(),
                });
            }
            names.push(v.to_string());
        }
        names.sort();
        let mut total: u64 = 0;
        for &(_, e) in powers {
            if e > MAX_EXPONENT {
                return Err(MPolyError::ExponentOverflow {
                    operation: "monomial",
                    degree: e as u64,
                    limit: MAX_EXPONENT,
                });
            }
            total += e as u64;
        }
        if total > MAX_EXPONENT as u64 {
            return Err(MPolyError::ExponentOverflow {
                operation: "monomial",
                degree: total,
                limit: MAX_EXPONENT,
            });
        }
        let mut p = MPoly::empty_with(Arc::from(names));
        if c == 0u32 {
            return Ok(p);
        }
        let mut mono = vec![0u64; p.w];
        set_field(&mut mono, 0, total as u32);
        for &(v, e) in powers {
            let i = p.var_index(v).expect("just inserted");
            set_field(&mut mono, i + 1, e);
        }
        p.exps = mono;
        p.coeffs.push(c);
        Ok(p)
    }

    /// The sum of the given terms `(powers, coefficient)` (like terms are combined, zero terms
    /// dropped).
    ///
    /// ```
    /// use resultant_toolkit::poly::MPoly;
    /// use resultant_toolkit::exact::Rational;
    /// let p = MPoly::from_terms(vec![
    ///     (vec![("x".to_string(), 2)], Rational::from(1)),
    ///     (vec![], Rational::from(-1)),
    ///     (vec![("x".to_string(), 2)], Rational::from(2)),
    /// ]).unwrap();
    /// assert_eq!(p.to_string(), "3*x^2 - 1");
    /// ```
    pub fn from_terms<I>(terms: I) -> Result<MPoly, MPolyError>
    where
        I: IntoIterator<Item = (Vec<(String, u32)>, Rational)>,
    {
        let terms: Vec<(Vec<(String, u32)>, Rational)> = terms.into_iter().collect();
        let mut names: Vec<String> = Vec::new();
        for (pw, _) in &terms {
            for (v, e) in pw {
                check_name(v)?;
                if *e > 0 {
                    names.push(v.clone());
                }
            }
        }
        names.sort();
        names.dedup();
        let vars: Arc<[String]> = Arc::from(names);
        let w = words_for(vars.len());
        let mut raw: Vec<(Vec<u64>, Rational)> = Vec::with_capacity(terms.len());
        for (pw, c) in terms {
            let mut mono = vec![0u64; w];
            let mut total: u64 = 0;
            let mut seen: Vec<&str> = Vec::new();
            for (v, e) in &pw {
                if seen.contains(&v.as_str()) {
                    return Err(MPolyError::DuplicateVariable { name: v.clone() });
                }
                seen.push(v);
                if *e == 0 {
                    continue;
                }
                if *e > MAX_EXPONENT {
                    return Err(MPolyError::ExponentOverflow {
                        operation: "from_terms",
                        degree: *e as u64,
                        limit: MAX_EXPONENT,
                    });
                }
                let i = vars.binary_search(v).expect("collected above");
                set_field(&mut mono, i + 1, *e);
                total += *e as u64;
            }
            if total > MAX_EXPONENT as u64 {
                return Err(MPolyError::ExponentOverflow {
                    operation: "from_terms",
                    degree: total,
                    limit: MAX_EXPONENT,
                });
            }
            set_field(&mut mono, 0, total as u32);
            raw.push((mono, c));
        }
        Ok(MPoly::from_raw(vars, raw))
    }

    /// Builds a polynomial from packed monomials in any order (like terms combined).
    pub(super) fn from_raw(vars: Arc<[String]>, mut raw: Vec<(Vec<u64>, Rational)>) -> MPoly {
        raw.sort_by(|a, b| b.0.cmp(&a.0));
        let mut p = MPoly::empty_with(vars);
        let mut last: Option<Vec<u64>> = None;
        for (m, c) in raw {
            if last.as_ref() == Some(&m) {
                *p.coeffs.last_mut().expect("a term was pushed") += c;
            } else {
                if p.coeffs.last().is_some_and(|c| *c == 0u32) {
                    p.coeffs.pop();
                    p.exps.truncate(p.exps.len() - p.w);
                }
                p.exps.extend_from_slice(&m);
                p.coeffs.push(c);
                last = Some(m);
            }
        }
        if p.coeffs.last().is_some_and(|c| *c == 0u32) {
            p.coeffs.pop();
            p.exps.truncate(p.exps.len() - p.w);
        }
        p
    }
}
