//! The resultant branch (group 5): every real root `y*` of `R = Res_x(F1, F2)`, classified
//! exactly through the first subresultant, and the orientation(s) each root yields.

use super::super::frame::{
    cross, gyrostatic_moment, icross, idot, igyrostatic_moment, iquaternion, max_residual,
    round_out, round_out3, short_point, IVec3, Vec3,
};
use super::super::input::{Problem, Symmetry};
use super::super::roots_bridge::{isolate, try_refine, IsolatedRoot};
use super::super::system::ReducedSystem;
use super::{ipoint, Branch, Orientation, Realises, RootKind, RootOfR, SolveOptions};
use crate::exact::{Rational, RationalInterval};
use crate::poly::{QPoly, ZPoly};

/// The real roots of `R` with their multiplicities, as isolating intervals of the square-free
/// factors.
/// Doublings of the root precision the reconstruction of one root may use (from
/// [`SolveOptions::bits`]: 64 times the bits at the end).
const REFINEMENT_DOUBLINGS: usize = 6;

/// Why a root is [`RootKind::Undecided`]: the refinement budget ran out.
const UNDECIDED_BUDGET: &str =
    "the reconstruction did not decide every enclosure within 6 doublings of the precision";

/// Why a root is [`RootKind::Undecided`]: the isolating interval failed the refinement's check.
const UNDECIDED_REFINE: &str =
    "the root's isolating interval failed the exact sign check of its refinement";

/// Why a root is [`RootKind::Undecided`]: the sign of the discriminant was not decided.
const UNDECIDED_SIGN: &str =
    "the sign of the x-discriminant at the root was not decided by refinement";

/// The exact polynomials of the generic branch that the reconstruction of one root needs
/// ([`Problem::generic_root_context`]).
pub(crate) struct GenericRootContext {
    /// `R` as a primitive integer polynomial.
    rz: ZPoly,
    /// The leading coefficient of the first subresultant in `x`.
    s11: QPoly,
    /// Its constant coefficient.
    s10: QPoly,
}

