//! The certified pipeline: counts and every orientation, by the resultant branch (primary) and
//! the circle method (complete for exactly unit inputs; the cross-check).

use super::circle::Circle;
use super::frame::{
    cross, dot, gyrostatic_moment, icross, idot, igyrostatic_moment, iquaternion, max_residual,
    IVec3, Vec3,
};
use super::input::Problem;
use super::roots_bridge::{isolate, refine, IsolatedRoot};
use super::system::ReducedSystem;
use crate::exact::{Rational, RationalInterval};
use crate::poly::{QPoly, ZPoly};

/// Which algorithm produced an orientation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Branch {
    /// The resultant pipeline of the generic branch (`alpha3 != 0`, `gamma1 != 0`).
    Generic,
    /// The circle method (orientations the generic branch cannot represent, or inputs where it
    /// does not apply).
    Circle,
}

impl Branch {
    /// `"generic"` or `"circle"`.
    pub fn as_str(self) -> &'static str {
        match self {
            Branch::Generic => "generic",
            Branch::Circle => "circle",
        }
    }
}

/// Which pointing an orientation realises: `a` along `b`, along the mirror
/// `b' = (a_alpha, -a_beta, a_gamma)`, or both (when `a_beta = 0`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Realises {
    /// `a.beta = a_beta`.
    B,
    /// `a.beta = -a_beta`.
    Mirror,
    /// `a_beta = 0`: `b` is its own mirror.
    Both,
}

impl Realises {
    /// `"b"`, `"mirror"`, `"both"`.
    pub fn as_str(self) -> &'static str {
        match self {
            Realises::B => "b",
            Realises::Mirror => "mirror",
            Realises::Both => "both",
        }
    }
}

/// One relative equilibrium, with rigorous enclosures of every quantity.
///
/// Guarantee: the true equilibrium lies in the enclosures (`alpha`, `beta`, `gamma`, `k`,
/// `quaternion`, and `y`, `x` where given); `residual` is the exact maximum residual of the
/// eight equations at the rational representative point used for it (the midpoint of the root
/// enclosure).
#[derive(Debug, Clone)]
pub struct Orientation {
    /// The algorithm that produced it.
    pub branch: Branch,
    /// `b`, the mirror, or both.
    pub realises: Realises,
    /// `y = gamma2/gamma1` (the paper's `gamma21`), if `gamma1 != 0`.
    pub y: Option<RationalInterval>,
    /// `x = alpha2/alpha3`, if `alpha3 != 0`.
    pub x: Option<RationalInterval>,
    /// Multiplicity of `y` as a root of `R` (0 if `y` is not a root of `R`, e.g. `gamma1 = 0`).
    pub multiplicity: usize,
    /// `alpha` (along-track axis) in body coordinates.
    pub alpha: IVec3,
    /// `beta = gamma x alpha` (orbit normal) in body coordinates.
    pub beta: IVec3,
    /// `gamma` (local vertical) in body coordinates.
    pub gamma: IVec3,
    /// The gyrostatic moment divided by `omega`, with the requested `k.beta`.
    pub k: IVec3,
    /// Unit quaternion `(w, x, y, z)`, scalar first, of the rotation orbital -> body.
    pub quaternion: [RationalInterval; 4],
    /// Maximum residual of the eight equations at the representative point (exact).
    pub residual: Rational,
}

/// Options of [`Problem::orientations`].
#[derive(Debug, Clone, PartialEq)]
pub struct SolveOptions {
    /// The free component `k.beta` of the gyrostatic moment (default 0).
    pub k_beta: Rational,
    /// Bits of the root enclosures (absolute width `2^-bits`); the default, 200 bits, gives
    /// about 60 correct digits for well-conditioned roots.
    pub bits: u64,
}

impl Default for SolveOptions {
    fn default() -> Self {
        SolveOptions {
            k_beta: Rational::from(0u32),
            bits: 200,
        }
    }
}

impl SolveOptions {
    /// Options that make every value certifiable to `digits` significant digits in
    /// well-conditioned cases (`bits = 3.33 digits + 64`).
    pub fn for_digits(digits: usize) -> Self {
        SolveOptions {
            k_beta: Rational::from(0u32),
            bits: (digits as f64 * std::f64::consts::LOG2_10).ceil() as u64 + 64,
        }
    }
}

/// What a real root of `R` is.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum RootKind {
    /// It yields this many orientations (1, or 2 where `F1`, `F2` are proportional).
    Orientations(usize),
    /// It yields no orientation, for the stated reason.
    Spurious(&'static str),
}

