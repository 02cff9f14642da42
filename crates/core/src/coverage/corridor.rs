//! Corridor scans: coverage of a strip `width_m` wide along a polyline (a hedge, a canal, a
//! pipeline) by lines parallel to it, as QGroundControl's Corridor Scan lays them out.
//!
//! **Outline.** The corridor is the polyline offset by `± width_m / 2` with mitred joints and flat
//! ends ([`outline`]): a simple polygon, the field of the coverage (its area, exclusions, zones and
//! metrics are the field's).
//!
//! **Lines.** As QGroundControl's Corridor Scan counts them: `⌈width_m / s⌉` lines for the spacing
//! `s = w·(1 − overlap)` (a survey's side overlap), each standing for one strip `s` wide, so every
//! point of the corridor is under the overlap asked for; centred on the line (QGC starts at one
//! edge, which can put its last line outside the strip). Each is the polyline offset with mitred joints
//! ([`offset_line`]), from the corridor's flat start to its flat end. A line is sprayed where its
//! band keeps off every exclusion and zone ([`super::keepoff`], taken segment by segment in the
//! segment's own frame); the gaps become crossings (detours where they would enter a zone).
//!
//! **Order.** `boustrophedon` or `snake` over the offsets ([`super::swath::order`]), each line flown
//! opposite to the previous; of the four ways to fly it the one with the shortest entry from
//! `start` and exit to `end` is taken, as for a field.
//!
//! **Coverage** is measured on the bands of the spray legs ([`super::metrics::measure_bands`]). At a
//! bend a line's band leaves a small wedge on its outer side (`(w/2)²·tan(θ/2)` per side for a bend
//! of θ) that the next line's band may or may not reach; the metrics report what is left.

use super::keepoff::KeepOff;
use super::polygon::{subtract, Frame, Region, P2};
use super::swath::{join_in_order, offsets, order, overshoot, Leg};
use super::{assembled, cost_of, metrics, Layout, NoLayout, Params};

/// Largest change of direction at a vertex of the corridor's line (°).
pub const MAX_BEND_DEG: f64 = 120.0;
/// Shortest segment of the corridor's line (m).
pub const MIN_SEGMENT_M: f64 = 1.0;

/// A validated corridor: its centre polyline and width.
#[derive(Clone, Debug, PartialEq)]
pub struct Corridor {
    line: Vec<P2>,
    width_m: f64,
}

/// Why a corridor is refused: the vertex (None: the line as a whole) and what is wrong.
#[derive(Clone, Debug, PartialEq)]
pub struct CorridorError {
    /// Index of the offending vertex.
    pub vertex: Option<usize>,
    /// What is wrong, with the numbers.
    pub detail: String,
}

fn err(vertex: Option<usize>, detail: String) -> CorridorError {
    CorridorError { vertex, detail }
}

fn sub(a: P2, b: P2) -> P2 {
    [a[0] - b[0], a[1] - b[1]]
}

/// The unit left normal of `a → b`.
fn normal(a: P2, b: P2) -> P2 {
    let d = sub(b, a);
    let n = d[0].hypot(d[1]);
    [-d[1] / n, d[0] / n]
}

impl Corridor {
    /// Checks the line (at least two finite vertices, segments of at least [`MIN_SEGMENT_M`],
    /// bends of at most [`MAX_BEND_DEG`]) and the width (> 0).
    pub fn new(line: Vec<P2>, width_m: f64) -> Result<Self, CorridorError> {
        if line.len() < 2 {
            return Err(err(
                None,
                format!(
                    "a corridor's line needs at least 2 vertices, got {}",
                    line.len()
                ),
            ));
        }
        if let Some(i) = line
            .iter()
            .position(|p| !(p[0].is_finite() && p[1].is_finite()))
        {
            return Err(err(Some(i), "the vertex is not a finite point".into()));
        }
        for i in 1..line.len() {
            let d = sub(line[i], line[i - 1]);
            if d[0].hypot(d[1]) < MIN_SEGMENT_M {
                return Err(err(Some(i), format!("the vertex is {:.3} m from the one before; segments of a corridor's line must be at least {MIN_SEGMENT_M} m", d[0].hypot(d[1]))));
            }
        }
        for i in 1..line.len() - 1 {
            let (a, b) = (normal(line[i - 1], line[i]), normal(line[i], line[i + 1]));
            let bend = (a[0] * b[1] - a[1] * b[0])
                .atan2(a[0] * b[0] + a[1] * b[1])
                .to_degrees();
            if bend.abs() > MAX_BEND_DEG {
                return Err(err(Some(i), format!("the line turns by {:.1}° here; a corridor bends by at most {MAX_BEND_DEG}°", bend.abs())));
            }
        }
        if !(width_m.is_finite() && width_m > 0.0) {
            return Err(err(None, format!("width_m = {width_m} must be above 0")));
        }
        Ok(Corridor { line, width_m })
    }

