//! The averaged first-approximation system (9) in slow time `tau = eps^2 t~`, and its
//! integration ([`evolve`]).
//!
//! State `y = (G, T, k^2, delta, lambda)`. With `W = 1 - E/K` and `R, S` of (6):
//!
//! ```text
//! dG/dtau = -(G/R) { I22 (A1-A3) W + I33 (A1-A2)(k^2 - W) + I11 (A2-A3)(1 - W) }
//! dT/dtau = -(2T/R) { I22 (A1-A3) W + I33 (A1-A2)(k^2-W)
//!                     + (A/S) [ (I33/A3)(k^2-W) + (I22/A2)(1-k^2) W ]
//!                     + I11 (A2-A3) R (1-W) / (A1 S) },      A = (A1-A2)(A1-A3)(A2-A3)
//! dk^2/dtau = (1/N) { (1-chi)(1-k^2) - [(1-chi) + (1+chi) k^2] E/K }                 (8)
//! N* = A2 + A3 - 2 A1 + 3 (2 A1 T / G^2 - 1) [ A3 + (A2 - A3) (K-E)/(K k^2) ]
//! ddelta/dtau  = -(3/(2G)) beta2 beta3 N*,  dlambda/dtau = (3/(2G sin delta)) beta1 beta3 N*
//! beta1 = cos(nu-lambda) cos delta, beta2 = sin(nu-lambda), beta3 = cos(nu-lambda) sin delta
//! ```
//!
//! The true anomaly enters through the [`NuMode`]. `dlambda/dtau` is evaluated as
//! `(3/(2G)) cos^2(nu - lambda) cos(delta) N*`, in which `sin delta` has cancelled, so the
//! system has no singularity at `delta = 0`.
//!
//! The `k^2` equation is integrated in the division-free form of
//! [`Satellite::k2_coefficients`]; `k^2` is clamped to `[0, 1]` inside the right-hand side (both
//! ends are equilibria of (8), so the exact solution never leaves the interval).

use super::elliptic::{e_over_k, w_over_k2};
use super::{RotationError, Satellite};
use crate::ode::{adams, dop853, OdeSystem, Stats, Tolerances};
use serde::Serialize;

/// How the true anomaly `nu` enters the averaged equations.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum NuMode {
    /// Averaged over `nu` as well (the consistent first approximation, since `nu` is fast in
    /// `tau`): `<beta2 beta3> = 0`, `<beta1 beta3> = sin(2 delta)/4`, so `delta` is constant and
    /// `dlambda/dtau = 3 N* cos(delta) / (4 G)`.
    Averaged,
    /// `nu = nu0 + tau / eps` (the orbital motion resolved in slow time; stiff-oscillatory for
    /// small `eps`).
    Fast {
        /// `eps = omega_0 / omega`, must be > 0.
        eps: f64,
        /// Initial true anomaly (radians).
        nu0: f64,
    },
    /// `nu` frozen at `nu0` (the reading under which the paper's hodograph figures appear; not a
    /// consistent approximation).
    Frozen {
        /// The fixed true anomaly (radians).
        nu0: f64,
    },
}

impl NuMode {
    fn validate(&self) -> Result<(), RotationError> {
        match *self {
            NuMode::Averaged => Ok(()),
            NuMode::Fast { eps, nu0 } => {
                if !(eps.is_finite() && eps > 0.0) {
                    return Err(RotationError::Initial {
                        field: "eps",
                        reason: format!("must be finite and > 0, got {eps}"),
                    });
                }
                if !nu0.is_finite() {
                    return Err(RotationError::Initial {
                        field: "nu0",
                        reason: "must be finite".into(),
                    });
                }
                Ok(())
            }
            NuMode::Frozen { nu0 } => {
                if nu0.is_finite() {
                    Ok(())
                } else {
                    Err(RotationError::Initial {
                        field: "nu0",
                        reason: "must be finite".into(),
                    })
                }
            }
        }
    }
}

