//! The spraying job's top view read back from its SVG text: zones shaded by rate, sorties in turn
//! colours, their legend entries.

use super::tests::{attr, crossing, hill, tags, texts};
use super::*;
use uavplan_core::coverage::prescription::{Prescription, RateZone};
use uavplan_core::terrain::Terrain as _;

/// `c` as the SVG writes it.
fn hex(c: RGBColor) -> String {
    format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
}

fn square(x0: f64, y0: f64, x1: f64, y1: f64) -> Vec<[f64; 2]> {
    vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1]]
}

/// West at 10 L/ha, east at 40 L/ha with a hole, 0 outside.
fn two_rates() -> std::sync::Arc<Prescription> {
    let zone = |polygons, rate_l_ha| RateZone {
        polygons,
        rate_l_ha,
    };
    let east = vec![
        square(500.0, 100.0, 900.0, 900.0),
        square(600.0, 400.0, 700.0, 500.0),
    ];
    std::sync::Arc::new(Prescription {
        zones: vec![
            zone(vec![vec![square(100.0, 100.0, 500.0, 900.0)]], 10.0),
            zone(vec![east], 40.0),
        ],
        default_rate_l_ha: 0.0,
    })
}

fn labels(svg: &str) -> Vec<String> {
    texts(svg).into_iter().map(|t| t.1).collect()
}

fn assert_legend(svg: &str, names: &[&str]) {
    let l = labels(svg);
    for name in names {
        assert!(
            l.iter().any(|t| t == name),
            "no legend entry {name:?} in {l:?}"
        );
    }
}

#[test]
fn prescription_zones_are_shaded_light_to_dark_by_rate_and_the_legend_gives_each_shade_s_rate() {
    let o = Overlay {
        rates: Some(two_rates()),
        ..Overlay::default()
    };
    let svg = top_view_with("t", &hill(), &crossing(), &o).unwrap();
    let fills: Vec<(&str, &str)> = (tags(&svg, "polygon").iter())
        .map(|t| (attr(t, "fill").unwrap(), attr(t, "opacity").unwrap()))
        .collect();
    let (low, high) = (shade(0, 2), shade(1, 2));
    let want = vec![(hex(low), "0.5"), (hex(high), "0.5")];
    let got: Vec<(String, &str)> = fills.iter().map(|f| (f.0.to_string(), f.1)).collect();
    assert_eq!(got, want, "one shade per zone, in zone order");
    let lightness = |c: RGBColor| c.0 as u32 + c.1 as u32 + c.2 as u32;
    assert!(
        lightness(low) > lightness(high) + 150,
        "{low:?} vs {high:?}"
    );
    assert_legend(
        &svg,
        &[
            "prescription 10 L/ha",
            "prescription 40 L/ha",
            "outside the zones: 0 L/ha (unshaded)",
        ],
    );
    for c in [low, high] {
        let swatch =
            |t: &&&str| attr(t, "fill") == Some(&hex(c)) && attr(t, "opacity") == Some("0.5");
        assert_eq!(
            tags(&svg, "rect").iter().filter(swatch).count(),
            1,
            "legend swatch of {c:?}"
        );
    }
}

/// Winding number of the closed ring `r` around `p`.
fn winding(r: &[[f64; 2]], p: [f64; 2]) -> i32 {
    let mut w = 0;
    for i in 0..r.len() {
        let (a, b) = (r[i], r[(i + 1) % r.len()]);
        let side = (b[0] - a[0]) * (p[1] - a[1]) - (p[0] - a[0]) * (b[1] - a[1]);
        if a[1] <= p[1] && b[1] > p[1] && side > 0.0 {
            w += 1;
        } else if a[1] > p[1] && b[1] <= p[1] && side < 0.0 {
            w -= 1;
        }
    }
    w
}

#[test]
fn a_zone_s_hole_stays_unfilled_and_a_zone_past_the_terrain_is_shaded_only_over_it() {
    let rx = two_rates();
    let ring = spray::keyhole(&rx.zones[1].polygons[0]);
    assert_ne!(winding(&ring, [550.0, 450.0]), 0, "beside the hole: filled");
    assert_eq!(
        winding(&ring, [650.0, 450.0]),
        0,
        "inside the hole: unfilled"
    );
    let mut same_way = rx.zones[1].polygons[0].clone();
    same_way[1].reverse();
    let ring = spray::keyhole(&same_way);
    assert_eq!(
        winding(&ring, [650.0, 450.0]),
        0,
        "a hole given either way round"
    );
    let e = hill().extent();
    let past = spray::clip(&square(-100.0, 200.0, 1200.0, 400.0), &e);
    let xs = past.iter().map(|p| p[0]);
    let (lo, hi) = xs.fold((f64::MAX, f64::MIN), |(a, b), x| (a.min(x), b.max(x)));
    assert_eq!((lo, hi), (0.0, 1000.0), "{past:?}");
}

