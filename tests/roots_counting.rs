//! Root counting: interval semantics at root endpoints, Sturm vs Sturm-Habicht vs isolation,
//! signed subresultants against their determinant definition, Tarski queries against isolation.

mod roots_common;
use roots_common::*;

use resultant_toolkit::exact::{Integer, Rational};
use resultant_toolkit::poly::ZPoly;
use resultant_toolkit::roots::*;

fn count(p: &ZPoly, lo: Bound, hi: Bound) -> usize {
    count_real_roots(p, &Interval::new(lo, hi).unwrap()).unwrap()
}

#[test]
fn interval_semantics_at_simple_root_endpoints() {
    // roots 0, 1, 2, 3
    let p = z(&[0, 1])
        .mul(&z(&[-1, 1]))
        .mul(&z(&[-2, 1]))
        .mul(&z(&[-3, 1]));
    use Bound::*;
    let (a, b) = (q(0, 1), q(3, 1));
    assert_eq!(count(&p, Closed(a.clone()), Closed(b.clone())), 4);
    assert_eq!(count(&p, Open(a.clone()), Open(b.clone())), 2);
    assert_eq!(count(&p, Open(a.clone()), Closed(b.clone())), 3);
    assert_eq!(count(&p, Closed(a.clone()), Open(b.clone())), 3);
    assert_eq!(count(&p, Unbounded, Closed(q(1, 1))), 2);
    assert_eq!(count(&p, Unbounded, Open(q(1, 1))), 1);
    assert_eq!(count(&p, Open(q(1, 1)), Unbounded), 2);
    assert_eq!(count(&p, Closed(q(1, 1)), Unbounded), 3);
    assert_eq!(count(&p, Closed(q(1, 1)), Closed(q(1, 1))), 1);
    assert_eq!(count(&p, Open(q(1, 1)), Open(q(1, 1))), 0);
    assert_eq!(count(&p, Closed(q(1, 1)), Open(q(1, 1))), 0);
    assert_eq!(count(&p, Closed(q(1, 2)), Closed(q(1, 2))), 0);
    assert_eq!(count(&p, Unbounded, Unbounded), 4);
    // the same intervals through the Tarski query with Q = 1
    let one = z(&[1]);
    let iv = Interval::open_closed(a.clone(), b.clone()).unwrap();
    assert_eq!(tarski_query(&one, &p, &iv).unwrap(), 3);
    assert!(Interval::open(q(1, 1), q(0, 1)).is_err());
}

#[test]
fn interval_semantics_at_multiple_root_endpoints() {
    // (x - 1)^3 (x - 2)^2 (x + 1): distinct roots -1, 1, 2
    let p = z(&[-1, 1]).pow(3).mul(&z(&[-2, 1]).pow(2)).mul(&z(&[1, 1]));
    use Bound::*;
    assert_eq!(count(&p, Closed(q(1, 1)), Closed(q(2, 1))), 2);
    assert_eq!(count(&p, Open(q(1, 1)), Closed(q(2, 1))), 1);
    assert_eq!(count(&p, Closed(q(1, 1)), Open(q(2, 1))), 1);
    assert_eq!(count(&p, Open(q(1, 1)), Open(q(2, 1))), 0);
    assert_eq!(count(&p, Open(q(-1, 1)), Unbounded), 2);
    assert_eq!(count(&p, Unbounded, Closed(q(-1, 1))), 1);
    assert_eq!(count(&p, Closed(q(2, 1)), Closed(q(2, 1))), 1);
    assert_eq!(sturm_habicht_count(&p).unwrap(), 3);
}

#[test]
fn errors_and_constants() {
    assert!(count_real_roots(&ZPoly::zero(), &Interval::real_line()).is_err());
    assert_eq!(
        count_real_roots(&z(&[5]), &Interval::real_line()).unwrap(),
        0
    );
    assert!(sturm_habicht_count(&ZPoly::zero()).is_err());
    assert!(isolate_real_roots(&ZPoly::zero(), IsolationMethod::Sturm).is_err());
    assert!(tarski_query(&z(&[1]), &ZPoly::zero(), &Interval::real_line()).is_err());
    assert!(SignedSubresultants::new(&z(&[1, 1]), &z(&[1, 1, 1])).is_err());
    assert!(RealAlgebraic::new(&z(&[-2, 0, 1]), &q(-2, 1), &q(2, 1)).is_err());
    assert!(RealAlgebraic::new(&z(&[3]), &q(-2, 1), &q(2, 1)).is_err());
}

