//! The eigenvector branch: equilibria whose along-track axis `alpha` is an eigenvector of `J`.
//!
//! Then `alpha.J.gamma = 0` holds for every `gamma` orthogonal to `alpha`, the condition
//! `alpha.(J beta + k) = 0` reduces to `alpha.k = 0`, and what remains is one equation on the
//! circle of frames `(beta, gamma)` orthogonal to `alpha`:
//!
//! - triaxial body, `alpha = +-e_i` with `k_i = 0`, `(i, j, l)` cyclic, `beta = c e_j + s e_l`,
//!   `gamma = alpha x beta`: `4 (J_l - J_j) c s + k_l c - k_j s = 0`;
//! - symmetric body (axis `e_s`, moment `J_s`, plane moment `J_p`), `alpha = +-(e_s x k)/r` with
//!   `F = k - k_s e_s`, `r = |F| > 0`, `beta = p e_s + q F` (`p^2 + r^2 q^2 = 1`):
//!   `4 (J_p - J_s) p q + p - k_s q = 0`; and `alpha = +-e_s` when `k_s = 0` (the first form).
//!
//! The circle is parametrised rationally (`t = tan(theta/2)`), so each case is a univariate
//! polynomial of degree at most 4 whose real roots (plus `t = infinity` when the degree drops)
//! are counted and isolated exactly. `alpha` and `-alpha` give the same equation.

use super::reconstruct::{finish, inormalize, ivec};
use super::{Equilibrium, EquilibriumBranch};
use crate::exact::{Rational, RationalInterval};
use crate::gyrostat::frame::{icross, round_out3, IVec3, Vec3};
use crate::poly::{QPoly, UPoly};
use crate::roots::RealAlgebraic;

/// One eigenvector direction and its circle polynomial.
#[derive(Debug, Clone)]
pub(crate) struct EigenCase {
    /// The direction of `alpha` (not necessarily unit).
    pub dir: Vec3,
    /// `beta = p E + q F` with `p = (1 - w t^2)/(1 + w t^2)`, `q = 2t/(1 + w t^2)`, `w = |F|^2`.
    pub e: Vec3,
    pub f: Vec3,
    pub w: Rational,
    /// The circle polynomial in `t` (nonzero).
    pub poly: QPoly,
}

fn unit(i: usize) -> Vec3 {
    let mut v = [0, 0, 0].map(Rational::from);
    v[i] = Rational::from(1u32);
    v
}

/// The eigenvector cases; `Err(reason)` for a continuum.
pub(crate) fn cases(j: &Vec3, k: &Vec3) -> Result<Vec<EigenCase>, String> {
    let zero = Rational::from(0u32);
    let one = Rational::from(1u32);
    if j[0] == j[2] {
        return Err("spherical body (J1 = J2 = J3): the equilibria form continua".into());
    }
    let axis_case = |i: usize| -> EigenCase {
        let (jj, l) = ((i + 1) % 3, (i + 2) % 3);
        let d = &j[l] - &j[jj];
        let eight = Rational::from(8u32);
        let two = Rational::from(2u32);
        let poly = UPoly::new(vec![
            k[l].clone(),
            &eight * &d - &two * &k[jj],
            zero.clone(),
            -(&eight * &d) - &two * &k[jj],
            -k[l].clone(),
        ]);
        EigenCase {
            dir: unit(i),
            e: unit(jj),
            f: unit(l),
            w: one.clone(),
            poly,
        }
    };
    let symmetric_axis = if j[0] == j[1] {
        Some(2)
    } else if j[1] == j[2] {
        Some(0)
    } else {
        None
    };
    let mut out = Vec::new();
    match symmetric_axis {
        None => {
            for (i, ki) in k.iter().enumerate() {
                if *ki == 0u32 {
                    out.push(axis_case(i));
                }
            }
        }
        Some(s) => {
            let mut f = k.clone();
            f[s] = zero.clone();
            let w = crate::gyrostat::frame::dot(&f, &f);
            if w == 0u32 {
                return Err(format!(
                    "axisymmetric body with k along its symmetry axis e{}: every equilibrium \
                     lies on a circle of equilibria (rotations about e{})",
                    s + 1,
                    s + 1
                ));
            }
            if k[s] == 0u32 {
                out.push(axis_case(s));
            }
            let es = unit(s);
            let dir = crate::gyrostat::frame::cross(&es, k);
            let jp = &j[(s + 1) % 3];
            let d = jp - &j[s];
            let eight = Rational::from(8u32);
            let two = Rational::from(2u32);
            let poly = UPoly::new(vec![
                one.clone(),
                &eight * &d - &two * &k[s],
                zero.clone(),
                -(&eight * &d * &w) - &two * &k[s] * &w,
                -(&w * &w),
            ]);
            out.push(EigenCase {
                dir,
                e: es,
                f,
                w,
                poly,
            });
        }
    }
    Ok(out)
}

/// The parameter values on the circle: real roots of the circle polynomial, and `None` for
/// `t = infinity` when the degree is below 4.
pub(crate) fn parameters(c: &EigenCase) -> Vec<Option<RealAlgebraic>> {
    let (z, _) = c.poly.to_zpoly_with_denominator();
    let mut out: Vec<Option<RealAlgebraic>> = RealAlgebraic::real_roots(&z)
        .unwrap_or_default()
        .into_iter()
        .map(Some)
        .collect();
    if c.poly.degree().unwrap_or(0) < 4 {
        out.push(None);
    }
    out
}

/// The two equilibria (`alpha` and `-alpha`) at parameter `t` of case `c`.
pub(crate) fn equilibria(
    j: &Vec3,
    k: &Vec3,
    c: &EigenCase,
    t: &Option<RealAlgebraic>,
    prec: u64,
    scale: &Rational,
) -> Option<[Equilibrium; 2]> {
    let (p, q) = match t {
        None => (
            RationalInterval::point(Rational::from(-1)),
            RationalInterval::point(Rational::from(0u32)),
        ),
        Some(t) => {
            let t = match t.to_rational() {
                Some(r) => RationalInterval::point(r),
                None => {
                    let mut tt = t.clone();
                    tt.refine(prec as i64 + 8);
                    let (lo, hi) = tt.interval();
                    RationalInterval::new(lo, hi)
                }
            };
            let wt2 = t.square().scale(&c.w);
            let one = RationalInterval::point(Rational::from(1u32));
            let den = one.add(&wt2);
            let p = one.sub(&wt2).div(&den)?;
            let q = t.scale(&Rational::from(2u32)).div(&den)?;
            (p, q)
        }
    };
    let beta: IVec3 = [0, 1, 2].map(|i| p.scale(&c.e[i]).add(&q.scale(&c.f[i])));
    let beta = round_out3(&beta, prec);
    let dir = inormalize(&ivec(&c.dir), prec + 8)?;
    let one = |alpha: IVec3| -> Option<Equilibrium> {
        let gamma = round_out3(&icross(&alpha, &beta), prec);
        finish(
            j,
            k,
            round_out3(&alpha, prec),
            beta.clone(),
            gamma,
            EquilibriumBranch::Eigenvector,
            false,
            prec,
            scale,
        )
    };
    let neg = [dir[0].neg(), dir[1].neg(), dir[2].neg()];
    Some([one(dir)?, one(neg)?])
}
