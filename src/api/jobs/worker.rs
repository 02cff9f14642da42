//! The job worker: the only code in the service that runs the planner. It runs on tokio's blocking
//! pool and never touches the store: progress goes to a watch channel (latest value wins, the solver
//! never blocks), which the attempt's driver ([`super::runner`]) writes to the store.

use super::{JobStatus, Progress};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};
use tokio::sync::watch;
use uavplan_optim::{Observer, Snapshot, StageSnapshot};
use uavplan_planner::plan::{plan, PlanResult};
use uavplan_planner::scenario::PlanSpec;

/// How often progress is published at most (the driver writes it to the store less often).
const PUBLISH_EVERY: Duration = Duration::from_millis(50);

/// How a planning run ended.
pub struct Outcome {
    /// Succeeded, cancelled or failed.
    pub status: JobStatus,
    /// The path (also when cancelled after starting).
    pub result: Option<PlanResult>,
    /// Why it failed.
    pub error: Option<String>,
    /// Final progress.
    pub progress: Progress,
}

/// Plans `spec` to completion, cancellation (`cancel`) or failure, publishing progress on `tx`.
/// Panics in the planner are caught and reported as a failed job, and so is a result of more than
/// `max_waypoints` waypoints (`limits.max_result_waypoints`: it is not stored).
pub fn run(
    spec: &PlanSpec,
    cancel: &AtomicBool,
    tx: &watch::Sender<Option<Progress>>,
    max_waypoints: u64,
) -> Outcome {
    tracing::info!("job started");
    let mut observer = Publisher {
        tx,
        last: Instant::now() - PUBLISH_EVERY,
        latest: Progress {
            of: spec.planner.iterations,
            ..Progress::default()
        },
    };
    let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        plan(spec, &mut observer, cancel)
    }));
    let latest = observer.latest;
    match outcome {
        Ok(r) if r.waypoints.len() as u64 > max_waypoints => {
            tracing::warn!(
                waypoints = r.waypoints.len(),
                "result too large: not stored"
            );
            let why = format!(
                "the result has {} waypoints, more than the limit max_result_waypoints = {max_waypoints}, and was not stored: give a larger planner.waypoint_spacing_m, fewer via points or a smaller field",
                r.waypoints.len()
            );
            failed(&why, latest)
        }
        Ok(r) => {
            let cancelled = cancel.load(Ordering::SeqCst);
            tracing::info!(
                feasible = r.feasible,
                length_m = r.length_m,
                evaluations = r.evaluations,
                cancelled,
                "job finished"
            );
            let mut progress = latest;
            progress.iteration = r.iterations;
            progress.evaluations = r.evaluations;
            if progress.stage != Some(super::ProgressStage::Chosen) {
                // via and coverage plans report no stages: the optimizer's last best
                progress.best_cost = r.convergence.last().copied().filter(|c| c.is_finite());
            }
            Outcome {
                status: if cancelled {
                    JobStatus::Cancelled
                } else {
                    JobStatus::Succeeded
                },
                result: Some(r),
                error: None,
                progress,
            }
        }
        Err(_) => {
            tracing::error!("planner panicked");
            failed("internal planner error", latest)
        }
    }
}

/// Publishes the optimizer's snapshots (at most every [`PUBLISH_EVERY`], and the last) and every
/// later stage.
struct Publisher<'a> {
    tx: &'a watch::Sender<Option<Progress>>,
    last: Instant,
    latest: Progress,
}

impl Observer for Publisher<'_> {
    fn on_iter(&mut self, snap: &Snapshot<'_>) {
        self.latest = Progress {
            iteration: snap.iter,
            of: snap.max_iters,
            evaluations: snap.evals,
            best_cost: snap.best_cost.is_finite().then_some(snap.best_cost),
            mean_cost: snap.mean_cost.is_finite().then_some(snap.mean_cost),
            elapsed_ms: snap.elapsed.as_secs_f64() * 1e3,
            ..Progress::default()
        };
        if self.last.elapsed() >= PUBLISH_EVERY || snap.iter == snap.max_iters {
            self.last = Instant::now();
            self.tx.send_replace(Some(self.latest));
        }
    }

    fn on_stage(&mut self, s: &StageSnapshot) {
        self.latest = self.latest.after_stage(s);
        self.tx.send_replace(Some(self.latest));
    }
}

/// A failed outcome.
pub fn failed(why: &str, progress: Progress) -> Outcome {
    Outcome {
        status: JobStatus::Failed,
        result: None,
        error: Some(why.into()),
        progress,
    }
}
