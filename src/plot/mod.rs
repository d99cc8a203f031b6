//! Small, general figure layer on top of `plotters` (PNG and SVG, no system fonts needed).
//!
//! * [`LineChart`]: a 2-D chart with title, axis labels, any number of named [`Series`] (lines,
//!   optionally with markers) and a legend.
//! * [`LineChart3d`]: a 3-D curve chart (projected), with axis names drawn at the axis ends.
//! * [`Figure`]: several panels of either kind laid out on a grid in one image.
//!
//! Every chart is written with `write_png(path)` / `write_svg(path)` (or `write_both(stem)`,
//! which writes `stem.png` and `stem.svg`). Text uses the DejaVu Sans font committed under
//! `assets/` (Bitstream Vera licence, redistributable), embedded in the binary and registered
//! with plotters on first use, so no fontconfig or system font is needed at run time.
//!
//! ```no_run
//! use resultant_toolkit::plot::{LineChart, Series};
//! let xs: Vec<(f64, f64)> = (0..100).map(|i| { let x = i as f64 / 10.0; (x, x.sin()) }).collect();
//! LineChart::new("sine")
//!     .x_label("x")
//!     .y_label("sin x")
//!     .series(Series::new("sin", xs))
//!     .write_both("/tmp/sine")
//!     .unwrap();
//! ```

pub mod atlas;
pub mod bifurcation;
pub mod magnetic;
pub mod rotation;
pub mod stability;

use plotters::coord::Shift;
use plotters::prelude::*;
pub use plotters::style::RGBColor;
use std::path::{Path, PathBuf};
use std::sync::Once;
use thiserror::Error;

/// The embedded font (DejaVu Sans, see `assets/DejaVuSans-LICENSE.txt`).
static FONT_BYTES: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");
/// Family name under which the font is registered.
pub const FONT_FAMILY: &str = "sans-serif";
static REGISTER: Once = Once::new();

fn ensure_font() {
    REGISTER.call_once(|| {
        // The committed font is a valid TrueType file; a failure here would be a packaging bug
        // and leaves plotters without a font (text then fails with a PlotError).
        let _ = plotters::style::register_font(FONT_FAMILY, FontStyle::Normal, FONT_BYTES);
    });
}

/// Why a figure could not be written.
#[derive(Debug, Error)]
pub enum PlotError {
    /// A series contains no finite point, so no axis range can be formed.
    #[error("chart \"{chart}\": no finite data to plot")]
    NoData {
        /// The chart title.
        chart: String,
    },
    /// The drawing backend failed (file not writable, bad font, ...).
    #[error("drawing {path}: {reason}")]
    Backend {
        /// The output file.
        path: PathBuf,
        /// The backend's message.
        reason: String,
    },
    /// The file extension is neither `png` nor `svg`.
    #[error("unsupported output file {path}: use .png or .svg")]
    Format {
        /// The output file.
        path: PathBuf,
    },
}

/// A colour-blind friendly palette (Okabe-Ito, then a few extra), cycled for series without
/// an explicit colour.
pub const PALETTE: [RGBColor; 8] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(0, 0, 0),
    RGBColor(240, 228, 66),
];

/// One named curve of a 2-D chart.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend entry.
    pub name: String,
    /// Points `(x, y)`, drawn in order; non-finite points are skipped.
    pub points: Vec<(f64, f64)>,
    /// Colour; `None` takes the next palette colour.
    pub color: Option<RGBColor>,
    /// Draw a small circle at every point.
    pub markers: bool,
    /// Join the points by a line (off for a scatter of markers).
    pub line: bool,
}

impl Series {
    /// A line series with automatic colour and no markers.
    pub fn new(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series {
            name: name.into(),
            points,
            color: None,
            markers: false,
            line: true,
        }
    }
    /// A marker-only series (no connecting line), e.g. to highlight sample points.
    pub fn points(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series {
            name: name.into(),
            points,
            color: None,
            markers: true,
            line: false,
        }
    }
    /// Sets the colour.
    pub fn color(mut self, c: RGBColor) -> Self {
        self.color = Some(c);
        self
    }
    /// Turns markers on.
    pub fn with_markers(mut self) -> Self {
        self.markers = true;
        self
    }
}

/// Where the legend goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LegendPosition {
    /// Upper right corner of the plotting area.
    UpperRight,
    /// Upper left corner.
    UpperLeft,
    /// Lower right corner.
    LowerRight,
    /// Lower left corner.
    LowerLeft,
    /// No legend.
    None,
}

