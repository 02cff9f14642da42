//! `uavplan`: run the planning service, plan from the command line, list algorithms.
//!
//! - `uavplan serve [--bind ADDR] [--config FILE]` — the HTTP service (default 127.0.0.1:8080)
//! - `uavplan plan SCENARIO.json [...]` — plan and print (or `--json`)
//! - `uavplan algorithms` — the algorithms and their parameters
//! - `uavplan openapi` — the OpenAPI document; `uavplan healthcheck [ADDR]` — probe /livez
//! - `uavplan keygen --tenant NAME` — a new API key and its config entry (SHA-256 only)

use clap::{Parser, Subcommand};
use uavplan::cli::{emit, Failure};

#[derive(Parser)]
#[command(
    name = "uavplan",
    version,
    about = "3D UAV path planning over terrain (HMSDBO and baselines)"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Plan a scenario file and print the result.
    Plan(uavplan::cli::PlanArgs),
    /// List the algorithms and their parameters.
    Algorithms,
    /// DEM files: `uavplan terrain info FILE` prints what the service would store for it.
    Terrain {
        #[command(subcommand)]
        command: TerrainCommand,
    },
    /// Run the HTTP service.
    Serve(ServeFlags),
    /// Print the OpenAPI document (what openapi/openapi.json holds).
    Openapi,
    /// Make a new API key for a tenant: prints the key (give it to the client) and the config entry
    /// holding only its SHA-256 (put that in the server's config).
    Keygen {
        /// Tenant the key stands for (1-64 characters of A-Z a-z 0-9 . _ -).
        #[arg(long)]
        tenant: String,
    },
    /// Reproduce the paper's experiments (Tables 6–7, §5.3, §5.4): CSVs, figures and a report.
    Experiment(uavplan::experiment::ExperimentArgs),
    /// Measure speed and quality on the bundled scenarios; prints docs/benchmarks.md.
    Bench {
        /// Seeds per scenario and algorithm (default 20 for `paper`, 3 for `robust`).
        #[arg(long)]
        seeds: Option<u64>,
        /// Only the speed table.
        #[arg(long)]
        speed_only: bool,
        /// Instead: the real-terrain benchmarks on this DEM file (upload + parse, a plan over it).
        #[arg(long)]
        dem: Option<std::path::PathBuf>,
        /// Repetitions of each `--dem` measurement.
        #[arg(long, default_value_t = 5, requires = "dem")]
        runs: usize,
        /// `paper`: the bundled paper scenarios (docs/benchmarks.md's main tables); `robust`: the
        /// generated family against its stored references; `airspace`: a no-fly zone across the
        /// best route of each paper scenario against its stored reference, and replan latency;
        /// `coverage`: coverage missions on 24 generated fields (issue #15); `spraying`: spraying
        /// jobs (constant rate and a 3-zone prescription) on those fields and a 50 ha one (issue #23);
        /// `survey`: mapping surveys of those fields with a 20 MP camera at 2 cm/px (issue #26);
        /// `zones`: the 352 ha L-field without and with six no-fly cylinders (issue #25).
        #[arg(long, value_parser = ["paper", "robust", "airspace", "coverage", "spraying", "survey", "zones"], default_value = "paper")]
        suite: String,
        /// With `--suite robust` or `airspace`: compute the missing references (resumable) instead
        /// of measuring.
        #[arg(long)]
        reference: bool,
        /// With `--suite robust` or `airspace`: the references file (default
        /// docs/results-robust/reference.jsonl, docs/results-airspace/reference.jsonl).
        #[arg(long)]
        references: Option<std::path::PathBuf>,
        /// With `--suite robust`: which halves to measure (or, with `--reference`, to compute).
        #[arg(long, value_enum, default_value_t = uavplan::bench::robust::Halves::All)]
        half: uavplan::bench::robust::Halves,
    },
    /// Exit 0 when the service at ADDR answers /livez (for container health checks).
    Healthcheck {
        /// Address of the service; without it, UAVPLAN_BIND (what `serve` listens on, an
        /// unspecified IP such as 0.0.0.0 probed on loopback), else 127.0.0.1:8080.
        #[arg(env = "UAVPLAN_BIND", default_value = "127.0.0.1:8080")]
        addr: String,
    },
}

#[derive(Subcommand)]
enum TerrainCommand {
    /// The metadata of a DEM file (GeoTIFF or Esri ASCII grid) as JSON.
    Info {
        /// The DEM file.
        file: std::path::PathBuf,
        /// CRS of an Esri ASCII grid (`EPSG:NNNN`); without it the grid is local.
        #[arg(long)]
        crs: Option<String>,
    },
}

