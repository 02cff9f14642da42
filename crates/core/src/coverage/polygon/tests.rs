//! Tests of the field polygon.

use super::*;

fn square(x0: f64, y0: f64, s: f64) -> Vec<P2> {
    vec![[x0, y0], [x0 + s, y0], [x0 + s, y0 + s], [x0, y0 + s]]
}

#[test]
fn a_square_with_a_hole_has_the_difference_of_areas_and_two_chords_through_the_hole() {
    let r = Region::new(square(0.0, 0.0, 100.0), vec![square(40.0, 40.0, 20.0)]).unwrap();
    assert_eq!(r.area(), 10_000.0 - 400.0);
    let f = r.rotated(0.0);
    let c = f.chords(50.0, 0.0);
    assert_eq!(c.len(), 2);
    assert!(
        (c[0].0 - 0.0).abs() < 1e-9 && (c[0].1 - 40.0).abs() < 1e-9 && (c[1].0 - 60.0).abs() < 1e-9
    );
    assert!(r.contains([10.0, 10.0]) && !r.contains([50.0, 50.0]));
}

#[test]
fn a_headland_shortens_each_chord_by_its_width_at_both_ends() {
    let r = Region::new(square(0.0, 0.0, 100.0), vec![]).unwrap();
    let c = r.rotated(0.0).chords(50.0, 5.0);
    assert_eq!(c.len(), 1);
    assert!(
        (c[0].0 - 5.0).abs() < 1e-9 && (c[0].1 - 95.0).abs() < 1e-9,
        "{c:?}"
    );
    assert!(r.rotated(0.0).chords(3.0, 5.0).is_empty());
}

#[test]
fn a_closing_vertex_is_dropped_and_a_clockwise_ring_is_accepted() {
    let mut ring = square(0.0, 0.0, 10.0);
    ring.reverse();
    ring.push(ring[0]);
    let r = Region::new(ring, vec![]).unwrap();
    assert_eq!(r.outer().len(), 4);
    assert_eq!(r.area(), 100.0);
}

#[test]
fn bad_polygons_are_rejected_naming_the_ring_and_vertex() {
    let bow = vec![[0.0, 0.0], [10.0, 10.0], [10.0, 0.0], [0.0, 10.0]];
    let e = Region::new(bow, vec![]).unwrap_err();
    assert_eq!(e.ring, Ring::Outer);
    assert!(e.detail.contains("simple"), "{}", e.detail);
    let e = Region::new(vec![[0.0, 0.0], [1.0, 1.0]], vec![]).unwrap_err();
    assert!(e.detail.contains("at least 3"));
    let e = Region::new(vec![[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]], vec![]).unwrap_err();
    assert!(e.detail.contains("no area"), "{}", e.detail);
    let e = Region::new(square(0.0, 0.0, 10.0), vec![square(8.0, 8.0, 5.0)]).unwrap_err();
    assert_eq!((e.ring, e.vertex), (Ring::Hole(0), Some(1)));
    let e = Region::new(
        square(0.0, 0.0, 10.0),
        vec![square(2.0, 2.0, 3.0), square(4.0, 4.0, 3.0)],
    )
    .unwrap_err();
    assert_eq!(e.ring, Ring::Hole(1));
    let e = Region::new(vec![[0.0, 0.0], [f64::NAN, 1.0], [1.0, 0.0]], vec![]).unwrap_err();
    assert_eq!(e.vertex, Some(1));
}

#[test]
fn rotating_and_mapping_back_is_the_identity() {
    let r = Region::new(square(3.0, 4.0, 10.0), vec![]).unwrap();
    let f = r.rotated(0.7);
    for (p, q) in r.outer().iter().zip(&f.outer) {
        let b = f.to_local(q[0], q[1]);
        assert!((b[0] - p[0]).abs() < 1e-12 && (b[1] - p[1]).abs() < 1e-12);
    }
}
