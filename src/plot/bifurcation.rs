//! The bifurcation diagram of the direct problem along a ray `k = kappa u`: the number of
//! equilibria and of Lyapunov-stable ones against `kappa`, as step functions, with the
//! bifurcation values marked.

use super::{LegendPosition, LineChart, PlotError, RGBColor, Series};
use std::path::Path;

/// One interval of constant counts: `(kappa_lo, kappa_hi, equilibria, lyapunov)`.
pub type Step = (f64, f64, usize, Option<usize>);

/// Draws the counts against `kappa` to `path` (`.png` or `.svg`, by the extension).
///
/// Errors: an extension other than png/svg, or a drawing failure.
pub fn draw_bifurcation(
    title: &str,
    steps: &[Step],
    bifurcations: &[f64],
    path: &Path,
) -> Result<(), PlotError> {
    let mut count = Vec::new();
    let mut stable = Vec::new();
    for &(lo, hi, n, l) in steps {
        count.push((lo, n as f64));
        count.push((hi, n as f64));
        if let Some(l) = l {
            stable.push((lo, l as f64));
            stable.push((hi, l as f64));
        }
    }
    let top = steps.iter().map(|s| s.2).max().unwrap_or(24).max(4) as f64 + 2.0;
    let kmax = steps.last().map(|s| s.1).unwrap_or(1.0);
    let mut chart = LineChart::new(title)
        .x_label("kappa (k = kappa u)")
        .y_label("number of equilibria")
        .x_range(0.0, kmax)
        .y_range(0.0, top)
        .legend(LegendPosition::UpperRight)
        .series(Series::new("equilibria", count).color(RGBColor(31, 119, 180)))
        .series(Series::new("Lyapunov-stable", stable).color(RGBColor(214, 39, 40)));
    for (i, &b) in bifurcations.iter().enumerate() {
        let name = if i == 0 { "bifurcation" } else { "" };
        chart = chart
            .series(Series::new(name, vec![(b, 0.0), (b, top)]).color(RGBColor(150, 150, 150)));
    }
    match path.extension().and_then(|e| e.to_str()) {
        Some("png") => chart.write_png(path),
        Some("svg") => chart.write_svg(path),
        _ => chart.write_png(path),
    }
}
