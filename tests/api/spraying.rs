//! Spraying jobs (`mission.coverage.rate_l_ha`, `mission.wind`) through the real app: each bad input
//! is a 422 naming its field; the bundled job is split where the tank runs dry, resumes mid-line,
//! and every sortie's mission files carry its own speeds; wind above the limit is a finished job
//! that is not feasible.

use crate::helpers::*;
use serde_json::{json, Value};

fn spray() -> Value {
    let mut b = scenario("spray-rate");
    b["mission"]["origin"] = json!({"lat": 47.0, "lon": 8.5, "alt_m": 400.0});
    b
}

#[tokio::test]
async fn each_bad_spraying_input_is_a_422_naming_its_field() {
    let app = spawn().await;
    let cases: Vec<(&str, Value, &str, &str)> = vec![
        (
            "/mission/coverage/rate_l_ha",
            json!(0),
            "#/mission/coverage/rate_l_ha",
            "between 0.01 and 1000",
        ),
        (
            "/mission/coverage/rate_l_ha",
            json!(-3),
            "#/mission/coverage/rate_l_ha",
            "between 0.01 and 1000",
        ),
        (
            "/mission/coverage/rate_l_ha",
            json!(5000),
            "#/mission/coverage/rate_l_ha",
            "between 0.01 and 1000",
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
        (
            "/mission/wind/speed_mps",
            json!(-2),
            "#/mission/wind/speed_mps",
            "between 0 and 100",
        ),
        (
            "/mission/wind/from_deg",
            json!(1000),
            "#/mission/wind/from_deg",
            "between -360 and 360",
        ),
    ];
    for (at, value, ptr, want) in cases {
        let mut b = spray();
        *b.pointer_mut(at).unwrap() = value.clone();
        let r = app.submit(&b).await;
        assert_eq!(r.status().as_u16(), 422, "{at} = {value}");
        let v: Value = r.json().await.unwrap();
        let hit = (v["errors"].as_array().unwrap().iter()).find(|e| e["pointer"] == ptr);
        let detail = hit.and_then(|e| e["detail"].as_str()).unwrap_or_default();
        assert!(detail.contains(want), "{at} = {value}: {v}");
    }
    let mut b = spray();
    b["mission"]["coverage"]
        .as_object_mut()
        .unwrap()
        .remove("rate_l_ha");
    let v: Value = app.submit(&b).await.json().await.unwrap();
    assert_eq!(v["errors"][0]["pointer"], "#/mission/wind", "{v}");
    app.shutdown().await.unwrap();
}

/// The `DO_CHANGE_SPEED` speeds of a `.waypoints` text, in order.
fn speeds(text: &str) -> Vec<f64> {
    (text.lines().skip(1))
        .map(|l| l.split('\t').collect::<Vec<_>>())
        .filter(|r| r[3] == "178")
        .map(|r| r[5].parse().unwrap())
        .collect()
}

#[tokio::test]
async fn the_bundled_job_ends_sorties_at_the_tank_resumes_mid_line_and_exports_its_speeds() {
    let app = spawn().await;
    let (id, res) = app.plan_feasible(&spray()).await;
    let list = res["sorties"]["list"].as_array().unwrap();
    let liquid = res["coverage"]["liquid_l"].as_f64().unwrap();
    assert!(
        list.len() <= (liquid / 40.0).ceil() as usize + 1,
        "{} sorties",
        list.len()
    );
    let mut resumed = 0;
    for q in list {
        assert!(q["liquid_l"].as_f64().unwrap() <= 40.0, "{q}");
        assert!(q["start_mass_kg"].as_f64().unwrap() > q["end_mass_kg"].as_f64().unwrap());
        if let Some(w) = q["resume_at"].as_u64() {
            resumed += 1;
            let first = (res["segments"].as_array().unwrap().iter())
                .find(|s| s["kind"] == "spray" && s["from"].as_u64() >= q["from"].as_u64())
                .unwrap();
            assert_eq!(first["from"].as_u64(), Some(w), "{q}");
        } else {
            assert!(q["resume_at"].is_null(), "{q}");
        }
    }
    assert!(resumed >= 1, "no sortie resumed mid-line");
    let spray = (res["segments"].as_array().unwrap().iter())
        .find(|s| s["kind"] == "spray")
        .unwrap();
    let (v, flow) = (
        spray["speed_mps"].as_f64().unwrap(),
        spray["flow_l_min"].as_f64().unwrap(),
    );
    assert!((flow - 20.0 * 8.0 * v * 0.006).abs() < 1e-9, "{spray}");
    for k in 1..=list.len() {
        let text = app
            .export_text(&id, &format!("mission.waypoints?sortie={k}"))
            .await;
        let got = speeds(&text);
        assert_eq!(
            got.first(),
            Some(&10.0),
            "sortie {k} sets its cruise speed first: {got:?}"
        );
        assert!(got.contains(&v), "sortie {k} sets its spray speed: {got:?}");
        let plan = app
            .export_json(&id, &format!("mission.plan?sortie={k}&firmware=ardupilot"))
            .await;
        let items = plan["mission"]["items"].as_array().unwrap();
        let in_plan: Vec<f64> = (items.iter())
            .filter(|i| i["command"] == 178)
            .map(|i| i["params"][1].as_f64().unwrap())
            .collect();
        assert_eq!(in_plan, got, "sortie {k}");
    }
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn wind_above_the_vehicle_limit_is_a_finished_job_that_is_not_feasible_naming_the_wind() {
    let app = spawn().await;
    let mut b = spray();
    b["mission"]["wind"] = json!({"speed_mps": 9, "from_deg": 10});
    let job = app.plan(&b).await;
    assert_eq!(job["status"], "succeeded");
    let r = &job["result"];
    assert_eq!(r["feasible"], false);
    let why = r["infeasible_reason"].as_str().unwrap();
    assert!(
        why.contains("#/mission/wind") && why.contains("6 m/s"),
        "{why}"
    );
    let id = job["id"].as_str().unwrap();
    assert_eq!(app.export(id, "mission.plan").await.status().as_u16(), 409);
    app.shutdown().await.unwrap();
}
