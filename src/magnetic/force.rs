//! The averaged force function (1.2)-(1.3), the averaged equations of motion (1.4) and their
//! integral (1.5), generic over [`Scalar`](crate::interval::scalar::Scalar) so that they can be evaluated in `f64`, in certified
//! intervals, and differentiated exactly with [`Dual`] numbers.
//!
//! # Normalisation
//! With `omega0^2 = mu / r^3` and the paper's dimensionless parameters
//! `delta1 = (A-B)/(A-C)`, `delta2,3,4 = 4 mu_e J_{1,2,3} cos(delta) / (3 mu (A-C))`, the force
//! function is `<U> = (3/8) omega0^2 (A - C) W` with
//!
//! ```text
//! W = 2 delta2 F1 + 2 delta3 F2 + 2 delta4 F3 + delta1 G_AB + G_AC
//! F1 = 3/4 sinI (1+cos rho) [cos phi sin(kappa+Sigma) + sin phi cos theta cos(kappa+Sigma)]
//!      + sin theta sin phi cosI cos rho - 1/2 sinI sin theta sin phi sin rho sin Sigma
//! F2 = sin theta cos phi cos rho cosI - 1/2 sinI sin theta cos phi sin rho sin Sigma
//!      - 3/4 sinI (1+cos rho) [sin phi sin(kappa+Sigma) - cos theta cos phi cos(kappa+Sigma)]
//! F3 = cos theta cosI cos rho - 1/2 sinI cos theta sin rho sin Sigma
//!      - 3/4 sinI (1+cos rho) sin theta cos(kappa+Sigma)
//! G_AB = 2 (1 - sin^2 theta cos^2 phi) + sin^2 rho (3 sin^2 theta cos^2 phi - 1)
//!      - sin 2theta cos^2 phi sin rho (1+cos rho) sin(kappa+2Sigma)
//!      - sin theta sin 2phi sin rho (1+cos rho) cos(kappa+2Sigma)
//! G_AC = 2 sin^2 theta + sin^2 rho (3 cos^2 theta - 1)
//!      + sin 2theta sin rho (1+cos rho) sin(kappa+2Sigma)      <- factor missing in print
//! ```
//!
//! (the `(3/4) J_i mu_e r^-3 cos(delta)` of (1.2) is `(3/8) omega0^2 (A-C) 2 delta_{i+1}`).
//! The last factor `sin(kappa + 2 Sigma)` of `G_AC` is missing in the printed (1.3)
//! (PROBLEM.md section 2); without it `<U>` would not be a trigonometric polynomial consistent
//! with the `G_AB` term and the systems (2.3)-(2.6) would not follow.

use crate::interval::scalar::{Dual, Lift};
use crate::interval::Interval;

/// The slow angles on which `<U>` depends, in the order used for gradients:
/// `[rho, Sigma, theta, kappa, phi]`.
pub const ANGLE_NAMES: [&str; 5] = ["rho", "Sigma", "theta", "kappa", "phi"];

/// The state of (1.4), in the order `[rho, Sigma, L, theta, kappa, phi]`.
pub const STATE_NAMES: [&str; 6] = ["rho", "Sigma", "L", "theta", "kappa", "phi"];

/// Index of each state variable in a state vector.
pub mod idx {
    /// rho
    pub const RHO: usize = 0;
    /// Sigma
    pub const SIGMA: usize = 1;
    /// L
    pub const L: usize = 2;
    /// theta
    pub const THETA: usize = 3;
    /// kappa
    pub const KAPPA: usize = 4;
    /// phi
    pub const PHI: usize = 5;
}

