//! Tests of the cost model (`PathProblem::terms`).

use super::*;
use crate::terrain::{Peak, Peaks};

/// Peaks on a 100 × 100 × 400 m box.
fn box_of(peaks: Vec<Peak>) -> TerrainModel {
    TerrainModel::Peaks(Peaks::new(
        Extent {
            x: 100.0,
            y: 100.0,
            z: 400.0,
        },
        peaks,
    ))
}

/// A flat path at z = 10 across a 100 m peak.
fn under_a_peak() -> PathProblem {
    problem(
        vec![Peak {
            center: [50.0, 50.0],
            height: 100.0,
            spread: [10.0, 10.0],
        }],
        [0.0, 50.0, 10.0],
        [100.0, 50.0, 10.0],
        3,
    )
}

fn problem(peaks: Vec<Peak>, start: [f64; 3], goal: [f64; 3], n: usize) -> PathProblem {
    let t = box_of(peaks);
    let m = Mission::new(&t, start, goal, 0.0, None).unwrap();
    PathProblem::new(
        &t,
        Arc::new(t.fast_field()),
        m,
        Vehicle::default(),
        CostWeights::default(),
        n,
        101,
    )
}

#[test]
fn control_points_on_the_straight_line_cost_exactly_its_length_over_flat_ground() {
    let p = problem(vec![], [0.0, 0.0, 10.0], [30.0, 40.0, 10.0], 3);
    let x = p
        .codec()
        .encode(&[[7.5, 10.0, 10.0], [15.0, 20.0, 10.0], [22.5, 30.0, 10.0]]);
    let t = p.terms(&x);
    assert!((t.length - 50.0).abs() < 1e-9, "{}", t.length);
    assert_eq!(
        (t.terrain, t.boundary, t.energy, t.violations),
        (0.0, 0.0, 0.0, 0)
    );
    assert_eq!(t.total, t.length);
}

#[test]
fn samples_under_a_peak_are_priced_by_count_and_depth() {
    // A flat path at z = 10 across a 100 m peak: many samples are far below the terrain.
    let p = under_a_peak();
    let x = p
        .codec()
        .encode(&[[25.0, 50.0, 10.0], [50.0, 50.0, 10.0], [75.0, 50.0, 10.0]]);
    let t = p.terms(&x);
    assert!(t.violations > 10);
    assert!(t.terrain > t.violations as f64 * VIOLATION);
    assert!((t.total - (t.length + t.terrain)).abs() < 1e-6);
}

#[test]
fn samples_inside_a_zone_are_priced_like_terrain_and_vanish_over_its_ceiling() {
    use crate::airspace::{Shape, Zone};
    let zone = |ceiling| {
        Arc::new(Airspace {
            zones: vec![Zone {
                name: None,
                shape: Shape::Disc {
                    center: [50.0, 50.0],
                    radius: 10.0,
                },
                buffer: 0.0,
                floor: f64::NEG_INFINITY,
                ceiling,
            }],
        })
    };
    let p = problem(vec![], [0.0, 50.0, 10.0], [100.0, 50.0, 10.0], 3);
    let x = p
        .codec()
        .encode(&[[25.0, 50.0, 10.0], [50.0, 50.0, 10.0], [75.0, 50.0, 10.0]]);
    let free = p.terms(&x);
    let t = p.clone().with_airspace(zone(f64::INFINITY), 1.0).terms(&x);
    // samples within 11 m of the centre (radius + margin) violate, by up to 11 m
    assert!(t.violations > 10 && t.terrain == 0.0, "{t:?}");
    let n = t.violations as f64;
    assert!(t.zones > n * VIOLATION && t.zones < n * (VIOLATION + DEPTH_WEIGHT * 11.0));
    assert_eq!(t.total, free.total + t.zones);
    let over = p.with_airspace(zone(8.0), 1.0).terms(&x);
    assert_eq!((over.zones, over.violations), (0.0, 0));
}

