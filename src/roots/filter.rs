//! The float filter for the real roots of **any** square-free integer polynomial, in front of
//! exact Descartes/VCA (`docs/roots.md`, "The float filter for general polynomials").
//!
//! 1. The coefficients, scaled by one power of two, are enclosed in `f64` midpoint-radius boxes
//!    ([`MidRad::from_integer`]); the exact polynomial is in the box.
//! 2. [`inclusion_discs`] runs Aberth's iteration and proves discs `D(z_i, rho_i)` whose union
//!    holds all roots, each connected component of `k` discs holding exactly `k` roots.
//! 3. A component of one disc centred on the real axis holds one **real** root (a non-real root
//!    would bring its conjugate into the same disc); its real extent isolates that root. A
//!    component that does not meet the real axis holds no real root. Every other component
//!    (clusters, multiple-looking roots, a disc straddling the axis) becomes a **window**: the
//!    real hull of its discs, merged with whatever it overlaps.
//! 4. Each window is isolated exactly: the smallest aligned dyadic interval around it whose ends
//!    are not roots (exact signs), Descartes/VCA there ([`vca_window`]), and the cells kept whose
//!    root lies in the window (exact signs at the window's ends).
//! 5. Anything the filter cannot set up (overflow, coincident approximations, a root on a
//!    window end) sends the whole polynomial to exact VCA. So every answer is proved.
//!
//! Refinement ([`snap_cell`]) takes a double-double Newton approximation of each root and
//! accepts the grid cell of the requested level around it only if the exact signs at its two
//! ends differ and it lies inside the proved isolating interval.

use super::cells::{exponent_gcd, log2_approx, pow_rational, to_cell, Bracket};
use super::dd_poly::DdPoly;
use super::debug;
use super::descartes::{vca_isolate_checked, vca_window};
use super::dyadic::{dyadic_to_rational, pow2, sign_dyadic};
use super::isolate::separate_root_ends_checked;
use super::midrad::MidRad;
use super::root_interval::RootInterval;
use crate::exact::traits::RoundingMode;
use crate::exact::traits::SignificantBits;
use crate::exact::traits::{CeilingRoot, FloorRoot};
use crate::exact::traits::{ExactFrom, RoundingFrom};
use crate::exact::{Integer, Natural, Rational};
use crate::interval::{inclusion_discs, pred as down, succ as up, Dd};
use crate::poly::ZPoly;
use std::cmp::Ordering;

/// Which way the filter went (reported in [`super::RealRoots`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub struct FilterStats {
    /// Real roots proved by `f64` inclusion discs alone.
    pub float_roots: usize,
    /// Windows handed to exact Descartes/VCA (clusters, undecided discs).
    pub exact_windows: usize,
    /// Windows of at most three roots decided by exact signs at their ends and at critical
    /// points of `s` (no Descartes/VCA), see `docs/roots.md`.
    #[serde(default)]
    pub split_windows: usize,
    /// Real roots isolated by the bounded exact race: after the `f64` proof left a window and
    /// the approximations are well separated, exact Descartes/VCA within a work budget, its
    /// cells then refined by the float-guided snap (`docs/roots.md`).
    #[serde(default)]
    pub exact_race: usize,
    /// `true` if the whole polynomial went to exact VCA (the filter could not start).
    pub exact_fallback: bool,
    /// The exponent `g > 1` of the substitution `x^g -> z`, or 1.
    pub substitution: usize,
}

/// The exact whole-line isolation (the fallback and the `Exact` method).
pub(crate) fn isolate_exact(s: &ZPoly) -> Vec<Bracket> {
    separate_root_ends_checked(s, vca_isolate_checked(s))
        .into_iter()
        .map(Bracket::Cell)
        .collect()
}

/// All real roots of the square-free primitive `s` (positive degree), isolated and increasing,
/// by the filter of the module documentation.
pub(crate) fn isolate_filtered(
    s: &ZPoly,
    stats: &mut FilterStats,
    refine_bits: Option<u64>,
) -> Vec<Bracket> {
    let a = s.coeffs();
    let n = a.len() - 1;
    stats.substitution = 1;
    if n >= 2 && a[0] != 0 {
        let g = exponent_gcd(a);
        if g > 1 {
            if let Some(b) = isolate_substituted(s, g, stats, refine_bits) {
                stats.substitution = g;
                return b;
            }
        }
    }
    if n <= 2 {
        // closed forms are not cheaper than one exact VCA step at this size
        stats.exact_fallback = true;
        return isolate_exact(s);
    }
    match isolate_discs(s, stats, refine_bits) {
        Some(b) => b,
        None => {
            *stats = FilterStats {
                exact_fallback: true,
                substitution: 1,
                ..FilterStats::default()
            };
            isolate_exact(s)
        }
    }
}

/// The `f64` boxes of the coefficients of `s`, all scaled by the same power of two so that the
/// largest is about 1.
fn float_boxes(a: &[Integer]) -> (Vec<f64>, Vec<f64>) {
    let bits = a
        .iter()
        .map(|c| c.unsigned_abs_ref().significant_bits() as i64)
        .max()
        .unwrap_or(0);
    let (mut mid, mut rad) = (Vec::with_capacity(a.len()), Vec::with_capacity(a.len()));
    for c in a {
        let m = MidRad::from_integer(c, bits);
        mid.push(m.m);
        rad.push(m.r);
    }
    (mid, rad)
}

/// A proved inclusion disc with a possibly non-`f64` centre: `|z - (re + i im)| <= radius`,
/// `re` exact (rational), `im == 0` exactly for a centre on the real axis; `re_f`, `im_f` are
/// `f64` values within `slack` of the centre (for the sweep and the merging).
struct QDisc {
    re: Rational,
    re_f: f64,
    im_f: f64,
    real: bool,
    radius: f64,
    slack: f64,
}

/// The discs from the `f64` proof ([`inclusion_discs`]).
fn f64_discs(a: &[Integer]) -> Option<Vec<QDisc>> {
    let (mid, rad) = float_boxes(a);
    let discs = inclusion_discs(&mid, &rad).ok()?;
    Some(
        discs
            .into_iter()
            .map(|d| QDisc {
                re: Rational::exact_from(d.re),
                re_f: d.re,
                im_f: d.im,
                real: d.im == 0.0,
                radius: d.radius,
                slack: 0.0,
            })
            .collect(),
    )
}

