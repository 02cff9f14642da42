//! No-fly zones (numeric core: no serde, no HTTP). A zone is a horizontal shape — a disc or a simple
//! polygon, widened by a buffer — extruded over a closed height band `[floor, ceiling]` (±∞ when
//! absent). A point **violates** a zone when it lies strictly inside the widened shape horizontally
//! and within the band vertically.
//!
//! - [`Zone::depth_xy`]: how far a point is inside the widened shape (> 0 strictly inside; the
//!   negated distance outside). It is 1-Lipschitz, which [`walls`] relies on.
//! - [`Zone::first_hit`] ([`segment`]): the analytic segment check — the parameters where the
//!   segment is strictly inside the shape form open intervals (a quadratic for a disc; edge crossings,
//!   strips and end discs for a polygon), intersected with the closed interval where the segment is in
//!   the band. No sampling.
//! - [`Airspace::first_violation`]: the first violation along a polyline.
//! - [`walls::walled_off`]: a proof that full-height zones separate start from goal.
//! - [`reach`]: how far a zone or ring stays from the terrain's box (a zone wholly outside is refused).

pub mod reach;
pub mod segment;
#[cfg(test)]
mod tests;
pub mod walls;

/// A horizontal point `[x, y]` (m, local frame).
pub type P2 = [f64; 2];

/// The horizontal shape of a zone, before the buffer.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// A disc.
    Disc {
        /// Centre.
        center: P2,
        /// Radius (m, > 0).
        radius: f64,
    },
    /// A simple polygon (at least 3 vertices, no self-intersection; either orientation; the closing
    /// edge is implied).
    Polygon {
        /// Vertices in order.
        vertices: Vec<P2>,
    },
}

/// One no-fly zone.
#[derive(Clone, Debug, PartialEq)]
pub struct Zone {
    /// Optional name (for reports).
    pub name: Option<String>,
    /// Horizontal shape.
    pub shape: Shape,
    /// Horizontal widening (m, ≥ 0).
    pub buffer: f64,
    /// Lowest height of the band (m; −∞: from the ground).
    pub floor: f64,
    /// Highest height of the band (m; +∞: unlimited).
    pub ceiling: f64,
}

/// The first point of a polyline found inside a zone.
#[derive(Clone, Debug, PartialEq)]
pub struct ZoneHit {
    /// Index of the zone.
    pub zone: usize,
    /// Index of the segment (from vertex `segment` to `segment + 1`).
    pub segment: usize,
    /// A point of that segment strictly inside the zone.
    pub position: [f64; 3],
}

/// All no-fly zones of a request.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Airspace {
    /// The zones, in request order.
    pub zones: Vec<Zone>,
}

fn sub(a: P2, b: P2) -> P2 {
    [a[0] - b[0], a[1] - b[1]]
}
fn dot(a: P2, b: P2) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}
fn cross(a: P2, b: P2) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}
fn norm(a: P2) -> f64 {
    // not `hypot`: a libm call 5× the cost, for overflow safety metres do not need
    dot(a, a).sqrt()
}

/// Distance from `p` to the segment `a–b`.
pub fn dist_to_segment(p: P2, a: P2, b: P2) -> f64 {
    dist2_to_segment(p, a, b).sqrt()
}

