//! The exact counts of [`Problem::counts`] without reconstructing orientations.
//!
//! `R` is built over `Z` ([`IntegerSystem`]), its distinct real roots are isolated by
//! Descartes/VCA, and, for inputs that are not exactly unit (where the counts come from the
//! resultant branch), the pointing realised at each root is decided by the sign of `a.beta`
//! alone, on an `f64` interval enclosure over the isolating interval:
//!
//! with `gamma = g1 u`, `u = (1, y, -J21 x y)`, `g1 = a_gamma / d1`,
//! `d1 = a1 + a2 y - a3 J21 x y`, and `alpha = al3 v`, `v = (-J32 x y, x, 1)`,
//! `al3 = a_alpha / d2`, `d2 = a3 + a2 x - a1 J32 x y`,
//!
//! ```text
//! a.beta = det[a; gamma; alpha] = (a_gamma a_alpha / (d1 d2)) det[a; u; v],
//! det[a; u; v] = a1 (y + J21 x^2 y) - a2 (1 - J21 J32 x^2 y^2) + a3 (x + J32 x y^2),
//! ```
//!
//! so `sign(a.beta) = sign(a_gamma) sign(a_alpha) sign(d1) sign(d2) sign(det)`, each factor
//! enclosed with `x = -s10(y)/s11(y)` (first subresultant) for `y` in the isolating interval.
//! At a genuine root the factors are nonzero (`d1^2 = a_gamma^2 (1 + y^2 + (J21 x y)^2) > 0`
//! from `F1 = 0`, likewise `d2`, and `(a.beta)^2 = |a|^2 - a_alpha^2 - a_gamma^2` on any
//! orthonormal frame with `a.alpha = a_alpha`, `a.gamma = a_gamma`), so refining the interval
//! decides them unless `|a|^2 - a_alpha^2 - a_gamma^2` is 0 or tiny.
//!
//! The shortcut applies when `R` is proved square-free and coprime to `s11` (modulo
//! `2^61 - 1`, `poly::modular`): then every real root of `R` has `s11(y*) != 0` and yields
//! exactly one orientation, which is what the resultant pipeline
//! ([`Problem::resultant_pipeline`]) finds. In every other case (a multiple root, a common
//! root with `s11`, a sign the enclosures do not decide at 50 relative bits) the caller runs
//! the full pipeline, so the counts are always the exact ones.

use super::IntegerSystem;
use crate::exact::Rational;
use crate::gyrostat::input::Problem;
use crate::interval::Interval;
use crate::poly::coprime_mod_test;
use crate::poly::ZPoly;
use crate::roots::{
    float_enclosure, isolate_if_squarefree, isolate_real_roots, FloatPoly, IsolationMethod,
    RootInterval,
};

/// `R` over `Z`, its isolated real roots, and what the counts need.
pub(crate) struct ExactCounts {
    /// `D^8 s^4 R` divided by its common power of two (a positive multiple of `R`).
    rz: ZPoly,
    /// `s11` in `X = x / s` (a positive multiple of `A1 B2 - A2 B1` in `x`).
    s11: ZPoly,
    /// Whether the resultant branch applies (`a_alpha != 0`, `a_gamma != 0`, `R != 0`).
    applies: bool,
    /// Whether `rz` was proved square-free (then `cells` are its roots' isolating intervals).
    squarefree: bool,
    /// The isolating intervals of the distinct real roots of `R` (if it applies).
    cells: Vec<RootInterval>,
}

