//! Service settings: code defaults (mirrored, and tested equal, in `config/default.toml`), then an
//! optional TOML file (`--config FILE` or `UAVPLAN_CONFIG`), then `UAVPLAN_…` environment variables
//! (`__` separates nested keys: `UAVPLAN_LIMITS__MAX_POPULATION=100`), then command-line flags.

use super::auth::{entries_from_env, ApiKeyEntry, ApiKeys};
use figment::providers::{Env, Format, Serialized, Toml};
use figment::Figment;
use serde::{Deserialize, Serialize};
use std::path::Path;
use uavplan_planner::scenario::Limits;

/// Every setting of the service.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Settings {
    /// Listen address. Default `127.0.0.1:8080` (loopback only); a container sets `0.0.0.0:8080`.
    pub bind: String,
    /// Jobs that run at once (0 = the number of cores).
    pub workers: usize,
    /// Jobs that may wait for a worker; beyond that submits get 503 with Retry-After.
    pub queue_capacity: usize,
    /// Seconds a finished job stays readable; 404 after.
    pub job_ttl_s: u64,
    /// Wall-clock budget of a whole job (s): every leg, transit and sortie together. The optimizers
    /// stop by 90 % of it (the rest is for the stages after them); a job still running at 100 % is
    /// stopped and ends `failed`, saying so. Also the cap of `limits.max_duration_s`.
    pub job_timeout_s: f64,
    /// Largest request body (bytes); larger bodies get 413.
    pub max_body_bytes: usize,
    /// Timeout for producing a response head (s); not applied to event streams.
    pub request_timeout_s: f64,
    /// Longest `wait` a client may ask for on submit (s).
    pub max_wait_s: f64,
    /// On SIGTERM, how long running jobs may take to finish before they are cancelled (s).
    pub shutdown_grace_s: f64,
    /// Interval of SSE keep-alive comments (s).
    pub sse_keepalive_s: f64,
    /// Minimum interval between SSE progress events (ms).
    pub sse_progress_interval_ms: u64,
    /// Log format: `text` or `json`.
    pub log_format: String,
    /// Log filter (tracing `EnvFilter` syntax); `RUST_LOG` overrides it.
    pub log_filter: String,
    /// Allowed CORS origins (`["*"]` for any; empty = no CORS headers).
    pub cors_origins: Vec<String>,
    /// Submits (`POST /v1/plans`) allowed per minute for each API key's tenant (with `auth = "api_key"`)
    /// or else each client address; 0 = no limit (the default: behind a gateway, per-client limits
    /// usually live there).
    pub rate_limit_per_minute: u32,
    /// Submits a client may make in a burst before the per-minute rate applies.
    pub rate_limit_burst: u32,
    /// Where jobs are kept: `sqlite` (a file in `data_dir`; survives restarts), `memory`, or
    /// `postgres` (`database_url`; many replicas share it). Also `--store` / `UAVPLAN_STORE`.
    pub store: String,
    /// PostgreSQL URL for `store = "postgres"` (`postgres://user@host:5432/db`); also
    /// `--database-url` / `UAVPLAN_DATABASE_URL`.
    pub database_url: String,
    /// Connections to PostgreSQL per replica.
    pub database_pool_size: usize,
    /// Lease of a running job (s): renewed every 0.5 s by its worker; when a replica dies, its jobs
    /// return to the queue this long after its last heartbeat.
    pub lease_s: f64,
    /// Times a job may be started before a lost lease fails it instead of re-queueing it.
    pub max_attempts: u32,
    /// Directory of the SQLite job file (`uavplan.sqlite`); also `--data-dir` / `UAVPLAN_DATA_DIR`.
    pub data_dir: String,
    /// Largest SQLite job file (MiB); 0 = no limit. When full, submits get 503 and `readyz` fails
    /// until eviction frees room, as on a full disk; "full" already when the room left is what the
    /// jobs queued or running still need to finish (their results, a row copy per update), so that
    /// every accepted job can. The WAL beside it adds up to ~4 MiB between checkpoints.
    pub store_max_mb: u64,
    /// `none` (no keys; the local default) or `api_key` (`Authorization: Bearer`; see [`super::auth`]).
    pub auth: String,
    /// API keys as tenant + SHA-256 digest; `UAVPLAN_API_KEYS=tenant:key,…` adds plain keys (hashed on load).
    pub api_keys: Vec<ApiKeyEntry>,
    /// Second listen address for `/metrics`, `/livez` and `/readyz` (e.g. `127.0.0.1:9090`), not
    /// exposed with the API; empty = `/metrics` is served on `bind` (behind the API key when auth is on).
    pub admin_bind: String,
    /// Largest DEM file accepted by `POST /v1/terrains` (bytes; 413 beyond).
    pub max_terrain_bytes: usize,
    /// Most raster nodes (rows × cols) of an uploaded DEM (422 beyond).
    pub max_terrain_nodes: usize,
    /// Most MiB of DEM files one tenant may keep (0 = no limit; 422 `limit_exceeded` beyond).
    pub terrain_quota_mb: u64,
    /// Jobs of one tenant this replica runs at once (0 = no cap). Unset: no cap with
    /// `auth = "none"` (one tenant, who may keep every worker busy), half the workers (at least 1)
    /// with `auth = "api_key"`. Counted per replica: with R replicas a tenant runs at most R × this.
    pub max_running_per_tenant: Option<usize>,
    /// Request limits.
    pub limits: Limits,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            bind: "127.0.0.1:8080".into(),
            workers: 0,
            queue_capacity: 64,
            job_ttl_s: 3600,
            job_timeout_s: 60.0,
            max_body_bytes: 8 * 1024 * 1024,
            request_timeout_s: 75.0,
            max_wait_s: 60.0,
            shutdown_grace_s: 20.0,
            sse_keepalive_s: 15.0,
            sse_progress_interval_ms: 100,
            log_format: "text".into(),
            log_filter: "info,uavplan=info,tower_http=info".into(),
            cors_origins: vec![],
            rate_limit_per_minute: 0,
            rate_limit_burst: 10,
            store: "sqlite".into(),
            database_url: String::new(),
            database_pool_size: 16,
            lease_s: 10.0,
            max_attempts: 3,
            data_dir: "data".into(),
            store_max_mb: 0,
            auth: "none".into(),
            api_keys: vec![],
            admin_bind: String::new(),
            max_terrain_bytes: uavplan_core::dem::DEFAULT_MAX_TERRAIN_BYTES,
            max_terrain_nodes: uavplan_core::dem::DEFAULT_MAX_TERRAIN_NODES,
            terrain_quota_mb: 1024,
            max_running_per_tenant: None,
            limits: Limits::default(),
        }
    }
}

