//! Our side of the peer benchmarks (`benches/peers/run.sh`): reads an instance file (JSON Lines,
//! `{"id", "J", "a", "b"}` as for `resultant-cli solve --batch`) and times, per instance,
//!
//! * `count`: [`Problem::counts`] (certified: distinct real roots of `R`, orientations for `b`
//!   and for its mirror);
//! * `full`: [`Problem::orientations`] with `SolveOptions::for_digits(16)` (every orientation
//!   with certified enclosures of `y`, `x`, `alpha`, `beta`, `gamma`, `k`, the quaternion);
//! * `f64` (with `--f64`): an *uncertified* float baseline, see [`f64_pipeline`].
//!
//! ```sh
//! cargo run --release --example peer_timing -- FILE --out RECORDS.jsonl \
//!     [--path default|filter|exact] [--count-budget-s S] [--full-budget-s S] [--f64]
//! ```
//!
//! Each instance is timed once per operation (the f64 baseline: mean of 20 repetitions), in file
//! order, after a warm-up on the first three instances. Times are CPU time of the thread
//! (`CLOCK_THREAD_CPUTIME_ID`), like PARI's `getabstime()` and the python-flint script, so the
//! load of a shared machine does not inflate them. An operation stops taking new instances once
//! its budget (wall-clock seconds) is spent, so slow paths are measured on a prefix of the file. One JSON line per instance goes
//! to `--out` (times in microseconds, counts); a summary (median and mean per instance) goes to
//! stderr.
//!
//! Numbers are read with Rust's correctly rounded `f64::from_str` (JSON numbers) or
//! `parse_number` (strings), so a 17-significant-digit JSON number is the exact binary value of
//! the double it was written from. (`serde_json` without its `float_roundtrip` feature is not
//! correctly rounded; see `docs/performance_peers.md`.)
//!
//! `--path` selects the solver path: `default` and `filter` (the float filter with the exact
//! fallback: `counts()`, and `filtered_orientations` else `orientations`), `exact` (the filter
//! off: `counts_exact()` and `orientations`).

use resultant_toolkit::gyrostat::{
    filtered_orientations, InputOptions, Number, Problem, Realises, SolveOptions,
};
use std::io::{BufRead, Write};
use std::time::Instant;

/// The elements of the JSON array under `key` in a flat instance line, as user numbers
/// (strings are exact text, bare numbers are doubles read with correct rounding).
fn array_of(line: &str, key: &str) -> Result<[Number; 3], String> {
    let pat = format!("\"{key}\":");
    let start = line.find(&pat).ok_or(format!("missing \"{key}\""))? + pat.len();
    let rest = line[start..].trim_start();
    let rest = rest
        .strip_prefix('[')
        .ok_or(format!("\"{key}\" is not an array"))?;
    let end = rest.find(']').ok_or(format!("unterminated \"{key}\""))?;
    let items: Vec<Number> = rest[..end]
        .split(',')
        .map(|s| {
            let s = s.trim();
            if let Some(t) = s.strip_prefix('"').and_then(|t| t.strip_suffix('"')) {
                Ok(Number::Text(t.to_string()))
            } else {
                s.parse::<f64>()
                    .map(Number::Float)
                    .map_err(|e| format!("\"{key}\": {s}: {e}"))
            }
        })
        .collect::<Result<_, _>>()?;
    items
        .try_into()
        .map_err(|_| format!("\"{key}\" must have 3 components"))
}

fn id_of(line: &str) -> Result<i64, String> {
    let start = line.find("\"id\":").ok_or("missing \"id\"")? + 5;
    let rest = &line[start..];
    let end = rest.find([',', '}']).ok_or("bad \"id\"")?;
    rest[..end].trim().parse().map_err(|e| format!("id: {e}"))
}

