//! `vehicle` parsing: the kinds, their defaults, and every refusal named by its pointer.

use crate::scenario::{parse_request, Limits, PlanRequest};
use serde_json::{json, Value};
use uavplan_core::energy::{FixedWing, Multirotor, Vehicle};

fn s1_with(vehicle: Value) -> Result<PlanRequest, String> {
    let text = include_str!("../../../../../examples/scenarios/paper-s1.json");
    let mut v: Value = serde_json::from_str(text).unwrap();
    v["vehicle"] = vehicle;
    parse_request(&v.to_string())
}

fn vehicle(v: Value) -> Vehicle {
    s1_with(v)
        .unwrap()
        .into_spec(&Limits::default())
        .unwrap()
        .vehicle
}

/// `(pointer, detail)` of every rejection of the request with `v` as its vehicle.
fn refused(v: Value) -> Vec<(String, String)> {
    let r = s1_with(v)
        .unwrap()
        .into_spec(&Limits::default())
        .unwrap_err();
    r.errors
        .into_iter()
        .map(|e| (e.pointer, e.detail))
        .collect()
}

#[test]
fn no_vehicle_an_empty_one_and_kind_fixed_wing_are_all_the_papers_aircraft() {
    let paper = Vehicle::FixedWing(FixedWing::default());
    for v in [Value::Null, json!({}), json!({"kind": "fixed_wing"})] {
        assert_eq!(vehicle(v.clone()), paper, "{v}");
    }
    let fast = vehicle(json!({"speed_mps": 20, "battery_wh": 900}));
    let want = FixedWing {
        speed_mps: 20.0,
        battery_wh: Some(900.0),
        ..FixedWing::default()
    };
    assert_eq!(fast, Vehicle::FixedWing(want));
}

#[test]
fn a_multirotor_takes_the_40_l_class_defaults_for_every_field_it_is_not_given() {
    let v = vehicle(json!({"kind": "multirotor", "tank_l": 20, "rotor_count": 6}));
    let d = Multirotor::default();
    let want = Multirotor {
        tank_l: 20.0,
        rotor_count: 6,
        ..d
    };
    assert_eq!(v, Vehicle::Multirotor(want));
    assert_eq!(v.battery_wh(), Some(d.battery_wh));
    assert_eq!(v.cruise_speed_mps(), d.cruise_speed_mps);
}

#[test]
fn an_unknown_kind_is_refused_naming_the_two_kinds() {
    let e = s1_with(json!({"kind": "helicopter"})).unwrap_err();
    assert!(
        e.contains("helicopter") && e.contains("fixed_wing") && e.contains("multirotor"),
        "{e}"
    );
}

#[test]
fn fields_of_the_other_kind_are_refused_each_under_its_own_pointer() {
    let e = refused(json!({"kind": "multirotor", "mass_kg": 90, "span_m": 2, "tank_l": 30}));
    let ptrs: Vec<&str> = e.iter().map(|(p, _)| p.as_str()).collect();
    assert_eq!(ptrs, ["#/vehicle/mass_kg", "#/vehicle/span_m"]);
    assert!(e[0].1.contains("\"multirotor\""), "{}", e[0].1);
    let e = refused(json!({"tank_l": 30, "service_time_s": 60, "speed_mps": 12}));
    let ptrs: Vec<&str> = e.iter().map(|(p, _)| p.as_str()).collect();
    assert_eq!(ptrs, ["#/vehicle/tank_l", "#/vehicle/service_time_s"]);
    assert!(
        e[1].1.contains("\"fixed_wing\" (the default)"),
        "{}",
        e[1].1
    );
}

#[test]
fn a_zero_or_negative_multirotor_value_is_refused_naming_the_field_and_its_range() {
    for f in [
        "empty_mass_kg",
        "rotor_radius_m",
        "battery_wh",
        "tank_l",
        "liquid_density_kg_l",
        "cruise_speed_mps",
        "max_spray_speed_mps",
        "max_flow_l_min",
        "vertical_speed_mps",
        "max_wind_mps",
    ] {
        for bad in [0.0, -1.0] {
            let e = refused(json!({"kind": "multirotor", f: bad}));
            assert_eq!(e.len(), 1, "{f} = {bad}: {e:?}");
            assert_eq!(e[0].0, format!("#/vehicle/{f}"));
            assert!(e[0].1.contains("must be between 0.001 and"), "{}", e[0].1);
        }
    }
    let e = refused(json!({"kind": "multirotor", "rotor_count": 0}));
    assert_eq!(
        e,
        [(
            "#/vehicle/rotor_count".into(),
            "0 is below the minimum 1".into()
        )]
    );
    let e = refused(json!({"kind": "multirotor", "rotor_count": 65}));
    assert_eq!(
        e,
        [(
            "#/vehicle/rotor_count".into(),
            "65 exceeds the limit 64".into()
        )]
    );
    let e = refused(json!({"kind": "multirotor", "service_time_s": -1}));
    assert_eq!(e[0].0, "#/vehicle/service_time_s");
    let idle = vehicle(json!({"kind": "multirotor", "service_time_s": 0}));
    assert!(matches!(idle, Vehicle::Multirotor(m) if m.service_time_s == 0.0));
}

#[test]
fn a_multirotor_request_written_back_to_json_parses_into_the_same_vehicle() {
    let r = s1_with(json!({"kind": "multirotor", "tank_l": 25})).unwrap();
    let again = parse_request(&serde_json::to_string(&r).unwrap()).unwrap();
    assert_eq!(again.vehicle, r.vehicle);
    let text = serde_json::to_value(&r.vehicle).unwrap();
    assert_eq!(text, json!({"kind": "multirotor", "tank_l": 25.0}));
}

#[test]
fn a_pump_is_a_multirotor_field_for_spraying_jobs_and_each_bad_value_is_named() {
    let pump = json!({"servo": 9, "pwm_min": 1100, "pwm_max": 1900});
    let pointers = |v: Value| -> Vec<String> { refused(v).into_iter().map(|e| e.0).collect() };
    assert_eq!(pointers(json!({"pump": pump})), ["#/vehicle/pump"]);
    let no_job = pointers(json!({"kind": "multirotor", "pump": pump}));
    assert_eq!(no_job, ["#/vehicle/pump"], "s1 has no spraying job");
    let bad =
        json!({"kind": "multirotor", "pump": {"servo": 40, "pwm_min": 1100, "pwm_max": 1000}});
    assert_eq!(
        pointers(bad),
        [
            "#/vehicle/pump/servo",
            "#/vehicle/pump/pwm_max",
            "#/vehicle/pump"
        ]
    );
    let unknown = json!({"kind": "multirotor", "pump": {"servo": 9, "pwm_min": 1100, "pwm_max": 1900, "pin": 3}});
    assert!(
        s1_with(unknown).is_err(),
        "an unknown pump field is refused"
    );
}
