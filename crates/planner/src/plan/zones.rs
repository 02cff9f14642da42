//! What the pipeline does about no-fly zones besides pricing them: the margin the cost keeps from
//! them, the walled-goal shortcut, and the reason an infeasible result gives.

use crate::scenario::PlanSpec;
use uavplan_core::airspace::walls::walled_off;
use uavplan_core::terrain::Terrain;
use uavplan_core::verify::Verification;

/// The cost's distance from zones (m): a quarter of the spacing of the cost's curve samples (the curve
/// between two clear samples can bulge into a zone by about that much around a corner), at least
/// half a metre, and at least half the waypoint spacing (the flown chords cut the curve's bends).
pub(super) fn margin(spec: &PlanSpec, samples: usize) -> f64 {
    if spec.airspace.is_empty() {
        return 0.0;
    }
    let sample_spacing = 1.5 * spec.mission.straight_distance() / samples.max(1) as f64;
    (0.25 * sample_spacing)
        .max(0.5)
        .max(0.5 * spec.planner.waypoint_spacing_m)
}

/// True when full-height zones provably separate start from goal ([`walled_off`]).
pub(super) fn walled(spec: &PlanSpec) -> bool {
    !spec.airspace.is_empty()
        && walled_off(
            &spec.airspace,
            spec.terrain.extent(),
            spec.mission.start(),
            spec.mission.goal(),
        )
}

/// Why the returned path is infeasible, in words (None when it is feasible).
pub(super) fn reason(spec: &PlanSpec, v: &Verification, walled: bool) -> Option<String> {
    if walled {
        return Some("the no-fly zones wall the goal off: every path from start to goal crosses a zone that spans all heights of the box, so no search was run".into());
    }
    if v.feasible {
        return None;
    }
    let at = |p: [f64; 3]| format!("({:.1}, {:.1}, {:.1})", p[0], p[1], p[2]);
    Some(match (&v.zone_violation, v.first_violation) {
        (Some(z), _) => format!(
            "the best path found enters {} at {}",
            spec.airspace.zones[z.zone].label(z.zone),
            at(z.position)
        ),
        (None, Some(p)) if !v.inside_box => {
            format!("the best path found leaves the box at {}", at(p))
        }
        (None, Some(p)) => format!(
            "the best path found breaks the terrain clearance or ceiling at {}",
            at(p)
        ),
        (None, None) => "the verifier could not certify the path".into(),
    })
}

#[cfg(test)]
mod tests {
    use crate::scenario::{parse_request, Limits, PlanSpec, PAPER_SCENARIOS};
    use std::sync::atomic::AtomicBool;
    use uavplan_core::airspace::{Shape, Zone};

    fn s1() -> PlanSpec {
        parse_request(PAPER_SCENARIOS[0].1)
            .unwrap()
            .into_spec(&Limits::default())
            .unwrap()
    }

    fn cylinder(center: [f64; 2], radius: f64, ceiling: f64) -> Zone {
        Zone {
            name: Some("mast".into()),
            shape: Shape::Disc { center, radius },
            buffer: 0.0,
            floor: f64::NEG_INFINITY,
            ceiling,
        }
    }

    fn plan(spec: &PlanSpec) -> super::super::PlanResult {
        super::super::plan(
            spec,
            &mut uavplan_optim::NoObserver,
            &AtomicBool::new(false),
        )
    }

    #[test]
    fn a_cylinder_across_the_best_route_is_avoided_and_the_path_verifies_clear_of_it() {
        let mut spec = s1();
        let free = plan(&spec);
        assert!(free.feasible);
        let mid = free.waypoints[free.waypoints.len() / 2];
        spec.airspace
            .zones
            .push(cylinder([mid[0], mid[1]], 8.0, f64::INFINITY));
        let r = plan(&spec);
        assert!(r.feasible, "{:?}", r.infeasible_reason);
        assert!(spec.airspace.first_violation(&r.waypoints).is_none());
        assert!(
            r.length_m > free.length_m,
            "{} vs {}",
            r.length_m,
            free.length_m
        );
        assert!(r.infeasible_reason.is_none());
    }

    /// 24 overlapping cylinders of radius 3 m on a circle of 8 m around the goal.
    fn ring_around_goal(spec: &mut PlanSpec, ceiling: f64) {
        let g = spec.mission.goal();
        spec.airspace.zones = (0..24)
            .map(|k| {
                let t = k as f64 * std::f64::consts::TAU / 24.0;
                cylinder([g[0] + 8.0 * t.cos(), g[1] + 8.0 * t.sin()], 3.0, ceiling)
            })
            .collect();
    }

    #[test]
    fn zones_that_wall_the_goal_off_finish_at_once_infeasible_with_a_reason() {
        let mut spec = s1();
        ring_around_goal(&mut spec, f64::INFINITY);
        let r = plan(&spec);
        assert!(!r.feasible);
        assert!(r.infeasible_reason.unwrap().contains("wall the goal off"));
        assert_eq!(r.iterations, 0);
        assert!(r.elapsed_ms < 2000.0, "{}", r.elapsed_ms);
    }

    #[test]
    fn a_ring_with_a_ceiling_below_the_box_top_is_overflown_not_walled() {
        let mut spec = s1();
        ring_around_goal(&mut spec, 150.0);
        let r = plan(&spec);
        assert!(r.feasible, "{:?}", r.infeasible_reason);
        assert!(spec.airspace.first_violation(&r.waypoints).is_none());
    }
}
