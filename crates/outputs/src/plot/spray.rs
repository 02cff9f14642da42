//! A spraying job in the top view: a prescription's zones shaded by rate (a sequential ramp, light
//! = low, dark = high, semi-transparent under everything else; the default-rate area unshaded), and
//! each sortie's flight in its own colour, in turn from a fixed colour-blind-safe palette: its spray
//! lines solid and thick, the rest of it (transit, approach, turn) dashed and thin.

use super::frame::{err, tick, Entry, Swatch};
use super::overlay::{Chart, P2};
use plotters::prelude::*;
use uavplan_core::coverage::polygon::signed_area2;
use uavplan_core::coverage::prescription::{Polygon as ZonePolygon, Prescription};
use uavplan_core::terrain::Extent;

/// The sortie colours in turn: sortie k is drawn in `TURNS[(k − 1) % 7]`. Okabe and Ito's
/// colour-blind-safe palette without its yellow, too light on white.
pub const TURNS: [RGBColor; 7] = [
    RGBColor(213, 94, 0),    // vermillion
    RGBColor(0, 114, 178),   // blue
    RGBColor(0, 158, 115),   // bluish green
    RGBColor(230, 159, 0),   // orange
    RGBColor(86, 180, 233),  // sky blue
    RGBColor(204, 121, 167), // reddish purple
    RGBColor(0, 0, 0),       // black
];

/// Opacity of a zone's shade: the contours show through it.
pub const SHADE_OPACITY: f64 = 0.5;
/// The ramp's ends: the lowest rate and the highest (ColorBrewer's Purples).
const LIGHT: [f64; 3] = [203.0, 201.0, 226.0];
const DARK: [f64; 3] = [84.0, 39.0, 143.0];
/// Spray lines are drawn this wide (px), the rest of a sortie thinner and dashed.
const SPRAY_PX: u32 = 3;
const REST_PX: u32 = 2;

/// The shade of class `k` of `n` (the job's distinct rates, lowest first): evenly from light to
/// dark, so that close rates still differ; one class is dark.
pub fn shade(k: usize, n: usize) -> RGBColor {
    let t = match n {
        0 | 1 => 1.0,
        _ => k.min(n - 1) as f64 / (n - 1) as f64,
    };
    let c = |i: usize| (LIGHT[i] + t * (DARK[i] - LIGHT[i])).round() as u8;
    RGBColor(c(0), c(1), c(2))
}

/// The distinct rates of the zones of `rx`, lowest first: the classes of [`shade`].
pub fn classes(rx: &Prescription) -> Vec<f64> {
    let mut rates: Vec<f64> = rx.zones.iter().map(|z| z.rate_l_ha).collect();
    rates.sort_by(f64::total_cmp);
    rates.dedup();
    rates
}

/// The shade of `rate` among `classes`.
fn shade_of(rate: f64, classes: &[f64]) -> RGBAColor {
    let k = classes.iter().position(|c| *c == rate).unwrap_or(0);
    shade(k, classes.len()).mix(SHADE_OPACITY)
}

/// The colour of sortie `k` (0-based).
pub fn turn(k: usize) -> RGBColor {
    TURNS[k % TURNS.len()]
}

/// One sortie's flight as horizontal polylines: its spray lines and what lies between them.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SortieLines {
    /// Its spray segments.
    pub spray: Vec<Vec<P2>>,
    /// Its transit, approach and turn segments.
    pub rest: Vec<Vec<P2>>,
}

impl SortieLines {
    /// Waypoints `from..=to` of `path` cut at the spray ranges `spray` (waypoint ranges `a..=b`,
    /// in flight order; the parts of them outside `from..=to` are left out).
    pub fn cut(path: &[[f64; 3]], (from, to): (usize, usize), spray: &[(usize, usize)]) -> Self {
        let to = to.min(path.len().saturating_sub(1));
        let piece = |a: usize, b: usize| path[a..=b].iter().map(|p| [p[0], p[1]]).collect();
        let mut out = Self::default();
        let mut at = from;
        for &(a, b) in spray {
            let (a, b) = (a.max(from), b.min(to));
            if a >= b || a < at {
                continue;
            }
            if a > at {
                out.rest.push(piece(at, a));
            }
            out.spray.push(piece(a, b));
            at = b;
        }
        if to > at {
            out.rest.push(piece(at, to));
        }
        out
    }
}

