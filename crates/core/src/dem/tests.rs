//! Reader tests. GeoTIFFs here are written with `tiff`'s encoder (which has no float predictors); the
//! predictors, tiles and sample types are cross-checked against files written by GDAL in `tests/gdal/`.

use std::io::Cursor;

use proptest::prelude::*;
use tiff::encoder::{colortype, compression::DeflateLevel, Compression, Predictor, TiffEncoder};
use tiff::tags::Tag;

use super::*;

/// A GeoTIFF spec for tests.
pub(crate) struct TestTiff {
    pub cols: u32,
    pub rows: u32,
    pub heights: Vec<f32>,
    /// GeoKeys after the header: (key, value) pairs.
    pub keys: Vec<(u16, u16)>,
    /// ModelTiepoint X, Y of raster (0, 0) and ModelPixelScale.
    pub tie: [f64; 2],
    pub scale: [f64; 2],
    pub nodata: Option<&'static str>,
    /// Write a ModelTransformation instead of the scale and tie point.
    pub transform: Option<[f64; 16]>,
    pub compression: Compression,
    pub predictor: Predictor,
    pub big: bool,
}

impl TestTiff {
    pub fn utm32(cols: u32, rows: u32, f: impl Fn(u32, u32) -> f32) -> Self {
        Self {
            cols,
            rows,
            heights: (0..rows)
                .flat_map(|r| (0..cols).map(move |c| (r, c)))
                .map(|(r, c)| f(r, c))
                .collect(),
            keys: vec![(1024, 1), (1025, 1), (3072, 32632)],
            tie: [500_000.0, 5_300_000.0],
            scale: [2.0, 2.0],
            nodata: None,
            transform: None,
            compression: Compression::Uncompressed,
            predictor: Predictor::None,
            big: false,
        }
    }

    pub fn bytes(&self) -> Vec<u8> {
        let mut out = Cursor::new(Vec::new());
        if self.big {
            let e = TiffEncoder::new_big(&mut out).unwrap();
            self.write(
                e.with_compression(self.compression)
                    .with_predictor(self.predictor),
            );
        } else {
            let e = TiffEncoder::new(&mut out).unwrap();
            self.write(
                e.with_compression(self.compression)
                    .with_predictor(self.predictor),
            );
        }
        out.into_inner()
    }

    fn write<W: std::io::Write + std::io::Seek, K: tiff::encoder::TiffKind>(
        &self,
        mut e: TiffEncoder<W, K>,
    ) {
        let mut img = e
            .new_image::<colortype::Gray32Float>(self.cols, self.rows)
            .unwrap();
        let mut dir: Vec<u16> = vec![1, 1, 0, self.keys.len() as u16];
        for (k, v) in &self.keys {
            dir.extend_from_slice(&[*k, 0, 1, *v]);
        }
        let enc = img.encoder();
        enc.write_tag(Tag::GeoKeyDirectoryTag, &dir[..]).unwrap();
        if let Some(m) = self.transform {
            enc.write_tag(Tag::ModelTransformationTag, &m[..]).unwrap();
        } else {
            let scale = [self.scale[0], self.scale[1], 0.0];
            enc.write_tag(Tag::ModelPixelScaleTag, &scale[..]).unwrap();
            let tie = [0.0, 0.0, 0.0, self.tie[0], self.tie[1], 0.0];
            enc.write_tag(Tag::ModelTiepointTag, &tie[..]).unwrap();
        }
        if let Some(nd) = self.nodata {
            enc.write_tag(Tag::GdalNodata, nd).unwrap();
        }
        img.write_data(&self.heights).unwrap();
    }
}

fn read(bytes: &[u8]) -> Result<Dem, DemError> {
    read_dem(bytes, &ReadOptions::default())
}

#[test]
fn a_float32_utm_geotiff_reads_every_height_and_its_pixel_centres() {
    for (compression, predictor) in [
        (Compression::Uncompressed, Predictor::None),
        (Compression::Lzw, Predictor::None),
        (Compression::Deflate(DeflateLevel::Fast), Predictor::None),
        (Compression::Packbits, Predictor::None),
    ] {
        let mut t = TestTiff::utm32(7, 5, |r, c| 100.0 + r as f32 * 0.5 - c as f32 * 0.25);
        (t.compression, t.predictor) = (compression, predictor);
        let d = read(&t.bytes()).unwrap();
        assert_eq!((d.rows, d.cols, d.format), (5, 7, Format::GeoTiff));
        assert_eq!(
            d.crs,
            Crs::Utm {
                zone: 32,
                south: false
            }
        );
        assert_eq!(d.node(3, 4), Some(101.5 - 1.0));
        // pixel-is-area: the centre of pixel (0, 0) is half a pixel inside the tie point
        assert_eq!(d.first_centre, [500_001.0, 5_299_999.0]);
        assert_eq!(d.step, [2.0, -2.0]);
    }
}

