//! The explicit Runge-Kutta method DOP853 of Dormand and Prince: 12 stages, order 8, with the
//! combined 5th/3rd-order error estimator of Hairer (E. Hairer, S. P. Norsett, G. Wanner,
//! "Solving Ordinary Differential Equations I", 2nd ed., Springer 1993, section II.10; the
//! coefficients are those of the published DOP853 code).
//!
//! Step-size control: `h_new = h * clamp(0.9 err^(-1/8), 1/3, 6)` (no growth right after a
//! rejection). Steps are shortened so that every output time is hit exactly (no interpolation
//! error at the outputs).
//!
//! ```
//! use resultant_toolkit::ode::{dop853, FnSystem, Tolerances};
//! // harmonic oscillator y'' = -y over one period
//! let sys = FnSystem::new(2, |_t, y: &[f64], d: &mut [f64]| { d[0] = y[1]; d[1] = -y[0]; });
//! let opts = dop853::Dop853Options::new(Tolerances::new(1e-12, 1e-14).unwrap());
//! let tp = 2.0 * std::f64::consts::PI;
//! let sol = dop853::integrate(&sys, 0.0, &[1.0, 0.0], &[tp], &opts).unwrap();
//! assert!((sol.y[0][0] - 1.0).abs() < 1e-11 && sol.y[0][1].abs() < 1e-11);
//! ```

#![allow(clippy::excessive_precision, clippy::unreadable_literal)]

use super::{
    check_inputs, error_norm, initial_step, OdeError, OdeSystem, Solution, Stats, Tolerances,
};

/// Options of [`integrate`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dop853Options {
    /// Local error tolerances.
    pub tol: Tolerances,
    /// First step; `None` chooses it by Hairer's estimate.
    pub h_init: Option<f64>,
    /// Largest step allowed.
    pub h_max: f64,
    /// Step budget (accepted plus rejected).
    pub max_steps: usize,
}

impl Dop853Options {
    /// Defaults: automatic first step, unlimited step size, 10^7 steps.
    pub fn new(tol: Tolerances) -> Self {
        Dop853Options {
            tol,
            h_init: None,
            h_max: f64::INFINITY,
            max_steps: 10_000_000,
        }
    }
}

const C: [f64; 12] = [
    0.0,
    0.526001519587677318785587544488e-01,
    0.789002279381515978178381316732e-01,
    0.118350341907227396726757197510e+00,
    0.281649658092772603273242802490e+00,
    0.333333333333333333333333333333e+00,
    0.25e+00,
    0.307692307692307692307692307692e+00,
    0.651282051282051282051282051282e+00,
    0.6e+00,
    0.857142857142857142857142857142e+00,
    1.0,
];