/// A real root of `R` and its exact classification.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RootOfR {
    /// An isolating interval of the root (refined, rational ends).
    pub y: RationalInterval,
    /// Its multiplicity as a root of `R`.
    pub multiplicity: usize,
    /// What it yields.
    pub kind: RootKind,
}

/// Certified counts.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Counts {
    /// Distinct real roots of `R`; `None` if `R` vanishes identically or the resultant branch
    /// does not apply (`a_alpha = 0` or `a_gamma = 0`).
    pub real_roots: Option<usize>,
    /// Orientations realising `b`, in all branches together.
    pub orientations_b: usize,
    /// Orientations realising the mirror `b'`.
    pub orientations_mirror: usize,
    /// `true` if some circle of equilibria is a continuum (then the orientation counts count
    /// only the isolated ones).
    pub continuum: bool,
}

pub(crate) fn ipoint(q: &Rational) -> RationalInterval {
    RationalInterval::point(q.clone())
}

pub(crate) fn ieval(p: &QPoly, x: &RationalInterval) -> RationalInterval {
    let mut acc = RationalInterval::point(Rational::from(0u32));
    for c in p.coeffs().iter().rev() {
        acc = acc.mul(x).add(&ipoint(c));
    }
    acc
}

/// The real roots of `R` with their multiplicities, as isolating intervals of the square-free
/// factors.
pub(crate) fn real_roots_with_multiplicity(r: &ZPoly) -> Vec<(ZPoly, IsolatedRoot, usize)> {
    let mut out = Vec::new();
    for (i, factor) in r.squarefree_decomposition().into_iter().enumerate() {
        if factor.degree().unwrap_or(0) == 0 {
            continue;
        }
        for root in isolate(&factor) {
            out.push((factor.clone(), root, i + 1));
        }
    }
    out.sort_by(|a, b| a.1.lo.cmp(&b.1.lo));
    out
}

fn realises_from_sign(problem: &Problem, a_dot_beta: &RationalInterval) -> Option<Realises> {
    let sb = problem.b()[1].clone();
    if sb == 0u32 {
        return Some(Realises::Both);
    }
    let s = a_dot_beta.sign()?;
    let target = if sb > 0u32 { 1 } else { -1 };
    Some(if s == target {
        Realises::B
    } else {
        Realises::Mirror
    })
}

impl Problem {
    /// The generic-branch system `F1`, `F2`.
    pub fn system(&self) -> ReducedSystem {
        ReducedSystem::new(self)
    }

    /// `R(y) = Res_x(F1, F2)` exactly (degree at most 8).
    ///
    /// ```
    /// use resultant_toolkit::gyrostat::{Problem, InputOptions};
    /// let p = Problem::from_numbers(["1", "2", "3"].map(Into::into), ["2/7", "3/7", "6/7"].map(Into::into),
    ///     ["1/9", "4/9", "8/9"].map(Into::into), InputOptions::default()).unwrap();
    /// assert_eq!(p.resultant().degree(), Some(8));
    /// ```
    pub fn resultant(&self) -> QPoly {
        self.system().resultant()
    }

    /// `true` iff the resultant branch applies: `a_alpha != 0` and `a_gamma != 0` (the paper
    /// divides by both) and `R` is not identically zero.
    pub fn resultant_branch_applies(&self) -> bool {
        self.b()[0] != 0u32 && self.b()[2] != 0u32 && !self.resultant().is_zero()
    }

    /// The orientations found by the resultant pipeline (generic branch only); see
    /// [`Problem::resultant_pipeline`].
    pub fn generic_orientations(&self, options: &SolveOptions) -> Vec<Orientation> {
        self.resultant_pipeline(options).0
    }

