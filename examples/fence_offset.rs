//! Times the `.plan` fence outline of a comb-shaped polygon zone (docs/benchmarks.md, "Fence offset
//! scaling").
//!
//! `cargo run --release --example fence_offset -- TEETH [PITCH_M] [BUFFER_M] [REPEAT]`: a comb of
//! TEETH teeth (4 · TEETH vertices), each PITCH_M / 2 wide and 10 m tall on a 2 m base, PITCH_M
//! apart (default 2 m), offset by BUFFER_M (default 30 m), REPEAT times (default 1). Prints the
//! vertex counts and the wall time per outline. PITCH_M = 0: a regular polygon of 4 · TEETH
//! vertices and 10 m radius instead (convex: no crossings, every raw segment on the outline).

use std::time::Instant;
use uavplan_core::airspace::{Shape, Zone};
use uavplan_outputs::export::zones::{comb, outline};

fn regular(n: usize) -> Vec<[f64; 2]> {
    (0..n)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            [10.0 * a.cos(), 10.0 * a.sin()]
        })
        .collect()
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let num = |i: usize, d: f64| args.get(i).map_or(d, |s| s.parse().expect("a number"));
    let (teeth, pitch, buffer, repeat) = (num(0, 200.0), num(1, 2.0), num(2, 30.0), num(3, 1.0));
    let zone = Zone {
        name: None,
        shape: Shape::Polygon {
            vertices: if pitch > 0.0 {
                comb(teeth as usize, pitch)
            } else {
                regular(4 * teeth as usize)
            },
        },
        buffer,
        floor: f64::NEG_INFINITY,
        ceiling: f64::INFINITY,
    };
    let t0 = Instant::now();
    let mut ring = Vec::new();
    for _ in 0..repeat as usize {
        ring = outline(&zone);
    }
    let ms = t0.elapsed().as_secs_f64() * 1e3 / repeat;
    let n = 4 * teeth as usize;
    println!(
        "{n} vertices, buffer {buffer} m: outline of {} vertices in {ms:.2} ms",
        ring.len()
    );
}
