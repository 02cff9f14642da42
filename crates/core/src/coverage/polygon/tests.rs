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

/// Random rings for the grid tests, `k` choosing the kind and size: 4–30 vertices, every 50th one
/// 100–400; a third at sorted angles on a 1 m lattice (stars with collinear edges, vertices on
/// edges; the big ones wider, so that many are simple), a third anywhere on a 10 m lattice
/// (repeated vertices, overlapping edges), a third free; some scaled down to centimetres or moved
/// a thousand kilometres out.
fn random_ring(k: usize, rnd: &mut impl FnMut() -> f64) -> Vec<P2> {
    let n = if k % 50 == 49 {
        100 + k % 301
    } else {
        4 + k % 27
    };
    let mut ring: Vec<P2> = match k % 3 {
        0 => {
            let mut a: Vec<f64> = (0..n).map(|_| std::f64::consts::TAU * rnd()).collect();
            a.sort_by(f64::total_cmp);
            let w = if n > 30 { 10.0 * n as f64 } else { 20.0 };
            a.iter()
                .map(|&t| {
                    let r = 5.0 + w * rnd();
                    [(r * t.cos()).round(), (r * t.sin()).round()]
                })
                .collect()
        }
        1 => (0..n)
            .map(|_| [(10.0 * rnd()).round(), (10.0 * rnd()).round()])
            .collect(),
        _ => (0..n).map(|_| [100.0 * rnd(), 100.0 * rnd()]).collect(),
    };
    let (scale, shift) = match k % 7 {
        0 => (0.01, 0.0),
        1 => (1.0, 1e6),
        _ => (1.0, 0.0),
    };
    ring.iter_mut()
        .for_each(|p| *p = [p[0] * scale + shift, p[1] * scale - shift]);
    ring
}

fn lcg(mut s: u64) -> impl FnMut() -> f64 {
    move || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[test]
fn the_grid_finds_the_same_first_touching_pair_as_every_pair() {
    use super::ring::{first_touch, first_touch_among};
    use crate::crossings::{Candidates, Grid};
    let mut rnd = lcg(99);
    let (mut touching, mut big) = (0, 0);
    for k in 0..20_000 {
        let r = random_ring(k, &mut rnd);
        let want = first_touch_among(&r, &Candidates::every(&[&r]));
        let grid = Candidates::Grid(Grid::of_rings(&[&r]));
        assert_eq!(first_touch_among(&r, &grid), want, "ring {k}: {r:?}");
        assert_eq!(first_touch(&r), want, "ring {k}");
        touching += usize::from(want.is_some());
        big += usize::from(r.len() >= 100 && want.is_none());
    }
    // both answers are common: most random rings touch somewhere, every star does not
    assert!((8_000..19_000).contains(&touching), "{touching}");
    assert!(big > 50, "{big}");
}

#[test]
fn the_grid_finds_the_same_touching_rings_as_every_pair() {
    use super::ring::{rings_touch, rings_touch_among};
    use crate::crossings::{Candidates, Grid};
    let mut rnd = lcg(7);
    let mut touching = 0;
    for k in 0..10_000 {
        let a = random_ring(k, &mut rnd);
        let b = random_ring(k + 3, &mut rnd);
        let want = rings_touch_among(&a, &b, &Candidates::every(&[&a, &b]));
        let grid = Candidates::Grid(Grid::of_rings(&[&a, &b]));
        assert_eq!(
            rings_touch_among(&a, &b, &grid),
            want,
            "pair {k}: {a:?} {b:?}"
        );
        assert_eq!(rings_touch(&a, &b), want, "pair {k}");
        touching += usize::from(want);
    }
    assert!((1_000..9_000).contains(&touching), "{touching}");
}
