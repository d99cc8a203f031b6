//! Bifurcations along a ray `k = kappa u` (`u` fixed, `0 < kappa <= kappa_max`): the values of
//! `kappa` where the number of equilibria (or of Lyapunov-stable ones) changes, as real
//! algebraic numbers, and the exact counts between them.
//!
//! The generic curves depend on `k` only through `lambda = kappa^2`, linearly
//! (`G1 = |m|^2 - lambda (alpha.u)^2`, `G2 = 4 m.J.n - lambda (alpha.u)(m.u)`), so for one
//! projection `T` (certified at `kappa = 1`) the resultant is a polynomial `R(x; lambda)` of
//! degree at most 9 in `lambda`, and `R = iso(x)^2 Q(x; lambda) prod (x - x_i)^{r_i}` with the
//! `lambda`-free isotropic factor and eigenvector points. The real count can change only where
//! the system has a real multiple solution, hence only at a real root of one of
//!
//! - `Disc_x Q` (formal degree `d = deg_x Q`): two points merge (or a point is degenerate),
//! - `lc_x Q`: a point crosses the line at infinity of the chart,
//! - `Q(x_i; lambda)`: a generic point meets an eigenvector point,
//! - for each eigenvector case, `Disc_t` and the leading coefficient of its circle polynomial
//!   (in `kappa`, turned into `lambda` through `P(kappa) P(-kappa)`).
//!
//! Each is computed exactly by evaluation at integer `lambda` (or `kappa`) and interpolation,
//! checked at one more point. Between consecutive candidate values the counts are constant
//! (each real solution is simple there and moves continuously), and so is the Lyapunov count
//! (`det C = 0` at an equilibrium makes it a multiple solution); they are computed exactly by
//! [`DirectProblem::solve`] at a rational sample `kappa`. Candidates where nothing changes are
//! dropped.

use super::{eliminant, special, DirectError, DirectOptions, DirectProblem, LyapunovTest};
use crate::exact::{Integer, Rational, RationalInterval};
use crate::gyrostat::frame::Vec3;
use crate::poly::{split, QPoly, ZPoly};
use crate::resultant::sylvester_resultant;
use crate::roots::RealAlgebraic;
use std::cmp::Ordering;

/// One interval of `kappa` with constant counts. Serde (write only): the ends as
/// [`RealAlgebraic`]s (`null` for `kappa = 0` and `kappa_max`), `sample` exactly.
#[derive(Debug, Clone, serde::Serialize)]
pub struct BifurcationInterval {
    /// Lower end as `lambda = kappa^2` (`None`: `kappa = 0`, excluded).
    pub lo: Option<RealAlgebraic>,
    /// Upper end as `lambda = kappa^2` (`None`: `kappa_max`, included).
    pub hi: Option<RealAlgebraic>,
    /// The rational `kappa` where the counts were computed.
    #[serde(with = "crate::exact::serde_rational")]
    pub sample: Rational,
    /// The exact number of equilibria on the open interval.
    pub equilibria: usize,
    /// The number of Lyapunov-stable ones (`C` positive definite); `None` if a test was
    /// undecided at the sample.
    pub lyapunov: Option<usize>,
}

/// The answer of [`bifurcations`]. Serde (write only): every field, exactly.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Bifurcations {
    /// The bifurcation values as `lambda = kappa^2`, increasing, each a real algebraic number.
    pub values: Vec<RealAlgebraic>,
    /// The intervals between them, in order, from `kappa = 0` to `kappa_max`.
    pub intervals: Vec<BifurcationInterval>,
    /// The largest `kappa`.
    #[serde(with = "crate::exact::serde_rational")]
    pub kappa_max: Rational,
}

/// An enclosure of `kappa = sqrt(lambda)` with ends on the grid `2^-bits`.
pub fn kappa_enclosure(lambda: &RealAlgebraic, bits: u64) -> RationalInterval {
    let mut l = lambda.clone();
    l.refine(2 * bits as i64 + 8);
    let (lo, hi) = l.interval();
    RationalInterval::new(lo, hi)
        .sqrt(bits)
        .expect("lambda > 0")
}

fn undecided(reason: impl Into<String>) -> DirectError {
    DirectError::Undecided {
        reason: reason.into(),
    }
}

