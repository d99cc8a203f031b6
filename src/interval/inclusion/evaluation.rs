//! The coefficient box of the inclusion and its evaluation with rigorous error bounds: the
//! plain complex numbers of the iteration, distances rounded down, and [`MidRad`] (midpoints,
//! radii and the terms of the a-priori rounding-error bounds of Horner's rule).

use super::{Buf, U};
use crate::interval::poly::IntervalPoly;
use crate::interval::pred as down;
use crate::interval::succ as up;

/// The factor `c` of the a-priori bound `c (n+1) u` on the relative rounding error of Horner's
/// rule at a **real** point (degree `n`, unit roundoff `u`). Higham, *Accuracy and Stability*,
/// eq. (5.3), gives `gamma_2n = 2n u / (1 - 2n u)`, and `gamma_2n <= 3 (n+1) u` as long as
/// `2n u <= 1/3`, that is for every degree below `10^15`: the value 3 is safe with margin.
const GAMMA_REAL: f64 = 3.0;

/// The factor `c` of the bound `c (n+1) u` at a **complex** point: each complex Horner step
/// multiplies (error `<= sqrt(2) gamma_2`, Higham Lemma 3.5) and adds (error `<= u`), so the
/// error is at most `(1 + 4u)^(n+1) - 1 <= 4 (n+1) u / (1 - 4 (n+1) u)`, which is below
/// `5 (n+1) u` while `4 (n+1) u <= 1/5` (every degree below `4 * 10^14`).
const GAMMA_COMPLEX: f64 = 5.0;

/// The factor `c` of `fl(S) (1 + c (n+1) u)`, the upper bound on a nonnegative Horner sum `S`
/// of degree `n` from its computed value: each of the `2n` roundings is a relative
/// perturbation by at most `u`, so `S <= fl(S) / (1 - u)^(2n) <= fl(S) / (1 - 2n u)`, which
/// is at most `fl(S) (1 + 4n u)` while `2n u <= 1/2`. Also the stopping threshold of the
/// Aberth iteration uses it (there it only needs to be of the right size).
pub(super) const HORNER_SUM: f64 = 4.0;

/// The factor `c` of the absolute term `c (n+1) 2^-1022` that covers gradual underflow in the
/// bounds: an operation whose result is subnormal errs by at most half the smallest subnormal,
/// `2^-1075`, and there are at most four such roundings per Horner step (a complex multiply
/// and add), each charged `2^-1022`, `2^53` times its worst error.
const UNDERFLOW: f64 = 4.0;

#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct C {
    pub(super) re: f64,
    pub(super) im: f64,
}

impl C {
    #[inline(always)]
    pub(super) fn new(re: f64, im: f64) -> C {
        C { re, im }
    }
    #[inline(always)]
    pub(super) fn add(self, o: C) -> C {
        C::new(self.re + o.re, self.im + o.im)
    }
    #[inline(always)]
    pub(super) fn sub(self, o: C) -> C {
        C::new(self.re - o.re, self.im - o.im)
    }
    #[inline(always)]
    pub(super) fn mul(self, o: C) -> C {
        C::new(
            self.re * o.re - self.im * o.im,
            self.re * o.im + self.im * o.re,
        )
    }
    /// `|z|` (plain float; only the iteration uses it).
    #[inline(always)]
    pub(super) fn abs(self) -> f64 {
        (self.re * self.re + self.im * self.im).sqrt()
    }
    #[inline(always)]
    pub(super) fn is_finite(self) -> bool {
        self.re.is_finite() && self.im.is_finite()
    }
}

/// `|z|` rounded up.
#[inline(always)]
pub(super) fn abs_up(z: C) -> f64 {
    up(up(up(z.re * z.re) + up(z.im * z.im)).sqrt())
}

/// `|z - w|` rounded down (a lower bound on the exact distance of the two points).
#[inline(always)]
pub(super) fn dist_down(z: C, w: C) -> f64 {
    // fl(a - b) = (a - b)(1 + d), |d| <= u: the exact difference is >= |fl| (1 - u); one
    // next_down after the correctly rounded sqrt covers the sqrt, a second the (1 - u)
    let dr = (z.re - w.re).abs();
    let di = (z.im - w.im).abs();
    let s = down(down(dr * dr) + down(di * di)).max(0.0);
    down(down(s.sqrt())).max(0.0)
}

/// `|z - w|^2` rounded down, from `dr = fl(z.re - w.re)`, `di = fl(z.im - w.im)`: each
/// computed difference is within a factor `1 + u` of the exact one (and exact below the
/// normal range), so the exact square is at least `(dr^2 + di^2)(1 - u)^2`. The downward
/// steps on the two squares and on their sum bound `dr^2 + di^2` from below, and two more
/// (each at least a factor `1 - u`) the `(1 - u)^2`.
#[inline(always)]
pub(super) fn dist2_down(dr: f64, di: f64) -> f64 {
    down(down(down(down(dr * dr) + down(di * di)))).max(0.0)
}

/// Midpoints and radii of the coefficients, with the terms of the error bounds.
pub(super) struct MidRad {
    pub(super) mid: Buf<f64>,
    /// `up(gamma_real |m_k| + r_k)`: the terms of the rigorous bound at real points.
    pub(super) err_real: Buf<f64>,
    /// `up(gamma_complex |m_k| + r_k)`: the same at complex points.
    pub(super) err_complex: Buf<f64>,
}

