//! uavplan-outputs: what a finished plan becomes for the people and machines that use it.
//!
//! Owns the exports ([`export`]: QGroundControl `.plan`, `QGC WPL 110` `.waypoints`, GeoJSON, KML,
//! the geofence offset that stays inside a zone, the 3D scene, one mission per sortie and their zip)
//! and the SVG plots ([`plot`]: top view, profile, convergence).
//!
//! May use: `uavplan-planner` (its results), `uavplan-core`, serde_json, plotters and zip. Never HTTP,
//! async runtimes or databases: the service above decides how a file is served.
#![warn(missing_docs)]

pub mod export;
pub mod plot;
