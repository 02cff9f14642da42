//! No-fly zones in the exports: each zone's widened horizontal shape as a polygon, and QGroundControl's
//! `geoFence` (exclusion polygons and circles).
//!
//! - [`outline`]: the shape a zone forbids, `buffer_m` applied. A cylinder is a polygon of
//!   [`DISC_VERTICES`] vertices on the widened circle; a polygon is offset outwards by the buffer
//!   (round corners at convex vertices, [`DISC_VERTICES`] per full turn; mitred reflex vertices).
//!   The vertices lie on the exact widened boundary, so the outline is inside the zone: the verified
//!   path, which keeps out of the zone, never crosses it. A buffer wider than a concave notch or a
//!   thin part of the polygon can make the mitred offset fold over itself there (a true offset would
//!   fill the notch); the exports do not repair that.
//! - [`geofence`]: QGroundControl's fence is two-dimensional (each polygon or circle is a column
//!   from the ground up), so a zone goes into it only when that column cannot contradict the plan:
//!   a zone spanning every height of the terrain box, or a zone with a floor or ceiling whose
//!   horizontal shape the exported path never enters. A zone the path overflies or underflies is
//!   left out (the route names it in `X-Uavplan-Fence-Omitted`): as a column it would make the
//!   autopilot stop a verified path.

use crate::airspace::{Airspace, Shape, Zone, P2};
use crate::coverage::polygon::signed_area2;
use crate::geo::Georef;
use crate::geom::P3;
use serde_json::{json, Value};
use std::f64::consts::TAU;

/// Vertices of a cylinder's outline (and of a full turn of a buffered polygon's round corners).
pub const DISC_VERTICES: usize = 64;

/// The widened horizontal shape of `z` as a ring (counter-clockwise, first vertex not repeated).
pub fn outline(z: &Zone) -> Vec<P2> {
    match &z.shape {
        Shape::Disc { center, radius } => (0..DISC_VERTICES)
            .map(|k| {
                let a = TAU * k as f64 / DISC_VERTICES as f64;
                let r = radius + z.buffer;
                [center[0] + r * a.cos(), center[1] + r * a.sin()]
            })
            .collect(),
        Shape::Polygon { vertices } => {
            let mut v = vertices.clone();
            if signed_area2(&v) < 0.0 {
                v.reverse();
            }
            if z.buffer > 0.0 {
                offset(&v, z.buffer)
            } else {
                v
            }
        }
    }
}

/// The outward unit normal of the counter-clockwise edge `a → b`.
fn normal(a: P2, b: P2) -> P2 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let l = dx.hypot(dy).max(1e-300);
    [dy / l, -dx / l]
}

/// The counter-clockwise ring `v` offset outwards by `b`.
fn offset(v: &[P2], b: f64) -> Vec<P2> {
    let n = v.len();
    let mut out = Vec::with_capacity(n * 4);
    for i in 0..n {
        let (p, c, q) = (v[(i + n - 1) % n], v[i], v[(i + 1) % n]);
        let (n1, n2) = (normal(p, c), normal(c, q));
        let cross = n1[0] * n2[1] - n1[1] * n2[0];
        let dot = n1[0] * n2[0] + n1[1] * n2[1];
        let at = |d: P2| [c[0] + b * d[0], c[1] + b * d[1]];
        if cross > 1e-12 {
            // convex: an arc from n1 to n2 around the vertex
            let sweep = cross.atan2(dot);
            let steps = (sweep / (TAU / DISC_VERTICES as f64)).ceil().max(1.0) as usize;
            let a1 = n1[1].atan2(n1[0]);
            out.extend((0..=steps).map(|k| {
                let a = a1 + sweep * k as f64 / steps as f64;
                at([a.cos(), a.sin()])
            }));
        } else if cross < -1e-12 && 1.0 + dot > 1e-6 {
            // reflex: where the two offset edges meet
            let s = 1.0 / (1.0 + dot);
            out.push(at([(n1[0] + n2[0]) * s, (n1[1] + n2[1]) * s]));
        } else if dot > 0.0 {
            out.push(at(n1));
        } else {
            out.push(at(n1));
            out.push(at(n2));
        }
    }
    out
}

/// True when QGroundControl's fence column over `z` cannot contradict `path`: the zone spans every
/// height of the box `[0, top]`, or the path never enters its widened horizontal shape.
pub fn fits_the_fence(z: &Zone, top: f64, path: &[P3]) -> bool {
    if z.full_height(top) {
        return true;
    }
    let column = Zone {
        floor: f64::NEG_INFINITY,
        ceiling: f64::INFINITY,
        ..z.clone()
    };
    !path.first().is_some_and(|p| column.contains(*p))
        && path
            .windows(2)
            .all(|w| column.first_hit(w[0], w[1]).is_none())
}

/// A `[lat, lon]` pair as QGroundControl's JsonHelper stores a coordinate without altitude.
fn lat_lon(o: &dyn Georef, p: P2) -> Value {
    let (lat, lon, _) = o.to_wgs84([p[0], p[1], 0.0]);
    json!([lat, lon])
}