/// `N*` of (6): `A2 + A3 - 2 A1 + 3 (2 A1 T / G^2 - 1) [A3 + (A2 - A3) (K - E)/(K k^2)]`.
///
/// Float; the factor `(K - E)/(K k^2)` comes from [`w_over_k2`] (series near `k = 0`).
pub fn n_star(sat: &Satellite, g: f64, t: f64, k2: f64) -> f64 {
    let k2 = k2.clamp(0.0, 1.0);
    sat.a2 + sat.a3 - 2.0 * sat.a1
        + 3.0 * (2.0 * sat.a1 * t / (g * g) - 1.0) * (sat.a3 + (sat.a2 - sat.a3) * w_over_k2(k2))
}

/// `dG/dtau` of (9).
pub fn dg_dtau(sat: &Satellite, g: f64, k2: f64) -> f64 {
    let k2 = k2.clamp(0.0, 1.0);
    let [i1, i2, i3] = sat.diag();
    let (a1, a2, a3) = (sat.a1, sat.a2, sat.a3);
    let w = k2 * w_over_k2(k2);
    -(g / sat.r_of(k2))
        * (i2 * (a1 - a3) * w + i3 * (a1 - a2) * (k2 - w) + i1 * (a2 - a3) * (1.0 - w))
}

/// `dT/dtau` of (9), in the paper's form.
pub fn dt_dtau(sat: &Satellite, t: f64, k2: f64) -> f64 {
    let k2 = k2.clamp(0.0, 1.0);
    let [i1, i2, i3] = sat.diag();
    let (a1, a2, a3) = (sat.a1, sat.a2, sat.a3);
    let w = k2 * w_over_k2(k2);
    let r = sat.r_of(k2);
    let s = sat.s_of(k2);
    let aa = (a1 - a2) * (a1 - a3) * (a2 - a3);
    -(2.0 * t / r)
        * (i2 * (a1 - a3) * w
            + i3 * (a1 - a2) * (k2 - w)
            + aa / s * (i3 / a3 * (k2 - w) + i2 / a2 * (1.0 - k2) * w)
            + i1 * (a2 - a3) * r / (a1 * s) * (1.0 - w))
}

/// `dT/dtau` in the equivalent form obtained directly from `dT/dt = -<omega . I omega>` over the
/// Euler-Poinsot motion: `-(2T/S) [ I11 (A2-A3)(1-W)/A1 + I22 (A1-A3) W/A2 + I33 (A1-A2)(k^2-W)/A3 ]`.
/// Used to cross-check the paper's (6) (they agree identically; see `docs/rotation.md`).
pub fn dt_dtau_direct(sat: &Satellite, t: f64, k2: f64) -> f64 {
    let k2 = k2.clamp(0.0, 1.0);
    let [i1, i2, i3] = sat.diag();
    let (a1, a2, a3) = (sat.a1, sat.a2, sat.a3);
    let w = k2 * w_over_k2(k2);
    -(2.0 * t / sat.s_of(k2))
        * (i1 * (a2 - a3) * (1.0 - w) / a1
            + i2 * (a1 - a3) * w / a2
            + i3 * (a1 - a2) * (k2 - w) / a3)
}

/// `dk^2/dtau` of (8) in division-free form (see [`Satellite::k2_coefficients`]), evaluated as
/// `k^2 [(c - c chi)(w - 1) - (c + c chi) E/K]` with `w = W/k^2`, which equals (8) identically and
/// keeps full relative accuracy as `k^2 -> 0`, where it behaves as `-(3 + chi) k^2 / (2N)`.
pub fn dk2_dtau(sat: &Satellite, k2: f64) -> f64 {
    let k2 = k2.clamp(0.0, 1.0);
    let (c, cchi) = sat.k2_coefficients();
    // With w = W/k^2 and E/K = 1 - k^2 w, (8) is exactly
    // k^2 [ (c - c chi)(w - 1) - (c + c chi) E/K ], free of the cancellation of the printed
    // form near k^2 = 0 (whose O(1) terms cancel to O(k^2)).
    let w = w_over_k2(k2);
    let ek = e_over_k(k2);
    k2 * ((c - cchi) * (w - 1.0) - (c + cchi) * ek)
}

