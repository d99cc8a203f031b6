//! The reduced system of the generic branch: `F1`, `F2` and `R(y) = Res_x(F1, F2)` for given
//! numbers (exact rationals).
//!
//! With `x = alpha2/alpha3`, `y = gamma2/gamma1` (the paper's `gamma21`) and
//! `J21 = (J2-J1)/(J3-J1)`, `J32 = (J3-J2)/(J3-J1)`:
//!
//! ```text
//! F1 = a_gamma^2 (1 + y^2 + (J21 x y)^2) - (a1 + a2 y - a3 J21 x y)^2      (|gamma| = 1)
//! F2 = a_alpha^2 (1 + x^2 + (J32 x y)^2) - (a3 + a2 x - a1 J32 x y)^2      (|alpha| = 1)
//! ```
//!
//! Both are quadratics in `x` with coefficients in `Q[y]`; `R` is their resultant with formal
//! degrees (2, 2), of degree at most 8 in `y`.

use super::input::Problem;
use crate::exact::traits::ExactFrom;
use crate::exact::traits::{
    AddMulAssign, DivExact, Gcd, IsPowerOf2, Lcm, SubMulAssign, UnsignedAbs,
};
use crate::exact::{Integer, Natural, Rational};
use crate::poly::{QPoly, UPoly, ZPoly};
use crate::resultant::first_subresultant_quadratics;

/// A polynomial in `x` whose coefficients are polynomials in `y`.
pub type XYPoly = UPoly<QPoly>;

fn q(v: &[Rational]) -> QPoly {
    QPoly::new(v.to_vec())
}

/// The generic-branch system of a problem, instantiated exactly.
#[derive(Debug, Clone)]
pub struct ReducedSystem {
    /// `F1` as a quadratic in `x` over `Q[y]` (the condition `|gamma| = 1`).
    pub f1: XYPoly,
    /// `F2` as a quadratic in `x` over `Q[y]` (the condition `|alpha| = 1`).
    pub f2: XYPoly,
}

impl ReducedSystem {
    /// Builds `F1` and `F2` for a validated problem.
    ///
    /// Coefficients in `x` (each a polynomial in `y`):
    /// `F1 = J21^2 (a_gamma^2 - a3^2) y^2 x^2 + 2 a3 J21 y (a1 + a2 y) x + a_gamma^2 (1 + y^2) - (a1 + a2 y)^2`,
    /// `F2 = (a_alpha^2 (1 + J32^2 y^2) - (a2 - a1 J32 y)^2) x^2 - 2 a3 (a2 - a1 J32 y) x + a_alpha^2 - a3^2`.
    pub fn new(p: &Problem) -> ReducedSystem {
        let [a1, a2, a3] = p.a().clone();
        let [aa, _, ag] = p.b().clone();
        let (j21, j32) = (p.j21(), p.j32());
        let zero = Rational::from(0u32);
        let two = Rational::from(2u32);
        let ag2 = &ag * &ag;
        let aa2 = &aa * &aa;
        // F1 coefficients
        let f1_x2 = q(&[zero.clone(), zero.clone(), &j21 * &j21 * (&ag2 - &a3 * &a3)]);
        let f1_x1 = q(&[
            zero.clone(),
            &two * &a3 * &j21 * &a1,
            &two * &a3 * &j21 * &a2,
        ]);
        let f1_x0 = q(&[&ag2 - &a1 * &a1, -(&two * &a1 * &a2), &ag2 - &a2 * &a2]);
        // F2 coefficients: u = a2 - a1 J32 y
        let f2_x2 = q(&[
            &aa2 - &a2 * &a2,
            &two * &a1 * &a2 * &j32,
            (&aa2 - &a1 * &a1) * &j32 * &j32,
        ]);
        let f2_x1 = q(&[-(&two * &a3 * &a2), &two * &a3 * &a1 * &j32]);
        let f2_x0 = q(&[&aa2 - &a3 * &a3]);
        ReducedSystem {
            f1: UPoly::new(vec![f1_x0, f1_x1, f1_x2]),
            f2: UPoly::new(vec![f2_x0, f2_x1, f2_x2]),
        }
    }