/// A 2-D line chart.
#[derive(Debug, Clone, PartialEq)]
pub struct LineChart {
    /// Title above the chart.
    pub title: String,
    /// Label of the horizontal axis.
    pub x_label: String,
    /// Label of the vertical axis.
    pub y_label: String,
    /// The curves.
    pub series: Vec<Series>,
    /// Fixed axis ranges; `None` fits the data (with a 5 % margin).
    pub x_range: Option<(f64, f64)>,
    /// Fixed vertical range.
    pub y_range: Option<(f64, f64)>,
    /// Make one unit equally long on both axes (for hodographs and other geometry).
    pub equal_aspect: bool,
    /// Legend placement.
    pub legend: LegendPosition,
    /// Image size in pixels when written alone.
    pub size: (u32, u32),
}

impl LineChart {
    /// An empty chart with the given title, size 900 x 600.
    pub fn new(title: impl Into<String>) -> Self {
        LineChart {
            title: title.into(),
            x_label: String::new(),
            y_label: String::new(),
            series: Vec::new(),
            x_range: None,
            y_range: None,
            equal_aspect: false,
            legend: LegendPosition::UpperRight,
            size: (900, 600),
        }
    }
    /// Sets the horizontal axis label.
    pub fn x_label(mut self, s: impl Into<String>) -> Self {
        self.x_label = s.into();
        self
    }
    /// Sets the vertical axis label.
    pub fn y_label(mut self, s: impl Into<String>) -> Self {
        self.y_label = s.into();
        self
    }
    /// Adds a series.
    pub fn series(mut self, s: Series) -> Self {
        self.series.push(s);
        self
    }
    /// Fixes the horizontal range.
    pub fn x_range(mut self, lo: f64, hi: f64) -> Self {
        self.x_range = Some((lo, hi));
        self
    }
    /// Fixes the vertical range.
    pub fn y_range(mut self, lo: f64, hi: f64) -> Self {
        self.y_range = Some((lo, hi));
        self
    }
    /// Requests equal scales on both axes.
    pub fn equal_aspect(mut self) -> Self {
        self.equal_aspect = true;
        self
    }
    /// Sets the legend position.
    pub fn legend(mut self, p: LegendPosition) -> Self {
        self.legend = p;
        self
    }
    /// Sets the image size.
    pub fn size(mut self, w: u32, h: u32) -> Self {
        self.size = (w, h);
        self
    }

    /// Writes the chart as PNG.
    pub fn write_png(&self, path: impl AsRef<Path>) -> Result<(), PlotError> {
        Figure::single(Panel::Line(self.clone()), self.size).write_png(path)
    }
    /// Writes the chart as SVG.
    pub fn write_svg(&self, path: impl AsRef<Path>) -> Result<(), PlotError> {
        Figure::single(Panel::Line(self.clone()), self.size).write_svg(path)
    }
    /// Writes `stem.png` and `stem.svg`.
    pub fn write_both(&self, stem: impl AsRef<Path>) -> Result<(), PlotError> {
        Figure::single(Panel::Line(self.clone()), self.size).write_both(stem)
    }