/// Newton interpolation over `Q` through `(x_i, y_i)`.
fn interpolate(xs: &[Rational], ys: &[Rational]) -> QPoly {
    let n = xs.len();
    let mut c = ys.to_vec();
    for level in 1..n {
        for i in (level..n).rev() {
            c[i] = (&c[i] - &c[i - 1]) / (&xs[i] - &xs[i - level]);
        }
    }
    let mut p = QPoly::constant(c[n - 1].clone());
    for i in (0..n - 1).rev() {
        let lin = QPoly::new(vec![-xs[i].clone(), Rational::from(1u32)]);
        p = p.mul(&lin).add(&QPoly::constant(c[i].clone()));
    }
    p
}

/// Interpolates `f(lambda)` of degree at most `deg` from `deg + 1` integer points and checks it
/// at one more.
fn interpolate_checked(
    deg: usize,
    mut f: impl FnMut(i64) -> Option<Rational>,
) -> Result<QPoly, DirectError> {
    let xs: Vec<Rational> = (1..=deg as i64 + 1).map(Rational::from).collect();
    let ys: Vec<Rational> = (1..=deg as i64 + 1)
        .map(&mut f)
        .collect::<Option<_>>()
        .ok_or_else(|| undecided("an evaluation of the eliminant failed"))?;
    let p = interpolate(&xs, &ys);
    let extra = deg as i64 + 2;
    let check = f(extra).ok_or_else(|| undecided("an evaluation of the eliminant failed"))?;
    if p.eval(&Rational::from(extra)) != check {
        return Err(undecided(
            "interpolation check failed (degree bound exceeded)",
        ));
    }
    Ok(p)
}

fn zpoly_of(q: &QPoly) -> ZPoly {
    q.to_zpoly_with_denominator().0
}

/// `P(kappa) P(-kappa)` as a polynomial in `lambda = kappa^2`.
fn even_part(p: &ZPoly) -> ZPoly {
    let neg = ZPoly::new(
        p.coeffs()
            .iter()
            .enumerate()
            .map(|(i, c)| if i % 2 == 1 { -c.clone() } else { c.clone() })
            .collect(),
    );
    let prod = p.mul(&neg);
    ZPoly::new(prod.coeffs().iter().step_by(2).cloned().collect())
}

