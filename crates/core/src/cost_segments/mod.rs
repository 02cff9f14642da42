//! `cost.collision = "segments"`: the terrain and zone terms charged on the segments between the
//! curve samples instead of at the samples alone, so that no candidate is cheap by slipping between
//! them (the paper's sampled model lets strong optimizers dip into peaks between two samples).
//!
//! The sampled curve is taken as the polyline start → samples → goal. For each of its segments:
//! - **terrain**: the exact largest and smallest of `h(p) − p.z` along the segment on the bilinear fast
//!   field. Along a straight line a bilinear cell is a quadratic in the line parameter, so the segment
//!   is cut where it crosses grid lines and each piece's extremum is found in closed form (three
//!   height queries per piece fix its quadratic). A segment is skipped without that walk when the
//!   field's global slope bound already proves it clear of the clearance floor and the AGL ceiling.
//! - **zones**: a zone's signed depth ([`crate::airspace::Zone::depth`], a minimum of 1-Lipschitz
//!   distances) is 1-Lipschitz, so the segment is bisected until its Lipschitz bound proves it clear,
//!   or the bound is within [`ZONE_TOLERANCE_M`] of the deepest point found.
//!
//! A segment violates once per kind (below the floor, above the ceiling, inside a zone) and adds its
//! deepest penetration, as a violating sample does in the sampled model. On the first and last segment
//! the penetration is measured above that of the mission's end point (validated on the exact terrain,
//! so what the fast field shows there is its own error).
//!
//! Imports: geom, terrain, airspace only.

use crate::airspace::Airspace;
use crate::geom::{dist, lerp};
use crate::terrain::{Grid, Terrain};

/// How the terrain and zone terms see a candidate path.
#[derive(
    Clone,
    Copy,
    Debug,
    Default,
    PartialEq,
    Eq,
    Hash,
    serde::Serialize,
    serde::Deserialize,
    utoipa::ToSchema,
)]
#[serde(rename_all = "snake_case")]
pub enum Collision {
    /// At the curve samples only (the paper's model).
    #[default]
    Samples,
    /// Along the segments between samples (the true penetration of the sampled polyline).
    Segments,
}

/// Zone penetrations are found to within this many metres.
pub const ZONE_TOLERANCE_M: f64 = 1e-3;
/// Deepest bisection of one segment against one zone.
const ZONE_MAX_DEPTH: u32 = 40;

/// What the segment terms need of a problem.
#[derive(Clone, Copy, Debug)]
pub struct SegmentModel {
    /// An upper bound of the field's slope anywhere ([`field_slope`]).
    pub slope: f64,
    /// Required clearance above the field (m).
    pub clearance: f64,
    /// Highest allowed height above the field (m).
    pub ceiling: Option<f64>,
    /// Zone margin (m).
    pub zone_margin: f64,
}

/// Violation counts and summed depths of the terrain and zone terms.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Charges {
    /// Terrain violations (below the floor or above the ceiling).
    pub terrain_count: u32,
    /// Their summed depth (m).
    pub terrain_depth: f64,
    /// Zone violations.
    pub zone_count: u32,
    /// Their summed depth (m).
    pub zone_depth: f64,
}

/// An upper bound of the slope of `field` anywhere (its per-cell bilinear bound, maximised): computed
/// once per problem.
pub fn field_slope(field: &Grid) -> f64 {
    let e = field.extent();
    field.slope_bound(0.0, 0.0, e.x, e.y)
}

impl From<Charges> for (u32, f64, u32, f64) {
    fn from(c: Charges) -> Self {
        (c.terrain_count, c.terrain_depth, c.zone_count, c.zone_depth)
    }
}

impl SegmentModel {
    /// The model for a field with slope bound `slope`, the clearance and ceiling above it and the zone
    /// margin (m).
    pub fn new(slope: f64, clearance: f64, ceiling: Option<f64>, zone_margin: f64) -> Self {
        Self {
            slope,
            clearance,
            ceiling,
            zone_margin,
        }
    }

