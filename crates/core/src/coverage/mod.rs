//! Field coverage: the 2D layout of a spray mission over a field polygon (numeric core: no HTTP, no
//! file formats, no terrain; [`follow`] lifts the layout onto the terrain).
//!
//! Pipeline: validated [`Region`] (outer ring + exclusions, concave allowed) → headland (the strip of
//! `headland_m` along the outer border where no line sprays) → parallel lines at `angle_deg`
//! ([`swath`]: each sprays where its swath band meets the field, so one line may be several pieces)
//! → the keep-off rule ([`keepoff`]: no band overlaps an exclusion widened by
//! `exclusion_buffer_m` or a zone widened by its buffer, the standoff and `exclusion_buffer_m`) →
//! an order ([`Pattern`]) → the legs: `spray` along pieces, `turn` from one line to the next, `cross`
//! along a line over a gap (a notch or an exclusion; flown, not sprayed).
//!
//! **Angle.** `angle_deg` is the direction of the lines, counter-clockwise from the x axis (east), in
//! `[0, 180)`. When it is not given, the angle minimising the mission cost
//! `flown length + turns × turn_cost_m + |start → entry| + |exit → end|` is chosen by brute force over
//! every whole degree and every edge direction of the field and its exclusions (edges at least one
//! swath long). The edge directions are where the number of lines of a convex field is smallest (the
//! minimum width of a convex polygon is attained with a side flush to an edge, rotating calipers), and
//! the 1° grid catches what is not convex; the cost is evaluated exactly for each candidate (≈ 200 layouts,
//! each `O(lines × edges)`).
//!
//! **Metrics** ([`metrics`]) are measured on the result, not assumed: covered and doubly covered
//! fractions of the field minus exclusions, under the spray pieces widened by `w/2`, and the area
//! no band covers (`unsprayed_m2`: beside the exclusions and zones, under a headland, …).
//!
//! **Zones** (no-fly areas, [`Region::with_keep_out`]) are cut out of the field like exclusions (not
//! sprayed, not counted in `field_area_m2`), but a turn or crossing that would enter one is a
//! [`LegKind::Detour`], priced in the search at its straight length plus [`DETOUR_COST_M`]; the
//! planner flies it as a verified transit leg. Zones are taken as full-height over the field (the
//! spray band is low; a conservative reading of a zone with a floor).

pub mod camera;
pub mod corridor;
pub mod follow;
pub mod keepoff;
pub mod metrics;
pub mod polygon;
pub mod prescription;
pub mod swath;

use keepoff::KeepOff;
pub use polygon::{PolygonError, Region, Ring, P2};
pub use swath::{Leg, LegKind, Line, Pattern};

/// Default cost of one turn in metres of flight: a multirotor stopping and re-accelerating at
/// 1.25 m/s² from a 5 m/s spray speed loses `v/a` = 4 s, i.e. 20 m of flight.
pub const DEFAULT_TURN_COST_M: f64 = 20.0;

/// Extra cost of a detour around a zone in the angle search (m): a climb to the transit height and
/// back down, which the straight length does not see.
pub const DETOUR_COST_M: f64 = 100.0;

/// Changes of line in `legs`: turns and the detours that replace turns.
pub fn count_turns(legs: &[Leg]) -> usize {
    legs.iter()
        .filter(|l| matches!(l.kind, LegKind::Turn | LegKind::Detour { turn: true }))
        .count()
}

/// Parameters of the layout (validated by the request parser).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Swath width `w` (m), > 0.
    pub swath_width_m: f64,
    /// Width of the headland along the outer border (m), ≥ 0.
    pub headland_m: f64,
    /// Fraction of `w` by which neighbouring swaths overlap, in `[0, 1)`.
    pub overlap: f64,
    /// Visiting order.
    pub pattern: Pattern,
    /// Line direction (°, counter-clockwise from east); None: chosen by the search.
    pub angle_deg: Option<f64>,
    /// Cost of one turn in metres of flight.
    pub turn_cost_m: f64,
    /// How far every spray band keeps off the exclusions and the widened zones (m), ≥ 0.
    pub exclusion_buffer_m: f64,
    /// How far each line is flown on beyond its first and last piece (m), ≥ 0 (a survey camera's
    /// turnaround distance; [`swath::overshoot`]).
    pub turnaround_m: f64,
    /// The box `[x0, x1, y0, y1]` the overshoots stay inside (the terrain's); None: anywhere.
    pub within: Option<[f64; 4]>,
}

