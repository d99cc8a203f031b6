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

use super::elliptic::{w_and_e_over_k, w_over_k2};
use super::{RotationError, Satellite};
use crate::ode::{adams, dop853, OdeError, OdeSystem, Solution, Stats, Tolerances};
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

/// Right-hand sides of `G`, `T`, `k^2` and `N*` from precomputed `w = W/k^2`, `ek = E/K`.
fn rates_from_ratios(sat: &Satellite, g: f64, t: f64, k2: f64, w2: f64, ek: f64) -> [f64; 4] {
    let [i1, i2, i3] = sat.diag();
    let (a1, a2, a3) = (sat.a1, sat.a2, sat.a3);
    let w = k2 * w2;
    let r = sat.r_of(k2);
    let s = sat.s_of(k2);
    let aa = (a1 - a2) * (a1 - a3) * (a2 - a3);
    let dg =
        -(g / r) * (i2 * (a1 - a3) * w + i3 * (a1 - a2) * (k2 - w) + i1 * (a2 - a3) * (1.0 - w));
    let dt = -(2.0 * t / r)
        * (i2 * (a1 - a3) * w
            + i3 * (a1 - a2) * (k2 - w)
            + aa / s * (i3 / a3 * (k2 - w) + i2 / a2 * (1.0 - k2) * w)
            + i1 * (a2 - a3) * r / (a1 * s) * (1.0 - w));
    let (c, cchi) = sat.k2_coefficients();
    let dk2 = k2 * ((c - cchi) * (w2 - 1.0) - (c + cchi) * ek);
    let ns = a2 + a3 - 2.0 * a1 + 3.0 * (2.0 * a1 * t / (g * g) - 1.0) * (a3 + (a2 - a3) * w2);
    [dg, dt, dk2, ns]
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
    let (w, ek) = w_and_e_over_k(k2);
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
        let (g, t, delta, lambda) = (y[0], y[1], y[3], y[4]);
        let k2 = y[2].clamp(0.0, 1.0);
        let (w2, ek) = w_and_e_over_k(k2);
        let [dg, dt, dk2, ns] = rates_from_ratios(&self.sat, g, t, k2, w2, ek);
        dy[0] = dg;
        dy[1] = dt;
        dy[2] = dk2;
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

/// [`AveragedSystem`] frozen (zero derivative) once `G` or `T` is at or below `atol`.
struct Guarded {
    inner: AveragedSystem,
    atol: f64,
}

impl OdeSystem for Guarded {
    fn dim(&self) -> usize {
        5
    }
    fn rhs(&self, tau: f64, y: &[f64], dy: &mut [f64]) {
        if y[0] <= self.atol || y[1] <= self.atol {
            dy.iter_mut().for_each(|d| *d = 0.0);
        } else {
            self.inner.rhs(tau, y, dy);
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

/// Why [`evolve`] stopped before the last requested output time: the point where the averaged
/// model (or its numerical solution) stops applying.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StopReason {
    /// `G` decayed to the absolute tolerance `atol` (or below 0). The model describes a fast
    /// rotation, `G` well above 0; at `G <= atol` the local error test no longer controls even the
    /// sign of `G`, and `dlambda/dtau`, proportional to `1/G`, is meaningless.
    GReachedZero,
    /// `T` decayed to the absolute tolerance `atol` (or below 0): `T` is no longer resolved, so
    /// neither is `2 A1 T / G^2` in `N*` (nor `lambda`).
    TReachedZero,
    /// `k^2` reached the separatrix `k^2 = 1` (possible when `N < 0`, i.e. `I33 A1 < I11 A3`:
    /// then `k^2 = 1` attracts and is reached in finite time). Beyond it the body rotates about
    /// the minor axis and the averaged equations (motions about the `A1` axis) do not apply.
    Separatrix,
    /// `k^2` left `[0, 1]` by more than the absolute tolerance (an integration failure: both
    /// ends are equilibria of (8)).
    K2LeftRange,
    /// The integrator failed: the step size collapsed, the state became non-finite, or the step
    /// budget ran out.
    StepCollapse,
}

impl StopReason {
    /// A one-line explanation for a person.
    pub fn explain(&self) -> &'static str {
        match self {
            StopReason::GReachedZero => "G decayed to the absolute tolerance atol: the fast-rotation model needs G well above 0, and below atol G (and lambda, whose rate is proportional to 1/G) is not resolved",
            StopReason::TReachedZero => "T decayed to the absolute tolerance atol: T, and with it 2 A1 T / G^2 in N* and lambda, is not resolved below it",
            StopReason::Separatrix => "k^2 reached the separatrix k^2 = 1 (N < 0): the averaged model for motions about the A1 axis does not apply beyond it",
            StopReason::K2LeftRange => "k^2 left [0, 1] by more than the tolerance (an integration failure)",
            StopReason::StepCollapse => "the integrator's step size collapsed (or the state became non-finite)",
        }
    }
}

/// Where and why [`evolve`] stopped (see [`StopReason`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModelStop {
    /// Why.
    pub reason: StopReason,
    /// The last time (located by bisection to a relative width of `1e-9`) at which the state
    /// was still valid.
    pub last_valid_tau: f64,
    /// The state at `last_valid_tau`.
    pub last_valid: Sample,
    /// A time, at most `1e-9` (relative) after `last_valid_tau`, at which it no longer was.
    pub first_invalid_tau: f64,
    /// The integrator's message when the reason is [`StopReason::StepCollapse`].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub detail: Option<String>,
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
    /// The states at the requested times up to the stop (all of them when `stop` is `None`).
    pub samples: Vec<Sample>,
    /// Where the model stopped applying, when that happened before the last requested time;
    /// the requested times after `stop.last_valid_tau` have no sample.
    pub stop: Option<ModelStop>,
    /// Integrator work (of the run that produced `samples`).
    #[serde(skip)]
    pub stats: Stats,
}

/// Integrates the averaged system (9) from `init` and returns the states at the slow times
/// `taus` (finite, non-decreasing, `>= 0`).
///
/// Float with local error control (`opts.rtol`, `opts.atol`). The reported `k^2` is clamped to
/// `[0, 1]` (both ends are equilibria; an overshoot within `atol` is integration error).
///
/// **Where the model stops applying.** The integration stops, and [`Evolution::stop`] says why
/// and gives the last valid time, when `G` or `T` decays to `atol` (or below 0), when `k^2`
/// reaches the separatrix `k^2 = 1` (only when `N < 0`) or leaves `[0, 1]` by more than `atol`,
/// or when the integrator fails after `tau = 0` (step-size collapse, non-finite state, step
/// budget). The boundary is located by bisection on the end time. Only the requested times up
/// to it get a sample; the integration never returns a state past that point.
///
/// Errors: invalid satellite, initial values, `nu` mode, tolerances or output times
/// ([`RotationError`]).
///
/// ```
/// use resultant_toolkit::rotation::{evolve, EvolveOptions, Initial, Satellite, StopReason};
/// let ev = evolve(&Satellite::paper_case_1(), &Initial::paper(), &[0.0, 1.0],
///                 &EvolveOptions::default()).unwrap();
/// assert!(ev.samples[1].g < ev.samples[0].g);
/// assert!(ev.stop.is_none());
/// // G decays exponentially: far out it falls below atol and the run stops there
/// let far = evolve(&Satellite::paper_case_1(), &Initial::paper(), &[0.0, 1e6],
///                  &EvolveOptions::default()).unwrap();
/// let stop = far.stop.unwrap();
/// assert!(matches!(stop.reason, StopReason::GReachedZero | StopReason::TReachedZero));
/// assert_eq!(far.samples.len(), 1);
/// assert!(stop.last_valid.g > 0.0 && stop.last_valid.t > 0.0);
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
    // Past the point where G or T reaches atol the state is frozen (zero derivative), so that
    // integrating beyond the model's end is cheap; such states are cut off below.
    let sys = Guarded {
        inner: sys,
        atol: opts.atol,
    };
    let run = |times: &[f64]| -> Result<Solution, OdeError> {
        match opts.method {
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
                adams::integrate(&sys, 0.0, &y0, times, &o)
            }
            Method::Dop853 => {
                let mut o = dop853::Dop853Options::new(tol);
                if let NuMode::Fast { eps, .. } = opts.nu_mode {
                    o.h_max = eps;
                }
                dop853::integrate(&sys, 0.0, &y0, times, &o)
            }
        }
    };
    let n_negative = sat.k2_coefficients().0 < 0.0;
    // why the state y is not valid, if it is not
    let invalid = |y: &[f64]| -> Option<StopReason> {
        if y.iter().any(|v| !v.is_finite()) {
            return Some(StopReason::StepCollapse);
        }
        if y[0] <= opts.atol {
            return Some(StopReason::GReachedZero);
        }
        if y[1] <= opts.atol {
            return Some(StopReason::TReachedZero);
        }
        // k^2 = 0 and k^2 = 1 are equilibria of (8): overshoots within the integration error
        // are rounding, a state at or beyond 1 means the separatrix was reached (only if N < 0).
        if y[2] >= 1.0 && init.k2 < 1.0 && n_negative {
            return Some(StopReason::Separatrix);
        }
        if y[2] < -opts.atol || y[2] > 1.0 + opts.atol {
            return Some(StopReason::K2LeftRange);
        }
        None
    };
    let stop_from_error = |e: OdeError| -> Result<(f64, StopReason, String), RotationError> {
        match e {
            OdeError::StepSizeUnderflow { t, .. }
            | OdeError::NonFinite { t }
            | OdeError::TooManySteps { t, .. }
                if t > 0.0 =>
            {
                Ok((t, StopReason::StepCollapse, e.to_string()))
            }
            e => Err(RotationError::Ode(e)),
        }
    };
    // the first invalid output (index, time, reason, detail), if any
    let (sol, bad) = match run(taus) {
        Ok(sol) => {
            let bad = sol
                .y
                .iter()
                .zip(&sol.t)
                .position(|(y, _)| invalid(y).is_some())
                .map(|i| (i, sol.t[i], invalid(&sol.y[i]).unwrap(), None));
            (Some(sol), bad)
        }
        Err(e) => {
            let (t, reason, detail) = stop_from_error(e)?;
            let i = taus.iter().position(|&s| s >= t).unwrap_or(taus.len());
            (None, Some((i, t, reason, Some(detail))))
        }
    };
    let to_sample = |tau: f64, y: &[f64]| Sample {
        tau,
        g: y[0],
        t: y[1],
        k2: y[2].clamp(0.0, 1.0),
        delta: y[3],
        lambda: y[4],
    };
    let (sol, stop) = match bad {
        None => (sol.expect("a solution when nothing is invalid"), None),
        Some((i, t_bad, reason0, detail0)) => {
            // bisect on the end time between the last valid output (or 0) and the first
            // invalid time
            let mut lo = if i > 0 { taus[i - 1] } else { 0.0 };
            let (mut hi, mut reason, mut detail) = (t_bad, reason0, detail0);
            let mut lo_state: Vec<f64> = y0.to_vec();
            if lo > 0.0 {
                match run(&[lo]) {
                    Ok(s) if invalid(&s.y[0]).is_none() => lo_state = s.y[0].clone(),
                    _ => lo = 0.0,
                }
            }
            for _ in 0..200 {
                if hi - lo <= 1e-9 * hi.max(1e-300) {
                    break;
                }
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    break;
                }
                match run(&[mid]) {
                    Ok(s) => match invalid(&s.y[0]) {
                        None => {
                            lo = mid;
                            lo_state = s.y[0].clone();
                        }
                        Some(r) => {
                            hi = mid;
                            reason = r;
                            detail = None;
                        }
                    },
                    Err(e) => {
                        let (_, r, d) = stop_from_error(e)?;
                        hi = mid;
                        reason = r;
                        detail = Some(d);
                    }
                }
            }
            let kept: Vec<f64> = taus.iter().copied().filter(|&s| s <= lo).collect();
            let sol = run(&kept)?;
            let stop = ModelStop {
                reason,
                last_valid_tau: lo,
                last_valid: to_sample(lo, &lo_state),
                first_invalid_tau: hi,
                detail,
            };
            (sol, Some(stop))
        }
    };
    let samples = sol
        .t
        .iter()
        .zip(&sol.y)
        .map(|(&tau, y)| to_sample(tau, y))
        .collect();
    Ok(Evolution {
        chi: sat.chi(),
        n: sat.n(),
        t0,
        samples,
        stop,
        stats: sol.stats,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shared_right_hand_side_equals_the_public_functions() {
        let sat = Satellite::paper_case_1();
        let sys = AveragedSystem {
            sat,
            nu_mode: NuMode::Frozen { nu0: 0.4 },
        };
        for &k2 in &[0.0, 0.01, 0.3, 0.7, 0.99, 1.0] {
            let (g, t) = (0.7, sat.t_from_k2(0.7, k2));
            let y = [g, t, k2, 0.6, 0.2];
            let mut d = [0.0; 5];
            sys.rhs(0.0, &y, &mut d);
            let close = |a: f64, b: f64| (a - b).abs() <= 1e-15 * b.abs().max(1e-300);
            assert!(close(d[0], dg_dtau(&sat, g, k2)));
            assert!(close(d[1], dt_dtau(&sat, t, k2)));
            assert!(close(d[2], dk2_dtau(&sat, k2)) || d[2] == dk2_dtau(&sat, k2));
            let ns = n_star(&sat, g, t, k2);
            let (sp, cp) = (0.4f64 - 0.2).sin_cos();
            assert!(close(d[3], -1.5 / g * sp * cp * 0.6f64.sin() * ns));
        }
    }
}
