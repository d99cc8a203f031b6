//! Continua of equilibria of a symmetric body (docs/direct.md, "Symmetric bodies").
//!
//! An axisymmetric body `J = J_o I + D e_s e_s^T` (`D = J_s - J_o != 0`) with `k = k_s e_s`
//! is invariant under rotations about `e_s`, and no frame is fixed by them: every equilibrium
//! lies on a circle of equilibria and none is isolated. The potential
//! `U = (3/2) gamma.J.gamma - (1/2) beta.J.beta - k.beta` depends only on the direction
//! `u = (alpha_s, beta_s, gamma_s)` of the symmetry axis in the orbital frame:
//! `U = const + (3/2) D u_gamma^2 - (1/2) D u_beta^2 - k_s u_beta`, and `C -> u` is a
//! submersion `SO(3) -> S^2`, so the equilibria (critical points of `U`) are the preimages of
//! the critical points of `f(u)` on the sphere. The Lagrange conditions
//! `0 = mu u_alpha`, `-D u_beta - k_s = mu u_beta`, `3 D u_gamma = mu u_gamma` give exactly:
//!
//! - `u = (0, +-1, 0)` (axis along the orbit normal), always: two circles;
//! - `u_gamma = 0`, `u_beta = -k_s/D`, `u_alpha = +-sqrt(1 - u_beta^2)` if `|k_s| < |D|`;
//! - `u_alpha = 0`, `u_beta = -k_s/(4D)`, `u_gamma = +-sqrt(1 - u_beta^2)` if `|k_s| < 4|D|`;
//!
//! (at `|k_s| = |D|` or `4|D|` the pair merges with `u = (0, -sign(k_s D), 0)`). A spherical
//! body (`J = J_o I`) has `U = const - k.beta`: for `k != 0` the two circles `beta = +-k/|k|`
//! (any rotation about `beta`), for `k = 0` every orientation.

use crate::exact::{Rational, RationalInterval};
use crate::gyrostat::frame::{IVec3, Vec3};

/// One connected family of non-isolated equilibria. Serde: externally tagged,
/// `{"axis_circle": {"axis", "axis_in_orbit_frame"}}`, `{"normal_circle": {"beta"}}`,
/// `"everything"` (the `"continua"` member of `equilibria --format json` is
/// [`super::report::ContinuumReport`]).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ContinuumFamily {
    /// Axisymmetric body, `k` along the axis: the frames whose symmetry axis `e_s` has the
    /// orbital-frame direction `axis_in_orbit_frame = (alpha_s, beta_s, gamma_s)` (enclosures),
    /// a circle (any rotation about `e_s`).
    AxisCircle {
        /// The symmetry axis (0-based body axis).
        axis: usize,
        /// `(alpha_s, beta_s, gamma_s)`, the axis direction in orbital coordinates.
        axis_in_orbit_frame: IVec3,
    },
    /// Spherical body, `k != 0`: `beta = +-k/|k|` (body coordinates, enclosures), any rotation
    /// about it (a circle).
    NormalCircle {
        /// The orbit normal in body coordinates.
        beta: IVec3,
    },
    /// Spherical body, `k = 0`: every orientation is an equilibrium.
    Everything,
}

fn point(q: Rational) -> RationalInterval {
    RationalInterval::point(q)
}

/// The families of a symmetric body whose equilibria are not isolated, `None` when they are
/// (a triaxial body, or an axisymmetric one with `k` off its axis).
pub(crate) fn families(j: &Vec3, k: &Vec3, bits: u64) -> Option<Vec<ContinuumFamily>> {
    let zero = || Rational::from(0u32);
    let one = Rational::from(1u32);
    if j[0] == j[2] {
        let n2 = k.iter().fold(zero(), |s, c| s + c * c);
        if n2 == 0u32 {
            return Some(vec![ContinuumFamily::Everything]);
        }
        let n = point(n2).sqrt(bits + 8)?;
        let b = k.clone().map(|c| point(c).div(&n).expect("|k| > 0"));
        let minus = b.clone().map(|c| c.neg());
        return Some(vec![
            ContinuumFamily::NormalCircle { beta: b },
            ContinuumFamily::NormalCircle { beta: minus },
        ]);
    }
    let (s, jo) = if j[0] == j[1] {
        (2, &j[0])
    } else if j[1] == j[2] {
        (0, &j[1])
    } else {
        return None;
    };
    if (0..3).any(|i| i != s && k[i] != 0u32) {
        return None;
    }
    let d = &j[s] - jo;
    let ks = &k[s];
    let mut out = Vec::new();
    let mut circle = |u: [RationalInterval; 3]| {
        out.push(ContinuumFamily::AxisCircle {
            axis: s,
            axis_in_orbit_frame: u,
        })
    };
    for sign in [1i32, -1] {
        circle([point(zero()), point(Rational::from(sign)), point(zero())]);
    }
    // u_beta = -k_s/(c D), c = 1 (u_gamma = 0) or 4 (u_alpha = 0), inside (-1, 1)
    for (c, free) in [(1u32, 0usize), (4, 2)] {
        let ub = -(ks / (&d * Rational::from(c)));
        let rest = &one - &ub * &ub;
        if rest <= 0u32 {
            continue;
        }
        let r = point(rest).sqrt(bits + 8)?;
        for sign in [1i32, -1] {
            let mut u = [point(zero()), point(ub.clone()), point(zero())];
            u[free] = if sign > 0 { r.clone() } else { r.neg() };
            circle(u);
        }
    }
    Some(out)
}