/// A planned layout and its measured coverage.
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    /// Line direction used (°).
    pub angle_deg: f64,
    /// The lines (in offset order).
    pub lines: Vec<Line>,
    /// The legs in flight order.
    pub legs: Vec<Leg>,
    /// Changes of line.
    pub turns: usize,
    /// Length of the spray legs (m).
    pub spray_length_m: f64,
    /// Length of all legs (m).
    pub pattern_length_m: f64,
    /// The search's cost of this layout (m).
    pub cost_m: f64,
    /// Area of the field minus exclusions (m²).
    pub field_area_m2: f64,
    /// Measured fraction of that area under a swath.
    pub covered_fraction: f64,
    /// Measured fraction under two swaths or more.
    pub overlap_fraction: f64,
    /// Area of the field (as `field_area_m2`) under no swath (m²):
    /// `field_area_m2 · (1 − covered_fraction)`.
    pub unsprayed_m2: f64,
    /// Angles the search evaluated (1 when the angle was given).
    pub angles_evaluated: usize,
}

/// Why no layout exists.
#[derive(Clone, Debug, PartialEq)]
pub struct NoLayout {
    /// What is missing, with the numbers.
    pub detail: String,
}

/// Candidate line directions (°, in `[0, 180)`, sorted, distinct): whole degrees and edge directions.
pub fn candidate_angles(region: &Region, w: f64) -> Vec<f64> {
    let mut a: Vec<f64> = (0..180).map(f64::from).collect();
    for r in region.rings() {
        for i in 0..r.len() {
            let (p, q) = (r[i], r[(i + 1) % r.len()]);
            if (q[0] - p[0]).hypot(q[1] - p[1]) >= w {
                a.push(
                    (q[1] - p[1])
                        .atan2(q[0] - p[0])
                        .to_degrees()
                        .rem_euclid(180.0)
                        % 180.0,
                );
            }
        }
    }
    a.sort_by(f64::total_cmp);
    a.dedup_by(|x, y| (*x - *y).abs() < 1e-9);
    a
}

struct Trial {
    angle: f64,
    cost: f64,
    lines: Vec<Line>,
    legs: Vec<Leg>,
}

fn trial(region: &Region, p: &Params, angle: f64, start: P2, end: P2) -> Trial {
    let frame = region.rotated(angle.to_radians());
    let spacing = p.swath_width_m * (1.0 - p.overlap);
    let keep = KeepOff::of(&frame, p.swath_width_m, p.exclusion_buffer_m);
    let lines = swath::lines(&frame, p.swath_width_m, spacing, p.headland_m, &keep);
    let legs = swath::route(&frame, &lines, p.pattern, start, end);
    let legs = swath::overshoot(&frame, legs, p.turnaround_m, p.within);
    let cost = cost_of(&legs, p, start, end);
    Trial {
        angle,
        cost,
        lines,
        legs,
    }
}

/// Lays out the coverage of `region` (entered from `start`, left towards `end`).
pub fn layout(region: &Region, p: &Params, start: P2, end: P2) -> Result<Layout, NoLayout> {
    let angles = match p.angle_deg {
        Some(a) => vec![a.rem_euclid(180.0)],
        None => candidate_angles(region, p.swath_width_m),
    };
    let mut best: Option<Trial> = None;
    for &a in &angles {
        let t = trial(region, p, a, start, end);
        if best.as_ref().is_none_or(|b| t.cost < b.cost - 1e-9) {
            best = Some(t);
        }
    }
    let best = best
        .filter(|t| !t.legs.is_empty())
        .ok_or_else(|| NoLayout {
            detail: format!(
                "no swath line fits: the field is narrower than twice headland_m = {} everywhere",
                p.headland_m
            ),
        })?;
    let frame = region.rotated(best.angle.to_radians());
    let cover = metrics::measure(&frame, &best.lines, p.swath_width_m);
    let Trial {
        angle,
        cost,
        lines,
        legs,
    } = best;
    Ok(assembled(
        region,
        (angle, angles.len()),
        lines,
        legs,
        cost,
        cover,
    ))
}

