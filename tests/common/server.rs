//! The real binary for the tests: `uavplan` as a command, `uavplan serve` on a free loopback port
//! (killed when dropped, so a failed assertion does not leave it running), a wait until it answers,
//! and the binary on a data directory of its own that can be killed or stopped and started again.
//! Shared by the `api` test binary and `tests/pg_restart.rs`.

#![allow(dead_code)] // each test binary uses its own part of it

use crate::http_client;
use crate::service::Service;
use std::ffi::OsStr;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

/// The binary under test, as a command to add arguments to.
pub fn uavplan() -> Command {
    Command::new(env!("CARGO_BIN_EXE_uavplan"))
}

/// A loopback port that is free now (the server binds it soon after).
pub fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

/// `uavplan serve` on 127.0.0.1:PORT; SIGKILLed and reaped when dropped. It derefs to the
/// [`Service`] it serves (`server.base`, `server.submit(…)`).
pub struct Server {
    pub child: Child,
    pub api: Service,
}

impl std::ops::Deref for Server {
    type Target = Service;
    fn deref(&self) -> &Service {
        &self.api
    }
}

impl Server {
    /// Starts `uavplan serve --bind 127.0.0.1:PORT ARGS` with warn-level logs, then the `env`
    /// variables (a later one wins), its output discarded. It does not wait: see [`Server::wait_for`].
    pub fn spawn<A: AsRef<OsStr>>(
        port: u16,
        args: impl IntoIterator<Item = A>,
        env: &[(&str, &str)],
    ) -> Server {
        let child = uavplan()
            .args(["serve", "--bind", &format!("127.0.0.1:{port}")])
            .args(args)
            .env("UAVPLAN_LOG_FILTER", "warn")
            .envs(env.iter().copied())
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("start the binary");
        Server {
            child,
            api: Service::at(format!("http://127.0.0.1:{port}")),
        }
    }

    /// Waits until GET `path` answers 200 (panics after `limit`).
    pub async fn wait_for(&self, path: &str, limit: Duration) {
        let (c, t) = (http_client::Client::new(), Instant::now());
        while status_of(c.get(format!("{}{path}", self.base))).await != 200 {
            assert!(
                t.elapsed() < limit,
                "{}{path} not 200 after {limit:?}",
                self.base
            );
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
    }

    /// SIGKILLs the process and reaps it.
    pub fn kill(&mut self) {
        self.child.kill().expect("SIGKILL");
        self.child.wait().expect("reap");
    }

    /// Sends SIGTERM and waits for the process to exit: its exit status.
    pub fn terminate(&mut self) -> ExitStatus {
        let ok = Command::new("kill")
            .args(["-TERM", &self.child.id().to_string()])
            .status()
            .expect("run kill");
        assert!(ok.success(), "kill -TERM {}", self.child.id());
        self.child.wait().expect("wait for the exit")
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// The status `req` gets, or 0 when there is no answer within 10 s.
pub async fn status_of(req: http_client::RequestBuilder) -> u16 {
    match tokio::time::timeout(Duration::from_secs(10), req.send()).await {
        Ok(Ok(r)) => r.status().as_u16(),
        _ => 0,
    }
}

/// A fresh directory under the system's temporary directory, removed with all it holds when
/// dropped (also when the test panics).
pub struct DataDir(PathBuf);

impl DataDir {
    /// `uavplan-WHAT-<uuid>`, created.
    pub fn new(what: &str) -> Self {
        let d = std::env::temp_dir().join(format!("uavplan-{what}-{}", uuid::Uuid::new_v4()));
        std::fs::create_dir_all(&d).expect("create a data directory");
        Self(d)
    }
    pub fn path(&self) -> &Path {
        &self.0
    }
}

impl Drop for DataDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// The binary with one worker and a 0.3 s shutdown grace on a data directory of its own (SQLite
/// store), with extra `UAVPLAN_…` settings; it can be killed or stopped and started again on the same
/// directory and port. It derefs to its [`Server`]; the directory goes when it is dropped.
pub struct OnDisk {
    // Declared first, so that the process is killed before its directory is removed.
    pub server: Server,
    pub dir: DataDir,
    port: u16,
    env: Vec<(String, String)>,
}

impl std::ops::Deref for OnDisk {
    type Target = Server;
    fn deref(&self) -> &Server {
        &self.server
    }
}

impl std::ops::DerefMut for OnDisk {
    fn deref_mut(&mut self) -> &mut Server {
        &mut self.server
    }
}

impl OnDisk {
    /// Starts it on a new directory and a free port with `env`, and waits for /livez.
    pub async fn start(env: &[(&str, &str)]) -> Self {
        let (dir, port) = (DataDir::new("on-disk"), free_port());
        let env: Vec<(String, String)> = [("UAVPLAN_SHUTDOWN_GRACE_S", "0.3")]
            .iter()
            .chain(env)
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect();
        let server = Self::spawn(&dir, port, &env).await;
        Self {
            server,
            dir,
            port,
            env,
        }
    }

    /// Starts it again on the same directory, port and settings (after [`Server::kill`] or
    /// [`Server::terminate`]), and waits for /livez.
    pub async fn restart(&mut self) {
        let _ = self.server.child.kill();
        let _ = self.server.child.wait();
        self.server = Self::spawn(&self.dir, self.port, &self.env).await;
    }

    async fn spawn(dir: &DataDir, port: u16, env: &[(String, String)]) -> Server {
        let env: Vec<(&str, &str)> = env.iter().map(|(k, v)| (k.as_str(), v.as_str())).collect();
        let args: [&OsStr; 4] = [
            "--workers".as_ref(),
            "1".as_ref(),
            "--data-dir".as_ref(),
            dir.path().as_os_str(),
        ];
        let s = Server::spawn(port, args, &env);
        s.wait_for("/livez", Duration::from_secs(30)).await;
        s
    }
}
