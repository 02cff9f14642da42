//! The HTTP service (axum). `app(state)` builds the router (tests use it on 127.0.0.1:0);
//! [`serve`] adds the listener, eviction, and SIGTERM/Ctrl-C draining.
//!
//! Map: [`config`] settings · [`error`] the one problem+json error · [`extract`] JSON extractor ·
//! [`jobs`] queue, store and the worker (the only planner caller) · [`routes`] thin handlers ·
//! [`metrics`] Prometheus text · [`openapi`] the spec.

pub mod auth;
pub mod config;
pub mod error;
pub mod extract;
pub mod jobs;
pub mod media;
pub mod metrics;
pub mod openapi;
pub mod ratelimit;
pub mod routes;
pub mod schema_error;
pub mod terrains;

use axum::extract::{DefaultBodyLimit, MatchedPath, Request, State};
use axum::http::{header, HeaderValue, StatusCode};
use axum::middleware::{self, Next};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use axum::Router;
use config::Settings;
use jobs::Jobs;
use metrics::Metrics;
use std::sync::Arc;
use std::time::Duration;
use tower_http::compression::CompressionLayer;
use tower_http::cors::{AllowOrigin, CorsLayer};
use tower_http::request_id::{
    MakeRequestUuid, PropagateRequestIdLayer, RequestId, SetRequestIdLayer,
};
use tower_http::timeout::TimeoutLayer;
use tower_http::trace::TraceLayer;

/// Shared state of the handlers (cheap to clone).
#[derive(Clone)]
pub struct AppState {
    /// The job service.
    pub jobs: Arc<Jobs>,
    /// Per-client submit rate limits.
    pub limiter: Arc<ratelimit::RateLimiter>,
    /// API keys (empty and disabled with `auth = "none"`).
    pub keys: Arc<auth::ApiKeys>,
    /// Stored terrains (`/v1/terrains`).
    pub terrains: Arc<terrains::Terrains>,
}

impl AppState {
    /// State as configured: with `store = "sqlite"` the job file in `data_dir` is opened and the jobs
    /// that were running re-queued; with `store = "postgres"` the database is migrated and shared with
    /// the other replicas.
    pub async fn build(settings: Settings) -> Result<Self, String> {
        use jobs::store::{postgres::Postgres, sqlite::Sqlite, JobStore};
        settings.validate()?;
        let mut shared = None;
        let (store, listen): (Arc<dyn JobStore>, _) = match settings.store.as_str() {
            "postgres" => {
                let pg =
                    Postgres::connect(&settings.database_url, settings.database_pool_size).await?;
                let c = pg.config().clone();
                tracing::info!("job store, terrains and rate limits: PostgreSQL");
                shared = Some(pg.pool());
                (Arc::new(pg) as Arc<dyn JobStore>, Some(c))
            }
            "sqlite" => {
                let dir = std::path::PathBuf::from(&settings.data_dir);
                let s = Sqlite::open(&dir, settings.store_max_mb)?;
                let n = s.recover().await.map_err(|e| e.to_string())?;
                tracing::info!(data_dir = %dir.display(), requeued = n, "job store opened");
                (Arc::new(s) as Arc<dyn JobStore>, None)
            }
            _ => (Arc::new(Sqlite::memory()) as Arc<dyn JobStore>, None),
        };
        // Terrains live beside the jobs: in the shared database, in an SQLite file in data_dir, or
        // in memory.
        let terrain_store: Arc<dyn terrains::TerrainStore> =
            match (&shared, settings.store.as_str()) {
                (Some(pool), _) => Arc::new(terrains::postgres::Postgres::new(
                    pool.clone(),
                    tokio::runtime::Handle::current(),
                )),
                (None, "memory") => Arc::new(terrains::memory::Memory::default()),
                (None, _) => {
                    let dir = std::path::PathBuf::from(&settings.data_dir);
                    Arc::new(terrains::sqlite::Sqlite::open(&dir).map_err(|e| e.to_string())?)
                }
            };
        let limiter = match shared {
            Some(pool) => ratelimit::RateLimiter::shared(
                settings.rate_limit_per_minute,
                settings.rate_limit_burst,
                pool,
            ),
            None => local_limiter(&settings),
        };
        Ok(Self::with_store(
            settings,
            store,
            listen,
            terrain_store,
            limiter,
        ))
    }

    /// State with an in-memory store. Panics on API-key settings that fail [`Settings::validate`]
    /// (which [`AppState::build`] runs first).
    pub fn new(settings: Settings) -> Self {
        let store = Arc::new(jobs::store::sqlite::Sqlite::memory());
        let limiter = local_limiter(&settings);
        Self::with_store(
            settings,
            store,
            None,
            Arc::new(terrains::memory::Memory::default()),
            limiter,
        )
    }

