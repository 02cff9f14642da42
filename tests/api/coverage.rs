//! Coverage missions through the real app, judged by a checker of its own: it rasterises the field
//! (1 m cells), marks the cells within half a swath of a spray segment, and evaluates the peaks
//! terrain itself (paper Eq. 1) along the spray segments.

use crate::helpers::{scenario, spawn};
use serde_json::Value;

fn pts(v: &Value) -> Vec<[f64; 3]> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|p| {
            [
                p[0].as_f64().unwrap(),
                p[1].as_f64().unwrap(),
                p[2].as_f64().unwrap(),
            ]
        })
        .collect()
}

fn ring(v: &Value) -> Vec<[f64; 2]> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|p| [p[0].as_f64().unwrap(), p[1].as_f64().unwrap()])
        .collect()
}

pub(crate) fn inside(r: &[[f64; 2]], p: [f64; 2]) -> bool {
    let mut c = false;
    for i in 0..r.len() {
        let (a, b) = (r[i], r[(i + 1) % r.len()]);
        if (a[1] > p[1]) != (b[1] > p[1])
            && p[0] < a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0])
        {
            c = !c;
        }
    }
    c
}

/// Distance from `p` to the horizontal segment `a → b`.
pub(crate) fn dist_seg(p: [f64; 2], a: [f64; 3], b: [f64; 3]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let l2 = dx * dx + dy * dy;
    let t = if l2 == 0.0 {
        0.0
    } else {
        (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2).clamp(0.0, 1.0)
    };
    (p[0] - a[0] - t * dx).hypot(p[1] - a[1] - t * dy)
}

fn peaks_height(terrain: &Value, x: f64, y: f64) -> f64 {
    terrain["peaks"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| {
            let u = (x - p["center"][0].as_f64().unwrap()) / p["spread"][0].as_f64().unwrap();
            let v = (y - p["center"][1].as_f64().unwrap()) / p["spread"][1].as_f64().unwrap();
            p["height"].as_f64().unwrap() * (-(u * u) - v * v).exp()
        })
        .sum()
}

/// The `from..=to` waypoint ranges of the segments of `kind`.
fn ranges(res: &Value, kind: &str) -> Vec<(usize, usize)> {
    res["segments"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|s| s["kind"] == kind)
        .map(|s| {
            (
                s["from"].as_u64().unwrap() as usize,
                s["to"].as_u64().unwrap() as usize,
            )
        })
        .collect()
}

/// The AGL band along every spray segment, 100 points per piece, on the terrain evaluated here.
fn check_band(body: &Value, wps: &[[f64; 3]], spray: &[(usize, usize)]) {
    let cov = &body["mission"]["coverage"];
    let (agl, tol) = (
        cov["agl_m"].as_f64().unwrap(),
        cov["agl_tolerance_m"].as_f64().unwrap(),
    );
    for &(a, b) in spray {
        for s in wps[a..=b].windows(2) {
            for k in 0..=100 {
                let t = k as f64 / 100.0;
                let p = [
                    s[0][0] + t * (s[1][0] - s[0][0]),
                    s[0][1] + t * (s[1][1] - s[0][1]),
                    s[0][2] + t * (s[1][2] - s[0][2]),
                ];
                let h = p[2] - peaks_height(&body["terrain"], p[0], p[1]);
                assert!((h - agl).abs() <= tol + 1e-6, "{p:?}: {h} m above ground");
            }
        }
    }
}

/// Plans `body` on an app of its own until it succeeded: the result.
async fn planned(body: &Value) -> Value {
    let app = spawn().await;
    let v = app.plan(body).await;
    app.shutdown().await.unwrap();
    v["result"].clone()
}

#[tokio::test]
async fn a_field_over_a_slope_is_sprayed_inside_the_agl_band() {
    let mut body = scenario("coverage-ridge");
    body["terrain"]["peaks"] =
        serde_json::json!([{"center": [700, 300], "height": 150, "spread": [300, 3000]}]);
    body["mission"]["coverage"]["field"] =
        serde_json::json!([[150, 150], [450, 160], [440, 400], [160, 420]]);
    body["mission"]["coverage"]["exclusions"] = serde_json::json!([]);
    let res = planned(&body).await;
    assert_eq!(res["feasible"], true, "{}", res["coverage"]);
    let wps = pts(&res["waypoints"]);
    let spray = ranges(&res, "spray");
    assert!(spray.len() > 10);
    // the ground really slopes under the field: tens of metres between its corners
    let h = |x: f64, y: f64| peaks_height(&body["terrain"], x, y);
    assert!(h(450.0, 160.0) - h(150.0, 150.0) > 40.0);
    check_band(&body, &wps, &spray);
}

