//! The unaveraged rigid body, to validate the averaging: Euler's equations with the
//! gravity-gradient and drag torques, and the attitude kinematics, in the paper's dimensionless
//! fast time `t~` (so `tau = eps^2 t~`, `nu = nu0 + eps t~`).
//!
//! State `(omega_1, omega_2, omega_3, R_11, ..., R_33)`: body angular velocity and the rotation
//! matrix `R` (row-major) taking body coordinates to the orbital frame `Ox1x2x3`
//! (`x1` to the perigee, `x2` along the velocity there, `x3` the orbit normal). With `A` the
//! inertia matrix, `I` the drag matrix, `e_r = (cos nu, sin nu, 0)` the radial unit vector and
//! `r = R^T e_r` its body components:
//!
//! ```text
//! A omega' = (A omega) x omega + eps^2 [ 3 r x (A r) - I omega ],     R' = R [omega]_x .
//! ```
//!
//! Outputs are the slow variables of the averaged theory: `G = |A omega|`,
//! `T = omega . A omega / 2`, `k^2` from (5), and `delta`, `lambda` from the orbital-frame
//! components of `R A omega`.

use super::{averaged::Sample, Initial, RotationError, Satellite};
use crate::ode::{dop853, OdeSystem, Solution, Tolerances};

/// The full (unaveraged) equations of motion as an [`OdeSystem`] in fast time `t~`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidBody {
    /// The satellite (drag matrix used in full).
    pub sat: Satellite,
    /// `eps = omega_0 / Omega_0`.
    pub eps: f64,
    /// Initial true anomaly.
    pub nu0: f64,
    /// Include the gravity-gradient torque.
    pub gravity: bool,
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

impl OdeSystem for RigidBody {
    fn dim(&self) -> usize {
        12
    }
    fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64]) {
        let a = [self.sat.a1, self.sat.a2, self.sat.a3];
        let w = [y[0], y[1], y[2]];
        let r = &y[3..12];
        let aw = [a[0] * w[0], a[1] * w[1], a[2] * w[2]];
        let mut torque = cross(aw, w);
        let e2 = self.eps * self.eps;
        for i in 0..3 {
            let iw: f64 = (0..3).map(|j| self.sat.drag[i][j] * w[j]).sum();
            torque[i] -= e2 * iw;
        }
        if self.gravity {
            let nu = self.nu0 + self.eps * t;
            let (s, c) = nu.sin_cos();
            // r_b = R^T e_r
            let rb = [
                r[0] * c + r[3] * s,
                r[1] * c + r[4] * s,
                r[2] * c + r[5] * s,
            ];
            let arb = [a[0] * rb[0], a[1] * rb[1], a[2] * rb[2]];
            let g = cross(rb, arb);
            for i in 0..3 {
                torque[i] += 3.0 * e2 * g[i];
            }
        }
        for i in 0..3 {
            dy[i] = torque[i] / a[i];
        }
        // R' = R [w]_x, [w]_x = [[0,-w3,w2],[w3,0,-w1],[-w2,w1,0]]
        for row in 0..3 {
            let (r0, r1, r2) = (r[3 * row], r[3 * row + 1], r[3 * row + 2]);
            dy[3 + 3 * row] = r1 * w[2] - r2 * w[1];
            dy[3 + 3 * row + 1] = r2 * w[0] - r0 * w[2];
            dy[3 + 3 * row + 2] = r0 * w[1] - r1 * w[0];
        }
    }
}

/// Initial state of the rigid body matching the averaged initial values `init`: the
/// Euler-Poinsot phase with `omega_2 = 0` (`u = 0`), `omega_1, omega_3 > 0` from `G`, `T` of (5),
/// and an attitude taking `A omega / G` to `(sin delta cos lambda, sin delta sin lambda, cos delta)`.
pub fn initial_state(sat: &Satellite, init: &Initial) -> Vec<f64> {
    let (a1, a3) = (sat.a1, sat.a3);
    let g = init.g;
    let t = sat.t_from_k2(g, init.k2);
    let w1 = ((g * g - 2.0 * t * a3) / (a1 * (a1 - a3))).max(0.0).sqrt();
    let w3 = ((2.0 * t * a1 - g * g) / (a3 * (a1 - a3))).max(0.0).sqrt();
    let w = [w1, 0.0, w3];
    let hb = [a1 * w1 / g, 0.0, a3 * w3 / g];
    // M: body -> frame with hb -> e3 (rotation about hb x e3)
    let m = rotation_taking(hb, [0.0, 0.0, 1.0]);
    let (sd, cd) = init.delta.sin_cos();
    let (sl, cl) = init.lambda.sin_cos();
    // Y columns: y1, y2, y3 in the orbital frame
    let y1 = [cl * cd, sl * cd, -sd];
    let y2 = [-sl, cl, 0.0];
    let y3 = [sd * cl, sd * sl, cd];
    let ymat = [
        [y1[0], y2[0], y3[0]],
        [y1[1], y2[1], y3[1]],
        [y1[2], y2[2], y3[2]],
    ];
    let mut out = vec![w[0], w[1], w[2]];
    for i in 0..3 {
        for j in 0..3 {
            out.push((0..3).map(|k| ymat[i][k] * m[k][j]).sum());
        }
    }
    out
}

