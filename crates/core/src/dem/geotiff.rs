//! GeoTIFF: the first image of a TIFF/BigTIFF, one band, integer or float samples, geo-referenced by
//! ModelPixelScale + ModelTiepoint or by a ModelTransformation without rotation, CRS from the GeoKeys
//! (GeographicTypeGeoKey 2048 / ProjectedCSTypeGeoKey 3072), nodata from GDAL_NODATA (tag 42113).

use std::io::Cursor;

use tiff::decoder::{Decoder, DecodingResult, Limits as TiffLimits};
use tiff::tags::Tag;

use super::{check_nodes, Crs, DemError, Limits, RawDem};

/// GeoKey ids (GeoTIFF 1.1, OGC 19-008r4 §7.1).
const GT_MODEL_TYPE: u16 = 1024;
const GT_RASTER_TYPE: u16 = 1025;
const GEOGRAPHIC_TYPE: u16 = 2048;
const PROJECTED_CS_TYPE: u16 = 3072;
/// GTRasterTypeGeoKey value of RasterPixelIsPoint.
const RASTER_PIXEL_IS_POINT: u16 = 2;
/// The GeoKey value "user-defined".
const USER_DEFINED: u16 = 32767;

fn tiff_err(e: tiff::TiffError) -> DemError {
    DemError::Tiff(e.to_string())
}

type Dec<'a> = Decoder<Cursor<&'a [u8]>>;

/// Reads the GeoTIFF in `bytes`.
pub(crate) fn read(bytes: &[u8], limits: &Limits) -> Result<RawDem, DemError> {
    let mut tl = TiffLimits::default();
    // The decoded image is at most max_terrain_nodes samples of at most 8 bytes.
    tl.decoding_buffer_size = limits.max_terrain_nodes.saturating_mul(8);
    tl.intermediate_buffer_size = limits.max_terrain_bytes.max(1 << 20);
    let mut d = Decoder::new(Cursor::new(bytes))
        .map_err(tiff_err)?
        .with_limits(tl);
    let (w, h) = d.dimensions().map_err(tiff_err)?;
    check_nodes(h as u64, w as u64, limits)?;
    let spp: u16 = d
        .find_tag_unsigned(Tag::SamplesPerPixel)
        .map_err(tiff_err)?
        .unwrap_or(1);
    if spp != 1 {
        return Err(DemError::Tiff(format!(
            "{spp} samples per pixel: a DEM has one band"
        )));
    }
    let keys = geokeys(&mut d)?;
    let crs = crs_of(&keys)?;
    let point = key(&keys, GT_RASTER_TYPE) == Some(RASTER_PIXEL_IS_POINT);
    let (first_centre, step) = georef(&mut d, point)?;
    let mut nodata_value = nodata(&mut d)?;
    let (f32_samples, heights) = match d.read_image() {
        Ok(image) => (matches!(image, DecodingResult::F32(_)), samples(image)),
        Err(e) if lzw_refused(&mut d, &e) => (
            d.find_tag_unsigned::<u16>(Tag::SampleFormat).ok().flatten() == Some(3)
                && d.find_tag_unsigned::<u16>(Tag::BitsPerSample)
                    .ok()
                    .flatten()
                    == Some(32),
            super::lzw_tiles::read(bytes, limits.max_terrain_nodes)?,
        ),
        Err(e) => return Err(tiff_err(e)),
    };
    if f32_samples {
        // GDAL compares nodata in the band's type: the f32 nearest to the tag's decimal text.
        nodata_value = nodata_value.map(|v| v as f32 as f64);
    }
    let (rows, cols) = (h as usize, w as usize);
    if heights.len() != rows * cols {
        return Err(DemError::Tiff(format!(
            "decoded {} samples for a {rows} × {cols} image",
            heights.len()
        )));
    }
    Ok(RawDem {
        crs,
        rows,
        cols,
        first_centre,
        step,
        heights,
        nodata_value,
    })
}

/// Whether the tiff crate refused LZW tiles it cannot decode (image-rs/image-tiff#395), which
/// [`super::lzw_tiles`] reads instead.
fn lzw_refused(d: &mut Dec, e: &tiff::TiffError) -> bool {
    let lzw = d.find_tag_unsigned::<u16>(Tag::Compression).ok().flatten() == Some(5);
    let tiled = matches!(d.get_chunk_type(), tiff::decoder::ChunkType::Tile);
    lzw && tiled && e.to_string().contains("lzw end code")
}

/// The GeoKey directory as `(key, value)` pairs of the keys stored inline (all the ones read here).
fn geokeys(d: &mut Dec) -> Result<Vec<(u16, u16)>, DemError> {
    let dir = d
        .find_tag(Tag::GeoKeyDirectoryTag)
        .map_err(tiff_err)?
        .ok_or_else(|| {
            DemError::Tiff("no GeoKeyDirectory tag (34735): a plain TIFF, not a GeoTIFF".into())
        })?
        .into_u16_vec()
        .map_err(tiff_err)?;
    if dir.len() < 4 {
        return Err(DemError::Tiff(
            "GeoKeyDirectory shorter than its header".into(),
        ));
    }
    let n = dir[3] as usize;
    let entries = dir.get(4..4 + 4 * n).ok_or_else(|| {
        DemError::Tiff(format!("GeoKeyDirectory announces {n} keys but is shorter"))
    })?;
    Ok(entries
        .chunks_exact(4)
        .filter(|e| e[1] == 0)
        .map(|e| (e[0], e[3]))
        .collect())
}

