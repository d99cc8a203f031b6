//! Writes the seeded instance files of the peer benchmarks (`benches/peers/`), in the JSON Lines
//! format of `resultant-cli solve --batch`: one object `{"id", "J", "a", "b"}` per line.
//!
//! ```sh
//! cargo run --release --example peer_instances -- OUT_DIR [N] [SEED]
//! ```
//!
//! writes `OUT_DIR/float53.jsonl`, `OUT_DIR/small.jsonl` and `OUT_DIR/rat53.jsonl`, `N`
//! instances each (default 1000), from `ChaCha8Rng::seed_from_u64(SEED)` (default 20261213;
//! each family gets its own stream, `SEED + family index`).
//!
//! Families:
//! * `float53`: `J` = three random doubles in [1, 10), sorted and distinct; `a`, `b` = random
//!   directions (uniform on the sphere by rejection) normalised *in floating point*, so
//!   `| |v|^2 - 1 |` is ~1e-16, not 0. Every component is a JSON number with 17 significant
//!   digits, which a correctly rounded reader maps back to the same double; the instance is the
//!   exact binary value of those doubles (the solver's float tolerance on `|v|^2` applies, so
//!   `R` does not split).
//! * `small`: `J` = three distinct integers in 1..=12; `a`, `b` = exact unit vectors
//!   `(2p, 2q, 1 - p^2 - q^2)/(1 + p^2 + q^2)` with `p, q = n/d`, `|n| <= 4`, `1 <= d <= 4`,
//!   written as exact strings `"n/d"`. Only generic instances are kept: every component of `a`
//!   and `b` nonzero and `a_i^2 != a_alpha^2`, `a_i^2 != a_gamma^2` (no special branch).
//! * `rat53`: `J` = exact binary values of random doubles in [1, 10), written as exact
//!   fractions; `a`, `b` = stereographic images of random doubles `p, q` in (-1, 1) with a random
//!   sign of the third component: exact rational unit vectors with ~110-bit numerators and
//!   denominators, written as exact fractions.
//!
//! The generator also checks that `serde_json` (as built for this crate) reads every float back
//! to the same double, and reports on stderr how many it does not (its default float parser
//! is not guaranteed to be correctly rounded).

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use resultant_toolkit::exact::{f64_exact, Rational};
use std::io::Write;

fn stereo(p: &Rational, q: &Rational) -> [Rational; 3] {
    let one = Rational::from(1u32);
    let s2 = p * p + q * q;
    let d = &one + &s2;
    let two = Rational::from(2u32);
    [&two * p / &d, &two * q / &d, (&one - &s2) / &d]
}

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

fn moments_f64(rng: &mut ChaCha8Rng) -> [f64; 3] {
    loop {
        let mut j: [f64; 3] = [0, 1, 2].map(|_| rng.random_range(1.0..10.0));
        j.sort_by(f64::total_cmp);
        if j[0] < j[1] && j[1] < j[2] {
            return j;
        }
    }
}

fn json_f64(x: f64) -> String {
    format!("{x:.16e}")
}

fn json_q(q: &Rational) -> String {
    format!("\"{q}\"")
}

fn line(id: usize, j: &[String; 3], a: &[String; 3], b: &[String; 3]) -> String {
    format!(
        "{{\"id\":{id},\"J\":[{}],\"a\":[{}],\"b\":[{}]}}",
        j.join(","),
        a.join(","),
        b.join(",")
    )
}

fn generic(a: &[Rational; 3], b: &[Rational; 3]) -> bool {
    let zero = Rational::from(0u32);
    if a.iter().chain(b.iter()).any(|c| *c == zero) {
        return false;
    }
    let (aa2, ag2) = (&b[0] * &b[0], &b[2] * &b[2]);
    a.iter().all(|c| {
        let c2 = c * c;
        c2 != aa2 && c2 != ag2
    })
}

