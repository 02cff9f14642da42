//! Prometheus text metrics without a metrics framework: a handful of counters and one histogram.

use std::collections::BTreeMap;
use std::fmt::Write;
use std::sync::Mutex;

/// Upper bounds of the job run-time histogram (s).
const BUCKETS: [f64; 10] = [0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 10.0, 60.0];

#[derive(Default)]
struct Inner {
    http: BTreeMap<(String, String, u16), u64>,
    submitted: u64,
    rejected: BTreeMap<&'static str, u64>,
    finished: BTreeMap<&'static str, u64>,
    run_buckets: [u64; BUCKETS.len()],
    run_sum: f64,
    run_count: u64,
}

/// Service metrics.
#[derive(Default)]
pub struct Metrics {
    inner: Mutex<Inner>,
}

/// The job store's state, for the gauges.
#[derive(Clone, Copy, Debug)]
pub struct Store {
    /// Takes writes.
    pub ok: bool,
    /// File + WAL size (None with the memory store).
    pub file_bytes: Option<u64>,
}

impl Metrics {
    fn with<R>(&self, f: impl FnOnce(&mut Inner) -> R) -> R {
        f(&mut self.inner.lock().expect("metrics lock"))
    }
    /// Counts one HTTP response.
    pub fn http(&self, method: &str, route: &str, status: u16) {
        self.with(|m| {
            *m.http
                .entry((method.to_string(), route.to_string(), status))
                .or_default() += 1
        });
    }
    /// Counts an accepted job.
    pub fn submitted(&self) {
        self.with(|m| m.submitted += 1);
    }
    /// Counts a refused submit.
    pub fn rejected(&self, reason: &'static str) {
        self.with(|m| *m.rejected.entry(reason).or_default() += 1);
    }
    /// Records a finished job and its run time.
    pub fn job_finished(&self, status: &'static str, seconds: f64) {
        self.with(|m| {
            *m.finished.entry(status).or_default() += 1;
            for (i, b) in BUCKETS.iter().enumerate() {
                if seconds <= *b {
                    m.run_buckets[i] += 1;
                }
            }
            m.run_sum += seconds;
            m.run_count += 1;
        });
    }
    /// Mean job run time so far (s), 0 before the first.
    pub fn mean_run_s(&self) -> f64 {
        self.with(|m| {
            if m.run_count == 0 {
                0.0
            } else {
                m.run_sum / m.run_count as f64
            }
        })
    }
    /// The Prometheus text exposition, with the live gauges given by the caller.
    pub fn render(
        &self,
        by_status: &BTreeMap<&'static str, u64>,
        queued: usize,
        running: usize,
        store: Store,
    ) -> String {
        self.with(|m| {
            let mut s = String::new();
            let _ = writeln!(s, "# HELP uavplan_store_ok 1 while the job store takes writes (readiness).\n# TYPE uavplan_store_ok gauge\nuavplan_store_ok {}", u8::from(store.ok));
            if let Some(b) = store.file_bytes {
                let _ = writeln!(s, "# HELP uavplan_store_file_bytes Size of the SQLite job file and its WAL.\n# TYPE uavplan_store_file_bytes gauge\nuavplan_store_file_bytes {b}");
            }
            let _ = writeln!(s, "# HELP uavplan_jobs Jobs in the store by status.\n# TYPE uavplan_jobs gauge");
            for (k, v) in by_status {
                let _ = writeln!(s, "uavplan_jobs{{status=\"{k}\"}} {v}");
            }
            let _ = writeln!(s, "# HELP uavplan_queue_depth Jobs waiting for a worker.\n# TYPE uavplan_queue_depth gauge\nuavplan_queue_depth {queued}");
            let _ = writeln!(s, "# HELP uavplan_jobs_running Jobs planning now.\n# TYPE uavplan_jobs_running gauge\nuavplan_jobs_running {running}");
            let _ = writeln!(s, "# HELP uavplan_jobs_submitted_total Jobs accepted.\n# TYPE uavplan_jobs_submitted_total counter\nuavplan_jobs_submitted_total {}", m.submitted);
            let _ = writeln!(s, "# HELP uavplan_jobs_rejected_total Submits refused.\n# TYPE uavplan_jobs_rejected_total counter");
            for (k, v) in &m.rejected {
                let _ = writeln!(s, "uavplan_jobs_rejected_total{{reason=\"{k}\"}} {v}");
            }
            let _ = writeln!(s, "# HELP uavplan_jobs_finished_total Jobs finished by final status.\n# TYPE uavplan_jobs_finished_total counter");
            for (k, v) in &m.finished {
                let _ = writeln!(s, "uavplan_jobs_finished_total{{status=\"{k}\"}} {v}");
            }
            let _ = writeln!(s, "# HELP uavplan_job_run_seconds Job run time.\n# TYPE uavplan_job_run_seconds histogram");
            for (i, b) in BUCKETS.iter().enumerate() {
                let _ = writeln!(s, "uavplan_job_run_seconds_bucket{{le=\"{b}\"}} {}", m.run_buckets[i]);
            }
            let _ = writeln!(s, "uavplan_job_run_seconds_bucket{{le=\"+Inf\"}} {}\nuavplan_job_run_seconds_sum {}\nuavplan_job_run_seconds_count {}", m.run_count, m.run_sum, m.run_count);
            let _ = writeln!(s, "# HELP uavplan_http_requests_total HTTP responses by route and status.\n# TYPE uavplan_http_requests_total counter");
            for ((method, route, status), v) in &m.http {
                let _ = writeln!(s, "uavplan_http_requests_total{{method=\"{method}\",route=\"{route}\",status=\"{status}\"}} {v}");
            }
            s
        })
    }
}
