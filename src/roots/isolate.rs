//! Isolation of all real roots: Sturm bisection and Descartes/VCA, with a common result type.

#[cfg(test)]
use super::descartes::vca_isolate;
use super::descartes::vca_isolate_checked;
use super::dyadic::sign_dyadic;
use super::root_interval::RootInterval;
use super::sturm::SturmSequence;
use super::RootError;
use crate::error::AlgebraError;
use crate::exact::Integer;
use crate::poly::ZPoly;

/// Which isolation algorithm to run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IsolationMethod {
    /// Bisection driven by Sturm-sequence counts at dyadic points.
    Sturm,
    /// Descartes' rule of signs with Vincent-Collins-Akritas bisection (Taylor shifts).
    Descartes,
}

/// Isolates all distinct real roots of `p` (nonzero): disjoint [`RootInterval`]s in increasing
/// order, one per distinct real root. Dyadic roots met at a bisection point are reported exactly.
/// Every cell isolates its root as a closed interval too: no end of a cell is a root (cells next
/// to an exact root are halved until they do not touch it, see `separate_root_ends`).
///
/// The square-free part is taken first, so multiple roots are listed once; a constant gives no
/// roots; the zero polynomial is an error. Both methods return a proof-carrying list: each cell
/// was shown to hold exactly one root (a Sturm count, or Descartes' rule with one variation).
///
/// ```
/// use resultant_toolkit::exact::ratio;
/// use resultant_toolkit::poly::ZPoly;
/// use resultant_toolkit::roots::{isolate_real_roots, IsolationMethod};
/// // (2x - 1)(x^2 - 3)
/// let p = ZPoly::from_i64s(&[-1, 2]).mul(&ZPoly::from_i64s(&[-3, 0, 1]));
/// for m in [IsolationMethod::Sturm, IsolationMethod::Descartes] {
///     let r = isolate_real_roots(&p, m).unwrap();
///     assert_eq!(r.len(), 3);
///     // 1/2 is either met exactly at a bisection point or lies strictly inside a cell
///     assert!(r[1].lo() <= ratio(1, 2) && ratio(1, 2) <= r[1].hi());
///     assert!(r[0].hi() <= ratio(0, 1) && r[2].lo() >= ratio(1, 2));
/// }
/// ```
pub fn isolate_real_roots(
    p: &ZPoly,
    method: IsolationMethod,
) -> Result<Vec<RootInterval>, RootError> {
    match p.degree() {
        None => Err(AlgebraError::ZeroPolynomial {
            context: "root isolation",
        }
        .into()),
        Some(0) => Ok(Vec::new()),
        Some(_) => {
            let s = super::squarefree::squarefree_part_fast(p);
            Ok(match method {
                IsolationMethod::Descartes => {
                    separate_root_ends_checked(&s, vca_isolate_checked(&s))
                }
                IsolationMethod::Sturm => separate_root_ends(&s, sturm_isolate(&s)),
            })
        }
    }
}

/// [`isolate_real_roots`] (Descartes) for a `p` of positive degree that the modular test proves
/// square-free, used as given (no content removed); `None` if the test does not prove it.
pub(crate) fn isolate_if_squarefree(p: &ZPoly) -> Option<Vec<RootInterval>> {
    if p.degree().unwrap_or(0) == 0 || !super::squarefree::squarefree_mod_test(p) {
        return None;
    }
    Some(separate_root_ends_checked(p, vca_isolate_checked(p)))
}

/// Makes every cell of a raw isolation of the square-free `p` isolating as a *closed* interval.
///
/// Both bisection methods report a root met exactly at a bisection point `m` as an exact root,
/// and the neighbouring cells then have `m` as an end: such a cell isolates its root as an open
/// interval only. It is halved (keeping dyadic ends) until neither end is a root:
///
/// the cell `(lo, hi)` holds exactly one root `r`, simple because `p` is square-free, so `p` has
/// one constant sign `s` on `(lo, r)` and `-s` on `(r, hi)`; `s = sign p(lo)` if `p(lo) != 0`,
/// else `s = sign p'(lo)` (a simple root, `p'(lo) != 0`), and symmetrically at `hi`. At the
/// midpoint `m`: `p(m) = 0` means `r = m` (reported exactly); `sign p(m) = s` means `r` is in
/// `(m, hi)`, otherwise in `(lo, m)`. The loop ends because `r` is at a positive distance from
/// both original ends. Every decision is an exact sign evaluation.
pub(crate) fn separate_root_ends(p: &ZPoly, cells: Vec<RootInterval>) -> Vec<RootInterval> {
    separate_root_ends_checked(p, cells.into_iter().map(|c| (c, false)).collect())
}

