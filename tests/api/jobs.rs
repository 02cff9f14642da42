//! Job lifecycle: cancel, queue full, late subscribers, eviction, shutdown.

use crate::helpers::*;
use serde_json::Value;
use std::time::Duration;

fn long_job() -> Value {
    let mut b = scenario("paper-s4");
    b["planner"] =
        serde_json::json!({ "iterations": 20000, "population": 200, "pipeline": "paper" });
    b
}

#[tokio::test]
async fn cancelling_a_running_job_ends_it_cancelled_with_its_best_path_so_far() {
    let app = spawn().await;
    let v: Value = app.submit(&long_job()).await.json().await.unwrap();
    let id = v["id"].as_str().unwrap().to_string();
    let t = std::time::Instant::now();
    loop {
        let (_, v) = app.get_json(&format!("/v1/plans/{id}")).await;
        if v["progress"]["iteration"].as_u64().unwrap_or(0) >= 3 {
            break;
        }
        assert!(
            t.elapsed() < Duration::from_secs(20),
            "job never progressed: {v}"
        );
        tokio::time::sleep(Duration::from_millis(10)).await;
    }
    let r = app
        .client
        .post(app.url(&format!("/v1/plans/{id}/cancel")))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 202);
    let done = app.wait_done(&id, Duration::from_secs(20)).await;
    assert_eq!(done["status"], "cancelled");
    assert_eq!(done["result"]["stop_reason"], "cancelled");
    assert!(done["result"]["iterations"].as_u64().unwrap() < 20000);
    assert!(done["result"]["waypoints"].as_array().unwrap().len() >= 2);
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn a_full_queue_answers_503_with_retry_after_and_recovers() {
    let app = spawn_with(|s| {
        s.workers = 1;
        s.queue_capacity = 1;
    })
    .await;
    let a: Value = app.submit(&long_job()).await.json().await.unwrap(); // runs
    tokio::time::sleep(Duration::from_millis(200)).await;
    let b: Value = app.submit(&long_job()).await.json().await.unwrap(); // queued
    let r = app.submit(&long_job()).await;
    assert_eq!(r.status().as_u16(), 503);
    assert!(r.headers().get("retry-after").is_some());
    assert_eq!(
        r.headers().get("content-type").unwrap(),
        "application/problem+json"
    );
    let p: Value = r.json().await.unwrap();
    assert_eq!(p["code"], "unavailable");
    assert!(p["request_id"].is_string());
    // a queued job cancels at once
    let r = app
        .client
        .delete(app.url(&format!("/v1/plans/{}", b["id"].as_str().unwrap())))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 202);
    let (_, bv) = app
        .get_json(&format!("/v1/plans/{}", b["id"].as_str().unwrap()))
        .await;
    assert_eq!(bv["status"], "cancelled");
    app.client
        .post(app.url(&format!("/v1/plans/{}/cancel", a["id"].as_str().unwrap())))
        .send()
        .await
        .unwrap();
    app.wait_done(a["id"].as_str().unwrap(), Duration::from_secs(20))
        .await;
    let r = app.submit(&quick_s1(5)).await;
    assert_eq!(r.status().as_u16(), 202, "the queue recovers");
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn a_late_subscriber_gets_the_current_state_and_result_and_a_resume_after_the_end_gets_204() {
    let app = spawn().await;
    let r = app
        .client
        .post(app.url("/v1/plans?wait=60"))
        .json(&quick_s1(20))
        .send()
        .await
        .unwrap();
    let v: Value = r.json().await.unwrap();
    let id = v["id"].as_str().unwrap();
    let (status, ev) = app.events(id, None).await;
    assert_eq!(status, 200);
    let names: Vec<&str> = ev.iter().map(|e| e.0.as_str()).collect();
    assert_eq!(names, vec!["progress", "status", "result"]);
    assert_eq!(ev[1].2["status"], "succeeded");
    let last = ev.last().unwrap().1.clone();
    let (status, _) = app.events(id, Some(&last)).await;
    assert_eq!(status, 204);
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn finished_jobs_are_evicted_after_their_time_to_live() {
    let app = spawn_with(|s| s.job_ttl_s = 1).await;
    let v: Value = app
        .client
        .post(app.url("/v1/plans?wait=60"))
        .json(&quick_s1(5))
        .send()
        .await
        .unwrap()
        .json()
        .await
        .unwrap();
    let id = v["id"].as_str().unwrap();
    let t = std::time::Instant::now();
    loop {
        let (code, _) = app.get_json(&format!("/v1/plans/{id}")).await;
        if code == 404 {
            break;
        }
        assert!(t.elapsed() < Duration::from_secs(10), "not evicted");
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn shutdown_refuses_new_jobs_ends_event_streams_and_cancels_jobs_past_the_grace_period() {
    let app = spawn_with(|s| s.shutdown_grace_s = 0.5).await;
    let v: Value = app.submit(&long_job()).await.json().await.unwrap();
    let id = v["id"].as_str().unwrap().to_string();
    let stream = {
        let client = app.client.clone();
        let url = app.url(&format!("/v1/plans/{id}/events"));
        tokio::spawn(async move {
            client
                .get(url)
                .send()
                .await
                .unwrap()
                .text()
                .await
                .unwrap_or_default()
        })
    };
    tokio::time::sleep(Duration::from_millis(300)).await;
    let base = app.base.clone();
    let client = app.client.clone();
    let t = std::time::Instant::now();
    let stopping = tokio::spawn(app.shutdown());
    tokio::time::sleep(Duration::from_millis(100)).await;
    let r = client.get(format!("{base}/readyz")).send().await;
    if let Ok(r) = r {
        assert_eq!(r.status().as_u16(), 503);
    }
    let text = tokio::time::timeout(Duration::from_secs(20), stream)
        .await
        .expect("stream closed")
        .unwrap();
    assert!(text.contains("shutting_down"), "{text}");
    stopping.await.unwrap().unwrap();
    assert!(t.elapsed() < Duration::from_secs(20));
}

#[tokio::test]
async fn an_idempotency_key_returns_the_same_job_for_the_same_request_and_refuses_a_different_one()
{
    let app = spawn().await;
    let body = quick_s1(20);
    let post = |b: Value, key: &'static str| {
        let (client, url) = (app.client.clone(), app.url("/v1/plans"));
        async move {
            client
                .post(url)
                .header("Idempotency-Key", key)
                .json(&b)
                .send()
                .await
                .unwrap()
        }
    };
    let first = post(body.clone(), "mission-42").await;
    assert_eq!(first.status().as_u16(), 202);
    let a: Value = first.json().await.unwrap();
    let again = post(body.clone(), "mission-42").await;
    assert!(matches!(again.status().as_u16(), 200 | 202));
    let b: Value = again.json().await.unwrap();
    assert_eq!(a["id"], b["id"], "a retry must not plan twice");
    let mut other = body.clone();
    other["planner"]["seed"] = 99.into();
    let r = post(other, "mission-42").await;
    assert_eq!(r.status().as_u16(), 422);
    let p: Value = r.json().await.unwrap();
    assert_eq!(p["code"], "idempotency_key_reused");
    let fresh: Value = post(body, "mission-43").await.json().await.unwrap();
    assert_ne!(fresh["id"], a["id"]);
    app.shutdown().await.unwrap();
}
