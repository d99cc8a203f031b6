//! Maps of integer values over the sphere (the atlas of orientation counts of a sweep), in an
//! equirectangular or a Mollweide projection, with a legend and axis labels in degrees.
//!
//! ```no_run
//! use resultant_toolkit::plot::atlas::{Atlas, AtlasCell, AtlasValue, Projection};
//! let cells = vec![AtlasCell { lat_lo: -90.0, lat_hi: 90.0, lon_lo: -180.0, lon_hi: 0.0,
//!     value: AtlasValue::Count(2) }];
//! Atlas::new("example", cells).projection(Projection::Mollweide).write("/tmp/atlas.png").unwrap();
//! ```

use super::{ensure_font, PlotError, FONT_FAMILY};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::f64::consts::{FRAC_PI_2, PI, SQRT_2};
use std::path::Path;

/// The value of one cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AtlasValue {
    /// A certified count.
    Count(usize),
    /// A continuum of equilibria.
    Continuum,
    /// No certified value (undecided, failed, or not applicable).
    Undecided,
}

/// One cell, bounded by two parallels and two meridians (degrees).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AtlasCell {
    /// Southern edge.
    pub lat_lo: f64,
    /// Northern edge.
    pub lat_hi: f64,
    /// Western edge.
    pub lon_lo: f64,
    /// Eastern edge.
    pub lon_hi: f64,
    /// The value drawn.
    pub value: AtlasValue,
}

/// The map projection.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Projection {
    /// `(lon, lat)` as plane coordinates.
    Equirectangular,
    /// The equal-area Mollweide projection: `x = (2 sqrt 2 / pi) lon cos t`, `y = sqrt 2 sin t`
    /// with `2t + sin 2t = pi sin lat`.
    Mollweide,
}

/// A map of cell values over the sphere.
#[derive(Debug, Clone, PartialEq)]
pub struct Atlas {
    /// Title.
    pub title: String,
    /// Heading of the legend (e.g. "orientations").
    pub legend_title: String,
    /// The cells.
    pub cells: Vec<AtlasCell>,
    /// The projection.
    pub projection: Projection,
    /// Image size.
    pub size: (u32, u32),
    /// Name of the horizontal axis (say which axis longitude 0 points along).
    pub x_label: String,
    /// Name of the vertical axis (say which axis is the pole).
    pub y_label: String,
}

/// Axis names for a sweep of `b = (a_alpha, a_beta, a_gamma)` in the orbital frame: the pole
/// (latitude +90) is the local vertical `gamma`, longitude 0 the along-track axis `alpha`,
/// longitude 90 the orbit normal `beta` (the direction is
/// `(cos lat cos lon, cos lat sin lon, sin lat)`).
pub const ORBITAL_FRAME_AXES: (&str, &str) = (
    "longitude, degrees (0 = along-track axis alpha, 90 = orbit normal beta)",
    "latitude, degrees (+90 = local vertical gamma, the pole)",
);

/// Axis names for a sweep of `a` in the body frame: the pole is body axis 3, longitude 0
/// body axis 1, longitude 90 body axis 2.
pub const BODY_FRAME_AXES: (&str, &str) = (
    "longitude, degrees (0 = body axis 1, 90 = body axis 2)",
    "latitude, degrees (+90 = body axis 3, the pole)",
);

/// Colours of the counts `0..=4` (light grey, then Okabe-Ito sky blue, bluish green, orange,
/// vermillion: distinguishable with the common colour-vision deficiencies); larger counts are
/// reddish purple, a continuum black, an undecided cell white with a grey outline.
pub const COUNT_COLORS: [RGBColor; 5] = [
    RGBColor(222, 222, 222),
    RGBColor(86, 180, 233),
    RGBColor(0, 158, 115),
    RGBColor(230, 159, 0),
    RGBColor(213, 94, 0),
];
const MORE_COLOR: RGBColor = RGBColor(204, 121, 167);
const CONTINUUM_COLOR: RGBColor = RGBColor(0, 0, 0);
const UNDECIDED_COLOR: RGBColor = RGBColor(255, 255, 255);

/// The fill colour of a value.
pub fn value_color(v: AtlasValue) -> RGBColor {
    match v {
        AtlasValue::Count(n) if n < COUNT_COLORS.len() => COUNT_COLORS[n],
        AtlasValue::Count(_) => MORE_COLOR,
        AtlasValue::Continuum => CONTINUUM_COLOR,
        AtlasValue::Undecided => UNDECIDED_COLOR,
    }
}

