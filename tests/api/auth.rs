//! API keys: 401 without a valid key, tenants isolated on every route, idempotency keys and rate
//! limits per tenant, `/metrics` on the admin bind.

use crate::helpers::*;
use serde_json::Value;

const KEY_A: &str = "uvp_test_key_of_farm_a_0123456789";
const KEY_B: &str = "uvp_test_key_of_farm_b_0123456789";

/// The app with API keys for farm-a (KEY_A) and farm-b (KEY_B), and settings changed by `f`.
async fn spawn_with_keys(f: impl FnOnce(&mut uavplan::api::config::Settings)) -> TestApp {
    spawn_with(|s| {
        with_api_keys(s, &[("farm-a", KEY_A), ("farm-b", KEY_B)]);
        f(s);
    })
    .await
}

#[tokio::test]
async fn with_auth_on_every_v1_route_needs_a_valid_key_and_health_stays_open() {
    let app = spawn_with_keys(|_| {}).await;
    let c = &app.client;
    let id = "00000000-0000-0000-0000-000000000000";
    let routes = [
        ("GET", format!("/v1/plans/{id}")),
        ("POST", format!("/v1/plans/{id}/cancel")),
        ("DELETE", format!("/v1/plans/{id}")),
        ("GET", format!("/v1/plans/{id}/events")),
        ("GET", format!("/v1/plans/{id}/path.geojson")),
        ("GET", "/v1/examples".to_string()),
        ("GET", "/v1/limits".to_string()),
        ("GET", "/metrics".to_string()),
    ];
    for (method, path) in &routes {
        for auth in [None, Some("Bearer not-a-key"), Some(KEY_A)] {
            let mut req = c.request(method.parse().unwrap(), app.url(path));
            if let Some(a) = auth {
                req = req.header("authorization", a); // the last one lacks the "Bearer " scheme
            }
            let r = req.send().await.unwrap();
            assert_eq!(r.status().as_u16(), 401, "{method} {path} with {auth:?}");
            assert_eq!(r.headers()["www-authenticate"], "Bearer realm=\"uavplan\"");
            let v: Value = r.json().await.unwrap();
            assert_eq!(v["code"], "unauthorized");
        }
    }
    let (s, v) = status_json(app.post("/v1/plans").json(&quick_s1(5))).await;
    assert_eq!((s, v["code"].as_str()), (401, Some("unauthorized")));
    for open in ["/livez", "/readyz", "/openapi.json", "/"] {
        assert_eq!(app.status_of(open).await, 200, "{open} stays open");
    }
    let (s, _) = status_json(app.get("/v1/limits").bearer_auth(KEY_A)).await;
    assert_eq!(s, 200);
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn one_tenant_gets_404_for_another_tenants_job_on_every_route() {
    let app = spawn_with_keys(|_| {}).await;
    let mut body = quick_s1(10);
    body["mission"]["origin"] = serde_json::json!({ "lat": 47.0, "lon": 8.5, "alt_m": 450.0 });
    let (s, job) = status_json(app.post("/v1/plans?wait=30").bearer_auth(KEY_A).json(&body)).await;
    assert_eq!((s, job["status"].as_str()), (200, Some("succeeded")));
    let id = job["id"].as_str().unwrap();
    let reads = [
        format!("/v1/plans/{id}"),
        format!("/v1/plans/{id}/events"),
        format!("/v1/plans/{id}/mission.plan"),
        format!("/v1/plans/{id}/mission.waypoints"),
        format!("/v1/plans/{id}/mission.kmz"),
        format!("/v1/plans/{id}/path.geojson"),
        format!("/v1/plans/{id}/path.kml"),
        format!("/v1/plans/{id}/plot.svg"),
    ];
    for p in &reads {
        let own = app.get(p).bearer_auth(KEY_A).send().await.unwrap();
        assert_eq!(own.status().as_u16(), 200, "the owner reads {p}");
        let (s, v) = status_json(app.get(p).bearer_auth(KEY_B)).await;
        assert_eq!((s, v["code"].as_str()), (404, Some("not_found")), "{p}");
    }
    let events = format!("/v1/plans/{id}/events");
    assert_eq!(
        app.status_of(&format!("{events}?access_token={KEY_B}"))
            .await,
        404,
        "events with B's key in the query"
    );
    let own_query = app.fetch(&format!("{events}?access_token={KEY_A}")).await;
    assert_eq!(own_query.status().as_u16(), 200);
    assert!(own_query.text().await.unwrap().contains("event: result"));
    assert_eq!(
        app.status_of(&format!("/v1/plans/{id}?access_token={KEY_A}"))
            .await,
        401,
        "only the event stream takes the key in the URL"
    );
    for req in [
        app.post(&format!("/v1/plans/{id}/cancel")),
        app.delete(&format!("/v1/plans/{id}")),
    ] {
        let (s, _) = status_json(req.bearer_auth(KEY_B)).await;
        assert_eq!(s, 404, "B cannot cancel A's job");
    }
    let (_, still) = status_json(app.get(&format!("/v1/plans/{id}")).bearer_auth(KEY_A)).await;
    assert_eq!(still["status"], "succeeded");
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn idempotency_keys_are_scoped_to_the_tenant() {
    let app = spawn_with_keys(|_| {}).await;
    let submit = |key: &'static str, body: Value| {
        app.post("/v1/plans")
            .bearer_auth(key)
            .header("idempotency-key", "order-42")
            .json(&body)
    };
    let (sa, a) = status_json(submit(KEY_A, quick_s1(5))).await;
    let (sb, b) = status_json(submit(KEY_B, quick_s1(6))).await;
    assert_eq!(
        (sa, sb),
        (202, 202),
        "B's different request under the same key is B's own: {b}"
    );
    assert_ne!(a["id"], b["id"]);
    let (sa2, a2) = status_json(submit(KEY_A, quick_s1(5))).await;
    assert!(sa2 == 200 || sa2 == 202);
    assert_eq!(a2["id"], a["id"], "A's retry finds A's job");
    let (s, v) = status_json(submit(KEY_A, quick_s1(6))).await;
    assert_eq!(
        (s, v["code"].as_str()),
        (422, Some("idempotency_key_reused"))
    );
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn the_submit_rate_limit_counts_per_key_not_per_address() {
    let app = spawn_with_keys(|s| {
        s.rate_limit_per_minute = 1;
        s.rate_limit_burst = 2;
        s.queue_capacity = 16;
    })
    .await;
    let post = |key: &'static str| app.post("/v1/plans").bearer_auth(key).json(&quick_s1(3));
    for _ in 0..2 {
        assert_eq!(status_json(post(KEY_A)).await.0, 202);
    }
    let r = post(KEY_A).send().await.unwrap();
    assert_eq!(r.status().as_u16(), 429);
    let retry: u64 = r.headers()["retry-after"]
        .to_str()
        .unwrap()
        .parse()
        .unwrap();
    assert!((1..=60).contains(&retry), "Retry-After {retry}");
    let v: Value = r.json().await.unwrap();
    assert!(v["detail"].as_str().unwrap().contains("farm-a"), "{v}");
    assert_eq!(
        status_json(post(KEY_B)).await.0,
        202,
        "B, from the same address, has its own budget"
    );
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn metrics_move_to_the_admin_bind_when_one_is_configured() {
    let app = spawn_with_keys(|s| s.admin_bind = "127.0.0.1:0".into()).await;
    let admin = app.admin.clone().expect("admin bind");
    let admin = Service::at(admin);
    let r = admin.fetch("/metrics").await;
    assert_eq!(r.status().as_u16(), 200, "no key on the admin bind");
    assert!(r.text().await.unwrap().contains("uavplan_"));
    for p in ["/livez", "/readyz"] {
        assert_eq!(admin.status_of(p).await, 200);
    }
    let (s, _) = status_json(app.get("/metrics").bearer_auth(KEY_A)).await;
    assert_eq!(s, 404, "not on the API bind");
    let (s, _) = admin.get_json("/v1/limits").await;
    assert_eq!(s, 404, "the API is not on the admin bind");
    app.shutdown().await.unwrap();
}
