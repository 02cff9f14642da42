//! Runs our planar geometry and the georust replacement (src/glue.rs) on the same inputs and prints,
//! per piece, exactness and time as Markdown (README.md here).
//!
//! `study [offset|crossings|region|chords|geojson|all] [--quick]`

use serde_json::{json, Value};
use std::hint::black_box;
use std::time::Instant;

/// A named field: its outer ring and its holes.
type Field = (&'static str, Vec<P2>, Vec<Vec<P2>>);
use uavplan_georust_bench::airspace::{polygon_signed_distance, Shape, Zone, P2};
use uavplan_georust_bench::coverage::polygon::{inside_ring, Region};
use uavplan_georust_bench::crossings::Grid;
use uavplan_georust_bench::glue;
use uavplan_georust_bench::private::{bench_field::bench_field, offset as raw};
use uavplan_georust_bench::scenario::mission::to_lonlat;
use uavplan_georust_bench::scenario::{check_zone_ring, parse_geojson};
use uavplan_georust_bench::signed_area2;
use uavplan_georust_bench::zones::{comb, outline, DISC_VERTICES};

/// Median wall time (ms) of `f`: at least 5 runs and about 0.4 s (0.05 s with --quick), at most 51
/// runs; a first run over a second is the only one.
fn time_ms<T>(mut f: impl FnMut() -> T) -> f64 {
    let budget = if quick() { 0.05 } else { 0.4 };
    let mut v = Vec::new();
    let t0 = Instant::now();
    while v.len() < 5 || (t0.elapsed().as_secs_f64() < budget && v.len() < 51) {
        let t = Instant::now();
        black_box(f());
        v.push(t.elapsed().as_secs_f64() * 1e3);
        if v[0] > 1000.0 {
            break; // a run over a second is timed once
        }
    }
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// `--quick` on the command line.
fn quick() -> bool {
    std::env::args().any(|a| a == "--quick")
}

fn regular(n: usize, r: f64) -> Vec<P2> {
    (0..n)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            [r * a.cos(), r * a.sin()]
        })
        .collect()
}

/// The offset tests' random star (crates/outputs/src/export/offset/tests.rs `star`, retyped).
fn star(n: usize, seed: u64) -> Vec<P2> {
    let mut s = seed;
    let mut r = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut a: Vec<f64> = (0..n).map(|_| std::f64::consts::TAU * r()).collect();
    a.sort_by(f64::total_cmp);
    a.dedup();
    a.iter()
        .map(|&t| {
            let rho = 20.0 + 80.0 * r();
            [rho * t.cos(), rho * t.sin()]
        })
        .collect()
}

fn ccw(mut v: Vec<P2>) -> Vec<P2> {
    if signed_area2(&v) < 0.0 {
        v.reverse();
    }
    v
}

/// The zones test's `simple` (crates/outputs/src/export/zones.rs tests), retyped: no two edges meet except
/// neighbours at their shared vertex. O(n²).
fn simple(r: &[P2]) -> bool {
    let n = r.len();
    let cross = |o: P2, a: P2, b: P2| (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    let meet = |a: P2, b: P2, c: P2, d: P2| {
        let (d1, d2) = (cross(c, d, a), cross(c, d, b));
        let (d3, d4) = (cross(a, b, c), cross(a, b, d));
        d1 * d2 <= 0.0 && d3 * d4 <= 0.0 && (d1 != 0.0 || d2 != 0.0 || d3 != 0.0)
    };
    // bounding-box prefilter (same answer, faster on long rings)
    let bb = |a: P2, b: P2| {
        [
            a[0].min(b[0]),
            a[0].max(b[0]),
            a[1].min(b[1]),
            a[1].max(b[1]),
        ]
    };
    let boxes: Vec<[f64; 4]> = (0..n).map(|i| bb(r[i], r[(i + 1) % n])).collect();
    (0..n).all(|i| {
        (i + 2..n)
            .filter(|&j| !(i == 0 && j == n - 1))
            .filter(|&j| {
                let (p, q) = (boxes[i], boxes[j]);
                p[0] <= q[1] && q[0] <= p[1] && p[2] <= q[3] && q[2] <= p[3]
            })
            .all(|j| !meet(r[i], r[(i + 1) % n], r[j], r[(j + 1) % n]))
    })
}

// ------------------------------------------------------------------------------------------------
// offset

struct OffsetCheck {
    n: usize,
    vertex_dev: f64,
    edge_out: f64,
    edge_in: f64,
    simple: bool,
    ccw: bool,
    area: f64,
}

/// Exactness of the outline `r` of polygon `z` (CCW) buffered by `b`: vertices' distance from the
/// widened boundary, how far beyond `b` (edge_out > 0: outside the widened zone) and how far inside
/// `b · cos(π / DISC_VERTICES)` (edge_in < 0: nearer the zone than the chords' depth) the
/// boundary comes (9 samples per edge).
fn check_outline(r: &[P2], z: &[P2], b: f64) -> OffsetCheck {
    let depth = b * (std::f64::consts::PI / DISC_VERTICES as f64).cos();
    let n = r.len();
    let mut vdev = 0.0f64;
    let (mut out, mut inn) = (f64::NEG_INFINITY, f64::INFINITY);
    for i in 0..n {
        let (p, q) = (r[i], r[(i + 1) % n]);
        vdev = vdev.max((polygon_signed_distance(p, z) - b).abs());
        for k in 0..=8 {
            let t = k as f64 / 8.0;
            let s = [p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])];
            let d = polygon_signed_distance(s, z);
            out = out.max(d - b);
            inn = inn.min(d - depth);
        }
    }
    OffsetCheck {
        n,
        vertex_dev: vdev,
        edge_out: out,
        edge_in: inn,
        simple: simple(r),
        ccw: signed_area2(r) > 0.0,
        area: signed_area2(r) / 2.0,
    }
}

