//! The polar orbit `I = 90 deg`: the chart `(rho1, Sigma1)` of (2.7)-(2.8), its regimes and
//! their certified stability.
//!
//! # Why a second chart
//! On a polar orbit the regimes have `rho0 = nu - I = 0`: the vector `L` lies along the orbit
//! normal `Y`, where the angles `(rho, Sigma)` of `L` about `Y` are singular (`1/sin rho` in
//! (1.4)). The paper measures `L` instead about the Earth's axis `Y1` (axes `X1 Y1 Z1` of fig. 1)
//! by angles `(rho1, Sigma1)`, in which these regimes are
//! `rho1 = pi/2, Sigma1 = 3pi/2, theta = pi/2, kappa = 3pi/2` (type 1) or `pi/2` (type 2), and
//! the equations keep the form (1.4).
//!
//! # The force function, derived (not copied)
//! [`geometric_force`] computes the averaged force function from its definition, in either
//! chart: the averaged dipole field (0.3) `h = Y1 - 3 (e_r . Y1) e_r` with
//! `e_r = (cos I sin u, sin I sin u, cos u)` in `X1 Y1 Z1` (these are forced by (0.3)); the
//! orbit axes `X = (cos I, sin I, 0)`, `Y = (-sin I, cos I, 0)`, `Z = Z1`; the direction of `L`
//! `l = sin rho sin Sigma R_X + cos rho R_Y + sin rho cos Sigma R_Z` about the chart's reference
//! axes `R = XYZ` or `X1 Y1 Z1`; the node axes `L1 = dl/drho`, `L2 = (dl/dSigma)/sin rho`
//! (so `(L1, L2, l)` is right-handed); the body axes by the Euler angles `(psi, theta, phi)`
//! (z-x-z) about `(L1, L2, l)`; and the resonant average over `u` with `psi = 2u + kappa` by a
//! 16-point rule, exact since the integrand is a trigonometric polynomial of degree 6 in `u`:
//!
//! `W = < 2 (delta2 x.h + delta3 y.h + delta4 z.h) + 4 (delta1 (e_r.y)^2 + (e_r.z)^2) >_u`
//!
//! (`<U2> = (3/2) omega0^2 [(A-B) <(e_r.y)^2> + (A-C) <(e_r.z)^2>] + const`). In the orbit chart
//! this reproduces the paper's (1.2)-(1.3) with the corrected `(A-C)` term (test), which fixes
//! the conventions; in the polar chart it is compared with the printed (2.7)-(2.8)
//! ([`printed_polar_parts`]): the `J3` bracket agrees, the `J1` bracket lacks a factor `cos phi`
//! in its second term, and the `J2` bracket is garbled (it should be the `J1` bracket at
//! `phi + pi/2`, as `F2` is `F1` at `phi + pi/2` in (1.2)); the `(A-C)` brace of `<U2>` agrees and
//! the `(A-B)` brace lacks the factor `cos 2 rho1` in its term `2 cos Sigma1 sin phi sin kappa`;
//! see `docs/errata.md`.
//! The polar computations use [`geometric_force`].
//!
//! # Regimes and stability
//! With `delta2 = delta3 = 0` (`p = 0`) the polar regime is an equilibrium for every `delta1`,
//! `delta4` (test: all right-hand sides contain zero; with `p != 0` it is not one). The
//! characteristic polynomial of the linearisation is computed from the full 6x6 Jacobian by the
//! Faddeev-LeVerrier recursion on enclosures; its odd coefficients must contain zero (the system
//! is Hamiltonian), and the even ones are `A1, A2, A3`, decided as in [`super::stability`].
//! Eigenvalues do not depend on the chart, so these `A_i` are the limits of the non-polar ones
//! as `I -> 90` (test).

use super::force::{idx, integral_kinetic_part, rhs_from_gradient, ModelParams};
use super::lyapunov::{lyapunov_from_hessian, LyapunovReport};
use super::regimes::System;
use super::stability::{condition_3_2, decide_cubic, Verdict};
use super::MagneticError;
use crate::interval::scalar::{Dual, Lift, Scalar};
use crate::interval::Interval;

/// Which axes the angles of `L` refer to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Chart {
    /// The paper's `(rho, Sigma)` about the orbit axes `X Y Z` (`Y` the orbit normal).
    Orbit,
    /// The polar chart `(rho1, Sigma1)` about `X1 Y1 Z1` (`Y1` the Earth's axis).
    Polar,
}