/// Stage matrix, row `i` holds `a_{i+1, j+1}` for `j < i`.
const A: [[f64; 11]; 12] = [
    [0.0; 11],
    [
        5.26001519587677318785587544488e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        1.97250569845378994544595329183e-2,
        5.91751709536136983633785987549e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        2.95875854768068491816892993775e-2,
        0.0,
        8.87627564304205475450678981324e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        2.41365134159266685502369798665e-1,
        0.0,
        -8.84549479328286085344864962717e-1,
        9.24834003261792003115737966543e-1,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        3.7037037037037037037037037037e-2,
        0.0,
        0.0,
        1.70828608729473871279604482173e-1,
        1.25467687566822425016691814123e-1,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        3.7109375e-2,
        0.0,
        0.0,
        1.70252211019544039314978060272e-1,
        6.02165389804559606850219397283e-2,
        -1.7578125e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        3.70920001185047927108779319836e-2,
        0.0,
        0.0,
        1.70383925712239993810214054705e-1,
        1.07262030446373284651809199168e-1,
        -1.53194377486244017527936158236e-2,
        8.27378916381402288758473766002e-3,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        6.24110958716075717114429577812e-1,
        0.0,
        0.0,
        -3.36089262944694129406857109825e0,
        -8.68219346841726006818189891453e-1,
        2.75920996994467083049415600797e1,
        2.01540675504778934086186788979e1,
        -4.34898841810699588477366255144e1,
        0.0,
        0.0,
        0.0,
    ],
    [
        4.77662536438264365890433908527e-1,
        0.0,
        0.0,
        -2.48811461997166764192642586468e0,
        -5.90290826836842996371446475743e-1,
        2.12300514481811942347288949897e1,
        1.52792336328824235832596922938e1,
        -3.32882109689848629194453265587e1,
        -2.03312017085086261358222928593e-2,
        0.0,
        0.0,
    ],
    [
        -9.3714243008598732571704021658e-1,
        0.0,
        0.0,
        5.18637242884406370830023853209e0,
        1.09143734899672957818500254654e0,
        -8.14978701074692612513997267357e0,
        -1.85200656599969598641566180701e1,
        2.27394870993505042818970056734e1,
        2.49360555267965238987089396762e0,
        -3.0467644718982195003823669022e0,
        0.0,
    ],
    [
        2.27331014751653820792359768449e0,
        0.0,
        0.0,
        -1.05344954667372501984066689879e1,
        -2.00087205822486249909675718444e0,
        -1.79589318631187989172765950534e1,
        2.79488845294199600508499808837e1,
        -2.85899827713502369474065508674e0,
        -8.87285693353062954433549289258e0,
        1.23605671757943030647266201528e1,
        6.43392746015763530355970484046e-1,
    ],
];

/// Weights of the 8th-order solution.
const B: [f64; 12] = [
    5.42937341165687622380535766363e-2,
    0.0,
    0.0,
    0.0,
    0.0,
    4.45031289275240888144113950566e0,
    1.89151789931450038304281599044e0,
    -5.8012039600105847814672114227e0,
    3.1116436695781989440891606237e-1,
    -1.52160949662516078556178806805e-1,
    2.01365400804030348374776537501e-1,
    4.47106157277725905176885569043e-2,
];

/// The 3rd-order embedded weights enter as `B - BHH` on stages 1, 9, 12.
const BHH: [f64; 3] = [
    0.244094488188976377952755905512e+00,
    0.733846688281611857341361741547e+00,
    0.220588235294117647058823529412e-01,
];

/// Weights of the 5th-order error estimate.
const ER: [f64; 12] = [
    0.1312004499419488073250102996e-01,
    0.0,
    0.0,
    0.0,
    0.0,
    -0.1225156446376204440720569753e+01,
    -0.4957589496572501915214079952e+00,
    0.1664377182454986536961530415e+01,
    -0.3503288487499736816886487290e+00,
    0.3341791187130174790297318841e+00,
    0.8192320648511571246570742613e-01,
    -0.2235530786388629525884427845e-01,
];