/// The filter proper; `None` when it cannot start or a window cannot be set up.
fn isolate_discs(
    s: &ZPoly,
    stats: &mut FilterStats,
    refine_bits: Option<u64>,
) -> Option<Vec<Bracket>> {
    let a = s.coeffs();
    let n = a.len() - 1;
    let discs = f64_discs(a);
    let centres: Option<Vec<(f64, f64)>> = discs
        .as_ref()
        .map(|d| d.iter().map(|d| (d.re_f, d.im_f)).collect());
    let first = discs.and_then(real_items);
    let good = |r: &Option<(Vec<Item>, usize)>| matches!(r, Some((_, 0)));
    let items = if good(&first) || n > DD_MAX_DEGREE {
        first?.0
    } else {
        // all roots distinct integers (Wilkinson-type): proved by n exact zero signs at
        // integers near the f64 approximations, before the double-double polish (which would
        // reach the same integers, more slowly)
        if let Some(b) = centres.as_ref().and_then(|c| integer_roots_near(s, c)) {
            return Some(b);
        }
        // well-separated approximations: exact VCA within a budget is cheaper than the
        // double-double tier (W_20 + 2^-23 x^19, Laguerre), and its cells are refined as fast
        if let Some(b) = centres.as_ref().and_then(|c| race_exact(s, c)) {
            stats.exact_race = b.len();
            return Some(b);
        }
        let start = crate::interval::approximate_roots(&float_boxes(a).0);
        let dd = match dd_discs(a, &start) {
            Some(DdOutcome::IntegerRoots(b)) => return Some(b),
            Some(DdOutcome::Discs(d)) => Some(d),
            None => None,
        };
        match dd.and_then(real_items) {
            // the more precise proof unless it proves fewer roots alone (several small
            // windows are cheaper than one that the f64 proof merged over many roots)
            Some(r)
                if first
                    .as_ref()
                    .is_none_or(|f| r.1 <= f.1 || singles(&r.0) >= singles(&f.0)) =>
            {
                r.0
            }
            _ => first?.0,
        }
    };
    let mut out = Vec::with_capacity(items.len());
    for it in items {
        match it {
            Item::Single(lo, hi) => {
                stats.float_roots += 1;
                out.push(Bracket::Rat { lo, hi });
            }
            Item::Window(lo, hi, k) => {
                if k <= 3 {
                    if let Some(b) = super::cluster::split_small_window(s, lo, hi, k, refine_bits) {
                        stats.split_windows += 1;
                        out.extend(b);
                        continue;
                    }
                }
                stats.exact_windows += 1;
                debug(&format!("window [{lo:e}, {hi:e}], {k} roots"));
                let w = isolate_window(s, lo, hi);
                if w.is_none() && std::env::var("ROOTS_DEBUG").is_ok() {
                    eprintln!("window [{lo}, {hi}] failed");
                }
                out.extend(w?);
            }
        }
    }
    Some(out)
}

/// The relative separation of the `f64` approximations below which the exact race is not
/// tried (clusters and close pairs, where exact bisection goes deep and the float tiers with
/// their critical-point splits are cheaper): `2^-12`.
const RACE_SEPARATION: f64 = 1.0 / 4096.0;

/// The work budget of the exact race, in units of about `n^2` machine operations (see
/// `descartes::vca_positive_budget`): about the cost of the double-double tier it replaces.
const RACE_BUDGET: u64 = 400;

/// The bounded race of issue 18: when every two `f64` Aberth approximations `z_i`, `z_j` are
/// at least `2^-12 max(|z_i|, |z_j|)` apart and none of the bisection points `+-2^j` from the
/// root bound `2^e` down to about the least approximation of that sign is a root (exact
/// signs; a cheap predictor of a shallow
/// Descartes tree without a root at a bisection point; only a choice of route, never of the
/// answer), exact Descartes/VCA on the
/// whole line within
/// [`RACE_BUDGET`]; `None` when the predictor declines or the budget runs out (the double-double
/// tier follows, nothing reused). The cells are made closed-isolating
/// (`separate_root_ends_checked`) and handed on as [`Bracket::Isolated`] with the approximation
/// of least imaginary part inside each as Newton's start; exact roots as they are.
fn race_exact(s: &ZPoly, approx: &[(f64, f64)]) -> Option<Vec<Bracket>> {
    for (i, &(a, b)) in approx.iter().enumerate() {
        let ma = a.hypot(b);
        for &(c, d) in &approx[i + 1..] {
            let dist = (a - c).hypot(b - d);
            let apart = ma.max(c.hypot(d)) * RACE_SEPARATION;
            // NaN-safe: anything not finite declines
            if dist.partial_cmp(&apart) != Some(Ordering::Greater) {
                return None;
            }
        }
    }
    // a root at a bisection point (T_50's q at 1/2) ends the race (VCA would restart in
    // exact arithmetic, which costs more than the double-double tier); the points on the
    // leftmost and rightmost paths of the tree, `+-2^j` below the root bound `2^e`, are
    // tested first by exact signs (cheap: the point is a power of two)
    let e = s.root_bound_log2().unwrap_or(0);
    for c in [1i64, -1] {
        // the tree of a half-line bisects `(0, 2^j)` down to about the smallest root there
        let least = approx
            .iter()
            .filter(|z| z.0 * c as f64 > 0.0)
            .map(|z| z.0.abs())
            .fold(f64::INFINITY, f64::min);
        if !least.is_finite() {
            continue;
        }
        let low = (least.log2().floor() as i64 - 2).max(e - 60);
        for j in (low..e).rev() {
            // `c 2^j` as the dyadic `c / 2^(-j)`
            if sign_dyadic(s.coeffs(), &Integer::from(c), -j) == 0 {
                return None;
            }
        }
    }
    let cells = super::descartes::vca_isolate_budget(s, RACE_BUDGET);
    let Some(cells) = cells else {
        debug("exact race: budget spent");
        return None;
    };
    let cells = separate_root_ends_checked(s, cells);
    Some(
        cells
            .into_iter()
            .map(|cell| {
                if cell.is_exact() {
                    return Bracket::Cell(cell);
                }
                let lo = f64::rounding_from(&cell.lo(), RoundingMode::Nearest).0;
                let hi = f64::rounding_from(&cell.hi(), RoundingMode::Nearest).0;
                let start = approx
                    .iter()
                    .filter(|z| z.0 > lo && z.0 < hi)
                    .min_by(|x, y| x.1.abs().total_cmp(&y.1.abs()))
                    .map_or(0.5 * (lo + hi), |z| z.0);
                Bracket::Isolated { cell, start }
            })
            .collect(),
    )
}