fn float53(rng: &mut ChaCha8Rng, n: usize, misread: &mut usize) -> Vec<String> {
    (0..n)
        .map(|id| {
            let j = moments_f64(rng);
            let a = direction_f64(rng);
            let b = direction_f64(rng);
            for x in j.iter().chain(a.iter()).chain(b.iter()) {
                let back: f64 = serde_json::from_str(&json_f64(*x)).expect("valid JSON number");
                let std_back: f64 = json_f64(*x).parse().expect("valid float");
                assert_eq!(std_back.to_bits(), x.to_bits(), "17 digits round-trip");
                if back.to_bits() != x.to_bits() {
                    if *misread == 0 {
                        eprintln!(
                            "example: serde_json reads {} as {back:e} (bits {:#x}), the correctly rounded value is {x:e} (bits {:#x})",
                            json_f64(*x),
                            back.to_bits(),
                            x.to_bits()
                        );
                    }
                    *misread += 1;
                }
            }
            line(id, &j.map(json_f64), &a.map(json_f64), &b.map(json_f64))
        })
        .collect()
}

fn small(rng: &mut ChaCha8Rng, n: usize) -> Vec<String> {
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let mut j: Vec<i64> = (0..3).map(|_| rng.random_range(1..=12)).collect();
        j.sort();
        if j[0] == j[1] || j[1] == j[2] {
            continue;
        }
        let mut r = || {
            Rational::from(rng.random_range(-4i64..=4)) / Rational::from(rng.random_range(1i64..=4))
        };
        let (p1, q1, p2, q2) = (r(), r(), r(), r());
        let a = stereo(&p1, &q1);
        let b = stereo(&p2, &q2);
        if !generic(&a, &b) {
            continue;
        }
        let js = [0, 1, 2].map(|i| format!("\"{}\"", j[i]));
        out.push(line(
            out.len(),
            &js,
            &a.clone().map(|c| json_q(&c)),
            &b.map(|c| json_q(&c)),
        ));
    }
    out
}

fn rat53_direction(rng: &mut ChaCha8Rng) -> [Rational; 3] {
    let mut param = || f64_exact(rng.random_range(-1.0..1.0)).expect("finite");
    let (p, q) = (param(), param());
    let mut v = stereo(&p, &q);
    if rng.random_bool(0.5) {
        v[2] = -v[2].clone();
    }
    v
}

fn rat53(rng: &mut ChaCha8Rng, n: usize) -> Vec<String> {
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let j = moments_f64(rng).map(|c| f64_exact(c).expect("finite"));
        let a = rat53_direction(rng);
        let b = rat53_direction(rng);
        if !generic(&a, &b) {
            continue;
        }
        out.push(line(
            out.len(),
            &j.map(|c| json_q(&c)),
            &a.map(|c| json_q(&c)),
            &b.map(|c| json_q(&c)),
        ));
    }
    out
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let dir = args
        .get(1)
        .ok_or("usage: peer_instances OUT_DIR [N] [SEED]")?;
    let n: usize = args.get(2).map(|s| s.parse()).transpose()?.unwrap_or(1000);
    let seed: u64 = args
        .get(3)
        .map(|s| s.parse())
        .transpose()?
        .unwrap_or(20261213);
    std::fs::create_dir_all(dir)?;
    let mut misread = 0usize;
    let families: [(&str, Vec<String>); 3] = [
        (
            "float53",
            float53(&mut ChaCha8Rng::seed_from_u64(seed), n, &mut misread),
        ),
        ("small", small(&mut ChaCha8Rng::seed_from_u64(seed + 1), n)),
        ("rat53", rat53(&mut ChaCha8Rng::seed_from_u64(seed + 2), n)),
    ];
    for (name, lines) in &families {
        let path = std::path::Path::new(dir).join(format!("{name}.jsonl"));
        let mut f = std::io::BufWriter::new(std::fs::File::create(&path)?);
        for l in lines {
            writeln!(f, "{l}")?;
        }
        eprintln!("wrote {} instances to {}", lines.len(), path.display());
    }
    eprintln!(
        "serde_json (default features) misread {misread} of {} float53 numbers by at least one ulp",
        9 * n
    );
    Ok(())
}