fn key(keys: &[(u16, u16)], id: u16) -> Option<u16> {
    keys.iter().find(|k| k.0 == id).map(|k| k.1)
}

fn crs_of(keys: &[(u16, u16)]) -> Result<Crs, DemError> {
    let model = key(keys, GT_MODEL_TYPE);
    let code = match model {
        Some(1) => key(keys, PROJECTED_CS_TYPE).map(|c| ("ProjectedCSTypeGeoKey", c)),
        Some(2) => key(keys, GEOGRAPHIC_TYPE).map(|c| ("GeographicTypeGeoKey", c)),
        Some(m) => {
            return Err(DemError::UnsupportedCrs(format!(
                "GTModelTypeGeoKey = {m} (only 1 projected and 2 geographic are supported)"
            )))
        }
        None => key(keys, PROJECTED_CS_TYPE)
            .map(|c| ("ProjectedCSTypeGeoKey", c))
            .or_else(|| key(keys, GEOGRAPHIC_TYPE).map(|c| ("GeographicTypeGeoKey", c))),
    };
    match code {
        None => Err(DemError::UnsupportedCrs(
            "(none: the GeoKeys name no EPSG code)".into(),
        )),
        Some((name, USER_DEFINED)) => Err(DemError::UnsupportedCrs(format!(
            "user-defined ({name} = 32767)"
        ))),
        Some((_, c)) => Crs::from_epsg(c as u32),
    }
}

fn f64s(d: &mut Dec, tag: Tag) -> Result<Option<Vec<f64>>, DemError> {
    match d.find_tag(tag).map_err(tiff_err)? {
        None => Ok(None),
        Some(v) => Ok(Some(v.into_f64_vec().map_err(tiff_err)?)),
    }
}

/// Centre of pixel (0, 0) and the signed centre-to-centre step, from the model tags.
fn georef(d: &mut Dec, point: bool) -> Result<([f64; 2], [f64; 2]), DemError> {
    // pixel-is-area: raster (i, j) is the corner of pixel (i, j), so its centre is at (i + ½, j + ½)
    let half = if point { 0.0 } else { 0.5 };
    if let Some(m) = f64s(d, Tag::ModelTransformationTag)? {
        if m.len() < 8 {
            return Err(DemError::Tiff(
                "ModelTransformation has fewer than 16 values".into(),
            ));
        }
        if m[1] != 0.0 || m[4] != 0.0 {
            return Err(DemError::Tiff(format!(
                "ModelTransformation rotates or shears the raster ({}, {}): only north-up rasters are supported",
                m[1], m[4]
            )));
        }
        let step = [m[0], m[5]];
        return Ok(([m[3] + half * m[0], m[7] + half * m[5]], step));
    }
    let scale = f64s(d, Tag::ModelPixelScaleTag)?;
    let tie = f64s(d, Tag::ModelTiepointTag)?;
    match (scale, tie) {
        (Some(s), Some(t)) if s.len() >= 2 && t.len() >= 6 => {
            if t.len() > 6 {
                return Err(DemError::Tiff(format!(
                    "{} tie points: only one tie point with a pixel scale is supported",
                    t.len() / 6
                )));
            }
            let step = [s[0], -s[1]];
            let centre = [
                t[3] + (half - t[0]) * step[0],
                t[4] + (half - t[1]) * step[1],
            ];
            Ok((centre, step))
        }
        _ => Err(DemError::Tiff(
            "no geo-reference: needs ModelPixelScale (33550) + ModelTiepoint (33922) or ModelTransformation (34264)"
                .into(),
        )),
    }
}

fn nodata(d: &mut Dec) -> Result<Option<f64>, DemError> {
    let Some(v) = d.find_tag(Tag::GdalNodata).map_err(tiff_err)? else {
        return Ok(None);
    };
    let s = v.into_string().map_err(tiff_err)?;
    let s = s.trim_matches(|c: char| c == '\0' || c.is_whitespace());
    s.parse::<f64>()
        .map(Some)
        .map_err(|_| DemError::Tiff(format!("GDAL_NODATA {s:?} is not a number")))
}

fn samples(r: DecodingResult) -> Vec<f64> {
    fn conv<T: Copy>(v: Vec<T>, f: impl Fn(T) -> f64) -> Vec<f64> {
        v.into_iter().map(f).collect()
    }
    match r {
        DecodingResult::U8(v) => conv(v, f64::from),
        DecodingResult::U16(v) => conv(v, f64::from),
        DecodingResult::U32(v) => conv(v, f64::from),
        DecodingResult::U64(v) => conv(v, |x| x as f64),
        DecodingResult::I8(v) => conv(v, f64::from),
        DecodingResult::I16(v) => conv(v, f64::from),
        DecodingResult::I32(v) => conv(v, f64::from),
        DecodingResult::I64(v) => conv(v, |x| x as f64),
        DecodingResult::F16(v) => conv(v, f64::from),
        DecodingResult::F32(v) => conv(v, f64::from),
        DecodingResult::F64(v) => v,
    }
}