/// The rotation matrix taking the unit vector `a` to the unit vector `b` (Rodrigues).
fn rotation_taking(a: [f64; 3], b: [f64; 3]) -> [[f64; 3]; 3] {
    let v = cross(a, b);
    let c: f64 = a.iter().zip(&b).map(|(x, y)| x * y).sum();
    let s2: f64 = v.iter().map(|x| x * x).sum();
    let mut r = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    if s2 < 1e-30 {
        if c < 0.0 {
            // half turn about an axis orthogonal to a
            let p = if a[0].abs() < 0.9 {
                [1.0, 0.0, 0.0]
            } else {
                [0.0, 1.0, 0.0]
            };
            let u = cross(a, p);
            let nu = u.iter().map(|x| x * x).sum::<f64>().sqrt();
            let u = [u[0] / nu, u[1] / nu, u[2] / nu];
            for i in 0..3 {
                for j in 0..3 {
                    r[i][j] = 2.0 * u[i] * u[j] - if i == j { 1.0 } else { 0.0 };
                }
            }
        }
        return r;
    }
    let vx = [[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]];
    let f = (1.0 - c) / s2;
    for i in 0..3 {
        for j in 0..3 {
            let vx2: f64 = (0..3).map(|k| vx[i][k] * vx[k][j]).sum();
            r[i][j] += vx[i][j] + f * vx2;
        }
    }
    r
}

/// The slow variables `(G, T, k^2, delta, lambda)` of a rigid-body state at slow time `tau`.
pub fn slow_variables(sat: &Satellite, tau: f64, y: &[f64]) -> Sample {
    let a = [sat.a1, sat.a2, sat.a3];
    let w = [y[0], y[1], y[2]];
    let hb = [a[0] * w[0], a[1] * w[1], a[2] * w[2]];
    let r = &y[3..12];
    let h: Vec<f64> = (0..3)
        .map(|i| (0..3).map(|j| r[3 * i + j] * hb[j]).sum())
        .collect();
    let g = hb.iter().map(|x| x * x).sum::<f64>().sqrt();
    let t = 0.5 * (0..3).map(|i| w[i] * hb[i]).sum::<f64>();
    Sample {
        tau,
        g,
        t,
        k2: sat.k2_from_gt(g, t),
        delta: (h[2] / g).clamp(-1.0, 1.0).acos(),
        lambda: h[1].atan2(h[0]),
    }
}

/// Integrates the rigid body with DOP853 (`rtol`, `atol = rtol * 1e-2`) and reports the slow
/// variables at the slow times `taus` (`t~ = tau / eps^2`). The `lambda` values are unwrapped to
/// be continuous.
///
/// Float with local error control; the averaged theory predicts agreement with [`super::evolve`]
/// in `NuMode::Averaged` to `O(eps)`.
pub fn simulate(
    sat: &Satellite,
    init: &Initial,
    eps: f64,
    nu0: f64,
    taus: &[f64],
    rtol: f64,
) -> Result<(Vec<Sample>, Solution), RotationError> {
    sat.validate()?;
    if !(eps.is_finite() && eps > 0.0) {
        return Err(RotationError::Initial {
            field: "eps",
            reason: format!("must be finite and > 0, got {eps}"),
        });
    }
    let body = RigidBody {
        sat: *sat,
        eps,
        nu0,
        gravity: true,
    };
    let y0 = initial_state(sat, init);
    let ts: Vec<f64> = taus.iter().map(|t| t / (eps * eps)).collect();
    let tol = Tolerances::new(rtol, rtol * 1e-2)?;
    let sol = dop853::integrate(&body, 0.0, &y0, &ts, &dop853::Dop853Options::new(tol))?;
    let mut out: Vec<Sample> = sol
        .y
        .iter()
        .zip(taus)
        .map(|(y, &tau)| slow_variables(sat, tau, y))
        .collect();
    let mut prev = init.lambda;
    for s in out.iter_mut() {
        let two_pi = 2.0 * std::f64::consts::PI;
        s.lambda -= two_pi * ((s.lambda - prev) / two_pi).round();
        prev = s.lambda;
    }
    Ok((out, sol))
}