    fn ranges(&self) -> Result<(Span, Span), PlotError> {
        let pts = self
            .series
            .iter()
            .flat_map(|s| s.points.iter())
            .filter(|(x, y)| x.is_finite() && y.is_finite());
        let (mut x0, mut x1, mut y0, mut y1) = (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        );
        for &(x, y) in pts {
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
        if !(x0.is_finite() && y0.is_finite()) && (self.x_range.is_none() || self.y_range.is_none())
        {
            return Err(PlotError::NoData {
                chart: self.title.clone(),
            });
        }
        let xr = self.x_range.unwrap_or_else(|| pad(x0, x1));
        let yr = self.y_range.unwrap_or_else(|| pad(y0, y1));
        Ok((xr, yr))
    }

    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let ((mut x0, mut x1), (mut y0, mut y1)) = self.ranges().map_err(|e| e.to_string())?;
        let (w, h) = area.dim_in_pixel();
        let margin = 12u32;
        let x_area = 60u32;
        let y_area = 80u32;
        if self.equal_aspect {
            // plotting area in pixels (approximately: minus label areas and title)
            let pw = w.saturating_sub(y_area + 2 * margin).max(1) as f64;
            let ph = h.saturating_sub(x_area + 2 * margin + 40).max(1) as f64;
            let (dx, dy) = (x1 - x0, y1 - y0);
            let scale = (dx / pw).max(dy / ph);
            let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
            x0 = cx - 0.5 * scale * pw;
            x1 = cx + 0.5 * scale * pw;
            y0 = cy - 0.5 * scale * ph;
            y1 = cy + 0.5 * scale * ph;
        }
        let title_size = (h as f64 / 22.0).clamp(16.0, 30.0);
        let label_size = (h as f64 / 32.0).clamp(13.0, 22.0);
        let mut chart = ChartBuilder::on(area)
            .caption(&self.title, (FONT_FAMILY, title_size).into_font())
            .margin(margin)
            .x_label_area_size(x_area)
            .y_label_area_size(y_area)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(|e| e.to_string())?;
        let fx = tick_formatter(x1 - x0);
        let fy = tick_formatter(y1 - y0);
        chart
            .configure_mesh()
            .x_label_formatter(&fx)
            .y_label_formatter(&fy)
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .axis_desc_style((FONT_FAMILY, label_size))
            .label_style((FONT_FAMILY, label_size * 0.9))
            .light_line_style(RGBColor(235, 235, 235))
            .bold_line_style(RGBColor(205, 205, 205))
            .x_labels(8)
            .y_labels(8)
            .draw()
            .map_err(|e| e.to_string())?;
        for (i, s) in self.series.iter().enumerate() {
            let color = s.color.unwrap_or(PALETTE[i % PALETTE.len()]);
            let pts: Vec<(f64, f64)> = s
                .points
                .iter()
                .copied()
                .filter(|(x, y)| x.is_finite() && y.is_finite())
                .collect();
            let style = ShapeStyle::from(&color).stroke_width(2);
            let anno = if s.line {
                chart
                    .draw_series(LineSeries::new(pts.clone(), style))
                    .map_err(|e| e.to_string())?
            } else {
                chart
                    .draw_series(pts.iter().map(|&p| Circle::new(p, 5, color.filled())))
                    .map_err(|e| e.to_string())?
            };
            if !s.name.is_empty() {
                let line = s.line;
                anno.label(s.name.clone())
                    .legend(move |(x, y)| -> DynElement<'static, _, _> {
                        if line {
                            PathElement::new(
                                vec![(x, y), (x + 24, y)],
                                ShapeStyle::from(&color).stroke_width(3),
                            )
                            .into_dyn()
                        } else {
                            Circle::new((x + 12, y), 5, color.filled()).into_dyn()
                        }
                    });
            }
            if s.markers && s.line {
                chart
                    .draw_series(pts.iter().map(|&p| Circle::new(p, 3, color.filled())))
                    .map_err(|e| e.to_string())?;
            }
        }
        let pos = match self.legend {
            LegendPosition::UpperRight => Some(SeriesLabelPosition::UpperRight),
            LegendPosition::UpperLeft => Some(SeriesLabelPosition::UpperLeft),
            LegendPosition::LowerRight => Some(SeriesLabelPosition::LowerRight),
            LegendPosition::LowerLeft => Some(SeriesLabelPosition::LowerLeft),
            LegendPosition::None => None,
        };
        if let Some(pos) = pos {
            if self.series.iter().any(|s| !s.name.is_empty()) {
                chart
                    .configure_series_labels()
                    .position(pos)
                    .label_font((FONT_FAMILY, label_size))
                    .background_style(WHITE.mix(0.85))
                    .border_style(RGBColor(120, 120, 120))
                    .draw()
                    .map_err(|e| e.to_string())?;
            }
        }
        Ok(())
    }
}

/// Tick labels with as many decimals as the axis span needs, and no "-0".
fn tick_formatter(span: f64) -> impl Fn(&f64) -> String {
    let decimals = if span > 0.0 && span.is_finite() {
        (2.0 - span.log10().floor()).clamp(0.0, 12.0) as usize
    } else {
        2
    };
    move |v: &f64| {
        let txt = format!("{:.*}", decimals, v);
        let is_zero = txt
            .trim_start_matches('-')
            .chars()
            .all(|c| c == '0' || c == '.');
        if is_zero {
            format!("{:.*}", decimals, 0.0)
        } else {
            txt
        }
    }
}

/// An axis interval `(lo, hi)`.
type Span = (f64, f64);

fn pad(lo: f64, hi: f64) -> Span {
    if hi > lo {
        let d = 0.05 * (hi - lo);
        (lo - d, hi + d)
    } else {
        let d = if lo == 0.0 { 1.0 } else { 0.05 * lo.abs() };
        (lo - d, hi + d)
    }
}

/// One named curve of a 3-D chart.
#[derive(Debug, Clone, PartialEq)]
pub struct Series3 {
    /// Legend entry.
    pub name: String,
    /// Points `(x, y, z)`.
    pub points: Vec<(f64, f64, f64)>,
    /// Colour; `None` takes the next palette colour.
    pub color: Option<RGBColor>,
}

