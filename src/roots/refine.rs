//! Refinement of isolating cells: Abbott's quadratic interval refinement (QIR) with bisection.
//!
//! A cell `(c / 2^k, (c + 1) / 2^k)` holds exactly one root of the square-free `p`, and `p` has
//! the nonzero sign `s` at the lower end and `-s` at the upper end. A QIR step with `N = 2^t`
//! rounds the secant point `lambda = p(a) / (p(a) - p(b))` to the grid `m / N` and tests the grid
//! cell next to it: if the signs prove the root is in the cell `(a + j w, a + (j + 1) w)`
//! (`w = 2^(-k-t)`), the step succeeds and `N` is squared (quadratic convergence near a simple
//! root, Abbott 2006); otherwise one bisection step is made and `N` is reduced to `sqrt N`.
//! Correctness never depends on the secant: every new cell has opposite exact signs at its
//! ends and lies inside the old one, so it isolates the same root.

#[cfg(test)]
use super::dyadic::sign_dyadic;
use super::dyadic::{eval_dyadic, int_sign};
use crate::exact::traits::Abs;
use crate::exact::Integer;

/// The outcome of a refinement.
pub(crate) enum Refined {
    /// The root is in the open cell `(c / 2^k, (c + 1) / 2^k)`.
    Cell(Integer, i64),
    /// The root is exactly `c / 2^k`.
    Exact(Integer, i64),
}

/// Rescales a value `V_k(x)` (see [`eval_dyadic`]) from level `k` to level `kk >= k`:
/// `V_k(x) = 2^(n max(k, 0)) p(x)`.
fn rescale(v: Integer, n: u64, k: i64, kk: i64) -> Integer {
    let sh = n * (kk.max(0) - k.max(0)) as u64;
    if sh == 0 {
        v
    } else {
        v << sh
    }
}

/// Refines the cell `(c, k)` (sign `s_lo != 0` of `p` at its lower end, opposite sign at the
/// upper end) until `k >= target`. The values at both ends are carried from step to step, so a
/// successful QIR step costs two polynomial evaluations.
pub(crate) fn refine_cell(
    a: &[Integer],
    mut c: Integer,
    mut k: i64,
    s_lo: i32,
    target: i64,
) -> Refined {
    let one = Integer::from(1);
    let n = (a.len() - 1) as u64;
    let mut t: u64 = 2;
    let mut va = eval_dyadic(a, &c, k);
    let mut vb = eval_dyadic(a, &(&c + &one), k);
    if target - k > 16 {
        if let Some(hit) = float_jump(a, &c, k, s_lo, target - 6) {
            match hit {
                Jump::Exact(d, l) => return Refined::Exact(d, l),
                Jump::Cell(d, l, na, nb) => {
                    c = d;
                    k = l;
                    va = na;
                    vb = nb;
                    t = 8;
                }
            }
        }
    }
    while k < target {
        let remaining = (target - k) as u64;
        let tt = t.min(remaining.max(1));
        let den = (&va - &vb).abs();
        let n_cells = &one << tt;
        // m = round(N |va| / |va - vb|) in [0, N]
        let num = ((&va).abs() << (tt + 1)) + &den;
        let m = num / (&den << 1u64);
        let kk = k + tt as i64;
        let base = &c << tt;
        let top = &base + &n_cells;
        // candidate grid cell [d, d + 1] at level kk, with its end values
        let mut next: Option<(Integer, Integer, Integer)> = None;
        let probe = |d: &Integer| eval_dyadic(a, d, kk);
        let sg = |v: &Integer| int_sign(v);
        if m == 0 {
            let d = &base + &one;
            let v = probe(&d);
            if sg(&v) == 0 {
                return Refined::Exact(d, kk);
            }
            if sg(&v) != s_lo {
                next = Some((base.clone(), rescale(va.clone(), n, k, kk), v));
            }
        } else if m == n_cells {
            let d = &top - &one;
            let v = probe(&d);
            if sg(&v) == 0 {
                return Refined::Exact(d, kk);
            }
            if sg(&v) == s_lo {
                next = Some((d, v, rescale(vb.clone(), n, k, kk)));
            }
        } else {
            let d = &base + &m;
            let v = probe(&d);
            if sg(&v) == 0 {
                return Refined::Exact(d, kk);
            }
            if sg(&v) == s_lo {
                // root in (d, upper end): test d + 1
                let d1 = &d + &one;
                if d1 == top {
                    next = Some((d, v, rescale(vb.clone(), n, k, kk)));
                } else {
                    let v1 = probe(&d1);
                    if sg(&v1) == 0 {
                        return Refined::Exact(d1, kk);
                    }
                    if sg(&v1) != s_lo {
                        next = Some((d, v, v1));
                    }
                }
            } else {
                // root in (lower end, d): test d - 1
                let d1 = &d - &one;
                if d1 == base {
                    next = Some((d1, rescale(va.clone(), n, k, kk), v));
                } else {
                    let v1 = probe(&d1);
                    if sg(&v1) == 0 {
                        return Refined::Exact(d1, kk);
                    }
                    if sg(&v1) == s_lo {
                        next = Some((d1, v1, v));
                    }
                }
            }
        }
        match next {
            Some((nc, na, nb)) => {
                c = nc;
                k = kk;
                va = na;
                vb = nb;
                t = (t * 2).min(1 << 20);
            }
            None => {
                t = (t / 2).max(1);
                let mid = Integer::from(2) * &c + &one;
                let vm = eval_dyadic(a, &mid, k + 1);
                let sm = int_sign(&vm);
                if sm == 0 {
                    return Refined::Exact(mid, k + 1);
                }
                if sm == s_lo {
                    vb = rescale(vb, n, k, k + 1);
                    va = vm;
                    c = mid;
                } else {
                    va = rescale(va, n, k, k + 1);
                    vb = vm;
                    c = mid - &one;
                }
                k += 1;
            }
        }
    }
    Refined::Cell(c, k)
}

