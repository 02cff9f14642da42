//! Reading a job's Server-Sent Events as a client does: incrementally ([`SseReader`]) or to the end
//! ([`crate::service::Service::events`]), and the rules every stream keeps ([`assert_well_formed`]).

#![allow(dead_code)] // each test binary uses its own part of it

use crate::http_client;
use serde_json::Value;
use std::time::Duration;

/// One event of a stream.
#[derive(Clone, Debug)]
pub struct Ev {
    pub name: String,
    /// The event id; 0 for the id-less `shutting_down` status.
    pub id: u64,
    pub data: Value,
}

/// An event stream read incrementally.
pub struct SseReader {
    resp: http_client::Response,
    buf: String,
}

impl SseReader {
    /// Opens `base/v1/plans/{id}/events` with `client`: the status code, and the reader when it is 200.
    pub async fn open_with(
        client: &http_client::Client,
        base: &str,
        id: &str,
        last: Option<u64>,
    ) -> (u16, Option<Self>) {
        let mut req = client.get(format!("{base}/v1/plans/{id}/events"));
        if let Some(n) = last {
            req = req.header("Last-Event-ID", n.to_string());
        }
        let resp = tokio::time::timeout(Duration::from_secs(60), req.send())
            .await
            .expect("stream opens in time")
            .expect("request");
        let code = resp.status().as_u16();
        let reader = (code == 200).then(|| Self {
            resp,
            buf: String::new(),
        });
        (code, reader)
    }

    /// Opens `base/v1/plans/{id}/events` with a default client.
    pub async fn open(base: &str, id: &str, last: Option<u64>) -> (u16, Option<Self>) {
        Self::open_with(&http_client::Client::new(), base, id, last).await
    }

    /// The next event with a name (keep-alive comments skipped); None at the end of the stream.
    /// Panics on an event without a numeric id, except the id-less `shutting_down` status.
    pub async fn next(&mut self) -> Option<Ev> {
        loop {
            if let Some(end) = self.buf.find("\n\n") {
                let block: String = self.buf.drain(..end + 2).collect();
                if let Some(ev) = parse_block(&block) {
                    return Some(ev);
                }
                continue;
            }
            let chunk = tokio::time::timeout(Duration::from_secs(60), self.resp.chunk())
                .await
                .expect("an event or the end within 60 s")
                .expect("stream read");
            match chunk {
                Some(b) => self.buf.push_str(&String::from_utf8_lossy(&b)),
                None => return None,
            }
        }
    }

    /// The next event named `name`, skipping others; None when the stream ends first.
    pub async fn next_named(&mut self, name: &str) -> Option<Ev> {
        while let Some(e) = self.next().await {
            if e.name == name {
                return Some(e);
            }
        }
        None
    }

    /// Every remaining event, to the end of the stream.
    pub async fn rest(&mut self) -> Vec<Ev> {
        let mut v = Vec::new();
        while let Some(e) = self.next().await {
            v.push(e);
        }
        v
    }
}

fn parse_block(block: &str) -> Option<Ev> {
    let (mut name, mut id, mut data) = (None, None, String::new());
    for line in block.lines() {
        if let Some(v) = line.strip_prefix("event:") {
            name = Some(v.trim().to_string());
        } else if let Some(v) = line.strip_prefix("id:") {
            id = Some(v.trim().to_string());
        } else if let Some(v) = line.strip_prefix("data:") {
            data.push_str(v.trim());
        }
    }
    let name = name?;
    let data = serde_json::from_str(&data).unwrap_or(Value::Null);
    let id = match id {
        None if name == "status" && data["status"] == "shutting_down" => 0,
        None => panic!("event {name} without an id: {block:?}"),
        Some(id) => id
            .parse()
            .unwrap_or_else(|e| panic!("event id is not a number ({e}): {block:?}")),
    };
    Some(Ev { name, id, data })
}

/// The names of `evs`, in order.
pub fn names(evs: &[Ev]) -> Vec<&str> {
    evs.iter().map(|e| e.name.as_str()).collect()
}

/// How many of `evs` are `progress` events.
pub fn progress_count(evs: &[Ev]) -> usize {
    evs.iter().filter(|e| e.name == "progress").count()
}

/// Checks the rules every stream keeps: ids strictly increase, are above `after`, and a stream ends
/// with exactly one terminal event, right after the terminal status.
pub fn assert_well_formed(evs: &[Ev], after: u64) {
    let ids: Vec<u64> = evs.iter().map(|e| e.id).collect();
    assert!(
        ids.windows(2).all(|w| w[0] < w[1]),
        "ids not strictly increasing: {ids:?}"
    );
    assert!(
        ids.iter().all(|&i| i > after),
        "an id ≤ Last-Event-ID {after}: {ids:?}"
    );
    let names = names(evs);
    let terminal = names
        .iter()
        .filter(|n| matches!(**n, "result" | "error"))
        .count();
    assert_eq!(terminal, 1, "one terminal event, at the end: {names:?}");
    assert!(
        matches!(names.last(), Some(&"result" | &"error")),
        "{names:?}"
    );
    if let Some(i) = names.iter().rposition(|n| *n == "status") {
        let st = evs[i].data["status"].as_str().unwrap_or_default();
        assert!(
            ["succeeded", "failed", "cancelled"].contains(&st),
            "the last status is terminal: {names:?}"
        );
        assert_eq!(
            i + 2,
            names.len(),
            "only the result follows the terminal status: {names:?}"
        );
    }
}