impl MidRad {
    pub(super) fn of(p: &IntervalPoly) -> MidRad {
        let mid: Buf<f64> = p.coeffs().iter().map(|c| c.mid()).collect();
        let rad: Buf<f64> = p
            .coeffs()
            .iter()
            .zip(&mid)
            .map(|(c, &m)| up(c.hi - m).max(up(m - c.lo)).max(0.0))
            .collect();
        MidRad::with_radii(mid, &rad)
    }

    pub(super) fn with_radii(mid: Buf<f64>, rad: &[f64]) -> MidRad {
        let n1 = mid.len() as f64;
        let (gr, gc) = (GAMMA_REAL * n1 * U, GAMMA_COMPLEX * n1 * U);
        let terms = |g: f64| -> Buf<f64> {
            mid.iter()
                .zip(rad)
                .map(|(m, r)| up(up(g * m.abs()) + r))
                .collect()
        };
        let (err_real, err_complex) = (terms(gr), terms(gc));
        MidRad {
            mid,
            err_real,
            err_complex,
        }
    }

    pub(super) fn degree(&self) -> usize {
        self.mid.len() - 1
    }

    /// `fl(p_mid(z))` by complex Horner's rule (the evaluation whose rounding error
    /// [`MidRad::error_bound`] with `err_complex` bounds).
    #[inline(always)]
    pub(super) fn eval_complex(&self, z: C) -> C {
        let mid = &self.mid[..];
        let n = mid.len() - 1;
        let mut p = C::new(mid[n], 0.0);
        for k in (0..n).rev() {
            p = p.mul(z).add(C::new(mid[k], 0.0));
        }
        p
    }

    /// An upper bound on `|p(z) - fl(p_mid(z))|` for every `p` in the box, given the terms
    /// `up(gamma |m_k| + r_k)` of the rounding-error bound and `t >= |z|`.
    ///
    /// The nonnegative sum `S = sum term_k t^k` is evaluated by Horner's rule in round to
    /// nearest; with nonnegative data every rounding is a relative perturbation, so
    /// `S <= fl(S) / (1 - u)^(2n) <= fl(S) (1 + 4 (n+1) u)`, and the final product is rounded up.
    #[inline(always)]
    pub(super) fn error_bound(terms: &[f64], t: f64) -> f64 {
        let n = terms.len() - 1;
        let mut s = terms[n];
        for k in (0..n).rev() {
            s = s * t + terms[k];
        }
        MidRad::inflated(s, n)
    }

    /// The rigorous bound from `fl(S)`, the Horner sum of [`MidRad::error_bound`] for degree
    /// `n`: `fl(S) (1 + 4 (n+1) u)` plus the underflow term, rounded up.
    #[inline(always)]
    pub(super) fn inflated(s: f64, n: usize) -> f64 {
        let n1 = n as f64 + 1.0;
        up(up(s * (1.0 + HORNER_SUM * n1 * U)) + UNDERFLOW * n1 * f64::MIN_POSITIVE)
    }

    /// `fl(p_mid(x))` by Horner's rule at a real point (error bounded by
    /// [`MidRad::error_bound`] with `err_real`).
    #[inline(always)]
    pub(super) fn eval_real(&self, x: f64) -> f64 {
        let mid = &self.mid[..];
        let n = mid.len() - 1;
        let mut v = mid[n];
        for k in (0..n).rev() {
            v = v * x + mid[k];
        }
        v
    }

    /// An upper bound on `|p(z)|` for every `p` in the box, at the point `z`.
    #[inline(always)]
    pub(super) fn abs_value_bound(&self, z: C) -> f64 {
        if z.im == 0.0 {
            let v = self.eval_real(z.re);
            let e = MidRad::error_bound(&self.err_real, z.re.abs());
            up(v.abs() + e)
        } else {
            let v = self.eval_complex(z);
            let e = MidRad::error_bound(&self.err_complex, abs_up(z));
            up(abs_up(v) + e)
        }
    }

    /// At each of `M` real points, side by side: `fl(p_mid(x))`, `p_mid'(x)` when `SLOPE`
    /// (plain floats, else zeros), and [`MidRad::error_bound`] of the real evaluation (the
    /// same operations in the same order as there, so the same bound).
    #[inline(always)]
    pub(super) fn real_horner_at<const M: usize, const SLOPE: bool>(
        &self,
        x: &[f64; M],
    ) -> ([f64; M], [f64; M], [f64; M]) {
        let mid = &self.mid[..];
        let n = mid.len() - 1;
        let mut t = [0.0; M];
        for i in 0..M {
            t[i] = x[i].abs();
        }
        let (mut p, mut dp, mut s) = ([mid[n]; M], [0.0; M], [self.err_real[n]; M]);
        for k in (0..n).rev() {
            for i in 0..M {
                if SLOPE {
                    dp[i] = dp[i] * x[i] + p[i];
                }
                p[i] = p[i] * x[i] + mid[k];
                s[i] = s[i] * t[i] + self.err_real[k];
            }
        }
        let mut noise = [0.0; M];
        for i in 0..M {
            noise[i] = MidRad::inflated(s[i], n);
        }
        (p, dp, noise)
    }

    /// The sign of every `p` in the box at each of `M` real points, as `+-1` where it is the
    /// same for all, else 0: `fl(p_mid(x))` against [`MidRad::error_bound`] with `err_real`,
    /// the points side by side.
    #[inline(always)]
    pub(super) fn signs_at<const M: usize>(&self, x: &[f64; M]) -> [i8; M] {
        let (v, _, e) = self.real_horner_at::<M, false>(x);
        let mut out = [0i8; M];
        for i in 0..M {
            let ok = v[i].is_finite() && e[i].is_finite();
            out[i] = i8::from(ok && v[i] > e[i]) - i8::from(ok && v[i] < -e[i]);
        }
        out
    }
}
