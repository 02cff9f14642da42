//! `GET /v1/plans`: a tenant's jobs, newest first, paged by cursor, filtered, summaries not results.

use crate::helpers::*;
use serde_json::Value;

fn ids(page: &Value) -> Vec<String> {
    (page["items"].as_array().expect("items").iter())
        .map(id_of)
        .collect()
}

#[tokio::test]
async fn the_job_list_pages_a_tenants_jobs_newest_first_and_shows_summaries_not_arrays() {
    let (ka, kb) = ("uvp_list_key_a_0123456789", "uvp_list_key_b_0123456789");
    let app = spawn_with(|s| with_api_keys(s, &[("farm-a", ka), ("farm-b", kb)])).await;
    let (a, b) = (
        app.with_client(keyed_client(ka)),
        app.with_client(keyed_client(kb)),
    );
    let mut mine = Vec::new();
    for i in 0..5 {
        let mut body = quick_s1(5);
        body["planner"]["seed"] = (i + 1).into();
        mine.push(a.submit_id(&body).await);
    }
    let theirs = b.submit_id(&quick_s1(5)).await;
    a.wait_all_done(&mine, PATIENCE).await;
    mine.reverse(); // newest first

    let (s, all) = a.get_json("/v1/plans").await;
    assert_eq!((s, ids(&all)), (200, mine.clone()), "{all}");
    assert!(all["next"].is_null(), "one page: {all}");
    let first = &all["items"][0];
    assert_eq!(
        (
            first["status"].as_str(),
            first["seed"].as_u64(),
            first["algorithm"].as_str()
        ),
        (Some("succeeded"), Some(5), Some("hmsdbo")),
        "{first}"
    );
    let summary = &first["result"];
    assert!(summary["length_m"].as_f64().unwrap() > 0.0, "{summary}");
    assert!(summary["cost"]["total"].is_number(), "{summary}");
    for arrays in ["waypoints", "control_points", "convergence", "stages"] {
        assert!(summary.get(arrays).is_none(), "{arrays} in {summary}");
    }
    let (_, full) = a.get_json(&format!("/v1/plans/{}", mine[0])).await;
    assert_eq!(summary["length_m"], full["result"]["length_m"]);
    assert!(full["result"]["waypoints"].as_array().unwrap().len() > 2);

    // Pages of two, following `next`, give the same jobs in the same order.
    let mut paged = Vec::new();
    let mut url = "/v1/plans?limit=2".to_string();
    loop {
        let (s, page) = a.get_json(&url).await;
        assert_eq!(s, 200, "{page}");
        assert!(page["items"].as_array().unwrap().len() <= 2);
        paged.extend(ids(&page));
        match page["next"].as_str() {
            Some(c) => url = format!("/v1/plans?limit=2&cursor={c}"),
            None => break,
        }
    }
    assert_eq!(paged, mine);

    // Filters, and the other tenant sees only its own job.
    let (_, queued) = a.get_json("/v1/plans?status=queued").await;
    assert_eq!(ids(&queued), Vec::<String>::new());
    let t = all["items"][2]["submitted_at_ms"].as_f64().unwrap();
    let (_, newer) = a.get_json(&format!("/v1/plans?created_after={t}")).await;
    assert_eq!(ids(&newer), mine[..2]);
    let (_, older) = a
        .get_json(&format!(
            "/v1/plans?created_before={t}&created_after=2020-01-01T00:00:00Z"
        ))
        .await;
    assert_eq!(ids(&older), mine[3..]);
    let (_, other) = b.get_json("/v1/plans").await;
    assert_eq!(ids(&other), [theirs]);

    for (q, name) in [
        ("limit=0", "limit"),
        ("limit=101", "limit"),
        ("status=done", "status"),
        ("created_after=tomorrow", "created_after"),
        ("cursor=not-a-cursor", "cursor"),
        ("page=2", "page"),
    ] {
        let (s, p) = a.get_json(&format!("/v1/plans?{q}")).await;
        assert_eq!(
            (s, p["code"].as_str()),
            (400, Some("bad_parameter")),
            "{q}: {p}"
        );
        assert!(p["detail"].as_str().unwrap().contains(name), "{q}: {p}");
    }
}
