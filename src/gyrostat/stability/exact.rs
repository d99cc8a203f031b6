//! The exact path: an equilibrium in a real number field `Q(theta*)`, every sign decided
//! exactly, and the `k_beta` ranges with real algebraic ends.

use super::formulas::{
    characteristic_coefficients, cubic_discriminant, quantities, Arith, FieldArith, Quantities, M3,
};
use super::{decide, pick, StabilityError, Verdict, VerdictKind, Which};
use crate::exact::traits::SimplestRationalInInterval;
use crate::exact::{Rational, RationalInterval};
use crate::gyrostat::circle::Circle;
use crate::gyrostat::frame::round_out;
use crate::gyrostat::input::Problem;
use crate::gyrostat::solve::{Orientation, Realises};
use crate::interval::Interval;
use crate::poly::{QPoly, ZPoly};
use crate::roots::RealAlgebraic;

/// An equilibrium whose frame and moment lie in the real number field `Q(theta*)`, `theta*` a
/// real root of a square-free `m` over `Q` (isolated): `beta`, `gamma`, `k` are polynomials in
/// `theta` over `Q` (reduced modulo `m`). `k` is the base moment; [`ExactEquilibrium::classify`]
/// uses `k + k_beta beta`.
///
/// Every sign is exact: an element `e(theta*)` is first bounded on the isolating interval (an
/// interval that excludes 0 decides), else its sign is the Tarski query of `e` against `m` on
/// the isolating interval ([`RealAlgebraic::sign_of`]), which is exact and detects `e(theta*) = 0`.
///
/// Serde (write only): `J`, `theta` ([`RealAlgebraic`]), the defining polynomial `m` of the
/// number field (`"field"`), `alpha`, `beta`, `gamma`, `k` as polynomials in `theta` and
/// `theta`'s enclosure, exactly (the float filters are not written).
#[derive(Debug, Clone, serde::Serialize)]
pub struct ExactEquilibrium {
    #[serde(with = "crate::exact::serde_rational::array3")]
    j: [Rational; 3],
    theta: RealAlgebraic,
    field: FieldModulus,
    alpha: [QPoly; 3],
    beta: [QPoly; 3],
    gamma: [QPoly; 3],
    k: [QPoly; 3],
    theta_iv: RationalInterval,
    /// Enclosures of `J`, `beta`, `gamma`, `k` for the filters: `f64` and dyadic rationals.
    #[serde(skip)]
    filters: Filters,
}

#[derive(Debug, Clone, serde::Serialize)]
struct FieldModulus(QPoly);

#[derive(Debug, Clone)]
struct Filters {
    j: [Interval; 3],
    beta: [Interval; 3],
    gamma: [Interval; 3],
    k: [Interval; 3],
    rbeta: [RationalInterval; 3],
    rgamma: [RationalInterval; 3],
    rk: [RationalInterval; 3],
}

impl Filters {
    fn new(
        j: &[Rational; 3],
        theta: &RealAlgebraic,
        beta: &[QPoly; 3],
        gamma: &[QPoly; 3],
        k: &[QPoly; 3],
    ) -> Filters {
        const BITS: u64 = 160;
        let mut t = theta.clone();
        t.refine(BITS as i64);
        let ti = theta_interval(&t);
        let enc = |v: &[QPoly; 3]| v.clone().map(|x| round_out(&x.eval_interval(&ti), BITS));
        let (rbeta, rgamma, rk) = (enc(beta), enc(gamma), enc(k));
        let fl = |v: &[RationalInterval; 3]| {
            v.clone()
                .map(|x| Interval::from_rational(&x.lo).hull(&Interval::from_rational(&x.hi)))
        };
        Filters {
            j: j.clone().map(|x| Interval::from_rational(&x)),
            beta: fl(&rbeta),
            gamma: fl(&rgamma),
            k: fl(&rk),
            rbeta,
            rgamma,
            rk,
        }
    }
}

/// Where a range end comes from (serde: [`EndSource::as_str`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum EndSource {
    /// A root of `det C(k_beta)` (an eigenvalue of `C` crosses zero).
    #[serde(rename = "det C")]
    DetC,
    /// A root of the discriminant of `P(mu)` in `k_beta` (two roots `mu` meet).
    #[serde(rename = "discriminant")]
    Discriminant,
}

impl EndSource {
    /// `"det C"` or `"discriminant"`.
    pub fn as_str(self) -> &'static str {
        match self {
            EndSource::DetC => "det C",
            EndSource::Discriminant => "discriminant",
        }
    }
}

/// One end of a `k_beta` range: a real algebraic number, a root of the square-free
/// polynomial over `Q` ([`RangeEnd::polynomial`]) obtained as the norm (resultant with the
/// defining polynomial `m` of `theta*`) of `det C(k_beta)` or of the discriminant of `P(mu)`.
/// Serde (write only): `{"value": <RealAlgebraic>, "source", "verdict_changes"}`.
#[derive(Debug, Clone, serde::Serialize)]
pub struct RangeEnd {
    /// The end (isolated exactly; refine or print with its methods).
    pub value: RealAlgebraic,
    /// The condition it is a root of.
    pub source: EndSource,
    /// `false` when the verdicts on both sides agree but the end could not be proved to be a
    /// non-boundary point (a possible tangency of `det C` or of the discriminant): kept as an
    /// end, never merged on a guess.
    pub verdict_changes: bool,
}

impl RangeEnd {
    /// The square-free integer polynomial the end is a root of.
    pub fn polynomial(&self) -> &ZPoly {
        self.value.polynomial()
    }
}

/// An open interval of `k_beta` (`None` = unbounded) on which the verdict is constant.
/// Serde (write only): the ends (`null` unbounded), the verdict and the sample, exactly.
#[derive(Debug, Clone, serde::Serialize)]
pub struct RangePiece {
    /// Lower end (`None`: `-inf`).
    pub lo: Option<RangeEnd>,
    /// Upper end (`None`: `+inf`).
    pub hi: Option<RangeEnd>,
    /// The verdict at every `k_beta` of the open interval.
    pub kind: VerdictKind,
    /// The rational point of the interval at which the verdict was decided exactly.
    #[serde(with = "crate::exact::serde_rational")]
    pub sample: Rational,
}

/// The verdict for every `k_beta`: sorted, disjoint open intervals covering the line except
/// their ends. Guarantee: on each piece the verdict is constant and equal to `kind` (every
/// `k_beta` at which `det C` or the discriminant of `P(mu)` vanishes is among the ends, the
/// verdict changes only there, and it was decided exactly at the piece's sample point).
/// Serde (write only): `{"pieces": [..]}`.
#[derive(Debug, Clone, serde::Serialize)]
pub struct KBetaRanges {
    /// The pieces, by increasing `k_beta`.
    pub pieces: Vec<RangePiece>,
}

impl KBetaRanges {
    /// The pieces with verdict `kind`.
    pub fn of(&self, kind: VerdictKind) -> impl Iterator<Item = &RangePiece> {
        self.pieces.iter().filter(move |p| p.kind == kind)
    }

    /// The distinct range ends, increasing.
    pub fn ends(&self) -> Vec<&RangeEnd> {
        self.pieces.iter().filter_map(|p| p.hi.as_ref()).collect()
    }
}

fn one() -> Rational {
    Rational::from(1u32)
}

/// `a^-1 mod m` (extended Euclid over Q), `None` if `gcd(a, m) != 1`.
fn inverse_mod(a: &QPoly, m: &QPoly) -> Option<QPoly> {
    let (mut r0, mut r1) = (m.clone(), a.div_rem(m).ok()?.1);
    let (mut s0, mut s1) = (QPoly::zero(), QPoly::constant(one()));
    while !r1.is_zero() {
        let (q, r) = r0.div_rem(&r1).ok()?;
        let s = s0.sub(&q.mul(&s1));
        r0 = r1;
        r1 = r;
        s0 = s1;
        s1 = s;
    }
    if r0.degree() != Some(0) {
        return None;
    }
    let c = one() / r0.coeff(0);
    Some(s0.scale(&c).div_rem(m).ok()?.1)
}

fn zpoly_signed(e: &QPoly) -> ZPoly {
    // d > 0: the same sign as e everywhere
    e.to_zpoly_with_denominator().0
}

fn theta_interval(t: &RealAlgebraic) -> RationalInterval {
    let (lo, hi) = t.interval();
    RationalInterval::new(lo, hi)
}