impl ExactCounts {
    /// Builds `R` fraction-free and isolates its real roots.
    pub(crate) fn new(p: &Problem) -> ExactCounts {
        let sys = IntegerSystem::new(p);
        let (mut rz, s11) = sys.resultant_and_s11();
        // strip the common power of two (cheap; any positive multiple has the same roots)
        if let Some(t) = rz
            .coeffs()
            .iter()
            .filter(|c| **c != 0)
            .map(|c| c.unsigned_abs_ref().trailing_zeros().unwrap_or(0))
            .min()
        {
            if t > 0 {
                rz = ZPoly::new(rz.coeffs().iter().map(|c| c >> t).collect());
            }
        }
        let applies = p.b()[0] != 0u32 && p.b()[2] != 0u32 && !rz.is_zero();
        let mut squarefree = false;
        let cells = if applies && rz.degree().unwrap_or(0) > 0 {
            match isolate_if_squarefree(&rz) {
                Some(c) => {
                    squarefree = true;
                    c
                }
                None => {
                    isolate_real_roots(&rz, IsolationMethod::Descartes).expect("nonzero polynomial")
                }
            }
        } else {
            Vec::new()
        };
        ExactCounts {
            rz,
            s11,
            applies,
            squarefree,
            cells,
        }
    }

    /// The number of distinct real roots of `R`; `None` where [`crate::gyrostat::Counts`]
    /// says so (the branch does not apply).
    pub(crate) fn real_roots(&self) -> Option<usize> {
        self.applies.then_some(self.cells.len())
    }

    /// `(orientations for b, orientations for the mirror)` found by the resultant branch, or
    /// `None` if the shortcut does not apply or does not decide (see the module documentation).
    pub(crate) fn generic_orientation_counts(&self, p: &Problem) -> Option<(usize, usize)> {
        if !self.applies {
            return Some((0, 0));
        }
        if self.cells.is_empty() {
            return Some((0, 0));
        }
        if !self.squarefree || !coprime_mod_test(&self.rz, &self.s11) {
            return None;
        }
        let sb = p.b()[1].clone();
        if sb == 0u32 {
            // b is its own mirror: every orientation realises both
            return Some((self.cells.len(), self.cells.len()));
        }
        let target = if sb > 0u32 { 1 } else { -1 };
        let par = Params::new(p);
        let fp = FloatPoly::new(self.rz.coeffs());
        let (mut nb, mut nm) = (0, 0);
        for cell in &self.cells {
            let s = sign_at_root(&par, &self.rz, &fp, cell)?;
            if s == target {
                nb += 1;
            } else {
                nm += 1;
            }
        }
        Some((nb, nm))
    }
}

/// The parameters as tight `f64` enclosures.
struct Params {
    a: [Interval; 3],
    aa: Interval,
    ag: Interval,
    j21: Interval,
    j32: Interval,
    /// `sign(a_alpha a_gamma)`.
    s_aa_ag: i8,
}

impl Params {
    fn new(p: &Problem) -> Params {
        let iv = Interval::from_rational;
        let [aa, _, ag] = p.b();
        let sgn = |q: &Rational| if *q > 0u32 { 1i8 } else { -1 };
        Params {
            a: p.a().clone().map(|c| iv(&c)),
            aa: iv(aa),
            ag: iv(ag),
            j21: iv(&p.j21()),
            j32: iv(&p.j32()),
            s_aa_ag: sgn(aa) * sgn(ag),
        }
    }
}

/// An enclosure of the dyadic cell (outward rounded).
pub(crate) fn cell_interval(cell: &RootInterval) -> Interval {
    Interval {
        lo: Interval::from_rational(&cell.lo()).lo,
        hi: Interval::from_rational(&cell.hi()).hi,
    }
}