type V3<S> = [S; 3];

fn dot<S: Scalar>(a: &V3<S>, b: &V3<S>) -> S {
    a[0].clone() * b[0].clone() + a[1].clone() * b[1].clone() + a[2].clone() * b[2].clone()
}

fn comb<S: Scalar>(terms: &[(S, &V3<S>)]) -> V3<S> {
    std::array::from_fn(|k| {
        terms
            .iter()
            .fold(S::cst(0.0), |acc, (c, v)| acc + c.clone() * v[k].clone())
    })
}

/// The five parts `[F1, F2, F3, G_AB, G_AC]` of the scaled force function
/// `W = 2 (delta2 F1 + delta3 F2 + delta4 F3) + delta1 G_AB + G_AC`, derived geometrically
/// (module docs) at the angles `[rho, Sigma, theta, kappa, phi]` of `chart`.
pub fn geometric_parts<T, S: Lift<T>>(p: &ModelParams<T>, ang: &[S; 5], chart: Chart) -> [S; 5] {
    let [rho, sig, th, ka, ph] = ang.clone();
    let si = S::lift(&p.sin_i);
    let ci = S::lift(&p.cos_i);
    let z = || S::cst(0.0);
    let one = || S::cst(1.0);
    // reference axes in X1 Y1 Z1 components
    let (rx, ry, rz): (V3<S>, V3<S>, V3<S>) = match chart {
        Chart::Orbit => (
            [ci.clone(), si.clone(), z()],
            [-si.clone(), ci.clone(), z()],
            [z(), z(), one()],
        ),
        Chart::Polar => ([one(), z(), z()], [z(), one(), z()], [z(), z(), one()]),
    };
    let (sr, cr) = rho.sin_cos();
    let (ss, cs) = sig.sin_cos();
    let (st, ct) = th.sin_cos();
    let (sp, cp) = ph.sin_cos();
    let l = comb(&[
        (sr.clone() * ss.clone(), &rx),
        (cr.clone(), &ry),
        (sr.clone() * cs.clone(), &rz),
    ]);
    let l1 = comb(&[
        (cr.clone() * ss.clone(), &rx),
        (-sr.clone(), &ry),
        (cr.clone() * cs.clone(), &rz),
    ]);
    let l2 = comb(&[(cs.clone(), &rx), (-ss.clone(), &rz)]);
    let n = 16usize;
    let pi = S::from_interval(Interval::pi());
    let mut acc: [S; 5] = std::array::from_fn(|_| S::cst(0.0));
    for k in 0..n {
        let u = pi.clone() * S::ratio(2 * k as i64, n as i64);
        let (su, cu) = u.sin_cos();
        let er = [ci.clone() * su.clone(), si.clone() * su.clone(), cu.clone()];
        let ey = si.clone() * su;
        // h = Y1 - 3 (e_r . Y1) e_r
        let three = S::cst(3.0);
        let h = [
            -(three.clone() * ey.clone() * er[0].clone()),
            one() - three.clone() * ey.clone() * er[1].clone(),
            -(three * ey * er[2].clone()),
        ];
        let psi = S::cst(2.0) * u + ka.clone();
        let (sps, cps) = psi.sin_cos();
        let x = comb(&[
            (
                cps.clone() * cp.clone() - sps.clone() * sp.clone() * ct.clone(),
                &l1,
            ),
            (
                sps.clone() * cp.clone() + cps.clone() * sp.clone() * ct.clone(),
                &l2,
            ),
            (sp.clone() * st.clone(), &l),
        ]);
        let y = comb(&[
            (
                -(cps.clone() * sp.clone()) - sps.clone() * cp.clone() * ct.clone(),
                &l1,
            ),
            (
                -(sps.clone() * sp.clone()) + cps.clone() * cp.clone() * ct.clone(),
                &l2,
            ),
            (cp.clone() * st.clone(), &l),
        ]);
        let zb = comb(&[
            (sps * st.clone(), &l1),
            (-(cps * st.clone()), &l2),
            (ct.clone(), &l),
        ]);
        let g2 = dot(&er, &y);
        let g3 = dot(&er, &zb);
        let vals = [
            dot(&x, &h),
            dot(&y, &h),
            dot(&zb, &h),
            S::cst(4.0) * g2.sq(),
            S::cst(4.0) * g3.sq(),
        ];
        for (a, v) in acc.iter_mut().zip(vals) {
            *a = a.clone() + v;
        }
    }
    acc.map(|a| a / S::cst(n as f64))
}

