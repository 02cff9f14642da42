use super::*;
use crate::coverage::{LegKind, Pattern};

fn params(w: f64) -> Params {
    crate::coverage::test_params(w)
}

/// An L: 300 m east, then 200 m north (a 90° bend).
fn ell(width: f64) -> Corridor {
    Corridor::new(vec![[0.0, 0.0], [300.0, 0.0], [300.0, 200.0]], width).unwrap()
}

fn region(c: &Corridor) -> Region {
    Region::new(outline(c), vec![]).unwrap()
}

#[test]
fn a_mitred_offset_keeps_its_distance_from_every_segment() {
    let c = ell(40.0);
    let o = offset_line(c.line(), 20.0);
    assert_eq!(o, vec![[0.0, 20.0], [280.0, 20.0], [280.0, 200.0]]);
    let o = offset_line(c.line(), -20.0);
    assert_eq!(o, vec![[0.0, -20.0], [320.0, -20.0], [320.0, 200.0]]);
    // a mitred strip's area is its centre line's length × its width (the inner corner's loss is
    // the outer corner's gain)
    let r = region(&c);
    assert!((r.area() - 500.0 * 40.0).abs() < 1e-6, "{}", r.area());
}

#[test]
fn an_l_shaped_corridor_is_flown_in_lines_parallel_to_its_line_through_the_bend() {
    let c = ell(40.0);
    let r = region(&c);
    let lay = layout(&c, &r, &params(10.0), [0.0, 0.0], [0.0, 0.0]).unwrap();
    // four lines, each one straight piece east and one north, meeting at its mitre vertex
    let spray: Vec<&Leg> = lay
        .legs
        .iter()
        .filter(|l| l.kind == LegKind::Spray)
        .collect();
    assert_eq!(spray.len(), 8, "{:?}", lay.legs);
    assert_eq!(lay.turns, 3);
    for pair in spray.chunks(2) {
        assert_eq!(pair[0].to, pair[1].from, "a line bends without a gap");
        let (a, b) = (pair[0], pair[1]);
        let dot = (a.to[0] - a.from[0]) * (b.to[0] - b.from[0])
            + (a.to[1] - a.from[1]) * (b.to[1] - b.from[1]);
        assert!(dot.abs() < 1e-6, "a right angle at the bend");
    }
    assert!(lay.covered_fraction > 0.99, "{lay:?}");
    // the outer wedges at the bend: 4 lines × (w/2)² × tan 45° × 2 sides = 200 m² at most, of 20 000
    assert!(lay.unsprayed_m2 <= 200.0 + 1e-6, "{}", lay.unsprayed_m2);
    let lens: f64 = (0..4)
        .map(|k| {
            let o = -15.0 + 10.0 * k as f64;
            (300.0 - o) + (200.0 + o)
        })
        .sum();
    assert!(
        (lay.spray_length_m - lens).abs() < 1e-6,
        "{} vs {lens}",
        lay.spray_length_m
    );
}

#[test]
fn an_exclusion_in_the_corridor_is_crossed_not_sprayed() {
    let c = ell(40.0);
    let hole = vec![[100.0, -5.0], [140.0, -5.0], [140.0, 5.0], [100.0, 5.0]];
    let r = Region::new(outline(&c), vec![hole]).unwrap();
    let lay = layout(&c, &r, &params(10.0), [0.0, 0.0], [0.0, 0.0]).unwrap();
    let crossings = lay.legs.iter().filter(|l| l.kind == LegKind::Cross).count();
    assert_eq!(
        crossings, 2,
        "the two middle lines cross it: {:?}",
        lay.legs
    );
    for l in lay.legs.iter().filter(|l| l.kind == LegKind::Spray) {
        let m = [(l.from[0] + l.to[0]) / 2.0, (l.from[1] + l.to[1]) / 2.0];
        assert!(r.contains(m), "{l:?}");
    }
}

#[test]
fn bad_corridors_name_the_vertex() {
    assert_eq!(
        Corridor::new(vec![[0.0, 0.0]], 10.0).unwrap_err().vertex,
        None
    );
    let e = Corridor::new(vec![[0.0, 0.0], [0.5, 0.0], [10.0, 0.0]], 10.0).unwrap_err();
    assert_eq!(e.vertex, Some(1));
    let e = Corridor::new(vec![[0.0, 0.0], [100.0, 0.0], [0.0, 10.0]], 10.0).unwrap_err();
    assert_eq!(e.vertex, Some(1), "{e:?}");
    assert!(e.detail.contains("120"), "{e:?}");
    assert!(Corridor::new(vec![[0.0, 0.0], [10.0, 0.0]], 0.0).is_err());
}

#[test]
fn the_same_corridor_gives_the_same_layout_bit_for_bit() {
    let c = ell(33.0);
    let r = region(&c);
    let p = Params {
        pattern: Pattern::Snake,
        turnaround_m: 8.0,
        ..params(6.0)
    };
    let a = layout(&c, &r, &p, [5.0, -30.0], [310.0, 210.0]).unwrap();
    assert_eq!(a, layout(&c, &r, &p, [5.0, -30.0], [310.0, 210.0]).unwrap());
    assert!(a.covered_fraction > 0.99, "{a:?}");
}
