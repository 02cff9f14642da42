//! Prescription jobs (`mission.coverage.prescription`) through the real app: each bad input is a
//! 422 naming its pointer; the bundled three-rate job reports `coverage.rates` per feature and its
//! GeoJSON spray segments carry their rate, speed and sortie.

use crate::helpers::*;
use serde_json::{json, Value};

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
