//! The figures read back from their SVG text: what is written, where, and what it covers.

use super::*;
use uavplan_core::terrain::{Extent, Peak, Peaks};

/// The value of attribute `name` in the start tag `tag`.
pub(super) fn attr<'t>(tag: &'t str, name: &str) -> Option<&'t str> {
    let at = tag.find(&format!(" {name}=\""))? + name.len() + 3;
    tag[at..].split('"').next()
}

fn num(tag: &str, name: &str) -> f64 {
    attr(tag, name)
        .and_then(|v| v.parse().ok())
        .unwrap_or(f64::NAN)
}

/// Start tags of every `<el …>` element.
pub(super) fn tags<'s>(svg: &'s str, el: &str) -> Vec<&'s str> {
    let open = format!("<{el} ");
    svg.match_indices(&open)
        .map(|(i, _)| &svg[i..i + svg[i..].find('>').unwrap()])
        .collect()
}

/// `(start tag, text)` of every `<text>` element.
pub(super) fn texts(svg: &str) -> Vec<(&str, String)> {
    svg.match_indices("<text ")
        .map(|(i, _)| {
            let end = i + svg[i..].find('>').unwrap();
            let body = &svg[end + 1..end + 1 + svg[end + 1..].find("</text>").unwrap()];
            (&svg[i..end], body.trim().replace("&amp;", "&"))
        })
        .collect()
}

/// Tick labels of the y axis (right-aligned numbers left of the chart).
fn y_ticks(svg: &str) -> Vec<String> {
    texts(svg)
        .into_iter()
        .filter(|(t, b)| attr(t, "text-anchor") == Some("end") && b.parse::<f64>().is_ok())
        .map(|(_, b)| b)
        .collect()
}

/// The pixel row of value `v` on the y axis, from the first two y tick labels.
fn y_pixel(svg: &str, v: f64) -> f64 {
    let t: Vec<(f64, f64)> = (texts(svg).into_iter())
        .filter(|(t, b)| attr(t, "text-anchor") == Some("end") && b.parse::<f64>().is_ok())
        .map(|(t, b)| (b.parse().unwrap(), num(t, "y")))
        .collect();
    let ((v0, y0), (v1, y1)) = (t[0], t[1]);
    y0 + (v - v0) * (y1 - y0) / (v1 - v0)
}

/// Points of every polyline with more than two vertices (data, not legend swatches).
fn data_points(svg: &str) -> Vec<(f64, f64)> {
    tags(svg, "polyline")
        .into_iter()
        .map(|t| attr(t, "points").unwrap_or(""))
        .map(|p| p.split_whitespace().collect::<Vec<_>>())
        .filter(|p| p.len() > 2)
        .flatten()
        .map(|xy| {
            let (x, y) = xy.split_once(',').unwrap();
            (x.parse().unwrap(), y.parse().unwrap())
        })
        .collect()
}

/// The smallest rectangle `[x0, y0, x1, y1]` around the text `name`.
fn box_around(svg: &str, name: &str) -> [f64; 4] {
    let (t, _) = texts(svg)
        .into_iter()
        .find(|(_, b)| b == name)
        .expect("legend text");
    let (x, y) = (num(t, "x"), num(t, "y"));
    tags(svg, "rect")
        .into_iter()
        .map(|r| {
            let (rx, ry) = (num(r, "x"), num(r, "y"));
            [rx, ry, rx + num(r, "width"), ry + num(r, "height")]
        })
        .filter(|b| b[0] <= x && x <= b[2] && b[1] <= y && y <= b[3])
        .min_by(|a, b| ((a[2] - a[0]) * (a[3] - a[1])).total_cmp(&((b[2] - b[0]) * (b[3] - b[1]))))
        .expect("a box around the legend")
}

pub(super) fn hill() -> Peaks {
    let e = Extent {
        x: 1000.0,
        y: 1000.0,
        z: 2000.0,
    };
    Peaks::new(
        e,
        vec![Peak {
            center: [500.0, 500.0],
            height: 400.0,
            spread: [150.0, 150.0],
        }],
    )
}