impl Series3 {
    /// A 3-D line series with automatic colour.
    pub fn new(name: impl Into<String>, points: Vec<(f64, f64, f64)>) -> Self {
        Series3 {
            name: name.into(),
            points,
            color: None,
        }
    }
}

/// A 3-D line chart (parallel projection) with the axis names written at the positive ends.
#[derive(Debug, Clone, PartialEq)]
pub struct LineChart3d {
    /// Title.
    pub title: String,
    /// Names of the x, y, z axes.
    pub axis_labels: [String; 3],
    /// The curves.
    pub series: Vec<Series3>,
    /// Fixed cube `[-r, r]^3` instead of fitting the data.
    pub cube: Option<f64>,
    /// View rotation about the vertical axis, radians.
    pub yaw: f64,
    /// View elevation, radians.
    pub pitch: f64,
    /// Image size when written alone.
    pub size: (u32, u32),
}

impl LineChart3d {
    /// An empty 3-D chart, 800 x 800.
    pub fn new(title: impl Into<String>) -> Self {
        LineChart3d {
            title: title.into(),
            axis_labels: ["x".into(), "y".into(), "z".into()],
            series: Vec::new(),
            cube: None,
            yaw: 0.7,
            pitch: 0.35,
            size: (800, 800),
        }
    }
    /// Sets the axis names.
    pub fn axis_labels(mut self, x: &str, y: &str, z: &str) -> Self {
        self.axis_labels = [x.into(), y.into(), z.into()];
        self
    }
    /// Adds a series.
    pub fn series(mut self, s: Series3) -> Self {
        self.series.push(s);
        self
    }
    /// Uses the cube `[-r, r]^3` as the axis box.
    pub fn cube(mut self, r: f64) -> Self {
        self.cube = Some(r);
        self
    }
    /// Writes PNG.
    pub fn write_png(&self, path: impl AsRef<Path>) -> Result<(), PlotError> {
        Figure::single(Panel::Line3d(self.clone()), self.size).write_png(path)
    }
    /// Writes SVG.
    pub fn write_svg(&self, path: impl AsRef<Path>) -> Result<(), PlotError> {
        Figure::single(Panel::Line3d(self.clone()), self.size).write_svg(path)
    }
    /// Writes `stem.png` and `stem.svg`.
    pub fn write_both(&self, stem: impl AsRef<Path>) -> Result<(), PlotError> {
        Figure::single(Panel::Line3d(self.clone()), self.size).write_both(stem)
    }

    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for p in self.series.iter().flat_map(|s| s.points.iter()) {
            for (k, v) in [p.0, p.1, p.2].into_iter().enumerate() {
                if v.is_finite() {
                    lo[k] = lo[k].min(v);
                    hi[k] = hi[k].max(v);
                }
            }
        }
        let r = match self.cube {
            Some(r) => [(-r, r); 3],
            None => {
                if !lo[0].is_finite() {
                    return Err(PlotError::NoData {
                        chart: self.title.clone(),
                    }
                    .to_string());
                }
                [pad(lo[0], hi[0]), pad(lo[1], hi[1]), pad(lo[2], hi[2])]
            }
        };
        let (_, h) = area.dim_in_pixel();
        let title_size = (h as f64 / 22.0).clamp(16.0, 30.0);
        let label_size = (h as f64 / 34.0).clamp(12.0, 20.0);
        // plotters' 3-D coordinates: (x, y, z) with y vertical; we map our z (the third axis) to
        // plotters' vertical axis.
        let mut chart = ChartBuilder::on(area)
            .caption(&self.title, (FONT_FAMILY, title_size).into_font())
            .margin(16)
            .build_cartesian_3d(r[0].0..r[0].1, r[2].0..r[2].1, r[1].0..r[1].1)
            .map_err(|e| e.to_string())?;
        let (yaw, pitch) = (self.yaw, self.pitch);
        chart.with_projection(|mut pb| {
            pb.yaw = yaw;
            pb.pitch = pitch;
            pb.scale = 0.8;
            pb.into_matrix()
        });
        let fx = tick_formatter(r[0].1 - r[0].0);
        let fy = tick_formatter(r[2].1 - r[2].0);
        let fz = tick_formatter(r[1].1 - r[1].0);
        chart
            .configure_axes()
            .x_formatter(&fx)
            .y_formatter(&fy)
            .z_formatter(&fz)
            .label_style((FONT_FAMILY, label_size * 0.8))
            .light_grid_style(RGBColor(235, 235, 235))
            .bold_grid_style(RGBColor(200, 200, 200))
            .max_light_lines(2)
            .draw()
            .map_err(|e| e.to_string())?;
        let name_style = TextStyle::from((FONT_FAMILY, label_size * 1.2).into_font()).color(&BLACK);
        let names = [
            ((r[0].1, r[2].0, r[1].0), &self.axis_labels[0]),
            ((r[0].0, r[2].0, r[1].1), &self.axis_labels[1]),
            ((r[0].0, r[2].1, r[1].0), &self.axis_labels[2]),
        ];
        for (pos, name) in names {
            chart
                .draw_series(std::iter::once(Text::new(
                    name.clone(),
                    pos,
                    name_style.clone(),
                )))
                .map_err(|e| e.to_string())?;
        }
        for (i, s) in self.series.iter().enumerate() {
            let color = s.color.unwrap_or(PALETTE[i % PALETTE.len()]);
            let pts: Vec<(f64, f64, f64)> = s
                .points
                .iter()
                .filter(|p| p.0.is_finite() && p.1.is_finite() && p.2.is_finite())
                .map(|&(x, y, z)| (x, z, y))
                .collect();
            let anno = chart
                .draw_series(LineSeries::new(
                    pts,
                    ShapeStyle::from(&color).stroke_width(2),
                ))
                .map_err(|e| e.to_string())?;
            if !s.name.is_empty() {
                anno.label(s.name.clone()).legend(move |(x, y)| {
                    PathElement::new(
                        vec![(x, y), (x + 24, y)],
                        ShapeStyle::from(&color).stroke_width(3),
                    )
                });
            }
        }
        if self.series.iter().any(|s| !s.name.is_empty()) {
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperRight)
                .label_font((FONT_FAMILY, label_size))
                .background_style(WHITE.mix(0.85))
                .border_style(RGBColor(120, 120, 120))
                .draw()
                .map_err(|e| e.to_string())?;
        }
        Ok(())
    }
}

