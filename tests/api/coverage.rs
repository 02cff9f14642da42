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

#[tokio::test]
async fn a_concave_field_with_an_exclusion_over_a_ridge_is_covered_and_flown_inside_the_agl_band() {
    let app = spawn().await;
    let body = scenario("coverage-ridge");
    let r = app
        .client
        .post(app.url("/v1/plans?wait=60"))
        .json(&body)
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 200);
    let v: Value = r.json().await.unwrap();
    let res = &v["result"];
    assert_eq!(res["feasible"], true, "{}", res["coverage"]);
    let wps = pts(&res["waypoints"]);
    let cov = &body["mission"]["coverage"];
    let (field, hole) = (ring(&cov["field"]), ring(&cov["exclusions"][0]));
    let (w, agl, tol) = (
        cov["swath_width_m"].as_f64().unwrap(),
        cov["agl_m"].as_f64().unwrap(),
        cov["agl_tolerance_m"].as_f64().unwrap(),
    );
    let spray: Vec<(usize, usize)> = res["segments"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|s| s["kind"] == "spray")
        .map(|s| {
            (
                s["from"].as_u64().unwrap() as usize,
                s["to"].as_u64().unwrap() as usize,
            )
        })
        .collect();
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
    // AGL band along every spray segment, 100 points per piece, on the terrain evaluated here
    for &(a, b) in &spray {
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
