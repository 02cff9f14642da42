//! Exports of a finished plan, parsed back and checked against their formats' rules.

use crate::helpers::*;
use serde_json::{json, Value};
use uavplan_core::geo::Origin;

#[tokio::test]
async fn a_geo_referenced_plan_exports_to_qgc_plan_wpl_geojson_and_kml_with_absolute_altitudes() {
    let app = spawn().await;
    let body = scenario("farm-grid");
    let (id, result) = app.plan_feasible(&body).await;
    let origin = &body["mission"]["origin"];
    let alt0 = origin["alt_m"].as_f64().unwrap();
    let wps = result["waypoints"].as_array().unwrap().clone();

    // tolerance_m=0: every waypoint (the default simplifies, see below)
    let r = app.export(&id, "mission.plan?tolerance_m=0").await;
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

    let text = app
        .export_text(&id, "mission.waypoints?tolerance_m=0")
        .await;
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
async fn a_file_asked_for_as_bytes_comes_as_octet_stream_with_the_same_bytes() {
    let app = spawn().await;
    let (id, _) = app.plan_feasible(&quick_s1(30)).await;
    let url = app.url(&format!("/v1/plans/{id}/plot.svg"));
    let get = |accept: &'static str| {
        let req = app.client.get(&url).header("accept", accept);
        async move {
            let r = req.send().await.unwrap();
            let t = r.headers()["content-type"].to_str().unwrap().to_string();
            (t, r.bytes().await.unwrap())
        }
    };
    let (native, svg) = get("image/svg+xml").await;
    let (bytes, same) = get("application/octet-stream").await;
    let (both, _) = get("application/octet-stream, image/svg+xml").await;
    assert_eq!(
        (native.as_str(), bytes.as_str(), both.as_str()),
        ("image/svg+xml", "application/octet-stream", "image/svg+xml")
    );
    assert_eq!(svg, same);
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
    assert!(ex["spray-prescription"]["mission"]["coverage"]["prescription"]["features"].is_array());
    app.shutdown().await.unwrap();
}

/// The local positions of a `.plan`'s NAV_WAYPOINT items, through `o`'s tangent plane.
fn plan_waypoints(plan: &Value, o: &Origin) -> Vec<[f64; 3]> {
    (plan["mission"]["items"].as_array().unwrap().iter())
        .filter(|it| it["command"] == 16)
        .map(|it| {
            let [la, lo, al] = [4, 5, 6].map(|k| it["params"][k].as_f64().unwrap());
            o.to_local(la, lo, al)
        })
        .collect()
}

/// Distance from `p` to the polyline `line` (exact per segment, in 3D).
fn to_polyline(p: &[f64; 3], line: &[[f64; 3]]) -> f64 {
    (line.windows(2))
        .map(|w| {
            let d = [0, 1, 2].map(|k| w[1][k] - w[0][k]);
            let l2: f64 = d.iter().map(|x| x * x).sum();
            let t = if l2 == 0.0 {
                0.0
            } else {
                ((0..3).map(|k| (p[k] - w[0][k]) * d[k]).sum::<f64>() / l2).clamp(0.0, 1.0)
            };
            uavplan_core::geom::dist(p, &[0, 1, 2].map(|k| w[0][k] + t * d[k]))
        })
        .fold(f64::INFINITY, f64::min)
}