fn offset_cases() -> Vec<(&'static str, Vec<P2>, f64)> {
    let l = vec![
        [0.0, 0.0],
        [0.0, 20.0],
        [10.0, 20.0],
        [10.0, 10.0],
        [20.0, 10.0],
        [20.0, 0.0],
    ];
    let u = vec![
        [0.0, 0.0],
        [22.0, 0.0],
        [22.0, 20.0],
        [12.0, 20.0],
        [12.0, 5.0],
        [10.0, 5.0],
        [10.0, 20.0],
        [0.0, 20.0],
    ];
    let c = vec![
        [0.0, 0.0],
        [20.0, 0.0],
        [20.0, 9.0],
        [17.0, 9.0],
        [17.0, 3.0],
        [3.0, 3.0],
        [3.0, 17.0],
        [17.0, 17.0],
        [17.0, 11.0],
        [20.0, 11.0],
        [20.0, 20.0],
        [0.0, 20.0],
    ];
    let q = 20.0 + 2.0 * 2f64.sqrt();
    let hook = vec![
        [0.0, 0.0],
        [20.0, 0.0],
        [20.0, 3.0],
        [3.0, 3.0],
        [3.0, 17.0],
        [q, 17.0],
        [q, q - 17.0],
        [26.0, q - 17.0],
        [26.0, 20.0],
        [0.0, 20.0],
    ];
    let hedge = vec![
        [70.0, 5.0],
        [95.0, 5.0],
        [95.0, 30.0],
        [88.0, 30.0],
        [88.0, 14.0],
        [70.0, 14.0],
    ];
    let barn = vec![[0.0, 30.0], [100.0, 30.0], [100.0, 45.0], [0.0, 45.0]];
    let tree = vec![[48.0, 48.0], [52.0, 48.0], [50.0, 53.0]];
    vec![
        ("L (zones test), b 3", l, 3.0),
        ("U, 2 m notch (zones test), b 6", u, 6.0),
        ("C, pocket closed (offset test), b 2", c, 2.0),
        ("hook, arcs touch (zones test), b 2", hook, 2.0),
        ("hedge (tests/api/exports_scene), b 5", hedge, 5.0),
        ("barn 100×15 (exports_scene), b 5", barn, 5.0),
        ("triangle (tests/api/airspace), b 4", tree, 4.0),
        ("star 60 (offset test), b 12", star(60, 18), 12.0),
        ("star 120, b 40", star(120, 39), 40.0),
        (
            "comb 200 × 2 m (fence_offset default), b 30",
            comb(200, 2.0),
            30.0,
        ),
        ("comb 500 × 2 m (2000 v), b 30", comb(500, 2.0), 30.0),
        ("comb 500 × 0.04 m (2000 v), b 30", comb(500, 0.04), 30.0),
        ("regular 2000-gon r 10, b 30", regular(2000, 10.0), 30.0),
    ]
}

fn run_offset() {
    println!("## Offset: the `.plan` fence outline (export/offset + crossings) vs geo `Buffer`\n");
    println!(
        "Per case: outline vertices; max |vertex distance − b| (vertices on the widened boundary);"
    );
    println!("max (boundary distance − b) over 9 samples per edge (> 0: the fence leaves the widened zone);");
    println!("min (boundary distance − b·cos(π/64)) (< 0: nearer the zone than the chord depth);");
    println!("simple / CCW; area; median time.\n");
    println!("| case | impl | vertices | max \\|v−b\\| | max out | min in | simple | CCW | holes (geo) | area m² | ms |");
    println!("|---|---|---:|---:|---:|---:|:-:|:-:|---:|---:|---:|");
    for (name, v, b) in offset_cases() {
        let z = ccw(v);
        let zone = Zone {
            name: None,
            shape: Shape::Polygon {
                vertices: z.clone(),
            },
            buffer: b,
            floor: f64::NEG_INFINITY,
            ceiling: f64::INFINITY,
        };
        let ours = outline(&zone);
        let t_ours = time_ms(|| outline(&zone));
        let geo_ring = glue::geo_offset(&z, b);
        let t_geo = time_ms(|| glue::geo_offset(&z, b));
        // holes and polygons of geo's raw result
        let style = geo::algorithm::buffer::BufferStyle::new(b).line_join(
            geo::algorithm::buffer::LineJoin::Round(std::f64::consts::TAU / DISC_VERTICES as f64),
        );
        let raw_geo = geo::Buffer::buffer_with_style(&glue::polygon(&z, &[]), style);
        let holes: usize = raw_geo.0.iter().map(|p| p.interiors().len()).sum();
        let iov = glue::iov64_offset(&z, b);
        let t_iov = time_ms(|| glue::iov64_offset(&z, b));
        for (label, r, t, h) in [
            ("ours", &ours, t_ours, String::from("–")),
            (
                "geo",
                &geo_ring,
                t_geo,
                format!("{holes} ({} poly)", raw_geo.0.len()),
            ),
            ("i_overlay i64", &iov, t_iov, String::from("–")),
        ] {
            let c = check_outline(r, &z, b);
            println!(
                "| {name} | {label} | {} | {:.1e} | {:+.1e} | {:+.1e} | {} | {} | {h} | {:.3} | {:.3} |",
                c.n,
                c.vertex_dev,
                c.edge_out,
                c.edge_in,
                if c.simple { "yes" } else { "**no**" },
                if c.ccw { "yes" } else { "**no**" },
                c.area,
                t
            );
        }
    }
    // the L's exact area (zones test) and the C's (offset test)
    let pi = std::f64::consts::PI;
    println!(
        "\nExact areas: L b 3 = {:.3} m²; C b 2 = {:.3} m² (the tests' formulas).",
        300.0 + 80.0 * 3.0 + 1.25 * pi * 9.0 - 9.0,
        24.0 * 24.0 - (4.0 - pi) * 4.0 - 2.0 * (2.0 - (3f64.sqrt() / 2.0 + pi / 3.0))
    );
    // probes: every point within b·cos(π/64) of the U inside the outline (zones test)
    let u = ccw(offset_cases()[1].1.clone());
    let inner = 6.0 * (pi / DISC_VERTICES as f64).cos() - 1e-9;
    let zone = Zone {
        name: None,
        shape: Shape::Polygon {
            vertices: u.clone(),
        },
        buffer: 6.0,
        floor: f64::NEG_INFINITY,
        ceiling: f64::INFINITY,
    };
    for (label, r) in [("ours", outline(&zone)), ("geo", glue::geo_offset(&u, 6.0))] {
        let (mut probes, mut missed, mut beyond) = (0, 0, 0);
        for i in 0..=180 {
            for j in 0..=180 {
                let p = [-7.0 + 0.2 * i as f64, -7.0 + 0.2 * j as f64];
                let d = polygon_signed_distance(p, &u);
                let inside = inside_ring(&r, p);
                if d <= inner {
                    probes += 1;
                    missed += usize::from(!inside);
                }
                beyond += usize::from(inside && d > 6.0 + 1e-9);
            }
        }
        println!("U probes ({label}): {missed} of {probes} points within b·cos(π/64) outside the outline; {beyond} grid points inside the outline but beyond b");
    }
    println!();
}