/// True when the horizontal segment `a → b` comes strictly closer than `r` to `c`.
fn enters_disc(a: [f64; 3], b: [f64; 3], c: [f64; 2], r: f64) -> bool {
    dist_seg(c, a, b) < r
}

#[tokio::test]
async fn a_field_behind_a_no_fly_zone_is_reached_around_it() {
    let mut body = scenario("coverage-ridge");
    let (c, r) = ([150.0, 150.0], 45.0);
    body["airspace"] =
        serde_json::json!({"no_fly": [{"kind": "cylinder", "center": c, "radius_m": r}]});
    let res = planned(&body).await;
    assert_eq!(res["feasible"], true, "{}", res["infeasible_reason"]);
    let wps = pts(&res["waypoints"]);
    for w in wps.windows(2) {
        assert!(!enters_disc(w[0], w[1], c, r), "{:?} enters the zone", w);
    }
    // the zone is in the way: the straight line between the ends of a transit leg (base and field)
    // crosses it, so that leg went around
    let blocked = ranges(&res, "transit")
        .into_iter()
        .filter(|&(a, b)| enters_disc(wps[a], wps[b], c, r))
        .count();
    assert!(blocked >= 1);
    assert!(res["coverage"]["covered_fraction"].as_f64().unwrap() >= 0.99);
}

#[tokio::test]
async fn a_concave_field_with_an_exclusion_over_a_ridge_is_covered_and_flown_inside_the_agl_band() {
    let app = spawn().await;
    let body = scenario("coverage-ridge");
    let v = app.plan(&body).await;
    let res = &v["result"];
    assert_eq!(res["feasible"], true, "{}", res["coverage"]);
    let wps = pts(&res["waypoints"]);
    let cov = &body["mission"]["coverage"];
    let (field, hole) = (ring(&cov["field"]), ring(&cov["exclusions"][0]));
    let w = cov["swath_width_m"].as_f64().unwrap();
    let spray = ranges(res, "spray");
    assert!(spray.len() > 10);
    // coverage: 1 m cells of the field minus the exclusion, covered when within w/2 of a spray segment
    let (mut cells, mut covered) = (0u64, 0u64);
    for i in 0..600 {
        for j in 0..600 {
            let p = [i as f64 + 0.5, j as f64 + 0.5];
            if !inside(&field, p) || inside(&hole, p) {
                continue;
            }
            cells += 1;
            let hit = spray.iter().any(|&(a, b)| {
                wps[a..=b]
                    .windows(2)
                    .any(|s| dist_seg(p, s[0], s[1]) <= w / 2.0 + 1e-9)
            });
            covered += u64::from(hit);
        }
    }
    let frac = covered as f64 / cells as f64;
    assert!(frac >= 0.99, "independent coverage {frac}");
    let reported = res["coverage"]["covered_fraction"].as_f64().unwrap();
    assert!(
        (frac - reported).abs() < 0.01,
        "{frac} vs reported {reported}"
    );
    check_band(&body, &wps, &spray);
    assert_eq!(wps[0], wps[wps.len() - 1], "a round trip back to start");
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn bad_field_polygons_are_422_naming_the_vertex() {
    let app = spawn().await;
    let cases = [
        (
            serde_json::json!([[200, 200], [500, 500], [500, 200], [200, 500]]),
            "#/mission/coverage/field/",
        ),
        (
            serde_json::json!([[200, 200], [900, 230], [540, 520]]),
            "#/mission/coverage/field/1",
        ),
        (
            serde_json::json!([[200, 200], [300, 300]]),
            "#/mission/coverage/field",
        ),
    ];
    for (field, want) in cases {
        let mut b = scenario("coverage-ridge");
        b["mission"]["coverage"]["field"] = field;
        let r = app.submit(&b).await;
        assert_eq!(r.status().as_u16(), 422);
        let v: Value = r.json().await.unwrap();
        let p = v["errors"][0]["pointer"].as_str().unwrap().to_string();
        assert!(p.starts_with(want), "{p} for {want}: {v}");
    }
    app.shutdown().await.unwrap();
}
