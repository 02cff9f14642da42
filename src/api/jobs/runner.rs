//! The queue's moving parts on every replica: worker loops that claim jobs from the store, the
//! driver of one attempt (heartbeat, progress writes ≤ 2 Hz, cancel flag), and housekeeping (the
//! reaper of expired leases, eviction of finished jobs).

use super::store::{Beat, Finish, Lease, Record, StoreResult};
use super::worker::{self, Outcome};
use super::{JobStatus, Jobs, Progress};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};
use tokio::sync::watch;

/// Heartbeat (and progress write) interval of a running attempt: progress reaches the store at
/// ≤ 2 Hz and a cancel request from any replica is seen within this.
pub const HEARTBEAT: Duration = Duration::from_millis(500);

/// How often an idle worker looks for work without being woken (missed notifications, PgBouncer).
const IDLE_POLL: Duration = Duration::from_millis(250);

/// How often the reaper looks for expired leases.
const REAP_EVERY: Duration = Duration::from_secs(1);

/// Claims and runs jobs until shutdown.
pub async fn worker_loop(jobs: Arc<Jobs>) {
    let mut shutdown = jobs.shutdown_signal();
    loop {
        let wake = jobs.hub.queue.notified();
        tokio::pin!(wake);
        wake.as_mut().enable();
        // Counted before the draining check (both SeqCst): a drain either stops this claim or
        // waits for it, and a job it returns is registered before the count drops.
        let claiming = Claiming::enter(&jobs);
        if jobs.is_draining() {
            return;
        }
        match claim(&jobs).await {
            Ok(Some((rec, request))) => {
                jobs.hub.changed(&rec.id);
                let lease = Lease {
                    id: rec.id.clone(),
                    attempt: rec.attempts,
                    owner: jobs.worker_id.clone(),
                };
                let cancel = Arc::new(AtomicBool::new(rec.cancel_requested));
                jobs.local_started(&rec.id, cancel.clone());
                drop(claiming);
                run_attempt(&jobs, lease, &request, cancel, rec.cancel_requested).await;
                jobs.local_finished(&rec.id);
                if jobs.tenants.finished(rec.owner.as_deref()) {
                    jobs.hub.queue_changed();
                }
                continue;
            }
            Ok(None) => {}
            Err(e) => jobs.store_failed("claim", &e, 0),
        }
        drop(claiming);
        tokio::select! {
            _ = wake => {}
            _ = tokio::time::sleep(IDLE_POLL) => {}
            _ = shutdown.wait_for(|v| *v) => return,
        }
    }
}

/// One claim in flight on this replica, for as long as it lives (see [`Jobs::drain`]).
struct Claiming<'a>(&'a Jobs);

impl<'a> Claiming<'a> {
    fn enter(jobs: &'a Jobs) -> Self {
        jobs.claiming.fetch_add(1, Ordering::SeqCst);
        Self(jobs)
    }
}

impl Drop for Claiming<'_> {
    fn drop(&mut self) {
        self.0.claiming.fetch_sub(1, Ordering::SeqCst);
    }
}

/// Claims the oldest queued job whose tenant is below `max_running_per_tenant` here (claims on
/// this replica take turns, so the count is exact).
async fn claim(jobs: &Jobs) -> StoreResult<Option<(Record, String)>> {
    let _turn = jobs.tenants.turn().await;
    let full = jobs.tenants.full();
    let r = (jobs.store)
        .claim_skipping(&jobs.worker_id, jobs.lease(), &full)
        .await?;
    if let Some((rec, _)) = &r {
        jobs.tenants.started(rec.owner.as_deref());
    }
    Ok(r)
}

