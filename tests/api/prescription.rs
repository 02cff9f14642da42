//! Prescription jobs (`mission.coverage.prescription`) through the real app: each bad input is a
//! 422 naming its pointer; the bundled three-rate job reports `coverage.rates` per feature and its
//! GeoJSON spray segments carry their rate, speed and sortie; its PX4 files set the pump per
//! segment, and its ArduPilot files need `vehicle.pump` (409 without, `DO_SET_SERVO` with it).

use crate::helpers::*;
use serde_json::{json, Value};
use uavplan_core::geo::Origin;

const ORIGIN: Origin = Origin {
    lat: 47.0,
    lon: 8.5,
    alt_m: 400.0,
};

/// Local `[x, y]` coordinates (nested to any depth) as `[lon, lat]` over [`ORIGIN`].
fn lonlat(c: &Value) -> Value {
    match c.as_array() {
        Some(a) if a.first().is_some_and(Value::is_number) => {
            let (lat, lon, _) =
                ORIGIN.to_wgs84([a[0].as_f64().unwrap(), a[1].as_f64().unwrap(), 0.0]);
            json!([lon, lat])
        }
        Some(a) => Value::Array(a.iter().map(lonlat).collect()),
        None => c.clone(),
    }
}

/// The bundled prescription job over [`ORIGIN`] (its features in lon/lat), with `pump` if given.
fn geo_prescription(pump: Option<Value>) -> Value {
    let mut b = scenario("spray-prescription");
    b["mission"]["origin"] = json!({"lat": ORIGIN.lat, "lon": ORIGIN.lon, "alt_m": ORIGIN.alt_m});
    for f in b["mission"]["coverage"]["prescription"]["features"]
        .as_array_mut()
        .unwrap()
    {
        let g = &mut f["geometry"]["coordinates"];
        *g = lonlat(g);
    }
    if let Some(p) = pump {
        b["vehicle"]["pump"] = p;
    }
    b
}

/// A rectangle feature `[x0, x1] × [0, 600]` at `rate` (local metres: the example has no origin).
fn strip(x0: f64, x1: f64, rate: Value) -> Value {
    json!({"type": "Feature", "properties": {"rate_l_ha": rate}, "geometry": {"type": "Polygon",
        "coordinates": [[[x0, 0], [x1, 0], [x1, 600], [x0, 600], [x0, 0]]]}})
}

