//! The certified pipeline: counts and every orientation, by the resultant branch (primary) and
//! the circle method (complete for exactly unit inputs; the cross-check).

use super::circle::Circle;
use super::frame::{
    cross, dot, gyrostatic_moment, icross, idot, igyrostatic_moment, iquaternion, max_residual,
    round_out, round_out3, short_point, IVec3, Vec3,
};
use super::input::{Problem, Symmetry};
use super::roots_bridge::{isolate, refine, IsolatedRoot};
use super::system::ReducedSystem;
use crate::exact::traits::CheckedSqrt;
use crate::exact::{Rational, RationalInterval};
use crate::poly::{QPoly, ZPoly};

/// Which branch of the paper's system (3) an orientation belongs to, and (for group 5) which
/// algorithm produced it.
///
/// System (3) splits the solutions of equations (1) by `alpha3 = 0` or `gamma1 = 0`
/// (`docs/theory.md`, "Special branches"): every orientation with `alpha3 = 0` or
/// `gamma1 = 0` is axis-aligned in one of four ways (groups 1-4), all others form group 5,
/// the generic branch of the resultant. An orientation in two groups (`alpha = +-e2`,
/// `gamma = +-e3`, or `alpha = +-e1`, `gamma = +-e3`) carries the lower number. Membership is
/// always decided exactly (on the exact solution in `Q(sqrt d)`, or by a gcd with the
/// polynomial whose root the orientation is), never on a float.
///
/// Serde: the names of [`Branch::as_str`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Branch {
    /// Group 5, found by the resultant pipeline (`alpha3 != 0`, `gamma1 != 0`).
    Generic,
    /// Group 5 (in no special group), found only by the circle method: the resultant branch
    /// did not apply (`a_alpha = 0`, `a_gamma = 0`, `R = 0`) or could not represent the root.
    Circle,
    /// Group 1: `alpha = +-e2` (needs `+-a2 = a_alpha`), `gamma = (gamma1, 0, gamma3)`.
    Group1,
    /// Group 2: `alpha = +-e1` (needs `+-a1 = a_alpha`), `gamma = (0, gamma2, gamma3)`.
    Group2,
    /// Group 3: `gamma = +-e3` (needs `+-a3 = a_gamma`), `alpha = (alpha1, alpha2, 0)`.
    Group3,
    /// Group 4: `gamma = +-e2` (needs `+-a2 = a_gamma`), `alpha = (alpha1, 0, alpha3)` with
    /// `alpha3 != 0`.
    Group4,
}

impl Branch {
    /// `"generic"`, `"circle"`, `"group1"`, `"group2"`, `"group3"` or `"group4"` (the names of
    /// the `solve` JSON output).
    ///
    /// ```
    /// use resultant_toolkit::gyrostat::Branch;
    /// assert_eq!(Branch::Group3.as_str(), "group3");
    /// ```
    pub fn as_str(self) -> &'static str {
        match self {
            Branch::Generic => "generic",
            Branch::Circle => "circle",
            Branch::Group1 => "group1",
            Branch::Group2 => "group2",
            Branch::Group3 => "group3",
            Branch::Group4 => "group4",
        }
    }

    /// The special group (1-4) of a frame from the exact zero pattern of its components:
    /// `alpha_zero[i]` iff `alpha_{i+1} = 0`, `gamma_zero[i]` iff `gamma_{i+1} = 0`
    /// (for a unit frame). `None` for group 5.
    ///
    /// ```
    /// use resultant_toolkit::gyrostat::Branch;
    /// // alpha = e2, gamma = e3: in groups 1 and 3, labelled by the lower one
    /// assert_eq!(Branch::special_group([true, false, true], [true, true, false]), Some(Branch::Group1));
    /// // alpha = e3, gamma = e1: group 5 (the generic branch, x = y = 0)
    /// assert_eq!(Branch::special_group([true, true, false], [false, true, true]), None);
    /// ```
    pub fn special_group(alpha_zero: [bool; 3], gamma_zero: [bool; 3]) -> Option<Branch> {
        if alpha_zero[0] && alpha_zero[2] {
            Some(Branch::Group1)
        } else if alpha_zero[1] && alpha_zero[2] {
            Some(Branch::Group2)
        } else if gamma_zero[0] && gamma_zero[1] {
            Some(Branch::Group3)
        } else if gamma_zero[0] && gamma_zero[2] && !alpha_zero[2] {
            Some(Branch::Group4)
        } else {
            None
        }
    }

    /// `true` for groups 1-4.
    pub fn is_special(self) -> bool {
        matches!(
            self,
            Branch::Group1 | Branch::Group2 | Branch::Group3 | Branch::Group4
        )
    }

    /// A one-line description (the text output of `solve`).
    pub fn describe(self) -> &'static str {
        match self {
            Branch::Generic => "generic branch, resultant pipeline",
            Branch::Circle => "generic branch, found by the circle method",
            Branch::Group1 => "group 1 of system (3): alpha = +-e2",
            Branch::Group2 => "group 2 of system (3): alpha = +-e1",
            Branch::Group3 => "group 3 of system (3): gamma = +-e3",
            Branch::Group4 => "group 4 of system (3): gamma = +-e2, alpha3 != 0",
        }
    }
}