    /// The charges of the polyline `start → samples → goal`.
    pub fn charge(
        &self,
        field: &Grid,
        airspace: &Airspace,
        start: [f64; 3],
        samples: impl Iterator<Item = [f64; 3]>,
        goal: [f64; 3],
    ) -> Charges {
        let mut c = Charges::default();
        let mut pts = samples.chain(std::iter::once(goal)).peekable();
        let mut a = start;
        let mut first = true;
        while let Some(b) = pts.next() {
            let last = pts.peek().is_none();
            self.charge_segment(field, airspace, a, b, (first, last), &mut c);
            (a, first) = (b, false);
        }
        c
    }

    fn charge_segment(
        &self,
        field: &Grid,
        airspace: &Airspace,
        a: [f64; 3],
        b: [f64; 3],
        ends: (bool, bool),
        c: &mut Charges,
    ) {
        // What the mission's own end points show of a kind is not charged to the segment.
        let base = |fa: f64, fb: f64| {
            let mut base: f64 = 0.0;
            if ends.0 {
                base = base.max(fa);
            }
            if ends.1 {
                base = base.max(fb);
            }
            base
        };
        let add = |count: &mut u32, depth: &mut f64, excess: f64| {
            if excess > 0.0 {
                *count += 1;
                *depth += excess;
            }
        };
        let (ga, gb) = (gap(field, a), gap(field, b));
        let (lo, hi) = self.gap_range(field, a, b, ga, gb);
        let below = |g: f64| g + self.clearance;
        let floor = base(below(ga), below(gb));
        add(
            &mut c.terrain_count,
            &mut c.terrain_depth,
            below(hi) - floor,
        );
        if let Some(top) = self.ceiling {
            let above = |g: f64| -g - top;
            let roof = base(above(ga), above(gb));
            add(&mut c.terrain_count, &mut c.terrain_depth, above(lo) - roof);
        }
        for z in &airspace.zones {
            let (da, db) = (z.depth(a, self.zone_margin), z.depth(b, self.zone_margin));
            let deepest = max_depth(&|p| z.depth(p, self.zone_margin), a, b, da, db, 0);
            add(&mut c.zone_count, &mut c.zone_depth, deepest - base(da, db));
        }
    }

    /// The smallest and largest of `h − z` along `a → b`, given its values at the ends; the exact walk
    /// is skipped when the slope bound shows that neither the floor nor the ceiling can be reached.
    fn gap_range(&self, field: &Grid, a: [f64; 3], b: [f64; 3], ga: f64, gb: f64) -> (f64, f64) {
        let k = self.slope * (b[0] - a[0]).hypot(b[1] - a[1]) + (b[2] - a[2]).abs();
        let (lo_bound, hi_bound) = ((ga + gb - k) / 2.0, (ga + gb + k) / 2.0);
        let floor_clear = hi_bound + self.clearance <= 0.0;
        let roof_clear = self.ceiling.is_none_or(|top| -lo_bound - top <= 0.0);
        if floor_clear && roof_clear {
            return (ga.min(gb), ga.max(gb));
        }
        gap_range_exact(field, a, b)
    }
}

/// `h(p) − p.z` on the field.
#[inline]
fn gap(field: &Grid, p: [f64; 3]) -> f64 {
    field.height(p[0], p[1]) - p[2]
}

/// The exact smallest and largest of `h − z` along `a → b` on the bilinear field.
pub fn gap_range_exact(field: &Grid, a: [f64; 3], b: [f64; 3]) -> (f64, f64) {
    let at = |t: f64| gap(field, lerp(&a, &b, t));
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut t0 = 0.0;
    let mut g0 = at(0.0);
    for t1 in breakpoints(field, a, b) {
        if t1 <= t0 {
            continue;
        }
        let (gm, g1) = (at(0.5 * (t0 + t1)), at(t1));
        let (l, h) = quadratic_range(g0, gm, g1);
        (lo, hi) = (lo.min(l), hi.max(h));
        (t0, g0) = (t1, g1);
    }
    (lo, hi)
}

