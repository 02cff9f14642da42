//! Coverage with zones and batteries, and fields that cannot be laid out; judged from the waypoints
//! with checks written here (segment–disc distance, the energy model over each sortie's waypoints).

use super::SegmentKind;
use crate::plan::{plan, PlanResult};
use crate::scenario::{parse_request, Limits, PlanSpec};
use std::sync::atomic::AtomicBool;
use uavplan_core::energy::Vehicle;
use uavplan_core::terrain::Terrain;

pub(super) fn ridge_with(edit: impl FnOnce(&mut serde_json::Value)) -> PlanSpec {
    let text = include_str!("../../../../../examples/scenarios/coverage-ridge.json");
    let mut v: serde_json::Value = serde_json::from_str(text).unwrap();
    edit(&mut v);
    parse_request(&v.to_string())
        .unwrap()
        .into_spec(&Limits::default())
        .unwrap()
}

/// Asserts that request `v` is refused with an error at `ptr` whose detail mentions `want`.
pub(super) fn assert_refused_at(v: &serde_json::Value, ptr: &str, want: &str) {
    let e = parse_request(&v.to_string())
        .unwrap()
        .into_spec(&Limits::default())
        .unwrap_err();
    let hit = e.errors.iter().find(|e| e.pointer == ptr);
    assert!(
        hit.is_some_and(|e| e.detail.contains(want)),
        "{ptr}: {:?}",
        e.errors
    );
}

pub(super) fn run(spec: &PlanSpec) -> PlanResult {
    plan(
        spec,
        &mut |_: &uavplan_optim::Snapshot<'_>| {},
        &AtomicBool::new(false),
    )
}

/// Smallest horizontal distance from `c` to the polyline (exact per segment).
fn min_dist(pts: &[[f64; 3]], c: [f64; 2]) -> f64 {
    pts.windows(2)
        .map(|w| {
            let (dx, dy) = (w[1][0] - w[0][0], w[1][1] - w[0][1]);
            let l2 = dx * dx + dy * dy;
            let t = if l2 == 0.0 {
                0.0
            } else {
                (((c[0] - w[0][0]) * dx + (c[1] - w[0][1]) * dy) / l2).clamp(0.0, 1.0)
            };
            (w[0][0] + t * dx - c[0]).hypot(w[0][1] + t * dy - c[1])
        })
        .fold(f64::INFINITY, f64::min)
}

fn kinds(r: &PlanResult) -> Vec<SegmentKind> {
    r.segments
        .as_ref()
        .unwrap()
        .iter()
        .map(|s| s.kind)
        .collect()
}

#[test]
fn a_zone_inside_the_field_cuts_the_lines_and_is_flown_around_not_through() {
    let (c, radius) = ([300.0, 330.0], 25.0);
    let spec = ridge_with(|v| {
        v["airspace"] = serde_json::json!({"no_fly": [
            {"kind": "cylinder", "center": c, "radius_m": radius}]});
        v["mission"]["coverage"]["angle_deg"] = serde_json::json!(0);
    });
    let r = run(&spec);
    let cov = r.coverage.as_ref().unwrap();
    assert!(r.feasible, "{:?} {:?}", r.infeasible_reason, cov.note);
    assert!(
        min_dist(&r.waypoints, c) >= radius,
        "{} m from the centre",
        min_dist(&r.waypoints, c)
    );
    // the zone's area is not counted, the rest is still covered
    let free = ridge_with(|_| {}).coverage.unwrap().region.area();
    assert!(
        cov.field_area_m2 < free - 0.9 * std::f64::consts::PI * radius * radius,
        "{} vs {free}",
        cov.field_area_m2
    );
    assert!(cov.covered_fraction >= 0.97, "{cov:?}");
    // detours: transit legs between spray lines, not only at the ends
    let k = kinds(&r);
    let inner = k[1..k.len() - 1]
        .iter()
        .filter(|k| **k == SegmentKind::Transit)
        .count();
    assert!(inner >= 2, "{k:?}");
}

#[test]
fn a_battery_too_small_for_one_line_is_an_infeasible_result_naming_the_capacity_needed() {
    let spec = ridge_with(|v| v["vehicle"] = serde_json::json!({"battery_wh": 50}));
    let r = run(&spec);
    assert!(!r.feasible);
    let why = r.infeasible_reason.unwrap();
    assert!(
        why.contains("#/vehicle/battery_wh") && why.contains("at least"),
        "{why}"
    );
}

#[test]
fn a_small_battery_splits_the_field_into_sorties_that_each_return_to_base_within_budget() {
    let battery = 600.0;
    let spec = ridge_with(|v| v["vehicle"] = serde_json::json!({"battery_wh": battery}));
    let r = run(&spec);
    assert!(r.feasible, "{:?}", r.infeasible_reason);
    let s = r.sorties.as_ref().unwrap();
    assert!(s.count >= 2, "{s:?}");
    assert_eq!(s.count, s.list.len());
    let base = spec.mission.start();
    let t = &spec.terrain;
    for (k, q) in s.list.iter().enumerate() {
        assert_eq!(r.waypoints[q.from], base, "sortie {k} takes off at base");
        assert_eq!(r.waypoints[q.to], base, "sortie {k} lands at base");
        let w = &r.waypoints[q.from..=q.to];
        let len: f64 = w
            .windows(2)
            .map(|p| uavplan_core::geom::dist(&p[0], &p[1]))
            .sum();
        let climb: f64 = w.windows(2).map(|p| (p[1][2] - p[0][2]).max(0.0)).sum();
        let agl = base[2] - t.height(base[0], base[1]);
        let Vehicle::FixedWing(v) = spec.vehicle else {
            panic!("the ridge flies the paper's aircraft")
        };
        let e = v.estimate(len, climb, agl, agl).total_wh;
        assert!(e <= 0.8 * battery + 1e-9, "sortie {k}: {e} Wh");
        assert!((e - q.energy_wh).abs() < 1e-6 * e.max(1.0));
    }
    assert!(s.list.windows(2).all(|p| p[0].to == p[1].from));
    assert_eq!(s.list.last().unwrap().to, r.waypoints.len() - 1);
    // all spray lines are still flown
    let sprayed: f64 = s.list.iter().map(|q| q.spray_length_m).sum();
    let want = r.coverage.as_ref().unwrap().spray_length_m;
    assert!((sprayed - want).abs() < 1e-6 * want, "{sprayed} vs {want}");
    let total: f64 = s.list.iter().map(|q| q.energy_wh).sum();
    assert!((total - r.energy.total_wh).abs() < 1e-6 * total);
}