/// [`separate_root_ends`] for cells flagged `true` when their ends are already proved not to
/// be roots (those are kept as they are).
pub(crate) fn separate_root_ends_checked(
    p: &ZPoly,
    cells: Vec<(RootInterval, bool)>,
) -> Vec<RootInterval> {
    let a = p.coeffs();
    let da = p.derivative();
    let one = Integer::from(1);
    cells
        .into_iter()
        .map(|(cell, checked)| {
            if cell.exact || checked {
                return cell;
            }
            let (mut c, mut k) = (cell.c, cell.k);
            let mut s_lo = sign_dyadic(a, &c, k);
            let mut s_hi = sign_dyadic(a, &(&c + &one), k);
            if s_lo != 0 && s_hi != 0 {
                return RootInterval::cell(c, k);
            }
            // the sign of p just right of lo (constant on (lo, r))
            let s_left = if s_lo != 0 {
                s_lo
            } else {
                sign_dyadic(da.coeffs(), &c, k)
            };
            while s_lo == 0 || s_hi == 0 {
                let mid = Integer::from(2) * &c + &one;
                let s = sign_dyadic(a, &mid, k + 1);
                if s == 0 {
                    return RootInterval::exact(mid, k + 1);
                }
                k += 1;
                if s == s_left {
                    c = mid;
                    s_lo = s;
                } else {
                    c = mid - &one;
                    s_hi = s;
                }
            }
            RootInterval::cell(c, k)
        })
        .collect()
}

/// The number of distinct real roots of a nonzero `p` (exact), by the fastest method measured
/// here: Descartes/VCA isolation of the square-free part (`docs/performance_roots.md`).
///
/// **Guarantee.** Exact: every counted root is isolated by Descartes' rule with one sign
/// variation, in integer arithmetic. Cross-checked in the tests against Sturm
/// ([`crate::roots::count_real_roots`]) and Sturm-Habicht ([`crate::roots::sturm_habicht_count`]).
///
/// # Errors
///
/// [`AlgebraError::ZeroPolynomial`] (as a [`RootError`]) for the zero polynomial; constants
/// give 0.
///
/// # Examples
///
/// ```
/// use resultant_toolkit::poly::ZPoly;
/// use resultant_toolkit::roots::count_distinct_real_roots;
/// // (x^2 - 2)^2 (x^2 + 1): two distinct real roots
/// let p = ZPoly::from_i64s(&[-2, 0, 1]).pow(2).mul(&ZPoly::from_i64s(&[1, 0, 1]));
/// assert_eq!(count_distinct_real_roots(&p).unwrap(), 2);
/// assert!(count_distinct_real_roots(&ZPoly::zero()).is_err());
/// ```
pub fn count_distinct_real_roots(p: &ZPoly) -> Result<usize, RootError> {
    Ok(isolate_real_roots(p, IsolationMethod::Descartes)?.len())
}