/// All roots of the square-free `s` of degree `n` when they are `n` distinct integers: each
/// approximation with a small imaginary part is rounded to the nearest integer `r`
/// (`|r| <= 2^32`) and kept if `s(r) = 0` exactly. `n` distinct integer roots of a polynomial of
/// degree `n` are all its roots, so the answer is proved by the zero signs alone (Wilkinson-type
/// polynomials, where the float proofs are expensive). `None` otherwise.
fn all_integer_roots(s: &ZPoly, approx: &[(f64, f64)]) -> Option<Vec<Bracket>> {
    let n = s.degree()?;
    if approx.len() != n {
        return None;
    }
    let mut roots: Vec<Integer> = Vec::with_capacity(n);
    for &(re, im) in approx {
        let r = re.round();
        if !(r.abs() <= 4294967296.0 && im.abs() <= 1e-3 * (1.0 + r.abs())) || (re - r).abs() > 0.25
        {
            return None;
        }
        roots.push(Integer::from(r as i64));
    }
    roots.sort();
    roots.dedup();
    if roots.len() != n {
        return None;
    }
    for r in &roots {
        if super::dyadic::sign_dyadic(s.coeffs(), r, 0) != 0 {
            return None;
        }
    }
    Some(
        roots
            .into_iter()
            .map(|r| Bracket::Exact(Rational::from(r)))
            .collect(),
    )
}

/// All roots of the square-free monic `s` of degree `n` as `n` distinct integers found near
/// rough approximations: for each approximation `re + i im` (in order) the integers within
/// `max(1/2, 2 |im|) + 1/2` of `re` (`|k| <= 2^32`, dividing `s(0)` when that is nonzero) are
/// tried nearest first, and the first not yet found with `s(k) = 0` exactly is taken. `n`
/// distinct integer roots of a polynomial of degree `n` are all its roots, so the answer is
/// proved by the zero signs alone, whatever the quality of the approximations (the `f64` ones
/// of a Wilkinson polynomial, whose coefficients do not fit a double, are off by up to about
/// 1). `None` (after at most `3 n` exact evaluations) when an approximation finds no root,
/// or `s` is not monic (a primitive polynomial with only integer roots is monic).
fn integer_roots_near(s: &ZPoly, approx: &[(f64, f64)]) -> Option<Vec<Bracket>> {
    let a = s.coeffs();
    let n = s.degree()?;
    if approx.len() != n || a[n] != 1 {
        return None;
    }
    let mut found: Vec<i64> = Vec::with_capacity(n);
    let mut tried: std::collections::HashMap<i64, bool> = Default::default();
    let mut budget = 3 * n;
    for &(re, im) in approx {
        if !(re.is_finite() && im.is_finite()) {
            return None;
        }
        let r = 0.5f64.max(2.0 * im.abs()) + 0.5;
        let (lo, hi) = ((re - r).ceil(), (re + r).floor());
        if !(lo.abs() <= 4294967296.0 && hi.abs() <= 4294967296.0) {
            return None;
        }
        let mut cands: Vec<i64> = (lo as i64..=hi as i64)
            .filter(|k| !found.contains(k))
            .collect();
        cands.sort_by(|x, y| (*x as f64 - re).abs().total_cmp(&(*y as f64 - re).abs()));
        let mut hit = None;
        for k in cands {
            let zero = match tried.get(&k) {
                Some(z) => *z,
                None => {
                    let ki = Integer::from(k);
                    let z = (a[0] == 0 || (k != 0 && (&a[0] % &ki) == 0)) && budget > 0 && {
                        budget -= 1;
                        super::dyadic::sign_dyadic(a, &ki, 0) == 0
                    };
                    tried.insert(k, z);
                    z
                }
            };
            if zero {
                hit = Some(k);
                break;
            }
        }
        found.push(hit?);
    }
    found.sort_unstable();
    Some(
        found
            .into_iter()
            .map(|r| Bracket::Exact(Rational::from(Integer::from(r))))
            .collect(),
    )
}

/// Whether every approximation is within `10^-6` of an integer (`|r| <= 2^32`, imaginary part
/// below `10^-6`) and the integers are distinct: the cheap test before [`all_integer_roots`].
fn near_integers(zr: &[Dd], zi: &[Dd]) -> bool {
    let mut r: Vec<i64> = Vec::with_capacity(zr.len());
    for (x, y) in zr.iter().zip(zi) {
        let (x, y) = (x.hi(), y.hi());
        let k = x.round();
        if !(k.abs() <= 4294967296.0 && (x - k).abs() <= 1e-6 && y.abs() <= 1e-6) {
            return false;
        }
        r.push(k as i64);
    }
    r.sort_unstable();
    r.windows(2).all(|w| w[0] != w[1])
}

/// The number of roots proved alone (not in a window).
fn singles(items: &[Item]) -> usize {
    items
        .iter()
        .filter(|i| matches!(i, Item::Single(..)))
        .count()
}

/// The double-double proof is tried up to this degree (its exact evaluations cost `O(n^2)`).
const DD_MAX_DEGREE: usize = 160;

/// A real item of the filter: one proved real root in the closed rational interval, or a
/// window (`f64` ends) to isolate exactly, with the number `K` of roots (real or not) of the
/// disc components it covers: every real root of `s` in the window is one of them, so the
/// window holds at most `K` real roots.
enum Item {
    Single(Rational, Rational),
    Window(f64, f64, usize),
}

