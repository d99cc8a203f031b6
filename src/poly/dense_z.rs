//! Operations specific to dense polynomials over `Z` and `Q`: content, gcd, square-free
//! decomposition, exact evaluation at rationals, root bounds.

use super::dense::UPoly;
use super::modular::{coprime_mod, squarefree_mod};
use crate::error::AlgebraError;
use crate::exact::traits::{Abs, Gcd, Lcm, Sign, UnsignedAbs};
use crate::exact::traits::{IsPowerOf2, SignificantBits};
use crate::exact::{Integer, Natural, Rational, RationalInterval};
use std::cmp::Ordering;

/// Dense polynomial with integer coefficients.
pub type ZPoly = UPoly<Integer>;
/// Dense polynomial with rational coefficients.
pub type QPoly = UPoly<Rational>;

impl ZPoly {
    /// The content: the gcd of the coefficients, with the sign of the leading coefficient
    /// (so `primitive_part` has a positive leading coefficient). Zero for the zero polynomial.
    pub fn content(&self) -> Integer {
        let mut g = Natural::from(0u32);
        for c in self.coeffs() {
            g = g.gcd(c.unsigned_abs_ref());
            if g == 1u32 {
                break;
            }
        }
        let g = Integer::from(g);
        match self.leading_coeff_ref() {
            Some(lc) if *lc < 0 => -g,
            _ => g,
        }
    }

    /// `self / content(self)`: primitive, with a positive leading coefficient.
    pub fn primitive_part(&self) -> ZPoly {
        if self.is_zero() {
            return ZPoly::zero();
        }
        let c = self.content();
        if c == 1 {
            self.clone()
        } else {
            self.div_exact_scalar(&c)
                .expect("the content (nonzero) divides every coefficient")
        }
    }

    /// `gcd(self, other)` in `Z[x]`, primitive with positive leading coefficient (the gcd of
    /// the contents times the primitive gcd). `gcd(0, 0) = 0`.
    ///
    /// Algorithm: primitive polynomial remainder sequence (pseudo-remainders made primitive at
    /// each step), which keeps coefficient growth polynomial. The subresultant PRS in
    /// [`crate::resultant`] is its independent twin.
    ///
    /// ```
    /// use resultant_toolkit::poly::ZPoly;
    /// let f = ZPoly::from_i64s(&[-1, 0, 1]); // x^2 - 1
    /// let g = ZPoly::from_i64s(&[1, 2, 1]); // (x + 1)^2
    /// assert_eq!(f.gcd(&g), ZPoly::from_i64s(&[1, 1]));
    /// ```
    pub fn gcd(&self, other: &ZPoly) -> ZPoly {
        // shortcut: coprimality proved modulo 2^61 - 1 (`poly::modular`); the gcd is then the
        // gcd of the contents
        let (da, db) = (self.degree().unwrap_or(0), other.degree().unwrap_or(0));
        if da > 0 && db > 0 {
            let (hi, lo) = if da >= db {
                (self, other)
            } else {
                (other, self)
            };
            if coprime_mod_test(hi, lo) {
                return ZPoly::constant(Integer::from(
                    self.content()
                        .unsigned_abs()
                        .gcd(other.content().unsigned_abs()),
                ));
            }
        }
        self.gcd_prs(other)
    }

    /// [`ZPoly::gcd`] by the primitive PRS alone (no modular shortcut): the reference twin.
    pub(crate) fn gcd_prs(&self, other: &ZPoly) -> ZPoly {
        if self.is_zero() {
            return other.abs_normalized();
        }
        if other.is_zero() {
            return self.abs_normalized();
        }
        let c = Integer::from(
            self.content()
                .unsigned_abs()
                .gcd(other.content().unsigned_abs()),
        );
        let (mut a, mut b) = (self.primitive_part(), other.primitive_part());
        if a.degree() < b.degree() {
            std::mem::swap(&mut a, &mut b);
        }
        while !b.is_zero() {
            let r = a.pseudo_rem(&b).expect("b nonzero");
            a = b;
            b = r.primitive_part();
        }
        a.primitive_part().scale(&c)
    }

    fn abs_normalized(&self) -> ZPoly {
        match self.leading_coeff_ref() {
            Some(lc) if *lc < 0 => self.neg(),
            _ => self.clone(),
        }
    }