/// The parameters of the averaged model.
///
/// Units: the moment of inertia `A` and the orbital rate `omega0` are free scales (the tests use
/// `A = 1`, `omega0 = 1`); `eps = (A - C) / A` is the signed oblateness, so `C = A (1 - eps)` and
/// `B = A (1 - delta1 eps)`.
///
/// The field type `T` is [`Interval`] (double precision enclosures) by default; the
/// high-precision path ([`super::precise`]) uses [`crate::interval::fixed::Fx`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModelParams<T = Interval> {
    /// `sin I`.
    pub sin_i: T,
    /// `cos I`.
    pub cos_i: T,
    /// `[delta1, delta2, delta3, delta4]`.
    pub delta: [T; 4],
    /// `eps = (A - C) / A` (signed).
    pub eps: T,
    /// The moment of inertia `A`.
    pub a: T,
    /// The orbital angular rate `omega0`.
    pub omega0: T,
}

impl<T> ModelParams<T> {
    /// The moments `(A, B, C)` lifted to `S`.
    pub fn moments<S: Lift<T>>(&self) -> (S, S, S) {
        let a = S::lift(&self.a);
        let eps = S::lift(&self.eps);
        let d1 = S::lift(&self.delta[0]);
        let one = S::cst(1.0);
        let b = a.clone() * (one.clone() - d1 * eps.clone());
        let c = a.clone() * (one - eps);
        (a, b, c)
    }

    /// The factor `(3/8) omega0^2 (A - C)` with `<U> = factor * W`.
    pub fn force_scale<S: Lift<T>>(&self) -> S {
        let w = S::lift(&self.omega0);
        S::ratio(3, 8) * w.clone() * w * S::lift(&self.a) * S::lift(&self.eps)
    }
}

/// The scaled averaged force function `W = <U> / ((3/8) omega0^2 (A - C))` at the angles
/// `[rho, Sigma, theta, kappa, phi]` (see the module docs for the formula, with the corrected
/// `(A - C)` term).
pub fn scaled_force<T, S: Lift<T>>(p: &ModelParams<T>, ang: &[S; 5]) -> S {
    let [rho, sig, th, ka, ph] = ang.clone();
    let si = S::lift(&p.sin_i);
    let ci = S::lift(&p.cos_i);
    let [d1, d2, d3, d4] = [0, 1, 2, 3].map(|k| S::lift(&p.delta[k]));
    let one = S::cst(1.0);
    let two = S::cst(2.0);
    let three = S::cst(3.0);
    let q34 = S::ratio(3, 4);
    let half = S::ratio(1, 2);

    let (sr, cr) = rho.sin_cos();
    let (st, ct) = th.sin_cos();
    let (sp, cp) = ph.sin_cos();
    let ss = sig.sin();
    let k1 = ka.clone() + sig.clone();
    let k2 = ka + two.clone() * sig;
    let (sk1, ck1) = k1.sin_cos();
    let (sk2, ck2) = k2.sin_cos();
    let opc = one.clone() + cr.clone();
    let s2t = two.clone() * st.clone() * ct.clone();
    let s2p = two.clone() * sp.clone() * cp.clone();
    let cp2 = cp.sq();
    let st2 = st.sq();
    let sr2 = sr.sq();

    let f1 = q34.clone()
        * si.clone()
        * opc.clone()
        * (cp.clone() * sk1.clone() + sp.clone() * ct.clone() * ck1.clone())
        + st.clone() * sp.clone() * ci.clone() * cr.clone()
        - half.clone() * si.clone() * st.clone() * sp.clone() * sr.clone() * ss.clone();
    let f2 = st.clone() * cp.clone() * cr.clone() * ci.clone()
        - half.clone() * si.clone() * st.clone() * cp.clone() * sr.clone() * ss.clone()
        - q34.clone()
            * si.clone()
            * opc.clone()
            * (sp.clone() * sk1.clone() - ct.clone() * cp.clone() * ck1.clone());
    let f3 = ct.clone() * ci * cr.clone()
        - half * si.clone() * ct.clone() * sr.clone() * ss
        - q34 * si * opc.clone() * st.clone() * ck1;
    let g_ab = two.clone() * (one.clone() - st2.clone() * cp2.clone())
        + sr2.clone() * (three.clone() * st2.clone() * cp2.clone() - one.clone())
        - s2t.clone() * cp2 * sr.clone() * opc.clone() * sk2.clone()
        - st.clone() * s2p * sr.clone() * opc.clone() * ck2;
    let g_ac = two.clone() * st2 + sr2 * (three * ct.sq() - one) + s2t * sr * opc * sk2;

    two.clone() * (d2 * f1 + d3 * f2 + d4 * f3) + d1 * g_ab + g_ac
}

