//! The CLI on the real binary: a reader that closes the pipe early ends a command quietly;
//! `healthcheck` tells a live service from a dead or failing one; DEM files through `terrain info`
//! and `plan --terrain`.

use crate::server::uavplan;
use std::io::Read;
use std::process::Stdio;

/// Runs `uavplan ARGS`, reads `keep` bytes of its stdout, closes the pipe and waits for the exit.
fn run_and_close_pipe(args: &[&str], keep: usize) -> (std::process::ExitStatus, String, Vec<u8>) {
    let mut child = uavplan()
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn uavplan");
    let mut head = vec![0u8; keep];
    let mut stdout = child.stdout.take().expect("stdout");
    stdout.read_exact(&mut head).expect("the first bytes");
    drop(stdout);
    let out = child.wait_with_output().expect("wait");
    (
        out.status,
        String::from_utf8_lossy(&out.stderr).into(),
        head,
    )
}

#[test]
fn openapi_piped_into_head_exits_zero_without_a_panic() {
    // The document is larger than a pipe's buffer, so the command is still writing when the
    // reader goes away.
    let (status, stderr, head) = run_and_close_pipe(&["openapi"], 50);
    assert!(head.starts_with(b"{"), "{head:?}");
    assert_eq!(status.code(), Some(0), "stderr: {stderr}");
    assert!(stderr.is_empty(), "stderr: {stderr}");
}

#[test]
fn plan_json_piped_into_head_exits_zero_without_a_panic() {
    let args = [
        "plan",
        "examples/scenarios/paper-s1.json",
        "--json",
        "--runs",
        "40",
        "--iterations",
        "5",
        "--population",
        "10",
    ];
    let (status, stderr, _) = run_and_close_pipe(&args, 50);
    assert_eq!(status.code(), Some(0), "stderr: {stderr}");
    assert!(!stderr.contains("panicked"), "stderr: {stderr}");
}

#[test]
fn plan_without_a_terminal_draws_no_progress_bar() {
    let out = uavplan()
        .args([
            "plan",
            "examples/scenarios/paper-s1.json",
            "--iterations",
            "20",
        ])
        .output()
        .expect("run uavplan");
    assert!(out.status.success());
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("feasible"), "{text}");
}

#[test]
fn a_missing_scenario_file_is_an_error_naming_it() {
    let out = uavplan()
        .args(["plan", "examples/scenarios/no-such-file.json"])
        .output()
        .expect("run uavplan");
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("no-such-file.json"), "{err}");
}

/// `uavplan healthcheck ADDR` run to its end (off the runtime's threads): exit code and stderr.
async fn healthcheck(addr: &str) -> (Option<i32>, String) {
    let addr = addr.to_string();
    let out = tokio::task::spawn_blocking(move || uavplan().args(["healthcheck", &addr]).output())
        .await
        .expect("join")
        .expect("run uavplan healthcheck");
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

#[tokio::test]
async fn healthcheck_exits_zero_against_a_live_service_and_fails_when_nothing_listens() {
    let app = crate::helpers::spawn().await;
    let addr = app.base.trim_start_matches("http://").to_string();
    assert_eq!(healthcheck(&addr).await, (Some(0), String::new()));
    app.shutdown().await.unwrap();
    let (code, stderr) = healthcheck(&addr).await;
    assert_ne!(code, Some(0), "nothing listens on {addr} any more");
    assert!(stderr.contains("cannot connect"), "{stderr}");
}

#[tokio::test]
async fn healthcheck_fails_naming_the_status_when_livez_is_not_200() {
    use tokio::io::{AsyncReadExt, AsyncWriteExt};
    // A server that answers every request with 503, written by hand so the check sees a real
    // HTTP/1.1 response that is not the service's.
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
    let addr = listener.local_addr().unwrap().to_string();
    tokio::spawn(async move {
        let (mut s, _) = listener.accept().await.unwrap();
        let mut buf = [0u8; 1024];
        let _ = s.read(&mut buf).await;
        let _ = s
            .write_all(b"HTTP/1.1 503 Service Unavailable\r\ncontent-length: 0\r\n\r\n")
            .await;
    });
    let (code, stderr) = healthcheck(&addr).await;
    assert_ne!(code, Some(0));
    assert!(stderr.contains("503"), "{stderr}");
}

/// A 30 × 30 Esri ASCII grid at 10 m (a hill), for `--crs EPSG:32632`, written to a fresh file.
fn dem_file() -> std::path::PathBuf {
    let n = 30;
    let mut text =
        format!("ncols {n}\nnrows {n}\nxllcorner 462000\nyllcorner 5205000\ncellsize 10\n");
    for r in 0..n {
        let row: Vec<String> = (0..n)
            .map(|c| {
                let (x, y) = (c as f64 - 15.0, r as f64 - 15.0);
                format!("{:.2}", 500.0 + 60.0 * (-(x * x + y * y) / 40.0).exp())
            })
            .collect();
        text.push_str(&row.join(" "));
        text.push('\n');
    }
    let dir = std::env::temp_dir().join(format!("uavplan-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("hill.asc");
    std::fs::write(&path, text).unwrap();
    path
}

/// Runs `uavplan ARGS`, asserts success, and parses its stdout as JSON.
fn json_of(args: &[&std::ffi::OsStr]) -> serde_json::Value {
    let out = uavplan().args(args).output().expect("run uavplan");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    serde_json::from_slice(&out.stdout).expect("JSON on stdout")
}

#[test]
fn terrain_info_describes_a_dem_file_and_plan_terrain_plans_lat_lon_points_over_it() {
    let dem = dem_file();
    let meta = json_of(&[
        "terrain".as_ref(),
        "info".as_ref(),
        dem.as_os_str(),
        "--crs".as_ref(),
        "EPSG:32632".as_ref(),
    ]);
    assert_eq!(
        (meta["rows"].as_u64(), meta["cols"].as_u64()),
        (Some(30), Some(30))
    );
    assert_eq!(meta["crs"], "EPSG:32632");
    assert_eq!(meta["id"].as_str().map(str::len), Some(64));
    let b: Vec<f64> = serde_json::from_value(meta["bounds_wgs84"].clone()).unwrap();
    let at = |fx: f64, fy: f64, agl: f64| serde_json::json!({"lon": b[0] + fx * (b[2] - b[0]), "lat": b[1] + fy * (b[3] - b[1]), "agl_m": agl});
    let req = serde_json::json!({"terrain": {"kind": "stored", "id": "the file given with --terrain"},
        "mission": {"start": at(0.25, 0.25, 20.0), "goal": at(0.75, 0.7, 25.0), "min_clearance_m": 10},
        "planner": {"iterations": 40, "population": 16}});
    let scenario = dem.with_file_name("plan.json");
    std::fs::write(&scenario, req.to_string()).unwrap();
    let r = json_of(&[
        "plan".as_ref(),
        scenario.as_os_str(),
        "--terrain".as_ref(),
        dem.as_os_str(),
        "--crs".as_ref(),
        "EPSG:32632".as_ref(),
        "--json".as_ref(),
    ]);
    assert_eq!(r["feasible"], true, "{r}");
    let wgs = r["waypoints_wgs84"].as_array().unwrap();
    assert_eq!(wgs.len(), r["waypoints"].as_array().unwrap().len());
    assert_eq!(r["frame"]["crs"]["zone"], 32);
    // the start is 20 m above the hill's ground, which is at least 500 m
    assert!(wgs[0][2].as_f64().unwrap() > 520.0, "{}", wgs[0]);
    std::fs::remove_dir_all(dem.parent().unwrap()).ok();
}
