//! The field as a validated polygon with holes (exclusions), and the one query the swath generator
//! needs: the chords of the field on a line `v = const` of a rotated frame.
//!
//! Rings are simple (no self-intersection), non-degenerate, with exclusions strictly inside the outer
//! ring and disjoint from each other. A closing vertex equal to the first (GeoJSON) is dropped.

mod frame;
mod ring;
mod spans;
#[cfg(test)]
mod tests;

pub use frame::{crossings, edge_quad, Frame};
pub use ring::signed_area2;
pub use ring::{inside_ring, PolygonError, Ring, P2};
pub use spans::{meet, subtract, total, union, Span};

use crate::airspace::Zone;
use ring::{clean_ring, err, rings_touch};

/// A field: an outer ring and exclusions (holes), all simple, counter-clockwise outer.
#[derive(Clone, Debug, PartialEq)]
pub struct Region {
    outer: Vec<P2>,
    holes: Vec<Vec<P2>>,
    /// The zones as given (what a leg must not enter).
    zones: Vec<Zone>,
    /// The zones widened by the standoff (what the lines keep out of).
    keep_out: Vec<Zone>,
    /// Every zone widened by the standoff, also those far from the field (what the spray bands
    /// keep off: a band may reach beyond the field's border).
    keep_off: Vec<Zone>,
}

impl Region {
    /// Validates a field and its exclusions.
    pub fn new(outer: Vec<P2>, holes: Vec<Vec<P2>>) -> Result<Self, PolygonError> {
        let mut outer = clean_ring(Ring::Outer, outer)?;
        if signed_area2(&outer) < 0.0 {
            outer.reverse();
        }
        let mut clean: Vec<Vec<P2>> = Vec::with_capacity(holes.len());
        for (k, h) in holes.into_iter().enumerate() {
            let h = clean_ring(Ring::Hole(k), h)?;
            if let Some(i) = h.iter().position(|p| !inside_ring(&outer, *p)) {
                return Err(err(
                    Ring::Hole(k),
                    Some(i),
                    "exclusion vertex lies outside the field",
                ));
            }
            if rings_touch(&outer, &h) {
                return Err(err(
                    Ring::Hole(k),
                    None,
                    "exclusion touches the field's boundary",
                ));
            }
            for (j, o) in clean.iter().enumerate() {
                if rings_touch(o, &h) || inside_ring(o, h[0]) || inside_ring(&h, o[0]) {
                    return Err(err(
                        Ring::Hole(k),
                        None,
                        format!("exclusion overlaps exclusion {j}"),
                    ));
                }
            }
            clean.push(h);
        }
        Ok(Self {
            outer,
            holes: clean,
            zones: Vec::new(),
            keep_out: Vec::new(),
            keep_off: Vec::new(),
        })
    }
    /// The region with no-fly zones taken out (see the module doc): lines keep `standoff_m` (≥ 0)
    /// from each zone's widened shape. Only zones whose widened shape comes near the field cut it;
    /// the spray bands keep off every zone ([`crate::coverage::keepoff`]).
    pub fn with_keep_out(mut self, zones: &[Zone], standoff_m: f64) -> Self {
        let near = |z: &Zone| {
            let mut probe = z.clone();
            probe.buffer += standoff_m;
            box_near(&self.outer, &probe)
        };
        let widen = |z: &Zone| Zone {
            buffer: z.buffer + standoff_m,
            ..z.clone()
        };
        self.zones = zones.iter().filter(|z| near(z)).cloned().collect();
        self.keep_out = self.zones.iter().map(widen).collect();
        self.keep_off = zones.iter().map(widen).collect();
        self
    }
    /// The zones that cut the field (as given, without the standoff).
    pub fn zones(&self) -> &[Zone] {
        &self.zones
    }
    /// The outer ring (counter-clockwise).
    pub fn outer(&self) -> &[P2] {
        &self.outer
    }
    /// The exclusions.
    pub fn holes(&self) -> &[Vec<P2>] {
        &self.holes
    }
    /// Area of the field minus the exclusions (m²).
    pub fn area(&self) -> f64 {
        (signed_area2(&self.outer).abs()
            - self
                .holes
                .iter()
                .map(|h| signed_area2(h).abs())
                .sum::<f64>())
            / 2.0
    }
    /// True when `p` is in the field and not in an exclusion.
    pub fn contains(&self, p: P2) -> bool {
        inside_ring(&self.outer, p) && !self.holes.iter().any(|h| inside_ring(h, p))
    }
    /// Every ring, outer first.
    pub fn rings(&self) -> impl Iterator<Item = &[P2]> {
        std::iter::once(self.outer.as_slice()).chain(self.holes.iter().map(|h| h.as_slice()))
    }
}

/// True when `z` reaches into the ring `r`'s bounding box (a cheap, conservative filter).
fn box_near(r: &[P2], z: &Zone) -> bool {
    let (lo, hi) = r.iter().fold(
        ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]),
        |(lo, hi), p| {
            (
                [lo[0].min(p[0]), lo[1].min(p[1])],
                [hi[0].max(p[0]), hi[1].max(p[1])],
            )
        },
    );
    let c = [0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])];
    // the zone's depth is 1-Lipschitz: a zone whose depth at the box centre is below minus half the
    // diagonal cannot reach the box
    let half_diag = 0.5 * (hi[0] - lo[0]).hypot(hi[1] - lo[1]);
    z.depth_xy(c) > -half_diag
}