/// Runs one claimed attempt to its end and records it (fenced by the lease).
/// `cancel` is the attempt's flag (a client's cancel, or this replica's drain, sets it);
/// `cancel_requested` says whether a client had asked before the claim.
async fn run_attempt(
    jobs: &Arc<Jobs>,
    lease: Lease,
    request: &str,
    cancel: Arc<AtomicBool>,
    cancel_requested: bool,
) {
    let started = Instant::now();
    let spec = match jobs.spec_from_request(&lease.id, request).await {
        Ok(s) => s,
        Err(e) => {
            let why = format!("the stored request is no longer valid: {e}");
            end(
                jobs,
                &lease,
                worker::failed(&why, Progress::default()),
                started,
            )
            .await;
            return;
        }
    };
    let (tx, rx) = watch::channel(None::<Progress>);
    let span = tracing::info_span!("job", job_id = %lease.id, attempt = lease.attempt,
        algorithm = spec.planner.algorithm.algorithm.name(), seed = spec.planner.seed);
    let c = cancel.clone();
    let budget = Duration::from_secs_f64(jobs.settings().job_timeout_s);
    let mut spec = (*spec).clone();
    spec.planner.deadline = Some(started + budget.mul_f64(OPTIMIZER_SHARE));
    let max_waypoints = jobs.settings().limits.max_result_waypoints;
    let handle = tokio::task::spawn_blocking(move || {
        span.in_scope(|| worker::run(&spec, &c, &tx, max_waypoints))
    });
    let d = drive(
        jobs,
        &lease,
        handle,
        rx,
        &cancel,
        cancel_requested,
        started + budget,
    )
    .await;
    let outcome = if d.timed_out && !d.user_cancel && !d.lost {
        tracing::warn!(job_id = %lease.id, "job ran past job_timeout_s: stopped");
        worker::failed(&timed_out(budget), d.outcome.progress)
    } else {
        d.outcome
    };
    record(
        jobs,
        &lease,
        outcome,
        d.user_cancel || d.lost,
        d.lost,
        started,
    )
    .await;
}

/// The share of `job_timeout_s` the optimizers of a job may use together (each leg's optimizer
/// gets what is left of it); the rest is for the stages after them (refine, polish, verify).
pub const OPTIMIZER_SHARE: f64 = 0.9;

/// Why a job stopped by its budget failed.
fn timed_out(budget: Duration) -> String {
    format!(
        "the job ran past job_timeout_s = {} s (every leg, transit and sortie together; the optimizers stop at {:.0} % of it) and was stopped; no partial result is kept: plan fewer via points, a smaller field or fewer iterations",
        budget.as_secs_f64(),
        OPTIMIZER_SHARE * 100.0
    )
}

/// Writes the end of an attempt: nothing when the lease was lost; back to the queue when this
/// replica's shutdown (not a client) stopped it; else the outcome.
async fn record(
    jobs: &Arc<Jobs>,
    lease: &Lease,
    o: Outcome,
    user_cancel: bool,
    lost: bool,
    started: Instant,
) {
    if lost {
        tracing::warn!(job_id = %lease.id, attempt = lease.attempt, "lease lost: this attempt's result is discarded");
        return;
    }
    if o.status == JobStatus::Cancelled && !user_cancel && jobs.is_draining() {
        if let Err(e) = jobs.store.release(lease).await {
            jobs.store_failed("release", &e, 0);
        }
        jobs.hub.changed(&lease.id);
        jobs.hub.queue_changed();
        return;
    }
    end(jobs, lease, o, started).await;
}

/// How an attempt's run ended, as its driver saw it.
struct Driven {
    outcome: Outcome,
    /// A client cancelled it.
    user_cancel: bool,
    /// Its lease was lost to another replica.
    lost: bool,
    /// It ran past `job_timeout_s` and was stopped.
    timed_out: bool,
}

