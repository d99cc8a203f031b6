//! Multiplication of [`MPoly`]: products, the fused `a*b - c*d`, powers (the integer fast path is
//! described in the documentation of `poly::multi`).

use super::kernel::MonoKey;
use super::{field, kernel, set_field, MPoly, MPolyError, MAX_EXPONENT};
use crate::exact::traits::{DivExact, Lcm, Pow};
use crate::exact::{Integer, Natural, Rational};
use std::sync::Arc;

impl MPoly {
    /// `self * other`, exact; [`MPolyError::ExponentOverflow`] if a total degree of the
    /// product would exceed [`MAX_EXPONENT`].
    ///
    /// Cost: `|self| |other|` integer multiply-adds (machine words when the denominator-cleared
    /// coefficients fit in 63 bits), plus sorting the distinct product monomials.
    ///
    /// ```
    /// use resultant_toolkit::poly::MPoly;
    /// let f: MPoly = "x + 1/2*y".parse().unwrap();
    /// let g: MPoly = "x - 1/2*y".parse().unwrap();
    /// assert_eq!(f.checked_mul(&g).unwrap().to_string(), "x^2 - 1/4*y^2");
    /// ```
    pub fn checked_mul(&self, other: &MPoly) -> Result<MPoly, MPolyError> {
        let (a, b) = MPoly::unify(self, other);
        let (a, b) = (a.as_ref(), b.as_ref());
        if a.is_zero() || b.is_zero() {
            return Ok(MPoly::empty_with(a.vars.clone()));
        }
        let deg = field(a.mono(0), 0) as u64 + field(b.mono(0), 0) as u64;
        if deg > MAX_EXPONENT as u64 {
            return Err(MPolyError::ExponentOverflow {
                operation: "multiplication",
                degree: deg,
                limit: MAX_EXPONENT,
            });
        }
        // Multiplying by one term keeps the order: no hashing or sorting needed.
        if a.len() == 1 || b.len() == 1 {
            let (t, p) = if a.len() == 1 { (a, b) } else { (b, a) };
            let tm = t.mono(0);
            let tc = &t.coeffs[0];
            let mut exps = Vec::with_capacity(p.exps.len());
            for i in 0..p.len() {
                exps.extend(p.mono(i).iter().zip(tm).map(|(x, y)| x + y));
            }
            let coeffs = if *tc == 1u32 {
                p.coeffs.clone()
            } else {
                p.coeffs.iter().map(|c| c * tc).collect()
            };
            return Ok(MPoly {
                vars: a.vars.clone(),
                w: a.w,
                exps,
                coeffs,
            });
        }
        let (ai, da) = integer_coeffs(&a.coeffs);
        let (bi, db) = integer_coeffs(&b.coeffs);
        let w = a.w;
        let mut result = None;
        if let (Some(as_), Some(bs)) = (to_small(&ai), to_small(&bi)) {
            let prods = [(&a.exps[..], &as_[..], &b.exps[..], &bs[..])];
            result = with_key!(w, mul_small::<_>(w, &prods));
        }
        let (exps, nums) = match result {
            Some(r) => r,
            None => {
                let prods = [(&a.exps[..], &ai[..], &b.exps[..], &bi[..])];
                with_key!(w, mul_big::<_>(w, &prods))
            }
        };
        Ok(MPoly {
            vars: a.vars.clone(),
            w,
            exps,
            coeffs: over_denominator(nums, da * db),
        })
    }