enum Jump {
    Exact(Integer, i64),
    Cell(Integer, i64, Integer, Integer),
}

/// A certified jump to a fine cell guided by a floating-point Newton iteration.
///
/// Newton's method in `f64` (on coefficients scaled to fit) proposes `x`; the grid cell of level
/// `l` around it, clamped inside the isolating cell `(c, k)`, is accepted only if the exact signs
/// at its ends differ (then it holds the root: it lies in the isolating cell, which has no other
/// root). One neighbour is tried when the float lands one cell off. `None`: no certified jump
/// (the caller continues with QIR from the original cell). The float never decides anything.
fn float_jump(a: &[Integer], c: &Integer, k: i64, s_lo: i32, l: i64) -> Option<Jump> {
    use crate::exact::traits::RoundingFrom;
    use crate::exact::traits::RoundingMode;
    let maxb = a.iter().map(super::dyadic::bits).max()?;
    let sh = maxb.saturating_sub(60);
    let f: Vec<f64> = a
        .iter()
        .map(|x| f64::rounding_from(&(x >> sh), RoundingMode::Nearest).0)
        .collect();
    let cf = f64::rounding_from(c, RoundingMode::Nearest).0;
    let scale = (2.0f64).powi(-(k.clamp(-1000, 1000) as i32));
    let lo = cf * scale;
    let hi = (cf + 1.0) * scale;
    if !(lo.is_finite() && hi.is_finite()) {
        return None;
    }
    let mut x = 0.5 * (lo + hi);
    for _ in 0..12 {
        let (mut v, mut dv) = (0.0f64, 0.0f64);
        for ci in f.iter().rev() {
            dv = dv * x + v;
            v = v * x + ci;
        }
        if !(v.is_finite() && dv.is_finite()) || dv == 0.0 {
            return None;
        }
        let nx = (x - v / dv).clamp(lo, hi);
        let done = (nx - x).abs() <= 1e-17 * nx.abs().max(f64::MIN_POSITIVE);
        x = nx;
        if done {
            break;
        }
    }
    // d = floor(x 2^l) exactly, from the binary form of x
    if x == 0.0 || !x.is_finite() {
        return None;
    }
    let bits = x.abs().to_bits();
    let exp = ((bits >> 52) & 0x7ff) as i64;
    let mant = if exp == 0 {
        (bits & ((1 << 52) - 1)) << 1
    } else {
        (bits & ((1 << 52) - 1)) | (1 << 52)
    };
    let e2 = exp.max(1) - 1075 + l; // x 2^l = mant 2^e2
    let mut d = Integer::from(mant);
    if x < 0.0 {
        d = -d;
    }
    d = if e2 >= 0 {
        d << (e2 as u64)
    } else {
        d >> ((-e2) as u64)
    }; // floor for both signs
       // clamp inside the isolating cell
    let rel = (l - k) as u64;
    let first = c << rel;
    let last = ((c + Integer::from(1)) << rel) - Integer::from(1);
    if d < first {
        d = first.clone();
    }
    if d > last {
        d = last.clone();
    }
    let one = Integer::from(1);
    let va = eval_dyadic(a, &d, l);
    let sa = int_sign(&va);
    if sa == 0 {
        return Some(Jump::Exact(d, l));
    }
    let d1 = &d + &one;
    let vb = eval_dyadic(a, &d1, l);
    let sb = int_sign(&vb);
    if sb == 0 {
        return Some(Jump::Exact(d1, l));
    }
    if sa == s_lo && sb != s_lo {
        return Some(Jump::Cell(d, l, va, vb));
    }
    if sa != s_lo && d > first {
        // root to the left: try the cell [d - 1, d]
        let d0 = &d - &one;
        let v0 = eval_dyadic(a, &d0, l);
        let s0 = int_sign(&v0);
        if s0 == 0 {
            return Some(Jump::Exact(d0, l));
        }
        if s0 == s_lo {
            return Some(Jump::Cell(d0, l, v0, va));
        }
    }
    if sb == s_lo && d1 <= last {
        // root to the right: try the cell [d + 1, d + 2]
        let d2 = &d1 + &one;
        let v2 = eval_dyadic(a, &d2, l);
        let s2 = int_sign(&v2);
        if s2 == 0 {
            return Some(Jump::Exact(d2, l));
        }
        if s2 != s_lo {
            return Some(Jump::Cell(d1, l, vb, v2));
        }
    }
    None
}