/// Which pointing an orientation realises: `a` along `b`, along the mirror
/// `b' = (a_alpha, -a_beta, a_gamma)`, or both (when `a_beta = 0`). Serde: the names of
/// [`Realises::as_str`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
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
/// eight equations at the rational representative point used for it (a short rational inside
/// the root enclosure, next to its midpoint). Intermediate enclosures are rounded outward to a
/// dyadic grid 32 bits finer than the root enclosure, which keeps them rigorous and their ends
/// short.
///
/// Serde: every enclosure as `{"lo", "hi"}` exact strings ([`RationalInterval`]), the enums by
/// name, the residual as an exact string.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Orientation {
    /// Its group in the paper's system (3) (`Group1`..`Group4`, decided exactly) or, for
    /// group 5, the algorithm that found it (`Generic`: the resultant pipeline; `Circle`:
    /// only the circle method).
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
    #[serde(with = "crate::exact::serde_rational")]
    pub residual: Rational,
}

/// Options of [`Problem::orientations`].
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SolveOptions {
    /// The free component `k.beta` of the gyrostatic moment (default 0).
    #[serde(with = "crate::exact::serde_rational")]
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

/// What a real root of `R` is. Serde (write only): `{"orientations": n}` or
/// `{"spurious": "reason"}`.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum RootKind {
    /// It yields this many orientations (1, or 2 where `F1`, `F2` are proportional).
    Orientations(usize),
    /// It yields no orientation, for the stated reason.
    Spurious(&'static str),
}

/// A real root of `R` and its exact classification.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub struct RootOfR {
    /// An isolating interval of the root (refined, rational ends).
    pub y: RationalInterval,
    /// Its multiplicity as a root of `R`.
    pub multiplicity: usize,
    /// What it yields.
    pub kind: RootKind,
}

