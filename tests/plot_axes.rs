//! Figures read back from their SVG (issue 23, point 7): the magnetic stability chart draws
//! the paper's bars at their own p (they were 0.6 off), and the atlas names its axes in the
//! orbital frame and leaves out legend classes with no cells.

use resultant_toolkit::magnetic::{Criterion, IntervalOptions, SignAC, System, PAPER_INTERVALS};
use resultant_toolkit::plot::atlas::{Atlas, AtlasCell, AtlasValue};
use resultant_toolkit::plot::magnetic::plot_stability;
use std::path::PathBuf;

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("plot_axes_{}_{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The value of attribute `name` in the tag `tag`.
fn attr(tag: &str, name: &str) -> Option<String> {
    let key = format!(" {name}=\"");
    let i = tag.find(&key)? + key.len();
    Some(tag[i..].split('"').next()?.to_string())
}

/// `(x, y, text-anchor, content)` of every `<text>` element.
fn texts(svg: &str) -> Vec<(f64, f64, String, String)> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let head = t.split('>').next()?;
            let body = t.split('>').nth(1)?.split('<').next()?.trim().to_string();
            Some((
                attr(head, "x")?.parse().ok()?,
                attr(head, "y")?.parse().ok()?,
                attr(head, "text-anchor").unwrap_or_default(),
                body,
            ))
        })
        .collect()
}

/// A linear map pixel -> value through the tick labels `(pixel, value)`.
fn fit(ticks: &[(f64, f64)]) -> impl Fn(f64) -> f64 {
    assert!(ticks.len() >= 2, "{ticks:?}");
    let (p0, v0) = ticks[0];
    let (p1, v1) = ticks[ticks.len() - 1];
    move |px| v0 + (px - p0) * (v1 - v0) / (p1 - p0)
}

#[test]
fn magnetic_stability_draws_the_papers_bars_at_their_p() {
    let dir = scratch("magnetic");
    let ps = [-10.0, 0.0, 10.0];
    let opt = IntervalOptions {
        step_deg: 2.0,
        tol_deg: 0.05,
        criterion: Criterion::Exact,
    };
    let stem = plot_stability(&dir, System::S23, &ps, 0.01, &opt).unwrap();
    let svg = std::fs::read_to_string(stem.with_extension("svg")).unwrap();
    let t = texts(&svg);
    // y tick labels are right-aligned numbers left of the plot, x tick labels centred below it
    let num = |s: &str| s.parse::<f64>().ok();
    let mut yt: Vec<(f64, f64)> = t
        .iter()
        .filter(|(_, _, a, s)| a == "end" && num(s).is_some())
        .map(|(_, y, _, s)| (*y, num(s).unwrap()))
        .collect();
    yt.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap());
    let ymax_tick = yt.iter().map(|t| t.0).fold(0.0, f64::max);
    let mut xt: Vec<(f64, f64)> = t
        .iter()
        .filter(|(_, y, a, s)| a == "middle" && num(s).is_some() && *y > ymax_tick)
        .map(|(x, _, _, s)| (*x, num(s).unwrap()))
        .collect();
    xt.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap());
    let (p_of, i_of) = (fit(&yt), fit(&xt));
    let legend = t
        .iter()
        .find(|(_, _, _, s)| s.starts_with("printed in the paper"))
        .expect("a legend entry for the paper's intervals");
    let paper_color = "#D55E00";
    let mut dots: Vec<(f64, f64)> = svg
        .split("<circle")
        .skip(1)
        .map(|c| c.split('>').next().unwrap())
        .filter(|c| attr(c, "fill").is_some_and(|f| f.eq_ignore_ascii_case(paper_color)))
        .map(|c| {
            (
                attr(c, "cx").unwrap().parse::<f64>().unwrap(),
                attr(c, "cy").unwrap().parse::<f64>().unwrap(),
            )
        })
        // not the legend's sample dot
        .filter(|&(x, y)| !(x < legend.0 && x > legend.0 - 60.0 && (y - legend.1).abs() < 25.0))
        .collect();
    assert!(!dots.is_empty());
    dots.sort_by(|a, b| a.partial_cmp(b).unwrap());
    for &p in &ps {
        let printed = PAPER_INTERVALS
            .iter()
            .find(|e| e.system == "2.3" && e.p == p && e.sign == SignAC::Plus);
        // the dots read back at this p: within a pixel (0.05 in p), not 0.6 off
        let here: Vec<f64> = dots
            .iter()
            .filter(|&&(_, y)| (p_of(y) - p).abs() < 0.3)
            .map(|&(x, _)| i_of(x))
            .collect();
        for &(_, y) in &dots {
            let near = ps
                .iter()
                .map(|q| (p_of(y) - q).abs())
                .fold(f64::MAX, f64::min);
            assert!(
                near < 0.06,
                "a paper dot at p = {} is at no listed p",
                p_of(y)
            );
        }
        match printed {
            Some(e) => {
                for &(a, b) in e.intervals {
                    let lo = here
                        .iter()
                        .cloned()
                        .filter(|i| *i > a - 0.5)
                        .fold(f64::MAX, f64::min);
                    assert!(
                        (lo - a).abs() < 0.3,
                        "p = {p}: printed interval starts at {a}, dots at {lo}"
                    );
                    let hi = here
                        .iter()
                        .cloned()
                        .filter(|i| *i < b + 0.5)
                        .fold(f64::MIN, f64::max);
                    assert!(
                        (hi - b).abs() < 0.3,
                        "p = {p}: printed interval ends at {b}, dots at {hi}"
                    );
                }
            }
            None => assert!(here.is_empty(), "p = {p}: no printed interval, yet dots"),
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn atlas_names_the_orbital_axes_and_omits_empty_legend_classes() {
    let dir = scratch("atlas");
    let mut cells = Vec::new();
    for (k, lon) in (-180..180).step_by(30).enumerate() {
        cells.push(AtlasCell {
            lat_lo: -90.0,
            lat_hi: 90.0,
            lon_lo: lon as f64,
            lon_hi: lon as f64 + 30.0,
            value: AtlasValue::Count(if k % 2 == 0 { 2 } else { 4 }),
        });
    }
    let atlas = Atlas::new("test", cells);
    assert_eq!(
        atlas.legend_entries(),
        vec![AtlasValue::Count(2), AtlasValue::Count(4)]
    );
    let path = dir.join("atlas.svg");
    atlas.write(&path).unwrap();
    let svg = std::fs::read_to_string(&path).unwrap();
    let t = texts(&svg);
    let legend: Vec<&str> = t
        .iter()
        .map(|x| x.3.as_str())
        .filter(|s| s.contains("  ("))
        .collect();
    assert_eq!(legend, vec!["2  (6)", "4  (6)"], "{legend:?}");
    let all: String = t.iter().map(|x| x.3.clone()).collect::<Vec<_>>().join("\n");
    assert!(all.contains("local vertical gamma, the pole"), "{all}");
    assert!(all.contains("0 = along-track axis alpha"), "{all}");
    assert!(all.contains("90 = orbit normal beta"), "{all}");
    let _ = std::fs::remove_dir_all(&dir);
}
