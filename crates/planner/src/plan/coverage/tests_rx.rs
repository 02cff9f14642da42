//! Prescription jobs (`mission.coverage.prescription`): each zone sprayed at its rate, the pump's
//! flow limiting the speed where the rate is high, rate-0 parts left unsprayed, the liquid per
//! feature and per sortie; judged from the result's waypoints and the request's rectangles.

use super::tests_more::{assert_refused_at, run};
use super::SegmentKind;
use crate::plan::PlanResult;
use crate::scenario::{parse_request, Limits, PlanSpec};
use serde_json::{json, Value};

const EXAMPLE: &str = include_str!("../../../../../examples/scenarios/spray-prescription.json");

fn spec_of(v: &Value) -> PlanSpec {
    parse_request(&v.to_string())
        .unwrap()
        .into_spec(&Limits::default())
        .unwrap()
}

/// A feature: the rectangle `[x0, x1] × [0, 600]` at `rate`.
fn strip(x0: f64, x1: f64, rate: f64) -> Value {
    json!({"type": "Feature", "properties": {"rate_l_ha": rate}, "geometry": {"type": "Polygon",
        "coordinates": [[[x0, 0], [x1, 0], [x1, 600], [x0, 600], [x0, 0]]]}})
}

/// The example's field with vertical strips of `features` (given as `(x0, x1, rate)`), lines
/// along x so that every line crosses the strips.
fn strips(features: &[(f64, f64, f64)], default: f64) -> (PlanSpec, PlanResult) {
    let mut v: Value = serde_json::from_str(EXAMPLE).unwrap();
    let fs: Vec<Value> = features.iter().map(|f| strip(f.0, f.1, f.2)).collect();
    let c = &mut v["mission"]["coverage"];
    c["prescription"] = json!({"type": "FeatureCollection", "features": fs});
    c["default_rate_l_ha"] = json!(default);
    c["angle_deg"] = json!(0);
    let spec = spec_of(&v);
    let r = run(&spec);
    assert!(r.feasible, "{:?}", r.infeasible_reason);
    (spec, r)
}

/// Each spray segment as `(x_min, x_max, horizontal length, rate, speed, flow)`.
fn spray(r: &PlanResult) -> Vec<(f64, f64, f64, f64, f64, f64)> {
    let w = &r.waypoints;
    (r.segments.as_ref().unwrap().iter())
        .filter(|s| s.kind == SegmentKind::Spray)
        .map(|s| {
            let xs = w[s.from..=s.to].iter().map(|p| p[0]);
            let lo = xs.clone().fold(f64::INFINITY, f64::min);
            let hi = xs.fold(f64::NEG_INFINITY, f64::max);
            let len: f64 = (w[s.from..=s.to].windows(2))
                .map(|e| (e[1][0] - e[0][0]).hypot(e[1][1] - e[0][1]))
                .sum();
            let num = |x: Option<f64>| x.unwrap();
            (
                lo,
                hi,
                len,
                num(s.rate_l_ha),
                num(s.speed_mps),
                num(s.flow_l_min),
            )
        })
        .collect()
}

#[test]
fn a_three_rate_prescription_sprays_each_zone_at_its_rate_and_the_pump_limits_the_speed_where_the_rate_is_high(
) {
    let zones = [
        (0.0, 280.0, 10.0),
        (280.0, 400.0, 25.0),
        (400.0, 600.0, 80.0),
    ];
    let (spec, r) = strips(&zones, 0.0);
    let segs = spray(&r);
    let mut by_zone = [0.0; 3];
    for &(lo, hi, len, rate, speed, flow) in &segs {
        let k = zones
            .iter()
            .position(|z| lo >= z.0 - 1e-6 && hi <= z.1 + 1e-6)
            .expect("a spray segment crosses a zone boundary");
        assert_eq!(rate, zones[k].2);
        assert!((flow - rate * 8.0 * speed * 0.006).abs() < 1e-9);
        if rate == 80.0 {
            // the pump binds: 12 L/min at 80 L/ha on 8 m is 3.125 m/s, below the 7 m/s limit
            assert!(
                (flow - 12.0).abs() < 1e-9 && (speed - 3.125).abs() < 1e-9,
                "{speed}"
            );
        } else {
            assert!((speed - 7.0).abs() < 1e-12 && flow < 12.0, "{speed} {flow}");
        }
        by_zone[k] += len;
    }
    // the speed changes within a line: two spray segments meet at a zone boundary
    let seg = r.segments.as_ref().unwrap();
    let changes = seg
        .windows(2)
        .filter(|w| w.iter().all(|s| s.kind == SegmentKind::Spray))
        .filter(|w| w[0].speed_mps != w[1].speed_mps)
        .count();
    assert!(changes >= 10, "{changes} speed changes inside lines");
    let c = r.coverage.as_ref().unwrap();
    let rates = c.rates.as_ref().unwrap();
    assert_eq!(rates.len(), 3);
    let mut total = 0.0;
    for (k, q) in rates.iter().enumerate() {
        let liquid = zones[k].2 * 8.0 * by_zone[k] / 1e4;
        assert_eq!(q.feature, k);
        assert!(
            (q.liquid_l / liquid - 1.0).abs() < 1e-9,
            "{k}: {q:?} vs {liquid}"
        );
        assert!((q.sprayed_m2 / q.area_m2 - 1.0).abs() < 0.06, "{q:?}");
        total += liquid;
    }
    assert!((c.liquid_l.unwrap() / total - 1.0).abs() < 1e-9);
    let area: f64 = rates.iter().map(|q| q.area_m2).sum();
    let field = spec.coverage.as_ref().unwrap().region.area();
    assert!((area / field - 1.0).abs() < 1e-3, "{area} vs {field}");
    let s = r.sorties.as_ref().unwrap();
    let sum: f64 = s.list.iter().map(|q| q.liquid_l.unwrap()).sum();
    assert!((sum / total - 1.0).abs() < 1e-9);
    assert!(s.list.iter().all(|q| q.liquid_l.unwrap() <= 40.0));
    assert!(
        s.count <= (total / 40.0).ceil() as usize + 1,
        "{} sorties for {total} L",
        s.count
    );
}