/// Classical subresultant `S_j(P, Q)` from its definition as a determinant polynomial.
fn subresultant_by_determinant(p: &ZPoly, qq: &ZPoly, j: usize) -> ZPoly {
    let pd = p.degree().unwrap();
    let qd = qq.degree().unwrap();
    let cols = pd + qd - j;
    let mut rows: Vec<Vec<Integer>> = Vec::new();
    let row_of = |f: &ZPoly, shift: usize| {
        // coefficients of x^(cols-1) .. x^0 of x^shift f
        (0..cols)
            .map(|c| {
                let pow = cols - 1 - c;
                if pow >= shift {
                    f.coeff(pow - shift)
                } else {
                    Integer::from(0)
                }
            })
            .collect::<Vec<_>>()
    };
    for s in (0..qd - j).rev() {
        rows.push(row_of(p, s));
    }
    for s in (0..pd - j).rev() {
        rows.push(row_of(qq, s));
    }
    let n = rows.len();
    let mut coeffs = Vec::new();
    for i in 0..=j {
        // first n-1 columns plus the column of x^i
        let m: Vec<Vec<Integer>> = rows
            .iter()
            .map(|r| {
                let mut v: Vec<Integer> = r[..n - 1].to_vec();
                v.push(r[cols - 1 - i].clone());
                v
            })
            .collect();
        coeffs.push(det(m));
    }
    ZPoly::new(coeffs)
}

fn eps_neg(i: usize) -> bool {
    (i * i.saturating_sub(1) / 2) % 2 == 1
}

#[test]
fn signed_subresultants_match_the_determinant_definition() {
    let cases: Vec<(ZPoly, ZPoly)> = vec![
        (z(&[-2, 0, 1]), z(&[0, 2])),
        (z(&[3, -1, 4, 1, -5, 9]), z(&[2, 6, -5, 3])),
        // defective chain: Q of degree p - 3
        (z(&[1, 2, 3, 4, 5, 6, 7]), z(&[-3, 0, 0, 2])),
        // common factor (x - 1): trailing subresultants vanish
        (
            z(&[-1, 1]).mul(&z(&[5, 0, 1, 3])),
            z(&[-1, 1]).mul(&z(&[2, 7])),
        ),
        // gaps inside the chain: P = x^6 + 1, Q = x^3 (x^2 + 1)
        (z(&[1, 0, 0, 0, 0, 0, 1]), z(&[0, 0, 0, 1, 0, 1])),
        (z(&[0, 0, 0, 0, 0, 0, 0, 1]).add(&z(&[1])), z(&[0, 0, 0, 1])),
    ];
    let mut r = rng(7);
    let mut cases = cases;
    for _ in 0..6 {
        let pd = 3 + (rand::Rng::random_range(&mut r, 0..5u32) as usize);
        let qd = rand::Rng::random_range(&mut r, 1..pd as u32) as usize;
        let pc: Vec<Integer> = (0..=pd).map(|_| random_int(&mut r, 12)).collect();
        let qc: Vec<Integer> = (0..=qd).map(|_| random_int(&mut r, 12)).collect();
        cases.push((ZPoly::new(pc), ZPoly::new(qc)));
    }
    for (p, qq) in &cases {
        let pd = p.degree().unwrap();
        let qd = qq.degree().unwrap();
        let s = SignedSubresultants::new(p, qq).unwrap();
        assert_eq!(&s.polys()[pd], p);
        assert_eq!(&s.polys()[pd - 1], qq);
        for j in 0..pd - 1 {
            let want = if j <= qd {
                let d = subresultant_by_determinant(p, qq, j);
                if eps_neg(pd - j) {
                    d.neg()
                } else {
                    d
                }
            } else {
                ZPoly::zero()
            };
            assert_eq!(s.polys()[j], want, "sResP_{j} of ({p}, {qq})");
        }
    }
}

/// Cauchy index of `Q/P` on the real line from the signed remainder sequence over `Q`
/// (rational arithmetic: an independent twin of both integer algorithms).
fn cauchy_index_rational(p: &ZPoly, qq: &ZPoly) -> i64 {
    let mut seq = vec![p.to_qpoly(), qq.to_qpoly()];
    loop {
        let n = seq.len();
        if seq[n - 1].is_zero() {
            seq.pop();
            break;
        }
        let r = seq[n - 2].div_rem(&seq[n - 1]).unwrap().1;
        seq.push(r.neg());
    }
    let sgn = |positive: bool| -> Vec<i32> {
        seq.iter()
            .map(|s| {
                let lc = s.leading_coeff();
                let mut v = if lc > 0 { 1 } else { -1 };
                if !positive && s.degree().unwrap() % 2 == 1 {
                    v = -v;
                }
                v
            })
            .collect()
    };
    let var = |v: Vec<i32>| v.windows(2).filter(|w| w[0] != w[1]).count() as i64;
    var(sgn(false)) - var(sgn(true))
}

