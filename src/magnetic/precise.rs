//! The stability decision at one inclination re-done in 256-bit fixed-point interval arithmetic
//! ([`Fx`]), for the points where double-precision enclosures straddle a boundary
//! (`Delta = 0`, `A3 = 0`, a (3.2) inequality).
//!
//! # Method
//! Everything is recomputed from the inclination (an exact `f64`, in degrees) with certified
//! 256-bit enclosures: `pi`, `I`, `nu = (I + atan(2 tan I))/2`, the regime angles; `delta4` is
//! eliminated exactly through `W_rho = 0`; the root `delta1` of the exact condition `phi' = 0`
//! is refined by the secant method (on midpoints: no guarantee needed) starting from the
//! certified double-precision bracket of [`regime`], and then *certified* by opposite certified
//! signs of the 256-bit enclosure of `phi'` at the two ends of a bracket of width about `2^-191`
//! (widened in steps of `2^16` if needed), which must lie inside the double-precision bracket (so it is the same root). The
//! Jacobian of (1.4) at the regime follows by dual numbers over [`Fx`], then `A1, A2, A3`, the
//! discriminant and `A2^2 - 4 A1 A3` in [`Fx`]; only these final enclosures are rounded outward
//! to double intervals, and decided with the same logic as the double path
//! ([`decide_cubic_with`], [`condition_3_2_with`]).
//!
//! A point that is still undecided here has its deciding quantity within about `2^-180` (relative
//! to its terms) of zero: in practice the boundary itself, or a tangency.

use super::force::{idx, jacobian, rhs, scaled_force_gradient, ModelParams};
use super::regimes::{regime, System};
use super::stability::{
    coefficients_from_blocks, condition_3_2_with, cubic_discriminant, decide_cubic_with, Verdict,
    X_IDX, Y_IDX,
};
use super::MagneticError;
use crate::interval::fixed::{Fx, FX_PREC};
use crate::interval::scalar::Scalar;
use crate::interval::Interval;

/// The result of the high-precision evaluation at one inclination.
#[derive(Clone, Debug, PartialEq)]
pub struct PreciseCharPoly {
    /// `A1, A2, A3` rounded outward from their 256-bit enclosures.
    pub a: [Interval; 3],
    /// The discriminant, rounded outward from its 256-bit enclosure.
    pub disc: Interval,
    /// `delta1` (certified 256-bit root, rounded outward).
    pub delta1: Interval,
    /// `log2` of the width of the 256-bit `delta1` enclosure.
    pub delta1_width_log2: f64,
    /// The certified verdict on the cubic.
    pub verdict: Verdict,
    /// The paper's (3.2) on the same coefficients (`None`: undecided).
    pub condition_3_2: Option<bool>,
}

fn c(x: f64) -> Fx {
    Fx::cst(x)
}

