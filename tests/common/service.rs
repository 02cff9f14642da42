//! One running service as a client sees it — the in-process app or the real binary: its base URL and
//! a client, with the calls the tests make named as their steps ("submit this and wait until it
//! succeeded", "download export X of job Y", "wait until the job runs"), and the request bodies they
//! send. Shared by the `api` test binary and `tests/pg_restart.rs`.
//!
//! Waits are bounded by [`PATIENCE`] (or a bound the caller gives): generous, so that a loaded
//! machine is slow, not wrong; nothing here sleeps instead of looking at the state.

#![allow(dead_code)] // each test binary uses its own part of it

use crate::http_client::{self, RequestBuilder, Response};
use crate::sse::{Ev, SseReader};
use serde_json::Value;
use std::future::Future;
use std::time::{Duration, Instant};

/// How long a wait for a job or a service may take before the test fails: the tests' jobs take
/// seconds (the coverage examples tens of seconds) even on a loaded 2-core machine, so this only
/// catches a stall.
pub const PATIENCE: Duration = Duration::from_secs(300);

/// How often a wait looks again.
const POLL: Duration = Duration::from_millis(25);

/// The bundled example `examples/scenarios/NAME.json`.
pub fn scenario(name: &str) -> Value {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/scenarios")
        .join(format!("{name}.json"));
    serde_json::from_str(&std::fs::read_to_string(path).expect("scenario file"))
        .expect("scenario json")
}

/// The bundled example NAME with `planner` instead of its own planner settings.
pub fn scenario_with_planner(name: &str, planner: Value) -> Value {
    let mut v = scenario(name);
    v["planner"] = planner;
    v
}

/// paper-s1 with a small budget, for tests that only need a job to run.
pub fn quick_s1(iterations: u64) -> Value {
    scenario_with_planner(
        "paper-s1",
        serde_json::json!({ "iterations": iterations, "population": 20 }),
    )
}

/// The `id` of a job (or terrain) document.
pub fn id_of(doc: &Value) -> String {
    doc["id"]
        .as_str()
        .unwrap_or_else(|| panic!("no id in {doc}"))
        .to_string()
}

/// Sends `req`: its status and JSON body (Null when the body is not JSON).
pub async fn status_json(req: RequestBuilder) -> (u16, Value) {
    let r = req.send().await.expect("request");
    let s = r.status().as_u16();
    (s, r.json().await.unwrap_or(Value::Null))
}

/// Calls `check` until it gives `Some` and returns that; panics after `limit`, saying `what` and the
/// last thing `check` looked at (its `Err`).
pub async fn eventually<T, F, Fut>(what: &str, limit: Duration, mut check: F) -> T
where
    F: FnMut() -> Fut,
    Fut: Future<Output = Result<T, String>>,
{
    let t = Instant::now();
    loop {
        match check().await {
            Ok(v) => return v,
            Err(last) => assert!(
                t.elapsed() < limit,
                "{what}: not so after {limit:?}; last seen: {last}"
            ),
        }
        tokio::time::sleep(POLL).await;
    }
}

/// A service at `base` and the client that talks to it.
#[derive(Clone, Debug)]
pub struct Service {
    pub base: String,
    pub client: http_client::Client,
}

impl Service {
    /// The service at `base` (`http://host:port`) with a default client.
    pub fn at(base: impl Into<String>) -> Self {
        Self {
            base: base.into(),
            client: http_client::Client::new(),
        }
    }

    /// The same service through `client` (e.g. one that sends a tenant's key).
    pub fn with_client(&self, client: http_client::Client) -> Self {
        Self {
            base: self.base.clone(),
            client,
        }
    }

    pub fn url(&self, p: &str) -> String {
        format!("{}{}", self.base, p)
    }
    pub fn get(&self, p: &str) -> RequestBuilder {
        self.client.get(self.url(p))
    }
    pub fn post(&self, p: &str) -> RequestBuilder {
        self.client.post(self.url(p))
    }
    pub fn delete(&self, p: &str) -> RequestBuilder {
        self.client.delete(self.url(p))
    }

