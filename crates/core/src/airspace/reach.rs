//! How far a zone or a ring stays from an axis-aligned box (the terrain's `[0, X] × [0, Y]`): the
//! request parser refuses a zone, field or exclusion that lies wholly outside the terrain, where it
//! would otherwise be silently ignored or misread.
//!
//! Boxes are `[min x, max x, min y, max y]`, as [`super::Zone::polygon_box`] gives them.

use super::{edges, polygon_signed_distance, Shape, Zone, P2};

/// Distance from `p` to the closed box `b` (0 inside or on it).
pub fn box_distance(p: P2, b: [f64; 4]) -> f64 {
    let dx = (b[0] - p[0]).max(p[0] - b[1]).max(0.0);
    let dy = (b[2] - p[1]).max(p[1] - b[3]).max(0.0);
    dx.hypot(dy)
}

/// True when the closed segment `a–b` meets the closed box `bx` (Liang–Barsky clipping).
fn segment_meets_box(a: P2, b: P2, bx: [f64; 4]) -> bool {
    let d = [b[0] - a[0], b[1] - a[1]];
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [
        (-d[0], a[0] - bx[0]),
        (d[0], bx[1] - a[0]),
        (-d[1], a[1] - bx[2]),
        (d[1], bx[3] - a[1]),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return false;
            }
        } else if p < 0.0 {
            t0 = t0.max(q / p);
        } else {
            t1 = t1.min(q / p);
        }
    }
    t0 <= t1
}

/// The distance between the polygon `v` (its boundary and inside) and the closed box `b`: 0 when
/// they meet. Between two disjoint polygons the distance is reached at a vertex of one and an edge
/// of the other, so the vertices' distances to the box and the box corners' distances to the ring
/// cover every case.
pub fn polygon_box_gap(v: &[P2], b: [f64; 4]) -> f64 {
    if edges(v).any(|(p, q)| segment_meets_box(p, q, b)) {
        return 0.0;
    }
    let corners = [[b[0], b[2]], [b[1], b[2]], [b[1], b[3]], [b[0], b[3]]];
    let to_ring = corners
        .iter()
        .map(|c| polygon_signed_distance(*c, v))
        .fold(f64::INFINITY, f64::min);
    if to_ring <= 0.0 {
        return 0.0; // the box lies inside the polygon
    }
    let to_box = v
        .iter()
        .map(|p| box_distance(*p, b))
        .fold(f64::INFINITY, f64::min);
    to_ring.min(to_box)
}

impl Zone {
    /// How far the zone's widened shape stays from the closed box `b` (m); ≤ 0 when it reaches the
    /// box (touching included).
    pub fn gap_to_box(&self, b: [f64; 4]) -> f64 {
        let gap = match &self.shape {
            Shape::Disc { center, radius } => box_distance(*center, b) - radius,
            Shape::Polygon { vertices } => polygon_box_gap(vertices, b),
        };
        gap - self.buffer
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const BOX: [f64; 4] = [0.0, 100.0, 0.0, 50.0];

    fn square(x0: f64, y0: f64, s: f64) -> Vec<P2> {
        vec![[x0, y0], [x0 + s, y0], [x0 + s, y0 + s], [x0, y0 + s]]
    }

    #[test]
    fn a_polygon_inside_across_around_or_beside_the_box_has_the_gap_of_its_nearest_part() {
        assert_eq!(polygon_box_gap(&square(10.0, 10.0, 5.0), BOX), 0.0);
        assert_eq!(polygon_box_gap(&square(95.0, 45.0, 20.0), BOX), 0.0);
        assert_eq!(polygon_box_gap(&square(-10.0, -10.0, 200.0), BOX), 0.0);
        // a thin sliver across the box with no vertex in it and no corner inside it
        let sliver = vec![[-10.0, 20.0], [110.0, 20.0], [110.0, 21.0], [-10.0, 21.0]];
        assert_eq!(polygon_box_gap(&sliver, BOX), 0.0);
        assert!((polygon_box_gap(&square(103.0, 54.0, 5.0), BOX) - 5.0).abs() < 1e-12);
        // a triangle whose nearest point to the box is on an edge, not a vertex
        let tri = vec![[90.0, 70.0], [130.0, 30.0], [130.0, 70.0]];
        // the corner (100, 50) to the edge x + y = 160, at its foot (105, 55)
        let want = 10.0 / 2.0_f64.sqrt();
        assert!((polygon_box_gap(&tri, BOX) - want).abs() < 1e-9, "{want}");
    }

    #[test]
    fn a_zone_reaches_the_box_when_its_radius_or_buffer_does() {
        let disc = |c: P2, r: f64, buffer: f64| Zone {
            name: None,
            shape: Shape::Disc {
                center: c,
                radius: r,
            },
            buffer,
            floor: f64::NEG_INFINITY,
            ceiling: f64::INFINITY,
        };
        assert!((disc([-20.0, 25.0], 5.0, 0.0).gap_to_box(BOX) - 15.0).abs() < 1e-12);
        assert!(disc([-20.0, 25.0], 20.0, 0.0).gap_to_box(BOX) <= 0.0);
        assert!(disc([-20.0, 25.0], 5.0, 15.0).gap_to_box(BOX) <= 0.0);
        let poly = Zone {
            shape: Shape::Polygon {
                vertices: square(103.0, 54.0, 5.0),
            },
            ..disc([0.0, 0.0], 1.0, 4.0)
        };
        assert!((poly.gap_to_box(BOX) - 1.0).abs() < 1e-12);
    }
}