/// One bisection step of the cell `(c, k)`.
#[cfg(test)]
pub(crate) fn bisect(a: &[Integer], c: &Integer, k: i64, s_lo: i32) -> Refined {
    let mid = Integer::from(2) * c + Integer::from(1);
    let s = sign_dyadic(a, &mid, k + 1);
    if s == 0 {
        Refined::Exact(mid, k + 1)
    } else if s == s_lo {
        Refined::Cell(mid, k + 1)
    } else {
        Refined::Cell(mid - Integer::from(1), k + 1)
    }
}

/// Pure bisection down to `k >= target` (the reference twin of [`refine_cell`] in tests).
#[cfg(test)]
pub(crate) fn refine_bisection(
    a: &[Integer],
    mut c: Integer,
    mut k: i64,
    s_lo: i32,
    target: i64,
) -> Refined {
    while k < target {
        match bisect(a, &c, k, s_lo) {
            Refined::Cell(nc, nk) => {
                c = nc;
                k = nk;
            }
            exact => return exact,
        }
    }
    Refined::Cell(c, k)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::poly::ZPoly;

    fn agree(p: &ZPoly, c: i64, k: i64, target: i64) {
        let a = p.coeffs();
        let c = Integer::from(c);
        let s = sign_dyadic(a, &c, k);
        let q = refine_cell(a, c.clone(), k, s, target);
        let b = refine_bisection(a, c, k, s, target);
        match (q, b) {
            (Refined::Cell(c1, k1), Refined::Cell(c2, k2)) => {
                // both cells contain the same root: they nest after aligning levels
                assert!(k1 >= target && k2 == target);
                let shift = (k1 - k2) as u64;
                assert_eq!(&c1 >> shift, c2, "QIR cell lies inside the bisection cell");
            }
            (Refined::Exact(c1, k1), Refined::Exact(c2, k2)) => {
                assert_eq!(
                    super::super::dyadic::dyadic_to_rational(&c1, k1),
                    super::super::dyadic::dyadic_to_rational(&c2, k2)
                );
            }
            (Refined::Exact(c1, k1), Refined::Cell(c2, k2)) => {
                // QIR may land on a dyadic root below bisection's resolution only if it is in
                // the bisection cell
                let x = super::super::dyadic::dyadic_to_rational(&c1, k1);
                let lo = super::super::dyadic::dyadic_to_rational(&c2, k2);
                let hi = super::super::dyadic::dyadic_to_rational(&(c2 + Integer::from(1)), k2);
                assert!(lo <= x && x <= hi);
            }
            (Refined::Cell(..), Refined::Exact(..)) => {
                panic!("bisection found an exact root QIR missed")
            }
        }
    }

    #[test]
    fn qir_agrees_with_bisection() {
        // sqrt 2 in (1, 2): cell c = 1, k = 0
        agree(&ZPoly::from_i64s(&[-2, 0, 1]), 1, 0, 200);
        // cube root of 3 in (1, 2), 1000 bits
        agree(&ZPoly::from_i64s(&[-3, 0, 0, 1]), 1, 0, 1000);
        // a dyadic root 5/8 inside (0, 1): exact hit by both
        agree(&ZPoly::from_i64s(&[-5, 8]), 0, 0, 50);
        // root 1/3 (never dyadic) in (1/4, 1/2)
        agree(&ZPoly::from_i64s(&[-1, 3]), 1, 2, 300);
    }
}

