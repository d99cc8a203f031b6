//! Rigorous enclosures of each equilibrium: `alpha`, `beta`, `gamma`, the DCM, the quaternion,
//! the residual, from the certified algebraic data.

use super::Equilibrium;
use super::EquilibriumBranch;
use crate::exact::{Integer, Rational, RationalInterval};
use crate::gyrostat::frame::{icross, idot, iquaternion, round_out, round_out3, IVec3, Vec3};
use crate::poly::ZPoly;

/// `p(X)` by Horner's rule on rational intervals, rounded outward to `2^-prec` at each step.
pub(crate) fn horner(p: &ZPoly, x: &RationalInterval, prec: u64) -> RationalInterval {
    let mut acc = RationalInterval::point(Rational::from(0u32));
    for c in p.coeffs().iter().rev() {
        acc = round_out(
            &acc.mul(x)
                .add(&RationalInterval::point(Rational::from(c.clone()))),
            prec,
        );
    }
    acc
}

/// `p(X)` for an integer polynomial on a short interval: if `p'` has no zero on `X` (an `f64`
/// interval Horner evaluation with outward rounding proves it), `p` is monotone there and
/// `p(X)` is the hull of the exact values at the ends (integer homogeneous evaluation, no
/// gcds); otherwise [`horner`].
pub(crate) fn eval_on(p: &ZPoly, x: &RationalInterval, prec: u64) -> RationalInterval {
    if monotone_on(p, x) {
        let at = |q: &Rational| -> Rational {
            let (n, d) = crate::poly::split(q);
            let deg = p.degree().unwrap_or(0) as u64;
            let v = p.eval_homogeneous(&n, &d);
            use crate::exact::traits::Pow;
            Rational::from_integers(v, d.pow(deg))
        };
        return RationalInterval::new(at(&x.lo), at(&x.hi));
    }
    horner(p, x, prec)
}

/// `true` if `p'` is proved nonzero on `X` (an `f64` interval Horner evaluation of `p'` with
/// outward rounding excludes 0), so that `p` is monotone on `X`.
pub(crate) fn monotone_on(p: &ZPoly, x: &RationalInterval) -> bool {
    use crate::interval::Interval as F;
    let lo = F::from_rational(&x.lo).lo;
    let hi = F::from_rational(&x.hi).hi;
    let Some(xf) = F::new(lo, hi) else {
        return false;
    };
    // each coefficient's bracket straight from the integer: the value `F::from_rational` gives
    // its rational (the double itself when exact, else the floor and the next double up)
    let bracket = |c: &Integer| -> F {
        use crate::exact::traits::{RoundingFrom, RoundingMode};
        match f64::rounding_from(c, RoundingMode::Floor) {
            (lo, std::cmp::Ordering::Equal) => F { lo, hi: lo },
            (lo, _) => F {
                lo,
                hi: lo.next_up(),
            },
        }
    };
    let dp = p.derivative();
    let mut acc = F::point(0.0);
    for c in dp.coeffs().iter().rev() {
        acc = acc * xf + bracket(c);
    }
    acc.is_positive() || acc.is_negative()
}

pub(crate) fn ivec(v: &Vec3) -> IVec3 {
    [0, 1, 2].map(|i| RationalInterval::point(v[i].clone()))
}

fn ijvec(j: &Vec3, u: &IVec3) -> IVec3 {
    [0, 1, 2].map(|i| u[i].scale(&j[i]))
}

fn iadd(u: &IVec3, v: &IVec3) -> IVec3 {
    [0, 1, 2].map(|i| u[i].add(&v[i]))
}

/// `v / |v|` for an enclosure `v` bounded away from 0; `None` if the norm's enclosure touches 0.
pub(crate) fn inormalize(v: &IVec3, prec: u64) -> Option<IVec3> {
    let n2 = idot(v, v);
    let n = n2.sqrt(prec)?;
    if n.lo <= 0u32 {
        return None;
    }
    let out: Option<Vec<RationalInterval>> = v.iter().map(|c| c.div(&n)).collect();
    let out = out?;
    Some(round_out3(
        &[out[0].clone(), out[1].clone(), out[2].clone()],
        prec,
    ))
}

/// `beta x (J beta + k) - 3 gamma x J gamma` on the enclosures (contains 0 at an equilibrium).
pub(crate) fn equation(j: &Vec3, k: &Vec3, beta: &IVec3, gamma: &IVec3) -> IVec3 {
    let lhs = icross(beta, &iadd(&ijvec(j, beta), &ivec(k)));
    let rhs = icross(gamma, &ijvec(j, gamma));
    let three = Rational::from(3u32);
    [0, 1, 2].map(|i| lhs[i].sub(&rhs[i].scale(&three)))
}

fn abs(q: Rational) -> Rational {
    if q < 0u32 {
        -q
    } else {
        q
    }
}

/// The maximum, over the three components of the equation and the orthonormality conditions
/// `|alpha|^2 - 1`, `|gamma|^2 - 1`, `alpha.gamma`, of the absolute residual at the midpoints
/// of the enclosures of `alpha`, `gamma` (with `beta = gamma x alpha` there), exactly.
/// `(J, k)` are the data scaled by `scale`; the equation's residual is divided by it.
fn residual_at_midpoint(
    j: &Vec3,
    k: &Vec3,
    alpha: &IVec3,
    gamma: &IVec3,
    scale: &Rational,
) -> Rational {
    use crate::gyrostat::frame::{cross, dot};
    let a: Vec3 = [0, 1, 2].map(|i| alpha[i].midpoint());
    let g: Vec3 = [0, 1, 2].map(|i| gamma[i].midpoint());
    let b = cross(&g, &a);
    let jb: Vec3 = [0, 1, 2].map(|i| &j[i] * &b[i] + &k[i]);
    let jg: Vec3 = [0, 1, 2].map(|i| &j[i] * &g[i]);
    let l = cross(&b, &jb);
    let r = cross(&g, &jg);
    let one = Rational::from(1u32);
    let mut best = abs(dot(&a, &a) - &one)
        .max(abs(dot(&g, &g) - &one))
        .max(abs(dot(&a, &g)));
    for i in 0..3 {
        best = best.max(abs(&l[i] - Rational::from(3u32) * &r[i]) / scale);
    }
    best
}

