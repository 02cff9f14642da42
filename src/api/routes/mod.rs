//! Thin handlers: extract → call [`super::jobs::Jobs`] or the core → map to a response.

pub mod events;
pub mod exports;
pub mod meta;
pub mod plans;
pub mod terrains;

use crate::api::auth::Caller;
use crate::api::error::ApiError;
use crate::api::jobs::Job;
use crate::api::AppState;
use std::sync::Arc;

/// The caller's job `id`, or 404 (never submitted, evicted, or another tenant's: indistinguishable).
pub(crate) async fn find(st: &AppState, id: &str, caller: &Caller) -> Result<Arc<Job>, ApiError> {
    st.jobs.get(id, caller).await?.map(Arc::new).ok_or_else(|| {
        ApiError::NotFound(format!(
            "no job {id} (never submitted, or evicted after job_ttl_s = {} s)",
            st.jobs.settings().job_ttl_s
        ))
    })
}
