//! One integration-test binary: starts the real app on 127.0.0.1:0 and talks HTTP to it.

mod airspace;
mod auth;
mod bounds;
mod cli;
mod corridor;
mod coverage;
mod coverage_keepoff;
mod durability;
mod errors;
mod events;
mod exports;
mod exports_scene;
mod helpers;
#[path = "../common/http_client.rs"]
mod http_client;
mod inputs;
mod job_list;
mod jobs;
mod kmz;
mod multirotor;
mod planning;
mod prescription;
mod replica_terrains;
mod replicas;
mod scaleout;
#[path = "../common/scratch_db.rs"]
mod scratch_db;
#[path = "../common/server.rs"]
mod server;
#[path = "../common/service.rs"]
mod service;
mod sorties;
mod spraying;
#[path = "../common/sse.rs"]
mod sse;
mod survey;
mod terrains;