/// West to east at mid height over the hill: the path ends where plotters' default legend sat.
pub(super) fn crossing() -> Vec<(String, Vec<[f64; 3]>)> {
    let p = (0..=50).map(|i| [20.0 * i as f64, 500.0, 450.0]).collect();
    vec![("pso (1000.0 m)".to_string(), p)]
}

/// A dense zig-zag sweeping the whole chart (north–south in the top view, 20–1900 m in the profile),
/// so that any legend inside the chart area would cover some of its points.
fn zigzag() -> Vec<(String, Vec<[f64; 3]>)> {
    let tri = |i: usize| ((i % 40) as f64 - 20.0).abs() / 20.0;
    let p = (0..=400)
        .map(|i| {
            [
                2.5 * i as f64,
                10.0 + 980.0 * tri(i),
                20.0 + 1880.0 * tri(i),
            ]
        })
        .collect();
    vec![("pso (1000.0 m)".to_string(), p)]
}

fn assert_no_point_in(svg: &str, b: [f64; 4]) {
    let pts = data_points(svg);
    assert!(pts.len() > 50, "the path is drawn ({} points)", pts.len());
    for (x, y) in pts {
        let inside = b[0] <= x && x <= b[2] && b[1] <= y && y <= b[3];
        assert!(!inside, "({x}, {y}) lies under the legend box {b:?}");
    }
}

#[test]
fn the_profile_legend_covers_no_point_of_the_path() {
    let svg = profile("t", &hill(), &zigzag(), 10.0, Datum::Local).unwrap();
    assert_no_point_in(&svg, box_around(&svg, "pso (1000.0 m)"));
}

#[test]
fn the_top_view_legend_covers_no_point_of_the_path() {
    let svg = top_view("t", &hill(), &zigzag()).unwrap();
    assert_no_point_in(&svg, box_around(&svg, "pso (1000.0 m)"));
}

#[test]
fn a_profile_with_an_origin_is_labelled_amsl_and_shifted_by_its_altitude() {
    let svg = profile("t", &hill(), &crossing(), 10.0, Datum::Origin(812.0)).unwrap();
    let labels: Vec<String> = texts(&svg).into_iter().map(|t| t.1).collect();
    assert!(
        labels.iter().any(|l| l == "altitude AMSL (m)"),
        "{labels:?}"
    );
    assert!(labels
        .iter()
        .any(|l| l.contains("local z + mission.origin.alt_m (812 m)")));
    let ticks: Vec<f64> = y_ticks(&svg).iter().map(|t| t.parse().unwrap()).collect();
    let (lo, hi) = ticks
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), &t| (a.min(t), b.max(t)));
    assert!(
        (812.0..900.0).contains(&lo) && hi > 1200.0,
        "AMSL ticks {ticks:?}"
    );
    let px = y_pixel(&svg, 812.0 + 450.0);
    let level = |t: &&str| {
        let ys: Vec<f64> = (attr(t, "points").unwrap_or("").split_whitespace())
            .map(|xy| xy.split_once(',').unwrap().1.parse().unwrap())
            .collect();
        ys.len() > 2 && ys.iter().all(|y| (y - px).abs() < 1.5)
    };
    assert!(
        tags(&svg, "polyline").iter().any(level),
        "no path drawn at z + 812 = 1262 m"
    );
}

#[test]
fn a_profile_without_an_origin_says_local_z_and_never_amsl() {
    let svg = profile("t", &hill(), &crossing(), 10.0, Datum::Local).unwrap();
    assert!(texts(&svg).iter().any(|t| t.1 == "local z (m)"));
    assert!(!svg.contains("AMSL"));
}

fn assert_distinct(ticks: &[String]) {
    assert!(ticks.len() >= 2, "at least two y ticks: {ticks:?}");
    let mut seen = std::collections::BTreeSet::new();
    for t in ticks {
        assert!(seen.insert(t), "duplicate y tick label {t} in {ticks:?}");
    }
}