impl ExactEquilibrium {
    /// An equilibrium given exactly in `Q(theta*)`: `theta` (with its square-free defining
    /// polynomial `m`), the principal moments and `alpha`, `beta`, `gamma`, `k` as polynomials
    /// in `theta`. The caller guarantees it is an equilibrium (the analysis assumes `C`
    /// symmetric; [`ExactEquilibrium::is_symmetric`] checks it exactly).
    pub fn new(
        j: [Rational; 3],
        theta: RealAlgebraic,
        alpha: [QPoly; 3],
        beta: [QPoly; 3],
        gamma: [QPoly; 3],
        k: [QPoly; 3],
    ) -> ExactEquilibrium {
        let mut theta = theta;
        theta.refine(64);
        let m = theta.polynomial().to_qpoly().monic();
        let ar = FieldArith { m: m.clone() };
        let red = |v: [QPoly; 3]| v.map(|c| ar.reduce(&c));
        let (beta, gamma, k) = (red(beta), red(gamma), red(k));
        let filters = Filters::new(&j, &theta, &beta, &gamma, &k);
        ExactEquilibrium {
            j,
            theta_iv: theta_interval(&theta),
            theta,
            field: FieldModulus(m),
            alpha: red(alpha),
            beta,
            gamma,
            k,
            filters,
        }
    }

    /// A rational equilibrium (the field `Q`): e.g. the rigid body's axis-aligned ones.
    pub fn rational(
        j: [Rational; 3],
        alpha: [Rational; 3],
        beta: [Rational; 3],
        gamma: [Rational; 3],
        k: [Rational; 3],
    ) -> ExactEquilibrium {
        let c = |v: [Rational; 3]| v.map(QPoly::constant);
        ExactEquilibrium::new(
            j,
            RealAlgebraic::from_rational(&Rational::from(0u32)),
            c(alpha),
            c(beta),
            c(gamma),
            c(k),
        )
    }

    /// The exact form of an orientation of the inverse problem (`k` with `k_beta = 0`; pass
    /// the wanted `k_beta` to the methods). The orientation is located on the circle of frames
    /// of `b` (or of the mirror, [`Circle`]) as a root `t*` of the circle quartic (or
    /// `t = infinity`), the number field is `Q(t*)` and the frame is `N(t)/(1 + t^2)`; the root
    /// is the unique one whose frame enclosure meets the orientation's.
    ///
    /// Errors: [`StabilityError::NotExactlyUnit`] (no circle), [`StabilityError::Continuum`],
    /// [`StabilityError::Unmatched`] (not expected for an orientation of `problem`).
    pub fn from_orientation(
        problem: &Problem,
        o: &Orientation,
    ) -> Result<ExactEquilibrium, StabilityError> {
        if !problem.is_exactly_unit() {
            return Err(StabilityError::NotExactlyUnit);
        }
        let cp = if o.realises == Realises::Mirror {
            problem.mirror()
        } else {
            problem.clone()
        };
        let circle = Circle::new(&cp).map_err(|_| StabilityError::NotExactlyUnit)?;
        if circle.is_continuum() {
            return Err(StabilityError::Continuum);
        }
        let j = problem.moments().clone();
        let meets = |a: &RationalInterval, b: &RationalInterval| !(a.hi < b.lo || b.hi < a.lo);
        let frame_meets = |f: &[[RationalInterval; 3]; 3]| {
            (0..3).all(|i| meets(&f[0][i], &o.alpha[i]) && meets(&f[2][i], &o.gamma[i]))
        };
        if circle.infinity_is_root() {
            let f = circle.frame_at_infinity();
            let fi = f.clone().map(|v| v.map(RationalInterval::point));
            if frame_meets(&fi) {
                // t = infinity is a rational frame; finite roots have other frames, but check
                // that no finite root also meets before accepting
                let finite = Self::finite_candidates(&circle);
                if finite.is_empty() || Self::match_finite(&circle, finite, &frame_meets).is_none()
                {
                    let [al, be, ga] = f;
                    let k = moment_rational(&j, &al, &be, &ga);
                    return Ok(ExactEquilibrium::rational(j, al, be, ga, k));
                }
            }
        }
        let finite = Self::finite_candidates(&circle);
        let t =
            Self::match_finite(&circle, finite, &frame_meets).ok_or(StabilityError::Unmatched)?;
        Ok(Self::on_circle(&j, &circle, t))
    }

    fn finite_candidates(circle: &Circle) -> Vec<RealAlgebraic> {
        let g = circle.quartic().to_primitive_zpoly();
        if g.degree().unwrap_or(0) == 0 {
            return Vec::new();
        }
        RealAlgebraic::real_roots(&g.squarefree_part()).unwrap_or_default()
    }

    fn match_finite(
        circle: &Circle,
        mut cands: Vec<RealAlgebraic>,
        frame_meets: &dyn Fn(&[[RationalInterval; 3]; 3]) -> bool,
    ) -> Option<RealAlgebraic> {
        let mut bits = 64;
        while bits <= 4096 {
            for c in cands.iter_mut() {
                c.refine(bits);
            }
            cands.retain(|c| {
                let ti = theta_interval(c);
                let den = RationalInterval::point(one()).add(&ti.square());
                let f = circle
                    .numerators_ref()
                    .clone()
                    .map(|n| n.map(|p| p.eval_interval(&ti).div(&den).expect("1 + t^2 > 0")));
                frame_meets(&f)
            });
            match cands.len() {
                0 => return None,
                1 => return cands.pop(),
                _ => bits *= 2,
            }
        }
        None
    }

    fn on_circle(j: &[Rational; 3], circle: &Circle, t: RealAlgebraic) -> ExactEquilibrium {
        let mut t = t;
        let mut m = t.polynomial().to_qpoly().monic();
        let den = QPoly::new(vec![one(), Rational::from(0u32), one()]);
        // 1 + t^2 is invertible modulo m unless m has the factor t^2 + 1 (no real root): drop it
        let g = den.gcd(&m);
        if g.degree().unwrap_or(0) > 0 {
            m = m.div_rem(&g).expect("g != 0").0.monic();
            let (lo, hi) = t.interval();
            t = RealAlgebraic::new(&m.to_primitive_zpoly(), &lo, &hi).expect("still isolating");
        }
        let inv = inverse_mod(&den, &m).expect("coprime");
        let ar = FieldArith { m: m.clone() };
        let nums = circle.numerators_ref();
        let vec = |n: &[QPoly; 3]| -> [QPoly; 3] { std::array::from_fn(|i| ar.mul(&n[i], &inv)) };
        let (al, be, ga) = (vec(&nums[0]), vec(&nums[1]), vec(&nums[2]));
        let jq = j.clone().map(QPoly::constant);
        let jdot = |u: &[QPoly; 3], v: &[QPoly; 3]| {
            let mut s = QPoly::zero();
            for i in 0..3 {
                s = s.add(&ar.mul(&ar.mul(&jq[i], &u[i]), &v[i]));
            }
            s
        };
        let ka = jdot(&al, &be).neg();
        let kg = jdot(&ga, &be).scale(&Rational::from(-4));
        let k: [QPoly; 3] = std::array::from_fn(|i| ar.mul(&ka, &al[i]).add(&ar.mul(&kg, &ga[i])));
        ExactEquilibrium::new(j.clone(), t, al, be, ga, k)
    }

    fn ar(&self) -> FieldArith {
        FieldArith {
            m: self.field.0.clone(),
        }
    }

    /// The real algebraic number `theta*` generating the field (`t*` on the circle).
    pub fn theta(&self) -> &RealAlgebraic {
        &self.theta
    }

    /// The exact sign of the field element `e` at `theta*`.
    pub(crate) fn sign(&self, e: &QPoly) -> i32 {
        let e = self.ar().reduce(e);
        if e.is_zero() {
            return 0;
        }
        if let Some(s) = e.eval_interval(&self.theta_iv).sign() {
            if s != 0 {
                return s;
            }
        }
        self.theta.sign_of(&zpoly_signed(&e))
    }

    /// A rigorous enclosure of the field element `e` at `theta*`, about `2^-bits` wide.
    #[allow(dead_code)]
    pub(crate) fn enclose(&self, e: &QPoly, bits: u64) -> RationalInterval {
        let mut t = self.theta.clone();
        t.refine(bits as i64);
        e.eval_interval(&theta_interval(&t))
    }