/// The Mollweide auxiliary angle `t` of latitude `phi` (radians), by Newton's method on
/// `2t + sin 2t = pi sin phi` (converged to ~1e-12; exact at the poles).
pub fn mollweide_theta(phi: f64) -> f64 {
    if (phi.abs() - FRAC_PI_2).abs() < 1e-12 {
        return phi.signum() * FRAC_PI_2;
    }
    let target = PI * phi.sin();
    let mut t = phi;
    for _ in 0..50 {
        let f = 2.0 * t + (2.0 * t).sin() - target;
        let d = 2.0 + 2.0 * (2.0 * t).cos();
        if d.abs() < 1e-15 {
            break;
        }
        let step = f / d;
        t -= step;
        if step.abs() < 1e-13 {
            break;
        }
    }
    t
}

/// Projects `(lon, lat)` in degrees to plane coordinates.
pub fn project(p: Projection, lon: f64, lat: f64) -> (f64, f64) {
    match p {
        Projection::Equirectangular => (lon, lat),
        Projection::Mollweide => {
            let t = mollweide_theta(lat.to_radians());
            (
                2.0 * SQRT_2 / PI * lon.to_radians() * t.cos(),
                SQRT_2 * t.sin(),
            )
        }
    }
}

impl Atlas {
    /// An equirectangular atlas of 1400 x 690 pixels.
    pub fn new(title: impl Into<String>, cells: Vec<AtlasCell>) -> Self {
        Atlas {
            title: title.into(),
            legend_title: "orientations".into(),
            cells,
            projection: Projection::Equirectangular,
            size: (1400, 690),
            x_label: ORBITAL_FRAME_AXES.0.into(),
            y_label: ORBITAL_FRAME_AXES.1.into(),
        }
    }
    /// Sets the axis names (see [`ORBITAL_FRAME_AXES`], [`BODY_FRAME_AXES`]).
    pub fn axis_labels(mut self, x: impl Into<String>, y: impl Into<String>) -> Self {
        self.x_label = x.into();
        self.y_label = y.into();
        self
    }
    /// Sets the projection.
    pub fn projection(mut self, p: Projection) -> Self {
        self.projection = p;
        self
    }