fn real_roots_with_multiplicity(r: &ZPoly) -> Vec<(ZPoly, IsolatedRoot, usize)> {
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

pub(super) fn factor_root_shared(factor: &ZPoly, root: &IsolatedRoot, s11z: &ZPoly) -> bool {
    // the root of `factor` in `root` is a root of s11 iff it is a root of gcd(factor, s11):
    // the gcd has a sign change (or a zero) on the closed isolating interval
    let g = factor.gcd(s11z);
    if g.degree().unwrap_or(0) == 0 {
        return false;
    }
    let (sl, sh) = (g.sign_at(&root.lo), g.sign_at(&root.hi));
    sh == 0 || sl * sh < 0 || (root.lo == root.hi && sl == 0)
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
                    s10.eval_interval(yi)
                        .neg()
                        .div(&s11.eval_interval(yi))
                        .map(|x| vec![x])
                };
                kind = self.reconstruct_into(&factor, &root, mult, options, &x_of, &mut found);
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
                        qb.eval_interval(yi)
                            .neg()
                            .div(&qa.eval_interval(yi).scale(&Rational::from(2u32)))
                            .map(|x| vec![x])
                    };
                    kind = self.reconstruct_into(&factor, &root, mult, options, &x_of, &mut found);
                } else {
                    // the sign of disc at the root, decided by refinement: disc(y*) != 0 was
                    // proved by the gcd above, so the enclosures exclude 0 once narrow enough
                    let mut positive = None;
                    let mut bits = 32u64;
                    for _ in 0..REFINEMENT_DOUBLINGS + 3 {
                        let Ok(r) = try_refine(&factor, &root, bits) else {
                            break;
                        };
                        let v = disc.eval_interval(&RationalInterval::new(r.lo, r.hi));
                        if let Some(s) = v.sign() {
                            positive = Some(s > 0);
                            break;
                        }
                        bits *= 2;
                    }
                    if positive.is_none() {
                        kind = RootKind::Undecided(UNDECIDED_SIGN);
                    } else if positive == Some(true) {
                        let x_of = |yi: &RationalInterval| -> Option<Vec<RationalInterval>> {
                            let d = disc.eval_interval(yi);
                            if d.sign() != Some(1) {
                                return None;
                            }
                            let bits = 3 * options.bits;
                            let sq = d.sqrt(bits)?;
                            let two_a = qa.eval_interval(yi).scale(&Rational::from(2u32));
                            let mb = qb.eval_interval(yi).neg();
                            Some(vec![mb.sub(&sq).div(&two_a)?, mb.add(&sq).div(&two_a)?])
                        };
                        kind =
                            self.reconstruct_into(&factor, &root, mult, options, &x_of, &mut found);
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

    /// The exact polynomials [`Problem::generic_orientation_in`] needs, computed once per
    /// case: the primitive `R` and the first subresultant `(s11, s10)`.
    pub(crate) fn generic_root_context(&self) -> GenericRootContext {
        let (s11, s10) = self.system().first_subresultant();
        GenericRootContext {
            rz: self.resultant().to_primitive_zpoly(),
            s11,
            s10,
        }
    }

    /// The exact path's generic-branch orientation at the one root `y*` of `R` in `[lo, hi]`,
    /// reconstructed exactly as [`Problem::resultant_pipeline`] reconstructs it (the same
    /// refinement of `y*` to `options.bits` bits and beyond, the same `x* = -s10/s11`, the same
    /// enclosures), without isolating the other roots.
    ///
    /// Precondition (the caller's proof, here the float filter's): `[lo, hi]` holds exactly one
    /// root of `R`, a simple one. Checked here: `R` changes sign between `lo` and `hi` (so the
    /// interval holds a root) and `s11(y*) != 0` (the enclosure of `s11` excludes 0, so the
    /// first subresultant gives `x*`). `None` when a check fails or the reconstruction does not
    /// decide every enclosure within its budget; the caller then runs the whole exact path.
    pub(crate) fn generic_orientation_in(
        &self,
        ctx: &GenericRootContext,
        lo: &Rational,
        hi: &Rational,
        options: &SolveOptions,
    ) -> Option<Orientation> {
        if ctx.rz.sign_at(lo) * ctx.rz.sign_at(hi) >= 0 {
            return None;
        }
        let root = IsolatedRoot::proved(lo.clone(), hi.clone());
        let x_of = |yi: &RationalInterval| {
            ctx.s10
                .eval_interval(yi)
                .neg()
                .div(&ctx.s11.eval_interval(yi))
                .map(|x| vec![x])
        };
        let mut found = Vec::with_capacity(1);
        match self.reconstruct_into(&ctx.rz, &root, 1, options, &x_of, &mut found) {
            RootKind::Orientations(1) => found.pop(),
            _ => None,
        }
    }

    /// Refines the root until every candidate `x` enclosure and the reconstruction are
    /// decided (at most [`REFINEMENT_DOUBLINGS`] doublings of the precision), appends the
    /// orientations to `found` and says what the root is: `Orientations(n)`, or `Undecided`
    /// with the reason when the budget ran out or the refinement's precondition failed (an
    /// isolating interval that no longer isolates): never an empty list passed off as
    /// "no orientation".
    fn reconstruct_into(
        &self,
        factor: &ZPoly,
        root: &IsolatedRoot,
        mult: usize,
        options: &SolveOptions,
        x_of: &dyn Fn(&RationalInterval) -> Option<Vec<RationalInterval>>,
        found: &mut Vec<Orientation>,
    ) -> RootKind {
        let mut bits = options.bits;
        for _ in 0..REFINEMENT_DOUBLINGS {
            let Ok(r) = try_refine(factor, root, bits) else {
                return RootKind::Undecided(UNDECIDED_REFINE);
            };
            let yi = RationalInterval::new(r.lo.clone(), r.hi.clone());
            if let Some(xs) = x_of(&yi) {
                let built: Option<Vec<Orientation>> = xs
                    .iter()
                    .map(|xi| self.generic_at(&yi, xi, mult, bits, options))
                    .collect();
                if let Some(mut list) = built {
                    let n = list.len();
                    found.append(&mut list);
                    return RootKind::Orientations(n);
                }
            }
            bits *= 2;
        }
        RootKind::Undecided(UNDECIDED_BUDGET)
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
}
