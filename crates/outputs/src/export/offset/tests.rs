use super::*;
use crate::export::zones::comb;

#[test]
fn two_crossing_loops_trace_to_their_outer_boundary() {
    // a bow tie: the outer boundary is the two triangles joined at the crossing, 6 vertices
    let ring = [[0.0, 0.0], [2.0, 2.0], [2.0, 0.0], [0.0, 2.0]];
    let b = outer_boundary(&ring);
    assert_eq!(b.len(), 6, "{b:?}");
    assert_eq!(b.iter().filter(|p| **p == [1.0, 1.0]).count(), 2, "{b:?}");
    // a square with a tail folded back inside: the tail is interior
    let ring = [
        [0.0, 0.0],
        [4.0, 0.0],
        [4.0, 4.0],
        [2.0, 4.0],
        [2.0, 2.0],
        [2.0, 4.0],
        [0.0, 4.0],
    ];
    let b = outer_boundary(&ring);
    assert!(!b.contains(&[2.0, 2.0]), "{b:?}");
    assert_eq!(uavplan_core::coverage::polygon::signed_area2(&b), 32.0);
}

#[test]
fn a_hole_the_buffer_closes_off_is_filled() {
    // a C (a 20 m square ring 3 m thick, its mouth 2 m wide on the right), buffered by 2 m: the
    // mouth closes, the 14 m pocket inside stays free of the buffer but is inside the outline
    let c = [
        [0.0, 0.0],
        [20.0, 0.0],
        [20.0, 9.0],
        [17.0, 9.0],
        [17.0, 3.0],
        [3.0, 3.0],
        [3.0, 17.0],
        [17.0, 17.0],
        [17.0, 11.0],
        [20.0, 11.0],
        [20.0, 20.0],
        [0.0, 20.0],
    ];
    let ring = offset(&c, 2.0);
    assert!(uavplan_core::coverage::polygon::inside_ring(
        &ring,
        [10.0, 10.0]
    ));
    assert!(!ring
        .iter()
        .any(|p| p[0] > 3.0 && p[0] < 17.0 && p[1] > 3.0 && p[1] < 17.0));
    let area = uavplan_core::coverage::polygon::signed_area2(&ring) / 2.0;
    // the 24 m square with round corners, less the dip where the arcs round the mouth's two
    // tips meet (at x = 20 + √3)
    let pi = std::f64::consts::PI;
    let dip = 2.0 * (2.0 - (3f64.sqrt() / 2.0 + pi / 3.0));
    let exact = 24.0 * 24.0 - (4.0 - pi) * 4.0 - dip;
    assert!((area - exact).abs() < 0.05, "{area} vs {exact}");
}

/// A random star-shaped ring of `n` vertices around the origin, counter-clockwise: sorted angles,
/// radii between 20 and 100 m (deep notches between spikes).
fn star(n: usize, seed: u64) -> Vec<P2> {
    let mut s = seed;
    let mut r = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut a: Vec<f64> = (0..n).map(|_| TAU * r()).collect();
    a.sort_by(f64::total_cmp);
    a.dedup();
    a.iter()
        .map(|&t| {
            let rho = 20.0 + 80.0 * r();
            [rho * t.cos(), rho * t.sin()]
        })
        .collect()
}

#[test]
fn the_grid_arrangement_traces_the_same_outline_as_testing_every_pair() {
    let mut rings: Vec<(Vec<P2>, f64)> = (0..40)
        .map(|k| (star(6 + 3 * k, k as u64), [0.5, 3.0, 12.0, 40.0][k % 4]))
        .collect();
    // combs: collinear offset edges along the tops, many crossings between the teeth
    rings.extend([
        (comb(30, 2.0), 30.0),
        (comb(20, 0.3), 4.0),
        (comb(12, 2.0), 0.5),
    ]);
    let (mut crossed, mut skipped) = (0, 0);
    for (v, b) in &rings {
        let (raw, from) = raw_offset_from(v, *b);
        let (ref_nodes, ref_adj, _) = reference::arrangement(&raw);
        let want = trace(&ref_nodes, &ref_adj);
        // every segment, then without those deep inside
        let (nodes, adj, _) = arrangement(&raw, &[]);
        assert_eq!(nodes, ref_nodes);
        assert_eq!(trace(&nodes, &adj), want, "{v:?} by {b}");
        let skip = inside(&raw, &from, v, *b);
        let (nodes, adj, _) = arrangement(&raw, &skip);
        assert_eq!(
            trace(&nodes, &adj),
            want,
            "{v:?} by {b}, deep segments left out"
        );
        crossed += usize::from(ref_nodes.len() > raw.len());
        skipped += skip.iter().filter(|&&s| s).count();
    }
    assert!(skipped > 1000, "only {skipped} segments left out");
    assert!(crossed > 20, "only {crossed} raw rings crossed themselves");
}