    fn k_at(&self, k_beta: &Rational) -> [QPoly; 3] {
        std::array::from_fn(|i| self.k[i].add(&self.beta[i].scale(k_beta)))
    }

    pub(crate) fn quantities_at(&self, k_beta: &Rational) -> Quantities<QPoly> {
        let ar = self.ar();
        let j = self.j.clone().map(QPoly::constant);
        quantities(&ar, &j, &self.beta, &self.gamma, &self.k_at(k_beta))
    }

    /// The exact verdict at `k + k_beta beta`.
    ///
    /// ```
    /// use resultant_toolkit::exact::Rational;
    /// use resultant_toolkit::gyrostat::stability::{ExactEquilibrium, VerdictKind};
    /// let q = |v: [i64; 3]| v.map(Rational::from);
    /// // rigid body, J = (1, 2, 3): beta = e3, gamma = e1 is the Lagrange configuration
    /// let e = ExactEquilibrium::rational(q([1, 2, 3]), q([0, -1, 0]), q([0, 0, 1]), q([1, 0, 0]), q([0, 0, 0]));
    /// assert_eq!(e.classify(&Rational::from(0)).kind, VerdictKind::Lyapunov);
    /// ```
    pub fn classify(&self, k_beta: &Rational) -> Verdict {
        // the f64 filter, then dyadic enclosures: a verdict they decide is proved
        let f = &self.filters;
        let kb = Interval::from_rational(k_beta);
        let k: [Interval; 3] = std::array::from_fn(|i| f.k[i] + f.beta[i] * kb);
        if let Some(v) = super::classify_float(&f.j, &f.beta, &f.gamma, &k) {
            return v;
        }
        let kr: [RationalInterval; 3] =
            std::array::from_fn(|i| f.rk[i].add(&f.rbeta[i].scale(k_beta)));
        let v = super::classify_enclosure(&self.j, &f.rbeta, &f.rgamma, &kr);
        if v.kind != VerdictKind::Undecided {
            return v;
        }
        self.classify_exact(k_beta)
    }

    /// [`ExactEquilibrium::classify`] with the filters off: every sign from the exact
    /// field arithmetic (the reference the filters are tested against).
    pub fn classify_exact(&self, k_beta: &Rational) -> Verdict {
        let q = self.quantities_at(k_beta);
        decide(&mut |w| Some(self.sign(pick(&q, w))))
    }

    /// `true` iff `C` is exactly symmetric at `theta*` (it is at every equilibrium).
    pub fn is_symmetric(&self, k_beta: &Rational) -> bool {
        let q = self.quantities_at(k_beta);
        let c = &q.c;
        [(0, 1), (0, 2), (1, 2)]
            .iter()
            .all(|&(r, s)| self.sign(&c[r][s].sub(&c[s][r])) == 0)
    }

    /// Enclosures (width about `2^-bits`) of `C`, of `G` and of the coefficients `p0..p3` of
    /// `P(mu)` at `k + k_beta beta`.
    #[allow(clippy::type_complexity)]
    pub fn enclosures(
        &self,
        k_beta: &Rational,
        bits: u64,
    ) -> (
        M3<RationalInterval>,
        M3<RationalInterval>,
        [RationalInterval; 4],
    ) {
        let q = self.quantities_at(k_beta);
        let mut t = self.theta.clone();
        t.refine(bits as i64);
        let ti = theta_interval(&t);
        let e = |x: &QPoly| x.eval_interval(&ti);
        (
            q.c.clone().map(|r| r.map(|x| e(&x))),
            q.g.clone().map(|r| r.map(|x| e(&x))),
            q.p.clone().map(|x| e(&x)),
        )
    }

    /// Enclosures of `beta`, `gamma`, `k + k_beta beta` (for the enclosure path and tests).
    pub fn frame_enclosures(&self, k_beta: &Rational, bits: u64) -> [[RationalInterval; 3]; 4] {
        let mut t = self.theta.clone();
        t.refine(bits as i64);
        let ti = theta_interval(&t);
        let e = |v: &[QPoly; 3]| v.clone().map(|x| x.eval_interval(&ti));
        [
            e(&self.alpha),
            e(&self.beta),
            e(&self.gamma),
            e(&self.k_at(k_beta)),
        ]
    }

    /// The coefficients of `P(mu)` as polynomials in `k_beta` over the field: entry
    /// `[i][d]` is the coefficient of `mu^i k_beta^d` (degree at most 2 in `k_beta`, because
    /// `k_beta` enters only the two rows and columns orthogonal to `beta`). Each is a
    /// polynomial in `theta` (reduced modulo its defining polynomial).
    pub fn characteristic(&self) -> [[QPoly; 3]; 4] {
        let ar = self.ar();
        let j = self.j.clone().map(QPoly::constant);
        let at = |kb: i64| {
            let k = self.k_at(&Rational::from(kb));
            characteristic_coefficients(&ar, &j, &self.beta, &self.gamma, &k)
        };
        let (f0, f1, fm) = (at(0), at(1), at(-1));
        let half = Rational::from_signeds(1, 2);
        std::array::from_fn(|i| {
            let a = f0[i].clone();
            let b = f1[i].sub(&fm[i]).scale(&half);
            let c = f1[i].add(&fm[i]).scale(&half).sub(&f0[i]);
            [a, b, c]
        })
    }

    /// The norm `N(f) = Res_theta(m, f)` (up to a nonzero constant factor) of
    /// `f in Q(theta)[s]`, a polynomial over `Z` whose real roots include those of
    /// `f(theta*, s)`. `f` and `m` are scaled to integer polynomials in `(theta, s)` and the
    /// resultant in `theta` is taken by the subresultant chain over `Z[s]` (fraction-free: no
    /// rational arithmetic, no gcds of coefficients); a constant factor does not change the
    /// primitive part. The fallback of `modnorm::norms` (which gives the same square-free
    /// primitive parts).
    fn norm(&self, f: &[QPoly]) -> ZPoly {
        let m = &self.field.0;
        let n = m.degree().unwrap_or(0);
        // the common denominator of every coefficient of f
        let mut l = crate::exact::Natural::from(1u32);
        for fp in f {
            for c in fp.coeffs() {
                l = crate::exact::traits::Lcm::lcm(l, c.denominator_ref());
            }
        }
        let l = crate::exact::Integer::from(l);
        let width = f.iter().map(|fp| fp.coeffs().len()).max().unwrap_or(0);
        // F(theta) = sum_i theta^i (sum_p L f_p[i] s^p)
        let rows: Vec<ZPoly> = (0..width)
            .map(|i| {
                ZPoly::new(
                    f.iter()
                        .map(|fp| {
                            let c = fp.coeff(i);
                            let (num, den) = crate::poly::split(&c);
                            num * (&l / den)
                        })
                        .collect(),
                )
            })
            .collect();
        let big_f: crate::poly::UPoly<ZPoly> = crate::poly::UPoly::new(rows);
        if big_f.is_zero() {
            return ZPoly::zero();
        }
        if n == 0 {
            return big_f.coeff(0);
        }
        let mz: crate::poly::UPoly<ZPoly> = crate::poly::UPoly::new(
            m.to_primitive_zpoly()
                .coeffs()
                .iter()
                .map(|c| ZPoly::constant(c.clone()))
                .collect(),
        );
        crate::resultant::resultant(&mz, &big_f)
    }

    /// The verdict for every `k_beta` ([`KBetaRanges`]).
    ///
    /// Method (`docs/stability.md`): with `p_i(k_beta)` the coefficients of `P(mu)`
    /// ([`ExactEquilibrium::characteristic`]), the verdict can change only where `p_0 = det C`
    /// or the discriminant `D(k_beta)` of `P(mu)` vanishes (elsewhere the eigenvalue signs of
    /// `C` and the root configuration of `P(mu)` are locally constant). Their norms over `Q`
    /// (computed by integer and word-size modular arithmetic, `modnorm`, or by the field
    /// arithmetic and the subresultants of `norm` where that does not apply)
    /// are square-freed and their real roots isolated exactly; between consecutive roots the
    /// verdict is decided exactly at a rational sample. A root where both sides agree is
    /// dropped (merged) only if `det C` and `D` are proved nonzero there (then it is an
    /// ordinary point); otherwise it stays an end (a possible tangency: the boundary value
    /// itself is then `undecided`, or unproved).
    ///
    /// Shortcut (`docs/stability.md`, "The k.beta ranges"): when the `f64` analysis of the
    /// discriminant along the whole line ([`ExactEquilibrium::discriminant_is_harmless`])
    /// proves that no root of `D(theta*, .)` can change the verdict or be a boundary, `D` and
    /// its norm are not computed and the candidates are the roots of the norm of `det C` only.
    pub fn k_beta_ranges(&self) -> KBetaRanges {
        self.ranges_impl(true).ranges
    }