/// The scaled force function `W` derived geometrically in `chart` (see [`geometric_parts`]).
pub fn geometric_force<T, S: Lift<T>>(p: &ModelParams<T>, ang: &[S; 5], chart: Chart) -> S {
    let [f1, f2, f3, gab, gac] = geometric_parts(p, ang, chart);
    let [d1, d2, d3, d4] = [0, 1, 2, 3].map(|k| S::lift(&p.delta[k]));
    S::cst(2.0) * (d2 * f1 + d3 * f2 + d4 * f3) + d1 * gab + gac
}

/// The printed (2.7)-(2.8) (`I = 90`), as the parts `[F1, F2, F3, G_AB, G_AC]` in the
/// normalisation of [`geometric_parts`] (`F_i` is `3/4` of the printed `J_i` bracket), exactly as
/// printed (with its misprints; used to document them).
pub fn printed_polar_parts<S: Scalar>(ang: &[S; 5]) -> [S; 5] {
    let [rho, sig, th, ka, ph] = ang.clone();
    let (sr, cr) = rho.sin_cos();
    let (ss, cs) = sig.sin_cos();
    let (st, ct) = th.sin_cos();
    let (sk, ck) = ka.sin_cos();
    let (sp, cp) = ph.sin_cos();
    let q23 = S::ratio(2, 3);
    let q34 = S::ratio(3, 4);
    let two = S::cst(2.0);
    let one = S::cst(1.0);
    let j1 = -(cp.clone() * sr.clone() * ck.clone())
        + cr.clone() * sk.clone() * cs.clone()
        + sk.clone() * sr.clone() * ct.clone() * sp.clone()
        + ck.clone() * cr.clone() * cs.clone() * ct.clone() * sp.clone()
        + cp.clone() * ck.clone() * ss.clone()
        - ct.clone() * sk.clone() * sp.clone() * ss.clone()
        - q23.clone() * st.clone() * sp.clone() * cr.clone();
    let j2 = -(sk.clone() * cp.clone() * sr.clone())
        - ck.clone() * cp.clone() * cr.clone() * cs.clone()
        - ck.clone() * sr.clone() * ct.clone() * st.clone()
        + sk.clone() * cr.clone() * cs.clone() * ct.clone() * sp.clone()
        - sp.clone() * ct.clone() * ss.clone()
        - ct.clone() * cp.clone() * sk.clone() * ss.clone()
        - q23.clone() * st.clone() * cr.clone() * cp.clone();
    let j3 = -(sk.clone() * st.clone() * sr.clone())
        - st.clone() * ck.clone() * cr.clone() * cs.clone()
        + st.clone() * sk.clone() * ss.clone()
        - q23 * ct.clone() * cr.clone();
    let s2r = two.clone() * sr.clone() * cr.clone();
    let c2r = cr.sq() - sr.sq();
    let s2t = two.clone() * st.clone() * ct.clone();
    let g_ab = (sp.sq() + cp.sq() * ct.sq()) * (sr.sq() + cr.sq() * cs.sq() + ss.sq())
        + two.clone() * st.sq() * cp.sq() * (cr.sq() + sr.sq() * cs.sq())
        + st.clone()
            * cp.clone()
            * (-((one.clone() + cs.sq())
                * (sp.clone() * ck.clone() + ct.clone() * cp.clone() * sk.clone())
                * s2r.clone())
                - two.clone() * ct.clone() * cp.clone() * ck.clone() * cs.clone() * c2r.clone()
                + two.clone() * cs.clone() * sp.clone() * sk.clone())
        + two.clone()
            * st.clone()
            * cp.clone()
            * ss.clone()
            * (sp.clone() * (cr.clone() * ck.clone() + sr.clone() * cs.clone() * sk.clone())
                + cp.clone()
                    * ct.clone()
                    * (cr.clone() * sk.clone() - sr.clone() * ck.clone() * cs.clone()));
    let g_ac = st.sq() * (one.clone() + sr.sq() * ss.sq())
        + two * ct.sq() * (one.clone() - sr.sq() * ss.sq())
        + s2t.clone() * sk * (sr.clone() * cr.clone() * (one + cs.sq()) - ss.clone() * cr)
        + s2t * ck * (cs * (sr * ss + c2r));
    [q34.clone() * j1, q34.clone() * j2, q34 * j3, g_ab, g_ac]
}