    /// The centre polyline.
    pub fn line(&self) -> &[P2] {
        &self.line
    }

    /// The width (m).
    pub fn width_m(&self) -> f64 {
        self.width_m
    }
}

/// The polyline offset by `o` to its left (negative: right), with mitred joints: each vertex moved
/// along the bisector of its two normals by `o / cos(θ/2)`.
pub fn offset_line(line: &[P2], o: f64) -> Vec<P2> {
    let n = line.len();
    (0..n)
        .map(|i| {
            let (before, after) = (i.saturating_sub(1), i.min(n - 2));
            let a = normal(line[before], line[before + 1]);
            let b = normal(line[after], line[after + 1]);
            let k = o / (1.0 + a[0] * b[0] + a[1] * b[1]);
            [
                line[i][0] + k * (a[0] + b[0]),
                line[i][1] + k * (a[1] + b[1]),
            ]
        })
        .collect()
}

/// The corridor's outline: its left edge forwards, then its right edge backwards (flat ends).
pub fn outline(c: &Corridor) -> Vec<P2> {
    let mut ring = offset_line(&c.line, c.width_m / 2.0);
    ring.extend(offset_line(&c.line, -c.width_m / 2.0).into_iter().rev());
    ring
}

/// The spray pieces of the line at offset `o`, forwards: each segment's band cut where it would
/// meet an exclusion or a zone (`cells[i]`: segment `i`'s frame and keep-off).
fn pieces(c: &Corridor, cells: &[(Frame, KeepOff)], o: f64, hw: f64) -> Vec<(P2, P2)> {
    let pts = offset_line(&c.line, o);
    let mut out = Vec::new();
    for (i, (frame, keep)) in cells.iter().enumerate() {
        let (a, b) = (frame.to_frame(pts[i]), frame.to_frame(pts[i + 1]));
        let v = (a[1] + b[1]) / 2.0;
        let kept = subtract(&[(a[0], b[0])], &keep.shadows(v, hw));
        out.extend(
            kept.into_iter()
                .filter(|(u0, u1)| u1 - u0 > 1e-6)
                .map(|(u0, u1)| (frame.to_local(u0, v), frame.to_local(u1, v))),
        );
    }
    out
}

/// Lays out the corridor `c` over `region` (its [`outline`] with exclusions and keep-out zones),
/// entered from `start` and left towards `end`. `p.angle_deg` and `p.headland_m` are not used.
pub fn layout(
    c: &Corridor,
    region: &Region,
    p: &Params,
    start: P2,
    end: P2,
) -> Result<Layout, NoLayout> {
    let w = p.swath_width_m;
    let cells: Vec<(Frame, KeepOff)> = (c.line.windows(2))
        .map(|s| {
            let f = region.rotated((s[1][1] - s[0][1]).atan2(s[1][0] - s[0][0]));
            let k = KeepOff::of(&f, w, p.exclusion_buffer_m);
            (f, k)
        })
        .collect();
    let (half, spacing) = (c.width_m / 2.0, w * (1.0 - p.overlap));
    let lines: Vec<Vec<(P2, P2)>> = offsets(-half, half, spacing, spacing)
        .into_iter()
        .map(|o| pieces(c, &cells, o, w / 2.0))
        .filter(|l| !l.is_empty())
        .collect();
    if lines.is_empty() {
        return Err(NoLayout {
            detail:
                "no line of the corridor can be sprayed: every band meets an exclusion or a zone"
                    .into(),
        });
    }
    let frame = region.rotated(0.0);
    let base = order(lines.len(), p.pattern);
    let rev: Vec<usize> = base.iter().rev().copied().collect();
    let mut best: Option<(f64, Vec<Leg>)> = None;
    for o in [&base, &rev] {
        for fwd in [true, false] {
            let legs = join_in_order(&frame, o, fwd, |i| lines[i].clone());
            let legs = overshoot(&frame, legs, p.turnaround_m, p.within);
            let cost = cost_of(&legs, p, start, end);
            if best.as_ref().is_none_or(|b| cost < b.0 - 1e-9) {
                best = Some((cost, legs));
            }
        }
    }
    let (cost_m, legs) = best.expect("four candidates");
    let cover = metrics::measure_bands(region, &legs, w);
    let s = &c.line;
    let angle = (s[1][1] - s[0][1])
        .atan2(s[1][0] - s[0][0])
        .to_degrees()
        .rem_euclid(180.0);
    Ok(assembled(
        region,
        (angle, 1),
        Vec::new(),
        legs,
        cost_m,
        cover,
    ))
}

#[cfg(test)]
mod tests;