    /// The resultant pipeline: every real root `y*` of `R`, classified exactly, and the
    /// orientations it yields.
    ///
    /// At each root (all decisions exact, by gcds with the square-free factor of `R` or by
    /// enclosures that exclude zero):
    /// - `s11(y*) != 0`: the first subresultant gives the unique common root
    ///   `x* = -s10(y*)/s11(y*)`, one orientation;
    /// - `s11(y*) = 0`, `s10(y*) != 0`: the common root is at `x = infinity` (the `x^2`
    ///   coefficients of `F1` and `F2` both vanish): a spurious root, not an orientation;
    /// - `s11(y*) = s10(y*) = 0`: `F1(., y*)` and `F2(., y*)` are proportional; their common
    ///   roots are the roots of one quadratic: two real ones (two orientations, typically one for
    ///   `b` and one for the mirror), a double one, or a complex pair (a real root of `R` that
    ///   is not an orientation).
    pub fn resultant_pipeline(&self, options: &SolveOptions) -> (Vec<Orientation>, Vec<RootOfR>) {
        let mut orientations = Vec::new();
        let mut report = Vec::new();
        if !self.resultant_branch_applies() {
            return (orientations, report);
        }
        let sys = self.system();
        let rz = self.resultant().to_primitive_zpoly();
        let (s11, s10) = sys.first_subresultant();
        let vanishes = |poly: &QPoly, factor: &ZPoly, root: &IsolatedRoot| -> bool {
            poly.is_zero() || factor_root_shared(factor, root, &poly.to_primitive_zpoly())
        };
        for (factor, root, mult) in real_roots_with_multiplicity(&rz) {
            let mut found: Vec<Orientation> = Vec::new();
            let kind;
            if !vanishes(&s11, &factor, &root) {
                let x_of = |yi: &RationalInterval| {
                    ieval(&s10, yi).neg().div(&ieval(&s11, yi)).map(|x| vec![x])
                };
                found = self.reconstruct_with_refinement(&factor, &root, mult, options, &x_of);
                kind = RootKind::Orientations(found.len());
            } else if !vanishes(&s10, &factor, &root) {
                kind = RootKind::Spurious("F1 and F2 have their common root at x = infinity (both x^2 coefficients vanish)");
            } else {
                // F1(., y*) and F2(., y*) proportional: solve the one with a nonzero x^2 term
                let [c1, b1, a1] = ReducedSystem::coefficients(&sys.f1);
                let [c2, b2, a2] = ReducedSystem::coefficients(&sys.f2);
                let (qa, qb, qc) = if !vanishes(&a1, &factor, &root) {
                    (a1, b1, c1)
                } else if !vanishes(&a2, &factor, &root) {
                    (a2, b2, c2)
                } else {
                    report.push(RootOfR {
                        y: RationalInterval::new(root.lo.clone(), root.hi.clone()),
                        multiplicity: mult,
                        kind: RootKind::Spurious("F1 and F2 are both of degree below 2 in x at this root; left to the circle method"),
                    });
                    continue;
                };
                let disc = qb.mul(&qb).sub(&qa.mul(&qc).scale(&Rational::from(4u32)));
                if vanishes(&disc, &factor, &root) {
                    let x_of = |yi: &RationalInterval| {
                        ieval(&qb, yi)
                            .neg()
                            .div(&ieval(&qa, yi).scale(&Rational::from(2u32)))
                            .map(|x| vec![x])
                    };
                    found = self.reconstruct_with_refinement(&factor, &root, mult, options, &x_of);
                    kind = RootKind::Orientations(found.len());
                } else {
                    let sign = disc.to_primitive_zpoly();
                    let positive = {
                        // the sign of disc at the root, decided by refinement (disc(y*) != 0)
                        let mut bits = 32u64;
                        loop {
                            let r = refine(&factor, &root, bits);
                            let v = ieval(&disc, &RationalInterval::new(r.lo, r.hi));
                            if let Some(s) = v.sign() {
                                break s > 0;
                            }
                            bits *= 2;
                        }
                    };
                    let _ = sign;
                    if positive {
                        let x_of = |yi: &RationalInterval| -> Option<Vec<RationalInterval>> {
                            let d = ieval(&disc, yi);
                            if d.sign() != Some(1) {
                                return None;
                            }
                            let bits = 3 * options.bits;
                            let sq = d.sqrt(bits)?;
                            let two_a = ieval(&qa, yi).scale(&Rational::from(2u32));
                            let mb = ieval(&qb, yi).neg();
                            Some(vec![mb.sub(&sq).div(&two_a)?, mb.add(&sq).div(&two_a)?])
                        };
                        found =
                            self.reconstruct_with_refinement(&factor, &root, mult, options, &x_of);
                        kind = RootKind::Orientations(found.len());
                    } else {
                        kind = RootKind::Spurious("F1 and F2 are proportional here and their common roots x are non-real: not an orientation");
                    }
                }
            }
            report.push(RootOfR {
                y: RationalInterval::new(root.lo.clone(), root.hi.clone()),
                multiplicity: mult,
                kind,
            });
            orientations.append(&mut found);
        }
        (orientations, report)
    }