/// A regime on the polar orbit (`I = 90`, `delta2 = delta3 = 0`, any `delta1`, `delta4`).
#[derive(Clone, Debug, PartialEq)]
pub struct PolarRegime {
    /// The family (fixes `kappa0` and `phi0`).
    pub system: System,
    /// `eps = (A - C)/A`.
    pub eps: f64,
    /// `[delta1, 0, 0, delta4]`.
    pub delta: [Interval; 4],
    /// `[rho1, Sigma1, L0, theta0, kappa0, phi0]` with `rho1 = pi/2`, `Sigma1 = 3 pi/2`,
    /// `theta0 = pi/2`, `L0` from (2.1) (`A = 1`, `omega0 = 1`).
    pub state: [Interval; 6],
}

impl PolarRegime {
    /// The model parameters (`sin I = 1`, `cos I = 0`).
    pub fn params(&self) -> ModelParams {
        ModelParams {
            sin_i: Interval::point(1.0),
            cos_i: Interval::point(0.0),
            delta: self.delta,
            eps: Interval::point(self.eps),
            a: Interval::point(1.0),
            omega0: Interval::point(1.0),
        }
    }
}

/// The polar regime of `system` with parameter `p` (must be `0`: `delta2 = delta3 = 0`) and the
/// free parameters `delta1`, `delta4`, for `eps = (A - C)/A != 0`.
pub fn polar_regime(
    system: System,
    p: f64,
    delta1: f64,
    delta4: f64,
    eps: f64,
) -> Result<PolarRegime, MagneticError> {
    if p != 0.0 {
        return Err(MagneticError::NoRegime {
            reason: "on a polar orbit the regimes exist only with delta2 = delta3 = 0 (p = 0)",
        });
    }
    for (name, v) in [("delta1", delta1), ("delta4", delta4)] {
        if !v.is_finite() {
            return Err(MagneticError::Parameter {
                name,
                value: v,
                reason: "must be finite",
            });
        }
    }
    if !(eps.is_finite() && eps != 0.0 && eps.abs() <= super::regimes::MAX_EPS) {
        return Err(MagneticError::Parameter {
            name: "eps",
            value: eps,
            reason: "(A - C)/A must be finite, nonzero, with |eps| <= 0.5",
        });
    }
    let d = [delta1, 0.0, 0.0, delta4].map(Interval::point);
    let b = Interval::point(1.0) - d[0] * Interval::point(eps);
    let c = Interval::point(1.0) - Interval::point(eps);
    let a = Interval::point(1.0);
    if ![b, c, b + c - a, a + c - b, a + b - c]
        .iter()
        .all(|t| t.is_positive())
    {
        return Err(MagneticError::NoRegime {
            reason: super::regimes::NONPHYSICAL,
        });
    }
    let phi0 = system.phi0();
    let (sp, cp) = (phi0.sin(), phi0.cos());
    let l0 = Interval::point(2.0) / (sp.sqr() / a + cp.sqr() / b);
    Ok(PolarRegime {
        system,
        eps,
        delta: d,
        state: [
            Interval::half_pi(),
            Interval::half_pi() * Interval::point(3.0),
            l0,
            Interval::half_pi(),
            system.kappa0(),
            phi0,
        ],
    })
}

/// The right-hand sides of (1.4) in the polar chart at `x = [rho1, Sigma1, L, theta, kappa, phi]`.
pub fn polar_rhs<T, S: Lift<T>>(p: &ModelParams<T>, x: &[S; 6]) -> [S; 6] {
    let ang = [
        x[idx::RHO].clone(),
        x[idx::SIGMA].clone(),
        x[idx::THETA].clone(),
        x[idx::KAPPA].clone(),
        x[idx::PHI].clone(),
    ];
    let xd: [Dual<S, 5>; 5] = std::array::from_fn(|i| Dual::variable(ang[i].clone(), i));
    let w = geometric_force(p, &xd, Chart::Polar);
    let k = p.force_scale::<S>();
    let g = w.d.map(|gi| k.clone() * gi);
    rhs_from_gradient(p, x, g)
}