/// Squared distance from `p` to the segment `a–b`.
fn dist2_to_segment(p: P2, a: P2, b: P2) -> f64 {
    let (d, w) = (sub(b, a), sub(p, a));
    let l2 = dot(d, d);
    let t = if l2 > 0.0 {
        (dot(w, d) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let e = sub(p, [a[0] + t * d[0], a[1] + t * d[1]]);
    dot(e, e)
}

/// The edges `(v[i], v[i+1])` of a closed polygon.
pub fn edges(v: &[P2]) -> impl Iterator<Item = (P2, P2)> + '_ {
    (0..v.len()).map(move |i| (v[i], v[(i + 1) % v.len()]))
}

/// Crossing-number test; points on the boundary may go either way (callers test the boundary first).
fn crossing_inside(p: P2, v: &[P2]) -> bool {
    let mut inside = false;
    for (a, b) in edges(v) {
        if (a[1] > p[1]) != (b[1] > p[1]) {
            let x = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
            if p[0] < x {
                inside = !inside;
            }
        }
    }
    inside
}

/// Signed distance to a polygon's boundary: negative inside, positive outside, 0 on it.
pub fn polygon_signed_distance(p: P2, v: &[P2]) -> f64 {
    let d = edges(v)
        .map(|(a, b)| dist2_to_segment(p, a, b))
        .fold(f64::INFINITY, f64::min)
        .sqrt();
    if d > 0.0 && crossing_inside(p, v) {
        -d
    } else {
        d
    }
}

impl Zone {
    /// How far `p` is inside the widened shape horizontally (m): positive strictly inside, zero on
    /// its boundary, minus the distance to it outside.
    pub fn depth_xy(&self, p: P2) -> f64 {
        match &self.shape {
            Shape::Disc { center, radius } => radius + self.buffer - norm(sub(p, *center)),
            Shape::Polygon { vertices } => self.buffer - polygon_signed_distance(p, vertices),
        }
    }

    /// True when `p` violates the zone.
    pub fn contains(&self, p: [f64; 3]) -> bool {
        self.in_band(p[2]) && self.depth_xy([p[0], p[1]]) > 0.0
    }

    /// True when height `z` is in the closed band `[floor, ceiling]`.
    pub fn in_band(&self, z: f64) -> bool {
        z >= self.floor && z <= self.ceiling
    }

    /// How deep `p` is inside the zone grown by `margin` in every direction (> 0: inside), as the
    /// smallest of the horizontal and the two vertical depths: the cheapest way out. Used by the cost.
    ///
    /// The hot path of the cost (every curve sample × every zone): the height band is tested first
    /// (a sample over the ceiling or under the floor needs no horizontal distance), then a
    /// polygon's bounding box (a sample beyond it grown by buffer + margin is outside); only a
    /// sample near the zone pays for the distance. Outside, the value is negative but not always
    /// minus the distance.
    pub fn depth(&self, p: [f64; 3], margin: f64) -> f64 {
        self.depth_in_box(p, margin, self.polygon_box())
    }

    /// A polygon's vertex box `[min x, max x, min y, max y]` (`None` for a disc), for
    /// [`Zone::depth_in_box`].
    pub fn polygon_box(&self) -> Option<[f64; 4]> {
        let Shape::Polygon { vertices } = &self.shape else {
            return None;
        };
        let mut b = [
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ];
        for v in vertices {
            b = [
                b[0].min(v[0]),
                b[1].max(v[0]),
                b[2].min(v[1]),
                b[3].max(v[1]),
            ];
        }
        Some(b)
    }

    /// [`Zone::depth`] with the polygon's box `bbox` ([`Zone::polygon_box`]) computed once by the
    /// caller. The same value bit for bit: rounding is monotone, so `min_v (v.x − p.x)` is
    /// `min_v v.x − p.x` exactly, and likewise for the other three sides.
    #[inline]
    pub fn depth_in_box(&self, p: [f64; 3], margin: f64, bbox: Option<[f64; 4]>) -> f64 {
        let vertical = (p[2] - self.floor).min(self.ceiling - p[2]) + margin;
        if vertical <= 0.0 {
            return vertical;
        }
        if let Some(b) = bbox {
            // beyond the vertices' box grown by buffer + margin the polygon is farther than that
            let gap = [b[0] - p[0], p[0] - b[1], b[2] - p[1], p[1] - b[3]];
            let out = gap.iter().fold(f64::NEG_INFINITY, |a, &g| a.max(g)) - self.buffer - margin;
            if out > 0.0 {
                return -out;
            }
        }
        (self.depth_xy([p[0], p[1]]) + margin).min(vertical)
    }

    /// True when the zone spans every height of a box `[0, top]`: then nothing can fly over or under it.
    pub fn full_height(&self, top: f64) -> bool {
        self.floor <= 0.0 && self.ceiling >= top
    }

    /// A label for messages: `zone 2 "house"` or `zone 2`.
    pub fn label(&self, index: usize) -> String {
        match &self.name {
            Some(n) => format!("no-fly zone {index} \"{n}\""),
            None => format!("no-fly zone {index}"),
        }
    }
}

impl Airspace {
    /// True when there are no zones.
    pub fn is_empty(&self) -> bool {
        self.zones.is_empty()
    }

    /// The first zone `p` violates.
    pub fn zone_containing(&self, p: [f64; 3]) -> Option<usize> {
        self.zones.iter().position(|z| z.contains(p))
    }

    /// The first violation along the polyline `pts`: the earliest segment that enters a zone and, on
    /// it, the zone entered first.
    pub fn first_violation(&self, pts: &[[f64; 3]]) -> Option<ZoneHit> {
        if let Some(zone) = pts.first().and_then(|p| self.zone_containing(*p)) {
            return Some(ZoneHit {
                zone,
                segment: 0,
                position: pts[0],
            });
        }
        for (i, w) in pts.windows(2).enumerate() {
            let best = self
                .zones
                .iter()
                .enumerate()
                .filter_map(|(k, z)| z.first_hit(w[0], w[1]).map(|h| (k, h)))
                .min_by(|a, b| a.1.entry.total_cmp(&b.1.entry));
            if let Some((zone, h)) = best {
                return Some(ZoneHit {
                    zone,
                    segment: i,
                    position: crate::geom::lerp(&w[0], &w[1], h.inside),
                });
            }
        }
        None
    }
}
