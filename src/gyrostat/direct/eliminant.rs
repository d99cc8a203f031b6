//! The generic branch: the curves `G1 = 0`, `G2 = 0` in the projective plane of `alpha`, a
//! projection from a generic rational point, the resultant and its certified lift.
//!
//! With `m = alpha x J alpha` and `n = m x alpha`, an `alpha` that is not an eigenvector of `J`
//! belongs to an equilibrium iff (homogeneous forms of degrees 4 and 5)
//!
//! ```text
//! G1 = |m|^2 - (alpha.k)^2 |alpha|^2 = 0,   G2 = 4 m.J.n - (alpha.k)(m.k) |alpha|^2 = 0,
//! ```
//!
//! and then `gamma = -m / (alpha.k)`, `beta = gamma x alpha` (derivation in `docs/direct.md`).
//! Both forms are unchanged by `J -> J + c I` and scale by `c^2`, `c^3` under
//! `(J, k) -> (c J, c k)`, so they are built from the integer data `D (J - J1 I)`, `D k`.

use crate::exact::{Integer, Rational};
use crate::poly::{coprime_mod_test, Ring, UPoly, ZPoly};
use crate::resultant::{resultant_quadratics, SubresultantChain};
use crate::roots::{count_distinct_real_roots, RealAlgebraic};

/// A polynomial in `z` whose coefficients are integer polynomials in `x`.
pub(crate) type BPoly = UPoly<ZPoly>;

/// Why a projection was rejected (another one is tried).
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) enum Rejection {
    Singular,
    CentreOnCurve,
    CommonPointAtInfinity,
    RealIsotropicProjection,
    SpuriousFibre,
    SharedFibre,
    ZeroResultant,
}

impl Rejection {
    pub(crate) fn as_str(&self) -> &'static str {
        match self {
            Rejection::Singular => "singular change of coordinates",
            Rejection::CentreOnCurve => "projection centre on a curve",
            Rejection::CommonPointAtInfinity => "a common point on the line at infinity",
            Rejection::RealIsotropicProjection => {
                "complex isotropic points project to a real value"
            }
            Rejection::SpuriousFibre => "a genuine point shares the fibre of an eigenvector point",
            Rejection::SharedFibre => "two common points (or a tangency) share a fibre",
            Rejection::ZeroResultant => "the resultant vanishes identically",
        }
    }
}

/// One certified real common point of `G1`, `G2` (up to `alpha -> -alpha`), in the projected
/// coordinates `y = (x, 1, z)` with `alpha = T y`.
#[derive(Debug, Clone)]
pub(crate) struct LiftedPoint {
    pub x: RealAlgebraic,
    /// `true` if `x` is a multiple root of the eliminant (a degenerate equilibrium).
    pub multiple: bool,
}

/// The certified outcome of one projection.
#[derive(Debug, Clone)]
pub(crate) struct Projection {
    pub t: [[Integer; 3]; 3],
    pub s11: ZPoly,
    pub s10: ZPoly,
    #[allow(dead_code)]
    pub eliminant: ZPoly,
    pub points: Vec<LiftedPoint>,
}

fn zc(v: i64) -> ZPoly {
    ZPoly::constant(Integer::from(v))
}

fn bconst(c: &Integer) -> BPoly {
    UPoly::constant(ZPoly::constant(c.clone()))
}

fn cross(u: &[BPoly; 3], v: &[BPoly; 3]) -> [BPoly; 3] {
    [
        u[1].mul_ref(&v[2]).sub_ref(&u[2].mul_ref(&v[1])),
        u[2].mul_ref(&v[0]).sub_ref(&u[0].mul_ref(&v[2])),
        u[0].mul_ref(&v[1]).sub_ref(&u[1].mul_ref(&v[0])),
    ]
}

fn dot(u: &[BPoly; 3], v: &[BPoly; 3]) -> BPoly {
    u[0].mul_ref(&v[0])
        .add_ref(&u[1].mul_ref(&v[1]))
        .add_ref(&u[2].mul_ref(&v[2]))
}

fn scale3(j: &[Integer; 3], u: &[BPoly; 3]) -> [BPoly; 3] {
    [0, 1, 2].map(|i| u[i].mul_ref(&bconst(&j[i])))
}