/// Complex numbers for the Aberth iteration of the float baseline.
#[derive(Clone, Copy, Debug)]
struct C(f64, f64);
impl C {
    fn add(self, o: C) -> C {
        C(self.0 + o.0, self.1 + o.1)
    }
    fn sub(self, o: C) -> C {
        C(self.0 - o.0, self.1 - o.1)
    }
    fn mul(self, o: C) -> C {
        C(self.0 * o.0 - self.1 * o.1, self.0 * o.1 + self.1 * o.0)
    }
    fn div(self, o: C) -> C {
        let d = o.0 * o.0 + o.1 * o.1;
        C(
            (self.0 * o.0 + self.1 * o.1) / d,
            (self.1 * o.0 - self.0 * o.1) / d,
        )
    }
    fn abs(self) -> f64 {
        self.0.hypot(self.1)
    }
}

fn pmul(p: &[f64], q: &[f64]) -> Vec<f64> {
    let mut r = vec![0.0; p.len() + q.len() - 1];
    for (i, a) in p.iter().enumerate() {
        for (j, b) in q.iter().enumerate() {
            r[i + j] += a * b;
        }
    }
    r
}

fn psub(p: &[f64], q: &[f64]) -> Vec<f64> {
    let n = p.len().max(q.len());
    (0..n)
        .map(|i| p.get(i).copied().unwrap_or(0.0) - q.get(i).copied().unwrap_or(0.0))
        .collect()
}

fn peval(p: &[f64], y: f64) -> f64 {
    p.iter().rev().fold(0.0, |acc, c| acc * y + c)
}

/// All complex roots of `p` (coefficients low to high, nonzero leading coefficient) by the
/// Aberth-Ehrlich iteration in f64. Uncertified.
fn aberth(p: &[f64]) -> Vec<C> {
    let n = p.len() - 1;
    let lc = p[n];
    let monic: Vec<f64> = p.iter().map(|c| c / lc).collect();
    let dp: Vec<f64> = (1..=n).map(|i| i as f64 * monic[i]).collect();
    // radius: geometric mean of |a0| (roots' product modulus), clamped by the Cauchy bound
    let cauchy = 1.0 + monic[..n].iter().fold(0.0f64, |m, c| m.max(c.abs()));
    let r0 = monic[0].abs().powf(1.0 / n as f64).clamp(1e-3, cauchy);
    let mut z: Vec<C> = (0..n)
        .map(|k| {
            let t = 2.0 * std::f64::consts::PI * (k as f64 + 0.25) / n as f64 + 0.4;
            C(r0 * t.cos(), r0 * t.sin())
        })
        .collect();
    let ev = |q: &[f64], x: C| {
        q.iter()
            .rev()
            .fold(C(0.0, 0.0), |acc, &c| acc.mul(x).add(C(c, 0.0)))
    };
    // Aberth-Ehrlich sweeps (Gauss-Seidel); a root is frozen once its correction is below
    // 2^-50 of its modulus (or the correction is not finite).
    let mut done = vec![false; n];
    for _ in 0..100 {
        let mut all = true;
        for i in 0..n {
            if done[i] {
                continue;
            }
            let ratio = ev(&monic, z[i]).div(ev(&dp, z[i]));
            let mut s = C(0.0, 0.0);
            for j in 0..n {
                if j != i {
                    s = s.add(C(1.0, 0.0).div(z[i].sub(z[j])));
                }
            }
            let w = ratio.div(C(1.0, 0.0).sub(ratio.mul(s)));
            if !(w.0.is_finite() && w.1.is_finite()) {
                done[i] = true;
                continue;
            }
            z[i] = z[i].sub(w);
            if w.abs() <= 1e-15 * z[i].abs() {
                done[i] = true;
            } else {
                all = false;
            }
        }
        if all {
            break;
        }
    }
    z
}

