//! Spraying jobs (`rate_l_ha`): the tank and the battery end the sorties, a line cut mid-way is
//! resumed where it stopped, the pump's flow limits the speed, wind above the limit; judged from
//! the result's waypoints and numbers.

use super::tests_more::{assert_refused_at, run};
use super::{lift_runs, SegmentKind, ZONE_STANDOFF_M};
use crate::plan::PlanResult;
use crate::scenario::{parse_request, Limits, PlanSpec};
use serde_json::{json, Value};
use uavplan_core::coverage::layout;
use uavplan_core::coverage::LegKind;
use uavplan_core::energy::BATTERY_RESERVE;

/// An 84-vertex field (a wobbly ellipse over the ridge, about 5.6 ha) with three small holes (two
/// 8 m squares and a 60 m² triangle).
fn big_field() -> (Value, Value) {
    let ring: Vec<[f64; 2]> = (0..84)
        .map(|k| {
            let t = k as f64 / 84.0 * std::f64::consts::TAU;
            let r = 1.0 + 0.04 * (5.0 * t).sin();
            [360.0 + 150.0 * r * t.cos(), 330.0 + 115.0 * r * t.sin()]
        })
        .collect();
    let holes = json!([
        [[300, 300], [308, 300], [308, 308], [300, 308]],
        [[420, 360], [428, 360], [428, 368], [420, 368]],
        [[360, 400], [372, 400], [366, 410]]
    ]);
    (json!(ring), holes)
}

/// A 60 m square field (0.36 ha).
fn small_field() -> (Value, Value) {
    (
        json!([[300, 300], [360, 300], [360, 360], [300, 360]]),
        json!([]),
    )
}

fn job(field: (Value, Value), edit: impl FnOnce(&mut Value)) -> PlanSpec {
    let text = include_str!("../../../../../examples/scenarios/coverage-ridge.json");
    let mut v: Value = serde_json::from_str(text).unwrap();
    v["mission"]["coverage"]["field"] = field.0;
    v["mission"]["coverage"]["exclusions"] = field.1;
    v["mission"]["coverage"]["rate_l_ha"] = json!(20);
    v["vehicle"] = json!({"kind": "multirotor", "tank_l": 40});
    edit(&mut v);
    parse_request(&v.to_string())
        .unwrap()
        .into_spec(&Limits::default())
        .unwrap()
}

fn feasible(r: &PlanResult) {
    assert!(
        r.feasible,
        "{:?} {:?}",
        r.infeasible_reason,
        r.coverage.as_ref().and_then(|c| c.note.clone())
    );
}

/// The total liquid and each sortie's `(liquid, energy)`, checked against the tank and battery.
fn sorties(spec: &PlanSpec, r: &PlanResult) -> (f64, Vec<(f64, f64)>) {
    let sp = spec.coverage.as_ref().unwrap().spraying.clone().unwrap();
    let s = r.sorties.as_ref().unwrap();
    let usable = (1.0 - BATTERY_RESERVE) * sp.vehicle.battery_wh;
    let list: Vec<(f64, f64)> = (s.list.iter())
        .map(|q| (q.liquid_l.unwrap(), q.energy_wh))
        .collect();
    for (k, &(l, e)) in list.iter().enumerate() {
        assert!(l <= sp.vehicle.tank_l, "sortie {k}: {l} L");
        assert!(e <= usable, "sortie {k}: {e} Wh > {usable}");
    }
    let c = r.coverage.as_ref().unwrap();
    let total = c.liquid_l.unwrap();
    let by_length = sp.rate_l_ha * sp.spacing_m * c.spray_length_m / 1e4;
    assert!(
        (total / by_length - 1.0).abs() < 1e-9,
        "{total} vs {by_length}"
    );
    let sum: f64 = list.iter().map(|q| q.0).sum();
    assert!((sum - total).abs() < 1e-9);
    (total, list)
}

