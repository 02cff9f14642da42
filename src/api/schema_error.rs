//! Reading a JSON body or a query string into a DTO, with every failure turned into a problem that
//! names where it happened and says what was expected in JSON terms (never a Rust type name).
//!
//! Paths come from the `serde_path_to_error` crate: it wraps the deserializer and records the
//! object keys and array indices it went through, so the error of a derived `Deserialize` reports
//! `mission.start[2]` and not only "invalid type". Writing that tracking by hand would mean a custom
//! `Deserialize` for every DTO; axum already depends on the crate (its own `Json` uses it), so it
//! adds nothing to the build. Its one blind spot: the contents of an internally tagged enum
//! (`terrain`, tagged by `kind`) are buffered before they are read, so errors inside `terrain` point
//! at `#/terrain` and the message names the member.

use super::error::ApiError;
use serde::de::DeserializeOwned;
use serde_path_to_error::{Path, Segment};
use uavplan_core::invalid::FieldError;

/// The body `bytes` as a `T`: 400 `malformed_json` when it is not JSON, 422 when it is JSON of the
/// wrong shape; both with one `{pointer, detail}` in `errors`. Every body this API takes is a JSON
/// object, so anything else is refused as such before serde sees it: serde would read an array
/// positionally into a struct and complain about its first element instead. (Inside the body, an
/// array where an object belongs still gets serde's positional reading.)
pub fn parse_body<T: DeserializeOwned>(bytes: &[u8]) -> Result<T, ApiError> {
    let mut de = serde_json::Deserializer::from_slice(bytes);
    let value: serde_json::Value = match serde_path_to_error::deserialize(&mut de) {
        Ok(v) => de
            .end()
            .map(|()| v)
            .map_err(|e| malformed("#".into(), &e))?,
        Err(e) => return Err(malformed(pointer(e.path()), e.inner())),
    };
    if !value.is_object() {
        let e = FieldError::new("#", "the request body must be a JSON object");
        return Err(ApiError::BadShape(e));
    }
    serde_path_to_error::deserialize(value).map_err(|e| {
        let (pointer, detail) = shape_error(e.path(), &e.inner().to_string());
        ApiError::BadShape(FieldError::new(pointer, detail))
    })
}

fn malformed(pointer: String, e: &serde_json::Error) -> ApiError {
    ApiError::MalformedJson(FieldError::new(
        pointer,
        format!("the request body is not valid JSON: {e}"),
    ))
}

/// The query string as a `T`: every failure is 400 `bad_parameter` naming the parameter.
pub fn parse_query<T: DeserializeOwned>(query: &str) -> Result<T, ApiError> {
    let de = serde_urlencoded::Deserializer::new(form_urlencoded::parse(query.as_bytes()));
    serde_path_to_error::deserialize(de).map_err(|e| {
        let msg = e.inner().to_string();
        let name = e.path().iter().find_map(|s| match s {
            Segment::Map { key } => Some(key.clone()),
            _ => None,
        });
        ApiError::BadParameter(match name {
            Some(n) => format!(
                "query parameter {n}: {}",
                plain(&msg).replace("unknown field", "unknown parameter")
            ),
            None => format!("query string: {}", plain(&msg)),
        })
    })
}

/// JSON pointer (RFC 6901, fragment form) of a serde path: `#` for the root, else `#/a/0/b`.
pub fn pointer(path: &Path) -> String {
    let mut p = String::from("#");
    for s in path.iter() {
        match s {
            Segment::Seq { index } => p += &format!("/{index}"),
            Segment::Map { key } | Segment::Enum { variant: key } => {
                p.push('/');
                p += &escape(key);
            }
            Segment::Unknown => p += "/?",
        }
    }
    p
}

/// RFC 6901 escaping (`~` → `~0`, `/` → `~1`), then percent-encoding of what a URI fragment cannot
/// hold as it is.
fn escape(key: &str) -> String {
    let mut out = String::new();
    for c in key.replace('~', "~0").replace('/', "~1").chars() {
        if c.is_ascii_alphanumeric() || "-._~!$&'()*+,;=:@".contains(c) {
            out.push(c);
        } else {
            let mut buf = [0u8; 4];
            for b in c.encode_utf8(&mut buf).bytes() {
                out += &format!("%{b:02X}");
            }
        }
    }
    out
}

