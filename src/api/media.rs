//! Files as bytes on request: `Accept: application/octet-stream` on a download whose own type is
//! one a generic client may not know (KML, KMZ, SVG, zip) answers the same bytes typed
//! `application/octet-stream`. The spec lists that type second for those responses
//! ([`super::openapi`]), so a generator that only reads JSON, text and bytes (openapi-python-client)
//! keeps them without any configuration.

use axum::extract::Request;
use axum::http::{header, HeaderValue};
use axum::middleware::Next;
use axum::response::Response;

/// The download types that also come as `application/octet-stream`.
pub const FILE_TYPES: [&str; 4] = [
    "application/vnd.google-earth.kml+xml",
    "application/vnd.google-earth.kmz",
    "image/svg+xml",
    "application/zip",
];

/// The generic type.
pub const BYTES: &str = "application/octet-stream";

/// Whether `accept` asks for bytes and not for `native` itself.
fn wants_bytes(accept: &str, native: &str) -> bool {
    let types: Vec<&str> = (accept.split(','))
        .map(|m| m.split(';').next().unwrap_or("").trim())
        .collect();
    types.iter().any(|t| t.eq_ignore_ascii_case(BYTES))
        && !types.iter().any(|t| t.eq_ignore_ascii_case(native))
}

/// The middleware.
pub async fn bytes_on_request(req: Request, next: Next) -> Response {
    let accept = (req.headers().get(header::ACCEPT))
        .and_then(|v| v.to_str().ok())
        .map(str::to_string);
    let mut res = next.run(req).await;
    let Some(accept) = accept else { return res };
    let native = (res.headers().get(header::CONTENT_TYPE))
        .and_then(|v| v.to_str().ok())
        .and_then(|t| FILE_TYPES.into_iter().find(|f| t.starts_with(f)));
    if let Some(native) = native {
        if res.status().is_success() && wants_bytes(&accept, native) {
            res.headers_mut()
                .insert(header::CONTENT_TYPE, HeaderValue::from_static(BYTES));
        }
    }
    res
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bytes_are_given_when_asked_for_and_the_files_own_type_is_not() {
        let kml = FILE_TYPES[0];
        assert!(wants_bytes("application/octet-stream", kml));
        assert!(wants_bytes(
            "text/html, application/octet-stream;q=0.9",
            kml
        ));
        assert!(!wants_bytes(
            "application/octet-stream, application/vnd.google-earth.kml+xml",
            kml
        ));
        assert!(!wants_bytes("*/*", kml));
        assert!(!wants_bytes("", kml));
    }
}
