//! The symbolic resultant: term counts, closed-form coefficients, agreement with the numeric
//! pipeline and with Bareiss elimination over Q[params], and the text round trip.

mod common;

use common::random_problem;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use resultant_toolkit::exact::Rational;
use resultant_toolkit::gyrostat::{Moments, SymbolicSystem};
use resultant_toolkit::poly::{parse_mpoly, MPoly, Ring};
use resultant_toolkit::resultant::sylvester_resultant;

#[test]
fn term_counts_match_the_independent_computation() {
    let s = SymbolicSystem::new(Moments::J21J32);
    assert_eq!(s.r.term_count(), 382);
    let counts: Vec<usize> = s
        .r_by_powers_of_y()
        .iter()
        .map(|c| c.term_count())
        .collect();
    assert_eq!(counts, vec![9, 16, 52, 60, 108, 60, 52, 16, 9]);
    assert_eq!(SymbolicSystem::new(Moments::J21).r.term_count(), 703);
}

#[test]
fn extreme_coefficients_have_the_closed_forms() {
    let s = SymbolicSystem::new(Moments::J21J32);
    let c = s.r_by_powers_of_y();
    let lc = parse_mpoly("J32^4*(a1^2 - a_alpha^2)^2*(a2^2 - a_gamma^2)^2").unwrap();
    let c0 = parse_mpoly("(a1^2 - a_gamma^2)^2*(a2^2 - a_alpha^2)^2").unwrap();
    assert_eq!(c[8], lc);
    assert_eq!(c[0], c0);
    // R depends on a_alpha, a_gamma only through their squares
    for v in ["a_alpha", "a_gamma"] {
        let minus = parse_mpoly(&format!("-{v}")).unwrap();
        assert_eq!(s.r.subs(v, &minus).unwrap(), s.r);
    }
}

#[test]
fn bareiss_over_polynomial_coefficients_agrees_with_the_closed_form() {
    let s = SymbolicSystem::new(Moments::J21J32);
    let (f1, f2) = (s.f1.to_univariate("x"), s.f2.to_univariate("x"));
    assert_eq!(sylvester_resultant(&f1, 2, &f2, 2).unwrap(), s.r);
}

#[test]
fn instantiation_equals_the_numeric_resultant() {
    let mut rng = ChaCha8Rng::seed_from_u64(12);
    let systems = [Moments::J21J32, Moments::J21, Moments::J123].map(SymbolicSystem::new);
    for _ in 0..20 {
        let p = random_problem(&mut rng);
        let numeric = p.resultant();
        assert_eq!(systems[0].instantiate(&p), numeric);
        assert_eq!(systems[1].instantiate(&p), numeric);
        let scale = (&p.moments()[2] - &p.moments()[0]).pow(8u64);
        assert_eq!(systems[2].instantiate(&p), numeric.scale(&scale));
    }
}

#[test]
fn printed_text_parses_back_and_instantiates_to_the_numeric_resultant() {
    let s = SymbolicSystem::new(Moments::J21);
    let text = s.r.to_string();
    let back: MPoly = parse_mpoly(&text).unwrap();
    assert_eq!(back, s.r);
    let p = random_problem(&mut ChaCha8Rng::seed_from_u64(13));
    let sys = SymbolicSystem { r: back, ..s };
    assert_eq!(sys.instantiate(&p), p.resultant());
    let _ = Rational::one();
}