// ------------------------------------------------------------------------------------------------
// crossings

fn run_crossings() {
    println!("## Crossings: candidate pairs of the raw offset ring (`crossings::Grid`) vs geo `Intersections`\n");
    println!("Ours: `Grid::new` + `near` per segment, then the offset's own `splits` on each candidate (what");
    println!("`arrangement` does); geo: the sweep with its exact `line_intersection`. Pairs = non-adjacent");
    println!("pairs that meet.\n");
    println!("| raw ring of | segments | ours: candidates | ours: meeting | geo: meeting | only ours | only geo | ours ms | geo ms |");
    println!("|---|---:|---:|---:|---:|---:|---:|---:|---:|");
    let cases: Vec<(&str, Vec<P2>, f64)> = vec![
        ("star 60, b 12", star(60, 18), 12.0),
        ("comb 200 × 2, b 30", comb(200, 2.0), 30.0),
        ("comb 500 × 2, b 30", comb(500, 2.0), 30.0),
        ("comb 200 × 0.1, b 30", comb(200, 0.1), 30.0),
        ("regular 2000, b 30", regular(2000, 10.0), 30.0),
    ];
    for (name, v, b) in cases {
        let (ring, _) = raw::raw(&ccw(v), b);
        let m = ring.len();
        let segs: Vec<(P2, P2)> = (0..m).map(|i| (ring[i], ring[(i + 1) % m])).collect();
        let size = ring
            .iter()
            .fold(0.0f64, |s, p| s.max(p[0].abs()).max(p[1].abs()))
            .max(1.0);
        let longest = segs
            .iter()
            .fold(0.0f64, |s, &(a, c)| s.max((c[0] - a[0]).hypot(c[1] - a[1])));
        let margin = 4e-9 * longest + 1e-9 * size;
        let adjacent = |i: usize, j: usize| j == i + 1 || (i == 0 && j == m - 1);
        let ours = |collect: bool| {
            let grid = Grid::new(&segs, margin);
            let (mut near, mut ts) = (Vec::new(), Vec::new());
            let (mut cands, mut pairs) = (0usize, Vec::new());
            for (i, &(p, e)) in segs.iter().enumerate() {
                grid.near(i, &mut near);
                cands += near.len();
                for &j in &near {
                    let (q, f) = segs[j];
                    ts.clear();
                    raw::split(p, raw::minus(e, p), q, raw::minus(f, q), 1e-9, &mut ts);
                    if collect && i < j && !ts.is_empty() && !adjacent(i, j) {
                        pairs.push((i, j));
                    }
                }
            }
            (cands, pairs)
        };
        let (cands, mut op) = ours(true);
        let mut gp: Vec<(usize, usize)> = glue::geo_meeting_pairs(&segs)
            .into_iter()
            .filter(|&(i, j)| !adjacent(i, j))
            .collect();
        op.sort_unstable();
        gp.sort_unstable();
        gp.dedup();
        let only_ours = op.iter().filter(|p| gp.binary_search(p).is_err()).count();
        let only_geo = gp.iter().filter(|p| op.binary_search(p).is_err()).count();
        let t_ours = time_ms(|| ours(false));
        let t_geo = time_ms(|| glue::geo_meeting_pairs(&segs).len());
        println!("| {name} | {m} | {cands} | {} | {} | {only_ours} | {only_geo} | {t_ours:.3} | {t_geo:.3} |", op.len(), gp.len());
    }
    println!();
}

// ------------------------------------------------------------------------------------------------
// region: validation, area, contains

fn square(x0: f64, y0: f64, s: f64) -> Vec<P2> {
    vec![[x0, y0], [x0 + s, y0], [x0 + s, y0 + s], [x0, y0 + s]]
}

/// An 85-vertex concave field (about 500 × 350 m) with three small holes.
fn field85() -> (Vec<P2>, Vec<Vec<P2>>) {
    let outer: Vec<P2> = (0..85)
        .map(|i| {
            let t = std::f64::consts::TAU * i as f64 / 85.0;
            let r = if i % 2 == 1 { 0.82 } else { 1.0 } * (1.0 + 0.08 * (3.0 * t).sin());
            [300.0 + 250.0 * r * t.cos(), 300.0 + 175.0 * r * t.sin()]
        })
        .collect();
    let hex = |cx: f64, cy: f64, r: f64| -> Vec<P2> {
        (0..6)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / 6.0;
                [cx + r * a.cos(), cy + r * a.sin()]
            })
            .collect()
    };
    (
        outer,
        vec![
            hex(250.0, 300.0, 12.0),
            square(360.0, 250.0, 15.0),
            hex(320.0, 380.0, 8.0),
        ],
    )
}

/// A concave L-shaped field, 400 × 400 m with a 250 × 250 m bite, and two holes.
fn l_field() -> (Vec<P2>, Vec<Vec<P2>>) {
    (
        vec![
            [100.0, 100.0],
            [500.0, 100.0],
            [500.0, 250.0],
            [250.0, 250.0],
            [250.0, 500.0],
            [100.0, 500.0],
        ],
        vec![
            square(150.0, 150.0, 40.0),
            vec![[300.0, 140.0], [340.0, 150.0], [320.0, 200.0]],
        ],
    )
}

