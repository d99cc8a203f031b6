//! Frames, gyrostatic moment, quaternion and residuals, evaluated exactly or on rational
//! interval enclosures.

use crate::exact::{Rational, RationalInterval};

/// A 3-vector of exact rationals.
pub type Vec3 = [Rational; 3];
/// A 3-vector of rational intervals.
pub type IVec3 = [RationalInterval; 3];

pub(crate) fn dot(u: &Vec3, v: &Vec3) -> Rational {
    &u[0] * &v[0] + &u[1] * &v[1] + &u[2] * &v[2]
}

pub(crate) fn cross(u: &Vec3, v: &Vec3) -> Vec3 {
    [
        &u[1] * &v[2] - &u[2] * &v[1],
        &u[2] * &v[0] - &u[0] * &v[2],
        &u[0] * &v[1] - &u[1] * &v[0],
    ]
}

/// `u . diag(J) . v`.
pub(crate) fn jdot(j: &Vec3, u: &Vec3, v: &Vec3) -> Rational {
    &j[0] * &u[0] * &v[0] + &j[1] * &u[1] * &v[1] + &j[2] * &u[2] * &v[2]
}

pub(crate) fn idot(u: &IVec3, v: &IVec3) -> RationalInterval {
    u[0].mul(&v[0]).add(&u[1].mul(&v[1])).add(&u[2].mul(&v[2]))
}

pub(crate) fn icross(u: &IVec3, v: &IVec3) -> IVec3 {
    [
        u[1].mul(&v[2]).sub(&u[2].mul(&v[1])),
        u[2].mul(&v[0]).sub(&u[0].mul(&v[2])),
        u[0].mul(&v[1]).sub(&u[1].mul(&v[0])),
    ]
}

pub(crate) fn ijdot(j: &Vec3, u: &IVec3, v: &IVec3) -> RationalInterval {
    let t = |i: usize| u[i].mul(&v[i]).scale(&j[i]);
    t(0).add(&t(1)).add(&t(2))
}

/// The gyrostatic moment `k = k_alpha alpha + k_beta beta + k_gamma gamma` with
/// `k_alpha = -alpha.J.beta`, `k_gamma = -4 gamma.J.beta` and `k_beta` free (exact).
pub fn gyrostatic_moment(
    j: &Vec3,
    alpha: &Vec3,
    beta: &Vec3,
    gamma: &Vec3,
    k_beta: &Rational,
) -> Vec3 {
    let ka = -jdot(j, alpha, beta);
    let kg = -(Rational::from(4u32) * jdot(j, gamma, beta));
    [0, 1, 2].map(|i| &ka * &alpha[i] + k_beta * &beta[i] + &kg * &gamma[i])
}

/// Interval version of [`gyrostatic_moment`].
pub(crate) fn igyrostatic_moment(
    j: &Vec3,
    alpha: &IVec3,
    beta: &IVec3,
    gamma: &IVec3,
    k_beta: &Rational,
) -> IVec3 {
    let ka = ijdot(j, alpha, beta).neg();
    let kg = ijdot(j, gamma, beta).scale(&Rational::from(-4));
    [0, 1, 2].map(|i| {
        ka.mul(&alpha[i])
            .add(&beta[i].scale(k_beta))
            .add(&kg.mul(&gamma[i]))
    })
}

/// The residuals of the eight equations (1) at an exact (approximate) frame and moment:
/// `alpha.J.gamma`, `alpha.gamma`, `|alpha|^2 - 1`, `|gamma|^2 - 1`, `a.alpha - a_alpha`,
/// `a.gamma - a_gamma`, `k.alpha + alpha.J.beta`, `k.gamma + 4 gamma.J.beta`, with
/// `beta = gamma x alpha`. The two `k` equations scale with the moments, so they are divided
/// by `J3` (the largest moment): every residual is dimensionless. Returns the maximum absolute
/// value, exactly.
pub fn max_residual(
    j: &Vec3,
    a: &Vec3,
    b: &Vec3,
    alpha: &Vec3,
    gamma: &Vec3,
    k: &Vec3,
) -> Rational {
    let beta = cross(gamma, alpha);
    let one = Rational::from(1u32);
    let r = [
        jdot(j, alpha, gamma),
        dot(alpha, gamma),
        dot(alpha, alpha) - &one,
        dot(gamma, gamma) - &one,
        dot(a, alpha) - &b[0],
        dot(a, gamma) - &b[2],
        (dot(k, alpha) + jdot(j, alpha, &beta)) / &j[2],
        (dot(k, gamma) + Rational::from(4u32) * jdot(j, gamma, &beta)) / &j[2],
    ];
    r.into_iter()
        .map(|x| if x < 0u32 { -x } else { x })
        .max()
        .expect("8 residuals")
}

