//! uavplan: 3D path planning for agricultural UAVs over terrain, as an HTTP service and a CLI.
//!
//! This root package holds the service and the tools; the layers below it are crates, and their
//! arrows point down only (the compiler enforces it):
//! - `uavplan-optim` (crates/optim): the optimizers and the one driver loop; knows nothing of terrain,
//!   paths or cost;
//! - `uavplan-core` (crates/core): terrain and DEM reading, paths, cost, verification, energy, airspace
//!   and coverage geometry; no HTTP, no tokio, no database;
//! - `uavplan-planner` (crates/planner): request parsing into core types, and the planning pipeline;
//! - `uavplan-outputs` (crates/outputs): mission files, GeoJSON/KML and plots;
//! - here: [`api`] (the HTTP service on axum, its job stores and terrain stores; its job worker is the
//!   only caller of the pipeline in the service), [`cli`], [`bench`] and [`experiment`] (the
//!   `uavplan` binary's subcommands).
#![warn(missing_docs)]

pub mod api;
pub mod bench;
pub mod cli;
pub mod experiment;