/// The sign of `a.beta` at the root in `y` (every factor decided), or `None`.
fn a_beta_sign(par: &Params, y: Interval) -> Option<i8> {
    let [a1, a2, a3] = par.a;
    let (aa, ag, j21, j32) = (par.aa, par.ag, par.j21, par.j32);
    let two = Interval::point(2.0);
    let y2 = y.sqr();
    let (aa2, ag2) = (aa.sqr(), ag.sqr());
    let (a1s, a2s, a3s) = (a1.sqr(), a2.sqr(), a3.sqr());
    let f1a = j21.sqr() * (ag2 - a3s) * y2;
    let f1b = two * a3 * j21 * (a1 * y + a2 * y2);
    let f1c = (ag2 - a1s) - two * a1 * a2 * y + (ag2 - a2s) * y2;
    let f2a = (aa2 - a2s) + two * a1 * a2 * j32 * y + (aa2 - a1s) * j32.sqr() * y2;
    let f2b = two * a3 * (a1 * j32 * y - a2);
    let f2c = aa2 - a3s;
    let s11 = f1a * f2b - f2a * f1b;
    let s10 = f1a * f2c - f2a * f1c;
    s11.sign().filter(|s| *s != 0)?;
    let x = -(s10 / s11);
    let xy = x * y;
    let x2 = x.sqr();
    let d1 = a1 + a2 * y - a3 * j21 * xy;
    let d2 = a3 + a2 * x - a1 * j32 * xy;
    let det = a1 * (y + j21 * x2 * y) - a2 * (Interval::point(1.0) - j21 * j32 * x2 * y2)
        + a3 * (x + j32 * x * y2);
    let mut s = par.s_aa_ag;
    for f in [d1, d2, det] {
        match f.sign() {
            Some(v) if v != 0 => s *= v,
            _ => return None,
        }
    }
    Some(s)
}