    /// Refines the root until every candidate `x` enclosure and the reconstruction are
    /// decided (at most 6 doublings of the precision).
    fn reconstruct_with_refinement(
        &self,
        factor: &ZPoly,
        root: &IsolatedRoot,
        mult: usize,
        options: &SolveOptions,
        x_of: &dyn Fn(&RationalInterval) -> Option<Vec<RationalInterval>>,
    ) -> Vec<Orientation> {
        let mut bits = options.bits;
        for _ in 0..6 {
            let r = refine(factor, root, bits);
            let yi = RationalInterval::new(r.lo.clone(), r.hi.clone());
            if let Some(xs) = x_of(&yi) {
                let built: Option<Vec<Orientation>> = xs
                    .iter()
                    .map(|xi| self.generic_at(&yi, xi, mult, bits, options))
                    .collect();
                if let Some(list) = built {
                    return list;
                }
            }
            bits *= 2;
        }
        Vec::new()
    }

    fn generic_at(
        &self,
        yi: &RationalInterval,
        xi: &RationalInterval,
        mult: usize,
        bits: u64,
        options: &SolveOptions,
    ) -> Option<Orientation> {
        let [a1, a2, a3] = self.a().clone();
        let [aa, _, ag] = self.b().clone();
        let (j21, j32) = (self.j21(), self.j32());
        let xy = xi.mul(yi);
        // gamma = gamma1 (1, y, -J21 x y), gamma1 = a_gamma / (a1 + a2 y - a3 J21 x y)
        let d1 = ipoint(&a1)
            .add(&yi.scale(&a2))
            .sub(&xy.scale(&(&a3 * &j21)));
        let g1 = ipoint(&ag).div(&d1)?;
        let gamma: IVec3 = [g1.clone(), g1.mul(yi), g1.mul(&xy).scale(&-j21.clone())];
        // alpha = alpha3 (-J32 x y, x, 1), alpha3 = a_alpha / (a3 + a2 x - a1 J32 x y)
        let d2 = ipoint(&a3)
            .add(&xi.scale(&a2))
            .sub(&xy.scale(&(&a1 * &j32)));
        let al3 = ipoint(&aa).div(&d2)?;
        let alpha: IVec3 = [al3.mul(&xy).scale(&-j32.clone()), al3.mul(xi), al3.clone()];
        let beta = icross(&gamma, &alpha);
        let a_vec = self.a().clone().map(|c| ipoint(&c));
        let realises = realises_from_sign(self, &idot(&a_vec, &beta))?;
        let j = self.moments();
        let k = igyrostatic_moment(j, &alpha, &beta, &gamma, &options.k_beta);
        let quaternion = iquaternion(&alpha, &beta, &gamma, bits + 8)?;
        // representative point: the midpoints of the y and x enclosures
        let ym = yi.midpoint();
        let xm = xi.midpoint();
        let xym = &xm * &ym;
        let g1m = &ag / (&a1 + &a2 * &ym - &a3 * &j21 * &xym);
        let gm: Vec3 = [g1m.clone(), &g1m * &ym, -(&j21 * &xym * &g1m)];
        let a3m = &aa / (&a3 + &a2 * &xm - &a1 * &j32 * &xym);
        let am: Vec3 = [-(&j32 * &xym * &a3m), &a3m * &xm, a3m.clone()];
        let bm = cross(&gm, &am);
        let km = gyrostatic_moment(j, &am, &bm, &gm, &options.k_beta);
        let residual = max_residual(j, self.a(), self.b(), &am, &gm, &km);
        Some(Orientation {
            branch: Branch::Generic,
            realises,
            y: Some(yi.clone()),
            x: Some(xi.clone()),
            multiplicity: mult,
            alpha,
            beta,
            gamma,
            k,
            quaternion,
            residual,
        })
    }

