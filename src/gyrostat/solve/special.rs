//! The special groups 1-4 of the paper's system (3) (`alpha3 = 0` or `gamma1 = 0`), solved
//! directly and exactly in `Q(sqrt d)`.

use super::super::frame::{
    cross, gyrostatic_moment, iquaternion, max_residual, round_out, round_out3, short_point, Vec3,
};
use super::super::input::{Problem, Symmetry};
use super::{ipoint, Branch, Orientation, Realises, SolveOptions};
use crate::exact::qsqrt::{qcross, qdot, qjdot, sgn, QSqrt, QVec};
use crate::exact::traits::CheckedSqrt;
use crate::exact::Rational;
use crate::poly::QPoly;

/// The special groups of system (3), one row each: (label, the fixed vector is `alpha`?,
/// the axis it lies along, the two coordinates of the plane of the other vector).
const GROUPS: [(Branch, bool, usize, [usize; 2]); 4] = [
    (Branch::Group1, true, 1, [0, 2]),
    (Branch::Group2, true, 0, [1, 2]),
    (Branch::Group3, false, 2, [0, 1]),
    (Branch::Group4, false, 1, [0, 2]),
];

impl Problem {
    /// The orientations of the special groups 1-4 of the paper's system (3), solved directly
    /// and exactly (Statements 1-2), for any input (exactly unit or not). The second value is
    /// `true` if some group is a continuum (e.g. `a = +-e2`, `a_alpha = +-1`, `a_gamma = 0`:
    /// every `gamma` in the `e1`-`e3` plane).
    ///
    /// Derivation (`docs/theory.md`): with `alpha3 = 0` the conditions `alpha.gamma = 0` and
    /// `alpha.J.gamma = 0` force `alpha1 gamma1 = alpha2 gamma2 = 0` (because `J1 != J2`), and
    /// with `gamma1 = 0`, `alpha3 != 0` they force `gamma = +-e2`, `alpha2 = 0`. So:
    /// group 1 `alpha = s e2` (`s a2 = a_alpha`), group 2 `alpha = s e1` (`s a1 = a_alpha`),
    /// group 3 `gamma = s e3` (`s a3 = a_gamma`), group 4 `gamma = s e2` (`s a2 = a_gamma`),
    /// `s = +-1`, each tested exactly on the input. The other vector `w` lies in the
    /// coordinate plane orthogonal to the axis, with `p w_u + q w_v = c` (`c = a_gamma` or
    /// `a_alpha`) and `w_u^2 + w_v^2 = 1`: with `n = p^2 + q^2` and `d = n - c^2`, the
    /// solutions are `w = (c (p, q) +- sqrt(d) (-q, p)) / n` -- none if `d < 0`, one if
    /// `d = 0`, two if `d > 0`. They are computed exactly in `Q(sqrt d)`, so the group of each
    /// solution (an orientation in two groups is produced once, by the lower group), the sign
    /// of `a.beta` (which pointing it realises) and the multiplicity of `y` as a root of `R`
    /// (a gcd with the minimal polynomial of `y`) are exact decisions. The enclosures come from
    /// an enclosure of `sqrt d` of width `2^-bits`.
    ///
    /// ```
    /// use resultant_toolkit::gyrostat::{Branch, Problem, SolveOptions};
    /// use resultant_toolkit::exact::parse_number;
    /// let q = |s: &str| parse_number(s).unwrap();
    /// // a2 = a_alpha = 3/7: group 1 (alpha = e2)
    /// let p = Problem::new(["1", "2", "3"].map(q), ["2/7", "3/7", "6/7"].map(q),
    ///     ["3/7", "6/7", "2/7"].map(q)).unwrap();
    /// let (list, continuum) = p.special_orientations(&SolveOptions::default());
    /// assert!(!continuum);
    /// assert!(list.iter().all(|o| o.branch == Branch::Group1));
    /// assert_eq!(list.len(), 2);
    /// ```
    pub fn special_orientations(&self, options: &SolveOptions) -> (Vec<Orientation>, bool) {
        if self.symmetry() != Symmetry::Triaxial {
            // the groups' derivation needs J1 != J2 != J3; a symmetric body is solved by the
            // circle method alone (`Problem::circle_orientations`)
            return (Vec::new(), false);
        }
        let a = self.a().clone();
        let [aa, _, ag] = self.b().clone();
        let mut out = Vec::new();
        let mut continuum = false;
        for (label, fixed_alpha, axis, plane) in GROUPS {
            let target = if fixed_alpha { &aa } else { &ag };
            let c = if fixed_alpha { &ag } else { &aa };
            for s in [1i64, -1] {
                if &a[axis] * Rational::from(s) != *target {
                    continue;
                }
                let (p, q) = (&a[plane[0]], &a[plane[1]]);
                let n = p * p + q * q;
                if n == 0u32 {
                    if *c == 0u32 {
                        continuum = true;
                    }
                    continue;
                }
                let d = &n - c * c;
                if d < 0u32 {
                    continue;
                }
                // the solutions w = (c (p, q) + sigma sqrt(d) (-q, p)) / n, sigma = +-1
                let (d_field, sols): (Rational, Vec<[QSqrt; 2]>) = {
                    let base = [QSqrt::rat(c * p / &n), QSqrt::rat(c * q / &n)];
                    if d == 0u32 {
                        (Rational::from(0u32), vec![base])
                    } else if let Some(root) = CheckedSqrt::checked_sqrt(&d) {
                        let off = [-(q * &root) / &n, p * &root / &n];
                        let mk = |sg: i64| {
                            [
                                QSqrt::rat(&base[0].r + Rational::from(sg) * &off[0]),
                                QSqrt::rat(&base[1].r + Rational::from(sg) * &off[1]),
                            ]
                        };
                        (Rational::from(0u32), vec![mk(-1), mk(1)])
                    } else {
                        let mk = |sg: i64| {
                            [
                                QSqrt {
                                    r: base[0].r.clone(),
                                    t: -(Rational::from(sg) * q) / &n,
                                },
                                QSqrt {
                                    r: base[1].r.clone(),
                                    t: Rational::from(sg) * p / &n,
                                },
                            ]
                        };
                        (d.clone(), vec![mk(-1), mk(1)])
                    }
                };
                for w in sols {
                    let mut fixed = [QSqrt::zero(), QSqrt::zero(), QSqrt::zero()];
                    fixed[axis] = QSqrt::rat(Rational::from(s));
                    let mut other = [QSqrt::zero(), QSqrt::zero(), QSqrt::zero()];
                    other[plane[0]] = w[0].clone();
                    other[plane[1]] = w[1].clone();
                    let (alpha, gamma) = if fixed_alpha {
                        (fixed, other)
                    } else {
                        (other, fixed)
                    };
                    let zeros = |v: &QVec| [v[0].is_zero(), v[1].is_zero(), v[2].is_zero()];
                    if Branch::special_group(zeros(&alpha), zeros(&gamma)) != Some(label) {
                        // in a lower group (produced there), or (group 4 with alpha3 = 0) in group 2
                        continue;
                    }
                    if let Some(o) = self.special_at(label, &alpha, &gamma, &d_field, options) {
                        out.push(o);
                    }
                }
            }
        }
        (out, continuum)
    }

