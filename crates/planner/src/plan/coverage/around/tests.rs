use super::super::straight::tests::spec_of as leg;
use super::super::tests_more::ridge_with;
use super::*;
use serde_json::json;
use uavplan_core::geom::dist;

/// The ridge example with a no-fly cylinder of radius 20 m (buffer 3) at (300, 330).
fn with_cylinder() -> PlanSpec {
    ridge_with(|v| {
        v["airspace"] = json!({"buffer_m": 3,
            "no_fly": [{"kind": "cylinder", "center": [300, 330], "radius_m": 20}]});
    })
}

fn at(spec: &PlanSpec, x: f64, y: f64, up: f64) -> [f64; 3] {
    [x, y, spec.terrain.height(x, y) + up]
}

#[test]
fn a_detour_across_a_cylinder_goes_round_it_on_the_shorter_side_and_verifies() {
    let spec = with_cylinder();
    // both ends 28 m from the centre (the widened zone's 23 m + the 5 m standoff), across it
    let (a, b) = (at(&spec, 272.0, 325.0, 25.0), at(&spec, 328.0, 325.0, 25.0));
    let sub = leg(&spec, a, b);
    let r = around(&sub).expect("a way round");
    assert_eq!(r.chosen, "around");
    assert!(
        r.feasible && r.verification.feasible,
        "{:?}",
        r.verification
    );
    assert_eq!((r.waypoints[0], *r.waypoints.last().unwrap()), (a, b));
    // an independent look: every waypoint pair kept off the widened zone
    for w in r.waypoints.windows(2) {
        let d = dist_to_segment([300.0, 330.0], [w[0][0], w[0][1]], [w[1][0], w[1][1]]);
        assert!(d >= 23.0, "{w:?} comes {d} m near the centre");
    }
    // the shorter side is the south one (the ends are 5 m south of the centre)
    assert!(
        r.waypoints.iter().all(|p| p[1] <= 330.0 + 1e-9),
        "{:?}",
        r.waypoints
    );
    // less than half the way round the 25 m circle (the ends are 28 m out: tangents)
    let half = PI * 25.0;
    assert!(
        r.length_m > dist(&a, &b) && r.length_m < 1.1 * half,
        "{}",
        r.length_m
    );
}

#[test]
fn a_leg_that_meets_no_cylinder_or_two_is_left_to_the_pipeline() {
    let spec = with_cylinder();
    let sub = leg(
        &spec,
        at(&spec, 100.0, 500.0, 25.0),
        at(&spec, 200.0, 500.0, 25.0),
    );
    assert!(around(&sub).is_none());
    let two = ridge_with(|v| {
        v["airspace"] = json!({"no_fly": [
            {"kind": "cylinder", "center": [280, 330], "radius_m": 10},
            {"kind": "cylinder", "center": [320, 330], "radius_m": 10}]});
    });
    let sub = leg(
        &two,
        at(&two, 250.0, 330.0, 25.0),
        at(&two, 350.0, 330.0, 25.0),
    );
    assert!(around(&sub).is_none());
}

#[test]
fn a_polygon_zone_far_from_the_leg_does_not_stop_the_way_round_and_one_on_it_does() {
    let with = |x: f64, y: f64| {
        ridge_with(|v| {
            v["airspace"] = json!({"buffer_m": 3, "no_fly": [
                {"kind": "cylinder", "center": [300, 330], "radius_m": 20},
                {"kind": "polygon",
                 "vertices": [[x, y], [x + 20.0, y], [x + 20.0, y + 20.0], [x, y + 20.0]]}]});
        })
    };
    for ((x, y), round) in [((450.0, 500.0), true), ((310.0, 300.0), false)] {
        let spec = with(x, y);
        let sub = leg(
            &spec,
            at(&spec, 272.0, 325.0, 25.0),
            at(&spec, 328.0, 325.0, 25.0),
        );
        assert_eq!(around(&sub).is_some(), round, "polygon at ({x}, {y})");
    }
}