impl Settings {
    /// Defaults ← `file` (if any) ← `UAVPLAN_*` environment.
    pub fn load(file: Option<&Path>) -> Result<Self, String> {
        let mut f = Figment::from(Serialized::defaults(Settings::default()));
        if let Some(p) = file {
            if !p.exists() {
                return Err(format!("config file {} does not exist", p.display()));
            }
            f = f.merge(Toml::file(p));
        }
        f = f.merge(
            Env::prefixed("UAVPLAN_")
                // UAVPLAN_TEST_*: settings of the test suites, not of the service.
                .filter(|k| !k.as_str().to_ascii_uppercase().starts_with("TEST_"))
                .ignore(&["CONFIG", "API_KEYS"])
                .split("__"),
        );
        let mut s: Settings = f.extract().map_err(|e| e.to_string())?;
        if let Ok(v) = std::env::var("UAVPLAN_API_KEYS") {
            s.api_keys.extend(entries_from_env(&v)?);
        }
        s.validate()?;
        Ok(s)
    }

    /// Checks values that serde cannot.
    pub fn validate(&self) -> Result<(), String> {
        if self.bind.parse::<std::net::SocketAddr>().is_err() {
            return Err(format!(
                "bind = {:?} is not an address like 127.0.0.1:8080",
                self.bind
            ));
        }
        if self.queue_capacity == 0 {
            return Err("queue_capacity must be at least 1".into());
        }
        if !(self.job_timeout_s.is_finite() && self.job_timeout_s > 0.0) {
            return Err(format!(
                "job_timeout_s = {} must be a positive number of seconds",
                self.job_timeout_s
            ));
        }
        if !(self.max_wait_s >= 0.0 && self.max_wait_s < self.request_timeout_s) {
            return Err(format!(
                "max_wait_s = {} must be below request_timeout_s = {}",
                self.max_wait_s, self.request_timeout_s
            ));
        }
        if !["sqlite", "memory", "postgres"].contains(&self.store.as_str()) {
            return Err(format!(
                "store = {:?} must be \"sqlite\", \"memory\" or \"postgres\"",
                self.store
            ));
        }
        if self.store == "postgres" && self.database_url.is_empty() {
            return Err(
                "store = \"postgres\" needs database_url (or --database-url, UAVPLAN_DATABASE_URL)"
                    .into(),
            );
        }
        if !(self.lease_s >= 1.0 && self.lease_s <= 600.0) {
            return Err(format!("lease_s = {} must be in [1, 600]", self.lease_s));
        }
        if self.max_attempts == 0 || self.database_pool_size == 0 {
            return Err("max_attempts and database_pool_size must be at least 1".into());
        }
        if !["none", "api_key"].contains(&self.auth.as_str()) {
            return Err(format!(
                "auth = {:?} must be \"none\" or \"api_key\"",
                self.auth
            ));
        }
        self.api_keys()?;
        if !self.admin_bind.is_empty() && self.admin_bind.parse::<std::net::SocketAddr>().is_err() {
            return Err(format!(
                "admin_bind = {:?} is not an address like 127.0.0.1:9090 (or empty for none)",
                self.admin_bind
            ));
        }
        if !["text", "json"].contains(&self.log_format.as_str()) {
            return Err(format!(
                "log_format = {:?} must be \"text\" or \"json\"",
                self.log_format
            ));
        }
        Ok(())
    }