#[test]
fn a_multirotor_splits_the_field_by_its_own_energy_model_at_take_off_mass() {
    let spec = ridge_with(|v| v["vehicle"] = serde_json::json!({"kind": "multirotor"}));
    let Vehicle::Multirotor(m) = spec.vehicle else {
        panic!("kind multirotor parses into a multirotor")
    };
    let r = run(&spec);
    assert!(r.feasible, "{:?}", r.infeasible_reason);
    let s = r.sorties.as_ref().unwrap();
    assert_eq!(s.battery_wh, 1560.0);
    assert!(
        s.count >= 2,
        "the default battery does not cover 7.7 ha: {s:?}"
    );
    let base = spec.mission.start();
    let agl = base[2] - spec.terrain.height(base[0], base[1]);
    for (k, q) in s.list.iter().enumerate() {
        let w = &r.waypoints[q.from..=q.to];
        let e = m.path_energy(w, m.cruise_speed_mps, m.takeoff_mass_kg(), [agl, agl]);
        assert!(
            (e.total_wh - q.energy_wh).abs() < 1e-9 * e.total_wh,
            "sortie {k}"
        );
        assert!(
            q.energy_wh <= 0.8 * 1560.0 + 1e-9,
            "sortie {k}: {} Wh",
            q.energy_wh
        );
    }
    let hover = m.hover_power_w(m.takeoff_mass_kg());
    assert_eq!(r.energy.vertical_power_w, hover);
}

#[test]
fn a_field_too_narrow_for_its_headland_is_an_infeasible_result_with_a_note() {
    let spec = ridge_with(|v| v["mission"]["coverage"]["headland_m"] = serde_json::json!(200));
    let r = run(&spec);
    assert!(!r.feasible);
    let note = r.coverage.unwrap().note.unwrap();
    assert!(note.contains("narrower"), "{note}");
}

#[test]
fn a_strip_narrower_than_the_swath_with_a_headland_says_its_coverage_falls_short() {
    let spec = ridge_with(|v| {
        v["mission"]["coverage"]["field"] =
            serde_json::json!([[200, 200], [500, 200], [500, 212], [200, 212]]);
        v["mission"]["coverage"]["exclusions"] = serde_json::json!([]);
        v["mission"]["coverage"]["headland_m"] = serde_json::json!(3);
    });
    let r = run(&spec);
    let c = r.coverage.unwrap();
    assert!(c.covered_fraction < 0.99, "{c:?}");
    assert!(c.note.unwrap().contains("too narrow"));
}

#[test]
fn cost_and_energy_describe_the_whole_round_trip() {
    let spec = ridge_with(|_| {});
    let r = run(&spec);
    let out_and_back: f64 = r
        .segments
        .as_ref()
        .unwrap()
        .iter()
        .filter(|s| s.kind == SegmentKind::Transit)
        .map(|s| {
            r.waypoints[s.from..=s.to]
                .windows(2)
                .map(|w| uavplan_core::geom::dist(&w[0], &w[1]))
                .sum::<f64>()
        })
        .sum();
    assert!(
        r.cost.length >= 0.9 * out_and_back,
        "{:?} {out_and_back}",
        r.cost
    );
    assert!(
        r.energy.cruise_time_s * spec.vehicle.cruise_speed_mps()
            > r.coverage.as_ref().unwrap().spray_length_m
    );
}

#[test]
fn each_sortie_names_its_base_on_wgs84_with_an_origin_and_no_position_without() {
    let origin = uavplan_core::geo::Origin {
        lat: 47.0,
        lon: 8.5,
        alt_m: 400.0,
    };
    let with = ridge_with(|v| v["mission"]["origin"] = serde_json::json!(origin));
    for (spec, geo) in [(with, true), (ridge_with(|_| {}), false)] {
        let base = spec.mission.goal();
        let flown = super::sorties::Flown {
            asm: super::fly::Assembly {
                points: vec![base, [base[0] + 10.0, base[1], base[2]], base],
                segments: Vec::new(),
                infeasible: false,
            },
            sorties: vec![(
                0,
                2,
                spec.vehicle.path_energy(
                    &[base, [base[0] + 10.0, base[1], base[2]], base],
                    0.0,
                    0.0,
                ),
            )],
            transits: Vec::new(),
            loads: Vec::new(),
        };
        let q = &super::sortie_report(&spec, &flown, 600.0).list[0];
        let Some(g) = q.returns_to_wgs84 else {
            assert!(!geo, "a geo-referenced mission names its base on WGS 84");
            continue;
        };
        assert!(geo, "no position without a geo-reference: {g:?}");
        let (lat, lon, alt_m) = origin.to_wgs84(base);
        assert_eq!((g.lat, g.lon, g.alt_m), (lat, lon, alt_m));
        assert!((g.alt_m - (400.0 + base[2])).abs() < 1e-9, "AMSL: {g:?}");
    }
}
