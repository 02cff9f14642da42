//! Exports of a finished plan, parsed back and checked against their formats' rules.

use crate::helpers::*;
use serde_json::Value;

#[tokio::test]
async fn a_geo_referenced_plan_exports_to_qgc_plan_wpl_geojson_and_kml_with_absolute_altitudes() {
    let app = spawn().await;
    let body = scenario("farm-grid");
    let (id, result) = app.plan_feasible(&body).await;
    let origin = &body["mission"]["origin"];
    let alt0 = origin["alt_m"].as_f64().unwrap();
    let wps = result["waypoints"].as_array().unwrap().clone();

    let r = app.export(&id, "mission.plan").await;
    assert_eq!(r.status().as_u16(), 200);
    assert_eq!(r.headers()["x-uavplan-feasible"], "true");
    let plan: Value = r.json().await.unwrap();
    assert_eq!(
        (plan["fileType"].as_str(), plan["version"].as_u64()),
        (Some("Plan"), Some(1))
    );
    let items = plan["mission"]["items"].as_array().unwrap();
    assert_eq!(items.len(), wps.len() + 2, "takeoff, the waypoints, land");
    let code = |it: &Value| {
        (
            it["command"].as_u64(),
            it["frame"].as_u64(),
            it["AltitudeMode"].as_u64(),
        )
    };
    let alt = |it: &Value| it["params"][6].as_f64().unwrap();
    let start_amsl = alt0 + wps[0][2].as_f64().unwrap();
    assert_eq!(
        code(&items[0]),
        (Some(22), Some(0), Some(2)),
        "takeoff first"
    );
    assert!((alt(&items[0]) - start_amsl).abs() < 1e-9);
    for (it, w) in items[1..=wps.len()].iter().zip(&wps) {
        assert_eq!(code(it), (Some(16), Some(0), Some(2)));
        assert!((alt(it) - (alt0 + w[2].as_f64().unwrap())).abs() < 1e-9);
    }
    assert_eq!(
        code(items.last().unwrap()),
        (Some(21), Some(0), Some(2)),
        "land by default"
    );
    assert_eq!(plan["mission"]["firmwareType"], 12, "PX4 by default");
    let home = plan["mission"]["plannedHomePosition"].as_array().unwrap();
    let home_alt = home[2].as_f64().unwrap();
    assert!(
        home_alt > alt0 && home_alt < start_amsl,
        "home {home_alt} is on the ground under the start ({start_amsl} AMSL)"
    );
    assert!(
        (home[0].as_f64().unwrap() - 47.0).abs() < 0.01
            && (home[1].as_f64().unwrap() - 8.5).abs() < 0.01
    );

    let text = app.export_text(&id, "mission.waypoints").await;
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "QGC WPL 110");
    assert_eq!(
        lines.len(),
        1 + 1 + 1 + wps.len() + 1,
        "header, home, takeoff, waypoints, land"
    );
    assert!(lines[1..].iter().all(|l| l.split('\t').count() == 12));
    assert!(
        lines[1].starts_with("0\t1\t0\t16\t"),
        "row 0 is home: {}",
        lines[1]
    );
    assert!(
        lines[2].starts_with("1\t0\t0\t22\t"),
        "row 1 is the takeoff: {}",
        lines[2]
    );
    assert!(lines.last().unwrap().contains("\t0\t0\t21\t"), "land last");

    let g = app.export_json(&id, "path.geojson").await;
    assert_eq!(g["geometry"]["type"], "LineString");
    let c = g["geometry"]["coordinates"].as_array().unwrap();
    assert_eq!(c.len(), wps.len());
    assert!(c.iter().all(|p| p.as_array().unwrap().len() == 3
        && (-180.0..=180.0).contains(&p[0].as_f64().unwrap())
        && (-90.0..=90.0).contains(&p[1].as_f64().unwrap())));
    assert!(
        g["properties"]["length_m"].is_number()
            && g["properties"]["energy"]["total_wh"].is_number()
    );

    let k = app.export_text(&id, "path.kml").await;
    assert!(k.starts_with("<?xml") && k.contains("<altitudeMode>absolute</altitudeMode>"));
    assert_eq!(
        k.split("<coordinates>")
            .nth(1)
            .unwrap()
            .split("</coordinates>")
            .next()
            .unwrap()
            .split(' ')
            .count(),
        wps.len()
    );
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn simplified_exports_stay_verified_and_an_impossible_simplification_is_refused() {
    let app = spawn().await;
    let (id, _) = app.plan_feasible(&scenario("farm-grid")).await;
    let r = app.export(&id, "mission.plan?max_waypoints=25").await;
    assert_eq!(r.status().as_u16(), 200);
    assert_eq!(r.headers()["x-uavplan-feasible"], "true");
    let n: usize = r.headers()["x-uavplan-waypoints"]
        .to_str()
        .unwrap()
        .parse()
        .unwrap();
    assert!(n <= 25, "{n}");
    let plan: Value = r.json().await.unwrap();
    assert_eq!(
        plan["mission"]["items"].as_array().unwrap().len(),
        n + 2,
        "takeoff + {n} waypoints + land"
    );
    let r = app.export(&id, "path.geojson?tolerance_m=50").await;
    assert_eq!(
        r.headers()["x-uavplan-feasible"],
        "true",
        "a tolerance that breaks feasibility is tightened"
    );
    // paper-s1's straight line is blocked: two waypoints cannot be verified.
    let (id1, _) = app.plan_feasible(&quick_s1(30)).await;
    let r = app.export(&id1, "path.geojson?max_waypoints=2").await;
    assert_eq!(r.status().as_u16(), 422);
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn mission_exports_end_as_asked_target_the_chosen_firmware_and_refuse_unknown_options() {
    let app = spawn().await;
    let (id, _) = app.plan_feasible(&scenario("farm-grid")).await;
    for (end, last) in [("none", "16"), ("land", "21"), ("rtl", "20")] {
        let text = app
            .export_text(&id, &format!("mission.waypoints?end={end}"))
            .await;
        let row: Vec<&str> = text.lines().last().unwrap().split('\t').collect();
        assert_eq!(row[3], last, "end={end}");
        assert_eq!(
            row[2],
            if end == "rtl" { "2" } else { "0" },
            "frame of {end}"
        );
        let plan = app
            .export_json(&id, &format!("mission.plan?end={end}"))
            .await;
        let items = plan["mission"]["items"].as_array().unwrap();
        assert_eq!(items.last().unwrap()["command"].to_string(), last);
        assert_eq!(items[0]["command"], 22);
    }
    for (fw, code) in [("px4", 12), ("ardupilot", 3)] {
        let plan = app
            .export_json(&id, &format!("mission.plan?firmware={fw}"))
            .await;
        assert_eq!(plan["mission"]["firmwareType"], code, "{fw}");
        assert_eq!(plan["mission"]["vehicleType"], 2);
    }
    for (q, field) in [
        ("mission.plan?end=hover", "end"),
        ("mission.plan?firmware=dji", "firmware"),
        ("mission.waypoints?firmware=px4", "firmware"),
        ("path.geojson?end=land", "end"),
    ] {
        let r = app.export(&id, q).await;
        assert_eq!(r.status().as_u16(), 400, "{q}");
        let p: Value = r.json().await.unwrap();
        assert!(p["detail"].as_str().unwrap().contains(field), "{q}: {p}");
    }
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn exports_that_need_an_origin_answer_409_and_geojson_falls_back_to_marked_local_coordinates()
{
    let app = spawn().await;
    let (id, _) = app.plan_feasible(&quick_s1(30)).await;
    for f in ["mission.plan", "mission.waypoints", "path.kml"] {
        let r = app.export(&id, f).await;
        assert_eq!(r.status().as_u16(), 409, "{f}");
        let p: Value = r.json().await.unwrap();
        assert!(p["detail"].as_str().unwrap().contains("mission.origin"));
    }
    let g = app.export_json(&id, "path.geojson").await;
    assert!(g["properties"]["coordinates_reference"]
        .as_str()
        .unwrap()
        .starts_with("LOCAL"));
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn plots_render_as_svg_for_every_view_and_the_viewer_page_is_served() {
    let app = spawn().await;
    let (id, _) = app.plan_feasible(&quick_s1(30)).await;
    for view in ["top", "profile", "convergence"] {
        let r = app.export(&id, &format!("plot.svg?view={view}")).await;
        assert_eq!(r.status().as_u16(), 200, "{view}");
        assert_eq!(r.headers()["content-type"], "image/svg+xml");
        let s = r.text().await.unwrap();
        assert!(s.contains("<svg") && s.len() > 2000, "{view}");
    }
    let r = app.export(&id, "plot.svg?view=side").await;
    assert_eq!(r.status().as_u16(), 400);
    let page = app.get_text("/").await;
    assert!(
        page.contains("<title>uavplan viewer</title>")
            && !page.contains("http://")
            && !page.contains("https://"),
        "the viewer must not load anything from outside"
    );
    let (_, ex) = app.get_json("/v1/examples").await;
    assert!(ex["farm-grid"]["mission"]["origin"].is_object() && ex["paper-s1"].is_object());
    app.shutdown().await.unwrap();
}