/// Bifurcation values and exact counts along the ray `k = kappa u`, `0 < kappa <= kappa_max`.
///
/// Errors: bad `u` or `kappa_max` (an undecided error naming the field), a continuum along the
/// ray, or a failed certification (every projection rejected, an interpolation check failed).
pub fn bifurcations(
    j: &Vec3,
    u: &Vec3,
    kappa_max: &Rational,
    opts: &DirectOptions,
) -> Result<Bifurcations, DirectError> {
    if u.iter().all(|c| *c == 0u32) {
        return Err(undecided("k-direction: the direction must be nonzero"));
    }
    if *kappa_max <= 0u32 {
        return Err(undecided("kappa-max: must be positive"));
    }
    let base = DirectProblem::from_rationals(j.clone(), u.clone())
        .map_err(|e| undecided(e.to_string()))?;
    let cases =
        special::cases(j, u).map_err(|r| undecided(format!("continuum along the ray: {r}")))?;
    let (jz, uz) = base.integer_data();
    let spurious: Vec<Vec3> = cases.iter().map(|c| c.dir.clone()).collect();
    let mut proj = None;
    for attempt in 0..opts.max_projections {
        if let Ok(p) = eliminant::project(eliminant::matrix(attempt), &jz, &uz, &spurious) {
            proj = Some(p);
            break;
        }
    }
    let proj = proj.ok_or_else(|| undecided("no generic projection at kappa = 1"))?;
    let t = proj.t.clone();
    let xs: Vec<Rational> = spurious
        .iter()
        .map(|p| {
            let y = eliminant::solve3(&t, p);
            &y[0] / &y[1]
        })
        .collect();
    let lin: Vec<QPoly> = xs
        .iter()
        .map(|x| QPoly::new(vec![-x.clone(), Rational::from(1u32)]))
        .collect();
    // R(x; lambda) / iso^2 at integer lambda, exactly over Q
    let reduced = |lam: i64| -> Option<QPoly> {
        let (r, iso) = eliminant::resultant_at(&t, &jz, &uz, &Integer::from(lam))?;
        let iso2 = iso.mul(&iso).to_qpoly();
        let (q, rem) = r.to_qpoly().div_rem(&iso2).ok()?;
        rem.is_zero().then_some(q)
    };
    // the generic multiplicities of the eigenvector points
    let mut mult = vec![usize::MAX; xs.len()];
    for lam in [1i64, 2, 3] {
        let mut q =
            reduced(lam).ok_or_else(|| undecided("the isotropic factor does not divide"))?;
        for (i, l) in lin.iter().enumerate() {
            let mut r = 0;
            while let Ok((d, rem)) = q.div_rem(l) {
                if !rem.is_zero() || q.degree().unwrap_or(0) == 0 {
                    break;
                }
                q = d;
                r += 1;
            }
            mult[i] = mult[i].min(r);
        }
    }
    let q_at = |lam: i64| -> Option<QPoly> {
        let mut q = reduced(lam)?;
        for (i, l) in lin.iter().enumerate() {
            for _ in 0..mult[i] {
                let (d, rem) = q.div_rem(l).ok()?;
                if !rem.is_zero() {
                    return None;
                }
                q = d;
            }
        }
        Some(q)
    };
    let samples: Vec<QPoly> = (1..=11).map(q_at).collect::<Option<_>>().ok_or_else(|| {
        undecided("an eigenvector point has a lower multiplicity at a sample lambda")
    })?;
    let d = samples
        .iter()
        .map(|q| q.degree().unwrap_or(0))
        .max()
        .unwrap_or(0);
    // Q(x; lambda) coefficient by coefficient (degree <= 9 in lambda)
    let mut coeffs_l: Vec<QPoly> = Vec::with_capacity(d + 1);
    for i in 0..=d {
        let c = interpolate_checked(9, |lam| {
            samples
                .get(lam as usize - 1)
                .map_or_else(|| q_at(lam).map(|q| q.coeff(i)), |q| Some(q.coeff(i)))
        })?;
        coeffs_l.push(c);
    }
    // clear denominators: an integer polynomial in (x, lambda)
    let mut den = Integer::from(1u32);
    for c in &coeffs_l {
        for a in c.coeffs() {
            let (_, dd) = split(a);
            den = lcm(&den, &dd);
        }
    }
    let denq = Rational::from(den);
    let qz: Vec<ZPoly> = coeffs_l
        .iter()
        .map(|c| {
            ZPoly::new(
                c.coeffs()
                    .iter()
                    .map(|a| Integer::try_from(a * &denq).expect("integral"))
                    .collect(),
            )
        })
        .collect();
    let q_int = |lam: &Integer| -> ZPoly {
        let l = lam.clone();
        ZPoly::new(qz.iter().map(|c| c.eval(&l)).collect())
    };
    let mut candidates: Vec<ZPoly> = Vec::new();
    if d >= 1 {
        // the discriminant, formal degrees (d, d - 1): degree <= 9 (2d - 1) in lambda
        let bound = 9 * (2 * d - 1);
        let disc = interpolate_checked(bound, |lam| {
            let f = q_int(&Integer::from(lam));
            let g = f.derivative();
            sylvester_resultant(&f, d, &g, d - 1)
                .ok()
                .map(Rational::from)
        })?;
        if disc.is_zero() {
            return Err(undecided(
                "the eliminant is not square-free along the ray (discriminant identically 0)",
            ));
        }
        candidates.push(zpoly_of(&disc));
        candidates.push(qz[d].clone());
    }
    for x in &xs {
        // Q(x_i; lambda): a generic point meets an eigenvector point
        let vals = interpolate_checked(9, |lam| Some(q_int(&Integer::from(lam)).eval_rational(x)))?;
        if !vals.is_zero() {
            candidates.push(zpoly_of(&vals));
        }
    }
    // eigenvector cases: the circle polynomial in t with k = kappa u, coefficients in kappa
    for (ci, _) in cases.iter().enumerate() {
        let circle_at = |kap: i64| -> Option<QPoly> {
            let k: Vec3 = [0, 1, 2].map(|i| &u[i] * Rational::from(kap));
            let cs = special::cases(j, &k).ok()?;
            cs.get(ci).map(|c| c.poly.clone())
        };
        let dt = (1..=3)
            .filter_map(circle_at)
            .map(|p| p.degree().unwrap_or(0))
            .max()
            .unwrap_or(0);
        if dt == 0 {
            continue;
        }
        let lc = interpolate_checked(4, |kap| circle_at(kap).map(|p| p.coeff(dt)))?;
        let disc = interpolate_checked(4 * (2 * dt - 1), |kap| {
            let p = circle_at(kap)?;
            sylvester_resultant(&p, dt, &p.derivative(), dt - 1).ok()
        })?;
        for c in [lc, disc] {
            if !c.is_zero() {
                candidates.push(even_part(&zpoly_of(&c)));
            }
        }
    }
    // the candidate values 0 < lambda < lambda_max, distinct, increasing
    let lambda_max = kappa_max * kappa_max;
    let lmax = RealAlgebraic::from_rational(&lambda_max);
    let zero = RealAlgebraic::from_rational(&Rational::from(0u32));
    let mut values: Vec<RealAlgebraic> = Vec::new();
    for c in candidates {
        if c.degree().unwrap_or(0) == 0 {
            continue;
        }
        let roots = RealAlgebraic::real_roots(&c.primitive_part())
            .map_err(|e| undecided(format!("isolation of a candidate polynomial: {e}")))?;
        for r in roots {
            if r.compare(&zero) == Ordering::Greater && r.compare(&lmax) == Ordering::Less {
                values.push(r);
            }
        }
    }
    values.sort_by(|a, b| a.compare(b));
    values.dedup_by(|a, b| a.compare(b) == Ordering::Equal);
    // samples and exact counts
    let mut intervals: Vec<BifurcationInterval> = Vec::new();
    let n = values.len();
    for i in 0..=n {
        let lo = if i == 0 {
            None
        } else {
            Some(values[i - 1].clone())
        };
        let hi = if i == n {
            None
        } else {
            Some(values[i].clone())
        };
        let sample = sample_between(lo.as_ref(), hi.as_ref(), kappa_max);
        let k: Vec3 = [0, 1, 2].map(|c| &u[c] * &sample);
        let p =
            DirectProblem::from_rationals(j.clone(), k).map_err(|e| undecided(e.to_string()))?;
        let s = p.solve(opts)?;
        let equilibria = s
            .count()
            .ok_or_else(|| undecided("a continuum at a sample point"))?;
        let mut ly = Some(0usize);
        for e in &s.equilibria {
            match e.lyapunov {
                LyapunovTest::PositiveDefinite => ly = ly.map(|x| x + 1),
                LyapunovTest::Undecided => ly = None,
                _ => {}
            }
        }
        intervals.push(BifurcationInterval {
            lo,
            hi,
            sample,
            equilibria,
            lyapunov: ly,
        });
    }
    // merge intervals with the same counts
    let mut merged: Vec<BifurcationInterval> = Vec::new();
    let mut kept = Vec::new();
    for iv in intervals {
        if let Some(last) = merged.last_mut() {
            if last.equilibria == iv.equilibria && last.lyapunov == iv.lyapunov {
                last.hi = iv.hi;
                continue;
            }
            kept.push(iv.lo.clone().expect("an interior end"));
        }
        merged.push(iv);
    }
    Ok(Bifurcations {
        values: kept,
        intervals: merged,
        kappa_max: kappa_max.clone(),
    })
}