/// The characteristic cubic of the exact regime of `system` (parameter `p`, inclination `i_deg`,
/// `eps = (A - C)/A != 0`, `A = 1`, `omega0 = 1`) and its verdict, in 256-bit arithmetic.
///
/// Errors: those of [`regime`] (no certified double-precision regime), `eps = 0`, or
/// [`MagneticError::Undecided`] when the 256-bit root cannot be certified.
pub fn precise_characteristic(
    system: System,
    i_deg: f64,
    p: f64,
    eps: f64,
) -> Result<PreciseCharPoly, MagneticError> {
    if eps == 0.0 {
        return Err(MagneticError::Parameter {
            name: "eps",
            value: 0.0,
            reason: "stability needs the exact regime at some eps = (A - C)/A != 0",
        });
    }
    let base = regime(system, i_deg, p, eps)?;
    let pi = Fx::pi();
    let half_pi = pi.clone() * Fx::ratio(1, 2);
    let i = c(i_deg) * pi / c(180.0);
    let (si, ci) = i.sin_cos();
    let nu = (i.clone() + (c(2.0) * si.clone() / ci.clone()).atan()) * Fx::ratio(1, 2);
    let rho0 = nu.clone() - i;
    let theta0 = nu;
    let sigma0 = half_pi.clone() * c(3.0);
    let kappa0 = if system.regime_type() == 1 {
        half_pi.clone() * c(3.0)
    } else {
        half_pi.clone()
    };
    let phi0 = if system.phi_n_pi() { c(0.0) } else { half_pi };
    let [d2, d3] = system.delta23(p);
    let params = |d1: Fx, d4: Fx| ModelParams {
        sin_i: si.clone(),
        cos_i: ci.clone(),
        delta: [d1, c(d2), c(d3), d4],
        eps: c(eps),
        a: c(1.0),
        omega0: c(1.0),
    };
    let ang = [
        rho0.clone(),
        sigma0.clone(),
        theta0.clone(),
        kappa0.clone(),
        phi0.clone(),
    ];
    // W_rho is affine in (delta1, delta4): coefficients by evaluation at basis points
    let w_rho = |d1: f64, d4: f64| scaled_force_gradient(&params(c(d1), c(d4)), &ang).1[0].clone();
    let w00 = w_rho(0.0, 0.0);
    let c1 = w_rho(1.0, 0.0) - w00.clone();
    let c4 = w_rho(0.0, 1.0) - w00.clone();
    if c4.sign().unwrap_or(0) == 0 {
        return Err(MagneticError::Undecided {
            what: "the delta4 coefficient of W_rho at 256 bits",
        });
    }
    let delta4_of = |d1: &Fx| -(w00.clone() + c1.clone() * d1.clone()) / c4.clone();
    let state_of = |prm: &ModelParams<Fx>| -> [Fx; 6] {
        let (a, b, cc) = prm.moments::<Fx>();
        let (st, ct) = theta0.sin_cos();
        let (sp, cp) = phi0.sin_cos();
        let den = st.sq() * (sp.sq() / a + cp.sq() / b) + ct.sq() / cc;
        let l0 = c(2.0) * prm.omega0.clone() / den;
        [
            rho0.clone(),
            sigma0.clone(),
            l0,
            theta0.clone(),
            kappa0.clone(),
            phi0.clone(),
        ]
    };
    let residual = |d1: &Fx| -> Fx {
        let prm = params(d1.clone(), delta4_of(d1));
        let x = state_of(&prm);
        rhs(&prm, &x)[idx::PHI].clone()
    };
    // secant iteration on midpoints, from the certified double bracket
    let bracket = base.delta1();
    let lo = Fx::cst(bracket.lo);
    let hi = Fx::cst(bracket.hi);
    let (mut x0, mut x1) = (lo.clone(), hi.clone());
    let (mut f0, mut f1) = (residual(&x0).midpoint(), residual(&x1).midpoint());
    for _ in 0..40 {
        let df = f1.clone() - f0.clone();
        if df.sign().unwrap_or(0) == 0 {
            break;
        }
        // f1 / df first: fixed point keeps absolute precision, so the ratio of two small numbers
        // before the product keeps the relative precision of the step
        let x2 = (x1.clone() - f1.clone() / df * (x1.clone() - x0.clone())).midpoint();
        if !x2.is_valid() {
            break;
        }
        let step = (x2.clone() - x1.clone()).mag_log2();
        (x0, f0) = (x1, f1);
        x1 = x2;
        f1 = residual(&x1).midpoint();
        if step < -(FX_PREC as f64) + 40.0 {
            break;
        }
    }
    // certify: opposite certified signs at x1 -+ h, inside the double bracket
    let mut k = FX_PREC - 64;
    let mut d1 = None;
    while k > 40 {
        let a = x1.widen(k);
        let (l, r) = (a.lower_point(), a.upper_point());
        if !(lo.certainly_le(&l) && r.certainly_le(&hi)) {
            break;
        }
        match (residual(&l).sign(), residual(&r).sign()) {
            (Some(sl), Some(sr)) if sl != 0 && sr != 0 && sl != sr => {
                d1 = Some(a);
                break;
            }
            _ => k -= 16,
        }
    }
    let d1 = d1.ok_or(MagneticError::Undecided {
        what: "a certified 256-bit root delta1 of the phi' condition",
    })?;
    let d4 = delta4_of(&d1);
    let prm = params(d1.clone(), d4);
    let x = state_of(&prm);
    let j = jacobian(&prm, &x);
    for (blk, ix) in [(X_IDX, X_IDX), (Y_IDX, Y_IDX)] {
        for &r in &blk {
            for &cc in &ix {
                if !j[r][cc].contains_zero() {
                    return Err(MagneticError::Structure {
                        row: r,
                        col: cc,
                        value: j[r][cc].value_interval().mid(),
                    });
                }
            }
        }
    }
    let m: [[Fx; 3]; 3] =
        std::array::from_fn(|r| std::array::from_fn(|cc| j[X_IDX[r]][Y_IDX[cc]].clone()));
    let n: [[Fx; 3]; 3] =
        std::array::from_fn(|r| std::array::from_fn(|cc| j[Y_IDX[r]][X_IDX[cc]].clone()));
    let [a1, a2, a3] = coefficients_from_blocks(&m, &n);
    let disc = cubic_discriminant(a1.clone(), a2.clone(), a3.clone());
    let q = a2.sq() - c(4.0) * a1.clone() * a3.clone();
    let ai = [a1, a2, a3].map(|v| v.value_interval());
    let disc_i = disc.value_interval();
    Ok(PreciseCharPoly {
        a: ai,
        disc: disc_i,
        delta1: d1.value_interval(),
        delta1_width_log2: d1.width_log2(),
        verdict: decide_cubic_with(ai[0], ai[1], ai[2], disc_i),
        condition_3_2: condition_3_2_with(ai[0], ai[1], ai[2], q.value_interval()),
    })
}