    fn special_at(
        &self,
        label: Branch,
        alpha: &QVec,
        gamma: &QVec,
        d: &Rational,
        options: &SolveOptions,
    ) -> Option<Orientation> {
        let j = self.moments();
        let beta = qcross(gamma, alpha, d);
        let a_q = self.a().clone().map(QSqrt::rat);
        let a_beta = qdot(&a_q, &beta, d).sign(d);
        let sb = sgn(&self.b()[1]);
        let realises = if sb == 0 {
            Realises::Both
        } else if a_beta == sb {
            Realises::B
        } else if a_beta == -sb {
            Realises::Mirror
        } else {
            // a.beta = 0 != a_beta: possible only for inputs that are not exactly unit; the
            // frame realises neither pointing
            return None;
        };
        let ka = qjdot(j, alpha, &beta, d).scale(&Rational::from(-1));
        let kg = qjdot(j, gamma, &beta, d).scale(&Rational::from(-4));
        let k: QVec = [0, 1, 2].map(|i| {
            ka.mul(&alpha[i], d)
                .add(&beta[i].scale(&options.k_beta))
                .add(&kg.mul(&gamma[i], d))
        });
        let bits = options.bits;
        let prec = bits + 32;
        let sq = if *d == 0u32 {
            ipoint(&Rational::from(0u32))
        } else {
            ipoint(d).sqrt(prec)?
        };
        let enc = |v: &QVec| {
            round_out3(
                &[v[0].enclose(&sq), v[1].enclose(&sq), v[2].enclose(&sq)],
                prec,
            )
        };
        let (ia, ib, ig, ik) = (enc(alpha), enc(&beta), enc(gamma), enc(&k));
        let quaternion = iquaternion(&ia, &ib, &ig, bits + 8)?;
        let ratio = |num: &QSqrt, den: &QSqrt| -> Option<QSqrt> {
            (!den.is_zero()).then(|| num.div(den, d))
        };
        let yq = ratio(&gamma[1], &gamma[0]);
        let xq = ratio(&alpha[1], &alpha[2]);
        let multiplicity = yq.as_ref().map_or(0, |y| self.multiplicity_in_r(y, d));
        let s_pt = short_point(&sq, prec);
        let ap =
            |v: &QVec| -> Vec3 { [v[0].approx(&s_pt), v[1].approx(&s_pt), v[2].approx(&s_pt)] };
        let (am, gm) = (ap(alpha), ap(gamma));
        let km = gyrostatic_moment(j, &am, &cross(&gm, &am), &gm, &options.k_beta);
        let residual = max_residual(j, self.a(), self.b(), &am, &gm, &km);
        Some(Orientation {
            branch: label,
            realises,
            y: yq.map(|y| round_out(&y.enclose(&sq), prec)),
            x: xq.map(|x| round_out(&x.enclose(&sq), prec)),
            multiplicity,
            alpha: ia,
            beta: ib,
            gamma: ig,
            k: ik,
            quaternion,
            residual,
        })
    }

    /// The multiplicity of `y = r + t sqrt(d)` as a root of `R` (0 if it is not a root, or if
    /// the resultant branch does not apply), exactly: a rational `y` is substituted into the
    /// square-free factors; an irrational one is a root of a factor iff its minimal polynomial
    /// `(Y - r)^2 - t^2 d` divides it (a gcd).
    fn multiplicity_in_r(&self, y: &QSqrt, d: &Rational) -> usize {
        if !self.resultant_branch_applies() {
            return 0;
        }
        let rz = self.resultant().to_primitive_zpoly();
        let minimal = if y.t == 0u32 || *d == 0u32 {
            None
        } else {
            Some(
                QPoly::new(vec![
                    &y.r * &y.r - &y.t * &y.t * d,
                    Rational::from(-2) * &y.r,
                    Rational::from(1u32),
                ])
                .to_primitive_zpoly(),
            )
        };
        for (i, factor) in rz.squarefree_decomposition().into_iter().enumerate() {
            if factor.degree().unwrap_or(0) == 0 {
                continue;
            }
            let hit = match &minimal {
                None => factor.sign_at(&y.r) == 0,
                Some(m) => factor.gcd(m).degree().unwrap_or(0) > 0,
            };
            if hit {
                return i + 1;
            }
        }
        0
    }
}