/// Named paths, as the top view takes them.
type Paths = Vec<(String, Vec<[f64; 3]>)>;

/// A path of 31 waypoints flown in three sorties (0–10, 10–20, 20–30), spraying 2–5 and 7–9, then
/// 12–18, then 20–25.
fn three_sorties() -> (Paths, Overlay) {
    let p: Vec<[f64; 3]> = (0..=30)
        .map(|i| {
            [
                100.0 + 25.0 * i as f64,
                300.0 + 10.0 * (i % 7) as f64,
                450.0,
            ]
        })
        .collect();
    let spray = [(2, 5), (7, 9), (12, 18), (20, 25)];
    let sorties = [(0, 10), (10, 20), (20, 30)]
        .map(|s| SortieLines::cut(&p, s, &spray))
        .to_vec();
    let o = Overlay {
        sorties,
        ..Overlay::default()
    };
    (vec![("pso (900.0 m)".to_string(), p)], o)
}

#[test]
fn a_sortie_is_cut_into_its_spray_lines_and_the_flight_between_them() {
    let (paths, o) = three_sorties();
    let xs = |ls: &Vec<Vec<[f64; 2]>>| -> Vec<(f64, f64)> {
        ls.iter().map(|l| (l[0][0], l[l.len() - 1][0])).collect()
    };
    let x = |i: usize| paths[0].1[i][0];
    let first = &o.sorties[0];
    assert_eq!(xs(&first.spray), vec![(x(2), x(5)), (x(7), x(9))]);
    assert_eq!(
        xs(&first.rest),
        vec![(x(0), x(2)), (x(5), x(7)), (x(9), x(10))]
    );
    assert_eq!(xs(&o.sorties[2].spray), vec![(x(20), x(25))]);
    assert_eq!(xs(&o.sorties[2].rest), vec![(x(25), x(30))]);
}

#[test]
fn each_sortie_is_drawn_in_its_own_turn_colour_with_solid_spray_lines_and_a_legend_entry() {
    let (paths, o) = three_sorties();
    let svg = top_view_with("t", &hill(), &paths, &o).unwrap();
    let lines = tags(&svg, "polyline");
    let count = |c: RGBColor, w: &str| {
        let hit =
            |t: &&&str| attr(t, "stroke") == Some(&hex(c)) && attr(t, "stroke-width") == Some(w);
        lines.iter().filter(hit).count()
    };
    let colours: Vec<RGBColor> = (0..3).map(turn).collect();
    let distinct: std::collections::BTreeSet<String> = colours.iter().map(|c| hex(*c)).collect();
    assert_eq!(distinct.len(), 3, "three sorties, three colours");
    for (k, spray) in [2, 1, 1].into_iter().enumerate() {
        assert_eq!(
            count(colours[k], "3"),
            spray,
            "sortie {}'s spray lines",
            k + 1
        );
        assert!(
            count(colours[k], "2") > 2,
            "sortie {}'s dashed transits",
            k + 1
        );
    }
    let own = Palette99::pick(0).rgb();
    let own = RGBColor(own.0, own.1, own.2);
    assert_eq!(
        count(own, "2"),
        0,
        "the path is not drawn in its own colour under the sorties"
    );
    assert_legend(
        &svg,
        &[
            "sortie 1",
            "sortie 2",
            "sortie 3",
            "spray line (solid)",
            "transit, approach, turn (dashed)",
        ],
    );
    assert!(!labels(&svg).iter().any(|t| t == "sortie 4"));
}

#[test]
fn a_coverage_plan_without_sorties_or_prescription_has_no_shades_and_no_sortie_colours() {
    let field = vec![square(200.0, 200.0, 800.0, 800.0)];
    let spray = vec![vec![[250.0, 300.0], [750.0, 300.0]]];
    let o = Overlay {
        field,
        spray,
        ..Overlay::default()
    };
    let svg = top_view_with("t", &hill(), &crossing(), &o).unwrap();
    assert!(tags(&svg, "polygon").is_empty());
    assert!(!labels(&svg)
        .iter()
        .any(|t| t.starts_with("sortie") || t.contains("L/ha")));
    let lines = tags(&svg, "polyline");
    assert!(
        lines.iter().any(|t| attr(t, "stroke") == Some("#22B422")),
        "spray lines in the spray colour"
    );
    // black (the seventh) is also the axes' colour
    let turns: Vec<String> = TURNS[..6].iter().map(|c| hex(*c)).collect();
    assert!(!lines
        .iter()
        .any(|t| turns.iter().any(|c| attr(t, "stroke") == Some(c))));
}