    /// Square-free decomposition (Yun's algorithm): primitive, pairwise coprime, square-free
    /// `s_1, ..., s_k` with `primitive_part(self) = s_1 s_2^2 ... s_k^k` (constant factors
    /// `s_i = 1` included so that the index is the multiplicity). Empty for constants.
    ///
    /// ```
    /// use resultant_toolkit::poly::ZPoly;
    /// // (x - 1)(x + 2)^3
    /// let p = ZPoly::from_i64s(&[-1, 1]).mul(&ZPoly::from_i64s(&[2, 1]).pow(3));
    /// let parts = p.squarefree_decomposition();
    /// assert_eq!(parts.len(), 3);
    /// assert_eq!(parts[0], ZPoly::from_i64s(&[-1, 1]));
    /// assert_eq!(parts[2], ZPoly::from_i64s(&[2, 1]));
    /// ```
    pub fn squarefree_decomposition(&self) -> Vec<ZPoly> {
        let f = self.primitive_part();
        if f.degree().unwrap_or(0) == 0 {
            return Vec::new();
        }
        if squarefree_mod_test(&f) {
            return vec![f];
        }
        let df = f.derivative();
        let a0 = f.gcd(&df);
        let mut b = f.div_exact(&a0).expect("gcd divides");
        let mut c = df.div_exact(&a0).expect("gcd divides");
        let mut d = c.sub(&b.derivative());
        let mut out = Vec::new();
        loop {
            let a = b.gcd(&d);
            out.push(a.clone());
            b = b.div_exact(&a).expect("gcd divides");
            if b.degree().unwrap_or(0) == 0 {
                break;
            }
            c = d.div_exact(&a).expect("gcd divides");
            d = c.sub(&b.derivative());
        }
        while out.last().is_some_and(|p| p.degree() == Some(0)) {
            out.pop();
        }
        out
    }

    /// The square-free part `self / gcd(self, self')`, primitive with positive leading
    /// coefficient: the product of the distinct irreducible factors. Zero stays zero.
    pub fn squarefree_part(&self) -> ZPoly {
        if self.is_zero() {
            return ZPoly::zero();
        }
        let f = self.primitive_part();
        if f.degree() == Some(0) {
            return ZPoly::constant(Integer::from(1));
        }
        if squarefree_mod_test(&f) {
            return f;
        }
        let g = f.gcd(&f.derivative());
        f.div_exact(&g).expect("gcd divides").primitive_part()
    }

    /// `true` iff `gcd(self, self') = 1` (no repeated factor). Constants are square-free.
    pub fn is_squarefree(&self) -> bool {
        match self.degree() {
            None => false,
            Some(0) => true,
            Some(_) => {
                squarefree_mod_test(self) || self.gcd(&self.derivative()).degree() == Some(0)
            }
        }
    }

    /// `q^n self(p/q)` for `n = deg self`: an integer with the sign of `self(p/q)` when `q > 0`.
    /// (Homogenised Horner scheme; no rational arithmetic.)
    pub fn eval_homogeneous(&self, p: &Integer, q: &Integer) -> Integer {
        let mut acc = Integer::from(0);
        let mut qpow = Integer::from(1);
        // acc = sum c_i p^i q^(n-i): Horner from the top, multiplying lower terms by q.
        for (k, c) in self.coeffs().iter().rev().enumerate() {
            if k == 0 {
                acc = c.clone();
            } else {
                qpow *= q;
                acc = acc * p + c * &qpow;
            }
        }
        acc
    }

    /// The exact value `self(x)` at a rational.
    pub fn eval_rational(&self, x: &Rational) -> Rational {
        let mut acc = Rational::from(0u32);
        for c in self.coeffs().iter().rev() {
            acc = acc * x + Rational::from(c);
        }
        acc
    }

    /// The sign of `self(x)` at a rational `x`: -1, 0 or 1 (exact).
    ///
    /// ```
    /// use resultant_toolkit::poly::ZPoly;
    /// use resultant_toolkit::exact::ratio;
    /// let p = ZPoly::from_i64s(&[-2, 0, 1]); // x^2 - 2
    /// assert_eq!(p.sign_at(&ratio(7, 5)), -1);
    /// assert_eq!(p.sign_at(&ratio(3, 2)), 1);
    /// ```
    pub fn sign_at(&self, x: &Rational) -> i32 {
        if self.is_zero() {
            return 0;
        }
        let (n, d) = (x.numerator_ref(), x.denominator_ref());
        let n = if *x < 0u32 {
            -Integer::from(n)
        } else {
            Integer::from(n)
        };
        if d.is_power_of_2() {
            // x = n / 2^k: the homogenised value with shifts instead of multiplications by
            // powers of the denominator (the same integer as `eval_homogeneous(n, 2^k)`)
            let k = d.significant_bits() - 1;
            return ordering_sign(self.eval_homogeneous_pow2(&n, k).sign());
        }
        ordering_sign(self.eval_homogeneous(&n, &Integer::from(d.clone())).sign())
    }

