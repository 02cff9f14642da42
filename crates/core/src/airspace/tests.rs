//! Zone geometry: hand cases, and the analytic check against dense sampling.

use super::*;
use crate::terrain::Extent;
use proptest::prelude::*;

fn disc(c: P2, r: f64) -> Zone {
    Zone {
        name: None,
        shape: Shape::Disc {
            center: c,
            radius: r,
        },
        buffer: 0.0,
        floor: f64::NEG_INFINITY,
        ceiling: f64::INFINITY,
    }
}

fn square(x0: f64, y0: f64, s: f64) -> Zone {
    Zone {
        shape: Shape::Polygon {
            vertices: vec![[x0, y0], [x0 + s, y0], [x0 + s, y0 + s], [x0, y0 + s]],
        },
        ..disc([0.0, 0.0], 1.0)
    }
}

#[test]
fn a_segment_through_a_disc_is_hit_and_one_tangent_to_it_is_not() {
    let z = disc([50.0, 50.0], 10.0);
    let h = z.first_hit([0.0, 50.0, 5.0], [100.0, 50.0, 5.0]).unwrap();
    assert!((h.entry - 0.4).abs() < 1e-12, "{h:?}");
    assert!((h.inside - 0.5).abs() < 1e-12);
    assert_eq!(z.first_hit([0.0, 60.0, 5.0], [100.0, 60.0, 5.0]), None);
    assert_eq!(z.first_hit([0.0, 60.001, 5.0], [100.0, 60.0, 5.0]), None);
    assert!(z
        .first_hit([0.0, 59.999, 5.0], [100.0, 59.999, 5.0])
        .is_some());
}

#[test]
fn a_segment_over_the_ceiling_or_under_the_floor_clears_the_zone() {
    let z = Zone {
        floor: 20.0,
        ceiling: 40.0,
        ..disc([50.0, 50.0], 10.0)
    };
    assert_eq!(z.first_hit([0.0, 50.0, 41.0], [100.0, 50.0, 41.0]), None);
    assert_eq!(z.first_hit([0.0, 50.0, 19.0], [100.0, 50.0, 19.0]), None);
    // the band is closed: flying exactly at the ceiling is inside
    assert!(z
        .first_hit([0.0, 50.0, 40.0], [100.0, 50.0, 40.0])
        .is_some());
    // climbing from 0 to 100 over the disc: at s = 0.4..0.6 the height is 40..60, above the band
    assert_eq!(z.first_hit([0.0, 50.0, 0.0], [100.0, 50.0, 100.0]), None);
    // a descent that is in the band only while over the disc
    let h = z.first_hit([0.0, 50.0, 80.0], [100.0, 50.0, 0.0]).unwrap();
    assert!(h.entry >= 0.5 && h.entry < 0.6, "{h:?}");
}

#[test]
fn a_concave_polygon_is_entered_only_where_its_interior_is() {
    // a U open to the north: the segment crosses the notch without entering
    let z = Zone {
        shape: Shape::Polygon {
            vertices: vec![
                [0.0, 0.0],
                [30.0, 0.0],
                [30.0, 30.0],
                [20.0, 30.0],
                [20.0, 10.0],
                [10.0, 10.0],
                [10.0, 30.0],
                [0.0, 30.0],
            ],
        },
        ..disc([0.0, 0.0], 1.0)
    };
    assert_eq!(z.first_hit([15.0, 40.0, 1.0], [15.0, 11.0, 1.0]), None);
    let h = z.first_hit([15.0, 40.0, 1.0], [15.0, 5.0, 1.0]).unwrap();
    let p = crate::geom::lerp(&[15.0, 40.0, 1.0], &[15.0, 5.0, 1.0], h.inside);
    assert!(z.contains(p), "{p:?}");
    // along the notch's wall exactly (on the boundary) is not inside
    assert_eq!(z.first_hit([10.0, 30.0, 1.0], [10.0, 10.0, 1.0]), None);
    // crossing both arms
    let h = z.first_hit([-5.0, 20.0, 1.0], [35.0, 20.0, 1.0]).unwrap();
    assert!((h.entry - 5.0 / 40.0).abs() < 1e-12, "{h:?}");
}