/// The averaged force function `<U> = (3/8) omega0^2 (A - C) W`.
pub fn force<T, S: Lift<T>>(p: &ModelParams<T>, ang: &[S; 5]) -> S {
    p.force_scale::<S>() * scaled_force(p, ang)
}

/// `W` and its gradient in `[rho, Sigma, theta, kappa, phi]` (exact derivatives by dual numbers).
pub fn scaled_force_gradient<T, S: Lift<T>>(p: &ModelParams<T>, ang: &[S; 5]) -> (S, [S; 5]) {
    let x: [Dual<S, 5>; 5] = std::array::from_fn(|i| Dual::variable(ang[i].clone(), i));
    let w = scaled_force(p, &x);
    (w.v, w.d)
}

/// `<U>` and its gradient in `[rho, Sigma, theta, kappa, phi]`.
pub fn force_gradient<T, S: Lift<T>>(p: &ModelParams<T>, ang: &[S; 5]) -> (S, [S; 5]) {
    let (w, g) = scaled_force_gradient(p, ang);
    let k = p.force_scale::<S>();
    (k.clone() * w, g.map(|gi| k.clone() * gi))
}

/// The Hessian of `W` in `[rho, Sigma, theta, kappa, phi]` (nested dual numbers).
pub fn scaled_force_hessian<T, S: Lift<T>>(p: &ModelParams<T>, ang: &[S; 5]) -> [[S; 5]; 5] {
    let x: [Dual<Dual<S, 5>, 5>; 5] =
        std::array::from_fn(|i| Dual::variable(Dual::variable(ang[i].clone(), i), i));
    let w = scaled_force(p, &x);
    std::array::from_fn(|i| std::array::from_fn(|j| w.d[i].d[j].clone()))
}

/// The angles `[rho, Sigma, theta, kappa, phi]` of a state `[rho, Sigma, L, theta, kappa, phi]`.
pub fn angles_of<S: Clone>(x: &[S; 6]) -> [S; 5] {
    [
        x[idx::RHO].clone(),
        x[idx::SIGMA].clone(),
        x[idx::THETA].clone(),
        x[idx::KAPPA].clone(),
        x[idx::PHI].clone(),
    ]
}

/// The right-hand sides of the averaged equations (1.4) at the state
/// `x = [rho, Sigma, L, theta, kappa, phi]`:
///
/// ```text
/// rho'   = (U_kappa cos rho - U_Sigma) / (L sin rho)
/// Sigma' = U_rho / (L sin rho)
/// L'     = U_kappa
/// theta' = (1/A - 1/B) L sin theta sin phi cos phi + (cos theta U_kappa - U_phi) / (L sin theta)
/// kappa' = -2 omega0 + L (sin^2 phi / A + cos^2 phi / B) - (U_theta cot theta + U_rho cot rho) / L
/// phi'   = L cos theta (1/C - sin^2 phi / A - cos^2 phi / B) + U_theta / (L sin theta)
/// ```
///
/// Exact in the sense of the chosen scalar type (enclosures for intervals).
pub fn rhs<T, S: Lift<T>>(p: &ModelParams<T>, x: &[S; 6]) -> [S; 6] {
    let (_, g) = force_gradient(p, &angles_of(x));
    rhs_from_gradient(p, x, g)
}

