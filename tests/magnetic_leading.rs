//! The leading-order mode of paper 001's stability (`magnetic::leading`): the limit `eps -> 0` of
//! the characteristic cubic, checked against the exact regimes at small `eps` (an independent
//! computation: the exact regime solved at each `eps`, its Jacobian, its cubic) and against the
//! paper's own leading-order formulas (3.1).

use resultant_toolkit::magnetic::{
    characteristic, classify_detail, leading_characteristic, leading_order_regime, regime,
    stability_intervals_leading, Criterion, IntervalOptions, PointClass, SignAC, System, Verdict,
};
use resultant_toolkit::magnetic::{paper_a, paper_coefficients};

const SYSTEMS: [System; 3] = [System::S23, System::S25, System::S26];

fn signs() -> [(SignAC, f64); 2] {
    [(SignAC::Plus, 1.0), (SignAC::Minus, -1.0)]
}

/// `A_k(eps) / |eps|^{d_k}` tends to the limit `ã_k` linearly in `eps`: at `eps = 1e-6` the
/// relative difference is small, and it shrinks about tenfold from `1e-5` to `1e-6`. (The
/// `O(eps)` constants are large where the `delta`s are: `delta4 ~ -586` for (2.3), `p = -10`,
/// `I = 12.5`, where `A1` even has the other sign at `|eps| = 0.01`.)
#[test]
fn the_limit_is_the_limit_of_the_exact_coefficients() {
    let mut checked = 0;
    for system in SYSTEMS {
        for &p in &[-10.0, -5.0, 0.0, 5.0, 10.0] {
            for &i in &[12.5, 33.0, 47.0, 61.0, 78.0] {
                for (sign, s) in signs() {
                    let Ok(lc) = leading_characteristic(system, i, p, sign) else {
                        continue;
                    };
                    let rel = |eps: f64| -> Option<[f64; 3]> {
                        let r = regime(system, i, p, s * eps).ok()?;
                        let cp = characteristic(&r).ok()?;
                        let d = [1, 3, 5];
                        Some(std::array::from_fn(|k| {
                            let scaled = cp.a[k].mid() / eps.powi(d[k]);
                            (scaled - lc.a[k].mid()).abs() / lc.a[k].mid().abs()
                        }))
                    };
                    let (Some(e3), Some(e4)) = (rel(1e-5), rel(1e-6)) else {
                        continue;
                    };
                    for k in 0..3 {
                        if lc.a[k].mid().abs() < 1e-6 {
                            continue; // a near-vanishing limit: no relative statement
                        }
                        assert!(
                            e4[k] < 2e-2,
                            "{system:?} p={p} I={i} {sign:?} A{}: rel. diff {} at eps 1e-6",
                            k + 1,
                            e4[k]
                        );
                        assert!(
                            e4[k] < 0.2 * e3[k] + 1e-9,
                            "{system:?} p={p} I={i} {sign:?} A{}: {} at 1e-5, {} at 1e-6: not O(eps)",
                            k + 1,
                            e3[k],
                            e4[k]
                        );
                    }
                    checked += 1;
                }
            }
        }
    }
    assert!(checked >= 100, "only {checked} cases compared");
}

/// The paper's (3.1) (with the two `A3` terms corrected) is a leading-order formula: evaluated
/// on the exact `a_i` at a small `eps` and scaled, it tends to the same limit (linearly: the
/// difference shrinks about tenfold from `1e-5` to `1e-6`).
#[test]
fn the_papers_corrected_formulas_have_the_same_limit() {
    let scaled_diff = |system, i, p, s: f64, lim: &[f64; 3], eps: f64| -> Option<[f64; 3]> {
        let r = regime(system, i, p, s * eps).ok()?;
        let printed = paper_coefficients(&paper_a(&r), true);
        Some(std::array::from_fn(|k| {
            let scaled = printed[k].mid() / eps.powi([1, 3, 5][k]);
            (scaled - lim[k]).abs() / lim[k].abs()
        }))
    };
    for system in SYSTEMS {
        for &(p, i) in &[(-5.0, 40.0), (0.0, 25.0), (10.0, 55.0), (5.0, 70.0)] {
            for (sign, s) in signs() {
                let Ok(lc) = leading_characteristic(system, i, p, sign) else {
                    continue;
                };
                let lim = lc.a.map(|x| x.mid());
                let (Some(e5), Some(e6)) = (
                    scaled_diff(system, i, p, s, &lim, 1e-5),
                    scaled_diff(system, i, p, s, &lim, 1e-6),
                ) else {
                    continue;
                };
                for k in 0..3 {
                    assert!(
                        e6[k] < 1e-2 && e6[k] < 0.2 * e5[k] + 1e-9,
                        "{system:?} p={p} I={i} {sign:?} A{}: (3.1) off the limit by {} at 1e-5, {} at 1e-6",
                        k + 1,
                        e5[k],
                        e6[k]
                    );
                }
            }
        }
    }
}

