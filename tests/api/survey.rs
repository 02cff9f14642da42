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
    let mut run_lengths: Vec<f64> = Vec::new();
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
        if last_to == Some(a) {
            *run_lengths.last_mut().unwrap() += len;
        } else {
            run_lengths.push(len);
        }
        runs += usize::from(last_to != Some(a));
        last_to = Some(z);
    }
    let images: u64 = (run_lengths.iter())
        .map(|len| 1 + (len / d + 1e-9).floor() as u64)
        .sum();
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

/// The horizontal `(length, unit direction)` of waypoints `a..=z`.
fn course(w: &[Value], a: usize, z: usize) -> (f64, [f64; 2]) {
    let p = |k: usize| [f(&w[k][0]), f(&w[k][1])];
    let len: f64 = (a..z)
        .map(|k| (p(k + 1)[0] - p(k)[0]).hypot(p(k + 1)[1] - p(k)[1]))
        .sum();
    let (s, e) = (p(a), p(z));
    let d = (e[0] - s[0]).hypot(e[1] - s[1]);
    (len, [(e[0] - s[0]) / d, (e[1] - s[1]) / d])
}

#[tokio::test]
async fn a_turnaround_flies_each_imaging_line_on_straight_beyond_both_ends_and_leaves_the_imaging_unchanged(
) {
    let app = spawn().await;
    let (_, plain) = app.plan_feasible(&survey()).await;
    let mut b = survey();
    b["mission"]["coverage"]["camera"]["turnaround_m"] = json!(15.0);
    let (_, res) = app.plan_feasible(&b).await;
    let (w, s) = (
        res["waypoints"].as_array().unwrap(),
        res["segments"].as_array().unwrap(),
    );
    let at = |s: &Value, k: &str| s[k].as_u64().unwrap() as usize;
    let imaging = |r: &Value| -> Vec<Vec<Value>> {
        let (w, s) = (
            r["waypoints"].as_array().unwrap(),
            r["segments"].as_array().unwrap(),
        );
        (s.iter().filter(|s| s["kind"] == "spray"))
            .map(|s| w[at(s, "from")..=at(s, "to")].to_vec())
            .collect()
    };
    assert_eq!(imaging(&res), imaging(&plain), "the same imaging segments");
    assert_eq!(res["coverage"]["camera"], plain["coverage"]["camera"]);
    let mut checked = 0;
    for (k, seg) in s.iter().enumerate() {
        if seg["kind"] != "spray" {
            continue;
        }
        let (_, dir) = course(w, at(seg, "from"), at(seg, "to"));
        // a line's end: two parts without imaging follow (a crossing of a gap is one part
        // between two imaging segments); its start: two precede
        let idle = |n: usize| s.get(n).is_some_and(|o| o["kind"] != "spray");
        for (n, m, lead) in [
            (k.wrapping_sub(1), k.wrapping_sub(2), true),
            (k + 1, k + 2, false),
        ] {
            if !(idle(n) && idle(m)) {
                continue;
            }
            let o = &s[n];
            assert_eq!(o["kind"], "turn", "{o}");
            let (len, d) = course(w, at(o, "from"), at(o, "to"));
            assert!((len - 15.0).abs() < 1e-6, "lead {lead}: {len} m");
            let cross = d[0] * dir[1] - d[1] * dir[0];
            let along = d[0] * dir[0] + d[1] * dir[1];
            assert!(cross.abs() < 1e-9 && along > 0.999_999, "{d:?} vs {dir:?}");
            checked += 1;
        }
    }
    let lines = res["coverage"]["turns"].as_u64().unwrap() as usize + 1;
    assert_eq!(checked, 2 * lines, "a lead-in and a lead-out per line");
    assert!(f(&res["length_m"]) > f(&plain["length_m"]));
    b["mission"]["coverage"]["camera"]["turnaround_m"] = json!(-1);
    let r = app.submit(&b).await;
    assert_eq!(r.status().as_u16(), 422);
    let p: Value = r.json().await.unwrap();
    assert_eq!(
        p["errors"][0]["pointer"], "#/mission/coverage/camera/turnaround_m",
        "{p}"
    );
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn a_survey_over_a_twelve_percent_slope_holds_its_gsd_within_the_band() {
    let app = spawn().await;
    // a plane rising 12 % to the north-east: 61 × 61 nodes 10 m apart (bilinear is exact on it)
    let heights: Vec<Vec<f64>> = (0..61)
        .map(|r| {
            (0..61)
                .map(|c| 0.12 * 10.0 * (r + c) as f64 / 2f64.sqrt())
                .collect()
        })
        .collect();
    let mut b = survey();
    b["terrain"] =
        json!({"kind": "grid", "cell_size_m": 10.0, "max_altitude_m": 300.0, "heights": heights});
    b["mission"]["start"] = json!([40, 40, 60]);
    let (_, res) = app.plan_feasible(&b).await;
    let (cam, c) = (
        &b["mission"]["coverage"]["camera"],
        &res["coverage"]["camera"],
    );
    let agl = f(&cam["image_width_px"]) * f(&cam["gsd_cm"]) * f(&cam["focal_length_mm"])
        / (f(&cam["sensor_width_mm"]) * 100.0);
    let tol = f(&b["mission"]["coverage"]["agl_tolerance_m"]);
    // every imaging waypoint at its height above the plane, and the GSD range inside ± tol / AGL
    let w = res["waypoints"].as_array().unwrap();
    for s in res["segments"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|s| s["kind"] == "spray")
    {
        for p in &w[s["from"].as_u64().unwrap() as usize..=s["to"].as_u64().unwrap() as usize] {
            let ground = 0.12 * (f(&p[0]) + f(&p[1])) / 2f64.sqrt();
            assert!((f(&p[2]) - ground - agl).abs() <= tol + 1e-6, "{p}");
        }
    }
    for g in [f(&c["gsd_cm_min"]), f(&c["gsd_cm_max"])] {
        assert!(
            (g / f(&cam["gsd_cm"]) - 1.0).abs() <= tol / agl + 1e-9,
            "{g}"
        );
    }
    app.shutdown().await.unwrap();
}