#[test]
fn the_tank_binds_before_the_battery_so_every_sortie_but_the_last_carries_a_full_tank() {
    let spec = job(big_field(), |_| {});
    let r = run(&spec);
    feasible(&r);
    let (total, list) = sorties(&spec, &r);
    let bound = (total / 40.0).ceil() as usize + 1;
    assert!(
        list.len() >= 3 && list.len() <= bound,
        "{} sorties, {total} L",
        list.len()
    );
    let usable = (1.0 - BATTERY_RESERVE) * 1560.0;
    for &(l, e) in &list[..list.len() - 1] {
        assert!(l > 40.0 - 1e-3, "{l} L");
        assert!(e < usable - 1.0, "{e} Wh: the battery did not bind");
    }
    let c = r.coverage.as_ref().unwrap();
    let flight: f64 = r
        .sorties
        .as_ref()
        .unwrap()
        .list
        .iter()
        .map(|q| q.flight_time_s)
        .sum();
    let op = c.operation_time_s.unwrap();
    assert!(
        (op - flight - 120.0 * (list.len() - 1) as f64).abs() < 1e-6,
        "{op} {flight}"
    );
}

#[test]
fn a_sortie_that_stops_mid_line_is_resumed_on_that_line_where_it_stopped() {
    let spec = job(big_field(), |_| {});
    let r = run(&spec);
    feasible(&r);
    resumes_on_the_line(&spec, &r);
}

#[test]
fn a_sortie_that_resumes_a_line_flies_out_along_the_previous_sorties_way_home_reversed() {
    let spec = job(big_field(), |_| {});
    let r = run(&spec);
    feasible(&r);
    let (segs, list) = (
        r.segments.as_ref().unwrap(),
        &r.sorties.as_ref().unwrap().list,
    );
    let transit = |pick: &dyn Fn(&super::Segment) -> bool| {
        let q = segs
            .iter()
            .find(|q| q.kind == SegmentKind::Transit && pick(q));
        r.waypoints[q.unwrap().from..=q.unwrap().to].to_vec()
    };
    let mut resumed = 0;
    for k in (1..list.len()).filter(|&k| list[k].resume_at.unwrap().is_some()) {
        let home = transit(&|q| q.to == list[k - 1].to);
        let mut out = transit(&|q| q.from == list[k].from);
        out.reverse();
        assert_eq!(
            out,
            home,
            "sortie {k} flies out the way sortie {} came home",
            k - 1
        );
        resumed += 1;
    }
    let reversed = r
        .stages
        .iter()
        .filter(|s| s.stage.ends_with("/reversed"))
        .count();
    assert!(resumed >= 1, "no sortie resumed mid-line");
    assert_eq!(reversed, resumed, "{:?}", r.stages);
}

/// Every resume point is the previous sortie's last sprayed point, lies on an edge of a lifted
/// spray line (a new vertex on a verified edge), and starts the sortie's first spray segment.
fn resumes_on_the_line(spec: &PlanSpec, r: &PlanResult) {
    let cov = spec.coverage.as_ref().unwrap();
    let (s, g) = (spec.mission.start(), spec.mission.goal());
    let region = (cov.region.clone()).with_keep_out(&spec.airspace.zones, ZONE_STANDOFF_M);
    let lay = layout(&region, &cov.params, [s[0], s[1]], [g[0], g[1]]).unwrap();
    let runs = lift_runs(spec, cov, &lay).unwrap();
    assert!(runs.iter().all(|l| l.verified));
    let edges: Vec<[[f64; 3]; 2]> = (runs.iter())
        .flat_map(|l| {
            (l.segments.iter())
                .filter(|q| q.0 == LegKind::Spray)
                .flat_map(|q| l.points[q.1..=q.2].windows(2).map(|w| [w[0], w[1]]))
        })
        .collect();
    let segs = r.segments.as_ref().unwrap();
    let list = &r.sorties.as_ref().unwrap().list;
    let mut resumed = 0;
    for k in 1..list.len() {
        let Some(w) = list[k].resume_at.unwrap() else {
            continue;
        };
        resumed += 1;
        let p = r.waypoints[w];
        let first = (segs.iter())
            .find(|q| q.kind == SegmentKind::Spray && q.from >= list[k].from)
            .unwrap();
        assert_eq!(first.from, w, "sortie {k} sprays from its resume point");
        let last = (segs.iter())
            .rfind(|q| q.kind == SegmentKind::Spray && q.to <= list[k - 1].to)
            .unwrap();
        assert_eq!(r.waypoints[last.to], p, "sortie {} stopped there", k - 1);
        let on = edges.iter().any(|e| {
            let (a, b) = (e[0], e[1]);
            let ab: Vec<f64> = (0..3).map(|c| b[c] - a[c]).collect();
            let t = (0..3).map(|c| (p[c] - a[c]) * ab[c]).sum::<f64>()
                / ab.iter().map(|x| x * x).sum::<f64>();
            (0.0..=1.0).contains(&t) && (0..3).all(|c| (a[c] + t * ab[c] - p[c]).abs() < 1e-9)
        });
        assert!(
            on,
            "resume point {p:?} of sortie {k} is on no lifted spray edge"
        );
    }
    assert!(resumed >= 1, "no sortie resumed mid-line");
}

