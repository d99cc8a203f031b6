//! Figures of paper 002 (the averaged rotation with drag, [`crate::rotation`]): `G`, `T` and
//! `k^2` against the slow time, and the hodograph of the angular momentum. Curves are float
//! renderings of the integrator's samples (no enclosure is claimed).

use super::{
    Figure, LegendPosition, LineChart, LineChart3d, Panel, PlotError, RGBColor, Series, Series3,
};
use crate::rotation::{NuMode, Sample};
use std::path::{Path, PathBuf};

/// The colour of the output-time markers and of the hodograph's start point.
const MARK_COLOR: RGBColor = RGBColor(213, 94, 0);

/// Writes two figures into `dir` (which must exist), each as PNG and SVG, and returns their
/// stems:
/// - `rotation_evolution`: `G`, `T` and `k^2` against `tau`, `curve` drawn as lines and
///   `marks` (the requested output times) as points; the first title names `chi` (if defined)
///   and the treatment of the true anomaly;
/// - `rotation_hodograph`: the angular-momentum vector `G` of `curve` projected on the three
///   coordinate planes (equal axes, the start marked) and as a 3-D curve.
///
/// # Errors
///
/// [`PlotError::NoData`] when `curve` is empty (or holds no finite value), and the drawing
/// backend's errors ([`PlotError::Backend`]).
pub fn plot_rotation(
    dir: &Path,
    curve: &[Sample],
    marks: &[Sample],
    chi: Option<f64>,
    nu_mode: &NuMode,
) -> Result<(PathBuf, PathBuf), PlotError> {
    if curve.is_empty() {
        return Err(PlotError::NoData {
            chart: "rotation".into(),
        });
    }
    let s = curve;
    let chi_txt = match chi {
        Some(c) => format!("chi = {c:.4}"),
        None => "chi undefined".into(),
    };
    let mode_txt = match *nu_mode {
        NuMode::Averaged => "nu averaged".to_string(),
        NuMode::Fast { eps, .. } => format!("nu = nu0 + tau/eps, eps = {eps}"),
        NuMode::Frozen { nu0 } => format!("nu frozen at {nu0}"),
    };
    let col =
        |f: fn(&Sample) -> f64| -> Vec<(f64, f64)> { s.iter().map(|x| (x.tau, f(x))).collect() };
    let mark_pts = |f: fn(&Sample) -> f64| -> Vec<(f64, f64)> {
        marks.iter().map(|x| (x.tau, f(x))).collect()
    };
    let panel = |title: &str, y: &str, f: fn(&Sample) -> f64, name: &str| {
        Panel::Line(
            LineChart::new(title)
                .x_label("slow time tau")
                .y_label(y)
                .series(Series::new(name, col(f)))
                .series(Series::points("output times", mark_pts(f)).color(MARK_COLOR))
                .legend(LegendPosition::UpperRight),
        )
    };
    let fig = Figure::grid(
        vec![
            panel(
                &format!("Angular momentum G ({chi_txt}, {mode_txt})"),
                "G",
                |x| x.g,
                "G(tau)",
            ),
            panel("Kinetic energy T", "T", |x| x.t, "T(tau)"),
            panel("Squared modulus k^2", "k^2", |x| x.k2, "k^2(tau)"),
        ],
        1,
        (1000, 1400),
    );
    let evolution = dir.join("rotation_evolution");
    fig.write_both(&evolution)?;

    let h: Vec<[f64; 3]> = s.iter().map(|x| x.momentum()).collect();
    let r = h
        .iter()
        .flat_map(|v| v.iter())
        .fold(0.0f64, |m, v| m.max(v.abs()))
        * 1.05;
    let proj = |title: &str, xl: &str, yl: &str, i: usize, j: usize| {
        Panel::Line(
            LineChart::new(title)
                .x_label(xl)
                .y_label(yl)
                .series(Series::new(
                    "G hodograph",
                    h.iter().map(|v| (v[i], v[j])).collect(),
                ))
                .series(Series::points("start", vec![(h[0][i], h[0][j])]).color(MARK_COLOR))
                .x_range(-r, r)
                .y_range(-r, r)
                .equal_aspect()
                .legend(LegendPosition::LowerRight),
        )
    };
    let three = Panel::Line3d(
        LineChart3d::new(format!("Hodograph of G in 3D ({mode_txt})"))
            .axis_labels("x1", "x2", "x3")
            .series(Series3::new(
                "G(tau)",
                h.iter().map(|v| (v[0], v[1], v[2])).collect(),
            ))
            .cube(r),
    );
    let fig = Figure::grid(
        vec![
            proj(
                "Projection on the orbit plane x1-x2",
                "G1 (x1)",
                "G2 (x2)",
                0,
                1,
            ),
            proj(
                "Projection on x1-x3",
                "G1 (x1)",
                "G3 (x3, orbit normal)",
                0,
                2,
            ),
            proj(
                "Projection on x2-x3",
                "G2 (x2)",
                "G3 (x3, orbit normal)",
                1,
                2,
            ),
            three,
        ],
        2,
        (1400, 1400),
    );
    let hodograph = dir.join("rotation_hodograph");
    fig.write_both(&hodograph)?;
    Ok((evolution, hodograph))
}