#[test]
fn a_model_transformation_georeferences_like_scale_and_tie_point_and_rotation_is_refused() {
    let mut t = TestTiff::utm32(3, 3, |_, _| 1.0);
    let mut m = [0.0; 16];
    // differs from the default tie point and scale, so only the transformation can produce it
    (m[0], m[3], m[5], m[7], m[15]) = (4.0, 600_000.0, -3.0, 5_100_000.0, 1.0);
    t.transform = Some(m);
    let d = read(&t.bytes()).unwrap();
    assert_eq!(
        (d.first_centre, d.step),
        ([600_002.0, 5_099_998.5], [4.0, -3.0])
    );
    m[1] = 0.1;
    t.transform = Some(m);
    let e = read(&t.bytes()).unwrap_err().to_string();
    assert!(e.contains("rotates or shears"), "{e}");
}

#[test]
fn bigtiff_is_detected_and_read() {
    let mut t = TestTiff::utm32(3, 4, |r, c| (r * 3 + c) as f32);
    t.big = true;
    let b = t.bytes();
    assert_eq!(detect(&b).unwrap(), Format::BigTiff);
    let d = read(&b).unwrap();
    assert_eq!(d.format, Format::BigTiff);
    assert_eq!(d.node(3, 2), Some(11.0));
}

#[test]
fn pixel_is_point_puts_the_tie_point_on_the_first_pixel_centre() {
    let mut t = TestTiff::utm32(3, 3, |_, _| 1.0);
    t.keys[1] = (1025, 2);
    let d = read(&t.bytes()).unwrap();
    assert_eq!(d.first_centre, [500_000.0, 5_300_000.0]);
}

#[test]
fn gdal_nodata_cells_become_nan_and_are_counted() {
    let mut t = TestTiff::utm32(4, 4, |r, c| if r == 0 && c < 3 { -9999.0 } else { 5.0 });
    t.nodata = Some("-9999");
    let d = read(&t.bytes()).unwrap();
    assert_eq!(d.nodata_cells, 3);
    assert_eq!(d.node(0, 0), None);
    assert_eq!(d.height_range(), [5.0, 5.0]);
}

#[test]
fn unsupported_and_user_defined_crs_are_refused_by_name() {
    let mut t = TestTiff::utm32(3, 3, |_, _| 1.0);
    t.keys[2] = (3072, 3857); // Web Mercator: not ground metres
    let e = read(&t.bytes()).unwrap_err().to_string();
    assert!(e.contains("EPSG:3857") && e.contains("Web Mercator"), "{e}");
    t.keys[2] = (3072, 27700);
    assert_eq!(
        read(&t.bytes()).unwrap().crs,
        Crs::Projected { epsg: 27700 }
    );
    t.keys[2] = (3072, 32767);
    let e = read(&t.bytes()).unwrap_err().to_string();
    assert!(
        e.contains("user-defined") && e.contains("ProjectedCSTypeGeoKey"),
        "{e}"
    );
    t.keys = vec![];
    let e = read(&t.bytes()).unwrap_err().to_string();
    assert!(e.contains("no EPSG code"), "{e}");
}

#[test]
fn a_geographic_geotiff_is_wgs84_lat_lon() {
    let mut t = TestTiff::utm32(3, 3, |_, _| 1.0);
    t.keys = vec![(1024, 2), (2048, 4326)];
    (t.tie, t.scale) = ([7.0, 47.0], [0.001, 0.001]);
    let d = read(&t.bytes()).unwrap();
    assert_eq!(d.crs, Crs::Wgs84);
    assert!((d.first_centre[0] - 7.0005).abs() < 1e-12);
}

#[test]
fn limits_are_errors_naming_the_option() {
    let b = TestTiff::utm32(10, 10, |_, _| 1.0).bytes();
    let small = |bytes, nodes| ReadOptions {
        limits: Limits {
            max_terrain_bytes: bytes,
            max_terrain_nodes: nodes,
        },
        crs: None,
    };
    let e = read_dem(&b, &small(100, 1000)).unwrap_err().to_string();
    assert!(e.contains("max_terrain_bytes = 100"), "{e}");
    let e = read_dem(&b, &small(1 << 20, 99)).unwrap_err().to_string();
    assert!(
        e.contains("max_terrain_nodes = 99") && e.contains("10 × 10"),
        "{e}"
    );
    let asc = b"ncols 4000\nnrows 4000\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2 3";
    let e = read_dem(asc, &small(1 << 20, 1 << 20))
        .unwrap_err()
        .to_string();
    assert!(e.contains("max_terrain_nodes"), "{e}");
}

#[test]
fn default_limits_are_at_least_64_mib_and_16_m_nodes() {
    let l = Limits::default();
    assert!(l.max_terrain_bytes >= 64 << 20 && l.max_terrain_nodes >= 16_000_000);
}

const ASC: &str =
    "ncols 3\nNROWS 2\nxllcorner 100\nyllcorner 200\ncellsize 10\nNODATA_value -9999\n\
                   1 2 3\n4 -9999 6\n";

