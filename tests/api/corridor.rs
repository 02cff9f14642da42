//! Corridor scans (`mission.coverage.corridor`) through the real app: lines parallel to a bending
//! line at QGroundControl's count and spacing, the strip covered (checked here on a grid of points
//! against the returned waypoints, not against the service's metrics), and bad corridors named.

use crate::helpers::*;
use serde_json::{json, Value};

type P = [f64; 2];

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap()
}

fn pt(v: &Value) -> P {
    [f(&v[0]), f(&v[1])]
}

/// Unit direction and left normal of `a → b`.
fn frame(a: P, b: P) -> (P, P, f64) {
    let l = (b[0] - a[0]).hypot(b[1] - a[1]);
    let d = [(b[0] - a[0]) / l, (b[1] - a[1]) / l];
    (d, [-d[1], d[0]], l)
}

fn dot(a: P, b: P) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

fn minus(a: P, b: P) -> P {
    [a[0] - b[0], a[1] - b[1]]
}

/// The imaging legs: consecutive waypoint pairs of the spray segments, horizontally.
fn imaging_legs(res: &Value) -> Vec<(P, P)> {
    let w = res["waypoints"].as_array().unwrap();
    let at = |s: &Value, k: &str| s[k].as_u64().unwrap() as usize;
    (res["segments"].as_array().unwrap().iter())
        .filter(|s| s["kind"] == "spray")
        .flat_map(|s| (at(s, "from")..at(s, "to")).map(|k| (pt(&w[k]), pt(&w[k + 1]))))
        .filter(|(a, b)| (b[0] - a[0]).hypot(b[1] - a[1]) > 1e-6)
        .collect()
}

#[tokio::test]
async fn a_corridor_along_a_bending_hedge_is_imaged_by_lines_parallel_to_it_at_qgcs_count_and_spacing(
) {
    let app = spawn().await;
    let b = scenario("corridor-hedge");
    let (_, res) = app.plan_feasible(&b).await;
    let c = &b["mission"]["coverage"]["corridor"];
    let line: Vec<P> = c["line"].as_array().unwrap().iter().map(pt).collect();
    let width = f(&c["width_m"]);
    let cam = &res["coverage"]["camera"];
    let (s, side) = (f(&cam["line_spacing_m"]), f(&cam["footprint_m"][0]));
    // QGroundControl's count: ⌈width / spacing⌉, centred here
    let n = (width / s).ceil() as usize;
    assert_eq!(n, 5);
    let want: Vec<f64> = (0..n)
        .map(|k| ((n - 1) as f64 / 2.0 - k as f64) * s)
        .collect();
    let legs = imaging_legs(&res);
    let mut seen = vec![vec![false; line.len() - 1]; n];
    for &(a, e) in &legs {
        // parallel to one segment of the line, at one of the offsets from it
        let (d, _, _) = frame(a, e);
        let (j, (_, nrm, _)) = (line.windows(2).map(|w| frame(w[0], w[1])))
            .enumerate()
            .find(|(_, (dj, _, _))| dot(d, *dj).abs() > 1.0 - 1e-9)
            .unwrap_or_else(|| panic!("{a:?} → {e:?} is parallel to no segment of the line"));
        let o = dot(minus(a, line[j]), nrm);
        assert!((dot(minus(e, line[j]), nrm) - o).abs() < 1e-6);
        let k = (want.iter().position(|w| (w - o).abs() < 1e-6))
            .unwrap_or_else(|| panic!("offset {o} is none of {want:?}"));
        seen[k][j] = true;
    }
    assert!(
        seen.iter().all(|l| l.iter().all(|&x| x)),
        "every line follows every segment, through both bends: {seen:?}"
    );
    // every point of the strip (1 m grid, the bends' mitred corners included) under an image band
    let covered = |p: P| {
        legs.iter().any(|&(a, e)| {
            let (d, nrm, l) = frame(a, e);
            let q = minus(p, a);
            (-1e-9..=l + 1e-9).contains(&dot(q, d)) && dot(q, nrm).abs() <= side / 2.0
        })
    };
    let (mut all, mut hit) = (0, 0);
    for w in line.windows(2) {
        let (d, nrm, l) = frame(w[0], w[1]);
        for i in 0..l.floor() as usize {
            for k in 0..=width as usize {
                let (u, v) = (i as f64 + 0.5, k as f64 - width / 2.0);
                let p = [
                    w[0][0] + u * d[0] + v * nrm[0],
                    w[0][1] + u * d[1] + v * nrm[1],
                ];
                all += 1;
                hit += usize::from(covered(p));
            }
        }
    }
    assert!(all > 30_000 && hit == all, "{hit} of {all} points imaged");
    assert!(f(&res["coverage"]["covered_fraction"]) > 0.999);
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn bad_corridors_are_422_naming_the_field_and_the_vertex() {
    let app = spawn().await;
    let bad = |edit: &dyn Fn(&mut Value), want: &str| {
        let mut b = scenario("corridor-hedge");
        edit(&mut b["mission"]["coverage"]);
        (b, want.to_string())
    };
    let cases = [
        bad(
            &|c| c["field"] = json!([[200, 200], [300, 200], [300, 300]]),
            "#/mission/coverage/corridor",
        ),
        bad(
            &|c| c["corridor"]["line"] = json!([[200, 200]]),
            "#/mission/coverage/corridor/line",
        ),
        bad(
            &|c| c["corridor"]["line"] = json!([[100, 300], [300, 300], [110, 340]]),
            "#/mission/coverage/corridor/line/1",
        ),
        bad(
            &|c| c["corridor"]["width_m"] = json!(0),
            "#/mission/coverage/corridor/width_m",
        ),
        bad(
            &|c| c["angle_deg"] = json!(30),
            "#/mission/coverage/angle_deg",
        ),
        bad(
            &|c| c["corridor"]["line"] = json!([[100, 20], [300, 20]]),
            "#/mission/coverage/corridor",
        ),
        bad(
            &|c| {
                c.as_object_mut().unwrap().remove("corridor");
            },
            "#/mission/coverage/field",
        ),
    ];
    for (b, want) in cases {
        let r = app.submit(&b).await;
        assert_eq!(r.status().as_u16(), 422, "{want}");
        let v: Value = r.json().await.unwrap();
        let p = v["errors"][0]["pointer"].as_str().unwrap();
        assert_eq!(p, want, "{v}");
    }
    app.shutdown().await.unwrap();
}