    /// The orientations realising `b` by the circle method (exactly unit inputs only; empty
    /// otherwise), each marked as realising `b` (or `both` when `a_beta = 0`). The second
    /// value is `true` if the whole circle is a continuum of equilibria.
    pub fn circle_orientations(&self, options: &SolveOptions) -> (Vec<Orientation>, bool) {
        let Ok(circle) = Circle::new(self) else {
            return (Vec::new(), false);
        };
        if circle.is_continuum() {
            return (Vec::new(), true);
        }
        let realises = if self.b()[1] == 0u32 {
            Realises::Both
        } else {
            Realises::B
        };
        let rz = self.resultant().to_primitive_zpoly();
        let roots_r = if rz.is_zero() {
            Vec::new()
        } else {
            real_roots_with_multiplicity(&rz)
        };
        let g = circle.quartic().to_primitive_zpoly();
        let mut out = Vec::new();
        let mut ts: Vec<Option<(ZPoly, IsolatedRoot)>> = Vec::new();
        if g.degree().unwrap_or(0) > 0 {
            for root in isolate(&g.squarefree_part()) {
                ts.push(Some((g.squarefree_part(), root)));
            }
        }
        if circle.infinity_is_root() {
            ts.push(None);
        }
        for t in ts {
            let mut bits = options.bits;
            for _ in 0..6 {
                if let Some(o) =
                    self.circle_at(&circle, t.as_ref(), bits, options, realises, &roots_r)
                {
                    out.push(o);
                    break;
                }
                bits *= 2;
            }
        }
        (out, false)
    }

    fn circle_at(
        &self,
        circle: &Circle,
        t: Option<&(ZPoly, IsolatedRoot)>,
        bits: u64,
        options: &SolveOptions,
        realises: Realises,
        roots_r: &[(ZPoly, IsolatedRoot, usize)],
    ) -> Option<Orientation> {
        let j = self.moments();
        let (frame_i, frame_m): ([IVec3; 3], [Vec3; 3]) = match t {
            None => {
                let f = circle.frame_at_infinity();
                (f.clone().map(|v| v.map(|c| ipoint(&c))), f)
            }
            Some((g, root)) => {
                let r = refine(g, root, bits);
                let ti = RationalInterval::new(r.lo.clone(), r.hi.clone());
                let den = RationalInterval::point(Rational::from(1u32)).add(&ti.square());
                let nums = circle.numerators_ref();
                let fi = nums.clone().map(|n| n.map(|c| ieval(&c, &ti).div(&den)));
                let fi = [
                    fi[0].clone().map(|v| v.expect("1+t^2 > 0")),
                    fi[1].clone().map(|v| v.expect("1+t^2 > 0")),
                    fi[2].clone().map(|v| v.expect("1+t^2 > 0")),
                ];
                (fi, circle.frame_at(&ti.midpoint()))
            }
        };
        let [alpha, beta, gamma] = frame_i;
        let k = igyrostatic_moment(j, &alpha, &beta, &gamma, &options.k_beta);
        let quaternion = iquaternion(&alpha, &beta, &gamma, bits + 8)?;
        let y = gamma[1].div(&gamma[0]);
        let x = alpha[1].div(&alpha[2]);
        if gamma[0].contains_zero() && gamma[0].sign().is_none() && t.is_some() {
            // undecided whether gamma1 = 0: refine further unless it is exactly representable
            if bits < 4 * options.bits {
                return None;
            }
        }
        let multiplicity = y
            .as_ref()
            .and_then(|yi| {
                roots_r
                    .iter()
                    .find(|(f, r, _)| overlaps(f, r, yi))
                    .map(|(_, _, m)| *m)
            })
            .unwrap_or(0);
        let [am, bm, gm] = frame_m;
        let _ = bm;
        let km = gyrostatic_moment(j, &am, &cross(&gm, &am), &gm, &options.k_beta);
        let residual = max_residual(j, self.a(), self.b(), &am, &gm, &km);
        Some(Orientation {
            branch: Branch::Circle,
            realises,
            y,
            x,
            multiplicity,
            alpha,
            beta,
            gamma,
            k,
            quaternion,
            residual,
        })
    }

    /// Certified counts (see [`Counts`]): the float filter
    /// ([`filtered_counts`](super::filtered_counts)) first, the exact path
    /// ([`Problem::counts_exact`]) whenever the filter declines. Both are proofs and give the
    /// same answer; the filter only changes the speed.
    pub fn counts(&self) -> Counts {
        self.counts_traced().0
    }

    /// [`Problem::counts`], together with the reason the float filter declined (`None` when
    /// the filter answered, `Some(reason)` when the exact path did).
    pub fn counts_traced(&self) -> (Counts, Option<super::FilterFailure>) {
        match super::filtered_counts(self) {
            Ok(c) => (c, None),
            Err(why) => (self.counts_exact(), Some(why)),
        }
    }

