//! The variable list of an [`MPoly`]: lookup, the occurring variables, trimming, and merging
//! the lists of two operands.

use super::{field, set_field, words_for, MPoly};
use std::sync::Arc;

impl MPoly {
    pub(super) fn var_index(&self, name: &str) -> Option<usize> {
        self.vars.binary_search_by(|v| v.as_str().cmp(name)).ok()
    }

    /// The variable list (sorted by name). It contains every variable that occurs and may
    /// contain some that do not (see [`MPoly::trimmed`]).
    pub fn vars(&self) -> &[String] {
        &self.vars
    }

    /// The variables that occur with a positive exponent in some term, sorted by name.
    pub fn occurring_vars(&self) -> Vec<&str> {
        self.vars
            .iter()
            .enumerate()
            .filter(|(i, _)| (0..self.len()).any(|t| field(self.mono(t), i + 1) > 0))
            .map(|(_, v)| v.as_str())
            .collect()
    }

    /// The same polynomial with the variables that do not occur removed from its variable list.
    pub fn trimmed(&self) -> MPoly {
        let occ: Vec<String> = self
            .occurring_vars()
            .into_iter()
            .map(String::from)
            .collect();
        if occ.len() == self.vars.len() {
            return self.clone();
        }
        self.project(Arc::from(occ))
    }

    /// Re-packs the terms over `vars`, which must contain every occurring variable.
    pub(super) fn project(&self, vars: Arc<[String]>) -> MPoly {
        let map: Vec<Option<usize>> = self
            .vars
            .iter()
            .map(|v| vars.binary_search(v).ok())
            .collect();
        let w = words_for(vars.len());
        let mut exps = vec![0u64; self.len() * w];
        for t in 0..self.len() {
            let src = self.mono(t);
            let dst = &mut exps[t * w..(t + 1) * w];
            set_field(dst, 0, field(src, 0));
            for (i, m) in map.iter().enumerate() {
                let e = field(src, i + 1);
                if e > 0 {
                    set_field(dst, m.expect("occurring variable kept") + 1, e);
                }
            }
        }
        // Adding or dropping unused variables keeps the graded lexicographic order.
        MPoly {
            vars,
            w,
            exps,
            coeffs: self.coeffs.clone(),
        }
    }

    /// The two operands re-packed over the union of their variable lists (borrowed unchanged
    /// when the lists already agree).
    pub(super) fn unify<'a>(
        a: &'a MPoly,
        b: &'a MPoly,
    ) -> (std::borrow::Cow<'a, MPoly>, std::borrow::Cow<'a, MPoly>) {
        use std::borrow::Cow;
        if Arc::ptr_eq(&a.vars, &b.vars) || a.vars == b.vars {
            return (Cow::Borrowed(a), Cow::Borrowed(b));
        }
        // A constant fits any variable list: re-pack only the other side when cheap.
        let mut union: Vec<String> = Vec::with_capacity(a.vars.len() + b.vars.len());
        let (mut i, mut j) = (0, 0);
        while i < a.vars.len() || j < b.vars.len() {
            match (a.vars.get(i), b.vars.get(j)) {
                (Some(x), Some(y)) if x == y => {
                    union.push(x.clone());
                    i += 1;
                    j += 1;
                }
                (Some(x), Some(y)) if x < y => {
                    union.push(x.clone());
                    i += 1;
                }
                (Some(_), Some(y)) => {
                    union.push(y.clone());
                    j += 1;
                }
                (Some(x), None) => {
                    union.push(x.clone());
                    i += 1;
                }
                (None, Some(y)) => {
                    union.push(y.clone());
                    j += 1;
                }
                (None, None) => unreachable!(),
            }
        }
        let ca = if union.len() == a.vars.len() {
            Cow::Borrowed(a)
        } else {
            Cow::Owned(a.project(Arc::from(union.clone())))
        };
        let vars = ca.vars.clone();
        let cb = if union.len() == b.vars.len() {
            Cow::Borrowed(b)
        } else {
            Cow::Owned(b.project(vars))
        };
        (ca, cb)
    }
}