/// `R`, `S10 = A1 C2 - A2 C1`, `S11 = A1 B2 - A2 B1` in f64 (coefficients low to high), from
/// the closed-form coefficients `F1 = A1 x^2 + B1 x + C1`, `F2 = A2 x^2 + B2 x + C2`.
fn f64_resultant(j: [f64; 3], a: [f64; 3], b: [f64; 3]) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let j21 = (j[1] - j[0]) / (j[2] - j[0]);
    let j32 = (j[2] - j[1]) / (j[2] - j[0]);
    let [a1, a2, a3] = a;
    let (aa2, ag2) = (b[0] * b[0], b[2] * b[2]);
    let a1c = [0.0, 0.0, j21 * j21 * (ag2 - a3 * a3)];
    let b1c = [0.0, 2.0 * a3 * j21 * a1, 2.0 * a3 * j21 * a2];
    let c1c = [ag2 - a1 * a1, -2.0 * a1 * a2, ag2 - a2 * a2];
    let a2c = [
        aa2 - a2 * a2,
        2.0 * a1 * a2 * j32,
        j32 * j32 * (aa2 - a1 * a1),
    ];
    let b2c = [-2.0 * a3 * a2, 2.0 * a3 * a1 * j32];
    let c2c = [aa2 - a3 * a3];
    let s10 = psub(&pmul(&a1c, &c2c), &pmul(&a2c, &c1c));
    let s11 = psub(&pmul(&a1c, &b2c), &pmul(&a2c, &b1c));
    let t = psub(&pmul(&b1c, &c2c), &pmul(&b2c, &c1c));
    let mut r = psub(&pmul(&s10, &s10), &pmul(&s11, &t));
    while r.len() > 1 && r[r.len() - 1] == 0.0 {
        r.pop();
    }
    (r, s10, s11)
}

/// The uncertified f64 pipeline: `R` from [`f64_resultant`], all roots by Aberth-Ehrlich, a
/// root taken as real when `|Im z| <= 1e-8 (1 + |z|)` (a guess, not a proof), polished by two
/// Newton steps, then `x* = -S10(y)/S11(y)`, `alpha`, `gamma`, `beta = gamma x alpha`, `k`, and
/// the sign of `a.beta` (b or mirror) in f64.
/// Returns (real roots of `R`, orientations for b, for the mirror).
fn f64_pipeline(j: [f64; 3], a: [f64; 3], b: [f64; 3]) -> (usize, usize, usize) {
    let (r, s10, s11) = f64_resultant(j, a, b);
    let [a1, a2, a3] = a;
    let j21 = (j[1] - j[0]) / (j[2] - j[0]);
    let j32 = (j[2] - j[1]) / (j[2] - j[0]);
    let dr: Vec<f64> = (1..r.len()).map(|i| i as f64 * r[i]).collect();
    let mut real = 0;
    let (mut nb, mut nm) = (0, 0);
    for z in aberth(&r) {
        if z.1.abs() > 1e-8 * (1.0 + z.0.abs()) {
            continue;
        }
        real += 1;
        let mut y = z.0;
        for _ in 0..2 {
            let d = peval(&dr, y);
            if d != 0.0 {
                y -= peval(&r, y) / d;
            }
        }
        let x = -peval(&s10, y) / peval(&s11, y);
        let g1 = b[2] / (a1 + a2 * y - a3 * j21 * x * y);
        let gamma = [g1, g1 * y, -j21 * x * y * g1];
        let al3 = b[0] / (a3 + a2 * x - a1 * j32 * x * y);
        let alpha = [-j32 * x * y * al3, x * al3, al3];
        let beta = [
            gamma[1] * alpha[2] - gamma[2] * alpha[1],
            gamma[2] * alpha[0] - gamma[0] * alpha[2],
            gamma[0] * alpha[1] - gamma[1] * alpha[0],
        ];
        let jd = |u: &[f64; 3], v: &[f64; 3]| {
            j[0] * u[0] * v[0] + j[1] * u[1] * v[1] + j[2] * u[2] * v[2]
        };
        let (ka, kg) = (-jd(&alpha, &beta), -4.0 * jd(&gamma, &beta));
        let k = [0, 1, 2].map(|i| ka * alpha[i] + kg * gamma[i]);
        std::hint::black_box(k);
        let ab = a1 * beta[0] + a2 * beta[1] + a3 * beta[2];
        if b[1] == 0.0 {
            nb += 1;
            nm += 1;
        } else if (ab > 0.0) == (b[1] > 0.0) {
            nb += 1;
        } else {
            nm += 1;
        }
    }
    (real, nb, nm)
}