/// Integrates `y' = f(t, y)` from `(t0, y0)` and returns the states at the times `t_out`
/// (finite, non-decreasing, `>= t0`; `t_out[i] == t0` returns `y0`).
///
/// Errors: [`OdeError::DimensionMismatch`], [`OdeError::BadOutputTimes`],
/// [`OdeError::NonFinite`], [`OdeError::StepSizeUnderflow`], [`OdeError::TooManySteps`].
pub fn integrate<S: OdeSystem + ?Sized>(
    sys: &S,
    t0: f64,
    y0: &[f64],
    t_out: &[f64],
    opts: &Dop853Options,
) -> Result<Solution, OdeError> {
    check_inputs(sys, t0, y0, t_out)?;
    let n = y0.len();
    let tol = &opts.tol;
    let mut stats = Stats::default();
    let mut y = y0.to_vec();
    let mut t = t0;
    let mut k: Vec<Vec<f64>> = vec![vec![0.0; n]; 12];
    sys.rhs(t, &y, &mut k[0]);
    stats.rhs_evals += 1;
    if k[0].iter().any(|v| !v.is_finite()) {
        return Err(OdeError::NonFinite { t });
    }
    let t_end = t_out.last().copied().unwrap_or(t0);
    let mut h = match opts.h_init {
        Some(h) if h > 0.0 => h,
        _ => initial_step(sys, t, &y, &k[0], 8, tol, opts.h_max, &mut stats.rhs_evals),
    };
    let mut out_t = Vec::with_capacity(t_out.len());
    let mut out_y = Vec::with_capacity(t_out.len());
    let mut next_out = 0usize;
    let mut reject_last = false;
    let mut ytmp = vec![0.0; n];
    let mut ynew = vec![0.0; n];
    let mut err3 = vec![0.0; n];
    let mut err5 = vec![0.0; n];
    loop {
        while next_out < t_out.len() && t_out[next_out] <= t {
            out_t.push(t_out[next_out]);
            out_y.push(y.clone());
            next_out += 1;
        }
        if next_out >= t_out.len() || t >= t_end {
            break;
        }
        if stats.accepted + stats.rejected >= opts.max_steps {
            return Err(OdeError::TooManySteps {
                t,
                max_steps: opts.max_steps,
            });
        }
        let target = t_out[next_out];
        let mut hit = false;
        h = h.min(opts.h_max);
        if t + h >= target || t + 1.01 * h >= target {
            h = target - t;
            hit = true;
        }
        if h <= 16.0 * f64::EPSILON * t.abs().max(1e-300) {
            return Err(OdeError::StepSizeUnderflow { t, h });
        }
        // stages 2..12
        for s in 1..12 {
            for i in 0..n {
                let mut acc = 0.0;
                for j in 0..s {
                    acc += A[s][j] * k[j][i];
                }
                ytmp[i] = y[i] + h * acc;
            }
            let (head, tail) = k.split_at_mut(s);
            let _ = head;
            sys.rhs(t + C[s] * h, &ytmp, &mut tail[0]);
        }
        stats.rhs_evals += 11;
        for i in 0..n {
            let mut acc = 0.0;
            let mut e5 = 0.0;
            for s in 0..12 {
                acc += B[s] * k[s][i];
                e5 += ER[s] * k[s][i];
            }
            ynew[i] = y[i] + h * acc;
            err3[i] = acc - BHH[0] * k[0][i] - BHH[1] * k[8][i] - BHH[2] * k[11][i];
            err5[i] = e5;
        }
        let finite = ynew.iter().all(|v| v.is_finite());
        let err = if finite {
            let e5 = error_norm(&err5, &y, &ynew, tol).powi(2);
            let e3 = error_norm(&err3, &y, &ynew, tol).powi(2);
            let deno = if e5 + 0.01 * e3 > 0.0 {
                e5 + 0.01 * e3
            } else {
                1.0
            };
            h.abs() * e5 / deno.sqrt()
        } else {
            f64::INFINITY
        };
        if err <= 1.0 {
            stats.accepted += 1;
            t = if hit { target } else { t + h };
            y.copy_from_slice(&ynew);
            sys.rhs(t, &y, &mut k[0]);
            stats.rhs_evals += 1;
            if k[0].iter().any(|v| !v.is_finite()) {
                return Err(OdeError::NonFinite { t });
            }
            let mut fac = if err == 0.0 {
                6.0
            } else {
                (0.9 * err.powf(-0.125)).clamp(1.0 / 3.0, 6.0)
            };
            if reject_last {
                fac = fac.min(1.0);
            }
            reject_last = false;
            h *= fac;
        } else {
            stats.rejected += 1;
            reject_last = true;
            let fac = if err.is_finite() {
                (0.9 * err.powf(-0.125)).max(1.0 / 3.0)
            } else {
                0.25
            };
            h *= fac.min(0.9);
        }
    }
    Ok(Solution {
        t: out_t,
        y: out_y,
        stats,
    })
}
