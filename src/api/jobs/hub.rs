//! Fan-out of job changes to this replica's event streams and idle workers.
//!
//! Local writes wake the hub directly. With PostgreSQL, one LISTEN connection per replica carries
//! every other replica's changes (`uavplan_job`: `id:seq`, `uavplan_queue`: new or re-queued work);
//! after it (re)connects, every subscriber is woken to re-read its row, since notifications sent
//! while it was away are lost. Subscribers also re-read on a slow timer, which covers a connection
//! pooler in transaction mode (PgBouncer), where LISTEN does not work.
//!
//! Cancels: the hub also holds the cancel flags of the attempts running on this replica. A cancel
//! sent to another replica NOTIFYs `id:seq:cancel`; the listener here sets the running attempt's
//! flag at once (milliseconds), and the attempt's next heartbeat (≤ 0.5 s, [`super::runner::HEARTBEAT`])
//! reads `cancel_requested` from the row anyway, which covers a lost notification and PgBouncer.

use super::store::postgres::{JOB_CHANNEL, QUEUE_CHANNEL};
use futures_util::StreamExt;
use std::collections::HashMap;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;
use tokio::sync::{mpsc, watch, Notify};

/// Subscriptions by job id, and the idle workers' wake-up.
#[derive(Default)]
pub struct Hub {
    jobs: Mutex<HashMap<String, watch::Sender<u64>>>,
    /// Wakes idle workers: there may be work to claim.
    pub queue: Notify,
    /// Wake-ups delivered (a counter the receivers see change).
    ticks: AtomicU64,
    /// Notifications received from other replicas (for metrics and tests).
    pub received: AtomicU64,
    /// Cancel flags of the attempts running on this replica, by job id.
    running: Mutex<HashMap<String, Arc<AtomicBool>>>,
}

impl Hub {
    /// A receiver that changes whenever job `id` may have changed.
    pub fn subscribe(&self, id: &str) -> watch::Receiver<u64> {
        let mut m = self.jobs.lock().expect("hub lock");
        if m.len() > 1024 {
            m.retain(|_, tx| tx.receiver_count() > 0);
        }
        m.entry(id.to_string())
            .or_insert_with(|| watch::channel(0).0)
            .subscribe()
    }

    /// Job `id` changed.
    pub fn changed(&self, id: &str) {
        let n = self.ticks.fetch_add(1, Ordering::Relaxed) + 1;
        let mut m = self.jobs.lock().expect("hub lock");
        if let Some(tx) = m.get(id) {
            if tx.receiver_count() == 0 {
                m.remove(id);
            } else {
                tx.send_replace(n);
            }
        }
    }

    /// Every job may have changed (after missed notifications).
    pub fn changed_all(&self) {
        let n = self.ticks.fetch_add(1, Ordering::Relaxed) + 1;
        let mut m = self.jobs.lock().expect("hub lock");
        m.retain(|_, tx| tx.receiver_count() > 0);
        for tx in m.values() {
            tx.send_replace(n);
        }
    }

    /// There may be work to claim.
    pub fn queue_changed(&self) {
        self.queue.notify_waiters();
    }

    /// The cancel flags of the attempts running here (job id → flag the planner polls).
    pub fn local(&self) -> std::sync::MutexGuard<'_, HashMap<String, Arc<AtomicBool>>> {
        self.running.lock().unwrap_or_else(|p| p.into_inner())
    }

    fn dispatch(&self, channel: &str, payload: &str) {
        self.received.fetch_add(1, Ordering::Relaxed);
        if channel == QUEUE_CHANNEL {
            self.queue_changed();
        } else if channel == JOB_CHANNEL {
            if let Some((id, rest)) = payload.split_once(':') {
                if rest.ends_with(":cancel") {
                    if let Some(flag) = self.local().get(id) {
                        flag.store(true, Ordering::SeqCst);
                    }
                }
                self.changed(id);
            }
        }
    }
}

/// Listens on PostgreSQL for other replicas' changes until the process ends, reconnecting with a
/// back-off of up to 5 s.
pub fn spawn_listener(
    hub: Arc<Hub>,
    config: tokio_postgres::Config,
) -> tokio::task::JoinHandle<()> {
    tokio::spawn(async move {
        let mut backoff = Duration::from_millis(200);
        loop {
            match listen_once(&hub, &config).await {
                Ok(()) => backoff = Duration::from_millis(200),
                Err(e) => tracing::warn!(error = %e, "LISTEN connection lost; reconnecting"),
            }
            tokio::time::sleep(backoff).await;
            backoff = (backoff * 2).min(Duration::from_secs(5));
        }
    })
}

async fn listen_once(hub: &Hub, config: &tokio_postgres::Config) -> Result<(), String> {
    let (client, mut conn) = config
        .connect(tokio_postgres::NoTls)
        .await
        .map_err(|e| e.to_string())?;
    let (tx, mut rx) = mpsc::unbounded_channel();
    let driver = tokio::spawn(async move {
        let mut messages = futures_util::stream::poll_fn(move |cx| conn.poll_message(cx));
        while let Some(m) = messages.next().await {
            match m {
                Ok(tokio_postgres::AsyncMessage::Notification(n)) => {
                    let _ = tx.send(Some((n.channel().to_string(), n.payload().to_string())));
                }
                Ok(_) => {}
                Err(e) => {
                    tracing::warn!(error = %e, "LISTEN connection failed");
                    break;
                }
            }
        }
        let _ = tx.send(None);
    });
    let r = client
        .batch_execute(&format!("LISTEN {JOB_CHANNEL}; LISTEN {QUEUE_CHANNEL}"))
        .await;
    if let Err(e) = r {
        driver.abort();
        return Err(e.to_string());
    }
    tracing::info!("listening for job changes from other replicas");
    // Whatever changed while no one listened: every stream re-reads its row, workers look for work.
    hub.changed_all();
    hub.queue_changed();
    while let Some(Some((channel, payload))) = rx.recv().await {
        hub.dispatch(&channel, &payload);
    }
    drop(client);
    driver.abort();
    Err("the connection closed".into())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_change_wakes_only_that_jobs_subscribers_and_dead_subscriptions_are_dropped() {
        let hub = Hub::default();
        let mut a = hub.subscribe("a");
        let b = hub.subscribe("b");
        hub.dispatch(JOB_CHANNEL, "a:7");
        assert!(a.has_changed().unwrap());
        assert!(!b.has_changed().unwrap());
        a.borrow_and_update();
        hub.changed_all();
        assert!(a.has_changed().unwrap() && b.has_changed().unwrap());
        drop((a, b));
        hub.changed("a");
        assert!(!hub.jobs.lock().unwrap().contains_key("a"));
    }

    #[test]
    fn a_cancel_notification_sets_the_flag_of_the_attempt_running_here_only() {
        let hub = Hub::default();
        let (mine, other) = (
            Arc::new(AtomicBool::new(false)),
            Arc::new(AtomicBool::new(false)),
        );
        hub.local().insert("a".into(), mine.clone());
        hub.local().insert("b".into(), other.clone());
        hub.dispatch(JOB_CHANNEL, "a:9");
        assert!(!mine.load(Ordering::SeqCst), "a plain change is no cancel");
        hub.dispatch(JOB_CHANNEL, "a:9:cancel");
        assert!(mine.load(Ordering::SeqCst));
        assert!(!other.load(Ordering::SeqCst));
    }
}
