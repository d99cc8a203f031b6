//! The k.beta axis of each orientation coloured by stability verdict (`plot stability`).
//!
//! One horizontal strip per orientation; each open range of k.beta is a coloured bar
//! (Lyapunov green, gyroscopic blue, unstable vermilion, undecided grey), range ends are thin
//! black ticks, and an optional vertical line marks the k.beta the user gave. Unbounded ranges
//! are clipped to the drawn window, which spans every finite end with a margin.

use super::{ensure_font, PlotError, FONT_FAMILY};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// One open range of k.beta with its verdict.
#[derive(Debug, Clone, PartialEq)]
pub struct StabilityPiece {
    /// Lower end (`None`: `-inf`).
    pub lo: Option<f64>,
    /// Upper end (`None`: `+inf`).
    pub hi: Option<f64>,
    /// `"lyapunov"`, `"gyroscopic"`, `"unstable"` or `"undecided"`.
    pub verdict: &'static str,
}

/// One orientation: its label and its ranges (sorted, covering the line).
#[derive(Debug, Clone, PartialEq)]
pub struct StabilityRow {
    /// Axis label of the strip.
    pub label: String,
    /// The ranges.
    pub pieces: Vec<StabilityPiece>,
}

/// The figure.
#[derive(Debug, Clone, PartialEq)]
pub struct StabilityStrips {
    /// Title.
    pub title: String,
    /// One row per orientation, drawn top to bottom.
    pub rows: Vec<StabilityRow>,
    /// A k.beta to mark with a vertical line.
    pub marker: Option<f64>,
    /// Image size in pixels.
    pub size: (u32, u32),
}

/// The colour of a verdict.
pub fn verdict_color(verdict: &str) -> RGBColor {
    match verdict {
        "lyapunov" => RGBColor(0, 158, 115),
        "gyroscopic" => RGBColor(0, 114, 178),
        "unstable" => RGBColor(213, 94, 0),
        _ => RGBColor(170, 170, 170),
    }
}

impl StabilityStrips {
    /// The drawn k.beta window: every finite end and the marker, with a 15 % margin
    /// (`[-10, 10]` around the marker when there is no finite end).
    pub fn window(&self) -> (f64, f64) {
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        for r in &self.rows {
            for p in &r.pieces {
                for x in [p.lo, p.hi].into_iter().flatten() {
                    if x.is_finite() {
                        lo = lo.min(x);
                        hi = hi.max(x);
                    }
                }
            }
        }
        if let Some(m) = self.marker.filter(|m| m.is_finite()) {
            lo = lo.min(m);
            hi = hi.max(m);
        }
        if !lo.is_finite() {
            return (-10.0, 10.0);
        }
        let w = (hi - lo).max(1.0);
        (lo - 0.15 * w, hi + 0.15 * w)
    }

    /// Writes PNG or SVG by the extension of `path`.
    pub fn write(&self, path: impl AsRef<Path>) -> Result<(), PlotError> {
        let path = path.as_ref();
        ensure_font();
        if self.rows.is_empty() {
            return Err(PlotError::NoData {
                chart: self.title.clone(),
            });
        }
        let backend_err = |reason: String| PlotError::Backend {
            path: path.to_path_buf(),
            reason,
        };
        match path.extension().and_then(|e| e.to_str()) {
            Some("png") => {
                let root = BitMapBackend::new(path, self.size).into_drawing_area();
                self.draw(root).map_err(backend_err)
            }
            Some("svg") => {
                let root = SVGBackend::new(path, self.size).into_drawing_area();
                self.draw(root).map_err(backend_err)
            }
            _ => Err(PlotError::Format {
                path: path.to_path_buf(),
            }),
        }
    }