/// The real items from proved discs (module documentation, step 3), sorted and merged, and the
/// number of windows; `None` if an extent is not finite.
fn real_items(discs: Vec<QDisc>) -> Option<(Vec<Item>, usize)> {
    let n = discs.len();
    let mut parent: Vec<usize> = (0..n).collect();
    fn find(p: &mut [usize], mut i: usize) -> usize {
        while p[i] != i {
            p[i] = p[p[i]];
            i = p[i];
        }
        i
    }
    // f64 extents rounded outwards (centre within `slack` of its f64 value)
    let ext: Vec<f64> = discs
        .iter()
        .map(|d| up(up(d.radius + d.slack) * 1.0))
        .collect();
    let left: Vec<f64> = discs
        .iter()
        .zip(&ext)
        .map(|(d, e)| down(d.re_f - e))
        .collect();
    let right: Vec<f64> = discs
        .iter()
        .zip(&ext)
        .map(|(d, e)| up(d.re_f + e))
        .collect();
    if left.iter().chain(&right).any(|x| !x.is_finite()) {
        return None;
    }
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| left[i].total_cmp(&left[j]));
    for (x, &i) in order.iter().enumerate() {
        for &j in &order[x + 1..] {
            if left[j] > right[i] {
                break;
            }
            let (di, dj) = (&discs[i], &discs[j]);
            let dr = (di.re_f - dj.re_f).abs();
            let dm = (di.im_f - dj.im_f).abs();
            let d2 = down(down(dr * dr) + down(dm * dm)).max(0.0);
            let dist = down(down(down(d2.sqrt())) - up(di.slack + dj.slack)).max(0.0);
            let apart = dist > up(ext[i] + ext[j]);
            if !apart {
                let (ri, rj) = (find(&mut parent, i), find(&mut parent, j));
                parent[ri] = rj;
            }
        }
    }
    let mut size = vec![0usize; n];
    for i in 0..n {
        let r = find(&mut parent, i);
        size[r] += 1;
    }
    // (f64 lo, f64 hi, window?, index of the single disc, roots of the components in it)
    let mut items: Vec<(f64, f64, bool, usize, usize)> = Vec::new();
    let mut hull: std::collections::HashMap<usize, (f64, f64)> = Default::default();
    for i in 0..n {
        let d = &discs[i];
        let meets = d.real || d.im_f.abs() <= up(ext[i] + d.slack);
        if !meets {
            continue;
        }
        let r = find(&mut parent, i);
        if size[r] == 1 && d.real {
            items.push((left[i], right[i], false, i, 1));
        } else {
            let e = hull.entry(r).or_insert((left[i], right[i]));
            e.0 = e.0.min(left[i]);
            e.1 = e.1.max(right[i]);
        }
    }
    for (r, (lo, hi)) in hull {
        items.push((lo, hi, true, usize::MAX, size[r]));
    }
    items.sort_by(|x, y| x.0.total_cmp(&y.0));
    let mut merged: Vec<(f64, f64, bool, usize, usize)> = Vec::with_capacity(items.len());
    for it in items {
        match merged.last_mut() {
            Some(last) if it.0 <= last.1 => {
                last.1 = last.1.max(it.1);
                last.2 = true;
                last.4 += it.4;
            }
            _ => merged.push(it),
        }
    }
    let windows = merged.iter().filter(|m| m.2).count();
    let out = merged
        .into_iter()
        .map(|(lo, hi, window, i, k)| {
            if window {
                Item::Window(lo, hi, k)
            } else {
                // the exact real extent of the disc
                let d = &discs[i];
                let r = Rational::exact_from(d.radius);
                Item::Single(&d.re - &r, &d.re + &r)
            }
        })
        .collect();
    Some((out, windows))
}

/// Proved discs from a double-double Aberth polish of the `f64` approximations: the iteration
/// evaluates `p` in double-double (complex Horner on double-double coefficients), `p'` and the
/// Aberth sums in `f64`; then every approximation is rounded to a dyadic point `z_i` of about
/// 80 significant bits and the proof of [`inclusion_discs`] is redone with **exact** values:
/// `|p(z_i)|` from the exact Gaussian-integer Horner value (rounded up), `|a_n|` exact, the
/// distances `|z_i - z_j|` from exact rational differences rounded down. So the discs
/// `D(z_i, n |p(z_i)| / (|a_n| prod |z_i - z_j|))` are the Weierstrass-Gerschgorin discs of the
/// exact polynomial, with no coefficient rounding at all.
/// What [`dd_discs`] found.
enum DdOutcome {
    /// The proved discs.
    Discs(Vec<QDisc>),
    /// All roots, `n` distinct integers proved by zero signs ([`all_integer_roots`]).
    IntegerRoots(Vec<Bracket>),
}

