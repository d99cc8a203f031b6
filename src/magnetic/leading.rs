//! Stability at the paper's own order: the limit `eps -> 0` of the characteristic cubic.
//!
//! The paper's (3.1) and (3.2) are leading-order formulas in `eps = (A - C)/A`; comparing them
//! with the exact criterion at `eps = 0.01` (as [`super::stability`] does) mixes the order of
//! the formulas with the size of `eps`. This module computes the limit itself, certified.
//!
//! # The expansion
//! Along the family of exact regimes `x(eps)` (which tends to the leading-order regime of
//! [`leading_order_regime`] as `eps -> 0`), write the Jacobian blocks of (1.4) as
//! `M(eps) = eps M1 + O(eps^2)` and `N(eps) = N0 + eps N1 + O(eps^2)`. At `eps = 0` the body is a
//! sphere and `<U>` vanishes (it carries the factor `A - C`), so `M` vanishes identically and
//! `N0` has the single entry `d kappa' / d L = 1/A` (the paper's `a11`), whatever the state and
//! the `delta`s; hence the first-order coefficients `M1 = dM/deps`, `N1 = dN/deps` can be taken
//! at the leading-order regime with the state and the `delta`s frozen (their `O(eps)` motion
//! enters at `O(eps^2)`). With `X1 = M1 N0` (rank one: only its third column is non-zero) and
//! `B(X, Y) = tr X tr Y - tr(XY)` the polarisation of `E2`:
//!
//! ```text
//! A1 = eps   * (-tr X1)                                  + O(eps^2)
//! A2 = eps^3 * B(X1, M1 N1)                              + O(eps^4)   (E2(X1) = 0, rank one;
//!                                                                      the eps^2 part of M drops)
//! A3 = eps^5 * (-det M1 * det[N1 e1, N1 e2, N0 e3])      + O(eps^6)
//! Delta = eps^8 * Â1^2 (Â2^2 - 4 Â1 Â3)                   + O(eps^9)
//! ```
//!
//! (`Â_k` the bracketed leading coefficients). With `s = sign(eps) = sign(A - C)` the scaled
//! coefficients `ã_k = s Â_k` are the limits of `A_k / |eps|^{d_k}` (`d_k = 1, 3, 5`, all odd),
//! and `A2^2 - 4 A1 A3 = |eps|^6 (ã2^2 - 4 ã1 ã3) + O(eps^7)`.
//!
//! # Guarantee
//! The first-order coefficients are exact derivatives (a dual number in `eps` over the
//! enclosures of the regime). The vanishing of `M` and of `N0` off `a11` at `eps = 0` is an
//! identity of the model (each such entry carries the factor `A - C` of `<U>` or a difference
//! of moments that are equal at `eps = 0`); the code checks that the enclosures agree with it
//! (they contain 0 and are at most a few ulps wide). Every sign is decided on enclosures. A verdict is therefore the verdict of the exact criterion
//! ([`super::stability::decide_cubic`]) for every sufficiently small `|eps|` of the given sign:
//! each sign it uses is the sign of a non-zero leading term. In this limit the exact criterion
//! and the paper's (3.2) coincide (both reduce to `ã1, ã2, ã3 > 0`, `ã2^2 > 4 ã1 ã3`), which is
//! what makes (3.2) the right leading-order test; a sign the enclosures do not decide, or a
//! vanishing leading term (where the next order would decide), is reported as undecided.

use super::force::{idx, jacobian, ModelParams};
use super::intervals::{scan_intervals, IntervalOptions, PointClass, SignAC, StabilityInterval};
use super::regimes::{leading_order_regime, System};
use super::stability::{condition_3_2_with, decide_cubic_with, Verdict, X_IDX, Y_IDX};
use super::MagneticError;
use crate::interval::scalar::{Dual, Lift};
use crate::interval::Interval;

/// A number with one derivative, in `eps`: the parameter type of the leading-order evaluation.
type InEps = Dual<Interval, 1>;

impl Lift<InEps> for InEps {
    fn lift(t: &InEps) -> InEps {
        t.clone()
    }
}