fn to_f64(n: &Number) -> f64 {
    match n {
        Number::Float(x) => *x,
        Number::Text(s) => resultant_toolkit::exact::rational_to_f64_nearest(
            &resultant_toolkit::exact::parse_number(s).expect("parsed before"),
        ),
        Number::Exact(q) => resultant_toolkit::exact::rational_to_f64_nearest(q),
    }
}

/// CPU time of the calling thread, in seconds (`CLOCK_THREAD_CPUTIME_ID`): the load of other
/// processes on a shared machine does not inflate it (wall-clock time would).
fn cpu_now() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid, writable timespec; the clock id is a constant the kernel knows.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    assert_eq!(rc, 0, "clock_gettime(CLOCK_THREAD_CPUTIME_ID)");
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}

fn median(v: &mut [f64]) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

fn summary(name: &str, v: &[f64]) {
    let mut s = v.to_vec();
    let mean = s.iter().sum::<f64>() / s.len().max(1) as f64;
    let med = median(&mut s);
    eprintln!(
        "  {name:6} n = {:5}  median {med:10.1} us  mean {mean:10.1} us",
        v.len()
    );
}

struct Instance {
    id: i64,
    problem: Problem,
    floats: ([f64; 3], [f64; 3], [f64; 3]),
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let usage = "usage: peer_timing FILE --out RECORDS.jsonl [--path default] [--count-budget-s S] [--full-budget-s S] [--f64]";
    let file = args.get(1).ok_or(usage)?;
    let mut out_path = None;
    let (mut count_budget, mut full_budget) = (f64::INFINITY, f64::INFINITY);
    let mut with_f64 = false;
    let mut path = "default".to_string();
    let mut i = 2;
    while i < args.len() {
        let val = || args.get(i + 1).cloned().ok_or(usage);
        match args[i].as_str() {
            "--out" => out_path = Some(val()?),
            "--path" => {
                path = val()?;
                if !["default", "filter", "exact"].contains(&path.as_str()) {
                    return Err(format!("--path {path}: one of default, filter, exact").into());
                }
            }
            "--count-budget-s" => count_budget = val()?.parse()?,
            "--full-budget-s" => full_budget = val()?.parse()?,
            "--f64" => {
                with_f64 = true;
                i += 1;
                continue;
            }
            other => return Err(format!("unknown argument {other}; {usage}").into()),
        }
        i += 2;
    }
    let out_path = out_path.ok_or(usage)?;
    let mut instances = Vec::new();
    for (n, line) in std::io::BufReader::new(std::fs::File::open(file)?)
        .lines()
        .enumerate()
    {
        let line = line?;
        if line.trim().is_empty() {
            continue;
        }
        let at = |e: String| format!("{file}:{}: {e}", n + 1);
        let (j, a, b) = (
            array_of(&line, "J").map_err(at)?,
            array_of(&line, "a").map_err(at)?,
            array_of(&line, "b").map_err(at)?,
        );
        let floats = (
            [0, 1, 2].map(|k| to_f64(&j[k])),
            [0, 1, 2].map(|k| to_f64(&a[k])),
            [0, 1, 2].map(|k| to_f64(&b[k])),
        );
        let problem = Problem::from_numbers(j, a, b, InputOptions::default())
            .map_err(|e| at(e.to_string()))?;
        instances.push(Instance {
            id: id_of(&line).map_err(at)?,
            problem,
            floats,
        });
    }
    if with_f64 {
        // sanity check: the f64 closed form against the exact R (both made monic)
        for inst in instances.iter().take(3) {
            let (j, a, b) = inst.floats;
            let (r, _, _) = f64_resultant(j, a, b);
            let exact: Vec<f64> = inst
                .problem
                .resultant()
                .coeffs()
                .iter()
                .map(resultant_toolkit::exact::rational_to_f64_nearest)
                .collect();
            let (le, lr) = (exact[exact.len() - 1], r[r.len() - 1]);
            let dev = exact
                .iter()
                .zip(&r)
                .map(|(e, f)| ((e / le - f / lr) / (e / le).abs().max(1e-300)).abs())
                .fold(0.0f64, f64::max);
            eprintln!(
                "  f64 closed-form R vs exact R, instance {}: degree {} vs {}, max relative coefficient deviation {dev:.1e}",
                inst.id,
                r.len() - 1,
                exact.len() - 1
            );
        }
    }
    // warm-up
    for inst in instances.iter().take(3) {
        std::hint::black_box(inst.problem.counts());
    }
    let opts = SolveOptions::for_digits(16);
    let mut out = std::io::BufWriter::new(std::fs::File::create(&out_path)?);
    let (mut tc, mut tf, mut t64) = (Vec::new(), Vec::new(), Vec::new());
    let (mut spent_c, mut spent_f) = (0.0f64, 0.0f64);
    let mut f64_disagree = 0usize;
    for inst in &instances {
        let mut rec = serde_json::Map::new();
        rec.insert("id".into(), inst.id.into());
        let mut certified = None;
        if spent_c < count_budget {
            let (w0, t0) = (Instant::now(), cpu_now());
            let c = std::hint::black_box(if path == "exact" {
                inst.problem.counts_exact()
            } else {
                inst.problem.counts()
            });
            let dt = cpu_now() - t0;
            spent_c += w0.elapsed().as_secs_f64();
            tc.push(dt * 1e6);
            rec.insert("count_us".into(), (dt * 1e6).into());
            rec.insert("real_roots".into(), c.real_roots.into());
            rec.insert("nb".into(), c.orientations_b.into());
            rec.insert("nm".into(), c.orientations_mirror.into());
            rec.insert("continuum".into(), c.continuum.into());
            certified = Some((c.real_roots, c.orientations_b, c.orientations_mirror));
        }
        if spent_f < full_budget {
            let (w0, t0) = (Instant::now(), cpu_now());
            let fast = if path == "exact" {
                None
            } else {
                filtered_orientations(&inst.problem, &opts.k_beta).ok()
            };
            let realised: Vec<Realises> = std::hint::black_box(match fast {
                Some(list) => list.iter().map(|o| o.realises).collect(),
                None => inst
                    .problem
                    .orientations(&opts)
                    .0
                    .iter()
                    .map(|o| o.realises)
                    .collect(),
            });
            let dt = cpu_now() - t0;
            spent_f += w0.elapsed().as_secs_f64();
            tf.push(dt * 1e6);
            let nb = realised.iter().filter(|r| **r != Realises::Mirror).count();
            let nm = realised.iter().filter(|r| **r != Realises::B).count();
            rec.insert("full_us".into(), (dt * 1e6).into());
            rec.insert("full_nb".into(), nb.into());
            rec.insert("full_nm".into(), nm.into());
        }
        if with_f64 {
            let (j, a, b) = inst.floats;
            let reps = 20;
            let t0 = cpu_now();
            let mut res = (0, 0, 0);
            for _ in 0..reps {
                res = std::hint::black_box(f64_pipeline(
                    std::hint::black_box(j),
                    std::hint::black_box(a),
                    std::hint::black_box(b),
                ));
            }
            let dt = (cpu_now() - t0) / reps as f64;
            t64.push(dt * 1e6);
            rec.insert("f64_us".into(), (dt * 1e6).into());
            rec.insert("f64_real_roots".into(), res.0.into());
            rec.insert("f64_nb".into(), res.1.into());
            rec.insert("f64_nm".into(), res.2.into());
            if let Some((Some(r), nb, nm)) = certified {
                if (r, nb, nm) != res {
                    f64_disagree += 1;
                }
            }
        }
        writeln!(out, "{}", serde_json::Value::Object(rec))?;
    }
    out.flush()?;
    eprintln!("{file}: {} instances", instances.len());
    summary("count", &tc);
    summary("full", &tf);
    if with_f64 {
        summary("f64", &t64);
        eprintln!(
            "  f64 baseline disagrees with the certified counts on {f64_disagree} of {} instances",
            tc.len()
        );
    }
    Ok(())
}
