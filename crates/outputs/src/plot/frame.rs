//! What every figure shares: a header above the chart (title, legend, notes), so that no legend or
//! note ever covers data, and axis ranges that stay readable for flat or penalty-dominated curves.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// The drawing area of one SVG figure.
pub(super) type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;

pub(super) fn err<E: std::fmt::Display>(e: E) -> String {
    e.to_string()
}

/// How a legend entry is drawn.
#[derive(Clone, Copy)]
pub(super) enum Swatch {
    Line,
    Dashed,
    Dot,
    Square,
    Band,
    /// An empty box: an area left unshaded.
    Outline,
}

/// One legend entry.
pub(super) struct Entry {
    pub name: String,
    pub color: RGBAColor,
    pub swatch: Swatch,
}

impl Entry {
    pub fn new(name: impl Into<String>, color: RGBAColor, swatch: Swatch) -> Self {
        Entry {
            name: name.into(),
            color,
            swatch,
        }
    }
}

const TITLE_PX: i32 = 32;
const ROW_PX: i32 = 20;
const FONT_PX: i32 = 13;
const SWATCH_PX: i32 = 24;

/// A generous width estimate of `s` in a sans-serif font of `px` pixels (SVG cannot measure text).
fn text_width(s: &str, px: i32) -> i32 {
    (s.chars().count() as f64 * px as f64 * 0.5).ceil() as i32
}

/// Places the entries left to right in rows no wider than `width`: each entry's `(x, row)`.
fn layout(entries: &[Entry], width: i32) -> Vec<(i32, i32)> {
    let (mut x, mut row) = (0, 0);
    entries
        .iter()
        .map(|e| {
            let w = SWATCH_PX + 6 + text_width(&e.name, FONT_PX) + 18;
            if x > 0 && x + w > width {
                (x, row) = (0, row + 1);
            }
            let at = (x, row);
            x += w;
            at
        })
        .collect()
}

fn swatch(area: &Area, e: &Entry, x: i32, y: i32) -> Result<(), String> {
    let (c, mid) = (e.color, x + SWATCH_PX / 2);
    match e.swatch {
        Swatch::Line => area.draw(&PathElement::new(
            vec![(x, y), (x + SWATCH_PX, y)],
            c.stroke_width(2),
        )),
        Swatch::Dashed => (0..3).try_for_each(|k| {
            let x0 = x + k * 9;
            area.draw(&PathElement::new(
                vec![(x0, y), (x0 + 5, y)],
                c.stroke_width(2),
            ))
        }),
        Swatch::Dot => area.draw(&Circle::new((mid, y), 5, c.filled())),
        Swatch::Square => area.draw(&Rectangle::new(
            [(mid - 5, y - 5), (mid + 5, y + 5)],
            c.filled(),
        )),
        Swatch::Band => area.draw(&Rectangle::new(
            [(x, y - 5), (x + SWATCH_PX, y + 5)],
            c.filled(),
        )),
        Swatch::Outline => area.draw(&Rectangle::new(
            [(x, y - 5), (x + SWATCH_PX, y + 5)],
            c.stroke_width(1),
        )),
    }
    .map_err(err)
}

/// Draws `title`, then the legend in a framed box, then one line per note across the top of `root`,
/// and returns the area below them for the chart.
pub(super) fn header<'a>(
    root: &Area<'a>,
    title: &str,
    legend: &[Entry],
    notes: &[String],
) -> Result<Area<'a>, String> {
    let width = root.dim_in_pixel().0 as i32;
    let centre = Pos::new(HPos::Center, VPos::Top);
    let big = ("sans-serif", 20).into_font().color(&BLACK).pos(centre);
    root.draw_text(title, &big, (width / 2, 8)).map_err(err)?;
    let at = layout(legend, width - 40);
    let rows = at.last().map_or(0, |a| a.1 + 1);
    let small = ("sans-serif", FONT_PX)
        .into_font()
        .color(&BLACK)
        .pos(Pos::new(HPos::Left, VPos::Center));
    let top = TITLE_PX;
    if rows > 0 {
        let right = legend
            .iter()
            .zip(&at)
            .map(|(e, a)| 20 + a.0 + SWATCH_PX + 6 + text_width(&e.name, FONT_PX) + 8)
            .max()
            .unwrap_or(0);
        let frame = [(14, top), (right.min(width - 6), top + rows * ROW_PX + 6)];
        root.draw(&Rectangle::new(frame, BLACK.mix(0.5).stroke_width(1)))
            .map_err(err)?;
        for (e, (x, row)) in legend.iter().zip(&at) {
            let y = top + 3 + row * ROW_PX + ROW_PX / 2;
            swatch(root, e, 20 + x, y)?;
            root.draw_text(&e.name, &small, (20 + x + SWATCH_PX + 6, y))
                .map_err(err)?;
        }
    }
    let mut y = top + rows * ROW_PX + if rows > 0 { 12 } else { 0 };
    for n in notes {
        y += ROW_PX / 2;
        root.draw_text(n, &small, (20, y)).map_err(err)?;
        y += ROW_PX / 2;
    }
    Ok(root.split_vertically(y + 4).1)
}

/// A tick label: whole numbers without decimals, others with at most six (trailing zeros dropped).
pub(super) fn tick(v: &f64) -> String {
    if (v - v.round()).abs() < 1e-9 * v.abs().max(1.0) {
        return format!("{:.0}", v.round() + 0.0);
    }
    let s = format!("{v:.6}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// The range of the finite values padded by 5 %; a flat set gets ±1 % of its magnitude (at least ±1)
/// so that its tick labels differ; no finite value gives `0..1`.
pub(super) fn span(vals: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = vals
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let flat = hi - lo <= 1e-9 * hi.abs().max(1.0);
    let pad = if flat {
        (hi.abs() * 0.01).max(1.0)
    } else {
        (hi - lo) * 0.05
    };
    (lo - pad, hi + pad)
}

/// Where the top of a best-cost curve's y axis goes when penalties dominate its start. `lo` is the
/// lowest cost (of the curve, or `floor` — the returned path's — when lower). When the curve climbs
/// above 3 × `lo` (costs are lengths plus penalties, so that far above the best is penalties), the
/// axis stops at `lo + 3 × (median − lo)`, kept between 1.2 × and 2 × `lo`. `None` otherwise, or when
/// costs are not positive.
pub(super) fn clip_cap(curve: &[f64], floor: Option<f64>) -> Option<f64> {
    let mut v: Vec<f64> = curve.iter().copied().filter(|c| c.is_finite()).collect();
    v.sort_by(f64::total_cmp);
    let (first, top) = (*v.first()?, *v.last()?);
    let lo = floor.map_or(first, |f| f.min(first));
    if !(lo > 0.0 && top > 3.0 * lo) {
        return None;
    }
    let median = v[v.len() / 2];
    Some((lo + 3.0 * (median - lo)).clamp(1.2 * lo, 2.0 * lo))
}