/// Legend entries of a prescription: one per rate, lowest first, and the unshaded default.
pub(super) fn rate_legend(rx: &Prescription) -> Vec<Entry> {
    let rates = classes(rx);
    let mut out: Vec<Entry> = (rates.iter())
        .map(|r| {
            let name = format!("prescription {} L/ha", tick(r));
            Entry::new(name, shade_of(*r, &rates), Swatch::Band)
        })
        .collect();
    let d = tick(&rx.default_rate_l_ha);
    let name = format!("outside the zones: {d} L/ha (unshaded)");
    out.push(Entry::new(name, BLACK.mix(0.5), Swatch::Outline));
    out
}

/// Legend entries of `n` sorties and of how their lines are drawn.
pub(super) fn sortie_legend(n: usize) -> Vec<Entry> {
    let grey = RGBColor(90, 90, 90).to_rgba();
    let mut out: Vec<Entry> = (0..n)
        .map(|k| Entry::new(format!("sortie {}", k + 1), turn(k).to_rgba(), Swatch::Line))
        .collect();
    out.push(Entry::new("spray line (solid)", grey, Swatch::Line));
    out.push(Entry::new(
        "transit, approach, turn (dashed)",
        grey,
        Swatch::Dashed,
    ));
    out
}

/// Each zone of `rx` shaded by its rate, clipped to the terrain's extent `e`.
pub(super) fn draw_rates(chart: &mut Chart, rx: &Prescription, e: &Extent) -> Result<(), String> {
    let rates = classes(rx);
    for z in &rx.zones {
        let fill = shade_of(z.rate_l_ha, &rates).filled();
        let rings = z.polygons.iter().map(|p| clip(&keyhole(p), e));
        let shapes = rings.filter(|r| r.len() >= 3).map(|r| {
            let pts: Vec<(f64, f64)> = r.iter().map(|p| (p[0], p[1])).collect();
            Polygon::new(pts, fill)
        });
        chart.draw_series(shapes).map_err(err)?;
    }
    Ok(())
}

/// Each sortie in its turn colour: spray lines solid and thick, the rest dashed.
pub(super) fn draw_sorties(chart: &mut Chart, sorties: &[SortieLines]) -> Result<(), String> {
    let xy = |l: &Vec<P2>| l.iter().map(|p| (p[0], p[1])).collect::<Vec<_>>();
    for (k, s) in sorties.iter().enumerate() {
        let c = turn(k);
        for l in &s.rest {
            let style = c.stroke_width(REST_PX);
            chart
                .draw_series(DashedLineSeries::new(xy(l), 6, 4, style))
                .map_err(err)?;
        }
        let lines = (s.spray.iter()).map(|l| PathElement::new(xy(l), c.stroke_width(SPRAY_PX)));
        chart.draw_series(lines).map_err(err)?;
    }
    Ok(())
}

/// A polygon with holes as one ring (SVG polygons have none): the outer ring, then each hole
/// reached and left along the same bridge from the outer ring's first vertex and run the other way
/// round, so that under the nonzero fill rule its inside winds 0 and stays unfilled.
pub(super) fn keyhole(poly: &ZonePolygon) -> Vec<P2> {
    let Some(outer) = poly.first().filter(|r| !r.is_empty()) else {
        return Vec::new();
    };
    let turning = signed_area2(outer).signum();
    let mut out = outer.clone();
    out.push(outer[0]);
    for hole in poly[1..].iter().filter(|h| !h.is_empty()) {
        let mut h = hole.clone();
        if signed_area2(&h).signum() == turning {
            h.reverse();
        }
        out.extend(h.iter().chain(h.first()).copied());
        out.push(outer[0]);
    }
    out
}

/// Ring `r` clipped to the rectangle `[0, e.x] × [0, e.y]` (Sutherland–Hodgman).
pub(super) fn clip(r: &[P2], e: &Extent) -> Vec<P2> {
    let sides: [(usize, f64, f64); 4] =
        [(0, 0.0, 1.0), (0, e.x, -1.0), (1, 0.0, 1.0), (1, e.y, -1.0)];
    let mut ring = r.to_vec();
    for (axis, at, keep) in sides {
        let inside = |p: &P2| (p[axis] - at) * keep >= 0.0;
        let mut out = Vec::with_capacity(ring.len() + 4);
        for i in 0..ring.len() {
            let (a, b) = (ring[(i + ring.len() - 1) % ring.len()], ring[i]);
            if inside(&b) != inside(&a) {
                let t = (at - a[axis]) / (b[axis] - a[axis]);
                out.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
            }
            if inside(&b) {
                out.push(b);
            }
        }
        ring = out;
    }
    ring
}