    /// `sum c_i p^i 2^(k (n - i))` (`n` the degree): [`Self::eval_homogeneous`] at `(p, 2^k)`,
    /// by Horner's scheme in `p` with each lower coefficient shifted into place.
    fn eval_homogeneous_pow2(&self, p: &Integer, k: u64) -> Integer {
        let c = self.coeffs();
        let Some((top, rest)) = c.split_last() else {
            return Integer::from(0);
        };
        let mut acc = top.clone();
        for (j, ci) in rest.iter().rev().enumerate() {
            acc *= p;
            if *ci != 0u32 {
                acc += ci << (k * (j as u64 + 1));
            }
        }
        acc
    }

    /// The sign of `self` at `+infinity` (`positive = true`) or `-infinity`: the sign of the
    /// leading term there. 0 only for the zero polynomial.
    pub fn sign_at_infinity(&self, positive: bool) -> i32 {
        match (self.degree(), self.leading_coeff_ref()) {
            (Some(n), Some(lc)) => {
                let s = ordering_sign(lc.sign());
                if positive || n % 2 == 0 {
                    s
                } else {
                    -s
                }
            }
            _ => 0,
        }
    }

    /// `self(x + c)` for a rational shift `c = p/q`, returned as the primitive integer
    /// polynomial `q^n self(x + p/q)` scaled to be primitive (same roots, shifted by `-c`).
    pub fn shift_rational(&self, c: &Rational) -> ZPoly {
        let (p, q) = split(c);
        // q^n f(x + p/q) = q^n f((q x + p)/q) = homogenised composition.
        let Some(n) = self.degree() else {
            return ZPoly::zero();
        };
        let lin = ZPoly::new(vec![p, q.clone()]);
        let mut acc = ZPoly::zero();
        let mut qpow = Integer::from(1);
        for (k, coef) in self.coeffs().iter().rev().enumerate() {
            if k > 0 {
                qpow *= &q;
            }
            let _ = n;
            acc = acc.mul(&lin).add(&ZPoly::constant(coef * &qpow));
        }
        acc.primitive_part()
    }

    /// Fujiwara's bound as a power of two: every complex root `z` has `|z| < 2^e` where
    /// `e` is returned; `None` for constants.
    ///
    /// Fujiwara: `|z| <= 2 max_i |a_{n-i}/a_n|^{1/i}` (the `i = n` term halved). With bit
    /// lengths `|a| < 2^{bits(a)}` and `|a_n| >= 2^{bits(a_n)-1}`, each term is below
    /// `2^{ceil((bits(a_{n-i}) - bits(a_n) + 1)/i)}`.
    pub fn root_bound_log2(&self) -> Option<i64> {
        let n = self.degree().filter(|&n| n > 0)?;
        let lc_bits = self.coeffs()[n].significant_bits() as i64;
        let mut best = i64::MIN;
        for i in 1..=n {
            let c = &self.coeffs()[n - i];
            if *c == 0 {
                continue;
            }
            let num = c.significant_bits() as i64 - lc_bits + 1;
            let e = num.div_euclid(i as i64) + i64::from(num.rem_euclid(i as i64) != 0);
            best = best.max(e);
        }
        if best == i64::MIN {
            // only the leading term: all roots are 0
            return Some(0);
        }
        Some(best + 1)
    }

    /// Cauchy's bound `1 + max_i |a_i / a_n|` (exact rational): every complex root has
    /// modulus strictly below it. `None` for constants.
    pub fn cauchy_bound(&self) -> Option<Rational> {
        let n = self.degree().filter(|&n| n > 0)?;
        let lc = Rational::from(self.coeffs()[n].clone().abs());
        let m = self.coeffs()[..n]
            .iter()
            .map(|c| Rational::from(c.clone().abs()) / &lc)
            .max()
            .unwrap_or_else(|| Rational::from(0u32));
        Some(m + Rational::from(1u32))
    }