/// `G1`, `G2`, `|alpha|^2` and `alpha.J.alpha` as polynomials in `z` over `Z[x]`, with
/// `alpha = T (x, 1, z)`, for the moment `sqrt(lam) k` (`G1`, `G2` depend on `k` only through
/// `(alpha.k)^2` and `(alpha.k)(m.k)`, so `lam = kappa^2` enters linearly).
pub(crate) fn curves(
    t: &[[Integer; 3]; 3],
    j: &[Integer; 3],
    k: &[Integer; 3],
    lam: &Integer,
) -> (BPoly, BPoly, BPoly, BPoly) {
    let a: [BPoly; 3] = [0, 1, 2].map(|i| {
        UPoly::new(vec![
            ZPoly::new(vec![t[i][1].clone(), t[i][0].clone()]),
            ZPoly::constant(t[i][2].clone()),
        ])
    });
    let ja = scale3(j, &a);
    let m = cross(&a, &ja);
    let n = cross(&m, &a);
    let aa = dot(&a, &a);
    let ak = dot(&a, &[0, 1, 2].map(|i| bconst(&k[i])));
    let mk = dot(&m, &[0, 1, 2].map(|i| bconst(&k[i])));
    let l = bconst(lam);
    let g1 = dot(&m, &m).sub_ref(&ak.mul_ref(&ak).mul_ref(&aa).mul_ref(&l));
    let g2 = dot(&m, &scale3(j, &n))
        .mul_ref(&UPoly::constant(zc(4)))
        .sub_ref(&ak.mul_ref(&mk).mul_ref(&aa).mul_ref(&l));
    let aja = dot(&a, &ja);
    (g1, g2, aa, aja)
}

fn det3(t: &[[Integer; 3]; 3]) -> Integer {
    &t[0][0] * (&t[1][1] * &t[2][2] - &t[1][2] * &t[2][1])
        - &t[0][1] * (&t[1][0] * &t[2][2] - &t[1][2] * &t[2][0])
        + &t[0][2] * (&t[1][0] * &t[2][1] - &t[1][1] * &t[2][0])
}

/// `T^{-1} p` (exact), for an invertible `T`.
pub(crate) fn solve3(t: &[[Integer; 3]; 3], p: &[Rational; 3]) -> [Rational; 3] {
    let d = Rational::from(det3(t));
    let col = |c: usize| -> Rational {
        let mut m: [[Rational; 3]; 3] =
            [0, 1, 2].map(|i| [0, 1, 2].map(|jj| Rational::from(t[i][jj].clone())));
        for i in 0..3 {
            m[i][c] = p[i].clone();
        }
        let r = |i: usize, jj: usize| &m[i][jj];
        (r(0, 0) * (r(1, 1) * r(2, 2) - r(1, 2) * r(2, 1))
            - r(0, 1) * (r(1, 0) * r(2, 2) - r(1, 2) * r(2, 0))
            + r(0, 2) * (r(1, 0) * r(2, 1) - r(1, 1) * r(2, 0)))
            / &d
    };
    [col(0), col(1), col(2)]
}

/// Evaluates the `x`-coefficients of `g` at a rational `x`: a polynomial in `z` over `Q`.
fn at_x(g: &BPoly, x: &Rational) -> UPoly<Rational> {
    g.map(|c| c.eval_rational(x))
}

fn gcd_q(a: &UPoly<Rational>, b: &UPoly<Rational>) -> UPoly<Rational> {
    a.gcd(b)
}

/// Deterministic "generic" integer matrices: the `attempt`-th one (xorshift from a fixed seed,
/// entries in `[-7, 7]`).
pub(crate) fn matrix(attempt: u32) -> [[Integer; 3]; 3] {
    if attempt == 0 {
        return [[3, 1, -2], [-1, 2, 1], [2, -3, 4]].map(|r| r.map(Integer::from));
    }
    let mut s: u64 = 0x9E37_79B9_7F4A_7C15 ^ (attempt as u64).wrapping_mul(0xD1B5_4A32_D192_ED03);
    let mut next = || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        ((s % 15) as i64) - 7
    };
    [0, 1, 2].map(|_| [0, 1, 2].map(|_| Integer::from(next())))
}

