//! One file per algorithm. These files may import only `crate::{ops, params, Ctx, Optimizer, ...}`,
//! never terrain, path or cost.

pub mod acgwo;
pub mod coa;
pub mod dbo;
pub mod hhwoa;
pub mod woa;