    /// Converts to a rational polynomial.
    pub fn to_qpoly(&self) -> QPoly {
        self.map(|c| Rational::from(c))
    }
}

impl QPoly {
    /// The primitive integer polynomial with the same roots: `self` times the lcm of the
    /// denominators, divided by the content (positive leading coefficient).
    pub fn to_primitive_zpoly(&self) -> ZPoly {
        self.to_zpoly_with_denominator().0.primitive_part()
    }

    /// `(p, d)` with `d > 0` the lcm of the denominators and `p = d * self` in `Z[x]`.
    pub fn to_zpoly_with_denominator(&self) -> (ZPoly, Integer) {
        let mut l = Natural::from(1u32);
        for c in self.coeffs() {
            // zero and integer coefficients do not change the lcm (sparse inputs)
            if *c.denominator_ref() != 1u32 {
                l = l.lcm(c.denominator_ref());
            }
        }
        let li = Integer::from(l);
        let p = ZPoly::new(
            self.coeffs()
                .iter()
                .map(|c| {
                    if *c == 0u32 {
                        return Integer::from(0);
                    }
                    let (n, d) = split(c);
                    n * (&li / d)
                })
                .collect(),
        );
        (p, li)
    }

    /// Division with remainder over the field `Q`: `self = q d + r`, `deg r < deg d`.
    pub fn div_rem(&self, d: &QPoly) -> Result<(QPoly, QPoly), AlgebraError> {
        let n = d.degree().ok_or(AlgebraError::DivisionByZero {
            context: "polynomial division",
        })?;
        let Some(m) = self.degree() else {
            return Ok((QPoly::zero(), QPoly::zero()));
        };
        if m < n {
            return Ok((QPoly::zero(), self.clone()));
        }
        let inv = Rational::from(1u32) / d.leading_coeff();
        let mut r = self.coeffs().to_vec();
        let mut q = vec![Rational::from(0u32); m - n + 1];
        for k in (0..=m - n).rev() {
            let t = &r[n + k] * &inv;
            for j in 0..=n {
                let s = &t * &d.coeffs()[j];
                r[k + j] -= s;
            }
            q[k] = t;
        }
        r.truncate(n);
        Ok((QPoly::new(q), QPoly::new(r)))
    }

    /// The monic gcd over `Q` (Euclid's algorithm); `gcd(0, 0) = 0`.
    pub fn gcd(&self, other: &QPoly) -> QPoly {
        let (mut a, mut b) = (self.clone(), other.clone());
        while !b.is_zero() {
            let r = a.div_rem(&b).expect("b nonzero").1;
            a = b;
            b = r;
        }
        a.monic()
    }

    /// `self / lc(self)` (zero stays zero).
    pub fn monic(&self) -> QPoly {
        match self.leading_coeff_ref() {
            Some(lc) if *lc != 1u32 => {
                let inv = Rational::from(1u32) / lc;
                self.scale(&inv)
            }
            _ => self.clone(),
        }
    }

    /// The exact value at a rational.
    pub fn eval_rational(&self, x: &Rational) -> Rational {
        self.eval(x)
    }

    /// An enclosure of `{p(x) : x in X}` by Horner's scheme in exact rational interval
    /// arithmetic ([`RationalInterval`]): it contains every value (each operation encloses its
    /// exact range), and it is the point `p(x)` when `X` is the point `x`. Overestimation grows
    /// with the width of `X` (the dependency effect), so callers refine `X` until a sign is
    /// decided.
    ///
    /// ```
    /// use resultant_toolkit::exact::{Rational, RationalInterval};
    /// use resultant_toolkit::poly::QPoly;
    /// let p = QPoly::new(vec![Rational::from(-2), Rational::from(0u32), Rational::from(1u32)]);
    /// let x = RationalInterval::new(Rational::from(1u32), Rational::from(2u32));
    /// let v = p.eval_interval(&x); // x^2 - 2 on [1, 2]
    /// assert!(v.lo <= Rational::from(-1) && v.hi >= Rational::from(2u32));
    /// ```
    pub fn eval_interval(&self, x: &RationalInterval) -> RationalInterval {
        let mut acc = RationalInterval::point(Rational::from(0u32));
        for c in self.coeffs().iter().rev() {
            acc = acc.mul(x).add(&RationalInterval::point(c.clone()));
        }
        acc
    }
}

