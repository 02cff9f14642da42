//! `TestApp`: the real router served on 127.0.0.1:0 with test settings.

use crate::http_client;
use serde_json::Value;
use std::time::Duration;
use uavplan::api::config::Settings;
use uavplan::api::AppState;

pub struct TestApp {
    pub base: String,
    /// The admin bind's base URL, when the settings asked for one (`admin_bind = "127.0.0.1:0"`).
    pub admin: Option<String>,
    pub client: http_client::Client,
    pub stop: Option<tokio::sync::oneshot::Sender<()>>,
    pub server: tokio::task::JoinHandle<std::io::Result<()>>,
}

pub fn scenario(name: &str) -> Value {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/scenarios")
        .join(format!("{name}.json"));
    serde_json::from_str(&std::fs::read_to_string(path).expect("scenario file"))
        .expect("scenario json")
}

/// paper-s1 with a small budget, for tests that only need a job to run.
pub fn quick_s1(iterations: u64) -> Value {
    let mut v = scenario("paper-s1");
    v["planner"] = serde_json::json!({ "iterations": iterations, "population": 20 });
    v
}

pub async fn spawn_with(f: impl FnOnce(&mut Settings)) -> TestApp {
    let mut s = Settings {
        bind: "127.0.0.1:0".into(),
        workers: 2,
        queue_capacity: 8,
        shutdown_grace_s: 5.0,
        ..Settings::default()
    };
    f(&mut s);
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0")
        .await
        .expect("bind");
    let base = format!("http://{}", listener.local_addr().expect("addr"));
    let admin = if s.admin_bind.is_empty() {
        None
    } else {
        Some(
            tokio::net::TcpListener::bind(&s.admin_bind)
                .await
                .expect("bind admin"),
        )
    };
    let admin_base = admin
        .as_ref()
        .map(|l| format!("http://{}", l.local_addr().expect("addr")));
    let (tx, rx) = tokio::sync::oneshot::channel::<()>();
    let server = tokio::spawn(uavplan::api::serve(
        AppState::new(s),
        listener,
        admin,
        async move {
            let _ = rx.await;
        },
    ));
    TestApp {
        base,
        admin: admin_base,
        client: http_client::Client::new(),
        stop: Some(tx),
        server,
    }
}

/// Sends `req`: its status and JSON body (Null when the body is not JSON).
pub async fn status_json(req: http_client::RequestBuilder) -> (u16, Value) {
    let r = req.send().await.expect("request");
    let s = r.status().as_u16();
    (s, r.json().await.unwrap_or(Value::Null))
}

pub async fn spawn() -> TestApp {
    spawn_with(|_| {}).await
}

impl TestApp {
    pub fn url(&self, p: &str) -> String {
        format!("{}{}", self.base, p)
    }
    pub async fn submit(&self, body: &Value) -> http_client::Response {
        self.client
            .post(self.url("/v1/plans"))
            .json(body)
            .send()
            .await
            .expect("request")
    }
    /// Submits `body` with `?wait=60` and returns the job, which must have finished (200).
    pub async fn plan_now(&self, body: &Value) -> Value {
        let r = (self.client.post(self.url("/v1/plans?wait=60")))
            .json(body)
            .send()
            .await
            .expect("request");
        assert_eq!(r.status().as_u16(), 200, "finished within the wait");
        r.json().await.expect("a job")
    }
    pub async fn get_json(&self, p: &str) -> (u16, Value) {
        status_json(self.client.get(self.url(p))).await
    }
    /// Polls a job until it is done (panics after `limit`).
    pub async fn wait_done(&self, id: &str, limit: Duration) -> Value {
        let t = std::time::Instant::now();
        loop {
            let (_, v) = self.get_json(&format!("/v1/plans/{id}")).await;
            if v["done"] == true {
                return v;
            }
            assert!(
                t.elapsed() < limit,
                "job {id} not done after {limit:?}: {v}"
            );
            tokio::time::sleep(Duration::from_millis(20)).await;
        }
    }
    /// Reads an SSE stream to its end: (event, id, data) triples.
    pub async fn events(
        &self,
        id: &str,
        last_event_id: Option<&str>,
    ) -> (u16, Vec<(String, String, Value)>) {
        let mut req = self.client.get(self.url(&format!("/v1/plans/{id}/events")));
        if let Some(l) = last_event_id {
            req = req.header("Last-Event-ID", l);
        }
        let r = tokio::time::timeout(Duration::from_secs(60), req.send())
            .await
            .expect("events in time")
            .expect("request");
        let status = r.status().as_u16();
        let text = tokio::time::timeout(Duration::from_secs(120), r.text())
            .await
            .expect("stream ends")
            .unwrap_or_default();
        let mut out = Vec::new();
        for block in text.split("\n\n") {
            let (mut ev, mut eid, mut data) = (String::new(), String::new(), String::new());
            for line in block.lines() {
                if let Some(v) = line.strip_prefix("event:") {
                    ev = v.trim().into();
                } else if let Some(v) = line.strip_prefix("id:") {
                    eid = v.trim().into();
                } else if let Some(v) = line.strip_prefix("data:") {
                    data.push_str(v.trim());
                }
            }
            if !ev.is_empty() {
                out.push((ev, eid, serde_json::from_str(&data).unwrap_or(Value::Null)));
            }
        }
        (status, out)
    }
    pub async fn shutdown(mut self) -> std::io::Result<()> {
        if let Some(tx) = self.stop.take() {
            let _ = tx.send(());
        }
        tokio::time::timeout(Duration::from_secs(30), self.server)
            .await
            .expect("server stops in time")
            .expect("join")
    }
}