#[test]
fn a_flat_series_gets_distinct_y_tick_labels_around_its_value() {
    let flat = vec![(
        "a".to_string(),
        (0..20).map(|i| (i as f64, 1250.5)).collect(),
    )];
    let ticks = y_ticks(&lines("t", "iteration", "cost", &flat).unwrap());
    assert_distinct(&ticks);
    let v: Vec<f64> = ticks.iter().map(|t| t.parse().unwrap()).collect();
    assert!(
        v.iter().any(|&t| t < 1250.5) && v.iter().any(|&t| t > 1250.5),
        "{v:?}"
    );
}

#[test]
fn a_flat_convergence_curve_gets_distinct_y_tick_labels_and_says_why_it_is_flat() {
    let svg = convergence("t", "pso", &[1395.9; 40], Some(&POLISHED)).unwrap();
    assert_distinct(&y_ticks(&svg));
    let why = "flat: the optimizer never improved on its initial best 1395.9: its initial population held the route seed";
    assert!(
        texts(&svg).iter().any(|t| t.1 == why),
        "no note on the flat curve"
    );
    let falling = convergence("t", "pso", &paper_like(), Some(&POLISHED)).unwrap();
    assert!(!falling.contains("flat:"));
}

/// A penalty-dominated start (10⁶ for 5 iterations), then 1500 → 1395.9; polish returned 1250.5.
fn paper_like() -> Vec<f64> {
    let mut c = vec![1.0e6; 5];
    c.extend((0..195).map(|i| 1395.9 + 104.1 * (-(i as f64) / 20.0).exp()));
    c
}

const POLISHED: Returned = Returned {
    stage: "polish",
    cost: 1250.5,
    length_m: 1250.5,
    seeded: true,
};

#[test]
fn the_convergence_plot_marks_the_returned_polished_path_at_its_cost() {
    let svg = convergence("t", "pso", &paper_like(), Some(&POLISHED)).unwrap();
    let label = "returned path (polish): cost 1250.5, length 1250.5 m";
    assert!(texts(&svg).iter().any(|t| t.1 == label), "no marker label");
    let dots = tags(&svg, "circle");
    assert_eq!(dots.len(), 1, "one dot at the last iteration");
    let (cy, px) = (num(dots[0], "cy"), y_pixel(&svg, 1250.5));
    assert!(
        (cy - px).abs() < 1.5,
        "the dot is at {cy} px, 1250.5 at {px} px"
    );
    let axis = (texts(&svg).into_iter())
        .filter(|t| attr(t.0, "text-anchor") == Some("middle") && t.1.parse::<f64>().is_ok())
        .map(|t| num(t.0, "y"))
        .fold(0.0, f64::max);
    assert!(
        cy < axis,
        "the dot ({cy} px) lies above the x tick labels ({axis} px)"
    );
}

#[test]
fn a_penalty_dominated_start_is_clipped_and_the_plot_says_so() {
    let svg = convergence("t", "pso", &paper_like(), Some(&POLISHED)).unwrap();
    let ticks: Vec<f64> = y_ticks(&svg).iter().map(|t| t.parse().unwrap()).collect();
    assert!(
        ticks.iter().all(|&t| t <= 2.0 * 1250.5),
        "y axis flattened by 1e6: {ticks:?}"
    );
    assert!(
        ticks.iter().any(|&t| t >= 1480.0),
        "the feasible start (1500) is cut: {ticks:?}"
    );
    let note = (texts(&svg).into_iter()).find(|t| t.1.starts_with("y axis clipped at "));
    let note = note.expect("a clipping note").1;
    assert!(note.contains("iterations 0–4 (up to 1.000e6)"), "{note}");
}

#[test]
fn a_curve_within_three_times_its_best_is_not_clipped() {
    let falling: Vec<f64> = (0..100).map(|i| 1500.0 - i as f64).collect();
    let svg = convergence("t", "pso", &falling, None).unwrap();
    assert!(!svg.contains("clipped"));
    let ticks: Vec<f64> = y_ticks(&svg).iter().map(|t| t.parse().unwrap()).collect();
    assert!(
        ticks.iter().any(|&t| t >= 1480.0),
        "the start is in range: {ticks:?}"
    );
}