/// The limit `eps -> 0` (with the sign of `A - C`) of the characteristic cubic of a regime.
#[derive(Clone, Debug, PartialEq)]
pub struct LeadingCharPoly {
    /// The sign of `A - C`.
    pub sign: SignAC,
    /// `[ã1, ã2, ã3]`: enclosures of `lim A_k / |eps|^{d_k}`, `d_k = 1, 3, 5`.
    pub a: [Interval; 3],
    /// `ã2^2 - 4 ã1 ã3`, the limit of `(A2^2 - 4 A1 A3) / |eps|^6`.
    pub q: Interval,
    /// `ã1^2 (ã2^2 - 4 ã1 ã3)`, the limit of `Delta / eps^8` (the discriminant).
    pub discriminant: Interval,
    /// `dM/deps` at `eps = 0` (rows rho', theta', L'; columns Sigma, kappa, phi).
    pub m1: [[Interval; 3]; 3],
    /// `dN/deps` at `eps = 0` (rows Sigma', kappa', phi'; columns rho, theta, L).
    pub n1: [[Interval; 3]; 3],
    /// `a11 = d kappa' / d L` at `eps = 0` (`1/A`).
    pub a11: Interval,
    /// The exact criterion on the limit: the verdict for every sufficiently small `|eps|` of
    /// this sign.
    pub verdict: Verdict,
    /// The paper's (3.2) on the limit (`None`: undecided); in the limit it decides exactly as
    /// [`Self::verdict`] does (tests check it).
    pub condition_3_2: Option<bool>,
}

/// Whether an enclosure is consistent with an entry that vanishes identically at `eps = 0`:
/// it contains 0 and is no wider than the outward rounding of `1 - delta1 * 0` and of products
/// with the exact zero `A - C` leaves (a few ulps of the moments, 1e-12 allowed). The vanishing
/// itself is an identity of the model (module docs); this check guards the code against a
/// transcription that breaks it, it is not the proof.
fn vanishes(x: &Interval) -> bool {
    x.contains_zero() && x.hi - x.lo <= 1e-12
}

/// The leading-order characteristic cubic of `system` at inclination `i_deg`, parameter `p`, for
/// small `eps` of the sign `sign` (see the module docs for the expansion and the guarantee).
///
/// Errors: those of [`leading_order_regime`] (inclination, singular linear system), and
/// [`MagneticError::Structure`] if the structure the expansion relies on is not confirmed on the
/// enclosures (a bug, not an input error).
///
/// ```
/// use resultant_toolkit::magnetic::{leading_characteristic, SignAC, System, Verdict};
/// let lc = leading_characteristic(System::S25, 30.0, 0.0, SignAC::Minus).unwrap();
/// // in the limit the exact criterion and the paper's (3.2) agree
/// assert_eq!(lc.condition_3_2, Some(lc.verdict == Verdict::Stable));
/// ```
pub fn leading_characteristic(
    system: System,
    i_deg: f64,
    p: f64,
    sign: SignAC,
) -> Result<LeadingCharPoly, MagneticError> {
    let lead = leading_order_regime(system, i_deg, p)?;
    let prm = lead.params();
    let c = |x: &Interval| InEps::constant(*x);
    let params: ModelParams<InEps> = ModelParams {
        sin_i: c(&prm.sin_i),
        cos_i: c(&prm.cos_i),
        delta: prm.delta.map(|d| c(&d)),
        eps: InEps::variable(Interval::point(0.0), 0),
        a: c(&prm.a),
        omega0: c(&prm.omega0),
    };
    let x: [InEps; 6] = lead.state.map(|s| c(&s));
    let j = jacobian::<InEps, InEps>(&params, &x);
    let structure = |r: usize, col: usize, v: &Interval| MagneticError::Structure {
        row: r,
        col,
        value: v.mid(),
    };
    // the diagonal blocks vanish for every eps (reversibility at the symmetric state)
    for (rows, cols) in [(X_IDX, X_IDX), (Y_IDX, Y_IDX)] {
        for &r in &rows {
            for &col in &cols {
                let e = &j[r][col];
                if !(e.v.contains_zero() && e.d[0].contains_zero()) {
                    return Err(structure(r, col, &e.v));
                }
            }
        }
    }
    // at eps = 0: M = 0 and N = a11 e_kappa e_L^T exactly
    for &r in &X_IDX {
        for &col in &Y_IDX {
            if !vanishes(&j[r][col].v) {
                return Err(structure(r, col, &j[r][col].v));
            }
        }
    }
    for &r in &Y_IDX {
        for &col in &X_IDX {
            let is_a11 = r == idx::KAPPA && col == idx::L;
            if !is_a11 && !vanishes(&j[r][col].v) {
                return Err(structure(r, col, &j[r][col].v));
            }
        }
    }
    let a11 = j[idx::KAPPA][idx::L].v;
    if !a11.is_positive() {
        return Err(structure(idx::KAPPA, idx::L, &a11));
    }
    let m1: [[Interval; 3]; 3] =
        std::array::from_fn(|r| std::array::from_fn(|col| j[X_IDX[r]][Y_IDX[col]].d[0]));
    let n1: [[Interval; 3]; 3] =
        std::array::from_fn(|r| std::array::from_fn(|col| j[Y_IDX[r]][X_IDX[col]].d[0]));
    let [a1, a2, a3] = leading_coefficients(&m1, &n1, a11);
    let s = Interval::point(sign.sign());
    let a = [s * a1, s * a2, s * a3];
    let q = a[1].sqr() - Interval::point(4.0) * a[0] * a[2];
    let discriminant = a[0].sqr() * q;
    Ok(LeadingCharPoly {
        sign,
        a,
        q,
        discriminant,
        m1,
        n1,
        a11,
        verdict: decide_cubic_with(a[0], a[1], a[2], discriminant),
        condition_3_2: condition_3_2_with(a[0], a[1], a[2], q),
    })
}