/// The averaged system (9) as an [`OdeSystem`] in `tau`, state `(G, T, k^2, delta, lambda)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AveragedSystem {
    /// The satellite.
    pub sat: Satellite,
    /// How `nu` enters.
    pub nu_mode: NuMode,
}

impl OdeSystem for AveragedSystem {
    fn dim(&self) -> usize {
        5
    }
    fn rhs(&self, tau: f64, y: &[f64], dy: &mut [f64]) {
        let (g, t, k2, delta, lambda) = (y[0], y[1], y[2], y[3], y[4]);
        let sat = &self.sat;
        dy[0] = dg_dtau(sat, g, k2);
        dy[1] = dt_dtau(sat, t, k2);
        dy[2] = dk2_dtau(sat, k2);
        let ns = n_star(sat, g, t, k2);
        match self.nu_mode {
            NuMode::Averaged => {
                dy[3] = 0.0;
                dy[4] = 0.75 * ns * delta.cos() / g;
            }
            NuMode::Fast { eps, nu0 } => {
                let phi = nu0 + tau / eps - lambda;
                let (sp, cp) = phi.sin_cos();
                dy[3] = -1.5 / g * sp * cp * delta.sin() * ns;
                dy[4] = 1.5 / g * cp * cp * delta.cos() * ns;
            }
            NuMode::Frozen { nu0 } => {
                let (sp, cp) = (nu0 - lambda).sin_cos();
                dy[3] = -1.5 / g * sp * cp * delta.sin() * ns;
                dy[4] = 1.5 / g * cp * cp * delta.cos() * ns;
            }
        }
    }
}

/// Initial values: `G(0) > 0`, `k^2(0)` in `[0, 1]`, the angles `delta(0)`, `lambda(0)` (radians).
/// `T(0)` follows from (5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Initial {
    /// `G(0)`.
    pub g: f64,
    /// `k^2(0)`.
    pub k2: f64,
    /// `delta(0)`: angle between `G` and the orbit normal `x3`.
    pub delta: f64,
    /// `lambda(0)`: azimuth of `G` about `x3`, from `x1` (perigee direction).
    pub lambda: f64,
}

impl Initial {
    /// The paper's initial values: `G = 1`, `k^2 = 0.99`, `delta = lambda = pi/4`.
    pub fn paper() -> Self {
        Initial {
            g: 1.0,
            k2: 0.99,
            delta: std::f64::consts::FRAC_PI_4,
            lambda: std::f64::consts::FRAC_PI_4,
        }
    }

    fn validate(&self) -> Result<(), RotationError> {
        if !(self.g.is_finite() && self.g > 0.0) {
            return Err(RotationError::Initial {
                field: "G",
                reason: format!("must be finite and > 0, got {}", self.g),
            });
        }
        if !(0.0..=1.0).contains(&self.k2) {
            return Err(RotationError::Initial {
                field: "k2",
                reason: format!(
                    "must lie in [0, 1] (motions about the A1 axis), got {}",
                    self.k2
                ),
            });
        }
        if !self.delta.is_finite() {
            return Err(RotationError::Initial {
                field: "delta",
                reason: "must be finite".into(),
            });
        }
        if !self.lambda.is_finite() {
            return Err(RotationError::Initial {
                field: "lambda",
                reason: "must be finite".into(),
            });
        }
        Ok(())
    }
}

/// Which integrator [`evolve`] uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Method {
    /// Variable-order Adams-Moulton with Newton corrector (implicit, as the paper).
    AdamsNewton,
    /// Variable-order Adams-Bashforth-Moulton PECE.
    AdamsPece,
    /// Explicit Runge-Kutta DOP853.
    Dop853,
}

/// Options of [`evolve`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EvolveOptions {
    /// How `nu` enters.
    pub nu_mode: NuMode,
    /// Integrator.
    pub method: Method,
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance.
    pub atol: f64,
}

impl Default for EvolveOptions {
    /// Averaged `nu`, Adams-Newton, `rtol = 1e-10`, `atol = 1e-12`.
    fn default() -> Self {
        EvolveOptions {
            nu_mode: NuMode::Averaged,
            method: Method::AdamsNewton,
            rtol: 1e-10,
            atol: 1e-12,
        }
    }
}