/// A short rational `kappa` with `lo < kappa^2 < hi` (ends `None`: 0 and `kappa_max`, the
/// latter allowed).
fn sample_between(
    lo: Option<&RealAlgebraic>,
    hi: Option<&RealAlgebraic>,
    kmax: &Rational,
) -> Rational {
    let mut bits = 16u64;
    loop {
        let a = match lo {
            None => Rational::from(0u32),
            Some(l) => kappa_enclosure(l, bits).hi,
        };
        let b = match hi {
            None => kmax.clone(),
            Some(h) => kappa_enclosure(h, bits).lo,
        };
        if a < b {
            if hi.is_none() && lo.is_some() {
                // any point of (a, kmax]: prefer a short one
                return shortest_in(&a, &b, true);
            }
            return shortest_in(&a, &b, false);
        }
        bits *= 2;
    }
}

/// The dyadic with the fewest bits in `(a, b)` (or `(a, b]` if `closed_hi`).
fn shortest_in(a: &Rational, b: &Rational, closed_hi: bool) -> Rational {
    use crate::exact::traits::Floor;
    if closed_hi && b.denominator_ref() == &1u32 && a < b {
        return b.clone();
    }
    let mut p = 0u32;
    loop {
        let s = Rational::from(Integer::from(1u32) << p);
        let m = ((a + b) / Rational::from(2u32) * &s).floor();
        // candidates m/s and (m+1)/s
        for c in [
            Rational::from(m.clone()) / &s,
            Rational::from(m + Integer::from(1u32)) / &s,
        ] {
            if c > *a && (c < *b || (closed_hi && c == *b)) {
                return c;
            }
        }
        p += 1;
    }
}

fn lcm(a: &Integer, b: &Integer) -> Integer {
    use crate::exact::traits::Gcd;
    let g = Integer::from(a.unsigned_abs_ref().gcd(b.unsigned_abs_ref()));
    Integer::from((a * b).unsigned_abs_ref().clone()) / g
}