fn fields() -> Vec<(String, Vec<P2>, Vec<Vec<P2>>)> {
    let mut f = vec![
        (
            "coverage-ridge (pond)".to_string(),
            vec![
                [200.0, 200.0],
                [520.0, 230.0],
                [540.0, 520.0],
                [380.0, 420.0],
                [230.0, 500.0],
            ],
            vec![square(400.0, 300.0, 40.0)],
        ),
        (
            "tests/api/coverage slope field".to_string(),
            vec![
                [150.0, 150.0],
                [450.0, 160.0],
                [440.0, 400.0],
                [160.0, 420.0],
            ],
            vec![],
        ),
        (
            "square 100 + hole (unit test)".to_string(),
            square(0.0, 0.0, 100.0),
            vec![square(40.0, 40.0, 20.0)],
        ),
    ];
    let (o, h) = l_field();
    f.push(("L field + 2 holes".to_string(), o, h));
    let (o, h) = field85();
    f.push(("85 v + 3 holes".to_string(), o, h));
    f.push((
        "comb 500 × 2 m as a field".to_string(),
        comb(500, 2.0),
        vec![],
    ));
    for k in 0..24 {
        f.push((format!("bench field {k:02}"), bench_field(k), vec![]));
    }
    f
}

fn run_region() {
    println!("## Field validation (coverage/polygon `Region::new`, scenario `check_ring`) vs geo `Validation`\n");
    let q = 20.0 + 0.0;
    let cases: Vec<Field> = vec![
        (
            "valid square + hole",
            square(0.0, 0.0, 10.0),
            vec![square(2.0, 2.0, 3.0)],
        ),
        (
            "clockwise outer",
            {
                let mut s = square(0.0, 0.0, 10.0);
                s.reverse();
                s
            },
            vec![],
        ),
        (
            "closing vertex repeated",
            {
                let mut s = square(0.0, 0.0, 10.0);
                s.push(s[0]);
                s
            },
            vec![],
        ),
        (
            "bow tie",
            vec![[0.0, 0.0], [10.0, 10.0], [10.0, 0.0], [0.0, 10.0]],
            vec![],
        ),
        ("2 vertices", vec![[0.0, 0.0], [1.0, 1.0]], vec![]),
        (
            "3 collinear (no area)",
            vec![[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]],
            vec![],
        ),
        (
            "repeated vertex",
            vec![[0.0, 0.0], [10.0, 0.0], [10.0, 0.0], [0.0, 10.0]],
            vec![],
        ),
        (
            "spike (edge folds back)",
            vec![[0.0, 0.0], [10.0, 0.0], [5.0, 0.0], [5.0, 10.0]],
            vec![],
        ),
        (
            "vertex on a non-adjacent edge",
            vec![
                [0.0, 0.0],
                [10.0, 0.0],
                [10.0, 10.0],
                [5.0, 0.0],
                [0.0, 10.0],
            ],
            vec![],
        ),
        (
            "NaN vertex",
            vec![[0.0, 0.0], [f64::NAN, 1.0], [1.0, 0.0]],
            vec![],
        ),
        (
            "hole vertex outside",
            square(0.0, 0.0, 10.0),
            vec![square(8.0, 8.0, 5.0)],
        ),
        (
            "hole touches outer at a point",
            square(0.0, 0.0, 10.0),
            vec![vec![[0.0, 5.0], [3.0, 4.0], [3.0, 6.0]]],
        ),
        (
            "hole shares an outer edge",
            square(0.0, 0.0, 10.0),
            vec![vec![[0.0, 2.0], [0.0, 5.0], [3.0, 4.0]]],
        ),
        (
            "holes overlap",
            square(0.0, 0.0, 10.0),
            vec![square(2.0, 2.0, 3.0), square(4.0, 4.0, 3.0)],
        ),
        (
            "hole inside hole",
            square(0.0, 0.0, 10.0),
            vec![square(2.0, 2.0, 6.0), square(4.0, 4.0, 1.0)],
        ),
        (
            "holes touch at a point",
            square(0.0, 0.0, 10.0),
            vec![square(2.0, 2.0, 2.0), square(4.0, 4.0, 2.0)],
        ),
        (
            "hole equals outer",
            square(0.0, 0.0, 10.0),
            vec![square(0.0, 0.0, 10.0)],
        ),
        (
            "tiny sliver 1e-7 m²",
            vec![[0.0, 0.0], [q, 0.0], [q / 2.0, 1e-8]],
            vec![],
        ),
    ];
    println!("| input | ours `Region::new` | ours `check_ring` (zones, outer only) | geo `check_validation` |");
    println!("|---|---|---|---|");
    for (name, o, h) in &cases {
        let ours = match Region::new(o.clone(), h.clone()) {
            Ok(_) => "accepts".to_string(),
            Err(e) => format!("{:?} v{:?}: {}", e.ring, e.vertex, e.detail),
        };
        let mut o2 = o.clone();
        if o2.len() > 1 && o2.first() == o2.last() {
            o2.pop();
        }
        let zr = check_zone_ring(&o2);
        let zone = if zr.is_empty() {
            "accepts".to_string()
        } else {
            zr[0].1.clone()
        };
        let geo = glue::geo_validate(o, h).unwrap_or_else(|| "accepts".to_string());
        println!("| {name} | {ours} | {zone} | {geo} |");
    }
    println!("\n### Validation time (valid inputs), area and containment\n");
    println!("Area: `Region::area` vs geo `unsigned_area` (bit-equal?). Contains: 20 000 random points in the");
    println!("box, plus every vertex and edge midpoint: disagreements (interior points / boundary points).\n");
    println!("| field | vertices | ours validate ms | geo validate ms | area ours m² | Δ area geo | contains: interior Δ | boundary: ours in / geo in | ours µs/pt | geo µs/pt |");
    println!("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    let quick = quick();
    for (name, o, h) in fields() {
        if quick
            && name.starts_with("bench field")
            && !name.ends_with("00")
            && !name.ends_with("01")
        {
            continue;
        }
        let nv = o.len() + h.iter().map(Vec::len).sum::<usize>();
        let Ok(region) = Region::new(o.clone(), h.clone()) else {
            println!("| {name} | {nv} | rejected | | | | | | | |");
            continue;
        };
        let t_ours = time_ms(|| Region::new(o.clone(), h.clone()).is_ok());
        let t_geo = time_ms(|| glue::geo_validate(&o, &h).is_none());
        let gv = glue::geo_validate(&o, &h);
        let poly = glue::polygon(region.outer(), region.holes());
        let (a1, a2) = (region.area(), glue::geo_area(&poly));
        // random points
        let (lo, hi) = o
            .iter()
            .fold(([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]), |(l, h), p| {
                (
                    [l[0].min(p[0]), l[1].min(p[1])],
                    [h[0].max(p[0]), h[1].max(p[1])],
                )
            });
        let mut s = 12345u64;
        let mut rnd = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        let pts: Vec<P2> = (0..20_000)
            .map(|_| {
                [
                    lo[0] + rnd() * (hi[0] - lo[0]),
                    lo[1] + rnd() * (hi[1] - lo[1]),
                ]
            })
            .collect();
        let diff = pts
            .iter()
            .filter(|&&p| region.contains(p) != glue::geo_contains(&poly, p))
            .count();
        let mut bnd = Vec::new();
        for r in region.rings() {
            for i in 0..r.len() {
                let (a, b) = (r[i], r[(i + 1) % r.len()]);
                bnd.push(a);
                bnd.push([(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0]);
            }
        }
        let bo = bnd.iter().filter(|&&p| region.contains(p)).count();
        let bg = bnd
            .iter()
            .filter(|&&p| glue::geo_contains(&poly, p))
            .count();
        let tc_ours = time_ms(|| pts.iter().filter(|&&p| region.contains(p)).count()) * 1e3
            / pts.len() as f64;
        let tc_geo = time_ms(|| {
            pts.iter()
                .filter(|&&p| glue::geo_contains(&poly, p))
                .count()
        }) * 1e3
            / pts.len() as f64;
        let gvs = match gv {
            None => String::new(),
            Some(e) => format!(" (geo: {e})"),
        };
        println!(
            "| {name}{gvs} | {nv} | {t_ours:.4} | {t_geo:.4} | {a1:.2} | {:+.1e} | {diff} | {bo}/{} vs {bg} | {tc_ours:.3} | {tc_geo:.3} |",
            a2 - a1, bnd.len()
        );
    }
    // our rules with geo's sweep as the pair finder
    println!(
        "\n### Our rules, geo's sweep: `glue::geo_first_touch` in place of our candidate pairs\n"
    );
    let pair_of = |v: &[P2]| -> Option<(usize, usize)> {
        let e = check_zone_ring(v);
        let d = &e.first()?.1;
        let num = |s: &str| {
            s.split(|c: char| !c.is_ascii_digit())
                .find(|t| !t.is_empty())?
                .parse::<usize>()
                .ok()
        };
        let i = num(d.split("edge ").nth(1)?)?;
        let j = num(d.split("touches edge ").nth(1)?)?;
        Some((i, j))
    };
    let mut s = 99u64;
    let mut rnd = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let (mut same, mut diff, mut rejected) = (0, 0, 0);
    let mut example = None;
    for k in 0..20_000 {
        let n = 4 + k % 27;
        // half on a 1 m lattice (collinear edges, vertices on edges), half free; some stars (simple)
        let ring: Vec<P2> = if k % 3 == 0 {
            let mut a: Vec<f64> = (0..n).map(|_| std::f64::consts::TAU * rnd()).collect();
            a.sort_by(f64::total_cmp);
            a.iter()
                .map(|&t| {
                    let r = 5.0 + 20.0 * rnd();
                    [(r * t.cos()).round(), (r * t.sin()).round()]
                })
                .collect()
        } else if k % 3 == 1 {
            (0..n)
                .map(|_| [(10.0 * rnd()).round(), (10.0 * rnd()).round()])
                .collect()
        } else {
            (0..n).map(|_| [100.0 * rnd(), 100.0 * rnd()]).collect()
        };
        let a = pair_of(&ring);
        let area_zero = signed_area2(&ring) == 0.0;
        let b = glue::geo_first_touch(&ring).or(if area_zero { Some((0, 0)) } else { None });
        rejected += usize::from(a.is_some());
        if a == b {
            same += 1
        } else {
            diff += 1;
            if example.is_none() {
                example = Some((ring.clone(), a, b));
            }
        }
    }
    println!("20 000 random rings (4–30 vertices; a third on a 1 m lattice, a third lattice stars): the same first pair (or none) in {same}, different in {diff}; ours rejects {rejected}.");
    if let Some((r, a, b)) = example {
        println!("First difference: {r:?}: ours {a:?}, geo sweep {b:?}");
    }
    println!("(`check_ring` takes its candidate pairs from our `crossings::Grid`; that it finds the same first pair as");
    println!("testing every pair is the planner's test `the_grid_finds_the_same_first_pair_as_every_pair`.)");
    println!("\n| ring | ours `check_ring` (grid) ms | geo sweep + our rule ms | same answer |");
    println!("|---|---:|---:|:-:|");
    let (o85, _) = field85();
    for (name, v) in [
        ("85-vertex field", o85),
        ("comb 500 × 2", comb(500, 2.0)),
        ("regular 2000", regular(2000, 10.0)),
        ("star 2000", star(2000, 5)),
    ] {
        let t1 = time_ms(|| check_zone_ring(&v).is_empty());
        let t2 = time_ms(|| glue::geo_first_touch(&v).is_none());
        let ok = check_zone_ring(&v).is_empty();
        println!(
            "| {name} | {t1:.3} | {t2:.3} | {} |",
            ok == glue::geo_first_touch(&v).is_none()
        );
    }
    // zones: check_ring on the biggest polygons allowed
    println!(
        "\nZone rings (`check_ring`) vs geo `LineString`-as-polygon validation, 2000 vertices:\n"
    );
    println!("| ring | ours ms | geo ms |");
    println!("|---|---:|---:|");
    for (name, v) in [
        ("comb 500 × 2", comb(500, 2.0)),
        ("regular 2000", regular(2000, 10.0)),
        ("star 2000", star(2000, 5)),
    ] {
        let t1 = time_ms(|| check_zone_ring(&v).is_empty());
        let t2 = time_ms(|| glue::geo_validate(&v, &[]).is_none());
        println!("| {name} | {t1:.3} | {t2:.3} |");
    }
    println!();
}

// ------------------------------------------------------------------------------------------------
// chords: the swath generator's and the coverage metric's one query

fn span_diff(a: &[(f64, f64)], b: &[(f64, f64)]) -> (bool, f64) {
    if a.len() != b.len() {
        return (false, f64::INFINITY);
    }
    (
        true,
        a.iter().zip(b).fold(0.0f64, |m, (x, y)| {
            m.max((x.0 - y.0).abs()).max((x.1 - y.1).abs())
        }),
    )
}

fn run_chords() {
    println!("## Chords (coverage/polygon `Frame::chords`) vs geo `clip` of the line\n");
    println!("Lines every 1 m (the metric's strip height for an 8 m swath) across each field at 3 angles.");
    println!("Exactness: lines whose chord count differs, max endpoint difference (m), relative difference of");
    println!("∑ chord length (the coverage metric's area integral). Time per line (geo's polygon built once).\n");
    println!(
        "| field | lines | count differs | max Δ end m | rel Δ ∑len | ours µs/line | geo µs/line |"
    );
    println!("|---|---:|---:|---:|---:|---:|---:|");
    let quick = quick();
    let mut worst = 0.0f64;
    for (name, o, h) in fields() {
        if quick
            && name.starts_with("bench field")
            && !name.ends_with("00")
            && !name.ends_with("01")
        {
            continue;
        }
        let Ok(region) = Region::new(o, h) else {
            continue;
        };
        let (mut lines, mut bad, mut dmax, mut l1, mut l2) = (0, 0, 0.0f64, 0.0, 0.0);
        let (mut t1, mut t2) = (0.0, 0.0);
        for angle in [0.0, 0.3, 1.1] {
            let f = region.rotated(angle);
            let poly = geo::MultiPolygon(vec![glue::polygon(&f.outer, &f.holes)]);
            let ur = f
                .outer
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
                    (a.min(p[0]), b.max(p[0]))
                });
            let (lo, hi) = f.v_range();
            let vs: Vec<f64> = (0..)
                .map(|k| lo + 0.5 + k as f64)
                .take_while(|v| *v < hi)
                .collect();
            for &v in &vs {
                let a = f.chords(v, 0.0);
                let b = glue::geo_chords(&poly, ur, v);
                let (same, d) = span_diff(&a, &b);
                bad += usize::from(!same);
                if same {
                    dmax = dmax.max(d);
                }
                l1 += a.iter().map(|s| s.1 - s.0).sum::<f64>();
                l2 += b.iter().map(|s| s.1 - s.0).sum::<f64>();
            }
            lines += vs.len();
            let sample: Vec<f64> = vs.iter().step_by((vs.len() / 50).max(1)).copied().collect();
            t1 += time_ms(|| {
                sample
                    .iter()
                    .map(|&v| f.chords(v, 0.0).len())
                    .sum::<usize>()
            }) * 1e3
                / sample.len() as f64
                / 3.0;
            t2 += time_ms(|| {
                sample
                    .iter()
                    .map(|&v| glue::geo_chords(&poly, ur, v).len())
                    .sum::<usize>()
            }) * 1e3
                / sample.len() as f64
                / 3.0;
        }
        worst = worst.max(dmax);
        println!(
            "| {name} | {lines} | {bad} | {dmax:.1e} | {:+.1e} | {t1:.2} | {t2:.2} |",
            (l2 - l1) / l1
        );
    }
    println!("\n### Headland (`chords(v, d)`: exact capsules of the outer edges) vs geo inward `buffer(−d)` + clip\n");
    println!("d = 5 m, angle 0.3. Exactness of each chord end that the headland made (not on a hole): its distance");
    println!("to the outer boundary minus d (< 0: the line sprays inside the headland).\n");
    println!("| field | lines | ours min | ours max | geo min | geo max | count differs | ours µs/line | geo setup ms | geo µs/line |");
    println!("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    let d = 5.0;
    for (name, o, h) in fields().into_iter().take(6) {
        let Ok(region) = Region::new(o, h) else {
            continue;
        };
        let f = region.rotated(0.3);
        let setup = time_ms(|| glue::geo_headland(&f.outer, &f.holes, d));
        let hp = glue::geo_headland(&f.outer, &f.holes, d);
        let ur = f
            .outer
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
                (a.min(p[0]), b.max(p[0]))
            });
        let (lo, hi) = f.v_range();
        let vs: Vec<f64> = (0..)
            .map(|k| lo + 0.5 + k as f64)
            .take_while(|v| *v < hi)
            .collect();
        let dist_outer = |p: P2| -polygon_signed_distance(p, &f.outer);
        let on_hole = |p: P2| {
            f.holes
                .iter()
                .any(|hr| polygon_signed_distance(p, hr).abs() < 1e-6)
        };
        let mut st = [(f64::INFINITY, f64::NEG_INFINITY); 2];
        let mut bad = 0;
        for &v in &vs {
            let a = f.chords(v, d);
            let b = glue::geo_chords(&hp, ur, v);
            bad += usize::from(a.len() != b.len());
            for (k, cs) in [a, b].iter().enumerate() {
                for &(x0, x1) in cs {
                    for x in [x0, x1] {
                        let p = [x, v];
                        if on_hole(p) {
                            continue;
                        }
                        let e = dist_outer(p) - d;
                        st[k] = (st[k].0.min(e), st[k].1.max(e));
                    }
                }
            }
        }
        let sample: Vec<f64> = vs.iter().step_by((vs.len() / 50).max(1)).copied().collect();
        let t1 = time_ms(|| sample.iter().map(|&v| f.chords(v, d).len()).sum::<usize>()) * 1e3
            / sample.len() as f64;
        let t2 = time_ms(|| {
            sample
                .iter()
                .map(|&v| glue::geo_chords(&hp, ur, v).len())
                .sum::<usize>()
        }) * 1e3
            / sample.len() as f64;
        println!("| {name} | {} | {:+.1e} | {:+.1e} | {:+.1e} | {:+.1e} | {bad} | {t1:.2} | {setup:.3} | {t2:.2} |", vs.len(), st[0].0, st[0].1, st[1].0, st[1].1);
    }
    println!("\n### Keep-out zones (`with_keep_out`: analytic `line_pieces`) vs geo `difference` with the zone outlines\n");
    println!("coverage-ridge with a mast (disc r 20 m, buffer 5) and the hedge polygon (buffer 5) inside it, standoff 3 m;");
    println!("lines every 1 m at angle 0.3. Violation: the deepest chord point (9 samples per chord, plus its ends)");
    println!("inside a widened keep-out shape (> 0: the line enters the keep-out); gap: chord-length shortfall vs ours.\n");
    let ridge = fields().remove(0);
    let zones = vec![
        Zone {
            name: None,
            shape: Shape::Disc {
                center: [300.0, 260.0],
                radius: 20.0,
            },
            buffer: 5.0,
            floor: f64::NEG_INFINITY,
            ceiling: f64::INFINITY,
        },
        Zone {
            name: None,
            shape: Shape::Polygon {
                vertices: vec![
                    [430.0, 405.0],
                    [455.0, 405.0],
                    [455.0, 430.0],
                    [448.0, 430.0],
                    [448.0, 414.0],
                    [430.0, 414.0],
                ],
            },
            buffer: 5.0,
            floor: f64::NEG_INFINITY,
            ceiling: f64::INFINITY,
        },
    ];
    let standoff = 3.0;
    let region = Region::new(ridge.1.clone(), ridge.2.clone())
        .unwrap()
        .with_keep_out(&zones, standoff);
    let f = region.rotated(0.3);
    let (s, c) = 0.3f64.sin_cos();
    let rot = |p: P2| [p[0] * c + p[1] * s, -p[0] * s + p[1] * c];
    let setup = time_ms(|| {
        glue::geo_keep_out(
            &glue::polygon(region.outer(), region.holes()),
            &zones,
            standoff,
        )
    });
    let cut = glue::geo_keep_out(
        &glue::polygon(region.outer(), region.holes()),
        &zones,
        standoff,
    );
    let cut_uv = geo::MultiPolygon(
        cut.0
            .iter()
            .map(|p| {
                let e: Vec<P2> = p.exterior().0.iter().map(|c| rot([c.x, c.y])).collect();
                let hs: Vec<Vec<P2>> = p
                    .interiors()
                    .iter()
                    .map(|h| h.0.iter().map(|c| rot([c.x, c.y])).collect())
                    .collect();
                glue::polygon(&e, &hs)
            })
            .collect(),
    );
    let ur = f
        .outer
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p[0]), b.max(p[0]))
        });
    let (lo, hi) = f.v_range();
    let vs: Vec<f64> = (0..)
        .map(|k| lo + 0.5 + k as f64)
        .take_while(|v| *v < hi)
        .collect();
    let widened: Vec<Zone> = zones
        .iter()
        .map(|z| Zone {
            buffer: z.buffer + standoff,
            ..z.clone()
        })
        .collect();
    let mut worst = [f64::NEG_INFINITY; 2];
    let mut len = [0.0; 2];
    for &v in &vs {
        let a = f.chords(v, 0.0);
        let b = glue::geo_chords(&cut_uv, ur, v);
        for (k, cs) in [a, b].iter().enumerate() {
            for &(x0, x1) in cs {
                len[k] += x1 - x0;
                for t in 0..=8 {
                    let x = x0 + (x1 - x0) * t as f64 / 8.0;
                    let p = f.to_local(x, v);
                    for z in &widened {
                        worst[k] = worst[k].max(z.depth_xy(p));
                    }
                }
            }
        }
    }
    let t1 = time_ms(|| vs.iter().map(|&v| f.chords(v, 0.0).len()).sum::<usize>()) * 1e3
        / vs.len() as f64;
    let t2 = time_ms(|| {
        vs.iter()
            .map(|&v| glue::geo_chords(&cut_uv, ur, v).len())
            .sum::<usize>()
    }) * 1e3
        / vs.len() as f64;
    println!(
        "| impl | deepest point inside a keep-out (m) | ∑ chord length m | setup ms | µs/line |"
    );
    println!("|---|---:|---:|---:|---:|");
    println!("| ours | {:+.2e} | {:.3} | – | {t1:.2} |", worst[0], len[0]);
    println!(
        "| geo | {:+.2e} | {:.3} | {setup:.3} | {t2:.2} |",
        worst[1], len[1]
    );
    println!();
}