/// The Jacobian of [`polar_rhs`] (dual numbers over `S`).
pub fn polar_jacobian<T, S: Lift<T>>(p: &ModelParams<T>, x: &[S; 6]) -> [[S; 6]; 6] {
    let xd: [Dual<S, 6>; 6] = std::array::from_fn(|i| Dual::variable(x[i].clone(), i));
    let f = polar_rhs(p, &xd);
    std::array::from_fn(|i| f[i].d.clone())
}

/// Characteristic polynomial `lambda^6 + c1 lambda^5 + ... + c6` of a 6x6 matrix of enclosures
/// by the Faddeev-LeVerrier recursion (`M_k = J M_{k-1} + c_{k-1} I`, `c_k = -tr(J M_k)/k`).
pub fn faddeev_leverrier(j: &[[Interval; 6]; 6]) -> [Interval; 7] {
    let zero = Interval::point(0.0);
    let mut c = [zero; 7];
    c[0] = Interval::point(1.0);
    let mut m = [[zero; 6]; 6];
    for k in 1..=6 {
        let mut nm = [[zero; 6]; 6];
        for (r, row) in nm.iter_mut().enumerate() {
            for (col, e) in row.iter_mut().enumerate() {
                *e = (0..6).fold(zero, |s, t| s + j[r][t] * m[t][col]);
            }
            row[r] = row[r] + c[k - 1];
        }
        m = nm;
        let tr = (0..6).fold(zero, |s, r| {
            s + (0..6).fold(zero, |s2, t| s2 + j[r][t] * m[t][r])
        });
        c[k] = -(tr / Interval::point(k as f64));
    }
    c
}

/// The certified linear verdict at a polar regime.
#[derive(Clone, Debug, PartialEq)]
pub struct PolarCharPoly {
    /// `A1, A2, A3` (the coefficients of `lambda^4, lambda^2, 1`).
    pub a: [Interval; 3],
    /// The certified verdict on the cubic in `mu = lambda^2`.
    pub verdict: Verdict,
    /// The paper's (3.2) on the same coefficients.
    pub condition_3_2: Option<bool>,
}

/// The characteristic polynomial and verdict of a polar regime (from the 6x6 Jacobian of the
/// polar-chart equations; errors if an odd coefficient is certified nonzero).
pub fn polar_characteristic(r: &PolarRegime) -> Result<PolarCharPoly, MagneticError> {
    let j = polar_jacobian(&r.params(), &r.state);
    let c = faddeev_leverrier(&j);
    for k in [1usize, 3, 5] {
        if !c[k].contains_zero() {
            return Err(MagneticError::Structure {
                row: k,
                col: k,
                value: c[k].mid(),
            });
        }
    }
    let a = [c[2], c[4], c[6]];
    Ok(PolarCharPoly {
        a,
        verdict: decide_cubic(a[0], a[1], a[2]),
        condition_3_2: condition_3_2(a[0], a[1], a[2]),
    })
}

/// The integral (1.5) in the polar chart: its kinetic part minus the derived force function.
pub fn polar_integral<T, S: Lift<T>>(p: &ModelParams<T>, x: &[S; 6]) -> S {
    let ang = [
        x[idx::RHO].clone(),
        x[idx::SIGMA].clone(),
        x[idx::THETA].clone(),
        x[idx::KAPPA].clone(),
        x[idx::PHI].clone(),
    ];
    integral_kinetic_part(p, x) - p.force_scale::<S>() * geometric_force(p, &ang, Chart::Polar)
}

/// The Lyapunov verdict at a polar regime by the Hessian of [`polar_integral`] (see
/// [`super::lyapunov`](fn@super::lyapunov); definiteness of the Hessian at a critical point does not depend on the
/// chart, so it is the limit of the non-polar verdicts where those are decided).
pub fn polar_lyapunov(r: &PolarRegime) -> LyapunovReport {
    let p = r.params();
    let xd: [Dual<Dual<Interval, 6>, 6>; 6] =
        std::array::from_fn(|i| Dual::variable(Dual::variable(r.state[i], i), i));
    let h = polar_integral(&p, &xd);
    lyapunov_from_hessian(std::array::from_fn(|i| {
        std::array::from_fn(|j| h.d[i].d[j])
    }))
}