    fn with_store(
        settings: Settings,
        store: Arc<dyn jobs::JobStore>,
        listen: Option<tokio_postgres::Config>,
        terrain_store: Arc<dyn terrains::TerrainStore>,
        limiter: ratelimit::RateLimiter,
    ) -> Self {
        let keys = Arc::new(
            settings
                .api_keys()
                .unwrap_or_else(|e| panic!("invalid api key settings: {e}")),
        );
        let limiter = Arc::new(limiter);
        let upload = terrains::UploadLimits {
            dem: uavplan_core::dem::Limits {
                max_terrain_bytes: settings.max_terrain_bytes,
                max_terrain_nodes: settings.max_terrain_nodes,
            },
            quota_bytes: settings.terrain_quota_mb << 20,
        };
        let keep_ms = settings.job_ttl_s.saturating_mul(1000);
        let terrains = Arc::new(terrains::Terrains::new(terrain_store, upload, keep_ms));
        let jobs = Jobs::new(settings, store, listen, Arc::new(Metrics::default()));
        jobs.set_terrains(terrains.clone());
        Self {
            terrains,
            jobs,
            limiter,
            keys,
        }
    }
}

fn local_limiter(s: &Settings) -> ratelimit::RateLimiter {
    ratelimit::RateLimiter::new(s.rate_limit_per_minute, s.rate_limit_burst)
}

/// Adds `request_id` to every problem+json body and counts the response.
async fn add_request_id(State(st): State<AppState>, req: Request, next: Next) -> Response {
    let rid = req
        .extensions()
        .get::<RequestId>()
        .and_then(|r| r.header_value().to_str().ok())
        .map(str::to_string);
    let route = req
        .extensions()
        .get::<MatchedPath>()
        .map_or("unmatched".to_string(), |m| m.as_str().to_string());
    let method = req.method().to_string();
    let limit = st.jobs.settings().max_body_bytes;
    let mut req = req;
    req.extensions_mut().insert(extract::BodyLimit(limit));
    let res = next.run(req).await;
    st.jobs.metrics.http(&method, &route, res.status().as_u16());
    let is_problem = res
        .headers()
        .get(header::CONTENT_TYPE)
        .is_some_and(|v| v.as_bytes().starts_with(b"application/problem+json"));
    if !is_problem {
        return res;
    }
    let (mut parts, body) = res.into_parts();
    let Ok(bytes) = axum::body::to_bytes(body, 1 << 20).await else {
        return StatusCode::INTERNAL_SERVER_ERROR.into_response();
    };
    let mut v: serde_json::Value = serde_json::from_slice(&bytes).unwrap_or_default();
    if let (Some(obj), Some(id)) = (v.as_object_mut(), rid) {
        obj.insert("request_id".into(), serde_json::Value::String(id));
    }
    let out = serde_json::to_vec(&v).unwrap_or_default();
    parts.headers.remove(header::CONTENT_LENGTH);
    Response::from_parts(parts, axum::body::Body::from(out))
}

/// Submit rate limit per API-key tenant, or per client address without keys (429 + Retry-After).
/// Runs after [`auth::require_key`], which put the [`auth::Caller`] in the extensions.
async fn rate_limit(State(st): State<AppState>, req: Request, next: Next) -> Response {
    let tenant = req
        .extensions()
        .get::<auth::Caller>()
        .and_then(|c| c.tenant().map(str::to_string));
    let ip = req
        .extensions()
        .get::<axum::extract::ConnectInfo<std::net::SocketAddr>>()
        .map(|c| c.0.ip());
    let who = match (tenant, ip) {
        (Some(t), _) => Some(format!("key {t}")),
        (None, Some(ip)) => Some(ip.to_string()),
        (None, None) => None,
    };
    if let Some(who) = who {
        if let Err(retry_after_s) = st.limiter.check(&who).await {
            st.jobs.metrics.rejected("rate");
            let per = st.jobs.settings().rate_limit_per_minute;
            return error::ApiError::RateLimited {
                detail: format!("more than rate_limit_per_minute = {per} submits from {who}; retry after {retry_after_s} s"),
                retry_after_s,
            }
            .into_response();
        }
    }
    next.run(req).await
}

/// axum's own rejections for unmatched routes and methods as problems.
async fn fallback() -> error::ApiError {
    error::ApiError::NotFound("no such route; see /openapi.json".into())
}

