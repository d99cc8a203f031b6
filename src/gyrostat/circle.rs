//! The circle method: the independent second algorithm for the orientations realising `b`.
//!
//! For exactly unit `a` and `b`, the frames `C = [alpha | beta | gamma]` (orbital axes in body
//! coordinates) with `C b = a` -- i.e. `a.alpha = a_alpha`, `a.beta = a_beta`,
//! `a.gamma = a_gamma` -- form a circle: `C = Rot_a(theta) C0` for one such frame `C0`. We take
//! `C0` = the rotation by `pi` about `a + b` (`2uu^T/|u|^2 - I`, `u = a + b`; for `b = -a` the
//! rotation by `pi` about a rational axis orthogonal to `a`), which has rational entries. With
//! `t = tan(theta/2)`,
//!
//! ```text
//! Rot_a(theta) v = N_v(t) / (1 + t^2),   N_v(t) = v + 2t (a x v) + t^2 (2 (a.v) a - v),
//! ```
//!
//! which is exactly orthogonal for every rational `t`. The equilibrium condition
//! `alpha.J.gamma = 0` becomes the quartic `g(t) = N_alpha(t) . J . N_gamma(t)`; its real roots,
//! plus `t = infinity` (`theta = pi`) when `deg g < 4`, are the orientations realising `b`, in
//! every branch of the paper (generic or special). `g = 0` identically would mean a continuum.

use super::input::Problem;
use crate::error::AlgebraError;
use crate::exact::traits::OrdAbs;
use crate::exact::Rational;
use crate::poly::{QPoly, UPoly};
use crate::resultant::sylvester_resultant;

use super::frame::{cross, dot, Vec3};

fn zero() -> Rational {
    Rational::from(0u32)
}

/// The rotation by `pi` about the axis `u != 0`: `2 u u^T / |u|^2 - I`, as its three columns.
fn half_turn(u: &Vec3) -> [Vec3; 3] {
    let n2 = dot(u, u);
    let two = Rational::from(2u32);
    let col = |k: usize| -> Vec3 {
        [0, 1, 2].map(|i| {
            let v = &two * &u[i] * &u[k] / &n2;
            if i == k {
                v - Rational::from(1u32)
            } else {
                v
            }
        })
    };
    [col(0), col(1), col(2)]
}

/// The circle of frames with `C b = a` and the quartic `g(t)` on it.
#[derive(Debug, Clone)]
pub struct Circle {
    a: Vec3,
    /// Numerators `N_alpha(t)`, `N_beta(t)`, `N_gamma(t)` (components in `Q[t]`).
    numerators: [[QPoly; 3]; 3],
    /// `g(t) = N_alpha(t) . J . N_gamma(t)`.
    quartic: QPoly,
}

impl Circle {
    /// Builds the circle for `b` (or, with `problem.mirror()`, for the mirror). Errors with
    /// [`AlgebraError::InexactDivision`] if `a` or `b` is not exactly unit (no rotation maps
    /// `b` to `a` then).
    pub fn new(problem: &Problem) -> Result<Circle, AlgebraError> {
        if !problem.is_exactly_unit() {
            return Err(AlgebraError::InexactDivision {
                context: "the circle method needs exactly unit a and b",
            });
        }
        let a = problem.a().clone();
        let b = problem.b().clone();
        let u: Vec3 = [0, 1, 2].map(|i| &a[i] + &b[i]);
        let c0 = if dot(&u, &u) != 0u32 {
            half_turn(&u)
        } else {
            // b = -a: half-turn about an axis orthogonal to a
            let k = (0..3).min_by(|&i, &j| a[i].cmp_abs(&a[j])).expect("3 axes");
            let mut e = [zero(), zero(), zero()];
            e[k] = Rational::from(1u32);
            half_turn(&cross(&a, &e))
        };
        let numerator = |v: &Vec3| -> [QPoly; 3] {
            let axv = cross(&a, v);
            let av = dot(&a, v);
            let two = Rational::from(2u32);
            [0, 1, 2].map(|i| {
                QPoly::new(vec![
                    v[i].clone(),
                    &two * &axv[i],
                    &two * &av * &a[i] - &v[i],
                ])
            })
        };
        let numerators = [numerator(&c0[0]), numerator(&c0[1]), numerator(&c0[2])];
        let j = problem.moments();
        let mut quartic = QPoly::zero();
        for i in 0..3 {
            quartic = quartic.add(&numerators[0][i].mul(&numerators[2][i]).scale(&j[i]));
        }
        Ok(Circle {
            a,
            numerators,
            quartic,
        })
    }

    /// `g(t)`, of degree at most 4 (below 4 iff `t = infinity` is a root).
    pub fn quartic(&self) -> &QPoly {
        &self.quartic
    }

    /// `true` iff `g` vanishes identically: every frame of the circle is an equilibrium.
    pub fn is_continuum(&self) -> bool {
        self.quartic.is_zero()
    }

    /// `true` iff `theta = pi` (`t = infinity`) is an equilibrium (`deg g < 4`).
    pub fn infinity_is_root(&self) -> bool {
        !self.quartic.is_zero() && self.quartic.degree() < Some(4)
    }

    /// The frame `(alpha, beta, gamma)` at a rational `t` (exactly orthonormal, exactly
    /// realising `b`).
    pub fn frame_at(&self, t: &Rational) -> [Vec3; 3] {
        let d = Rational::from(1u32) + t * t;
        self.numerators.clone().map(|n| n.map(|c| c.eval(t) / &d))
    }

    /// The frame at `t = infinity` (`theta = pi`): `2 (a.v) a - v` for each column `v` of `C0`.
    pub fn frame_at_infinity(&self) -> [Vec3; 3] {
        self.numerators.clone().map(|n| n.map(|c| c.coeff(2)))
    }

    /// The numerators `N_alpha`, `N_beta`, `N_gamma` (each three components in `Q[t]`).
    pub fn numerators_ref(&self) -> &[[QPoly; 3]; 3] {
        &self.numerators
    }

    /// The body vector `a`.
    pub fn axis(&self) -> &Vec3 {
        &self.a
    }

    /// `Q(y) = Res_t(g(t), y N_gamma1(t) - N_gamma2(t))` with formal degrees (4, 2): a
    /// polynomial of degree at most 4 in `y = gamma2/gamma1` whose roots are the `y` of the
    /// orientations on this circle (the image of the circle quartic; for `b` this is the factor
    /// `Q_b` of `R`).
    pub fn quartic_in_y(&self) -> QPoly {
        let g: UPoly<QPoly> = self.quartic.map(|c| QPoly::constant(c.clone()));
        let n1 = &self.numerators[2][0];
        let n2 = &self.numerators[2][1];
        let h: UPoly<QPoly> = UPoly::new(
            (0..3)
                .map(|i| QPoly::new(vec![-n2.coeff(i), n1.coeff(i)]))
                .collect(),
        );
        sylvester_resultant(&g, 4, &h, 2).expect("formal degrees bound the degrees")
    }
}