fn dd_discs(a: &[Integer], start: &[(f64, f64)]) -> Option<DdOutcome> {
    let n = a.len() - 1;
    if start.len() != n {
        return None;
    }
    let dd = DdPoly::new_scaled(a);
    let mut zr: Vec<Dd> = start.iter().map(|z| Dd::approx(z.0, 0.0)).collect();
    let mut zi: Vec<Dd> = start.iter().map(|z| Dd::approx(z.1, 0.0)).collect();
    let mut done = vec![false; n];
    let mut last = vec![f64::INFINITY; n];
    for _sweep in 0..40 {
        let mut all = true;
        for i in 0..n {
            if done[i] {
                continue;
            }
            let (pr, pi) = dd.eval_complex(zr[i], zi[i]);
            let (dr, di) = dd.deriv_complex_dd(zr[i], zi[i]);
            if !(pr.hi().is_finite() && pi.hi().is_finite() && dr.is_finite() && di.is_finite()) {
                return None;
            }
            // N = p / p'
            let den = dr * dr + di * di;
            if den == 0.0 {
                return None;
            }
            let nr = (pr.hi() * dr + pi.hi() * di) / den;
            let ni = (pi.hi() * dr - pr.hi() * di) / den;
            let (mut sr, mut si) = (0.0, 0.0);
            for j in 0..n {
                if j != i {
                    let er = (zr[i].hi() - zr[j].hi()) + (zr[i].lo() - zr[j].lo());
                    let ei = (zi[i].hi() - zi[j].hi()) + (zi[i].lo() - zi[j].lo());
                    let m = 1.0 / (er * er + ei * ei);
                    sr += er * m;
                    si -= ei * m;
                }
            }
            // w = N / (1 - N S)
            let (qr, qi) = (1.0 - (nr * sr - ni * si), -(nr * si + ni * sr));
            let qm = qr * qr + qi * qi;
            let wr = (nr * qr + ni * qi) / qm;
            let wi = (ni * qr - nr * qi) / qm;
            if !(wr.is_finite() && wi.is_finite()) {
                return None;
            }
            zr[i] = zr[i].approx_add(Dd::approx(-wr, 0.0));
            zi[i] = zi[i].approx_add(Dd::approx(-wi, 0.0));
            let z2 = zr[i].hi() * zr[i].hi() + zi[i].hi() * zi[i].hi();
            let w2 = wr * wr + wi * wi;
            // converged, or stalled at the evaluation noise (the correction no longer halves
            // once it is below the f64 level)
            if w2 <= 1e-62 * z2 || (w2 <= 1e-28 * z2 && w2 > 0.25 * last[i]) {
                done[i] = true;
            } else {
                all = false;
            }
            last[i] = w2;
        }
        if all {
            break;
        }
        // all roots near distinct integers (Wilkinson-type): try them exactly now
        if near_integers(&zr, &zi) {
            let approx: Vec<(f64, f64)> = (0..n).map(|i| (zr[i].hi(), zi[i].hi())).collect();
            if let Some(b) = all_integer_roots(&ZPoly::new(a.to_vec()), &approx) {
                return Some(DdOutcome::IntegerRoots(b));
            }
        }
    }
    // all roots integers (Wilkinson-type): proved by n zero signs, no discs needed
    let approx: Vec<(f64, f64)> = (0..n).map(|i| (zr[i].hi(), zi[i].hi())).collect();
    if let Some(b) = all_integer_roots(&ZPoly::new(a.to_vec()), &approx) {
        return Some(DdOutcome::IntegerRoots(b));
    }
    // dyadic points of about 80 bits
    struct Pt {
        re: Rational,
        im: Rational,
        c_re: Integer,
        c_im: Integer,
        k: i64,
    }
    let mut pts = Vec::with_capacity(n);
    for i in 0..n {
        let mag = zr[i].hi().abs().max(zi[i].hi().abs());
        // a centre on the real axis: the imaginary part is below the double-double level, or
        // it is small and no other approximation is near (a real root whose iteration stalled
        // at the evaluation noise; a conjugate pair keeps its two approximations close). Only
        // a choice of centres: the proof below is the same for any distinct centres.
        let im = zi[i].hi().abs();
        let real = im <= 1e-24 * mag
            || (im <= 1e-7 * mag
                && (0..n).all(|j| {
                    j == i || {
                        let dr = zr[i].hi() - zr[j].hi();
                        let di = zi[i].hi() - zi[j].hi();
                        dr * dr + di * di > (64.0 * im) * (64.0 * im)
                    }
                }));
        let e = if mag == 0.0 {
            0
        } else {
            mag.log2().floor() as i64
        };
        let k = 80 - e;
        let to_int = |x: Dd| -> Integer {
            let h = Rational::exact_from(x.hi()) * pow2(k);
            let l = Rational::exact_from(x.lo()) * pow2(k);
            Integer::rounding_from(&(h + l), RoundingMode::Nearest).0
        };
        let c_re = to_int(zr[i]);
        let c_im = if real {
            Integer::from(0)
        } else {
            to_int(zi[i])
        };
        pts.push(Pt {
            re: dyadic_to_rational(&c_re, k),
            im: dyadic_to_rational(&c_im, k),
            c_re,
            c_im,
            k,
        });
    }
    let lead_bits = a[n].unsigned_abs_ref().significant_bits() as i64;
    let lead = MidRad::from_integer(&a[n], lead_bits);
    let lead_low = down(lead.m.abs() - lead.r);
    if lead_low <= 0.0 {
        return None;
    }
    let to_f_down = |x: &Rational| -> f64 {
        let ax = if *x < 0 { -x } else { x.clone() };
        f64::rounding_from(&ax, RoundingMode::Floor).0
    };
    // f64 images of the points, each within `sl` of its point (|x - fl(x)| <= 2^-53 |fl(x)|
    // for a normal fl(x); the subnormal term covers the rest)
    let fl: Vec<(f64, f64, f64)> = pts
        .iter()
        .map(|p| {
            let r = f64::rounding_from(&p.re, RoundingMode::Nearest).0;
            let i = f64::rounding_from(&p.im, RoundingMode::Nearest).0;
            let sl = up(f64::EPSILON * (r.abs() + i.abs()) + 4.0 * f64::MIN_POSITIVE);
            (r, i, sl)
        })
        .collect();
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let pt = &pts[i];
        let (vr, vi) = eval_gaussian(a, &pt.c_re, &pt.c_im, pt.k);
        let sh = lead_bits + pt.k.max(0) * n as i64;
        let (mr, mi) = (MidRad::from_integer(&vr, sh), MidRad::from_integer(&vi, sh));
        let ar = up(mr.m.abs() + mr.r);
        let ai = up(mi.m.abs() + mi.r);
        let num = up(up(up(ar * ar) + up(ai * ai)).sqrt());
        let num = up(up(num) * (1.0 + 4.0 * f64::EPSILON));
        let mut den = lead_low;
        for (j, q) in pts.iter().enumerate() {
            if j != i {
                // a lower bound from the f64 images; the exact difference when it is weak
                let (a, b) = (fl[i], fl[j]);
                let (dr, di) = ((a.0 - b.0).abs(), (a.1 - b.1).abs());
                let d2 = down(down(dr * dr) + down(di * di)).max(0.0);
                let fast = down(down(down(d2.sqrt())) - up(a.2 + b.2));
                let d = if fast > 1e-6 * (a.0.abs() + a.1.abs()) {
                    fast
                } else {
                    let dr = to_f_down(&(&pt.re - &q.re));
                    let di = to_f_down(&(&pt.im - &q.im));
                    down(down(down(dr * dr) + down(di * di)).max(0.0).sqrt())
                };
                den = down(den * down(d));
            }
        }
        if !(num.is_finite() && den > 0.0) {
            return None;
        }
        let radius = up(n as f64 * up(num / den));
        if !radius.is_finite() {
            return None;
        }
        let re_f = f64::rounding_from(&pt.re, RoundingMode::Nearest).0;
        let im_f = f64::rounding_from(&pt.im, RoundingMode::Nearest).0;
        // |re - re_f| <= ulp(re_f), the same for im
        let slack = up(2.0 * f64::EPSILON * re_f.abs().max(im_f.abs()) + f64::MIN_POSITIVE);
        out.push(QDisc {
            re: pt.re.clone(),
            re_f,
            im_f,
            real: pt.c_im == 0,
            radius,
            slack,
        });
    }
    Some(DdOutcome::Discs(out))
}