/// The graded terrain term of `x` looking up every sample (block by block, as `terms` sums), and
/// the number of samples the field-wide and the tile skips leave out.
fn terrain_looking_up_everything(p: &PathProblem, x: &[f64]) -> (f64, usize, usize) {
    let mut buf = [[0.0; 3]; MAX_CONTROL_POINTS + 2];
    let cps = p.codec().decode(x, &mut buf);
    let clearance = p.mission.min_clearance_m() + p.margin;
    let ceiling = p.mission.max_agl_m().unwrap_or(f64::INFINITY);
    let tiles = p.field.tiles();
    let (mut count, mut depth, mut by_field, mut by_tile) = (0u32, 0.0, 0, 0);
    let mut block = [[0.0; BLOCK]; 3];
    let mut form = crate::path::bspline::PowerForm::new();
    let last = p.samples() - 1;
    for s in (1..last).step_by(BLOCK) {
        let len = (s + BLOCK).min(last) - s;
        let [x, y, z] = &mut block;
        p.basis.fill(
            cps,
            s,
            [&mut x[..len], &mut y[..len], &mut z[..len]],
            &mut form,
        );
        let (mut n, mut d) = (0u32, 0.0);
        for q in tally::points([&x[..len], &y[..len], &z[..len]]) {
            let h = p.field.height(q[0], q[1]);
            for v in [h + clearance - q[2], q[2] - h - ceiling] {
                if v > 0.0 {
                    (n, d) = (n + 1, d + v);
                }
            }
            let [low, high] = p.field.height_range();
            let (r, c, _, _) = p.field.locate(q[0], q[1]);
            let [tile_low, tile_high] = tiles.range(r, c);
            let clear =
                |low: f64, high: f64| q[2] > high + clearance + 1e-6 && q[2] < low + ceiling;
            if clear(low, high) {
                by_field += 1;
            } else if clear(tile_low, tile_high) {
                by_tile += 1;
            }
        }
        (count, depth) = (count + n, depth + d);
    }
    (
        count as f64 * VIOLATION + DEPTH_WEIGHT * depth,
        by_field,
        by_tile,
    )
}

#[test]
fn skipping_provably_clear_samples_gives_exactly_the_terms_of_looking_up_every_sample() {
    let peaks = (0..6)
        .map(|i| Peak {
            center: [15.0 + 14.0 * i as f64, 20.0 + (i * 37 % 60) as f64],
            height: 20.0 + 12.0 * i as f64,
            spread: [6.0 + i as f64, 9.0],
        })
        .collect();
    let t = box_of(peaks);
    let mut seed = 12345u64;
    let mut rnd = move || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let (mut by_field, mut by_tile, mut violating) = (0, 0, 0);
    for (ceiling, margin, samples) in [(None, 0.0, 101), (Some(40.0), 0.5, 700)] {
        let m = Mission::new(&t, [0.0, 0.0, 30.0], [100.0, 90.0, 40.0], 5.0, ceiling).unwrap();
        let field = Arc::new(t.fast_field());
        let w = CostWeights::default();
        let mut p = PathProblem::new(&t, field, m, Vehicle::default(), w, 4, samples);
        p.set_margin(margin);
        for k in 0..400 {
            // random control points, half of them hugging the ground within ±3 m of the floor
            let cps: Vec<[f64; 3]> = (0..4)
                .map(|_| {
                    let (x, y) = (105.0 * rnd() - 2.0, 105.0 * rnd() - 2.0);
                    let z = if k % 2 == 0 {
                        120.0 * rnd()
                    } else {
                        t.height(x, y) + 5.0 + margin + 6.0 * rnd() - 3.0
                    };
                    [x, y, z]
                })
                .collect();
            let x = p.codec().encode(&cps);
            let fast = p.terms(&x);
            let (slow, field_clear, tile_clear) = terrain_looking_up_everything(&p, &x);
            assert_eq!(fast.terrain.to_bits(), slow.to_bits(), "candidate {k}");
            violating += (fast.terrain > 0.0) as u32;
            (by_field, by_tile) = (by_field + field_clear, by_tile + tile_clear);
        }
    }
    // violating candidates and both kinds of skipped lookup occur, so the comparison covers all
    assert!(
        violating > 100 && by_field > 1_000 && by_tile > 10_000,
        "{violating} {by_field} {by_tile}"
    );
}

#[test]
fn the_indicator_penalty_is_one_constant_whatever_the_depth() {
    let mut p = under_a_peak();
    p.weights.penalty = PenaltyMode::Indicator;
    let x = p
        .codec()
        .encode(&[[25.0, 50.0, 10.0], [50.0, 50.0, 10.0], [75.0, 50.0, 10.0]]);
    assert_eq!(p.terms(&x).terrain, INDICATOR);
}

#[test]
fn the_energy_weight_adds_the_estimate_of_the_sampled_curve() {
    let mut p = problem(vec![], [0.0, 0.0, 10.0], [30.0, 40.0, 10.0], 3);
    p.weights.energy_per_j = 1e-3;
    let x = p
        .codec()
        .encode(&[[7.5, 10.0, 10.0], [15.0, 20.0, 10.0], [22.5, 30.0, 10.0]]);
    let t = p.terms(&x);
    let v = Vehicle::default();
    let want = v.cruise_power_w() * 50.0 / 17.0 + v.vertical_power_w() * 20.0 / 3.0;
    assert!((t.energy_j - want).abs() < 1e-6, "{} vs {want}", t.energy_j);
    assert!((t.energy - 1e-3 * want).abs() < 1e-9);
}
