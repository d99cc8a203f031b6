//! Variable-step, variable-order Adams-Bashforth-Moulton integration (orders 1..=12).
//!
//! # The method
//!
//! Let `t_n > t_{n-1} > ...` be the accepted mesh with derivatives `f_j = f(t_j, y_j)`, and
//! `h = t_{n+1} - t_n`. With `q` the current order:
//!
//! * **Predictor** (Adams-Bashforth, order `q`): `y^p = y_n + \int_{t_n}^{t_{n+1}} P(s) ds`, `P` the
//!   polynomial interpolating `f_n, ..., f_{n-q+1}`.
//! * **Corrector** (Adams-Moulton, order `q + 1`): `y^c = y_n + \int_{t_n}^{t_{n+1}} Q(s) ds`, `Q`
//!   interpolating `f_{n+1}, f_n, ..., f_{n-q+1}`. With [`Corrector::Pece`] the new derivative is
//!   `f_{n+1} = f(t_{n+1}, y^p)` (one functional iteration, P-E-C-E); with [`Corrector::Newton`]
//!   the implicit equation `y = y_n + h beta_0 f(t_{n+1}, y) + h sum_j beta_j f_j` is solved by a
//!   simplified Newton iteration with the matrix `I - h beta_0 J` (`J` analytic through
//!   [`OdeSystem::jacobian`] or by forward differences), started from `y^p`.
//! * The integrals of the Lagrange basis are computed exactly (8-point Gauss-Legendre
//!   quadrature, exact for degree <= 15) on the actual non-uniform mesh, so these are the true
//!   variable-coefficient Adams formulas, not interpolated fixed-step ones.
//! * **Error estimate** (as in Shampine and Gordon's DE): the difference between the correctors of
//!   orders `q + 1` and `q` (the latter dropping the oldest point) estimates the local error of
//!   the order-`q` formula; the order-`q + 1` value is kept (local extrapolation). Because both
//!   correctors share `f_{n+1}`, the estimate is blind to the error of `f_{n+1}` itself, so the
//!   step must also pass a second test: `h beta_0 (f(t_{n+1}, y^c) - f_{n+1})`, what one more
//!   correction would change, computed from the final evaluation at no extra cost. A step is
//!   accepted when both weighted RMS norms are `<= 1`.
//! * **Order and step selection**: the same estimate is formed for orders `q - 1` and `q + 1`
//!   (when the history allows); the next order is the one that allows the largest next step,
//!   `h_j = h (0.5/err_j)^(1/(j+1))`, and the order rises by at most one per step. Steps change by
//!   factors within `[0.2, 2]`.
//! * **Dense output**: between `t_n` and `t_{n+1}` the solution is `y_n + \int_{t_n}^t Q(s) ds`,
//!   a polynomial of degree `q + 1` of the method's own accuracy; output times are served from it.
//!
//! The start is self-starting at order 1 (Euler / trapezoidal) with a small first step.
//!
//! ```
//! use resultant_toolkit::ode::{adams, FnSystem, Tolerances};
//! // y' = y cos t, y(0) = 1: y = exp(sin t)
//! let sys = FnSystem::new(1, |t: f64, y: &[f64], d: &mut [f64]| d[0] = y[0] * t.cos());
//! let mut opts = adams::AdamsOptions::new(Tolerances::new(1e-11, 1e-13).unwrap());
//! opts.corrector = adams::Corrector::Newton;
//! let ts = [0.5, 1.0, 3.0];
//! let sol = adams::integrate(&sys, 0.0, &[1.0], &ts, &opts).unwrap();
//! for (t, y) in sol.t.iter().zip(&sol.y) {
//!     assert!((y[0] - t.sin().exp()).abs() < 1e-9);
//! }
//! ```

use super::{
    check_inputs, error_norm, fd_jacobian, initial_step, lu_factor, lu_solve, OdeError, OdeSystem,
    Solution, Stats, Tolerances,
};
use std::collections::VecDeque;

