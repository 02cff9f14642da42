//! `/v1/terrains`: upload a DEM file, read its metadata, list, delete. Thin: the work is in
//! [`crate::api::terrains`], run on the blocking pool (parsing a 64 MiB file takes a while).

use super::exports::missions::Binary;
use crate::api::auth::Caller;
use crate::api::error::{ApiError, Problem};
use crate::api::extract::{ApiPath, ApiQuery, NoQuery};
use crate::api::terrains::{StoreError, TerrainError};
use crate::api::AppState;
use axum::body::Bytes;
use axum::extract::{FromRequest, Request, State};
use axum::http::{header, HeaderValue, StatusCode};
use axum::response::{IntoResponse, Response};
use axum::Json;
use serde::Deserialize;
use serde_json::Value;
use uavplan_core::dem::DemError;
use uavplan_core::invalid::FieldError;
use uavplan_core::terrain::raster::Metadata as TerrainMetadata;

/// Query of `POST /v1/terrains`.
#[derive(Debug, Deserialize, utoipa::IntoParams)]
#[into_params(parameter_in = Query)]
#[serde(deny_unknown_fields)]
pub struct UploadQuery {
    /// CRS of an Esri ASCII grid, `EPSG:NNNN` (4326, or WGS 84 / UTM 326zz / 327zz). Without it an
    /// ASCII grid is a local metric grid. A GeoTIFF carries its CRS in its GeoKeys (400 if given).
    pub crs: Option<String>,
}

/// The raw request body, or 413 naming `max_terrain_bytes`.
pub struct RawFile(pub Bytes);

impl<S: Send + Sync> FromRequest<S> for RawFile {
    type Rejection = ApiError;
    async fn from_request(req: Request, state: &S) -> Result<Self, Self::Rejection> {
        let limit = req.extensions().get::<TerrainLimit>().map_or(0, |l| l.0);
        Bytes::from_request(req, state)
            .await
            .map(RawFile)
            .map_err(|r| match r.status() {
                StatusCode::PAYLOAD_TOO_LARGE => ApiError::TerrainTooLarge(limit),
                _ => ApiError::Invalid(vec![FieldError::new(
                    "#",
                    format!("could not read the request body: {}", r.body_text()),
                )]),
            })
    }
}

/// `max_terrain_bytes`, put into the upload route's extensions so the rejection can name it.
#[derive(Clone, Copy, Debug)]
pub struct TerrainLimit(pub usize);

fn map_error(e: TerrainError) -> ApiError {
    let body = |d: String| vec![FieldError::new("#", d)];
    match e {
        TerrainError::Dem(DemError::TooManyBytes { limit, .. }) => ApiError::TerrainTooLarge(limit),
        TerrainError::Dem(d @ DemError::TooManyNodes { .. }) => {
            ApiError::LimitExceeded(body(d.to_string()))
        }
        TerrainError::Dem(d @ DemError::CrsGivenForGeoTiff(_)) => {
            ApiError::BadParameter(format!("crs: {d}"))
        }
        TerrainError::Dem(d) => ApiError::Invalid(body(d.to_string())),
        TerrainError::BadCrs(d) => ApiError::BadParameter(format!("crs: {d}")),
        TerrainError::Quota(d) => ApiError::LimitExceeded(body(d)),
        TerrainError::Store(s) => store_error(s),
    }
}

fn store_error(e: StoreError) -> ApiError {
    tracing::warn!(error = %e, "terrain store error");
    ApiError::Unavailable {
        detail: "the terrain store is unavailable; try again".into(),
        retry_after_s: 5,
    }
}

fn owner(caller: &Caller) -> String {
    caller.tenant().unwrap_or("").to_string()
}

async fn blocking<T: Send + 'static>(
    f: impl FnOnce() -> T + Send + 'static,
) -> Result<T, ApiError> {
    tokio::task::spawn_blocking(f)
        .await
        .map_err(|e| ApiError::Internal(e.to_string()))
}

fn not_found(id: &str) -> ApiError {
    ApiError::NotFound(format!(
        "no terrain {id} (never uploaded by this tenant, or deleted)"
    ))
}

/// Upload a DEM file.
///
/// The body is the file itself: a GeoTIFF (stripped or tiled; none, LZW, DEFLATE or PackBits
/// compression; Int16/UInt16/Int32/Float32/Float64; BigTIFF; CRS EPSG:4326 or WGS 84 / UTM) or an Esri
/// ASCII grid. The format is detected from the bytes, so any `Content-Type` is accepted (e.g.
/// `image/tiff`, `application/octet-stream`, `text/plain`). The id is the SHA-256 of the file (and of
/// `crs`): uploading the same file again answers `200` with the same record instead of `201`.
#[utoipa::path(post, path = "/v1/terrains", tag = "terrains", operation_id = "upload_terrain", params(UploadQuery),
    request_body(content = Binary, content_type = "application/octet-stream",
        description = "The DEM file's bytes. Any `Content-Type` is accepted (`image/tiff`, `text/plain` …): the format is read from the bytes; the spec names only `application/octet-stream`, the type generators turn into a bytes or file argument"),
    responses(
        (status = 201, description = "Stored; `Location: /v1/terrains/{id}`", body = TerrainMetadata),
        (status = 200, description = "The same file was stored before: the same record", body = TerrainMetadata),
        (status = 400, description = "A bad `crs`", body = Problem, content_type = "application/problem+json"),
        (status = 413, description = "Over `max_terrain_bytes`", body = Problem, content_type = "application/problem+json"),
        (status = 422, description = "Not a readable DEM, an unsupported CRS, over `max_terrain_nodes`, or over the tenant's `terrain_quota_mb`", body = Problem, content_type = "application/problem+json"),
        (status = 503, description = "Terrain store unavailable", body = Problem, content_type = "application/problem+json"),
    ))]