    /// The `k_beta` ranges of several equilibria at once ([`ExactEquilibrium::k_beta_ranges`]
    /// of each, in the order given), sharing the work that depends only on the number field and
    /// the equilibrium's polynomials: the norms of `det C` and of the discriminant of `P(mu)`,
    /// the isolated real roots of their square-free parts and the exact `det C` and `D` over
    /// the field. The entry point of the callers that analyse every orientation of one
    /// instance (`stability`, `solve --stability`, the sweep's stability column).
    ///
    /// Two equilibria share this work only if their data are proved equal exactly: the same
    /// defining polynomial `m` of the field and the same `J`, `beta`, `gamma`, `k` as
    /// polynomials in `theta` reduced modulo `m` (two roots of one circle quartic, e.g. the
    /// orientations realising `b` of one instance). The norms (resultants with `m`) and their
    /// roots are then the same objects for both; only the root `theta*`, hence the `f64`
    /// filters, the harmless-root tests, the ordering of the candidates and the samples'
    /// verdicts, differs, and that part is done per equilibrium. The result of each equals
    /// [`ExactEquilibrium::k_beta_ranges`] of it alone (the twin; compared by the tests).
    ///
    /// ```
    /// use resultant_toolkit::gyrostat::stability::ExactEquilibrium;
    /// use resultant_toolkit::gyrostat::{InputOptions, Problem, SolveOptions};
    /// let p = Problem::from_numbers(["1", "2", "3"].map(Into::into),
    ///     ["2/7", "3/7", "6/7"].map(Into::into), ["1/9", "4/9", "8/9"].map(Into::into),
    ///     InputOptions::default()).unwrap();
    /// let (list, _) = p.orientations(&SolveOptions::default());
    /// let ex: Vec<ExactEquilibrium> =
    ///     list.iter().map(|o| ExactEquilibrium::from_orientation(&p, o).unwrap()).collect();
    /// let all = ExactEquilibrium::k_beta_ranges_all(&ex.iter().collect::<Vec<_>>());
    /// for (e, r) in ex.iter().zip(&all) {
    ///     let one = e.k_beta_ranges();
    ///     assert_eq!(r.pieces.len(), one.pieces.len());
    ///     assert!(r.pieces.iter().zip(&one.pieces).all(|(x, y)| x.kind == y.kind));
    /// }
    /// ```
    pub fn k_beta_ranges_all(eqs: &[&ExactEquilibrium]) -> Vec<KBetaRanges> {
        Self::ranges_all_impl(eqs)
            .into_iter()
            .map(|r| r.ranges)
            .collect()
    }

    /// [`ExactEquilibrium::k_beta_ranges_all`] with the runs' flags (for the tests).
    pub(crate) fn ranges_all_impl(eqs: &[&ExactEquilibrium]) -> Vec<RangesRun> {
        let mut works: Vec<(&ExactEquilibrium, FieldWork)> = Vec::new();
        let group: Vec<usize> = eqs
            .iter()
            .map(
                |e| match works.iter().position(|(r, _)| r.same_field_data(e)) {
                    Some(g) => g,
                    None => {
                        works.push((
                            e,
                            FieldWork {
                                shared: true,
                                ..FieldWork::default()
                            },
                        ));
                        works.len() - 1
                    }
                },
            )
            .collect();
        let skip: Vec<bool> = eqs.iter().map(|e| e.discriminant_is_harmless()).collect();
        // a group where some member needs D computes both norms first, so that the members
        // needing only det C take its norm from there
        for (i, e) in eqs.iter().enumerate() {
            if !skip[i] {
                works[group[i]].1.full(e);
            }
        }
        eqs.iter()
            .enumerate()
            .map(|(i, e)| e.ranges_run(true, skip[i], &works[group[i]].1))
            .collect()
    }

    /// `true` if `self` and `other` have the same data for [`FieldWork`], exactly: the same
    /// defining polynomial of the field and the same `J`, `beta`, `gamma`, `k` (polynomials
    /// in `theta`, reduced modulo it, so equal elements have equal representatives).
    fn same_field_data(&self, other: &ExactEquilibrium) -> bool {
        self.field.0 == other.field.0
            && self.j == other.j
            && self.beta == other.beta
            && self.gamma == other.gamma
            && self.k == other.k
    }

    /// [`ExactEquilibrium::k_beta_ranges`] with the shortcuts allowed or not, and which were
    /// taken (the twin tests compare both).
    pub(crate) fn ranges_impl(&self, shortcut: bool) -> RangesRun {
        let skip_disc = shortcut && self.discriminant_is_harmless();
        self.ranges_run(shortcut, skip_disc, &FieldWork::default())
    }

    /// The ranges given whether `D` is skipped, with the field's work taken from (or stored
    /// in) `work`, which holds only results that are functions of the data compared by
    /// [`ExactEquilibrium::same_field_data`].
    fn ranges_run(&self, shortcut: bool, skip_disc: bool, work: &FieldWork) -> RangesRun {
        let polys = || work.polys(self);
        let (zdet, zdisc) = if skip_disc {
            (work.det_norm(self), None)
        } else {
            let (a, b, _) = work.full(self);
            (a, Some(b))
        };
        let det_float = self.det_float();
        let zdisc_used = zdisc.is_some();
        let mut cands: Vec<RangeEnd> = Vec::new();
        for (z, source) in [
            (Some(zdet), EndSource::DetC),
            (zdisc, EndSource::Discriminant),
        ] {
            let Some(z) = z else { continue };
            if z.is_zero() {
                continue;
            }
            if z.degree().unwrap_or(0) == 0 {
                continue;
            }
            for r in work.roots(z) {
                cands.push(RangeEnd {
                    value: r,
                    source,
                    verdict_changes: true,
                });
            }
        }
        // roots of the norm of D proved harmless by f64 enclosures are dropped at once (they
        // would be merged): no ordering, no sample, no ordinary-point test for them
        let mut dropped_disc_roots = 0;
        if shortcut && zdisc_used && cands.iter().any(|c| c.source == EndSource::Discriminant) {
            if let Some(d) = self.disc_float() {
                let before = cands.len();
                cands.retain(|c| {
                    c.source != EndSource::Discriminant || !self.harmless_disc_root(&c.value, &d)
                });
                dropped_disc_roots = before - cands.len();
            }
        }
        // Distinct roots of one square-free polynomial, or roots of two coprime ones, are
        // never equal: they are ordered by refining their isolating intervals in place until
        // they are disjoint. Otherwise (a common factor) the exact comparison and dedup.
        let polys_of: Vec<&ZPoly> = {
            let mut v: Vec<&ZPoly> = Vec::new();
            for c in &cands {
                if c.value.to_rational().is_none() && !v.contains(&c.value.polynomial()) {
                    v.push(c.value.polynomial());
                }
            }
            v
        };
        let distinct = cands.iter().all(|c| c.value.to_rational().is_none())
            && (polys_of.len() <= 1
                || (polys_of.len() == 2
                    && crate::poly::modular::coprime_mod(
                        polys_of[0].coeffs(),
                        polys_of[1].coeffs(),
                    )));
        if distinct {
            // insertion sort (a few dozen candidates at most)
            for i in 1..cands.len() {
                let mut j = i;
                while j > 0 {
                    let (left, right) = cands.split_at_mut(j);
                    if order_distinct(&mut left[j - 1].value, &mut right[0].value)
                        == std::cmp::Ordering::Greater
                    {
                        cands.swap(j - 1, j);
                        j -= 1;
                    } else {
                        break;
                    }
                }
            }
        } else {
            cands.sort_by(|a, b| a.value.compare(&b.value));
            cands.dedup_by(|b, a| a.value.compare(&b.value) == std::cmp::Ordering::Equal);
        }
        // samples between consecutive candidates
        let mut samples = Vec::with_capacity(cands.len() + 1);
        if cands.is_empty() {
            samples.push(Rational::from(0));
        } else {
            let (lo, _) = cands[0].value.interval();
            samples.push(Rational::simplest_rational_in_open_interval(
                &(&lo - Rational::from(2)),
                &lo,
            ));
            for i in 0..cands.len() - 1 {
                let s = separate(&mut cands, i);
                samples.push(s);
            }
            let (_, hi) = cands[cands.len() - 1].value.interval();
            samples.push(Rational::simplest_rational_in_open_interval(
                &hi,
                &(&hi + Rational::from(2)),
            ));
        }
        let kinds: Vec<VerdictKind> = samples.iter().map(|s| self.classify(s).kind).collect();
        // merge across candidates that are ordinary points
        let mut pieces: Vec<RangePiece> = Vec::new();
        let mut current = RangePiece {
            lo: None,
            hi: None,
            kind: kinds[0],
            sample: samples[0].clone(),
        };
        for (i, mut c) in cands.into_iter().enumerate() {
            let (left, right) = (kinds[i], kinds[i + 1]);
            let merge =
                left == right && self.ordinary_point(&c.value, c.source, &det_float, &polys, left);
            if merge {
                continue;
            }
            c.verdict_changes = left != right;
            current.hi = Some(c.clone());
            pieces.push(current);
            current = RangePiece {
                lo: Some(c),
                hi: None,
                kind: right,
                sample: samples[i + 1].clone(),
            };
        }
        pieces.push(current);
        RangesRun {
            ranges: KBetaRanges { pieces },
            skipped_disc: skip_disc,
            dropped_disc_roots,
        }
    }