/// Sturm bisection on `(-2^e, 2^e)` for a square-free `p` of positive degree.
pub(crate) fn sturm_isolate(p: &ZPoly) -> Vec<RootInterval> {
    let seq = SturmSequence::new(p).expect("nonzero");
    let a = seq.first().coeffs().to_vec();
    let e = p.root_bound_log2().unwrap_or(0);
    let zero = Integer::from(0);
    let mut out = Vec::new();
    let z_root = sign_dyadic(&a, &zero, 0) == 0;
    if z_root {
        out.push(RootInterval::exact(zero.clone(), 0));
    }
    let v0 = seq.variations_at_dyadic(&zero, 0) as i64;
    let v_minus = seq.variations_at_dyadic(&Integer::from(-1), -e) as i64;
    let v_plus = seq.variations_at_dyadic(&Integer::from(1), -e) as i64;
    // node: cell (c, k), V at both ends, whether the upper end is a root
    let mut stack: Vec<(Integer, i64, i64, i64, bool)> = vec![
        (Integer::from(0), -e, v0, v_plus, false),
        (Integer::from(-1), -e, v_minus, v0, z_root),
    ];
    while let Some((c, k, vl, vh, hi_root)) = stack.pop() {
        let count = vl - vh - i64::from(hi_root);
        if count <= 0 {
            continue;
        }
        if count == 1 {
            out.push(RootInterval::cell(c, k));
            continue;
        }
        let mid = Integer::from(2) * &c + Integer::from(1);
        let s = sign_dyadic(&a, &mid, k + 1);
        let vm = seq.variations_at_dyadic(&mid, k + 1) as i64;
        if s == 0 {
            out.push(RootInterval::exact(mid.clone(), k + 1));
        }
        stack.push((mid.clone(), k + 1, vm, vh, hi_root));
        stack.push((mid - Integer::from(1), k + 1, vl, vm, s == 0));
    }
    out.sort_by_key(|x| x.lo());
    out
}

impl std::fmt::Display for RootInterval {
    /// `[lo, hi]` (exact ends; a point `[r, r]` when the root is known exactly).
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "[{}, {}]", self.lo(), self.hi())
    }
}

/// Serde (write only: a cell is only valid together with its polynomial):
/// `{"lo": "p/q", "hi": "p/q", "exact": bool}`.
impl serde::Serialize for RootInterval {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut st = s.serialize_struct("RootInterval", 3)?;
        st.serialize_field("lo", &self.lo().to_string())?;
        st.serialize_field("hi", &self.hi().to_string())?;
        st.serialize_field("exact", &self.exact)?;
        st.end()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::roots::{count_real_roots, Interval};

    #[test]
    fn cells_next_to_exact_roots_isolate_as_closed_intervals() {
        // (2x - 1)(10x - 3)(10x - 7): bisection of (0, 1) meets 1/2 exactly, and the raw
        // neighbouring cells (0, 1/2), (1/2, 1) hold 3/10 and 7/10 with 1/2 as an end.
        // x^3 - x, (4x^2 - 1) x (5x - 2)(5x + 2): the same next to 0 and +-1/2.
        let cases = [
            ZPoly::from_i64s(&[-1, 2])
                .mul(&ZPoly::from_i64s(&[-3, 10]))
                .mul(&ZPoly::from_i64s(&[-7, 10])),
            ZPoly::from_i64s(&[0, -1, 0, 1]),
            ZPoly::from_i64s(&[-1, 0, 4])
                .mul(&ZPoly::from_i64s(&[0, 1]))
                .mul(&ZPoly::from_i64s(&[-2, 5]))
                .mul(&ZPoly::from_i64s(&[2, 5])),
        ];
        let mut touched = 0;
        for p in &cases {
            let s = p.squarefree_part();
            for m in [IsolationMethod::Descartes, IsolationMethod::Sturm] {
                let raw = match m {
                    IsolationMethod::Descartes => vca_isolate(&s),
                    IsolationMethod::Sturm => sturm_isolate(&s),
                };
                touched += raw
                    .iter()
                    .filter(|r| {
                        !r.is_exact() && (s.sign_at(&r.lo()) == 0 || s.sign_at(&r.hi()) == 0)
                    })
                    .count();
                let r = isolate_real_roots(p, m).unwrap();
                assert_eq!(r.len(), raw.len());
                for (x, y) in r.iter().zip(&raw) {
                    // the same root: the new closed interval lies in the old one
                    assert!(y.lo() <= x.lo() && x.hi() <= y.hi());
                    let iv = Interval::closed(x.lo(), x.hi()).unwrap();
                    assert_eq!(count_real_roots(p, &iv).unwrap(), 1, "{x:?} for {p}");
                    if !x.is_exact() {
                        assert!(s.sign_at(&x.lo()) != 0 && s.sign_at(&x.hi()) != 0);
                        let mut y = x.clone();
                        y.refine(&s, 30).unwrap();
                    }
                }
                for w in r.windows(2) {
                    assert!(w[0].hi() <= w[1].lo());
                }
            }
        }
        // the raw isolations really had touching cells, so the fix was exercised
        assert!(touched > 0);
    }
}