    /// The coefficient `[C, B, A]` of `F = A x^2 + B x + C` (formal degree 2; zero
    /// polynomials where a coefficient vanishes).
    pub fn coefficients(f: &XYPoly) -> [QPoly; 3] {
        [f.coeff(0), f.coeff(1), f.coeff(2)]
    }

    /// `R(y) = Res_x(F1, F2)` with formal degrees (2, 2): `(A1 C2 - A2 C1)^2 - (A1 B2 - A2 B1)(B1 C2 - B2 C1)`.
    ///
    /// Computed fraction-free: with `L_i` the lcm of the denominators of `F_i`, the closed form
    /// runs on the integer polynomials `L_1 F1`, `L_2 F2` (no rational normalisation inside)
    /// and the result is divided by `L_1^2 L_2^2` once (the closed form is homogeneous of degree
    /// 2 in the coefficients of each polynomial). Equal to
    /// [`crate::resultant::resultant_quadratics`] of `F1`,
    /// `F2` (checked in the tests).
    pub fn resultant(&self) -> QPoly {
        let clear = |f: &XYPoly| -> ([ZPoly; 3], Integer) {
            let mut l = Natural::from(1u32);
            for c in f.coeffs() {
                for q in c.coeffs() {
                    l = l.lcm(q.denominator_ref());
                }
            }
            let li = Rational::from(Integer::from(l.clone()));
            let z = [0, 1, 2].map(|i| f.coeff(i).map(|q| Integer::exact_from(&(q * &li))));
            (z, Integer::from(l))
        };
        let (z1, l1) = clear(&self.f1);
        let (z2, l2) = clear(&self.f2);
        let r = closed_form_z(&z1, &z2).0;
        let sc = Rational::from((&l1 * &l1) * (&l2 * &l2));
        r.map(|c| Rational::from(c.clone()) / &sc)
    }

    /// The first subresultant `S_1 = s11(y) x + s10(y)` with `s11 = A1 B2 - A2 B1`,
    /// `s10 = A1 C2 - A2 C1`; at a root `y*` of `R` with `s11(y*) != 0` the common root is
    /// `x* = -s10(y*)/s11(y*)`.
    pub fn first_subresultant(&self) -> (QPoly, QPoly) {
        first_subresultant_quadratics(&self.f1, &self.f2)
    }

    /// `F1(x, y)` and `F2(x, y)` at rationals.
    pub fn eval(&self, x: &Rational, y: &Rational) -> (Rational, Rational) {
        let ev = |f: &XYPoly| f.map(|c| c.eval(y)).eval(x);
        (ev(&self.f1), ev(&self.f2))
    }
}

/// `R` as the primitive integer polynomial with positive leading coefficient (same roots).
pub fn primitive_resultant(r: &QPoly) -> ZPoly {
    r.to_primitive_zpoly()
}

pub(super) mod exact_counts;

/// The generic-branch system with integer coefficients, after clearing denominators once.
///
/// With `D` the lcm of the denominators of `a1, a2, a3, a_alpha, a_gamma` (so `a_i = n_i / D`
/// etc.) and `J_i = m_i / L`, put `u = m2 - m1`, `w = m3 - m2`, `s = m3 - m1` (so
/// `J21 = u/s`, `J32 = w/s`) and `x = s X`. Then `D^2 F1(s X, y)` and `D^2 F2(s X, y)` are
/// quadratics in `X` with coefficients in `Z[y]`:
///
/// ```text
/// A1 = u^2 (ng^2 - n3^2) y^2,        B1 = 2 n3 u (n1 y + n2 y^2),
/// C1 = (ng^2 - n1^2) - 2 n1 n2 y + (ng^2 - n2^2) y^2,
/// A2 = (na^2 - n2^2) s^2 + 2 n1 n2 w s y + (na^2 - n1^2) w^2 y^2,
/// B2 = -2 n3 n2 s + 2 n3 n1 w y,     C2 = na^2 - n3^2.
/// ```
///
/// Their resultant in `X` is `Res_X = D^8 s^4 R` (the closed form is homogeneous of degree 2 in
/// each polynomial's coefficients, and `A -> A s^2`, `B -> B s` multiplies it by `s^4`), and the
/// first subresultant gives `X* = -(A1 C2 - A2 C1)/(A1 B2 - A2 B1)`, `x* = s X*`.
#[derive(Debug, Clone)]
pub(crate) struct IntegerSystem {
    /// `[C1, B1, A1]` in `Z[y]`.
    pub(crate) f1: [ZPoly; 3],
    /// `[C2, B2, A2]` in `Z[y]`.
    pub(crate) f2: [ZPoly; 3],
    /// `D^8 s^4 >= 0` (zero only when `J1 = J3`, where `x = s X` degenerates).
    pub(crate) scale: Natural,
    /// The odd part of `|s|` when `D` is a power of two and it fits a `u64` (then the odd part
    /// of the scale is its fourth power): the reduction's gcd in machine words.
    odd_s_word: Option<u64>,
}