/// The unit quaternion `q = (w, x, y, z)` (scalar first, Hamilton convention, `w >= 0`) of the
/// rotation `C = [alpha | beta | gamma]` that takes orbital-frame coordinates to body-frame
/// coordinates: `v_body = C v_orbital = q v_orbital q^{-1}`. Enclosures, via Shepperd's method
/// (the largest of `4w^2 = 1 + tr C`, `4x^2 = 1 + C11 - C22 - C33`, ... is square-rooted).
pub(crate) fn iquaternion(
    alpha: &IVec3,
    beta: &IVec3,
    gamma: &IVec3,
    bits: u64,
) -> Option<[RationalInterval; 4]> {
    // c[i][j] = row i, column j; columns are alpha, beta, gamma
    let col = [alpha, beta, gamma];
    let c = |i: usize, jj: usize| col[jj][i].clone();
    let one = RationalInterval::point(Rational::from(1u32));
    let sq = [
        one.add(&c(0, 0)).add(&c(1, 1)).add(&c(2, 2)),
        one.add(&c(0, 0)).sub(&c(1, 1)).sub(&c(2, 2)),
        one.sub(&c(0, 0)).add(&c(1, 1)).sub(&c(2, 2)),
        one.sub(&c(0, 0)).sub(&c(1, 1)).add(&c(2, 2)),
    ];
    let best = (0..4)
        .max_by(|&i, &k| sq[i].midpoint().cmp(&sq[k].midpoint()))
        .expect("4");
    // 2|q_best| = sqrt(sq[best]); the other components from the off-diagonal sums:
    // 4 w x = C32 - C23, 4 w y = C13 - C31, 4 w z = C21 - C12,
    // 4 x y = C12 + C21, 4 x z = C13 + C31, 4 y z = C23 + C32
    let two_q = sq[best].sqrt(bits)?;
    let four_q = two_q.scale(&Rational::from(2u32));
    let pair = |i: usize, k: usize| -> RationalInterval {
        let (lo, hi) = if i < k { (i, k) } else { (k, i) };
        match (lo, hi) {
            (0, 1) => c(2, 1).sub(&c(1, 2)),
            (0, 2) => c(0, 2).sub(&c(2, 0)),
            (0, 3) => c(1, 0).sub(&c(0, 1)),
            (1, 2) => c(0, 1).add(&c(1, 0)),
            (1, 3) => c(0, 2).add(&c(2, 0)),
            (2, 3) => c(1, 2).add(&c(2, 1)),
            _ => unreachable!(),
        }
    };
    let half = Rational::from_signeds(1i64, 2i64);
    let mut q: Vec<RationalInterval> = (0..4)
        .map(|i| {
            if i == best {
                Some(two_q.scale(&half))
            } else {
                pair(best, i).div(&four_q)
            }
        })
        .collect::<Option<Vec<_>>>()?;
    // make w >= 0; when the sign of w is undecided (w near 0, a near half-turn) the largest
    // component, positive by construction, fixes the sign instead
    if q[0].sign() == Some(-1) {
        q = q.into_iter().map(|x| x.neg()).collect();
    }
    q.try_into().ok()
}

/// Rounds an enclosure outward to the dyadic grid `2^-prec`:
/// `[floor(lo 2^prec)/2^prec, ceil(hi 2^prec)/2^prec]`, which contains `[lo, hi]`.
///
/// Exact rational interval arithmetic is rigorous but its ends grow in size with every
/// operation (and every operation reduces them by a gcd); rounding the intermediate enclosures
/// of a reconstruction keeps the ends at about `prec` bits while widening each enclosure by at
/// most `2^-prec` per end. Points (`lo == hi`) that are already on the grid stay points.
pub(crate) fn round_out(v: &RationalInterval, prec: u64) -> RationalInterval {
    use crate::exact::traits::{Ceiling, Floor};
    use crate::exact::Natural;
    let scale = Rational::from(Natural::from(1u32) << prec);
    let lo = Rational::from((&v.lo * &scale).floor()) / &scale;
    let hi = Rational::from((&v.hi * &scale).ceiling()) / &scale;
    RationalInterval { lo, hi }
}

/// [`round_out`] on each component.
pub(crate) fn round_out3(v: &IVec3, prec: u64) -> IVec3 {
    [
        round_out(&v[0], prec),
        round_out(&v[1], prec),
        round_out(&v[2], prec),
    ]
}

/// A short rational inside `v` near its midpoint: the midpoint rounded down to the grid
/// `2^-prec`, or `lo` if that falls below `lo`.
pub(crate) fn short_point(v: &RationalInterval, prec: u64) -> Rational {
    use crate::exact::traits::Floor;
    use crate::exact::Natural;
    if v.lo == v.hi {
        return v.lo.clone();
    }
    let scale = Rational::from(Natural::from(1u32) << prec);
    let m = Rational::from((v.midpoint() * &scale).floor()) / &scale;
    if m < v.lo {
        v.lo.clone()
    } else {
        m
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rounding_outward_contains_and_stays_close() {
        let third = Rational::from_signeds(1i64, 3i64);
        let v = RationalInterval::new(-third.clone(), third.clone() * Rational::from(2u32));
        let r = round_out(&v, 20);
        assert!(r.lo <= v.lo && r.hi >= v.hi);
        let eps = Rational::from_signeds(1i64, 1i64 << 20);
        assert!(&v.lo - &r.lo <= eps && &r.hi - &v.hi <= eps);
        let p = short_point(&v, 20);
        assert!(v.contains(&p));
        // a dyadic point stays a point
        let d = RationalInterval::point(Rational::from_signeds(3i64, 8i64));
        assert_eq!(round_out(&d, 20), d);
    }
}
