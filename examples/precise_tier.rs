//! Certification rates and timings of the float filter's `f64` enclosures and of its
//! double-double tier (`precise_orientations_from`) on a JSON-lines instance file (the format
//! of `resultant-cli solve --batch`, e.g. the peers' `float53.jsonl`):
//!
//! ```sh
//! cargo run --release --example peer_instances -- /tmp/peers 2000
//! cargo run --release --example precise_tier -- /tmp/peers/float53.jsonl [N] [EXACT_N]
//! ```
//!
//! For the first `N` instances (default all) it prints, per digit count, the fraction of
//! values certified (every `y`, `x`, `alpha`, `beta`, `gamma`, `k`, quaternion component) and
//! of instances with *all* values certified, for both tiers; then the time per instance of the
//! filter alone, of the tier alone, and of the tier's decimal output at 15 digits. With
//! `EXACT_N > 0` it also compares the strings of the first `EXACT_N` instances with the exact
//! path's (`Problem::orientations` at 300 bits) and counts disagreements (there must be none).

use resultant_toolkit::exact::{
    certified_significant, certified_significant_dd, certified_significant_f64,
};
use resultant_toolkit::gyrostat::{
    filtered_orientations, parse_batch_line, precise_orientations_from, FloatOrientation,
    InputOptions, PreciseOrientation, SolveOptions,
};
use resultant_toolkit::interval::{Dd, Interval};
use std::time::Instant;

fn float_values(o: &FloatOrientation) -> Vec<Interval> {
    let mut v = vec![o.y, o.x];
    v.extend(o.alpha.iter().chain(&o.beta).chain(&o.gamma).chain(&o.k));
    v.extend(o.quaternion.iter());
    v
}

fn dd_values(o: &PreciseOrientation) -> Vec<Dd> {
    let mut v = vec![o.y, o.x];
    v.extend(o.alpha.iter().chain(&o.beta).chain(&o.gamma).chain(&o.k));
    v.extend(o.quaternion.iter());
    v
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let path = args.get(1).expect("usage: precise_tier FILE [N] [EXACT_N]");
    let n: usize = args.get(2).map_or(usize::MAX, |s| s.parse().expect("N"));
    let exact_n: usize = args.get(3).map_or(0, |s| s.parse().expect("EXACT_N"));
    let text = std::fs::read_to_string(path).expect("read the instance file");
    let cases: Vec<_> = text
        .lines()
        .filter(|l| !l.trim().is_empty())
        .take(n)
        .map(|l| parse_batch_line(l, InputOptions::default()).expect("a valid line"))
        .collect();
    let digits = [6usize, 10, 12, 15, 20, 25, 28];
    let (mut filtered, mut precise) = (Vec::new(), Vec::new());
    let mut declined = (0, 0);
    for c in &cases {
        match filtered_orientations(&c.problem, &c.k_beta) {
            Ok(list) => {
                match precise_orientations_from(&c.problem, &c.k_beta, &list) {
                    Ok(p) => precise.push(Some(p)),
                    Err(_) => {
                        declined.1 += 1;
                        precise.push(None)
                    }
                }
                filtered.push(Some(list));
            }
            Err(_) => {
                declined.0 += 1;
                filtered.push(None);
                precise.push(None);
            }
        }
    }
    println!(
        "{} instances; the filter declined {}, the dd tier {} more",
        cases.len(),
        declined.0,
        declined.1
    );
    println!("digits | f64 values | f64 all-instances | dd values | dd all-instances");
    for &d in &digits {
        let (mut fv, mut ft, mut fi, mut dv, mut dt, mut di) = (0, 0, 0, 0, 0, 0);
        for (f, p) in filtered.iter().zip(&precise) {
            if let Some(list) = f {
                let mut all = true;
                for o in list {
                    for iv in float_values(o) {
                        ft += 1;
                        let ok = certified_significant_f64(iv.lo(), iv.hi(), d).is_some();
                        fv += usize::from(ok);
                        all &= ok;
                    }
                }
                fi += usize::from(all);
            }
            if let Some(list) = p {
                let mut all = true;
                for o in list {
                    for x in dd_values(o) {
                        dt += 1;
                        let ok = certified_significant_dd(&x, d).is_some();
                        dv += usize::from(ok);
                        all &= ok;
                    }
                }
                di += usize::from(all);
            }
        }
        let pct = |a: usize, b: usize| 100.0 * a as f64 / b.max(1) as f64;
        println!(
            "{d:6} | {:9.3}% | {:16.2}% | {:8.3}% | {:15.2}%",
            pct(fv, ft),
            pct(fi, cases.len()),
            pct(dv, dt),
            pct(di, cases.len())
        );
    }
    // timings: best of three passes over the whole list
    let time = |f: &mut dyn FnMut()| -> f64 {
        let mut best = f64::INFINITY;
        for _ in 0..3 {
            let t = Instant::now();
            f();
            best = best.min(t.elapsed().as_secs_f64());
        }
        best / cases.len() as f64 * 1e6
    };
    let mut sink = 0usize;
    let t_filter = time(&mut || {
        for c in &cases {
            sink += filtered_orientations(&c.problem, &c.k_beta).map_or(0, |l| l.len());
        }
    });
    let t_tier = time(&mut || {
        for (c, f) in cases.iter().zip(&filtered) {
            if let Some(list) = f {
                sink +=
                    precise_orientations_from(&c.problem, &c.k_beta, list).map_or(0, |l| l.len());
            }
        }
    });
    let t_format = time(&mut || {
        for p in precise.iter().flatten() {
            for o in p {
                for x in dd_values(o) {
                    sink += certified_significant_dd(&x, 15).map_or(0, |s| s.len());
                }
            }
        }
    });
    println!(
        "time per instance: filter {t_filter:.2} us, dd tier {t_tier:.2} us, dd strings at 15 digits {t_format:.2} us ({sink})"
    );
    if exact_n > 0 {
        let (mut compared, mut bad) = (0, 0);
        for (c, p) in cases.iter().zip(&precise).take(exact_n) {
            let Some(list) = p else { continue };
            let opts = SolveOptions {
                bits: 300,
                k_beta: c.k_beta.clone(),
            };
            let (exact, _) = c.problem.orientations(&opts);
            for o in list {
                let (ylo, yhi) = o.y.bounds_rational().unwrap();
                let e = exact
                    .iter()
                    .find(|e| e.y.as_ref().is_some_and(|y| y.lo <= yhi && ylo <= y.hi))
                    .expect("a matching exact orientation");
                let mut ev = vec![e.y.clone().unwrap(), e.x.clone().unwrap()];
                ev.extend(
                    e.alpha
                        .iter()
                        .chain(&e.beta)
                        .chain(&e.gamma)
                        .chain(&e.k)
                        .cloned(),
                );
                ev.extend(e.quaternion.iter().cloned());
                for (x, iv) in dd_values(o).iter().zip(&ev) {
                    for &d in &digits {
                        if let Some(s) = certified_significant_dd(x, d) {
                            compared += 1;
                            if certified_significant(&iv.lo, &iv.hi, d).as_ref() != Some(&s) {
                                bad += 1;
                            }
                        }
                    }
                }
            }
        }
        println!("exact comparison: {compared} certified strings, {bad} disagreements");
    }
}