/// `p q - r s` in `Z[y]` with fused multiply-adds into one buffer (zero terms skipped).
fn mul_sub_z(p: &ZPoly, q: &ZPoly, r: &ZPoly, s: &ZPoly) -> ZPoly {
    let len = (p.coeffs().len() + q.coeffs().len()).max(r.coeffs().len() + s.coeffs().len());
    let mut out = vec![Integer::from(0); len.saturating_sub(1).max(1)];
    for (i, x) in p.coeffs().iter().enumerate() {
        if *x == 0 {
            continue;
        }
        for (j, y) in q.coeffs().iter().enumerate() {
            if *y != 0 {
                out[i + j].add_mul_assign(x, y);
            }
        }
    }
    for (i, x) in r.coeffs().iter().enumerate() {
        if *x == 0 {
            continue;
        }
        for (j, y) in s.coeffs().iter().enumerate() {
            if *y != 0 {
                out[i + j].sub_mul_assign(x, y);
            }
        }
    }
    ZPoly::new(out)
}

/// `((A1 C2 - A2 C1)^2 - (A1 B2 - A2 B1)(B1 C2 - B2 C1), A1 B2 - A2 B1)` for `[C, B, A]` in
/// `Z[y]`; the square by `sum ac_i^2 y^(2i) + 2 sum_{i<j} ac_i ac_j y^(i+j)`.
fn closed_form_z(f1: &[ZPoly; 3], f2: &[ZPoly; 3]) -> (ZPoly, ZPoly) {
    let [c1, b1, a1] = f1;
    let [c2, b2, a2] = f2;
    let ab = mul_sub_z(a1, b2, a2, b1);
    let ac = mul_sub_z(a1, c2, a2, c1);
    let bc = mul_sub_z(b1, c2, b2, c1);
    let z = ZPoly::zero();
    let mut r = mul_sub_z(&z, &z, &ab, &bc).into_coeffs();
    let a = ac.coeffs();
    let need = (2 * a.len()).saturating_sub(1);
    if r.len() < need {
        r.resize(need, Integer::from(0));
    }
    let mut cross = vec![Integer::from(0); need];
    for i in 0..a.len() {
        if a[i] == 0 {
            continue;
        }
        r[2 * i].add_mul_assign(&a[i], &a[i]);
        for j in i + 1..a.len() {
            if a[j] != 0 {
                cross[i + j].add_mul_assign(&a[i], &a[j]);
            }
        }
    }
    for (x, c) in r.iter_mut().zip(cross) {
        if c != 0 {
            *x += c << 1u64;
        }
    }
    (ZPoly::new(r), ab)
}

fn zp(v: Vec<Integer>) -> ZPoly {
    ZPoly::new(v)
}