    /// `true` if no real root of `D(theta*, .)` (the discriminant of `P(mu)`) changes the
    /// verdict or is a boundary, proved with `f64` enclosures. Then the `k_beta` ranges are
    /// those of the roots of `det C(theta*, .)` alone: between two consecutive roots of the
    /// norm of `det C`, `det C(theta*, .) != 0`, and the verdict can change only at a root of
    /// `D`.
    ///
    /// Method: `p_i(k_beta)` (degree <= 2) are enclosed from the filter's enclosures at
    /// `k_beta = 0, 1, -1`, and the coefficients of `D(k_beta)` (degree <= 8) from them. If
    /// the leading one excludes 0, every root satisfies `|k_beta| < R` (Cauchy's bound, from
    /// the enclosures). `[-R, R]` is covered by bisection with closed intervals `K`, each
    /// proved either free of roots of `D` (an enclosure of `D(K)` excludes 0: by Horner on the
    /// coefficients, or by the formulas with `k_beta` the interval `K`), or to have one
    /// verdict at every point (the `f64` filter on `K`). A root `r` of `D` lies in a
    /// verdict-proved `K` (and, if at its end, also in the neighbouring interval, which is then
    /// verdict-proved too): the verdict is the same on both sides of `r` and at `r`, so `r`
    /// is neither an end nor a boundary. `false` when an interval is still undecided after
    /// the depth or node budget (then the discriminant is computed exactly), or the
    /// enclosures do not give the bound.
    pub(crate) fn discriminant_is_harmless(&self) -> bool {
        use super::formulas::float_signs;
        let f = &self.filters;
        let signs_at = |kb: Interval| {
            let k: [Interval; 3] = std::array::from_fn(|i| f.k[i] + f.beta[i] * kb);
            float_signs(&f.j, &f.beta, &f.gamma, &k)
        };
        let Some(d) = self.disc_float() else {
            return false;
        };
        let Some(lead) = d.last() else {
            return false;
        };
        if lead.contains_zero() {
            return false;
        }
        let mut big = 0.0f64;
        for c in &d[..d.len() - 1] {
            big = big.max(c.mag());
        }
        let r = (Interval::point(1.0) + Interval::point(big) / Interval::point(lead.mig())).hi();
        if !(r.is_finite() && r < 1e12) {
            return false;
        }
        let horner = |x: Interval| horner_iv(&d, x);
        let nonzero = |x: &Interval| x.sign().is_some_and(|s| s != 0);
        let verdict_at = |x: f64| {
            signs_at(Interval::point(x))
                .and_then(|s| super::verdict_of_float_signs(&s))
                .map(|v| v.kind)
        };
        let mut stack = vec![(-r, r, 0u32)];
        let mut budget = 200u32;
        while let Some((a, b, depth)) = stack.pop() {
            let Some(x) = Interval::new(a, b) else {
                return false;
            };
            if nonzero(&horner(x)) || bernstein_nonzero(&d, a, b) {
                continue;
            }
            if budget == 0 {
                return false;
            }
            budget -= 1;
            let Some(s) = signs_at(x) else {
                return false;
            };
            if nonzero(&s[3]) || super::verdict_of_float_signs(&s).is_some() {
                continue;
            }
            // det C != 0 on [a, b] and different verdicts at its ends: a root of D inside
            // changes the verdict (the discriminant is needed)
            if nonzero(&s[0]) {
                if let (Some(u), Some(v)) = (verdict_at(a), verdict_at(b)) {
                    if u != v {
                        return false;
                    }
                }
            }
            let m = 0.5 * (a + b);
            if depth >= 60 || !(a < m && m < b) {
                return false;
            }
            stack.push((a, m, depth + 1));
            stack.push((m, b, depth + 1));
        }
        true
    }

    /// `f64` enclosures of the coefficients (lowest degree first, degree <= 8) of the
    /// discriminant `D(theta*, k_beta)` of `P(mu)`: `p_i(k_beta)` (degree <= 2) enclosed from
    /// the filter's enclosures at `k_beta = 0, 1, -1` (`p = a + b k + c k^2` with `b = (p(1) -
    /// p(-1)) / 2`, `c = (p(1) + p(-1)) / 2 - p(0)`), then the discriminant formula in
    /// interval arithmetic. Every polynomial `D(theta*, .)` has its coefficients in these
    /// enclosures. `None` if a filter fails at one of the three points.
    fn disc_float(&self) -> Option<Vec<Interval>> {
        use super::formulas::{float_signs, FloatIv};
        let f = &self.filters;
        let signs_at = |kb: f64| {
            let kb = Interval::point(kb);
            let k: [Interval; 3] = std::array::from_fn(|i| f.k[i] + f.beta[i] * kb);
            float_signs(&f.j, &f.beta, &f.gamma, &k)
        };
        let (s0, s1, sm) = (signs_at(0.0)?, signs_at(1.0)?, signs_at(-1.0)?);
        // float_signs: [det C, C11, minor, disc, p1, p2]; p(k) = a + b k + c k^2
        let half = Interval::point(0.5);
        let quad = |i: usize| -> Vec<Interval> {
            vec![
                s0[i],
                (s1[i] - sm[i]) * half,
                (s1[i] + sm[i]) * half - s0[i],
            ]
        };
        let p3 = f.j[0] * f.j[1] * f.j[2];
        let kp = super::modnorm::KPoly { f: &FloatIv };
        Some(cubic_discriminant(
            &kp,
            &[quad(0), quad(4), quad(5), vec![p3]],
        ))
    }

    /// `true` if the root `r` of the norm of `D` is proved harmless before the candidates are
    /// ordered: on the closed hull `K` of its isolating interval either every polynomial with
    /// coefficients in `d` ([`ExactEquilibrium::disc_float`]) is nonzero (Horner, then the
    /// Bernstein coefficients on `K`; then `r` is not a root of `D(theta*, .)` but of a
    /// conjugate's), or the `f64` filter proves one verdict at every `k_beta` of `K` (then `r`
    /// is not a boundary and the verdict is the same on both sides of it). Either way `r` is
    /// not an end and the verdict does not change there, so it is dropped from the candidates
    /// (`docs/stability.md`, "Discriminant roots proved harmless one by one"). Tried on the
    /// isolating interval as it is (no refinement: the roots that stay are mostly true ends,
    /// which no refinement can prove harmless); `false` (keep it) otherwise.
    fn harmless_disc_root(&self, r: &RealAlgebraic, d: &[Interval]) -> bool {
        if r.to_rational().is_some() {
            return false;
        }
        let f = &self.filters;
        let (lo, hi) = r.interval();
        let x = Interval::from_rational(&lo).hull(&Interval::from_rational(&hi));
        if horner_iv(d, x).sign().is_some_and(|s| s != 0) || bernstein_nonzero(d, x.lo(), x.hi()) {
            return true;
        }
        let k: [Interval; 3] = std::array::from_fn(|i| f.k[i] + f.beta[i] * x);
        super::classify_float(&f.j, &f.beta, &f.gamma, &k).is_some()
    }

