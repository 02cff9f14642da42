//! `GET /v1/plans/{id}/events`: Server-Sent Events while a job runs.
//!
//! Events: `status` (on every status change), `progress` (throttled to `sse_progress_interval_ms`),
//! then a final `result` (succeeded or cancelled; data = the job record) or `error` (failed), then the
//! stream ends. A late subscriber first gets the current state. Every event's `id` is the job's
//! sequence number; a reconnect with `Last-Event-ID` at or past the current one skips the snapshot,
//! and for a finished job gets `204 No Content`, which tells `EventSource` to stop reconnecting.
//! Keep-alive comments every `sse_keepalive_s`; `X-Accel-Buffering: no` for nginx.

use crate::api::auth::Caller;
use crate::api::error::{ApiError, Problem};
use crate::api::extract::ApiPath;
use crate::api::jobs::{Job, JobStatus};
use crate::api::AppState;
use axum::extract::State;
use axum::http::{HeaderMap, HeaderValue, StatusCode};
use axum::response::sse::{Event, KeepAlive, Sse};
use axum::response::{IntoResponse, Response};
use futures_util::stream;
use std::collections::VecDeque;
use std::convert::Infallible;
use std::sync::Arc;
use std::time::{Duration, Instant};
use tokio::sync::watch;

struct Stream {
    job: Arc<Job>,
    rx: watch::Receiver<u64>,
    shutdown: watch::Receiver<bool>,
    last_status: Option<JobStatus>,
    last_iter: Option<u64>,
    last_progress: Instant,
    interval: Duration,
    pending: VecDeque<Event>,
    done: bool,
}

fn event(name: &str, id: u64, data: &impl serde::Serialize) -> Event {
    Event::default()
        .event(name)
        .id(id.to_string())
        .json_data(data)
        .unwrap_or_else(|_| Event::default().event(name).id(id.to_string()).data("{}"))
}

impl Stream {
    /// Queues the events the current state calls for; returns whether a progress event is held back.
    fn collect(&mut self) -> bool {
        let s = self.job.state();
        let terminal = s.status.is_terminal();
        if self.last_status != Some(s.status) {
            self.last_status = Some(s.status);
            self.pending.push_back(event(
                "status",
                s.seq,
                &serde_json::json!({ "status": s.status, "seq": s.seq }),
            ));
        }
        let mut held = false;
        if self.last_iter != Some(s.progress.iteration) && s.progress.iteration > 0 {
            if terminal || self.last_progress.elapsed() >= self.interval {
                self.last_iter = Some(s.progress.iteration);
                self.last_progress = Instant::now();
                self.pending
                    .push_back(event("progress", s.seq, &s.progress));
            } else {
                held = true;
            }
        }
        if terminal {
            let name = if s.status == JobStatus::Failed {
                "error"
            } else {
                "result"
            };
            self.pending.push_back(event(name, s.seq, &self.job.view()));
            self.done = true;
        }
        held
    }
}

/// Stream a job's status, progress and final result as Server-Sent Events.
#[utoipa::path(get, path = "/v1/plans/{id}/events", tag = "plans",
    params(("id" = String, Path, description = "Job id"), ("Last-Event-ID" = Option<String>, Header, description = "Resume after this event id"),
        ("access_token" = Option<String>, Query, description = "The API key, for `EventSource` clients that cannot set `Authorization` (it can end up in access logs; prefer the header)")),
    responses(
        (status = 200, description = "`text/event-stream` of `status`, `progress`, then `result` or `error` events", content_type = "text/event-stream", body = String),
        (status = 204, description = "The job finished before the given Last-Event-ID: nothing more to send"),
        (status = 404, body = Problem, content_type = "application/problem+json")))]
pub async fn events(
    State(st): State<AppState>,
    caller: Caller,
    ApiPath(id): ApiPath<String>,
    headers: HeaderMap,
) -> Result<Response, ApiError> {
    let job = super::find(&st, &id, &caller)?;
    let last_id = headers
        .get("last-event-id")
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.trim().parse::<u64>().ok());
    let now = job.state();
    let mut s = Stream {
        rx: job.subscribe(),
        shutdown: st.jobs.shutdown_signal(),
        job,
        last_status: None,
        last_iter: None,
        last_progress: Instant::now() - Duration::from_secs(3600),
        interval: Duration::from_millis(st.jobs.settings().sse_progress_interval_ms),
        pending: VecDeque::new(),
        done: false,
    };
    if last_id.is_some_and(|n| n >= now.seq) {
        if now.status.is_terminal() {
            return Ok(StatusCode::NO_CONTENT.into_response());
        }
        s.last_status = Some(now.status);
        s.last_iter = Some(now.progress.iteration);
    }
    let body = stream::unfold(s, |mut s| async move {
        loop {
            if let Some(ev) = s.pending.pop_front() {
                return Some((Ok::<Event, Infallible>(ev), s));
            }
            if s.done {
                return None;
            }
            s.rx.borrow_and_update();
            let held = s.collect();
            if !s.pending.is_empty() {
                continue;
            }
            let wait = if held {
                s.interval.saturating_sub(s.last_progress.elapsed())
            } else {
                Duration::from_secs(3600)
            };
            tokio::select! {
                r = s.rx.changed() => if r.is_err() { s.done = true; },
                _ = s.shutdown.wait_for(|v| *v) => {
                    s.pending.push_back(Event::default().event("status").retry(Duration::from_secs(5)).json_data(serde_json::json!({"status": "shutting_down"})).unwrap_or_default());
                    s.done = true;
                }
                _ = tokio::time::sleep(wait) => {}
            }
        }
    });
    let keep =
        KeepAlive::new().interval(Duration::from_secs_f64(st.jobs.settings().sse_keepalive_s));
    let mut r = Sse::new(body).keep_alive(keep).into_response();
    r.headers_mut()
        .insert("x-accel-buffering", HeaderValue::from_static("no"));
    Ok(r)
}