// ------------------------------------------------------------------------------------------------
// geojson

fn ll(x: f64, y: f64) -> Value {
    let p = to_lonlat([x, y]);
    json!([p[0], p[1]])
}

fn run_geojson() {
    println!("## GeoJSON (scenario/airspace/geojson) vs the `geojson` crate (+ serde_path_to_error for a pointer)\n");
    let ring = |x0: f64| {
        json!([[
            ll(x0, 10.0),
            ll(x0 + 5.0, 10.0),
            ll(x0 + 5.0, 15.0),
            ll(x0, 10.0)
        ]])
    };
    let good = json!({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {"name": "field", "ceiling_m": 320},
         "geometry": {"type": "Polygon", "coordinates": ring(10.0)}},
        {"type": "Feature", "properties": null,
         "geometry": {"type": "MultiPolygon", "coordinates": [ring(20.0), ring(30.0)]}},
        {"type": "Feature", "properties": {"radius_m": 3},
         "geometry": {"type": "Point", "coordinates": ll(20.0, 30.0)}}
    ]});
    let feat = |g: Value| json!({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {}, "geometry": g}]});
    let poly = |c: Value| feat(json!({"type": "Polygon", "coordinates": c}));
    let p0 = ll(0.0, 0.0);
    let cases: Vec<(&str, Value)> = vec![
        (
            "valid: Polygon, MultiPolygon, Point (unit test)",
            good.clone(),
        ),
        (
            "the unit test's three bad features",
            json!({"type": "FeatureCollection", "features": [
            {"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [9.0, 47.0]}},
            {"type": "Feature", "properties": {"floor_m": "low"}, "geometry": {"type": "LineString", "coordinates": []}},
            {"type": "Feature", "geometry": {"type": "Polygon", "coordinates": [[[9.0, 47.0], [9.0, "x"], [9.1, 47.0]]]}}]}),
        ),
        (
            "type is not FeatureCollection",
            json!({"type": "Feature", "features": []}),
        ),
        (
            "features is not an array",
            json!({"type": "FeatureCollection", "features": {}}),
        ),
        (
            "feature without \"type\"",
            json!({"type": "FeatureCollection", "features": [{"properties": {}, "geometry": {"type": "Point", "coordinates": p0}}]}),
        ),
        (
            "feature without \"geometry\"",
            json!({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {"radius_m": 3}}]}),
        ),
        ("geometry null", feat(Value::Null)),
        (
            "LineString geometry",
            feat(json!({"type": "LineString", "coordinates": [p0, ll(1.0, 1.0)]})),
        ),
        (
            "unknown geometry type",
            feat(json!({"type": "Circle", "coordinates": p0})),
        ),
        (
            "Point without radius_m",
            feat(json!({"type": "Point", "coordinates": p0})),
        ),
        (
            "string in feature 0, ring 0, position 1",
            poly(json!([[p0, [9.0, "x"], ll(5.0, 0.0), p0]])),
        ),
        (
            "position of 1 number",
            poly(json!([[p0, [9.0], ll(5.0, 0.0), p0]])),
        ),
        (
            "position of 4 numbers",
            poly(json!([[p0, [8.5, 47.0, 1.0, 2.0], ll(5.0, 5.0), p0]])),
        ),
        (
            "latitude 95°",
            poly(json!([[p0, [8.5, 95.0], ll(5.0, 0.0), p0]])),
        ),
        ("ring of 2 positions", poly(json!([[p0, ll(5.0, 0.0)]]))),
        (
            "self-intersecting ring",
            poly(json!([[
                p0,
                ll(10.0, 10.0),
                ll(10.0, 0.0),
                ll(0.0, 10.0),
                p0
            ]])),
        ),
        (
            "coordinates one level too shallow",
            poly(json!([p0, ll(5.0, 0.0), ll(5.0, 5.0), p0])),
        ),
        ("empty Polygon coordinates", poly(json!([]))),
        (
            "properties is an array",
            json!({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": [1], "geometry": {"type": "Point", "coordinates": p0}}]}),
        ),
        (
            "bbox and foreign members",
            json!({"type": "FeatureCollection", "bbox": [0, 0, 1, 1], "crs": {"x": 1}, "features": [{"type": "Feature", "id": 7, "properties": {"radius_m": 2}, "geometry": {"type": "Point", "coordinates": p0}}]}),
        ),
    ];
    println!("| input | ours: pointer — detail | geojson crate (+ glue): pointer — detail |");
    println!("|---|---|---|");
    let show = |r: Result<usize, Vec<(String, String)>>| match r {
        Ok(n) => format!("accepts ({n} zones)"),
        Err(e) => e
            .iter()
            .map(|(p, d)| format!("`{p}` — {}", d.replace('|', "\\|")))
            .collect::<Vec<_>>()
            .join("<br>"),
    };
    for (name, v) in &cases {
        let a = show(parse_geojson(v, 2.0).map(|a| a.zones.len()));
        let b = show(glue::geo_geojson(v, 2.0).map(|z| z.len()));
        println!("| {name} | {a} | {b} |");
    }
    // same zones on the valid one?
    let a = parse_geojson(&good, 2.0).unwrap().zones;
    let b = glue::geo_geojson(&good, 2.0).unwrap();
    println!("\nValid collection: same zones bit for bit: {}", a == b);
    // time: 500 features of 40-vertex polygons (the request limits: 500 zones, 20 000 vertices)
    let big = json!({"type": "FeatureCollection", "features": (0..500).map(|i| {
        let (cx, cy) = (50.0 * (i % 25) as f64, 50.0 * (i / 25) as f64);
        let mut r: Vec<Value> = (0..40).map(|k| {
            let a = std::f64::consts::TAU * k as f64 / 40.0;
            ll(cx + 10.0 * a.cos(), cy + 10.0 * a.sin())
        }).collect();
        r.push(r[0].clone());
        json!({"type": "Feature", "properties": {"name": format!("z{i}"), "ceiling_m": 100},
               "geometry": {"type": "Polygon", "coordinates": [r]}})
    }).collect::<Vec<_>>()});
    let text = big.to_string();
    let t1 = time_ms(|| parse_geojson(&big, 2.0).map(|a| a.zones.len()));
    let t2 = time_ms(|| glue::geo_geojson(&big, 2.0).map(|z| z.len()));
    let t0 = time_ms(|| serde_json::from_str::<Value>(&text).unwrap());
    let t3 = time_ms(|| text.parse::<geojson::GeoJson>().is_ok());
    println!("\n500 polygon features × 40 vertices ({} kB): from the request's `Value` — ours {t1:.2} ms, geojson + glue {t2:.2} ms;",
        text.len() / 1000);
    println!("for scale, text → serde_json `Value` {t0:.2} ms, text → `geojson::GeoJson` {t3:.2} ms. Same zones: {}\n",
        parse_geojson(&big, 2.0).unwrap().zones == glue::geo_geojson(&big, 2.0).unwrap());
}

fn main() {
    let what = std::env::args().nth(1).unwrap_or_else(|| "all".into());
    println!("<!-- benches/georust: study {what}; geo 0.34.0, geojson 1.0.0; release build -->\n");
    let all = what == "all";
    if all || what == "offset" {
        run_offset();
    }
    if all || what == "crossings" {
        run_crossings();
    }
    if all || what == "region" {
        run_region();
    }
    if all || what == "chords" {
        run_chords();
    }
    if all || what == "geojson" {
        run_geojson();
    }
}