    /// GET `p`: the response.
    pub async fn fetch(&self, p: &str) -> Response {
        self.get(p).send().await.expect("request")
    }
    /// GET `p`: its status code.
    pub async fn status_of(&self, p: &str) -> u16 {
        self.fetch(p).await.status().as_u16()
    }
    /// GET `p`: its status and JSON body (Null when it is not JSON).
    pub async fn get_json(&self, p: &str) -> (u16, Value) {
        status_json(self.get(p)).await
    }
    /// GET `p`: its body as text.
    pub async fn get_text(&self, p: &str) -> String {
        self.fetch(p).await.text().await.expect("a body")
    }
    /// POST `body` to `p` with this content type, as it is.
    pub async fn post_raw(
        &self,
        p: &str,
        content_type: &str,
        body: impl Into<Vec<u8>>,
    ) -> Response {
        (self.post(p).header("content-type", content_type))
            .body(body.into())
            .send()
            .await
            .expect("request")
    }
    /// The Prometheus text of `/metrics`.
    pub async fn metrics(&self) -> String {
        self.get_text("/metrics").await
    }

    /// Submits `body` to `/v1/plans`: the response, whatever it is.
    pub async fn submit(&self, body: &Value) -> Response {
        self.post("/v1/plans")
            .json(body)
            .send()
            .await
            .expect("request")
    }
    /// Submits `body`, which must be queued (202): the job's id.
    pub async fn submit_id(&self, body: &Value) -> String {
        accepted_id(self.submit(body).await).await
    }
    /// Submits every body in turn (each must be queued): their ids.
    pub async fn submit_all(&self, bodies: &[Value]) -> Vec<String> {
        let mut ids = Vec::new();
        for b in bodies {
            ids.push(self.submit_id(b).await);
        }
        ids
    }
    /// Submits `body` with `?wait=60` and returns the job, which must have finished (200).
    pub async fn plan_now(&self, body: &Value) -> Value {
        let r = self
            .post("/v1/plans?wait=60")
            .json(body)
            .send()
            .await
            .expect("request");
        assert_eq!(r.status().as_u16(), 200, "finished within the wait");
        r.json().await.expect("a job")
    }
    /// Submits `body` and waits until the job succeeded: the finished job.
    pub async fn plan(&self, body: &Value) -> Value {
        let id = self.submit_id(body).await;
        self.wait_succeeded(&id).await
    }
    /// Submits `body` and waits until it succeeded with a feasible path: the job's id and result.
    pub async fn plan_feasible(&self, body: &Value) -> (String, Value) {
        let job = self.plan(body).await;
        (id_of(&job), feasible_result(&job))
    }
    /// Follows the job a POST queued (`r` must be 202) until it succeeded with a feasible path: its
    /// id and result.
    pub async fn follow_feasible(&self, r: Response) -> (String, Value) {
        let id = accepted_id(r).await;
        let job = self.wait_succeeded(&id).await;
        (id, feasible_result(&job))
    }

