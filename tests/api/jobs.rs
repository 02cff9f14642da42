//! Job lifecycle: cancel, queue full, late subscribers, eviction, shutdown.

use crate::helpers::*;
use serde_json::Value;
use std::time::Duration;

#[tokio::test]
async fn cancelling_a_running_job_ends_it_cancelled_with_its_best_path_so_far() {
    let app = spawn().await;
    let id = app.submit_id(&job_that_runs_until_cancelled()).await;
    app.wait_until_iteration(&id, 3).await;
    assert_eq!(app.cancel(&id).await.status().as_u16(), 202);
    let done = app.wait_done(&id, PATIENCE).await;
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
    let a = app.submit_id(&job_that_runs_until_cancelled()).await;
    app.wait_until_running(&a).await; // the only worker is busy
    let b = app.submit_id(&job_that_runs_until_cancelled()).await; // queued
    let r = app.submit(&job_that_runs_until_cancelled()).await;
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
    let r = app.delete(&format!("/v1/plans/{b}")).send().await.unwrap();
    assert_eq!(r.status().as_u16(), 202);
    assert_eq!(app.job(&b).await["status"], "cancelled");
    app.cancel(&a).await;
    app.wait_done(&a, PATIENCE).await;
    let r = app.submit(&quick_s1(5)).await;
    assert_eq!(r.status().as_u16(), 202, "the queue recovers");
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn a_late_subscriber_gets_the_current_state_and_result_and_a_resume_after_the_end_gets_204() {
    let app = spawn().await;
    let id = id_of(&app.plan_now(&quick_s1(20)).await);
    let (status, ev) = app.events(&id, None).await;
    assert_eq!(status, 200);
    assert_eq!(names(&ev), vec!["progress", "status", "result"]);
    assert_eq!(ev[1].data["status"], "succeeded");
    let last = ev.last().unwrap().id;
    let (status, _) = app.events(&id, Some(last)).await;
    assert_eq!(status, 204);
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn finished_jobs_are_evicted_after_their_time_to_live() {
    let app = spawn_with(|s| s.job_ttl_s = 1).await;
    let id = id_of(&app.plan_now(&quick_s1(5)).await);
    app.wait_until_gone(&id, Duration::from_secs(10)).await;
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn shutdown_refuses_new_jobs_ends_event_streams_and_cancels_jobs_past_the_grace_period() {
    let app = spawn_with(|s| s.shutdown_grace_s = 0.5).await;
    let id = app.submit_id(&job_that_runs_until_cancelled()).await;
    app.wait_until_running(&id).await;
    // The stream is open (it has sent the job's state) before the shutdown begins.
    let (code, stream) = app.open_events(&id, None).await;
    assert_eq!(code, 200);
    let mut stream = stream.unwrap();
    stream.next().await.expect("the job's state");
    let readyz = app.url("/readyz");
    let client = app.client.clone();
    let t = std::time::Instant::now();
    let stopping = tokio::spawn(app.shutdown());
    let rest = tokio::time::timeout(Duration::from_secs(20), stream.rest())
        .await
        .expect("stream closed");
    let said: Vec<&Value> = rest.iter().map(|e| &e.data["status"]).collect();
    assert!(said.contains(&&Value::from("shutting_down")), "{rest:?}");
    // The shutdown has begun (the stream said so): while it drains, the service is not ready.
    if let Ok(r) = client.get(readyz).send().await {
        assert_eq!(r.status().as_u16(), 503);
    }
    stopping.await.unwrap().unwrap();
    assert!(t.elapsed() < Duration::from_secs(20));
}

#[tokio::test]
async fn an_idempotency_key_returns_the_same_job_for_the_same_request_and_refuses_a_different_one()
{
    let app = spawn().await;
    let body = quick_s1(20);
    let post = |b: Value, key: &'static str| {
        let req = app
            .post("/v1/plans")
            .header("Idempotency-Key", key)
            .json(&b);
        async move { req.send().await.unwrap() }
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