/// axum answers a known route asked with a method it lacks by an empty 405; this gives that answer
/// the problem body every other error has (axum's method router adds `Allow` outside this layer).
async fn method_not_allowed(req: Request, next: Next) -> Response {
    let (method, path) = (req.method().clone(), req.uri().path().to_string());
    let res = next.run(req).await;
    if res.status() != StatusCode::METHOD_NOT_ALLOWED
        || res.headers().contains_key(header::CONTENT_TYPE)
    {
        return res;
    }
    let detail =
        format!("{method} is not allowed on {path}; the Allow header lists the methods it has");
    error::ApiError::MethodNotAllowed(detail).into_response()
}

/// The router with every route and middleware.
pub fn app(state: AppState) -> Router {
    let s = state.jobs.settings().clone();
    let timeout = TimeoutLayer::with_status_code(
        StatusCode::REQUEST_TIMEOUT,
        Duration::from_secs_f64(s.request_timeout_s),
    );
    let key = middleware::from_fn_with_state(state.clone(), auth::require_key);
    // Event streams get no timeout.
    let streaming = Router::new()
        .route("/v1/plans/{id}/events", get(routes::events::events))
        .route_layer(key.clone());
    // Uploads get their own body limit (DEM files are larger than JSON requests).
    let upload_limit = s.max_terrain_bytes;
    let uploads = Router::new()
        .route("/v1/terrains", post(routes::terrains::upload))
        .layer(DefaultBodyLimit::max(upload_limit))
        .layer(axum::Extension(routes::terrains::TerrainLimit(
            upload_limit,
        )));
    let protected = Router::new()
        .route(
            "/v1/plans",
            // The rate limit counts submits only (the layer wraps the methods set before it).
            post(routes::plans::submit)
                .route_layer(middleware::from_fn_with_state(state.clone(), rate_limit))
                .get(routes::plans::list),
        )
        .route(
            "/v1/plans/{id}",
            get(routes::plans::get).delete(routes::plans::delete),
        )
        .route("/v1/plans/{id}/cancel", post(routes::plans::cancel))
        .route(
            "/v1/plans/{id}/replan",
            post(routes::plans::replan)
                .route_layer(middleware::from_fn_with_state(state.clone(), rate_limit)),
        )
        .route(
            "/v1/plans/{id}/mission.plan",
            get(routes::exports::missions::qgc_plan),
        )
        .route(
            "/v1/plans/{id}/mission.waypoints",
            get(routes::exports::missions::waypoints),
        )
        .route(
            "/v1/plans/{id}/mission.kmz",
            get(routes::exports::missions::kmz),
        )
        .route(
            "/v1/plans/{id}/sorties.zip",
            get(routes::exports::missions::sorties_zip),
        )
        .route(
            "/v1/plans/{id}/path.geojson",
            get(routes::exports::views::geojson),
        )
        .route("/v1/plans/{id}/path.kml", get(routes::exports::views::kml))
        .route("/v1/plans/{id}/plot.svg", get(routes::exports::views::plot))
        .route("/v1/terrains", get(routes::terrains::list))
        .route(
            "/v1/terrains/{id}",
            get(routes::terrains::get).delete(routes::terrains::delete),
        )
        .route("/v1/terrains/{id}/plot.svg", get(routes::terrains::plot))
        .route("/v1/examples", get(routes::meta::examples))
        .route("/v1/algorithms", get(routes::meta::algorithms))
        .route("/v1/limits", get(routes::meta::limits));
    let mut protected = protected.merge(uploads);
    if s.admin_bind.is_empty() {
        protected = protected.route("/metrics", get(routes::meta::metrics));
    }
    let api = protected
        .route_layer(key)
        .route("/", get(routes::meta::viewer))
        .route("/livez", get(routes::meta::livez))
        .route("/readyz", get(routes::meta::readyz))
        .route("/openapi.json", get(openapi::spec))
        .merge(utoipa_swagger_ui::SwaggerUi::new("/docs"))
        .layer(timeout);
    let cors = if s.cors_origins.is_empty() {
        None
    } else if s.cors_origins.iter().any(|o| o == "*") {
        Some(CorsLayer::permissive())
    } else {
        let list: Vec<HeaderValue> = s
            .cors_origins
            .iter()
            .filter_map(|o| HeaderValue::from_str(o).ok())
            .collect();
        Some(
            CorsLayer::new()
                .allow_origin(AllowOrigin::list(list))
                .allow_headers(tower_http::cors::Any)
                .allow_methods(tower_http::cors::Any),
        )
    };
    let router = api
        .merge(streaming)
        .fallback(fallback)
        .layer(middleware::from_fn(method_not_allowed))
        .layer(middleware::from_fn(media::bytes_on_request))
        .layer(DefaultBodyLimit::max(s.max_body_bytes))
        .layer(middleware::from_fn_with_state(
            state.clone(),
            add_request_id,
        ))
        // Outside `add_request_id`, which rewrites problem bodies and must see them uncompressed.
        // The default predicate leaves `text/event-stream` (and images) alone, so SSE is not buffered.
        .layer(CompressionLayer::new())
        .with_state(state);
    let router = match cors {
        Some(c) => router.layer(c),
        None => router,
    };
    router
        .layer(PropagateRequestIdLayer::x_request_id())
        .layer(
            TraceLayer::new_for_http()
                .make_span_with(|req: &Request| {
                    let rid = req.headers().get("x-request-id").and_then(|v| v.to_str().ok()).unwrap_or("-");
                    tracing::info_span!("request", method = %req.method(), uri = %auth::redacted(req.uri()), request_id = %rid)
                })
                // 429/503 are deliberate backpressure, not failures: log responses at INFO, failures at WARN.
                .on_response(tower_http::trace::DefaultOnResponse::new().level(tracing::Level::INFO))
                .on_failure(tower_http::trace::DefaultOnFailure::new().level(tracing::Level::WARN)),
        )
        .layer(SetRequestIdLayer::x_request_id(MakeRequestUuid))
}