/// The sign of `a.beta` at the root of the square-free `rz` isolated by `cell`: on certified
/// `f64` enclosures of the root ([`float_enclosure`]) of relative width `2^-24` and `2^-44`,
/// then on the cell, then on cells refined exactly (QIR) to 50 relative bits; `None` if still
/// undecided.
fn sign_at_root(par: &Params, rz: &ZPoly, fp: &FloatPoly, cell: &RootInterval) -> Option<i32> {
    if let Some(y) = cell.exact_value() {
        return a_beta_sign(par, Interval::from_rational(&y)).map(i32::from);
    }
    let (c, k, _) = cell.parts();
    for bits in [24, 44] {
        if let Some((lo, hi)) = float_enclosure(fp, c, k, bits) {
            if let Some(s) = a_beta_sign(par, Interval { lo, hi }) {
                return Some(i32::from(s));
            }
        }
    }
    if let Some(s) = a_beta_sign(par, cell_interval(cell)) {
        return Some(i32::from(s));
    }
    let mut fine = cell.clone();
    for bits in [20u64, 35, 50] {
        fine.refine_relative(rz, bits).ok()?;
        let y = match fine.exact_value() {
            Some(q) => Interval::from_rational(&q),
            None => cell_interval(&fine),
        };
        if let Some(s) = a_beta_sign(par, y) {
            return Some(i32::from(s));
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::{f64_exact, normalize_unit_vector};
    use crate::gyrostat::{InputOptions, Number, Realises, SolveOptions};
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// The counts of the full resultant pipeline (the reference).
    fn reference(p: &Problem) -> (usize, usize) {
        let list = p.generic_orientations(&SolveOptions {
            k_beta: Rational::from(0u32),
            bits: 64,
        });
        (
            list.iter()
                .filter(|o| o.realises != Realises::Mirror)
                .count(),
            list.iter().filter(|o| o.realises != Realises::B).count(),
        )
    }

    fn float_problem(rng: &mut ChaCha8Rng, exact_unit: bool) -> Option<Problem> {
        let mut j: Vec<f64> = (0..3).map(|_| rng.random_range(1.0..10.0)).collect();
        j.sort_by(f64::total_cmp);
        let mut dir = || -> [f64; 3] {
            let v: [f64; 3] = [0, 1, 2].map(|_| rng.random_range(-1.0..1.0));
            let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            v.map(|c| c / n)
        };
        let (a, b) = (dir(), dir());
        if exact_unit {
            let a = normalize_unit_vector(&a.map(|c| f64_exact(c).unwrap()))?.vector;
            let b = normalize_unit_vector(&b.map(|c| f64_exact(c).unwrap()))?.vector;
            let j: Vec<Rational> = j.iter().map(|c| f64_exact(*c).unwrap()).collect();
            Problem::new([j[0].clone(), j[1].clone(), j[2].clone()], a, b).ok()
        } else {
            Problem::from_numbers(
                [j[0], j[1], j[2]].map(Number::Float),
                a.map(Number::Float),
                b.map(Number::Float),
                InputOptions::default(),
            )
            .ok()
        }
    }

    #[test]
    fn shortcut_counts_equal_the_full_pipeline() {
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let mut decided = 0;
        let mut tried = 0;
        while tried < 40 {
            let Some(p) = float_problem(&mut rng, tried % 4 == 3) else {
                continue;
            };
            tried += 1;
            let ec = ExactCounts::new(&p);
            // the real-root count against the old square-free part of the rational R
            let rz = p.resultant().to_primitive_zpoly();
            assert_eq!(ec.rz.primitive_part(), rz);
            assert_eq!(
                ec.real_roots(),
                Some(crate::roots::count_distinct_real_roots(&rz).unwrap())
            );
            if let Some(c) = ec.generic_orientation_counts(&p) {
                decided += 1;
                assert_eq!(c, reference(&p), "{p:?}");
                // and the public counts agree with the circle method where it is complete
                if p.is_exactly_unit() {
                    let counts = p.counts_exact();
                    assert_eq!((counts.orientations_b, counts.orientations_mirror), c);
                }
            }
        }
        assert!(decided >= 35, "the shortcut decided only {decided} of 40");
    }

    #[test]
    fn self_mirrored_and_degenerate_inputs_fall_back_or_agree() {
        // a_beta = 0 (b is its own mirror), small exact instance with a double root of R
        let cases = [
            (["1", "2", "3"], ["2/7", "3/7", "6/7"], ["3/5", "0", "4/5"]),
            (
                ["1", "2", "3"],
                ["2/7", "3/7", "6/7"],
                ["1/9", "4/9", "8/9"],
            ),
            (
                ["1", "3", "4"],
                ["2/3", "2/3", "1/3"],
                ["2/3", "1/3", "2/3"],
            ),
        ];
        for (j, a, b) in cases {
            let p = Problem::from_numbers(
                j.map(Into::into),
                a.map(Into::into),
                b.map(Into::into),
                InputOptions::default(),
            )
            .unwrap();
            let ec = ExactCounts::new(&p);
            if let Some(c) = ec.generic_orientation_counts(&p) {
                assert_eq!(c, reference(&p), "{j:?} {a:?} {b:?}");
            }
        }
    }

    /// Minimum-of-20 timings (robust to preemption on a loaded machine) of `counts_exact()` (the filter off) on the
    /// `float53raw` family of `benches/gyrostat.rs`, and of the symbolic `R`. Not a correctness
    /// test: `cargo test --release --lib timing_min -- --ignored --nocapture`.
    #[test]
    #[ignore]
    fn timing_min_of_20() {
        let mut rng = ChaCha8Rng::seed_from_u64(20261213);
        let mut pool = Vec::new();
        while pool.len() < 32 {
            if let Some(p) = float_problem(&mut rng, false) {
                if !p.is_exactly_unit() {
                    pool.push(p);
                }
            }
        }
        let min_of = |f: &mut dyn FnMut()| {
            let mut best = std::time::Duration::MAX;
            for _ in 0..20 {
                let t = std::time::Instant::now();
                f();
                best = best.min(t.elapsed());
            }
            best
        };
        let c = min_of(&mut || {
            for p in &pool {
                std::hint::black_box(p.counts_exact());
            }
        }) / 32;
        let s = min_of(&mut || {
            std::hint::black_box(crate::gyrostat::SymbolicSystem::new(
                crate::gyrostat::Moments::J21J32,
            ));
        });
        println!("float53raw counts: {c:?} per instance; symbolic R (J21, J32): {s:?}");
    }
}