/// Command-line overrides of `serve`.
#[derive(clap::Args)]
struct ServeFlags {
    /// Listen address (overrides config and UAVPLAN_BIND).
    #[arg(long)]
    bind: Option<String>,
    /// TOML settings file (see config/default.toml); also UAVPLAN_CONFIG.
    #[arg(long, env = "UAVPLAN_CONFIG")]
    config: Option<std::path::PathBuf>,
    /// Jobs running at once (overrides config).
    #[arg(long)]
    workers: Option<usize>,
    /// Directory of the job store (overrides config and UAVPLAN_DATA_DIR).
    #[arg(long)]
    data_dir: Option<String>,
    /// Job store: sqlite, memory or postgres (overrides config and UAVPLAN_STORE).
    #[arg(long)]
    store: Option<String>,
    /// PostgreSQL URL for --store postgres (overrides config and UAVPLAN_DATABASE_URL).
    #[arg(long)]
    database_url: Option<String>,
}

fn serve(f: ServeFlags) -> Result<(), String> {
    let ServeFlags {
        bind,
        config,
        workers,
        data_dir,
        store,
        database_url,
    } = f;
    let mut s = uavplan::api::config::Settings::load(config.as_deref())?;
    if let Some(b) = bind {
        s.bind = b;
    }
    if let Some(w) = workers {
        s.workers = w;
    }
    if let Some(d) = data_dir {
        s.data_dir = d;
    }
    if let Some(v) = store {
        s.store = v;
    }
    if let Some(u) = database_url {
        s.database_url = u;
    }
    s.validate()?;
    uavplan::api::init_tracing(&s);
    let rt = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .map_err(|e| e.to_string())?;
    let served = rt.block_on(async move {
        let listener = tokio::net::TcpListener::bind(&s.bind).await.map_err(|e| format!("cannot listen on {}: {e}", s.bind))?;
        tracing::info!(addr = %listener.local_addr().map_err(|e| e.to_string())?, workers = s.worker_count(), "uavplan listening");
        let admin = if s.admin_bind.is_empty() {
            None
        } else {
            let a = tokio::net::TcpListener::bind(&s.admin_bind).await.map_err(|e| format!("cannot listen on admin_bind = {}: {e}", s.admin_bind))?;
            tracing::info!(addr = %a.local_addr().map_err(|e| e.to_string())?, "admin endpoints (/metrics, /livez, /readyz) listening");
            Some(a)
        };
        let state = uavplan::api::AppState::build(s).await?;
        uavplan::api::serve(state, listener, admin, uavplan::api::shutdown_signal()).await.map_err(|e| e.to_string())
    });
    // The jobs were drained (finished, or cancelled and given back to the queue); what may still
    // run on the blocking pool (an export of a large plan, a plot) has no one left to answer, so
    // the process does not wait for it.
    rt.shutdown_timeout(std::time::Duration::from_millis(500));
    served
}

/// GET /livez at `addr` over hyper's HTTP/1.1 client (the one the integration tests use), 3 s at most.
fn healthcheck(addr: &str) -> Result<(), String> {
    // A bind address such as 0.0.0.0:8080 (the container's) is probed on loopback.
    let addr = match addr.parse::<std::net::SocketAddr>() {
        Ok(a) if a.ip().is_unspecified() => {
            let lo: std::net::IpAddr = if a.is_ipv4() {
                std::net::Ipv4Addr::LOCALHOST.into()
            } else {
                std::net::Ipv6Addr::LOCALHOST.into()
            };
            std::net::SocketAddr::new(lo, a.port()).to_string()
        }
        _ => addr.to_string(),
    };
    let addr = addr.as_str();
    let rt = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .map_err(|e| e.to_string())?;
    let status = rt
        .block_on(async {
            tokio::time::timeout(std::time::Duration::from_secs(3), livez_status(addr)).await
        })
        .map_err(|_| format!("unhealthy: no answer from {addr} within 3 s"))??;
    if status == hyper::StatusCode::OK {
        Ok(())
    } else {
        Err(format!("unhealthy: /livez answered {status}"))
    }
}

async fn livez_status(addr: &str) -> Result<hyper::StatusCode, String> {
    let stream = tokio::net::TcpStream::connect(addr)
        .await
        .map_err(|e| format!("cannot connect to {addr}: {e}"))?;
    let io = hyper_util::rt::TokioIo::new(stream);
    let (mut sender, conn) = hyper::client::conn::http1::handshake(io)
        .await
        .map_err(|e| e.to_string())?;
    tokio::spawn(conn);
    let req = hyper::Request::get("/livez")
        .header(hyper::header::HOST, addr)
        .body(http_body_util::Empty::<hyper::body::Bytes>::new())
        .map_err(|e| e.to_string())?;
    let resp = sender.send_request(req).await.map_err(|e| e.to_string())?;
    Ok(resp.status())
}

