//! The tests' HTTP/1.1 client, on the hyper client the service already compiles (the `uavplan
//! healthcheck` subcommand uses it too): no second HTTP stack in the test build (docs/first-run.md).
//!
//! Call shapes follow the few of reqwest's the tests use — `Client::new().post(url).json(&v).send()`,
//! `Response::{status, headers, json, text, bytes, chunk}`. Hyper parses every response: chunked
//! bodies and event streams are decoded by it, frame by frame. Like reqwest with its `gzip` feature,
//! a client asks for gzip and decodes it (dropping `content-encoding`/`content-length`), unless built
//! with `Client::builder().no_gzip()`. One connection per request (no pool).

#![allow(dead_code)] // each test binary uses its own part of it

use http_body_util::{BodyExt, Full};
use hyper::body::{Bytes, Incoming};
pub use hyper::header::HeaderMap;
use hyper::header::{self, HeaderName, HeaderValue};
use hyper::{Method, Request, StatusCode, Uri};
use hyper_util::rt::TokioIo;
use std::io::Write;

/// What went wrong with a request: connecting, HTTP, building it, or decoding the body.
#[derive(Debug)]
pub struct Error(String);

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Error {}

fn err(what: &str, e: impl std::fmt::Display) -> Error {
    Error(format!("{what}: {e}"))
}

/// `get(url)`: one GET with a default client.
pub async fn get(url: impl AsRef<str>) -> Result<Response, Error> {
    Client::new().get(url).send().await
}

#[derive(Clone, Debug)]
pub struct Client {
    gzip: bool,
    headers: HeaderMap,
}

pub struct ClientBuilder {
    gzip: bool,
    headers: HeaderMap,
}

impl ClientBuilder {
    /// Headers sent with every request of the client (a request's own header of a name replaces them).
    pub fn default_headers(mut self, headers: HeaderMap) -> Self {
        self.headers = headers;
        self
    }
    /// Neither asks for nor decodes gzip: the test sees the bytes on the wire.
    pub fn no_gzip(mut self) -> Self {
        self.gzip = false;
        self
    }
    pub fn build(self) -> Result<Client, Error> {
        Ok(Client {
            gzip: self.gzip,
            headers: self.headers,
        })
    }
}

impl Default for Client {
    fn default() -> Self {
        Self::new()
    }
}

impl Client {
    pub fn new() -> Self {
        Self::builder().build().expect("a client without settings")
    }
    pub fn builder() -> ClientBuilder {
        ClientBuilder {
            gzip: true,
            headers: HeaderMap::new(),
        }
    }
    pub fn request(&self, method: Method, url: impl AsRef<str>) -> RequestBuilder {
        RequestBuilder {
            gzip: self.gzip,
            method,
            url: url.as_ref().to_string(),
            defaults: self.headers.clone(),
            headers: HeaderMap::new(),
            body: Bytes::new(),
            invalid: None,
        }
    }
    pub fn get(&self, url: impl AsRef<str>) -> RequestBuilder {
        self.request(Method::GET, url)
    }
    pub fn post(&self, url: impl AsRef<str>) -> RequestBuilder {
        self.request(Method::POST, url)
    }
    pub fn put(&self, url: impl AsRef<str>) -> RequestBuilder {
        self.request(Method::PUT, url)
    }
    pub fn delete(&self, url: impl AsRef<str>) -> RequestBuilder {
        self.request(Method::DELETE, url)
    }
}

/// One request being built; a bad header or body is reported by `send`.
pub struct RequestBuilder {
    gzip: bool,
    method: Method,
    url: String,
    defaults: HeaderMap,
    headers: HeaderMap,
    body: Bytes,
    invalid: Option<Error>,
}

impl RequestBuilder {
    pub fn header<K, V>(mut self, name: K, value: V) -> Self
    where
        HeaderName: TryFrom<K>,
        HeaderValue: TryFrom<V>,
        <HeaderName as TryFrom<K>>::Error: std::fmt::Display,
        <HeaderValue as TryFrom<V>>::Error: std::fmt::Display,
    {
        match (HeaderName::try_from(name), HeaderValue::try_from(value)) {
            (Ok(n), Ok(v)) => {
                self.headers.append(n, v);
            }
            (Err(e), _) => self.invalid = Some(err("header name", e)),
            (_, Err(e)) => self.invalid = Some(err("header value", e)),
        }
        self
    }
    pub fn bearer_auth(self, token: impl std::fmt::Display) -> Self {
        self.header(header::AUTHORIZATION, format!("Bearer {token}"))
    }
    pub fn body(mut self, body: impl Into<Bytes>) -> Self {
        self.body = body.into();
        self
    }
    /// The JSON text of `value` as the body, with `content-type: application/json` unless set.
    pub fn json<T: serde::Serialize + ?Sized>(mut self, value: &T) -> Self {
        match serde_json::to_vec(value) {
            Ok(b) => self.body = b.into(),
            Err(e) => self.invalid = Some(err("json body", e)),
        }
        if !self.headers.contains_key(header::CONTENT_TYPE) {
            self = self.header(header::CONTENT_TYPE, "application/json");
        }
        self
    }