#[test]
fn pmv_of_signed_subresultants_is_the_cauchy_index() {
    let mut r = rng(11);
    for t in 0..40 {
        let pd = 2 + t % 7;
        let qd = rand::Rng::random_range(&mut r, 0..pd as u32) as usize;
        let pc: Vec<Integer> = (0..=pd).map(|_| random_int(&mut r, 6)).collect();
        let mut qc: Vec<Integer> = (0..=qd).map(|_| random_int(&mut r, 6)).collect();
        if t % 5 == 0 && qd >= 2 {
            qc[qd - 1] = Integer::from(0);
        }
        let (p, qq) = (ZPoly::new(pc), ZPoly::new(qc));
        let s = SignedSubresultants::new(&p, &qq).unwrap();
        assert_eq!(
            pmv(&s.principal_coefficients()),
            cauchy_index_rational(&p, &qq),
            "P = {p}, Q = {qq}"
        );
    }
}

#[test]
fn four_counters_agree_on_planted_polynomials() {
    for seed in 0..25u64 {
        let n_lin = (seed % 5) as usize;
        let n_quad = (seed % 3) as usize;
        let n_cx = ((seed / 3) % 3) as usize;
        let (p, truth) = planted(seed, n_lin, n_quad, n_cx, 10 + seed % 20, seed % 4 == 0);
        if p.degree() == Some(0) {
            continue;
        }
        assert_eq!(
            count_real_roots(&p, &Interval::real_line()).unwrap(),
            truth,
            "Sturm, seed {seed}"
        );
        assert_eq!(
            sturm_habicht_count(&p).unwrap(),
            truth,
            "Sturm-Habicht, seed {seed}"
        );
        let a = isolate_real_roots(&p, IsolationMethod::Sturm).unwrap();
        let b = isolate_real_roots(&p, IsolationMethod::Descartes).unwrap();
        assert_eq!(a.len(), truth, "Sturm isolation, seed {seed}");
        assert_eq!(b.len(), truth, "VCA, seed {seed}");
        assert_eq!(count_distinct_real_roots(&p).unwrap(), truth);
    }
}

/// Sign of `Q` at the root of the square-free `P` isolated by `r`, by refinement until the
/// Sturm count of `Q` on the closed interval is zero (or `gcd(P, Q)` vanishes there).
fn sign_by_refinement(p: &ZPoly, qq: &ZPoly, r: &RootInterval) -> i32 {
    if let Some(x) = r.exact_value() {
        return qq.sign_at(&x);
    }
    let g = p.gcd(qq);
    if g.degree().unwrap_or(0) > 0 && g.sign_at(&r.lo()) * g.sign_at(&r.hi()) < 0 {
        return 0;
    }
    let mut r = r.clone();
    let mut bits = r.width_log2_neg().unwrap();
    loop {
        let iv = Interval::closed(r.lo(), r.hi()).unwrap();
        if r.is_exact() {
            return qq.sign_at(&r.lo());
        }
        if count_real_roots(qq, &iv).unwrap() == 0 {
            return qq.sign_at(&r.lo());
        }
        bits += 4;
        r.refine(p, bits).unwrap();
    }
}