    /// `f64` enclosures of the coefficients of `det C(theta*, k_beta) = a + b k_beta + c
    /// k_beta^2`, from the filters' enclosures of the equilibrium (at `k_beta = 0, 1, -1`).
    fn det_float(&self) -> [Interval; 3] {
        let f = &self.filters;
        let at = |kb: f64| {
            let kb = Interval::point(kb);
            let k: [Interval; 3] = std::array::from_fn(|i| f.k[i] + f.beta[i] * kb);
            super::formulas::quantities(&super::formulas::FloatIv, &f.j, &f.beta, &f.gamma, &k).p[0]
        };
        let (f0, f1, fm) = (at(0.0), at(1.0), at(-1.0));
        let half = Interval::point(0.5);
        [f0, (f1 - fm) * half, (f1 + fm) * half - f0]
    }

    /// `true` if the verdict at the algebraic `r` is proved equal to that of its neighbours
    /// (`kind` on both sides): `det C(r) != 0` and (for a non-Lyapunov side) `D(r) != 0`.
    ///
    /// A root `r` of the norm of `det C` that is proved a root of `det C(theta*, .)` itself
    /// (a sign change of its enclosure `det_float` across the isolating interval of `r`, which
    /// holds no other root of the norm) is never ordinary: every enclosure of `det C` there
    /// contains 0, so each test below would fail; it is answered at once.
    fn ordinary_point<'p>(
        &self,
        r: &RealAlgebraic,
        source: EndSource,
        det_float: &[Interval; 3],
        polys: &dyn Fn() -> &'p (Vec<QPoly>, Vec<QPoly>),
        kind: VerdictKind,
    ) -> bool {
        if let Some(q) = r.to_rational() {
            return self.classify(&q).kind == kind;
        }
        if source == EndSource::DetC {
            let (lo, hi) = r.interval();
            let ev = |x: &Rational| {
                let x = Interval::from_rational(x);
                (det_float[0] + det_float[1] * x + det_float[2] * x * x).sign()
            };
            if let (Some(a), Some(b)) = (ev(&lo), ev(&hi)) {
                if i32::from(a) * i32::from(b) < 0 {
                    return false;
                }
            }
        }
        // the verdict proved on a whole enclosure of r (k_beta an interval): the f64 filter
        // first, then rational enclosures
        let f = &self.filters;
        // first on the isolating interval as it is (no refinement): interval arithmetic is
        // inclusion-monotone, so a verdict proved there is the one the 64-bit enclosure
        // would prove, and a failure there falls through to the 64-bit enclosure
        let mut rr = r.clone();
        let float_verdict = |rr: &RealAlgebraic| {
            let (lo, hi) = rr.interval();
            let kb = Interval::from_rational(&lo).hull(&Interval::from_rational(&hi));
            let k: [Interval; 3] = std::array::from_fn(|i| f.k[i] + f.beta[i] * kb);
            super::classify_float(&f.j, &f.beta, &f.gamma, &k)
        };
        if let Some(v) = float_verdict(&rr) {
            return v.kind == kind;
        }
        rr.refine(64);
        if let Some(v) = float_verdict(&rr) {
            return v.kind == kind;
        }
        for bits in [64i64, 160] {
            rr.refine(bits);
            let ri = theta_interval(&rr);
            let kr: [RationalInterval; 3] =
                std::array::from_fn(|i| f.rk[i].add(&f.rbeta[i].mul(&ri)));
            let v = super::classify_enclosure(&self.j, &f.rbeta, &f.rgamma, &kr);
            if v.kind != VerdictKind::Undecided {
                return v.kind == kind;
            }
        }
        let need_disc = kind != VerdictKind::Lyapunov;
        let (det, disc) = polys();
        let mut r = r.clone();
        let mut t = self.theta.clone();
        for bits in [64i64, 128, 256] {
            r.refine(bits);
            t.refine(bits);
            let ri = theta_interval(&r);
            let ti = theta_interval(&t);
            let nonzero = |f: &[QPoly]| {
                let mut acc = RationalInterval::point(Rational::from(0));
                for c in f.iter().rev() {
                    acc = acc.mul(&ri).add(&c.eval_interval(&ti));
                }
                acc.sign().is_some_and(|s| s != 0)
            };
            if nonzero(det) && (!need_disc || nonzero(disc)) {
                return true;
            }
        }
        false
    }

    /// The exact sign of `p_i` etc. at `k_beta`, for [`super::output`].
    pub(crate) fn sign_at(&self, k_beta: &Rational, w: Which) -> i32 {
        let q = self.quantities_at(k_beta);
        self.sign(pick(&q, w))
    }
}

/// The part of the range computation that is a function of the field's data alone (`m`,
/// `J`, `beta`, `gamma`, `k`; [`ExactEquilibrium::same_field_data`]), computed on first use
/// and shared by the equilibria of [`ExactEquilibrium::k_beta_ranges_all`] with equal data
/// (one per equilibrium in [`ExactEquilibrium::k_beta_ranges`]). Each entry is what the
/// computation for one equilibrium alone would produce.
#[derive(Default)]
struct FieldWork {
    /// The norms of `det C` and of `D` and whether they came from `modnorm::norms` (`true`)
    /// or from the fallback [`ExactEquilibrium::norm`].
    full: std::cell::OnceCell<(ZPoly, ZPoly, bool)>,
    /// The norm of `det C` when `D` is not needed and `full` was not computed by `modnorm`.
    det_only: std::cell::OnceCell<ZPoly>,
    /// The real roots (isolated, not refined) of the square-free part of each norm used.
    roots: std::cell::RefCell<Vec<(ZPoly, Vec<RealAlgebraic>)>>,
    /// `det C` and `D` exactly over the field (only if needed).
    exact_polys: std::cell::OnceCell<(Vec<QPoly>, Vec<QPoly>)>,
    /// Keep the roots for other equilibria (`false` for one equilibrium alone: no copies).
    shared: bool,
}

impl FieldWork {
    fn input(e: &ExactEquilibrium) -> super::modnorm::NormInput<'_> {
        super::modnorm::NormInput {
            m: &e.field.0,
            j: &e.j,
            beta: &e.beta,
            gamma: &e.gamma,
            k: &e.k,
        }
    }

    /// `det C` and `D` over the field, as coefficient lists in `k_beta`.
    fn polys(&self, e: &ExactEquilibrium) -> &(Vec<QPoly>, Vec<QPoly>) {
        self.exact_polys.get_or_init(|| {
            let ch = e.characteristic();
            let ar = e.ar();
            let pa = PolyOver { f: &ar };
            let p: [Vec<QPoly>; 4] = ch.map(|c| c.to_vec());
            let disc = cubic_discriminant(&pa, &p);
            (p[0].clone(), disc)
        })
    }

    /// The norms of `det C` and `D` (by modular arithmetic, or the subresultant fallback).
    fn full(&self, e: &ExactEquilibrium) -> &(ZPoly, ZPoly, bool) {
        self.full
            .get_or_init(|| match super::modnorm::norms(&Self::input(e), true) {
                Some((det, Some(disc))) => (det, disc, true),
                _ => {
                    let (det, disc) = self.polys(e);
                    (e.norm(det), e.norm(disc), false)
                }
            })
    }

    /// The norm of `det C` alone. If `full` was computed by `modnorm::norms`, its first
    /// entry is this norm: `norms` with and without `D` build the same integer coefficients
    /// of `det C` (`sym_det` of the same matrices at `k_beta = 0, 1, -1`, the same
    /// interpolation and primitive part) and take the same `modular_norm` of them.
    fn det_norm(&self, e: &ExactEquilibrium) -> &ZPoly {
        if let Some((det, _, true)) = self.full.get() {
            return det;
        }
        self.det_only
            .get_or_init(|| match super::modnorm::norms(&Self::input(e), false) {
                Some((det, _)) => det,
                None => e.norm(&self.polys(e).0),
            })
    }

    /// The real roots of the square-free part of `z`, as isolated (a copy: each equilibrium
    /// refines its own).
    fn roots(&self, z: &ZPoly) -> Vec<RealAlgebraic> {
        if let Some((_, r)) = self.roots.borrow().iter().find(|(p, _)| p == z) {
            return r.clone();
        }
        let r = RealAlgebraic::real_roots(&z.squarefree_part()).unwrap_or_default();
        if self.shared {
            self.roots.borrow_mut().push((z.clone(), r.clone()));
        }
        r
    }
}