/// The admin router (`admin_bind`): `/metrics`, `/livez`, `/readyz`, without API keys; meant for a
/// private network or loopback that only the operator's scraper reaches.
pub fn admin_app(state: AppState) -> Router {
    Router::new()
        .route("/metrics", get(routes::meta::metrics))
        .route("/livez", get(routes::meta::livez))
        .route("/readyz", get(routes::meta::readyz))
        .fallback(fallback)
        .layer(middleware::from_fn(method_not_allowed))
        .with_state(state)
}

/// Installs the tracing subscriber (text or JSON).
pub fn init_tracing(s: &Settings) {
    use tracing_subscriber::EnvFilter;
    let filter =
        EnvFilter::try_from_default_env().unwrap_or_else(|_| EnvFilter::new(&s.log_filter));
    let b = tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_writer(std::io::stderr)
        .with_ansi(std::io::IsTerminal::is_terminal(&std::io::stderr()));
    let _ = if s.log_format == "json" {
        b.json().try_init()
    } else {
        b.try_init()
    };
}

/// Resolves on SIGTERM or Ctrl-C.
pub async fn shutdown_signal() {
    let ctrl_c = async {
        let _ = tokio::signal::ctrl_c().await;
    };
    #[cfg(unix)]
    let term = async {
        match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            Ok(mut s) => {
                s.recv().await;
            }
            Err(_) => std::future::pending::<()>().await,
        }
    };
    #[cfg(not(unix))]
    let term = std::future::pending::<()>();
    tokio::select! { _ = ctrl_c => {}, _ = term => {} }
}

/// Serves the API on `listener` (and [`admin_app`] on `admin`, if given) until `stop` resolves, then
/// drains: new submits get 503, event streams end, running jobs get `shutdown_grace_s` to finish
/// before they are cancelled.
pub async fn serve(
    state: AppState,
    listener: tokio::net::TcpListener,
    admin: Option<tokio::net::TcpListener>,
    stop: impl std::future::Future<Output = ()> + Send + 'static,
) -> std::io::Result<()> {
    let jobs = state.jobs.clone();
    let admin = admin.map(|l| {
        let router = admin_app(state.clone());
        tokio::spawn(async move { axum::serve(l, router).await })
    });
    let tasks = jobs.start();
    let (drained_tx, drained_rx) = tokio::sync::oneshot::channel::<()>();
    let grace = Duration::from_secs_f64(jobs.settings().shutdown_grace_s);
    let j2 = jobs.clone();
    let shutdown = async move {
        stop.await;
        tracing::info!("shutdown requested: draining");
        j2.drain(grace).await;
        let _ = drained_tx.send(());
    };
    let server = axum::serve(
        listener,
        app(state).into_make_service_with_connect_info::<std::net::SocketAddr>(),
    )
    .with_graceful_shutdown(shutdown);
    // Connections still open 10 s after draining finished are dropped.
    let res = tokio::select! {
        r = server => r,
        _ = async { let _ = drained_rx.await; tokio::time::sleep(Duration::from_secs(10)).await } => Ok(()),
    };
    for t in tasks {
        t.abort();
    }
    if let Some(a) = admin {
        a.abort();
    }
    tracing::info!("stopped");
    res
}