/// One panel of a [`Figure`].
#[derive(Debug, Clone, PartialEq)]
pub enum Panel {
    /// A 2-D chart.
    Line(LineChart),
    /// A 3-D chart.
    Line3d(LineChart3d),
}

/// Several panels on a grid with `cols` columns, in one image.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// The panels, filled row by row.
    pub panels: Vec<Panel>,
    /// Number of columns (at least 1).
    pub cols: usize,
    /// Image size in pixels.
    pub size: (u32, u32),
}

impl Figure {
    /// A grid figure.
    pub fn grid(panels: Vec<Panel>, cols: usize, size: (u32, u32)) -> Self {
        Figure {
            panels,
            cols: cols.max(1),
            size,
        }
    }
    fn single(p: Panel, size: (u32, u32)) -> Self {
        Figure {
            panels: vec![p],
            cols: 1,
            size,
        }
    }

    fn draw<DB: DrawingBackend>(&self, root: DrawingArea<DB, Shift>) -> Result<(), String> {
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let rows = self.panels.len().div_ceil(self.cols).max(1);
        let areas = root.split_evenly((rows, self.cols));
        for (panel, area) in self.panels.iter().zip(areas.iter()) {
            match panel {
                Panel::Line(c) => c.draw(area)?,
                Panel::Line3d(c) => c.draw(area)?,
            }
        }
        root.present().map_err(|e| e.to_string())
    }

    /// Writes PNG.
    pub fn write_png(&self, path: impl AsRef<Path>) -> Result<(), PlotError> {
        ensure_font();
        let path = path.as_ref();
        let root = BitMapBackend::new(path, self.size).into_drawing_area();
        self.draw(root).map_err(|reason| PlotError::Backend {
            path: path.to_path_buf(),
            reason,
        })
    }
    /// Writes SVG.
    pub fn write_svg(&self, path: impl AsRef<Path>) -> Result<(), PlotError> {
        ensure_font();
        let path = path.as_ref();
        let root = SVGBackend::new(path, self.size).into_drawing_area();
        self.draw(root).map_err(|reason| PlotError::Backend {
            path: path.to_path_buf(),
            reason,
        })
    }
    /// Writes `stem.png` and `stem.svg`.
    pub fn write_both(&self, stem: impl AsRef<Path>) -> Result<(), PlotError> {
        let stem = stem.as_ref();
        self.write_png(stem.with_extension("png"))?;
        self.write_svg(stem.with_extension("svg"))
    }
    /// Writes to `path`, choosing the format by its extension (`png` or `svg`).
    pub fn write(&self, path: impl AsRef<Path>) -> Result<(), PlotError> {
        let path = path.as_ref();
        match path.extension().and_then(|e| e.to_str()) {
            Some("png") => self.write_png(path),
            Some("svg") => self.write_svg(path),
            _ => Err(PlotError::Format {
                path: path.to_path_buf(),
            }),
        }
    }
}