/// `2^(k n) p((cr + i ci) / 2^k)` for `k >= 0`, or `p((cr + i ci) 2^-k)` for `k < 0`, as
/// (real, imaginary), exactly.
///
/// With `Z = cr + i ci` (scaled by `2^-k` for `k < 0`) the value is `P(Z)` for the integer
/// polynomial `P(y) = sum a_j 2^(k (n - j)) y^j`, and `P(Z) = A Z + B` for the remainder
/// `A y + B` of `P` divided by the real quadratic `(y - Z)(y - conj Z) = y^2 - S y + T`,
/// `S = 2 cr`, `T = cr^2 + ci^2`: the two-term recurrence `(A, B) <- (A S + B, b_j - A T)`
/// (synthetic division by a quadratic) costs two integer products a step instead of the four
/// of complex Horner, with the same exact result.
fn eval_gaussian(a: &[Integer], cr: &Integer, ci: &Integer, k: i64) -> (Integer, Integer) {
    if *ci == 0 {
        return (super::dyadic::eval_dyadic(a, cr, k), Integer::from(0));
    }
    let n = a.len() - 1;
    let (xr, xi, kk) = if k >= 0 {
        (cr.clone(), ci.clone(), k as u64)
    } else {
        (cr << ((-k) as u64), ci << ((-k) as u64), 0)
    };
    if n == 0 {
        return (a[0].clone(), Integer::from(0));
    }
    let s: Integer = &xr << 1u64;
    let t: Integer = &xr * &xr + &xi * &xi;
    // b_j = a_j 2^(kk (n - j))
    let coeff = |j: usize| -> Integer {
        let c = &a[j];
        if *c == 0 || kk == 0 {
            c.clone()
        } else {
            c << (kk * (n - j) as u64)
        }
    };
    let (mut hi, mut lo) = (Integer::from(0), a[n].clone());
    for j in (1..n).rev() {
        let next = &hi * &s + &lo;
        lo = coeff(j) - &hi * &t;
        hi = next;
    }
    let next = &hi * &s + &lo;
    lo = coeff(0) - &hi * &t;
    hi = next;
    // P(Z) = hi Z + lo
    (&hi * &xr + lo, hi * &xi)
}

/// The roots of `s` in the closed `[lo, hi]`, exactly: the interval is covered by at most three
/// aligned dyadic cells `(A / 2^j, (A + 1) / 2^j)` (0 and every other grid point can be an end);
/// a grid point that is a root is divided out of `s` (exactly) and reported when in `[lo, hi]`;
/// VCA isolates the roots of the quotient in each cell ([`vca_window`]); the cells are made
/// isolating for `s` itself ([`separate_root_ends_checked`], exact signs at their ends), and
/// those whose root lies in `[lo, hi]` are kept (exact signs at `lo`, `hi`).
fn isolate_window(s: &ZPoly, lo: f64, hi: f64) -> Option<Vec<Bracket>> {
    let (qlo, qhi) = (Rational::exact_from(lo), Rational::exact_from(hi));
    let w = hi - lo;
    if w.is_nan() || w < 0.0 {
        return None;
    }
    let j: i64 = if w > 0.0 {
        -(w.log2().ceil() as i64)
    } else {
        60 - lo.abs().max(f64::MIN_POSITIVE).log2().floor() as i64
    };
    let mut a0 = Integer::rounding_from(&(&qlo * pow2(j)), RoundingMode::Floor).0;
    if dyadic_to_rational(&a0, j) == qlo {
        a0 -= Integer::from(1);
    }
    let a1 = Integer::rounding_from(&(&qhi * pow2(j)), RoundingMode::Floor).0;
    let mut t = s.clone();
    let mut out = Vec::new();
    let mut divided = false;
    let mut g = a0.clone();
    while g <= &a1 + Integer::from(1) {
        if sign_dyadic(t.coeffs(), &g, j) == 0 {
            let x = dyadic_to_rational(&g, j);
            t = divide_root(&t, &x)?;
            divided = true;
            if qlo <= x && x <= qhi {
                out.push(Bracket::Exact(x));
            }
        }
        g += Integer::from(1);
    }
    if t.degree().unwrap_or(0) > 0 {
        let mut raw = Vec::new();
        let mut c = a0;
        while c <= a1 {
            raw.extend(vca_window(t.coeffs(), &c, j));
            c += Integer::from(1);
        }
        if divided {
            // the cells' end flags speak of the quotient; s may vanish at a grid point
            for x in raw.iter_mut() {
                x.1 = false;
            }
        }
        for cell in separate_root_ends_checked(s, raw) {
            if in_closed(s, &cell, &qlo, &qhi) {
                out.push(Bracket::Cell(cell));
            }
        }
    }
    out.sort_by_key(|b| b.ends().0);
    Some(out)
}

/// `s / (d x - n)` for the rational root `x = n / d` of `s`, primitive (exact division).
fn divide_root(s: &ZPoly, x: &Rational) -> Option<ZPoly> {
    let n = Integer::from(x.numerator_ref().clone()) * Integer::from(if *x < 0 { -1 } else { 1 });
    let d = Integer::from(x.denominator_ref().clone());
    let lin = ZPoly::new(vec![-n, d]).to_qpoly();
    let (quo, rem) = s.to_qpoly().div_rem(&lin).ok()?;
    if !rem.is_zero() {
        return None;
    }
    Some(quo.to_primitive_zpoly())
}

/// `|x|`.
fn abs_q(x: &Rational) -> Rational {
    if *x < 0 {
        -x.clone()
    } else {
        x.clone()
    }
}

/// Whether the root of `s` isolated by `cell` (ends with opposite nonzero signs, or exact) is
/// in the closed `[lo, hi]`, by exact signs at `lo` and `hi` when the cell straddles them.
fn in_closed(s: &ZPoly, cell: &RootInterval, lo: &Rational, hi: &Rational) -> bool {
    if let Some(x) = cell.exact_value() {
        return lo <= &x && &x <= hi;
    }
    let (cl, ch) = (cell.lo(), cell.hi());
    side(s, &cl, &ch, lo) != Ordering::Less && side(s, &cl, &ch, hi) != Ordering::Greater
}