/// The state at one output time (field names as in the CLI's JSON).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Sample {
    /// Slow time.
    pub tau: f64,
    /// Angular momentum magnitude.
    #[serde(rename = "G")]
    pub g: f64,
    /// Kinetic energy.
    #[serde(rename = "T")]
    pub t: f64,
    /// Squared modulus `k^2`.
    pub k2: f64,
    /// Angle between `G` and the orbit normal.
    pub delta: f64,
    /// Azimuth of `G`.
    pub lambda: f64,
}

impl Sample {
    /// The angular-momentum vector in the orbital frame `Ox1x2x3`:
    /// `G (sin delta cos lambda, sin delta sin lambda, cos delta)`.
    pub fn momentum(&self) -> [f64; 3] {
        let (sd, cd) = self.delta.sin_cos();
        let (sl, cl) = self.lambda.sin_cos();
        [self.g * sd * cl, self.g * sd * sl, self.g * cd]
    }
}

/// Result of [`evolve`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Evolution {
    /// `chi` of (7) (`None` if infinite).
    pub chi: Option<f64>,
    /// `N` of (7) (`None` if infinite).
    pub n: Option<f64>,
    /// `T(0)` from (5).
    pub t0: f64,
    /// The states at the requested times.
    pub samples: Vec<Sample>,
    /// Integrator work.
    #[serde(skip)]
    pub stats: Stats,
}

/// Integrates the averaged system (9) from `init` and returns the states at the slow times
/// `taus` (finite, non-decreasing, `>= 0`).
///
/// Float with local error control (`opts.rtol`, `opts.atol`). Errors: invalid satellite,
/// initial values, `nu` mode, tolerances or times ([`RotationError`]).
///
/// ```
/// use resultant_toolkit::rotation::{evolve, EvolveOptions, Initial, Satellite};
/// let ev = evolve(&Satellite::paper_case_1(), &Initial::paper(), &[0.0, 1.0],
///                 &EvolveOptions::default()).unwrap();
/// assert!(ev.samples[1].g < ev.samples[0].g);
/// ```
pub fn evolve(
    sat: &Satellite,
    init: &Initial,
    taus: &[f64],
    opts: &EvolveOptions,
) -> Result<Evolution, RotationError> {
    sat.validate()?;
    init.validate()?;
    opts.nu_mode.validate()?;
    let tol = Tolerances::new(opts.rtol, opts.atol)?;
    let t0 = sat.t_from_k2(init.g, init.k2);
    let y0 = [init.g, t0, init.k2, init.delta, init.lambda];
    let sys = AveragedSystem {
        sat: *sat,
        nu_mode: opts.nu_mode,
    };
    let sol = match opts.method {
        Method::AdamsNewton | Method::AdamsPece => {
            let mut o = adams::AdamsOptions::new(tol);
            o.corrector = if opts.method == Method::AdamsNewton {
                adams::Corrector::Newton
            } else {
                adams::Corrector::Pece
            };
            if let NuMode::Fast { eps, .. } = opts.nu_mode {
                o.h_max = eps; // resolve the orbital oscillation (period 2 pi eps in tau)
            }
            adams::integrate(&sys, 0.0, &y0, taus, &o)?
        }
        Method::Dop853 => {
            let mut o = dop853::Dop853Options::new(tol);
            if let NuMode::Fast { eps, .. } = opts.nu_mode {
                o.h_max = eps;
            }
            dop853::integrate(&sys, 0.0, &y0, taus, &o)?
        }
    };
    let samples = sol
        .t
        .iter()
        .zip(&sol.y)
        .map(|(&tau, y)| Sample {
            tau,
            g: y[0],
            t: y[1],
            k2: y[2],
            delta: y[3],
            lambda: y[4],
        })
        .collect();
    Ok(Evolution {
        chi: sat.chi(),
        n: sat.n(),
        t0,
        samples,
        stats: sol.stats,
    })
}
