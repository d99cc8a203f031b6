//! The worked example of `shared/reference/worked_example.md`, reproduced exactly.

use resultant_toolkit::exact::{format_significant, parse_number, Rational};
use resultant_toolkit::gyrostat::{InputOptions, Problem, Realises, SolveOptions};

fn problem() -> Problem {
    Problem::from_numbers(
        ["1", "2", "3"].map(Into::into),
        ["2/7", "3/7", "6/7"].map(Into::into),
        ["1/9", "4/9", "8/9"].map(Into::into),
        InputOptions::default(),
    )
    .unwrap()
}

#[test]
fn resultant_coefficients_match_the_reference() {
    let expected = [
        "3656355865600/248155780267521",
        "-54213560320/1021217202747",
        "14894381829248/248155780267521",
        "-33362698304/1021217202747",
        "1566762253724/82718593422507",
        "-8531945612/1021217202747",
        "483446423792/248155780267521",
        "-1438363025/2042434405494",
        "438144705625/3970492484280336",
    ]
    .map(|s| parse_number(s).unwrap());
    let r = problem().resultant();
    assert_eq!(r.coeffs(), &expected[..]);
}

#[test]
fn resultant_is_squarefree_and_splits_into_quartics() {
    let p = problem();
    let rz = p.resultant().to_primitive_zpoly();
    assert!(rz.is_squarefree());
    let c = resultant_toolkit::gyrostat::Circle::new(&p).unwrap();
    let qb = c.quartic_in_y().to_primitive_zpoly();
    assert_eq!(qb.degree(), Some(4));
    let qm = resultant_toolkit::gyrostat::Circle::new(&p.mirror())
        .unwrap()
        .quartic_in_y()
        .to_primitive_zpoly();
    assert_eq!(qb.mul(&qm).primitive_part(), rz);
}

#[test]
fn counts_and_orientations_match_the_reference() {
    let p = problem();
    let counts = p.counts();
    assert_eq!(counts.real_roots, Some(4));
    assert_eq!(counts.orientations_b, 2);
    assert_eq!(counts.orientations_mirror, 2);
    let (list, continuum) = p.orientations(&SolveOptions::for_digits(40));
    assert!(!continuum);
    let generic: Vec<_> = list
        .iter()
        .filter(|o| o.branch.as_str() == "generic")
        .collect();
    assert_eq!(generic.len(), 4, "all four from the resultant branch");
    let mut ys: Vec<(String, String, Realises)> = generic
        .iter()
        .map(|o| {
            let y = o.y.as_ref().unwrap();
            let x = o.x.as_ref().unwrap();
            (
                format_significant(&y.midpoint(), 20),
                format_significant(&x.midpoint(), 20),
                o.realises,
            )
        })
        .collect();
    ys.sort_by(|a, b| a.0.cmp(&b.0));
    let reference = [
        (
            "0.50585989373915968847",
            "-3.6070745805833376283",
            Realises::B,
        ),
        (
            "0.90052827226668080748",
            "-1.9743113708593168058",
            Realises::Mirror,
        ),
        (
            "1.7855849095980846721",
            "-34.979945610560553020",
            Realises::Mirror,
        ),
        (
            "4.8208346967843327662",
            "-28.701276605471697689",
            Realises::B,
        ),
    ];
    for (got, want) in ys.iter().zip(reference.iter()) {
        assert_eq!((got.0.as_str(), got.1.as_str(), got.2), *want);
    }
    let first = generic
        .iter()
        .find(|o| format_significant(&o.y.as_ref().unwrap().midpoint(), 8) == "0.50585989")
        .unwrap();
    let check = |v: &[resultant_toolkit::exact::RationalInterval; 3], want: [&str; 3]| {
        for i in 0..3 {
            let w = parse_number(want[i]).unwrap();
            let got = v[i].midpoint();
            let diff = &got - &w;
            let tol = parse_number("1e-19").unwrap();
            assert!(
                diff.clone() < tol.clone() && -diff < tol,
                "component {i}: {} vs {}",
                format_significant(&got, 22),
                want[i]
            );
        }
    };
    check(
        &first.alpha,
        [
            "-0.23680423599753288386",
            "0.93624435907400881640",
            "-0.25955780457486381728",
        ],
    );
    check(
        &first.beta,
        [
            "-0.68194916125037762941",
            "0.030110806881739173214",
            "0.73077950216110814171",
        ],
    );
    check(
        &first.gamma,
        [
            "0.69200368155345185376",
            "0.35005690881773645420",
            "0.63134068877701819202",
        ],
    );
    check(
        &first.k,
        [
            "-2.6664968385579100805",
            "-0.97802844406079752478",
            "-2.4480244063181060674",
        ],
    );
    let tiny = parse_number("1e-30").unwrap();
    for o in &list {
        assert!(
            o.residual < tiny,
            "residual {}",
            format_significant(&o.residual, 3)
        );
    }
    let _ = Rational::from(0u32);
}
