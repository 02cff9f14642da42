use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::*;
use crate::dem::tests::TestTiff;
use crate::dem::{read_dem, Crs, Planar, ReadOptions};
use crate::mission::Mission;
use crate::verify::verify_polyline;

fn raster(bytes: &[u8], crs: Option<Crs>) -> Raster {
    let opts = ReadOptions {
        crs,
        ..Default::default()
    };
    Raster::new(read_dem(bytes, &opts).unwrap(), 1000.0).unwrap()
}

fn bumpy(r: u32, c: u32) -> f32 {
    let (r, c) = (r as f32, c as f32);
    300.0 + 3.0 * (r * 0.7).sin() * (c * 0.45).cos() + 0.25 * ((r * 13.0 + c * 7.0) % 5.0)
}

/// Bilinear on the file's nodes at fractional file position (col i, row j) — written independently of
/// the lattice flip the raster does.
fn file_bilinear(d: &Dem, i: f64, j: f64) -> f64 {
    let (c, r) = (
        (i.floor() as usize).min(d.cols - 2),
        (j.floor() as usize).min(d.rows - 2),
    );
    let (fx, fy) = (i - c as f64, j - r as f64);
    let n = |rr, cc| d.node(rr, cc).unwrap();
    let top = n(r, c) * (1.0 - fx) + n(r, c + 1) * fx;
    let bot = n(r + 1, c) * (1.0 - fx) + n(r + 1, c + 1) * fx;
    top * (1.0 - fy) + bot * fy
}

#[test]
fn a_utm_raster_is_its_pixel_centre_grid_with_the_origin_at_the_south_west_centre() {
    let t = TestTiff::utm32(9, 6, bumpy);
    let dem = read_dem(&t.bytes(), &ReadOptions::default()).unwrap();
    let r = Raster::new(dem.clone(), 1000.0).unwrap();
    let m = r.metadata();
    assert_eq!(m.frame.planar, Planar::Native);
    // tie (500 000, 5 300 000), 2 m pixels: SW centre = (500 001, 5 300 000 − 6·2 + 1)
    assert_eq!(m.frame.origin, [500_001.0, 5_299_989.0]);
    assert_eq!((r.extent().x, r.extent().y), (16.0, 10.0));
    assert_eq!((m.cell_size_m, m.pixel_size), ([2.0, 2.0], [2.0, 2.0]));
    for row in 0..6 {
        for col in 0..9 {
            let (x, y) = (col as f64 * 2.0, (5 - row) as f64 * 2.0);
            assert_eq!(r.height(x, y), dem.node(row, col).unwrap(), "{row} {col}");
        }
    }
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    for _ in 0..200 {
        let (x, y) = (rng.random_range(0.0..16.0), rng.random_range(0.0..10.0));
        let want = file_bilinear(&dem, x / 2.0, 5.0 - y / 2.0);
        assert!((r.height(x, y) - want).abs() < 1e-9, "({x}, {y})");
        let c = r.projector().local_to_crs(x, y);
        assert!((r.height_at_crs(c[0], c[1]).unwrap() - want).abs() < 1e-9);
    }
    // the fast field of a square-pixel metric raster is the model itself
    let f = r.fast_field();
    assert_eq!((f.rows(), f.cols(), f.cell()), (6, 9, 2.0));
    assert_eq!(f.height(3.3, 7.1), r.height(3.3, 7.1));
}

#[test]
fn an_ascii_grid_without_crs_follows_the_grid_convention() {
    // node (r, c) at (c·cell, r·cell), row 0 the southern row
    let asc = "ncols 3\nnrows 2\nxllcorner 1000\nyllcorner 2000\ncellsize 5\n1 2 3\n4 5 6\n";
    let r = raster(asc.as_bytes(), None);
    assert_eq!(r.frame().crs, Crs::Local);
    assert_eq!(
        (r.height(0.0, 0.0), r.height(10.0, 0.0), r.height(0.0, 5.0)),
        (4.0, 6.0, 1.0)
    );
    assert_eq!(r.metadata().bounds_wgs84, None);
    assert!(r.projector().local_to_wgs84(1.0, 1.0).is_none());
}

fn geographic() -> (Dem, Raster) {
    let mut t = TestTiff::utm32(60, 50, bumpy);
    t.keys = vec![(1024, 2), (2048, 4326)];
    (t.tie, t.scale) = ([7.0, 47.01], [0.0001, 0.0001]);
    let dem = read_dem(&t.bytes(), &ReadOptions::default()).unwrap();
    (dem.clone(), Raster::new(dem, 1000.0).unwrap())
}