/// The verdict in the limit is the exact verdict at small `eps`: wherever both are decided at
/// `eps = +-1e-6` they agree (the limit claims "for every sufficiently small |eps|"), and in
/// the limit (3.2) decides exactly as the exact criterion.
#[test]
fn leading_verdicts_are_the_small_eps_verdicts_and_32_coincides() {
    let mut agree = 0;
    for system in SYSTEMS {
        for &p in &[-10.0, -5.0, 0.0, 5.0, 10.0] {
            for k in 1..45 {
                let i = 2.0 * k as f64 - 0.37;
                for (sign, s) in signs() {
                    let Ok(lc) = leading_characteristic(system, i, p, sign) else {
                        continue;
                    };
                    match (&lc.verdict, lc.condition_3_2) {
                        (Verdict::Stable, c) => assert_eq!(c, Some(true)),
                        (Verdict::Unstable(_), c) => assert_eq!(c, Some(false)),
                        (Verdict::Undecided(_), _) => {}
                    }
                    let lead = match lc.verdict {
                        Verdict::Stable => PointClass::Stable,
                        Verdict::Unstable(_) => PointClass::Unstable,
                        Verdict::Undecided(_) => continue,
                    };
                    // "small" is relative to the deltas (the O(eps) terms carry them:
                    // delta4 ~ -2.4e5 at I = 1.6 for (2.3), p = -10)
                    let lead_regime = leading_order_regime(system, i, p).unwrap();
                    let size = lead_regime
                        .delta1()
                        .mid()
                        .abs()
                        .max(lead_regime.delta4().mid().abs())
                        .max(1.0);
                    // and to the discriminant's next order: Delta = eps^8 a1^2 q + eps^9 (18 a1
                    // a2 a3 - 4 a2^3 + ...), so eps must be well below a1^2 |q| / |eps^9 terms|
                    let [a1, a2, a3] = lc.a.map(|x| x.mid());
                    let next = 18.0 * (a1 * a2 * a3).abs() + 4.0 * a2.abs().powi(3);
                    let disc_eps = 1e-2 * a1 * a1 * lc.q.mid().abs() / next.max(f64::MIN_POSITIVE);
                    let eps = (1e-4 / size).min(1e-6).min(disc_eps);
                    if eps < 1e-12 {
                        continue; // "small" beyond what the exact regime resolves in f64
                    }
                    let (exact, _) = classify_detail(system, i, p, s * eps, Criterion::Exact);
                    if exact == PointClass::Stable || exact == PointClass::Unstable {
                        // skip points near a boundary of the limit, where eps is not yet "small"
                        let q_scale = a2 * a2 + 4.0 * (a1 * a3).abs();
                        if lc.q.mid().abs() > 1e-2 * q_scale {
                            assert_eq!(
                                exact, lead,
                                "{system:?} p={p} I={i} {sign:?}: exact at eps {eps:e} vs limit"
                            );
                            agree += 1;
                        }
                    }
                }
            }
        }
    }
    assert!(agree >= 300, "only {agree} decided comparisons");
}

/// The scan: intervals exist, are ordered, pinned, and the two criteria give the same intervals
/// in the limit.
#[test]
fn leading_intervals_match_between_criteria() {
    let opt = IntervalOptions {
        step_deg: 1.0,
        tol_deg: 1e-6,
        criterion: Criterion::Exact,
    };
    let paper = IntervalOptions {
        criterion: Criterion::Paper32,
        ..opt
    };
    let mut nonempty = 0;
    for (system, p, sign) in [
        (System::S25, 0.0, SignAC::Minus),
        (System::S23, -10.0, SignAC::Minus),
        (System::S26, -5.0, SignAC::Minus),
    ] {
        let a = stability_intervals_leading(system, p, sign, &opt).unwrap();
        let b = stability_intervals_leading(system, p, sign, &paper).unwrap();
        assert_eq!(
            a, b,
            "{system:?} p={p}: (3.2) and the exact criterion differ in the limit"
        );
        for w in a.windows(2) {
            assert!(w[0].to.value() < w[1].from.value());
        }
        nonempty += usize::from(!a.is_empty());
    }
    assert!(nonempty >= 2);
    let lyap = IntervalOptions {
        criterion: Criterion::Lyapunov,
        ..opt
    };
    let err = stability_intervals_leading(System::S23, 0.0, SignAC::Plus, &lyap).unwrap_err();
    assert!(err.to_string().contains("criterion"), "{err}");
}

/// Erratum 10 (`docs/errata.md`), qualified: (2.4) needs `|delta1|, |delta4|` in the hundreds or
/// thousands (`|delta1| >= 120`, `|delta4| >= 540`) for the paper's sample values `p = +-5, +-10`, but not uniformly in `p`: at
/// `I = 60` degrees both leading-order `delta`s change sign (certified by their enclosures)
/// between `p = -1.7495` and `p = -1.7493`, where they are a few hundredths.
#[test]
fn regime_24_is_large_at_the_papers_p_but_not_uniformly() {
    for p in [-10.0, -5.0, 5.0, 10.0] {
        for i_deg in [10.0, 30.0, 45.0, 60.0, 80.0] {
            let r = leading_order_regime(System::S24, i_deg, p).unwrap();
            assert!(
                r.delta1().mig() > 120.0 && r.delta4().mig() > 500.0,
                "(2.4) p = {p}, I = {i_deg}: delta1 {:?}, delta4 {:?}",
                r.delta1(),
                r.delta4()
            );
        }
    }
    let before = leading_order_regime(System::S24, 60.0, -1.7495).unwrap();
    let after = leading_order_regime(System::S24, 60.0, -1.7493).unwrap();
    assert!(before.delta1().lo() > 0.0 && after.delta1().hi() < 0.0);
    assert!(before.delta4().lo() > 0.0 && after.delta4().hi() < 0.0);
    let mid = leading_order_regime(System::S24, 60.0, -1.749345).unwrap();
    for d in [mid.delta1(), mid.delta4()] {
        assert!(d.mag() < 0.031 && d.mig() > 0.029, "{d:?}");
    }
    assert!(mid.delta1().hi() < 0.0 && mid.delta4().lo() > 0.0);
}
