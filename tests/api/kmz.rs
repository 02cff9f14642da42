//! `mission.kmz` (DJI WPML) through the real app: both files in the zip, one placemark per
//! waypoint of the thinned flight, and the distance-interval shooting on every imaging run.

use crate::helpers::*;
use serde_json::{json, Value};
use std::io::Read as _;

/// The zip's `wpmz/template.kml` and `wpmz/waylines.wpml`.
fn wpmz(bytes: &[u8]) -> (String, String) {
    let mut z = zip::ZipArchive::new(std::io::Cursor::new(bytes)).expect("a zip");
    let mut read = |name: &str| {
        let mut s = String::new();
        z.by_name(name).expect(name).read_to_string(&mut s).unwrap();
        s
    };
    (read("wpmz/template.kml"), read("wpmz/waylines.wpml"))
}

/// The texts of every `<wpml:name>` in `s`, as numbers.
fn numbers(s: &str, name: &str) -> Vec<f64> {
    let (open, close) = (format!("<wpml:{name}>"), format!("</wpml:{name}>"));
    (s.split(open.as_str()).skip(1))
        .map(|t| t[..t.find(close.as_str()).unwrap()].parse().unwrap())
        .collect()
}

/// The imaging runs of a result: its spray segments, those that meet joined.
fn runs(res: &Value) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::new();
    for s in res["segments"].as_array().unwrap() {
        let (a, b) = (s["from"].as_f64().unwrap(), s["to"].as_f64().unwrap());
        match out.last_mut() {
            _ if s["kind"] != "spray" => {}
            Some(r) if r.1 == a => r.1 = b,
            _ => out.push((a, b)),
        }
    }
    out
}

async fn kmz(app: &TestApp, id: &str, q: &str) -> (usize, String, String) {
    let r = app.export(id, &format!("mission.kmz{q}")).await;
    assert_eq!(r.status().as_u16(), 200);
    let h = r.headers();
    assert_eq!(h["content-type"], "application/vnd.google-earth.kmz");
    let n: usize = h["x-uavplan-waypoints"].to_str().unwrap().parse().unwrap();
    let (t, w) = wpmz(&r.bytes().await.unwrap());
    (n, t, w)
}

#[tokio::test]
async fn a_survey_kmz_has_one_placemark_per_waypoint_and_shoots_every_trigger_distance_on_each_imaging_run(
) {
    let app = spawn().await;
    let mut b = scenario("survey-ridge");
    let (plain, _) = app.plan_feasible(&b).await;
    let (code, p) = app
        .get_json(&format!("/v1/plans/{plain}/mission.kmz"))
        .await;
    let (_, q) = app
        .get_json(&format!("/v1/plans/{plain}/mission.plan"))
        .await;
    assert_eq!(
        (code, &p["detail"]),
        (409, &q["detail"]),
        "no geo-reference: {p}"
    );
    b["mission"]["origin"] = json!({"lat": 47.0, "lon": 8.5, "alt_m": 400.0});
    let (id, res) = app.plan_feasible(&b).await;
    let (n, t, w) = kmz(&app, &id, "").await;
    let wpl = app.export_text(&id, "mission.waypoints").await;
    let rows = wpl
        .lines()
        .skip(2)
        .filter(|l| l.split('\t').nth(3) == Some("16"));
    assert_eq!(n, rows.count(), "the .waypoints' thinning");
    for s in [&t, &w] {
        assert!(s.contains("xmlns:wpml=\"http://www.dji.com/wpmz/1.0.2\""));
        assert_eq!(s.matches("<Placemark>").count(), n);
        assert_eq!(
            numbers(s, "index"),
            (0..n).map(|i| i as f64).collect::<Vec<_>>()
        );
    }
    let (all, t, w) = kmz(&app, &id, "?tolerance_m=0").await;
    let pts = res["waypoints"].as_array().unwrap();
    assert!(n < all && all == pts.len(), "{n} thinned of {all}");
    let d = res["coverage"]["camera"]["trigger_distance_m"]
        .as_f64()
        .unwrap();
    let runs = runs(&res);
    assert!(!runs.is_empty());
    for s in [&t, &w] {
        let start = numbers(s, "actionGroupStartIndex");
        let end = numbers(s, "actionGroupEndIndex");
        let got: Vec<(f64, f64)> = start.into_iter().zip(end).collect();
        assert_eq!(
            got, runs,
            "one shooting group from each run's first to its last waypoint"
        );
        assert!(numbers(s, "actionTriggerParam").iter().all(|&x| x == d));
        assert_eq!(s.matches("multipleDistance").count(), runs.len());
        assert_eq!(s.matches(">takePhoto<").count(), runs.len());
    }
    let z = |k: usize| pts[k][2].as_f64().unwrap();
    let h = numbers(&w, "executeHeight");
    for (k, x) in h.iter().enumerate() {
        assert!((x - h[0] - (z(k) - z(0))).abs() < 2e-3, "waypoint {k}: {x}");
    }
    app.shutdown().await.unwrap();
}