impl IntegerSystem {
    /// The integer system of a validated problem (see the type documentation).
    pub(crate) fn new(p: &Problem) -> IntegerSystem {
        let [a1, a2, a3] = p.a();
        let [aa, _, ag] = p.b();
        let mut d = Natural::from(1u32);
        for q in [a1, a2, a3, aa, ag] {
            d = d.lcm(q.denominator_ref());
        }
        let di = Rational::from(Integer::from(d.clone()));
        let num = |q: &Rational| Integer::exact_from(&(q * &di));
        let (n1, n2, n3, na, ng) = (num(a1), num(a2), num(a3), num(aa), num(ag));
        let j = p.moments();
        let mut l = Natural::from(1u32);
        for q in j {
            l = l.lcm(q.denominator_ref());
        }
        let li = Rational::from(Integer::from(l));
        let m: Vec<Integer> = j.iter().map(|q| Integer::exact_from(&(q * &li))).collect();
        let u = &m[1] - &m[0];
        let w = &m[2] - &m[1];
        let s = &m[2] - &m[0];
        let two = Integer::from(2);
        let z = Integer::from(0);
        let (n1s, n2s, n3s, nas, ngs) = (&n1 * &n1, &n2 * &n2, &n3 * &n3, &na * &na, &ng * &ng);
        let a1p = zp(vec![z.clone(), z.clone(), &u * &u * (&ngs - &n3s)]);
        let b1p = zp(vec![
            z.clone(),
            &two * &n3 * &u * &n1,
            &two * &n3 * &u * &n2,
        ]);
        let c1p = zp(vec![&ngs - &n1s, -(&two * &n1 * &n2), &ngs - &n2s]);
        let a2p = zp(vec![
            (&nas - &n2s) * &s * &s,
            &two * &n1 * &n2 * &w * &s,
            (&nas - &n1s) * &w * &w,
        ]);
        let b2p = zp(vec![-(&two * &n3 * &n2 * &s), &two * &n3 * &n1 * &w]);
        let c2p = zp(vec![&nas - &n3s]);
        IntegerSystem {
            f1: [c1p, b1p, a1p],
            f2: [c2p, b2p, a2p],
            odd_s_word: {
                let sa = (&s).unsigned_abs();
                let odd = &sa >> sa.trailing_zeros().unwrap_or(0);
                if d.is_power_of_2() {
                    u64::try_from(&odd).ok()
                } else {
                    None
                }
            },
            scale: {
                let s2 = (&s * &s).unsigned_abs();
                crate::exact::traits::Pow::pow(d, 8) * (&s2 * &s2)
            },
        }
    }

    #[cfg(test)]
    /// `(s11, s10) = (A1 B2 - A2 B1, A1 C2 - A2 C1)` in `Z[y]` (first subresultant in `X`).
    pub(crate) fn first_subresultant(&self) -> (ZPoly, ZPoly) {
        let [c1, b1, a1] = &self.f1;
        let [c2, b2, a2] = &self.f2;
        (mul_sub_z(a1, b2, a2, b1), mul_sub_z(a1, c2, a2, c1))
    }

    #[cfg(test)]
    /// `Res_X = D^8 s^4 R` in `Z[y]`, by the closed form.
    pub(crate) fn resultant(&self) -> ZPoly {
        closed_form_z(&self.f1, &self.f2).0
    }

    /// `(Res_X, s11)`, sharing the products.
    pub(crate) fn resultant_and_s11(&self) -> (ZPoly, ZPoly) {
        closed_form_z(&self.f1, &self.f2)
    }

    #[cfg(test)]
    /// `R` itself: `Res_X / (D^8 s^4)`, exact.
    pub(crate) fn rational_resultant(&self) -> QPoly {
        let sc = Rational::from(Integer::from(self.scale.clone()));
        self.resultant().map(|c| Rational::from(c.clone()) / &sc)
    }

