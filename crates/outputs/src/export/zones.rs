//! No-fly zones in the exports: each zone's widened horizontal shape as a polygon, and QGroundControl's
//! `geoFence` (exclusion polygons and circles).
//!
//! - [`outline`]: the shape a zone forbids, `buffer_m` applied. A cylinder is a polygon of
//!   [`DISC_VERTICES`] vertices on the widened circle; a polygon is offset outwards by the buffer
//!   ([`super::offset`]: round corners at convex vertices, [`DISC_VERTICES`] chords per full turn;
//!   straight edges meeting where the offset edges cross). The arcs' vertices, and the corners
//!   where two offset edges meet, lie on the exact widened boundary; where chords or offset edges
//!   cross in a filled notch the vertex lies a little inside it, up to
//!   `buffer_m · (1 − cos(π / DISC_VERTICES))` (0.12 % of the buffer: 2 cm on the fence benchmark's
//!   combs under 30 m). So the whole outline is inside the widened zone: the verified path, which
//!   keeps out of the zone, never crosses it; and it holds every point within
//!   `buffer_m · cos(π / DISC_VERTICES)` of the polygon (the chords' depth). A buffer wider than a concave notch or a thin part of the polygon
//!   fills the notch: the outline is the outer boundary of the widened shape, a simple ring (a hole
//!   the buffer closes off, like the inside of a C, is filled with it).
//! - [`geofence`]: QGroundControl's fence is two-dimensional (each polygon or circle is a column
//!   from the ground up), so a zone goes into it only when that column cannot contradict the plan:
//!   a zone spanning every height of the terrain box, or a zone with a floor or ceiling whose
//!   horizontal shape the exported path never enters. A zone the path overflies or underflies is
//!   left out (the route names it in `X-Uavplan-Fence-Omitted`): as a column it would make the
//!   autopilot stop a verified path.

use super::offset::offset;
use serde_json::{json, Value};
use std::f64::consts::TAU;
use uavplan_core::airspace::{Airspace, Shape, Zone, P2};
use uavplan_core::coverage::polygon::signed_area2;
use uavplan_core::geo::Georef;
use uavplan_core::geom::P3;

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

/// A comb, counter-clockwise: `teeth` teeth 10 m tall and `pitch / 2` wide, `pitch` apart, on a 2 m
/// base; `4 · teeth` vertices. Its buffered outline is the offset's hard case (benchmarks, tests).
pub fn comb(teeth: usize, pitch: f64) -> Vec<P2> {
    let (w, base, top) = (pitch * (teeth as f64 - 0.5), 2.0, 12.0);
    let mut v = vec![[0.0, 0.0], [w, 0.0]];
    for k in (0..teeth).rev() {
        let x = pitch * k as f64;
        v.extend([[x + pitch / 2.0, top], [x, top]]);
        if k > 0 {
            v.extend([[x, base], [x - pitch / 2.0, base]]);
        }
    }
    v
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
    use uavplan_core::airspace::polygon_signed_distance;
    use uavplan_core::coverage::polygon::inside_ring;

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

    /// True when no two edges of the closed ring `r` meet except adjacent ones at their shared
    /// vertex.
    fn simple(r: &[P2]) -> bool {
        let n = r.len();
        let cross =
            |o: P2, a: P2, b: P2| (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
        let meet = |a: P2, b: P2, c: P2, d: P2| {
            let (d1, d2) = (cross(c, d, a), cross(c, d, b));
            let (d3, d4) = (cross(a, b, c), cross(a, b, d));
            d1 * d2 <= 0.0 && d3 * d4 <= 0.0 && (d1 != 0.0 || d2 != 0.0 || d3 != 0.0)
        };
        (0..n).all(|i| {
            (i + 2..n)
                .filter(|&j| !(i == 0 && j == n - 1))
                .all(|j| !meet(r[i], r[(i + 1) % n], r[j], r[(j + 1) % n]))
        })
    }

    #[test]
    fn a_buffer_wider_than_a_notch_gives_a_simple_outline_that_holds_the_widened_zone() {
        // a U: two prongs 10 m wide, a notch 2 m wide and 15 m deep between them, buffered by 6 m
        let u = vec![
            [0.0, 0.0],
            [22.0, 0.0],
            [22.0, 20.0],
            [12.0, 20.0],
            [12.0, 5.0],
            [10.0, 5.0],
            [10.0, 20.0],
            [0.0, 20.0],
        ];
        let b = 6.0;
        let z = zone(
            Shape::Polygon {
                vertices: u.clone(),
            },
            b,
            f64::NEG_INFINITY,
            f64::INFINITY,
        );
        let ring = outline(&z);
        assert!(simple(&ring), "the outline crosses itself: {ring:?}");
        assert!(signed_area2(&ring) > 0.0);
        for p in &ring {
            let d = polygon_signed_distance(*p, &u);
            assert!(
                d <= b + 1e-9,
                "{p:?} is {d} m from the zone, outside its widened shape"
            );
        }
        // every point within b·cos(π / DISC_VERTICES) of the zone (the chords' depth) is inside
        let inner = b * (std::f64::consts::PI / DISC_VERTICES as f64).cos() - 1e-9;
        let mut probes = 0;
        for i in 0..=180 {
            for j in 0..=180 {
                let p = [-7.0 + 0.2 * i as f64, -7.0 + 0.2 * j as f64];
                if polygon_signed_distance(p, &u) <= inner {
                    probes += 1;
                    assert!(
                        inside_ring(&ring, p),
                        "{p:?} is within the buffer but outside"
                    );
                }
            }
        }
        assert!(probes > 10_000);
    }

    #[test]
    fn a_pocket_closed_where_two_round_corners_just_touch_is_filled_by_a_simple_outline() {
        // a C whose upper arm hooks down: the lower arm's tip (20, 3) and the hook's corner
        // (20 + 2√2, 3 + 2√2) are 2b apart, so their round corners touch at one point
        let q = 20.0 + 2.0 * 2f64.sqrt();
        let hook = vec![
            [0.0, 0.0],
            [20.0, 0.0],
            [20.0, 3.0],
            [3.0, 3.0],
            [3.0, 17.0],
            [q, 17.0],
            [q, q - 17.0],
            [26.0, q - 17.0],
            [26.0, 20.0],
            [0.0, 20.0],
        ];
        let z = zone(
            Shape::Polygon { vertices: hook },
            2.0,
            f64::NEG_INFINITY,
            f64::INFINITY,
        );
        let ring = outline(&z);
        assert!(simple(&ring), "the outline touches itself: {ring:?}");
        assert!(inside_ring(&ring, [10.0, 10.0]), "the pocket is not filled");
        let touch = [20.0 + 2f64.sqrt(), 3.0 + 2f64.sqrt()];
        assert!(ring
            .iter()
            .any(|p| (p[0] - touch[0]).abs() < 1e-9 && (p[1] - touch[1]).abs() < 1e-9));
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
        let o = uavplan_core::geo::Origin {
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