/// The result of [`ExactEquilibrium::ranges_impl`] and which shortcuts it took.
pub(crate) struct RangesRun {
    pub(crate) ranges: KBetaRanges,
    /// `D` and its norm were not computed ([`ExactEquilibrium::discriminant_is_harmless`]).
    #[cfg_attr(not(test), allow(dead_code))]
    pub(crate) skipped_disc: bool,
    /// Roots of the norm of `D` dropped before ordering
    /// ([`ExactEquilibrium::harmless_disc_root`]).
    #[cfg_attr(not(test), allow(dead_code))]
    pub(crate) dropped_disc_roots: usize,
}

/// The frame and moment of a rational frame: `k = -(alpha.J.beta) alpha - 4 (gamma.J.beta) gamma`.
fn moment_rational(
    j: &[Rational; 3],
    al: &[Rational; 3],
    be: &[Rational; 3],
    ga: &[Rational; 3],
) -> [Rational; 3] {
    let jd = |u: &[Rational; 3], v: &[Rational; 3]| -> Rational {
        (0..3).map(|i| &j[i] * &u[i] * &v[i]).sum()
    };
    let ka = -jd(al, be);
    let kg = Rational::from(-4) * jd(ga, be);
    std::array::from_fn(|i| &ka * &al[i] + &kg * &ga[i])
}

/// The order of two irrational real algebraic numbers known to be distinct, refining both
/// isolating intervals (in place) until they are disjoint. The ends of an isolating interval
/// of an irrational number are not roots, so intervals that only touch are ordered.
fn order_distinct(a: &mut RealAlgebraic, b: &mut RealAlgebraic) -> std::cmp::Ordering {
    let mut bits = 8i64;
    loop {
        let (al, ah) = a.interval();
        let (bl, bh) = b.interval();
        if ah <= bl {
            return std::cmp::Ordering::Less;
        }
        if bh <= al {
            return std::cmp::Ordering::Greater;
        }
        bits *= 2;
        a.refine(bits);
        b.refine(bits);
    }
}

/// A rational strictly between `cands[i]` and `cands[i + 1]` (distinct), refining them.
fn separate(cands: &mut [RangeEnd], i: usize) -> Rational {
    let mut bits = 16i64;
    loop {
        let (al, h) = cands[i].value.interval();
        let (l, bh) = cands[i + 1].value.interval();
        if h < l {
            return Rational::simplest_rational_in_open_interval(&h, &l);
        }
        if h == l && al < h && l < bh {
            // both in open intervals: a < h < b
            return h;
        }
        bits *= 2;
        cands[i].value.refine(bits);
        cands[i + 1].value.refine(bits);
    }
}

/// An enclosure of `d(x)` for every polynomial with coefficients in the enclosures `d`
/// (lowest degree first) and every point of `x` (Horner in interval arithmetic).
fn horner_iv(d: &[Interval], x: Interval) -> Interval {
    d.iter()
        .rev()
        .fold(Interval::point(0.0), |acc, c| acc * x + *c)
}

/// `true` if every polynomial with coefficients in the enclosures `d` (lowest degree first)
/// is nonzero on `[a, b]`: the Bernstein coefficients of `d(a + (b - a) x)` on `[0, 1]`, in
/// interval arithmetic, all exclude 0 with one sign (the polynomial is a convex combination of
/// them on `[0, 1]`).
fn bernstein_nonzero(d: &[Interval], a: f64, b: f64) -> bool {
    let n = d.len().saturating_sub(1);
    if d.is_empty() || n > 16 {
        return false;
    }
    // Taylor shift by a (synthetic division), then x -> (b - a) x
    let mut q: Vec<Interval> = d.to_vec();
    let ai = Interval::point(a);
    for i in 0..n {
        for j in (i..n).rev() {
            q[j] = q[j] + ai * q[j + 1];
        }
    }
    let w = Interval::point(b) - ai;
    let mut wp = Interval::point(1.0);
    for c in q.iter_mut() {
        *c = *c * wp;
        wp = wp * w;
    }
    // b_i = sum_{j <= i} C(i, j) / C(n, j) q_j
    let mut binom = vec![vec![0.0f64; n + 1]; n + 1];
    for i in 0..=n {
        binom[i][0] = 1.0;
        for j in 1..=i {
            binom[i][j] = binom[i - 1][j - 1] + if j < i { binom[i - 1][j] } else { 0.0 };
        }
    }
    let mut sign = 0i8;
    for i in 0..=n {
        let mut acc = Interval::point(0.0);
        for j in 0..=i {
            // binomials up to C(16, 8) are exact doubles; the ratio is rounded outward
            acc = acc + q[j] * (Interval::point(binom[i][j]) / Interval::point(binom[n][j]));
        }
        match acc.sign() {
            Some(s) if s != 0 && (sign == 0 || s == sign) => sign = s,
            _ => return false,
        }
    }
    true
}

/// Polynomials in `k_beta` with coefficients in the number field.
struct PolyOver<'a> {
    f: &'a FieldArith,
}