/// The search's cost of flying `legs` from `start` to `end`: their length, [`DETOUR_COST_M`] per
/// detour, `turn_cost_m` per turn, and the entry and exit (∞ without legs).
pub(crate) fn cost_of(legs: &[Leg], p: &Params, start: P2, end: P2) -> f64 {
    let turns = count_turns(legs);
    let detours = legs
        .iter()
        .filter(|l| matches!(l.kind, LegKind::Detour { .. }))
        .count();
    let flown: f64 = legs.iter().map(Leg::length).sum::<f64>() + detours as f64 * DETOUR_COST_M;
    let d = |a: P2, b: P2| (b[0] - a[0]).hypot(b[1] - a[1]);
    match (legs.first(), legs.last()) {
        (Some(f), Some(l)) => {
            flown + turns as f64 * p.turn_cost_m + d(start, f.from) + d(l.to, end)
        }
        _ => f64::INFINITY,
    }
}

/// The layout of `legs` over `region` with its measured `cover`; `(angle_deg, angles_evaluated)`
/// as the search left them.
pub(crate) fn assembled(
    region: &Region,
    (angle_deg, angles_evaluated): (f64, usize),
    lines: Vec<Line>,
    legs: Vec<Leg>,
    cost_m: f64,
    cover: metrics::Cover,
) -> Layout {
    let field_area_m2 = if region.zones().is_empty() {
        region.area()
    } else {
        cover.area_m2
    };
    let len = |k: Option<LegKind>| -> f64 {
        legs.iter()
            .filter(|l| k.is_none_or(|k| l.kind == k))
            .map(Leg::length)
            .sum()
    };
    Layout {
        angle_deg,
        turns: count_turns(&legs),
        spray_length_m: len(Some(LegKind::Spray)),
        pattern_length_m: len(None),
        cost_m,
        field_area_m2,
        covered_fraction: cover.covered,
        unsprayed_m2: field_area_m2 * (1.0 - cover.covered),
        overlap_fraction: cover.overlap,
        angles_evaluated,
        lines,
        legs,
    }
}

