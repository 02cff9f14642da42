use super::*;
use crate::airspace::{Shape, Zone};
use crate::cost::{CostWeights, PathProblem};
use crate::energy::Vehicle;
use crate::mission::Mission;
use crate::terrain::TerrainModel;
use std::sync::Arc;

/// A 101 × 101 grid (1 m cells), flat at 0 except `spike` metres at node (50, 50).
fn spiked(spike: f64) -> Grid {
    let mut h = vec![0.0; 101 * 101];
    h[50 * 101 + 50] = spike;
    Grid::new(101, 101, 1.0, 200.0, h)
}

/// A rough grid with deterministic pseudo-random heights.
fn rough() -> Grid {
    let mut s = 0x2545_F491_4F6C_DD1Du64;
    let h = (0..37 * 29)
        .map(|_| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s % 1000) as f64 / 10.0
        })
        .collect();
    Grid::new(37, 29, 2.5, 300.0, h)
}

fn brute_range(field: &Grid, a: [f64; 3], b: [f64; 3]) -> (f64, f64) {
    (0..=20_000)
        .map(|i| gap(field, lerp(&a, &b, i as f64 / 20_000.0)))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), g| {
            (l.min(g), h.max(g))
        })
}

#[test]
fn the_exact_range_along_a_segment_matches_a_dense_scan_and_never_falls_inside_it() {
    let f = rough();
    let segs = [
        ([1.0, 1.0, 50.0], [60.0, 80.0, 20.0]),
        ([70.0, 3.3, 0.0], [2.2, 88.8, 90.0]),
        ([10.0, 10.0, 5.0], [10.0, 60.0, 5.0]), // along y only
        ([-20.0, 30.0, 5.0], [90.0, 30.5, 5.0]), // leaves the grid on both sides
        ([12.5, 20.0, 5.0], [12.5, 20.0, 40.0]), // vertical
    ];
    for (a, b) in segs {
        let (lo, hi) = gap_range_exact(&f, a, b);
        let (blo, bhi) = brute_range(&f, a, b);
        // between two scan points the gap moves by at most (slope · horizontal + vertical) / steps
        let tol = (field_slope(&f) * (b[0] - a[0]).hypot(b[1] - a[1]) + (b[2] - a[2]).abs()) / 2e4;
        assert!(
            hi >= bhi - 1e-9 && hi - bhi <= tol,
            "{a:?}->{b:?}: {hi} vs {bhi}"
        );
        assert!(
            lo <= blo + 1e-9 && blo - lo <= tol,
            "{a:?}->{b:?}: {lo} vs {blo}"
        );
    }
}

#[test]
fn a_segment_between_two_clear_samples_that_cuts_a_spike_is_charged_its_depth() {
    let f = spiked(50.0);
    let m = SegmentModel::new(field_slope(&f), 5.0, None, 0.0);
    let (a, b) = ([40.0, 50.0, 10.0], [60.0, 50.0, 10.0]);
    let c = m.charge(&f, &Airspace::default(), a, std::iter::empty(), b);
    // the spike's apex is 50 m high, the segment 10 m: 45 m below the 5 m clearance floor
    assert_eq!(c.terrain_count, 1);
    assert!((c.terrain_depth - 45.0).abs() < 1e-9, "{c:?}");
    let beside = m.charge(
        &f,
        &Airspace::default(),
        [40.0, 52.0, 10.0],
        std::iter::empty(),
        [60.0, 52.0, 10.0],
    );
    assert_eq!(beside, Charges::default());
}

#[test]
fn what_the_mission_end_points_show_is_not_charged_to_their_segments() {
    let f = spiked(0.0);
    let m = SegmentModel::new(field_slope(&f), 10.0, Some(30.0), 0.0);
    // a path riding exactly on the clearance floor from its start, then at the ceiling
    let (s, q, g) = ([0.0, 0.0, 9.5], [50.0, 0.0, 10.0], [100.0, 0.0, 40.0]);
    let c = m.charge(&f, &Airspace::default(), s, [q].into_iter(), g);
    assert_eq!(c, Charges::default(), "{c:?}");
    // but going deeper than the start is charged
    let c = m.charge(
        &f,
        &Airspace::default(),
        s,
        [[50.0, 0.0, 5.0]].into_iter(),
        g,
    );
    assert_eq!(c.terrain_count, 2);
}

#[test]
fn a_zone_between_two_samples_is_charged_its_deepest_point_to_a_millimetre() {
    let zone = Zone {
        name: None,
        shape: Shape::Disc {
            center: [50.0, 50.0],
            radius: 3.0,
        },
        buffer: 0.0,
        floor: f64::NEG_INFINITY,
        ceiling: f64::INFINITY,
    };
    let air = Airspace { zones: vec![zone] };
    let f = spiked(0.0);
    let m = SegmentModel::new(field_slope(&f), 0.0, None, 1.0);
    let (a, b) = ([30.0, 51.0, 10.0], [70.0, 51.0, 10.0]);
    let c = m.charge(&f, &air, a, std::iter::empty(), b);
    // deepest at (50, 51): 4 − 1 = 3 m inside the disc grown by the 1 m margin
    assert_eq!(c.zone_count, 1);
    assert!((c.zone_depth - 3.0).abs() <= ZONE_TOLERANCE_M, "{c:?}");
    let c = m.charge(
        &f,
        &air,
        [30.0, 55.5, 10.0],
        std::iter::empty(),
        [70.0, 55.5, 10.0],
    );
    assert_eq!(c, Charges::default());
}

/// A straight flight at 10 m over the spiked grid, 3 control points, `samples` samples.
fn spiked_problem(collision: Collision, samples: usize) -> (PathProblem, Vec<f64>) {
    let t = TerrainModel::Grid(spiked(50.0));
    let m = Mission::new(&t, [0.0, 50.0, 10.0], [100.0, 50.0, 10.0], 5.0, None).unwrap();
    let w = CostWeights {
        collision,
        ..CostWeights::default()
    };
    let p = PathProblem::new(
        &t,
        Arc::new(t.fast_field()),
        m,
        Vehicle::default(),
        w,
        3,
        samples,
    );
    let x = p
        .codec()
        .encode(&[[25.0, 50.0, 10.0], [50.5, 50.0, 10.0], [75.0, 50.0, 10.0]]);
    (p, x)
}

#[test]
fn with_segments_a_path_whose_samples_clear_the_terrain_but_whose_segment_cuts_a_peak_pays_for_it()
{
    let (samples, x) = spiked_problem(Collision::Samples, 12);
    let (segments, _) = spiked_problem(Collision::Segments, 12);
    let cps = samples.codec().polygon(&x);
    let basis = crate::path::bspline::SplineBasis::new(cps.len(), samples.samples());
    let pts: Vec<[f64; 3]> = basis.interior_points(&cps).collect();
    // premise: no sample is within a cell of the spike, so the sampled model sees flat ground
    assert!(pts.iter().all(|q| (q[0] - 50.0).abs() > 1.0), "{pts:?}");
    let a = samples.terms(&x);
    assert_eq!((a.terrain, a.violations), (0.0, 0), "{a:?}");
    let b = segments.terms(&x);
    assert_eq!(b.violations, 1, "{b:?}");
    assert!(b.terrain > crate::cost::VIOLATION, "{b:?}");
    assert_eq!(b.length, a.length);
    assert_eq!(b.total, a.total + b.terrain);
}
