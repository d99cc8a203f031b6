//! The Lyapunov test of `PROBLEM.md` section 4, on enclosures: `C` positive definite (a strict
//! minimum of `U`, stable by Lyapunov's theorem) or `det C < 0` (unstable by
//! Kelvin-Tait-Chetaev). Everything else is left undecided here: the full classifier
//! (gyroscopic stabilisation, the roots of `P(mu)`) belongs to `gyrostat::stability`.
//!
//! `C = ([beta] J - [J beta] - [k]) [beta] - 3 ([gamma] J - [J gamma]) [gamma]`, with `[v]` the
//! cross-product matrix. Each entry is enclosed by interval arithmetic on the enclosures of
//! `beta`, `gamma`, so every leading principal minor computed from them encloses the true one.

use crate::exact::{Rational, RationalInterval};
use crate::gyrostat::frame::{IVec3, Vec3};

type M3 = [[RationalInterval; 3]; 3];

fn zero() -> RationalInterval {
    RationalInterval::point(Rational::from(0u32))
}

fn cross_matrix(v: &IVec3) -> M3 {
    [
        [zero(), v[2].neg(), v[1].clone()],
        [v[2].clone(), zero(), v[0].neg()],
        [v[1].neg(), v[0].clone(), zero()],
    ]
}

fn mul(a: &M3, b: &M3) -> M3 {
    [0, 1, 2].map(|i| {
        [0, 1, 2].map(|j| {
            a[i][0]
                .mul(&b[0][j])
                .add(&a[i][1].mul(&b[1][j]))
                .add(&a[i][2].mul(&b[2][j]))
        })
    })
}

fn sub(a: &M3, b: &M3) -> M3 {
    [0, 1, 2].map(|i| [0, 1, 2].map(|j| a[i][j].sub(&b[i][j])))
}

fn times_diag(a: &M3, j: &Vec3) -> M3 {
    [0, 1, 2].map(|i| [0, 1, 2].map(|c| a[i][c].scale(&j[c])))
}

/// The stiffness matrix `C` on enclosures.
pub(crate) fn stiffness(j: &Vec3, k: &Vec3, beta: &IVec3, gamma: &IVec3) -> M3 {
    let jb: IVec3 = [0, 1, 2].map(|i| beta[i].scale(&j[i]));
    let jbk: IVec3 = [0, 1, 2].map(|i| jb[i].add(&RationalInterval::point(k[i].clone())));
    let jg: IVec3 = [0, 1, 2].map(|i| gamma[i].scale(&j[i]));
    let b = cross_matrix(beta);
    let g = cross_matrix(gamma);
    let first = mul(&sub(&times_diag(&b, j), &cross_matrix(&jbk)), &b);
    let second = mul(&sub(&times_diag(&g, j), &cross_matrix(&jg)), &g);
    let three = Rational::from(3u32);
    [0, 1, 2].map(|i| [0, 1, 2].map(|c| first[i][c].sub(&second[i][c].scale(&three))))
}

/// The outcome of the Lyapunov test (serde: `"positive_definite"`, `"negative_determinant"`,
/// `"two_negative"`, `"undecided"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LyapunovTest {
    /// `C` is proved positive definite (Sylvester's criterion on the enclosures).
    PositiveDefinite,
    /// `det C < 0` is proved: an odd number of negative eigenvalues, unstable.
    NegativeDeterminant,
    /// `det C > 0` with `C` proved indefinite (two negative eigenvalues): stable or not
    /// according to the gyroscopic test, which is not done here.
    TwoNegative,
    /// An enclosure touches zero (degenerate, or too wide).
    Undecided,
}

/// Sylvester's criterion on the enclosure of `C`: first in `f64` interval arithmetic with
/// outward rounding (rigorous, fast), then, if that is undecided, on exact rational intervals.
pub(crate) fn test(j: &Vec3, k: &Vec3, beta: &IVec3, gamma: &IVec3) -> LyapunovTest {
    test_enclosed(j, k, beta, gamma, &enclose3(beta), &enclose3(gamma))
}

/// Outward `f64` enclosures of rational intervals (the whole line when an end overflows).
pub(crate) fn enclose3(v: &IVec3) -> [crate::interval::Interval; 3] {
    use crate::interval::Interval as F;
    let enc = |v: &RationalInterval| -> F {
        let lo = F::from_rational(&v.lo).lo;
        let hi = F::from_rational(&v.hi).hi;
        F::new(lo, hi).unwrap_or(F::ENTIRE)
    };
    [0, 1, 2].map(|i| enc(&v[i]))
}

