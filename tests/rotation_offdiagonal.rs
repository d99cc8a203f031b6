//! Paper 002 asserts that the off-diagonal drag terms `I_ij` (i != j) average out: the averaged
//! system (9) uses `I11, I22, I33` only. The unaveraged rigid body accepts the full matrix, so
//! the claim is tested (issue 23, point 11): with off-diagonal terms the full model still agrees
//! with the averaged evolution to the accuracy the first approximation claims (the tolerances of
//! `tests/rotation_unaveraged.rs`, measured there for diagonal drag: window means within
//! 1e-3 in G, 1.5e-3 in k^2, 5e-3 in delta at eps = 0.01), while a diagonal changed by the
//! size of the off-diagonal terms is detected.

use resultant_toolkit::rotation::unaveraged::simulate;
use resultant_toolkit::rotation::{evolve, EvolveOptions, Initial, Sample, Satellite};

const EPS: f64 = 0.01;

/// The largest differences (G, k^2, delta) between the full model's window means (one orbital
/// period, 2 pi eps in tau, around each center) and the averaged evolution of `avg_sat`.
fn deviation(full_sat: &Satellite, avg_sat: &Satellite, centers: &[f64]) -> [f64; 3] {
    let init = Initial::paper();
    let half = std::f64::consts::PI * EPS;
    let m = 100;
    let taus: Vec<f64> = centers
        .iter()
        .flat_map(|c| (0..m).map(move |j| c - half + 2.0 * half * (j as f64 + 0.5) / m as f64))
        .collect();
    let (full, _) = simulate(full_sat, &init, EPS, 0.0, &taus, 1e-10).unwrap();
    let avg = evolve(avg_sat, &init, centers, &EvolveOptions::default()).unwrap();
    assert!(avg.stop.is_none());
    let mut dev = [0.0f64; 3];
    for (k, a) in avg.samples.iter().enumerate() {
        let w = &full[k * m..(k + 1) * m];
        let mean = |f: fn(&Sample) -> f64| w.iter().map(f).sum::<f64>() / m as f64;
        dev[0] = dev[0].max((mean(|s| s.g) - a.g).abs());
        dev[1] = dev[1].max((mean(|s| s.k2) - a.k2).abs());
        dev[2] = dev[2].max((mean(|s| s.delta) - a.delta).abs());
    }
    dev
}

#[test]
fn off_diagonal_drag_averages_out_to_the_first_approximation() {
    let centers = [0.5, 1.0, 1.5, 2.0];
    let tol = [1e-3, 1.5e-3, 5e-3];
    for base in [Satellite::paper_case_1(), Satellite::paper_case_2()] {
        let mut full = base;
        // symmetric, positive definite, off-diagonal terms ~ 20-30 % of the diagonal
        full.drag[0][1] = 0.4;
        full.drag[1][0] = 0.4;
        full.drag[0][2] = -0.3;
        full.drag[2][0] = -0.3;
        full.drag[1][2] = 0.25;
        full.drag[2][1] = 0.25;
        full.validate().unwrap();
        // the averaged system sees only the diagonal: the same evolution for both matrices
        let a_full = evolve(
            &full,
            &Initial::paper(),
            &centers,
            &EvolveOptions::default(),
        )
        .unwrap();
        let a_base = evolve(
            &base,
            &Initial::paper(),
            &centers,
            &EvolveOptions::default(),
        )
        .unwrap();
        assert_eq!(a_full.samples, a_base.samples);
        let dev = deviation(&full, &full, &centers);
        eprintln!("off-diagonal drag: max |dG|, |dk2|, |ddelta| = {dev:?}");
        for k in 0..3 {
            assert!(
                dev[k] < tol[k],
                "off-diagonal drag: deviation {dev:?} vs {tol:?}"
            );
        }
        // control: the comparison resolves a change of the diagonal by the size of the
        // off-diagonal terms (the full model with the changed diagonal is far off)
        let mut shifted = full;
        shifted.drag[1][1] += 0.4;
        let dev_shift = deviation(&shifted, &full, &centers);
        eprintln!("I22 + 0.4 (control): {dev_shift:?}");
        assert!(
            dev_shift[0] > 5.0 * tol[0],
            "a changed I22 should be detected: {dev_shift:?}"
        );
    }
}
