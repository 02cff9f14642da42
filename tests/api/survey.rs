//! Mapping surveys (`mission.coverage.camera`) through the real app: the camera report against
//! QGroundControl's formulas recomputed here, the images counted from the segments, and the
//! distance trigger in both mission files.

use crate::helpers::*;
use serde_json::{json, Value};

/// The bundled survey with a geo-reference, so that its mission files are served.
fn survey() -> Value {
    let mut b = scenario("survey-ridge");
    b["mission"]["origin"] = json!({"lat": 47.0, "lon": 8.5, "alt_m": 400.0});
    b
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap()
}

#[tokio::test]
async fn a_survey_reports_its_gsd_range_footprint_and_images_and_its_files_trigger_the_camera() {
    let app = spawn().await;
    let b = survey();
    let (id, res) = app.plan_feasible(&b).await;
    let (cam, cov) = (&b["mission"]["coverage"]["camera"], &res["coverage"]);
    let c = &cov["camera"];
    // QGroundControl's CameraCalc: AGL = width_px × GSD × focal / (sensor width × 100)
    let agl = f(&cam["image_width_px"]) * f(&cam["gsd_cm"]) * f(&cam["focal_length_mm"])
        / (f(&cam["sensor_width_mm"]) * 100.0);
    let gsd_at = |h: f64| h * f(&cam["gsd_cm"]) / agl;
    assert!((f(&c["gsd_cm"]) - f(&cam["gsd_cm"])).abs() < 1e-9, "{c}");
    assert!((f(&c["gsd_cm_min"]) - gsd_at(f(&cov["min_agl_m"]))).abs() < 1e-9);
    assert!((f(&c["gsd_cm_max"]) - gsd_at(f(&cov["max_agl_m"]))).abs() < 1e-9);
    let tol = f(&b["mission"]["coverage"]["agl_tolerance_m"]);
    for g in [f(&c["gsd_cm_min"]), f(&c["gsd_cm_max"])] {
        assert!(
            (g / f(&cam["gsd_cm"]) - 1.0).abs() <= tol / agl + 1e-9,
            "{g}"
        );
    }
    let front = f(&cam["image_height_px"]) * f(&cam["gsd_cm"]) / 100.0;
    let d = front * (1.0 - f(&cam["front_overlap"]));
    assert!((f(&c["trigger_distance_m"]) - d).abs() < 1e-9, "{c}");
    let w = res["waypoints"].as_array().unwrap();
    let xy = |k: usize| (f(&w[k][0]), f(&w[k][1]));
    let mut images = 0;
    let mut runs = 0;
    let mut last_to = None;
    for s in res["segments"].as_array().unwrap() {
        if s["kind"] != "spray" {
            continue;
        }
        let (a, z) = (
            s["from"].as_u64().unwrap() as usize,
            s["to"].as_u64().unwrap() as usize,
        );
        let len: f64 = (a..z)
            .map(|k| (xy(k + 1).0 - xy(k).0).hypot(xy(k + 1).1 - xy(k).1))
            .sum();
        images += 1 + (len / d + 1e-9).floor() as u64;
        runs += usize::from(last_to != Some(a));
        last_to = Some(z);
    }
    assert_eq!(c["images"].as_u64(), Some(images));
    let text = app
        .export_text(&id, "mission.waypoints?tolerance_m=0")
        .await;
    let trig: Vec<(f64, f64)> = (text
        .lines()
        .skip(1)
        .map(|l| l.split('\t').collect::<Vec<_>>()))
    .filter(|r| r[3] == "206")
    .map(|r| (r[4].parse().unwrap(), r[6].parse().unwrap()))
    .collect();
    assert_eq!(
        trig.len(),
        2 * runs,
        "one start and one stop per imaging run"
    );
    for pair in trig.chunks(2) {
        let start = (pair[0].0 - d).abs() < 1e-9 && pair[0].1 == 1.0;
        assert!(
            start && pair[1] == (0.0, 0.0),
            "start every {d} m with one image at once, then stop: {pair:?}"
        );
    }
    assert!(
        !text.lines().any(|l| l.split('\t').nth(3) == Some("216")),
        "no sprayer"
    );
    let plan: Value = app
        .export(&id, "mission.plan?tolerance_m=0")
        .await
        .json()
        .await
        .unwrap();
    let n = (plan["mission"]["items"].as_array().unwrap().iter())
        .filter(|i| i["command"] == 206)
        .count();
    assert_eq!(n, 2 * runs, "PX4 takes the same command");
    app.shutdown().await.unwrap();
}