/// Heartbeats while the planner runs, and stops it at `hard` (the job's budget).
async fn drive(
    jobs: &Arc<Jobs>,
    lease: &Lease,
    mut handle: tokio::task::JoinHandle<Outcome>,
    mut rx: watch::Receiver<Option<Progress>>,
    cancel: &AtomicBool,
    cancel_requested: bool,
    hard: Instant,
) -> Driven {
    // A flag already set here may be this replica's drain, not a client: only the store says which.
    let (mut user_cancel, mut lost) = (cancel_requested, false);
    let mut timed_out = false;
    let mut tick = tokio::time::interval(HEARTBEAT);
    tick.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
    let budget = tokio::time::sleep_until(tokio::time::Instant::from_std(hard));
    tokio::pin!(budget);
    loop {
        tokio::select! {
            r = &mut handle => {
                let outcome = r.unwrap_or_else(|_| worker::failed("the planner stopped unexpectedly", Progress::default()));
                return Driven { outcome, user_cancel, lost, timed_out };
            }
            _ = &mut budget, if !timed_out => {
                timed_out = true;
                cancel.store(true, Ordering::SeqCst);
            }
            _ = tick.tick(), if !lost => {
                let p = rx.has_changed().unwrap_or(false).then(|| *rx.borrow_and_update()).flatten();
                match jobs.store.heartbeat(lease, jobs.lease(), p.as_ref()).await {
                    Ok(Beat::Held { cancel: c }) => {
                        if c && !user_cancel {
                            user_cancel = true;
                            cancel.store(true, Ordering::SeqCst);
                        }
                        if p.is_some() {
                            jobs.hub.changed(&lease.id);
                        }
                    }
                    Ok(Beat::Lost) => {
                        lost = true;
                        cancel.store(true, Ordering::SeqCst);
                    }
                    Err(e) => jobs.store_failed("heartbeat", &e, 0),
                }
            }
        }
    }
}

/// Records the end of an attempt, retrying while the store is unreachable (at most one lease
/// period: after that the lease is gone and another replica re-runs the job).
async fn end(jobs: &Arc<Jobs>, lease: &Lease, o: Outcome, started: Instant) {
    let f = Finish {
        status: o.status,
        result: o
            .result
            .as_ref()
            .and_then(|r| serde_json::to_string(r).ok()),
        summary: o.result.as_ref().and_then(super::list::summary),
        error: o.error,
        progress: o.progress,
    };
    let deadline = Instant::now() + jobs.lease();
    loop {
        match jobs.store.finish(lease, &f).await {
            Ok(Some(_)) => {
                jobs.metrics
                    .job_finished(f.status.as_str(), started.elapsed().as_secs_f64());
                break;
            }
            Ok(None) => {
                tracing::warn!(job_id = %lease.id, "lease lost before the result was written; discarded");
                break;
            }
            Err(e) if Instant::now() < deadline => {
                jobs.store_failed("finish", &e, 0);
                tokio::time::sleep(Duration::from_millis(250)).await;
            }
            Err(e) => {
                tracing::error!(job_id = %lease.id, error = %e, "could not record the result; the job will be re-run");
                break;
            }
        }
    }
    jobs.hub.changed(&lease.id);
}

/// Reaps expired leases every second and evicts finished jobs past their time to live.
pub async fn housekeeping(jobs: Arc<Jobs>) {
    let evict_every = Duration::from_secs(jobs.settings().job_ttl_s.clamp(1, 60));
    let mut last_evict = Instant::now();
    loop {
        tokio::time::sleep(REAP_EVERY).await;
        match jobs.store.reap(jobs.settings().max_attempts).await {
            Ok(ids) if !ids.is_empty() => {
                tracing::warn!(jobs = ?ids, "leases expired: jobs re-queued (or failed after max_attempts)");
                for id in &ids {
                    jobs.hub.changed(id);
                }
                jobs.hub.queue_changed();
            }
            Ok(_) => {}
            Err(e) => jobs.store_failed("reap", &e, 0),
        }
        if last_evict.elapsed() >= evict_every {
            last_evict = Instant::now();
            let n = jobs.evict().await;
            if n > 0 {
                tracing::info!(evicted = n, "evicted finished jobs");
            }
        }
    }
}