/// The position of the root in the cell `(cl, ch)` (nonzero opposite end signs) against `x`.
fn side(s: &ZPoly, cl: &Rational, ch: &Rational, x: &Rational) -> Ordering {
    if ch <= x {
        return Ordering::Less;
    }
    if cl >= x {
        return Ordering::Greater;
    }
    let sx = s.sign_at(x);
    if sx == 0 {
        return Ordering::Equal;
    }
    if s.sign_at(cl) != sx {
        Ordering::Less
    } else {
        Ordering::Greater
    }
}

/// `s(x) = q(x^g)`: isolate the roots of `q` (square-free, since `s` is) by the filter, then map
/// each root `zeta` back. For `zeta > 0`: `x = zeta^(1/g)` and, for even `g`, `-x`; for
/// `zeta < 0` and odd `g`: `x = -|zeta|^(1/g)`. A cell `(a, b)` of `zeta` (opposite nonzero
/// signs, not containing 0 after refinement) gives `[l, u]` with `l = ceil(a^(1/g))`,
/// `u = floor(b^(1/g))` on a grid of `m` bits: then `[l^g, u^g]` lies in `(a, b)`, and if the
/// exact signs of `q` at `l^g`, `u^g` (= those of `s` at `l`, `u`) are opposite and nonzero,
/// `[l, u]` holds exactly one root of `s` (`x -> x^g` is increasing on the positives). Each
/// sign costs one power and one evaluation of the sparse `q`. `None`: not set up (the caller
/// uses the dense path).
fn isolate_substituted(
    s: &ZPoly,
    g: usize,
    stats: &mut FilterStats,
    refine_bits: Option<u64>,
) -> Option<Vec<Bracket>> {
    let a = s.coeffs();
    let q = ZPoly::new(a.iter().step_by(g).cloned().collect());
    let mut inner = FilterStats::default();
    let zs = isolate_filtered(&q, &mut inner, refine_bits);
    stats.float_roots = inner.float_roots;
    stats.exact_windows = inner.exact_windows;
    stats.split_windows = inner.split_windows;
    stats.exact_fallback = inner.exact_fallback;
    stats.exact_race = inner.exact_race;
    let even = g.is_multiple_of(2);
    let mut pos: Vec<(Rational, Rational)> = Vec::new();
    let mut neg: Vec<(Rational, Rational)> = Vec::new();
    let (mut exact_pos, mut exact_neg): (Vec<Rational>, Vec<Rational>) = (Vec::new(), Vec::new());
    let ends: Vec<(Rational, Rational)> = zs.iter().map(|b| b.ends()).collect();
    // the fast path (module `substitute`): cells of x certified through q and interval powers
    let dq = refine_bits.map(|_| DdPoly::new(q.coeffs()));
    let mut cells: Vec<Bracket> = Vec::new();
    for (idx, z) in zs.iter().enumerate() {
        if let (Some(bits), Some(dq)) = (refine_bits, &dq) {
            // no other real root of q between the neighbouring brackets
            let half = Rational::from(1) / Rational::from(2);
            let (zlo, zhi) = &ends[idx];
            let lo_eff = match idx.checked_sub(1) {
                Some(p) => (&ends[p].1 + zlo) * &half,
                None => zlo - (abs_q(zlo) + Rational::from(1)),
            };
            let hi_eff = match ends.get(idx + 1) {
                Some(nx) => (&nx.0 + zhi) * &half,
                None => zhi + (abs_q(zhi) + Rational::from(1)),
            };
            let wide = (lo_eff, hi_eff);
            if let Some(c) = super::substitute::substituted_cells(&q, dq, z, &wide, g, bits) {
                cells.extend(c);
                continue;
            }
            debug("substitution: fast path declined a root");
        }
        let Some(mut cell) = to_cell(&q, z) else {
            debug("substitution: no cell for a root of q");
            return None;
        };
        if cell.width_log2_neg().is_some_and(|k| k < 4) {
            cell.refine(&q, 4).ok()?;
        }
        if let Some(b) = refine_bits {
            // the precision the caller will ask of x, through q (exact QIR on the short q):
            // relative width 2^-b of zeta gives relative width about 2^-b / g of x
            cell.refine_relative(&q, b + 8).ok()?;
        }
        // (a, b): an interval around zeta holding no other root of q, with nonzero end signs
        let (a, b) = match cell.exact_value() {
            None => (cell.lo(), cell.hi()),
            Some(zeta) => {
                let negative = zeta < 0;
                if negative && even {
                    continue;
                }
                let az = if negative {
                    -zeta.clone()
                } else {
                    zeta.clone()
                };
                let (n, d) = (az.numerator_ref(), az.denominator_ref());
                let (rn, rd) = (n.floor_root(g as u64), d.floor_root(g as u64));
                use crate::exact::traits::Pow;
                if (&rn).pow(g as u64) == *n && (&rd).pow(g as u64) == *d {
                    // x = zeta^(1/g) is rational: exact roots of s
                    let x = Rational::from(rn) / Rational::from(rd);
                    if negative {
                        exact_neg.push(-x);
                    } else {
                        exact_pos.push(x);
                    }
                    continue;
                }
                // irrational x: an interval strictly between the neighbouring brackets (which
                // hold the other roots of q), not containing 0
                let half = Rational::from(1) / Rational::from(2);
                let mut a = match idx.checked_sub(1) {
                    Some(p) => (&ends[p].1 + &zeta) * &half,
                    None => &zeta - Rational::from(1),
                };
                let mut b = match ends.get(idx + 1) {
                    Some(nx) => (&nx.0 + &zeta) * &half,
                    None => &zeta + Rational::from(1),
                };
                if !negative && a <= 0 {
                    a = &zeta * &half;
                }
                if negative && b >= 0 {
                    b = &zeta * &half;
                }
                for _ in 0..64 {
                    if q.sign_at(&a) != 0 && q.sign_at(&b) != 0 {
                        break;
                    }
                    a = (&a + &zeta) * &half;
                    b = (&b + &zeta) * &half;
                }
                if q.sign_at(&a) == 0 || q.sign_at(&b) == 0 {
                    return None;
                }
                (a, b)
            }
        };
        // cells never contain 0 in their interior (0 is on every grid), and 0 is not a root
        let negative = b <= 0;
        if negative && even {
            continue;
        }
        let (za, zb) = if negative { (-b, -a) } else { (a, b) };
        let Some((l, u)) = root_bracket(&q, &za, &zb, g, negative) else {
            debug("substitution: no bracket for a g-th root");
            return None;
        };
        if negative {
            neg.push((-u, -l));
        } else {
            pos.push((l, u));
        }
    }
    let mut out: Vec<(Rational, Rational)> = Vec::new();
    if even {
        out.extend(pos.iter().rev().map(|(l, u)| (-u.clone(), -l.clone())));
        out.extend(pos);
    } else {
        neg.reverse();
        out.extend(neg);
        out.extend(pos);
        out.sort_by(|x, y| x.0.cmp(&y.0));
    }
    let mut brackets: Vec<Bracket> = out
        .into_iter()
        .map(|(lo, hi)| Bracket::Rat { lo, hi })
        .collect();
    for x in exact_pos {
        if even {
            brackets.push(Bracket::Exact(-x.clone()));
        }
        brackets.push(Bracket::Exact(x));
    }
    brackets.extend(exact_neg.into_iter().map(Bracket::Exact));
    brackets.extend(cells);
    brackets.sort_by_cached_key(|b| b.ends().0);
    Some(brackets)
}

