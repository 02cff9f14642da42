//! The real binary for the tests: `uavplan` as a command, `uavplan serve` on a free loopback port
//! (killed when dropped, so a failed assertion does not leave it running), and a wait until it
//! answers. Shared by the `api` test binary and `tests/pg_restart.rs`.

#![allow(dead_code)] // each test binary uses its own part of it

use crate::http_client;
use std::ffi::OsStr;
use std::process::{Child, Command, Stdio};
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

/// `uavplan serve` on 127.0.0.1:PORT; SIGKILLed and reaped when dropped.
pub struct Server {
    pub child: Child,
    pub base: String,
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
            base: format!("http://127.0.0.1:{port}"),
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