pub async fn upload(
    State(st): State<AppState>,
    caller: Caller,
    ApiQuery(q): ApiQuery<UploadQuery>,
    RawFile(file): RawFile,
) -> Result<Response, ApiError> {
    let terrains = st.terrains.clone();
    let who = owner(&caller);
    let up = blocking(move || terrains.upload(&who, &file, q.crs.as_deref()))
        .await?
        .map_err(map_error)?;
    let id = up
        .meta
        .get("id")
        .and_then(Value::as_str)
        .unwrap_or_default();
    let location = HeaderValue::from_str(&format!("/v1/terrains/{id}"))
        .map_err(|e| ApiError::Internal(e.to_string()))?;
    let status = if up.created {
        StatusCode::CREATED
    } else {
        StatusCode::OK
    };
    Ok((status, [(header::LOCATION, location)], Json(up.meta)).into_response())
}

/// A stored terrain's metadata.
#[utoipa::path(get, path = "/v1/terrains/{id}", tag = "terrains", operation_id = "get_terrain", params(("id" = String, Path, description = "Terrain id")),
    responses(
        (status = 200, description = "The terrain's metadata", body = TerrainMetadata),
        (status = 400, description = "A query parameter: this route takes none", body = Problem, content_type = "application/problem+json"),
        (status = 404, description = "No such terrain for this tenant", body = Problem, content_type = "application/problem+json"),
    ))]
pub async fn get(
    State(st): State<AppState>,
    caller: Caller,
    ApiPath(id): ApiPath<String>,
    _: ApiQuery<NoQuery>,
) -> Result<Json<Value>, ApiError> {
    let terrains = st.terrains.clone();
    let (who, key) = (owner(&caller), id.clone());
    blocking(move || terrains.store().meta(&who, &key))
        .await?
        .map_err(store_error)?
        .map(Json)
        .ok_or_else(|| not_found(&id))
}

/// The body of `GET /v1/terrains` (its schema: the handler writes the stored metadata as it is).
#[derive(utoipa::ToSchema)]
#[allow(dead_code)]
pub struct TerrainList {
    /// Oldest first.
    terrains: Vec<TerrainMetadata>,
}

/// The caller's stored terrains, oldest first.
#[utoipa::path(get, path = "/v1/terrains", tag = "terrains", operation_id = "list_terrains",
    responses((status = 200, description = "Every terrain's metadata", body = TerrainList), (status = 400, description = "A query parameter: this route takes none", body = Problem, content_type = "application/problem+json")))]
pub async fn list(
    State(st): State<AppState>,
    caller: Caller,
    _: ApiQuery<NoQuery>,
) -> Result<Json<Value>, ApiError> {
    let terrains = st.terrains.clone();
    let who = owner(&caller);
    let all = blocking(move || terrains.store().list(&who))
        .await?
        .map_err(store_error)?;
    Ok(Json(serde_json::json!({ "terrains": all })))
}

/// Delete a stored terrain (jobs already planned over it keep their results).
#[utoipa::path(delete, path = "/v1/terrains/{id}", tag = "terrains", operation_id = "delete_terrain", params(("id" = String, Path, description = "Terrain id")),
    responses(
        (status = 204, description = "Deleted"),
        (status = 400, description = "A query parameter: this route takes none", body = Problem, content_type = "application/problem+json"),
        (status = 404, description = "No such terrain for this tenant", body = Problem, content_type = "application/problem+json"),
    ))]
pub async fn delete(
    State(st): State<AppState>,
    caller: Caller,
    ApiPath(id): ApiPath<String>,
    _: ApiQuery<NoQuery>,
) -> Result<StatusCode, ApiError> {
    let terrains = st.terrains.clone();
    let (who, key) = (owner(&caller), id.clone());
    let gone = blocking(move || terrains.delete(&who, &key))
        .await?
        .map_err(store_error)?;
    if gone {
        Ok(StatusCode::NO_CONTENT)
    } else {
        Err(not_found(&id))
    }
}

/// A top view of a stored terrain: height contours (and its nodata cells) in the planning frame,
/// the same figure a plan's `plot.svg?view=top` draws its path on.
#[utoipa::path(get, path = "/v1/terrains/{id}/plot.svg", tag = "terrains", operation_id = "plot_terrain", params(("id" = String, Path, description = "Terrain id")),
    responses(
        (status = 200, description = "SVG image", content_type = "image/svg+xml", body = String),
        (status = 400, description = "A query parameter: this route takes none", body = Problem, content_type = "application/problem+json"),
        (status = 404, description = "No such terrain for this tenant", body = Problem, content_type = "application/problem+json"),
    ))]
pub async fn plot(
    State(st): State<AppState>,
    caller: Caller,
    ApiPath(id): ApiPath<String>,
    _: ApiQuery<NoQuery>,
) -> Result<Response, ApiError> {
    let terrains = st.terrains.clone();
    let (who, key) = (owner(&caller), id.clone());
    let svg = blocking(move || {
        let raster = terrains.raster(Some(&who), &key, None).map_err(map_error)?;
        let Some(r) = raster else { return Ok(None) };
        let short: String = key.chars().take(12).collect();
        let title = format!("terrain {short}…: top view");
        uavplan_outputs::plot::top_view(&title, r.as_ref(), &[])
            .map(Some)
            .map_err(ApiError::Internal)
    })
    .await??
    .ok_or_else(|| not_found(&id))?;
    Ok(([(header::CONTENT_TYPE, "image/svg+xml")], svg).into_response())
}
