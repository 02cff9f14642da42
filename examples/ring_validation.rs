//! Times the validation of big rings (docs/benchmarks.md, "Ring validation"): a coverage field's
//! `Region::new` (every ring simple, exclusions clear of the boundary and of each other) and the
//! no-fly polygons' self-intersection check inside `PlanRequest::into_spec`.
//!
//! `cargo run --release --example ring_validation -- [VERTICES] [REPEAT]` (defaults 2000 and 5).
//! Fields of VERTICES vertices: a comb (`export::zones::comb`), a regular polygon, a random star,
//! and a regular polygon of VERTICES / 2 with a concentric hole of VERTICES / 2. Zones: VERTICES
//! polygon vertices as combs of at most 2000 vertices (the per-polygon limit; 20 000 is the
//! request's), timed as `into_spec` with the zones less `into_spec` without them. Prints the
//! median wall time of REPEAT runs each.

use serde_json::json;
use std::time::Instant;
use uavplan_core::coverage::polygon::Region;
use uavplan_outputs::export::zones::comb;
use uavplan_planner::scenario::{Limits, PlanRequest};

type P2 = [f64; 2];
/// A named field: its outer ring and its holes.
type Field = (&'static str, Vec<P2>, Vec<Vec<P2>>);

fn regular(n: usize, r: f64, c: P2) -> Vec<P2> {
    (0..n)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            [c[0] + r * a.cos(), c[1] + r * a.sin()]
        })
        .collect()
}

/// Vertices at sorted random angles and random radii in [20, 100) m (a simple star).
fn star(n: usize) -> Vec<P2> {
    let mut s = 5u64;
    let mut r = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..n)
        .map(|k| {
            let t = std::f64::consts::TAU * (k as f64 + 0.8 * r()) / n as f64;
            let rho = 20.0 + 80.0 * r();
            [rho * t.cos(), rho * t.sin()]
        })
        .collect()
}

fn median_ms<T>(repeat: usize, mut f: impl FnMut() -> T) -> f64 {
    let mut v: Vec<f64> = (0..repeat)
        .map(|_| {
            let t = Instant::now();
            std::hint::black_box(f());
            t.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let num = |i: usize, d: usize| args.get(i).map_or(d, |s| s.parse().expect("a number"));
    let (n, repeat) = (num(0, 2000), num(1, 5).max(1));

    let fields: Vec<Field> = vec![
        ("comb", comb(n / 4, 2.0), vec![]),
        ("regular", regular(n, 100.0, [0.0, 0.0]), vec![]),
        ("star", star(n), vec![]),
        (
            "ring + hole",
            regular(n / 2, 100.0, [0.0, 0.0]),
            vec![regular(n / 2, 50.0, [0.0, 0.0])],
        ),
    ];
    for (name, outer, holes) in &fields {
        assert!(Region::new(outer.clone(), holes.clone()).is_ok(), "{name}");
        let ms = median_ms(repeat, || Region::new(outer.clone(), holes.clone()).is_ok());
        println!("field {name}, {n} vertices: Region::new {ms:.2} ms");
    }

    // combs of at most 2000 vertices, 20 m apart, over a flat 3 km terrain
    let mut zones = Vec::new();
    let mut left = n;
    while left > 0 {
        let teeth = (left.min(2000) / 4).max(1);
        left = left.saturating_sub(4 * teeth);
        let y0 = 100.0 + 20.0 * zones.len() as f64;
        let vertices: Vec<P2> = comb(teeth, 2.0)
            .into_iter()
            .map(|p| [100.0 + p[0], y0 + p[1]])
            .collect();
        zones.push(json!({"kind": "polygon", "vertices": vertices}));
    }
    let request = |zones: &[serde_json::Value]| -> PlanRequest {
        serde_json::from_value(json!({
            "terrain": {"kind": "peaks", "size": [3000, 3000, 400],
                        "peaks": [{"center": [1500, 1500], "height": 50, "spread": [300, 300]}]},
            "mission": {"start": [50, 50, 80], "goal": [2900, 2900, 80]},
            "airspace": {"buffer_m": 5, "no_fly": zones}
        }))
        .expect("a request")
    };
    let (with, without) = (request(&zones), request(&[]));
    let limits = Limits::default();
    if let Err(e) = with.into_spec(&limits) {
        panic!("{:?}", e.errors);
    }
    let t_with = median_ms(repeat, || with.into_spec(&limits).is_ok());
    let t_without = median_ms(repeat, || without.into_spec(&limits).is_ok());
    println!(
        "zones: {} polygons, {n} vertices: into_spec {t_with:.2} ms, without them {t_without:.2} ms, zones {:.2} ms",
        zones.len(),
        t_with - t_without
    );
}
