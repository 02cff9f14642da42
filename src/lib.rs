//! uavplan: 3D path planning for agricultural UAVs over terrain.
//!
//! Layers (imports only point down):
//! - numeric core: [`geom`], [`terrain`], [`path`], [`cost`], [`energy`], [`verify`], [`optim`],
//!   [`functions`]: no HTTP, no tokio; [`dem`] reads DEM files (GeoTIFF, Esri ASCII) and their CRSs
//!   into what [`terrain::Raster`] needs;
//! - [`scenario`]: the request/scenario JSON and its parsing into validated core types;
//! - [`plan`]: the planning pipeline (route seeding → optimizer → polish → verified output), the only
//!   code that runs an optimizer on a path problem;
//! - [`api`]: the HTTP service (axum), whose job worker is the only caller of [`plan`] in the service.
//!
//! Glossary: *iteration*, *evaluation* (one cost call), *cost* (lower is better), *candidate*
//! (decision vector), *control point* (spline vertex), *waypoint* (vertex of the returned polyline).
#![warn(missing_docs)]

pub mod airspace;
pub mod api;
pub mod bench;
pub mod cli;
pub mod cost;
pub mod cost_segments;
pub mod coverage;
pub mod dem;
pub mod energy;
pub mod experiment;
pub mod export;
pub mod functions;
pub mod geo;
pub mod geom;
pub mod invalid;
pub mod mission;
pub mod optim;
pub mod path;
pub mod plan;
pub mod plot;
pub mod scenario;
pub mod terrain;
pub mod verify;
pub mod via;
