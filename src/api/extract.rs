//! Extractors whose every rejection is an [`ApiError`] problem (never axum's `text/plain`):
//! `ApiJson<T>` (accepts `application/json`, `+json` types and curl's default
//! `application/x-www-form-urlencoded`), `ApiQuery<T>` and `ApiPath<T>` (400 `bad_parameter`).

use super::error::ApiError;
use super::schema_error::{parse_body, parse_query};
use axum::body::Bytes;
use axum::extract::{FromRequest, FromRequestParts, Request};
use axum::http::request::Parts;
use axum::http::{header, HeaderMap, StatusCode};
use serde::de::DeserializeOwned;
use uavplan_core::invalid::FieldError;

/// JSON body whose rejections are RFC 9457 problems with a `{pointer, detail}` (see
/// [`super::schema_error`]).
pub struct ApiJson<T>(pub T);

impl<S: Send + Sync, T: DeserializeOwned> FromRequest<S> for ApiJson<T> {
    type Rejection = ApiError;

    async fn from_request(req: Request, state: &S) -> Result<Self, Self::Rejection> {
        if !json_like(req.headers()) {
            return Err(ApiError::UnsupportedMediaType(
                "expected `Content-Type: application/json`".into(),
            ));
        }
        let limit = req.extensions().get::<BodyLimit>().map_or(0, |l| l.0);
        let bytes = Bytes::from_request(req, state).await.map_err(|r| {
            if r.status() == StatusCode::PAYLOAD_TOO_LARGE {
                ApiError::TooLarge(limit)
            } else {
                let why = format!("the request body could not be read: {}", r.body_text());
                ApiError::MalformedJson(FieldError::new("#", why))
            }
        })?;
        parse_body(&bytes).map(Self)
    }
}

/// `application/json`, any `application/…+json`, or `application/x-www-form-urlencoded`: `curl -d
/// @file.json` sends the last one and operators use exactly that, so it is read as JSON. Any other
/// type, or none, is 415.
fn json_like(headers: &HeaderMap) -> bool {
    let Some(v) = headers
        .get(header::CONTENT_TYPE)
        .and_then(|v| v.to_str().ok())
    else {
        return false;
    };
    let essence = v
        .split(';')
        .next()
        .unwrap_or("")
        .trim()
        .to_ascii_lowercase();
    essence == "application/json"
        || essence == "application/x-www-form-urlencoded"
        || (essence.starts_with("application/") && essence.ends_with("+json"))
}

/// The configured body limit, put into request extensions so the rejection can name it.
#[derive(Clone, Copy, Debug)]
pub struct BodyLimit(pub usize);

/// Query string whose rejections are 400 `bad_parameter` problems naming the parameter. Handlers
/// answer the same for a value out of range, so that one rule holds for every query parameter.
pub struct ApiQuery<T>(pub T);

impl<S: Send + Sync, T: DeserializeOwned> FromRequestParts<S> for ApiQuery<T> {
    type Rejection = ApiError;
    async fn from_request_parts(parts: &mut Parts, _: &S) -> Result<Self, Self::Rejection> {
        parse_query(parts.uri.query().unwrap_or_default()).map(Self)
    }
}

/// The query of a `/v1` route that takes no parameters: any parameter is a 400 `bad_parameter`
/// naming it, the rule every other route's query follows (docs/api.md).
#[derive(Debug, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NoQuery {}

/// Path parameters whose rejections are 400 problems.
pub struct ApiPath<T>(pub T);

impl<S: Send + Sync, T: DeserializeOwned + Send> FromRequestParts<S> for ApiPath<T> {
    type Rejection = ApiError;
    async fn from_request_parts(parts: &mut Parts, state: &S) -> Result<Self, Self::Rejection> {
        axum::extract::Path::<T>::from_request_parts(parts, state)
            .await
            .map(|p| Self(p.0))
            .map_err(|r| ApiError::BadParameter(r.body_text()))
    }
}