    /// The parsed API keys.
    pub fn api_keys(&self) -> Result<ApiKeys, String> {
        ApiKeys::new(self.auth == "api_key", &self.api_keys)
    }

    /// The request limits as served: `limits.max_duration_s` capped at `job_timeout_s`, the whole
    /// job's budget (a request may not ask its optimizer for more time than the job may take).
    pub fn limits(&self) -> Limits {
        Limits {
            max_duration_s: self.limits.max_duration_s.min(self.job_timeout_s),
            ..self.limits
        }
    }

    /// `max_running_per_tenant` in force (0 = no cap).
    pub fn running_per_tenant(&self) -> usize {
        match self.max_running_per_tenant {
            Some(n) => n,
            None if self.auth == "api_key" => (self.worker_count() / 2).max(1),
            None => 0,
        }
    }

    /// Workers after resolving 0 to the number of cores.
    pub fn worker_count(&self) -> usize {
        if self.workers == 0 {
            std::thread::available_parallelism()
                .map(|n| n.get())
                .unwrap_or(2)
        } else {
            self.workers
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_committed_default_config_file_equals_the_code_defaults() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("config/default.toml");
        let from_file: Settings = Figment::from(Toml::file(&path))
            .extract()
            .expect("config/default.toml parses");
        assert_eq!(from_file, Settings::default());
    }

    #[test]
    fn the_served_optimizer_budget_limit_is_capped_at_the_job_timeout() {
        let s = Settings::default();
        assert!(s.limits.max_duration_s > s.job_timeout_s);
        assert_eq!(s.limits().max_duration_s, s.job_timeout_s);
        let long = Settings {
            job_timeout_s: 900.0,
            ..Settings::default()
        };
        assert_eq!(long.limits().max_duration_s, s.limits.max_duration_s);
    }
}
