//! Error-controlled integrators for systems of ordinary differential equations `y' = f(t, y)`.
//!
//! Two independent methods, meant to cross-check each other:
//!
//! * [`adams`]: variable-step, variable-order Adams-Bashforth-Moulton (orders 1 to 12), with
//!   either a PECE corrector (one functional iteration) or a Newton corrector (for mildly stiff
//!   problems, with an analytic or finite-difference Jacobian). Step coefficients are computed for
//!   the actual, non-uniform step history by integrating the Lagrange basis exactly, so step
//!   changes cost no accuracy. Output at any time comes from the method's own interpolating
//!   polynomial (dense output), so the output times do not constrain the step size.
//! * [`dop853`]: the explicit Runge-Kutta pair of Dormand and Prince, order 8 with the
//!   5th/3rd-order error estimator of Hairer, Norsett and Wanner (DOP853, "Solving ODEs I",
//!   section II.10); steps are shortened to land exactly on each output time.
//!
//! Both take a system through the [`OdeSystem`] trait (closures through [`FnSystem`]), a slice of
//! increasing output times and [`Tolerances`], and return a [`Solution`] with the states at those
//! times and [`Stats`]. Errors are typed ([`OdeError`]); a right-hand side that returns a
//! non-finite value stops the integration with [`OdeError::NonFinite`] instead of propagating NaN.
//!
//! **Guarantee**: float with local error control. Each accepted step satisfies the weighted RMS
//! local error test `||err_i / (atol + rtol max(|y_i|, |y_new,i|))|| <= 1`; the global error is
//! typically of the order of `rtol` times the growth factor of the problem, not bounded
//! rigorously. Compare the two methods (as `tests/rotation_ode.rs` does) when it matters.
//!
//! ```
//! use resultant_toolkit::ode::{adams, dop853, FnSystem, Tolerances};
//! // y' = -y, y(0) = 1: y(1) = e^-1
//! let sys = FnSystem::new(1, |_t, y: &[f64], dy: &mut [f64]| dy[0] = -y[0]);
//! let tol = Tolerances::new(1e-12, 1e-14).unwrap();
//! let a = adams::integrate(&sys, 0.0, &[1.0], &[1.0], &adams::AdamsOptions::new(tol)).unwrap();
//! let r = dop853::integrate(&sys, 0.0, &[1.0], &[1.0], &dop853::Dop853Options::new(tol)).unwrap();
//! assert!((a.y[0][0] - (-1.0f64).exp()).abs() < 1e-10);
//! assert!((r.y[0][0] - (-1.0f64).exp()).abs() < 1e-12);
//! ```

pub mod adams;
pub mod dop853;
mod linalg;

pub use linalg::{lu_factor, lu_solve, LuFactors};

use thiserror::Error;

/// A system of first-order ODEs `y' = f(t, y)` of fixed dimension.
pub trait OdeSystem {
    /// The dimension `n` of the state vector.
    fn dim(&self) -> usize;

    /// Writes `f(t, y)` into `dydt` (both slices have length [`OdeSystem::dim`]).
    fn rhs(&self, t: f64, y: &[f64], dydt: &mut [f64]);

    /// Writes the Jacobian `df_i/dy_j` in row-major order into `jac` (length `n*n`) and returns
    /// `true`; the default returns `false`, and the integrators then use forward differences.
    fn jacobian(&self, _t: f64, _y: &[f64], _jac: &mut [f64]) -> bool {
        false
    }
}

/// An [`OdeSystem`] made from a closure `f(t, y, dydt)`.
pub struct FnSystem<F> {
    n: usize,
    f: F,
}

impl<F: Fn(f64, &[f64], &mut [f64])> FnSystem<F> {
    /// Wraps `f` as a system of dimension `n`.
    pub fn new(n: usize, f: F) -> Self {
        FnSystem { n, f }
    }
}

impl<F: Fn(f64, &[f64], &mut [f64])> OdeSystem for FnSystem<F> {
    fn dim(&self) -> usize {
        self.n
    }
    fn rhs(&self, t: f64, y: &[f64], dydt: &mut [f64]) {
        (self.f)(t, y, dydt)
    }
}

/// Relative and absolute local error tolerances (`rtol`, `atol`), both finite and `>= 0`, not
/// both zero, and `rtol >= 1e-15` or `atol > 0` (below that the test cannot be met in `f64`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerances {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance.
    pub atol: f64,
}

impl Tolerances {
    /// Checked constructor.
    ///
    /// ```
    /// use resultant_toolkit::ode::Tolerances;
    /// assert!(Tolerances::new(1e-10, 1e-12).is_ok());
    /// assert!(Tolerances::new(-1.0, 0.0).is_err());
    /// ```
    pub fn new(rtol: f64, atol: f64) -> Result<Self, OdeError> {
        let ok = rtol.is_finite() && atol.is_finite() && rtol >= 0.0 && atol >= 0.0;
        if !ok || (rtol < 1e-15 && atol <= 0.0) {
            return Err(OdeError::InvalidTolerance { rtol, atol });
        }
        Ok(Tolerances { rtol, atol })
    }
}

/// Counters of one integration.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Stats {
    /// Accepted steps.
    pub accepted: usize,
    /// Rejected steps (error test or Newton failure).
    pub rejected: usize,
    /// Right-hand side evaluations (including those for finite-difference Jacobians).
    pub rhs_evals: usize,
    /// Jacobian evaluations (analytic or finite-difference).
    pub jac_evals: usize,
    /// LU factorisations.
    pub lu_decomps: usize,
}