#[test]
fn a_lat_lon_raster_is_bilinear_in_lon_lat_and_planned_in_a_transverse_mercator() {
    let (dem, r) = geographic();
    let m = r.metadata();
    let Planar::TransverseMercator { lon0_deg } = m.frame.planar else {
        panic!("{:?}", m.frame)
    };
    // pixel centres run over lon 7.00005 … 7.00595: the central meridian is their middle
    assert!((lon0_deg - 7.003).abs() < 1e-9, "{lon0_deg}");
    // 0.0001° at 47.0075° on WGS 84: N·cos φ·dλ = 7.6045 m east, M·dφ = 11.1171 m north
    let [cx, cy] = m.cell_size_m;
    assert!(
        (cx - 7.6045).abs() < 1e-3 && (cy - 11.1171).abs() < 1e-3,
        "{cx} {cy}"
    );
    let b = m.bounds_wgs84.unwrap();
    for (got, want) in b.iter().zip([7.0, 47.005, 7.006, 47.01]) {
        assert!((got - want).abs() < 1e-12, "{b:?}");
    }
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let e = r.extent();
    for _ in 0..300 {
        let (x, y) = (rng.random_range(0.0..e.x), rng.random_range(0.0..e.y));
        let [lon, lat] = r.projector().local_to_crs(x, y);
        let (i, j) = ((lon - 7.00005) / 0.0001, (47.00995 - lat) / 0.0001);
        assert!(
            (0.0..=59.0).contains(&i) && (0.0..=49.0).contains(&j),
            "{i} {j}"
        );
        let want = file_bilinear(&dem, i, j);
        assert!((r.height(x, y) - want).abs() < 1e-6, "({x}, {y})");
        let (la, lo) = r.projector().local_to_wgs84(x, y).unwrap();
        let back = r.projector().wgs84_to_local(la, lo).unwrap();
        assert!((back[0] - x).abs() < 1e-6 && (back[1] - y).abs() < 1e-6);
    }
}

#[test]
fn an_etrs89_lat_lon_raster_plans_like_a_wgs84_one_after_the_null_datum_shift() {
    // The same raster in ETRS89 (EPSG:4258) lon/lat: PROJ's shift to WGS 84 is null, so it gets the
    // same transverse Mercator frame, bounds and heights as in 4326, within the GRS 80 → WGS 84
    // ellipsoid round trip (well under a millimetre).
    let (_, wgs) = geographic();
    let mut t = TestTiff::utm32(60, 50, bumpy);
    t.keys = vec![(1024, 2), (2048, 4258)];
    (t.tie, t.scale) = ([7.0, 47.01], [0.0001, 0.0001]);
    let r = raster(&t.bytes(), None);
    let m = r.metadata();
    assert_eq!(m.crs.as_deref(), Some("EPSG:4258"));
    assert_eq!(m.frame.crs, Crs::Geographic { epsg: 4258 });
    assert_eq!(m.frame.planar, wgs.metadata().frame.planar);
    let (b, w) = (
        m.bounds_wgs84.unwrap(),
        wgs.metadata().bounds_wgs84.unwrap(),
    );
    for (got, want) in b.iter().zip(w) {
        assert!((got - want).abs() < 1e-8, "{b:?} vs {w:?}");
    }
    for (got, want) in m.extent_m.iter().zip(wgs.metadata().extent_m) {
        assert!((got - want).abs() < 1e-3, "{:?}", m.extent_m);
    }
    let (x, y) = (m.extent_m[0] / 3.0, m.extent_m[1] / 2.0);
    assert!((r.height(x, y) - wgs.height(x, y)).abs() < 1e-4);
    let [lon, lat] = r.projector().local_to_crs(x, y);
    let (la, lo) = r.projector().local_to_wgs84(x, y).unwrap();
    assert!((la - lat).abs() < 1e-8 && (lo - lon).abs() < 1e-8);
}

/// `slope_bound` never under-estimates `|∇h|` (finite differences at random points of random rectangles).
fn check_slope_bound(r: &Raster, seed: u64) {
    let e = r.extent();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for _ in 0..400 {
        let w = rng.random_range(0.1..e.x / 3.0);
        let hgt = rng.random_range(0.1..e.y / 3.0);
        let (x0, y0) = (
            rng.random_range(0.0..e.x - w),
            rng.random_range(0.0..e.y - hgt),
        );
        let bound = r.slope_bound(x0, y0, x0 + w, y0 + hgt);
        for _ in 0..10 {
            let (x, y) = (
                x0 + rng.random_range(0.0..w),
                y0 + rng.random_range(0.0..hgt),
            );
            let d = 1e-4;
            let gx = (r.height(x + d, y) - r.height(x - d, y)) / (2.0 * d);
            let gy = (r.height(x, y + d) - r.height(x, y - d)) / (2.0 * d);
            assert!(
                gx.hypot(gy) <= bound * (1.0 + 1e-6) + 1e-6,
                "{} > {bound}",
                gx.hypot(gy)
            );
        }
    }
}