impl Arith for PolyOver<'_> {
    type T = Vec<QPoly>;
    fn rat(&self, q: &Rational) -> Vec<QPoly> {
        vec![QPoly::constant(q.clone())]
    }
    fn add(&self, a: &Vec<QPoly>, b: &Vec<QPoly>) -> Vec<QPoly> {
        let n = a.len().max(b.len());
        (0..n)
            .map(|i| match (a.get(i), b.get(i)) {
                (Some(x), Some(y)) => x.add(y),
                (Some(x), None) => x.clone(),
                (None, Some(y)) => y.clone(),
                (None, None) => QPoly::zero(),
            })
            .collect()
    }
    fn sub(&self, a: &Vec<QPoly>, b: &Vec<QPoly>) -> Vec<QPoly> {
        let nb: Vec<QPoly> = b.iter().map(|x| x.neg()).collect();
        self.add(a, &nb)
    }
    fn mul(&self, a: &Vec<QPoly>, b: &Vec<QPoly>) -> Vec<QPoly> {
        if a.is_empty() || b.is_empty() {
            return Vec::new();
        }
        let mut out = vec![QPoly::zero(); a.len() + b.len() - 1];
        for (i, x) in a.iter().enumerate() {
            if x.is_zero() {
                continue;
            }
            for (j, y) in b.iter().enumerate() {
                out[i + j] = out[i + j].add(&self.f.mul(x, y));
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gyrostat::{InputOptions, SolveOptions};

    /// Four instances beside the worked example for the twin tests: `J` and `a`, `b` from
    /// Pythagorean quadruples, one a symmetric body (`J = (1, 1, 2)`).
    const MORE_INSTANCES: [([&str; 3], [&str; 3], [&str; 3]); 4] = [
        (
            ["1", "2", "3"],
            ["1/3", "2/3", "2/3"],
            ["2/7", "3/7", "6/7"],
        ),
        (
            ["2", "3", "5"],
            ["1/9", "4/9", "8/9"],
            ["2/11", "6/11", "9/11"],
        ),
        (
            ["1", "1", "2"],
            ["2/7", "3/7", "6/7"],
            ["1/9", "4/9", "8/9"],
        ),
        (
            ["2", "7", "8"],
            ["4/21", "5/21", "20/21"],
            ["2/3", "1/3", "2/3"],
        ),
    ];

    fn exact_orientations(j: [&str; 3], a: [&str; 3], b: [&str; 3]) -> Vec<ExactEquilibrium> {
        let p = Problem::from_numbers(
            j.map(Into::into),
            a.map(Into::into),
            b.map(Into::into),
            InputOptions::default(),
        )
        .unwrap();
        p.orientations(&SolveOptions::default())
            .0
            .iter()
            .map(|o| ExactEquilibrium::from_orientation(&p, o).unwrap())
            .collect()
    }

    /// The ranges with the discriminant shortcut against the full computation (the twin):
    /// the same pieces, verdicts, ends (exact comparison), defining polynomials and flags.
    fn assert_twin(e: &ExactEquilibrium) -> (bool, usize) {
        let run = e.ranges_impl(true);
        let full_run = e.ranges_impl(false);
        let (fast, skipped) = (run.ranges, run.skipped_disc);
        let full = full_run.ranges;
        assert!(!full_run.skipped_disc);
        assert_eq!(full_run.dropped_disc_roots, 0);
        assert_eq!(fast.pieces.len(), full.pieces.len());
        for (x, y) in fast.pieces.iter().zip(&full.pieces) {
            assert_eq!(x.kind, y.kind);
            for (u, v) in [(&x.lo, &y.lo), (&x.hi, &y.hi)] {
                match (u, v) {
                    (None, None) => {}
                    (Some(u), Some(v)) => {
                        assert_eq!(u.value.compare(&v.value), std::cmp::Ordering::Equal);
                        assert_eq!(u.polynomial(), v.polynomial());
                        assert_eq!(u.source, v.source);
                        assert_eq!(u.verdict_changes, v.verdict_changes);
                    }
                    _ => panic!("unbounded on one side only"),
                }
            }
        }
        (skipped, run.dropped_disc_roots)
    }

    /// Two range results are the same: pieces, verdicts, ends (exact comparison), defining
    /// polynomials, sources and flags.
    fn assert_same_ranges(x: &KBetaRanges, y: &KBetaRanges) {
        assert_eq!(x.pieces.len(), y.pieces.len());
        for (x, y) in x.pieces.iter().zip(&y.pieces) {
            assert_eq!(x.kind, y.kind);
            assert_eq!(x.sample, y.sample);
            for (u, v) in [(&x.lo, &y.lo), (&x.hi, &y.hi)] {
                match (u, v) {
                    (None, None) => {}
                    (Some(u), Some(v)) => {
                        assert_eq!(u.value.compare(&v.value), std::cmp::Ordering::Equal);
                        assert_eq!(u.polynomial(), v.polynomial());
                        assert_eq!(u.value.interval(), v.value.interval());
                        assert_eq!(u.source, v.source);
                        assert_eq!(u.verdict_changes, v.verdict_changes);
                    }
                    _ => panic!("unbounded on one side only"),
                }
            }
        }
    }

    /// The instance-level entry point (`k_beta_ranges_all`, norms shared between equilibria
    /// with equal field data) against the per-orientation one, on the worked example (where
    /// orientations 1 and 4, and 2 and 3, are proved to share, and the others not) and four
    /// more instances (one a symmetric body); also in reversed order, so that a member
    /// needing only `det C` may come first. And the norm of `det C` that `modnorm::norms`
    /// gives with `D` is the one it gives without (what `FieldWork::det_norm` relies on).
    #[test]
    fn shared_ranges_of_all_orientations_equal_the_per_orientation_ones() {
        let ex = exact_orientations(
            ["1", "2", "3"],
            ["2/7", "3/7", "6/7"],
            ["1/9", "4/9", "8/9"],
        );
        assert_eq!(ex.len(), 4);
        let pairs: Vec<(usize, usize)> = (0..4)
            .flat_map(|i| (i + 1..4).map(move |j| (i, j)))
            .filter(|&(i, j)| ex[i].same_field_data(&ex[j]))
            .collect();
        assert_eq!(pairs, vec![(0, 3), (1, 2)]);
        for e in &ex {
            let inp = FieldWork::input(e);
            let with = super::super::modnorm::norms(&inp, true).unwrap();
            let without = super::super::modnorm::norms(&inp, false).unwrap();
            assert_eq!(with.0, without.0);
            assert!(with.1.is_some() && without.1.is_none());
        }
        let mut cases = vec![ex];
        for (j, a, b) in MORE_INSTANCES {
            cases.push(exact_orientations(j, a, b));
        }
        let mut shared_pairs = 0;
        for ex in &cases {
            let one: Vec<RangesRun> = ex.iter().map(|e| e.ranges_impl(true)).collect();
            let mut refs: Vec<&ExactEquilibrium> = ex.iter().collect();
            let all = ExactEquilibrium::ranges_all_impl(&refs);
            assert_eq!(all.len(), ex.len());
            for (x, y) in all.iter().zip(&one) {
                assert_same_ranges(&x.ranges, &y.ranges);
                assert_eq!(x.skipped_disc, y.skipped_disc);
                assert_eq!(x.dropped_disc_roots, y.dropped_disc_roots);
            }
            refs.reverse();
            let rev = ExactEquilibrium::k_beta_ranges_all(&refs);
            for (x, y) in rev.iter().rev().zip(&one) {
                assert_same_ranges(x, &y.ranges);
            }
            for i in 0..ex.len() {
                shared_pairs += (i + 1..ex.len())
                    .filter(|&j| ex[i].same_field_data(&ex[j]))
                    .count();
            }
        }
        assert!(shared_pairs > 2, "{shared_pairs}");
    }

    /// The Bernstein test never claims "no root" on an interval holding one, and proves it on
    /// intervals away from the roots (`(k - 1)(k - 2)(k + 3)`, and a quartic with a tiny
    /// enclosure around every coefficient).
    #[test]
    fn bernstein_test_of_root_free_intervals() {
        let pt = Interval::point;
        // (k - 1)(k - 2)(k + 3) = k^3 - 7 k + 6
        let d = [pt(6.0), pt(-7.0), pt(0.0), pt(1.0)];
        for (a, b) in [
            (0.5, 1.5),
            (1.9, 2.1),
            (-4.0, -2.0),
            (-10.0, 10.0),
            (1.0, 1.0),
        ] {
            assert!(!bernstein_nonzero(&d, a, b), "[{a}, {b}] holds a root");
        }
        for (a, b) in [(1.2, 1.8), (2.2, 50.0), (-2.5, 0.9), (-100.0, -3.5)] {
            assert!(bernstein_nonzero(&d, a, b), "[{a}, {b}] is root-free");
        }
        // k^4 - 2 (roots +- 2^(1/4)), coefficients enclosed with width 1e-12
        let w = |x: f64| Interval::new(x - 1e-12, x + 1e-12).unwrap();
        let q = [w(-2.0), w(0.0), w(0.0), w(0.0), w(1.0)];
        let r = 2f64.powf(0.25);
        assert!(!bernstein_nonzero(&q, r - 1e-6, r + 1e-6));
        assert!(!bernstein_nonzero(&q, -r - 0.5, -r + 0.5));
        assert!(bernstein_nonzero(&q, -r + 1e-3, r - 1e-3));
        assert!(bernstein_nonzero(&q, r + 1e-3, 10.0));
    }

    /// Worked example: orientations 3 and 4 (every root of the norm of the discriminant
    /// merged) take the shortcut, orientations 1 and 2 (two discriminant ends each, where
    /// the verdict changes between gyroscopic and unstable) must not; the results equal the
    /// full computation's.
    #[test]
    fn discriminant_shortcut_applies_where_it_may_and_matches_the_full_computation() {
        let ex = exact_orientations(
            ["1", "2", "3"],
            ["2/7", "3/7", "6/7"],
            ["1/9", "4/9", "8/9"],
        );
        assert_eq!(ex.len(), 4);
        let runs: Vec<(bool, usize)> = ex.iter().map(assert_twin).collect();
        let skipped: Vec<bool> = runs.iter().map(|r| r.0).collect();
        assert_eq!(skipped, vec![false, false, true, true]);
        // orientations 1 and 2: the norm of D has 6 real roots, 2 of them ends; some of the
        // other 4 are dropped before ordering, by the f64 enclosures (the result is still the
        // full computation's, above)
        assert!(runs[0].1 > 0 && runs[1].1 > 0, "{runs:?}");
        // the skipped orientations' ends all come from det C
        for e in &ex[2..] {
            let r = e.k_beta_ranges();
            assert!(r.ends().iter().all(|c| c.source == EndSource::DetC));
        }
        // more instances (J and a, b from Pythagorean quadruples, a symmetric body): the twin
        let mut took = [0usize; 2];
        let mut dropped = 0;
        for (j, a, b) in MORE_INSTANCES {
            for e in exact_orientations(j, a, b) {
                let (skipped, d) = assert_twin(&e);
                took[usize::from(skipped)] += 1;
                dropped += d;
            }
        }
        assert!(took[0] + took[1] > 0);
        eprintln!(
            "shortcut taken {} / not {}, dropped roots {dropped}",
            took[1], took[0]
        );
    }
}