/// Highest order supported.
pub const MAX_ORDER: usize = 12;

/// How the implicit Adams-Moulton equation is solved.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Corrector {
    /// One functional iteration (predict, evaluate, correct, evaluate): cheapest, for non-stiff
    /// problems.
    Pece,
    /// Simplified Newton iteration on the implicit equation (up to 6 iterations, Jacobian
    /// recomputed at each step): for mildly stiff problems.
    Newton,
}

/// Options of [`integrate`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AdamsOptions {
    /// Local error tolerances.
    pub tol: Tolerances,
    /// Largest order used, `1..=MAX_ORDER` (values outside are clamped).
    pub max_order: usize,
    /// Corrector type.
    pub corrector: Corrector,
    /// First step; `None` chooses it automatically.
    pub h_init: Option<f64>,
    /// Largest step allowed.
    pub h_max: f64,
    /// Step budget (accepted plus rejected).
    pub max_steps: usize,
}

impl AdamsOptions {
    /// Defaults: order up to 12, PECE, automatic first step, unlimited step, 10^7 steps.
    pub fn new(tol: Tolerances) -> Self {
        AdamsOptions {
            tol,
            max_order: MAX_ORDER,
            corrector: Corrector::Pece,
            h_init: None,
            h_max: f64::INFINITY,
            max_steps: 10_000_000,
        }
    }
}

/// Gauss-Legendre nodes and weights on [0, 1], 8 points.
const GL_X: [f64; 8] = [
    0.019855071751231884,
    0.10166676129318664,
    0.2372337950418355,
    0.4082826787521751,
    0.5917173212478249,
    0.7627662049581645,
    0.8983332387068134,
    0.9801449282487681,
];
const GL_W: [f64; 8] = [
    0.05061426814518813,
    0.11119051722668724,
    0.15685332293894363,
    0.18134189168918100,
    0.18134189168918100,
    0.15685332293894363,
    0.11119051722668724,
    0.05061426814518813,
];

/// `w_i = \int_0^theta l_i(s) ds` for the Lagrange basis on the scaled nodes `sig`.
fn lagrange_integrals(sig: &[f64], theta: f64, w: &mut Vec<f64>) {
    let m = sig.len();
    w.clear();
    w.resize(m, 0.0);
    for (x, wq) in GL_X.iter().zip(GL_W.iter()) {
        let s = theta * x;
        for i in 0..m {
            let mut l = 1.0;
            for j in 0..m {
                if j != i {
                    l *= (s - sig[j]) / (sig[i] - sig[j]);
                }
            }
            w[i] += theta * wq * l;
        }
    }
}

/// One past point of the mesh.
struct Point {
    t: f64,
    f: Vec<f64>,
}