/// Numerator and (positive) denominator of a rational, as integers.
pub fn split(q: &Rational) -> (Integer, Integer) {
    let (n, d) = q.to_numerator_and_denominator();
    let n = Integer::from(n);
    (if *q < 0u32 { -n } else { n }, Integer::from(d))
}

/// `Ordering` to -1/0/1.
pub(crate) fn ordering_sign(o: Ordering) -> i32 {
    match o {
        Ordering::Less => -1,
        Ordering::Equal => 0,
        Ordering::Greater => 1,
    }
}

/// Serde of [`ZPoly`]: the coefficients as exact decimal strings, lowest degree first
/// (`[]` is the zero polynomial).
impl serde::Serialize for ZPoly {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(self.coeffs().iter().map(|c| c.to_string()))
    }
}

impl<'de> serde::Deserialize<'de> for ZPoly {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        use serde::de::Error;
        let v = Vec::<String>::deserialize(d)?;
        let c: Result<Vec<Integer>, D::Error> = v
            .iter()
            .map(|s| {
                <Integer as std::str::FromStr>::from_str(s.trim())
                    .map_err(|_| D::Error::custom(format!("not an integer coefficient: \"{s}\"")))
            })
            .collect();
        Ok(ZPoly::new(c?))
    }
}

/// Serde of [`QPoly`]: the coefficients as exact strings (`"-3/7"`), lowest degree first.
impl serde::Serialize for QPoly {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(self.coeffs().iter().map(|c| c.to_string()))
    }
}

impl<'de> serde::Deserialize<'de> for QPoly {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        use serde::de::Error;
        let v = Vec::<String>::deserialize(d)?;
        let c: Result<Vec<Rational>, D::Error> = v
            .iter()
            .map(|s| crate::exact::parse_number(s).map_err(D::Error::custom))
            .collect();
        Ok(QPoly::new(c?))
    }
}

/// `true` if `a` (degree >= 1) and `b` are proved coprime over `Q` modulo `2^61 - 1`
/// (`poly::modular`; a `false` proves nothing).
pub(crate) fn coprime_mod_test(a: &ZPoly, b: &ZPoly) -> bool {
    coprime_mod(a.coeffs(), b.coeffs())
}

