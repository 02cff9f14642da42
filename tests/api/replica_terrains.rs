//! Stored terrains, quotas and rate limits across replicas of the real binary on one PostgreSQL
//! database: a DEM uploaded on one replica is planned over on a second and read, listed and deleted
//! on a third, for its tenant only; two replicas together keep a tenant within its terrain quota,
//! the queue within `queue_capacity` and a key within its submit rate. Every replica has its own
//! data directory, so nothing can pass between them through a local file. Skipped (and said so)
//! without `UAVPLAN_TEST_DATABASE_URL`.

use crate::helpers::*;
use crate::replicas::{replica, s4, scratch_db, Replica};
use crate::terrains::{ascii_grid, geo, ground};
use serde_json::{json, Value};

const KEYS: &str = "farm-a:uvp_replica_key_a_0123456789,farm-b:uvp_replica_key_b_0123456789";

/// Replica `r` as `tenant` (`a` or `b`) sees it: every request sends the tenant's API key.
fn as_tenant(r: &Replica, tenant: &str) -> Service {
    r.with_client(keyed_client(&format!(
        "uvp_replica_key_{tenant}_0123456789"
    )))
}

/// A replica with API keys, its own data directory and `extra` settings.
async fn keyed_replica(db: &str, dir: &DataDir, extra: &[(&str, &str)]) -> Replica {
    let mut env = vec![
        ("UAVPLAN_AUTH", "api_key"),
        ("UAVPLAN_API_KEYS", KEYS),
        ("UAVPLAN_DATA_DIR", dir.path().to_str().unwrap()),
    ];
    env.extend_from_slice(extra);
    replica(db, 1, &env).await
}

/// Two keyed replicas with `extra` settings, each with its own data directory.
async fn two_replicas(db: &str, extra: &[(&str, &str)]) -> ([DataDir; 2], Replica, Replica) {
    let dirs = [DataDir::new("replica"), DataDir::new("replica")];
    let a = keyed_replica(db, &dirs[0], extra).await;
    let b = keyed_replica(db, &dirs[1], extra).await;
    (dirs, a, b)
}

/// Uploads an ASCII grid in UTM 32N: the status and the body.
async fn upload(s: &Service, body: String) -> (u16, Value) {
    let r = s.post_raw("/v1/terrains?crs=EPSG:32632", "text/plain", body);
    let r = r.await;
    let status = r.status().as_u16();
    (status, r.json().await.unwrap_or(Value::Null))
}

#[tokio::test]
async fn a_terrain_uploaded_on_one_replica_is_planned_on_a_second_and_read_listed_deleted_on_a_third(
) {
    let Some(db) = scratch_db().await else { return };
    let dirs = [
        DataDir::new("replica"),
        DataDir::new("replica"),
        DataDir::new("replica"),
    ];
    let a = keyed_replica(&db, &dirs[0], &[]).await;
    let b = keyed_replica(&db, &dirs[1], &[]).await;
    let c = keyed_replica(&db, &dirs[2], &[]).await;
    let [a_fa, b_fa, c_fa] = [&a, &b, &c].map(|r| as_tenant(r, "a"));
    let [a_fb, b_fb, c_fb] = [&a, &b, &c].map(|r| as_tenant(r, "b"));
    let (text, rows) = ascii_grid(false);
    let (s, meta) = upload(&a_fa, text.clone()).await;
    assert_eq!(s, 201, "{meta}");
    let id = id_of(&meta);
    let terrain = format!("/v1/terrains/{id}");
    let (s, again) = upload(&b_fa, text.clone()).await;
    assert_eq!(
        (s, &again["id"]),
        (200, &meta["id"]),
        "the same file on another replica"
    );

    let body = json!({
        "terrain": {"kind": "stored", "id": id},
        "mission": {"start": geo(&meta, 0.15, 0.15, 20.0), "goal": geo(&meta, 0.85, 0.8, 20.0),
                    "min_clearance_m": 10.0},
        "planner": {"iterations": 30, "population": 20, "seed": 3}
    });
    let job_id = b_fa.submit_id(&body).await;
    let done = c_fa.wait_succeeded(&job_id).await;
    assert_eq!(done["result"]["feasible"], true, "{done}");
    // The path is over the uploaded ground: its start is 20 m above this test's own ground model.
    let res = &done["result"];
    let o = &res["frame"]["origin"];
    let p0: Vec<f64> = serde_json::from_value(res["waypoints"][0].clone()).unwrap();
    let g = ground(
        &rows,
        o[0].as_f64().unwrap() + p0[0],
        o[1].as_f64().unwrap() + p0[1],
    );
    assert!((p0[2] - g - 20.0).abs() < 1e-6, "{p0:?} over {g}");

    assert_eq!(c_fa.get_json(&terrain).await, (200, meta.clone()));
    let (_, list) = c_fa.get_json("/v1/terrains").await;
    assert_eq!(list["terrains"], json!([meta]));

    // Another tenant, on any replica, sees nothing of it and cannot use or delete it.
    assert_eq!(c_fb.status_of(&terrain).await, 404);
    let (_, list) = a_fb.get_json("/v1/terrains").await;
    assert_eq!(list["terrains"], json!([]));
    let (s, p) = status_json(a_fb.post("/v1/plans").json(&body)).await;
    assert_eq!(
        (s, p["errors"][0]["pointer"].as_str()),
        (422, Some("#/terrain/id")),
        "{p}"
    );
    let r = b_fb.delete(&terrain).send().await.unwrap();
    assert_eq!(r.status().as_u16(), 404);

    let r = c_fa.delete(&terrain).send().await.unwrap();
    assert_eq!(r.status().as_u16(), 204);
    assert_eq!(
        a_fa.status_of(&terrain).await,
        404,
        "deleted for every replica"
    );
    let (s, _) = status_json(b_fa.post("/v1/plans").json(&body)).await;
    assert_eq!(s, 422, "no new plans over a deleted terrain");
    let (s, v) = a_fa.get_json(&format!("/v1/plans/{job_id}")).await;
    assert_eq!((s, v["status"].as_str()), (200, Some("succeeded")), "{v}");
    for d in &dirs {
        assert!(
            !d.path().join("terrains.sqlite").exists(),
            "a replica kept terrains in its own file {}",
            d.path().display()
        );
    }
}

