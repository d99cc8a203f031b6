//! The float filter's double-double tier (`precise_orientations_from`) against the exact path:
//! on seeded `float53`-like instances (random doubles, as in `examples/peer_instances.rs`) and on
//! exactly unit small-rational ones, every double-double enclosure must meet the exact path's
//! (300-bit) enclosure of the same quantity and contain its midpoint, and every string it
//! certifies at 6, 10, 12, 15 and 25 digits must be the exact path's certified string, character
//! for character. The fast decimal output of the `f64` enclosures is checked the same way.
//!
//! `GYROSTAT_PRECISE_CHECK=N` runs `N` instances of each family instead of the default.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use resultant_toolkit::exact::{
    certified_significant, certified_significant_dd, certified_significant_f64, Rational,
    RationalInterval,
};
use resultant_toolkit::gyrostat::{
    filtered_orientations, precise_orientations_from, InputOptions, Number, Orientation,
    PreciseOrientation, Problem, SolveOptions,
};
use resultant_toolkit::interval::Dd;

const DIGITS: [usize; 5] = [6, 10, 12, 15, 25];

fn direction_f64(rng: &mut ChaCha8Rng) -> [f64; 3] {
    loop {
        let v: [f64; 3] = [0, 1, 2].map(|_| rng.random_range(-1.0..1.0));
        let n2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
        if n2 > 0.01 && n2 <= 1.0 {
            let n = n2.sqrt();
            return v.map(|c| c / n);
        }
    }
}

fn float53(rng: &mut ChaCha8Rng) -> Option<Problem> {
    let mut j: [f64; 3] = [0, 1, 2].map(|_| rng.random_range(1.0..10.0));
    j.sort_by(f64::total_cmp);
    Problem::from_numbers(
        j.map(Number::Float),
        direction_f64(rng).map(Number::Float),
        direction_f64(rng).map(Number::Float),
        InputOptions::default(),
    )
    .ok()
}

fn stereo(p: Rational, q: Rational) -> [Rational; 3] {
    let one = Rational::from(1u32);
    let s2 = &p * &p + &q * &q;
    let d = &one + &s2;
    [
        Rational::from(2u32) * &p / &d,
        Rational::from(2u32) * &q / &d,
        (&one - &s2) / &d,
    ]
}

fn small_rational(rng: &mut ChaCha8Rng) -> Option<Problem> {
    let mut r = || Rational::from_signeds(rng.random_range(-4i64..=4), rng.random_range(1i64..=4));
    let (a, b) = (stereo(r(), r()), stereo(r(), r()));
    let mut j = [0, 1, 2].map(|_| rng.random_range(1u32..=12));
    j.sort();
    if j[0] == j[1] || j[1] == j[2] {
        return None;
    }
    Problem::new(j.map(Rational::from), a, b).ok()
}

fn dd_values(o: &PreciseOrientation) -> Vec<Dd> {
    let mut v = vec![o.y, o.x];
    v.extend(o.alpha.iter().chain(&o.beta).chain(&o.gamma).chain(&o.k));
    v.extend(o.quaternion.iter());
    v
}

fn exact_values(o: &Orientation) -> Vec<RationalInterval> {
    let mut v = vec![o.y.clone().unwrap(), o.x.clone().unwrap()];
    v.extend(
        o.alpha
            .iter()
            .chain(&o.beta)
            .chain(&o.gamma)
            .chain(&o.k)
            .cloned(),
    );
    v.extend(o.quaternion.iter().cloned());
    v
}

#[derive(Default, Debug)]
struct Tally {
    instances: usize,
    filter_declined: usize,
    tier_declined: usize,
    /// per digit count: instances with every value certified, values certified, values
    all_certified: [usize; 5],
    values_certified: [usize; 5],
    values: usize,
}

