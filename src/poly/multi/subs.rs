//! Evaluation and substitution of [`MPoly`]: rational values for some or all variables, a
//! polynomial for one.

use super::{field, set_field, words_for, MPoly, MPolyError};
use crate::exact::traits::Pow;
use crate::exact::Rational;
use std::sync::Arc;

impl MPoly {
    /// `self` with `var` replaced by the rational `value` (exact; `var` is dropped from the
    /// variable list).
    ///
    /// ```
    /// use resultant_toolkit::poly::MPoly;
    /// use resultant_toolkit::exact::ratio;
    /// let f: MPoly = "x^2*y + x".parse().unwrap();
    /// assert_eq!(f.subs_rational("x", &ratio(1, 2)).to_string(), "1/4*y + 1/2");
    /// ```
    pub fn subs_rational(&self, var: &str, value: &Rational) -> MPoly {
        self.eval_partial(&[(var, value.clone())])
    }

    /// Partial evaluation: every variable named in `values` is replaced by its rational value
    /// (names not in the polynomial are ignored; a name given twice takes its first value).
    /// The substituted variables are dropped from the variable list.
    pub fn eval_partial(&self, values: &[(&str, Rational)]) -> MPoly {
        let mut which: Vec<Option<&Rational>> = vec![None; self.vars.len()];
        for (v, val) in values {
            if let Some(i) = self.var_index(v) {
                if which[i].is_none() {
                    which[i] = Some(val);
                }
            }
        }
        if which.iter().all(|x| x.is_none()) {
            return self.clone();
        }
        let keep: Vec<String> = self
            .vars
            .iter()
            .zip(&which)
            .filter(|(_, x)| x.is_none())
            .map(|(v, _)| v.clone())
            .collect();
        let vars: Arc<[String]> = Arc::from(keep);
        let w = words_for(vars.len());
        // Powers of each substituted value, computed once per distinct exponent.
        let mut cache: Vec<std::collections::HashMap<u32, Rational>> =
            vec![std::collections::HashMap::new(); self.vars.len()];
        let mut raw: Vec<(Vec<u64>, Rational)> = Vec::with_capacity(self.len());
        for t in 0..self.len() {
            let m = self.mono(t);
            let mut c = self.coeffs[t].clone();
            let mut mono = vec![0u64; w];
            let mut total = 0u32;
            let mut k = 0usize;
            for (i, val) in which.iter().enumerate() {
                let e = field(m, i + 1);
                match val {
                    Some(x) => {
                        if e > 0 {
                            let pw = cache[i].entry(e).or_insert_with(|| Pow::pow(*x, e as u64));
                            c *= &*pw;
                        }
                    }
                    None => {
                        set_field(&mut mono, k + 1, e);
                        total += e;
                        k += 1;
                    }
                }
            }
            if c == 0u32 {
                continue;
            }
            set_field(&mut mono, 0, total);
            raw.push((mono, c));
        }
        MPoly::from_raw(vars, raw)
    }

    /// Full evaluation at rationals: the value of `self` when every occurring variable is
    /// replaced by its value in `values`. [`MPolyError::UnassignedVariable`] names the first
    /// occurring variable without a value.
    ///
    /// ```
    /// use resultant_toolkit::poly::MPoly;
    /// use resultant_toolkit::exact::{ratio, Rational};
    /// let f: MPoly = "x^2 - 3*x*y".parse().unwrap();
    /// let v = f.eval(&[("x", Rational::from(2)), ("y", ratio(1, 3))]).unwrap();
    /// assert_eq!(v, Rational::from(2));
    /// assert!(f.eval(&[("x", Rational::from(2))]).is_err());
    /// ```
    pub fn eval(&self, values: &[(&str, Rational)]) -> Result<Rational, MPolyError> {
        let p = self.eval_partial(values);
        if let Some(v) = p.occurring_vars().first() {
            return Err(MPolyError::UnassignedVariable {
                name: v.to_string(),
            });
        }
        Ok(p.constant_value().expect("no variable occurs"))
    }

    /// `self` with the variable `var` replaced by the polynomial `g` (Horner's scheme in `g`
    /// over the coefficients of the univariate view in `var`). `var` may occur in `g`.
    /// [`MPolyError::ExponentOverflow`] if a degree of the result would exceed [`MAX_EXPONENT`].
    ///
    /// ```
    /// use resultant_toolkit::poly::MPoly;
    /// let f: MPoly = "x^2 + y".parse().unwrap();
    /// let g: MPoly = "y - 1".parse().unwrap();
    /// assert_eq!(f.subs("x", &g).unwrap().to_string(), "y^2 - y + 1");
    /// ```
    pub fn subs(&self, var: &str, g: &MPoly) -> Result<MPoly, MPolyError> {
        if self.var_index(var).is_none() {
            return Ok(self.clone());
        }
        let u = self.to_univariate(var);
        let mut acc = MPoly::zero();
        for c in u.coeffs().iter().rev() {
            acc = acc.checked_mul(g)?.add(c);
        }
        Ok(acc)
    }
}