/// A polynomial prepared for `f64` work: midpoints (for Newton's method) and midpoint-radius
/// enclosures (for certified signs) of the coefficients scaled by one power of two.
pub(crate) struct FloatPoly {
    mr: Vec<super::midrad::MidRad>,
}

impl FloatPoly {
    /// Prepares the integer polynomial `a` (coefficients lowest degree first).
    pub(crate) fn new(a: &[Integer]) -> FloatPoly {
        FloatPoly {
            mr: super::midrad::poly_from_integers(a),
        }
    }

    /// The exact sign of `p(x)` if the enclosure decides it (a positive scaling of `p`).
    ///
    /// Horner's scheme on enclosures: `acc <- acc x + a_i` with
    /// `m = fl(fl(m_acc x) + m_i)` and radius
    /// `(r_acc |x| + 2^-52 |fl(m_acc x)| + r_i + 2^-52 |m|) (1 + 2^-50) + 2^-1072`, which bounds
    /// the two roundings of the midpoint and the five of the radius expression.
    pub(crate) fn sign_at(&self, x: f64) -> Option<i32> {
        use super::midrad::MidRad;
        const EPS: f64 = f64::EPSILON;
        const GROW: f64 = 1.0 + 4.0 * f64::EPSILON;
        const TINY: f64 = f64::from_bits(4);
        let ax = x.abs();
        let mut acc = MidRad::ZERO;
        for c in self.mr.iter().rev() {
            let p = acc.m * x;
            let m = p + c.m;
            let r = (acc.r * ax + p.abs() * EPS + c.r + m.abs() * EPS) * GROW + TINY;
            acc = MidRad { m, r };
        }
        acc.sign()
    }

    /// Newton's method in `f64` from `x0`, kept inside `[lo, hi]`: a proposal only.
    fn newton(&self, x0: f64, lo: f64, hi: f64) -> f64 {
        let mut x = x0;
        for _ in 0..30 {
            let (mut v, mut dv) = (0.0f64, 0.0f64);
            for c in self.mr.iter().rev() {
                dv = dv * x + v;
                v = v * x + c.m;
            }
            if !(v.is_finite() && dv.is_finite()) || dv == 0.0 {
                break;
            }
            let nx = (x - v / dv).clamp(lo, hi);
            let done = (nx - x).abs() <= 4.0 * f64::EPSILON * nx.abs();
            x = nx;
            if done {
                break;
            }
        }
        x
    }
}

