//! The one API error type, rendered as RFC 9457 `application/problem+json`. The `request_id` member is
//! added by the request-id middleware ([`super::add_request_id`]) so that every problem carries it.

use axum::http::{header, HeaderValue, StatusCode};
use axum::response::{IntoResponse, Response};
use serde::Serialize;
use uavplan_core::invalid::FieldError;
use utoipa::ToSchema;

/// An RFC 9457 problem document.
#[derive(Clone, Debug, Serialize, ToSchema)]
pub struct Problem {
    /// Problem type URI.
    #[serde(rename = "type")]
    pub kind: String,
    /// Short summary of the problem type.
    pub title: String,
    /// HTTP status.
    pub status: u16,
    /// What went wrong in this occurrence.
    pub detail: String,
    /// Stable machine-readable code.
    pub code: &'static str,
    /// The request id (`x-request-id`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub request_id: Option<String>,
    /// Where the request body is wrong, as `{pointer, detail}`: every 4xx about the body (malformed,
    /// too large, wrong shape, invalid values, limits) has at least one.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub errors: Vec<FieldError>,
}

/// Every way a request can fail.
#[derive(Debug)]
pub enum ApiError {
    /// 400: the body is not JSON (the pointer says where parsing stopped).
    MalformedJson(FieldError),
    /// 415: wrong content type.
    UnsupportedMediaType(String),
    /// 413: body over the configured size.
    TooLarge(usize),
    /// 413: a terrain file over `max_terrain_bytes`.
    TerrainTooLarge(usize),
    /// 422: JSON of the wrong shape (missing or unknown member, wrong type), at a pointer.
    BadShape(FieldError),
    /// 422: values that fail validation.
    Invalid(Vec<FieldError>),
    /// 422: a configured limit was exceeded.
    LimitExceeded(Vec<FieldError>),
    /// 400: a query parameter that does not parse or is out of range, or a bad path or header.
    BadParameter(String),
    /// 422: an `Idempotency-Key` reused for a different request.
    IdempotencyKeyReused(String),
    /// 401: no API key, or not a valid one.
    Unauthorized(String),
    /// 404: no such job (never existed, evicted, or another tenant's).
    NotFound(String),
    /// 409: the job is in a state that does not allow this.
    Conflict(String),
    /// 409: a mission export of a plan that is not verified (`feasible: false`, or its simplified
    /// file does not verify); the detail says why and names `?allow_infeasible=true`.
    InfeasiblePlan(String),
    /// 405: a known route asked with a method it does not have; the `Allow` header lists those it has.
    MethodNotAllowed(String),
    /// 429: the client's submit rate is exceeded.
    RateLimited {
        /// What was exceeded.
        detail: String,
        /// Seconds for the Retry-After header.
        retry_after_s: u64,
    },
    /// 503: queue full or shutting down.
    Unavailable {
        /// What is unavailable.
        detail: String,
        /// Seconds for the Retry-After header.
        retry_after_s: u64,
    },
    /// 500: a bug; details are logged, not shown.
    Internal(String),
}