/// [`test`] with `b = enclose3(beta)`, `g = enclose3(gamma)` computed by the caller (once for
/// this test and the stability classifier's filter).
pub(crate) fn test_enclosed(
    j: &Vec3,
    k: &Vec3,
    beta: &IVec3,
    gamma: &IVec3,
    b: &[crate::interval::Interval; 3],
    g: &[crate::interval::Interval; 3],
) -> LyapunovTest {
    let fast = test_f64(j, k, b, g);
    if fast != LyapunovTest::Undecided {
        return fast;
    }
    test_exact(j, k, beta, gamma)
}

fn test_f64(
    j: &Vec3,
    k: &Vec3,
    b: &[crate::interval::Interval; 3],
    g: &[crate::interval::Interval; 3],
) -> LyapunovTest {
    use crate::interval::Interval as F;
    let (b, g) = (*b, *g);
    let jf: [F; 3] = [0, 1, 2].map(|i| F::from_rational(&j[i]));
    let kf: [F; 3] = [0, 1, 2].map(|i| F::from_rational(&k[i]));
    let z = F::point(0.0);
    let cm = |v: &[F; 3]| -> [[F; 3]; 3] { [[z, -v[2], v[1]], [v[2], z, -v[0]], [-v[1], v[0], z]] };
    let mul = |a: &[[F; 3]; 3], c: &[[F; 3]; 3]| -> [[F; 3]; 3] {
        [0, 1, 2].map(|i| {
            [0, 1, 2].map(|jj| a[i][0] * c[0][jj] + a[i][1] * c[1][jj] + a[i][2] * c[2][jj])
        })
    };
    let jbk: [F; 3] = [0, 1, 2].map(|i| jf[i] * b[i] + kf[i]);
    let jg: [F; 3] = [0, 1, 2].map(|i| jf[i] * g[i]);
    let (bm, gm, jbkm, jgm) = (cm(&b), cm(&g), cm(&jbk), cm(&jg));
    let l1: [[F; 3]; 3] = [0, 1, 2].map(|i| [0, 1, 2].map(|c| bm[i][c] * jf[c] - jbkm[i][c]));
    let l2: [[F; 3]; 3] = [0, 1, 2].map(|i| [0, 1, 2].map(|c| gm[i][c] * jf[c] - jgm[i][c]));
    let (f1, f2) = (mul(&l1, &bm), mul(&l2, &gm));
    let three = F::point(3.0);
    let c: [[F; 3]; 3] = [0, 1, 2].map(|i| [0, 1, 2].map(|cc| f1[i][cc] - three * f2[i][cc]));
    let m1 = c[0][0];
    let m2 = c[0][0] * c[1][1] - c[0][1] * c[1][0];
    let det = c[0][0] * (c[1][1] * c[2][2] - c[1][2] * c[2][1])
        - c[0][1] * (c[1][0] * c[2][2] - c[1][2] * c[2][0])
        + c[0][2] * (c[1][0] * c[2][1] - c[1][1] * c[2][0]);
    let sgn = |x: F| -> Option<i32> {
        if x.is_positive() {
            Some(1)
        } else if x.is_negative() {
            Some(-1)
        } else {
            None
        }
    };
    classify(sgn(det), sgn(m1), sgn(m2), sgn(c[1][1]), sgn(c[2][2]))
}

fn classify(
    det: Option<i32>,
    m1: Option<i32>,
    m2: Option<i32>,
    c22: Option<i32>,
    c33: Option<i32>,
) -> LyapunovTest {
    match det {
        Some(-1) => LyapunovTest::NegativeDeterminant,
        Some(1) => {
            if m1 == Some(1) && m2 == Some(1) {
                LyapunovTest::PositiveDefinite
            } else if m1 == Some(-1) || m2 == Some(-1) || c22 == Some(-1) || c33 == Some(-1) {
                LyapunovTest::TwoNegative
            } else {
                LyapunovTest::Undecided
            }
        }
        _ => LyapunovTest::Undecided,
    }
}

fn test_exact(j: &Vec3, k: &Vec3, beta: &IVec3, gamma: &IVec3) -> LyapunovTest {
    let c = stiffness(j, k, beta, gamma);
    let m1 = c[0][0].clone();
    let m2 = c[0][0].mul(&c[1][1]).sub(&c[0][1].mul(&c[1][0]));
    let det = c[0][0]
        .mul(&c[1][1].mul(&c[2][2]).sub(&c[1][2].mul(&c[2][1])))
        .sub(&c[0][1].mul(&c[1][0].mul(&c[2][2]).sub(&c[1][2].mul(&c[2][0]))))
        .add(&c[0][2].mul(&c[1][0].mul(&c[2][1]).sub(&c[1][1].mul(&c[2][0]))));
    let sg = |x: &RationalInterval| x.sign().filter(|s| *s != 0);
    classify(sg(&det), sg(&m1), sg(&m2), sg(&c[1][1]), sg(&c[2][2]))
}