#[test]
fn tarski_queries_match_isolation_and_sign_evaluation() {
    for seed in 0..20u64 {
        let (p, _) = planted(100 + seed, 3, 2, 1, 8, seed % 3 == 0);
        let ps = p.squarefree_part();
        let roots = isolate_real_roots(&p, IsolationMethod::Descartes).unwrap();
        let mut r = rng(seed);
        // Q: sometimes sharing a factor with P, sometimes random
        let qq = if seed % 4 == 0 {
            let f = isolate_real_roots(&p, IsolationMethod::Sturm).unwrap();
            let _ = f;
            ps.clone()
                .mul(&z(&[1, 1]))
                .add(&z(&[rand::Rng::random_range(&mut r, -3..3i64), 1]))
        } else if seed % 4 == 1 {
            // a planted common linear factor
            let (pp, _) = planted(100 + seed, 1, 0, 0, 8, false);
            pp.mul(&z(&[rand::Rng::random_range(&mut r, -9..9i64), 1, 2]))
        } else {
            ZPoly::new((0..4).map(|_| random_int(&mut r, 5)).collect())
        };
        let signs: Vec<i32> = roots
            .iter()
            .map(|x| sign_by_refinement(&ps, &qq, x))
            .collect();
        let taq: i64 = signs.iter().map(|&s| i64::from(s)).sum();
        assert_eq!(
            tarski_query(&qq, &p, &Interval::real_line()).unwrap(),
            taq,
            "seed {seed}"
        );
        assert_eq!(
            tarski_query_habicht(&qq, &p).unwrap(),
            taq,
            "Habicht, seed {seed}"
        );
        let c = sign_counts(&qq, &p, &Interval::real_line()).unwrap();
        assert_eq!(c.positive, signs.iter().filter(|&&s| s > 0).count());
        assert_eq!(c.zero, signs.iter().filter(|&&s| s == 0).count());
        assert_eq!(c.negative, signs.iter().filter(|&&s| s < 0).count());
        // restricted to an interval whose ends are roots of P (closed, open, half-open)
        if roots.len() >= 3 {
            let (i0, i1) = (0, roots.len() - 1);
            let ends = [roots[i0].clone(), roots[i1].clone()];
            if ends.iter().all(|x| x.is_exact()) {
                let (a, b) = (ends[0].lo(), ends[1].lo());
                let inner: i64 = signs[1..i1].iter().map(|&s| i64::from(s)).sum();
                let open = Interval::open(a.clone(), b.clone()).unwrap();
                assert_eq!(tarski_query(&qq, &p, &open).unwrap(), inner);
                let closed = Interval::closed(a, b).unwrap();
                assert_eq!(
                    tarski_query(&qq, &p, &closed).unwrap(),
                    inner + i64::from(signs[0]) + i64::from(signs[i1])
                );
            } else {
                // ends at the lower end of the first cell and the upper end of the last one
                let iv = Interval::open(roots[0].hi(), roots[i1].lo()).unwrap();
                let inner: i64 = signs[1..i1].iter().map(|&s| i64::from(s)).sum();
                assert_eq!(tarski_query(&qq, &p, &iv).unwrap(), inner);
            }
        }
    }
}

#[test]
fn tarski_at_endpoints_that_are_roots() {
    // P with roots -2, -1, 0, 1, 2; Q = x - 1/2 (2x - 1): signs -, -, -, +, +
    let p = z(&[0, 4, 0, -5, 0, 1]);
    let qq = z(&[-1, 2]);
    use Bound::*;
    let t = |lo: Bound, hi: Bound| tarski_query(&qq, &p, &Interval::new(lo, hi).unwrap()).unwrap();
    assert_eq!(t(Unbounded, Unbounded), -1);
    assert_eq!(t(Closed(q(-1, 1)), Closed(q(1, 1))), -1);
    assert_eq!(t(Open(q(-1, 1)), Closed(q(1, 1))), 0);
    assert_eq!(t(Closed(q(-1, 1)), Open(q(1, 1))), -2);
    assert_eq!(t(Open(q(-1, 1)), Open(q(1, 1))), -1);
    assert_eq!(t(Open(q(1, 1)), Closed(q(2, 1))), 1);
    assert_eq!(t(Closed(q(2, 1)), Closed(q(2, 1))), 1);
    assert_eq!(t(Closed(q(-2, 1)), Open(q(-2, 1))), 0);
    // Q vanishing at an endpoint root: Q = x (x - 2)
    let q2 = z(&[0, -2, 1]);
    let t2 = |lo: Bound, hi: Bound| tarski_query(&q2, &p, &Interval::new(lo, hi).unwrap()).unwrap();
    // signs at -2..2: +, +, 0, -, 0
    assert_eq!(t2(Closed(q(0, 1)), Closed(q(2, 1))), -1);
    assert_eq!(t2(Open(q(-2, 1)), Open(q(0, 1))), 1);
    assert_eq!(t2(Closed(q(-2, 1)), Closed(q(0, 1))), 2);
    let c = sign_counts(&q2, &p, &Interval::closed(q(-1, 1), q(2, 1)).unwrap()).unwrap();
    assert_eq!(
        c,
        SignCounts {
            positive: 1,
            zero: 2,
            negative: 1
        }
    );
}

#[test]
fn rational_endpoints_are_exact() {
    let p = z(&[-2, 0, 1]);
    let s = SturmSequence::new(&p).unwrap();
    // sqrt 2 in (1.41, 1.42] and not in (1.42, 2]
    assert_eq!(
        s.count_in(&Interval::open_closed(q(141, 100), q(142, 100)).unwrap()),
        1
    );
    assert_eq!(
        s.count_in(&Interval::open_closed(q(142, 100), q(2, 1)).unwrap()),
        0
    );
    let _ = Rational::from(0);
}