    /// `a * b - c * d` in one pass: both products are accumulated into one hash map, so the
    /// distinct monomials are sorted once and no intermediate product is built. This is the
    /// update `m_ij m_kk - m_ik m_kj` of Bareiss elimination. Exact; errors as
    /// [`MPoly::checked_mul`].
    ///
    /// ```
    /// use resultant_toolkit::poly::MPoly;
    /// let p = |s: &str| s.parse::<MPoly>().unwrap();
    /// let r = MPoly::mul_sub(&p("x + y"), &p("x - y"), &p("x"), &p("x + 1/2")).unwrap();
    /// assert_eq!(r.to_string(), "-y^2 - 1/2*x");
    /// ```
    pub fn mul_sub(a: &MPoly, b: &MPoly, c: &MPoly, d: &MPoly) -> Result<MPoly, MPolyError> {
        if a.is_zero() || b.is_zero() {
            return Ok(c.checked_mul(d)?.neg());
        }
        if c.is_zero() || d.is_zero() {
            return a.checked_mul(b);
        }
        for (x, y) in [(a, b), (c, d)] {
            let deg = field(x.mono(0), 0) as u64 + field(y.mono(0), 0) as u64;
            if deg > MAX_EXPONENT as u64 {
                return Err(MPolyError::ExponentOverflow {
                    operation: "multiplication",
                    degree: deg,
                    limit: MAX_EXPONENT,
                });
            }
        }
        let mut names: Vec<String> = [a, b, c, d]
            .iter()
            .flat_map(|p| p.vars.iter().cloned())
            .collect();
        names.sort();
        names.dedup();
        let vars: Arc<[String]> = if *a.vars == names[..] {
            a.vars.clone()
        } else {
            Arc::from(names)
        };
        fn fit<'p>(p: &'p MPoly, vars: &Arc<[String]>) -> std::borrow::Cow<'p, MPoly> {
            if *p.vars == **vars {
                std::borrow::Cow::Borrowed(p)
            } else {
                std::borrow::Cow::Owned(p.project(vars.clone()))
            }
        }
        let (a, b, c, d) = (fit(a, &vars), fit(b, &vars), fit(c, &vars), fit(d, &vars));
        let (mut ai, da) = integer_coeffs(&a.coeffs);
        let (bi, db) = integer_coeffs(&b.coeffs);
        let (mut ci, dc) = integer_coeffs(&c.coeffs);
        let (di, dd) = integer_coeffs(&d.coeffs);
        // a b - c d = (s1 a_Z b_Z - s2 c_Z d_Z) / L with L = lcm(da db, dc dd).
        let (p1, p2) = (da * db, dc * dd);
        let l = (&p1).lcm(&p2);
        let s1 = Integer::from(DivExact::div_exact(&l, &p1));
        let s2 = -Integer::from(DivExact::div_exact(&l, &p2));
        if s1 != 1 {
            for x in ai.iter_mut() {
                *x *= &s1;
            }
        }
        for x in ci.iter_mut() {
            *x *= &s2;
        }
        let w = a.w;
        let mut result = None;
        if let (Some(as_), Some(bs), Some(cs), Some(ds)) =
            (to_small(&ai), to_small(&bi), to_small(&ci), to_small(&di))
        {
            let prods = [
                (&a.exps[..], &as_[..], &b.exps[..], &bs[..]),
                (&c.exps[..], &cs[..], &d.exps[..], &ds[..]),
            ];
            result = with_key!(w, mul_small::<_>(w, &prods));
        }
        let (exps, nums) = match result {
            Some(r) => r,
            None => {
                let prods = [
                    (&a.exps[..], &ai[..], &b.exps[..], &bi[..]),
                    (&c.exps[..], &ci[..], &d.exps[..], &di[..]),
                ];
                with_key!(w, mul_big::<_>(w, &prods))
            }
        };
        Ok(MPoly {
            vars,
            w,
            exps,
            coeffs: over_denominator(nums, l),
        })
    }

    /// `self^e` by repeated squaring; `self^0 = 1` (also for `self = 0`).
    /// [`MPolyError::ExponentOverflow`] if `e * total_degree` exceeds [`MAX_EXPONENT`] (checked
    /// before any multiplication).
    ///
    /// ```
    /// use resultant_toolkit::poly::MPoly;
    /// let f: MPoly = "x + y".parse().unwrap();
    /// assert_eq!(f.pow(3).unwrap().to_string(), "x^3 + 3*x^2*y + 3*x*y^2 + y^3");
    /// let x = MPoly::var("x").unwrap();
    /// assert!(x.pow(70_000).is_err());
    /// ```
    pub fn pow(&self, e: u64) -> Result<MPoly, MPolyError> {
        if e == 0 {
            return Ok(MPoly::one());
        }
        if self.is_zero() {
            return Ok(self.clone());
        }
        let deg = (field(self.mono(0), 0) as u64).saturating_mul(e);
        if deg > MAX_EXPONENT as u64 {
            return Err(MPolyError::ExponentOverflow {
                operation: "power",
                degree: deg,
                limit: MAX_EXPONENT,
            });
        }
        if self.len() == 1 {
            // A single term: multiply the exponents, power the coefficient.
            let m = self.mono(0);
            let mut mono = vec![0u64; self.w];
            for k in 0..=self.vars.len() {
                set_field(&mut mono, k, field(m, k) * e as u32);
            }
            return Ok(MPoly {
                vars: self.vars.clone(),
                w: self.w,
                exps: mono,
                coeffs: vec![Pow::pow(&self.coeffs[0], e)],
            });
        }
        let mut base = self.clone();
        let mut acc: Option<MPoly> = None;
        let mut e = e;
        loop {
            if e & 1 == 1 {
                acc = Some(match acc {
                    None => base.clone(),
                    Some(a) => a.checked_mul(&base)?,
                });
            }
            e >>= 1;
            if e == 0 {
                break;
            }
            base = base.checked_mul(&base)?;
        }
        Ok(acc.expect("e > 0"))
    }
}

