//! Thin handlers: extract → call [`super::jobs::Jobs`] or the core → map to a response.

pub mod events;
pub mod exports;
pub mod meta;
pub mod plans;