#[test]
fn a_buffer_widens_a_polygon_by_its_distance_with_round_corners() {
    let z = Zone {
        buffer: 5.0,
        ..square(0.0, 0.0, 10.0)
    };
    // 4 m beside an edge is inside, 6 m is not
    assert!(z.first_hit([-4.0, -20.0, 1.0], [-4.0, 30.0, 1.0]).is_some());
    assert_eq!(z.first_hit([-6.0, -20.0, 1.0], [-6.0, 30.0, 1.0]), None);
    // the corner is rounded: (-3, -3) is 4.24 m from the corner, (-4, -4) is 5.66 m
    assert!(z.contains([-3.0, -3.0, 0.0]) && !z.contains([-4.0, -4.0, 0.0]));
    assert_eq!(z.first_hit([-8.0, 0.0, 1.0], [0.0, -8.0, 1.0]), None); // passes 5.66 m from the corner
    assert!(z.first_hit([-7.0, 0.0, 1.0], [0.0, -7.0, 1.0]).is_some()); // 4.95 m
}

#[test]
fn a_vertical_segment_inside_the_shape_is_hit_only_within_the_band() {
    let z = Zone {
        floor: 10.0,
        ceiling: 20.0,
        ..square(0.0, 0.0, 10.0)
    };
    let h = z.first_hit([5.0, 5.0, 0.0], [5.0, 5.0, 40.0]).unwrap();
    assert!((h.entry - 0.25).abs() < 1e-12, "{h:?}");
    assert_eq!(z.first_hit([5.0, 5.0, 21.0], [5.0, 5.0, 40.0]), None);
}

#[test]
fn the_first_violation_of_a_polyline_names_the_earliest_zone_on_the_earliest_segment() {
    let a = Airspace {
        zones: vec![disc([80.0, 0.0], 5.0), disc([30.0, 0.0], 5.0)],
    };
    let pts = [[0.0, 0.0, 1.0], [10.0, 0.0, 1.0], [100.0, 0.0, 1.0]];
    let v = a.first_violation(&pts).unwrap();
    assert_eq!((v.zone, v.segment), (1, 1));
    assert!(a.zones[1].contains(v.position));
    assert_eq!(
        a.first_violation(&[[0.0, 10.0, 1.0], [100.0, 10.0, 1.0]]),
        None
    );
}

#[test]
fn a_ring_of_full_height_zones_walls_the_goal_off_and_a_gap_opens_it() {
    let e = Extent {
        x: 100.0,
        y: 100.0,
        z: 50.0,
    };
    let ring = |gap: bool| Airspace {
        zones: (0..36)
            .filter(|k| !(gap && *k == 0))
            .map(|k| {
                let t = k as f64 * std::f64::consts::TAU / 36.0;
                disc([50.0 + 30.0 * t.cos(), 50.0 + 30.0 * t.sin()], 4.0)
            })
            .collect(),
    };
    let (s, g) = ([5.0, 5.0, 10.0], [50.0, 50.0, 10.0]);
    assert!(walls::walled_off(&ring(false), e, s, g));
    assert!(!walls::walled_off(&ring(true), e, s, g));
    // a ceiling below the box top lets the path overfly: not walled
    let mut low = ring(false);
    low.zones.iter_mut().for_each(|z| z.ceiling = 40.0);
    assert!(!walls::walled_off(&low, e, s, g));
}

/// Star-shaped (hence simple) polygons around a centre.
fn polygon() -> impl Strategy<Value = Vec<P2>> {
    (
        prop::collection::vec((0.0..1.0f64, 3.0..30.0f64), 3..9),
        (20.0..80.0f64, 20.0..80.0f64),
    )
        .prop_map(|(mut spokes, (cx, cy))| {
            spokes.sort_by(|a, b| a.0.total_cmp(&b.0));
            spokes.dedup_by(|a, b| (a.0 - b.0).abs() < 1e-3);
            spokes
                .iter()
                .map(|&(t, r)| {
                    let a = t * std::f64::consts::TAU;
                    [cx + r * a.cos(), cy + r * a.sin()]
                })
                .collect()
        })
        .prop_filter("three vertices", |v: &Vec<P2>| v.len() >= 3)
}