/// `uavplan bench`: the paper suite, the robust suite, or the robust suite's references.
fn bench(
    suite: &str,
    seeds: Option<u64>,
    speed_only: bool,
    reference: bool,
    references: Option<&std::path::Path>,
    half: uavplan::bench::robust::Halves,
) -> Result<i32, Failure> {
    use uavplan::bench::{airspace, robust};
    let references = references.unwrap_or(std::path::Path::new(match suite {
        "airspace" => "docs/results-airspace/reference.jsonl",
        _ => "docs/results-robust/reference.jsonl",
    }));
    match (suite, reference) {
        ("airspace", true) => {
            let n = airspace::extend_references(references)?;
            emit(&format!(
                "{n} references computed into {}\n",
                references.display()
            ))?;
        }
        ("airspace", false) => emit(&airspace::run(references, seeds.unwrap_or(20))?)?,
        ("robust", true) => {
            let n = robust::extend_references(references, robust::FAMILY, half)?;
            emit(&format!(
                "{n} references computed into {}\n",
                references.display()
            ))?;
        }
        ("robust", false) => emit(&robust::run(references, seeds.unwrap_or(3), half)?)?,
        ("coverage", _) => emit(&uavplan::bench::coverage::run())?,
        ("spraying", _) => emit(&uavplan::bench::spraying::run())?,
        ("survey", _) => emit(&uavplan::bench::survey::run())?,
        ("zones", _) => emit(&uavplan::bench::zones::run())?,
        _ => emit(&uavplan::bench::run(seeds.unwrap_or(20), speed_only))?,
    }
    Ok(0)
}

/// Runs one subcommand; `Ok` holds the exit code.
fn run(command: Command) -> Result<i32, Failure> {
    match command {
        Command::Plan(a) => uavplan::cli::plan_command(&a),
        Command::Algorithms => uavplan::cli::algorithms_command().map(|()| 0),
        Command::Terrain {
            command: TerrainCommand::Info { file, crs },
        } => uavplan::cli::terrain_info(&file, crs.as_deref()),
        Command::Bench {
            dem: Some(file),
            runs,
            ..
        } => emit(&uavplan::bench::dem::run(&file, runs)?).map(|()| 0),
        Command::Bench {
            seeds,
            speed_only,
            suite,
            reference,
            references,
            half,
            ..
        } => bench(
            &suite,
            seeds,
            speed_only,
            reference,
            references.as_deref(),
            half,
        ),
        Command::Experiment(a) => uavplan::experiment::run(&a)
            .map(|()| 0)
            .map_err(Failure::Error),
        Command::Keygen { tenant } => keygen(&tenant),
        Command::Openapi => emit(&uavplan::api::openapi::document()).map(|()| 0),
        Command::Serve(flags) => serve(flags).map(|()| 0).map_err(Failure::Error),
        Command::Healthcheck { addr } => healthcheck(&addr).map(|()| 0).map_err(Failure::Error),
    }
}

fn keygen(tenant: &str) -> Result<i32, Failure> {
    if !uavplan::api::auth::valid_tenant(tenant) {
        return Err(Failure::Error(
            "--tenant must be 1 to 64 characters of A-Z a-z 0-9 . _ -".into(),
        ));
    }
    let key = uavplan::api::auth::generate_key();
    emit(&format!(
        "# API key for tenant {tenant:?} (shown once; the server keeps only its SHA-256):\n# {key}\n[[api_keys]]\ntenant = {tenant:?}\nsha256 = {:?}\n",
        uavplan::api::auth::digest_hex(&key)
    ))?;
    Ok(0)
}

/// A binary built for x86-64-v3 (.cargo/config.toml) stops with a message naming the missing CPU
/// features and the portable build, instead of dying of an illegal instruction mid-request.
#[cfg(all(target_arch = "x86_64", target_feature = "avx2"))]
#[inline(never)]
fn require_cpu_features() {
    let missing: Vec<&str> = [
        ("avx2", std::is_x86_feature_detected!("avx2")),
        ("fma", std::is_x86_feature_detected!("fma")),
        ("bmi2", std::is_x86_feature_detected!("bmi2")),
        ("lzcnt", std::is_x86_feature_detected!("lzcnt")),
        ("movbe", std::is_x86_feature_detected!("movbe")),
        ("f16c", std::is_x86_feature_detected!("f16c")),
    ]
    .into_iter()
    .filter_map(|(name, present)| (!present).then_some(name))
    .collect();
    if !missing.is_empty() {
        eprintln!(
            "error: this uavplan binary was built for x86-64-v3 and this CPU lacks {}; build a \
             portable one with RUSTFLAGS=\"-C target-cpu=x86-64\" cargo build --release --locked \
             (the same paths; planning takes about a third more time)",
            missing.join(", ")
        );
        std::process::exit(1);
    }
}

#[cfg(not(all(target_arch = "x86_64", target_feature = "avx2")))]
fn require_cpu_features() {}

fn main() {
    require_cpu_features();
    let cli = Cli::parse();
    // Usage errors exit 2 (clap's convention); failures of a command that ran exit 1.
    let usage = matches!(cli.command, Command::Plan(_) | Command::Keygen { .. });
    let code = match run(cli.command) {
        Ok(c) => c,
        Err(Failure::ClosedPipe) => 0,
        Err(Failure::Error(e)) => {
            eprintln!("error: {e}");
            if usage {
                2
            } else {
                1
            }
        }
    };
    std::process::exit(code);
}