#[test]
fn with_a_small_battery_the_battery_binds_before_the_tank() {
    let spec = job(big_field(), |v| v["vehicle"]["battery_wh"] = json!(700));
    let r = run(&spec);
    feasible(&r);
    let (total, list) = sorties(&spec, &r);
    assert!(
        list.len() > (total / 40.0).ceil() as usize,
        "{} sorties, {total} L",
        list.len()
    );
    for &(l, e) in &list[..list.len() - 1] {
        assert!(l < 40.0 - 1.0, "{l} L: the tank bound");
        assert!(e > 0.8 * 560.0, "{e} Wh of 560: stopped too early");
    }
    resumes_on_the_line(&spec, &r);
}

#[test]
fn at_a_high_rate_the_pump_flow_limits_the_spray_speed_and_at_a_low_rate_the_speed_limit_does() {
    for (rate, want) in [(100.0, 12.0 / (100.0 * 8.0 * 0.006)), (20.0, 7.0)] {
        let spec = job(small_field(), |v| {
            v["mission"]["coverage"]["rate_l_ha"] = json!(rate)
        });
        let r = run(&spec);
        feasible(&r);
        sorties(&spec, &r);
        for s in r.segments.as_ref().unwrap() {
            let v = s.speed_mps.unwrap();
            match s.kind {
                SegmentKind::Spray => {
                    assert!((v - want).abs() < 1e-12, "{rate}: {v}");
                    let flow = s.flow_l_min.unwrap();
                    assert!((flow - rate * 8.0 * v * 0.006).abs() < 1e-9);
                    assert!(flow <= 12.0 + 1e-9);
                    assert_eq!(s.rate_l_ha, Some(rate));
                }
                SegmentKind::Turn => assert_eq!(v, want),
                _ => assert_eq!((v, s.rate_l_ha), (10.0, None)),
            }
        }
    }
}

#[test]
fn wind_above_the_limit_is_a_finished_plan_that_is_not_feasible_and_names_mission_wind() {
    let windy = |speed: f64| {
        job(small_field(), |v| {
            v["mission"]["wind"] = json!({"speed_mps": speed, "from_deg": 270})
        })
    };
    let r = run(&windy(8.0));
    assert!(!r.feasible);
    let why = r.infeasible_reason.clone().unwrap();
    assert!(
        why.contains("#/mission/wind") && why.contains("max_wind_mps"),
        "{why}"
    );
    let (calm, breeze) = (run(&windy(0.0)), run(&windy(5.0)));
    feasible(&calm);
    feasible(&breeze);
    assert_eq!(calm.waypoints, breeze.waypoints);
    assert_ne!(calm.energy.total_j, breeze.energy.total_j);
}