impl ApiError {
    fn parts(&self) -> (StatusCode, &'static str, &'static str) {
        match self {
            Self::MalformedJson(_) => (
                StatusCode::BAD_REQUEST,
                "malformed_json",
                "Request body is not valid JSON",
            ),
            Self::UnsupportedMediaType(_) => (
                StatusCode::UNSUPPORTED_MEDIA_TYPE,
                "unsupported_media_type",
                "Unsupported media type",
            ),
            Self::TooLarge(_) | Self::TerrainTooLarge(_) => (
                StatusCode::PAYLOAD_TOO_LARGE,
                "body_too_large",
                "Request body too large",
            ),
            Self::BadShape(_) => (
                StatusCode::UNPROCESSABLE_ENTITY,
                "invalid_request",
                "Request does not match the schema",
            ),
            Self::Invalid(_) => (
                StatusCode::UNPROCESSABLE_ENTITY,
                "invalid_request",
                "Request is invalid",
            ),
            Self::LimitExceeded(_) => (
                StatusCode::UNPROCESSABLE_ENTITY,
                "limit_exceeded",
                "Request exceeds a configured limit",
            ),
            Self::BadParameter(_) => (
                StatusCode::BAD_REQUEST,
                "bad_parameter",
                "Bad query parameter or header",
            ),
            Self::IdempotencyKeyReused(_) => (
                StatusCode::UNPROCESSABLE_ENTITY,
                "idempotency_key_reused",
                "Idempotency-Key reused for a different request",
            ),
            Self::Unauthorized(_) => (
                StatusCode::UNAUTHORIZED,
                "unauthorized",
                "API key missing or not valid",
            ),
            Self::NotFound(_) => (StatusCode::NOT_FOUND, "not_found", "Not found"),
            Self::Conflict(_) => (StatusCode::CONFLICT, "conflict", "Conflict"),
            Self::InfeasiblePlan(_) => (
                StatusCode::CONFLICT,
                "infeasible_plan",
                "The plan is not verified safe to fly",
            ),
            Self::MethodNotAllowed(_) => (
                StatusCode::METHOD_NOT_ALLOWED,
                "method_not_allowed",
                "Method not allowed",
            ),
            Self::RateLimited { .. } => (
                StatusCode::TOO_MANY_REQUESTS,
                "rate_limited",
                "Too many requests",
            ),
            Self::Unavailable { .. } => (
                StatusCode::SERVICE_UNAVAILABLE,
                "unavailable",
                "Service unavailable",
            ),
            Self::Internal(_) => (
                StatusCode::INTERNAL_SERVER_ERROR,
                "internal",
                "Internal error",
            ),
        }
    }

    /// The problem document.
    pub fn problem(&self) -> Problem {
        let (status, code, title) = self.parts();
        let (detail, errors) = match self {
            Self::Invalid(e) | Self::LimitExceeded(e) => (summary(e), e.clone()),
            Self::MalformedJson(e) | Self::BadShape(e) => {
                (summary(std::slice::from_ref(e)), vec![e.clone()])
            }
            Self::TooLarge(n) => {
                let e = FieldError::new(
                    "#",
                    format!("the request body exceeds the limit max_body_bytes = {n}"),
                );
                (e.detail.clone(), vec![e])
            }
            Self::TerrainTooLarge(n) => {
                let e = FieldError::new(
                    "#",
                    format!("the terrain file exceeds the limit max_terrain_bytes = {n}"),
                );
                (e.detail.clone(), vec![e])
            }
            Self::Internal(_) => (
                "something went wrong; the request id identifies it in the logs".into(),
                vec![],
            ),
            Self::UnsupportedMediaType(d)
            | Self::BadParameter(d)
            | Self::IdempotencyKeyReused(d)
            | Self::NotFound(d)
            | Self::Unauthorized(d)
            | Self::Conflict(d)
            | Self::InfeasiblePlan(d)
            | Self::MethodNotAllowed(d) => (d.clone(), vec![]),
            Self::Unavailable { detail, .. } | Self::RateLimited { detail, .. } => {
                (detail.clone(), vec![])
            }
        };
        Problem {
            kind: format!("https://uavplan.dev/problems/{}", code.replace('_', "-")),
            title: title.into(),
            status: status.as_u16(),
            detail,
            code,
            request_id: None,
            errors,
        }
    }
}

/// One line for `detail`: the one error (prefixed by its pointer unless that is the whole body), or
/// how many there are.
fn summary(errors: &[FieldError]) -> String {
    match errors {
        [e] if e.pointer == "#" => e.detail.clone(),
        [e] => format!("{}: {}", e.pointer, e.detail),
        _ => format!("{} fields failed validation", errors.len()),
    }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        if let Self::Internal(e) = &self {
            tracing::error!(error = %e, "internal error");
        }
        let p = self.problem();
        let status = StatusCode::from_u16(p.status).unwrap_or(StatusCode::INTERNAL_SERVER_ERROR);
        let body = serde_json::to_vec(&p).unwrap_or_default();
        let mut r = (status, body).into_response();
        r.headers_mut().insert(
            header::CONTENT_TYPE,
            HeaderValue::from_static("application/problem+json"),
        );
        if let Self::Unauthorized(_) = self {
            r.headers_mut().insert(
                header::WWW_AUTHENTICATE,
                HeaderValue::from_static("Bearer realm=\"uavplan\""),
            );
        }
        if let Self::Unavailable { retry_after_s, .. } | Self::RateLimited { retry_after_s, .. } =
            self
        {
            r.headers_mut()
                .insert(header::RETRY_AFTER, HeaderValue::from(retry_after_s));
        }
        r
    }
}
