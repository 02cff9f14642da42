//! Validation errors that name the offending field.

/// One invalid field: a JSON pointer into the request and what is wrong with it, naming the limit.
#[derive(Clone, Debug, PartialEq, serde::Serialize, utoipa::ToSchema)]
pub struct FieldError {
    /// JSON pointer (RFC 6901, fragment form), e.g. `#/mission/start/2`.
    pub pointer: String,
    /// What is wrong, with the value and the limit.
    pub detail: String,
}

impl FieldError {
    /// A field error.
    pub fn new(pointer: impl Into<String>, detail: impl Into<String>) -> Self {
        Self {
            pointer: pointer.into(),
            detail: detail.into(),
        }
    }
}