fn zone() -> impl Strategy<Value = Zone> {
    let shape = prop_oneof![
        ((10.0..90.0f64, 10.0..90.0f64), 1.0..30.0f64).prop_map(|((x, y), r)| Shape::Disc {
            center: [x, y],
            radius: r
        }),
        polygon().prop_map(|vertices| Shape::Polygon { vertices }),
    ];
    (
        shape,
        prop_oneof![Just(0.0), 0.0..8.0f64],
        prop_oneof![Just(f64::NEG_INFINITY), 0.0..40.0f64],
        prop_oneof![Just(f64::INFINITY), 0.0..40.0f64],
    )
        .prop_map(|(shape, buffer, f, c)| Zone {
            name: None,
            shape,
            buffer,
            floor: f.min(c),
            ceiling: f.max(c),
        })
}

fn point() -> impl Strategy<Value = [f64; 3]> {
    (0.0..100.0f64, 0.0..100.0f64, 0.0..60.0f64).prop_map(|(x, y, z)| [x, y, z])
}

/// The depth as the cost computed it before the polygon's box was kept: the box gaps taken vertex
/// by vertex for every point.
fn depth_by_vertex_gaps(z: &Zone, p: [f64; 3], margin: f64) -> f64 {
    let vertical = (p[2] - z.floor).min(z.ceiling - p[2]) + margin;
    if vertical <= 0.0 {
        return vertical;
    }
    if let Shape::Polygon { vertices } = &z.shape {
        let mut gap = [f64::INFINITY; 4];
        for v in vertices {
            gap[0] = gap[0].min(v[0] - p[0]);
            gap[1] = gap[1].min(p[0] - v[0]);
            gap[2] = gap[2].min(v[1] - p[1]);
            gap[3] = gap[3].min(p[1] - v[1]);
        }
        let out = gap.iter().fold(f64::NEG_INFINITY, |a, &g| a.max(g)) - z.buffer - margin;
        if out > 0.0 {
            return -out;
        }
    }
    (z.depth_xy([p[0], p[1]]) + margin).min(vertical)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn the_depth_with_the_box_kept_is_the_depth_by_vertex_gaps_bit_for_bit(
        z in zone(), p in point(), margin in 0.0..5.0f64, far in -300.0..300.0f64
    ) {
        for q in [p, [p[0] + far, p[1] - far / 3.0, p[2]], [p[0] * 1e-3, p[1] + far * 1e-7, p[2]]] {
            let want = depth_by_vertex_gaps(&z, q, margin);
            prop_assert_eq!(z.depth(q, margin).to_bits(), want.to_bits());
            prop_assert_eq!(z.depth_in_box(q, margin, z.polygon_box()).to_bits(), want.to_bits());
        }
    }

    #[test]
    fn the_analytic_check_agrees_with_dense_sampling_wherever_sampling_is_unambiguous(
        z in zone(), a in point(), b in point()
    ) {
        const N: usize = 4000;
        let dxy = (b[0] - a[0]).hypot(b[1] - a[1]) / N as f64;
        let dz = (b[2] - a[2]).abs() / N as f64;
        let eps = 1e-9;
        let (mut clearly_in, mut all_clear) = (false, true);
        for i in 0..=N {
            let p = crate::geom::lerp(&a, &b, i as f64 / N as f64);
            let h = z.depth_xy([p[0], p[1]]);
            let band = (p[2] - z.floor).min(z.ceiling - p[2]);
            clearly_in |= h > eps && band > eps;
            // clear, and so are its neighbours up to one step away (depth is 1-Lipschitz)
            all_clear &= h < -(dxy + eps) || band < -(dz + eps);
        }
        let hit = z.first_hit(a, b);
        if clearly_in {
            prop_assert!(hit.is_some(), "sampling found a point inside");
        }
        if all_clear {
            prop_assert!(hit.is_none(), "sampling proves the segment clear: {hit:?}");
        }
        if let Some(h) = hit {
            let p = crate::geom::lerp(&a, &b, h.inside);
            let depth = z.depth_xy([p[0], p[1]]).min((p[2] - z.floor).min(z.ceiling - p[2]));
            prop_assert!(depth > -1e-9, "the reported point {p:?} is not inside (depth {depth})");
        }
    }
}