/// QGroundControl's `geoFence` section (version 2: exclusion polygons and circles, each version 1)
/// for the zones [`fits_the_fence`] admits, and the indices of the zones left out.
pub fn geofence(o: &dyn Georef, airspace: &Airspace, top: f64, path: &[P3]) -> (Value, Vec<usize>) {
    let (mut polygons, mut circles, mut omitted) = (Vec::new(), Vec::new(), Vec::new());
    for (i, z) in airspace.zones.iter().enumerate() {
        if !fits_the_fence(z, top, path) {
            omitted.push(i);
            continue;
        }
        match &z.shape {
            Shape::Disc { center, radius } => circles.push(json!({
                "version": 1, "inclusion": false,
                "circle": {"center": lat_lon(o, *center), "radius": radius + z.buffer}
            })),
            Shape::Polygon { .. } => {
                let ring: Vec<Value> = outline(z).into_iter().map(|p| lat_lon(o, p)).collect();
                polygons.push(json!({"version": 1, "inclusion": false, "polygon": ring}));
            }
        }
    }
    let fence = json!({"version": 2, "polygons": polygons, "circles": circles});
    (fence, omitted)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::airspace::polygon_signed_distance;

    fn zone(shape: Shape, buffer: f64, floor: f64, ceiling: f64) -> Zone {
        Zone {
            name: None,
            shape,
            buffer,
            floor,
            ceiling,
        }
    }

    fn l_shape() -> Shape {
        // clockwise on purpose, with one reflex vertex at (10, 10)
        Shape::Polygon {
            vertices: vec![
                [0.0, 0.0],
                [0.0, 20.0],
                [10.0, 20.0],
                [10.0, 10.0],
                [20.0, 10.0],
                [20.0, 0.0],
            ],
        }
    }

    #[test]
    fn a_buffered_outline_lies_on_the_widened_boundary_and_turns_counter_clockwise() {
        let z = zone(l_shape(), 3.0, f64::NEG_INFINITY, f64::INFINITY);
        let ring = outline(&z);
        assert!(signed_area2(&ring) > 0.0);
        let Shape::Polygon { vertices } = &z.shape else {
            unreachable!()
        };
        for p in &ring {
            let d = polygon_signed_distance(*p, vertices);
            assert!((d - 3.0).abs() < 1e-9, "{p:?} is {d} m from the polygon");
        }
        // the exact offset of this L: area + perimeter·b + the five quarter discs of its convex
        // corners − the b × b square where the edge strips overlap at its reflex corner
        let exact = 300.0 + 80.0 * 3.0 + 1.25 * std::f64::consts::PI * 9.0 - 9.0;
        let got = signed_area2(&ring) / 2.0;
        assert!((got - exact).abs() / exact < 2e-3, "{got} vs {exact}");
    }

    #[test]
    fn a_cylinder_outline_has_disc_vertices_on_the_widened_circle() {
        let z = zone(
            Shape::Disc {
                center: [5.0, -2.0],
                radius: 8.0,
            },
            2.0,
            f64::NEG_INFINITY,
            f64::INFINITY,
        );
        let ring = outline(&z);
        assert_eq!(ring.len(), DISC_VERTICES);
        assert!(ring
            .iter()
            .all(|p| ((p[0] - 5.0).hypot(p[1] + 2.0) - 10.0).abs() < 1e-9));
    }

    #[test]
    fn only_zones_the_path_cannot_breach_as_columns_go_into_the_fence() {
        let o = crate::geo::Origin {
            lat: 47.0,
            lon: 8.5,
            alt_m: 400.0,
        };
        let path = [[-50.0, 5.0, 60.0], [50.0, 5.0, 60.0]];
        let mast = zone(
            Shape::Disc {
                center: [0.0, 40.0],
                radius: 5.0,
            },
            1.0,
            f64::NEG_INFINITY,
            f64::INFINITY,
        );
        let overflown = zone(l_shape(), 0.0, 0.0, 30.0);
        let aside = Zone {
            shape: Shape::Polygon {
                vertices: vec![[0.0, 100.0], [10.0, 100.0], [10.0, 110.0]],
            },
            ..overflown.clone()
        };
        let air = Airspace {
            zones: vec![mast, overflown, aside],
        };
        let (fence, omitted) = geofence(&o, &air, 300.0, &path);
        assert_eq!(omitted, vec![1], "the path overflies zone 1");
        assert_eq!(fence["version"], 2);
        let c = &fence["circles"][0];
        assert_eq!(
            (c["version"].as_u64(), c["inclusion"].as_bool()),
            (Some(1), Some(false))
        );
        assert_eq!(c["circle"]["radius"], 6.0);
        let p = &fence["polygons"][0];
        assert_eq!(p["polygon"].as_array().unwrap().len(), 3);
        let back = o.to_local(
            p["polygon"][0][0].as_f64().unwrap(),
            p["polygon"][0][1].as_f64().unwrap(),
            400.0,
        );
        assert!(
            back[0].abs() < 1e-6 && (back[1] - 100.0).abs() < 1e-6,
            "{back:?}"
        );
    }
}
