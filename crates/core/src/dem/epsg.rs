//! The projected CRSs of national DEMs and farm software, beyond WGS 84 / UTM: each EPSG code's
//! projection as a PROJ string for `proj4rs`, with its datum shift to WGS 84.
//!
//! Written from the EPSG registry's parameters for each family (projection, origin, scale, false
//! easting/northing, ellipsoid) and the transformation to WGS 84 that PROJ chooses when no grid is
//! installed (read off pyproj 3.7.2 / PROJ 9.5.1's pipelines; `tests/gdal/dem.sh` checks every
//! family against pyproj to 0.05 m):
//!
//! | codes | CRS | projection | datum → WGS 84 (PROJ's name, stated accuracy) |
//! |---|---|---|---|
//! | 25828–25838 | ETRS89 / UTM 28N–38N (German, Spanish, Nordic … state DEMs) | UTM on GRS80 | none: "ETRS89 to WGS 84 (1)", 1 m |
//! | 2154 | RGF93 v1 / Lambert-93 (France, IGN RGE ALTI) | Lambert conformal conic, 2 parallels | none: "RGF93 v1 to WGS 84 (1)", 1 m |
//! | 27700 | OSGB36 / British National Grid (Ordnance Survey) | transverse Mercator on Airy 1830 | Helmert "OSGB36 to WGS 84 (6)", 2 m (the OSTN15 grid is not used) |
//! | 28992 | Amersfoort / RD New (Netherlands, AHN) | oblique stereographic on Bessel 1841 | Helmert "Amersfoort to WGS 84 (4)", 1 m (coordinate-frame rotations, negated here for `towgs84`'s position-vector convention; RDNAPTRANS not used) |
//! | 26901–26923 | NAD83 / UTM 1N–23N (USGS 3DEP) | UTM on GRS80 | none: "NAD83 to WGS 84 (1)", 4 m |
//! | 7846–7859 | GDA2020 / MGA 46–59 (Australia, ELVIS) | UTM south on GRS80 | none: "GDA2020 to WGS 84 (2)", 3 m |
//!
//! So a point's WGS 84 position is as good as PROJ's own without grids: metres, not centimetres,
//! for the datum shift; the projection itself agrees with PROJ to millimetres.
//!
//! Heights are never transformed: a DEM's heights stay in its own vertical datum (DHHN2016, NGF-IGN69,
//! ODN, NAP, NAVD88, AHD …), and so do the altitudes of mission files planned over it.

/// The PROJ string of `code`, if it is one of the families above.
pub fn definition(code: u32) -> Option<String> {
    const GRS80_NULL: &str = "+ellps=GRS80 +towgs84=0,0,0,0,0,0,0 +units=m +no_defs";
    let utm = |zone: u32, south: bool| {
        let s = if south { " +south" } else { "" };
        format!("+proj=utm +zone={zone}{s} {GRS80_NULL}")
    };
    Some(match code {
        25828..=25838 => utm(code - 25800, false),
        26901..=26923 => utm(code - 26900, false),
        7846..=7859 => utm(code - 7800, true),
        2154 => format!("+proj=lcc +lat_0=46.5 +lon_0=3 +lat_1=49 +lat_2=44 +x_0=700000 +y_0=6600000 {GRS80_NULL}"),
        27700 => "+proj=tmerc +lat_0=49 +lon_0=-2 +k=0.9996012717 +x_0=400000 +y_0=-100000 +ellps=airy +towgs84=446.448,-125.157,542.06,0.15,0.247,0.842,-20.489 +units=m +no_defs".into(),
        28992 => "+proj=sterea +lat_0=52.1561605555556 +lon_0=5.38763888888889 +k=0.9999079 +x_0=155000 +y_0=463000 +ellps=bessel +towgs84=565.4171,50.3319,465.5524,-0.398957388243134,0.343987817378283,-1.87740163998045,4.0725 +units=m +no_defs".into(),
        _ => return None,
    })
}