/// `[l, u]` isolating `zeta^(1/g)` for the root `zeta` of `q` in the cell `(za, zb)`,
/// `0 <= za < zb` (of `-zeta` for `negative`), see [`isolate_substituted`].
fn root_bracket(
    q: &ZPoly,
    za: &Rational,
    zb: &Rational,
    g: usize,
    negative: bool,
) -> Option<(Rational, Rational)> {
    let sq = |t: &Rational| -> i32 {
        let v = pow_rational(t, g);
        q.sign_at(&if negative { -v } else { v })
    };
    // grid bits: enough to resolve the cell's width after the g-th root
    let width = zb - za;
    let wbits = -log2_approx(&width);
    let mut m = wbits.max(0) + 8 + log2_approx(zb).unsigned_abs() as i64;
    for _ in 0..6 {
        let l = root_at(za, g, m, true);
        let u = root_at(zb, g, m, false);
        if l < u {
            let (sl, su) = (sq(&l), sq(&u));
            if sl != 0 && su != 0 && sl != su {
                return Some((l, u));
            }
        }
        m += 16 + m / 2;
    }
    None
}

/// `ceil(t^(1/g) 2^m) / 2^m` (`up`) or the floor, for `t >= 0`, exactly.
fn root_at(t: &Rational, g: usize, m: i64, up: bool) -> Rational {
    // t^(1/g) 2^m = (t 2^(m g))^(1/g); take the integer part of t 2^(m g) the right way
    let scaled = t * pow2(m * g as i64);
    let mode = if up {
        RoundingMode::Ceiling
    } else {
        RoundingMode::Floor
    };
    let n = Natural::rounding_from(&scaled, mode).0;
    let r = if up {
        n.ceiling_root(g as u64)
    } else {
        n.floor_root(g as u64)
    };
    Rational::from(r) * pow2(-m)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The complex Horner scheme `2^(k n) p(z)` the synthetic division replaced.
    fn gaussian_horner(a: &[Integer], cr: &Integer, ci: &Integer, k: i64) -> (Integer, Integer) {
        let n = a.len() - 1;
        let (xr, xi, kk) = if k >= 0 {
            (cr.clone(), ci.clone(), k as u64)
        } else {
            (cr << ((-k) as u64), ci << ((-k) as u64), 0)
        };
        let (mut r, mut i) = (a[n].clone(), Integer::from(0));
        for (j, c) in a[..n].iter().rev().enumerate() {
            let nr = &r * &xr - &i * &xi;
            let ni = &r * &xi + &i * &xr;
            r = nr;
            i = ni;
            if *c != 0 {
                r += c << (kk * (j as u64 + 1));
            }
        }
        (r, i)
    }

    #[test]
    fn gaussian_residual_is_complex_horner() {
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut next = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed
        };
        for case in 0..600 {
            let n = 1 + (next() % 30) as usize;
            let mut a: Vec<Integer> = (0..=n)
                .map(|j| {
                    let v = Integer::from((next() >> 1) as i64) << (next() % 70);
                    let v = if next() % 2 == 0 { -v } else { v };
                    if j < n && next() % 5 == 0 {
                        Integer::from(0)
                    } else {
                        v
                    }
                })
                .collect();
            if a[n] == 0 {
                a[n] = Integer::from(3);
            }
            let cr = Integer::from((next() as i64) >> (next() % 60)) << (next() % 40);
            let ci = Integer::from((next() as i64) >> (next() % 60)) << (next() % 40);
            let k = (next() % 140) as i64 - 20;
            assert_eq!(
                eval_gaussian(&a, &cr, &ci, k),
                gaussian_horner(&a, &cr, &ci, k),
                "case {case}"
            );
        }
    }

    #[test]
    fn integer_roots_near_rough_approximations() {
        // (x - 1)(x + 2)(x - 3)(x - 7): found from approximations off by up to about 1
        let s = ZPoly::from_i64s(&[42, 1, -8, 1]).mul(&ZPoly::from_i64s(&[-1, 1]));
        let approx = [(1.3, 0.0), (-2.2, 0.1), (3.6, 0.4), (6.2, -0.5)];
        let b = integer_roots_near(&s, &approx).unwrap();
        let got: Vec<Rational> = b.iter().map(|x| x.ends().0).collect();
        assert_eq!(
            got,
            [-2, 1, 3, 7].map(Rational::from).to_vec(),
            "the four roots, increasing"
        );
        // an approximation with no integer root near it: declined
        assert!(
            integer_roots_near(&s, &[(1.3, 0.0), (-2.2, 0.1), (3.6, 0.4), (9.2, 0.0)]).is_none()
        );
        // not monic (2x - 1)(x - 1): declined without evaluating
        let t = ZPoly::from_i64s(&[1, -3, 2]);
        assert!(integer_roots_near(&t, &[(0.5, 0.0), (1.0, 0.0)]).is_none());
        // two approximations of the same root cannot both take it
        let u = ZPoly::from_i64s(&[2, -3, 1]); // (x - 1)(x - 2)
        assert!(integer_roots_near(&u, &[(1.0, 0.0), (0.9, 0.0)]).is_none());
        assert_eq!(
            integer_roots_near(&u, &[(1.0, 0.0), (1.4, 0.0)]).map(|b| b.len()),
            Some(2)
        );
    }
}
