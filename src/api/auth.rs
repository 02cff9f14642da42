//! API keys. Off by default (`auth = "none"`, the local embedded run); with `auth = "api_key"` every
//! `/v1/…` route and `/metrics` on the main bind need `Authorization: Bearer <key>`. `/`, `/livez`,
//! `/readyz`, `/openapi.json` and `/docs` stay open.
//!
//! - Keys are configured as SHA-256 digests (`[[api_keys]] tenant = "…", sha256 = "…"`), or given in
//!   plain text by the `UAVPLAN_API_KEYS` environment variable (`tenant:key,tenant:key`), which is
//!   hashed at start-up; the service never keeps a plain key. `uavplan keygen --tenant NAME` makes a key
//!   and its config line. Keys are random (≥ 128 bits), so a fast hash is enough: there is nothing
//!   to brute-force that a slow password hash would protect.
//! - A presented key is hashed and compared with every configured digest in constant time (no early
//!   exit), so neither timing nor the order of the list tells which bytes matched.
//! - A job belongs to the tenant of the key that created it; another tenant gets 404 for it on every
//!   route (record, cancel, exports, events), so it cannot even learn the job exists. Several keys
//!   may name the same tenant: that is how a key is rotated without losing access to its jobs.
//! - The events route also takes `?access_token=<key>`, because the browser `EventSource` cannot set
//!   headers. Trade-off: a key in a URL can end up in proxy and access logs and in browser history;
//!   prefer the header wherever the client can send it, and use a dedicated key for browsers. The
//!   service's own request log shows the parameter as `access_token=REDACTED` ([`redacted`]).

use super::error::ApiError;
use super::AppState;
use axum::extract::{FromRequestParts, Request, State};
use axum::http::request::Parts;
use axum::middleware::Next;
use axum::response::{IntoResponse, Response};
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use subtle::ConstantTimeEq;

/// One configured key: the tenant it stands for and the SHA-256 digest of the key (64 hex digits).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ApiKeyEntry {
    /// Owner of the jobs created with this key.
    pub tenant: String,
    /// `sha256(key)` in lower-case hex.
    pub sha256: String,
}