    /// Writes PNG or SVG by the extension of `path`.
    pub fn write(&self, path: impl AsRef<Path>) -> Result<(), PlotError> {
        let path = path.as_ref();
        ensure_font();
        let backend_err = |reason: String| PlotError::Backend {
            path: path.to_path_buf(),
            reason,
        };
        if self.cells.is_empty() {
            return Err(PlotError::NoData {
                chart: self.title.clone(),
            });
        }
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

    /// The classes present, in legend order: counts ascending (`>= 5` as one class), then
    /// continuum and undecided; a class with no cell is left out.
    pub fn legend_entries(&self) -> Vec<AtlasValue> {
        let mut all: Vec<AtlasValue> = (0..=5).map(AtlasValue::Count).collect();
        all.push(AtlasValue::Continuum);
        all.push(AtlasValue::Undecided);
        all.into_iter()
            .filter(|v| self.cells.iter().any(|c| same_class(c.value, *v)))
            .collect()
    }

    fn draw<DB: DrawingBackend>(&self, root: DrawingArea<DB, Shift>) -> Result<(), String> {
        let e = |x: DrawingAreaErrorKind<DB::ErrorType>| x.to_string();
        root.fill(&WHITE).map_err(e)?;
        let (w, h) = root.dim_in_pixel();
        let legend_w = (w / 7).clamp(150, 240);
        let (map_area, legend_area) = root.split_horizontally(w - legend_w);
        let title_size = (h as f64 / 26.0).clamp(16.0, 30.0);
        let label_size = (h as f64 / 38.0).clamp(12.0, 22.0);
        let proj = self.projection;
        let (xr, yr) = match proj {
            Projection::Equirectangular => ((-180.0, 180.0), (-90.0, 90.0)),
            Projection::Mollweide => ((-2.0 * SQRT_2, 2.0 * SQRT_2), (-SQRT_2, SQRT_2)),
        };
        // keep the true aspect ratio of the map: shrink the area to fit
        let (mw, mh) = map_area.dim_in_pixel();
        let (y_lab, x_lab) = (78u32, 62u32);
        let top = title_size as u32 + 24;
        let avail_w = mw.saturating_sub(y_lab + 24) as f64;
        let avail_h = mh.saturating_sub(x_lab + top + 12) as f64;
        let ratio = (xr.1 - xr.0) / (yr.1 - yr.0);
        let (pw, ph) = if avail_w / avail_h > ratio {
            (avail_h * ratio, avail_h)
        } else {
            (avail_w, avail_w / ratio)
        };
        let side = ((avail_w - pw) / 2.0).max(0.0) as u32;
        let bottom = ((avail_h - ph).max(0.0)) as u32;
        let mut chart = ChartBuilder::on(&map_area)
            .caption(&self.title, (FONT_FAMILY, title_size).into_font())
            .margin_left(12 + side)
            .margin_right(12 + side)
            .margin_top(12)
            .margin_bottom(12 + bottom)
            .x_label_area_size(x_lab)
            .y_label_area_size(y_lab)
            .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
            .map_err(e)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .disable_axes()
            .x_desc(self.x_label.as_str())
            .y_desc(self.y_label.as_str())
            .axis_desc_style((FONT_FAMILY, label_size))
            .draw()
            .map_err(e)?;
        // cells; edges subdivided so that they follow the projection
        for c in &self.cells {
            let color = value_color(c.value);
            let pts = cell_outline(proj, c);
            chart
                .draw_series(std::iter::once(Polygon::new(pts.clone(), color.filled())))
                .map_err(e)?;
            if c.value == AtlasValue::Undecided {
                let mut ring = pts;
                ring.push(ring[0]);
                chart
                    .draw_series(std::iter::once(PathElement::new(
                        ring,
                        RGBColor(150, 150, 150).stroke_width(1),
                    )))
                    .map_err(e)?;
            }
        }
        // graticule every 30 degrees, drawn over the cells
        let grid_style = RGBColor(60, 60, 60).mix(0.45).stroke_width(1);
        for lat in (-60..=60).step_by(30) {
            let line: Vec<(f64, f64)> = (0..=360)
                .map(|i| project(proj, -180.0 + i as f64, lat as f64))
                .collect();
            chart
                .draw_series(std::iter::once(PathElement::new(line, grid_style)))
                .map_err(e)?;
        }
        for lon in (-150..=150).step_by(30) {
            let line: Vec<(f64, f64)> = (0..=180)
                .map(|i| project(proj, lon as f64, -90.0 + i as f64))
                .collect();
            chart
                .draw_series(std::iter::once(PathElement::new(line, grid_style)))
                .map_err(e)?;
        }
        if proj == Projection::Equirectangular {
            let frame = vec![
                (-180.0, -90.0),
                (180.0, -90.0),
                (180.0, 90.0),
                (-180.0, 90.0),
                (-180.0, -90.0),
            ];
            chart
                .draw_series(std::iter::once(PathElement::new(
                    frame,
                    BLACK.stroke_width(1),
                )))
                .map_err(e)?;
            let style = TextStyle::from((FONT_FAMILY, label_size * 0.9).into_font())
                .color(&RGBColor(30, 30, 30));
            for lat in (-90..=90).step_by(30) {
                let px = chart.backend_coord(&(-180.0, lat as f64));
                let txt = format!("{lat}°");
                let w = (txt.chars().count() as f64 * label_size * 0.55) as i32;
                map_area
                    .draw(&Text::new(
                        txt,
                        (px.0 - w - 8, px.1 - (label_size * 0.45) as i32),
                        style.clone(),
                    ))
                    .map_err(e)?;
            }
            for lon in (-180..=180).step_by(30) {
                let px = chart.backend_coord(&(lon as f64, -90.0));
                let txt = format!("{lon}°");
                let w = (txt.chars().count() as f64 * label_size * 0.55) as i32;
                map_area
                    .draw(&Text::new(txt, (px.0 - w / 2, px.1 + 6), style.clone()))
                    .map_err(e)?;
            }
        }
        if proj == Projection::Mollweide {
            // outline and degree labels along the boundary and the equator
            let outline: Vec<(f64, f64)> = (0..=360)
                .map(|i| project(proj, 180.0, -90.0 + i as f64 / 2.0))
                .chain((0..=360).map(|i| project(proj, -180.0, 90.0 - i as f64 / 2.0)))
                .collect();
            chart
                .draw_series(std::iter::once(PathElement::new(
                    outline,
                    BLACK.stroke_width(1),
                )))
                .map_err(e)?;
            let style = TextStyle::from((FONT_FAMILY, label_size * 0.85).into_font())
                .color(&RGBColor(30, 30, 30));
            for lat in (-60..=60).step_by(30) {
                let (x, y) = project(proj, -180.0, lat as f64);
                let px = chart.backend_coord(&(x, y));
                map_area
                    .draw(&Text::new(
                        format!("{lat}°"),
                        (px.0 - 44, px.1 - (label_size * 0.45) as i32),
                        style.clone(),
                    ))
                    .map_err(e)?;
            }
            for lon in (-150..=150).step_by(60) {
                let (x, y) = project(proj, lon as f64, 0.0);
                let px = chart.backend_coord(&(x, y));
                map_area
                    .draw(&Text::new(
                        format!("{lon}°"),
                        (px.0 + 3, px.1 + 3),
                        style.clone(),
                    ))
                    .map_err(e)?;
            }
        }
        self.draw_legend(&legend_area, label_size).map_err(e)?;
        root.present().map_err(e)
    }

    fn draw_legend<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        label_size: f64,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        let (_, h) = area.dim_in_pixel();
        let entries = self.legend_entries();
        let row = (label_size * 2.0) as i32;
        let total = row * (entries.len() as i32 + 1);
        let y0 = (h as i32 - total) / 2;
        let x0 = 10;
        let head = TextStyle::from((FONT_FAMILY, label_size * 1.05).into_font()).color(&BLACK);
        area.draw(&Text::new(self.legend_title.clone(), (x0, y0), head))?;
        let text = TextStyle::from((FONT_FAMILY, label_size).into_font()).color(&BLACK);
        let sq = (label_size * 1.3) as i32;
        for (i, v) in entries.iter().enumerate() {
            let y = y0 + row * (i as i32 + 1);
            area.draw(&Rectangle::new(
                [(x0, y), (x0 + sq, y + sq)],
                value_color(*v).filled(),
            ))?;
            area.draw(&Rectangle::new(
                [(x0, y), (x0 + sq, y + sq)],
                RGBColor(90, 90, 90).stroke_width(1),
            ))?;
            let label = match v {
                AtlasValue::Count(n) if *n < COUNT_COLORS.len() => n.to_string(),
                AtlasValue::Count(n) => format!(">= {n}"),
                AtlasValue::Continuum => "continuum".into(),
                AtlasValue::Undecided => "undecided".into(),
            };
            let n = self
                .cells
                .iter()
                .filter(|c| same_class(c.value, *v))
                .count();
            area.draw(&Text::new(
                format!("{label}  ({n})"),
                (x0 + sq + 10, y + (sq - label_size as i32) / 2),
                text.clone(),
            ))?;
        }
        Ok(())
    }
}