    /// The coefficients of `R = Res_X / (D^8 s^4)`, lowest degree first, each as a reduced
    /// fraction `(numerator, denominator)` with `denominator > 0` and
    /// `gcd(numerator, denominator) = 1` (`(0, 1)` for a zero coefficient); `None` when
    /// `J1 = J3` (`s = 0`).
    ///
    /// The gcd with the known denominator splits off the power of two first:
    /// `gcd(c, 2^e o) = 2^min(e, v2(c)) gcd(c / 2^v2(c), o)` for odd `o`, which for binary
    /// floats (`D` a power of two) leaves only `gcd(., odd(s)^4)` against a short number.
    pub(crate) fn resultant_fractions(&self) -> Option<Vec<(Integer, Natural)>> {
        if self.scale == 0u32 {
            return None;
        }
        let e = self.scale.trailing_zeros().unwrap_or(0);
        let odd = &self.scale >> e;
        let one = Natural::from(1u32);
        let r = closed_form_z(&self.f1, &self.f2).0;
        let out = r
            .into_coeffs()
            .into_iter()
            .map(|c| {
                if c == 0 {
                    return (c, one.clone());
                }
                let neg = c < 0;
                let a = c.unsigned_abs();
                let t = a.trailing_zeros().unwrap_or(0);
                let k = t.min(e);
                let (n, g) = match self.odd_s_word {
                    Some(w) => {
                        // gcd(c', o^4) for odd c' = c / 2^t and a word o: the i-th round takes
                        // h = gcd(c', o) and divides it out of c', so after i rounds the
                        // factor of each prime p is p^min(v_p(c'), i v_p(o)); four rounds give
                        // gcd(c', o^4), and a round with h = 1 ends the loop early.
                        let mut rest = &a >> t;
                        let mut g = one.clone();
                        for _ in 0..4 {
                            let r = u64::try_from(&(&rest % Natural::from(w))).unwrap_or(0);
                            let h = gcd_u64(r, w);
                            if h == 1 {
                                break;
                            }
                            let hn = Natural::from(h);
                            rest = rest.div_exact(&hn);
                            g *= hn;
                        }
                        (rest << (t - k), g)
                    }
                    None => {
                        let g = if odd == 1u32 {
                            one.clone()
                        } else {
                            (&a >> t).gcd(&odd)
                        };
                        ((a >> k).div_exact(&g), g)
                    }
                };
                let d = (&self.scale >> k).div_exact(g);
                let n = Integer::from(n);
                (if neg { -n } else { n }, d)
            })
            .collect();
        Some(out)
    }
}

/// `gcd(a, b)` of machine words (`gcd(0, b) = b`).
fn gcd_u64(mut a: u64, mut b: u64) -> u64 {
    while a != 0 {
        (a, b) = (b % a, a);
    }
    b
}

