//! uavplan-core: the numeric core of uavplan.
//!
//! Owns geometry ([`geom`]), geographic frames ([`geo`]), terrain models and DEM reading
//! ([`terrain`], [`dem`]: GeoTIFF, Esri ASCII grids and their CRSs), clamped B-spline paths
//! ([`path`]), the paper's cost ([`cost`], [`cost_segments`]), the exact verification of a waypoint
//! polyline ([`verify`]), the energy models of both vehicle kinds ([`energy`]), airspace and
//! coverage geometry ([`airspace`], [`coverage`]; [`crossings`], the segment grid that ring
//! validation and the fence offset share), and the validated mission and via-point rules
//! ([`mission`], [`via`], [`invalid`]).
//!
//! May use: `uavplan-optim` (the [`cost`] is an `Objective`), nalgebra, serde, thiserror, utoipa's
//! schema derives, and the file-format crates DEM reading needs (tiff, weezl, proj4rs, sha2).
//! Never HTTP, async runtimes or databases: no axum, tower, tokio, rusqlite or postgres here.
//!
//! Glossary: *iteration*, *evaluation* (one cost call), *cost* (lower is better), *candidate*
//! (decision vector), *control point* (spline vertex), *waypoint* (vertex of the returned polyline).
#![warn(missing_docs)]

pub mod airspace;
pub mod cost;
pub mod cost_segments;
pub mod coverage;
pub mod crossings;
pub mod dem;
pub mod energy;
pub mod geo;
pub mod geom;
pub mod invalid;
pub mod mission;
pub mod path;
pub mod terrain;
pub mod verify;
pub mod via;