#[test]
fn a_2000_vertex_comb_tests_a_few_dozen_pairs_per_segment_not_all() {
    // 500 teeth 1 m wide and 1 m apart, a 30 m buffer: every tooth's offset crosses its 30
    // neighbours' on each side; all pairs would be 20 028² ≈ 4·10⁸ tests
    let raw = raw_offset(&comb(500, 2.0), 30.0);
    let (nodes, _, tests) = arrangement(&raw, &[]);
    assert!(nodes.len() > 2 * raw.len(), "{} nodes", nodes.len());
    assert!(
        tests <= 40 * raw.len(),
        "{tests} pair tests for {} segments",
        raw.len()
    );
}

#[test]
fn segments_deep_inside_a_dense_comb_are_left_out_of_its_arrangement() {
    // 500 teeth 2 cm wide within 20 m under a 30 m buffer: every tooth's offset crosses every
    // other's, but nearly all of them lie deep inside the widened comb
    let (v, b) = (comb(500, 0.04), 30.0);
    let (raw, from) = raw_offset_from(&v, b);
    let skip = inside(&raw, &from, &v, b);
    let (_, _, tests) = arrangement(&raw, &skip);
    let kept = skip.iter().filter(|&&s| !s).count();
    assert!(
        kept * 10 < raw.len(),
        "{kept} of {} segments kept",
        raw.len()
    );
    assert!(
        tests <= 40 * raw.len(),
        "{tests} pair tests for {} segments",
        raw.len()
    );
    // and what is left traces the same outline as every segment (a smaller comb, 5 cm teeth)
    let (v, b) = (comb(200, 0.1), 30.0);
    let (raw, from) = raw_offset_from(&v, b);
    let (nodes, adj, _) = arrangement(&raw, &inside(&raw, &from, &v, b));
    let (all_nodes, all_adj, _) = arrangement(&raw, &[]);
    assert_eq!(trace(&nodes, &adj), trace(&all_nodes, &all_adj));
}

#[test]
fn a_convex_zone_skips_the_deep_segment_search_which_would_find_none() {
    // regular polygons (the 2000-gon of the fence benchmark among them), random convex hulls,
    // thin rectangles and far-out triangles, under small and large buffers
    let regular = |n: usize, r: f64, c: P2| -> Vec<P2> {
        (0..n)
            .map(|k| {
                let a = TAU * k as f64 / n as f64;
                [c[0] + r * a.cos(), c[1] + r * a.sin()]
            })
            .collect()
    };
    let mut zones = vec![
        regular(2000, 10.0, [0.0, 0.0]),
        regular(3, 4.0, [5e5, -3e5]),
        regular(64, 100.0, [0.0, 0.0]),
        vec![[0.0, 0.0], [100.0, 0.0], [100.0, 0.01], [0.0, 0.01]],
    ];
    for k in 0..30u64 {
        // the convex hull of a star's vertices (gift wrapping), counter-clockwise
        let pts = star(8 + k as usize, 100 + k);
        let start = (0..pts.len())
            .min_by(|&a, &b| pts[a].partial_cmp(&pts[b]).unwrap())
            .unwrap();
        let mut hull = vec![start];
        loop {
            let at = *hull.last().unwrap();
            let mut next = (at + 1) % pts.len();
            for j in 0..pts.len() {
                if cross(sub(pts[next], pts[at]), sub(pts[j], pts[at])) < 0.0 {
                    next = j;
                }
            }
            if next == start {
                break;
            }
            hull.push(next);
        }
        zones.push(hull.into_iter().map(|i| pts[i]).collect());
    }
    for v in &zones {
        assert!(convex(v), "{v:?}");
        for b in [0.05, 3.0, 30.0, 400.0] {
            let (raw, from) = raw_offset_from(v, b);
            let skip = inside(&raw, &from, v, b);
            assert!(skip.iter().all(|&s| !s), "{v:?} by {b}");
            let (nodes, adj, _) = arrangement(&raw, &skip);
            assert_eq!(offset(v, b), trace(&nodes, &adj), "{v:?} by {b}");
        }
    }
    // not convex: a reflex vertex, a straight one, and a pentagram (left turns only, twice round)
    let notched = [
        [0.0, 0.0],
        [10.0, 0.0],
        [5.0, 2.0],
        [10.0, 10.0],
        [0.0, 10.0],
    ];
    let straight = [[0.0, 0.0], [5.0, 0.0], [10.0, 0.0], [10.0, 10.0]];
    let pentagram: Vec<P2> = (0..5)
        .map(|k| {
            let a = TAU * (2 * k) as f64 / 5.0;
            [a.cos(), a.sin()]
        })
        .collect();
    for v in [&notched[..], &straight[..], &pentagram[..]] {
        assert!(!convex(v), "{v:?}");
    }
}