/// `[Â1, Â2, Â3]` from `M1`, `N1` and `a11` (module docs): the coefficients of `eps`, `eps^3`,
/// `eps^5` in `A1`, `A2`, `A3`.
pub fn leading_coefficients(
    m1: &[[Interval; 3]; 3],
    n1: &[[Interval; 3]; 3],
    a11: Interval,
) -> [Interval; 3] {
    let zero = Interval::point(0.0);
    // N0 = a11 e_kappa e_L^T in block coordinates: row 1 (kappa'), column 2 (L)
    let mut n0 = [[zero; 3]; 3];
    n0[1][2] = a11;
    let x1 = mat_mul(m1, &n0);
    let y = mat_mul(m1, n1);
    let tr = |m: &[[Interval; 3]; 3]| m[0][0] + m[1][1] + m[2][2];
    let a1 = -tr(&x1);
    let a2 = tr(&x1) * tr(&y) - tr(&mat_mul(&x1, &y));
    let mixed = [
        [n1[0][0], n1[0][1], n0[0][2]],
        [n1[1][0], n1[1][1], n0[1][2]],
        [n1[2][0], n1[2][1], n0[2][2]],
    ];
    let a3 = -(det3(m1) * det3(&mixed));
    [a1, a2, a3]
}

fn mat_mul(m: &[[Interval; 3]; 3], n: &[[Interval; 3]; 3]) -> [[Interval; 3]; 3] {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| (0..3).fold(Interval::point(0.0), |s, k| s + m[i][k] * n[k][j]))
    })
}

fn det3(a: &[[Interval; 3]; 3]) -> Interval {
    a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
        - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
        + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])
}

/// The class of the point `I = i_deg` at leading order (exact criterion on the limit, or (3.2)
/// on the limit when `paper` is true), with the reason when undecided: the leading-order
/// counterpart of [`super::intervals::classify_detail`].
pub fn classify_leading_detail(
    system: System,
    i_deg: f64,
    p: f64,
    sign: SignAC,
    paper: bool,
) -> (PointClass, Option<&'static str>) {
    match leading_characteristic(system, i_deg, p, sign) {
        Ok(lc) if paper => match lc.condition_3_2 {
            Some(true) => (PointClass::Stable, None),
            Some(false) => (PointClass::Unstable, None),
            None => (
                PointClass::Undecided,
                Some("the sign of an inequality of (3.2) in the limit is undecided"),
            ),
        },
        Ok(lc) => match lc.verdict {
            Verdict::Stable => (PointClass::Stable, None),
            Verdict::Unstable(_) => (PointClass::Unstable, None),
            Verdict::Undecided(why) => (PointClass::Undecided, Some(why)),
        },
        Err(MagneticError::NoRegime { reason }) => (PointClass::Undecided, Some(reason)),
        Err(_) => (
            PointClass::Undecided,
            Some("no leading-order regime could be computed"),
        ),
    }
}

/// The stability intervals in `I` at leading order, for small `eps` of the sign `sign`: the scan
/// and the certified pinning of [`super::intervals::stability_intervals`] with the point classes
/// of [`classify_leading_detail`]. `opt.criterion` selects the exact criterion or (3.2) on the
/// limit (they coincide; both are accepted so that the two columns of the comparison can be
/// printed); [`Criterion::Lyapunov`](super::intervals::Criterion::Lyapunov) is refused.
pub fn stability_intervals_leading(
    system: System,
    p: f64,
    sign: SignAC,
    opt: &IntervalOptions,
) -> Result<Vec<StabilityInterval>, MagneticError> {
    use super::intervals::Criterion;
    let paper = match opt.criterion {
        Criterion::Exact => false,
        Criterion::Paper32 => true,
        Criterion::Lyapunov => {
            return Err(MagneticError::Parameter {
                name: "criterion",
                value: f64::NAN,
                reason: "the Lyapunov criterion has no leading-order form here; use exact or paper",
            })
        }
    };
    Ok(scan_intervals(
        &|i| classify_leading_detail(system, i, p, sign, paper),
        opt,
    ))
}
