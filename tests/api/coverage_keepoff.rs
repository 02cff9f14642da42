//! `mission.coverage.exclusion_buffer_m` through the real app: bad values are 422s naming the field
//! and the limit; a buffer leaves more of the ridge field unsprayed, and the result says how much.

use crate::helpers::{scenario, spawn};
use serde_json::{json, Value};

const PTR: &str = "#/mission/coverage/exclusion_buffer_m";

#[tokio::test]
async fn a_negative_too_large_or_non_number_exclusion_buffer_is_422_naming_the_field() {
    let app = spawn().await;
    let cases = [
        (json!(-1), "between 0 and 100"),
        (json!(-0.001), "between 0 and 100"),
        (json!(100.5), "between 0 and 100"),
        (json!(1e300), "between 0 and 100"),
        (json!("3"), "expected"),
        (json!(true), "expected"),
        (json!([3]), "expected"),
    ];
    for (value, want) in cases {
        let mut b = scenario("coverage-ridge");
        b["mission"]["coverage"]["exclusion_buffer_m"] = value.clone();
        let r = app.submit(&b).await;
        assert_eq!(r.status().as_u16(), 422, "{value}");
        let v: Value = r.json().await.unwrap();
        let e = &v["errors"][0];
        assert_eq!(e["pointer"], PTR, "{value}: {v}");
        let detail = e["detail"].as_str().unwrap();
        assert!(detail.contains(want), "{value}: {detail}");
    }
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn a_3_m_exclusion_buffer_leaves_more_unsprayed_beside_the_pond_and_reports_it() {
    let app = spawn().await;
    let mut results = Vec::new();
    for buffer in [json!(null), json!(0), json!(3)] {
        let mut b = scenario("coverage-ridge");
        b["mission"]["coverage"]["exclusion_buffer_m"] = buffer;
        let job = app.plan(&b).await;
        assert_eq!(
            job["result"]["feasible"], true,
            "{}",
            job["result"]["coverage"]
        );
        results.push(job["result"]["coverage"].clone());
    }
    let num = |c: &Value, k: &str| c[k].as_f64().unwrap();
    assert_eq!(results[0], results[1], "absent is 0");
    let (c0, c3) = (&results[1], &results[2]);
    for c in [c0, c3] {
        let want = num(c, "field_area_m2") * (1.0 - num(c, "covered_fraction"));
        assert!((num(c, "unsprayed_m2") - want).abs() < 1e-6, "{c}");
    }
    // the pond is a 40 m square: every band cut over it has its gap widened by 3 m at both ends,
    // and those bands span at least its 40 m across the lines
    let more = num(c3, "unsprayed_m2") - num(c0, "unsprayed_m2");
    assert!(more > 2.0 * 3.0 * 40.0, "{more}: {c0} {c3}");
    assert!(num(c3, "spray_length_m") < num(c0, "spray_length_m"));
    app.shutdown().await.unwrap();
}