/// The states at the requested output times.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// The output times, as requested.
    pub t: Vec<f64>,
    /// `y[i]` is the state at `t[i]`.
    pub y: Vec<Vec<f64>>,
    /// Work counters.
    pub stats: Stats,
}

/// Why an integration failed.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum OdeError {
    /// Tolerances not finite, negative, or both (effectively) zero.
    #[error("invalid tolerances rtol = {rtol}, atol = {atol}: both must be finite and >= 0, with rtol >= 1e-15 or atol > 0")]
    InvalidTolerance {
        /// The relative tolerance given.
        rtol: f64,
        /// The absolute tolerance given.
        atol: f64,
    },
    /// The initial state does not have the system's dimension.
    #[error("initial state has length {got}, the system has dimension {expected}")]
    DimensionMismatch {
        /// The system dimension.
        expected: usize,
        /// The length of the given state.
        got: usize,
    },
    /// Output times not finite, not increasing, or before the initial time.
    #[error(
        "output times must be finite, non-decreasing and >= t0 = {t0}; entry {index} is {value}"
    )]
    BadOutputTimes {
        /// The initial time.
        t0: f64,
        /// The offending index.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// The initial state or a right-hand side value is NaN or infinite.
    #[error("non-finite state or derivative at t = {t}")]
    NonFinite {
        /// Where it happened.
        t: f64,
    },
    /// The step size became negligible against `t` (a singularity or extreme stiffness).
    #[error("step size {h:e} too small at t = {t}")]
    StepSizeUnderflow {
        /// Where it happened.
        t: f64,
        /// The step size.
        h: f64,
    },
    /// The step budget was exhausted.
    #[error("more than {max_steps} steps needed (reached t = {t})")]
    TooManySteps {
        /// Where the integration stopped.
        t: f64,
        /// The budget.
        max_steps: usize,
    },
}

/// Checks the common inputs of both integrators.
pub(crate) fn check_inputs<S: OdeSystem + ?Sized>(
    sys: &S,
    t0: f64,
    y0: &[f64],
    t_out: &[f64],
) -> Result<(), OdeError> {
    if y0.len() != sys.dim() {
        return Err(OdeError::DimensionMismatch {
            expected: sys.dim(),
            got: y0.len(),
        });
    }
    if !t0.is_finite() || y0.iter().any(|v| !v.is_finite()) {
        return Err(OdeError::NonFinite { t: t0 });
    }
    let mut prev = t0;
    for (index, &value) in t_out.iter().enumerate() {
        if !value.is_finite() || value < prev {
            return Err(OdeError::BadOutputTimes { t0, index, value });
        }
        prev = value;
    }
    Ok(())
}

/// Weighted RMS norm of `e` with weights `atol + rtol max(|a_i|, |b_i|)`.
pub(crate) fn error_norm(e: &[f64], a: &[f64], b: &[f64], tol: &Tolerances) -> f64 {
    let n = e.len().max(1) as f64;
    let s: f64 = e
        .iter()
        .zip(a.iter().zip(b))
        .map(|(ei, (ai, bi))| {
            let w = tol.atol + tol.rtol * ai.abs().max(bi.abs());
            (ei / w) * (ei / w)
        })
        .sum();
    (s / n).sqrt()
}

/// Hairer's starting step estimate for a method of order `order` (HNW I, II.4).
pub(crate) fn initial_step<S: OdeSystem + ?Sized>(
    sys: &S,
    t0: f64,
    y0: &[f64],
    f0: &[f64],
    order: u32,
    tol: &Tolerances,
    h_max: f64,
    evals: &mut usize,
) -> f64 {
    let d0 = error_norm(y0, y0, y0, tol);
    let d1 = error_norm(f0, y0, y0, tol);
    let mut h0 = if d0 < 1e-5 || d1 < 1e-5 {
        1e-6
    } else {
        0.01 * d0 / d1
    };
    h0 = h0.min(h_max);
    let y1: Vec<f64> = y0.iter().zip(f0).map(|(y, f)| y + h0 * f).collect();
    let mut f1 = vec![0.0; y0.len()];
    sys.rhs(t0 + h0, &y1, &mut f1);
    *evals += 1;
    let df: Vec<f64> = f1.iter().zip(f0).map(|(a, b)| a - b).collect();
    let d2 = error_norm(&df, y0, y0, tol) / h0;
    let h1 = if !d2.is_finite() {
        h0
    } else if d1.max(d2) <= 1e-15 {
        (h0 * 1e-3).max(1e-6)
    } else {
        (0.01 / d1.max(d2)).powf(1.0 / f64::from(order + 1))
    };
    (100.0 * h0).min(h1).min(h_max)
}

/// Forward-difference Jacobian of `sys` at `(t, y)` (row-major), using `f = f(t, y)`.
pub(crate) fn fd_jacobian<S: OdeSystem + ?Sized>(
    sys: &S,
    t: f64,
    y: &[f64],
    f: &[f64],
    jac: &mut [f64],
    evals: &mut usize,
) {
    let n = y.len();
    let mut yp = y.to_vec();
    let mut fp = vec![0.0; n];
    for j in 0..n {
        let dj = f64::EPSILON.sqrt() * y[j].abs().max(1e-5);
        yp[j] = y[j] + dj;
        let dj = yp[j] - y[j];
        sys.rhs(t, &yp, &mut fp);
        *evals += 1;
        for i in 0..n {
            jac[i * n + j] = (fp[i] - f[i]) / dj;
        }
        yp[j] = y[j];
    }
}