/// One instance: the tier against the exact path (panics on any disagreement).
fn check(p: &Problem, k_beta: &Rational, t: &mut Tally) {
    t.instances += 1;
    let Ok(fast) = filtered_orientations(p, k_beta) else {
        t.filter_declined += 1;
        return;
    };
    let Ok(precise) = precise_orientations_from(p, k_beta, &fast) else {
        t.tier_declined += 1;
        return;
    };
    assert_eq!(precise.len(), fast.len());
    let opts = SolveOptions {
        k_beta: k_beta.clone(),
        bits: 300,
    };
    let (exact, _) = p.orientations(&opts);
    let mut all = [true; 5];
    for (o, f) in precise.iter().zip(&fast) {
        assert_eq!(o.realises, f.realises);
        let (ylo, yhi) = o.y.bounds_rational().unwrap();
        let matches: Vec<&Orientation> = exact
            .iter()
            .filter(|e| e.y.as_ref().is_some_and(|y| y.lo <= yhi && ylo <= y.hi))
            .collect();
        assert_eq!(matches.len(), 1, "{p:?}: y = {:?}", o.y);
        let e = matches[0];
        assert_eq!(e.realises, o.realises, "{p:?}");
        let fv = {
            let mut v = vec![f.y, f.x];
            v.extend(f.alpha.iter().chain(&f.beta).chain(&f.gamma).chain(&f.k));
            v.extend(f.quaternion.iter());
            v
        };
        for ((x, iv), fiv) in dd_values(o).iter().zip(exact_values(e)).zip(fv) {
            let (lo, hi) = x.bounds_rational().expect("a claimed enclosure");
            assert!(lo <= iv.hi && iv.lo <= hi, "{p:?}: {x:?} misses {iv:?}");
            assert!(
                lo <= iv.midpoint() && iv.midpoint() <= hi,
                "{p:?}: {x:?} misses the midpoint of {iv:?}"
            );
            t.values += 1;
            for (i, &d) in DIGITS.iter().enumerate() {
                let want = certified_significant(&iv.lo, &iv.hi, d);
                let got = certified_significant_dd(x, d);
                if let Some(s) = &got {
                    assert_eq!(want.as_ref(), Some(s), "{p:?}: {x:?} at {d} digits");
                    t.values_certified[i] += 1;
                } else {
                    all[i] = false;
                }
                if let Some(s) = certified_significant_f64(fiv.lo(), fiv.hi(), d) {
                    assert_eq!(want.as_ref(), Some(&s), "{p:?}: {fiv:?} at {d} digits");
                }
            }
        }
    }
    for (n, ok) in t.all_certified.iter_mut().zip(all) {
        *n += usize::from(ok);
    }
}

fn report(name: &str, t: &Tally) {
    eprintln!(
        "{name}: {} instances, filter declined {}, tier declined {}",
        t.instances, t.filter_declined, t.tier_declined
    );
    for (i, d) in DIGITS.iter().enumerate() {
        eprintln!(
            "  {d:2} digits: {:.2}% of instances all certified, {:.3}% of values",
            100.0 * t.all_certified[i] as f64 / t.instances as f64,
            100.0 * t.values_certified[i] as f64 / t.values.max(1) as f64
        );
    }
}

fn count(default: usize) -> usize {
    std::env::var("GYROSTAT_PRECISE_CHECK")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

#[test]
fn float53_instances_agree_with_the_exact_path() {
    let mut rng = ChaCha8Rng::seed_from_u64(20261221);
    let mut t = Tally::default();
    let n = count(60);
    while t.instances < n {
        let Some(p) = float53(&mut rng) else { continue };
        // every fourth with a free component k.beta
        let k_beta = if t.instances % 4 == 3 {
            Rational::from_signeds(rng.random_range(-20i64..20), 7)
        } else {
            Rational::from(0u32)
        };
        check(&p, &k_beta, &mut t);
    }
    report("float53", &t);
    // the tier answers wherever the filter does, and certifies 15 digits of every value of
    // nearly every instance
    assert_eq!(t.tier_declined, 0);
    let answered = t.instances - t.filter_declined;
    assert!(t.all_certified[3] as f64 >= 0.95 * answered as f64, "{t:?}");
}

#[test]
fn small_rational_instances_agree_with_the_exact_path() {
    let mut rng = ChaCha8Rng::seed_from_u64(20261222);
    let mut t = Tally::default();
    let n = count(25);
    while t.instances < n {
        let Some(p) = small_rational(&mut rng) else {
            continue;
        };
        check(&p, &Rational::from(0u32), &mut t);
    }
    report("small rational", &t);
    let answered = t.instances - t.filter_declined - t.tier_declined;
    assert!(answered >= n / 2, "{t:?}");
    assert!(t.all_certified[3] as f64 >= 0.9 * answered as f64, "{t:?}");
}