/// SHA-256 of `key` in lower-case hex.
pub fn digest_hex(key: &str) -> String {
    Sha256::digest(key.as_bytes())
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

fn parse_hex32(s: &str) -> Option<[u8; 32]> {
    if s.len() != 64 || !s.is_ascii() {
        return None;
    }
    let mut out = [0u8; 32];
    for (i, o) in out.iter_mut().enumerate() {
        *o = u8::from_str_radix(&s[2 * i..2 * i + 2], 16).ok()?;
    }
    Some(out)
}

/// Checks a tenant name: 1–64 characters of `[A-Za-z0-9._-]`.
pub fn valid_tenant(t: &str) -> bool {
    (1..=64).contains(&t.len())
        && t.bytes()
            .all(|b| b.is_ascii_alphanumeric() || b"._-".contains(&b))
}

/// Parses `UAVPLAN_API_KEYS` (`tenant:key,tenant:key`) into hashed entries.
pub fn entries_from_env(v: &str) -> Result<Vec<ApiKeyEntry>, String> {
    v.split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(|item| {
            let (tenant, key) = item.split_once(':').ok_or_else(|| {
                "UAVPLAN_API_KEYS must be a list like tenant:key,tenant:key".to_string()
            })?;
            if key.len() < 16 {
                return Err(format!(
                    "UAVPLAN_API_KEYS: the key of tenant {tenant:?} is shorter than 16 characters"
                ));
            }
            Ok(ApiKeyEntry {
                tenant: tenant.to_string(),
                sha256: digest_hex(key),
            })
        })
        .collect()
}

/// A new random key (256 bits from the operating system, hex) with the prefix `uvp_`.
pub fn generate_key() -> String {
    let mut b = [0u8; 32];
    getrandom::fill(&mut b).expect("the operating system's random source");
    let hex: String = b.iter().map(|x| format!("{x:02x}")).collect();
    format!("uvp_{hex}")
}

/// The configured keys, parsed.
#[derive(Clone, Debug, Default)]
pub struct ApiKeys {
    enabled: bool,
    keys: Vec<(String, [u8; 32])>,
}

impl ApiKeys {
    /// From settings (`auth`, `api_keys`); a bad entry is refused with its field named.
    pub fn new(enabled: bool, entries: &[ApiKeyEntry]) -> Result<Self, String> {
        let mut keys = Vec::with_capacity(entries.len());
        for (i, e) in entries.iter().enumerate() {
            if !valid_tenant(&e.tenant) {
                return Err(format!(
                    "api_keys[{i}].tenant = {:?} must be 1 to 64 characters of A-Z a-z 0-9 . _ -",
                    e.tenant
                ));
            }
            let d = parse_hex32(&e.sha256.to_ascii_lowercase()).ok_or_else(|| {
                format!(
                    "api_keys[{i}].sha256 must be 64 hex digits (the SHA-256 of the key; `uavplan keygen` prints it)"
                )
            })?;
            keys.push((e.tenant.clone(), d));
        }
        if enabled && keys.is_empty() {
            return Err(
                "auth = \"api_key\" needs at least one key in api_keys or UAVPLAN_API_KEYS".into(),
            );
        }
        Ok(Self { enabled, keys })
    }

    /// True when requests need a key.
    pub fn enabled(&self) -> bool {
        self.enabled
    }

    /// The tenant of `key`, comparing its digest with every configured digest in constant time.
    pub fn tenant_of(&self, key: &str) -> Option<&str> {
        let d: [u8; 32] = Sha256::digest(key.as_bytes()).into();
        let mut found: Option<&str> = None;
        for (tenant, k) in &self.keys {
            let eq: bool = k.ct_eq(&d).into();
            if eq && found.is_none() {
                found = Some(tenant);
            }
        }
        found
    }
}

/// Who is calling: the tenant of a valid key, or nobody when auth is off.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Caller(pub Option<String>);

impl Caller {
    /// Whether this caller may see a job owned by `owner`.
    pub fn owns(&self, owner: Option<&str>) -> bool {
        self.0.as_deref() == owner
    }
    /// The tenant, if any.
    pub fn tenant(&self) -> Option<&str> {
        self.0.as_deref()
    }
}

fn bearer(parts: &Parts) -> Option<&str> {
    let v = parts.headers.get(axum::http::header::AUTHORIZATION)?;
    let v = v.to_str().ok()?.trim();
    let (scheme, token) = v.split_once(' ')?;
    scheme.eq_ignore_ascii_case("bearer").then(|| token.trim())
}

/// The `access_token` query parameter (decoded as any query parameter is).
fn query_token(parts: &Parts) -> Option<String> {
    #[derive(Deserialize)]
    struct TokenQuery {
        access_token: Option<String>,
    }
    axum::extract::Query::<TokenQuery>::try_from_uri(&parts.uri)
        .ok()
        .and_then(|q| q.0.access_token)
}

/// The request target for logs, with the value of any `access_token` query parameter replaced, so
/// that the service's own logs never hold a key.
pub fn redacted(uri: &axum::http::Uri) -> std::borrow::Cow<'_, str> {
    let Some(q) = uri.query().filter(|q| q.contains("access_token=")) else {
        return std::borrow::Cow::Borrowed(uri.path_and_query().map_or("/", |p| p.as_str()));
    };
    let q: Vec<String> = q
        .split('&')
        .map(|kv| match kv.split_once('=') {
            Some(("access_token", _)) => "access_token=REDACTED".to_string(),
            _ => kv.to_string(),
        })
        .collect();
    std::borrow::Cow::Owned(format!("{}?{}", uri.path(), q.join("&")))
}

/// Resolves the caller of `parts` (`allow_query`: also `?access_token=`), or the 401 problem.
pub fn authenticate(keys: &ApiKeys, parts: &Parts, allow_query: bool) -> Result<Caller, ApiError> {
    if !keys.enabled() {
        return Ok(Caller(None));
    }
    let from_query = if allow_query {
        query_token(parts)
    } else {
        None
    };
    let token = bearer(parts).map(str::to_string).or(from_query);
    let Some(token) = token else {
        return Err(ApiError::Unauthorized(
            "this route needs an API key: send `Authorization: Bearer <key>`".into(),
        ));
    };
    match keys.tenant_of(&token) {
        Some(t) => Ok(Caller(Some(t.to_string()))),
        None => Err(ApiError::Unauthorized("the API key is not valid".into())),
    }
}