/// A certified `f64` enclosure `[lo, hi]` of the root of the square-free `p` isolated by the
/// closed cell `(c / 2^k, (c + 1) / 2^k)`, of relative width about `2^-bits` (`bits <= 50`),
/// or `None` (then nothing is claimed).
///
/// The cell is first narrowed by bisection with certified signs ([`FloatPoly::sign_at`], which
/// keeps the root between ends of opposite exact signs) to relative width `1/16`; then
/// Newton's method in `f64` proposes `x`; `[lo, hi] = [x - d, x + d]` with `d = 2^-bits |x|`,
/// clamped into the cell, is accepted only if [`FloatPoly::sign_at`] decides opposite nonzero
/// signs at `lo` and `hi`: then `p` has a root in `(lo, hi)` (intermediate values), and since
/// `[lo, hi]` lies in the cell, whose closure holds exactly one root, it is that root.
pub(crate) fn float_enclosure(
    fp: &FloatPoly,
    c: &Integer,
    k: i64,
    bits: i32,
) -> Option<(f64, f64)> {
    use crate::exact::traits::ExactFrom;
    // the cell ends, exactly (else give up)
    if super::dyadic::bits(c) > 52 || !(-1000..=1000).contains(&k) {
        return None;
    }
    let cf = i64::exact_from(c) as f64; // exact: |c| < 2^53
    let lo_c = super::midrad::ldexp(cf, -k);
    let hi_c = super::midrad::ldexp(cf + 1.0, -k);
    if !(lo_c.is_finite() && hi_c.is_finite()) || lo_c >= hi_c {
        return None;
    }
    // narrow the cell by bisection with certified signs until it is relatively small, so that
    // Newton's method starts close to the root (each step keeps opposite exact signs)
    let (mut lo_c, mut hi_c) = (lo_c, hi_c);
    let s_lo = fp.sign_at(lo_c)?;
    if s_lo == 0 {
        return Some((lo_c, lo_c));
    }
    for _ in 0..80 {
        if hi_c - lo_c <= 0.0625 * lo_c.abs().max(hi_c.abs()) {
            break;
        }
        let mid = 0.5 * (lo_c + hi_c);
        if !(lo_c < mid && mid < hi_c) {
            break;
        }
        match fp.sign_at(mid) {
            // undecided: too close to the root for the enclosure; let Newton take over
            None => break,
            Some(0) => return Some((mid, mid)),
            Some(s) if s == s_lo => lo_c = mid,
            Some(_) => hi_c = mid,
        }
    }
    let x = fp.newton(0.5 * (lo_c + hi_c), lo_c, hi_c);
    let d = super::midrad::ldexp(x.abs().max(f64::MIN_POSITIVE), -i64::from(bits));
    let lo = (x - d).max(lo_c);
    let hi = (x + d).min(hi_c);
    if lo.partial_cmp(&hi) != Some(std::cmp::Ordering::Less) {
        return None;
    }
    let (sl, sh) = (fp.sign_at(lo)?, fp.sign_at(hi)?);
    match (sl, sh) {
        (0, _) => Some((lo, lo)),
        (_, 0) => Some((hi, hi)),
        _ if sl != sh => Some((lo, hi)),
        _ => None,
    }
}

#[cfg(test)]
mod float_tests {
    use super::*;
    use crate::exact::traits::ExactFrom;
    use crate::exact::Rational;
    use crate::poly::ZPoly;

    #[test]
    fn float_enclosures_hold_the_root() {
        // (x^2 - 2)(3x - 1)(x + 5): roots -5, -sqrt 2, 1/3, sqrt 2
        let p = ZPoly::from_i64s(&[-2, 0, 1])
            .mul(&ZPoly::from_i64s(&[-1, 3]))
            .mul(&ZPoly::from_i64s(&[5, 1]));
        let fp = FloatPoly::new(p.coeffs());
        let cells =
            crate::roots::isolate_real_roots(&p, crate::roots::IsolationMethod::Descartes).unwrap();
        assert_eq!(cells.len(), 4);
        for cell in &cells {
            let Some((c, k, false)) = Some(cell.parts()).map(|(c, k, e)| (c.clone(), k, e)) else {
                continue;
            };
            for bits in [10, 30, 45] {
                let (lo, hi) = float_enclosure(&fp, &c, k, bits)
                    .unwrap_or_else(|| panic!("well conditioned: {c} {k} {bits}"));
                let (lq, hq) = (Rational::exact_from(lo), Rational::exact_from(hi));
                assert!(lq <= hq && cell.lo() <= lq && hq <= cell.hi());
                // exactly one root of p in [lo, hi], by the Sturm count
                let iv = crate::roots::Interval::closed(lq, hq).unwrap();
                assert_eq!(crate::roots::count_real_roots(&p, &iv).unwrap(), 1);
                assert!(hi - lo <= 4.0 * lo.abs().max(hi.abs()) * 2f64.powi(-bits));
            }
        }
        // signs at points against exact evaluation
        for x in [
            -7.25f64,
            -5.0,
            -1.5,
            0.0,
            0.25,
            1.0 / 3.0,
            std::f64::consts::SQRT_2,
            3.0,
        ] {
            let exact = p.sign_at(&Rational::exact_from(x));
            if let Some(s) = fp.sign_at(x) {
                assert_eq!(s, exact, "at {x}");
            }
        }
    }
}