    /// Connects, sends, and returns once the response head has arrived (the body streams on).
    pub async fn send(self) -> Result<Response, Error> {
        if let Some(e) = self.invalid {
            return Err(e);
        }
        let uri: Uri = self.url.parse().map_err(|e| err("url", e))?;
        if uri.scheme_str() != Some("http") {
            return Err(Error(format!("only http:// URLs: {}", self.url)));
        }
        let authority = uri
            .authority()
            .ok_or_else(|| err("url", "no host"))?
            .clone();
        let origin: Uri = uri
            .path_and_query()
            .map_or("/", |p| p.as_str())
            .parse()
            .map_err(|e| err("url", e))?;
        let mut req = Request::builder()
            .method(self.method)
            .uri(origin)
            .body(Full::new(self.body))
            .map_err(|e| err("request", e))?;
        let h = req.headers_mut();
        *h = self.headers;
        for (name, value) in &self.defaults {
            h.entry(name).or_insert_with(|| value.clone());
        }
        if !h.contains_key(header::HOST) {
            let host = HeaderValue::from_str(authority.as_str()).map_err(|e| err("host", e))?;
            h.insert(header::HOST, host);
        }
        h.entry(header::ACCEPT)
            .or_insert(HeaderValue::from_static("*/*"));
        if self.gzip {
            h.entry(header::ACCEPT_ENCODING)
                .or_insert(HeaderValue::from_static("gzip"));
        }
        let addr = format!(
            "{}:{}",
            authority.host(),
            authority.port_u16().unwrap_or(80)
        );
        let stream = tokio::net::TcpStream::connect(&addr)
            .await
            .map_err(|e| err(&format!("connect {addr}"), e))?;
        let (mut sender, conn) = hyper::client::conn::http1::handshake(TokioIo::new(stream))
            .await
            .map_err(|e| err("handshake", e))?;
        // The connection task ends when the response body is read or dropped.
        tokio::spawn(conn);
        let resp = sender.send_request(req).await.map_err(|e| err("send", e))?;
        Ok(Response::new(resp, self.gzip))
    }
}

/// A response whose body is read on demand: whole (`bytes`, `text`, `json`) or frame by frame (`chunk`).
pub struct Response {
    status: StatusCode,
    headers: HeaderMap,
    body: Incoming,
    gunzip: Option<flate2::write::GzDecoder<Vec<u8>>>,
}

impl Response {
    fn new(resp: hyper::Response<Incoming>, decode_gzip: bool) -> Self {
        let (mut parts, body) = resp.into_parts();
        let gzipped = parts
            .headers
            .get(header::CONTENT_ENCODING)
            .is_some_and(|v| v.as_bytes().eq_ignore_ascii_case(b"gzip"));
        let gunzip = (decode_gzip && gzipped).then(|| {
            parts.headers.remove(header::CONTENT_ENCODING);
            parts.headers.remove(header::CONTENT_LENGTH);
            flate2::write::GzDecoder::new(Vec::new())
        });
        Self {
            status: parts.status,
            headers: parts.headers,
            body,
            gunzip,
        }
    }
    pub fn status(&self) -> StatusCode {
        self.status
    }
    pub fn headers(&self) -> &HeaderMap {
        &self.headers
    }

    /// The next piece of the (decoded) body as it arrives; None at its end.
    pub async fn chunk(&mut self) -> Result<Option<Bytes>, Error> {
        loop {
            let Some(frame) = self.body.frame().await else {
                return self.finish_gzip();
            };
            let Ok(data) = frame.map_err(|e| err("body", e))?.into_data() else {
                continue; // trailers
            };
            let Some(d) = self.gunzip.as_mut() else {
                return Ok(Some(data));
            };
            d.write_all(&data).map_err(|e| err("gzip", e))?;
            let out = std::mem::take(d.get_mut());
            if !out.is_empty() {
                return Ok(Some(out.into()));
            }
        }
    }

    /// At the end of a gzip body: checks its trailer and returns what the decoder still held.
    fn finish_gzip(&mut self) -> Result<Option<Bytes>, Error> {
        let Some(d) = self.gunzip.take() else {
            return Ok(None);
        };
        let rest = d.finish().map_err(|e| err("gzip", e))?;
        Ok((!rest.is_empty()).then(|| rest.into()))
    }

    pub async fn bytes(mut self) -> Result<Bytes, Error> {
        let mut all = Vec::new();
        while let Some(c) = self.chunk().await? {
            all.extend_from_slice(&c);
        }
        Ok(all.into())
    }
    /// The body as UTF-8 (invalid sequences replaced, as reqwest does).
    pub async fn text(self) -> Result<String, Error> {
        Ok(String::from_utf8_lossy(&self.bytes().await?).into_owned())
    }
    pub async fn json<T: serde::de::DeserializeOwned>(self) -> Result<T, Error> {
        serde_json::from_slice(&self.bytes().await?).map_err(|e| err("json", e))
    }
}