/// `R`'s coefficients as the decimal strings of the reduced rationals, lowest degree first,
/// exactly `Rational::to_string` of [`Problem::resultant`]'s coefficients (`n`, `-n`, `n/d`,
/// `-n/d`), from the integer system's fractions ([`IntegerSystem::resultant_fractions`]); a
/// denominator equal to the previous coefficient's is converted once.
pub(crate) fn resultant_coefficient_strings(p: &Problem) -> Vec<String> {
    let Some(fr) = IntegerSystem::new(p).resultant_fractions() else {
        return p
            .resultant()
            .coeffs()
            .iter()
            .map(|c| c.to_string())
            .collect();
    };
    let mut prev: Option<(Natural, String)> = None;
    fr.into_iter()
        .map(|(n, d)| {
            let mut s = n.to_string();
            if d != 1u32 {
                s.push('/');
                match &prev {
                    Some((pd, ps)) if *pd == d => s.push_str(ps),
                    _ => {
                        let ds = d.to_string();
                        s.push_str(&ds);
                        prev = Some((d, ds));
                    }
                }
            }
            s
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::ratio;
    use crate::exact::traits::IsPowerOf2;
    use crate::gyrostat::InputOptions;
    use crate::resultant::resultant_quadratics;

    #[test]
    fn integer_system_gives_the_rational_resultant() {
        let mut cases = vec![Problem::from_numbers(
            ["1", "2", "3"].map(Into::into),
            ["2/7", "3/7", "6/7"].map(Into::into),
            ["1/9", "4/9", "8/9"].map(Into::into),
            InputOptions::default(),
        )
        .unwrap()];
        // binary doubles, not exactly unit; rational J with different denominators
        let f = crate::gyrostat::Number::Float;
        let a = [0.3f64, -0.5, 0.0];
        let n = (a[0] * a[0] + a[1] * a[1]).sqrt();
        let (c0, c1) = (0.6f64, -0.2f64);
        let c2 = (1.0 - c0 * c0 - c1 * c1).sqrt();
        cases.push(
            Problem::from_numbers(
                [ratio(3, 7), ratio(5, 4), ratio(9, 2)].map(crate::gyrostat::Number::Exact),
                [f(a[0] / n * 0.8), f(a[1] / n * 0.8), f(0.6)],
                [f(c0), f(c1), f(c2)],
                InputOptions::default(),
            )
            .unwrap(),
        );
        // every denominator a power of two (J21 = J32 = 1, binary doubles)
        cases.push(
            Problem::from_numbers(
                [f(1.0), f(2.0), f(3.0)],
                [f(a[0] / n * 0.8), f(a[1] / n * 0.8), f(0.6)],
                [f(c0), f(c1), f(c2)],
                InputOptions::default(),
            )
            .unwrap(),
        );
        let dyadic = ReducedSystem::new(&cases[2]).resultant();
        assert!(dyadic
            .coeffs()
            .iter()
            .all(|c| c.denominator_ref().is_power_of_2()));
        for p in &cases {
            let sys = IntegerSystem::new(p);
            let red = ReducedSystem::new(p);
            let r = red.resultant();
            assert_eq!(r, resultant_quadratics(&red.f1, &red.f2));
            assert_eq!(sys.rational_resultant(), r);
            assert_eq!(sys.resultant().primitive_part(), r.to_primitive_zpoly());
            // s11, s10 in X = x / s are positive multiples of the rational ones in x
            let (s11, s10) = ReducedSystem::new(p).first_subresultant();
            let (z11, z10) = sys.first_subresultant();
            assert_eq!(z11.primitive_part(), s11.to_primitive_zpoly());
            assert_eq!(z10.primitive_part(), s10.to_primitive_zpoly());
        }
    }

    #[test]
    fn coefficient_strings_are_the_reduced_rationals() {
        // moments with s = J3 - J1 of odd parts 1, 3^5, 3^4 5^3 7 and 3^41 > 2^64 (the word
        // and the big-number gcd), binary-double and decimal vectors (D a power of two or not)
        let f = crate::gyrostat::Number::Float;
        let mut seen_word = [false; 2];
        let mut seen_nontrivial = false;
        let big = (crate::exact::traits::Pow::pow(Integer::from(3u32), 41) + Integer::from(1))
            .to_string();
        for j3 in ["9", "244", "70001", "31", big.as_str()] {
            for (k, (x, y)) in [(0.3f64, -0.5f64), (0.6, 0.25), (-0.125, 0.75)]
                .into_iter()
                .enumerate()
            {
                let n = (x * x + y * y).sqrt();
                let a = [f(x / n * 0.8), f(y / n * 0.8), f(0.6)];
                let (c0, c1) = (0.6f64 - 0.1 * k as f64, -0.2f64);
                let c2 = (1.0 - c0 * c0 - c1 * c1).sqrt();
                let b = [f(c0), f(c1), f(c2)];
                let exact_a = ["2/7", "3/7", "6/7"].map(Into::into);
                for (a, b) in [(a, b.clone()), (exact_a, b)] {
                    let p = Problem::from_numbers(
                        ["1", "4", j3].map(Into::into),
                        a,
                        b,
                        InputOptions::default(),
                    )
                    .unwrap();
                    let sys = IntegerSystem::new(&p);
                    seen_word[usize::from(sys.odd_s_word.is_some())] = true;
                    let r = p.resultant();
                    let want: Vec<String> = r.coeffs().iter().map(|c| c.to_string()).collect();
                    assert_eq!(resultant_coefficient_strings(&p), want, "J3 = {j3}");
                    for ((n, d), c) in sys.resultant_fractions().unwrap().iter().zip(r.coeffs()) {
                        let num = Integer::from(c.numerator_ref().clone());
                        assert_eq!(*n, if *c < 0 { -num } else { num });
                        assert_eq!(d, c.denominator_ref());
                        // the reduction removed some odd factor of s^4 (not only powers of 2)
                        let full = &sys.scale >> sys.scale.trailing_zeros().unwrap_or(0);
                        let left = d >> d.trailing_zeros().unwrap_or(0);
                        seen_nontrivial |= *n != 0 && left != full;
                    }
                }
            }
        }
        assert_eq!(seen_word, [true, true]);
        assert!(seen_nontrivial);
    }
}