/// The classifier of `gyrostat::stability` on the enclosures: its `f64` filter (outward-rounded
/// enclosures of the rational ones), else the rational enclosures themselves. The verdicts are
/// unchanged by the common scaling of `(J, k)`.
pub(crate) fn verdict(
    j: &Vec3,
    k: &Vec3,
    beta: &IVec3,
    gamma: &IVec3,
) -> crate::gyrostat::stability::Verdict {
    use super::lyapunov::enclose3;
    verdict_enclosed(j, k, beta, gamma, &enclose3(beta), &enclose3(gamma))
}

/// [`verdict`] with `bf = enclose3(beta)`, `gf = enclose3(gamma)` computed by the caller.
pub(crate) fn verdict_enclosed(
    j: &Vec3,
    k: &Vec3,
    beta: &IVec3,
    gamma: &IVec3,
    bf: &[crate::interval::Interval; 3],
    gf: &[crate::interval::Interval; 3],
) -> crate::gyrostat::stability::Verdict {
    use crate::gyrostat::stability::{classify_enclosure, classify_float};
    use crate::interval::Interval as F;
    let jf = [0, 1, 2].map(|i| F::from_rational(&j[i]));
    let kf = [0, 1, 2].map(|i| F::from_rational(&k[i]));
    classify_float(&jf, bf, gf, &kf).unwrap_or_else(|| classify_enclosure(j, beta, gamma, &ivec(k)))
}

/// Completes an equilibrium from enclosures of `alpha`, `beta`, `gamma`; `(j, k)` are the data
/// scaled by `scale` (an integer making them integral), which the equation is divided by.
#[allow(clippy::too_many_arguments)]
pub(crate) fn finish(
    j: &Vec3,
    k: &Vec3,
    alpha: IVec3,
    beta: IVec3,
    gamma: IVec3,
    branch: EquilibriumBranch,
    degenerate: bool,
    prec: u64,
    scale: &Rational,
) -> Option<Equilibrium> {
    let quaternion = iquaternion(&alpha, &beta, &gamma, prec)?;
    let quaternion = quaternion.map(|q| round_out(&q, prec));
    let dcm = [0, 1, 2].map(|i| [alpha[i].clone(), beta[i].clone(), gamma[i].clone()]);
    let eq = equation(j, k, &beta, &gamma).map(|c| {
        round_out(
            &RationalInterval {
                lo: &c.lo / scale,
                hi: &c.hi / scale,
            },
            prec,
        )
    });
    let residual = residual_at_midpoint(j, k, &alpha, &gamma, scale);
    let lyapunov = super::lyapunov::test(j, k, &beta, &gamma);
    let stability = verdict(j, k, &beta, &gamma);
    Some(Equilibrium {
        lyapunov,
        stability,
        branch,
        degenerate,
        alpha,
        beta,
        gamma,
        dcm,
        quaternion,
        residual,
        equation_enclosure: eq,
    })
}

/// The generic branch: `alpha = +-T y / |T y|`, `gamma = -m/(alpha.k)`, `beta = gamma x alpha`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn generic(
    j: &Vec3,
    k: &Vec3,
    t: &[[Integer; 3]; 3],
    s11: &ZPoly,
    s10: &ZPoly,
    x: &RationalInterval,
    degenerate: bool,
    prec: u64,
    scale: &Rational,
) -> Option<[Equilibrium; 2]> {
    let d = eval_on(s11, x, prec + 32);
    let n = eval_on(s10, x, prec + 32);
    let z = round_out(&n.div(&d)?.neg(), prec + 32);
    let one = RationalInterval::point(Rational::from(1u32));
    let y = [x.clone(), one, z];
    let v: IVec3 = [0, 1, 2].map(|i| {
        let c = |jj: usize| Rational::from(t[i][jj].clone());
        y[0].scale(&c(0))
            .add(&y[1].scale(&c(1)))
            .add(&y[2].scale(&c(2)))
    });
    let a = inormalize(&v, prec + 16)?;
    let one_eq = |alpha: IVec3| -> Option<Equilibrium> {
        let m = icross(&alpha, &ijvec(j, &alpha));
        let ak = idot(&alpha, &ivec(k));
        let gamma: Option<Vec<RationalInterval>> = m.iter().map(|c| c.div(&ak)).collect();
        let gamma = gamma?;
        let gamma = round_out3(&[gamma[0].neg(), gamma[1].neg(), gamma[2].neg()], prec);
        let beta = round_out3(&icross(&gamma, &alpha), prec);
        let alpha = round_out3(&alpha, prec);
        finish(
            j,
            k,
            alpha,
            beta,
            gamma,
            EquilibriumBranch::Generic,
            degenerate,
            prec,
            scale,
        )
    };
    let neg = [a[0].neg(), a[1].neg(), a[2].neg()];
    Some([one_eq(a)?, one_eq(neg)?])
}