/// Middleware on the protected routes: authenticates and puts the [`Caller`] in the request's
/// extensions (the event stream also accepts `?access_token=`).
pub async fn require_key(State(st): State<AppState>, req: Request, next: Next) -> Response {
    let (mut parts, body) = req.into_parts();
    let allow_query = parts.uri.path().ends_with("/events");
    match authenticate(&st.keys, &parts, allow_query) {
        Ok(c) => {
            parts.extensions.insert(c);
            next.run(Request::from_parts(parts, body)).await
        }
        Err(e) => {
            st.jobs.metrics.rejected("unauthorized");
            e.into_response()
        }
    }
}

impl<S: Send + Sync> FromRequestParts<S> for Caller {
    type Rejection = ApiError;
    async fn from_request_parts(parts: &mut Parts, _: &S) -> Result<Self, Self::Rejection> {
        parts
            .extensions
            .get::<Caller>()
            .cloned()
            .ok_or_else(|| ApiError::Internal("route without the key middleware".into()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parts(uri: &str, auth: Option<&str>) -> Parts {
        let mut b = axum::http::Request::builder().uri(uri);
        if let Some(a) = auth {
            b = b.header("authorization", a);
        }
        b.body(()).unwrap().into_parts().0
    }

    #[test]
    fn a_key_maps_to_its_tenant_and_anything_else_is_refused() {
        let keys = ApiKeys::new(
            true,
            &[
                ApiKeyEntry {
                    tenant: "farm-a".into(),
                    sha256: digest_hex("key-a-0123456789"),
                },
                ApiKeyEntry {
                    tenant: "farm-b".into(),
                    sha256: digest_hex("key-b-0123456789").to_uppercase(),
                },
            ],
        )
        .unwrap();
        assert_eq!(keys.tenant_of("key-a-0123456789"), Some("farm-a"));
        assert_eq!(keys.tenant_of("key-b-0123456789"), Some("farm-b"));
        assert_eq!(keys.tenant_of("key-a-012345678"), None);
        let ok = authenticate(
            &keys,
            &parts("/v1/plans", Some("Bearer key-b-0123456789")),
            false,
        );
        assert_eq!(ok.unwrap(), Caller(Some("farm-b".into())));
        for p in [
            parts("/v1/plans", None),
            parts("/v1/plans", Some("Basic key-a-0123456789")),
            parts("/v1/plans?access_token=key-a-0123456789", None),
        ] {
            assert!(matches!(
                authenticate(&keys, &p, false),
                Err(ApiError::Unauthorized(_))
            ));
        }
        let q = parts("/v1/plans/x/events?access_token=key%2Da-0123456789", None);
        assert_eq!(
            authenticate(&keys, &q, true).unwrap(),
            Caller(Some("farm-a".into()))
        );
        let u: axum::http::Uri = "/v1/plans/x/events?a=1&access_token=secret"
            .parse()
            .unwrap();
        assert_eq!(redacted(&u), "/v1/plans/x/events?a=1&access_token=REDACTED");
        let off = ApiKeys::new(false, &[]).unwrap();
        assert_eq!(
            authenticate(&off, &parts("/v1/plans", None), false).unwrap(),
            Caller(None)
        );
    }

    #[test]
    fn bad_key_configuration_is_refused_with_the_field_named() {
        let bad = |t: &str, h: &str| {
            ApiKeys::new(
                true,
                &[ApiKeyEntry {
                    tenant: t.into(),
                    sha256: h.into(),
                }],
            )
            .unwrap_err()
        };
        assert!(bad("farm a", &digest_hex("x")).contains("api_keys[0].tenant"));
        assert!(bad("farm", "abc").contains("api_keys[0].sha256"));
        assert!(ApiKeys::new(true, &[])
            .unwrap_err()
            .contains("at least one key"));
        assert!(entries_from_env("farm:short")
            .unwrap_err()
            .contains("shorter than 16"));
        let e = entries_from_env("a:0123456789abcdef, b:fedcba9876543210").unwrap();
        assert_eq!(
            (e[1].tenant.as_str(), e[1].sha256.clone()),
            ("b", digest_hex("fedcba9876543210"))
        );
        let k = generate_key();
        assert!(k.starts_with("uvp_") && k.len() == 68 && k != generate_key());
    }
}