fn same_class(a: AtlasValue, legend: AtlasValue) -> bool {
    match (a, legend) {
        (AtlasValue::Count(n), AtlasValue::Count(m)) => {
            if m >= COUNT_COLORS.len() {
                n >= COUNT_COLORS.len()
            } else {
                n == m
            }
        }
        _ => a == legend,
    }
}

/// The outline of a cell in plane coordinates, edges subdivided into pieces of at most ~2
/// degrees.
fn cell_outline(p: Projection, c: &AtlasCell) -> Vec<(f64, f64)> {
    let n_lon = match p {
        Projection::Equirectangular => 1,
        Projection::Mollweide => (((c.lon_hi - c.lon_lo) / 2.0).ceil() as usize).max(1),
    };
    let n_lat = match p {
        Projection::Equirectangular => 1,
        Projection::Mollweide => (((c.lat_hi - c.lat_lo) / 2.0).ceil() as usize).max(1),
    };
    let lerp = |a: f64, b: f64, i: usize, n: usize| a + (b - a) * i as f64 / n as f64;
    let mut pts = Vec::with_capacity(2 * (n_lon + n_lat) + 4);
    for i in 0..=n_lon {
        pts.push(project(p, lerp(c.lon_lo, c.lon_hi, i, n_lon), c.lat_lo));
    }
    for i in 1..=n_lat {
        pts.push(project(p, c.lon_hi, lerp(c.lat_lo, c.lat_hi, i, n_lat)));
    }
    for i in 1..=n_lon {
        pts.push(project(p, lerp(c.lon_hi, c.lon_lo, i, n_lon), c.lat_hi));
    }
    for i in 1..n_lat {
        pts.push(project(p, c.lon_lo, lerp(c.lat_hi, c.lat_lo, i, n_lat)));
    }
    pts
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mollweide_solves_its_equation_and_is_equal_area_in_bands() {
        for k in -90..=90 {
            let phi = (k as f64).to_radians();
            let t = mollweide_theta(phi);
            assert!((2.0 * t + (2.0 * t).sin() - PI * phi.sin()).abs() < 1e-10);
        }
        // the area of the part of the ellipse above y(t) is proportional to 1 - sin(phi)
        // (equal area): area above y = sqrt2 sin t is 2 (pi/2 - t - sin(2t)/2) in these units
        let area_above = |phi: f64| {
            let t = mollweide_theta(phi);
            2.0 * (FRAC_PI_2 - t - (2.0 * t).sin() / 2.0) * 2.0
        };
        let total = area_above(-FRAC_PI_2);
        for k in [-60.0f64, -10.0, 0.0, 35.0, 80.0] {
            let phi = k.to_radians();
            let frac = area_above(phi) / total;
            assert!((frac - (1.0 - phi.sin()) / 2.0).abs() < 1e-9, "{k}");
        }
    }
}