impl MPoly {
    /// `self^e` for a polynomial of exactly two terms `c1 m1 + c2 m2` (`m1` the leading
    /// monomial), by the binomial theorem: `sum_s C(e, s) c1^s c2^(e-s) m1^s m2^(e-s)`. The
    /// `e + 1` monomials are distinct (`m1 != m2`) and already in decreasing order (the order
    /// is compatible with multiplication, so `m1^s m2^(e-s)` increases with `s`), and no
    /// coefficient vanishes: the result is the same polynomial as repeated squaring gives, in
    /// `O(e)` coefficient operations instead of `O(e^2)`.
    ///
    /// `None` (nothing computed) if `self` does not have two terms, `e < 2`, or a total degree
    /// or exponent of the result would exceed [`MAX_EXPONENT`].
    pub(crate) fn binomial_power(&self, e: u64) -> Option<MPoly> {
        if self.len() != 2 || e < 2 || e > MAX_EXPONENT as u64 {
            return None;
        }
        let (m1, m2) = (self.mono(0), self.mono(1));
        let nf = self.vars.len() + 1;
        for k in 0..nf {
            let d = u64::from(field(m1, k).max(field(m2, k)));
            if d * e > MAX_EXPONENT as u64 {
                return None;
            }
        }
        let e32 = e as u32;
        let n = e as usize + 1;
        let mut exps = vec![0u64; n * self.w];
        for (t, mono) in exps.chunks_exact_mut(self.w).enumerate() {
            // term t has s = e - t factors m1
            let s = e32 - t as u32;
            for k in 0..nf {
                set_field(mono, k, s * field(m1, k) + (e32 - s) * field(m2, k));
            }
        }
        let (c1, c2) = (&self.coeffs[0], &self.coeffs[1]);
        // powers of c2: c2^0 .. c2^e
        let mut p2 = Vec::with_capacity(n);
        p2.push(Rational::from(1u32));
        for j in 1..n {
            let next = &p2[j - 1] * c2;
            p2.push(next);
        }
        // t = 0 .. e: s = e - t, coefficient C(e, s) c1^s c2^t, with C(e, e - t) = C(e, t).
        let mut c1_pows = Vec::with_capacity(n);
        c1_pows.push(Rational::from(1u32));
        for j in 1..n {
            let next = &c1_pows[j - 1] * c1;
            c1_pows.push(next);
        }
        let mut binom = Natural::from(1u32);
        let mut coeffs = Vec::with_capacity(n);
        for t in 0..n {
            if t > 0 {
                binom =
                    (binom * Natural::from(e - t as u64 + 1)).div_exact(Natural::from(t as u64));
            }
            let c = &p2[t] * &c1_pows[n - 1 - t];
            coeffs.push(c * Rational::from(binom.clone()));
        }
        Some(MPoly {
            vars: self.vars.clone(),
            w: self.w,
            exps,
            coeffs,
        })
    }
}

/// The coefficients times their common denominator `D` (the lcm of the denominators), and `D`.
pub(super) fn integer_coeffs(c: &[Rational]) -> (Vec<Integer>, Natural) {
    let mut d = Natural::from(1u32);
    for x in c {
        if *x.denominator_ref() != 1u32 {
            d = (&d).lcm(x.denominator_ref());
        }
    }
    let v = c
        .iter()
        .map(|x| {
            let sign = *x >= 0u32;
            let num = if d == 1u32 {
                x.numerator_ref().clone()
            } else {
                x.numerator_ref() * (&d).div_exact(x.denominator_ref())
            };
            Integer::from_sign_and_abs(sign, num)
        })
        .collect();
    (v, d)
}

pub(super) fn mul_small<K: MonoKey>(
    w: usize,
    products: &[kernel::TermProduct<'_, i64>],
) -> Option<(Vec<u64>, Vec<Integer>)> {
    kernel::mul_terms::<K, i128>(w, products)
}

pub(super) fn mul_big<K: MonoKey>(
    w: usize,
    products: &[kernel::TermProduct<'_, Integer>],
) -> (Vec<u64>, Vec<Integer>) {
    kernel::mul_terms::<K, Integer>(w, products).expect("Integer accumulators never overflow")
}

pub(super) fn to_small(v: &[Integer]) -> Option<Vec<i64>> {
    v.iter().map(|c| i64::try_from(c).ok()).collect()
}

/// `nums[i] / den` as rationals.
pub(super) fn over_denominator(nums: Vec<Integer>, den: Natural) -> Vec<Rational> {
    if den == 1u32 {
        nums.into_iter().map(Rational::from).collect()
    } else {
        let den = Integer::from(den);
        nums.into_iter()
            .map(|n| Rational::from_integers_ref(&n, &den))
            .collect()
    }
}
