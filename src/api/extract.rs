//! Extractors whose every rejection is an [`ApiError`] problem (never axum's `text/plain`):
//! `ApiJson<T>` (accepts `application/json`, `+json` types and curl's default
//! `application/x-www-form-urlencoded`), `ApiQuery<T>` and `ApiPath<T>` (400 `bad_parameter`).

use super::error::ApiError;
use axum::extract::rejection::JsonRejection;
use axum::extract::{FromRequest, FromRequestParts, Request};
use axum::http::request::Parts;
use axum::http::{header, HeaderValue, StatusCode};

/// JSON body whose rejections are RFC 9457 problems.
pub struct ApiJson<T>(pub T);

impl<S, T> FromRequest<S> for ApiJson<T>
where
    axum::Json<T>: FromRequest<S, Rejection = JsonRejection>,
    S: Send + Sync,
{
    type Rejection = ApiError;

    async fn from_request(mut req: Request, state: &S) -> Result<Self, Self::Rejection> {
        // `curl -d @file.json` sends `application/x-www-form-urlencoded`; operators use exactly that,
        // so it is read as JSON. Any other non-JSON type is 415.
        let form = req.headers().get(header::CONTENT_TYPE).is_some_and(|v| {
            v.as_bytes()
                .starts_with(b"application/x-www-form-urlencoded")
        });
        if form {
            req.headers_mut().insert(
                header::CONTENT_TYPE,
                HeaderValue::from_static("application/json"),
            );
        }
        let limit = req.extensions().get::<BodyLimit>().map_or(0, |l| l.0);
        match axum::Json::<T>::from_request(req, state).await {
            Ok(axum::Json(v)) => Ok(Self(v)),
            Err(r) => Err(match &r {
                JsonRejection::MissingJsonContentType(_) => ApiError::UnsupportedMediaType(
                    "expected `Content-Type: application/json`".into(),
                ),
                JsonRejection::JsonSyntaxError(e) => ApiError::MalformedJson(e.body_text()),
                JsonRejection::JsonDataError(e) => ApiError::BadShape(e.body_text()),
                JsonRejection::BytesRejection(_) if r.status() == StatusCode::PAYLOAD_TOO_LARGE => {
                    ApiError::TooLarge(limit)
                }
                _ if r.status() == StatusCode::PAYLOAD_TOO_LARGE => ApiError::TooLarge(limit),
                _ => ApiError::MalformedJson(r.body_text()),
            }),
        }
    }
}

/// The configured body limit, put into request extensions so the rejection can name it.
#[derive(Clone, Copy, Debug)]
pub struct BodyLimit(pub usize);

/// Query string whose rejections are 400 problems naming the parameter.
pub struct ApiQuery<T>(pub T);

impl<S: Send + Sync, T: serde::de::DeserializeOwned> FromRequestParts<S> for ApiQuery<T> {
    type Rejection = ApiError;
    async fn from_request_parts(parts: &mut Parts, state: &S) -> Result<Self, Self::Rejection> {
        axum::extract::Query::<T>::from_request_parts(parts, state)
            .await
            .map(|q| Self(q.0))
            .map_err(|r| ApiError::BadParameter(r.body_text()))
    }
}

/// Path parameters whose rejections are 400 problems.
pub struct ApiPath<T>(pub T);

impl<S: Send + Sync, T: serde::de::DeserializeOwned + Send> FromRequestParts<S> for ApiPath<T> {
    type Rejection = ApiError;
    async fn from_request_parts(parts: &mut Parts, state: &S) -> Result<Self, Self::Rejection> {
        axum::extract::Path::<T>::from_request_parts(parts, state)
            .await
            .map(|p| Self(p.0))
            .map_err(|r| ApiError::BadParameter(r.body_text()))
    }
}