/// Integrates `y' = f(t, y)` from `(t0, y0)` and returns the states at the times `t_out`
/// (finite, non-decreasing, `>= t0`).
///
/// Errors: [`OdeError::DimensionMismatch`], [`OdeError::BadOutputTimes`],
/// [`OdeError::NonFinite`], [`OdeError::StepSizeUnderflow`], [`OdeError::TooManySteps`].
pub fn integrate<S: OdeSystem + ?Sized>(
    sys: &S,
    t0: f64,
    y0: &[f64],
    t_out: &[f64],
    opts: &AdamsOptions,
) -> Result<Solution, OdeError> {
    check_inputs(sys, t0, y0, t_out)?;
    let n = y0.len();
    let tol = &opts.tol;
    let max_order = opts.max_order.clamp(1, MAX_ORDER);
    let mut stats = Stats::default();
    let mut y = y0.to_vec();
    let mut t = t0;
    let mut f0 = vec![0.0; n];
    sys.rhs(t, &y, &mut f0);
    stats.rhs_evals += 1;
    if f0.iter().any(|v| !v.is_finite()) {
        return Err(OdeError::NonFinite { t });
    }
    let t_end = t_out.last().copied().unwrap_or(t0);
    let mut out_t = Vec::with_capacity(t_out.len());
    let mut out_y = Vec::with_capacity(t_out.len());
    let mut next_out = 0usize;
    while next_out < t_out.len() && t_out[next_out] <= t {
        out_t.push(t_out[next_out]);
        out_y.push(y.clone());
        next_out += 1;
    }
    if next_out >= t_out.len() {
        return Ok(Solution {
            t: out_t,
            y: out_y,
            stats,
        });
    }
    let mut h = match opts.h_init {
        Some(h) if h > 0.0 => h,
        // order-1 estimate, further reduced: the start is at order 1
        _ => 0.1 * initial_step(sys, t, &y, &f0, 1, tol, opts.h_max, &mut stats.rhs_evals),
    };
    let mut hist: VecDeque<Point> = VecDeque::with_capacity(MAX_ORDER + 3);
    hist.push_front(Point { t, f: f0 });
    let mut q = 1usize;
    let mut sig: Vec<f64> = Vec::with_capacity(MAX_ORDER + 3);
    let mut w: Vec<f64> = Vec::new();
    let mut yp = vec![0.0; n];
    let mut fnew = vec![0.0; n];
    let mut f_final = vec![0.0; n];
    let mut ycorr: Vec<Vec<f64>> = vec![vec![0.0; n]; 4];
    let mut jac = vec![0.0; n * n];
    let mut mat = vec![0.0; n * n];
    let mut fails = 0usize;

    while next_out < t_out.len() {
        if stats.accepted + stats.rejected >= opts.max_steps {
            return Err(OdeError::TooManySteps {
                t,
                max_steps: opts.max_steps,
            });
        }
        h = h.min(opts.h_max);
        let mut last = false;
        if t + h >= t_end || t + 1.0001 * h >= t_end {
            h = t_end - t;
            last = true;
        }
        if h <= 16.0 * f64::EPSILON * t.abs().max(1e-300) {
            return Err(OdeError::StepSizeUnderflow { t, h });
        }
        let t_new = if last { t_end } else { t + h };
        let q_use = q.min(hist.len());
        // ---- predictor: AB of order q_use on f_n .. f_{n-q_use+1}
        sig.clear();
        sig.extend(hist.iter().take(q_use).map(|p| (p.t - t) / h));
        lagrange_integrals(&sig, 1.0, &mut w);
        for i in 0..n {
            let mut acc = 0.0;
            for (j, p) in hist.iter().take(q_use).enumerate() {
                acc += w[j] * p.f[i];
            }
            yp[i] = y[i] + h * acc;
        }
        // ---- evaluate
        sys.rhs(t_new, &yp, &mut fnew);
        stats.rhs_evals += 1;
        let mut ok = fnew.iter().all(|v| v.is_finite());
        // ---- corrector coefficients of order q_use + 1: nodes t_{n+1}, t_n, ..., t_{n-q_use+1}
        let corr_nodes = |m: usize, sig: &mut Vec<f64>, hist: &VecDeque<Point>| {
            sig.clear();
            sig.push((t_new - t) / h);
            sig.extend(hist.iter().take(m - 1).map(|p| (p.t - t) / h));
        };
        if ok && opts.corrector == Corrector::Newton {
            corr_nodes(q_use + 1, &mut sig, &hist);
            lagrange_integrals(&sig, 1.0, &mut w);
            let beta0 = w[0];
            // constant part: y_n + h sum_{j>=1} beta_j f_j
            let mut base = y.clone();
            for (j, p) in hist.iter().take(q_use).enumerate() {
                for i in 0..n {
                    base[i] += h * w[j + 1] * p.f[i];
                }
            }
            if !sys.jacobian(t_new, &yp, &mut jac) {
                fd_jacobian(sys, t_new, &yp, &fnew, &mut jac, &mut stats.rhs_evals);
            }
            stats.jac_evals += 1;
            for r in 0..n {
                for c in 0..n {
                    mat[r * n + c] = if r == c { 1.0 } else { 0.0 } - h * beta0 * jac[r * n + c];
                }
            }
            stats.lu_decomps += 1;
            match lu_factor(n, &mat) {
                None => ok = false,
                Some(lu) => {
                    let mut yk = yp.clone();
                    let mut converged = false;
                    let mut prev_norm = f64::INFINITY;
                    for _ in 0..6 {
                        let mut res: Vec<f64> = (0..n)
                            .map(|i| base[i] + h * beta0 * fnew[i] - yk[i])
                            .collect();
                        lu_solve(&lu, &mut res);
                        for i in 0..n {
                            yk[i] += res[i];
                        }
                        sys.rhs(t_new, &yk, &mut fnew);
                        stats.rhs_evals += 1;
                        if fnew.iter().any(|v| !v.is_finite()) {
                            break;
                        }
                        let dn = error_norm(&res, &y, &yk, tol);
                        if dn <= 1e-3 {
                            converged = true;
                            break;
                        }
                        if dn > 2.0 * prev_norm {
                            break;
                        }
                        prev_norm = dn;
                    }
                    ok = converged;
                }
            }
        }
        if !ok {
            stats.rejected += 1;
            fails += 1;
            h *= 0.25;
            if fails > 40 {
                return Err(OdeError::NonFinite { t: t_new });
            }
            continue;
        }
        // ---- correctors of orders q_use, q_use + 1 (and q_use - 1, q_use + 2 for order choice)
        // ycorr[k] = corrector with (q_use - 1 + k) nodes, k = 0..=3, where available.
        let mut avail = [false; 4];
        for (k, slot) in ycorr.iter_mut().enumerate() {
            let m = q_use + k; // number of nodes, order m
            if m < 1 || m > hist.len() + 1 || m > MAX_ORDER + 2 {
                continue;
            }
            corr_nodes(m, &mut sig, &hist);
            lagrange_integrals(&sig, 1.0, &mut w);
            for i in 0..n {
                let mut acc = w[0] * fnew[i];
                for (j, p) in hist.iter().take(m - 1).enumerate() {
                    acc += w[j + 1] * p.f[i];
                }
                slot[i] = y[i] + h * acc;
            }
            avail[k] = true;
        }
        // ycorr[1] has q_use + 1 nodes (the accepted value, order q_use + 1), ycorr[0] has q_use
        // nodes (order q_use).
        let diff =
            |a: &[f64], b: &[f64]| -> Vec<f64> { a.iter().zip(b).map(|(x, z)| x - z).collect() };
        let err_q = if avail[0] && avail[1] {
            error_norm(&diff(&ycorr[1], &ycorr[0]), &y, &ycorr[1], tol)
        } else {
            f64::INFINITY
        };
        if !err_q.is_finite() || err_q > 1.0 {
            stats.rejected += 1;
            fails += 1;
            let fac = if err_q.is_finite() {
                (0.5 / err_q)
                    .powf(1.0 / (q_use as f64 + 1.0))
                    .clamp(0.2, 0.9)
            } else {
                0.25
            };
            h *= fac;
            if fails >= 3 {
                q = 1.max(q_use.saturating_sub(1));
            }
            continue;
        }
        // ---- final evaluation (the second E of PECE; after Newton it refreshes f at y^c)
        let y_new = ycorr[1].clone();
        sys.rhs(t_new, &y_new, &mut f_final);
        stats.rhs_evals += 1;
        // The correctors above used f_{n+1} = f(t_{n+1}, y^p) (PECE) or the last Newton iterate;
        // the change h beta_0 (f(y^c) - f_{n+1}) is what one more correction would add. The
        // corrector-difference estimate cannot see it (both correctors share f_{n+1}), so it is
        // tested as well: this is what keeps PECE honest when h ||J|| is not small.
        corr_nodes(q_use + 1, &mut sig, &hist);
        lagrange_integrals(&sig, 1.0, &mut w);
        let hb0 = h * w[0];
        let dchange: Vec<f64> = f_final
            .iter()
            .zip(&fnew)
            .map(|(a, b)| hb0 * (a - b))
            .collect();
        let err_it = if f_final.iter().all(|v| v.is_finite()) {
            error_norm(&dchange, &y, &y_new, tol)
        } else {
            f64::INFINITY
        };
        if err_it > 1.0 {
            stats.rejected += 1;
            fails += 1;
            let fac = if err_it.is_finite() {
                (0.5 / err_it)
                    .powf(1.0 / (q_use as f64 + 1.0))
                    .clamp(0.2, 0.9)
            } else {
                0.25
            };
            h *= fac;
            if fails > 40 {
                return Err(OdeError::NonFinite { t: t_new });
            }
            continue;
        }
        fails = 0;
        fnew.copy_from_slice(&f_final);
        let err_q = err_q.max(err_it);
        // dense output for output times in (t, t_new]: the corrector polynomial with
        // q_use + 1 nodes and the final derivative at t_new
        while next_out < t_out.len() && t_out[next_out] <= t_new {
            let to = t_out[next_out];
            let yo = if to == t_new {
                y_new.clone()
            } else {
                corr_nodes(q_use + 1, &mut sig, &hist);
                lagrange_integrals(&sig, (to - t) / h, &mut w);
                (0..n)
                    .map(|i| {
                        let mut acc = w[0] * fnew[i];
                        for (j, p) in hist.iter().take(q_use).enumerate() {
                            acc += w[j + 1] * p.f[i];
                        }
                        y[i] + h * acc
                    })
                    .collect()
            };
            out_t.push(to);
            out_y.push(yo);
            next_out += 1;
        }
        stats.accepted += 1;
        // ---- order and step selection
        let err_lo = if q_use >= 2 && avail[0] {
            // order q_use - 1: correctors with q_use - 1 and q_use nodes
            corr_nodes(q_use - 1, &mut sig, &hist);
            lagrange_integrals(&sig, 1.0, &mut w);
            let ylo: Vec<f64> = (0..n)
                .map(|i| {
                    let mut acc = w[0] * fnew[i];
                    for (j, p) in hist.iter().take(q_use - 2).enumerate() {
                        acc += w[j + 1] * p.f[i];
                    }
                    y[i] + h * acc
                })
                .collect();
            Some(error_norm(&diff(&ycorr[0], &ylo), &y, &y_new, tol))
        } else {
            None
        };
        let err_hi = if avail[1] && avail[2] && q_use < max_order {
            Some(error_norm(&diff(&ycorr[2], &ycorr[1]), &y, &y_new, tol))
        } else {
            None
        };
        let factor = |e: f64, order: usize| -> f64 {
            if e <= 0.0 {
                2.0
            } else {
                (0.5 / e).powf(1.0 / (order as f64 + 1.0)).clamp(0.2, 2.0)
            }
        };
        let mut best_q = q_use;
        let mut best_fac = factor(err_q, q_use);
        if let Some(e) = err_lo {
            let f = factor(e, q_use - 1);
            if f > best_fac {
                best_fac = f;
                best_q = q_use - 1;
            }
        }
        if let Some(e) = err_hi {
            let f = factor(e, q_use + 1);
            if f > best_fac {
                best_fac = f;
                best_q = q_use + 1;
            }
        } else if q_use < max_order && hist.len() >= q_use && q_use == q {
            // start-up: not enough history for an estimate at q+1; climb while the error is small
            if err_q < 0.1 {
                best_q = q_use + 1;
            }
        }
        q = best_q.clamp(1, max_order);
        // ---- advance
        t = t_new;
        y.copy_from_slice(&y_new);
        hist.push_front(Point { t, f: fnew.clone() });
        while hist.len() > MAX_ORDER + 2 {
            hist.pop_back();
        }
        h *= best_fac;
        if last {
            break;
        }
    }
    Ok(Solution {
        t: out_t,
        y: out_y,
        stats,
    })
}