    /// Certified counts by exact arithmetic only (the filter off). For exactly unit inputs the
    /// orientation counts come from the circle method for `b` and for the mirror (complete in
    /// every branch); otherwise from the resultant pipeline with the sign of `a.beta` decided
    /// on enclosures.
    pub fn counts_exact(&self) -> Counts {
        // R over Z and its isolated real roots (`system::exact_counts`)
        let exact = super::system::exact_counts::ExactCounts::new(self);
        let real_roots = exact.real_roots();
        if self.is_exactly_unit() {
            let (nb, cont_b) = circle_count(self);
            let (nm, cont_m) = if self.b()[1] == 0u32 {
                (nb, cont_b)
            } else {
                circle_count(&self.mirror())
            };
            return Counts {
                real_roots,
                orientations_b: nb,
                orientations_mirror: nm,
                continuum: cont_b || cont_m,
            };
        }
        // not exactly unit: the sign of a.beta at every root of R decides the pointing; the
        // shortcut decides it without reconstructing orientations, else the full pipeline
        let (nb, nm) = exact.generic_orientation_counts(self).unwrap_or_else(|| {
            let list = self.generic_orientations(&SolveOptions {
                k_beta: Rational::from(0u32),
                bits: 64,
            });
            (
                list.iter()
                    .filter(|o| o.realises != Realises::Mirror)
                    .count(),
                list.iter().filter(|o| o.realises != Realises::B).count(),
            )
        });
        Counts {
            real_roots,
            orientations_b: nb,
            orientations_mirror: nm,
            continuum: false,
        }
    }

    /// Every isolated orientation realising `b` or its mirror, sorted by realised pointing
    /// then by `y`. The resultant pipeline supplies what it can; the circle method (exactly
    /// unit inputs) supplies the orientations the generic branch cannot represent. The second
    /// value flags a continuum of equilibria.
    pub fn orientations(&self, options: &SolveOptions) -> (Vec<Orientation>, bool) {
        let mut list = self.generic_orientations(options);
        let mut continuum = false;
        if self.is_exactly_unit() {
            let (cb, cont_b) = self.circle_orientations(options);
            let mirror = self.mirror();
            let (cm, cont_m) = if self.b()[1] == 0u32 {
                (Vec::new(), false)
            } else {
                mirror.circle_orientations(options)
            };
            continuum = cont_b || cont_m;
            let cm: Vec<Orientation> = cm
                .into_iter()
                .map(|mut o| {
                    o.realises = Realises::Mirror;
                    // residuals are against the original b: recompute a.beta sign independently
                    o
                })
                .collect();
            for c in cb.into_iter().chain(cm) {
                let known = list.iter().any(|g| same_orientation(g, &c));
                if !known {
                    list.push(c);
                }
            }
        }
        (list, continuum)
    }
}

/// The number of orientations on the circle of `problem` (real roots of the quartic on the
/// projective line), and whether the circle is a continuum.
fn circle_count(problem: &Problem) -> (usize, bool) {
    let Ok(circle) = Circle::new(problem) else {
        return (0, false);
    };
    if circle.is_continuum() {
        return (0, true);
    }
    let g = circle.quartic().to_primitive_zpoly();
    let finite = if g.degree().unwrap_or(0) > 0 {
        isolate(&g.squarefree_part()).len()
    } else {
        0
    };
    (finite + usize::from(circle.infinity_is_root()), false)
}

fn overlaps(_f: &ZPoly, r: &IsolatedRoot, y: &RationalInterval) -> bool {
    !(y.hi < r.lo || y.lo > r.hi)
}

fn intervals_meet(a: &RationalInterval, b: &RationalInterval) -> bool {
    !(a.hi < b.lo || b.hi < a.lo)
}

fn same_orientation(g: &Orientation, c: &Orientation) -> bool {
    let compatible =
        g.realises == c.realises || g.realises == Realises::Both || c.realises == Realises::Both;
    compatible
        && (0..3).all(|i| {
            intervals_meet(&g.alpha[i], &c.alpha[i]) && intervals_meet(&g.gamma[i], &c.gamma[i])
        })
}

fn factor_root_shared(factor: &ZPoly, root: &IsolatedRoot, s11z: &ZPoly) -> bool {
    // the root of `factor` in `root` is a root of s11 iff it is a root of gcd(factor, s11):
    // the gcd has a sign change (or a zero) on the closed isolating interval
    let g = factor.gcd(s11z);
    if g.degree().unwrap_or(0) == 0 {
        return false;
    }
    let (sl, sh) = (g.sign_at(&root.lo), g.sign_at(&root.hi));
    sh == 0 || sl * sh < 0 || (root.lo == root.hi && sl == 0)
}

#[allow(dead_code)]
fn dot_q(u: &Vec3, v: &Vec3) -> Rational {
    dot(u, v)
}