/// Layout parameters for tests: swath `w`, no headland, overlap, buffer or turnaround, the angle
/// searched.
#[cfg(test)]
pub(crate) fn test_params(w: f64) -> Params {
    Params {
        swath_width_m: w,
        headland_m: 0.0,
        overlap: 0.0,
        pattern: Pattern::Boustrophedon,
        angle_deg: None,
        turn_cost_m: DEFAULT_TURN_COST_M,
        exclusion_buffer_m: 0.0,
        turnaround_m: 0.0,
        within: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params(w: f64) -> Params {
        test_params(w)
    }

    fn rect(w: f64, h: f64) -> Region {
        Region::new(vec![[0.0, 0.0], [w, 0.0], [w, h], [0.0, h]], vec![]).unwrap()
    }

    /// A concave pentagon (an arrow head with a notch at the top).
    fn arrow() -> Region {
        let pts = vec![
            [0.0, 0.0],
            [300.0, 40.0],
            [260.0, 250.0],
            [150.0, 90.0],
            [20.0, 230.0],
        ];
        Region::new(pts, vec![]).unwrap()
    }

    #[test]
    fn a_long_rectangle_is_flown_along_its_length_with_the_fewest_turns() {
        let l = layout(&rect(400.0, 100.0), &params(10.0), [0.0, 0.0], [0.0, 0.0]).unwrap();
        assert_eq!(l.angle_deg, 0.0);
        assert_eq!(l.lines.len(), 10);
        assert_eq!(l.turns, 9);
        assert!(
            (l.spray_length_m - 4000.0).abs() < 1e-6,
            "{}",
            l.spray_length_m
        );
        assert!(
            l.covered_fraction > 0.999 && l.overlap_fraction < 1e-9,
            "{l:?}"
        );
        assert!(l.angles_evaluated >= 180);
    }

    #[test]
    fn a_rotated_rectangle_gets_its_edge_direction_which_no_whole_degree_matches() {
        let a = 23.4f64.to_radians();
        let (c, s) = (a.cos(), a.sin());
        let pts = [[0.0, 0.0], [400.0, 0.0], [400.0, 100.0], [0.0, 100.0]]
            .map(|p: [f64; 2]| [500.0 + p[0] * c - p[1] * s, 100.0 + p[0] * s + p[1] * c]);
        let l = layout(
            &Region::new(pts.to_vec(), vec![]).unwrap(),
            &params(10.0),
            [0.0, 0.0],
            [0.0, 0.0],
        )
        .unwrap();
        assert!((l.angle_deg - 23.4).abs() < 1e-6, "{}", l.angle_deg);
        assert_eq!(l.lines.len(), 10);
        assert!(l.covered_fraction > 0.999);
    }

    #[test]
    fn an_exclusion_is_not_sprayed_and_its_lines_cross_it() {
        let r = Region::new(
            vec![[0.0, 0.0], [200.0, 0.0], [200.0, 100.0], [0.0, 100.0]],
            vec![vec![
                [80.0, 30.0],
                [120.0, 30.0],
                [120.0, 70.0],
                [80.0, 70.0],
            ]],
        )
        .unwrap();
        let p = Params {
            angle_deg: Some(0.0),
            ..params(10.0)
        };
        let l = layout(&r, &p, [0.0, 0.0], [0.0, 0.0]).unwrap();
        assert_eq!(
            l.legs.iter().filter(|g| g.kind == LegKind::Cross).count(),
            4
        );
        assert!(
            (l.spray_length_m - (10.0 * 200.0 - 4.0 * 40.0)).abs() < 1e-6,
            "{}",
            l.spray_length_m
        );
        assert!(l.covered_fraction > 0.999, "{l:?}");
        for g in l.legs.iter().filter(|g| g.kind == LegKind::Spray) {
            let m = [(g.from[0] + g.to[0]) / 2.0, (g.from[1] + g.to[1]) / 2.0];
            assert!(r.contains(m), "spray midpoint {m:?} in the exclusion");
        }
    }

    #[test]
    fn a_concave_field_is_covered_to_99_percent_with_overlap_only_where_bands_meet_slanted_edges() {
        let r = arrow();
        for pattern in [Pattern::Boustrophedon, Pattern::Snake] {
            let l = layout(
                &r,
                &Params {
                    pattern,
                    ..params(8.0)
                },
                [0.0, 0.0],
                [0.0, 0.0],
            )
            .unwrap();
            assert!(l.covered_fraction >= 0.99, "{pattern:?}: {l:?}");
            assert!(
                l.overlap_fraction < 0.01,
                "{pattern:?}: {}",
                l.overlap_fraction
            );
            assert!(l.spray_length_m * 8.0 >= 0.99 * r.area());
        }
    }

    #[test]
    fn a_headland_leaves_its_strip_unsprayed_and_the_metrics_say_so() {
        let p = Params {
            headland_m: 10.0,
            angle_deg: Some(0.0),
            ..params(10.0)
        };
        let l = layout(&rect(200.0, 100.0), &p, [0.0, 0.0], [0.0, 0.0]).unwrap();
        assert_eq!(l.lines.len(), 8);
        assert!(
            (l.spray_length_m - 8.0 * 180.0).abs() < 1e-6,
            "{}",
            l.spray_length_m
        );
        assert!(
            (l.covered_fraction - 180.0 * 80.0 / 20_000.0).abs() < 1e-3,
            "{}",
            l.covered_fraction
        );
        let p = Params {
            headland_m: 60.0,
            ..p
        };
        assert!(layout(&rect(200.0, 100.0), &p, [0.0, 0.0], [0.0, 0.0])
            .unwrap_err()
            .detail
            .contains("narrower"));
    }

    #[test]
    fn overlap_narrows_the_spacing_and_is_measured() {
        let p = Params {
            overlap: 0.2,
            angle_deg: Some(0.0),
            ..params(10.0)
        };
        let l = layout(&rect(100.0, 98.0), &p, [0.0, 0.0], [0.0, 0.0]).unwrap();
        assert_eq!(l.lines.len(), 12); // (12 − 1)·8 + 10 = 98
        assert!(
            (l.overlap_fraction - 11.0 * 2.0 / 98.0).abs() < 1e-3,
            "{}",
            l.overlap_fraction
        );
    }

    #[test]
    fn a_zone_across_a_rectangle_is_cut_out_and_the_gaps_over_it_become_detours() {
        let zone = crate::airspace::Zone {
            name: None,
            shape: crate::airspace::Shape::Disc {
                center: [100.0, 50.0],
                radius: 15.0,
            },
            buffer: 0.0,
            floor: f64::NEG_INFINITY,
            ceiling: f64::INFINITY,
        };
        let r = rect(200.0, 100.0).with_keep_out(std::slice::from_ref(&zone), 5.0);
        let p = Params {
            angle_deg: Some(0.0),
            ..params(10.0)
        };
        let l = layout(&r, &p, [0.0, 0.0], [0.0, 0.0]).unwrap();
        // the bands of the lines at v = 35, 45, 55, 65 meet the zone widened to 20 m: each line is
        // cut once (the bands [20, 30] and [70, 80] only touch it)
        let detours = l
            .legs
            .iter()
            .filter(|g| g.kind == LegKind::Detour { turn: false })
            .count();
        assert_eq!(detours, 4, "{:?}", l.legs);
        for g in l.legs.iter().filter(|g| g.kind == LegKind::Spray) {
            // the nearest point of the band [u0, u1] × [v − 5, v + 5] to the centre
            let (u0, u1) = (g.from[0].min(g.to[0]), g.from[0].max(g.to[0]));
            let du = (100.0 - 100.0f64.clamp(u0, u1)).abs();
            let dv = ((50.0 - g.from[1]).abs() - 5.0).max(0.0);
            let d = du.hypot(dv);
            assert!(
                d >= 20.0 - 1e-6,
                "the band of {g:?} is {d} m from the centre"
            );
        }
        // the area inside the widened zone is not counted: 20 000 − π·20² up to the strip rule
        let want = 20_000.0 - std::f64::consts::PI * 400.0;
        assert!(
            (l.field_area_m2 - want).abs() < 0.005 * want,
            "{}",
            l.field_area_m2
        );
        // unsprayed: the four gaps' rectangles 10 m × 2√(20² − dv²) (dv = 10, 0, 0, 10) minus the disc
        let gaps = 10.0 * (4.0 * 300f64.sqrt() + 2.0 * 40.0);
        let unsprayed = gaps - std::f64::consts::PI * 400.0;
        assert!(
            (l.unsprayed_m2 - unsprayed).abs() < 0.01 * unsprayed,
            "{} vs {unsprayed}",
            l.unsprayed_m2
        );
        assert!(l.covered_fraction >= 0.98, "{l:?}");
        assert_eq!(l.turns, 9);
    }

    #[test]
    fn the_same_request_gives_the_same_layout_bit_for_bit() {
        let r = arrow();
        let a = layout(&r, &params(7.0), [5.0, 5.0], [300.0, 0.0]).unwrap();
        let b = layout(&r, &params(7.0), [5.0, 5.0], [300.0, 0.0]).unwrap();
        assert_eq!(a, b);
    }
}