/// An ASCII grid of about 0.6 MiB whose heights depend on `k` (so each `k` is another file).
fn big_grid(k: u32) -> String {
    let n = 300;
    let mut t = format!(
        "ncols {n}\nnrows {n}\nxllcorner 462000\nyllcorner 5205000\ncellsize 10\nNODATA_value -9999\n"
    );
    for r in 0..n {
        let row: Vec<String> = (0..n)
            .map(|c| format!("{:.2}", 400.0 + k as f64 + 0.01 * (r * n + c) as f64 % 97.0))
            .collect();
        t.push_str(&row.join(" "));
        t.push('\n');
    }
    assert!((500_000..900_000).contains(&t.len()), "{} bytes", t.len());
    t
}

#[tokio::test]
async fn two_replicas_together_keep_a_tenant_within_its_terrain_quota() {
    let Some(db) = scratch_db().await else { return };
    let (_dirs, a, b) = two_replicas(&db, &[("UAVPLAN_TERRAIN_QUOTA_MB", "1")]).await;
    let (a_fa, b_fa) = (as_tenant(&a, "a"), as_tenant(&b, "a"));
    // Each round: two files that do not fit together, uploaded at once, one to each replica.
    for round in 0..6 {
        let (x, y) = (big_grid(2 * round), big_grid(2 * round + 1));
        let ((sx, mx), (sy, my)) = tokio::join!(upload(&a_fa, x), upload(&b_fa, y));
        let mut codes = [sx, sy];
        codes.sort();
        assert_eq!(codes, [201, 422], "round {round}: {mx} {my}");
        let (winner, loser) = if sx == 201 { (&mx, &my) } else { (&my, &mx) };
        assert_eq!(loser["code"], "limit_exceeded", "{loser}");
        let (_, list) = a_fa.get_json("/v1/terrains").await;
        let kept: u64 = list["terrains"]
            .as_array()
            .unwrap()
            .iter()
            .map(|t| t["bytes"].as_u64().unwrap())
            .sum();
        assert!(kept <= 1 << 20, "{kept} bytes kept, over 1 MiB");
        let r = b_fa.delete(&format!("/v1/terrains/{}", id_of(winner)));
        assert_eq!(r.send().await.unwrap().status().as_u16(), 204);
    }
    // Another tenant's quota is its own.
    let (s, _) = upload(&as_tenant(&b, "b"), big_grid(99)).await;
    assert_eq!(s, 201);
}

#[tokio::test]
async fn the_submit_rate_limit_of_a_key_holds_across_replicas() {
    let Some(db) = scratch_db().await else { return };
    let rate = [
        ("UAVPLAN_RATE_LIMIT_PER_MINUTE", "6"),
        ("UAVPLAN_RATE_LIMIT_BURST", "2"),
    ];
    let (_dirs, a, b) = two_replicas(&db, &rate).await;
    let (a_fa, b_fa) = (as_tenant(&a, "a"), as_tenant(&b, "a"));
    let body = quick_s1(5);
    // The burst of 2 is spent across both replicas: a per-replica bucket would let A take a second.
    assert_eq!(a_fa.submit(&body).await.status().as_u16(), 202);
    assert_eq!(b_fa.submit(&body).await.status().as_u16(), 202);
    for r in [&a_fa, &b_fa] {
        let base = &r.base;
        let r = r.submit(&body).await;
        assert_eq!(r.status().as_u16(), 429, "{base}");
        let retry: u64 = r.headers()["retry-after"]
            .to_str()
            .unwrap()
            .parse()
            .unwrap();
        assert!((1..=10).contains(&retry), "Retry-After {retry}");
    }
    assert_eq!(
        as_tenant(&a, "b").submit(&body).await.status().as_u16(),
        202,
        "other keys are unaffected"
    );
}

#[tokio::test]
async fn two_replicas_together_never_queue_more_than_queue_capacity() {
    let Some(db) = scratch_db().await else { return };
    let (_dirs, a, b) = two_replicas(&db, &[("UAVPLAN_QUEUE_CAPACITY", "3")]).await;
    let fa = [as_tenant(&a, "a"), as_tenant(&b, "a")];
    // Both workers busy with long jobs, so nothing leaves the queue while it fills.
    let mut long = vec![];
    for (i, r) in fa.iter().enumerate() {
        long.push(r.submit_id(&s4(20_000, i as u64)).await);
    }
    for id in &long {
        fa[0].wait_until_running(id).await;
    }
    let sends =
        (0..12).map(|i| status_json(fa[i % 2].post("/v1/plans").json(&quick_s1(5 + i as u64))));
    let codes: Vec<u16> = futures_util::future::join_all(sends)
        .await
        .into_iter()
        .map(|(s, _)| s)
        .collect();
    let accepted = codes.iter().filter(|&&s| s == 202).count();
    assert_eq!(accepted, 3, "{codes:?}");
    assert!(codes.iter().all(|&s| s == 202 || s == 503), "{codes:?}");
}