#[test]
fn a_rate_zero_default_leaves_the_field_outside_the_features_unsprayed() {
    let (_, r) = strips(&[(300.0, 400.0, 20.0)], 0.0);
    let segs = spray(&r);
    assert!(!segs.is_empty());
    for &(lo, hi, _, rate, _, _) in &segs {
        assert!(
            lo >= 300.0 - 1e-6 && hi <= 400.0 + 1e-6,
            "sprays {lo}..{hi}"
        );
        assert_eq!(rate, 20.0);
    }
    let c = r.coverage.as_ref().unwrap();
    let q = c.rates.as_ref().unwrap()[0];
    let len: f64 = segs.iter().map(|s| s.2).sum();
    assert!(
        (c.spray_length_m - len).abs() < 1e-6,
        "{} vs {len}",
        c.spray_length_m
    );
    assert!((q.sprayed_m2 - 8.0 * len).abs() < 1e-6);
    assert!((q.liquid_l - c.liquid_l.unwrap()).abs() < 1e-9);
    // the default rate sprays the rest when it is not 0
    let (_, all) = strips(&[(300.0, 400.0, 20.0)], 10.0);
    let outside: f64 = spray(&all)
        .iter()
        .filter(|s| s.3 == 10.0)
        .map(|s| s.2)
        .sum();
    assert!(outside > len, "{outside} m at the default rate");
}

#[test]
fn the_bundled_prescription_example_plans_each_feature_within_its_tank_and_rates() {
    let spec = spec_of(&serde_json::from_str(EXAMPLE).unwrap());
    let r = run(&spec);
    assert!(r.feasible, "{:?}", r.infeasible_reason);
    let c = r.coverage.as_ref().unwrap();
    let rates = c.rates.as_ref().unwrap();
    let want = [10.0, 25.0, 80.0];
    for (q, w) in rates.iter().zip(want) {
        assert_eq!(q.rate_l_ha, w);
        assert!(q.sprayed_m2 > 0.9 * q.area_m2, "{q:?}");
    }
    let segs = spray(&r);
    assert!(segs
        .iter()
        .any(|s| s.3 == 80.0 && (s.4 - 3.125).abs() < 1e-9));
    assert!(segs.iter().all(|s| s.3 > 0.0));
}

/// A change to a request.
type Edit = Box<dyn Fn(&mut Value)>;

fn feature0(v: &mut Value) -> &mut Value {
    &mut v["mission"]["coverage"]["prescription"]["features"][0]
}

/// The bad prescriptions and the pointer each is refused at (also used by the API test).
pub(crate) fn bad_cases() -> Vec<(Edit, &'static str, &'static str)> {
    vec![
        (
            Box::new(|v| v["mission"]["coverage"]["rate_l_ha"] = json!(20)),
            "#/mission/coverage/rate_l_ha",
            "not both",
        ),
        (
            Box::new(|v| v["mission"]["coverage"]["rate_l_ha"] = json!(20)),
            "#/mission/coverage/prescription",
            "not both",
        ),
        (
            Box::new(|v| {
                let f = &mut v["mission"]["coverage"]["prescription"]["features"];
                let moved = strip(250.0, 300.0, 5.0);
                f.as_array_mut().unwrap().push(moved);
            }),
            "#/mission/coverage/prescription/features/3",
            "features 0 and 3 overlap",
        ),
        (
            Box::new(|v| feature0(v)["properties"]["rate_l_ha"] = json!(-5)),
            "#/mission/coverage/prescription/features/0/properties/rate_l_ha",
            "finite number in [0, 1000]",
        ),
        (
            Box::new(|v| feature0(v)["properties"]["rate_l_ha"] = json!("lots")),
            "#/mission/coverage/prescription/features/0/properties/rate_l_ha",
            "finite number",
        ),
        (
            Box::new(|v| {
                feature0(v)["properties"]
                    .as_object_mut()
                    .unwrap()
                    .remove("rate_l_ha");
            }),
            "#/mission/coverage/prescription/features/0/properties/rate_l_ha",
            "needs a rate_l_ha",
        ),
        (
            Box::new(|v| {
                feature0(v)["geometry"] = json!({"type": "Point", "coordinates": [300, 300]})
            }),
            "#/mission/coverage/prescription/features/0/geometry",
            "Polygon or MultiPolygon",
        ),
        (
            Box::new(|v| v["vehicle"] = json!({"tank_l": 40})),
            "#/vehicle/kind",
            "mission.coverage.prescription needs vehicle.kind",
        ),
        (
            Box::new(|v| v["vehicle"] = json!({"kind": "multirotor"})),
            "#/vehicle/tank_l",
            "mission.coverage.prescription needs the aircraft's tank size",
        ),
        (
            Box::new(|v| v["mission"]["coverage"]["default_rate_l_ha"] = json!(-1)),
            "#/mission/coverage/default_rate_l_ha",
            "between 0 and 1000",
        ),
    ]
}

#[test]
fn bad_prescriptions_are_refused_with_the_pointer_of_the_feature_or_field() {
    for (edit, ptr, want) in bad_cases() {
        let mut v: Value = serde_json::from_str(EXAMPLE).unwrap();
        edit(&mut v);
        assert_refused_at(&v, ptr, want);
    }
}