#[test]
fn the_slope_bound_holds_on_metric_and_lat_lon_rasters() {
    let mut t = TestTiff::utm32(30, 20, bumpy);
    t.scale = [2.0, 3.0];
    check_slope_bound(&raster(&t.bytes(), None), 3);
    check_slope_bound(&geographic().1, 4);
}

#[test]
fn the_fast_field_of_a_lat_lon_raster_stays_close_to_the_model() {
    let (_, r) = geographic();
    let f = r.fast_field();
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let e = r.extent();
    for _ in 0..200 {
        let (x, y) = (rng.random_range(0.0..e.x), rng.random_range(0.0..e.y));
        assert!((f.height(x, y) - r.height(x, y)).abs() < 1.0);
    }
}

const HOLE: &str = "ncols 6\nnrows 6\nxllcorner 0\nyllcorner 0\ncellsize 10\nnodata_value -1\n\
                    5 5 5 5 5 5\n5 5 5 5 5 5\n5 5 -1 5 5 5\n5 5 5 5 5 5\n5 5 5 5 5 5\n5 5 5 5 5 5\n";

#[test]
fn a_path_over_a_cell_touching_nodata_is_found_and_one_beside_it_is_not() {
    // file row 2, col 2 → lattice node (u 2, v 3) at (20, 30); cells touching it span x, y ∈ [10, 30] × [20, 40]
    let r = raster(HOLE.as_bytes(), None);
    assert!(r.nodata_at(20.0, 30.0) && r.nodata_at(11.0, 39.0));
    assert!(!r.nodata_at(5.0, 5.0) && !r.nodata_at(31.0, 30.0));
    let s = r.nodata_along([0.0, 25.0], [50.0, 25.0]).unwrap();
    assert!((s * 50.0 - 10.0).abs() <= 2.5 + 1e-9, "{s}");
    assert_eq!(r.nodata_along([0.0, 45.0], [50.0, 45.0]), None);
    assert_eq!(r.nodata_along([32.6, 0.0], [32.6, 50.0]), None);
    assert_eq!(r.metadata().nodata_cells, 1);
}

#[test]
fn the_verifier_refuses_a_path_over_nodata_and_the_mission_a_start_over_it() {
    let t =
        crate::terrain::TerrainModel::Raster(std::sync::Arc::new(raster(HOLE.as_bytes(), None)));
    let m = Mission::new(&t, [0.0, 25.0, 100.0], [50.0, 25.0, 100.0], 5.0, None).unwrap();
    let v = verify_polyline(&t, &m, &[m.start(), m.goal()]);
    assert!(!v.feasible, "{v:?}");
    let p = v.first_violation.unwrap();
    assert!((5.0..=12.5).contains(&p[0]), "{p:?}");
    let m = Mission::new(&t, [0.0, 45.0, 100.0], [50.0, 45.0, 100.0], 5.0, None).unwrap();
    assert!(verify_polyline(&t, &m, &[m.start(), m.goal()]).feasible);
    let errs = Mission::new(&t, [20.0, 30.0, 100.0], [50.0, 45.0, 100.0], 5.0, None).unwrap_err();
    assert_eq!(errs[0].pointer, "#/mission/start");
    assert!(errs[0].detail.contains("start (20, 30)"), "{:?}", errs[0]);
    // above the box too (where `agl_m` over the nodata wall puts a point): nodata is still said
    let top = t.extent().z;
    let errs =
        Mission::new(&t, [20.0, 30.0, top + 9.0], [50.0, 45.0, 100.0], 5.0, None).unwrap_err();
    let said: Vec<&str> = errs.iter().map(|e| e.detail.as_str()).collect();
    assert!(said.iter().any(|d| d.contains("nodata")), "{said:?}");
}

#[test]
fn rasters_the_planner_cannot_use_are_refused_with_a_reason() {
    let mut t = TestTiff::utm32(3, 3, |_, _| 1.0);
    t.keys = vec![(1024, 2), (2048, 4326)];
    (t.tie, t.scale) = ([0.0, 50.0], [4.0, 1.0]);
    let dem = read_dem(&t.bytes(), &ReadOptions::default()).unwrap();
    let e = Raster::new(dem, 100.0).unwrap_err().to_string();
    assert!(e.contains("at most 6°"), "{e}");
    (t.tie, t.scale) = ([0.0, 89.0], [0.1, 0.1]);
    let dem = read_dem(&t.bytes(), &ReadOptions::default()).unwrap();
    assert!(Raster::new(dem, 100.0)
        .unwrap_err()
        .to_string()
        .contains("±84"));
}
