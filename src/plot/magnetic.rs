//! Figures of paper 001 (the magnetic model, [`crate::magnetic`]) in the plot layer: `delta1(I)`,
//! `delta4(I)` (figs. 3-8), `beta(I)` (fig. 9) and the certified stability intervals next to
//! the paper's printed ones. Curves are float renderings of certified enclosures (midpoints);
//! they are split where no regime exists or the value leaves the drawn range.

use super::{LegendPosition, LineChart, PlotError, Series, PALETTE};
use crate::magnetic::{
    beta, regime, stability_intervals, stability_intervals_leading, IntervalOptions, SignAC,
    StabilityInterval, System, PAPER_INTERVALS,
};
use std::path::{Path, PathBuf};

/// Splits a sampled curve into segments at missing values and values beyond `|y| > clip`.
fn segments(name: &str, pts: &[(f64, Option<f64>)], clip: f64, color: usize) -> Vec<Series> {
    let mut out = Vec::new();
    let mut cur: Vec<(f64, f64)> = Vec::new();
    let col = PALETTE[color % PALETTE.len()];
    let flush = |cur: &mut Vec<(f64, f64)>, out: &mut Vec<Series>| {
        if cur.len() > 1 {
            let nm = if out.is_empty() { name } else { "" };
            out.push(Series::new(nm, std::mem::take(cur)).color(col));
        } else {
            cur.clear();
        }
    };
    for &(x, y) in pts {
        match y {
            Some(v) if v.is_finite() && v.abs() <= clip => cur.push((x, v)),
            _ => flush(&mut cur, &mut out),
        }
    }
    flush(&mut cur, &mut out);
    out
}

/// Samples `delta1`, `delta4`, `beta` of `system` on `I = 0.25 .. 89.75` degrees.
fn sample(system: System, p: f64, eps: f64) -> Vec<(f64, Option<[f64; 3]>)> {
    (1..360)
        .map(|k| {
            let i = 0.25 * k as f64;
            let v = regime(system, i, p, eps)
                .ok()
                .map(|r| [r.delta1().mid(), r.delta4().mid(), beta(&r).mid()]);
            (i, v)
        })
        .collect()
}

/// Draws `delta1(I)`, `delta4(I)` and `beta(I)` of `system` for each `p` into `dir` as
/// `magnetic_<system>_delta1.{png,svg}`, `..._delta4`, `..._beta`. Returns the written stems.
pub fn plot_regimes(
    dir: &Path,
    system: System,
    ps: &[f64],
    eps: f64,
) -> Result<Vec<PathBuf>, PlotError> {
    std::fs::create_dir_all(dir).map_err(|e| PlotError::Backend {
        path: dir.to_path_buf(),
        reason: e.to_string(),
    })?;
    let data: Vec<_> = ps.iter().map(|&p| sample(system, p, eps)).collect();
    let pname = if system.phi_n_pi() {
        "delta3 cos phi0"
    } else {
        "delta2 sin phi0"
    };
    let order = if eps == 0.0 {
        "leading order".to_string()
    } else {
        format!("eps = (A-C)/A = {eps}")
    };
    let what = [
        ("delta1", 0usize, 20.0),
        ("delta4", 1, 60.0),
        ("beta", 2, 150.0),
    ];
    let mut stems = Vec::new();
    for (label, k, clip) in what {
        let mut chart = LineChart::new(format!(
            "system ({}): {label}(I), type {}, {order}",
            system.name(),
            system.regime_type()
        ))
        .x_label("inclination I, degrees")
        .y_label(label)
        .x_range(0.0, 90.0)
        .y_range(-clip, clip)
        .legend(LegendPosition::UpperLeft);
        for (c, (p, d)) in ps.iter().zip(&data).enumerate() {
            let pts: Vec<(f64, Option<f64>)> =
                d.iter().map(|(i, v)| (*i, v.map(|a| a[k]))).collect();
            for s in segments(&format!("{pname} = {p}"), &pts, clip, c) {
                chart = chart.series(s);
            }
        }
        let stem = dir.join(format!(
            "magnetic_{}_{label}",
            system.name().replace('.', "_")
        ));
        chart.write_both(&stem)?;
        stems.push(stem);
    }
    Ok(stems)
}

