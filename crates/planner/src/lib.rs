//! uavplan-planner: requests parsed into validated core types, and the planning pipeline.
//!
//! Owns the request/scenario JSON and its parsing ([`scenario`]: parse at the edge, every rejection
//! names its field with a JSON pointer and the limit) and the pipeline that turns a [`scenario::PlanSpec`]
//! into a verified plan ([`plan`]: route seeding → optimizer → polish → verified output; via points,
//! coverage missions and warm-started replans). [`plan`] is the only code that runs an optimizer on
//! a path problem.
//!
//! May use: `uavplan-core`, `uavplan-optim`, serde/serde_json and utoipa's schema derives. Never HTTP,
//! async runtimes, databases, file exports or plots: those are the layers above.
#![warn(missing_docs)]

pub mod plan;
pub mod scenario;