/// Pointer and detail of a shape error. A missing member is reported at the member (serde reports
/// it at the enclosing object); an unknown one already is.
fn shape_error(path: &Path, msg: &str) -> (String, String) {
    let at = pointer(path);
    let member = |prefix: &str| {
        msg.strip_prefix(prefix)
            .and_then(|r| r.split('`').next())
            .map(|m| format!("{}/{}", at, escape(m)))
    };
    if let Some(p) = member("missing field `") {
        let name = p.rsplit('/').next().unwrap_or_default().to_string();
        return (p, format!("{name} is required"));
    }
    if wants_object(msg) {
        let what = if at == "#" {
            "the request body".to_string()
        } else {
            at.trim_start_matches("#/").replace('/', ".")
        };
        return (at, format!("{what} must be a JSON object"));
    }
    (at, plain(msg))
}

/// Whether serde expected a struct (or an internally tagged enum) and got something else: a JSON
/// array given for an object makes serde say "invalid length N, expected struct X with M elements".
fn wants_object(msg: &str) -> bool {
    let expected = msg.rsplit(", expected ").next().unwrap_or_default();
    msg.contains(", expected ")
        && (expected.starts_with("struct ") || expected.starts_with("internally tagged enum"))
}

/// serde's message with its Rust vocabulary replaced by JSON's: `f64` → a number, `u32` → a
/// non-negative integer, `a sequence` → an array, `struct X` → a JSON object, and so on.
pub fn plain(msg: &str) -> String {
    const WORDS: [(&str, &str); 18] = [
        ("expected f64", "expected a number"),
        ("expected f32", "expected a number"),
        ("expected usize", "expected a non-negative integer"),
        ("expected u64", "expected a non-negative integer"),
        ("expected u32", "expected a non-negative integer"),
        ("expected u16", "expected a non-negative integer"),
        ("expected u8", "expected a non-negative integer"),
        ("expected i64", "expected an integer"),
        ("expected i32", "expected an integer"),
        ("expected a sequence", "expected an array"),
        ("expected a borrowed string", "expected a string"),
        ("expected a boolean", "expected true or false"),
        ("invalid type: sequence", "invalid type: array"),
        ("invalid type: map", "invalid type: object"),
        ("invalid type: unit value", "invalid type: null"),
        ("invalid type: floating point", "invalid type: number"),
        ("expected a map", "expected an object"),
        (
            "expected variant identifier",
            "expected a variant name (a string)",
        ),
    ];
    let mut out = msg.to_string();
    for (from, to) in WORDS {
        out = out.replace(from, to);
    }
    if let Some(i) = out
        .find(", expected struct ")
        .or(out.find(", expected enum "))
    {
        out.truncate(i);
        out += ", expected a JSON object";
    }
    out.replace("invalid float literal", "not a number")
        .replace(
            "invalid digit found in string",
            "not a non-negative integer",
        )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Inner {
        start: [f64; 3],
    }

    #[derive(Debug, serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Outer {
        mission: Inner,
        #[serde(default)]
        n: Option<u32>,
    }

    fn shape(body: &str) -> FieldError {
        match parse_body::<Outer>(body.as_bytes()) {
            Err(ApiError::BadShape(e)) => e,
            other => panic!("expected a shape error, got {other:?}"),
        }
    }

    #[test]
    fn a_wrong_type_deep_inside_points_at_the_array_element() {
        let e = shape(r#"{"mission": {"start": [1, 2, "x"]}}"#);
        assert_eq!(e.pointer, "#/mission/start/2");
        assert!(e.detail.contains("expected a number"), "{e:?}");
    }

    #[test]
    fn a_missing_member_points_at_the_member() {
        let e = shape(r#"{"mission": {}}"#);
        assert_eq!(
            (e.pointer.as_str(), e.detail.as_str()),
            ("#/mission/start", "start is required")
        );
    }

    #[test]
    fn an_array_where_an_object_belongs_says_so_without_rust_names() {
        let e = shape("[]");
        assert_eq!(
            (e.pointer.as_str(), e.detail.as_str()),
            ("#", "the request body must be a JSON object")
        );
        let e = shape(r#"{"mission": []}"#);
        assert_eq!(e.detail, "mission must be a JSON object");
    }

    #[test]
    fn trailing_garbage_is_malformed_json() {
        assert!(matches!(
            parse_body::<Outer>(br#"{"mission": {"start": [1,2,3]}} x"#),
            Err(ApiError::MalformedJson(_))
        ));
    }

    #[test]
    fn pointer_members_are_escaped_as_rfc_6901_fragments() {
        assert_eq!(escape("a/b~c d"), "a~1b~0c%20d");
    }

    #[test]
    fn a_query_value_that_does_not_parse_names_the_parameter() {
        match parse_query::<Outer>("n=-1") {
            Err(ApiError::BadParameter(d)) => assert!(d.starts_with("query parameter n:"), "{d}"),
            other => panic!("{other:?}"),
        }
    }
}
