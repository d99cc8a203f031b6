//! Additive arithmetic of [`MPoly`]: sums, differences, negation and rational scalar multiples.

use super::{MPoly, MPolyError};
use crate::exact::Rational;
use std::cmp::Ordering;
use std::sync::Arc;

impl MPoly {
    /// `self + other` (exact; the variable lists are merged).
    pub fn add(&self, other: &MPoly) -> MPoly {
        self.add_signed(other, false)
    }

    /// `self - other` (exact; the variable lists are merged).
    pub fn sub(&self, other: &MPoly) -> MPoly {
        self.add_signed(other, true)
    }

    pub(super) fn add_signed(&self, other: &MPoly, negate: bool) -> MPoly {
        let (a, b) = MPoly::unify(self, other);
        let (a, b) = (a.as_ref(), b.as_ref());
        let mut p = MPoly::empty_with(a.vars.clone());
        p.exps.reserve(a.exps.len() + b.exps.len());
        p.coeffs.reserve(a.len() + b.len());
        let (mut i, mut j) = (0, 0);
        while i < a.len() || j < b.len() {
            let ord = match (i < a.len(), j < b.len()) {
                (true, true) => a.mono(i).cmp(b.mono(j)),
                (true, false) => Ordering::Greater,
                _ => Ordering::Less,
            };
            match ord {
                Ordering::Greater => {
                    p.exps.extend_from_slice(a.mono(i));
                    p.coeffs.push(a.coeffs[i].clone());
                    i += 1;
                }
                Ordering::Less => {
                    p.exps.extend_from_slice(b.mono(j));
                    p.coeffs.push(if negate {
                        -&b.coeffs[j]
                    } else {
                        b.coeffs[j].clone()
                    });
                    j += 1;
                }
                Ordering::Equal => {
                    let c = if negate {
                        &a.coeffs[i] - &b.coeffs[j]
                    } else {
                        &a.coeffs[i] + &b.coeffs[j]
                    };
                    if c != 0u32 {
                        p.exps.extend_from_slice(a.mono(i));
                        p.coeffs.push(c);
                    }
                    i += 1;
                    j += 1;
                }
            }
        }
        p
    }

    /// The sum of many polynomials at once: all terms are gathered over the union of the
    /// variable lists, sorted once and combined, so `n` summands with `N` terms in all cost
    /// `O(N log N)` (pairwise addition would cost `O(n N)`).
    ///
    /// ```
    /// use resultant_toolkit::poly::MPoly;
    /// let parts: Vec<MPoly> = ["x", "y", "-x", "1"].iter().map(|s| s.parse().unwrap()).collect();
    /// assert_eq!(MPoly::sum(&parts).to_string(), "y + 1");
    /// ```
    pub fn sum<'a, I>(polys: I) -> MPoly
    where
        I: IntoIterator<Item = &'a MPoly>,
    {
        let polys: Vec<&MPoly> = polys.into_iter().collect();
        match polys.len() {
            0 => return MPoly::zero(),
            1 => return polys[0].clone(),
            2 => return polys[0].add(polys[1]),
            _ => {}
        }
        let mut names: Vec<String> = polys.iter().flat_map(|p| p.vars.iter().cloned()).collect();
        names.sort();
        names.dedup();
        let vars: Arc<[String]> = Arc::from(names);
        let mut raw: Vec<(Vec<u64>, Rational)> =
            Vec::with_capacity(polys.iter().map(|p| p.len()).sum());
        for p in polys {
            let q;
            let p = if *p.vars == *vars {
                p
            } else {
                q = p.project(vars.clone());
                &q
            };
            for t in 0..p.len() {
                raw.push((p.mono(t).to_vec(), p.coeffs[t].clone()));
            }
        }
        MPoly::from_raw(vars, raw)
    }

    /// `-self`.
    pub fn neg(&self) -> MPoly {
        MPoly {
            vars: self.vars.clone(),
            w: self.w,
            exps: self.exps.clone(),
            coeffs: self.coeffs.iter().map(|c| -c).collect(),
        }
    }

    /// `c * self` for a rational `c`.
    pub fn scale(&self, c: &Rational) -> MPoly {
        if *c == 0u32 {
            return MPoly::empty_with(self.vars.clone());
        }
        MPoly {
            vars: self.vars.clone(),
            w: self.w,
            exps: self.exps.clone(),
            coeffs: self.coeffs.iter().map(|a| a * c).collect(),
        }
    }

    /// `self / c` for a nonzero rational `c`.
    pub fn div_scalar(&self, c: &Rational) -> Result<MPoly, MPolyError> {
        if *c == 0u32 {
            return Err(MPolyError::DivisionByZero {
                context: "MPoly::div_scalar",
            });
        }
        Ok(MPoly {
            vars: self.vars.clone(),
            w: self.w,
            exps: self.exps.clone(),
            coeffs: self.coeffs.iter().map(|a| a / c).collect(),
        })
    }
}