/// `true` if `p` is proved square-free by the modular test (`poly::modular`; a `false` proves
/// nothing). Constants count as square-free.
pub(crate) fn squarefree_mod_test(p: &ZPoly) -> bool {
    squarefree_mod(p.coeffs())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::ratio;
    use crate::poly::Ring;

    fn z(c: &[i64]) -> ZPoly {
        ZPoly::from_i64s(c)
    }

    #[test]
    fn pseudo_division_identity() {
        let f = z(&[3, -1, 4, 1, -5, 9]);
        let g = z(&[2, 0, -7]);
        let (q, r) = f.pseudo_div_rem(&g).unwrap();
        let lc_pow = Integer::from(-7).pow(4);
        assert_eq!(f.scale(&lc_pow), q.mul(&g).add(&r));
        assert!(r.degree() < g.degree());
    }

    #[test]
    fn exact_division_detects_remainders() {
        let f = z(&[-1, 0, 1]);
        assert_eq!(f.div_exact(&z(&[1, 1])).unwrap(), z(&[-1, 1]));
        assert!(f.div_exact(&z(&[2, 1])).is_err());
        assert!(f.div_exact(&ZPoly::zero()).is_err());
        assert!(z(&[1, 1]).div_exact(&z(&[0, 0, 2])).is_err());
        assert!(z(&[2, 4]).div_exact(&z(&[3])).is_err());
    }

    #[test]
    fn gcd_with_content() {
        let f = z(&[-2, 0, 2]); // 2(x^2 - 1)
        let g = z(&[4, 4]); // 4(x + 1)
        assert_eq!(f.gcd(&g), z(&[2, 2]));
        assert_eq!(ZPoly::zero().gcd(&z(&[-3, -1])), z(&[3, 1]));
        assert_eq!(z(&[1, 1]).gcd(&z(&[1, -1])), z(&[1]));
    }

    #[test]
    fn squarefree_of_product_with_multiplicities() {
        let a = z(&[-1, 1]);
        let b = z(&[1, 0, 1]);
        let c = z(&[3, 2]);
        let p = a.mul(&b.pow(2)).mul(&c.pow(4)).scale(&Integer::from(-6));
        let parts = p.squarefree_decomposition();
        assert_eq!(parts, vec![a.clone(), b.clone(), z(&[1]), c.clone()]);
        assert_eq!(p.squarefree_part(), a.mul(&b).mul(&c));
        assert!(!p.is_squarefree());
        assert!(a.mul(&b).is_squarefree());
    }

    #[test]
    fn evaluation_and_signs() {
        let p = z(&[-2, 0, 1]);
        assert_eq!(p.eval_rational(&ratio(3, 2)), ratio(1, 4));
        assert_eq!(p.sign_at(&ratio(-3, 2)), 1);
        assert_eq!(p.sign_at(&ratio(0, 1)), -1);
        assert_eq!(z(&[-1, 1]).sign_at(&ratio(1, 1)), 0);
        let cubic = z(&[0, 0, 0, -1]);
        assert_eq!(cubic.sign_at_infinity(true), -1);
        assert_eq!(cubic.sign_at_infinity(false), 1);
    }

    #[test]
    fn shifts_and_scalings() {
        let p = z(&[1, 2, 3]);
        assert_eq!(p.taylor_shift(&Integer::from(1)), z(&[6, 8, 3]));
        assert_eq!(p.scale_variable(&Integer::from(2)), z(&[1, 4, 12]));
        assert_eq!(p.reverse(), z(&[3, 2, 1]));
        // roots of x^2 - 1/4 shifted by -1/2: (x+1/2)^2 - 1/4 = x^2 + x
        let q = z(&[-1, 0, 4]);
        assert_eq!(q.shift_rational(&ratio(1, 2)), z(&[0, 1, 1]));
    }

    #[test]
    fn root_bounds_hold() {
        // roots 1000 and -1/1000
        let p = z(&[1, 1000]).mul(&z(&[-1000, 1]));
        let e = p.root_bound_log2().unwrap();
        assert!((Integer::from(1) << (e as u64)) > 1000);
        assert!(p.cauchy_bound().unwrap() > 1000u32);
        assert_eq!(z(&[0, 0, 5]).root_bound_log2(), Some(0));
    }

    #[test]
    fn rational_to_integer_polynomial() {
        let q = QPoly::new(vec![ratio(1, 2), ratio(-1, 3), ratio(2, 1)]);
        assert_eq!(q.to_primitive_zpoly(), z(&[3, -2, 12]));
        let (p, d) = q.to_zpoly_with_denominator();
        assert_eq!((p, d), (z(&[3, -2, 12]), Integer::from(6)));
        let a = QPoly::new(vec![ratio(-1, 1), ratio(0, 1), ratio(1, 1)]);
        let b = QPoly::new(vec![ratio(1, 2), ratio(1, 2)]);
        assert_eq!(a.gcd(&b), QPoly::new(vec![ratio(1, 1), ratio(1, 1)]));
    }

    proptest::proptest! {
        #![proptest_config(proptest::test_runner::Config::with_cases(64))]
        /// The modular shortcut of `gcd` agrees with the primitive PRS, with and without a
        /// planted common factor, and the square-free shortcuts with Yun's algorithm.
        #[test]
        fn gcd_shortcut_agrees_with_prs(
            a in proptest::collection::vec(-1000i64..1000, 1..6),
            b in proptest::collection::vec(-1000i64..1000, 1..6),
            c in proptest::collection::vec(-30i64..30, 1..4),
            plant in proptest::bool::ANY,
        ) {
            let (mut f, mut g) = (z(&a), z(&b));
            if plant {
                f = f.mul(&z(&c));
                g = g.mul(&z(&c));
            }
            proptest::prop_assert_eq!(f.gcd(&g), f.gcd_prs(&g));
            let h = f.mul(&f).mul(&g);
            if !h.is_zero() {
                let sq = h.squarefree_part();
                let prs = {
                    let p = h.primitive_part();
                    if p.degree() == Some(0) { z(&[1]) } else {
                        p.div_exact(&p.gcd_prs(&p.derivative())).unwrap().primitive_part()
                    }
                };
                proptest::prop_assert_eq!(sq, prs);
                let parts = h.squarefree_decomposition();
                let mut prod = z(&[1]);
                for (i, s) in parts.iter().enumerate() {
                    prod = prod.mul(&s.pow(i as u32 + 1));
                }
                if h.degree().unwrap_or(0) > 0 {
                    proptest::prop_assert_eq!(prod, h.primitive_part());
                }
            }
        }
    }
}