#[test]
fn an_ascii_grid_reads_with_its_northern_row_first_and_corner_origin() {
    let d = read(ASC.as_bytes()).unwrap();
    assert_eq!(
        (d.format, d.crs, d.rows, d.cols),
        (Format::EsriAscii, Crs::Local, 2, 3)
    );
    // lower-left corner (100, 200) → lower-left centre (105, 205); file row 0 is the northern row
    assert_eq!(d.first_centre, [105.0, 215.0]);
    assert_eq!(d.step, [10.0, -10.0]);
    assert_eq!(
        (d.node(0, 2), d.node(1, 1), d.nodata_cells),
        (Some(3.0), None, 1)
    );
    let centre = ASC.replace("xllcorner", "xllcenter");
    assert_eq!(
        read(centre.as_bytes()).unwrap().first_centre,
        [100.0, 215.0]
    );
}

#[test]
fn an_ascii_grid_takes_an_optional_crs_and_a_geotiff_refuses_one() {
    let opts = ReadOptions {
        crs: Some(Crs::parse("EPSG:32633").unwrap()),
        ..Default::default()
    };
    assert_eq!(
        read_dem(ASC.as_bytes(), &opts).unwrap().crs.epsg(),
        Some(32633)
    );
    let t = TestTiff::utm32(3, 3, |_, _| 1.0).bytes();
    assert!(read_dem(&t, &opts)
        .unwrap_err()
        .to_string()
        .contains("GeoKeys"));
}

#[test]
fn malformed_ascii_grids_say_what_is_wrong() {
    let cases = [
        (ASC.replace("cellsize 10\n", ""), "cellsize"),
        (
            ASC.replace(" 6\n", "\n"),
            "5 values, expected nrows × ncols = 6",
        ),
        (ASC.replace(" 6\n", " 6 7\n"), "more than nrows × ncols = 6"),
        (ASC.replace(" 6\n", " x\n"), "row 1 column 2: \"x\""),
        (ASC.replace("ncols 3", "ncols 2.5"), "ncols = 2.5"),
        (ASC.replace("yllcorner", "xllcorner"), "given twice"),
    ];
    for (text, want) in cases {
        let e = read(text.as_bytes()).unwrap_err().to_string();
        assert!(e.contains(want), "{want:?} not in {e:?}");
    }
}

#[test]
fn content_not_a_dem_is_refused_and_the_id_is_the_content_hash() {
    assert_eq!(read(b"GIF89a....").unwrap_err(), DemError::UnknownFormat);
    assert_eq!(read(b"").unwrap_err(), DemError::UnknownFormat);
    let a = read(ASC.as_bytes()).unwrap();
    assert_eq!(a.id, read(ASC.as_bytes()).unwrap().id);
    assert_eq!(a.id.len(), 64);
    assert_ne!(
        a.id,
        read(ASC.replace("1 2 3", "1 2 4").as_bytes()).unwrap().id
    );
    assert_eq!(a.bytes, ASC.len());
}

fn any_result(bytes: &[u8]) {
    // Ok or Err are both fine; a panic fails the test. (Small limits keep mutated sizes cheap.)
    let limits = Limits {
        max_terrain_bytes: 1 << 20,
        max_terrain_nodes: 1 << 16,
    };
    let _ = read_dem(bytes, &ReadOptions { limits, crs: None });
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn truncated_or_mutated_geotiffs_are_errors_not_panics(
        cut in 0usize..2000,
        flips in proptest::collection::vec((0usize..2000, any::<u8>()), 0..6),
        deflate in any::<bool>(),
    ) {
        let mut t = TestTiff::utm32(9, 7, |r, c| (r * 9 + c) as f32);
        if deflate {
            t.compression = Compression::Deflate(DeflateLevel::Fast);
        }
        let mut b = t.bytes();
        for (i, v) in flips {
            let n = b.len();
            b[i % n] = v;
        }
        any_result(&b);
        b.truncate(cut.min(b.len()));
        any_result(&b);
    }

    #[test]
    fn truncated_or_mutated_ascii_grids_are_errors_not_panics(
        cut in 0usize..120,
        flips in proptest::collection::vec((0usize..120, any::<u8>()), 0..6),
    ) {
        let mut b = ASC.as_bytes().to_vec();
        for (i, v) in flips {
            let n = b.len();
            b[i % n] = v;
        }
        any_result(&b);
        b.truncate(cut.min(b.len()));
        any_result(&b);
    }
}

#[test]
fn gdal_lzw_tiles_cut_by_the_raster_edge_read_exactly_as_gdal_reads_them() {
    // tests/api/fixtures/README.md: GDAL-written, 53 × 37 Int32, LZW + horizontal predictor,
    // 16 × 16 tiles; tiff 0.11 refuses its edge tiles (image-rs/image-tiff#395), lzw_tiles reads
    // them. Expected values read by rasterio 1.4.4 (GDAL 3.10).
    let d = read(include_bytes!(
        "../../../../tests/api/fixtures/lzw-cut-tiles-int32.tif"
    ))
    .unwrap();
    assert_eq!((d.rows, d.cols), (37, 53));
    assert_eq!(d.node(0, 0), Some(800.0));
    assert_eq!(d.node(36, 52), Some(821.0));
    assert_eq!(d.node(20, 50), Some(783.0));
    assert_eq!(d.heights.iter().sum::<f64>(), 1_569_573.0);
}