/// The right-hand sides (1.4) given the gradient `g` of `<U>` in `[rho, Sigma, theta, kappa,
/// phi]` at `x` (the form of (1.4) is the same in the polar chart `(rho1, Sigma1)`, with the
/// force function of that chart: see [`super::polar`]).
pub fn rhs_from_gradient<T, S: Lift<T>>(p: &ModelParams<T>, x: &[S; 6], g: [S; 5]) -> [S; 6] {
    let [u_rho, u_sig, u_th, u_ka, u_ph] = g;
    let (a, b, c) = p.moments::<S>();
    let one = S::cst(1.0);
    let l = x[idx::L].clone();
    let (sr, cr) = x[idx::RHO].sin_cos();
    let (st, ct) = x[idx::THETA].sin_cos();
    let (sp, cp) = x[idx::PHI].sin_cos();
    let ia = one.clone() / a;
    let ib = one.clone() / b;
    let ic = one / c;
    let sp2 = sp.sq();
    let cp2 = cp.sq();
    let w0 = S::lift(&p.omega0);

    let rho_dot = (u_ka.clone() * cr.clone() - u_sig) / (l.clone() * sr.clone());
    let sig_dot = u_rho.clone() / (l.clone() * sr.clone());
    let l_dot = u_ka.clone();
    let theta_dot = (ia.clone() - ib.clone()) * l.clone() * st.clone() * sp.clone() * cp
        + (ct.clone() * u_ka - u_ph) / (l.clone() * st.clone());
    let kappa_dot = -(S::cst(2.0) * w0)
        + l.clone() * (sp2.clone() * ia.clone() + cp2.clone() * ib.clone())
        - (u_th.clone() * ct.clone() / st.clone() + u_rho * cr / sr) / l.clone();
    let phi_dot = l.clone() * ct * (ic - sp2 * ia - cp2 * ib) + u_th / (l * st);
    [rho_dot, sig_dot, l_dot, theta_dot, kappa_dot, phi_dot]
}

/// The integral (1.5) of (1.4):
/// `H = L^2/2 [(sin^2 phi / A + cos^2 phi / B) sin^2 theta + cos^2 theta / C] - 2 omega0 L - <U>`.
pub fn integral<T, S: Lift<T>>(p: &ModelParams<T>, x: &[S; 6]) -> S {
    integral_kinetic_part(p, x) - force(p, &angles_of(x))
}

/// The part of (1.5) without the force function:
/// `L^2/2 [(sin^2 phi / A + cos^2 phi / B) sin^2 theta + cos^2 theta / C] - 2 omega0 L`
/// (the same in the polar chart).
pub fn integral_kinetic_part<T, S: Lift<T>>(p: &ModelParams<T>, x: &[S; 6]) -> S {
    let (a, b, c) = p.moments::<S>();
    let one = S::cst(1.0);
    let l = x[idx::L].clone();
    let (st, ct) = (x[idx::THETA].sin(), x[idx::THETA].cos());
    let (sp, cp) = (x[idx::PHI].sin(), x[idx::PHI].cos());
    let kin =
        (sp.sq() * (one.clone() / a) + cp.sq() * (one.clone() / b)) * st.sq() + ct.sq() * (one / c);
    S::ratio(1, 2) * l.sq() * kin - S::cst(2.0) * S::lift(&p.omega0) * l
}

/// The Jacobian `d rhs_i / d x_j` of (1.4) at `x` (exact derivatives by dual numbers over `S`).
pub fn jacobian<T, S: Lift<T>>(p: &ModelParams<T>, x: &[S; 6]) -> [[S; 6]; 6] {
    let xd: [Dual<S, 6>; 6] = std::array::from_fn(|i| Dual::variable(x[i].clone(), i));
    let f = rhs(p, &xd);
    std::array::from_fn(|i| f[i].d.clone())
}

/// The Hessian of the integral (1.5) in the state `[rho, Sigma, L, theta, kappa, phi]` (exact
/// second derivatives by nested dual numbers over `S`; enclosures for intervals).
pub fn integral_hessian<T, S: Lift<T>>(p: &ModelParams<T>, x: &[S; 6]) -> [[S; 6]; 6] {
    let xd: [Dual<Dual<S, 6>, 6>; 6] =
        std::array::from_fn(|i| Dual::variable(Dual::variable(x[i].clone(), i), i));
    let h = integral(p, &xd);
    std::array::from_fn(|i| std::array::from_fn(|j| h.d[i].d[j].clone()))
}