#[test]
fn without_a_rate_a_multirotor_coverage_mission_has_no_spraying_numbers() {
    let spec = job(small_field(), |v| {
        v["mission"]["coverage"]
            .as_object_mut()
            .unwrap()
            .remove("rate_l_ha");
    });
    let r = run(&spec);
    feasible(&r);
    let c = r.coverage.as_ref().unwrap();
    assert_eq!((c.liquid_l, c.operation_time_s), (None, None));
    assert!(r
        .segments
        .as_ref()
        .unwrap()
        .iter()
        .all(|s| s.speed_mps.is_none()));
    let q = &r.sorties.as_ref().unwrap().list[0];
    assert_eq!(
        (q.liquid_l, q.resume_at, q.start_mass_kg),
        (None, None, None)
    );
    let text = serde_json::to_string(&r).unwrap();
    for k in [
        "liquid_l",
        "resume_at",
        "speed_mps",
        "flow_l_min",
        "operation_time_s",
    ] {
        assert!(!text.contains(k), "{k}");
    }
}

/// A change to a request.
type Edit = Box<dyn Fn(&mut Value)>;

#[test]
fn bad_spraying_inputs_are_refused_with_the_pointer_of_the_field() {
    let base = || {
        let text = include_str!("../../../../../examples/scenarios/spray-rate.json");
        serde_json::from_str::<Value>(text).unwrap()
    };
    let rate = |x: Value| move |v: &mut Value| v["mission"]["coverage"]["rate_l_ha"] = x.clone();
    let cases: Vec<(Edit, &str, &str)> = vec![
        (
            Box::new(rate(json!(0))),
            "#/mission/coverage/rate_l_ha",
            "between 0.01 and 1000",
        ),
        (
            Box::new(rate(json!(-20))),
            "#/mission/coverage/rate_l_ha",
            "between 0.01 and 1000",
        ),
        (
            Box::new(rate(json!(1e300))),
            "#/mission/coverage/rate_l_ha",
            "between 0.01 and 1000",
        ),
        (
            Box::new(|v: &mut Value| v["vehicle"] = json!({"tank_l": 40})),
            "#/vehicle/kind",
            "multirotor",
        ),
        (
            Box::new(|v: &mut Value| v["vehicle"] = json!({"kind": "multirotor"})),
            "#/vehicle/tank_l",
            "tank_l",
        ),
        (
            Box::new(|v: &mut Value| v["mission"]["wind"]["speed_mps"] = json!(-1)),
            "#/mission/wind/speed_mps",
            "between 0 and 100",
        ),
        (
            Box::new(|v: &mut Value| v["mission"]["wind"]["from_deg"] = json!(400)),
            "#/mission/wind/from_deg",
            "between -360 and 360",
        ),
        (
            Box::new(|v: &mut Value| {
                v["mission"]["coverage"]
                    .as_object_mut()
                    .unwrap()
                    .remove("rate_l_ha");
            }),
            "#/mission/wind",
            "rate_l_ha",
        ),
    ];
    for (edit, ptr, want) in cases {
        let mut v = base();
        edit(&mut v);
        assert_refused_at(&v, ptr, want);
    }
}

#[test]
fn a_job_of_exactly_two_tanks_flies_no_sortie_for_the_rounding_left_over() {
    // 25 lines of 200 m at 8 m spacing: 5000 m × 8 m × 20 L/ha = 80 L, two tanks to the litre
    let square = json!([[300, 300], [500, 300], [500, 500], [300, 500]]);
    let spec = job((square, json!([])), |v| {
        v["mission"]["coverage"]["angle_deg"] = json!(0)
    });
    let r = run(&spec);
    feasible(&r);
    let (total, list) = sorties(&spec, &r);
    assert!((total - 80.0).abs() < 0.5, "{total} L");
    assert!(list.len() <= 3, "{} sorties", list.len());
    for &(l, _) in &list {
        assert!(l >= 0.01 * 40.0, "a sortie for {l} L");
    }
}

#[test]
fn a_tank_far_too_small_for_the_field_is_refused_before_planning_its_sorties() {
    let spec = job(big_field(), |v| v["vehicle"]["tank_l"] = json!(0.4));
    let t0 = std::time::Instant::now();
    let r = run(&spec);
    assert!(!r.feasible);
    let why = r.infeasible_reason.unwrap();
    assert!(
        why.contains("more than 200 sorties") && why.contains("tank_l = 0.4"),
        "{why}"
    );
    assert!(t0.elapsed().as_secs_f64() < 5.0, "{:?}", t0.elapsed());
}