#[tokio::test]
async fn mission_files_are_simplified_to_half_a_metre_by_default_and_tolerance_zero_keeps_every_waypoint(
) {
    let app = spawn().await;
    let body = scenario("farm-grid");
    let o: Origin = serde_json::from_value(body["mission"]["origin"].clone()).unwrap();
    let (id, res) = app.plan_feasible(&body).await;
    let wps: Vec<[f64; 3]> = (res["waypoints"].as_array().unwrap().iter())
        .map(|w| [0, 1, 2].map(|k| w[k].as_f64().unwrap()))
        .collect();
    let r = app.export(&id, "mission.plan").await;
    let h = |k: &str| r.headers()[k].to_str().unwrap().to_string();
    assert_eq!(h("x-uavplan-feasible"), "true");
    // 0.5 m, halved until the file verifies
    let t: f64 = h("x-uavplan-tolerance-m").parse().unwrap();
    assert!(
        t > 0.0 && t <= 0.5 && (0.5 / t).log2().fract() == 0.0,
        "{t}"
    );
    let n: usize = h("x-uavplan-waypoints").parse().unwrap();
    let lean = r.bytes().await.unwrap();
    let plan: Value = serde_json::from_slice(&lean).unwrap();
    let kept = plan_waypoints(&plan, &o);
    assert_eq!(kept.len(), n);
    assert!(2 * n < wps.len(), "{n} of {} waypoints", wps.len());
    assert!(
        crate::sorties::is_subsequence(&kept, &wps, 1e-6),
        "the planned waypoints, some left out"
    );
    let worst = (wps.iter())
        .map(|p| to_polyline(p, &kept))
        .fold(0.0, f64::max);
    assert!(
        worst <= t + 1e-6,
        "a left-out waypoint {worst} m off the file's path"
    );
    let same = app
        .export(&id, "mission.plan?tolerance_m=0.5")
        .await
        .bytes()
        .await
        .unwrap();
    assert_eq!(same, lean, "the default is tolerance_m=0.5");

    let r = app.export(&id, "mission.plan?tolerance_m=0").await;
    assert_eq!(r.headers()["x-uavplan-tolerance-m"], "0");
    let all = plan_waypoints(&r.json().await.unwrap(), &o);
    assert_eq!(all.len(), wps.len(), "tolerance_m=0 keeps every waypoint");
    let text = app
        .export_text(&id, "mission.waypoints?tolerance_m=0")
        .await;
    assert_eq!(text.lines().count(), 1 + 1 + 1 + wps.len() + 1);
    let g = app.export_json(&id, "path.geojson").await;
    let c = g["geometry"]["coordinates"].as_array().unwrap().len();
    assert_eq!(c, wps.len(), "GeoJSON keeps every waypoint unless asked");
    app.shutdown().await.unwrap();
}

/// paper-s1 with an origin and the goal walled off by four full-height bars: a finished job, at
/// once, with `feasible: false`.
fn walled_goal() -> Value {
    let mut body = scenario("paper-s1");
    body["mission"]["origin"] = json!({"lat": 47.0, "lon": 8.5, "alt_m": 400.0});
    let rect = |x0: f64, y0: f64, x1: f64, y1: f64| json!({"kind": "polygon", "vertices": [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]});
    body["airspace"] = json!({ "no_fly": [
        rect(66.0, 76.0, 74.0, 110.0),
        rect(86.0, 76.0, 94.0, 110.0),
        rect(66.0, 76.0, 94.0, 84.0),
        rect(66.0, 96.0, 94.0, 110.0),
    ]});
    body
}

#[tokio::test]
async fn a_mission_export_of_an_unverified_plan_is_409_infeasible_plan_unless_allow_infeasible_is_true(
) {
    let app = spawn().await;
    let job = app.plan(&walled_goal()).await;
    let id = id_of(&job);
    assert_eq!(job["result"]["feasible"], false, "{}", job["result"]);
    for f in ["mission.plan", "mission.waypoints", "sorties.zip"] {
        let (s, p) = status_json(app.get(&format!("/v1/plans/{id}/{f}"))).await;
        assert_eq!(
            (s, p["code"].as_str()),
            (409, Some("infeasible_plan")),
            "{f}: {p}"
        );
        assert_eq!(p["type"], "https://uavplan.dev/problems/infeasible-plan");
        let d = p["detail"].as_str().unwrap();
        assert!(d.contains("wall the goal off"), "the reason: {d}");
        assert!(d.contains("?allow_infeasible=true"), "the override: {d}");
        let r = app.export(&id, &format!("{f}?allow_infeasible=true")).await;
        assert_eq!(r.status().as_u16(), 200, "{f} with the override");
        assert_eq!(r.headers()["x-uavplan-feasible"], "false", "{f} marked");
        let r = app
            .export(&id, &format!("{f}?allow_infeasible=false"))
            .await;
        assert_eq!(r.status().as_u16(), 409, "{f}");
    }
    let r = app.export(&id, "path.geojson").await;
    assert_eq!(
        (
            r.status().as_u16(),
            r.headers()["x-uavplan-feasible"].to_str().unwrap()
        ),
        (200, "false")
    );
    let g: Value = r.json().await.unwrap();
    let props = &g["features"][0]["properties"];
    assert_eq!(props["feasible"], false, "{props}");
    assert!(props["infeasible_reason"]
        .as_str()
        .unwrap()
        .contains("wall the goal off"));
    let k = app.export_text(&id, "path.kml").await;
    let head = k.split("<LineString>").next().unwrap();
    assert!(
        head.contains("<name>NOT VERIFIED: paper-s1") && head.contains("wall the goal off"),
        "{head}"
    );
    let r = app.export(&id, "plot.svg").await;
    assert_eq!(r.headers()["x-uavplan-feasible"], "false");
    assert!(r.text().await.unwrap().contains("NOT VERIFIED"));
    app.shutdown().await.unwrap();
}
