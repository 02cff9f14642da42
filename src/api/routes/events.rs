//! `GET /v1/plans/{id}/events`: Server-Sent Events while a job runs.
//!
//! Events: `status` (on every status change), `progress` (throttled to `sse_progress_interval_ms`),
//! then a final `result` (succeeded or cancelled; data = the job record) or `error` (failed), then the
//! stream ends. A late subscriber first gets the current state. Event ids come from the job's change
//! sequence numbers ([`crate::api::jobs::sse`]): they strictly increase, and a reconnect with
//! `Last-Event-ID: N` gets only the events with an id above N (the latest progress and status if they
//! changed since, and the terminal event); for a job that finished at or before N it gets
//! `204 No Content`, which tells `EventSource` to stop reconnecting.
//! The stream reads the job from the store whenever it changes (on any replica: local writes and
//! PostgreSQL NOTIFY wake it) and at least once a second, so it works from every replica.
//! Keep-alive comments every `sse_keepalive_s`; `X-Accel-Buffering: no` for nginx.

use crate::api::auth::Caller;
use crate::api::error::{ApiError, Problem};
use crate::api::extract::{ApiPath, ApiQuery};
use crate::api::jobs::sse::{self, Kind};
use crate::api::jobs::{Job, JobStatus, Jobs};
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

/// How often a stream re-reads its job without being woken (missed notifications, PgBouncer).
const SLOW_POLL: Duration = Duration::from_secs(1);

/// Store failures in a row after which a stream ends (the client reconnects with Last-Event-ID).
const MAX_READ_ERRORS: u32 = 10;

struct Stream {
    jobs: Arc<Jobs>,
    id: String,
    errors: u32,
    rx: watch::Receiver<u64>,
    shutdown: watch::Receiver<bool>,
    /// Id of the last event sent (or the client's `Last-Event-ID`).
    sent: u64,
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
    fn collect(&mut self, job: &Job) -> bool {
        let s = job.state();
        let terminal = s.status.is_terminal();
        for (id, kind) in sse::due(s.marks(), self.sent) {
            let ev = match kind {
                Kind::Progress if !terminal && self.last_progress.elapsed() < self.interval => {
                    return true; // later events wait for it: ids stay in order
                }
                Kind::Progress => {
                    self.last_progress = Instant::now();
                    event("progress", id, &s.progress)
                }
                Kind::Status => event(
                    "status",
                    id,
                    &serde_json::json!({ "status": s.status, "seq": s.status_seq }),
                ),
                Kind::Terminal => {
                    self.done = true;
                    let name = if s.status == JobStatus::Failed {
                        "error"
                    } else {
                        "result"
                    };
                    event(name, id, &job.view())
                }
            };
            self.sent = id;
            self.pending.push_back(ev);
        }
        false
    }
}

/// The query of the event stream: only the API key, which the auth layer reads (`auth.rs`).
#[derive(Debug, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EventsQuery {
    /// The API key, for `EventSource` clients that cannot set `Authorization` (the auth layer reads
    /// it from the raw query; declared here so that it is allowed).
    #[serde(rename = "access_token")]
    _access_token: Option<String>,
}

/// One event of the stream as an SSE parser hands it over (the `text/event-stream` framing:
/// `event:`, `id:`, `retry:` and `data:` lines, a blank line between events). Documents the stream
/// for OpenAPI 3.1, where a `text/event-stream` schema describes each event.
#[derive(utoipa::ToSchema)]
#[schema(as = StreamEvent)]
#[allow(dead_code)] // a schema only: the stream is written by axum's `Event`
pub struct StreamEvent {
    /// `status` (`{"status", "seq"}`; `{"status": "shutting_down"}` with `retry` when the server
    /// drains), `progress` (a [`crate::api::jobs::Progress`]), then `result` or `error` (the job view).
    #[schema(pattern = "^(status|progress|result|error)$")]
    event: String,
    /// The event's id (the job's change sequence number), to resume with `Last-Event-ID`.
    id: Option<String>,
    /// Reconnect after this many ms (sent with the shutting-down status).
    retry: Option<u64>,
    /// The event's JSON document.
    data: String,
}

/// Stream a job's status, progress and final result as Server-Sent Events.
#[utoipa::path(get, path = "/v1/plans/{id}/events", tag = "plans",
    params(("id" = String, Path, description = "Job id"), ("Last-Event-ID" = Option<String>, Header, description = "Resume after this event id"),
        ("access_token" = Option<String>, Query, description = "The API key, for `EventSource` clients that cannot set `Authorization` (it can end up in access logs; prefer the header)")),
    responses(
        (status = 200, description = "`text/event-stream` of `status`, `progress`, then `result` or `error` events", content_type = "text/event-stream", body = StreamEvent),
        (status = 204, description = "The job finished before the given Last-Event-ID: nothing more to send"),
        (status = 400, description = "A query parameter other than `access_token`", body = Problem, content_type = "application/problem+json"),
        (status = 404, body = Problem, content_type = "application/problem+json")))]
pub async fn events(
    State(st): State<AppState>,
    caller: Caller,
    ApiPath(id): ApiPath<String>,
    _: ApiQuery<EventsQuery>,
    headers: HeaderMap,
) -> Result<Response, ApiError> {
    let job = super::find(&st, &id, &caller).await?;
    let last_id = headers
        .get("last-event-id")
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.trim().parse::<u64>().ok());
    let marks = job.state().marks();
    if let (Some(n), Some(end)) = (last_id, sse::terminal_id(marks)) {
        if n >= end {
            return Ok(StatusCode::NO_CONTENT.into_response());
        }
    }
    let s = Stream {
        rx: st.jobs.subscribe(&id),
        shutdown: st.jobs.shutdown_signal(),
        jobs: st.jobs.clone(),
        id,
        errors: 0,
        sent: last_id.unwrap_or(0),
        last_progress: Instant::now() - Duration::from_secs(3600),
        interval: Duration::from_millis(st.jobs.settings().sse_progress_interval_ms),
        pending: VecDeque::new(),
        done: false,
    };
    let keep =
        KeepAlive::new().interval(Duration::from_secs_f64(st.jobs.settings().sse_keepalive_s));
    let mut r = Sse::new(stream::unfold(s, next))
        .keep_alive(keep)
        .into_response();
    r.headers_mut()
        .insert("x-accel-buffering", HeaderValue::from_static("no"));
    Ok(r)
}

/// The next event of the stream, waiting for a change, a held-back progress or shutdown.
async fn next(mut s: Stream) -> Option<(Result<Event, Infallible>, Stream)> {
    loop {
        if let Some(ev) = s.pending.pop_front() {
            return Some((Ok(ev), s));
        }
        if s.done {
            return None;
        }
        s.rx.borrow_and_update();
        let held = match s.jobs.load(&s.id).await {
            Ok(Some(job)) => {
                s.errors = 0;
                s.collect(&job)
            }
            Ok(None) => return None, // evicted
            Err(_) => {
                s.errors += 1;
                if s.errors >= MAX_READ_ERRORS {
                    return None;
                }
                false
            }
        };
        if !s.pending.is_empty() {
            continue;
        }
        let wait = if held {
            s.interval.saturating_sub(s.last_progress.elapsed())
        } else {
            SLOW_POLL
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
}