/// The dots of a printed interval `[a, b]` (degrees) at height `p`: both ends and at most 1.5
/// degrees apart.
pub fn paper_dots(a: f64, b: f64, p: f64) -> Vec<(f64, f64)> {
    let n = (((b - a) / 1.5).ceil() as usize).max(1);
    (0..=n)
        .map(|k| (a + (b - a) * k as f64 / n as f64, p))
        .collect()
}

/// Draws the certified stability intervals of `system` (one solid horizontal bar per `p`, at
/// height `p`) with the paper's printed intervals as dotted bars at the same height, into
/// `magnetic_<system>_stability_<sign>`.
pub fn plot_stability(
    dir: &Path,
    system: System,
    ps: &[f64],
    eps: f64,
    opt: &IntervalOptions,
) -> Result<PathBuf, PlotError> {
    let sign = if eps > 0.0 {
        SignAC::Plus
    } else {
        SignAC::Minus
    };
    let intervals = |p: f64| Ok(stability_intervals(system, p, eps, opt));
    draw_stability(
        dir,
        system,
        ps,
        sign,
        &format!("|eps| = {}", eps.abs()),
        "",
        &intervals,
    )
}

/// [`plot_stability`] at leading order (the limit `eps -> 0` with the sign of `A - C`,
/// [`stability_intervals_leading`]), into
/// `magnetic_<system>_stability_<sign>_leading`.
pub fn plot_stability_leading(
    dir: &Path,
    system: System,
    ps: &[f64],
    sign: SignAC,
    opt: &IntervalOptions,
) -> Result<PathBuf, PlotError> {
    let intervals = |p: f64| {
        stability_intervals_leading(system, p, sign, opt).map_err(|e| PlotError::Backend {
            path: dir.to_path_buf(),
            reason: e.to_string(),
        })
    };
    draw_stability(
        dir,
        system,
        ps,
        sign,
        "leading order (eps -> 0)",
        "_leading",
        &intervals,
    )
}

type IntervalsOf<'a> = dyn Fn(f64) -> Result<Vec<StabilityInterval>, PlotError> + 'a;

fn draw_stability(
    dir: &Path,
    system: System,
    ps: &[f64],
    sign: SignAC,
    order_txt: &str,
    stem_suffix: &str,
    intervals: &IntervalsOf,
) -> Result<PathBuf, PlotError> {
    std::fs::create_dir_all(dir).map_err(|e| PlotError::Backend {
        path: dir.to_path_buf(),
        reason: e.to_string(),
    })?;
    let plus = sign == SignAC::Plus;
    let sign_txt = if plus { "A > C" } else { "A < C" };
    let mut chart = LineChart::new(format!(
        "system ({}): stability intervals, {sign_txt}, {order_txt}",
        system.name(),
    ))
    .x_label("inclination I, degrees")
    .y_label("family parameter p")
    .x_range(0.0, 90.0)
    .legend(LegendPosition::LowerRight);
    // room below the lowest bar for the legend (lower right), so that it hides no bar
    let lo = ps.iter().cloned().fold(f64::INFINITY, f64::min) - 5.0;
    let hi = ps.iter().cloned().fold(f64::NEG_INFINITY, f64::max) + 2.0;
    chart = chart.y_range(lo, hi);
    let (ours, theirs) = (PALETTE[0], PALETTE[1]);
    let mut first_ours = true;
    let mut first_paper = true;
    for &p in ps {
        for iv in intervals(p)? {
            let name = if first_ours {
                "certified (this toolkit)"
            } else {
                ""
            };
            first_ours = false;
            chart = chart.series(
                Series::new(name, vec![(iv.from.value(), p), (iv.to.value(), p)]).color(ours),
            );
        }
        if let Some(e) = PAPER_INTERVALS
            .iter()
            .find(|e| e.system == system.name() && e.p == p && e.sign == sign)
        {
            for &(a, b) in e.intervals {
                let name = if first_paper {
                    "printed in the paper (dots)"
                } else {
                    ""
                };
                first_paper = false;
                // at the same p as the certified bar (a dotted bar over the solid one), so the
                // p axis reads right for both
                chart = chart.series(Series::points(name, paper_dots(a, b, p)).color(theirs));
            }
        }
    }
    let tag = if plus { "plus" } else { "minus" };
    let stem = dir.join(format!(
        "magnetic_{}_stability_{tag}{stem_suffix}",
        system.name().replace('.', "_")
    ));
    chart.write_both(&stem)?;
    Ok(stem)
}