/// Certified counts. Serde: the four fields by name.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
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

    /// `true` iff the resultant branch applies: a triaxial body ([`Symmetry::Triaxial`]: for
    /// equal moments `F1`, `F2` describe only part of the solutions), `a_alpha != 0` and
    /// `a_gamma != 0` (the paper divides by both) and `R` is not identically zero.
    pub fn resultant_branch_applies(&self) -> bool {
        self.symmetry() == Symmetry::Triaxial
            && self.b()[0] != 0u32
            && self.b()[2] != 0u32
            && !self.resultant().is_zero()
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
        // every intermediate enclosure is rounded outward to the grid 2^-prec (still
        // rigorous; keeps the rational ends short)
        let prec = bits + 32;
        let yi = &round_out(yi, prec);
        let xi = &round_out(xi, prec);
        let xy = round_out(&xi.mul(yi), prec);
        // gamma = gamma1 (1, y, -J21 x y), gamma1 = a_gamma / (a1 + a2 y - a3 J21 x y)
        let d1 = ipoint(&a1)
            .add(&yi.scale(&a2))
            .sub(&xy.scale(&(&a3 * &j21)));
        let g1 = round_out(&ipoint(&ag).div(&d1)?, prec);
        let gamma: IVec3 = round_out3(
            &[g1.clone(), g1.mul(yi), g1.mul(&xy).scale(&-j21.clone())],
            prec,
        );
        // alpha = alpha3 (-J32 x y, x, 1), alpha3 = a_alpha / (a3 + a2 x - a1 J32 x y)
        let d2 = ipoint(&a3)
            .add(&xi.scale(&a2))
            .sub(&xy.scale(&(&a1 * &j32)));
        let al3 = round_out(&ipoint(&aa).div(&d2)?, prec);
        let alpha: IVec3 = round_out3(
            &[al3.mul(&xy).scale(&-j32.clone()), al3.mul(xi), al3.clone()],
            prec,
        );
        let beta = round_out3(&icross(&gamma, &alpha), prec);
        let a_vec = self.a().clone().map(|c| ipoint(&c));
        let realises = realises_from_sign(self, &idot(&a_vec, &beta))?;
        let j = self.moments();
        let k = round_out3(
            &igyrostatic_moment(j, &alpha, &beta, &gamma, &options.k_beta),
            prec,
        );
        let quaternion = iquaternion(&alpha, &beta, &gamma, bits + 8)?;
        // representative point: short rationals near the midpoints of the y and x enclosures
        let ym = short_point(yi, prec);
        let xm = short_point(xi, prec);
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
        // a symmetric body has no R (its orientations report multiplicity 0)
        let rz = if self.symmetry() == Symmetry::Triaxial {
            self.resultant().to_primitive_zpoly()
        } else {
            ZPoly::zero()
        };
        let roots_r = if rz.is_zero() {
            Vec::new()
        } else {
            rz.squarefree_decomposition()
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
        roots_r: &[ZPoly],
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
                let prec = bits + 32;
                let fi = nums.clone().map(|n| {
                    n.map(|c| round_out(&ieval(&c, &ti).div(&den).expect("1+t^2 > 0"), prec))
                });
                (fi, circle.frame_at(&short_point(&ti, prec)))
            }
        };
        let frame_i_ref = [frame_i[0].clone(), frame_i[1].clone(), frame_i[2].clone()];
        let [alpha, beta, gamma] = frame_i;
        let k = round_out3(
            &igyrostatic_moment(j, &alpha, &beta, &gamma, &options.k_beta),
            bits + 32,
        );
        let quaternion = iquaternion(&alpha, &beta, &gamma, bits + 8)?;
        // the zero pattern of the frame, decided exactly: a component vanishes at the root t
        // of the square-free quartic iff its numerator shares that root (a gcd), at
        // t = infinity iff the exact rational component is 0
        let zero_at = |col: usize, i: usize| -> bool {
            match t {
                None => frame_m[col][i] == 0u32,
                // an enclosure that excludes 0 decides at once
                Some(_) if frame_i_ref[col][i].sign().is_some_and(|s| s != 0) => false,
                Some((g, root)) => {
                    let n = &circle.numerators_ref()[col][i];
                    n.is_zero() || factor_root_shared(g, root, &n.to_primitive_zpoly())
                }
            }
        };
        let alpha_zero = [0, 1, 2].map(|i| zero_at(0, i));
        let gamma_zero = [0, 1, 2].map(|i| zero_at(2, i));
        // a symmetric body's orientations have exact zeros (alpha_s = 0 or gamma_s = 0, and
        // beta_s = +-1 where both): print them as 0, as the triaxial special groups do
        let (alpha, beta, gamma) = if self.symmetry() == Symmetry::Triaxial {
            (alpha, beta, gamma)
        } else {
            let exact = |col: usize, v: IVec3| -> IVec3 {
                let mut v = v;
                for (i, c) in v.iter_mut().enumerate() {
                    if zero_at(col, i) {
                        *c = ipoint(&Rational::from(0u32));
                    }
                }
                v
            };
            (exact(0, alpha), exact(1, beta), exact(2, gamma))
        };
        // groups 1-4 are the triaxial body's special branches: a symmetric body's orientations
        // are all `circle`
        let branch = if self.symmetry() == Symmetry::Triaxial {
            Branch::special_group(alpha_zero, gamma_zero).unwrap_or(Branch::Circle)
        } else {
            Branch::Circle
        };
        // y = gamma2/gamma1 and x = alpha2/alpha3 where the denominator is not exactly 0 (an
        // enclosure that still contains 0 asks for more bits)
        let ratio = |num: &RationalInterval, den: &RationalInterval, zero: bool| {
            if zero {
                Ok(None)
            } else {
                num.div(den)
                    .map(|v| Some(round_out(&v, bits + 32)))
                    .ok_or(())
            }
        };
        let y = ratio(&gamma[1], &gamma[0], gamma_zero[0]).ok()?;
        let x = ratio(&alpha[1], &alpha[2], alpha_zero[2]).ok()?;
        // the multiplicity of y as a root of R, exactly: y(t) = N_gamma2(t)/N_gamma1(t) is a
        // root of the square-free factor f (degree m) iff t is a root of
        // N_gamma1^m f(N_gamma2/N_gamma1)
        let is_root_of = |f: &ZPoly| -> bool {
            let m = f.degree().unwrap_or(0);
            if m == 0 {
                return false;
            }
            match t {
                None => f.sign_at(&(&frame_m[2][1] / &frame_m[2][0])) == 0,
                Some((g, root)) => {
                    let nums = circle.numerators_ref();
                    let (n1, n2) = (&nums[2][0], &nums[2][1]);
                    let fq = f.to_qpoly();
                    let mut h = QPoly::zero();
                    for k in 0..=m {
                        let c = fq.coeff(k);
                        if c != 0u32 {
                            h = h.add(&n2.pow(k as u32).mul(&n1.pow((m - k) as u32)).scale(&c));
                        }
                    }
                    h.is_zero() || factor_root_shared(g, root, &h.to_primitive_zpoly())
                }
            }
        };
        let nonconstant: Vec<usize> = (0..roots_r.len())
            .filter(|&i| roots_r[i].degree().unwrap_or(0) > 0)
            .collect();
        let multiplicity = if y.is_none() {
            0
        } else if x.is_some() && nonconstant.len() == 1 {
            // alpha3 != 0 and gamma1 != 0: (x, y) is a common root of F1 and F2, so R(y) = 0,
            // (F1, F2 hold for every orientation with finite x, y, even if a_alpha or a_gamma is
            // 0), and R has a single square-free factor: y is its root
            nonconstant[0] + 1
        } else {
            roots_r.iter().position(is_root_of).map_or(0, |i| i + 1)
        };
        let [am, bm, gm] = frame_m;
        let _ = bm;
        let km = gyrostatic_moment(j, &am, &cross(&gm, &am), &gm, &options.k_beta);
        let residual = max_residual(j, self.a(), self.b(), &am, &gm, &km);
        Some(Orientation {
            branch,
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
    ///
    /// Cost: a few microseconds when the filter answers (`cargo bench --bench filter`; about
    /// 5 us per line of `count --batch` on `float53` inputs, parsing included); the exact path
    /// (resultant, square-free part, exact root isolation, signs at the roots) is tens to
    /// hundreds of microseconds for short rationals. Errors and panics: none for a validated
    /// [`Problem`].
    ///
    /// # Examples
    ///
    /// ```
    /// use resultant_toolkit::gyrostat::{InputOptions, Problem};
    /// let p = Problem::from_numbers(["1", "2", "3"].map(Into::into), ["2/7", "3/7", "6/7"].map(Into::into),
    ///     ["1/9", "4/9", "8/9"].map(Into::into), InputOptions::default()).unwrap();
    /// let c = p.counts();
    /// assert_eq!((c.real_roots, c.orientations_b, c.orientations_mirror), (Some(4), 2, 2));
    /// assert_eq!(c, p.counts_exact());
    /// ```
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
        if self.symmetry() != Symmetry::Triaxial {
            // equal moments: no R (`real_roots: None`); the input is exactly unit (validated)
            // and the circle method is complete (docs/theory.md, "Symmetric bodies")
            let (nb, cont_b) = circle_count(self);
            let (nm, cont_m) = if self.b()[1] == 0u32 {
                (nb, cont_b)
            } else {
                circle_count(&self.mirror())
            };
            return Counts {
                real_roots: None,
                orientations_b: nb,
                orientations_mirror: nm,
                continuum: cont_b || cont_m,
            };
        }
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
        // shortcut decides it without reconstructing orientations, else the full pipeline;
        // the special groups 1-4 (alpha3 = 0 or gamma1 = 0) are solved directly
        let opts = SolveOptions {
            k_beta: Rational::from(0u32),
            bits: 64,
        };
        let (mut nb, mut nm) = exact.generic_orientation_counts(self).unwrap_or_else(|| {
            let list = self.generic_orientations(&opts);
            (
                list.iter()
                    .filter(|o| o.realises != Realises::Mirror)
                    .count(),
                list.iter().filter(|o| o.realises != Realises::B).count(),
            )
        });
        for o in self.special_orientations(&opts).0 {
            nb += usize::from(o.realises != Realises::Mirror);
            nm += usize::from(o.realises != Realises::B);
        }
        Counts {
            real_roots,
            orientations_b: nb,
            orientations_mirror: nm,
            continuum: false,
        }
    }

    /// Every isolated orientation realising `b` or its mirror: first those of the resultant
    /// pipeline (group 5, [`Branch::Generic`], by increasing `y`), then those of the special
    /// groups 1-4 ([`Problem::special_orientations`], solved exactly), then (exactly unit
    /// inputs) the circle-method orientations found by neither ([`Branch::Circle`], or a
    /// group label if the exact test on the circle puts them in one). The second value flags
    /// a continuum of equilibria.
    pub fn orientations(&self, options: &SolveOptions) -> (Vec<Orientation>, bool) {
        let (list, continuum, _) = self.orientations_and_roots(options);
        (list, continuum)
    }

    /// [`Problem::orientations`], together with the real roots of `R` as the resultant
    /// pipeline classified them ([`Problem::resultant_pipeline`]), from one pass.
    pub fn orientations_and_roots(
        &self,
        options: &SolveOptions,
    ) -> (Vec<Orientation>, bool, Vec<RootOfR>) {
        let (mut list, roots) = self.resultant_pipeline(options);
        // groups 1-4 have alpha3 = 0 or gamma1 = 0: never among the generic ones
        let (mut special, mut continuum) = self.special_orientations(options);
        list.append(&mut special);
        if self.is_exactly_unit() {
            let (cb, cont_b) = self.circle_orientations(options);
            let mirror = self.mirror();
            let (cm, cont_m) = if self.b()[1] == 0u32 {
                (Vec::new(), false)
            } else {
                mirror.circle_orientations(options)
            };
            continuum = continuum || cont_b || cont_m;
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
        (list, continuum, roots)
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

/// An element `r + t sqrt(d)` of `Q(sqrt d)` for a fixed rational `d >= 0` that is either not
/// a perfect square or (then `t = 0` throughout) irrelevant: exact arithmetic and exact signs.
#[derive(Debug, Clone, PartialEq)]
struct QSqrt {
    r: Rational,
    t: Rational,
}

impl QSqrt {
    fn rat(r: Rational) -> QSqrt {
        QSqrt {
            r,
            t: Rational::from(0u32),
        }
    }
    fn zero() -> QSqrt {
        QSqrt::rat(Rational::from(0u32))
    }
    fn add(&self, o: &QSqrt) -> QSqrt {
        QSqrt {
            r: &self.r + &o.r,
            t: &self.t + &o.t,
        }
    }
    fn sub(&self, o: &QSqrt) -> QSqrt {
        QSqrt {
            r: &self.r - &o.r,
            t: &self.t - &o.t,
        }
    }
    fn mul(&self, o: &QSqrt, d: &Rational) -> QSqrt {
        QSqrt {
            r: &self.r * &o.r + &self.t * &o.t * d,
            t: &self.r * &o.t + &self.t * &o.r,
        }
    }
    fn scale(&self, c: &Rational) -> QSqrt {
        QSqrt {
            r: &self.r * c,
            t: &self.t * c,
        }
    }
    /// Exact: `sqrt d` is irrational whenever some `t != 0`, so `r + t sqrt d = 0` iff both are 0.
    fn is_zero(&self) -> bool {
        self.r == 0u32 && self.t == 0u32
    }
    /// The exact sign of `r + t sqrt d` (`d >= 0`).
    fn sign(&self, d: &Rational) -> i32 {
        let sr = sgn(&self.r);
        let st = if *d == 0u32 { 0 } else { sgn(&self.t) };
        if st == 0 {
            return sr;
        }
        if sr == 0 || sr == st {
            return st;
        }
        // opposite signs: compare r^2 with t^2 d
        let lhs = &self.r * &self.r;
        let rhs = &self.t * &self.t * d;
        match lhs.cmp(&rhs) {
            std::cmp::Ordering::Greater => sr,
            std::cmp::Ordering::Less => st,
            std::cmp::Ordering::Equal => 0,
        }
    }
    /// `self / o` (`o != 0`), through the conjugate: exact.
    fn div(&self, o: &QSqrt, d: &Rational) -> QSqrt {
        let norm = &o.r * &o.r - &o.t * &o.t * d;
        let conj = QSqrt {
            r: o.r.clone(),
            t: -o.t.clone(),
        };
        self.mul(&conj, d).scale(&(Rational::from(1u32) / norm))
    }
    /// An enclosure, given an enclosure `sq` of `sqrt d`.
    fn enclose(&self, sq: &RationalInterval) -> RationalInterval {
        if self.t == 0u32 {
            return ipoint(&self.r);
        }
        ipoint(&self.r).add(&sq.scale(&self.t))
    }
    /// The value at an approximation `s` of `sqrt d`.
    fn approx(&self, s: &Rational) -> Rational {
        &self.r + &self.t * s
    }
}

fn sgn(q: &Rational) -> i32 {
    match q.partial_cmp(&0u32) {
        Some(std::cmp::Ordering::Greater) => 1,
        Some(std::cmp::Ordering::Less) => -1,
        _ => 0,
    }
}

type QVec = [QSqrt; 3];

fn qcross(u: &QVec, v: &QVec, d: &Rational) -> QVec {
    [
        u[1].mul(&v[2], d).sub(&u[2].mul(&v[1], d)),
        u[2].mul(&v[0], d).sub(&u[0].mul(&v[2], d)),
        u[0].mul(&v[1], d).sub(&u[1].mul(&v[0], d)),
    ]
}

fn qdot(u: &QVec, v: &QVec, d: &Rational) -> QSqrt {
    u[0].mul(&v[0], d)
        .add(&u[1].mul(&v[1], d))
        .add(&u[2].mul(&v[2], d))
}

fn qjdot(j: &Vec3, u: &QVec, v: &QVec, d: &Rational) -> QSqrt {
    u[0].mul(&v[0], d)
        .scale(&j[0])
        .add(&u[1].mul(&v[1], d).scale(&j[1]))
        .add(&u[2].mul(&v[2], d).scale(&j[2]))
}

/// The special groups of system (3), one row each: (label, the fixed vector is `alpha`?,
/// the axis it lies along, the two coordinates of the plane of the other vector).
const GROUPS: [(Branch, bool, usize, [usize; 2]); 4] = [
    (Branch::Group1, true, 1, [0, 2]),
    (Branch::Group2, true, 0, [1, 2]),
    (Branch::Group3, false, 2, [0, 1]),
    (Branch::Group4, false, 1, [0, 2]),
];

impl Problem {
    /// The orientations of the special groups 1-4 of the paper's system (3), solved directly
    /// and exactly (Statements 1-2), for any input (exactly unit or not). The second value is
    /// `true` if some group is a continuum (e.g. `a = +-e2`, `a_alpha = +-1`, `a_gamma = 0`:
    /// every `gamma` in the `e1`-`e3` plane).
    ///
    /// Derivation (`docs/theory.md`): with `alpha3 = 0` the conditions `alpha.gamma = 0` and
    /// `alpha.J.gamma = 0` force `alpha1 gamma1 = alpha2 gamma2 = 0` (because `J1 != J2`), and
    /// with `gamma1 = 0`, `alpha3 != 0` they force `gamma = +-e2`, `alpha2 = 0`. So:
    /// group 1 `alpha = s e2` (`s a2 = a_alpha`), group 2 `alpha = s e1` (`s a1 = a_alpha`),
    /// group 3 `gamma = s e3` (`s a3 = a_gamma`), group 4 `gamma = s e2` (`s a2 = a_gamma`),
    /// `s = +-1`, each tested exactly on the input. The other vector `w` lies in the
    /// coordinate plane orthogonal to the axis, with `p w_u + q w_v = c` (`c = a_gamma` or
    /// `a_alpha`) and `w_u^2 + w_v^2 = 1`: with `n = p^2 + q^2` and `d = n - c^2`, the
    /// solutions are `w = (c (p, q) +- sqrt(d) (-q, p)) / n` -- none if `d < 0`, one if
    /// `d = 0`, two if `d > 0`. They are computed exactly in `Q(sqrt d)`, so the group of each
    /// solution (an orientation in two groups is produced once, by the lower group), the sign
    /// of `a.beta` (which pointing it realises) and the multiplicity of `y` as a root of `R`
    /// (a gcd with the minimal polynomial of `y`) are exact decisions. The enclosures come from
    /// an enclosure of `sqrt d` of width `2^-bits`.
    ///
    /// ```
    /// use resultant_toolkit::gyrostat::{Branch, Problem, SolveOptions};
    /// use resultant_toolkit::exact::parse_number;
    /// let q = |s: &str| parse_number(s).unwrap();
    /// // a2 = a_alpha = 3/7: group 1 (alpha = e2)
    /// let p = Problem::new(["1", "2", "3"].map(q), ["2/7", "3/7", "6/7"].map(q),
    ///     ["3/7", "6/7", "2/7"].map(q)).unwrap();
    /// let (list, continuum) = p.special_orientations(&SolveOptions::default());
    /// assert!(!continuum);
    /// assert!(list.iter().all(|o| o.branch == Branch::Group1));
    /// assert_eq!(list.len(), 2);
    /// ```
    pub fn special_orientations(&self, options: &SolveOptions) -> (Vec<Orientation>, bool) {
        if self.symmetry() != Symmetry::Triaxial {
            // the groups' derivation needs J1 != J2 != J3; a symmetric body is solved by the
            // circle method alone (`Problem::circle_orientations`)
            return (Vec::new(), false);
        }
        let a = self.a().clone();
        let [aa, _, ag] = self.b().clone();
        let mut out = Vec::new();
        let mut continuum = false;
        for (label, fixed_alpha, axis, plane) in GROUPS {
            let target = if fixed_alpha { &aa } else { &ag };
            let c = if fixed_alpha { &ag } else { &aa };
            for s in [1i64, -1] {
                if &a[axis] * Rational::from(s) != *target {
                    continue;
                }
                let (p, q) = (&a[plane[0]], &a[plane[1]]);
                let n = p * p + q * q;
                if n == 0u32 {
                    if *c == 0u32 {
                        continuum = true;
                    }
                    continue;
                }
                let d = &n - c * c;
                if d < 0u32 {
                    continue;
                }
                // the solutions w = (c (p, q) + sigma sqrt(d) (-q, p)) / n, sigma = +-1
                let (d_field, sols): (Rational, Vec<[QSqrt; 2]>) = {
                    let base = [QSqrt::rat(c * p / &n), QSqrt::rat(c * q / &n)];
                    if d == 0u32 {
                        (Rational::from(0u32), vec![base])
                    } else if let Some(root) = CheckedSqrt::checked_sqrt(&d) {
                        let off = [-(q * &root) / &n, p * &root / &n];
                        let mk = |sg: i64| {
                            [
                                QSqrt::rat(&base[0].r + Rational::from(sg) * &off[0]),
                                QSqrt::rat(&base[1].r + Rational::from(sg) * &off[1]),
                            ]
                        };
                        (Rational::from(0u32), vec![mk(-1), mk(1)])
                    } else {
                        let mk = |sg: i64| {
                            [
                                QSqrt {
                                    r: base[0].r.clone(),
                                    t: -(Rational::from(sg) * q) / &n,
                                },
                                QSqrt {
                                    r: base[1].r.clone(),
                                    t: Rational::from(sg) * p / &n,
                                },
                            ]
                        };
                        (d.clone(), vec![mk(-1), mk(1)])
                    }
                };
                for w in sols {
                    let mut fixed = [QSqrt::zero(), QSqrt::zero(), QSqrt::zero()];
                    fixed[axis] = QSqrt::rat(Rational::from(s));
                    let mut other = [QSqrt::zero(), QSqrt::zero(), QSqrt::zero()];
                    other[plane[0]] = w[0].clone();
                    other[plane[1]] = w[1].clone();
                    let (alpha, gamma) = if fixed_alpha {
                        (fixed, other)
                    } else {
                        (other, fixed)
                    };
                    let zeros = |v: &QVec| [v[0].is_zero(), v[1].is_zero(), v[2].is_zero()];
                    if Branch::special_group(zeros(&alpha), zeros(&gamma)) != Some(label) {
                        // in a lower group (produced there), or (group 4 with alpha3 = 0) in group 2
                        continue;
                    }
                    if let Some(o) = self.special_at(label, &alpha, &gamma, &d_field, options) {
                        out.push(o);
                    }
                }
            }
        }
        (out, continuum)
    }

    fn special_at(
        &self,
        label: Branch,
        alpha: &QVec,
        gamma: &QVec,
        d: &Rational,
        options: &SolveOptions,
    ) -> Option<Orientation> {
        let j = self.moments();
        let beta = qcross(gamma, alpha, d);
        let a_q = self.a().clone().map(QSqrt::rat);
        let a_beta = qdot(&a_q, &beta, d).sign(d);
        let sb = sgn(&self.b()[1]);
        let realises = if sb == 0 {
            Realises::Both
        } else if a_beta == sb {
            Realises::B
        } else if a_beta == -sb {
            Realises::Mirror
        } else {
            // a.beta = 0 != a_beta: possible only for inputs that are not exactly unit; the
            // frame realises neither pointing
            return None;
        };
        let ka = qjdot(j, alpha, &beta, d).scale(&Rational::from(-1));
        let kg = qjdot(j, gamma, &beta, d).scale(&Rational::from(-4));
        let k: QVec = [0, 1, 2].map(|i| {
            ka.mul(&alpha[i], d)
                .add(&beta[i].scale(&options.k_beta))
                .add(&kg.mul(&gamma[i], d))
        });
        let bits = options.bits;
        let prec = bits + 32;
        let sq = if *d == 0u32 {
            ipoint(&Rational::from(0u32))
        } else {
            ipoint(d).sqrt(prec)?
        };
        let enc = |v: &QVec| {
            round_out3(
                &[v[0].enclose(&sq), v[1].enclose(&sq), v[2].enclose(&sq)],
                prec,
            )
        };
        let (ia, ib, ig, ik) = (enc(alpha), enc(&beta), enc(gamma), enc(&k));
        let quaternion = iquaternion(&ia, &ib, &ig, bits + 8)?;
        let ratio = |num: &QSqrt, den: &QSqrt| -> Option<QSqrt> {
            (!den.is_zero()).then(|| num.div(den, d))
        };
        let yq = ratio(&gamma[1], &gamma[0]);
        let xq = ratio(&alpha[1], &alpha[2]);
        let multiplicity = yq.as_ref().map_or(0, |y| self.multiplicity_in_r(y, d));
        let s_pt = short_point(&sq, prec);
        let ap =
            |v: &QVec| -> Vec3 { [v[0].approx(&s_pt), v[1].approx(&s_pt), v[2].approx(&s_pt)] };
        let (am, gm) = (ap(alpha), ap(gamma));
        let km = gyrostatic_moment(j, &am, &cross(&gm, &am), &gm, &options.k_beta);
        let residual = max_residual(j, self.a(), self.b(), &am, &gm, &km);
        Some(Orientation {
            branch: label,
            realises,
            y: yq.map(|y| round_out(&y.enclose(&sq), prec)),
            x: xq.map(|x| round_out(&x.enclose(&sq), prec)),
            multiplicity,
            alpha: ia,
            beta: ib,
            gamma: ig,
            k: ik,
            quaternion,
            residual,
        })
    }

    /// The multiplicity of `y = r + t sqrt(d)` as a root of `R` (0 if it is not a root, or if
    /// the resultant branch does not apply), exactly: a rational `y` is substituted into the
    /// square-free factors; an irrational one is a root of a factor iff its minimal polynomial
    /// `(Y - r)^2 - t^2 d` divides it (a gcd).
    fn multiplicity_in_r(&self, y: &QSqrt, d: &Rational) -> usize {
        if !self.resultant_branch_applies() {
            return 0;
        }
        let rz = self.resultant().to_primitive_zpoly();
        let minimal = if y.t == 0u32 || *d == 0u32 {
            None
        } else {
            Some(
                QPoly::new(vec![
                    &y.r * &y.r - &y.t * &y.t * d,
                    Rational::from(-2) * &y.r,
                    Rational::from(1u32),
                ])
                .to_primitive_zpoly(),
            )
        };
        for (i, factor) in rz.squarefree_decomposition().into_iter().enumerate() {
            if factor.degree().unwrap_or(0) == 0 {
                continue;
            }
            let hit = match &minimal {
                None => factor.sign_at(&y.r) == 0,
                Some(m) => factor.gcd(m).degree().unwrap_or(0) > 0,
            };
            if hit {
                return i + 1;
            }
        }
        0
    }
}