#[tokio::test]
async fn each_bad_prescription_is_a_422_naming_its_pointer() {
    let app = spawn().await;
    let cases: Vec<(&str, Value, &str, &str)> = vec![
        (
            "/mission/coverage/rate_l_ha",
            json!(20),
            "#/mission/coverage/prescription",
            "not both",
        ),
        (
            "/mission/coverage/rate_l_ha",
            json!(20),
            "#/mission/coverage/rate_l_ha",
            "not both",
        ),
        (
            "/mission/coverage/prescription/features/1",
            strip(150.0, 300.0, json!(5)),
            "#/mission/coverage/prescription/features/1",
            "features 0 and 1 overlap",
        ),
        (
            "/mission/coverage/prescription/features/0/properties/rate_l_ha",
            json!(-1),
            "#/mission/coverage/prescription/features/0/properties/rate_l_ha",
            "[0, 1000]",
        ),
        (
            "/mission/coverage/prescription/features/0/properties",
            json!({"name": "no rate"}),
            "#/mission/coverage/prescription/features/0/properties/rate_l_ha",
            "needs a rate_l_ha",
        ),
        (
            "/mission/coverage/prescription/features/0/geometry",
            json!({"type": "LineString", "coordinates": [[0, 0], [10, 10]]}),
            "#/mission/coverage/prescription/features/0/geometry",
            "Polygon or MultiPolygon",
        ),
        (
            "/vehicle",
            json!({"tank_l": 40}),
            "#/vehicle/kind",
            "multirotor",
        ),
        (
            "/vehicle",
            json!({"kind": "multirotor"}),
            "#/vehicle/tank_l",
            "tank_l",
        ),
    ];
    for (at, value, ptr, want) in cases {
        let mut b = scenario("spray-prescription");
        match b.pointer_mut(at) {
            Some(v) => *v = value.clone(),
            None => b["mission"]["coverage"]["rate_l_ha"] = value.clone(),
        }
        let r = app.submit(&b).await;
        assert_eq!(r.status().as_u16(), 422, "{at} = {value}");
        let v: Value = r.json().await.unwrap();
        let hit = (v["errors"].as_array().unwrap().iter()).find(|e| e["pointer"] == ptr);
        let detail = hit.and_then(|e| e["detail"].as_str()).unwrap_or_default();
        assert!(detail.contains(want), "{at} = {value}: {v}");
    }
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn the_bundled_prescription_job_reports_each_feature_and_exports_rates_speeds_and_sorties() {
    let app = spawn().await;
    let mut b = scenario("spray-prescription");
    // local features (no mission.origin): the GeoJSON is in marked local coordinates
    let (id, res) = app.plan_feasible(&b).await;
    let rates = res["coverage"]["rates"].as_array().unwrap();
    assert_eq!(rates.len(), 3, "{}", res["coverage"]);
    for (k, q) in rates.iter().enumerate() {
        assert_eq!(q["feature"], k);
        let liquid = q["rate_l_ha"].as_f64().unwrap() * q["sprayed_m2"].as_f64().unwrap() / 1e4;
        assert!((q["liquid_l"].as_f64().unwrap() - liquid).abs() < 1e-9 * liquid);
    }
    let g: Value = app.export(&id, "path.geojson").await.json().await.unwrap();
    let spray: Vec<&Value> = (g["features"].as_array().unwrap().iter())
        .filter(|f| f["properties"]["kind"] == "spray")
        .collect();
    let segs: Vec<&Value> = (res["segments"].as_array().unwrap().iter())
        .filter(|s| s["kind"] == "spray")
        .collect();
    assert_eq!(spray.len(), segs.len());
    let count = res["sorties"]["count"].as_u64().unwrap();
    for (f, s) in spray.iter().zip(&segs) {
        let p = &f["properties"];
        assert_eq!(
            (&p["rate_l_ha"], &p["speed_mps"]),
            (&s["rate_l_ha"], &s["speed_mps"])
        );
        let k = p["sortie"].as_u64().unwrap();
        let q = &res["sorties"]["list"][(k - 1) as usize];
        assert!(k >= 1 && k <= count && s["from"].as_u64() >= q["from"].as_u64());
        assert!(s["to"].as_u64() <= q["to"].as_u64(), "{p} {q}");
    }
    // without a prescription the same field has no coverage.rates
    b["mission"]["coverage"]
        .as_object_mut()
        .unwrap()
        .remove("prescription");
    b["mission"]["coverage"]["rate_l_ha"] = json!(20);
    b["mission"]["coverage"]
        .as_object_mut()
        .unwrap()
        .remove("default_rate_l_ha");
    let (_, res) = app.plan_feasible(&b).await;
    assert!(
        res["coverage"].get("rates").is_none(),
        "{}",
        res["coverage"]
    );
    app.shutdown().await.unwrap();
}

/// The rows of a `.waypoints` file with command `cmd`: (param1, param2).
fn rows_of(text: &str, cmd: &str) -> Vec<(f64, f64)> {
    (text
        .lines()
        .skip(1)
        .map(|l| l.split('\t').collect::<Vec<_>>()))
    .filter(|f| f[3] == cmd)
    .map(|f| (f[4].parse().unwrap(), f[5].parse().unwrap()))
    .collect()
}

#[tokio::test]
async fn a_three_rate_job_sets_the_pump_per_zone_on_px4_and_on_ardupilot_only_with_vehicle_pump() {
    let app = spawn().await;
    let (id, res) = app.plan_feasible(&geo_prescription(None)).await;
    for f in [
        "mission.waypoints?sortie=1",
        "mission.plan?sortie=1&firmware=ardupilot",
        "sorties.zip",
    ] {
        let r = app.export(&id, f).await;
        assert_eq!(r.status(), 409, "{f}");
        let p: Value = r.json().await.unwrap();
        let d = p["detail"].as_str().unwrap();
        assert!(
            d.contains("different rates") && d.contains("vehicle.pump"),
            "{d}"
        );
    }
    let max_flow = 12.0; // the default multirotor's max_flow_l_min
    let levels: Vec<f64> = (res["segments"].as_array().unwrap().iter())
        .filter(|s| s["kind"] == "spray")
        .map(|s| ((2.0 * s["flow_l_min"].as_f64().unwrap() / max_flow - 1.0) * 1e4).round() / 1e4)
        .collect();
    let plan: Value = app
        .export(&id, "mission.plan?sortie=2")
        .await
        .json()
        .await
        .unwrap();
    let set: Vec<f64> = (plan["mission"]["items"].as_array().unwrap().iter())
        .filter(|i| i["command"] == 187)
        .map(|i| i["params"][0].as_f64().unwrap())
        .collect();
    let on: Vec<f64> = set.iter().copied().filter(|&v| v > -1.0).collect();
    assert!(
        on.len() > 2 && on.iter().all(|v| levels.contains(v)),
        "{set:?} vs {levels:?}"
    );
    let distinct = |v: &[f64]| v.windows(2).filter(|w| w[0] != w[1]).count();
    assert!(
        distinct(&on) >= 2,
        "the pump level changes along sortie 2: {set:?}"
    );

    let pump = json!({"servo": 9, "pwm_min": 1100, "pwm_max": 1900});
    let (id, _) = app.plan_feasible(&geo_prescription(Some(pump))).await;
    let text = app.export_text(&id, "mission.waypoints?sortie=2").await;
    assert!(
        rows_of(&text, "216").is_empty(),
        "no DO_SPRAYER with a pump"
    );
    let servo = rows_of(&text, "183");
    assert!(servo.iter().all(|&(s, _)| s == 9.0), "{servo:?}");
    let pwm: Vec<f64> = servo.iter().map(|r| r.1).collect();
    let want: Vec<f64> = set
        .iter()
        .map(|v| (1100.0 + (v + 1.0) / 2.0 * 800.0).round())
        .collect();
    let close = pwm.len() == want.len() && pwm.iter().zip(&want).all(|(a, b)| (a - b).abs() <= 1.0);
    assert!(close, "PWM {pwm:?} vs the PX4 levels {want:?}");
    assert_eq!(app.export(&id, "sorties.zip").await.status(), 200);
    app.shutdown().await.unwrap();
}