    fn draw<DB: DrawingBackend>(&self, root: DrawingArea<DB, Shift>) -> Result<(), String> {
        let e = |x: DrawingAreaErrorKind<DB::ErrorType>| x.to_string();
        root.fill(&WHITE).map_err(e)?;
        let (w, _) = root.dim_in_pixel();
        let legend_w = (w / 6).clamp(150, 220);
        let (area, legend) = root.split_horizontally(w - legend_w);
        let (xlo, xhi) = self.window();
        let n = self.rows.len();
        let mut chart = ChartBuilder::on(&area)
            .caption(&self.title, (FONT_FAMILY, 20).into_font())
            .margin(14)
            .x_label_area_size(50)
            .y_label_area_size(130)
            .build_cartesian_2d(xlo..xhi, 0f64..n as f64)
            .map_err(e)?;
        let labels: Vec<String> = self.rows.iter().map(|r| r.label.clone()).collect();
        chart
            .configure_mesh()
            .disable_y_mesh()
            .x_desc("k.beta (gyrostatic moment along the orbit normal, units of J omega)")
            .y_desc("orientation")
            .y_labels(n * 2 + 1)
            .y_label_formatter(&|y: &f64| {
                let k = (*y - 0.5).round();
                if (y - 0.5 - k).abs() < 1e-6 && k >= 0.0 && (k as usize) < labels.len() {
                    labels[labels.len() - 1 - k as usize].clone()
                } else {
                    String::new()
                }
            })
            .label_style((FONT_FAMILY, 14))
            .axis_desc_style((FONT_FAMILY, 15))
            .draw()
            .map_err(e)?;
        for (i, row) in self.rows.iter().enumerate() {
            let y0 = (n - 1 - i) as f64 + 0.2;
            let y1 = y0 + 0.6;
            for p in &row.pieces {
                let a = p.lo.unwrap_or(f64::NEG_INFINITY).max(xlo);
                let b = p.hi.unwrap_or(f64::INFINITY).min(xhi);
                if a >= b {
                    continue;
                }
                chart
                    .draw_series(std::iter::once(Rectangle::new(
                        [(a, y0), (b, y1)],
                        verdict_color(p.verdict).filled(),
                    )))
                    .map_err(e)?;
                if let Some(x) = p.hi {
                    if x > xlo && x < xhi {
                        chart
                            .draw_series(std::iter::once(PathElement::new(
                                vec![(x, y0 - 0.05), (x, y1 + 0.05)],
                                BLACK.stroke_width(1),
                            )))
                            .map_err(e)?;
                    }
                }
            }
        }
        if let Some(m) = self.marker.filter(|m| *m > xlo && *m < xhi) {
            chart
                .draw_series(std::iter::once(PathElement::new(
                    vec![(m, 0.0), (m, n as f64)],
                    BLACK.stroke_width(2),
                )))
                .map_err(e)?;
        }
        // legend
        let entries = [
            ("lyapunov", "Lyapunov stable"),
            ("gyroscopic", "gyroscopic (linear)"),
            ("unstable", "unstable"),
            ("undecided", "undecided"),
        ];
        legend
            .draw(&Text::new(
                "verdict",
                (10, 40),
                (FONT_FAMILY, 16).into_font(),
            ))
            .map_err(e)?;
        for (k, (v, label)) in entries.iter().enumerate() {
            let y = 70 + 28 * k as i32;
            legend
                .draw(&Rectangle::new(
                    [(10, y), (34, y + 16)],
                    verdict_color(v).filled(),
                ))
                .map_err(e)?;
            legend
                .draw(&Text::new(*label, (42, y), (FONT_FAMILY, 14).into_font()))
                .map_err(e)?;
        }
        if self.marker.is_some() {
            let y = 70 + 28 * entries.len() as i32;
            legend
                .draw(&PathElement::new(
                    vec![(22, y), (22, y + 16)],
                    BLACK.stroke_width(2),
                ))
                .map_err(e)?;
            legend
                .draw(&Text::new("given k.beta", (42, y), (FONT_FAMILY, 14).into_font()))
                .map_err(e)?;
        }
        root.present().map_err(e)?;
        Ok(())
    }
}
