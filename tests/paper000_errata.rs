//! Paper 000, erratum 3 (docs/errata.md): the printed discriminant of the paper's `f1` has the
//! right `/a_gamma^2` and lacks only a factor 4; the crate's `F1 = a_gamma^2 f1` has
//! `a_gamma^2` in its place (issue 23, point 12). Exact rational arithmetic.

use resultant_toolkit::exact::{parse_number, Rational};

fn q(s: &str) -> Rational {
    parse_number(s).unwrap()
}

#[test]
fn printed_discriminant_is_right_for_the_papers_f1_up_to_a_factor_4() {
    // unit a, and a_gamma from a unit b; several J21 and gamma21
    for (a, ag) in [
        (["2/7", "3/7", "6/7"], "8/9"),
        (["1/3", "2/3", "2/3"], "4/9"),
        (["3/5", "0", "4/5"], "12/13"),
    ] {
        let [a1, a2, a3] = a.map(q);
        let ag = q(ag);
        for j21 in ["1", "5/3", "2/7"].map(q) {
            for y in ["-3", "1/2", "7/5", "10"].map(q) {
                // the paper's f1 = A alpha23^2 + B alpha23 + C, with a_{i gamma} = a_i / a_gamma
                let (a1g, a2g, a3g) = (&a1 / &ag, &a2 / &ag, &a3 / &ag);
                let jy = &j21 * &y;
                let s = &a1g + &a2g * &y;
                let big_a = (Rational::from(1) - &a3g * &a3g) * &jy * &jy;
                let big_b = Rational::from(2) * &a3g * &jy * &s;
                let big_c = Rational::from(1) + &y * &y - &s * &s;
                let disc_f1 = &big_b * &big_b - Rational::from(4) * &big_a * &big_c;
                // the printed d
                let c = &a3 * &a3 + &a2 * &a2 - &ag * &ag;
                let bracket =
                    &c * &y * &y + Rational::from(2) * &a1 * &a2 * &y + &a3 * &a3 + &a1 * &a1
                        - &ag * &ag;
                let printed = &jy * &jy * &bracket / (&ag * &ag);
                assert_eq!(disc_f1, Rational::from(4) * &printed);
                // with a_gamma^2 instead of /a_gamma^2 the printed form would be wrong here
                assert_ne!(
                    disc_f1,
                    Rational::from(4) * &jy * &jy * &bracket * &ag * &ag
                );
                // the crate's F1 = a_gamma^2 f1: its discriminant is a_gamma^4 disc(f1), the
                // formula with a_gamma^2 in place of /a_gamma^2
                let ag2 = &ag * &ag;
                let b2 = &big_b * &ag2;
                let disc_big_f1 = &b2 * &b2 - Rational::from(4) * (&big_a * &ag2) * (&big_c * &ag2);
                assert_eq!(
                    disc_big_f1,
                    Rational::from(4) * &j21 * &j21 * &ag2 * &y * &y * &bracket
                );
            }
        }
    }
}