/// Runs one projection; `spurious` are the real common points with `m = 0` (eigenvector
/// directions orthogonal to `k`) to remove exactly.
pub(crate) fn project(
    t: [[Integer; 3]; 3],
    j: &[Integer; 3],
    k: &[Integer; 3],
    spurious: &[[Rational; 3]],
) -> Result<Projection, Rejection> {
    if det3(&t) == 0u32 {
        return Err(Rejection::Singular);
    }
    let (g1, g2, aa, aja) = curves(&t, j, k, &Integer::from(1u32));
    if g1.degree() != Some(4) || g2.degree() != Some(5) {
        return Err(Rejection::CentreOnCurve);
    }
    let chain = SubresultantChain::new(&g2, &g1).map_err(|_| Rejection::CentreOnCurve)?;
    let r = chain.resultant();
    if r.is_zero() {
        return Err(Rejection::ZeroResultant);
    }
    if r.degree() != Some(20) {
        return Err(Rejection::CommonPointAtInfinity);
    }
    let s1 = chain.get(1).cloned().unwrap_or_else(UPoly::zero);
    let (s11, s10) = (s1.coeff(1), s1.coeff(0));
    // the isotropic points (|alpha|^2 = 0 = alpha.J.alpha) are complex; a real projection of
    // theirs would be a coincidence of the projection
    let iso = resultant_quadratics(&aa, &aja);
    let iso = if iso.is_zero() {
        iso
    } else {
        iso.primitive_part()
    };
    if iso.is_zero() || count_distinct_real_roots(&iso).unwrap_or(1) != 0 {
        return Err(Rejection::RealIsotropicProjection);
    }
    let mut q = r.primitive_part();
    let iso2 = iso.mul(&iso);
    if let Ok(d) = q.div_exact(&iso2) {
        q = d;
    }
    // remove the eigenvector points exactly, after checking that their fibres hold nothing else
    for p in spurious {
        let y = solve3(&t, p);
        if y[1] == 0u32 {
            return Err(Rejection::CommonPointAtInfinity);
        }
        let xs = &y[0] / &y[1];
        let zs = &y[2] / &y[1];
        let mut g = gcd_q(&at_x(&g1, &xs), &at_x(&g2, &xs));
        let lin = UPoly::new(vec![-zs.clone(), Rational::from(1u32)]);
        while g.degree().unwrap_or(0) >= 1 {
            match g.div_rem(&lin) {
                Ok((qq, rr)) if rr.is_zero() => g = qq,
                _ => return Err(Rejection::SpuriousFibre),
            }
        }
        let (num, den) = crate::poly::split(&xs);
        let f = ZPoly::new(vec![-num, den]);
        while let Ok(d) = q.div_exact(&f) {
            q = d;
        }
    }
    let q = q.primitive_part();
    let roots = if q.degree().unwrap_or(0) == 0 {
        Vec::new()
    } else {
        RealAlgebraic::real_roots(&q).map_err(|_| Rejection::ZeroResultant)?
    };
    let squarefree = roots.is_empty() || q.is_squarefree();
    let dq = q.derivative();
    // `s11 != 0` at every root of `Q` at once when `gcd(Q, s11) = 1` over `Q`, proved modulo
    // `2^61 - 1` (`poly::modular`'s lemma: the prime does not divide `lc(Q)` and the reductions
    // are coprime); else root by root
    let coprime = !roots.is_empty() && coprime_mod_test(&q, &s11);
    let mut points = Vec::with_capacity(roots.len());
    for x in roots {
        if !coprime && !s11_nonzero(&x, &s11) {
            return Err(Rejection::SharedFibre);
        }
        let multiple = !squarefree && x.sign_of(&dq) == 0;
        points.push(LiftedPoint { x, multiple });
    }
    Ok(Projection {
        t,
        s11,
        s10,
        eliminant: q,
        points,
    })
}

/// `s11(x) != 0`, proved on an isolating interval (interval Horner) or by an exact Tarski query.
fn s11_nonzero(x: &RealAlgebraic, s11: &ZPoly) -> bool {
    if s11.is_zero() {
        return false;
    }
    let mut y = x.clone();
    y.refine_relative(64);
    let (lo, hi) = y.interval();
    let iv = super::reconstruct::eval_on(s11, &crate::exact::RationalInterval::new(lo, hi), 96);
    if iv.sign().is_some_and(|s| s != 0) {
        return true;
    }
    y.sign_of(s11) != 0
}

/// `R = Res_z(G2, G1)` and the primitive isotropic polynomial for the projection `t` and the
/// moment `sqrt(lam) k`, without any check (used by the bifurcation search).
pub(crate) fn resultant_at(
    t: &[[Integer; 3]; 3],
    j: &[Integer; 3],
    k: &[Integer; 3],
    lam: &Integer,
) -> Option<(ZPoly, ZPoly)> {
    let (g1, g2, aa, aja) = curves(t, j, k, lam);
    let chain = SubresultantChain::new(&g2, &g1).ok()?;
    let iso = resultant_quadratics(&aa, &aja);
    if iso.is_zero() {
        return None;
    }
    Some((chain.resultant(), iso.primitive_part()))
}
