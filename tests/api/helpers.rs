//! The tests' set-ups, each named as the step it is: `TestApp` (the real router served in-process on
//! 127.0.0.1:0 with test settings, or with these settings), a clean run's waypoints, API keys, the
//! bodies the tests send. The calls on a running service are [`Service`]'s (tests/common/service.rs).

pub use crate::server::{DataDir, OnDisk, Server};
pub use crate::service::*;
pub use crate::sse::{assert_well_formed, names, progress_count, Ev};
use serde_json::Value;
use std::time::Duration;
use uavplan::api::auth::{digest_hex, ApiKeyEntry};
use uavplan::api::config::Settings;
use uavplan::api::AppState;

/// The app served in-process; it derefs to the [`Service`] it serves (`app.base`, `app.submit(…)`).
pub struct TestApp {
    pub api: Service,
    /// The admin bind's base URL, when the settings asked for one (`admin_bind = "127.0.0.1:0"`).
    pub admin: Option<String>,
    pub stop: Option<tokio::sync::oneshot::Sender<()>>,
    pub server: tokio::task::JoinHandle<std::io::Result<()>>,
}

impl std::ops::Deref for TestApp {
    type Target = Service;
    fn deref(&self) -> &Service {
        &self.api
    }
}

/// Starts the app with the test settings (2 workers, a queue of 8, 5 s grace) changed by `f`.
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
        api: Service::at(base),
        admin: admin_base,
        stop: Some(tx),
        server,
    }
}

/// Starts the app with the test settings.
pub async fn spawn() -> TestApp {
    spawn_with(|_| {}).await
}

impl TestApp {
    /// Asks the app to stop and waits for it (within 30 s).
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

/// Settings for `auth = "api_key"` with one key per `(tenant, key)`.
pub fn with_api_keys(s: &mut Settings, keys: &[(&str, &str)]) {
    s.auth = "api_key".into();
    s.api_keys = keys
        .iter()
        .map(|(tenant, key)| ApiKeyEntry {
            tenant: tenant.to_string(),
            sha256: digest_hex(key),
        })
        .collect();
}

/// A client that sends `Authorization: Bearer {key}` with every request.
pub fn keyed_client(key: &str) -> crate::http_client::Client {
    let mut h = crate::http_client::HeaderMap::new();
    h.insert("authorization", format!("Bearer {key}").parse().unwrap());
    crate::http_client::Client::builder()
        .default_headers(h)
        .build()
        .unwrap()
}

/// The waypoints a clean run (in-process, memory store, nothing else running) gives for `body`.
pub async fn clean_run_waypoints(body: &Value) -> Value {
    let app = spawn().await;
    let v = app.plan(body).await;
    app.shutdown().await.unwrap();
    v["result"]["waypoints"].clone()
}

/// paper-s4 with the `paper` pipeline, `iterations` × `population` (None: the example's) and a seed
/// (None: the default one): the tests' long job, seconds to minutes of planning.
pub fn paper_s4(iterations: u64, population: Option<u64>, seed: Option<u64>) -> Value {
    let mut planner = serde_json::json!({ "pipeline": "paper", "iterations": iterations });
    if let Some(p) = population {
        planner["population"] = p.into();
    }
    if let Some(s) = seed {
        planner["seed"] = s.into();
    }
    scenario_with_planner("paper-s4", planner)
}

/// A job that runs until it is cancelled (or 60 s, the default job timeout): paper-s4 with the
/// largest iterations the limits allow, 20 000 × 200, and 4 096 curve samples per evaluation
/// ([`SLOW_SAMPLES`]): about 110 s of planning on the 2-core machine the suite runs on (extrapolated
/// from the 4 s measured below, × 5 for the population), so at least
/// half a minute on a machine 3.5× as fast.
pub fn job_that_runs_until_cancelled() -> Value {
    let mut job = paper_s4(20_000, Some(200), None);
    job["planner"]["samples"] = SLOW_SAMPLES.into();
    job
}

/// Curve samples per evaluation that make paper-s4 slow (its default is 182): 20 000 iterations
/// × 40 took 2.2 s with the default and would take about 22 s with these (3 635 iterations in
/// 4 s, measured), so a budget of a few seconds binds on any machine.
pub const SLOW_SAMPLES: u64 = 4096;

/// A job that plans for `seconds` of wall-clock time on any machine, then succeeds: paper-s4 with
/// `population`, the largest iterations the limits allow (20 000) and [`SLOW_SAMPLES`], which no
/// machine finishes that soon, stopped by `max_duration_s`. It reports progress at ≤ 2 Hz all
/// along, however fast or loaded the machine is.
pub fn running_for(seconds: f64, population: u64) -> Value {
    let mut job = paper_s4(20_000, Some(population), None);
    job["planner"]["max_duration_s"] = seconds.into();
    job["planner"]["samples"] = SLOW_SAMPLES.into();
    job
}