    /// The job record of `id` as it is now.
    pub async fn job(&self, id: &str) -> Value {
        self.get_json(&format!("/v1/plans/{id}")).await.1
    }
    /// Polls job `id` until it is done (panics after `limit`): the finished job.
    pub async fn wait_done(&self, id: &str, limit: Duration) -> Value {
        eventually(&format!("job {id} is done"), limit, || async {
            let v = self.job(id).await;
            if v["done"] == true {
                Ok(v)
            } else {
                Err(v.to_string())
            }
        })
        .await
    }
    /// Waits (within [`PATIENCE`]) until job `id` is done, which must be `succeeded`: the job.
    pub async fn wait_succeeded(&self, id: &str) -> Value {
        let job = self.wait_done(id, PATIENCE).await;
        assert_eq!(job["status"], "succeeded", "{job}");
        job
    }
    /// Waits until every job of `ids` is done, within `limit` for them all: the finished jobs.
    pub async fn wait_all_done(&self, ids: &[String], limit: Duration) -> Vec<Value> {
        let t = Instant::now();
        let mut out = Vec::new();
        for id in ids {
            out.push(self.wait_done(id, limit.saturating_sub(t.elapsed())).await);
        }
        out
    }
    /// Waits until job `id` is running (a worker claimed it): the job.
    pub async fn wait_until_running(&self, id: &str) -> Value {
        self.wait_for_job(id, "running", |v| v["status"] == "running")
            .await
    }
    /// Waits until job `id` has reported progress past iteration `n - 1`: the job.
    pub async fn wait_until_iteration(&self, id: &str, n: u64) -> Value {
        self.wait_for_job(id, &format!("at iteration {n}"), |v| {
            v["progress"]["iteration"].as_u64().unwrap_or(0) >= n
        })
        .await
    }
    async fn wait_for_job(&self, id: &str, what: &str, ok: impl Fn(&Value) -> bool) -> Value {
        eventually(&format!("job {id} {what}"), PATIENCE, || async {
            let v = self.job(id).await;
            assert!(
                v["done"] != true || ok(&v),
                "job {id} ended before it was {what}: {v}"
            );
            if ok(&v) {
                Ok(v)
            } else {
                Err(v.to_string())
            }
        })
        .await
    }
    /// Waits until GET `p` answers `status` (within `limit`).
    pub async fn wait_until_status(&self, p: &str, status: u16, limit: Duration) {
        eventually(&format!("{p} answers {status}"), limit, || async {
            match self.get(p).send().await {
                Ok(r) if r.status().as_u16() == status => Ok(()),
                Ok(r) => Err(format!("{}", r.status())),
                Err(e) => Err(e.to_string()),
            }
        })
        .await
    }
    /// Waits until GET `/v1/plans/{id}` is 404 (the job was evicted).
    pub async fn wait_until_gone(&self, id: &str, limit: Duration) {
        self.wait_until_status(&format!("/v1/plans/{id}"), 404, limit)
            .await;
    }
    /// Asks to cancel job `id` (POST `/cancel`): the response.
    pub async fn cancel(&self, id: &str) -> Response {
        self.post(&format!("/v1/plans/{id}/cancel"))
            .send()
            .await
            .expect("request")
    }

    /// Opens the event stream of job `id`, resuming after event `last`: its status code, and the
    /// reader when it is 200.
    pub async fn open_events(&self, id: &str, last: Option<u64>) -> (u16, Option<SseReader>) {
        SseReader::open_with(&self.client, &self.base, id, last).await
    }
    /// Reads the event stream of job `id` (resuming after `last`) to its end: its status code and
    /// its events (none unless it is 200).
    pub async fn events(&self, id: &str, last: Option<u64>) -> (u16, Vec<Ev>) {
        let (code, r) = self.open_events(id, last).await;
        let evs = match r {
            Some(mut r) => r.rest().await,
            None => Vec::new(),
        };
        (code, evs)
    }

    /// Downloads export `q` of job `id` (`mission.plan`, `path.kml?…`): the response.
    pub async fn export(&self, id: &str, q: &str) -> Response {
        self.fetch(&format!("/v1/plans/{id}/{q}")).await
    }
    /// Downloads export `q` of job `id` as text.
    pub async fn export_text(&self, id: &str, q: &str) -> String {
        self.export(id, q).await.text().await.expect("a body")
    }
    /// Downloads export `q` of job `id` as JSON.
    pub async fn export_json(&self, id: &str, q: &str) -> Value {
        self.export(id, q).await.json().await.expect("a JSON body")
    }
}

/// The id of the job `r` queued; `r` must be 202.
pub async fn accepted_id(r: Response) -> String {
    let status = r.status().as_u16();
    let v: Value = r.json().await.unwrap_or(Value::Null);
    assert_eq!(status, 202, "the job is queued: {v}");
    id_of(&v)
}

/// The result of a succeeded job, which must be feasible.
pub fn feasible_result(job: &Value) -> Value {
    let res = &job["result"];
    assert_eq!(
        res["feasible"], true,
        "{} {}",
        res["infeasible_reason"], res["verification"]
    );
    res.clone()
}
