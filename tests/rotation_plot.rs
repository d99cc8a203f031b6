//! The plotting layer writes decodable PNG and well-formed SVG with the labels in it.

use resultant_toolkit::plot::{Figure, LineChart, LineChart3d, Panel, PlotError, Series, Series3};

fn tmp(name: &str) -> std::path::PathBuf {
    std::env::temp_dir().join(format!("rt-plot-{}-{name}", std::process::id()))
}

#[test]
fn line_chart_png_and_svg() {
    let pts: Vec<(f64, f64)> = (0..50)
        .map(|i| (i as f64, (i as f64 / 5.0).sin()))
        .collect();
    let c = LineChart::new("A sine wave")
        .x_label("time")
        .y_label("amplitude")
        .series(Series::new("sin", pts.clone()))
        .series(
            Series::new(
                "cos",
                pts.iter().map(|&(x, _)| (x, (x / 5.0).cos())).collect(),
            )
            .with_markers(),
        );
    let stem = tmp("line");
    c.write_both(&stem).unwrap();
    let png = std::fs::read(stem.with_extension("png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    assert!(png.len() > 5000, "a real image, not an empty one");
    let svg = std::fs::read_to_string(stem.with_extension("svg")).unwrap();
    for text in ["A sine wave", "time", "amplitude", "sin", "cos"] {
        assert!(svg.contains(text), "SVG lacks {text}");
    }
    std::fs::remove_file(stem.with_extension("png")).ok();
    std::fs::remove_file(stem.with_extension("svg")).ok();
}

#[test]
fn grid_with_a_3d_panel() {
    let helix: Vec<(f64, f64, f64)> = (0..200)
        .map(|i| {
            let t = i as f64 / 20.0;
            (t.cos(), t.sin(), t / 10.0)
        })
        .collect();
    let fig = Figure::grid(
        vec![
            Panel::Line(
                LineChart::new("xy")
                    .series(Series::new("p", helix.iter().map(|p| (p.0, p.1)).collect()))
                    .equal_aspect(),
            ),
            Panel::Line3d(
                LineChart3d::new("helix")
                    .axis_labels("X", "Y", "Z")
                    .series(Series3::new("h", helix)),
            ),
        ],
        2,
        (1000, 500),
    );
    let p = tmp("grid.svg");
    fig.write(&p).unwrap();
    let svg = std::fs::read_to_string(&p).unwrap().replace('\n', "");
    assert!(
        svg.contains(">helix</text>") && svg.contains(">Z</text>") && svg.contains(">X</text>")
    );
    std::fs::remove_file(&p).ok();
    assert!(matches!(
        fig.write(tmp("grid.gif")),
        Err(PlotError::Format { .. })
    ));
}

#[test]
fn empty_chart_is_an_error() {
    let c = LineChart::new("empty").series(Series::new("nan", vec![(f64::NAN, 1.0)]));
    assert!(c.write_png(tmp("empty.png")).is_err());
}