/// The range over `s ∈ [0, 1]` of the quadratic through `(0, f0)`, `(½, fm)`, `(1, f1)`.
fn quadratic_range(f0: f64, fm: f64, f1: f64) -> (f64, f64) {
    let c = 2.0 * (f0 + f1 - 2.0 * fm);
    let b = f1 - f0 - c;
    let (mut lo, mut hi) = (f0.min(f1), f0.max(f1));
    if c != 0.0 {
        let s = -b / (2.0 * c);
        if s > 0.0 && s < 1.0 {
            let v = f0 + b * s + c * s * s;
            (lo, hi) = (lo.min(v), hi.max(v));
        }
    }
    (lo, hi)
}

/// The parameters in `(0, 1]` where `a → b` crosses a grid line (x or y, clamp edges included), in
/// increasing order, ending with 1.
fn breakpoints(field: &Grid, a: [f64; 3], b: [f64; 3]) -> impl Iterator<Item = f64> {
    let inv = 1.0 / field.cell();
    let xs = Crossings::new(a[0] * inv, b[0] * inv, (field.cols() - 1) as f64);
    let ys = Crossings::new(a[1] * inv, b[1] * inv, (field.rows() - 1) as f64);
    Merge {
        a: xs.peekable(),
        b: ys.peekable(),
    }
    .chain(std::iter::once(1.0))
}

/// The parameters in `(0, 1)` where `u0 + t (u1 − u0)` crosses one of the integers `0..=max`, in
/// increasing `t`.
struct Crossings {
    u0: f64,
    u1: f64,
    max: f64,
    inv_du: f64,
    next: f64,
    step: f64,
}

impl Crossings {
    fn new(u0: f64, u1: f64, max: f64) -> Self {
        let du = u1 - u0;
        let (next, step) = if du > 0.0 {
            ((u0.floor() + 1.0).max(0.0), 1.0)
        } else {
            ((u0.ceil() - 1.0).min(max), -1.0)
        };
        Self {
            u0,
            u1,
            max,
            inv_du: if du != 0.0 { 1.0 / du } else { 0.0 },
            next,
            step,
        }
    }
}

impl Iterator for Crossings {
    type Item = f64;
    fn next(&mut self) -> Option<f64> {
        let k = self.next;
        let ahead = if self.step > 0.0 {
            k < self.u1 && k <= self.max
        } else {
            k > self.u1 && k >= 0.0
        };
        if self.inv_du == 0.0 || !ahead {
            return None;
        }
        self.next += self.step;
        Some((k - self.u0) * self.inv_du)
    }
}

/// Two increasing sequences merged.
struct Merge<A: Iterator<Item = f64>, B: Iterator<Item = f64>> {
    a: std::iter::Peekable<A>,
    b: std::iter::Peekable<B>,
}

impl<A: Iterator<Item = f64>, B: Iterator<Item = f64>> Iterator for Merge<A, B> {
    type Item = f64;
    fn next(&mut self) -> Option<f64> {
        match (self.a.peek(), self.b.peek()) {
            (Some(x), Some(y)) if x <= y => self.a.next(),
            (Some(_), Some(_)) => self.b.next(),
            (Some(_), None) => self.a.next(),
            (None, _) => self.b.next(),
        }
    }
}

/// The largest of the 1-Lipschitz `f` along `a → b` (values `fa`, `fb` at the ends), to within
/// [`ZONE_TOLERANCE_M`]; any value it returns was attained. Segments it proves negative return their
/// end values.
fn max_depth(
    f: &dyn Fn([f64; 3]) -> f64,
    a: [f64; 3],
    b: [f64; 3],
    fa: f64,
    fb: f64,
    level: u32,
) -> f64 {
    let found = fa.max(fb);
    let bound = (fa + fb + dist(&a, &b)) / 2.0;
    if bound <= 0.0 || bound - found <= ZONE_TOLERANCE_M || level >= ZONE_MAX_DEPTH {
        return found;
    }
    let m = lerp(&a, &b, 0.5);
    let fm = f(m);
    let left = max_depth(f, a, m, fa, fm, level + 1);
    left.max(max_depth(f, m, b, fm, fb, level + 1))
}

#[cfg(test)]
mod tests;
